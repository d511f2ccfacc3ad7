# Checks for what building and testing the FMU needs, installs the missing Debian packages when
# run as root, and otherwise says precisely what is missing.
#
#   source scripts/prerequisites.sh; require_prerequisites [python] [wheel] [valgrind]
#   bash scripts/prerequisites.sh --dry-run [python] [wheel] [valgrind]
#
# Always: cargo, a C compiler, libclang (bindgen, through fmi-sys) and DejaVu Sans (the demo's
# plots and the fmu crate's plot test). `python`: python3 with venv and ensurepip (the fmpy
# tests, and the fresh venv the wheel's test installs it into). `wheel`: the same python3, for
# scripts/wheel.sh's build venv (pip then fetches the pinned build backend from PyPI, or takes
# it from pip's cache). `valgrind`: the leak checks of scripts/memcheck.sh.
#
# Each check prints one line, `NAME: found WHERE` or `NAME: missing, would install PACKAGE`
# (`--dry-run` prints them and changes nothing; require_prerequisites prints them before it
# installs anything). PREREQ_ROOT (default /) is the root below which the file checks look, so
# that tests/python/test_prerequisites.py can check the verdicts on trees it builds itself.

PREREQ_ROOT=${PREREQ_ROOT:-/}

say() { printf '%s [%ss]: %s\n' "$(basename "$0")" "$SECONDS" "$*" >&2; }

# The libclang shared libraries that clang-sys (bindgen's loader, `runtime` feature) accepts on
# Linux: libclang.so, libclang-N.so, libclang.so.N, libclang-N.so.N… — but never the C++
# interface library libclang-cpp.so.N, which the same globs would match and which clang-sys
# skips (a name containing "-cpp."). Prints the first match in directory $1.
libclang_in_dir() {
    local dir=${1%/} f name
    [[ -d $dir ]] || return 1
    for f in "$dir"/libclang.so "$dir"/libclang-*.so "$dir"/libclang.so.* "$dir"/libclang-*.so.*; do
        [[ -e $f ]] || continue
        name=${f##*/}
        [[ $name == *-cpp.* ]] && continue
        printf '%s\n' "$f"
        return 0
    done
    return 1
}

# Where clang-sys looks, in its order: only LIBCLANG_PATH (a directory, or the library file
# itself) when that is set; else `llvm-config --prefix`'s bin/lib/lib64, LD_LIBRARY_PATH,
# LIBRARY_PATH, then the system directories /usr/local/llvm*/lib*, /usr/local/lib*{,/*,/*/*}
# and /usr/lib*{,/*,/*/*}. The system directories and llvm-config's prefix are taken below
# PREREQ_ROOT.
find_libclang() {
    local root=${PREREQ_ROOT%/} dir prefix name
    if [[ -n ${LIBCLANG_PATH:-} ]]; then
        if [[ -f $LIBCLANG_PATH ]]; then
            name=${LIBCLANG_PATH##*/}
            if [[ $name == libclang* && $name == *.so* && $name != *-cpp.* ]]; then
                printf '%s\n' "$LIBCLANG_PATH"
                return 0
            fi
            return 1
        fi
        libclang_in_dir "$LIBCLANG_PATH"
        return
    fi
    local dirs=()
    if command -v llvm-config >/dev/null 2>&1 && prefix=$(llvm-config --prefix 2>/dev/null); then
        dirs+=("$root$prefix/bin" "$root$prefix/lib" "$root$prefix/lib64")
    fi
    local IFS=:
    for dir in ${LD_LIBRARY_PATH:-} ${LIBRARY_PATH:-}; do
        [[ -n $dir ]] && dirs+=("$dir")
    done
    unset IFS
    local pattern
    for pattern in "/usr/local/llvm*/lib*" "/usr/local/lib*/*/*" "/usr/local/lib*/*" \
        "/usr/local/lib*" "/usr/lib*/*/*" "/usr/lib*/*" "/usr/lib*"; do
        for dir in $root$pattern; do
            [[ -d $dir ]] && dirs+=("$dir")
        done
    done
    for dir in "${dirs[@]}"; do
        libclang_in_dir "$dir" && return 0
    done
    return 1
}

find_font() {
    if [[ -n ${DEMO_FONT:-} && -f $DEMO_FONT ]]; then
        printf '%s\n' "$DEMO_FONT"
        return 0
    fi
    local f=${PREREQ_ROOT%/}/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf
    [[ -f $f ]] && printf '%s\n' "$f"
}

# python3 that can make a virtual environment with pip in it (Debian splits venv's ensurepip
# into python3-venv).
find_venv() {
    local py
    py=$(command -v python3) || return 1
    "$py" -c 'import venv, ensurepip' >/dev/null 2>&1 && printf '%s\n' "$py"
}

find_command() { command -v "$1"; }

# One line per prerequisite; fills the globals PREREQ_PACKAGES (Debian packages to install) and
# PREREQ_OTHER (what apt cannot install). Arguments as for require_prerequisites.
check_prerequisites() {
    local want_python=0 want_valgrind=0 a where
    for a in "$@"; do
        case $a in
            python | wheel) want_python=1 ;;
            valgrind) want_valgrind=1 ;;
            --dry-run) ;;
            *) say "unknown prerequisite group: $a"; return 2 ;;
        esac
    done
    PREREQ_PACKAGES=() PREREQ_OTHER=()
    # report NAME PACKAGE COMMAND…: runs COMMAND, which prints where it found NAME.
    report() {
        local name=$1 package=$2
        shift 2
        if where=$("$@" 2>/dev/null) && [[ -n $where ]]; then
            printf '%s: found %s\n' "$name" "${where%%$'\n'*}"
        elif [[ $package == rustup ]]; then
            printf '%s: missing, install the Rust toolchain with rustup\n' "$name"
            PREREQ_OTHER+=("$name")
        else
            printf '%s: missing, would install %s\n' "$name" "$package"
            PREREQ_PACKAGES+=("$package")
        fi
    }
    report cargo rustup find_command cargo
    report cc gcc find_command cc
    report libclang libclang-dev find_libclang
    report font fonts-dejavu-core find_font
    if ((want_python)); then
        if command -v python3 >/dev/null 2>&1; then
            report python3-venv python3-venv find_venv
        else
            report python3 python3 find_command python3
            PREREQ_PACKAGES+=(python3-venv)
        fi
    fi
    ((want_valgrind)) && report valgrind valgrind find_command valgrind
    unset -f report
    return 0
}

require_prerequisites() {
    # rustup installs cargo in ~/.cargo/bin, which a fresh login shell may not have on PATH yet.
    if ! command -v cargo >/dev/null 2>&1 && [[ -x "$HOME/.cargo/bin/cargo" ]]; then
        PATH="$HOME/.cargo/bin:$PATH"
    fi
    check_prerequisites "$@" >&2 || exit 1
    if ((${#PREREQ_PACKAGES[@]})); then
        if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null 2>&1; then
            say "installing missing system packages: ${PREREQ_PACKAGES[*]}"
            export DEBIAN_FRONTEND=noninteractive
            apt-get update -qq
            apt-get install -y -qq --no-install-recommends "${PREREQ_PACKAGES[@]}" >/dev/null
            check_prerequisites "$@" >/dev/null
        fi
    fi
    if ((${#PREREQ_PACKAGES[@]} + ${#PREREQ_OTHER[@]})); then
        say "cannot go on; missing: ${PREREQ_OTHER[*]} ${PREREQ_PACKAGES[*]}"
        say "  Debian/Ubuntu: sudo apt-get install -y libclang-dev gcc fonts-dejavu-core python3-venv valgrind"
        say "  Fedora:        sudo dnf install -y clang-devel gcc dejavu-sans-fonts python3 valgrind"
        say "  Arch:          sudo pacman -S --needed clang gcc ttf-dejavu python valgrind"
        say "  Rust:          install with rustup, then put ~/.cargo/bin on PATH"
        exit 1
    fi
}

# Run directly: `--dry-run` reports and changes nothing.
if [[ ${BASH_SOURCE[0]} == "$0" ]]; then
    case ${1:-} in
        --dry-run)
            check_prerequisites "$@"
            ;;
        *)
            echo "usage: bash scripts/prerequisites.sh --dry-run [python] [wheel] [valgrind]" >&2
            exit 2
            ;;
    esac
fi

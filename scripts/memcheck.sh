#!/usr/bin/env bash
# Memory checks of the FMI layer of every FMU the workspace declares (examples/memcheck.rs,
# release build; `memcheck list` names them, from [package.metadata.fmu]):
#   1. instantiate/initialise/step/free cycles under valgrind, each FMU loaded from its packed
#      archive's shared library (the .so a master loads, packed first with `cargo fmu build`):
#      zero definite (and indirect, possible) leaks and no memory errors;
#   2. get/set/serialize/deserialize FMU-state round trips under valgrind, likewise;
#   3. a long simulated run of the plant at 1 ms steps, natively, printing RSS
#      (/proc/self/statm) every simulated 5 minutes; it fails if RSS grows by more than 1 MiB
#      after the first sample.
#
#   bash scripts/memcheck.sh            full: 10 000 cycles and 10 000 round trips per FMU,
#                                       1 hour simulated (3.6 M steps)
#   bash scripts/memcheck.sh --quick    CI: 800 cycles and 10 000 round trips per FMU, the
#                                       same hour. Under valgrind on a shared 2-core machine:
#                                       the plant 34 s + 12 s (Model II, 44 DOFs), the
#                                       controller 3 s + 5 s, the motion profile 3 s + 4 s;
#                                       the long run 22 s
#
# Exits non-zero on any leak, memory error, failed FMI call or growing RSS.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

say() { printf 'memcheck.sh: %s\n' "$*" >&2; }

if ! command -v valgrind >/dev/null 2>&1; then
    say "valgrind is missing (Debian: apt-get install -y valgrind)"
    exit 1
fi

if [[ "${1:-}" == "--quick" ]]; then
    cycles=800 trips=10000 seconds=3600
else
    cycles=10000 trips=10000 seconds=3600
fi

# --workspace: the features `cargo test --workspace --release` resolved, so the example reuses
# that build instead of recompiling the crates whose features a root-only build differs in.
cargo build --release --quiet --workspace --example memcheck
cargo run --release --quiet -p fmu -- build >/dev/null
bin=target/release/examples/memcheck
export FMU_ARCHIVE_DIR="$PWD/target/fmu"

leakcheck() {
    local log
    log=$(mktemp)
    local start=$SECONDS
    if ! valgrind --leak-check=full --show-leak-kinds=definite,indirect,possible \
        --errors-for-leak-kinds=definite,indirect,possible --error-exitcode=1 \
        --log-file="$log" "$bin" "$@"; then
        cat "$log" >&2
        say "valgrind reported errors or leaks for: memcheck $*"
        rm -f "$log"
        exit 1
    fi
    say "valgrind memcheck $* ($((SECONDS - start)) s):"
    grep -E 'definitely lost|indirectly lost|possibly lost|still reachable|ERROR SUMMARY|All heap blocks' "$log" |
        sed 's/^==[0-9]*== */    /' >&2
    rm -f "$log"
}

mapfile -t fmus < <("$bin" list)
for fmu in "${fmus[@]}"; do
    leakcheck cycles "$cycles" "$fmu"
    leakcheck states "$trips" "$fmu"
done
start=$SECONDS
"$bin" longrun "$seconds"
say "long run: $((SECONDS - start)) s wall"

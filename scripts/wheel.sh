#!/usr/bin/env bash
# Builds the wheel of the Python package flexlink_piezo with the packed FMUs inside:
#
#   cargo fmu build && bash scripts/wheel.sh       # → target/wheels/flexlink_piezo-*.whl
#
# It stages python/ in target/wheel-build/src with every target/fmu/*.fmu and *.ssp (what
# `cargo fmu build` packs) under flexlink_piezo/fmus/ and the workspace's version (the root
# package's, from `cargo metadata`) in flexlink_piezo/VERSION, then builds it with pip and the
# build backend pinned in python/pyproject.toml, in a venv of its own (target/wheel-build/venv,
# kept between runs, or $WHEEL_PYTHON). It refuses FMUs whose binaries are not x86-64 Linux (the wheel's tag says
# linux_x86_64) and replaces any earlier flexlink_piezo wheel in target/wheels. Timestamps are
# fixed (SOURCE_DATE_EPOCH, 1980-01-01 as in the FMUs), so the same files give the same wheel.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
TARGET=${CARGO_TARGET_DIR:-target}
[[ $TARGET == /* ]] || TARGET="$ROOT/$TARGET"
FMUS="$TARGET/fmu"
WORK="$TARGET/wheel-build"
OUT="$TARGET/wheels"

source scripts/prerequisites.sh
require_prerequisites wheel

shopt -s nullglob
files=("$FMUS"/*.fmu "$FMUS"/*.ssp)
shopt -u nullglob
for needed in FlexibleLinkPiezo.fmu FlexibleLinkSystem.ssp; do
    if [[ ! -f "$FMUS/$needed" ]]; then
        say "no $FMUS/$needed: run \`cargo fmu build\` first"
        exit 1
    fi
done

version=$(cargo metadata --no-deps --format-version 1 --manifest-path "$ROOT/Cargo.toml" |
    python3 -c 'import json, sys
root = json.load(sys.stdin)["packages"]
print(next(p["version"] for p in root if p["manifest_path"] == sys.argv[1]))' "$ROOT/Cargo.toml")

# $WHEEL_PYTHON: a Python with pip to build with (scripts/test.sh passes its .venv's, which saves
# making a venv; pip builds in an isolated environment either way).
PY=${WHEEL_PYTHON:-$WORK/venv/bin/python}
if [[ ! -x $PY ]]; then
    say "creating $WORK/venv (pip for the build)"
    python3 -m venv "$WORK/venv"
fi

# Every binary of every FMU (and of the FMUs inside each SSP) must be an x86-64 ELF under
# binaries/linux64/: that is what the wheel's platform tag promises.
"$PY" - "${files[@]}" <<'PYTHON'
import io, sys, zipfile

def check(name, archive):
    with zipfile.ZipFile(archive) as z:
        for entry in z.namelist():
            if entry.endswith(".fmu"):
                check(f"{name}:{entry}", io.BytesIO(z.read(entry)))
            elif entry.startswith("binaries/") and not entry.endswith("/"):
                platform = entry.split("/")[1]
                head = z.read(entry)[:20]
                # ELF magic, then e_machine (bytes 18-19, little-endian) 62 = x86-64.
                if platform != "linux64" or head[:4] != b"\x7fELF" or head[18:20] != b"\x3e\x00":
                    sys.exit(f"wheel.sh: {name} carries {entry}, not an x86-64 Linux binary "
                             f"under binaries/linux64: the wheel would be mis-tagged")

for path in sys.argv[1:]:
    check(path, path)
PYTHON

rm -rf "$WORK/src"
mkdir -p "$WORK/src/flexlink_piezo/fmus" "$WORK/src/build_backend" "$OUT"
cp python/pyproject.toml python/README.md "$WORK/src/"
cp python/build_backend/*.py "$WORK/src/build_backend/"
cp python/flexlink_piezo/*.py "$WORK/src/flexlink_piezo/"
cp "${files[@]}" "$WORK/src/flexlink_piezo/fmus/"
printf '%s\n' "$version" >"$WORK/src/flexlink_piezo/VERSION"
# Fixed permissions, so that the wheel's bytes do not depend on the umask.
find "$WORK/src" -type d -exec chmod 755 {} + -o -type f -exec chmod 644 {} +

rm -f "$OUT"/flexlink_piezo-*.whl
say "building flexlink_piezo $version with ${#files[@]} bundled files"
SOURCE_DATE_EPOCH=315532800 "$PY" -m pip wheel --quiet --disable-pip-version-check --no-deps \
    --wheel-dir "$OUT" "$WORK/src"
rm -rf "$WORK/src/build" "$WORK/src"/*.egg-info
wheel=("$OUT"/flexlink_piezo-"$version"-py3-none-linux_x86_64.whl)
if [[ ! -f ${wheel[0]} ]]; then
    say "pip wrote no $(basename "${wheel[0]}"): $(ls "$OUT")"
    exit 1
fi
say "wrote ${wheel[0]} ($(du -k "${wheel[0]}" | cut -f1) KiB)"

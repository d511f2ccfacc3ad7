#!/usr/bin/env bash
# The project's test command (README): Rust tests, the FMU build, then the fmpy tests.
#
#   bash scripts/test.sh
#
# It checks for what it needs and says precisely what is missing (scripts/prerequisites.sh; as
# root on Debian it installs the system packages itself), makes .venv with
# tests/python/requirements.txt when that is absent or out of date, installs fmi-sim, runs
# `cargo test --workspace --release`, packs the FMUs with `cargo fmu build`, builds the
# flexlink_piezo wheel (scripts/wheel.sh) and installs it into .venv, runs the reduced leak and
# memory checks, and runs pytest on tests/python. The last lines it prints are pytest's summary;
# any failure, and a pytest run that collected no test (exit code 5), makes it exit non-zero.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
ROOT=$(pwd)
VENV="$ROOT/.venv"
REQUIREMENTS="$ROOT/tests/python/requirements.txt"
# The pinned wheels, fetched once: .venv is installed from them, and so is the fresh venv that
# tests/python/test_wheel.py installs the flexlink_piezo wheel into (pip's own cache keeps no
# copy of a registry whose responses say not to), so that test downloads nothing.
WHEELHOUSE="$VENV/wheelhouse"

source scripts/prerequisites.sh
require_prerequisites python valgrind

# ---- the Python environment ------------------------------------------------------------------
stamp="$VENV/.requirements.sha256"
want=$(sha256sum "$REQUIREMENTS" | cut -d' ' -f1)
if [[ ! -x "$VENV/bin/python" ]]; then
    say "creating $VENV"
    python3 -m venv "$VENV"
fi
if [[ ! -f "$stamp" || "$(cat "$stamp")" != "$want" || ! -d "$WHEELHOUSE" ]]; then
    say "fetching the wheels of tests/python/requirements.txt into .venv/wheelhouse"
    rm -rf "$WHEELHOUSE"
    "$VENV/bin/python" -m pip wheel --quiet --disable-pip-version-check -w "$WHEELHOUSE" \
        -r "$REQUIREMENTS"
    say "installing them into .venv"
    "$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-index \
        --find-links "$WHEELHOUSE" -r "$REQUIREMENTS"
    echo "$want" >"$stamp"
fi

# ---- fmi-sim, the second FMI master of tests/python/test_other_masters.py --------------------
# Pinned; cargo skips the install when this version is there. Built unoptimised (--debug): it
# pulls arrow, and a debug build is 175 s of CPU instead of 550 s, with the same output to the
# byte (2000 steps take 0.2 s). With it required, those tests fail instead of skipping.
say "cargo install fmi-sim 0.7.0 (skipped when installed)"
cargo install fmi-sim --version 0.7.0 --locked --debug --quiet
export FLEXIBLE_LINK_PIEZO_REQUIRE_FMI_SIM=1

# ---- the tests -------------------------------------------------------------------------------
# In the release profile: the tests then run the optimised code that ships, and the test build
# shares every dependency with the release builds that the packing tests, `cargo fmu build` and
# the memory check need (a dev-profile test build compiled them all a second time).
say "cargo test --workspace --release"
cargo test --workspace --release

say "cargo fmu build"
cargo fmu build

# The package as its users get it: the wheel with the FMUs just packed, installed into .venv
# (its dependencies are there already), and the fresh-venv test of tests/python/test_wheel.py
# required rather than skipped.
say "scripts/wheel.sh"
WHEEL_PYTHON="$VENV/bin/python" bash scripts/wheel.sh
"$VENV/bin/python" -m pip install --quiet --disable-pip-version-check --no-deps --force-reinstall \
    "${CARGO_TARGET_DIR:-target}"/wheels/flexlink_piezo-*.whl
export FLEXIBLE_LINK_PIEZO_REQUIRE_WHEEL=1 FLEXIBLE_LINK_PIEZO_WHEELHOUSE="$WHEELHOUSE"

# Leak checks under valgrind of every FMU and RSS over a 1-hour simulated run, reduced (800
# instance cycles per FMU instead of the full run's 10 000: bash scripts/memcheck.sh).
say "scripts/memcheck.sh --quick"
bash scripts/memcheck.sh --quick

say "pytest tests/python"
set +e
"$VENV/bin/python" -m pytest --durations=15 tests/python
status=$?
set -e
if [[ $status -eq 5 ]]; then
    say "pytest collected no test: treated as a failure"
    exit 1
fi
exit $status

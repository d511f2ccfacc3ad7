#!/usr/bin/env bash
# Memory checks of the FMU's FMI layer (examples/memcheck.rs, release build):
#   1. instantiate/initialise/step/free cycles under valgrind: zero definite (and indirect,
#      possible) leaks and no memory errors;
#   2. get/set/serialize/deserialize FMU-state round trips under valgrind, likewise;
#   3. a long simulated run at 1 ms steps, natively, printing RSS (/proc/self/statm) every
#      simulated 5 minutes; it fails if RSS grows by more than 1 MiB after the first sample.
#
#   bash scripts/memcheck.sh            full: 10 000 cycles of Model II, 10 000 round trips,
#                                       1 hour simulated (3.6 M steps); ~3 min (134 s + 6 s
#                                       under valgrind, 25 s run) on an idle 2-core machine
#   bash scripts/memcheck.sh --quick    CI: the same but the cycles use Model I (12 DOFs
#                                       instead of 44: 22 s under valgrind); ~1 min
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
    cycles=10000 cycle_model=1 trips=10000 seconds=3600
else
    cycles=10000 cycle_model=2 trips=10000 seconds=3600
fi

# --workspace: the features `cargo test --workspace --release` resolved, so the example reuses
# that build instead of recompiling the crates whose features a root-only build differs in.
cargo build --release --quiet --workspace --example memcheck
bin=target/release/examples/memcheck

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

leakcheck cycles "$cycles" "$cycle_model"
leakcheck states "$trips" 2
start=$SECONDS
"$bin" longrun "$seconds"
say "long run: $((SECONDS - start)) s wall"

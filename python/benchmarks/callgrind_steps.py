"""Where a libcosim step of FlexibleLinkSystem.ssp goes, in instructions: counted by valgrind's
callgrind, which this machine's load cannot spoil as it spoils a clock.

    PYTHONPATH=python python python/benchmarks/callgrind_steps.py [--ssp PATH] [--steps 2000]
        [--from 200] [--observer] [--do-nothing] [--top 30]

Runs the system twice under callgrind, for `--from` and for `--from` + `--steps` steps of 1 ms
(libcosim's log level at error), and prints the difference over `--steps`: instructions per
step, per shared object (each FMU's library, libcosim, the C and C++ runtimes, Python) and per
function, self and inclusive, so that start-up and the first steps cancel out. With the
default `--from` 200 the 2000 steps span the end of the move (0.3 s) and the steady state.
`--observer` adds libcosim's last-value observer (every variable of every component read
after each step); `--do-nothing` runs the FMUs' do-nothing twins (`do_nothing.py`) instead.
Needs valgrind; takes a minute or two.
"""

from __future__ import annotations

import argparse
import collections
import re
import subprocess
import sys
import tempfile
from pathlib import Path

# The callgrind file's name lines: `fn=(id) name` defines an id, `fn=(id)` reuses it.
NAME_LINE = re.compile(r"^(ob|cob|fl|fi|fe|cfi|cfl|fn|cfn)=(?:\((\d+)\))? ?(.*)$")
KIND = {"ob": "ob", "cob": "ob", "fn": "fn", "cfn": "fn"}


def drive(ssp: str, steps: int, observer: bool) -> None:
    """What runs under callgrind: `steps` steps after the first."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.ERROR)
    execution = CosimExecution.from_ssp_file(ssp)
    if observer:
        last = CosimObserver.create_last_value()
        execution.add_observer(last)
    execution.step(1)
    if steps:
        execution.step(steps)


def parse(path: Path) -> tuple[collections.Counter, collections.Counter]:
    """Self instructions and instructions of the calls made, per (object, function)."""
    names: dict[tuple[str, str], str] = {}
    own, calls = collections.Counter(), collections.Counter()
    ob = fn = None
    in_call = False
    for line in path.open(errors="replace"):
        m = NAME_LINE.match(line.rstrip("\n"))
        if m:
            key, ident, name = m.groups()
            kind = KIND.get(key)
            if kind is None:
                continue
            if ident is not None and name:
                names[(kind, ident)] = name
            value = names.get((kind, ident), name) if ident is not None else name
            if key == "ob":
                ob = value
            elif key == "fn":
                fn = value
            continue
        if line.startswith("calls="):
            in_call = True
            continue
        parts = line.split()
        if len(parts) >= 2 and (line[0].isdigit() or line[0] in "+-*"):
            cost = int(parts[1])
            if in_call:
                calls[(ob, fn)] += cost
                in_call = False
            else:
                own[(ob, fn)] += cost
    return own, calls


def short(ob: str | None) -> str:
    """A shared object's file name (an FMU's library is unpacked under a random directory)."""
    return (ob or "?").rsplit("/", 1)[-1]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ssp", default=str(Path(__file__).resolve().parents[2] / "target" / "fmu"
                                         / "FlexibleLinkSystem.ssp"))
    ap.add_argument("--steps", type=int, default=2000, help="steps counted")
    ap.add_argument("--from", dest="start", type=int, default=200, help="steps not counted")
    ap.add_argument("--observer", action="store_true", help="libcosim's last-value observer")
    ap.add_argument("--do-nothing", action="store_true", help="the FMUs' do-nothing twins")
    ap.add_argument("--top", type=int, default=30, help="functions listed")
    ap.add_argument("--drive", nargs=2, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.drive:
        return drive(args.drive[0], int(args.drive[1]), args.observer)
    with tempfile.TemporaryDirectory() as tmp:
        ssp = args.ssp
        if args.do_nothing:
            from do_nothing import twin_ssp

            ssp = str(twin_ssp(Path(ssp), Path(tmp) / "twin.ssp"))
        counted = []
        for n in (args.start, args.start + args.steps):
            out = Path(tmp) / f"callgrind.{n}"
            cmd = ["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", sys.executable,
                   __file__, "--drive", ssp, str(n)] + (["--observer"] if args.observer else [])
            subprocess.run(cmd, check=True, capture_output=True)
            counted.append(parse(out))
    (own0, calls0), (own1, calls1) = counted
    keys = set(own0) | set(own1) | set(calls0) | set(calls1)
    own = {k: (own1[k] - own0[k]) / args.steps for k in keys}
    incl = {k: own[k] + (calls1[k] - calls0[k]) / args.steps for k in keys}
    by_object = collections.Counter()
    for (ob, _), x in own.items():
        by_object[short(ob)] += x
    print(f"{ssp}: {args.steps} steps after {args.start}"
          f"{', last-value observer' if args.observer else ''}")
    print(f"{sum(own.values()):10.0f} instructions per step, of which:")
    for ob, x in by_object.most_common():
        if abs(x) >= 10:
            print(f"{x:10.0f}  {ob}")
    print(f"\nfunctions, instructions per step: self, inclusive (a callee in another object "
          f"counts in its caller's inclusive figure; recursion counts twice)")
    for k in sorted(keys, key=lambda k: -own[k])[: args.top]:
        print(f"{own[k]:10.0f} {incl[k]:10.0f}  {short(k[0])[:26]:26} {k[1][:100]}")


if __name__ == "__main__":
    main()

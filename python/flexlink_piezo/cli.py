"""The command line: `python -m flexlink_piezo sweep …`, a sweep, its Parquet table and a plot;
`python -m flexlink_piezo info`, the package's version and the FMUs it bundles.

    python -m flexlink_piezo sweep --param piezo_constant=1e-3:5e-3:9 --param Kp=0:3000:31 \\
        --out sweep.parquet [--scheduler tcp://host:8786] [--metric peak_abs_strain]

A --param is NAME=START:STOP:COUNT (COUNT points from START to STOP, both included),
NAME=V1,V2,… or NAME=VALUE. The plot (a heat map for two swept parameters, a line for one) of
the --metric is written beside the table as <out stem>_<metric>.png.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from .metrics import METRICS
from .moves import PROFILES
from .scenario import Scenario


def parse_param(text: str) -> tuple[str, list[float]]:
    """NAME=START:STOP:COUNT, NAME=V1,V2,… or NAME=VALUE → (NAME, values)."""
    name, sep, spec = text.partition("=")
    name = name.strip()
    if not sep or not name or not spec:
        raise argparse.ArgumentTypeError(f"--param {text!r}: expected NAME=START:STOP:COUNT")
    try:
        if ":" in spec:
            start, stop, count = spec.split(":")
            n = int(count)
            if n < 1:
                raise ValueError("COUNT must be at least 1")
            values = np.linspace(float(start), float(stop), n).tolist()
        else:
            values = [float(v) for v in spec.split(",")]
    except ValueError as e:
        raise argparse.ArgumentTypeError(f"--param {text!r}: {e}") from None
    return name, values


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of `python -m flexlink_piezo`."""
    parser = argparse.ArgumentParser(prog="python -m flexlink_piezo", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("info", help="the package's version, its bundled FMUs (GUIDs, FMI versions) "
                                "and where they are")
    s = sub.add_parser("sweep", help="run a grid of experiments and plot one metric")
    s.add_argument("--param", action="append", type=parse_param, required=True,
                   metavar="NAME=START:STOP:COUNT",
                   help="a swept FMU parameter or one of Kp, strain_reference, move_angle, "
                        "move_duration, stop_time (repeat for a grid)")
    s.add_argument("--out", required=True, type=Path, help="the Parquet file to write")
    s.add_argument("--scheduler", help="a dask scheduler address (default: a pool of one "
                                        "process per core on this machine, no scheduler)")
    s.add_argument("--metric", default="peak_abs_strain", choices=METRICS,
                   help="the metric to plot (every metric is in the table)")
    s.add_argument("--fmu", type=Path, help="the plant FMU (default $FLEXIBLE_LINK_PIEZO_FMU, else "
                                            "the package's bundled one, else "
                                            "target/fmu/FlexibleLinkPiezo.fmu)")
    s.add_argument("--ship-fmu", action="store_true",
                   help="upload the FMU to every worker instead of reading it at the same path")
    defaults = Scenario()
    s.add_argument("--stop-time", type=float, default=defaults.stop_time, help="run length [s]")
    s.add_argument("--step", type=float, default=defaults.step, help="communication step [s]")
    s.add_argument("--profile", choices=sorted(PROFILES), default=defaults.move_profile)
    s.add_argument("--move-angle", type=float, default=defaults.move_angle, help="[rad]")
    s.add_argument("--move-duration", type=float, default=defaults.move_duration, help="[s]")
    s.add_argument("--kp", type=float, default=None,
                   help="P gain for every point [N·m per unit strain] (default: open loop "
                        "unless Kp is swept)")
    s.add_argument("--chunk-size", type=int, default=None, help="points per task")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    return parser


def main(argv: list[str] | None = None) -> int:
    """Runs the command line; returns the exit status."""
    args = build_parser().parse_args(argv)
    if args.command == "info":
        from .info import report

        print(report())
        return 0
    from .plot import plot_sweep
    from .sweep import sweep

    grid = {}
    for name, values in args.param:
        if name in grid:
            print(f"error: --param {name} given twice", file=sys.stderr)
            return 2
        grid[name] = values
    scenario = Scenario(
        stop_time=args.stop_time,
        step=args.step,
        move_profile=args.profile,
        move_angle=args.move_angle,
        move_duration=args.move_duration,
        Kp=args.kp,
    )
    try:
        table = sweep(grid, client=args.scheduler, fmu=args.fmu, scenario=scenario, out=args.out,
                      chunk_size=args.chunk_size, ship_fmu=args.ship_fmu,
                      progress=not args.no_progress)
    except (ValueError, FileNotFoundError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    swept = [name for name, values in grid.items() if len(values) > 1]
    failed = int((table["error"] != "").sum())
    print(f"{len(table)} runs, {failed} failed: {args.out}")
    if 1 <= len(swept) <= 2:
        picture = args.out.with_name(f"{args.out.stem}_{args.metric}.png")
        plot_sweep(table, swept, args.metric, picture)
        print(f"plot: {picture}")
    else:
        print(f"no plot: {len(swept)} parameters vary (a plot shows one or two)")
    finite = table[args.metric][np.isfinite(table[args.metric])]
    if len(finite):
        best = table.loc[finite.idxmin()]
        where = ", ".join(f"{n} = {best[n]:.6g}" for n in grid)
        print(f"lowest {args.metric}: {best[args.metric]:.6g} at {where}")
    return 0 if failed < len(table) else 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())

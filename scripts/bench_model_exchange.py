#!/usr/bin/env python3
"""The plant in Model Exchange under fmpy's CVode against its Co-Simulation, timed in one run.

    python scripts/bench_model_exchange.py                      the default me_modes
    python scripts/bench_model_exchange.py --modes default all  each me_modes value given

Run by hand (never from a test: wall time on a shared machine is no pass/fail criterion), with
fmpy installed and target/fmu/FlexibleLinkPiezo.fmu packed (`cargo fmu build`).

The case is the showcase move (bang-bang 90° in 0.3 s, Table I, no control) followed for 30 s,
sampled every 1 ms: in Model Exchange `simulate_fmu(fmi_type="ModelExchange", solver="CVode")`
with θ̈ as an input whose corners are input events (two rows at each), in Co-Simulation
`simulate_fmu(fmi_type="CoSimulation")` stepping the FMU's exact propagator at 1 ms with the same
input. Every configuration runs `--repeats` times, interleaved (one run of each, then the next
round) so that a change of the machine's load falls on all alike; the table gives the median
wall time, and, from one further run with fmpy's FMI call logger, the fmi2GetDerivatives calls
per simulated second (CVode's right-hand sides, the finite-difference Jacobians' included) and
the gauge strain's largest gap to Co-Simulation over its peak.

A `--modes` value is set as the plant's me_modes start value, except "default", which sets
none, and "all", which sets the largest me_modes the description declares (every mode of the
default mesh).
"""

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import fmpy
import numpy as np

REPO = Path(__file__).resolve().parents[1]
ANGLE, DURATION = np.pi / 2, 0.3  # the showcase move (systems/FlexibleLinkSystem.toml)
STEP = 1e-3  # s: the Co-Simulation step and both interfaces' output interval


def showcase_input(stop):
    """θ̈ of the bang-bang move, ±4Θ/T², as an fmpy input table whose corners are events."""
    a = 4 * ANGLE / DURATION**2
    half = DURATION / 2
    rows = [(0.0, a), (half, a), (half, -a), (DURATION, -a), (DURATION, 0.0), (stop, 0.0)]
    return np.array(rows, dtype=[("time", float), ("motor_acceleration", float)])


def configurations(fmu, modes, stop, tolerance):
    """(label, keyword arguments of simulate_fmu) of every case, Co-Simulation first."""
    common = dict(filename=str(fmu), stop_time=stop, output_interval=STEP,
                  input=showcase_input(stop), output=["strain"])
    cases = [("Co-Simulation, 1 ms steps", dict(common, fmi_type="CoSimulation"))]
    me_modes = {v.name: v for v in fmpy.read_model_description(str(fmu)).modelVariables}["me_modes"]
    for mode in modes:
        if mode == "default":
            start, shown = {}, f"{me_modes.start} (default)"
        elif mode == "all":
            start, shown = {"me_modes": int(me_modes.max)}, f"{me_modes.max} (all)"
        else:
            start, shown = {"me_modes": int(mode)}, mode
        label = f"Model Exchange, CVode {tolerance:g}, me_modes = {shown}"
        cases.append((label, dict(common, fmi_type="ModelExchange", solver="CVode",
                                  relative_tolerance=tolerance, record_events=False,
                                  start_values=start)))
    return cases


def counted(kw, function):
    """One run with fmpy's call logger: the result and how often `function` was called."""
    calls = [0]

    def log(message):
        if message.startswith(function + "("):
            calls[0] += 1

    return fmpy.simulate_fmu(**kw, fmi_call_logger=log), calls[0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", type=Path,
                        default=REPO / "target" / "fmu" / "FlexibleLinkPiezo.fmu")
    parser.add_argument("--modes", nargs="+", default=["default"],
                        help='me_modes values to run ("default": the FMU\'s own; "all")')
    parser.add_argument("--stop", type=float, default=30.0, help="simulated seconds")
    parser.add_argument("--tolerance", type=float, default=1e-9, help="CVode's relative tolerance")
    parser.add_argument("--repeats", type=int, default=5, help="timed runs of each case (>= 5)")
    args = parser.parse_args()
    if args.repeats < 5:
        parser.error("--repeats: a median needs at least 5 runs here")
    if not args.fmu.is_file():
        sys.exit(f"{args.fmu} is missing: run `cargo fmu build` first")

    cases = configurations(args.fmu, args.modes, args.stop, args.tolerance)
    load_before = os.getloadavg()[0]
    times = {label: [] for label, _ in cases}
    for _ in range(args.repeats):
        for label, kw in cases:
            t0 = time.perf_counter()
            fmpy.simulate_fmu(**kw)
            times[label].append(time.perf_counter() - t0)
    load_after = os.getloadavg()[0]

    reference, steps = counted(cases[0][1], "fmi2DoStep")
    peak = np.max(np.abs(reference["strain"]))
    rows = [(cases[0][0], statistics.median(times[cases[0][0]]), f"{steps / args.stop:.0f}",
             "")]
    for label, kw in cases[1:]:
        result, rhs = counted(kw, "fmi2GetDerivatives")
        assert len(result) == len(reference), label
        gap = np.max(np.abs(result["strain"] - reference["strain"])) / peak
        rows.append((label, statistics.median(times[label]), f"{rhs / args.stop:.0f}",
                     f"{gap:.2e}"))

    print(f"{args.stop:g} s of the showcase move, outputs every {STEP * 1e3:g} ms, "
          f"median of {args.repeats} runs; 1-minute load {load_before:.1f} before, "
          f"{load_after:.1f} after, on {os.cpu_count()} cores")
    cs_time = rows[0][1]
    print("| run | wall time | vs Co-Simulation | calls per simulated s (fmi2GetDerivatives; "
          "Co-Simulation: fmi2DoStep) | max abs strain gap / peak |")
    print("|---|---|---|---|---|")
    for label, wall, rate, gap in rows:
        print(f"| {label} | {wall:.3f} s | {wall / cs_time:.2f}x | {rate} | {gap} |")


if __name__ == "__main__":
    main()

"""Where libcosim's time goes in the three-FMU system: prints µs per 1 ms step.

Runs, each `--repeats` times (median reported), 10 s at 1 ms steps of:

- `system`: target/fmu/FlexibleLinkSystem.ssp as `cargo fmu build` wrote it (motion profile,
  plant, controller, three connections);
- `empty`: an execution with no component, the engine's own cost per step;
- `motion`, `plant`, `controller`: each of the system's FMUs alone in an execution, at the
  system's own parameter values where they matter (the plant is driven by the motion profile's
  move through `motor_acceleration` only in `system`; alone it runs at rest, its steady step);
- `motion+plant`: the profile and the plant with the θ̈ connection, no controller;
- `plant+controller`: the feedback loop alone (strain → controller → voltage → plant), the
  hub at rest;
- `unconnected`: all three FMUs at the system's values, no connection (the plant at rest);
- `do-nothing`: the system with each FMU replaced by its do-nothing twin (`do_nothing.py`:
  the same modelDescription.xml, variables and connections, a C binary that copies values and
  computes nothing), the floor of what libcosim itself costs for this system;
- `before` (with `--before DIR`): the system as packed in DIR, e.g. a copy of target/fmu taken
  before a change, timed in the same run;
- `… +observer`: the same with libcosim's last-value observer, which reads every variable of
  every component after each step (as a user watching values does; 184 of the plant's).

The difference between `system` and the sum of the parts is what the connections and the
engine's per-component bookkeeping cost; `system` over `do-nothing` is what the FMUs' own code
costs. Figures are wall-clock on whatever machine runs this, with its load average printed
beside them: a measurement, not a test. Where the time goes is better counted than timed: run
`callgrind_steps.py` under valgrind (its docstring says how).

    PYTHONPATH=python /tmp/base/.venv/bin/python python/benchmarks/libcosim_bench.py \
        [--repeats 7] [--before DIR]
"""

from __future__ import annotations

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from do_nothing import twin_ssp

STEP_NS = 1_000_000
STOP_NS = 10_000_000_000
STEPS = STOP_NS // STEP_NS


def fmu_dir() -> Path:
    """target/fmu of the repository this script sits in."""
    return Path(__file__).resolve().parents[2] / "target" / "fmu"


def refs(execution: CosimExecution, index: int) -> dict[str, int]:
    """Variable name → value reference of one component."""
    out = {}
    for v in execution.slave_variables(index):
        name = v.name.decode() if isinstance(v.name, bytes) else v.name
        out[name] = v.reference
    return out


def add(execution: CosimExecution, model: str, name: str) -> int:
    """Adds target/fmu/<model>.fmu as component `name`; its index."""
    return execution.add_local_slave(CosimLocalSlave(str(fmu_dir() / f"{model}.fmu"), name))


def motion_values(execution: CosimExecution, index: int) -> None:
    """The system's bang-bang quarter turn in 0.3 s, θ̈ averaged over each 1 ms step."""
    r = refs(execution, index)
    execution.integer_initial_value(index, r["profile"], 2)
    execution.real_initial_value(index, r["angle"], 1.5707963267948966)
    execution.real_initial_value(index, r["duration"], 0.3)
    execution.real_initial_value(index, r["communication_step"], STEP_NS / 1e9)


def controller_values(execution: CosimExecution, index: int) -> None:
    """The system's PPF (ωf at the plant's first natural frequency, 9.615 Hz at its defaults)."""
    r = refs(execution, index)
    execution.integer_initial_value(index, r["law"], 3)
    for name, value in [
        ("ppf_frequency", 9.615179602437241),
        ("ppf_damping", 0.5),
        ("ppf_gain", 2000.0),
        ("piezo_constant", 1e-3),
        ("sample_period", STEP_NS / 1e9),
    ]:
        execution.real_initial_value(index, r[name], value)


#: The system's SSP archives by case name (without " +observer"): filled by `main`.
SYSTEMS: dict[str, Path] = {}


def build(case: str) -> CosimExecution:
    """The execution of one case, not yet stepped (and its observer, kept alive with it)."""
    name = case.removesuffix(" +observer")
    if name in SYSTEMS:
        execution = CosimExecution.from_ssp_file(str(SYSTEMS[name]))
        if name != case:
            observer = CosimObserver.create_last_value()
            execution.add_observer(observer)
            execution.observer = observer  # the C side keeps a pointer to it
        return execution
    execution = CosimExecution.from_step_size(STEP_NS)
    if case == "empty":
        return execution
    if case in ("motion", "motion+plant", "unconnected"):
        motion = add(execution, "MotionProfile", "motion")
        motion_values(execution, motion)
    if case in ("plant", "motion+plant", "unconnected", "plant+controller"):
        plant = add(execution, "FlexibleLinkPiezo", "plant")
    if case == "motion+plant":
        execution.connect_real_variables(
            motion,
            refs(execution, motion)["motor_acceleration"],
            plant,
            refs(execution, plant)["motor_acceleration"],
        )
    if case in ("controller", "unconnected", "plant+controller"):
        controller = add(execution, "FlexibleLinkController", "controller")
        controller_values(execution, controller)
    if case == "plant+controller":
        p, c = refs(execution, plant), refs(execution, controller)
        execution.connect_real_variables(plant, p["strain"], controller, c["strain"])
        execution.connect_real_variables(
            controller, c["actuator_voltage"], plant, p["actuator_voltage"]
        )
    return execution


def time_case(case: str) -> float:
    """µs per step of 10 s at 1 ms, the first step (initialisation) excluded."""
    execution = build(case)
    execution.step(1)
    start = time.perf_counter()
    execution.step(STEPS - 1)
    elapsed = time.perf_counter() - start
    return elapsed / (STEPS - 1) * 1e6


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--before", type=Path, help="a directory holding an earlier build's "
                        "FlexibleLinkSystem.ssp, timed beside this one")
    args = parser.parse_args()
    scratch = tempfile.TemporaryDirectory()
    SYSTEMS["system"] = fmu_dir() / "FlexibleLinkSystem.ssp"
    SYSTEMS["do-nothing"] = twin_ssp(SYSTEMS["system"], Path(scratch.name) / "twin.ssp")
    if args.before is not None:
        SYSTEMS["before"] = args.before / "FlexibleLinkSystem.ssp"
    # libcosim's default level traces every FMI call to stderr, which would be most of a step.
    log_output_level(CosimLogLevel.ERROR)
    cases = [
        "empty",
        "motion",
        "plant",
        "controller",
        "motion+plant",
        "plant+controller",
        "unconnected",
    ]
    systems = list(SYSTEMS)
    cases += systems + [f"{name} +observer" for name in systems]
    print(f"load average before: {os.getloadavg()}")
    results = {}
    for _ in range(args.repeats):
        # Interleaved, so that a change of the machine's load hits every case alike.
        for case in cases:
            results.setdefault(case, []).append(time_case(case))
    print(f"load average after: {os.getloadavg()}")
    for case in cases:
        xs = results[case]
        print(
            f"{case:>20}: median {statistics.median(xs):7.2f} µs/step "
            f"(min {min(xs):.2f}, max {max(xs):.2f}, {len(xs)} runs)"
        )
    parts = sum(statistics.median(results[c]) for c in ("motion", "plant", "controller"))
    empty = statistics.median(results["empty"])
    system = statistics.median(results["system"])
    print(f"parts alone, summed: {parts:.2f} µs/step; the engine alone {empty:.2f}")
    print(f"system minus parts: {system - parts:.2f} µs/step")
    unconnected = statistics.median(results["unconnected"])
    print(f"system minus unconnected: {system - unconnected:.2f} µs/step (the connections)")
    for suffix in ("", " +observer"):
        floor = statistics.median(results["do-nothing" + suffix])
        for name in systems:
            if name != "do-nothing":
                t = statistics.median(results[name + suffix])
                print(f"{name + suffix} over do-nothing{suffix}: {t / floor:.2f}x")


if __name__ == "__main__":
    main()

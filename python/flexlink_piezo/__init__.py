"""Parameter studies of the FlexibleLinkPiezo FMU with fmpy, serially or on dask.distributed.

* `run`: one closed-loop simulation of the packed plant FMU, as a pandas DataFrame.
* `run_system`: one run of FlexibleLinkSystem.ssp's three FMUs (motion profile, plant,
  controller), with the archive's bindings and overrides by "component.variable".
* `metrics`: peak strain, 2 % settling, residual RMS, voltage and saturation of a run.
* `sweep`: a grid of points on a dask.distributed cluster, results as a DataFrame (and Parquet).

The installed package carries its FMUs and SSP systems (`flexlink_piezo.bundle`, which says in
which order a default file is looked up; `python -m flexlink_piezo info` lists them).
"""

from __future__ import annotations

import os

import pandas as pd

from .bundle import bundled_files, version
from .control import PController
from .metrics import METRICS, metrics
from .moves import BangBangMove, CycloidalMove, TrapezoidalMove, make_move
from .plant import COLUMNS, Plant, PlantInstance, SimulationError, default_fmu
from .protocols import Controller, Move
from .scenario import SCENARIO_KEYS, Scenario
from .sweep import grid_points, run_points, sweep, sweep_serial
from .system import ControllerUnit, MotionUnit, default_ssp, read_system, run_system

#: The package's version: the workspace's (root Cargo.toml), stamped into the wheel.
__version__ = version()

__all__ = [
    "BangBangMove",
    "COLUMNS",
    "Controller",
    "ControllerUnit",
    "CycloidalMove",
    "METRICS",
    "Move",
    "MotionUnit",
    "PController",
    "Plant",
    "PlantInstance",
    "SCENARIO_KEYS",
    "Scenario",
    "SimulationError",
    "TrapezoidalMove",
    "__version__",
    "bundled_files",
    "default_fmu",
    "default_ssp",
    "grid_points",
    "make_move",
    "metrics",
    "read_system",
    "run",
    "run_points",
    "run_system",
    "sweep",
    "sweep_serial",
]


def run(
    fmu: str | os.PathLike[str] | Plant | None = None,
    parameters: dict[str, float | int | bool] | None = None,
    stop_time: float = 5.0,
    step: float = 1e-3,
    move: Move | None = None,
    controller: Controller | float | None = None,
) -> pd.DataFrame:
    """One simulation of the plant FMU from t = 0 to `stop_time`, stepped every `step` seconds.

    `fmu`: a path to FlexibleLinkPiezo.fmu (default `default_fmu()`) or an unpacked `Plant`.
    `parameters`: start values by their modelDescription names. `move`: a `CycloidalMove`,
    `BangBangMove` or any `Move` (an object with `acceleration_over(t0, t1)`); None keeps the
    hub still. `controller`: a `PController` or any `Controller`, a number (a P law's Kp) or
    None for open loop.

    Returns a DataFrame with one row per communication point: time, strain, tip_deflection,
    actuator_voltage (what the driver applied over the step ending there), voltage_request (what
    the controller asked), motor_angle and motor_acceleration (the θ̈ held over that step).
    Raises `SimulationError` with the FMU's message when it refuses a value or a step.
    """
    if isinstance(controller, (int, float)):
        controller = PController(kp=float(controller))
    own = not isinstance(fmu, Plant)
    plant = Plant(fmu) if own else fmu
    try:
        with plant.instance() as inst:
            return inst.simulate(parameters, stop_time, step, move, controller)
    finally:
        if own:
            plant.close()

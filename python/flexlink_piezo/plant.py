"""The plant FMU driven through fmpy: unpacked once, instantiated once, run many times.

`Plant` holds an unpacked FlexibleLinkPiezo.fmu and its description; `Plant.instance()` gives a
`PlantInstance`, one `fmpy.fmi2.FMU2Slave`, whose `simulate` runs one closed-loop experiment and
puts the instance back to its instantiated state (fmi2Reset) so the next run can reuse it. The
stepping loop calls the FMU's C functions with preallocated ctypes arrays: fmpy's convenience
wrappers build new arrays on every call, which costs more than the model's own step.
"""

from __future__ import annotations

import hashlib
import math
import os
import shutil
import tempfile
from ctypes import c_double, c_uint
from pathlib import Path

import fmpy
import numpy as np
import pandas as pd
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2True
from fmpy.model_description import ModelDescription, ScalarVariable

from . import fmilog
from .bundle import FMU_VARIABLE, PLANT_FMU, locate, missing_file_message
from .protocols import Controller, Move

#: The columns of a run's DataFrame, in order.
COLUMNS = [
    "time",
    "strain",
    "tip_deflection",
    "actuator_voltage",
    "voltage_request",
    "motor_angle",
    "motor_acceleration",
]
_FMI_WARNING = 1


class SimulationError(RuntimeError):
    """A run the FMU refused: the failing FMI call and the messages the FMU logged."""


def default_fmu() -> Path:
    """$FLEXIBLE_LINK_PIEZO_FMU, else the FlexibleLinkPiezo.fmu bundled in the package, else
    target/fmu/FlexibleLinkPiezo.fmu under the working directory (`flexlink_piezo.bundle`)."""
    return locate(PLANT_FMU, FMU_VARIABLE)[0]


class Plant:
    """An unpacked FlexibleLinkPiezo.fmu: its description, value references and start types."""

    def __init__(self, fmu: str | os.PathLike[str] | None = None) -> None:
        path, origin = (Path(fmu), None) if fmu is not None else locate(PLANT_FMU, FMU_VARIABLE)
        if not path.is_file():
            raise FileNotFoundError(missing_file_message(path, origin))
        self.path = path.resolve()
        self.md = fmpy.read_model_description(str(self.path))
        if self.md.coSimulation is None:
            raise ValueError(f"{self.path} is not a Co-Simulation FMU")
        self.variables = {v.name: v for v in self.md.modelVariables}
        self._dir = tempfile.mkdtemp(prefix="flexlink_piezo_")
        self.unzipdir = fmpy.extract(str(self.path), unzipdir=self._dir)

    def close(self) -> None:
        """Deletes the unpacked files."""
        shutil.rmtree(self._dir, ignore_errors=True)

    def check_parameter(self, name: str) -> None:
        """Raises ValueError unless `name` is a parameter of the description."""
        check_parameter(self.md, name)

    def instance(self, name: str = "flexlink_piezo") -> PlantInstance:
        """A new instance of the FMU (free it with `close`, or use it as a context manager)."""
        return PlantInstance(self, name)


def check_parameter(md: ModelDescription, name: str) -> None:
    """Raises ValueError unless `name` is a parameter of the model description `md`."""
    names = [v.name for v in md.modelVariables if v.causality == "parameter"]
    if name not in names:
        raise ValueError(
            f"{name!r} is not a parameter of {md.modelName} (its parameters: {', '.join(names)})"
        )


def file_digest(path: str | os.PathLike[str]) -> str:
    """SHA-256 of a file: tells workers whether the FMU they unpacked is the one asked for."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def set_value(fmu: FMU2Slave, variable: ScalarVariable, value: float | int | bool) -> None:
    """Sets `value` on an fmpy FMU2Slave instance through the setter of `variable`'s type
    (an fmpy ModelVariable); a Boolean or Integer that the value does not fit is refused
    here, naming the variable, rather than silently truncated."""
    ref = [variable.valueReference]
    if variable.type == "Boolean":
        if isinstance(value, float) and not value.is_integer():
            raise ValueError(f"{variable.name} is Boolean, got {value!r}")
        fmu.setBoolean(ref, [bool(value)])
    elif variable.type == "Integer":
        if float(value) != int(value):
            raise ValueError(f"{variable.name} is an Integer, got {value!r}")
        fmu.setInteger(ref, [int(value)])
    else:
        fmu.setReal(ref, [float(value)])


class PlantInstance:
    """One FMU2Slave of a `Plant`, reusable across runs."""

    def __init__(self, plant: Plant, name: str) -> None:
        self.plant = plant
        self.messages: list[tuple[int, str, str]] = []

        def log(_env, _instance, status, category, message):
            text = lambda b: b.decode("utf-8", "replace") if b else ""  # noqa: E731
            self.messages.append((status, text(category), text(message)))

        # Kept on the instance: the C side uses them until fmi2FreeInstance. Through fmilog,
        # not a proxy of its own: fmpy's proxy is process-wide (see fmilog).
        self._callbacks = fmilog.callbacks(log)
        md = plant.md
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=plant.unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        try:
            self.fmu.instantiate(callbacks=self._callbacks, loggingOn=False)
        except Exception:
            self.fmu.freeLibrary()
            raise
        self._open = True
        self._used = False
        vr = {n: v.valueReference for n, v in plant.variables.items()}
        self._in_vr = (c_uint * 2)(vr["motor_acceleration"], vr["actuator_voltage"])
        self._out_vr = (c_uint * 3)(vr["strain"], vr["tip_deflection"], vr["motor_angle"])
        self._vr = vr

    def __enter__(self) -> PlantInstance:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """fmi2FreeInstance and unload the library (idempotent)."""
        if self._open:
            self._open = False
            self.fmu.freeInstance()

    def _error(self, what: str, exc: Exception | None = None) -> SimulationError:
        logged = "; ".join(m for s, _, m in self.messages if s > _FMI_WARNING)
        detail = logged or (str(exc) if exc else "no message logged")
        return SimulationError(f"{what}: {detail}")

    def _set(self, name: str, value) -> None:
        set_value(self.fmu, self.plant.variables[name], value)

    def get_real(self, name: str) -> float:
        """A Real variable's current value."""
        return self.fmu.getReal([self._vr[name]])[0]

    def simulate(
        self,
        parameters: dict[str, float | int | bool] | None = None,
        stop_time: float = 5.0,
        step: float = 1e-3,
        move: Move | None = None,
        controller: Controller | None = None,
    ) -> pd.DataFrame:
        """One run from t = 0 to `stop_time` in steps of `step` (see `flexlink_piezo.run`)."""
        if not (math.isfinite(step) and step > 0):
            raise ValueError(f"step must be a positive number of seconds, got {step!r}")
        if not (math.isfinite(stop_time) and stop_time > 0):
            raise ValueError(f"stop_time must be a positive number of seconds, got {stop_time!r}")
        parameters = dict(parameters or {})
        for name in parameters:
            self.plant.check_parameter(name)
        steps = math.ceil(stop_time / step - 1e-9)
        f = self.fmu
        if self._used:
            self._reset()
        self._used = True
        self.messages.clear()
        try:
            # The stop time half a step past the last point, so rounding never refuses a step.
            f.setupExperiment(startTime=0.0, stopTime=(steps + 0.5) * step)
            f.enterInitializationMode()
            for name, value in parameters.items():
                self._set(name, value)
            f.exitInitializationMode()
        except FMICallException as e:
            raise self._error(f"initialisation with {parameters}", e) from None
        d1 = self.get_real("piezo_constant")
        v_min, v_max = self.get_real("voltage_min"), self.get_real("voltage_max")
        if controller is not None:
            controller.start(d1)
        if move is None:
            accelerations = [0.0] * steps
        elif hasattr(move, "held_accelerations"):
            accelerations = move.held_accelerations(step, steps).tolist()
        else:
            accelerations = [move.acceleration_over(k * step, (k + 1) * step) for k in range(steps)]
        values = (c_double * 3)()
        inputs = (c_double * 2)()
        fn = f._functions
        set_real, do_step, get_real = fn["fmi2SetReal"], fn["fmi2DoStep"], fn["fmi2GetReal"]
        c = f.component
        if get_real(c, self._out_vr, 3, values) > _FMI_WARNING:
            raise self._error("fmi2GetReal at t = 0")
        # Columns as lists, appended per step: cheaper than writing rows of a numpy array.
        strains, tips, angles = [values[0]], [values[1]], [values[2]]
        volts, requests = [0.0], [0.0]
        strain = values[0]
        for k in range(steps):
            t = k * step  # never accumulated
            acc = accelerations[k]
            request = controller.request(t, strain) if controller is not None else 0.0
            volt = v_min if request < v_min else v_max if request > v_max else request
            inputs[0], inputs[1] = acc, volt
            if set_real(c, self._in_vr, 2, inputs) > _FMI_WARNING:
                raise self._error(f"fmi2SetReal at t = {t:.6g} s (θ̈ = {acc!r}, E = {volt!r})")
            if do_step(c, t, step, fmi2True) > _FMI_WARNING:
                raise self._error(f"fmi2DoStep at t = {t:.6g} s")
            if get_real(c, self._out_vr, 3, values) > _FMI_WARNING:
                raise self._error(f"fmi2GetReal at t = {(k + 1) * step:.6g} s")
            strain = values[0]
            strains.append(strain)
            tips.append(values[1])
            angles.append(values[2])
            volts.append(volt)
            requests.append(request)
        columns = {
            "time": np.arange(steps + 1) * step,
            "strain": strains,
            "tip_deflection": tips,
            "actuator_voltage": volts,
            "voltage_request": requests,
            "motor_angle": angles,
            "motor_acceleration": [0.0] + list(accelerations),
        }
        f.terminate()
        return pd.DataFrame(columns, columns=COLUMNS)

    def _reset(self) -> None:
        # After a normal run the instance is terminated, after a refused one in fmi2Error:
        # FMI 2.0 allows fmi2Reset from both, back to the instantiated state.
        try:
            self.fmu.reset()
        except FMICallException as e:
            raise self._error("fmi2Reset", e) from None

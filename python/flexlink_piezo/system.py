"""The three-FMU system — motion profile, plant, controller — stepped in-process with fmpy.

`FlexibleLinkSystem.ssp` (written by `cargo fmu build`) holds the three FMUs under resources/
and the showcase's parameter bindings. `run_system` unpacks it, applies those bindings and any
overrides, and closes the loop through the plant's own stepping loop (`flexlink_piezo.plant`):
`MotionUnit` stands in for a move and `ControllerUnit` for a controller, each an FMU2Slave of
the packed unit.

The order of calls is the sampled loop with no added delay: at each communication point t the
controller gets the plant's strain at t and its actuator_voltage (a direct feedthrough) drives
the plant over [t, t + h]. libcosim, which exchanges outputs only after every unit has
stepped, adds one step of delay to that loop; both are stable for the showcase tuning.
"""

from __future__ import annotations

import math
import os
import shutil
import tempfile
import zipfile
from pathlib import Path
from typing import Any

import fmpy
import pandas as pd
from fmpy.fmi2 import FMU2Slave
from lxml import etree

from .bundle import SSP_VARIABLE, SYSTEM_SSP, locate, missing_file_message
from .plant import Plant, check_parameter, set_value

#: The component names of the archive's SystemStructure.ssd.
COMPONENTS = ("motion", "plant", "controller")

_NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
_SSV_TYPES = {"Real": float, "Integer": int, "Boolean": lambda text: text == "true"}


def default_ssp() -> Path:
    """$FLEXIBLE_LINK_SYSTEM_SSP, else the FlexibleLinkSystem.ssp bundled in the package, else
    target/fmu/FlexibleLinkSystem.ssp under the working directory (`flexlink_piezo.bundle`)."""
    return locate(SYSTEM_SSP, SSP_VARIABLE)[0]


def read_system(ssp: str | os.PathLike[str]) -> dict[str, Any]:
    """What `run_system` needs of an archive's SystemStructure.ssd.

    Returns {"sources": {component: FMU path inside the archive}, "parameters": {component:
    {name: value}} of the inline parameter bindings, "step": the fixed step [s] or None,
    "stop_time": the DefaultExperiment's stop time [s] or None}. fmpy's SSD reader keeps no
    binding values, so the XML is read here.
    """
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    sources, parameters = {}, {}
    for comp in root.iterfind(".//ssd:Component", _NS):
        name = comp.get("name")
        sources[name] = comp.get("source")
        values = {}
        for p in comp.iterfind(".//ssv:Parameter", _NS):
            (typed,) = list(p)
            kind = etree.QName(typed).localname
            values[p.get("name")] = _SSV_TYPES[kind](typed.get("value"))
        parameters[name] = values
    missing = [c for c in COMPONENTS if c not in sources]
    if missing:
        raise ValueError(f"{ssp} has no component {', '.join(missing)} (it has {list(sources)})")
    experiment = root.find("ssd:DefaultExperiment", _NS)
    stop = experiment.get("stopTime") if experiment is not None else None
    step = None
    for element in root.iter():
        if etree.QName(element).localname == "FixedStepAlgorithm":
            step = float(element.get("baseStepSize"))
    return {
        "sources": sources,
        "parameters": parameters,
        "step": step,
        "stop_time": float(stop) if stop is not None else None,
    }


class Unit:
    """One packed FMU beside the plant: unpacked, instantiated, initialised with parameters."""

    def __init__(self, path: str | os.PathLike[str], name: str, parameters: dict[str, Any]) -> None:
        self.path = Path(path)
        self.md = fmpy.read_model_description(str(self.path))
        self.variables = {v.name: v for v in self.md.modelVariables}
        for key in parameters:
            check_parameter(self.md, key)
        self.parameters = dict(parameters)
        self.name = name
        self._dir = tempfile.mkdtemp(prefix=f"flexlink_{name}_")
        unzipdir = fmpy.extract(str(self.path), unzipdir=self._dir)
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzipdir,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=name)
        self.fmu.instantiate(loggingOn=False)

    def vr(self, name: str) -> int:
        return self.variables[name].valueReference

    def initialise(self, extra: dict[str, Any] | None = None) -> None:
        """fmi2SetupExperiment, the parameters (and `extra`, unless set), initialisation."""
        f = self.fmu
        f.setupExperiment(startTime=0.0)
        f.enterInitializationMode()
        values = {**(extra or {}), **self.parameters}
        for key, value in values.items():
            set_value(f, self.variables[key], value)
        f.exitInitializationMode()
        self._initialised = True

    _initialised = False

    def close(self) -> None:
        """Terminates the instance if it was initialised, frees it, deletes the unpacked files."""
        # fmi2Terminate is not allowed before initialisation (a unit made before another
        # refused its parameters): the FMU would refuse it with an error message.
        if self._initialised:
            try:
                self.fmu.terminate()
            except Exception:  # noqa: BLE001 - an instance in fmi2Error cannot terminate
                pass
        self.fmu.freeInstance()
        shutil.rmtree(self._dir, ignore_errors=True)


class Stepped(Unit):
    """A unit that follows the plant's communication points t_k = k·h: it steps from the
    previous point with the fixed step h (the first interval's length, as a fixed-step
    master passes it; t + h, not the next t, is where its time ends), so its calls are those
    a fixed-step master makes."""

    _t = None

    def advance_to(self, t: float) -> None:
        if self._t is None:
            self._t, self._h = 0.0, None
        if t <= self._t:
            return
        if self._h is None:
            self._h = t - self._t
        if not math.isclose(t - self._t, self._h, rel_tol=1e-9):
            raise ValueError(
                f"{self.name}: communication points must be evenly spaced: {self._t!r} to "
                f"{t!r} after steps of {self._h!r} s"
            )
        self.fmu.doStep(self._t, self._h)
        self._t = t


class ControllerUnit(Stepped):
    """FlexibleLinkController.fmu as a controller of `PlantInstance.simulate`.

    `start(d1)` initialises it with the plant's piezo_constant (unless the parameters give
    one); `request(t, strain)` first steps it from the previous point to t (its input held at
    the previous strain, as a sampled controller sees it), then sets the new strain and reads
    the voltage it asks for over [t, t + h].
    """

    def start(self, piezo_constant: float) -> None:
        self.initialise({"piezo_constant": piezo_constant})
        self._strain, self._voltage = self.vr("strain"), self.vr("actuator_voltage")

    def request(self, t: float, strain: float) -> float:
        self.advance_to(t)
        self.fmu.setReal([self._strain], [strain])
        return self.fmu.getReal([self._voltage])[0]


class MotionUnit(Stepped):
    """MotionProfile.fmu as a move of `PlantInstance.simulate`: `acceleration_over(t0, t1)` is
    its motor_acceleration at t0, the mean over [t0, t0 + communication_step], stepped to t0
    first. Calls must come in time order, one per communication step."""

    def acceleration_over(self, t0: float, t1: float) -> float:
        if self._t is None:
            self.initialise({"communication_step": t1 - t0})
            self._acceleration = self.vr("motor_acceleration")
        self.advance_to(t0)
        return self.fmu.getReal([self._acceleration])[0]


def split_parameters(parameters: dict[str, Any] | None) -> dict[str, dict[str, Any]]:
    """{"component.name": value} as {component: {name: value}}, refusing unknown components."""
    out = {c: {} for c in COMPONENTS}
    for key, value in (parameters or {}).items():
        component, dot, name = key.partition(".")
        if not dot or component not in out:
            raise ValueError(
                f"{key!r}: system parameters are named component.variable with a component "
                f"among {', '.join(COMPONENTS)}"
            )
        out[component][name] = value
    return out


def run_system(ssp: str | os.PathLike[str] | None = None,
               parameters: dict[str, float | int | bool] | None = None,
               stop_time: float | None = None, step: float | None = None) -> pd.DataFrame:
    """One run of the SSP system's three FMUs in-process; a DataFrame like `run`'s.

    `ssp`: FlexibleLinkSystem.ssp (default `default_ssp()`). `parameters`: overrides of the
    archive's bindings, named "component.variable" (e.g. "controller.ppf_gain",
    "motion.duration", "plant.link_area_moment"). `stop_time` and `step` default to the
    archive's DefaultExperiment and fixed step. The `voltage_request` column is the
    controller's output, `actuator_voltage` what the plant's driver applied.
    """
    ssp, origin = (Path(ssp), None) if ssp is not None else locate(SYSTEM_SSP, SSP_VARIABLE)
    if not ssp.is_file():
        raise FileNotFoundError(missing_file_message(ssp, origin))
    system = read_system(ssp)
    overrides = split_parameters(parameters)
    values = {c: {**system["parameters"].get(c, {}), **overrides[c]} for c in COMPONENTS}
    stop_time = stop_time if stop_time is not None else system["stop_time"]
    step = step if step is not None else system["step"]
    if stop_time is None or step is None:
        raise ValueError(f"{ssp} gives no stop time or step: pass stop_time and step")
    if not (math.isfinite(step) and step > 0):
        raise ValueError(f"step must be a positive number of seconds, got {step!r}")
    work = Path(tempfile.mkdtemp(prefix="flexlink_system_"))
    units = []
    try:
        with zipfile.ZipFile(ssp) as z:
            z.extractall(work)
        src = {c: work / system["sources"][c] for c in COMPONENTS}
        motion = MotionUnit(src["motion"], "motion", values["motion"])
        units.append(motion)
        controller = ControllerUnit(src["controller"], "controller", values["controller"])
        units.append(controller)
        plant = Plant(src["plant"])
        try:
            with plant.instance("plant") as inst:
                return inst.simulate(values["plant"], stop_time, step, motion, controller)
        finally:
            plant.close()
    finally:
        for unit in units:
            unit.close()
        shutil.rmtree(work, ignore_errors=True)

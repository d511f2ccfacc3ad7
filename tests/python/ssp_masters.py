"""The masters the system tests compare with, stepping an SSP archive's FMUs in-process with
fmpy's FMU2Slave: `lockstep` in libcosim's or fmpy's simulate_ssp order of calls,
`zero_delay_loop` with the controller's feedthrough closed within each step, and `libcosim_run`,
libcosim itself.

libcosim's fixed-step algorithm (the order `lockstep` replays): parameters are set
before fmi2SetupExperiment and fmi2EnterInitializationMode; then, once per component, every
component gets its pending inputs and is read, and outputs are copied to the inputs they
connect to; fmi2ExitInitializationMode, read, copy; then each step: every component gets its
pending inputs, steps and is read, and only then are outputs copied to inputs. A loop that
passes through two components thus sees one step of delay.
"""

import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import read_ssd
from lxml import etree

H = 1e-3
"""The communication step of every run [s]."""


def ssp_resources(ssp_file, tmp_path):
    """The archive unpacked into tmp_path; its FMUs are under resources/."""
    return Path(fmpy.extract(str(ssp_file), unzipdir=str(tmp_path / "ssp")))


class Component:
    """One FMU of the SSD, instantiated with fmpy for the in-process replay."""

    def __init__(self, element, unpacked, parameters):
        fmu_path = unpacked / element.source
        self.md = fmpy.read_model_description(str(fmu_path))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.name = element.name
        self.inputs = [c.name for c in element.connectors if c.kind == "input"]
        self.outputs = [c.name for c in element.connectors if c.kind == "output"]
        self.parameters = parameters
        unzipped = fmpy.extract(str(fmu_path), unzipdir=str(unpacked / f"{element.name}.unzipped"))
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=unzipped,
                             modelIdentifier=self.md.coSimulation.modelIdentifier,
                             instanceName=element.name)
        self.fmu.instantiate()

    def set(self, values):
        for name, value in values.items():
            v = self.vars[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Integer":
                self.fmu.setInteger([v.valueReference], [int(value)])
            else:
                self.fmu.setBoolean([v.valueReference], [bool(value)])

    def get(self):
        return dict(zip(self.outputs,
                        self.fmu.getReal([self.vars[n].valueReference for n in self.outputs])))


def ssd_parameters(ssp_file):
    """{component: {name: value}} of the SSD's inline ParameterSets, read from the XML."""
    ns = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
          "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    with zipfile.ZipFile(ssp_file) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    out = {}
    for comp in root.iterfind(".//ssd:Component", ns):
        values = {}
        for p in comp.iterfind(".//ssv:Parameter", ns):
            (typed,) = list(p)
            text = typed.get("value")
            kind = etree.QName(typed).localname
            values[p.get("name")] = {"Real": float, "Integer": int}.get(kind, lambda t: t == "true")(text)
        out[comp.get("name")] = values
    return out


def communication_point(k, libcosim_clock):
    """(t, h) of step k as the master passes them.

    libcosim keeps time as an integer count of nanoseconds and passes t = n·1e-9 and
    h = t₊ − t, both as doubles, so h differs from 1 ms in its last bits (by up to 2.4e-12
    relative over 30 s); fmpy passes k·H and H.
    """
    if not libcosim_clock:
        return k * H, H
    step_ns = int(round(H * 1e9))
    t, t_next = (k * step_ns) / 1e9, ((k + 1) * step_ns) / 1e9
    return t, t_next - t


def lockstep(ssp_file, tmp_path, steps, observe, libcosim_order=True):
    """The SSD's system stepped in-process; returns `observe` = (component, output) per step.

    libcosim_order: parameters before setupExperiment, input bindings and outputs exchanged
    through one initialisation iteration per component, libcosim's clock
    (`communication_point`); otherwise fmpy's
    simulate_ssp order: parameters after setupExperiment, every input connector 0 until the
    first exchange, no exchange before the first step.
    """
    ssd = read_ssd(str(ssp_file), validate=False)
    unpacked = ssp_resources(ssp_file, tmp_path)
    params = ssd_parameters(ssp_file)
    comps = {e.name: Component(e, unpacked, params.get(e.name, {})) for e in ssd.system.elements}
    links = [(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections]
    outputs = {}

    def exchange():
        for a, out, b, inp in links:
            pending[b][inp] = outputs[a][out]

    try:
        pending = {n: {} for n in comps}
        for c in comps.values():
            fixed = {k: v for k, v in c.parameters.items() if c.vars[k].causality != "input"}
            inputs = {k: v for k, v in c.parameters.items() if c.vars[k].causality == "input"}
            if libcosim_order:
                c.set(fixed)
                c.fmu.setupExperiment(startTime=0.0)
                pending[c.name].update(inputs)
            else:
                c.fmu.setupExperiment(startTime=0.0)
                c.set(c.parameters)
                pending[c.name].update({i: 0.0 for i in c.inputs})
            c.fmu.enterInitializationMode()
        if libcosim_order:
            for _ in range(len(comps)):
                for c in comps.values():
                    c.set(pending[c.name])
                    outputs[c.name] = c.get()
                exchange()
        for c in comps.values():
            c.set(pending[c.name])
            c.fmu.exitInitializationMode()
            outputs[c.name] = c.get()
        if libcosim_order:
            exchange()
        seen = []
        for k in range(steps):
            t, h = communication_point(k, libcosim_order)
            for c in comps.values():
                c.set(pending[c.name])
                c.fmu.doStep(t, h)
                outputs[c.name] = c.get()
            exchange()
            seen.append(outputs[observe[0]][observe[1]])
        return np.array(seen)
    finally:
        for c in comps.values():
            c.fmu.terminate()
            c.fmu.freeInstance()


def libcosim_run(ssp_file, steps, component, output):
    """libcosim runs the archive with its DefaultExperiment's step; `output` after each step."""
    cosim = pytest.importorskip("libcosimpy.CosimExecution")
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver

    log_output_level(CosimLogLevel.WARNING)  # its trace of every FMI call would flood the log

    execution = cosim.CosimExecution.from_ssp_file(str(ssp_file))
    observer = CosimObserver.create_last_value()
    assert execution.add_observer(observer)
    index = execution.slave_index_from_instance_name(component)
    variables = {v.name.decode() if isinstance(v.name, bytes) else v.name: v.reference
                 for v in execution.slave_variables(index)}
    vr = variables[output]
    seen = []
    for _ in range(steps):
        assert execution.step(1), "libcosim failed a step"
        seen.append(observer.last_real_values(index, [vr])[0])
    assert execution.status().current_time == steps * int(round(H * 1e9))
    return np.array(seen)


def zero_delay_loop(ssp_file, tmp_path, steps, overrides=None):
    """The system stepped in-process, the controller's feedthrough closed within each step:
    at t, the motion profile's θ̈ and the controller's voltage for the plant's strain at t
    drive the plant over [t, t + H]. Returns the plant's strain after each step."""
    ssd = read_ssd(str(ssp_file), validate=False)
    unpacked = ssp_resources(ssp_file, tmp_path)
    params = ssd_parameters(ssp_file)
    for key, value in (overrides or {}).items():
        component, name = key.split(".")
        params[component][name] = value
    comps = {e.name: Component(e, unpacked, params.get(e.name, {})) for e in ssd.system.elements}
    motion, plant, controller = comps["motion"], comps["plant"], comps["controller"]
    try:
        for c in comps.values():
            c.fmu.setupExperiment(startTime=0.0)
            c.fmu.enterInitializationMode()
            c.set(c.parameters)
            c.fmu.exitInitializationMode()
        strain = plant.get()["strain"]
        seen = []
        for k in range(steps):
            controller.set({"strain": strain})
            plant.set({"motor_acceleration": motion.get()["motor_acceleration"],
                       "actuator_voltage": controller.get()["actuator_voltage"]})
            for c in comps.values():
                c.fmu.doStep(k * H, H)
            strain = plant.get()["strain"]
            seen.append(strain)
        return np.array(seen)
    finally:
        for c in comps.values():
            c.fmu.terminate()
            c.fmu.freeInstance()

"""FMI 2.0 Model Exchange through fmpy: every discovered FMU whose description declares it is run
with `simulate_fmu(..., fmi_type="ModelExchange")` and agrees with its own Co-Simulation run;
one that declares none is refused by the FMU (not only by fmpy's reading of the description).

The independent truth of an agreement is the other interface: fmpy integrates and handles the
events of the Model Exchange run itself, while the Co-Simulation run steps inside the FMU.
"""

import re

import fmpy
import numpy as np
import pytest
from fmpy import calloc, free
from fmpy.fmi2 import (
    FMU2Model,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.validation import validate_fmu

from conftest import REPO, cycloidal_acceleration
from test_every_fmu import MODELS, packed  # noqa: F401 (packed is a fixture)

H = 1e-3


def declares_model_exchange(path):
    return fmpy.read_model_description(str(path)).modelExchange is not None


@pytest.mark.parametrize("model", MODELS)
def test_model_exchange_is_declared_only_where_the_fmu_serves_it(packed, model, tmp_path):
    path = packed[model]
    assert validate_fmu(str(path)) == []
    md = fmpy.read_model_description(str(path))
    if md.modelExchange is not None:
        assert md.modelExchange.modelIdentifier == md.coSimulation.modelIdentifier
        return
    # fmpy would refuse from the description alone: ask the binary itself. The callbacks are
    # the test's own and live through the call (fmpy's default ones format through a native
    # proxy that remembers the last logger any test registered, maybe one already freed).
    unzipped = fmpy.extract(str(path), str(tmp_path / "fmu"))
    fmu = FMU2Model(guid=md.guid, unzipDirectory=unzipped,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="me")
    messages = []

    def log(_env, _instance, _status, _category, message):
        messages.append(message.decode())

    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(log)
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    with pytest.raises(Exception):
        fmu.instantiate(callbacks=callbacks)
    assert any("fmi2ModelExchange" in m and "Co-Simulation only" in m for m in messages), messages


def test_the_motion_profile_and_the_controller_declare_model_exchange(packed):
    for model in ["MotionProfile", "FlexibleLinkController"]:
        assert declares_model_exchange(packed[model]), model


@pytest.mark.parametrize("profile", [1, 2, 3])
def test_motion_profile_model_exchange_agrees_with_co_simulation(packed, profile):
    path = str(packed["MotionProfile"])
    kw = dict(stop_time=0.6, output_interval=H, output=["motor_acceleration", "motor_speed",
              "motor_angle"], start_values={"profile": profile, "start_time": 0.05})
    me = fmpy.simulate_fmu(path, fmi_type="ModelExchange", record_events=False, **kw)
    cs = fmpy.simulate_fmu(path, fmi_type="CoSimulation", **kw)
    assert len(me) == len(cs) == 601
    # theta and theta' are closed forms of time in both interfaces.
    assert np.max(np.abs(me["motor_angle"] - cs["motor_angle"])) <= 1e-12
    assert np.max(np.abs(me["motor_speed"] - cs["motor_speed"])) <= 1e-12
    # Co-Simulation's motor_acceleration at t is the mean of theta'' over [t, t + h], which is
    # Model Exchange's theta' difference over the step.
    mean = np.diff(me["motor_speed"]) / H
    peak = np.max(np.abs(cs["motor_acceleration"]))
    assert np.max(np.abs(mean - cs["motor_acceleration"][:-1])) <= 1e-9 * peak


@pytest.mark.parametrize("law", [1, 2, 3])
def test_controller_model_exchange_samples_as_co_simulation_does(packed, law):
    path = str(packed["FlexibleLinkController"])
    # A strain step held from t = 0: the same sample at every instant in both interfaces
    # (fmpy's Co-Simulation loop sets an input one step before Model Exchange's event does).
    signal = np.array([(0.0, 1e-4), (2.0, 1e-4)], dtype=[("time", float), ("strain", float)])
    kw = dict(stop_time=1.0, output_interval=H, input=signal, output=["actuator_voltage"],
              start_values={"law": law})
    me = fmpy.simulate_fmu(path, fmi_type="ModelExchange", record_events=False, **kw)
    cs = fmpy.simulate_fmu(path, fmi_type="CoSimulation", **kw)
    v_me, v_cs = me["actuator_voltage"], cs["actuator_voltage"]
    assert len(v_me) == len(v_cs) == 1001
    peak = np.max(np.abs(v_cs))
    assert peak > 0
    assert np.max(np.abs(v_me - v_cs)) <= 1e-12 * peak


def readme_model_exchange_snippet(fmu):
    """The README's one Python snippet that runs `fmu` (a file name) in Model Exchange."""
    readme = (REPO / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    [code] = [b for b in blocks if "ModelExchange" in b and f"target/fmu/{fmu}" in b]
    return code


def test_the_readme_model_exchange_example_runs(packed, monkeypatch, capsys):
    """The README's Model Exchange snippet, as a user copies it, prints a gap at rounding level
    (a profile whose interfaces disagreed, say by a step, would print the jump of theta'')."""
    code = readme_model_exchange_snippet("MotionProfile.fmu")
    code = code.replace("target/fmu/MotionProfile.fmu", str(packed["MotionProfile"]))
    monkeypatch.chdir(REPO)
    exec(compile(code, "README.md", "exec"), {})
    m = re.search(r"Model Exchange vs Co-Simulation: (\S+) rad/s2", capsys.readouterr().out)
    assert m
    assert float(m.group(1)) < 1e-7


def test_the_readme_plant_model_exchange_example_runs(fmu_file, monkeypatch, capsys):
    """The README's snippet of the plant in Model Exchange prints the strain's gap to
    Co-Simulation on the showcase move, within the 1e-4 of the peak that ten modes keep
    (test_model_exchange_events.py measures the same run)."""
    code = readme_model_exchange_snippet("FlexibleLinkPiezo.fmu")
    code = code.replace("target/fmu/FlexibleLinkPiezo.fmu", str(fmu_file))
    monkeypatch.chdir(REPO)
    exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out
    m = re.search(r"plant, Model Exchange vs Co-Simulation: (\S+) of the peak strain", out)
    assert m, out
    assert 0 < float(m.group(1)) <= 1e-4


def held_table(t, a):
    """An fmpy input table of `a` held over each interval of `t`: a pair of rows at every
    interior instant, which fmpy's Model Exchange loop takes for an input event, setting the
    new value there and restarting CVode. (A table fmpy interpolates is set only at output
    points and read by CVode past them, so the two interfaces would see different inputs.)"""
    rows = [(t[k + j], a[k]) for k in range(len(t) - 1) for j in (0, 1)]
    return np.array(rows, dtype=[("time", float), ("motor_acceleration", float)])


def plant_co_simulation(slave, names, move, stop):
    """The plant's Co-Simulation run at 1 ms under theta'' held over each step at the move's
    value at its start (fmi2SetReal resets the input's rate to 0): the input of
    `held_table`."""
    s = slave()
    s.init(stop_time=stop)
    f = s.fmu
    n = int(round(stop / H))
    t = np.arange(n + 1) * H
    a = move(t)
    out = [names["strain"], names["motor_angle"]]
    rows = [f.getReal(out)]
    for k in range(n):
        f.setReal([names["motor_acceleration"]], [a[k]])
        f.doStep(t[k], H)
        rows.append(f.getReal(out))
    return t, np.array(rows).T


def test_plant_model_exchange_agrees_with_co_simulation(fmu_file, slave, vr):
    """The plant's states integrated by CVode (1e-9) against its own Co-Simulation steps, on
    the cycloidal quarter turn in 0.5 s followed for 2 s: the gauge strain within 1e-4 of its
    peak (Model Exchange keeps the ten lowest modes, Co-Simulation every mode: docs/MODEL.md
    measures that truncation below 1e-4 of the peak)."""
    stop = 2.0
    t, (strain_cs, angle_cs) = plant_co_simulation(slave, vr, cycloidal_acceleration, stop)
    signals = held_table(t, cycloidal_acceleration(t))
    me = fmpy.simulate_fmu(str(fmu_file), fmi_type="ModelExchange", solver="CVode",
                           relative_tolerance=1e-9, stop_time=stop, output_interval=H,
                           input=signals, output=["strain", "motor_angle"], record_events=False)
    assert len(me) == len(t)
    assert np.allclose(me["time"], t, rtol=0, atol=1e-12)
    peak = np.max(np.abs(strain_cs))
    assert peak > 1e-5
    gap = np.max(np.abs(me["strain"] - strain_cs)) / peak
    print(f"plant Model Exchange vs Co-Simulation: max |strain gap| / peak = {gap:.3e}")
    assert gap <= 1e-4
    # theta is the held input integrated twice in both: CVode's error alone.
    assert np.max(np.abs(me["motor_angle"] - angle_cs)) <= 1e-7

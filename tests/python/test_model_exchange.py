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

from conftest import REPO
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


def test_the_readme_model_exchange_example_runs(packed, monkeypatch, capsys):
    """The README's Model Exchange snippet, as a user copies it, prints a gap at rounding level
    (a profile whose interfaces disagreed, say by a step, would print the jump of theta'')."""
    readme = (REPO / "README.md").read_text()
    [code] = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "ModelExchange" in b]
    code = code.replace("target/fmu/MotionProfile.fmu", str(packed["MotionProfile"]))
    monkeypatch.chdir(REPO)
    exec(compile(code, "README.md", "exec"), {})
    m = re.search(r"Model Exchange vs Co-Simulation: (\S+) rad/s2", capsys.readouterr().out)
    assert m
    assert float(m.group(1)) < 1e-7

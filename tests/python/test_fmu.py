"""FlexibleLinkPiezo.fmu driven by fmpy, as a user of the FMU would drive it.

Expected values come from outside the code under test: the analytic integral of the input, the
uniform and rotating cantilever formulas (docs/MODEL.md, "Independent truths"), an independent FE
computation of Model I with Table I, and physical consequences (control damps vibration,
identical inputs give identical outputs).
"""

import math
import re
import threading
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import (
    D1,
    H,
    KP,
    MOVE_TIME,
    REPO,
    THETA_F,
    Slave,
    cycloidal_acceleration,
    cycloidal_speed,
    set_value,
)

FREQS = [f"natural_frequency[{i}]" for i in range(1, 6)]


# ---------------------------------------------------------------- the description and fmpy


def test_validate_fmu_finds_no_problem(fmu_file):
    problems = validate_fmu(str(fmu_file))
    assert problems == [], "\n".join(problems)


def test_description_has_the_contract(md):
    by_name = {v.name: v for v in md.modelVariables}
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == "FlexibleLinkPiezo"
    for name, causality, unit in [
        ("motor_acceleration", "input", "rad/s2"),
        ("actuator_voltage", "input", "V"),
        ("strain", "output", "1"),
        ("tip_deflection", "output", "m"),
        ("motor_angle", "output", "rad"),
        ("motor_speed", "output", "rad/s"),
        ("actuator_moment", "output", "N.m"),
        ("hub_torque", "output", "N.m"),
        ("motor_torque", "output", "N.m"),
        ("hub_inertia", "parameter", "kg.m2"),
        ("link_inertia", "calculatedParameter", "kg.m2"),
    ] + [(f, "calculatedParameter", "Hz") for f in FREQS]:
        v = by_name[name]
        assert (v.causality, v.unit) == (causality, unit), name
    assert by_name["model"].type == "Integer" and by_name["model"].start == "2"
    assert by_name["geometric_stiffening"].type == "Boolean"
    assert by_name["link_length"].variability == "fixed"
    for tunable in ["piezo_constant", "voltage_min", "voltage_max", "link_thickness"]:
        assert by_name[tunable].variability == "tunable", tunable
    for v in md.modelVariables:
        assert v.description, f"{v.name} has no description"
    assert md.defaultExperiment.stopTime == "5" or float(md.defaultExperiment.stopTime) == 5.0
    assert float(md.defaultExperiment.stepSize) == 1e-3


def test_simulate_fmu_with_an_input_table(fmu_file):
    stop = 1.0
    t = np.arange(0.0, stop + H / 2, H)
    signals = np.array(
        list(zip(t, cycloidal_acceleration(t))),
        dtype=[("time", np.float64), ("motor_acceleration", np.float64)],
    )
    res = fmpy.simulate_fmu(
        str(fmu_file),
        stop_time=stop,
        output_interval=H,
        input=signals,
        output=["strain", "tip_deflection", "motor_angle", "motor_speed"],
    )
    assert len(res) >= 1000
    assert np.all(np.isfinite(res["strain"])) and np.all(np.isfinite(res["tip_deflection"]))
    # The motor follows the integral of the input table: compare with the exact speed. fmpy
    # samples the table at each communication point, so allow a few steps' worth of lag.
    w_exact = cycloidal_speed(res["time"])
    w_peak = 2 * THETA_F / MOVE_TIME
    assert np.max(np.abs(res["motor_speed"] - w_exact)) < 0.02 * w_peak
    assert res["motor_angle"][-1] == pytest.approx(THETA_F, abs=2e-3)
    assert abs(res["motor_speed"][-1]) < 1e-6
    # Accelerating the hub bends the link: the gauge sees it.
    assert np.max(np.abs(res["strain"])) > 1e-5


def test_the_readme_fmpy_example_runs(fmu_file, monkeypatch, capsys):
    readme = (REPO / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert blocks, "README.md has no python example"
    code = blocks[0].replace("target/fmu/FlexibleLinkPiezo.fmu", str(fmu_file))
    monkeypatch.chdir(REPO)
    exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out
    m = re.search(r"peak \|strain\|: (\S+)\s+final angle: (\S+)", out)
    assert m, out
    assert float(m.group(1)) > 1e-5
    assert float(m.group(2)) == pytest.approx(THETA_F, abs=2e-3)


# ---------------------------------------------------------------- natural frequencies


def frequencies(slave, vr, **start_values):
    s = slave()
    s.init(start_values, vr)
    f = s.fmu.getReal([vr[n] for n in FREQS])
    s.fmu.terminate()
    return np.array(f)


def test_model_one_with_table_one_matches_an_independent_fe_code(slave, vr):
    f = frequencies(slave, vr, model=1)
    assert np.all(np.diff(f) > 0), f
    # An independent FE computation of Model I's mesh with Table I values (docs/MODEL.md, "Parameters (Table I)").
    assert f[0] == pytest.approx(8.786, rel=0.01)
    assert f[1] == pytest.approx(55.1, rel=0.01)
    assert f[2] == pytest.approx(154.7, rel=0.01)


def uniform_beam(overrides=None):
    """Model I with the clamp part given the link's own section: a uniform cantilever of
    length clamp_length + link_length, clamped at the motor axis."""
    link = dict(E=70.3e9, S=1.95e-5, I=2.75e-12, rho=2680.0)
    values = {
        "model": 1,
        "mesh_refinement": 4,
        "clamp_youngs_modulus": link["E"],
        "clamp_area": link["S"],
        "clamp_area_moment": link["I"],
        "clamp_density": link["rho"],
    }
    values.update(overrides or {})
    length = 0.041 + 0.350
    scale = math.sqrt(link["E"] * link["I"] / (link["rho"] * link["S"] * length**4))
    return values, scale


def test_uniform_cantilever_frequencies_and_ratios(slave, vr):
    values, scale = uniform_beam()
    f = frequencies(slave, vr, **values)
    beta_l = np.array([1.875104, 4.694091, 7.854757, 10.995541])
    exact = beta_l**2 * scale / (2 * np.pi)
    assert f[:4] == pytest.approx(exact, rel=5e-3)
    assert f[1] / f[0] == pytest.approx((beta_l[1] / beta_l[0]) ** 2, rel=5e-3)  # 6.267
    assert f[2] / f[0] == pytest.approx((beta_l[2] / beta_l[0]) ** 2, rel=5e-3)  # 17.55


@pytest.mark.parametrize(
    "gamma, stiffening, lam",
    [
        (2.0, True, 3.6218),
        (4.0, True, 3.8977),
        (2.0, False, math.sqrt(3.5160**2 - 2.0**2)),
    ],
)
def test_rotating_cantilever_in_plane_frequency(slave, vr, gamma, stiffening, lam):
    """natural_frequency[1] at the initial hub speed: lambda = omega sqrt(rho S L^4 / EI)
    against gamma = speed sqrt(rho S L^4 / EI) (docs/MODEL.md, "Independent truths": in-plane bending, hub radius 0)."""
    values, scale = uniform_beam({"geometric_stiffening": stiffening})
    values["initial_speed"] = gamma * scale  # scale = sqrt(EI / (rho S L^4)) [1/s]
    f1 = frequencies(slave, vr, **values)[0]
    assert 2 * np.pi * f1 / scale == pytest.approx(lam, rel=5e-3)


# ---------------------------------------------------------------- stepping


def run_loop(s, vr, kp, stop=1.0, start_values=None):
    """The 90-degree move at 1 kHz with E = (Kp / d1) * strain; returns the strain history."""
    f = s.fmu
    s.init(start_values or {}, vr)
    n = int(round(stop / H))
    strain = np.empty(n)
    eps = f.getReal([vr["strain"]])[0]
    for k in range(n):
        t = k * H
        f.setReal(
            [vr["motor_acceleration"], vr["actuator_voltage"]],
            [float(cycloidal_acceleration(t + H / 2)), kp / D1 * eps],
        )
        f.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        eps = f.getReal([vr["strain"]])[0]
        strain[k] = eps
    angle = f.getReal([vr["motor_angle"]])[0]
    f.terminate()
    return strain, angle


def test_closed_loop_p_control_lowers_the_peak_strain(slave, vr):
    open_loop, angle_open = run_loop(slave(), vr, 0.0)
    closed, angle_closed = run_loop(slave(), vr, KP)
    assert np.max(np.abs(open_loop)) > 1e-5
    assert np.max(np.abs(closed)) < np.max(np.abs(open_loop))
    # The free vibration after the move: P control adds damping.
    after = int(round((MOVE_TIME + 0.1) / H))
    assert np.max(np.abs(closed[after:])) < 0.5 * np.max(np.abs(open_loop[after:]))
    for angle in (angle_open, angle_closed):
        assert angle == pytest.approx(THETA_F, abs=1e-4)


def outputs(f, vr):
    names = ["strain", "tip_deflection", "motor_angle", "motor_speed", "actuator_moment"]
    return f.getReal([vr[n] for n in names])


def steps(f, vr, t0, n, voltage=50.0):
    out = []
    for k in range(n):
        t = t0 + k * H
        f.setReal(
            [vr["motor_acceleration"], vr["actuator_voltage"]],
            [float(cycloidal_acceleration(t)), voltage * math.sin(40 * t)],
        )
        f.doStep(currentCommunicationPoint=t, communicationStepSize=H)
        out.append(outputs(f, vr))
    return out


def test_rollback_continues_identically(slave, vr):
    s = slave()
    s.init({}, vr)
    f = s.fmu
    steps(f, vr, 0.0, 100)
    state = f.getFMUstate()
    first = steps(f, vr, 0.1, 100)
    f.setFMUstate(state)
    assert outputs(f, vr) != first[-1]  # the outputs went back to t = 0.1
    second = steps(f, vr, 0.1, 100)
    assert first == second  # bit-identical
    f.freeFMUstate(state)


def test_serialized_state_continues_identically_in_another_instance(slave, vr):
    a = slave(name="a")
    a.init({}, vr)
    steps(a.fmu, vr, 0.0, 150)
    state = a.fmu.getFMUstate()
    data = a.fmu.serializeFMUstate(state)
    a.fmu.freeFMUstate(state)
    expected = steps(a.fmu, vr, 0.15, 50)

    b = slave(name="b")
    b.init({}, vr)
    restored = b.fmu.deSerializeFMUstate(data)
    b.fmu.setFMUstate(restored)
    b.fmu.freeFMUstate(restored)
    assert steps(b.fmu, vr, 0.15, 50) == expected


def test_two_instances_at_once_agree_with_one(slave, vr):
    alone = slave(name="alone")
    alone.init({}, vr)
    reference = steps(alone.fmu, vr, 0.0, 300)

    a, b = slave(name="a"), slave(name="b")
    a.init({}, vr)
    b.init({"model": 1, "link_thickness": 2e-3}, vr)  # a different model alongside
    got = []
    for k in range(300):
        got += steps(a.fmu, vr, k * H, 1)
        steps(b.fmu, vr, k * H, 1, voltage=-80.0)
    assert got == reference


def test_two_instances_in_two_threads_agree_with_one(slave, vr):
    alone = slave(name="alone")
    alone.init({}, vr)
    reference = steps(alone.fmu, vr, 0.0, 400)

    results = {}

    def run(key, s):
        results[key] = steps(s.fmu, vr, 0.0, 400)

    pair = [slave(name="t1"), slave(name="t2")]
    for s in pair:
        s.init({}, vr)
    threads = [threading.Thread(target=run, args=(i, s)) for i, s in enumerate(pair)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results[0] == reference and results[1] == reference


def test_input_derivatives_interpolate_the_input_within_a_step(slave, vr):
    """canInterpolateInputs: with fmi2SetRealInputDerivatives the acceleration is ramped over
    each step instead of held, so the speed follows the exact integral far more closely."""
    a0 = 2 * np.pi * THETA_F / MOVE_TIME**2

    def jerk(t):
        return a0 * 2 * np.pi / MOVE_TIME * math.cos(2 * np.pi * t / MOVE_TIME) if t < MOVE_TIME else 0.0

    errors = []
    for with_derivatives in (False, True):
        s = slave()
        s.init({}, vr)
        f = s.fmu
        err = 0.0
        for k in range(600):
            t = k * H
            f.setReal([vr["motor_acceleration"]], [float(cycloidal_acceleration(t))])
            if with_derivatives:
                f.setRealInputDerivatives([vr["motor_acceleration"]], [1], [jerk(t)])
            f.doStep(t, H)
            w = f.getReal([vr["motor_speed"]])[0]
            err = max(err, abs(w - float(cycloidal_speed(t + H))))
        errors.append(err)
    held, ramped = errors
    assert held > 1e-3  # holding the start-of-step value lags by about a' h / 2 ~ 0.02 rad/s
    assert ramped < held / 20, errors


def test_a_tunable_parameter_can_change_between_steps(slave, vr):
    s = slave()
    s.init({}, vr)
    f = s.fmu
    f.setReal([vr["actuator_voltage"]], [100.0])
    f.doStep(0.0, H)
    m1 = f.getReal([vr["actuator_moment"]])[0]
    f.setReal([vr["piezo_constant"]], [2 * D1])
    f.doStep(H, H)
    m2 = f.getReal([vr["actuator_moment"]])[0]
    assert m1 == pytest.approx(100.0 * D1)
    assert m2 == pytest.approx(100.0 * 2 * D1)


def test_what_real_masters_do_is_accepted(slave, vr):
    """Inputs set while only instantiated; step sizes t[k+1] - t[k] from a time grid rather
    than one constant; a shortened last step. Under a constant acceleration a the motor must
    reach speed a t and angle a t^2 / 2 exactly."""
    s = slave()
    a = 2.0
    s.fmu.setReal([vr["motor_acceleration"]], [a])  # before setupExperiment, as fmpy does
    s.init({}, vr)
    grid = np.linspace(0.0, 0.3, 301)  # 1 ms steps that are not all the same double
    times = list(grid) + [0.3004]  # then a shortened last step of 0.4 ms
    for t0, t1 in zip(times[:-1], times[1:]):
        s.fmu.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
    speed, angle = s.fmu.getReal([vr["motor_speed"], vr["motor_angle"]])
    assert speed == pytest.approx(a * 0.3004, rel=1e-9)
    assert angle == pytest.approx(a * 0.3004**2 / 2, rel=1e-9)


def test_unpacked_in_a_directory_whose_uri_is_percent_encoded(fmu_file, md, vr, tmp_path):
    """fmpy hands over the resource location as a file URI; a space becomes %20."""
    target = tmp_path / "a dir with spaces & 100%"
    unzipdir = fmpy.extract(str(fmu_file), unzipdir=str(target))
    s = Slave(unzipdir, md)
    try:
        s.init({}, vr)
        s.fmu.doStep(0.0, H)
        assert math.isfinite(s.fmu.getReal([vr["strain"]])[0])
    finally:
        s.close()


# ---------------------------------------------------------------- bad input


def refused(s, call, *words):
    """`call` raises (fmi2Error) and an error message names every one of `words`."""
    before = len(s.messages)
    with pytest.raises(FMICallException) as info:
        call()
    assert info.value.status >= 3
    new = [m for st, _, m in s.messages[before:] if st >= 3]
    assert new, f"no error logged; log:\n{s.log_text()}"
    text = " ".join(new).lower()
    for w in words:
        assert w.lower() in text, f"{w!r} not in the error message(s): {new}"


@pytest.fixture
def running(slave, vr):
    s = slave()
    s.init({}, vr)
    s.fmu.doStep(0.0, H)
    return s


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_input_is_refused(running, vr, bad):
    refused(
        running,
        lambda: running.fmu.setReal([vr["motor_acceleration"]], [bad]),
        "motor_acceleration",
    )
    # The refusal names what is wrong with the value.
    msg = running.error_lines()[-1].lower()
    assert any(w in msg for w in ("nan", "inf", "finite")), msg


def test_unknown_value_reference_is_refused(running):
    unknown = 987654
    refused(running, lambda: running.fmu.getReal([unknown]), str(unknown))


@pytest.mark.parametrize("h", [0.0, -1e-3])
def test_step_size_not_positive_is_refused(running, h):
    refused(running, lambda: running.fmu.doStep(H, h), "communicationStepSize")


def test_wrong_communication_point_is_refused(running):
    refused(running, lambda: running.fmu.doStep(0.5, H), "currentCommunicationPoint")
    # The instance's time did not move: the right call still works.
    running.fmu.doStep(H, H)


def test_fixed_parameter_after_initialisation_is_refused(running, vr):
    refused(running, lambda: running.fmu.setReal([vr["link_length"]], [0.4]), "link_length")


def test_invalid_parameter_is_refused_at_exit_initialization(slave, vr):
    s = slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    s.fmu.setReal([vr["link_area_moment"]], [-1.0])
    refused(s, s.fmu.exitInitializationMode, "link_area_moment", "-1")


def test_wrong_guid_is_refused_with_a_reason(unzipdir, md):
    logged = []

    class Recording(Slave):
        def __init__(self):
            try:
                super().__init__(unzipdir, md, guid="{00000000-0000-0000-0000-000000000000}")
            finally:
                logged.extend(self.messages)

    with pytest.raises(Exception, match="Failed to instantiate"):
        Recording()
    assert any("guid" in m.lower() for _, _, m in logged), logged


def test_step_before_initialisation_is_refused(slave):
    s = slave()
    refused(s, lambda: s.fmu.doStep(0.0, H), "fmi2DoStep")


def test_garbage_serialized_state_is_refused(running):
    refused(running, lambda: running.fmu.deSerializeFMUstate(b"\x00garbage" * 3), "state")

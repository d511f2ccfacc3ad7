"""The linear model and the SSP system against independent runs.

- `cargo fmu linearize`'s JSON, stepped with numpy, against fmpy driving the packed plant FMU.
- `cargo fmu ssp`'s archive: its SSD validated by fmpy against the SSP 1.0 schema, run by
  libcosim (libcosimpy) and by fmpy's simulate_ssp, each checked against the same system
  stepped in-process with fmpy's FMU2Slave in that master's own order of calls.

The masters they are checked against are in ssp_masters.py.
"""

import json
import os
import subprocess
import tomllib

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd

from conftest import REPO, Slave, _target_dir
from ssp_masters import (H, lockstep, libcosim_run, ssd_parameters, ssp_resources,
                         zero_delay_loop)

HELD_VOLTAGE = 50.0


def cargo_fmu(*args):
    """`cargo fmu ARGS`, or $CARGO_FMU ARGS when that names an already built tool binary."""
    tool = os.environ.get("CARGO_FMU")
    command = [tool] if tool else ["cargo", "fmu"]
    subprocess.run([*command, *args], cwd=REPO, check=True)


def voltage_schedule(k):
    """A staircase of held voltages, inside the driver's limits (the linear model's domain)."""
    return [0.0, 100.0, -60.0, 140.0, 20.0][(k // 200) % 5]


# ------------------------------------------------------------------ the linear model


@pytest.fixture(scope="session")
def linear_model(fmu_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("linear")
    cargo_fmu("linearize", "--format", "both", "--out", str(out))
    model = json.loads((out / "linear_model.json").read_text())
    model["dir"] = out
    return model


def test_linearize_writes_json_csv_and_a_readme(linear_model):
    out = linear_model["dir"]
    n = 2 * linear_model["modes"]
    for name, shape in [("A", (n, n)), ("B", (n, 2)), ("C", (3, n)), ("D", (3, 2)),
                        ("Phi", (n, n)), ("Gamma", (n, 2))]:
        from_json = np.array(linear_model[name])
        from_csv = np.loadtxt(out / f"{name}.csv", delimiter=",", ndmin=2)
        assert from_json.shape == shape, name
        assert np.array_equal(from_json, from_csv), name
    assert "python-control" in (out / "README.md").read_text()
    assert linear_model["inputs"] == ["motor_acceleration", "actuator_voltage"]


def test_linear_model_reproduces_the_packed_fmu(linear_model, unzipdir, md, vr):
    """Held voltage steps, 1 ms steps: fmpy's run of the FMU and x⁺ = Φx + Γu agree."""
    phi, gamma, c = (np.array(linear_model[k]) for k in ("Phi", "Gamma", "C"))
    assert linear_model["step"] == H
    s = Slave(unzipdir, md)
    try:
        s.init(vr=vr)
        x = np.zeros(phi.shape[0])
        fmu_out, lin_out = [], []
        for k in range(1000):
            e = voltage_schedule(k)
            s.fmu.setReal([vr["actuator_voltage"]], [e])
            s.fmu.doStep(k * H, H)
            fmu_out.append(s.fmu.getReal([vr["strain"], vr["tip_deflection"]]))
            x = phi @ x + gamma @ np.array([0.0, e])
            lin_out.append((c @ x)[:2])
    finally:
        s.close()
    fmu_out, lin_out = np.array(fmu_out), np.array(lin_out)
    for i, name in enumerate(["strain", "tip_deflection"]):
        peak = np.abs(fmu_out[:, i]).max()
        assert peak > 0, name
        err = np.abs(fmu_out[:, i] - lin_out[:, i]).max()
        assert err <= 1e-9 * peak, f"{name}: {err / peak:.2e} of the peak"


# ------------------------------------------------------------------ the SSP archive




@pytest.fixture(scope="session")
def plant_only_ssp(fmu_file, tmp_path_factory):
    out = tmp_path_factory.mktemp("ssp") / "PlantOnly.ssp"
    cargo_fmu("ssp", "--system", "FlexibleLinkPlantOnly", "--set", f"plant.actuator_voltage={HELD_VOLTAGE}",
              "--stop", "1", "--out", str(out))
    return out


def system_file(name):
    """systems/<name>.toml as parsed data."""
    return tomllib.loads((REPO / "systems" / f"{name}.toml").read_text())


def packed_system(name):
    """`cargo fmu ssp --system name`'s archive, or a skip when one of its FMUs is not packed."""
    fmu_dir = _target_dir() / "fmu"
    missing = [c["fmu"] for c in system_file(name)["component"]
               if not (fmu_dir / f"{c['fmu']}.fmu").is_file()]
    if missing:
        pytest.skip(f"{', '.join(missing)} not packed (cargo fmu build packs them)")
    cargo_fmu("ssp", "--system", name)
    return fmu_dir / f"{name}.ssp"


@pytest.fixture(scope="session")
def system_ssp(fmu_file):
    return packed_system("FlexibleLinkSystem")


#: The closed loops run by libcosim against the in-process replay, each with the outputs
#: compared: the PPF loop's strain; the servo loop's strain, the hub's angle the servo reads
#: and the torque it applies.
CLOSED_LOOPS = {
    "FlexibleLinkSystem": [("plant", "strain")],
    "FlexibleLinkServo": [("plant", "strain"), ("plant", "motor_angle"), ("servo", "motor_torque")],
}


@pytest.fixture(scope="session", params=sorted(CLOSED_LOOPS))
def closed_loop_ssp(request, fmu_file):
    """(name, archive) of each closed loop of CLOSED_LOOPS, written once a session."""
    return request.param, packed_system(request.param)


def test_plant_only_ssd_validates_against_the_ssp_schema(plant_only_ssp):
    ssd = read_ssd(str(plant_only_ssp), validate=True)
    assert ssd.version == "1.0"
    [plant] = ssd.system.elements
    assert (plant.name, plant.source) == ("plant", "resources/FlexibleLinkPiezo.fmu")
    kinds = {c.name: c.kind for c in plant.connectors}
    assert kinds["strain"] == "output"
    assert set(kinds.values()) == {"output"}, "alone, the plant's inputs are bindings"


def test_system_ssd_validates_and_has_the_three_connections(system_ssp):
    ssd = read_ssd(str(system_ssp), validate=True)
    assert sorted(e.name for e in ssd.system.elements) == ["controller", "motion", "plant"]
    links = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections}
    assert links == {
        ("motion", "motor_acceleration", "plant", "motor_acceleration"),
        ("plant", "strain", "controller", "strain"),
        ("controller", "actuator_voltage", "plant", "actuator_voltage"),
    }


def test_closed_loop_ssd_validates_and_has_its_file_s_components_and_links(closed_loop_ssp):
    name, ssp = closed_loop_ssp
    spec = system_file(name)
    ssd = read_ssd(str(ssp), validate=True)
    assert [e.name for e in ssd.system.elements] == [c["name"] for c in spec["component"]]
    links = {(c.startElement, c.startConnector, c.endElement, c.endConnector)
             for c in ssd.system.connections}
    assert links == {(*c["from"].split("."), *c["to"].split(".")) for c in spec["connection"]}


def test_servo_loop_binds_the_torque_mode_and_the_plant_s_inertia(tmp_path):
    """The servo's J is the rigid body the motor turns, hub_inertia + link_inertia: the plant's
    own link_inertia, read from the plant FMU in torque mode, on a hub the system fixes bare."""
    ssp = packed_system("FlexibleLinkServo")
    params = ssd_parameters(ssp)
    assert params["plant"]["hub_drive"] == 2
    assert params["plant"]["hub_inertia"] == 0.0
    plant_fmu = ssp_resources(ssp, tmp_path) / "resources" / "FlexibleLinkPiezo.fmu"
    md = fmpy.read_model_description(str(plant_fmu))
    [vr] = [v.valueReference for v in md.modelVariables if v.name == "link_inertia"]
    s = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(plant_fmu)),
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="probe")
    s.instantiate()
    try:
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        s.exitInitializationMode()
        [j] = s.getReal([vr])
    finally:
        s.terminate()
        s.freeInstance()
    assert j > 0
    assert params["servo"]["inertia"] == j



def assert_close(got, want, what):
    peak = np.abs(want).max()
    assert peak > 0, f"{what}: nothing moved"
    err = np.abs(got - want).max()
    assert err <= 1e-9 * peak, f"{what}: {err / peak:.2e} of the peak"


def test_libcosim_runs_the_plant_alone(plant_only_ssp, tmp_path, linear_model):
    steps = 500
    got = libcosim_run(plant_only_ssp, steps, "plant", "strain")
    want = lockstep(plant_only_ssp, tmp_path, steps, ("plant", "strain"))
    assert_close(got, want, "libcosim vs in-process")
    # And against the linear model: a step of HELD_VOLTAGE from rest.
    phi, gamma, c = (np.array(linear_model[k]) for k in ("Phi", "Gamma", "C"))
    x, lin = np.zeros(phi.shape[0]), []
    for _ in range(steps):
        x = phi @ x + gamma @ np.array([0.0, HELD_VOLTAGE])
        lin.append((c @ x)[0])
    assert_close(got, np.array(lin), "libcosim vs linear model")


def test_simulate_ssp_runs_the_plant_alone(plant_only_ssp, tmp_path):
    from fmpy.ssp.simulation import simulate_ssp

    # simulate_ssp ignores the SSD's bindings: the same values, passed explicitly.
    bound = ssd_parameters(plant_only_ssp)["plant"]
    pset = ParameterSet(name="explicit", parameters=[
        Parameter(name=f"plant.{k}", type="Real", value=v) for k, v in bound.items()])
    steps = 300
    result = simulate_ssp(str(plant_only_ssp), stop_time=steps * H, step_size=H, parameter_set=pset)
    want = lockstep(plant_only_ssp, tmp_path, steps, ("plant", "strain"), libcosim_order=False)
    assert_close(result["plant.strain"][:steps], want, "simulate_ssp vs in-process")


def test_libcosim_runs_the_closed_loop(closed_loop_ssp, tmp_path):
    name, ssp = closed_loop_ssp
    steps = 2000
    for component, output in CLOSED_LOOPS[name]:
        got = libcosim_run(ssp, steps, component, output)
        want = lockstep(ssp, tmp_path / f"{component}_{output}", steps, (component, output))
        assert_close(got, want, f"{name} {component}.{output}: libcosim vs in-process")


def test_simulate_ssp_runs_the_closed_loop(system_ssp, tmp_path):
    from fmpy.ssp.simulation import simulate_ssp

    params = ssd_parameters(system_ssp)
    pset = ParameterSet(name="explicit", parameters=[
        Parameter(name=f"{c}.{k}", type=type(v).__name__, value=v)
        for c, values in params.items() for k, v in values.items()])
    steps = 1000
    result = simulate_ssp(str(system_ssp), stop_time=steps * H, step_size=H, parameter_set=pset)
    want = lockstep(system_ssp, tmp_path, steps, ("plant", "strain"), libcosim_order=False)
    assert_close(result["plant.strain"][:steps], want, "simulate_ssp vs in-process")


def test_the_readme_libcosim_example_runs(system_ssp, tmp_path, monkeypatch, capsys):
    """The README's libcosimpy snippet, as a user copies it, prints the loop's true peak."""
    import re

    readme = (REPO / "README.md").read_text()
    [code] = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "CosimExecution" in b]
    code = code.replace("target/fmu/FlexibleLinkSystem.ssp", str(system_ssp))
    monkeypatch.chdir(REPO)
    exec(compile(code, "README.md", "exec"), {})
    m = re.search(r"peak \|strain\| = (\S+) microstrain", capsys.readouterr().out)
    assert m
    want = np.abs(lockstep(system_ssp, tmp_path, 2000, ("plant", "strain"))).max()
    assert float(m.group(1)) == pytest.approx(want * 1e6, abs=0.05)


@pytest.mark.parametrize("name", ["FlexibleLinkController.fmu", "MotionProfile.fmu"])
def test_fmpy_validates_the_controller_and_motion_fmus(fmu_file, name):
    """`cargo fmu build` (run for fmu_file) packs them beside the plant; fmpy finds no problem."""
    from fmpy.validation import validate_fmu

    path = _target_dir() / "fmu" / name
    assert path.is_file(), f"{path} was not packed"
    problems = validate_fmu(str(path))
    assert problems == [], "\n".join(problems)



def test_run_system_is_the_zero_delay_loop_of_the_three_fmus(system_ssp, tmp_path):
    fl = pytest.importorskip("flexlink_piezo")
    steps = 1500
    df = fl.run_system(system_ssp, stop_time=steps * H)
    want = zero_delay_loop(system_ssp, tmp_path, steps)
    assert len(df) == steps + 1
    np.testing.assert_array_equal(df["strain"].to_numpy()[1:], want)
    # The showcase's PPF loop saturates the ±150 V driver during the move.
    assert df["actuator_voltage"].abs().max() == pytest.approx(150.0)


def test_run_system_open_loop_is_the_plant_under_the_same_move(system_ssp):
    """With the PPF gain at 0 the system is the plant alone under the motion profile: the
    same bang-bang move from the package's own Python moves gives the same strain."""
    fl = pytest.importorskip("flexlink_piezo")
    params = ssd_parameters(system_ssp)
    move = params["motion"]
    motion_md = fmpy.read_model_description(str(_target_dir() / "fmu" / "MotionProfile.fmu"))
    [profile] = [v.start for v in motion_md.modelVariables if v.name == "profile"]
    assert int(move.get("profile", profile)) == 2, "the showcase move is a bang-bang"
    opened = fl.run_system(system_ssp, {"controller.ppf_gain": 0.0}, stop_time=1.0)
    assert (opened["actuator_voltage"] == 0.0).all()
    plant_fmu = _target_dir() / "fmu" / "FlexibleLinkPiezo.fmu"
    alone = fl.run(fmu=plant_fmu, parameters=params["plant"], stop_time=1.0,
                   move=fl.BangBangMove(move["angle"], move["duration"]))
    peak = alone["strain"].abs().max()
    err = (opened["strain"] - alone["strain"]).abs().max()
    assert err <= 1e-12 * peak, f"{err / peak:.2e} of the peak"


def test_run_system_damps_what_the_open_loop_leaves_ringing(system_ssp):
    fl = pytest.importorskip("flexlink_piezo")
    duration = ssd_parameters(system_ssp)["motion"]["duration"]
    closed = fl.metrics(fl.run_system(system_ssp), move_end=duration)
    opened = fl.metrics(fl.run_system(system_ssp, {"controller.ppf_gain": 0.0}),
                        move_end=duration)
    assert closed["residual_rms_strain"] < 0.5 * opened["residual_rms_strain"], (closed, opened)
    assert closed["settling_time"] < 0.2 * opened["settling_time"], (closed, opened)


def test_run_system_refuses_a_parameter_without_its_component(system_ssp):
    fl = pytest.importorskip("flexlink_piezo")
    with pytest.raises(ValueError, match="component.variable"):
        fl.run_system(system_ssp, {"ppf_gain": 1.0})
    with pytest.raises(ValueError, match="not a parameter"):
        fl.run_system(system_ssp, {"controller.no_such_gain": 1.0})

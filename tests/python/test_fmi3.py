"""Every FMU's FMI 3.0 archive (target/fmu/fmi3/<modelIdentifier>.fmu, written by `cargo fmu
build` beside the FMI 2.0 one) through fmpy: validate_fmu finds no problem, simulate_fmu runs it
as Co-Simulation, and as Model Exchange where its description declares it, and its outputs
equal the FMI 2.0 archive's bit for bit on the same inputs.

The FMUs are found as test_every_fmu.py finds them (the workspace members declaring
[package.metadata.fmu]); none is named here but the plant, whose array variable and FMU states
are checked too.

The independent truth is the other version: both archives carry the same library, which
exports the fmi2 and the fmi3 functions over the same model code, and fmpy drives each through
its own version's calls (fmi2Instantiate/fmi2SetupExperiment/fmi2DoStep against
fmi3InstantiateCoSimulation/fmi3EnterInitializationMode/fmi3DoStep), so any difference in the
layers shows as a difference in the numbers.
"""

import re
import subprocess

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from fmpy.fmi3 import FMU3Model, FMU3Slave
from fmpy.util import read_csv
from fmpy.validation import validate_fmu

from conftest import REPO, _target_dir, cycloidal_acceleration
from test_every_fmu import MODELS, experiment, inputs_table
from test_other_masters import write_table


@pytest.fixture(scope="session")
def archives():
    """(FMI 2.0, FMI 3.0) archive of every discovered FMU, packed if one is missing."""
    fmu_dir = _target_dir() / "fmu"
    paths = {m: (fmu_dir / f"{m}.fmu", fmu_dir / "fmi3" / f"{m}.fmu") for m in MODELS}
    if not all(p.is_file() for pair in paths.values() for p in pair):
        subprocess.run(["cargo", "fmu", "build"], cwd=REPO, check=True)
    for m, (p2, p3) in paths.items():
        assert p2.is_file() and p3.is_file(), f"{m}: `cargo fmu build` wrote no {p3}"
    return paths


def test_every_discovered_fmu_has_an_fmi3_archive(archives):
    assert "FlexibleLinkPiezo" in archives and len(archives) >= 3, sorted(archives)


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_the_fmi3_archive(archives, model):
    fmi2, fmi3 = archives[model]
    assert validate_fmu(str(fmi3)) == []
    md2 = fmpy.read_model_description(str(fmi2))
    md3 = fmpy.read_model_description(str(fmi3))
    assert md3.fmiVersion == "3.0"
    # instantiationToken is the FMI 2.0 guid: one binary checks both against the same value.
    assert md3.instantiationToken == md2.guid
    assert md3.coSimulation.modelIdentifier == md2.coSimulation.modelIdentifier == model


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_simulates_the_fmi3_archive_as_the_fmi2_one(archives, model, tmp_path):
    fmi2, fmi3 = archives[model]
    md2 = fmpy.read_model_description(str(fmi2))
    start, stop, step = experiment(md2)
    t = np.round(np.arange(start, stop + step / 2, step), 12)
    columns = inputs_table(md2, t)
    table = write_table(tmp_path / "in.csv", columns)
    outputs = [v.name for v in md2.modelVariables if v.causality == "output"]

    def run(path):
        return fmpy.simulate_fmu(
            str(path), fmi_type="CoSimulation", start_time=start, stop_time=stop,
            output_interval=step, input=read_csv(str(table)) if len(columns) > 1 else None,
            output=outputs,
        )

    r2, r3 = run(fmi2), run(fmi3)
    assert len(r3) == len(r2) == round((stop - start) / step) + 1
    assert any(np.any(r3[n] != r3[n][0]) for n in outputs), f"{model}: no output moved"
    for name in ["time", *outputs]:
        assert np.array_equal(r3[name], r2[name]), (
            f"{model}: {name} differs between FMI 3.0 and FMI 2.0 by "
            f"{np.max(np.abs(r3[name] - r2[name])):.3e}"
        )


def _plant_run(fmu, version, voltage, unzip):
    """The plant over the 90-degree move and a voltage pulse, 1 ms steps: every output at
    every communication point, through fmpy's slave class of `version`."""
    md = fmpy.read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    unzip = fmpy.extract(str(fmu), unzipdir=str(unzip))
    h, n = 1e-3, 1500
    if version == 2:
        s = FMU2Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="FlexibleLinkPiezo",
                      instanceName="v2")
        s.instantiate()
        s.setupExperiment(startTime=0.0, stopTime=n * h)
        s.enterInitializationMode()
        set_, get = s.setReal, s.getReal
    else:
        s = FMU3Slave(guid=md.guid, unzipDirectory=unzip, modelIdentifier="FlexibleLinkPiezo",
                      instanceName="v3")
        s.instantiate()
        s.enterInitializationMode(startTime=0.0, stopTime=n * h)
        set_, get = s.setFloat64, s.getFloat64
    s.exitInitializationMode()
    rows = []
    for k in range(n):
        t = k * h
        set_([vr["motor_acceleration"], vr["actuator_voltage"]],
             [float(cycloidal_acceleration(t)), voltage(t)])
        s.doStep(currentCommunicationPoint=t, communicationStepSize=h)
        rows.append(get([vr[o] for o in outputs]))
    state = s.getFMUState()
    serialized = bytes(s.serializeFMUState(state))
    s.freeFMUState(state)
    s.terminate()
    s.freeInstance()
    return outputs, np.array(rows), serialized


def test_the_plants_fmi3_cs_outputs_equal_its_fmi2_ones_bit_for_bit(archives, tmp_path):
    fmi2, fmi3 = archives["FlexibleLinkPiezo"]

    def pulse(t):
        return 50.0 * np.sin(np.pi * (t - 0.8) / 0.2) ** 2 if 0.8 <= t <= 1.0 else 0.0

    names2, y2, state2 = _plant_run(fmi2, 2, pulse, tmp_path / "fmi2")
    names3, y3, state3 = _plant_run(fmi3, 3, pulse, tmp_path / "fmi3")
    assert names3 == names2 and y3.shape == y2.shape == (1500, len(names2))
    strain = y2[:, names2.index("strain")]
    assert np.max(np.abs(strain)) > 1e-5, "the move bends the link"
    # Bit for bit: the same doubles, compared as integers.
    assert np.array_equal(y3.view(np.uint64), y2.view(np.uint64)), (
        f"max |FMI 3.0 - FMI 2.0| = {np.max(np.abs(y3 - y2)):.3e}"
    )
    # The FMU state after the same run serializes to the same versioned bytes.
    assert state3 == state2 and state3[:8] == b"FLPZSTAT"


def test_natural_frequency_is_one_array_variable_of_the_fmi2_elements(archives, tmp_path):
    fmi2, fmi3 = archives["FlexibleLinkPiezo"]
    md3 = fmpy.read_model_description(str(fmi3))
    nf = next(v for v in md3.modelVariables if v.name == "natural_frequency")
    assert nf.type == "Float64" and nf.valueReference == 20
    assert [int(d.start) for d in nf.dimensions] == [5]
    values = {}
    for version, path in [(2, fmi2), (3, fmi3)]:
        md = fmpy.read_model_description(str(path))
        unzip = fmpy.extract(str(path), unzipdir=str(tmp_path / f"fmi{version}"))
        cls = FMU2Slave if version == 2 else FMU3Slave
        s = cls(guid=md.guid, unzipDirectory=unzip, modelIdentifier="FlexibleLinkPiezo",
                instanceName=f"nf{version}")
        s.instantiate()
        if version == 2:
            s.setupExperiment(startTime=0.0)
            s.enterInitializationMode()
        else:
            s.enterInitializationMode(startTime=0.0)
        s.exitInitializationMode()
        if version == 2:
            values[version] = s.getReal([20, 21, 22, 23, 24])
        else:
            values[version] = s.getFloat64([20], nValues=5)
            # Element 2's value reference is no variable of the FMI 3.0 description.
            with pytest.raises(Exception, match="status 3"):
                s.getFloat64([21])
        s.terminate()
        s.freeInstance()
    assert values[3] == values[2]
    # The first natural frequency of Table I's link, about 9.6 Hz, and increasing.
    assert 9.0 < values[3][0] < 10.5 and values[3] == sorted(values[3])


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_runs_the_fmi3_archive_as_model_exchange_as_the_fmi2_one(archives, model, tmp_path):
    fmi2, fmi3 = archives[model]
    md2 = fmpy.read_model_description(str(fmi2))
    md3 = fmpy.read_model_description(str(fmi3))
    assert (md3.modelExchange is None) == (md2.modelExchange is None)
    if md3.modelExchange is None:
        # The binary refuses it too, not only fmpy's reading of the description.
        messages = []
        unzip = fmpy.extract(str(fmi3), unzipdir=str(tmp_path / "me"))
        fmu = FMU3Model(guid=md3.guid, unzipDirectory=unzip, modelIdentifier=model,
                        instanceName="me")
        with pytest.raises(Exception):
            fmu.instantiate(logMessage=lambda *args: messages.append(args[-1].decode()))
        assert any("Co-Simulation only" in m for m in messages), messages
        return
    start, stop, step = experiment(md2)
    stop = min(stop, start + 1.0)  # the plant's 20 states under CVode: one second is enough
    t = np.round(np.arange(start, stop + step / 2, step), 12)
    columns = inputs_table(md2, t)
    table = write_table(tmp_path / "in.csv", columns)
    outputs = [v.name for v in md2.modelVariables if v.causality == "output"]

    def run(path):
        return fmpy.simulate_fmu(
            str(path), fmi_type="ModelExchange", solver="CVode", start_time=start,
            stop_time=stop, output_interval=step,
            input=read_csv(str(table)) if len(columns) > 1 else None, output=outputs,
        )

    r2, r3 = run(fmi2), run(fmi3)
    assert len(r3) == len(r2) >= round((stop - start) / step) + 1
    assert any(np.any(r3[n] != r3[n][0]) for n in outputs), f"{model}: no output moved"
    # The same integrator on the same functions: the same numbers.
    for name in ["time", *outputs]:
        assert np.array_equal(r3[name], r2[name]), (
            f"{model}: {name} differs between FMI 3.0 and FMI 2.0 Model Exchange by "
            f"{np.max(np.abs(r3[name] - r2[name])):.3e}"
        )


def test_the_readme_fmi3_example_runs_and_matches_fmi2(archives, monkeypatch, capsys):
    """The README's FMI 3.0 snippet, as a user copies it: the array's value reference and
    dimension, and the peak strain of the FMI 2.0 archive under the same run."""
    fmi2, fmi3 = archives["FlexibleLinkPiezo"]
    readme = (REPO / "README.md").read_text()
    [code] = [b for b in re.findall(r"```python\n(.*?)```", readme, re.S) if "fmi3/" in b]
    code = code.replace("target/fmu/fmi3/FlexibleLinkPiezo.fmu", str(fmi3))
    monkeypatch.chdir(REPO)
    exec(compile(code, "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert "FMI 3.0 natural_frequency: vr 20 elements [5]" in out, out
    m = re.search(r"FMI 3.0 peak \|strain\|: (\S+)", out)
    assert m, out
    ref = fmpy.simulate_fmu(str(fmi2), stop_time=0.5, output_interval=1e-3,
                            start_values={"actuator_voltage": 20.0}, output=["strain"])
    peak = float(np.max(np.abs(ref["strain"])))
    assert peak > 1e-6 and float(m.group(1)) == peak

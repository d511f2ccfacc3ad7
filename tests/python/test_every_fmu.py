"""Every FMU of the workspace through fmpy's validate_fmu and simulate_fmu and through fmi-sim,
each run as its description makes valid: the DefaultExperiment's start, stop and step (the
controller's step a whole multiple of its sample_period), every Real input a smooth signal
inside its declared bounds.

The FMUs are the workspace members whose Cargo.toml declares [package.metadata.fmu] (as
`cargo fmu build` finds them): none is named here. `cargo fmu build` packs them into
target/fmu/<modelIdentifier>.fmu; the fixture runs it when one is missing.

The independent truth of a run is the other master: fmpy and fmi-sim drive the same binary with
the same input samples, so their outputs agree to rounding (within 1e-6 of each output's peak,
as in test_other_masters.py); and the time axis is the DefaultExperiment's.
"""

import glob
import math
import subprocess
import tomllib
from pathlib import Path

import fmpy
from fmpy.validation import validate_fmu
import numpy as np
import pytest
from fmpy.util import read_csv

from conftest import REPO, _target_dir
from test_other_masters import fmi_sim_path, run_fmi_sim, write_table

TOL = 1e-6  # of each output's peak


def discovered_model_identifiers():
    """The model identifiers of the workspace members that declare [package.metadata.fmu]."""
    workspace = tomllib.loads((REPO / "Cargo.toml").read_text())["workspace"]
    found = []
    for pattern in workspace["members"]:
        for member in sorted(glob.glob(str(REPO / pattern))):
            manifest = Path(member) / "Cargo.toml"
            if not manifest.is_file():
                continue
            meta = tomllib.loads(manifest.read_text()).get("package", {}).get("metadata", {})
            if "fmu" in meta:
                found.append(meta["fmu"]["model-identifier"])
    return sorted(set(found))


MODELS = discovered_model_identifiers()


@pytest.fixture(scope="session")
def packed():
    """target/fmu/<id>.fmu of every discovered FMU, packed by `cargo fmu build` if one is
    missing."""
    fmu_dir = _target_dir() / "fmu"
    paths = {m: fmu_dir / f"{m}.fmu" for m in MODELS}
    if not all(p.is_file() for p in paths.values()):
        subprocess.run(["cargo", "fmu", "build"], cwd=REPO, check=True)
    for m, p in paths.items():
        assert p.is_file(), f"{p} was not written by `cargo fmu build`"
    return paths


def test_the_workspace_s_fmus_are_found_and_packed(packed):
    # The plant, the controller and the motion profile, found from the manifests.
    assert len(MODELS) >= 3, MODELS
    assert "FlexibleLinkPiezo" in MODELS
    on_disk = {Path(p).stem for p in glob.glob(str(_target_dir() / "fmu" / "*.fmu"))}
    assert set(MODELS) <= on_disk, f"packed: {sorted(on_disk)}, discovered: {MODELS}"


def experiment(md):
    """(start, stop, step) of the DefaultExperiment, the step checked a whole multiple of
    every fixed parameter named *sample_period* (what the controller refuses otherwise)."""
    de = md.defaultExperiment
    assert de is not None and de.stopTime and de.stepSize, f"{md.modelName}: no DefaultExperiment"
    start, stop, step = float(de.startTime or 0.0), float(de.stopTime), float(de.stepSize)
    for v in md.modelVariables:
        if "sample_period" in v.name and v.start is not None:
            ratio = step / float(v.start)
            assert abs(ratio - round(ratio)) < 1e-9 and round(ratio) >= 1, (
                f"{md.modelName}: step {step} is not a whole multiple of {v.name} = {v.start}"
            )
    return start, stop, step


def input_signal(v, t):
    """A smooth signal for Real input `v` inside its declared bounds: start + a sine."""
    start = float(v.start) if v.start is not None else 0.0
    lo = float(v.min) if v.min is not None else -math.inf
    hi = float(v.max) if v.max is not None else math.inf
    amplitude = min(1.0, (hi - start) / 2, (start - lo) / 2)
    if not amplitude > 0:
        amplitude = 0.0
    return start + amplitude * np.sin(2 * np.pi * 2.0 * t)


def inputs_table(md, t):
    columns = {"time": t}
    for v in md.modelVariables:
        if v.causality == "input" and v.type == "Real":
            columns[v.name] = input_signal(v, t)
    return columns


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_validates_the_fmu(packed, model):
    problems = validate_fmu(str(packed[model]))
    assert problems == [], f"{model}: {problems}"


@pytest.mark.parametrize("model", MODELS)
def test_fmpy_and_fmi_sim_run_the_default_experiment_alike(packed, model, tmp_path):
    path = packed[model]
    md = fmpy.read_model_description(str(path))
    start, stop, step = experiment(md)
    t = np.round(np.arange(start, stop + step / 2, step), 12)
    columns = inputs_table(md, t)
    table = write_table(tmp_path / "in.csv", columns)
    outputs = [v.name for v in md.modelVariables if v.causality == "output"]
    assert outputs, f"{model} declares no output"
    ref = fmpy.simulate_fmu(
        str(path), start_time=start, stop_time=stop, output_interval=step,
        input=read_csv(str(table)) if len(columns) > 1 else None, output=outputs,
    )
    # The DefaultExperiment's time axis, every output finite.
    assert len(ref) == round((stop - start) / step) + 1
    assert ref["time"][-1] == pytest.approx(stop)
    for name in outputs:
        assert np.all(np.isfinite(ref[name])), f"{model}: {name} is not finite"
    assert any(np.any(ref[n] != ref[n][0]) for n in outputs), f"{model}: no output moved"

    fmi_sim = fmi_sim_path()
    if fmi_sim is None:
        pytest.skip("fmi-sim is not installed (`cargo install fmi-sim --version 0.7.0 --locked`)")
    sim = run_fmi_sim(fmi_sim, path, table, tmp_path / "out.csv", stop=stop, step=step)
    assert len(sim) == len(ref)
    assert np.max(np.abs(sim["time"] - ref["time"])) < 1e-9
    for name in outputs:
        peak = np.max(np.abs(ref[name]))
        d = np.max(np.abs(sim[name] - ref[name])) / peak if peak > 0 else np.max(np.abs(sim[name]))
        assert d <= TOL, f"{model}: {name} differs between fmi-sim and fmpy by {d:.2e} of the peak"

"""The flexlink_piezo wheel (scripts/wheel.sh) as a user meets it.

A fresh venv gets `pip install` of the wheel and nothing else; then, from an empty directory
(no checkout, no target/fmu, no PYTHONPATH), `python -m flexlink_piezo info`, the README's
Python snippets of "Parameter studies" (a 4-point sweep on a LocalCluster among them), the
command line's sweep and `run_system()` run, and their results are compared with the
repository's own runs of target/fmu's files from the checkout's sources.

scripts/test.sh builds the wheel after `cargo fmu build` and sets
FLEXIBLE_LINK_PIEZO_REQUIRE_WHEEL (a missing wheel then fails instead of skipping) and
FLEXIBLE_LINK_PIEZO_WHEELHOUSE (the pinned wheels it installed .venv from: the fresh venv
installs the wheel's dependencies from there, offline, so this downloads nothing).
"""

import email.parser
import hashlib
import os
import re
import subprocess
import sys
import time
import tomllib
import zipfile
from pathlib import Path

import fmpy
import numpy as np
import pandas as pd
import pytest
from packaging.requirements import Requirement

from conftest import REPO, _target_dir

# Variables that would make the fresh venv's Python see something a user's does not; and
# PYTHONDONTWRITEBYTECODE, which would make each of its processes compile every module again
# (the venv is installed without compiling, see `venv`).
_LEAKS = ("PYTHONPATH", "VIRTUAL_ENV", "PYTHONHOME", "FLEXIBLE_LINK_PIEZO_FMU",
          "FLEXIBLE_LINK_SYSTEM_SSP", "PYTHONDONTWRITEBYTECODE")


def _sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def _workspace_version() -> str:
    with open(REPO / "Cargo.toml", "rb") as f:
        return tomllib.load(f)["package"]["version"]


def _packed_files() -> dict[str, Path]:
    """What `cargo fmu build` packed: every target/fmu/*.fmu and *.ssp."""
    folder = _target_dir() / "fmu"
    return {p.name: p for p in sorted(folder.glob("*")) if p.suffix in (".fmu", ".ssp")}


@pytest.fixture(scope="module")
def wheel_file():
    wheels = sorted((_target_dir() / "wheels").glob("flexlink_piezo-*.whl"))
    if not wheels:
        message = "no target/wheels/flexlink_piezo-*.whl: run scripts/wheel.sh"
        if os.environ.get("FLEXIBLE_LINK_PIEZO_REQUIRE_WHEEL"):
            pytest.fail(message)
        pytest.skip(message)
    assert len(wheels) == 1, f"more than one wheel: {wheels}"
    return wheels[0]


def _clean_env() -> dict[str, str]:
    return {k: v for k, v in os.environ.items() if k not in _LEAKS}


@pytest.fixture(scope="module")
def venv(wheel_file, tmp_path_factory):
    """The fresh venv's python, the wheel installed; prints how long making it took.

    The venv has no pip of its own (this interpreter's pip installs into it, `--python`: what
    is installed is the same, and ensurepip's copy of pip costs seconds), and pip does not
    byte-compile what it installs (`--no-compile`: Python compiles each module when it is
    first imported; compiling all 50-odd packages ahead took 46 s of the install's 63 s)."""
    root = tmp_path_factory.mktemp("venv")
    started = time.monotonic()
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(root)], check=True,
                   env=_clean_env())
    python = root / "bin" / "python"
    pip = [sys.executable, "-m", "pip", "--python", str(python), "install", "--quiet",
           "--disable-pip-version-check", "--no-compile"]
    wheelhouse = os.environ.get("FLEXIBLE_LINK_PIEZO_WHEELHOUSE")
    if wheelhouse:
        pip += ["--no-index", "--find-links", wheelhouse]
    subprocess.run([*pip, str(wheel_file)], check=True, env=_clean_env())
    print(f"\nfresh venv with {wheel_file.name}: {time.monotonic() - started:.1f} s")
    return python


def _run(python, code_or_args, cwd, timeout=600):
    """Runs the fresh venv's python in `cwd` (a script's text, or module arguments)."""
    args = ["-c", code_or_args] if isinstance(code_or_args, str) else code_or_args
    r = subprocess.run([str(python), *args], cwd=cwd, env=_clean_env(), capture_output=True,
                       text=True, timeout=timeout)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r.stdout


def _in_checkout(code: str) -> str:
    """Runs `code` on the checkout's sources (python/ on PYTHONPATH, nothing bundled) in the
    repository root, where the defaults are target/fmu's files."""
    env = {**_clean_env(), "PYTHONPATH": str(REPO / "python")}
    r = subprocess.run([sys.executable, "-c", code], cwd=REPO, env=env, capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, f"exit {r.returncode}\n{r.stdout}\n{r.stderr}"
    return r.stdout


def test_the_wheel_s_metadata_tag_and_files(wheel_file):
    with zipfile.ZipFile(wheel_file) as z:
        names = z.namelist()
        info = next(n.split("/")[0] for n in names if n.endswith(".dist-info/METADATA"))
        meta = email.parser.Parser().parsestr(z.read(f"{info}/METADATA").decode())
        wheel = email.parser.Parser().parsestr(z.read(f"{info}/WHEEL").decode())
        bundled = {n.rsplit("/", 1)[1]: _sha256(z.read(n))
                   for n in names if n.startswith("flexlink_piezo/fmus/")}
        stamped = z.read("flexlink_piezo/VERSION").decode().strip()
        modules = {n.rsplit("/", 1)[1]: _sha256(z.read(n))
                   for n in names if re.fullmatch(r"flexlink_piezo/\w+\.py", n)}
    version = _workspace_version()
    assert meta["Name"] == "flexlink_piezo" and meta["Version"] == version == stamped
    assert wheel_file.name == f"flexlink_piezo-{version}-py3-none-linux_x86_64.whl"
    assert wheel.get_all("Tag") == ["py3-none-linux_x86_64"]
    assert meta["Summary"] and meta["License-Expression"] == "MIT OR Apache-2.0"
    assert meta["Requires-Python"] == ">=3.11"
    assert meta["Description-Content-Type"] == "text/markdown" and "FMU" in meta.get_payload()
    classifiers = meta.get_all("Classifier")
    assert "Operating System :: POSIX :: Linux" in classifiers
    assert not any(c.startswith("License ::") for c in classifiers)  # the expression says it
    assert meta.get_all("Project-URL") is None  # there are none to give
    # The dependencies are python/pyproject.toml's, no more and no fewer.
    with open(REPO / "python" / "pyproject.toml", "rb") as f:
        declared = tomllib.load(f)["project"]["dependencies"]
    as_set = lambda reqs: {(r.name, r.specifier) for r in map(Requirement, reqs)}  # noqa: E731
    assert as_set(meta.get_all("Requires-Dist")) == as_set(declared)
    # Exactly what `cargo fmu build` packed, byte for byte (a stale wheel fails here).
    packed = {name: _sha256(p.read_bytes()) for name, p in _packed_files().items()}
    assert {"FlexibleLinkPiezo.fmu", "FlexibleLinkSystem.ssp"} <= packed.keys()
    assert bundled == packed
    # And the package's modules are the checkout's.
    sources = {p.name: _sha256(p.read_bytes())
               for p in (REPO / "python" / "flexlink_piezo").glob("*.py")}
    assert modules == sources


def test_info_names_the_version_and_every_bundled_fmu(venv, tmp_path):
    out = _run(venv, ["-m", "flexlink_piezo", "info"], tmp_path)
    site = venv.parents[1]
    assert out.splitlines()[0].startswith(f"flexlink_piezo {_workspace_version()} at {site}")
    for name, path in _packed_files().items():
        line = next((ln for ln in out.splitlines() if ln.strip().startswith(f"{name}:")), None)
        assert line is not None, f"{name} not listed:\n{out}"
        if name.endswith(".fmu"):
            md = fmpy.read_model_description(str(path))
            assert f"FMI {md.fmiVersion}, GUID {md.guid}" in line, line
    # The defaults are the bundled files, inside the venv.
    defaults = re.findall(r"^  (\S+): (\S+) \((\w+)\)$", out, re.M)
    assert [(n, o) for n, _, o in defaults] == [("FlexibleLinkPiezo.fmu", "bundled"),
                                                 ("FlexibleLinkSystem.ssp", "bundled")]
    assert all(Path(p).is_relative_to(site) for _, p, _ in defaults), defaults


def _readme_snippets() -> str:
    """The ```python blocks of the README's "Parameter studies" section, in order."""
    text = (REPO / "README.md").read_text()
    section = text.split("\n## Parameter studies\n", 1)[1].split("\n## ", 1)[0]
    blocks = re.findall(r"```python\n(.*?)```", section, re.S)
    assert len(blocks) >= 2, "the section's Python snippets were not found"
    return "\n".join(blocks)


def test_the_readme_snippets_run_from_an_empty_directory(venv, tmp_path):
    _run(venv, _readme_snippets(), tmp_path)
    table = pd.read_parquet(tmp_path / "gains.parquet")
    assert len(table) == 4 and (table["error"] == "").all(), table
    # The same points and scenario (the snippet's) run one by one by the checkout's sources on
    # target/fmu's plant: the LocalCluster sweep of the bundled FMU gives the same bits.
    gains, serial = tmp_path / "gains.parquet", tmp_path / "serial.parquet"
    _in_checkout(
        "import pandas as pd, flexlink_piezo as fl\n"
        f"points = pd.read_parquet({str(gains)!r})[['Kp', 'link_area_moment']]\n"
        "t = fl.sweep_serial(points, scenario=fl.Scenario(stop_time=5.0, move_duration=0.5))\n"
        f"t.to_parquet({str(serial)!r})\n"
    )
    pd.testing.assert_frame_equal(table, pd.read_parquet(serial), check_exact=True)


def test_the_package_description_s_snippet_runs(venv, tmp_path):
    # python/README.md is the package's description on an index: its example, as printed.
    text = (REPO / "python" / "README.md").read_text()
    (snippet,) = re.findall(r"```python\n(.*?)```", text, re.S)
    out = _run(venv, snippet, tmp_path)
    assert out.count("peak_abs_strain") == 2, out


def test_the_command_line_sweeps_the_bundled_fmu(venv, tmp_path):
    out = _run(venv, ["-m", "flexlink_piezo", "sweep", "--param", "Kp=0,600", "--stop-time",
                      "1.0", "--move-duration", "0.5", "--out", "cli.parquet", "--no-progress"],
               tmp_path)
    assert "2 runs, 0 failed" in out, out
    table = pd.read_parquet(tmp_path / "cli.parquet")
    assert (tmp_path / "cli_peak_abs_strain.png").is_file()
    # Feedback changes the run, so both points ran with the gain asked for.
    assert table["peak_abs_strain"].nunique() == 2 and (table["peak_abs_strain"] > 0).all()


def test_run_system_gives_the_checkout_s_run(venv, tmp_path):
    code = ("import sys, flexlink_piezo as fl\n"
            "fl.run_system().to_parquet(sys.argv[1])\n")
    _run(venv, ["-c", code, "installed.parquet"], tmp_path)
    installed = pd.read_parquet(tmp_path / "installed.parquet")
    checkout = tmp_path / "checkout.parquet"
    _in_checkout(f"import flexlink_piezo as fl\nfl.run_system().to_parquet({str(checkout)!r})\n")
    reference = pd.read_parquet(checkout)
    pd.testing.assert_frame_equal(installed, reference, check_exact=True)
    peak = float(np.abs(installed["strain"]).max())
    print(f"\nrun_system() from the wheel: peak |strain| = {peak * 1e6:.1f} microstrain")
    assert peak > 0


# ---- the lookup order and the workers' check, on the package this pytest imports -------------

def test_defaults_take_the_environment_then_the_bundle_then_the_checkout(monkeypatch, tmp_path):
    from flexlink_piezo import bundle, default_fmu

    variable = "FLEXIBLE_LINK_PIEZO_FMU"
    monkeypatch.delenv(variable, raising=False)
    monkeypatch.setattr(bundle, "bundled", lambda name: None)
    assert bundle.locate("X.fmu", variable) == (Path("target/fmu/X.fmu"), "checkout")
    assert default_fmu() == Path("target/fmu/FlexibleLinkPiezo.fmu")
    monkeypatch.setattr(bundle, "bundled", lambda name: tmp_path / name)
    assert bundle.locate("X.fmu", variable) == (tmp_path / "X.fmu", "bundled")
    assert default_fmu() == tmp_path / "FlexibleLinkPiezo.fmu"
    monkeypatch.setenv(variable, str(tmp_path / "given.fmu"))
    assert bundle.locate("X.fmu", variable) == (tmp_path / "given.fmu", "environment")
    assert default_fmu() == tmp_path / "given.fmu"


def test_info_from_a_checkout_s_sources_says_nothing_is_bundled(monkeypatch):
    from flexlink_piezo import bundle, info

    monkeypatch.setattr(bundle, "bundled", lambda name: None)
    monkeypatch.setattr(info, "bundled_files", lambda: {})
    monkeypatch.delenv("FLEXIBLE_LINK_PIEZO_FMU", raising=False)
    monkeypatch.delenv("FLEXIBLE_LINK_SYSTEM_SSP", raising=False)
    text = info.report()
    assert "bundled files: none" in text
    assert "  FlexibleLinkPiezo.fmu: target/fmu/FlexibleLinkPiezo.fmu (checkout" in text


def test_a_missing_checkout_default_says_how_to_get_one(monkeypatch, tmp_path):
    import flexlink_piezo as fl
    from flexlink_piezo import bundle

    monkeypatch.delenv("FLEXIBLE_LINK_SYSTEM_SSP", raising=False)
    monkeypatch.setattr(bundle, "bundled", lambda name: None)
    monkeypatch.chdir(tmp_path)
    with pytest.raises(FileNotFoundError, match=r"bundles no FMUs .*scripts/wheel\.sh"):
        fl.run_system()


def test_a_worker_whose_bundled_fmu_differs_refuses_naming_both_versions(monkeypatch, fmu_file):
    import importlib

    sweep_module = importlib.import_module("flexlink_piezo.sweep")
    source = ("bundled", "FlexibleLinkPiezo.fmu")
    monkeypatch.setattr(sweep_module, "bundled", lambda name: fmu_file)
    version = sweep_module.version()
    with pytest.raises(RuntimeError, match=(
        rf"bundled with flexlink_piezo {re.escape(version)} at .* is not the client's "
        r"\(SHA-256 .* from flexlink_piezo 9\.9\.9\)"
    )):
        sweep_module._worker_plant(source, "0" * 64, "9.9.9")
    # The same file, by its true digest, is taken.
    digest = hashlib.sha256(fmu_file.read_bytes()).hexdigest()
    assert sweep_module._worker_plant(source, digest, version).path == fmu_file.resolve()
    # A worker running a checkout's sources has nothing bundled.
    monkeypatch.setattr(sweep_module, "bundled", lambda name: None)
    with pytest.raises(RuntimeError, match="bundles no FlexibleLinkPiezo.fmu"):
        sweep_module._worker_plant(source, "1" * 64, "9.9.9")

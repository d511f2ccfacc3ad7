"""Golden test: the figures `cargo fmu demo` writes to results.json, recomputed from the traces it
writes beside them with `flexlink_piezo.metrics`, an implementation of docs/METRICS.md separate
from the Rust crate `run-metrics` the demo uses; and the report's tables against results.json.

Every run of studies 3, 4, 5 (every fifth gain) and 7 (the comparison and the authority sweep) is
recomputed; each figure must agree to 1e-12 relative (the two sum the squares in the same order,
so in practice they agree exactly).
"""

import json
import importlib
import math
import os
import re
import subprocess
from pathlib import Path

import numpy as np
import pytest

from conftest import REPO, _target_dir

fl = pytest.importorskip("flexlink_piezo")
# The module, not the package's `metrics` function of the same name.
m = importlib.import_module("flexlink_piezo.metrics")

REL = 1e-12


@pytest.fixture(scope="module")
def demo(fmu_file, tmp_path_factory):
    """(folder, results.json parsed) of `cargo fmu demo`: target/demo if its results.json is
    newer than the FMU, else a fresh run of the demo on this FMU (about a minute)."""
    out = _target_dir() / "demo"
    results = out / "results.json"
    if not (results.is_file() and results.stat().st_mtime > fmu_file.stat().st_mtime):
        if os.environ.get("FLEXLINK_SKIP_DEMO"):
            pytest.skip("no up-to-date target/demo/results.json and FLEXLINK_SKIP_DEMO is set")
        out = tmp_path_factory.mktemp("demo")
        subprocess.run(["cargo", "fmu", "demo", "--fmu", str(fmu_file), "--out", str(out)],
                       cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    return out, json.loads((out / "results.json").read_text())


def _trace(out: Path, trace: dict):
    n, h = trace["samples"], trace["step_s"]
    # t_k = k·h, as the demo computes it (an integer times h, never accumulated).
    t = np.arange(n, dtype=float) * h
    strain = np.fromfile(out / trace["strain"], dtype="<f8")
    voltage = None if trace["voltage"] is None else np.fromfile(out / trace["voltage"], dtype="<f8")
    assert strain.size == n and (voltage is None or voltage.size == n), trace
    return t, strain, voltage


def _same(python, rust, what):
    if rust is None or python is None:
        assert python is None and rust is None, (what, python, rust)
    elif math.isnan(rust):
        assert math.isnan(python), (what, python, rust)
    else:
        assert python == pytest.approx(rust, rel=REL, abs=0), what


def _check_run(out: Path, run: dict, what: str):
    t, strain, voltage = _trace(out, run["trace"])
    _same(m.peak(strain), run["peak_abs_strain"], f"{what}: peak")
    _same(m.signed_peak(strain), run["signed_peak_strain"], f"{what}: signed peak")
    _same(m.settling_time(t, strain, run["settling_reference_strain"]), run["settling_time_s"],
          f"{what}: settling")
    _same(m.residual_rms(t, strain, run["move_end_s"]), run["residual_rms_strain"],
          f"{what}: residual RMS")
    if voltage is not None:
        _same(m.max_voltage(voltage), run["max_voltage_v"], f"{what}: max voltage")
        _same(m.saturation_time(voltage, run["trace"]["step_s"], run["voltage_limit_v"]),
              run["saturation_time_s"], f"{what}: saturation")
    return t, strain, voltage


def _runs(results: dict):
    """(label, run) of every run results.json holds, study by study."""
    for row in results["study3"]["rows"]:
        for model in ("model1", "model2"):
            yield f"3 {row['profile']} {row['set']} {model}", row[model]
    for row in results["study4"]["rows"]:
        yield f"4 {row['set']} {row['driver']} {row['kp_nm']}", row["run"]
    for driver, kp, run in results["study5"]["runs"]:
        yield f"5 {driver} {kp}", run
    for row in results["study7"]["rows"]:
        yield f"7 {row['set']} {row['motion']} {row['law']}", row["run"]
    for row in results["study7"]["authority"]:
        yield f"7b {row['set']} {row['rule']} {row['factor']}", row["run"]


def test_every_study_is_in_the_results(demo):
    _, results = demo
    counts = {s: 0 for s in ("3", "4", "5", "7", "7b")}
    for label, _ in _runs(results):
        counts[label.split()[0]] += 1
    # 2 profiles × 2 sets × 2 models; 2 sets × (1 + 2 drivers × 3 gains); 2 drivers × 7 gains;
    # 2 sets × 2 moves × 6 laws; 2 sets × 2 rules × 10 factors.
    assert counts == {"3": 8, "4": 14, "5": 14, "7": 24, "7b": 40}, counts


def test_python_metrics_recompute_every_figure_of_every_study(demo):
    out, results = demo
    checked = 0
    for label, run in _runs(results):
        _check_run(out, run, label)
        checked += 1
    assert checked == 100


def test_study_figures_derived_from_the_runs_agree(demo):
    out, results = demo
    s4 = results["study4"]["rows"]
    for row in s4:
        unc = next(r for r in s4 if r["set"] == row["set"] and r["driver"] == "none")
        peak = abs(row["run"]["signed_peak_strain"])
        unc_peak = abs(unc["run"]["signed_peak_strain"])
        assert row["reduction_percent"] == pytest.approx((1 - peak / unc_peak) * 100, rel=REL)
        assert row["run"]["settling_reference_strain"] == unc["run"]["signed_peak_strain"]
        # The P law asks (Kp/d1)·ε, d1 = 1e-3 N·m/V.
        assert row["peak_request_v"] == pytest.approx(row["kp_nm"] / 1e-3 * peak, rel=REL)
    s5 = results["study5"]
    for driver, kp, run in s5["runs"]:
        i = s5["kp_nm"].index(kp)
        assert dict(s5["peak_abs_strain"])[driver][i] == run["peak_abs_strain"]
        assert dict(s5["settling_time_s"])[driver][i] == run["settling_time_s"]
    for row in results["study7"]["authority"]:
        if math.isfinite(row["cut_percent"] or math.nan):
            cut = (1 - row["run"]["peak_abs_strain"] / row["open_peak_abs_strain"]) * 100
            assert row["cut_percent"] == pytest.approx(cut, rel=REL, abs=1e-12)


def _report_row(report: str, cells_re: str) -> list[str]:
    found = re.search(r"^\|\s*" + cells_re + r".*$", report, re.M)
    assert found, cells_re
    return [c.strip() for c in found.group(0).strip("|").split("|")]


def test_the_reports_tables_print_the_results(demo):
    """The parity of the report and results.json: the tables' cells are the figures, rounded."""
    out, results = demo
    report = (out / "report.md").read_text()
    for row in results["study3"]["rows"]:
        cells = _report_row(report, rf"{row['profile']}\s*\|\s*{re.escape(row['set'])}\s*\|")
        assert cells[2] == f"{row['duration_s']:.4f}"
        assert cells[4] == f"{row['model1']['signed_peak_strain'] * 1e6:.1f}"
        assert cells[5] == f"{row['model2']['signed_peak_strain'] * 1e6:.1f}"
    names = {"none": "none", "one_sided": "one-sided", "both_sides": "both sides"}
    for row in results["study4"]["rows"]:
        kp = "0" if row["driver"] == "none" else f"{row['kp_nm']:g}"
        cells = _report_row(
            report, rf"{re.escape(row['set'])}\s*\|\s*{names[row['driver']]}[^|]*\|\s*{kp}\s*\|")
        run = row["run"]
        assert cells[3] == f"{run['signed_peak_strain'] * 1e6:.1f}"
        settle = run["settling_time_s"]
        assert cells[5] == (f"{settle:.2f}" if settle is not None else "> 60")
        assert cells[6] == f"{row['peak_request_v']:.0f}"
    for row in results["study7"]["rows"]:
        cells = _report_row(report, rf"{re.escape(row['set'])}\s*\|\s*{re.escape(row['motion'])}"
                                    rf"\s*\|\s*{re.escape(row['law'])}\s*\|")
        run = row["run"]
        assert cells[4] == f"{run['peak_abs_strain'] * 1e6:.1f}"
        settle = run["settling_time_s"]
        assert cells[5] == (f"{settle:.2f}" if settle is not None else "> 30")
        assert cells[6] == f"{run['residual_rms_strain'] * 1e6:.1f}"
        assert cells[7] == f"{run['max_voltage_v']:.0f}"
        assert cells[8] == f"{run['saturation_time_s']:.3f}"

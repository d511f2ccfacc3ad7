"""Golden test: the figures `cargo fmu demo` writes to results.json, recomputed from the traces it
writes beside them with `flexlink_piezo.metrics`, an implementation of docs/METRICS.md separate
from the Rust crate `run-metrics` the demo uses; and the figures of the studies without traces
(1, 2, 6, 8) against what they must satisfy. Everything is read from results.json (the report
is written from the same results, so nothing here parses report.md).

Every run of studies 3, 4, 5 (every fifth gain), 7 (the comparison and the authority sweep) and
9 (the servo runs the design check accepted and the prescribed move) is recomputed; each figure must agree to 1e-12 relative (the two sum the squares in the same order,
so in practice they agree exactly).
"""

import json
import importlib
import math
import os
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
    for set_name, run in results["study7"]["authority_open"]:
        yield f"7o {set_name}", run
    for row in results["study9"]["rows"]:
        yield f"9 {row['hub_inertia_kg_m2']} {row['ppf']} {row['bandwidth_hz']}", row["run"]
    for row in results["study9"]["prescribed"]:
        yield f"9p {row['ppf']}", row["run"]


def test_every_study_is_in_the_results(demo):
    _, results = demo
    counts = {s: 0 for s in ("3", "4", "5", "7", "7b", "7o", "9", "9p")}
    for label, _ in _runs(results):
        counts[label.split()[0]] += 1
    # 2 profiles × 2 sets × 2 models; 2 sets × (1 + 2 drivers × 3 gains); 2 drivers × 7 gains;
    # 2 sets × 2 moves × 6 laws; 2 sets × 2 rules × 10 factors; the sweep's open loop per set;
    # 2 hubs × 2 PPF settings × 5 servo bandwidths less the bare hub's 10, 20 and 50 Hz the
    # servo refuses (its bound is 6.18 Hz there); the prescribed move with and without PPF.
    assert counts == {"3": 8, "4": 14, "5": 14, "7": 24, "7b": 40, "7o": 2, "9": 14, "9p": 2}, counts
    assert len(results["study9"]["refused"]) == 6


def test_python_metrics_recompute_every_figure_of_every_study(demo):
    out, results = demo
    checked = 0
    for label, run in _runs(results):
        _check_run(out, run, label)
        checked += 1
    assert checked == 118


def test_study9_runs_exactly_the_designs_below_the_servo_s_bound(demo):
    """The sampled loop's bound ωb·T < min(4ζ, (J_N/J)/ζ), recomputed here from each hub's J and
    J_N and the servo's ζ: every run lies below it, every refusal at or above it and names the
    instability; and the PPF frequencies: each hub's coupled first mode against the clamped one."""
    _, results = demo
    s9 = results["study9"]
    zeta, period = s9["damping_ratio"], 1e-3
    for hub in s9["hubs"]:
        ratio = hub["high_frequency_inertia_kg_m2"] / hub["servo_inertia_kg_m2"]
        bound = min(4 * zeta, ratio / zeta) / (2 * math.pi * period)
        assert hub["bandwidth_bound_hz"] == pytest.approx(bound, rel=REL)
        mine = lambda r: r["hub_inertia_kg_m2"] == hub["hub_inertia_kg_m2"]
        assert all(r["bandwidth_hz"] < bound for r in s9["rows"] if mine(r))
        refused = [r for r in s9["refused"] if mine(r)]
        assert all(r["bandwidth_hz"] >= bound and "unstable" in r["message"] for r in refused)
        assert all(r["failure"] is None for r in s9["rows"] if mine(r))
    # The torque-driven bare hub's link rings at the coupled frequency, far above the clamped one
    # the prescribed runs' filter keeps; a heavy rotor brings it back near the clamped one.
    bare, rotor = s9["hubs"]
    assert bare["natural_frequency_hz"] > 2.5 * s9["prescribed_ppf_frequency_hz"]
    assert rotor["natural_frequency_hz"] == pytest.approx(s9["prescribed_ppf_frequency_hz"], rel=0.02)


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
    opens = dict(results["study7"]["authority_open"])
    for row in results["study7"]["authority"]:
        assert row["open_peak_abs_strain"] == opens[row["set"]]["peak_abs_strain"]
        if math.isfinite(row["cut_percent"] or math.nan):
            cut = (1 - row["run"]["peak_abs_strain"] / row["open_peak_abs_strain"]) * 100
            assert row["cut_percent"] == pytest.approx(cut, rel=REL, abs=1e-12)


def test_every_study_has_its_figures(demo):
    _, results = demo
    missing = [f"study{k}" for k in range(1, 10) if not results.get(f"study{k}")]
    assert not missing, missing


def test_study1_calibration_meets_its_target(demo):
    _, results = demo
    s1 = results["study1"]
    table1, calibrated = s1["sets"]
    hz = {(f["set"], f["model"]): f["frequency_hz"] for f in s1["frequencies"]}
    target, tol = s1["calibration_target_hz"], s1["calibration_tolerance"]
    assert abs(hz[(calibrated["name"], 1)][0] / target - 1) < tol
    assert hz[(calibrated["name"], 1)][0] == s1["calibrated_f1_hz"]
    if s1["calibration_updates"] == 1:
        # One update Iz <- Iz·(target/f1)² from Table I's f1.
        ratio = (target / hz[(table1["name"], 1)][0]) ** 2
        assert calibrated["link_area_moment_m4"] == pytest.approx(
            table1["link_area_moment_m4"] * ratio, rel=REL)
    for (_, model), f in hz.items():
        assert len(f) == 5 and all(a < b for a, b in zip(f, f[1:])), (model, f)
    # A softer link lowers every frequency; the actuator's stiffness raises Model II's.
    for model in (1, 2):
        assert all(c < t for c, t in zip(hz[(calibrated["name"], model)],
                                          hz[(table1["name"], model)]))
    assert hz[(calibrated["name"], 2)][0] > hz[(calibrated["name"], 1)][0]


def test_study2_spectral_peaks_sit_at_the_eigenfrequencies(demo):
    _, results = demo
    s2 = results["study2"]
    alpha = s2["stiffness_damping_s"]
    for entry in s2["sets"]:
        eigen = entry["eigen_hz"]
        # ζ = αωₙ/2 of stiffness-proportional damping.
        for f, zeta in zip(eigen, entry["damping_ratio"]):
            assert zeta == pytest.approx(alpha * 2 * math.pi * f / 2, rel=REL)
        peaks = [p["frequency_hz"] for p in entry["peaks"]]
        assert peaks == sorted(peaks)
        # Mode 1 is lightly damped: its peak is on the eigenfrequency within a bin.
        assert abs(peaks[0] - eigen[0]) < s2["bin_hz"], (entry["set"]["name"], peaks, eigen)
        for f in peaks[1:]:
            assert min(abs(f / e - 1) for e in eigen) < 0.05, (entry["set"]["name"], f, eigen)


def test_study6_softening_crosses_zero_at_omega1(demo):
    _, results = demo
    s6 = results["study6"]
    w1 = s6["omega1_rad_s"]
    assert w1 == pytest.approx(2 * math.pi * s6["f1_at_rest_hz"], rel=REL)
    # Without stiffening every eigenvalue drops by exactly θ̇²: f₁ = 0 at θ̇ = ω₁.
    assert s6["softening_zero_speed_rad_s"] == pytest.approx(w1, rel=1e-3)
    speeds = s6["hub_speed_rad_s"]
    soft_f1 = s6["softening_hz"][0]
    for w, f in zip(speeds, soft_f1):
        if f > 0:
            closed = math.sqrt(max(w1 * w1 - w * w, 0.0)) / (2 * math.pi)
            assert f == pytest.approx(closed, rel=1e-3, abs=1e-3), (w, f, closed)
    assert s6["stiffened_f1_top_hz"] > s6["f1_at_rest_hz"]
    # The paper's fastest move stays where the softening is small: f₁ drops by under 3 %.
    v = s6["profile_b_peak_speed_rad_s"] / w1
    assert 1 - math.sqrt(1 - v * v) < 0.03, v


def test_study8_cuts_and_quasi_static_cuts_follow_from_the_rows(demo):
    _, results = demo
    s8 = results["study8"]
    h_half, kp = s8["half_thickness_m"], s8["kp_nm"]
    for row, quasi in zip(s8["rows"], s8["quasi_static_cut_percent"], strict=True):
        reading = row["reading"]
        if reading["collocated"]:
            ei = s8["link_bending_stiffness_nm2"] if reading["bare_patch"] \
                else s8["patch_bending_stiffness_nm2"]
            r = kp * h_half / ei
            assert quasi == pytest.approx(100 * r / (1 + r), rel=REL)
        else:
            assert quasi is None
        assert row["radius_delay0"] > 0 and row["radius_delay1"] > 0
        matched = row["paper_case_and_relative_difference"]
        if matched is not None:
            case = s8["paper_cases"][matched[0]]
            # (iv) matched the larger uncontrolled magnitude to the paper's peak.
            hi, lo = row["uncontrolled_strain"]
            assert max(hi, -lo) * 1e6 == pytest.approx(case["uncontrolled_microstrain"], rel=1e-4)
            assert matched[1] == pytest.approx(
                row["controlled_strain"][0] * 1e6 / case["controlled_microstrain"] - 1, rel=REL)

"""The parameter-study package `flexlink_piezo` (python/): runs, metrics, sweeps and the CLI.

Expected values come from outside the code under test: the moves' closed-form angles, metrics of
signals whose answers are known by construction, the figures `cargo fmu demo` reports (a second
master, in Rust, with its own metric code), and the same points run one by one without Dask.
"""

import math
import os
import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from conftest import REPO, _target_dir

fl = pytest.importorskip("flexlink_piezo")

SHORT = dict(stop_time=0.6, move_duration=0.3)  # short runs: the tests take seconds


# ---------------------------------------------------------------- moves and one run


@pytest.mark.parametrize("cls", [fl.CycloidalMove, fl.BangBangMove])
def test_a_move_held_at_its_step_means_ends_at_rest_at_its_angle(fmu_file, cls):
    move = cls(angle=math.pi / 2, duration=0.3)
    df = fl.run(fmu=fmu_file, stop_time=0.5, move=move)
    assert len(df) == 501 and df["time"].iloc[-1] == pytest.approx(0.5, abs=1e-12)
    # The FMU integrates the held θ̈ exactly; the means make θ̇ exact at every step's end, so
    # θ differs from the closed form only by the trapezoid rule's error on θ̇ (zero for the
    # cycloid's full period, h²/8·|Δθ̈| per switch of the bang-bang's acceleration).
    exact = np.array([move.angle_at(t) for t in df["time"]])
    assert np.max(np.abs(df["motor_angle"] - exact)) < 1e-5
    assert df["motor_angle"].iloc[-1] == pytest.approx(math.pi / 2, abs=2e-6)
    assert np.max(np.abs(df["strain"])) > 1e-5, "the move bends the link"


def test_p_control_requests_kp_over_d1_times_the_last_strain_and_is_clamped(fmu_file):
    kp, d1 = 3000.0, 2e-3
    params = {"piezo_constant": d1, "voltage_min": 0.0, "voltage_max": 40.0}
    df = fl.run(fmu=fmu_file, parameters=params, stop_time=0.6,
                move=fl.CycloidalMove(math.pi / 2, 0.3), controller=fl.PController(kp))
    request = df["voltage_request"].to_numpy()
    strain = df["strain"].to_numpy()
    np.testing.assert_allclose(request[1:], kp / d1 * strain[:-1], rtol=1e-15, atol=0)
    applied = df["actuator_voltage"].to_numpy()
    assert applied.min() == 0.0 and applied.max() == 40.0, "both limits are reached"
    np.testing.assert_array_equal(applied, np.clip(request, 0.0, 40.0))


def test_a_refused_parameter_is_a_simulation_error_naming_the_value(fmu_file):
    with pytest.raises(fl.SimulationError, match=r"link_area.*-1"):
        fl.run(fmu=fmu_file, parameters={"link_area": -1.0}, stop_time=0.1)
    with pytest.raises(ValueError, match="not a parameter"):
        fl.run(fmu=fmu_file, parameters={"no_such_thing": 1.0}, stop_time=0.1)


# ---------------------------------------------------------------- metrics


def test_metrics_of_signals_with_known_answers():
    h = 1e-3
    t = np.arange(0, 5.0 + h / 2, h)
    # A unit peak at 0.1 s, a sine of amplitude 0.01 (within 2 % of the peak? no: 1 %) from
    # 1.0 s, and a last excursion of 0.05 at 1.500 s: settled at the next sample, 1.501 s.
    strain = np.zeros_like(t)
    strain[100] = -1.0
    strain[1500] = 0.05
    late = t >= 1.0
    strain[late & (np.arange(len(t)) != 1500)] = 0.01 * np.sin(2 * np.pi * 5 * t[late])[
        np.arange(late.sum()) != 500
    ]
    request = np.where((t > 2.0) & (t <= 2.25), 200.0, 10.0)
    df = pd.DataFrame({"time": t, "strain": strain, "voltage_request": request,
                       "actuator_voltage": np.minimum(request, 150.0)})
    m = fl.metrics(df, move_end=3.0)
    assert m["peak_abs_strain"] == 1.0
    assert m["settling_time"] == pytest.approx(1.501, abs=1e-12)
    # Over [3, 5] s the sine runs 10 whole periods: RMS = A/√2 (2001 samples, both ends 0).
    assert m["residual_rms_strain"] == pytest.approx(0.01 / math.sqrt(2), rel=1e-3)
    assert m["max_abs_voltage"] == 150.0 and m["max_abs_voltage_request"] == 200.0
    assert m["saturation_time"] == pytest.approx(0.25, abs=1e-9)
    # Against another run's peak, the band is wider: 2 % of 3 covers the late excursion.
    assert fl.metrics(df, move_end=3.0, reference_peak=3.0)["settling_time"] == pytest.approx(0.101)
    # A run that has not settled, and one too short for the residual window.
    df.loc[len(df) - 1, "strain"] = 0.5
    m = fl.metrics(df, move_end=4.0)
    assert math.isnan(m["settling_time"]) and math.isnan(m["residual_rms_strain"])


@pytest.fixture(scope="module")
def demo_dir(fmu_file, tmp_path_factory):
    """The output of `cargo fmu demo`: target/demo if it is newer than the FMU, else a fresh
    run of the demo on this FMU (about a minute)."""
    out = _target_dir() / "demo"
    report = out / "report.md"
    if report.is_file() and report.stat().st_mtime > fmu_file.stat().st_mtime:
        return out
    if os.environ.get("FLEXLINK_SKIP_DEMO"):
        pytest.skip("no up-to-date target/demo/report.md and FLEXLINK_SKIP_DEMO is set")
    out = tmp_path_factory.mktemp("demo")
    subprocess.run(["cargo", "fmu", "demo", "--fmu", str(fmu_file), "--out", str(out)],
                   cwd=REPO, check=True, stdout=subprocess.DEVNULL)
    return out


def _duration_from_first_sample(a1, angle, h=1e-3):
    """The cycloid's T from θ̈ held over the first step, (2πΘ/T²) sin(πh/T) — the demo's
    mid-step value, written at full precision — by bisection (it falls as T grows)."""
    f = lambda T: 2 * math.pi * angle / T**2 * math.sin(math.pi * h / T)  # noqa: E731
    lo, hi = 0.01, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > a1 else (lo, mid)
    return 0.5 * (lo + hi)


def _report_row(report, cells_re):
    m = re.search(r"^\|\s*" + cells_re + r".*$", report, re.M)
    assert m, cells_re
    return [c.strip() for c in m.group(0).strip("|").split("|")]


def test_metrics_on_the_demos_traces_give_its_report(fmu_file, demo_dir):
    out = demo_dir
    report = (out / "report.md").read_text()
    # Study 3: profile B's uncontrolled peak, over its CSV (the move and 3 s after).
    row = _report_row(report, r"B\s*\|\s*calibrated")
    move = pd.read_csv(out / "move_B_calibrated.csv")
    df = pd.DataFrame({"time": move["t_s"], "strain": move["strain_model2"]})
    t_move = float(row[2])
    assert f"{fl.metrics(df, move_end=t_move)['peak_abs_strain'] * 1e6:.1f}" == row[5].lstrip("-")
    # Study 4: peak and the largest voltage asked, from the CSV of each controlled run; the
    # request is (Kp/d1)·ε of the previous sample, d1 the default 1e-3 N·m/V.
    for kp in (600, 800, 1000):
        row = _report_row(report, rf"calibrated\s*\|\s*one-sided[^|]*\|\s*{kp}(\.0)?\s*\|")
        trace = pd.read_csv(out / f"control_one_sided_kp{kp}.csv")
        strain = trace["strain_controlled"].to_numpy()
        request = np.concatenate([[0.0], kp / 1e-3 * strain[:-1]])
        df = pd.DataFrame({"time": trace["t_s"], "strain": strain, "voltage_request": request,
                           "actuator_voltage": trace["voltage_applied_V"]})
        m = fl.metrics(df, move_end=t_move)
        assert f"{m['peak_abs_strain'] * 1e6:.1f}" == row[3].lstrip("-"), kp
        assert f"{m['max_abs_voltage_request']:.0f}" == row[6], kp
        assert m["max_abs_voltage"] == 150.0 and m["saturation_time"] > 0
    # Settling needs the whole 60 s run the CSVs cut short: rerun it here with the demo's
    # mid-step θ̈ (the run reproduces the demo's strain sample for sample), then compare.
    row = _report_row(report, r"calibrated\s*\|\s*none")
    # The report prints the calibrated Iz to 7 digits and T to 4: T comes back exactly from the
    # first θ̈ sample; Iz's rounding (≤ 5e-7 relative) moves the strain by about as much.
    iz = float(re.search(r"\*\*calibrated\*\*[^\n]*?Iz = ([0-9.]+e-12) m", report).group(1))
    t_exact = _duration_from_first_sample(move["motor_acceleration_rad_s2"][1], math.pi / 2)
    assert t_exact == pytest.approx(t_move, abs=5e-5)
    run = fl.run(fmu=fmu_file, parameters={"link_area_moment": iz}, stop_time=60.0,
                 move=fl.CycloidalMove(math.pi / 2, t_exact, hold="midpoint"))
    shown = pd.read_csv(out / "control_one_sided_kp600.csv")["strain_uncontrolled"].to_numpy()
    peak = np.max(np.abs(shown))
    np.testing.assert_allclose(run["strain"].to_numpy()[: len(shown)], shown, rtol=0,
                               atol=1e-5 * peak)
    assert f"{fl.metrics(run, move_end=t_exact)['settling_time']:.2f}" == row[5]


# ---------------------------------------------------------------- sweeps


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def _serial(fmu_file, points, scenario):
    """Each point run alone on a fresh instance, without Dask or the sweep's code."""
    rows = []
    for point in points.to_dict("records"):
        kp = point.get("Kp", scenario.Kp)
        params = {k: v for k, v in point.items() if k != "Kp"}
        df = fl.run(fmu=fmu_file, parameters=params, stop_time=scenario.stop_time,
                    move=fl.CycloidalMove(scenario.move_angle, scenario.move_duration),
                    controller=None if kp is None else fl.PController(kp))
        rows.append(fl.metrics(df, move_end=scenario.move_duration))
    return pd.DataFrame(rows)


def test_a_sweep_on_two_workers_is_bit_identical_to_the_points_run_alone(fmu_file, client,
                                                                         tmp_path):
    grid = {"piezo_constant": [1e-3, 4e-3], "Kp": [0.0, 800.0, 2000.0, 3000.0, 4000.0]}
    scenario = fl.Scenario(**SHORT)
    out = tmp_path / "sweep.parquet"
    table = fl.sweep(grid, client=client, fmu=fmu_file, scenario=scenario, out=out, chunk_size=3)
    assert len(table) == 10 and (table["error"] == "").all()
    assert list(table[["piezo_constant", "Kp"]].itertuples(index=False, name=None)) == [
        (d, k) for d in grid["piezo_constant"] for k in grid["Kp"]
    ]
    expected = _serial(fmu_file, table[["piezo_constant", "Kp"]], scenario)
    pd.testing.assert_frame_equal(table[fl.METRICS], expected[fl.METRICS], check_exact=True)
    # The points differ, or equality would prove little: a higher gain saturates longer.
    assert table["saturation_time"].nunique() > 3
    pd.testing.assert_frame_equal(pd.read_parquet(out), table, check_exact=True)


def test_a_failing_point_is_a_row_with_its_message_and_the_rest_completes(fmu_file, client):
    points = pd.DataFrame({"link_area": [1.95e-5, -1.0, 1.6e-5, 2.2e-5],
                           "Kp": [600.0, 600.0, 600.0, 0.0]})
    table = fl.sweep(points, client=client, fmu=fmu_file, scenario=fl.Scenario(**SHORT),
                     chunk_size=4)  # one chunk: the bad point's instance must not spoil the next
    assert list(table["link_area"]) == list(points["link_area"])
    assert table["error"][1] and re.search(r"link_area.*-1", table["error"][1]), table["error"][1]
    assert table[fl.METRICS].iloc[1].isna().all()
    good = table.drop(index=1)
    assert (good["error"] == "").all() and good["peak_abs_strain"].notna().all()
    expected = _serial(fmu_file, points.drop(index=1), fl.Scenario(**SHORT))
    np.testing.assert_array_equal(good[fl.METRICS].to_numpy(), expected[fl.METRICS].to_numpy())


def test_the_cli_writes_the_table_and_the_heat_map(fmu_file, client, tmp_path):
    out = tmp_path / "study.parquet"
    # Through the running cluster's address, as on a real cluster (and no second start-up).
    r = subprocess.run(
        [sys.executable, "-m", "flexlink_piezo", "sweep", "--fmu", str(fmu_file),
         "--scheduler", client.scheduler.address,
         "--param", "piezo_constant=1e-3:3e-3:3", "--param", "Kp=0,1500",
         "--stop-time", "0.5", "--move-duration", "0.3", "--metric", "saturation_time",
         "--out", str(out), "--no-progress"],
        capture_output=True, text=True, timeout=300,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    table = pd.read_parquet(out)
    assert len(table) == 6 and (table["error"] == "").all()
    np.testing.assert_allclose(sorted(set(table["piezo_constant"])), [1e-3, 2e-3, 3e-3])
    picture = tmp_path / "study_saturation_time.png"
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and picture.stat().st_size > 10_000
    assert "6 runs, 0 failed" in r.stdout

"""The parameter-study package `flexlink_piezo` (python/): runs, metrics, sweeps and the CLI.

Expected values come from outside the code under test: the moves' closed-form angles, metrics of
signals whose answers are known by construction and the same points run one by one without Dask.
The figures `cargo fmu demo` reports (a second master, in Rust) are test_demo_results.py's.
"""

import math
import re
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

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
    # 1.0 s, and a last excursion of 0.05 at 1.500 s: the last sample outside the band.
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
    assert m["settling_time"] == pytest.approx(1.5, abs=1e-12)
    # Over [3, 5) s the sine runs 10 whole periods: RMS = A/√2 (2000 samples).
    assert m["residual_rms_strain"] == pytest.approx(0.01 / math.sqrt(2), rel=1e-3)
    assert m["max_abs_voltage"] == 150.0 and m["max_abs_voltage_request"] == 200.0
    assert m["saturation_time"] == pytest.approx(0.25, abs=1e-9)
    # Against another run's peak, the band is wider: 2 % of 3 covers the late excursion.
    assert fl.metrics(df, move_end=3.0, reference_peak=3.0)["settling_time"] == pytest.approx(0.1)
    # A run that has not settled, and one too short for the residual window.
    df.loc[len(df) - 1, "strain"] = 0.5
    m = fl.metrics(df, move_end=3.5)
    assert math.isnan(m["settling_time"]) and math.isnan(m["residual_rms_strain"])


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


def test_a_local_sweep_on_a_process_pool_is_bit_identical_to_the_points_run_alone(fmu_file):
    # No client: the pool of one process per core, no scheduler; one point per task, so that
    # each process runs several points on its one instance.
    grid = {"Kp": [0.0, 800.0, 2000.0, 4000.0]}
    scenario = fl.Scenario(**SHORT)
    table = fl.sweep(grid, fmu=fmu_file, scenario=scenario, chunk_size=1)
    assert list(table["Kp"]) == grid["Kp"] and (table["error"] == "").all()
    expected = _serial(fmu_file, table[["Kp"]], scenario)
    pd.testing.assert_frame_equal(table[fl.METRICS], expected[fl.METRICS], check_exact=True)
    assert table["saturation_time"].nunique() > 2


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

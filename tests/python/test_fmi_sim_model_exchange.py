"""The plant, the controller and the motion profile through fmi-sim's Model Exchange
(`fmi-sim model-exchange`, rust-fmi's simulator: forward Euler, its step the output interval,
input rows at one time read as input events), against Co-Simulation.

The plant's check is Euler's order rather than a tolerance on one run: on the showcase move
(bang-bang 90° in 0.3 s, its corners input events) the gap to Co-Simulation must halve with
the step, as a first-order method's does, and Richardson's extrapolation of the two runs
(2 x_{h/2} − x_h, which cancels the first-order term) must agree with Co-Simulation within
1e-4 of the peak strain, what is left being the ten-mode truncation (6.2e-6, docs/MODEL.md)
and Euler's second-order term. Euler's stability bounds the step (a lightly damped mode
grows under it unless h is below its damping's share; a heavily damped one unless h|λ| < 2):
10 µs runs, 0.1 ms diverges, which the plant reports as an error of fmi2SetContinuousStates.

Without fmi-sim these tests skip and say so (test_other_masters.py's fixture, which fails
instead when FLEXIBLE_LINK_PIEZO_REQUIRE_FMI_SIM=1).
"""

import subprocess

import fmpy
import numpy as np
import pytest
from fmpy.util import read_csv

from conftest import H
from flexlink_piezo import fmilog
from flexlink_piezo.moves import BangBangMove
from test_every_fmu import packed  # noqa: F401 (a fixture)
from test_model_exchange_events import SHOWCASE, corner_table
from test_other_masters import fmi_sim, run_fmi_sim, write_table  # noqa: F401 (fmi_sim: a fixture)

STOP = 0.6  # s: the move, then 0.3 s of free vibration
EULER_STEP = 1e-5  # s, and half of it
OUTPUTS = ["strain", "tip_deflection", "motor_angle"]


def run_model_exchange(fmi_sim, fmu_file, out_csv, stop, step, input_csv=None, init_values=()):
    """fmi-sim's Model Exchange from 0 to `stop`, Euler steps of `step` (fmi-sim's output
    interval), with the table fmpy reads back, each time once (at an event fmi-sim writes the
    row before it and the one after: the latter kept)."""
    cmd = [fmi_sim, "--model", str(fmu_file), "-o", str(out_csv)]
    if input_csv is not None:
        cmd += ["-i", str(input_csv)]
    cmd += ["model-exchange", "-s", "0", "-f", repr(stop), "--output-interval", repr(step)]
    for name, value in init_values:
        cmd += ["--init-values", f"{name}={value}"]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, f"{' '.join(cmd)} failed:\n{done.stdout}\n{done.stderr}"
    rows = read_csv(str(out_csv))
    t = rows["time"]
    return rows[np.r_[t[1:] != t[:-1], True]]


def on_grid(rows, times):
    """The rows of `rows` at `times` (each found within 1e-9 s)."""
    k = np.searchsorted(rows["time"], times - 1e-9)
    assert np.max(np.abs(rows["time"][k] - times)) < 1e-9, "a sample time is missing"
    return rows[k]


def corner_csv(path, stop):
    table = corner_table(SHOWCASE, stop)
    return write_table(path, {n: table[n] for n in table.dtype.names})


def test_fmi_sim_model_exchange_of_the_plant_converges_to_co_simulation(fmi_sim, fmu_file,
                                                                        tmp_path):
    table = corner_csv(tmp_path / "in.csv", STOP)
    cs = fmpy.simulate_fmu(str(fmu_file), stop_time=STOP, output_interval=H,
                           input=read_csv(str(table)), output=OUTPUTS)
    exact = np.array([SHOWCASE.angle_at(t) for t in cs["time"]])
    assert np.max(np.abs(cs["motor_angle"] - exact)) <= 1e-12
    coarse, fine = (
        on_grid(run_model_exchange(fmi_sim, fmu_file, tmp_path / f"me{k}.csv", STOP, h, table),
                cs["time"])
        for k, h in enumerate([EULER_STEP, EULER_STEP / 2])
    )
    report = {}
    for name in OUTPUTS:
        peak = np.max(np.abs(cs[name]))
        assert peak > 0, f"{name} stayed 0: nothing compared"
        gaps = [np.max(np.abs(r[name] - cs[name])) / peak for r in (coarse, fine)]
        extrapolated = np.max(np.abs(2 * fine[name] - coarse[name] - cs[name])) / peak
        report[name] = (gaps[0], gaps[1], extrapolated)
        # First order: half the step, half the gap.
        assert 1.8 <= gaps[0] / gaps[1] <= 2.2, (name, gaps)
    print("fmi-sim Model Exchange (Euler, h = 10 and 5 µs) vs Co-Simulation, max |gap| / peak "
          "at h, at h/2, extrapolated:", {n: [f"{v:.2e}" for v in g] for n, g in report.items()})
    assert report["strain"][2] <= 1e-4
    assert report["tip_deflection"][2] <= 1e-4
    # θ is the held input integrated twice: Euler's error, which the extrapolation removes.
    assert report["motor_angle"][2] * np.pi / 2 <= 1e-9


def test_fmi_sim_model_exchange_stops_with_an_error_where_euler_diverges(fmi_sim, fmu_file,
                                                                         tmp_path):
    """At 0.1 ms the modes grow within a few steps; the plant's fmi2SetContinuousStates
    refuses the diverged state (the instance goes to Error) and fmi-sim's run fails at its
    next call instead of writing a blown-up trace."""
    table = corner_csv(tmp_path / "in.csv", STOP)
    cmd = [fmi_sim, "--model", str(fmu_file), "-i", str(table), "-o", str(tmp_path / "o.csv"),
           "model-exchange", "-s", "0", "-f", repr(STOP), "--output-interval", "1e-4"]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    assert done.returncode != 0, "Euler at 0.1 ms ran through: the tenth mode did not diverge?"
    # fmi-sim does not show the FMU's log: fmpy's Euler at the same step does.
    messages = []
    try:
        with pytest.raises(Exception, match="fmi2SetContinuousStates"):
            fmpy.simulate_fmu(str(fmu_file), fmi_type="ModelExchange", solver="Euler",
                              step_size=1e-4, output_interval=1e-4, stop_time=STOP,
                              input=read_csv(str(table)),
                              logger=lambda _c, _n, status, _cat, m: messages.append((status, m)))
    finally:
        # simulate_fmu left fmpy's process-wide proxy on its logger, freed when it returned:
        # the next message of an instance on fmpy's default callbacks would call freed memory.
        fmilog.repoint_fmpy_proxy()
    refusals = [m.decode() for status, m in messages if status == 3]
    assert any(m.startswith("fmi2SetContinuousStates") and "exceeds the link's length" in m
               for m in refusals), refusals


def test_fmi_sim_model_exchange_of_the_motion_profile_is_its_closed_form(fmi_sim, packed,
                                                                          tmp_path):
    move = BangBangMove(np.pi / 2, 0.3)  # the FMU's defaults
    me = run_model_exchange(fmi_sim, packed["MotionProfile"], tmp_path / "me.csv", 0.5, H)
    t = np.arange(501) * H
    me = on_grid(me, t)
    assert np.max(np.abs(me["motor_angle"] - [move.angle_at(s) for s in t])) <= 1e-12
    assert np.max(np.abs(me["motor_speed"] - [move.speed(s) for s in t])) <= 1e-12
    # θ̈ is the profile's own at every sample, the corners 0, 0.15 and 0.3 s included: each is
    # a time event, and the row kept there (written after the event) has the value after the
    # jump, as the move's right-continuous θ̈.
    assert np.any(np.isin(np.round(t, 12), [0.0, 0.15, 0.3]))
    accel = np.array([move.acceleration(s) for s in t])
    assert np.max(np.abs(me["motor_acceleration"] - accel)) <= 1e-9


@pytest.mark.parametrize("law", [1, 2, 3])
def test_fmi_sim_model_exchange_of_the_controller_samples_as_co_simulation(fmi_sim, packed,
                                                                            tmp_path, law):
    """A strain step held from t = 0; Model Exchange's samples are time events every
    sample_period (1 ms), Co-Simulation's its steps."""
    path = packed["FlexibleLinkController"]
    table = write_table(tmp_path / "in.csv", {"time": [0.0, 2.0], "strain": [1e-4, 1e-4]})
    me = run_model_exchange(fmi_sim, path, tmp_path / "me.csv", 1.0, H, table, [("law", law)])
    cs = run_fmi_sim(fmi_sim, path, table, tmp_path / "cs.csv", stop=1.0,
                     init_values=[("law", law)])
    me = on_grid(me, cs["time"])
    peak = np.max(np.abs(cs["actuator_voltage"]))
    assert peak > 0
    gap = np.max(np.abs(me["actuator_voltage"] - cs["actuator_voltage"])) / peak
    print(f"law {law}: fmi-sim Model Exchange vs Co-Simulation, voltage gap / peak {gap:.1e}")
    assert gap <= 1e-12

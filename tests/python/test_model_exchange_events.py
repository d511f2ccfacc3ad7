"""The plant in Model Exchange on the showcase move (bang-bang 90° in 0.3 s, θ̈ = ±4Θ/T²),
whose corners are events, against the plant's own Co-Simulation: once with θ̈ as an fmpy
input signal and once from the MotionProfile FMU in Model Exchange, both FMUs in one
integrator (exchange_loop.py).

The independent truth is the other interface. The corners (0.15 s, 0.3 s) fall on the 1 ms
grid, so Co-Simulation's θ̈ held over each step is the move itself, and its exact modal
propagator integrates every mode; Model Exchange integrates ten modes under CVode at a
relative tolerance of 1e-9, stopping at each corner. What is left is the ten-mode truncation,
which docs/MODEL.md measures at 6.2e-6 of the peak strain on this move: the check is 1e-4 of
the peak. (At this tolerance CVode's error control also crosses the jumps unaided to the same
figure, with some 2 % more derivative calls: the events make the runs exact by construction,
not more accurate here.)
"""

import fmpy
import numpy as np
import pytest

from conftest import H
from exchange_loop import co_simulation_loop, model_exchange_loop
from flexlink_piezo.moves import BangBangMove
from test_every_fmu import packed  # noqa: F401 (a fixture)

#: The showcase move of systems/FlexibleLinkSystem.toml and the MotionProfile FMU's defaults.
SHOWCASE = BangBangMove(np.pi / 2, 0.3)
STOP = 2.0  # s: the move, then 1.7 s of free vibration
OUTPUTS = ["strain", "tip_deflection", "motor_angle"]
TOL = 1e-4  # of the peak strain


def corner_table(move, stop):
    """θ̈ of a bang-bang `move` as an fmpy input: two rows at each interior corner (the
    value before, then after), which fmpy's Model Exchange loop takes for an input event, so
    CVode stops there and restarts with the new value; fmpy's Co-Simulation loop sets the
    value after the jump for the step that starts at it."""
    a = move.accelerations(np.array([0.0, move.duration / 2]))
    rows = [(0.0, a[0]), (move.duration / 2, a[0]), (move.duration / 2, a[1]),
            (move.duration, a[1]), (move.duration, 0.0), (stop, 0.0)]
    return np.array(rows, dtype=[("time", float), ("motor_acceleration", float)])


def gap(me, cs, name):
    peak = np.max(np.abs(cs[name]))
    assert peak > 0, f"{name} stayed 0: nothing compared"
    return np.max(np.abs(me[name] - cs[name])) / peak


def test_the_corner_table_is_the_move():
    table = corner_table(SHOWCASE, STOP)
    t = np.arange(0.0, STOP, H)
    # The value in force over each step: the last row at or before its start.
    held = table["motor_acceleration"][np.searchsorted(table["time"], t, side="right") - 1]
    assert np.allclose(held, SHOWCASE.held_accelerations(H, len(t)), rtol=1e-9, atol=1e-9)
    assert abs(held[0]) == pytest.approx(4 * SHOWCASE.angle / SHOWCASE.duration**2)


def test_plant_model_exchange_with_the_corners_as_input_events_agrees_with_co_simulation(
    fmu_file,
):
    table = corner_table(SHOWCASE, STOP)
    kw = dict(stop_time=STOP, output_interval=H, input=table, output=OUTPUTS)
    me = fmpy.simulate_fmu(str(fmu_file), fmi_type="ModelExchange", solver="CVode",
                           relative_tolerance=1e-9, record_events=False, **kw)
    cs = fmpy.simulate_fmu(str(fmu_file), fmi_type="CoSimulation", **kw)
    assert len(me) == len(cs) == round(STOP / H) + 1
    assert np.max(np.abs(me["time"] - cs["time"])) < 1e-12
    # Co-Simulation's θ is the move's closed form: the table was read as the move.
    exact = np.array([SHOWCASE.angle_at(t) for t in cs["time"]])
    assert np.max(np.abs(cs["motor_angle"] - exact)) <= 1e-12
    assert np.max(np.abs(cs["strain"])) > 1e-5
    figures = {n: gap(me, cs, n) for n in OUTPUTS}
    print("showcase move, input events, Model Exchange vs Co-Simulation, max |gap| / peak:",
          {n: f"{v:.2e}" for n, v in figures.items()})
    assert figures["strain"] <= TOL
    assert figures["tip_deflection"] <= TOL
    # θ is the input integrated twice in both: CVode's error alone (1e-9 of 1 rad per step).
    assert np.max(np.abs(me["motor_angle"] - exact)) <= 1e-7


def test_motion_profile_and_plant_in_model_exchange_agree_with_their_co_simulation_loop(
    packed, tmp_path
):
    profile, plant = packed["MotionProfile"], packed["FlexibleLinkPiezo"]
    t, me, events, rhs = model_exchange_loop(profile, plant, tmp_path, STOP, H, OUTPUTS)
    tc, cs = co_simulation_loop(profile, plant, tmp_path, STOP, H, OUTPUTS)
    assert np.array_equal(t, tc)
    # The profile announced its two interior corners and the loop stopped at both (the one
    # at 0 is the start itself).
    assert events == [SHOWCASE.duration / 2, SHOWCASE.duration]
    assert rhs > 0
    exact = np.array([SHOWCASE.angle_at(s) for s in t])
    assert np.max(np.abs(cs["motor_angle"] - exact)) <= 1e-12
    figures = {n: gap(me, cs, n) for n in OUTPUTS}
    print(f"MotionProfile -> plant, both Model Exchange ({len(events)} time events, {rhs} "
          "derivative calls) vs both Co-Simulation, max |gap| / peak:",
          {n: f"{v:.2e}" for n, v in figures.items()})
    assert figures["strain"] <= TOL
    assert figures["tip_deflection"] <= TOL
    assert np.max(np.abs(me["motor_angle"] - exact)) <= 1e-7

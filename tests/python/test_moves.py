"""`flexlink_piezo.moves` against the Rust motion crate (`motion_laws::Profile`, what the
MotionProfile FMU and the demo compute): the demo writes each shape sampled at times across the
move and beyond its ends to results.json; the Python closed forms must give the same θ, θ̇, θ̈ and
step means. And closed-form truths that hold whichever implementation is right."""

import math

import numpy as np
import pytest

from test_demo_results import demo  # noqa: F401 - the fixture

fl = pytest.importorskip("flexlink_piezo")
from flexlink_piezo import moves  # noqa: E402


def _move(sample: dict):
    if sample["shape"] == "cycloidal":
        return moves.CycloidalMove(sample["angle"], sample["duration_s"])
    if sample["shape"] == "bang-bang":
        return moves.BangBangMove(sample["angle"], sample["duration_s"])
    return moves.TrapezoidalMove(sample["angle"], sample["duration_s"],
                                 sample["acceleration_fraction"])


def test_the_python_moves_are_the_rust_crates(demo):  # noqa: F811
    _, results = demo
    shapes = [p["shape"] for p in results["profiles"]]
    assert shapes == ["cycloidal", "bang-bang", "trapezoidal"]
    for sample in results["profiles"]:
        move = _move(sample)
        t = np.array(sample["t_s"])
        h = sample["mean_step_s"]
        # The switch instants are in the samples: θ̈ is right-continuous there in both.
        for name, python in [
            ("angle_rad", [move.angle_at(s) for s in t]),
            ("speed_rad_s", [move.speed(s) for s in t]),
            ("acceleration_rad_s2", [move.acceleration(s) for s in t]),
            ("mean_acceleration_rad_s2", [move.acceleration_over(s, s + h) for s in t]),
        ]:
            rust = np.array(sample[name])
            scale = np.max(np.abs(rust))
            np.testing.assert_allclose(python, rust, rtol=0, atol=1e-12 * scale,
                                       err_msg=f"{sample['shape']} {name}")


@pytest.mark.parametrize("move", [
    moves.CycloidalMove(math.pi / 2, 0.3),
    moves.BangBangMove(math.pi / 2, 0.3),
    moves.TrapezoidalMove(math.pi / 2, 0.3, 0.2),
])
def test_a_move_ends_at_rest_at_its_angle_and_its_speed_integrates_its_acceleration(move):
    assert move.angle_at(-1.0) == 0.0 and move.angle_at(0.3) == math.pi / 2
    assert move.speed(0.3) == 0.0 and move.acceleration(0.3) == 0.0
    # θ̇(t) = ∫θ̈ (trapezoid rule, fine grid) and θ(t) = ∫θ̇.
    t = np.linspace(0.0, 0.3, 30001)
    acc, speed = move.accelerations(t), move.speeds(t)
    dt = t[1] - t[0]
    integrated = np.concatenate([[0.0], np.cumsum(0.5 * (acc[1:] + acc[:-1]) * dt)])
    assert np.max(np.abs(integrated[:-1] - speed[:-1])) < 1e-3 * np.max(speed)
    angle = np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * dt)])
    assert angle[-1] == pytest.approx(math.pi / 2, rel=1e-6)


def test_the_bang_bang_move_is_the_half_trapezoid():
    bang, trap = moves.BangBangMove(1.0, 2.0), moves.TrapezoidalMove(1.0, 2.0, 0.5)
    t = np.linspace(-0.5, 2.5, 61)
    np.testing.assert_array_equal(bang.speeds(t), trap.speeds(t))
    assert bang.acceleration(0.0) == 1.0 and bang.acceleration(1.0) == -1.0  # ±4Θ/T²
    with pytest.raises(ValueError, match="acceleration_fraction"):
        moves.TrapezoidalMove(1.0, 2.0, 0.6)

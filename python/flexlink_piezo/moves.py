"""Rest-to-rest motor moves: the prescribed hub motion that drives the plant's motor_acceleration.

The closed forms mirror the Rust motion crate's (`crates/motion-laws/src/profile.rs`, the
MotionProfile FMU's and the demo's one definition): the same cycloid, bang-bang and trapezoid,
checked against values the demo writes to results.json (tests/python/test_moves.py).

A move turns the motor through `angle` [rad] in `duration` [s] and holds it still afterwards. The
plant takes θ̈ as an input held constant over each communication step, so a move hands out the
value to hold over the step [t0, t1]:

* ``hold="mean"`` (default): the exact average (θ̇(t1) − θ̇(t0)) / (t1 − t0). Every step then ends
  with the move's exact speed, so the motor ends the move at rest and at exactly `angle` (up to
  the θ̇ error of a ramp within one step), whatever the step size.
* ``hold="midpoint"``: θ̈ at the step's mid-point (an approximation of the mean, exact only
  where θ̈ is constant over the step); ``cargo fmu demo`` and the MotionProfile FMU hold the mean.

Any object with ``acceleration_over(t0, t1)`` can stand in for these classes — for example a
motion-profile FMU stepped beside the plant. `held_accelerations` gives the same values for a
whole run at once (numpy), which the plant loop prefers when a move has it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

HOLDS = ("mean", "midpoint")


def _held(move, step: float, steps: int) -> np.ndarray:
    """θ̈ to hold over each step [k·step, (k+1)·step], k = 0 … steps − 1."""
    t = np.arange(steps + 1) * step
    if move.hold == "midpoint":
        return move.accelerations(t[:-1] + 0.5 * step)
    return np.diff(move.speeds(t)) / step


def _check(angle: float, duration: float, hold: str) -> None:
    if not math.isfinite(angle):
        raise ValueError(f"move angle must be finite, got {angle!r}")
    if not (math.isfinite(duration) and duration > 0):
        raise ValueError(f"move duration must be a positive number of seconds, got {duration!r}")
    if hold not in HOLDS:
        raise ValueError(f"hold must be one of {HOLDS}, got {hold!r}")


@dataclass(frozen=True)
class CycloidalMove:
    """θ̈(t) = (2πΘ/T²) sin(2πt/T) for 0 ≤ t < T, then 0: zero speed and acceleration at both ends."""

    angle: float
    duration: float
    hold: str = "mean"

    def __post_init__(self):
        _check(self.angle, self.duration, self.hold)

    @property
    def end(self) -> float:
        """The time the motor comes to rest [s]."""
        return self.duration

    def acceleration(self, t: float) -> float:
        """θ̈(t) [rad/s²]."""
        T = self.duration
        if 0.0 <= t < T:
            return 2.0 * math.pi * self.angle / T**2 * math.sin(2.0 * math.pi * t / T)
        return 0.0

    def speed(self, t: float) -> float:
        """θ̇(t) = (Θ/T)(1 − cos(2πt/T)) during the move, 0 before and after [rad/s]."""
        T = self.duration
        if 0.0 <= t < T:
            return self.angle / T * (1.0 - math.cos(2.0 * math.pi * t / T))
        return 0.0

    def angle_at(self, t: float) -> float:
        """θ(t) = Θ(t/T − sin(2πt/T)/(2π)) during the move, Θ after it [rad]."""
        T = self.duration
        if t <= 0.0:
            return 0.0
        if t >= T:
            return self.angle
        return self.angle * (t / T - math.sin(2.0 * math.pi * t / T) / (2.0 * math.pi))

    def accelerations(self, t: np.ndarray) -> np.ndarray:
        """θ̈ at each of the times `t` [rad/s²]."""
        T = self.duration
        a = 2.0 * np.pi * self.angle / T**2 * np.sin(2.0 * np.pi * t / T)
        return np.where((t >= 0.0) & (t < T), a, 0.0)

    def speeds(self, t: np.ndarray) -> np.ndarray:
        """θ̇ at each of the times `t` [rad/s]."""
        T = self.duration
        w = self.angle / T * (1.0 - np.cos(2.0 * np.pi * t / T))
        return np.where((t >= 0.0) & (t < T), w, 0.0)

    def acceleration_over(self, t0: float, t1: float) -> float:
        """The θ̈ to hold over [t0, t1] (see the module's `hold`)."""
        if self.hold == "midpoint":
            return self.acceleration(0.5 * (t0 + t1))
        return (self.speed(t1) - self.speed(t0)) / (t1 - t0)

    def held_accelerations(self, step: float, steps: int) -> np.ndarray:
        """`acceleration_over` for every step of a run, at once."""
        return _held(self, step, steps)


def _trapezoid(t: np.ndarray, angle: float, duration: float, fraction: float):
    """θ, θ̇, θ̈ of the trapezoidal-velocity move at the times `t` (arrays), as the Rust crate's
    `Profile::trapezoidal`: θ̈ = ±A over the two ramps, A = Θ/(a(1−a)T²), cruise speed A·aT; the
    last ramp counted back from the end so that θ reaches Θ exactly at T. Before the move all
    zero, after it θ = Θ and the rest zero."""
    t = np.asarray(t, dtype=float)
    T = duration
    accel = angle / (fraction * (1.0 - fraction) * T * T)
    ramp = fraction * T
    cruise = accel * ramp
    remaining = T - t
    up, flat = t < ramp, t < T - ramp
    theta = np.where(up, 0.5 * accel * t * t,
                     np.where(flat, 0.5 * accel * ramp * ramp + cruise * (t - ramp),
                              angle - 0.5 * accel * remaining * remaining))
    speed = np.where(up, accel * t, np.where(flat, cruise, accel * remaining))
    acc = np.where(up, accel, np.where(flat, 0.0, -accel))
    before, after = ~(t >= 0.0), t >= T  # NaN counts as before, as in Rust
    theta = np.where(before, 0.0, np.where(after, angle, theta))
    speed = np.where(before | after, 0.0, speed)
    acc = np.where(before | after, 0.0, acc)
    return theta, speed, acc


@dataclass(frozen=True)
class TrapezoidalMove:
    """Constant θ̈ = A for `acceleration_fraction`·T, cruise at constant speed, then −A to rest:
    A = Θ/(a(1−a)T²). A fraction of 0.5 is the bang-bang move."""

    angle: float
    duration: float
    acceleration_fraction: float = 0.25
    hold: str = "mean"

    def __post_init__(self):
        _check(self.angle, self.duration, self.hold)
        a = self.acceleration_fraction
        if not (0.0 < a <= 0.5):
            raise ValueError(f"acceleration_fraction must be in (0, 0.5], got {a!r}: the "
                             "acceleration and deceleration phases cannot overlap")

    @property
    def end(self) -> float:
        """The time the motor comes to rest [s]."""
        return self.duration

    def _at(self, t):
        return _trapezoid(t, self.angle, self.duration, self.acceleration_fraction)

    def acceleration(self, t: float) -> float:
        """θ̈(t) [rad/s²], right-continuous at its jumps."""
        return float(self._at(t)[2])

    def speed(self, t: float) -> float:
        """θ̇(t) [rad/s]."""
        return float(self._at(t)[1])

    def angle_at(self, t: float) -> float:
        """θ(t) [rad]."""
        return float(self._at(t)[0])

    def accelerations(self, t: np.ndarray) -> np.ndarray:
        """θ̈ at each of the times `t` [rad/s²]."""
        return self._at(t)[2]

    def speeds(self, t: np.ndarray) -> np.ndarray:
        """θ̇ at each of the times `t` [rad/s]."""
        return self._at(t)[1]

    def acceleration_over(self, t0: float, t1: float) -> float:
        """The θ̈ to hold over [t0, t1] (see the module's `hold`)."""
        if self.hold == "midpoint":
            return self.acceleration(0.5 * (t0 + t1))
        return (self.speed(t1) - self.speed(t0)) / (t1 - t0)

    def held_accelerations(self, step: float, steps: int) -> np.ndarray:
        """`acceleration_over` for every step of a run, at once."""
        return _held(self, step, steps)


@dataclass(frozen=True)
class BangBangMove(TrapezoidalMove):
    """θ̈ = +4Θ/T² for 0 ≤ t < T/2, −4Θ/T² for T/2 ≤ t < T, then 0: the time-optimal move for a
    bounded acceleration (speed peaks at 2Θ/T at T/2); the trapezoid with fraction 0.5, as the
    Rust crate computes it."""

    angle: float
    duration: float
    acceleration_fraction: float = 0.5
    hold: str = "mean"

    def __post_init__(self):
        if self.acceleration_fraction != 0.5:
            raise ValueError("a bang-bang move accelerates for half its duration: "
                             f"acceleration_fraction is 0.5, not {self.acceleration_fraction!r}")
        super().__post_init__()


PROFILES = {"cycloidal": CycloidalMove, "bang-bang": BangBangMove}


def make_move(profile: str, angle: float, duration: float, hold: str = "mean"):
    """The move of the named profile ("cycloidal" or "bang-bang")."""
    try:
        cls = PROFILES[profile]
    except KeyError:
        raise ValueError(f"unknown move profile {profile!r}: one of {sorted(PROFILES)}") from None
    return cls(angle=float(angle), duration=float(duration), hold=hold)

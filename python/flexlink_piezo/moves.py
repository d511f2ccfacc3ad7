"""Rest-to-rest motor moves: the prescribed hub motion that drives the plant's motor_acceleration.

A move turns the motor through `angle` [rad] in `duration` [s] and holds it still afterwards. The
plant takes θ̈ as an input held constant over each communication step, so a move hands out the
value to hold over the step [t0, t1]:

* ``hold="mean"`` (default): the exact average (θ̇(t1) − θ̇(t0)) / (t1 − t0). Every step then ends
  with the move's exact speed, so the motor ends the move at rest and at exactly `angle` (up to
  the θ̇ error of a ramp within one step), whatever the step size.
* ``hold="midpoint"``: θ̈ at the step's mid-point, the convention of ``cargo fmu demo``; kept so
  that a run here can be compared sample for sample with the demo's traces.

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


@dataclass(frozen=True)
class BangBangMove:
    """θ̈ = +4Θ/T² for 0 ≤ t < T/2, −4Θ/T² for T/2 ≤ t < T, then 0: the time-optimal move for a
    bounded acceleration (speed peaks at 2Θ/T at T/2)."""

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
        a = 4.0 * self.angle / T**2
        if 0.0 <= t < 0.5 * T:
            return a
        if 0.5 * T <= t < T:
            return -a
        return 0.0

    def speed(self, t: float) -> float:
        """θ̇(t): a·t up to T/2, a·(T − t) down to T, 0 outside [rad/s]."""
        T = self.duration
        a = 4.0 * self.angle / T**2
        if 0.0 <= t < 0.5 * T:
            return a * t
        if 0.5 * T <= t < T:
            return a * (T - t)
        return 0.0

    def angle_at(self, t: float) -> float:
        """θ(t) [rad]: two parabolic arcs meeting at Θ/2 at T/2."""
        T = self.duration
        a = 4.0 * self.angle / T**2
        if t <= 0.0:
            return 0.0
        if t >= T:
            return self.angle
        if t < 0.5 * T:
            return 0.5 * a * t * t
        return self.angle - 0.5 * a * (T - t) ** 2

    def accelerations(self, t: np.ndarray) -> np.ndarray:
        """θ̈ at each of the times `t` [rad/s²]."""
        T = self.duration
        a = 4.0 * self.angle / T**2
        return np.where((t >= 0.0) & (t < 0.5 * T), a, np.where((t >= 0.5 * T) & (t < T), -a, 0.0))

    def speeds(self, t: np.ndarray) -> np.ndarray:
        """θ̇ at each of the times `t` [rad/s]."""
        T = self.duration
        a = 4.0 * self.angle / T**2
        up = np.where((t >= 0.0) & (t < 0.5 * T), a * t, 0.0)
        return np.where((t >= 0.5 * T) & (t < T), a * (T - t), up)

    def acceleration_over(self, t0: float, t1: float) -> float:
        """The θ̈ to hold over [t0, t1] (see the module's `hold`)."""
        if self.hold == "midpoint":
            return self.acceleration(0.5 * (t0 + t1))
        return (self.speed(t1) - self.speed(t0)) / (t1 - t0)

    def held_accelerations(self, step: float, steps: int) -> np.ndarray:
        """`acceleration_over` for every step of a run, at once."""
        return _held(self, step, steps)


PROFILES = {"cycloidal": CycloidalMove, "bang-bang": BangBangMove}


def make_move(profile: str, angle: float, duration: float, hold: str = "mean"):
    """The move of the named profile ("cycloidal" or "bang-bang")."""
    try:
        cls = PROFILES[profile]
    except KeyError:
        raise ValueError(f"unknown move profile {profile!r}: one of {sorted(PROFILES)}") from None
    return cls(angle=float(angle), duration=float(duration), hold=hold)

"""What `PlantInstance.simulate`, `run` and the sweeps accept as a move and as a controller.

Both are structural (`typing.Protocol`): any object with these methods will do, such as
`flexlink_piezo.moves`' moves, `PController`, or the SSP system's `MotionUnit` and
`ControllerUnit`. They are `runtime_checkable`, so `isinstance(x, Move)` checks the methods
are there (not their signatures).
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable


@runtime_checkable
class Move(Protocol):
    """A motor move: the hub's angular acceleration to hold over each communication step."""

    def acceleration_over(self, t0: float, t1: float) -> float:
        """The mean angular acceleration over [t0, t1] [rad/s²] (the plant holds it there)."""
        ...


@runtime_checkable
class Controller(Protocol):
    """A sampled strain controller asked for the actuator voltage at each communication point."""

    def start(self, piezo_constant: float) -> None:
        """Called once after the plant's initialisation with its piezo_constant d1 [N·m/V]."""
        ...

    def request(self, t: float, strain: float) -> float:
        """The voltage asked for the step starting at `t` [V], before the driver's limits."""
        ...

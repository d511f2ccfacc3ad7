"""One experiment of a study: the move, the controller and the run's length, and how a study's
point (a dict of names to values) splits into those and the plant's own parameters."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace
from typing import Any

from .control import PController
from .moves import make_move
from .protocols import Move

#: Point keys that set the experiment instead of an FMU parameter.
SCENARIO_KEYS = ("Kp", "strain_reference", "move_angle", "move_duration", "stop_time")


@dataclass(frozen=True)
class Scenario:
    """What every run of a study shares unless a point overrides it.

    `Kp` None means open loop (no controller, actuator_voltage 0); a number closes the paper's
    P law with that gain [N·m per unit strain]. The move turns `move_angle` [rad] in
    `move_duration` [s] with the `move_profile` ("cycloidal" or "bang-bang").
    """

    stop_time: float = 5.0
    step: float = 1e-3
    move_profile: str = "cycloidal"
    move_angle: float = math.pi / 2
    move_duration: float = 0.5
    hold: str = "mean"
    Kp: float | None = None
    strain_reference: float = 0.0

    def with_point(self, point: dict[str, Any]) -> tuple[Scenario, dict[str, Any]]:
        """This scenario with the point's scenario keys applied, and the rest: FMU parameters."""
        own = {k: float(v) for k, v in point.items() if k in SCENARIO_KEYS}
        if "Kp" in own and math.isnan(own["Kp"]):
            own["Kp"] = None
        parameters = {k: _plain(v) for k, v in point.items() if k not in SCENARIO_KEYS}
        return replace(self, **own), parameters

    def move(self) -> Move:
        """The move object of `flexlink_piezo.moves`."""
        return make_move(self.move_profile, self.move_angle, self.move_duration, self.hold)

    def controller(self) -> PController | None:
        """A PController, or None for an open-loop run."""
        if self.Kp is None:
            return None
        return PController(kp=float(self.Kp), strain_reference=float(self.strain_reference))

    def as_dict(self) -> dict[str, Any]:
        """The fields by name (for a report or a file's metadata)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


def _plain(value: Any) -> Any:
    """numpy and pandas scalars as Python ones (the plant converts to the variable's FMI type)."""
    return value.item() if hasattr(value, "item") else value

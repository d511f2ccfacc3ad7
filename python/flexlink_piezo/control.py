"""Controllers closed around the plant at each communication point.

A controller sees the strain the plant reported at the start of a step and returns the voltage it
asks of the piezo driver for that step. The plant loop (`flexlink_piezo.plant`) then clamps the
request to the driver's limits [voltage_min, voltage_max] as read from the FMU, so the DataFrame
can hold both the request and what the driver applied.

Any object with ``start(piezo_constant)`` and ``request(t, strain)`` can stand in for
`PController` — for example a controller FMU stepped beside the plant.
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class PController:
    """The paper's P law E = (Kp/d1)(ε − ε_d): Kp in N·m per unit strain, d1 the plant's
    piezo_constant [N·m/V] (so Kp·(ε − ε_d) is the moment asked of the actuator)."""

    kp: float
    strain_reference: float = 0.0

    def __post_init__(self) -> None:
        if not math.isfinite(self.kp):
            raise ValueError(f"Kp must be finite, got {self.kp!r}")
        if not math.isfinite(self.strain_reference):
            raise ValueError(f"strain_reference must be finite, got {self.strain_reference!r}")
        self._gain = math.nan

    def start(self, piezo_constant: float) -> None:
        """Called once after the plant's initialisation with its piezo_constant d1 [N·m/V]."""
        if not (math.isfinite(piezo_constant) and piezo_constant != 0.0):
            raise ValueError(
                f"P control needs a non-zero finite piezo_constant, got {piezo_constant!r}"
            )
        self._gain = self.kp / piezo_constant

    def request(self, t: float, strain: float) -> float:
        """The voltage asked for the step starting at `t` [V], before the driver's limits."""
        return self._gain * (strain - self.strain_reference)

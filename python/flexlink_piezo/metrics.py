"""Figures of merit of one run, defined as `cargo fmu demo` defines them in its report.

* peak |ε|: the largest |strain| over the whole run.
* 2 % settling time: with the band 2 % of a reference peak (the run's own peak |ε| unless
  `reference_peak` is given: the demo's control table takes the uncontrolled run's), the time of
  the first sample after the last one with |ε| above the band — from then on the strain stays
  inside it until the end of the record. 0 if it never leaves the band, NaN if the last sample is
  still outside (not settled within the run).
* residual RMS strain: √(mean ε²) over the samples in [T, T + 2 s], T the end of the move; NaN
  if the run stops before T + 2 s.
* largest |voltage|: over what the driver applied, and over what the controller asked.
* time in saturation: the summed length of the steps whose request lay outside the driver's
  limits (so the driver applied a limit instead).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

#: The metric names `metrics` returns, in order.
METRICS = [
    "peak_abs_strain",
    "settling_time",
    "residual_rms_strain",
    "max_abs_voltage",
    "max_abs_voltage_request",
    "saturation_time",
]
#: The residual window after the move [s].
RESIDUAL_WINDOW = 2.0
#: The settling band, relative to the reference peak.
SETTLING_BAND = 0.02


def settling_time(t: np.ndarray, x: np.ndarray, band: float) -> float:
    """The first sample time after which |x| stays within `band` to the end (see the module)."""
    outside = np.flatnonzero(np.abs(x) > band)
    if outside.size == 0:
        return 0.0
    last = outside[-1]
    return float(t[last + 1]) if last + 1 < len(x) else math.nan


def metrics(
    df: pd.DataFrame,
    move_end: float,
    reference_peak: float | None = None,
    voltage_limits: tuple[float, float] | None = None,
) -> dict[str, float]:
    """The figures of merit of a run's DataFrame (columns as `flexlink_piezo.run` returns).

    `move_end` is T, the time the move ends [s]. `voltage_limits` (low, high) are needed only if
    `df` has a `voltage_request` column but the applied `actuator_voltage` cannot tell a
    saturated step by itself; by default a step is saturated when request ≠ applied voltage.
    """
    if not math.isfinite(move_end):
        raise ValueError(f"move_end must be finite, got {move_end!r}")
    t = df["time"].to_numpy(dtype=float)
    strain = df["strain"].to_numpy(dtype=float)
    if len(t) < 2:
        raise ValueError("a run needs at least two samples")
    peak = float(np.max(np.abs(strain)))
    ref = peak if reference_peak is None else abs(float(reference_peak))
    settle = settling_time(t, strain, SETTLING_BAND * ref)
    end = move_end + RESIDUAL_WINDOW
    if t[-1] < end - 1e-9:
        rms = math.nan
    else:
        window = (t >= move_end - 1e-9) & (t <= end + 1e-9)
        rms = float(np.sqrt(np.mean(strain[window] ** 2)))
    result = dict.fromkeys(METRICS, math.nan)
    result.update(peak_abs_strain=peak, settling_time=settle, residual_rms_strain=rms)
    if "actuator_voltage" in df:
        applied = df["actuator_voltage"].to_numpy(dtype=float)
        result["max_abs_voltage"] = float(np.max(np.abs(applied)))
        if "voltage_request" in df:
            request = df["voltage_request"].to_numpy(dtype=float)
            result["max_abs_voltage_request"] = float(np.max(np.abs(request)))
            if voltage_limits is not None:
                lo, hi = voltage_limits
                saturated = (request < lo) | (request > hi)
            else:
                saturated = request != applied
            # Row k + 1 holds the step (t_k, t_k+1]: weigh each saturated row by its step.
            dt = np.diff(t)
            result["saturation_time"] = float(np.sum(dt[saturated[1:]]))
    return result

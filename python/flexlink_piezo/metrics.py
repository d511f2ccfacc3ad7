"""Figures of merit of one run, defined once in docs/METRICS.md.

This module mirrors the Rust crate `run-metrics` (crates/run-metrics) function for function:
the same names, the same sample conventions and the same missing values (None where Rust
returns None), so that the figures `cargo fmu demo` writes to results.json can be recomputed
here exactly (tests/python/test_demo_results.py).

* `peak` / `signed_peak`: the largest |x| over the record (with its sign).
* `settling_time`: the time of the last sample with |x| above 2 % of a reference peak (the run's
  own unless given); 0 if none is, None if the last sample still is (the run ends unsettled).
* `residual_rms`: √(mean x²) over the samples of [T, T + 2 s), T the end of the move; None if
  the record does not reach T + 2 s.
* `max_voltage`: the largest |applied voltage|.
* `saturation_time`: step × the number of steps whose applied |E| is at the driver's largest
  limit (within 1e-12 of it).

A record with a non-finite sample has no figures (NaN or None). `metrics` gathers the figures of
one DataFrame of `flexlink_piezo.run`, with NaN for None since a table cannot hold None.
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
#: The settling band, relative to the reference peak.
SETTLING_BAND = 0.02
#: The residual window after the move's end [s]: [T, T + 2 s).
RESIDUAL_WINDOW = 2.0
#: How far apart two sample times may be and still be the same instant [s].
TIME_TOLERANCE = 1e-9
#: A step is saturated when its |E| is within this fraction of the driver's limit.
SATURATION_TOLERANCE = 1e-12


def _array(x) -> np.ndarray:
    return np.asarray(x, dtype=float)


def _finite(x: np.ndarray) -> bool:
    return bool(np.all(np.isfinite(x)))


def peak(x) -> float:
    """The largest |x| (0 for an empty record, NaN if a sample is not finite)."""
    x = _array(x)
    if not _finite(x):
        return math.nan
    return float(np.max(np.abs(x))) if x.size else 0.0


def signed_peak(x) -> float:
    """The sample of largest magnitude with its sign, the earliest of a tie (0 if empty, NaN if
    a sample is not finite)."""
    x = _array(x)
    if not _finite(x):
        return math.nan
    return float(x[int(np.argmax(np.abs(x)))]) if x.size else 0.0


def settling_time(t, x, reference: float | None = None) -> float | None:
    """The time of the last sample with |x| > 2 % of `reference` (the run's own `peak` if None).

    0.0 if no sample exceeds the band; None if the last sample still does (unsettled), or if a
    sample or the reference is not finite.
    """
    t, x = _array(t), _array(x)
    if t.shape != x.shape:
        raise ValueError(f"settling_time: {t.size} times for {x.size} samples")
    ref = peak(x) if reference is None else abs(float(reference))
    if not (math.isfinite(ref) and _finite(x) and _finite(t)):
        return None
    outside = np.flatnonzero(np.abs(x) > SETTLING_BAND * ref)
    if outside.size == 0:
        return 0.0
    last = int(outside[-1])
    return float(t[last]) if last + 1 < x.size else None


def residual_window(t, move_end: float) -> slice | None:
    """The samples of [T, T + 2 s), T = `move_end`, as a slice; None if the record does not reach
    T + 2 s (its last sample is earlier than T + 2 s − TIME_TOLERANCE)."""
    t = _array(t)
    end = move_end + RESIDUAL_WINDOW
    if not math.isfinite(move_end) or t.size == 0 or t[-1] < end - TIME_TOLERANCE:
        return None
    k0 = int(np.searchsorted(t, move_end - TIME_TOLERANCE, side="left"))
    k1 = int(np.searchsorted(t, end - TIME_TOLERANCE, side="left"))
    return slice(k0, k1)


def residual_rms(t, x, move_end: float) -> float | None:
    """√(Σ x² / n) over the n samples of `residual_window`; None if the record does not cover
    the window or a sample in it is not finite."""
    t, x = _array(t), _array(x)
    if t.shape != x.shape:
        raise ValueError(f"residual_rms: {t.size} times for {x.size} samples")
    window = residual_window(t, move_end)
    if window is None:
        return None
    w = x[window]
    if w.size == 0 or not _finite(w):
        return None
    # A running sum, in sample order as the Rust crate adds them (numpy's sum pairs them).
    return math.sqrt(float(np.cumsum(w * w)[-1]) / w.size)


def max_voltage(voltage) -> float:
    """The largest |E| the driver applied [V]."""
    return peak(voltage)


def saturation_time(voltage, step: float, limit: float) -> float:
    """`step` × the number of steps with applied |E| ≥ |limit|·(1 − SATURATION_TOLERANCE) [s];
    NaN if a voltage, `step` or `limit` is not finite."""
    v = _array(voltage)
    if not (_finite(v) and math.isfinite(step) and math.isfinite(limit)):
        return math.nan
    at = abs(limit) * (1.0 - SATURATION_TOLERANCE)
    return int(np.count_nonzero(np.abs(v) >= at)) * float(step)


def _nan(v: float | None) -> float:
    return math.nan if v is None else v


def metrics(
    df: pd.DataFrame,
    move_end: float,
    reference_peak: float | None = None,
    voltage_limits: tuple[float, float] | None = None,
) -> dict[str, float]:
    """The figures of a run's DataFrame (columns as `flexlink_piezo.run` returns), None as NaN.

    `move_end` is T, the time the move ends [s]. Row k + 1 holds the voltage applied over the
    step (t_k, t_k+1], so the voltages of rows 1… are the steps'. The driver's limit E_max is
    the larger magnitude of `voltage_limits` (low, high); without them it is read from the run
    as the applied |E| of the steps whose request the driver clipped (none: no saturation).
    """
    if not math.isfinite(move_end):
        raise ValueError(f"metrics: move_end must be finite, got {move_end!r}")
    t = df["time"].to_numpy(dtype=float)
    strain = df["strain"].to_numpy(dtype=float)
    if len(t) < 2:
        raise ValueError(f"metrics: a run needs at least two samples, got {len(t)}")
    result = dict.fromkeys(METRICS, math.nan)
    result.update(
        peak_abs_strain=peak(strain),
        settling_time=_nan(settling_time(t, strain, reference_peak)),
        residual_rms_strain=_nan(residual_rms(t, strain, move_end)),
    )
    if "actuator_voltage" in df:
        applied = df["actuator_voltage"].to_numpy(dtype=float)[1:]
        result["max_abs_voltage"] = max_voltage(applied)
        if voltage_limits is not None:
            limit = max(abs(voltage_limits[0]), abs(voltage_limits[1]))
        elif "voltage_request" in df:
            request = df["voltage_request"].to_numpy(dtype=float)[1:]
            clipped = np.abs(applied[request != applied])
            limit = float(np.max(clipped)) if clipped.size else math.inf
        else:
            limit = None
        if "voltage_request" in df:
            request = df["voltage_request"].to_numpy(dtype=float)
            result["max_abs_voltage_request"] = peak(request)
        if limit is not None:
            step = float(t[1] - t[0])
            result["saturation_time"] = (
                0.0 if math.isinf(limit) else saturation_time(applied, step, limit)
            )
    return result

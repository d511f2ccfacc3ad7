"""`flexlink_piezo.metrics` on records whose answers are known by construction, the same cases as
the Rust crate's own tests (crates/run-metrics/src/tests.rs): the two implement docs/METRICS.md
separately, and test_demo_results.py checks that they agree on the demo's traces."""

import importlib
import math

import numpy as np
import pytest

# The module, not the package's `metrics` function of the same name.
m = importlib.import_module("flexlink_piezo.metrics")


def _times(n, h):
    return np.arange(n, dtype=float) * h


def test_peak_is_the_largest_magnitude_and_signed_peak_keeps_its_sign():
    x = [0.5, -4.0, 3.0, 4.0]
    assert m.peak(x) == 4.0
    assert m.signed_peak(x) == -4.0  # a tie keeps the earlier sample
    assert m.signed_peak([1.0, 2.0, -1.5]) == 2.0
    assert m.peak([]) == 0.0
    assert math.isnan(m.peak([1.0, math.nan])) and math.isnan(m.signed_peak([math.inf]))


def test_settling_time_is_the_last_sample_outside_the_band():
    t = _times(6, 1.0)
    x = [0.0, 5.0, -3.0, 1.5, 0.5, -0.05]
    assert m.settling_time(t, x) == 4.0
    assert m.settling_time(t, x, -50.0) == 3.0
    assert m.settling_time(t, x, 500.0) == 0.0
    assert m.settling_time(t, [0.0, 100.0, 2.0, 0.0, 0.0, 0.0]) == 1.0  # on the band: inside
    assert m.settling_time(t[:3], [0.0, 1.0, 0.5]) is None
    assert m.settling_time(t[:2], [1.0, math.nan]) is None
    with pytest.raises(ValueError, match="settling_time: 2 times for 3 samples"):
        m.settling_time([0.0, 1.0], [0.0, 1.0, 2.0])


def test_residual_rms_averages_the_half_open_window_after_the_move():
    t = _times(3301, 1e-3)
    x = np.where(t < 0.3 - 1e-9, 7.0, np.where(t < 2.3 - 1e-9, 3.0, 100.0))
    w = m.residual_window(t, 0.3)
    assert (w.start, w.stop) == (300, 2300)
    assert m.residual_rms(t, x, 0.3) == 3.0
    s = 0.01 * np.sin(2 * np.pi * 5 * t)
    assert m.residual_rms(t, s, 0.3) == pytest.approx(0.01 / math.sqrt(2), rel=1e-12)


def test_residual_rms_is_none_when_the_record_stops_before_the_window_ends():
    t = _times(2300, 1e-3)
    assert m.residual_window(t, 0.3) is None
    assert m.residual_rms(t, np.ones_like(t), 0.3) is None
    t = _times(2301, 1e-3)
    x = np.ones_like(t)
    x[2300] = 1e9
    assert m.residual_rms(t, x, 0.3) == 1.0
    assert m.residual_rms(t, x, math.nan) is None


def test_saturation_counts_the_steps_held_at_the_limits_magnitude():
    h = 1e-3
    v = [0.0, 150.0, 150.0 * (1.0 - 1e-13), -150.0, 149.9, 0.0, 10.0]
    assert m.saturation_time(v, h, 150.0) == 3.0 * h
    assert m.saturation_time(v, h, 200.0) == 0.0
    assert m.max_voltage(v) == 150.0
    assert math.isnan(m.saturation_time([math.nan], h, 150.0))

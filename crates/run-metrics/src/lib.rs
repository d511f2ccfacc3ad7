//! The figures of merit of one simulated run, each defined once (docs/METRICS.md gives the
//! definitions and why each sample convention was chosen; `flexlink_piezo.metrics` in
//! `python/` mirrors this crate function for function).
//!
//! A run is a record sampled at the communication points t_k: its times `t`, its gauge strain
//! `x` and the voltage the driver applied over each step. All functions take plain slices so
//! that the demo, its tests and any other master can use them without linking the plant.
//!
//! Non-finite samples: a record holding a NaN or an infinity has no figures — every function
//! returns NaN (or `None`) for it rather than a number computed from part of it.

/// The settling band: 2 % of the reference peak (docs/METRICS.md, "2 % settling time").
pub const SETTLING_BAND: f64 = 0.02;
/// The residual window's length after the move's end T [s]: the window is [T, T + 2 s).
pub const RESIDUAL_WINDOW: f64 = 2.0;
/// How far apart two sample times may be and still be the same instant [s]: the times are
/// k·h computed in floating point, so t_k and the window's ends are compared with this slack.
pub const TIME_TOLERANCE: f64 = 1e-9;
/// A step is saturated when its |E| is within this fraction of the driver's limit.
pub const SATURATION_TOLERANCE: f64 = 1e-12;

/// Whether every sample is finite.
fn finite(x: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite())
}

/// Peak: the largest |x| over the record (docs/METRICS.md, "Peak"); 0 for an empty record,
/// NaN if a sample is not finite.
pub fn peak(x: &[f64]) -> f64 {
    if !finite(x) {
        return f64::NAN;
    }
    x.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
}

/// The sample of largest magnitude, with its sign; the earliest one if several tie. 0 for an
/// empty record, NaN if a sample is not finite.
pub fn signed_peak(x: &[f64]) -> f64 {
    if !finite(x) {
        return f64::NAN;
    }
    x.iter()
        .copied()
        .fold(0.0, |m: f64, v| if v.abs() > m.abs() { v } else { m })
}

/// 2 % settling time (docs/METRICS.md): the time t_k of the last sample with
/// |x_k| > 2 % of `reference` — the run's own [`peak`] when `reference` is `None`, another
/// run's peak when a study compares runs against one band.
///
/// `Some(0.0)` if no sample exceeds the band; `None` if the last sample still does (the run
/// ends unsettled: its settling time is beyond the record, not known), or if a sample or the
/// reference is not finite.
///
/// # Panics
/// If `t` and `x` differ in length (a caller's bug: the times do not belong to the samples).
pub fn settling_time(t: &[f64], x: &[f64], reference: Option<f64>) -> Option<f64> {
    assert_eq!(
        t.len(),
        x.len(),
        "settling_time: {} times for {} samples",
        t.len(),
        x.len()
    );
    let reference = reference.map_or_else(|| peak(x), f64::abs);
    if !reference.is_finite() || !finite(x) || !finite(t) {
        return None;
    }
    let band = SETTLING_BAND * reference;
    match x.iter().rposition(|v| v.abs() > band) {
        None => Some(0.0),
        Some(k) if k + 1 < x.len() => Some(t[k]),
        Some(_) => None,
    }
}

/// The samples of the residual window [T, T + 2 s) with T = `move_end`: the indices k with
/// T − [`TIME_TOLERANCE`] ≤ t_k < T + 2 s − [`TIME_TOLERANCE`]. `None` if the record does not
/// reach T + 2 s (its last sample is earlier than T + 2 s − [`TIME_TOLERANCE`]), so that a
/// shortened record never reports a figure over a shorter window.
pub fn residual_window(t: &[f64], move_end: f64) -> Option<std::ops::Range<usize>> {
    let end = move_end + RESIDUAL_WINDOW;
    if !move_end.is_finite() || t.last().is_none_or(|&last| last < end - TIME_TOLERANCE) {
        return None;
    }
    let k0 = t.partition_point(|&s| s < move_end - TIME_TOLERANCE);
    let k1 = t.partition_point(|&s| s < end - TIME_TOLERANCE);
    Some(k0..k1)
}

/// Residual RMS (docs/METRICS.md): √(Σ x_k² / n) over the n samples of [`residual_window`]
/// [T, T + 2 s), T = `move_end`. `None` if the record does not cover the window or a sample in
/// it is not finite.
///
/// # Panics
/// If `t` and `x` differ in length.
pub fn residual_rms(t: &[f64], x: &[f64], move_end: f64) -> Option<f64> {
    assert_eq!(
        t.len(),
        x.len(),
        "residual_rms: {} times for {} samples",
        t.len(),
        x.len()
    );
    let w = &x[residual_window(t, move_end)?];
    if w.is_empty() || !finite(w) {
        return None;
    }
    Some((w.iter().map(|v| v * v).sum::<f64>() / w.len() as f64).sqrt())
}

/// Largest |E| the driver applied [V] (docs/METRICS.md, "Max voltage"): [`peak`] of the
/// applied voltages.
pub fn max_voltage(voltage: &[f64]) -> f64 {
    peak(voltage)
}

/// Time in saturation [s] (docs/METRICS.md): `step` times the number of steps whose applied
/// voltage has |E| ≥ E_max·(1 − [`SATURATION_TOLERANCE`]), E_max = `limit` the driver's
/// largest magnitude (150 V for both a one-sided 0…150 V and a ±150 V driver). `voltage[k]`
/// is the voltage held over one step of length `step`. NaN if a voltage, `step` or `limit` is
/// not finite.
pub fn saturation_time(voltage: &[f64], step: f64, limit: f64) -> f64 {
    if !finite(voltage) || !step.is_finite() || !limit.is_finite() {
        return f64::NAN;
    }
    let at = limit.abs() * (1.0 - SATURATION_TOLERANCE);
    voltage.iter().filter(|v| v.abs() >= at).count() as f64 * step
}

#[cfg(test)]
mod tests;

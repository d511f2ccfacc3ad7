//! The step length the uncoupled modes' propagators are computed for, and the remainder.
//!
//! A master that passes h = t₊ − t as a difference of doubles hands out step sizes that differ
//! in their last bits: fmpy (t = start + n·Δ) 14 distinct values over 30 s of 1 ms steps, the
//! first of them at steps 0, 8, 9, 18, 36, 72, 144 and 288, libcosim's nanosecond clock as many.
//! Propagators keyed by the exact bits would be computed anew for each (a whole substep table,
//! some 300 exponentials, in the middle of a move). Instead they are computed for the key
//! h₀ = h rounded to a multiple of 10^(e − 11), e = log₁₀ h rounded to the nearest integer: the
//! same for every h a master means as one step, since the rounding's half-width is 5e-12 of h
//! near a power of ten (1.6e-12 at worst) and the spread of t₊ − t is 2.3e-12 of a 1 ms step at
//! t = 30 s (fmpy's clock), with 1 ms itself at the centre of its interval. The remainder
//! dh = h − h₀ (|dh| ≤ 1.6e-11 h, exact in floating point) is added as a Taylor step of second
//! order in dh. A decimal step such as 1 ms is its own key and takes no remainder.

use super::ModalIntegrator;
use crate::state::LinkState;

/// The key's decimal digits after the leading power of ten: it is a multiple of 10^(e − 11).
const KEY_DIGITS: i32 = 11;

/// The range of h [s] that is keyed by rounding (10^p stays exact and the rounded integer
/// below 2⁵³); outside it h is its own key.
const KEYED: std::ops::RangeInclusive<f64> = 1e-9..=1e6;

/// (c + ω)|dh| up to which a mode's remainder step is taken: its Taylor series to dh² is then
/// exact to a relative 2e-7 of what dh changes. A stiffer mode is quasi-static, relaxing at
/// ≈ 1/α (4000 s⁻¹ in Model II): over dh its state changes by a relative 4000·|dh| ≈ 1e-14,
/// which is left out.
const RESOLVED: f64 = 1e-2;

/// h rounded to a multiple of 10^(e − [`KEY_DIGITS`]), e = log₁₀ h rounded (h itself outside
/// [`KEYED`]). Rounding e to the nearest integer, not down, keeps a step a few ulps below
/// 1 ms in the interval of 1 ms.
pub(super) fn key(h: f64) -> f64 {
    if !KEYED.contains(&h) {
        return h;
    }
    let p = KEY_DIGITS - h.log10().round() as i32;
    // Every power of ten up to 10²² is a double, and powi's products of them are exact.
    let scale = 10f64.powi(p);
    let rounded = (h * scale).round() / scale;
    // Rounding cannot leave the binade's neighbourhood; if it somehow did, keep h.
    if (rounded - h).abs() <= 2e-11 * h {
        rounded
    } else {
        h
    }
}

/// The forcing of the remainder step: θ̈ and the actuator moment where it starts, and their
/// rates.
pub(super) struct Remainder {
    /// h − key(h) [s], either sign.
    pub dh: f64,
    /// θ̈ where the remainder starts [rad/s²].
    pub accel: f64,
    /// dθ̈/dt [rad/s³].
    pub accel_rate: f64,
    /// The actuator moment where the remainder starts [N·m].
    pub moment: f64,
    /// Its rate [N·m/s].
    pub moment_rate: f64,
}

impl ModalIntegrator {
    /// The key of h, remembered for the last h (the rounding costs a logarithm).
    pub(super) fn step_key(&mut self, h: f64) -> f64 {
        if self.last_key.0 != h.to_bits() {
            self.last_key = (h.to_bits(), key(h));
        }
        self.last_key.1
    }

    /// Advances the modes resolved over `r.dh` by their Taylor series to dh², at the hub speed
    /// of `state` (it changes by θ̈·dh, below rounding in θ̇²·dh).
    pub(super) fn remainder(&mut self, state: &mut LinkState, r: &Remainder) {
        let dh = r.dh;
        let resolved = self
            .resolution
            .partition_point(|rate| rate * dh.abs() <= RESOLVED);
        let speed2 = state.motor_speed * state.motor_speed;
        let half = 0.5 * dh * dh;
        for i in 0..resolved {
            let (f, b) = (self.rotation_load[i], self.moment_load[i]);
            let g = -r.accel * f + r.moment * b;
            let g_rate = -r.accel_rate * f + r.moment_rate * b;
            let (k, c) = (self.omega2[i] - speed2, self.damping[i]);
            let (q, v) = (state.q[i], state.q_dot[i]);
            let a = -k * q - c * v + g;
            let jerk = -k * v - c * a + g_rate;
            state.q[i] = q + dh * v + half * a;
            state.q_dot[i] = v + dh * a + half * jerk;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::key;

    #[test]
    fn a_decimal_step_is_its_own_key_and_its_neighbours_share_it() {
        // (h, steps): 30 s of 1 ms and 10 ms steps, and others as far as the spread of
        // t₊ − t (a few ulps of t) stays within the rounding's half-width (1.6e-12 to 1.6e-11
        // of h by where h lies in its decade).
        for (h, steps) in [
            (1e-3, 30_000),
            (0.01, 3000),
            (1e-4, 20_000),
            (2.5e-4, 4000),
            (5e-5, 2000),
            (1.0, 1000),
        ] {
            assert_eq!(key(h), h, "{h}");
            // t₊ − t on fmpy's clock, t = n·h.
            for n in 0..steps {
                let (t, t_next) = (f64::from(n) * h, f64::from(n + 1) * h);
                assert_eq!(key(t_next - t), h, "h = {h}, n = {n}");
            }
        }
    }

    #[test]
    fn the_key_is_within_its_rounding_of_h() {
        for h in [
            1.234_567_890_123_4e-3,
            0.999_999_999_999_9e-3,
            7.0e-7,
            3.3e5,
        ] {
            let k = key(h);
            assert!((k - h).abs() <= 1.6e-11 * h, "{h} → {k}");
        }
        assert_eq!(key(1e7), 1e7);
        assert_eq!(key(1e-10), 1e-10);
    }
}

//! Second-order filters discretised by the Tustin map prewarped at the filter's own frequency.
//!
//! Why Tustin and not the zero-order-hold map: the controller's input is the gauge strain
//! sampled at the communication points, a continuous signal and not a staircase, so the ZOH
//! map's exactness (for staircase inputs) buys nothing here, while its strictly proper result
//! (no feedthrough of the current sample) would add one sample of delay to the loop: 0.6 % of
//! a mode-1 period of phase at 1 kHz, and what a damping law can least afford. The Tustin map
//! keeps the current sample's feedthrough, maps the stable half-plane onto the unit disc, and
//! prewarped at ω_p it reproduces F(jω_p) exactly, magnitude and phase, at the frequency the
//! laws are tuned to (mode 1). Every other frequency ω is served F(jω_w) exactly at the warped
//! ω_w = (ω_p / tan(ω_p·T/2))·tan(ω·T/2).

use serde::{Deserialize, Serialize};

/// A continuous second-order transfer function (n2·s² + n1·s + n0)/(s² + d1·s + d0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContinuousSecondOrder {
    /// Numerator coefficients [n2, n1, n0].
    pub numerator: [f64; 3],
    /// Denominator coefficients [d1, d0] of the monic s² + d1·s + d0.
    pub denominator: [f64; 2],
}

impl ContinuousSecondOrder {
    /// ω²/(s² + 2ζω·s + ω²): the PPF filter from ε to ξ.
    pub fn low_pass(omega: f64, zeta: f64) -> Self {
        ContinuousSecondOrder {
            numerator: [0.0, 0.0, omega * omega],
            denominator: [2.0 * zeta * omega, omega * omega],
        }
    }

    /// s·ω²/(s² + 2ζω·s + ω²): the band-limited differentiator, s below ω and rolled off above.
    pub fn band_limited_derivative(omega: f64, zeta: f64) -> Self {
        ContinuousSecondOrder {
            numerator: [0.0, omega * omega, 0.0],
            denominator: [2.0 * zeta * omega, omega * omega],
        }
    }

    /// F(s) at s = σ + jω, as (re, im).
    pub fn response(&self, s: (f64, f64)) -> (f64, f64) {
        let [n2, n1, n0] = self.numerator;
        let [d1, d0] = self.denominator;
        let s2 = (s.0 * s.0 - s.1 * s.1, 2.0 * s.0 * s.1);
        let num = (n2 * s2.0 + n1 * s.0 + n0, n2 * s2.1 + n1 * s.1);
        let den = (s2.0 + d1 * s.0 + d0, s2.1 + d1 * s.1);
        let mag2 = den.0 * den.0 + den.1 * den.1;
        (
            (num.0 * den.0 + num.1 * den.1) / mag2,
            (num.1 * den.0 - num.0 * den.1) / mag2,
        )
    }
}

/// The discrete filter H(z) = (b0 + b1·z⁻¹ + b2·z⁻²)/(1 + a1·z⁻¹ + a2·z⁻²), run in transposed
/// direct form II (two state values, the fewest roundoff paths for a biquad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Biquad {
    /// Numerator [b0, b1, b2].
    pub b: [f64; 3],
    /// Denominator [a1, a2] (a0 = 1).
    pub a: [f64; 2],
}

/// The two state values of a [`Biquad`] in transposed direct form II.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct BiquadState(pub [f64; 2]);

impl Biquad {
    /// The Tustin map s = k·(z − 1)/(z + 1), k = ω_p / tan(ω_p·T/2), of `filter` at sample
    /// period `period`; ω_p must lie in (0, π/T) (below the Nyquist frequency).
    pub fn tustin_prewarped(filter: &ContinuousSecondOrder, prewarp: f64, period: f64) -> Self {
        let k = prewarp / (prewarp * period / 2.0).tan();
        let k2 = k * k;
        let [n2, n1, n0] = filter.numerator;
        let [d1, d0] = filter.denominator;
        // (·)(z−1)² , (·)(z−1)(z+1), (·)(z+1)² expanded in z², z, 1.
        let den0 = k2 + d1 * k + d0;
        let b = [
            (n2 * k2 + n1 * k + n0) / den0,
            2.0 * (n0 - n2 * k2) / den0,
            (n2 * k2 - n1 * k + n0) / den0,
        ];
        let a = [2.0 * (d0 - k2) / den0, (k2 - d1 * k + d0) / den0];
        Biquad { b, a }
    }

    /// One sample: the output for input `x` (which feeds through at once) and the state update.
    pub fn step(&self, state: &mut BiquadState, x: f64) -> f64 {
        let [s1, s2] = state.0;
        let y = self.b[0] * x + s1;
        state.0 = [
            self.b[1] * x - self.a[0] * y + s2,
            self.b[2] * x - self.a[1] * y,
        ];
        y
    }

    /// H(e^{jωT}) as (re, im).
    pub fn response(&self, omega: f64, period: f64) -> (f64, f64) {
        // z⁻¹ = e^{−jωT}, z⁻² = e^{−2jωT}.
        let (c1, s1) = ((omega * period).cos(), -(omega * period).sin());
        let (c2, s2) = ((2.0 * omega * period).cos(), -(2.0 * omega * period).sin());
        let num = (
            self.b[0] + self.b[1] * c1 + self.b[2] * c2,
            self.b[1] * s1 + self.b[2] * s2,
        );
        let den = (
            1.0 + self.a[0] * c1 + self.a[1] * c2,
            self.a[0] * s1 + self.a[1] * s2,
        );
        let mag2 = den.0 * den.0 + den.1 * den.1;
        (
            (num.0 * den.0 + num.1 * den.1) / mag2,
            (num.1 * den.0 - num.0 * den.1) / mag2,
        )
    }
}

//! Exact solution over an interval h of one mode, q̈ + c q̇ + k q = g₀ + g₁τ, for every regime:
//! underdamped, critically and over-damped (the stiff high modes), k ≤ 0 (a mode the rotation
//! has made divergent), and |k|h², ch ≪ 1 (slow modes, short steps).
//!
//! With w the impulse response (w(0) = 0, w′(0) = 1), u = w′ + c w the response to a unit
//! initial displacement, W₁ = ∫₀ʰ w and W₂ = ∫₀ʰ W₁:
//!   q(h) = u q₀ + w q̇₀ + W₁ g₀ + W₂ g₁,   q̇(h) = −k w q₀ + w′ q̇₀ + w g₀ + W₁ g₁.

/// The coefficients of one mode's exact update over one interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Propagator {
    /// The stiffness k the coefficients are for.
    pub k: f64,
    /// u(h): response to a unit initial displacement.
    pub u: f64,
    /// w(h): impulse response (w(0) = 0, w′(0) = 1).
    pub w: f64,
    /// w′(h).
    pub w_dot: f64,
    /// W₁ = ∫₀ʰ w.
    pub w1: f64,
    /// W₂ = ∫₀ʰ W₁.
    pub w2: f64,
}

impl Propagator {
    /// The exact coefficients for stiffness k, damping c over h.
    pub fn new(k: f64, c: f64, h: f64) -> Propagator {
        let (w, w_dot, w1, w2) = if k.abs() * h * h + c * h <= 1.0 {
            series(k, c, h)
        } else {
            closed_form(k, c, h)
        };
        Propagator {
            k,
            u: w_dot + c * w,
            w,
            w_dot,
            w1,
            w2,
        }
    }

    /// Advances (q, q̇) under the forcing g₀ + g₁τ.
    #[inline]
    pub fn apply(&self, q: f64, v: f64, g0: f64, g1: f64) -> (f64, f64) {
        (
            self.u * q + self.w * v + self.w1 * g0 + self.w2 * g1,
            -self.k * self.w * q + self.w_dot * v + self.w * g0 + self.w1 * g1,
        )
    }
}

/// Spacing η of the fit's nodes in Δ = δh², the stiffness shift made dimensionless by the
/// interval. Each coefficient is an entire function of Δ that varies on a scale of order one:
/// in the series regime Δ is the change of kh² itself; otherwise a shift δ moves the roots of
/// s² + cs + k by δ/(2√|c²/4 − k|), which over h is Δ/(2√|c²/4 − k| h), small unless the mode
/// is near critical damping. A quartic through the nodes 0, ±η, ±2η is then within ≈ η⁵ of the
/// coefficient for |Δ| ≤ η, and rounding in the node values adds at most ≈ 1e-16 · |Δ|/η.
pub(crate) const FIT_NODE_SPACING: f64 = 1e-3;

/// [`Propagator`]s of one mode for stiffness k₀ + δ over one interval h, for shifts δ the
/// caller names one interval at a time: a quartic in Δ = δh² through exact propagators, a few
/// multiply-adds instead of an exponential, sine and cosine per mode and interval.
///
/// It is exact (a fresh [`Propagator::new`]) for |Δ| > η, and for a mode whose formula changes
/// between the nodes (near critical damping, near k = 0, at a switch of series and closed form),
/// where the fit could pick up the formulas' disagreement. Which way a shift takes depends on
/// (k₀, c, h, δ) alone, so identical calls give identical results.
#[derive(Clone, Debug, PartialEq)]
pub struct PropagatorFit {
    k0: f64,
    c: f64,
    h: f64,
    /// Per coefficient (u, w, ẇ, W₁, W₂), the quartic's coefficients in Δ/η, constant first;
    /// `None` when the mode is always computed exactly.
    quartics: Option<[[f64; 5]; 5]>,
}

impl PropagatorFit {
    /// Fits the mode q̈ + c q̇ + (k₀ + δ) q = g over h (five exact propagators).
    pub fn new(k0: f64, c: f64, h: f64) -> PropagatorFit {
        let step = FIT_NODE_SPACING / (h * h);
        let base = regime(k0, c, h);
        let nodes: Vec<[f64; 5]> = (-2..=2)
            .map(|j| {
                let k = k0 + f64::from(j) * step;
                let p = Propagator::new(k, c, h);
                let ok = regime(k, c, h) == base && step.is_finite();
                let values = [p.u, p.w, p.w_dot, p.w1, p.w2];
                (ok && values.iter().all(|v| v.is_finite())).then_some(values)
            })
            .collect::<Option<_>>()
            .unwrap_or_default();
        let quartics = (nodes.len() == 5).then(|| {
            let mut q = [[0.0; 5]; 5];
            for (i, quartic) in q.iter_mut().enumerate() {
                let f = |j: usize| nodes[j][i];
                let (odd1, odd2) = (f(3) - f(1), f(4) - f(0));
                let (even1, even2) = (f(3) + f(1), f(4) + f(0));
                // The interpolating quartic's Taylor coefficients from the central
                // differences of f(−2η), …, f(2η).
                *quartic = [
                    f(2),
                    (8.0 * odd1 - odd2) / 12.0,
                    (16.0 * even1 - even2 - 30.0 * f(2)) / 24.0,
                    (odd2 - 2.0 * odd1) / 12.0,
                    (even2 - 4.0 * even1 + 6.0 * f(2)) / 24.0,
                ];
            }
            q
        });
        PropagatorFit { k0, c, h, quartics }
    }

    /// The interval h the fit is for.
    pub fn interval(&self) -> f64 {
        self.h
    }

    /// Whether shifts δ with |δ|h² ≤ η come from the fit (false: always exact).
    pub fn is_fitted(&self) -> bool {
        self.quartics.is_some()
    }

    /// Per coefficient (u, w, ẇ, W₁, W₂), the quartic in x = δh²/η, constant first, that
    /// [`PropagatorFit::at`] evaluates for |x| ≤ 1; `None` when the mode is always exact.
    pub fn quartics(&self) -> Option<&[[f64; 5]; 5]> {
        self.quartics.as_ref()
    }

    /// The propagator for stiffness k₀ + δ.
    #[inline]
    pub fn at(&self, delta: f64) -> Propagator {
        let k = self.k0 + delta;
        let x = delta * self.h * self.h / FIT_NODE_SPACING;
        match &self.quartics {
            Some(q) if x.abs() <= 1.0 => {
                let eval = |a: &[f64; 5]| a[0] + x * (a[1] + x * (a[2] + x * (a[3] + x * a[4])));
                Propagator {
                    k,
                    u: eval(&q[0]),
                    w: eval(&q[1]),
                    w_dot: eval(&q[2]),
                    w1: eval(&q[3]),
                    w2: eval(&q[4]),
                }
            }
            _ => Propagator::new(k, self.c, self.h),
        }
    }
}

/// Which formula [`Propagator::new`] takes for (k, c, h). Two stiffnesses in one regime are
/// computed by one formula, smooth in k; across regimes the formulas agree only to rounding
/// of their own (≈ 1e-13), which a fit through both would amplify.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Regime {
    Series,
    Underdamped,
    /// Real roots, |k|h² ≥ 1e-3: apart (rh > 20) or by sinh/cosh.
    RealRoots {
        apart: bool,
        k_positive: bool,
    },
    /// Real roots, |k|h² < 1e-3, by divided differences.
    SmallStiffness {
        k_positive: bool,
    },
}

fn regime(k: f64, c: f64, h: f64) -> Regime {
    if k.abs() * h * h + c * h <= 1.0 {
        return Regime::Series;
    }
    let d = 0.25 * c * c - k;
    if d < 0.0 {
        return Regime::Underdamped;
    }
    let k_positive = k >= 0.0;
    if k.abs() * h * h >= 1e-3 {
        Regime::RealRoots {
            apart: d.sqrt() * h > 20.0,
            k_positive,
        }
    } else {
        Regime::SmallStiffness { k_positive }
    }
}

/// Taylor series in s = τ/h of ŵ″ + C ŵ′ + K ŵ = 0 (C = ch, K = kh²), convergent and free of
/// cancellation for K + C ≤ 1.
fn series(k: f64, c: f64, h: f64) -> (f64, f64, f64, f64) {
    let (kk, cc) = (k * h * h, c * h);
    let (mut b_prev, mut b) = (0.0_f64, 1.0_f64); // b₀, b₁
    let (mut w, mut wd, mut i1, mut i2) = (0.0, 0.0, 0.0, 0.0);
    let mut n = 1.0_f64;
    loop {
        w += b;
        wd += n * b;
        i1 += b / (n + 1.0);
        i2 += b / ((n + 1.0) * (n + 2.0));
        let next = -(cc * n * b + kk * b_prev) / ((n + 1.0) * n);
        b_prev = b;
        b = next;
        n += 1.0;
        if (b.abs() + b_prev.abs() < 1e-18 && n > 3.0) || n > 60.0 {
            break;
        }
    }
    (h * w, wd, h * h * i1, h * h * h * i2)
}

fn closed_form(k: f64, c: f64, h: f64) -> (f64, f64, f64, f64) {
    let d = 0.25 * c * c - k;
    if d < 0.0 {
        // Underdamped; here k > c²/4 with kh² + ch > 1, so kh² > 1/5 and (1 − u)/k is benign.
        let wd_ = (-d).sqrt();
        let e = (-0.5 * c * h).exp();
        let (s, co) = (wd_ * h).sin_cos();
        let w = e * s / wd_;
        let w_dot = e * (co - 0.5 * c * s / wd_);
        return with_integrals(k, c, h, w, w_dot);
    }
    let r = d.sqrt();
    // Roots s₁ ≥ s₂ of s² + cs + k, s₁ without cancellation.
    let s1 = if k >= 0.0 {
        -k / (0.5 * c + r)
    } else {
        r - 0.5 * c
    };
    let s2 = -0.5 * c - r;
    if k.abs() * h * h >= 1e-3 {
        if r * h > 20.0 {
            let (e1, e2) = ((s1 * h).exp(), (s2 * h).exp());
            let w = (e1 - e2) / (2.0 * r);
            let w_dot = (s1 * e1 - s2 * e2) / (2.0 * r);
            return with_integrals(k, c, h, w, w_dot);
        }
        let z = r * h;
        let e = (-0.5 * c * h).exp();
        let shc = if z > 0.0 { z.sinh() / z } else { 1.0 };
        let w = e * h * shc;
        let w_dot = e * (z.cosh() - 0.5 * c * h * shc);
        return with_integrals(k, c, h, w, w_dot);
    }
    // |k|h² small with ch > 1: well-separated real roots, divided differences are benign.
    let (e1, e2) = ((s1 * h).exp(), (s2 * h).exp());
    let gap = s1 - s2;
    let w = (e1 - e2) / gap;
    let w_dot = (s1 * e1 - s2 * e2) / gap;
    let w1 = h * (phi1(s1 * h) - phi1(s2 * h)) / gap;
    let w2 = h * h * (phi2(s1 * h) - phi2(s2 * h)) / gap;
    (w, w_dot, w1, w2)
}

/// W₁ and W₂ from integrating the mode's equation once and twice: w′ − 1 + c w + k W₁ = 0 and
/// w − h + c W₁ + k W₂ = 0.
fn with_integrals(k: f64, c: f64, h: f64, w: f64, w_dot: f64) -> (f64, f64, f64, f64) {
    let u = w_dot + c * w;
    let w1 = (1.0 - u) / k;
    let w2 = (h - w - c * w1) / k;
    (w, w_dot, w1, w2)
}

/// φ₁(z) = (eᶻ − 1)/z.
fn phi1(z: f64) -> f64 {
    if z == 0.0 {
        1.0
    } else {
        z.exp_m1() / z
    }
}

/// φ₂(z) = (eᶻ − 1 − z)/z², by its series near 0.
fn phi2(z: f64) -> f64 {
    if z.abs() < 0.1 {
        let (mut term, mut sum) = (0.5, 0.0);
        for n in 3..16 {
            sum += term;
            term *= z / n as f64;
        }
        sum
    } else {
        (z.exp_m1() - z) / (z * z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix4;

    /// The same quantities from nalgebra's matrix exponential of the augmented system
    /// d/dτ [q, q̇, g₁-part, g₀-part] — an independent route to the exact solution.
    fn by_matrix_exponential(k: f64, c: f64, h: f64) -> (f64, f64, f64, f64, f64) {
        // states (q, v, a, b) with q̇ = v, v̇ = −kq − cv + a, ȧ = b, ḃ = 0 → a = g₀ + g₁τ.
        #[rustfmt::skip]
        let a = Matrix4::new(
            0.0, 1.0, 0.0, 0.0,
            -k, -c, 1.0, 0.0,
            0.0, 0.0, 0.0, 1.0,
            0.0, 0.0, 0.0, 0.0,
        ) * h;
        let e = a.exp();
        // column 0: (u, u′); column 1: (w, w′); column 2: (W₁, w); column 3: (W₂, W₁)
        (e[(0, 0)], e[(0, 1)], e[(1, 1)], e[(0, 2)], e[(0, 3)])
    }

    #[test]
    fn every_regime_matches_the_matrix_exponential() {
        let h = 1e-3;
        // (k, c): slow, underdamped, near-critical, overdamped stiff, divergent, neutral
        let cases = [
            (10.0, 0.0),
            (3.0e3, 0.75),
            (1.0e6, 0.0),
            (6.4e7, 1.6e4),
            (6.4e7, 1.6001e4),
            (1.0e9, 2.5e5),
            (1.0e12, 2.5e8),
            (-50.0, 1e-3),
            (-4.0e6, 10.0),
            (0.0, 0.0),
            (1e-6, 5.0e3),
            (2.0e5, 2.0e3),
        ];
        for (k, c) in cases {
            let p = Propagator::new(k, c, h);
            let (u, w, wd, w1, w2) = by_matrix_exponential(k, c, h);
            for (name, got, want, scale) in [
                ("u", p.u, u, 1.0),
                ("w", p.w, w, h),
                ("w'", p.w_dot, wd, 1.0),
                ("W1", p.w1, w1, h * h),
                ("W2", p.w2, w2, h * h * h),
            ] {
                let tol = 1e-11 * (want.abs() + scale * u.abs().max(1.0));
                assert!(
                    (got - want).abs() <= tol,
                    "k={k} c={c}: {name} = {got}, exponential gives {want}"
                );
            }
        }
    }

    /// The fit against fresh exact propagators, over shifts across its reach (and beyond, where
    /// it must be exact), for every regime, at the substep and at coarser and finer intervals.
    #[test]
    fn fit_matches_exact_propagators_across_its_reach() {
        let cases = [
            (0.0, 0.0),
            (3.65e3, 0.9),
            (1.4e5, 35.0),
            (4.2e6, 1.05e3),
            (1.14e7, 2.86e3),
            (5.0e7, 1.24e4),
            (8.9e7, 2.2e4),
            (6.4e7, 1.6e4),
            (6.4e7, 1.6001e4),
            (6.4e7, 1.61e4),
            (1.0e9, 2.5e5),
            (2.8e11, 7.0e7),
            (9.0e14, 2.25e11),
            (-50.0, 1e-3),
            (-4.0e6, 10.0),
            (1e-6, 5.0e3),
            (2.0e5, 2.0e3),
            (1.6e7, 0.0),
        ];
        let mut fitted = 0;
        for h in [1e-5, 1e-4, 2.5e-4, 1e-3] {
            for (k0, c) in cases {
                let fit = PropagatorFit::new(k0, c, h);
                fitted += usize::from(fit.is_fitted());
                for j in -40..=40 {
                    let delta = f64::from(j) * 0.03 * FIT_NODE_SPACING / (h * h);
                    let got = fit.at(delta);
                    let want = Propagator::new(k0 + delta, c, h);
                    assert_eq!(got.k, want.k);
                    // Each coefficient against the scale of its column of the update.
                    let scale_q = want.u.abs().max(1.0);
                    for (name, g, w, scale) in [
                        ("u", got.u, want.u, scale_q),
                        ("w", got.w, want.w, h * scale_q),
                        ("w'", got.w_dot, want.w_dot, scale_q),
                        ("W1", got.w1, want.w1, h * h * scale_q),
                        ("W2", got.w2, want.w2, h * h * h * scale_q),
                    ] {
                        // 2e-13: where W₂ = (h − w − cW₁)/k cancels (kh² ≈ 0.1 with ch ≈ 2),
                        // the exact values themselves scatter by ≈ 1e-13 from one k to the next;
                        // elsewhere the two agree to a few 1e-16.
                        assert!(
                            (g - w).abs() <= 2e-13 * scale,
                            "k0={k0} c={c} h={h} δh²={:e}: {name} = {g}, exact {w}",
                            delta * h * h
                        );
                    }
                }
            }
        }
        // Most cases are fitted, so the comparison above tests the fit, not the fallback.
        assert!(fitted > 3 * cases.len(), "{fitted} fitted");
    }

    /// Undamped: the update is a rotation in (√k q, q̇), so the energy is kept.
    #[test]
    fn undamped_update_keeps_energy() {
        for (k, h) in [(3.0e3, 1e-3), (1.0e8, 1e-3), (1.0, 1e-3)] {
            let p = Propagator::new(k, 0.0, h);
            let (q, v) = p.apply(1.0, 0.3, 0.0, 0.0);
            let e0 = 0.5 * (0.09 + k);
            let e1 = 0.5 * (v * v + k * q * q);
            assert!(((e1 - e0) / e0).abs() < 1e-14, "k={k}: {e0} -> {e1}");
        }
    }
}

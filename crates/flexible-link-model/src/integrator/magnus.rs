//! The uncoupled modes (no geometric stiffening) while θ̇ changes: one substep of up to
//! [`super::MAX_MAGNUS_SUBSTEP`] per update, fourth order in the substep.
//!
//! Mode i obeys z′ = A(t) z on the augmented state z = (q, q̇, g₀, g₁) (the forcing g₀ + g₁τ
//! carried as two states, as in [`crate::propagator`]), where A(t) differs from the frozen
//! matrix only in its stiffness k(t) = ωᵢ² − θ̇(t)². The commutator-free Magnus integrator of
//! order four (two exponentials, Gauss nodes t₁ < t₂ of the substep h) is
//!
//!   Ψ = P(k̄ + ε, h/2) · P(k̄ − ε, h/2),   ε = (√3/3)(k(t₂) − k(t₁)),
//!
//! P(k, τ) the exact update over τ at a frozen stiffness k, k̄ the mean of k over the substep.
//! Expanded in ε, Ψ = P(k̄, h) + ε [∂ₖP, P](k̄, h/2) + O(ε²): the frozen-mean update over the
//! whole substep (a [`PropagatorFit`] at h, the step of the old scheme) plus a correction D z.
//! D = [∂ₖP, P] changes with k̄ only by a relative (k̄ − ωᵢ²)h² ≈ 1e-4, so it is computed once
//! per substep length, at the resting beam's stiffness; what that neglects, and the O(ε²)
//! terms (ε h² ≈ 1e-6), are far below the scheme's own error. Per mode and substep this is one
//! fit evaluation and one update of eight extra terms, instead of the four frozen-mean
//! substeps of 0.25 ms it replaces, and it is more accurate than they were.

use super::super::propagator::{Propagator, PropagatorFit, FIT_NODE_SPACING};
use super::ModalIntegrator;
use crate::state::LinkState;

/// √3/3: ε's factor.
const SQRT3_3: f64 = 0.577_350_269_189_625_8;

/// Two-point Gauss–Legendre nodes on [0, 1].
const GAUSS_2: [f64; 2] = [0.211_324_865_405_187_1, 0.788_675_134_594_812_9];

/// The stiffness step e of D's central difference, as e·(h/2)²: D = (P₊P₋ − P₋P₊)/(2e) with
/// P± = P(k ± e, h/2) is [∂ₖP, P] to a relative (e h²/4)² ≈ 1e-8, and the rounding of the
/// products enters D·ε at ≈ 1e-16 · ε/e, ε/e below 1e-2.
const COMMUTATOR_STEP: f64 = 1e-4;

/// Everything the uncoupled varying substep needs that depends on its length alone.
#[derive(Clone, Debug)]
pub(super) struct SubstepTable {
    /// Per coefficient c (u, w, ẇ, W₁, W₂) and power p, the modes' quartics in x = δh²/η:
    /// entry (5c + p)·n + i (zeros for a mode in `exact`).
    quartics: Vec<f64>,
    /// The modes whose fit is not usable (see [`PropagatorFit`]): computed exactly.
    exact: Vec<usize>,
    /// D's two rows over (q, q̇, g₀, g₁): entry (4r + j)·n + i.
    commutator: Vec<f64>,
}

/// The augmented update of one mode over τ as its two non-trivial rows and the forcing block:
/// rows (q, q̇) over columns (q, q̇, g₀, g₁); the forcing rows are (g₀ + τ g₁, g₁).
fn rows(p: &Propagator) -> [[f64; 4]; 2] {
    [[p.u, p.w, p.w1, p.w2], [-p.k * p.w, p.w_dot, p.w, p.w1]]
}

/// The top two rows of the augmented product A·B (A applied after B) over τ.
fn product(a: &[[f64; 4]; 2], b: &[[f64; 4]; 2], tau: f64) -> [[f64; 4]; 2] {
    let mut out = [[0.0; 4]; 2];
    for r in 0..2 {
        for j in 0..4 {
            // B's forcing rows: g₀ → g₀ + τ g₁, g₁ → g₁.
            let forcing = match j {
                2 => a[r][2],
                3 => a[r][2] * tau + a[r][3],
                _ => 0.0,
            };
            out[r][j] = a[r][0] * b[0][j] + a[r][1] * b[1][j] + forcing;
        }
    }
    out
}

/// D = [∂ₖP, P] at (k, c) over half of h, by the central difference of the two orders of
/// P(k + e)·P(k − e); zero where it does not come out finite (a mode so stiff that ε/k is
/// below rounding anyway).
fn commutator(k: f64, c: f64, h: f64) -> [[f64; 4]; 2] {
    let tau = 0.5 * h;
    let e = COMMUTATOR_STEP / (tau * tau);
    let plus = rows(&Propagator::new(k + e, c, tau));
    let minus = rows(&Propagator::new(k - e, c, tau));
    let (pm, mp) = (product(&plus, &minus, tau), product(&minus, &plus, tau));
    let mut d = [[0.0; 4]; 2];
    for r in 0..2 {
        for j in 0..4 {
            d[r][j] = (pm[r][j] - mp[r][j]) / (2.0 * e);
        }
    }
    if d.iter().flatten().all(|x| x.is_finite()) {
        d
    } else {
        [[0.0; 4]; 2]
    }
}

impl SubstepTable {
    /// The fits and corrections of modes (ω², c) over substeps of h.
    pub(super) fn new(omega2: &[f64], damping: &[f64], h: f64) -> SubstepTable {
        let n = omega2.len();
        let mut quartics = vec![0.0; 25 * n];
        let mut exact = Vec::new();
        let mut commutator_rows = vec![0.0; 8 * n];
        for i in 0..n {
            match PropagatorFit::new(omega2[i], damping[i], h).quartics() {
                Some(q) => {
                    for (c, quartic) in q.iter().enumerate() {
                        for (p, a) in quartic.iter().enumerate() {
                            quartics[(5 * c + p) * n + i] = *a;
                        }
                    }
                }
                None => exact.push(i),
            }
            let d = commutator(omega2[i], damping[i], h);
            for r in 0..2 {
                for j in 0..4 {
                    commutator_rows[(4 * r + j) * n + i] = d[r][j];
                }
            }
        }
        SubstepTable {
            quartics,
            exact,
            commutator: commutator_rows,
        }
    }
}

/// What one varying substep needs besides the table: its length, where it starts in the step,
/// and the step's excitation as (θ̇₀, θ̈₀, dθ̈/dt, moment at the substep's start, its rate).
pub(super) struct Substep {
    /// The substep's length [s].
    pub h: f64,
    /// Its start, from the step's start [s].
    pub start: f64,
    /// θ̇ at the step's start [rad/s].
    pub speed0: f64,
    /// θ̈ at the step's start [rad/s²].
    pub accel0: f64,
    /// dθ̈/dt over the step [rad/s³].
    pub accel_rate: f64,
    /// The actuator moment at the substep's start [N·m].
    pub moment: f64,
    /// Its rate [N·m/s].
    pub moment_rate: f64,
}

impl ModalIntegrator {
    /// Advances the uncoupled modes over one varying substep (see the module docs).
    pub(super) fn magnus_substep(&mut self, state: &mut LinkState, s: &Substep) {
        let n = self.omega2.len();
        let speed = |t: f64| s.speed0 + s.accel0 * t + 0.5 * s.accel_rate * t * t;
        let t = s.start;
        let mean_speed2: f64 = super::GAUSS_3
            .iter()
            .map(|&(x, w)| w * speed(t + x * s.h).powi(2))
            .sum();
        // k(t) = ω² − θ̇², so ε = (√3/3)(θ̇(t₁)² − θ̇(t₂)²), the same for every mode.
        let eps =
            SQRT3_3 * (speed(t + GAUSS_2[0] * s.h).powi(2) - speed(t + GAUSS_2[1] * s.h).powi(2));
        let accel = s.accel0 + s.accel_rate * t;
        let (omega2, damping) = (&self.omega2, &self.damping);
        let table = self
            .tables
            .get_or_insert_with(s.h.to_bits(), || SubstepTable::new(omega2, damping, s.h));
        // The frozen-mean coefficients of every mode: from the fits when the shift is within
        // their reach (it is the same shift −θ̇² for every mode), else exactly.
        let delta = -mean_speed2;
        let x = delta * s.h * s.h / FIT_NODE_SPACING;
        let coef = &mut self.scratch;
        coef.resize(5 * n, 0.0);
        if x.abs() <= 1.0 {
            for (c, out) in coef.chunks_exact_mut(n).enumerate() {
                let a = |p: usize| &table.quartics[(5 * c + p) * n..(5 * c + p + 1) * n];
                let (a0, a1, a2, a3, a4) = (a(0), a(1), a(2), a(3), a(4));
                for i in 0..n {
                    out[i] = a0[i] + x * (a1[i] + x * (a2[i] + x * (a3[i] + x * a4[i])));
                }
            }
            for &i in &table.exact {
                let p = Propagator::new(omega2[i] + delta, damping[i], s.h);
                for (c, v) in [p.u, p.w, p.w_dot, p.w1, p.w2].into_iter().enumerate() {
                    coef[c * n + i] = v;
                }
            }
        } else {
            for i in 0..n {
                let p = Propagator::new(omega2[i] + delta, damping[i], s.h);
                for (c, v) in [p.u, p.w, p.w_dot, p.w1, p.w2].into_iter().enumerate() {
                    coef[c * n + i] = v;
                }
            }
        }
        let (u, rest) = coef.split_at(n);
        let (w, rest) = rest.split_at(n);
        let (w_dot, rest) = rest.split_at(n);
        let (w1, w2) = rest.split_at(n);
        let d = |r: usize, j: usize| &table.commutator[(4 * r + j) * n..(4 * r + j + 1) * n];
        let (d00, d01, d02, d03) = (d(0, 0), d(0, 1), d(0, 2), d(0, 3));
        let (d10, d11, d12, d13) = (d(1, 0), d(1, 1), d(1, 2), d(1, 3));
        let (f, b) = (&self.rotation_load[..n], &self.moment_load[..n]);
        let (q, v) = (&mut state.q[..n], &mut state.q_dot[..n]);
        for i in 0..n {
            let g0 = -accel * f[i] + s.moment * b[i];
            let g1 = -s.accel_rate * f[i] + s.moment_rate * b[i];
            let (q0, v0) = (q[i], v[i]);
            let k = omega2[i] + delta;
            q[i] = u[i] * q0
                + w[i] * v0
                + w1[i] * g0
                + w2[i] * g1
                + eps * (d00[i] * q0 + d01[i] * v0 + d02[i] * g0 + d03[i] * g1);
            v[i] = -k * w[i] * q0
                + w_dot[i] * v0
                + w[i] * g0
                + w1[i] * g1
                + eps * (d10[i] * q0 + d11[i] * v0 + d12[i] * g0 + d13[i] * g1);
        }
    }
}

//! `ModalIntegrator`: the beam in mass-normalised modal coordinates of the resting beam, each
//! mode advanced by its exact update ([`Propagator`]).
//!
//! In these coordinates M = I, K = diag(ω²), C = diag(αω² + β), and the rotation's softening
//! −θ̇²M = −θ̇² I is diagonal too, so without stiffening the modes stay uncoupled. Over an interval
//! with θ̈ and the actuator moment varying at most linearly, the update is exact when θ̇ is
//! constant. While θ̇ changes, the interval is cut into equal substeps (to within 1e-9
//! relative, so that a step a few ulps long keeps its count):
//! - uncoupled modes: substeps of at most `max_substep` (1 ms), each one update of the
//!   fourth-order commutator-free Magnus scheme, linearised in θ̇²'s change over the substep
//!   (`integrator/magnus.rs`);
//! - with geometric stiffening: substeps of at most `max_coupled_substep` (0.25 ms), each with
//!   θ̇² frozen at its mean over the substep (second order). Stiffening adds θ̇² G,
//!   G = Φᵀ K_G Φ: its diagonal enters the exact update, its off-diagonal coupling is carried as
//!   a forcing, predicted and corrected once per substep.
//!
//! Both are unconditionally stable. A substep's propagators differ from the resting beam's only
//! by the stiffness shift δ = −θ̇² (+ θ̇²G), tiny against 1/h² (|δ|h² ≈ 1.6e-4 at 12.6 rad/s and
//! 1 ms), so they come from per-mode quartic fits in δ ([`PropagatorFit`], built once per
//! substep length) instead of fresh exponentials, sines and cosines.

use nalgebra::{DMatrix, DVector};

use super::assembly::Beam;
use super::modes::Modes;
use super::propagator::{Propagator, PropagatorFit};
use super::recent::Recent;
use super::state::LinkState;

mod magnus;
mod rates;
mod step_key;

use magnus::{Substep, SubstepTable};
use step_key::Remainder;

pub use rates::ModalJacobian;

/// The excitation over one interval [0, h].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Excitation {
    /// θ̈ at the interval's start [rad/s²].
    pub motor_acceleration: f64,
    /// dθ̈/dt over the interval [rad/s³].
    pub motor_acceleration_rate: f64,
    /// Actuator moment at the start, varying linearly to `moment_end` [N·m].
    pub moment_start: f64,
    /// Actuator moment at the end [N·m].
    pub moment_end: f64,
}

/// The default longest substep while the hub speed changes and the modes are coupled by the
/// geometric stiffening [s] (the frozen-mean substep, second order).
pub const MAX_SUBSTEP: f64 = 2.5e-4;

/// The default longest substep while the hub speed changes and the modes are uncoupled [s]
/// (the fourth-order substep of `integrator/magnus.rs`).
pub const MAX_MAGNUS_SUBSTEP: f64 = 1e-3;

/// The relative excess of h over a multiple of the substep that does not add a substep. A
/// master's h = t₊ − t differs from the step it means by a few ulps of t, 2.4e-12 of a 1 ms
/// step at t = 30 s (libcosim): 1e-9 covers t up to ~10⁴ s and is far below any difference a
/// master means.
const SUBSTEP_SLACK: f64 = 1e-9;

/// How many substep lengths (and steady keys) keep their propagators (see [`Recent`]).
const RECENT_KEYS: usize = 16;

/// 3-point Gauss–Legendre on [0, 1]: exact for the quartic θ̇(τ)².
const GAUSS_3: [(f64, f64); 3] = [
    (0.112_701_665_379_258_31, 5.0 / 18.0),
    (0.5, 8.0 / 18.0),
    (0.887_298_334_620_741_7, 5.0 / 18.0),
];

/// The beam's modes, their loads and the propagators of the last step (see the module docs).
#[derive(Clone, Debug)]
pub struct ModalIntegrator {
    shapes: DMatrix<f64>,
    omega2: Vec<f64>,
    damping: Vec<f64>,
    /// Φᵀ f.
    rotation_load: Vec<f64>,
    /// Φᵀ b: the unit moment pair in modal coordinates (zero without an actuator).
    moment_load: Vec<f64>,
    /// G = Φᵀ K_G Φ, when stiffening is on.
    coupling: Option<DMatrix<f64>>,
    /// G's diagonal (zeros without stiffening): mode i's stiffness is ω² + θ̇²(Gᵢᵢ − 1).
    coupling_diagonal: Vec<f64>,
    /// The longest substep while the hub speed changes, modes uncoupled [s].
    pub max_substep: f64,
    /// The longest substep while the stiffening couples the modes [s].
    pub max_coupled_substep: f64,
    /// Propagators of the last (substep, mean θ̇²) used, and that key.
    props: Vec<Propagator>,
    props_key: Option<(u64, u64)>,
    /// The steady propagators of the last few (substep, θ̇²) keys, by their bits.
    steady: Recent<(u64, u64), Vec<Propagator>>,
    /// Per mode, the propagators' fit in the stiffness shift, for the last few substep
    /// lengths (by their bits).
    fits: Recent<u64, Vec<PropagatorFit>>,
    /// The uncoupled varying substep's fits and corrections, for the last few substep lengths.
    tables: Recent<u64, SubstepTable>,
    /// Scratch for that substep's coefficients, so a step allocates nothing.
    scratch: Vec<f64>,
    /// The last step length's bits and its key (see `integrator/step_key.rs`).
    last_key: (u64, f64),
    /// Per mode c + ω (ascending): how fast it changes over a remainder step [1/s].
    resolution: Vec<f64>,
    /// θ̇² below which every mode's stiffness ω² + θ̇²(Gᵢᵢ − 1) rounds to ω² [rad²/s²].
    negligible_speed2: f64,
    /// Scratch for the modal forcing g₀ + g₁τ, so a step allocates nothing.
    g0: Vec<f64>,
    g1: Vec<f64>,
}

impl ModalIntegrator {
    /// `moment_shape`: the actuator's unit moment pair over the free DOFs, if there is one.
    pub fn new(
        beam: &Beam,
        modes: Modes,
        stiffening: bool,
        moment_shape: Option<&DVector<f64>>,
    ) -> Self {
        let phi = modes.shapes;
        let project = |v: &DVector<f64>| (phi.transpose() * v).iter().copied().collect();
        let omega2: Vec<f64> = modes.eigenvalues.iter().copied().collect();
        let n = omega2.len();
        let damping: Vec<f64> = omega2
            .iter()
            .map(|w2| beam.stiffness_damping * w2 + beam.mass_damping)
            .collect();
        let moment_load = match moment_shape {
            Some(b) => project(b),
            None => vec![0.0; n],
        };
        let resolution = omega2
            .iter()
            .zip(&damping)
            .map(|(w2, c): (&f64, &f64)| c + w2.max(0.0).sqrt())
            .collect();
        let coupling = stiffening.then(|| phi.transpose() * &beam.geometric_stiffness * &phi);
        let coupling_diagonal = match &coupling {
            Some(g) => g.diagonal().iter().copied().collect(),
            None => vec![0.0; n],
        };
        // A quarter of an ulp of ωᵢ² over |Gᵢᵢ − 1|, the smallest over the modes: a shift
        // below it rounds away (below half an ulp) in every mode.
        let negligible_speed2 = omega2
            .iter()
            .zip(&coupling_diagonal)
            .map(|(w2, g): (&f64, &f64)| {
                let w2 = w2.abs();
                let ulp = f64::from_bits(w2.to_bits() + 1) - w2;
                0.25 * ulp / (g - 1.0).abs()
            })
            .fold(f64::INFINITY, f64::min);
        ModalIntegrator {
            rotation_load: project(&beam.rotation_load),
            moment_load,
            coupling,
            coupling_diagonal,
            shapes: phi,
            omega2,
            damping,
            max_substep: MAX_MAGNUS_SUBSTEP,
            max_coupled_substep: MAX_SUBSTEP,
            props: Vec::new(),
            props_key: None,
            steady: Recent::new(RECENT_KEYS),
            fits: Recent::new(RECENT_KEYS),
            tables: Recent::new(RECENT_KEYS),
            scratch: Vec::new(),
            last_key: (0.0_f64.to_bits(), 0.0),
            resolution,
            negligible_speed2,
            g0: vec![0.0; n],
            g1: vec![0.0; n],
        }
    }

    /// How many modes (= free DOFs) the beam has.
    pub fn mode_count(&self) -> usize {
        self.omega2.len()
    }

    /// ω² of the resting beam's modes [rad²/s²], lowest first.
    pub fn eigenvalues(&self) -> &[f64] {
        &self.omega2
    }

    /// Φ: column i is mode i over the free DOFs.
    pub fn shapes(&self) -> &DMatrix<f64> {
        &self.shapes
    }

    /// Φᵀ f: the modal loads of a unit hub acceleration (the coupling vector in modal
    /// coordinates; with M = I, fᵀM⁻¹f is its squared norm).
    pub fn modal_rotation_load(&self) -> &[f64] {
        &self.rotation_load
    }

    /// Φᵀ b: the actuator's unit moment pair in modal coordinates (zeros without one).
    pub fn modal_moment_load(&self) -> &[f64] {
        &self.moment_load
    }

    /// G = Φᵀ K_G Φ when geometric stiffening is on.
    pub fn coupling(&self) -> Option<&DMatrix<f64>> {
        self.coupling.as_ref()
    }

    /// q̈ of the modal equations at `state` under hub acceleration `motor_acceleration` and
    /// actuator moment `moment`: −θ̈ Φᵀf + m Φᵀb − c q̇ − (ω² − θ̇²) q (− θ̇² G q with
    /// stiffening), the same equations [`ModalIntegrator::advance`] integrates.
    pub fn modal_acceleration(
        &self,
        state: &LinkState,
        motor_acceleration: f64,
        moment: f64,
    ) -> Vec<f64> {
        (0..self.omega2.len())
            .map(|i| self.modal_acceleration_of(i, state, motor_acceleration, moment))
            .collect()
    }

    /// δ = Φ q.
    pub fn to_physical(&self, q: &[f64]) -> Vec<f64> {
        (&self.shapes * DVector::from_column_slice(q))
            .iter()
            .copied()
            .collect()
    }

    /// A sensor row r (y = r·δ) in modal coordinates: Φᵀ r (y = (Φᵀr)·q).
    pub fn project_row(&self, row: &DVector<f64>) -> DVector<f64> {
        self.shapes.transpose() * row
    }

    /// Makes `self.props` the propagators for (substep, mean θ̇²); a steady step reuses them.
    fn refresh(&mut self, h: f64, mean_speed2: f64) {
        // A θ̇² that moves no mode's stiffness off its resting value (the residual speed of a
        // move that has ended, ~1e-15 rad/s) gives the resting propagators bit for bit: keyed
        // as zero, it finds them instead of computing them again.
        let mean_speed2 = if mean_speed2.abs() < self.negligible_speed2 {
            0.0
        } else {
            mean_speed2
        };
        let key = (h.to_bits(), mean_speed2.to_bits());
        if self.props_key == Some(key) {
            return;
        }
        let (omega2, damping, diagonal) = (&self.omega2, &self.damping, &self.coupling_diagonal);
        let props = self.steady.get_or_insert_with(key, || {
            (0..omega2.len())
                .map(|i| {
                    let k = omega2[i] + mean_speed2 * (diagonal[i] - 1.0);
                    Propagator::new(k, damping[i], h)
                })
                .collect()
        });
        self.props.clear();
        self.props.extend_from_slice(props);
        self.props_key = Some(key);
    }

    /// Makes `self.props` the propagators for (substep, mean θ̇²) from the fits for that
    /// substep, fitting anew only for a substep length not among the last few. The result
    /// depends on (h, mean θ̇²) alone, not on what was cached before.
    fn shift(&mut self, h: f64, mean_speed2: f64) {
        let (omega2, damping) = (&self.omega2, &self.damping);
        let fits = self.fits.get_or_insert_with(h.to_bits(), || {
            (0..omega2.len())
                .map(|i| PropagatorFit::new(omega2[i], damping[i], h))
                .collect()
        });
        self.props.clear();
        self.props.extend(
            fits.iter()
                .zip(&self.coupling_diagonal)
                .map(|(fit, g)| fit.at(mean_speed2 * (g - 1.0))),
        );
        self.props_key = None;
    }

    /// The longest substep while the hub speed changes: `max_coupled_substep` with
    /// stiffening, `max_substep` without [s].
    pub fn longest_substep(&self) -> f64 {
        if self.coupling.is_some() {
            self.max_coupled_substep
        } else {
            self.max_substep
        }
    }

    /// How many substeps [`ModalIntegrator::advance`] takes for this step (as f64, so an
    /// absurd h shows as such instead of saturating).
    pub fn substeps(&self, state: &LinkState, h: f64, exc: &Excitation) -> f64 {
        let varying = exc.motor_acceleration != 0.0 || exc.motor_acceleration_rate != 0.0;
        let coupled = self.coupling.is_some() && (state.motor_speed != 0.0 || varying);
        if varying || coupled {
            let longest = self.longest_substep();
            // A step a few ulps longer than a multiple of the substep (a master that passes
            // h = t₊ − t as a difference of doubles, as libcosim does) keeps that many
            // substeps instead of taking one more.
            (h / longest * (1.0 - SUBSTEP_SLACK)).ceil().max(1.0)
        } else {
            1.0
        }
    }

    /// Advances `state` over h (θ, θ̇ exactly; the modes as described in the module docs).
    pub fn advance(&mut self, state: &mut LinkState, h: f64, exc: &Excitation) {
        let (a0, a1) = (exc.motor_acceleration, exc.motor_acceleration_rate);
        let (theta0, speed0) = (state.motor_angle, state.motor_speed);
        let speed = |t: f64| speed0 + a0 * t + 0.5 * a1 * t * t;
        let varying = a0 != 0.0 || a1 != 0.0;
        // The uncoupled modes advance over h's key, then over the remainder (if any); the
        // coupled path keys its propagators by h itself.
        let span = if self.coupling.is_none() {
            let new_length = self.last_key.0 != h.to_bits();
            let span = self.step_key(h);
            if new_length {
                // The first step of a length computes what any step of it needs (both cheap
                // look-ups when cached), so no later step does.
                self.prepare_uncoupled(span, 0.0);
            }
            span
        } else {
            h
        };
        let substeps = self.substeps(state, span, exc) as usize;
        let hs = span / substeps as f64;
        let moment_rate = (exc.moment_end - exc.moment_start) / h;
        for j in 0..substeps {
            let t = j as f64 * hs;
            if varying && self.coupling.is_none() {
                let substep = Substep {
                    h: hs,
                    start: t,
                    speed0,
                    accel0: a0,
                    accel_rate: a1,
                    moment: exc.moment_start + moment_rate * t,
                    moment_rate,
                };
                self.magnus_substep(state, &substep);
                continue;
            }
            let mean_speed2 = if varying {
                GAUSS_3
                    .iter()
                    .map(|&(x, w)| w * speed(t + x * hs).powi(2))
                    .sum()
            } else {
                speed0 * speed0
            };
            let accel = a0 + a1 * t;
            let moment = exc.moment_start + moment_rate * t;
            // Forcing g₀ + g₁τ of each mode over the substep, before coupling.
            for i in 0..self.omega2.len() {
                let (f, b) = (self.rotation_load[i], self.moment_load[i]);
                self.g0[i] = -accel * f + moment * b;
                self.g1[i] = -a1 * f + moment_rate * b;
            }
            if varying {
                self.shift(hs, mean_speed2);
            } else {
                self.refresh(hs, mean_speed2);
            }
            match &self.coupling {
                Some(g) if mean_speed2 != 0.0 => self.coupled_substep(g, state, hs, mean_speed2),
                _ => {
                    for (i, p) in self.props.iter().enumerate() {
                        let (q, v) = p.apply(state.q[i], state.q_dot[i], self.g0[i], self.g1[i]);
                        state.q[i] = q;
                        state.q_dot[i] = v;
                    }
                }
            }
        }
        state.motor_angle = theta0 + speed0 * h + 0.5 * a0 * h * h + a1 * h * h * h / 6.0;
        state.motor_speed = speed(h);
        if span != h {
            let remainder = Remainder {
                dh: h - span,
                accel: a0 + a1 * span,
                accel_rate: a1,
                moment: exc.moment_start + moment_rate * span,
                moment_rate,
            };
            self.remainder(state, &remainder);
        }
    }

    /// Computes now what steps of h from a hub turning at `motor_speed` will need: the
    /// propagators of a steady hub and the fits of an accelerating one, so that the first such
    /// step costs no more than the next. Changes no result (the caches hold values that depend
    /// on their keys alone); an h no step could take is ignored.
    pub fn prepare(&mut self, h: f64, motor_speed: f64) {
        if !(h.is_finite() && h > 0.0 && motor_speed.is_finite()) {
            return;
        }
        let span = if self.coupling.is_none() {
            self.step_key(h)
        } else {
            h
        };
        let substeps = (span / self.longest_substep() * (1.0 - SUBSTEP_SLACK))
            .ceil()
            .max(1.0);
        if substeps > 1e6 {
            return;
        }
        let hs = span / substeps;
        let speed2 = motor_speed * motor_speed;
        if self.coupling.is_none() {
            self.prepare_uncoupled(span, speed2);
        } else {
            self.shift(hs, 0.0);
            self.refresh(if speed2 != 0.0 { hs } else { span }, speed2);
        }
    }

    /// Without stiffening: the substep table of an accelerating step over `span` (a key) and
    /// the propagators of a steady one at θ̇² = `speed2`.
    fn prepare_uncoupled(&mut self, span: f64, speed2: f64) {
        let substeps = (span / self.max_substep * (1.0 - SUBSTEP_SLACK))
            .ceil()
            .max(1.0);
        if substeps > 1e6 {
            return;
        }
        let hs = span / substeps;
        let (omega2, damping) = (&self.omega2, &self.damping);
        self.tables
            .get_or_insert_with(hs.to_bits(), || SubstepTable::new(omega2, damping, hs));
        self.refresh(span, speed2);
    }

    /// A substep with the off-diagonal stiffening θ̇²G q carried as a forcing: predicted with
    /// q + q̇τ, then corrected once with the chord from q to the predicted end.
    fn coupled_substep(&self, g: &DMatrix<f64>, state: &mut LinkState, hs: f64, speed2: f64) {
        let q0 = DVector::from_column_slice(&state.q);
        let v0 = DVector::from_column_slice(&state.q_dot);
        let off_diagonal = |x: &DVector<f64>| {
            let mut y = g * x;
            for i in 0..x.len() {
                y[i] -= g[(i, i)] * x[i];
            }
            y * (-speed2)
        };
        let run = |c0: &DVector<f64>, c1: &DVector<f64>| -> (Vec<f64>, Vec<f64>) {
            self.props
                .iter()
                .enumerate()
                .map(|(i, p)| p.apply(q0[i], v0[i], self.g0[i] + c0[i], self.g1[i] + c1[i]))
                .unzip()
        };
        let c0 = off_diagonal(&q0);
        let (predicted, _) = run(&c0, &off_diagonal(&v0));
        let chord = (DVector::from_vec(predicted) - &q0) / hs;
        let (q, v) = run(&c0, &off_diagonal(&chord));
        state.q = q;
        state.q_dot = v;
    }
}

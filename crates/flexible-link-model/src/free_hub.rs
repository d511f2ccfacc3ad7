//! `FreeHub`: the hub driven by a torque instead of a prescribed θ̈ (docs/MODEL.md, section
//! Torque-driven hub). θ joins the beam's coordinates and the hub equation
//!
//! ```text
//! (J_h + J) θ̈ + fᵀδ̈ + β fᵀδ̇ + b θ̇ = τ
//! ```
//!
//! shares f with the beam's equations. In the resting beam's modal coordinates q (M = I,
//! g = Φᵀf) the undamped coupled system has the mass [[J_t, gᵀ], [g, I]], J_t = J_h + J, and the
//! stiffness diag(0, ω²). Its modes are a rigid rotation and n elastic modes whose eigenvalues
//! are the roots of the secular equation
//!
//! ```text
//! J_t − |g|² + Σᵢ gᵢ² ωᵢ² / (ωᵢ² − λ) = 0,
//! ```
//!
//! one in each interval (ωₖ², ωₖ₊₁²) and one above ωₙ², with shapes qₖ ∝ gᵢ / (ωᵢ² − λₖ),
//! θₖ = −gᵀqₖ / J_t. The damping is not diagonal in them, but nearly: the stiffness damping αK
//! and βM_c are, and the rest of the friction and mass damping acts through θ̇ alone, so in
//! the coupled modes D = diag(αλ + β) + a rᵀ with θ̇ = rᵀη̇. Over a substep of at most
//! `max_substep` the linear system is advanced exactly: the rigid and the low modes (those a
//! substep resolves, λhs² ≤ π²) as one block by its matrix exponential, full D included, each
//! stiff mode by its own exact [`crate::propagator::Propagator`]. The stiff modes' share of
//! a rᵀ (the hub hardly loads them and αλ overdamps them) and the softening θ̇²(I − G)q, which
//! depends on the state's own θ̇, are carried as a forcing, predicted and corrected once per
//! substep.

use nalgebra::{DMatrix, DVector};

use super::assembly::Beam;
use super::integrator::{ModalIntegrator, MAX_SUBSTEP};
use super::modes::Modes;
use super::recent::Recent;
use super::state::LinkState;

mod update;

use update::SubstepUpdate;

/// The excitation of a torque-driven step over [0, h]: drive torque and actuator moment, each
/// varying linearly.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TorqueExcitation {
    /// Drive torque at the start [N·m].
    pub torque: f64,
    /// dτ/dt [N·m/s].
    pub torque_rate: f64,
    /// Actuator moment at the start [N·m].
    pub moment_start: f64,
    /// Actuator moment at the end [N·m].
    pub moment_end: f64,
}

/// The coupled rigid–elastic system of a torque-driven hub.
#[derive(Clone, Debug)]
pub struct FreeHub {
    /// J_t = J_h + J [kg·m²].
    total_inertia: f64,
    friction: f64,
    mass_damping: f64,
    stiffness_damping: f64,
    /// g = Φᵀf and ω² of the clamped modes, the unit moment pair in them.
    g: Vec<f64>,
    moment_load: Vec<f64>,
    coupling: Option<DMatrix<f64>>,
    /// λ of the coupled modes, the rigid one (0) first.
    eigenvalues: Vec<f64>,
    /// Column k: coupled mode k over (θ, q), mass-normalised.
    shapes: DMatrix<f64>,
    /// The damping in the coupled modes, D = diag(d) + a rᵀ (r = `theta_row`): d = αλ + β.
    damping_diagonal: DVector<f64>,
    /// a = Yᵀu: the friction's and the mass damping moment's modal load per unit θ̇.
    damping_load: DVector<f64>,
    /// Yᵀ diag(0, G) Y with geometric stiffening.
    stiffening: Option<DMatrix<f64>>,
    /// Row θ of Y: θ̇ = rᵀη̇, and the drive torque's modal load.
    theta_row: DVector<f64>,
    /// Yᵀ(0, Φᵀb): the unit actuator moment's modal load.
    moment_modal: DVector<f64>,
    /// The longest substep [s].
    pub max_substep: f64,
    updates: Recent<u64, SubstepUpdate>,
}

/// The root of the secular function in (lo, lo + width) (width = ∞ above the last pole),
/// written as λ = lo + t so that λ − ωᵢ² keeps its precision near the pole at lo.
fn secular_root(j_e: f64, g2w2: &[f64], omega2: &[f64], lo: f64, width: f64) -> f64 {
    let f = |t: f64| {
        j_e + g2w2
            .iter()
            .zip(omega2)
            .map(|(a, w2)| a / ((w2 - lo) - t))
            .sum::<f64>()
    };
    let (mut a, mut b) = (0.0, width);
    if !width.is_finite() {
        b = lo.max(1.0);
        while f(b) < 0.0 {
            b *= 2.0;
        }
    }
    // F rises monotonically from −∞ at the pole to +∞ at the next one: bisection to the last
    // bit.
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        if f(m) < 0.0 {
            a = m;
        } else {
            b = m;
        }
    }
    lo + 0.5 * (a + b)
}

/// Natural frequencies [Hz] of a torque-driven hub's elastic modes, lowest first, on a hub of
/// inertia `hub_inertia` [kg·m²] turning steadily at `motor_speed` [rad/s]: the coupled modes
/// of [`FreeHub`] built on the beam's modes at that speed (stiffness K − θ̇²M, + θ̇²K_G with
/// `stiffening`; the rigid rotation keeps none, so the secular equation holds as at rest).
/// Empty when the eigen analysis overflows; all 0 once the speed has made a mode of the beam
/// divergent, where the secular equation no longer separates the roots.
pub fn coupled_frequencies_hz(
    beam: &Beam,
    hub_inertia: f64,
    motor_speed: f64,
    stiffening: bool,
) -> Vec<f64> {
    let Some(modes) = Modes::try_at_speed(beam, motor_speed, stiffening) else {
        return Vec::new();
    };
    let n = modes.count();
    if modes.eigenvalues.iter().any(|&l| l <= 0.0) {
        return vec![0.0; n];
    }
    let integrator = ModalIntegrator::new(beam, modes, false, None);
    let hub = FreeHub::new(beam, &integrator, hub_inertia, 0.0);
    hub.eigenvalues()[1..]
        .iter()
        .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
        .collect()
}

/// M_c x for x = (θ, q), M_c = [[J_t, gᵀ], [g, I]].
fn mass_product(x: &DVector<f64>, total_inertia: f64, g: &[f64]) -> DVector<f64> {
    let n = g.len();
    let mut y = DVector::zeros(n + 1);
    y[0] = total_inertia * x[0];
    for i in 0..n {
        y[0] += g[i] * x[i + 1];
        y[i + 1] = g[i] * x[0] + x[i + 1];
    }
    y
}

impl FreeHub {
    /// The coupled system of `beam` (modes of `integrator`) on a hub of inertia `hub_inertia`
    /// [kg·m²] with viscous friction `friction` [N·m·s/rad].
    pub fn new(beam: &Beam, integrator: &ModalIntegrator, hub_inertia: f64, friction: f64) -> Self {
        let g: Vec<f64> = integrator.modal_rotation_load().to_vec();
        let omega2 = integrator.eigenvalues();
        let n = g.len();
        let total_inertia = hub_inertia + beam.rigid_inertia;
        let j_e = total_inertia - g.iter().map(|x| x * x).sum::<f64>();
        let g2w2: Vec<f64> = g.iter().zip(omega2).map(|(x, w2)| x * x * w2).collect();
        let mut eigenvalues = vec![0.0];
        let mut shapes = DMatrix::zeros(n + 1, n + 1);
        shapes[(0, 0)] = 1.0 / total_inertia.sqrt();
        for k in 0..n {
            let width = if k + 1 < n {
                omega2[k + 1] - omega2[k]
            } else {
                f64::INFINITY
            };
            // A mode the hub does not load (gₖ = 0) keeps its clamped ω² and shape.
            let (lambda, q) = if g2w2[k] == 0.0 {
                (omega2[k], (0..n).map(|i| f64::from(i == k)).collect())
            } else {
                let lambda = secular_root(j_e, &g2w2, omega2, omega2[k], width);
                let t = lambda - omega2[k];
                // qᵢ ∝ gᵢ/(ωᵢ² − λ), scaled by −t so that a root next to its pole (t → 0, a
                // stiff mode the hub hardly loads) gives gₖ eₖ instead of ∞.
                let q: Vec<f64> = (0..n)
                    .map(|i| {
                        if i == k {
                            g[k]
                        } else {
                            t * g[i] / (t - (omega2[i] - omega2[k]))
                        }
                    })
                    .collect();
                (lambda, q)
            };
            let gq: f64 = g.iter().zip(&q).map(|(a, b)| a * b).sum();
            let theta = -gq / total_inertia;
            // yᵀ M_c y = J_t θ² + 2θ gᵀq + qᵀq.
            let norm = (total_inertia * theta * theta
                + 2.0 * theta * gq
                + q.iter().map(|x| x * x).sum::<f64>())
            .sqrt();
            shapes[(0, k + 1)] = theta / norm;
            for i in 0..n {
                shapes[(i + 1, k + 1)] = q[i] / norm;
            }
            eigenvalues.push(lambda);
        }
        // Shapes from the secular equation are mass-orthonormal only to ~1e-8 (the stiff modes'
        // roots sit next to their poles); Gram–Schmidt in the M_c inner product, from the
        // rigid and lowest modes up and twice, restores it to rounding without moving the low
        // modes, which the secular vectors give best.
        for _ in 0..2 {
            for k in 0..=n {
                for j in 0..k {
                    let mj = mass_product(&shapes.column(j).into_owned(), total_inertia, &g);
                    let c = mj.dot(&shapes.column(k));
                    let yj = shapes.column(j).into_owned();
                    let mut yk = shapes.column_mut(k);
                    yk -= yj * c;
                }
                let mk = mass_product(&shapes.column(k).into_owned(), total_inertia, &g);
                let norm = mk.dot(&shapes.column(k)).sqrt();
                let mut yk = shapes.column_mut(k);
                yk /= norm;
            }
        }
        // The damping over (θ, q) is αK_c + B, B = [[b, βgᵀ], [0, βI]] = βM_c + u e₀ᵀ with
        // u = (b − βJ_t, −βg): the friction and the mass damping's moment, whose reaction is not
        // on the shaft, both act through θ̇ alone. In the coupled modes (YᵀM_cY = I, YᵀK_cY = Λ)
        // that is D = diag(αλ + β) + a rᵀ, a = Yᵀu, r = Yᵀe₀ (θ̇ = rᵀη̇): rank one off a
        // diagonal.
        let u = DVector::from_iterator(
            n + 1,
            std::iter::once(friction - beam.mass_damping * total_inertia)
                .chain(g.iter().map(|x| -beam.mass_damping * x)),
        );
        let damping_load = shapes.transpose() * u;
        let damping_diagonal = DVector::from_iterator(
            n + 1,
            eigenvalues
                .iter()
                .map(|l| beam.stiffness_damping * l + beam.mass_damping),
        );
        // Yᵀ diag(0, G) Y, the stiffening's part of the softening matrix (the rest,
        // Yᵀ diag(0, I) Y, is in closed form: see `modal_carried`).
        let stiffening = integrator.coupling().map(|gm| {
            let yq = shapes.rows(1, n);
            yq.transpose() * gm * yq
        });
        let theta_row = shapes.row(0).transpose();
        let moment_load = integrator.modal_moment_load();
        let moment_modal = shapes.rows(1, n).transpose() * DVector::from_column_slice(moment_load);
        FreeHub {
            damping_diagonal,
            damping_load,
            stiffening,
            theta_row,
            moment_modal,
            total_inertia,
            friction,
            mass_damping: beam.mass_damping,
            stiffness_damping: beam.stiffness_damping,
            moment_load: integrator.modal_moment_load().to_vec(),
            coupling: integrator.coupling().cloned(),
            g,
            eigenvalues,
            shapes,
            max_substep: MAX_SUBSTEP,
            updates: Recent::new(16),
        }
    }

    /// λ = ω² of the coupled modes [rad²/s²], the rigid rotation's 0 first.
    pub fn eigenvalues(&self) -> &[f64] {
        &self.eigenvalues
    }

    /// The largest entry of YᵀM_cY − I for the coupled modes Y: how far from mass-orthonormal
    /// the computed shapes are.
    pub fn orthogonality_defect(&self) -> f64 {
        let n = self.shapes.ncols();
        let my = DMatrix::from_columns(
            &(0..n)
                .map(|k| self.mass_times(&self.shapes.column(k).into_owned()))
                .collect::<Vec<_>>(),
        );
        let s = self.shapes.transpose() * my - DMatrix::identity(n, n);
        s.amax()
    }

    /// The inertia the hub presents to a drive torque held over samples of `period` [s], at
    /// the sampled loop's Nyquist frequency (z = −1) [kg·m²] (docs/MODEL.md, section
    /// Torque-driven hub, "What a sampled servo drives").
    ///
    /// A rigid inertia J answers a torque alternating from sample to sample with a speed
    /// alternating by T/(2J) per unit torque. The coupled modes answer with
    /// Σₖ rₖ² c(I + Φₖ)⁻¹Γₖ, Φₖ, Γₖ mode k's exact update over T and c its speed row
    /// (tan(ωₖT/2)/ωₖ undamped, T/2 for the rigid mode); this is the J that would answer alike.
    /// Modes far slower than the sampling count fully, as the rigid body does; modes far
    /// faster (the clamp part against the hub) follow the hub and add their inertia to it, so
    /// the result lies between J_t − |g|² and J_t, and for an unloaded hub far below J_t.
    /// The friction's and the mass damping's coupling off the modes' diagonal is left out
    /// (exact without them, the default).
    pub fn sampled_inertia(&self, period: f64) -> f64 {
        let r = &self.theta_row;
        let mobility: f64 = (0..self.eigenvalues.len())
            .map(|k| {
                let d = self.damping_diagonal[k] + self.damping_load[k] * r[k];
                let p = crate::propagator::Propagator::new(self.eigenvalues[k], d, period);
                // c(I + Φ)⁻¹Γ for Φ = [[u, w], [−kw, ẇ]], Γ = (W₁, w), c = (0, 1).
                let det = (1.0 + p.u) * (1.0 + p.w_dot) + p.k * p.w * p.w;
                r[k] * r[k] * (p.k * p.w * p.w1 + (1.0 + p.u) * p.w) / det
            })
            .sum();
        period / (2.0 * mobility)
    }

    /// J_t = J_h + J [kg·m²].
    pub fn total_inertia(&self) -> f64 {
        self.total_inertia
    }

    /// M_c x for x = (θ, q).
    fn mass_times(&self, x: &DVector<f64>) -> DVector<f64> {
        mass_product(x, self.total_inertia, &self.g)
    }

    /// The forces the coupled modes do not diagonalise, over (θ, q): hub friction, mass damping
    /// and its moment, the softening (and stiffening) at the state's own θ̇.
    fn carried(&self, x: &DVector<f64>, v: &DVector<f64>) -> DVector<f64> {
        let n = self.g.len();
        let speed = v[0];
        let q = x.rows(1, n);
        let q_dot = v.rows(1, n);
        let mut f = DVector::zeros(n + 1);
        f[0] = -self.friction * speed - self.mass_damping * self.g_dot(&q_dot.into_owned());
        let mut soft = q.into_owned() * (speed * speed);
        if let Some(gm) = &self.coupling {
            soft -= gm * q * (speed * speed);
        }
        for i in 0..n {
            f[i + 1] = soft[i] - self.mass_damping * q_dot[i];
        }
        f
    }

    fn g_dot(&self, v: &DVector<f64>) -> f64 {
        self.g.iter().zip(v.iter()).map(|(a, b)| a * b).sum()
    }

    /// The input forces over (θ, q) for drive torque τ and actuator moment m.
    fn applied(&self, torque: f64, moment: f64) -> DVector<f64> {
        let n = self.g.len();
        let mut f = DVector::zeros(n + 1);
        f[0] = torque;
        for i in 0..n {
            f[i + 1] = moment * self.moment_load[i];
        }
        f
    }

    fn coordinates(state: &LinkState) -> (DVector<f64>, DVector<f64>) {
        let x = DVector::from_iterator(
            state.q.len() + 1,
            std::iter::once(state.motor_angle).chain(state.q.iter().copied()),
        );
        let v = DVector::from_iterator(
            state.q.len() + 1,
            std::iter::once(state.motor_speed).chain(state.q_dot.iter().copied()),
        );
        (x, v)
    }

    /// θ̈ of the coupled equations at `state` for drive torque `torque` and actuator moment
    /// `moment` [rad/s²].
    pub fn acceleration(&self, state: &LinkState, torque: f64, moment: f64) -> f64 {
        let (x, v) = Self::coordinates(state);
        let force = self.applied(torque, moment) + self.carried(&x, &v);
        let eta = self.shapes.transpose() * self.mass_times(&x);
        let eta_dot = self.shapes.transpose() * self.mass_times(&v);
        let modal_force = self.shapes.transpose() * force;
        let eta_ddot = DVector::from_iterator(
            eta.len(),
            (0..eta.len()).map(|k| {
                let l = self.eigenvalues[k];
                modal_force[k] - self.stiffness_damping * l * eta_dot[k] - l * eta[k]
            }),
        );
        (self.shapes.row(0) * eta_ddot)[0]
    }

    /// How many substeps a step of h takes.
    pub fn substeps(&self, h: f64) -> f64 {
        (h / self.max_substep * (1.0 - 1e-9)).ceil().max(1.0)
    }

    /// The carried forcing in the coupled modes: the softening at the state's own θ̇ and the
    /// damping the update does not hold.
    fn modal_carried(
        &self,
        update: &SubstepUpdate,
        eta: &DVector<f64>,
        eta_dot: &DVector<f64>,
    ) -> DVector<f64> {
        let r = &self.theta_row;
        let speed = r.dot(eta_dot);
        // Yᵀ diag(0, I) Y = I − √J_t (r e₀ᵀ + e₀ rᵀ) + J_t r rᵀ (from YᵀM_cY = I and
        // Y e₀/√J_t, the rigid mode): 0 on the rigid mode, η_k + J_t r_k Σ_{j≥1} r_j η_j on
        // the others. The hub's row stays exactly 0: the softening exerts no torque.
        let elastic_theta = r.rows(1, r.len() - 1).dot(&eta.rows(1, eta.len() - 1));
        let mut soft = eta + r * (self.total_inertia * elastic_theta);
        soft[0] = 0.0;
        if let Some(s) = &self.stiffening {
            soft -= s * eta;
        }
        soft * (speed * speed) + update.carried_damping(&self.damping_load, r, eta_dot)
    }

    /// Advances `state` over h.
    pub fn advance(&mut self, state: &mut LinkState, h: f64, exc: &TorqueExcitation) {
        let substeps = self.substeps(h) as usize;
        let hs = h / substeps as f64;
        let update = self
            .updates
            .get_or_insert_with(hs.to_bits(), || {
                SubstepUpdate::new(
                    &self.eigenvalues,
                    &self.damping_diagonal,
                    &self.damping_load,
                    &self.theta_row,
                    hs,
                )
            })
            .clone();
        let moment_rate = (exc.moment_end - exc.moment_start) / h;
        let applied =
            |torque: f64, moment: f64| &self.theta_row * torque + &self.moment_modal * moment;
        let (x, v) = Self::coordinates(state);
        let yt = self.shapes.transpose();
        // The state stays in the coupled modes over the whole step: one transformation each way.
        let mut eta = &yt * self.mass_times(&x);
        let mut eta_dot = &yt * self.mass_times(&v);
        let f1 = applied(exc.torque_rate, moment_rate);
        for j in 0..substeps {
            let t = j as f64 * hs;
            let f0 = applied(
                exc.torque + exc.torque_rate * t,
                exc.moment_start + moment_rate * t,
            );
            let c0 = self.modal_carried(&update, &eta, &eta_dot);
            let g0 = &f0 + &c0;
            let (ep, edp) = update.apply(&eta, &eta_dot, &g0, &f1);
            let chord = (self.modal_carried(&update, &ep, &edp) - &c0) / hs;
            let (e1, ed1) = update.apply(&eta, &eta_dot, &g0, &(&f1 + chord));
            eta = e1;
            eta_dot = ed1;
        }
        let (x, v) = (&self.shapes * eta, &self.shapes * eta_dot);
        state.motor_angle = x[0];
        state.motor_speed = v[0];
        let n = state.q.len();
        for i in 0..n {
            state.q[i] = x[i + 1];
            state.q_dot[i] = v[i + 1];
        }
    }
}

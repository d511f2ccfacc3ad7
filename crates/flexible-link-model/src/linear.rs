//! The plant's exact linear model: continuous state space (A, B, C, D) in the modal
//! coordinates the [`ModalIntegrator`](super::integrator::ModalIntegrator) uses, its exact
//! zero-order-hold discretisation (Φ, Γ, C, D), and the closed-loop eigenvalues of the
//! discrete plant with a discrete controller.
//!
//! State x = [q; q̇] (q the modal displacements over the mass-normalised modes of the resting
//! beam), inputs u = [θ̈, E], outputs y = [strain, tip_deflection, actuator_moment]:
//!
//!   q̈ + diag(αω² + β) q̇ + (diag(ω²) − θ̇² I + θ̇² G) q = −θ̈ Φᵀf + d1 E Φᵀb
//!
//! with G = Φᵀ K_G Φ only when geometric stiffening is on (see `docs/MODEL.md`). The model is
//! exact at a constant hub speed θ̇ (the operating point): θ̈ enters as the load it applies, not
//! through the change of θ̇ it causes, so away from θ̇ = 0 it is a small-signal model for small θ̈.
//! The driver's saturation is not linear: the model holds while the requested voltage stays in
//! [voltage_min, voltage_max].

use nalgebra::{Complex, DMatrix, DVector};
use thiserror::Error;

use super::actuator::PiezoPatch;
use super::link::FlexibleLink;
use super::params::{ParameterError, Parameters};
use super::sensor::{deflection_row, StrainGauge};

mod closed_loop;
pub use closed_loop::{
    closed_loop_matrix, closed_loop_modes, damping_ratio, ClosedLoopMode, Controller,
};

/// Names of the inputs, in the order of B's and Γ's columns.
pub const INPUT_NAMES: [&str; 2] = ["motor_acceleration", "actuator_voltage"];
/// Names of the outputs, in the order of C's and D's rows.
pub const OUTPUT_NAMES: [&str; 3] = ["strain", "tip_deflection", "actuator_moment"];

/// Why a linear model or a closed loop could not be formed.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum LinearError {
    /// The parameters do not make a model.
    #[error(transparent)]
    Parameters(#[from] ParameterError),
    /// A value that must be finite (and for a step, positive) is not.
    #[error("{name} = {value} must be finite{extra}")]
    BadValue {
        /// What the value is.
        name: &'static str,
        /// The value given.
        value: f64,
        /// A further condition, or "".
        extra: &'static str,
    },
    /// Matrices whose sizes do not fit together.
    #[error("{0}")]
    Shape(String),
    /// The eigen analysis did not converge or gave non-finite values.
    #[error("the eigenvalues of the closed loop could not be computed")]
    Eigen,
}

/// The continuous-time model ẋ = A x + B u, y = C x + D u about a constant hub speed.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearModel {
    /// The hub speed θ̇ of the operating point [rad/s].
    pub motor_speed: f64,
    /// Whether G (geometric stiffening) is in A.
    pub geometric_stiffening: bool,
    /// ω² of each kept mode of the resting beam [rad²/s²].
    pub omega2: DVector<f64>,
    /// Modal damping αω² + β of each kept mode [1/s].
    pub damping: DVector<f64>,
    /// 2n × 2n.
    pub a: DMatrix<f64>,
    /// 2n × 2 (columns: θ̈, E).
    pub b: DMatrix<f64>,
    /// 3 × 2n (rows: strain, tip deflection, actuator moment).
    pub c: DMatrix<f64>,
    /// 3 × 2.
    pub d: DMatrix<f64>,
}

/// The exact discrete model x⁺ = Φ x + Γ u, y = C x + D u, inputs held over each step.
#[derive(Clone, Debug, PartialEq)]
pub struct DiscreteModel {
    /// Step h [s].
    pub step: f64,
    /// e^{Ah}.
    pub phi: DMatrix<f64>,
    /// ∫₀ʰ e^{Aτ} dτ B.
    pub gamma: DMatrix<f64>,
    /// As in the continuous model.
    pub c: DMatrix<f64>,
    /// As in the continuous model.
    pub d: DMatrix<f64>,
}

impl LinearModel {
    /// The linear model of `link` (its current, possibly retuned, parameters) about the hub
    /// speed `motor_speed`, with the link's own stiffening setting.
    pub fn new(link: &FlexibleLink, motor_speed: f64) -> Result<LinearModel, LinearError> {
        if !motor_speed.is_finite() {
            return Err(LinearError::BadValue {
                name: "motor_speed",
                value: motor_speed,
                extra: "",
            });
        }
        let params = link.parameters();
        let beam = link.beam();
        let mesh = &beam.mesh;
        // The integrator's own basis, so that q here is the q of the link's state.
        let phi = link.integrator().shapes();
        // The ω² of the eigen analysis FlexibleLink::new ran, kept by the integrator.
        let n = phi.ncols();
        let omega2 = DVector::from_column_slice(link.integrator().eigenvalues());
        let damping = omega2.map(|w2| beam.stiffness_damping * w2 + beam.mass_damping);
        let speed2 = motor_speed * motor_speed;
        let mut stiffness = DMatrix::from_diagonal(&omega2);
        for i in 0..n {
            stiffness[(i, i)] -= speed2;
        }
        if params.geometric_stiffening {
            stiffness += (phi.transpose() * &beam.geometric_stiffness * phi) * speed2;
        }
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        a.view_mut((0, n), (n, n)).fill_with_identity();
        a.view_mut((n, 0), (n, n)).copy_from(&(-stiffness));
        a.view_mut((n, n), (n, n))
            .copy_from(&DMatrix::from_diagonal(&(-&damping)));
        let mut b = DMatrix::zeros(2 * n, 2);
        b.view_mut((n, 0), (n, 1))
            .copy_from(&(-(phi.transpose() * &beam.rotation_load)));
        let patch = mesh
            .actuator_span()
            .map(|span| PiezoPatch::new(mesh, span, params));
        let d1 = patch.as_ref().map_or(0.0, |p| p.piezo_constant);
        if let Some(p) = &patch {
            b.view_mut((n, 1), (n, 1))
                .copy_from(&(phi.transpose() * &p.load_shape * d1));
        }
        let gauge = StrainGauge::new(
            mesh,
            params.gauge_position,
            params.link_thickness,
            params.gauge_element,
        );
        let mut c = DMatrix::zeros(3, 2 * n);
        let strain = link.integrator().project_row(&gauge.strain_row());
        let tip = link
            .integrator()
            .project_row(&deflection_row(mesh, mesh.length()));
        c.view_mut((0, 0), (1, n)).copy_from(&strain.transpose());
        c.view_mut((1, 0), (1, n)).copy_from(&tip.transpose());
        let mut d = DMatrix::zeros(3, 2);
        d[(2, 1)] = d1;
        Ok(LinearModel {
            motor_speed,
            geometric_stiffening: params.geometric_stiffening,
            omega2,
            damping,
            a,
            b,
            c,
            d,
        })
    }

    /// Builds the link from `params` and linearises it about `motor_speed`.
    pub fn from_parameters(
        params: &Parameters,
        motor_speed: f64,
    ) -> Result<LinearModel, LinearError> {
        LinearModel::new(&FlexibleLink::new(params)?, motor_speed)
    }

    /// Number of modes n (the state has 2n entries).
    pub fn mode_count(&self) -> usize {
        self.omega2.len()
    }

    /// The model with only the `modes` lowest modes (all of them if `modes` ≥ n). With
    /// stiffening on, the coupling to the dropped modes is dropped with them.
    pub fn truncated(&self, modes: usize) -> LinearModel {
        let n = self.mode_count();
        let m = modes.min(n);
        let keep: Vec<usize> = (0..m).chain(n..n + m).collect();
        LinearModel {
            motor_speed: self.motor_speed,
            geometric_stiffening: self.geometric_stiffening,
            omega2: self.omega2.rows(0, m).into_owned(),
            damping: self.damping.rows(0, m).into_owned(),
            a: self.a.select_rows(&keep).select_columns(&keep),
            b: self.b.select_rows(&keep),
            c: self.c.select_columns(&keep),
            d: self.d.clone(),
        }
    }

    /// Eigenvalues of A [1/s]. A is taken in the order (q₁, q̇₁, q₂, q̇₂, …), where
    /// uncoupled modes make it block-diagonal, so that the QR iteration splits it into the
    /// modes at once rather than rounding the slow modes' eigenvalues at the stiffest one's
    /// scale.
    pub fn eigenvalues(&self) -> Result<Vec<Complex<f64>>, LinearError> {
        let n = self.mode_count();
        let order: Vec<usize> = (0..n).flat_map(|i| [i, n + i]).collect();
        eigenvalues(&self.a.select_rows(&order).select_columns(&order))
    }

    /// Whether the modes are coupled (stiffening at a non-zero speed): A is then not
    /// block-diagonal over the modes.
    pub fn coupled(&self) -> bool {
        let n = self.mode_count();
        (0..n).any(|i| (0..n).any(|j| i != j && self.a[(n + i, j)] != 0.0))
    }

    /// The exact discrete model at step `h` with the inputs held over each step:
    /// exp([[A, B], [0, 0]]·h) = [[Φ, Γ], [0, I]].
    ///
    /// Scaling and squaring takes as many squarings as the stiffest mode needs (its c h is
    /// ~10⁷ for the full mesh), and each squaring doubles the rounding error of every mode. So
    /// when the modes are uncoupled the exponential is taken mode by mode (A is block-diagonal
    /// over them, so this is the same matrix); with stiffening at speed it is taken whole, and
    /// the slow modes carry relative errors up to ~1e-7 unless the model is truncated.
    pub fn discretize(&self, h: f64) -> Result<DiscreteModel, LinearError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(LinearError::BadValue {
                name: "step",
                value: h,
                extra: " and > 0",
            });
        }
        let (nx, nu, n) = (self.a.nrows(), self.b.ncols(), self.mode_count());
        let (mut phi, mut gamma) = (DMatrix::zeros(nx, nx), DMatrix::zeros(nx, nu));
        let blocks: Vec<Vec<usize>> = if self.coupled() {
            vec![(0..nx).collect()]
        } else {
            (0..n).map(|i| vec![i, n + i]).collect()
        };
        for idx in &blocks {
            let a = self.a.select_rows(idx).select_columns(idx);
            let b = self.b.select_rows(idx);
            let omega2: Vec<f64> = idx
                .iter()
                .map(|&i| if i < n { self.omega2[i] } else { 0.0 })
                .collect();
            let (p, g) = zoh(&a, &b, &omega2, h);
            for (r, &i) in idx.iter().enumerate() {
                for (c, &j) in idx.iter().enumerate() {
                    phi[(i, j)] = p[(r, c)];
                }
                gamma.row_mut(i).copy_from(&g.row(r));
            }
        }
        if !(phi.iter().chain(gamma.iter()).all(|x| x.is_finite())) {
            return Err(LinearError::BadValue {
                name: "step",
                value: h,
                extra: " and small enough that e^{Ah} does not overflow",
            });
        }
        Ok(DiscreteModel {
            step: h,
            phi,
            gamma,
            c: self.c.clone(),
            d: self.d.clone(),
        })
    }
}

/// (Φ, Γ) of ẋ = A x + B u over h with u held, from exp([[A, B], [0, 0]]·h). `omega2[i]` is
/// ω² for a displacement state i and 0 for a velocity: the exponential is taken in the basis
/// ω q, q̇, u/|B| (a similarity, exact in exact arithmetic) so that its rounding is relative
/// to each state's own scale.
fn zoh(a: &DMatrix<f64>, b: &DMatrix<f64>, omega2: &[f64], h: f64) -> (DMatrix<f64>, DMatrix<f64>) {
    let (nx, nu) = (a.nrows(), b.ncols());
    let mut t = DVector::from_element(nx + nu, 1.0);
    for (i, w2) in omega2.iter().enumerate() {
        let w = w2.abs().sqrt();
        if w > 0.0 && w.is_finite() {
            t[i] = 1.0 / w;
        }
    }
    for j in 0..nu {
        let norm = b.column(j).amax();
        if norm > 0.0 {
            t[nx + j] = 1.0 / norm;
        }
    }
    let mut aug = DMatrix::zeros(nx + nu, nx + nu);
    aug.view_mut((0, 0), (nx, nx)).copy_from(a);
    aug.view_mut((0, nx), (nx, nu)).copy_from(b);
    // T⁻¹ (aug h) T, entrywise: aug[i][j]·t[j]/t[i].
    for i in 0..nx + nu {
        for j in 0..nx + nu {
            aug[(i, j)] *= h * t[j] / t[i];
        }
    }
    let mut e = aug.exp();
    for i in 0..nx + nu {
        for j in 0..nx + nu {
            e[(i, j)] *= t[i] / t[j];
        }
    }
    (
        e.view((0, 0), (nx, nx)).into_owned(),
        e.view((0, nx), (nx, nu)).into_owned(),
    )
}

impl DiscreteModel {
    /// One step: (x⁺, y) for the state x and the inputs u held over the step (y at the
    /// step's start).
    pub fn step(&self, x: &DVector<f64>, u: &DVector<f64>) -> (DVector<f64>, DVector<f64>) {
        let y = &self.c * x + &self.d * u;
        (&self.phi * x + &self.gamma * u, y)
    }

    /// Eigenvalues of Φ.
    pub fn eigenvalues(&self) -> Result<Vec<Complex<f64>>, LinearError> {
        eigenvalues(&self.phi)
    }
}

/// Parlett–Reinsch balancing: D⁻¹ M D with D a diagonal of powers of two (exact in floating
/// point) making each row and column of similar size, so that the eigenvalues' rounding is
/// relative to the balanced norm (Φ's modes span many decades in physical coordinates).
fn balanced(m: &DMatrix<f64>) -> DMatrix<f64> {
    let mut b = m.clone();
    let n = b.nrows();
    let mut converged = false;
    let mut sweeps = 0;
    while !converged && sweeps < 100 {
        converged = true;
        sweeps += 1;
        for i in 0..n {
            let c: f64 = (0..n).filter(|&j| j != i).map(|j| b[(j, i)].abs()).sum();
            let r: f64 = (0..n).filter(|&j| j != i).map(|j| b[(i, j)].abs()).sum();
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let mut f = 1.0;
            let (mut cc, s) = (c, c + r);
            let mut rr = r;
            while cc < rr / 2.0 {
                cc *= 2.0;
                rr /= 2.0;
                f *= 2.0;
            }
            while cc >= rr * 2.0 {
                cc /= 2.0;
                rr *= 2.0;
                f /= 2.0;
            }
            if cc + rr < 0.95 * s {
                converged = false;
                for j in 0..n {
                    b[(i, j)] /= f;
                    b[(j, i)] *= f;
                }
            }
        }
    }
    b
}

fn eigenvalues(m: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, LinearError> {
    if m.nrows() == 0 {
        return Ok(Vec::new());
    }
    if !m.iter().all(|x| x.is_finite()) {
        return Err(LinearError::Eigen);
    }
    // Balanced first; the QR iteration is bounded, and should it not converge on the balanced
    // matrix, the matrix as given gets its turn.
    let schur = [balanced(m), m.clone()]
        .into_iter()
        .find_map(|b| nalgebra::Schur::try_new(b, f64::EPSILON, 1000 * m.nrows()))
        .ok_or(LinearError::Eigen)?;
    let z: Vec<Complex<f64>> = schur.complex_eigenvalues().iter().copied().collect();
    if z.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        Ok(z)
    } else {
        Err(LinearError::Eigen)
    }
}

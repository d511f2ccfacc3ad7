//! The right-hand side of the modal equations, for an integrator outside the model (a master
//! that integrates the states itself). In the resting beam's mass-normalised modes, mode i of
//! the first n kept obeys
//!
//!   q̈ᵢ = −(αωᵢ² + β) q̇ᵢ − (ωᵢ² − θ̇²) qᵢ − θ̇² Σⱼ Gᵢⱼ qⱼ − θ̈ fᵢ + M bᵢ,
//!
//! the equations [`ModalIntegrator::advance`] solves exactly per substep: damping αK + βM, the
//! rotating frame's softening −θ̇²M (= −θ̇² I here), the geometric stiffening θ̇²G when it is on
//! (G = ΦᵀK_GΦ, zero otherwise), the hub's inertial load −θ̈ Φᵀf and the actuator's moment pair
//! M Φᵀb. The modes from n on are truncated: taken as zero, so the sums run over j < n.
//!
//! [`ModalIntegrator::jacobian`] gives the exact partial derivatives of these q̈ (docs/MODEL.md,
//! section Directional derivatives): linear in q, q̇, θ̈ and M, quadratic in θ̇,
//!
//!   ∂q̈ᵢ/∂qⱼ = −(ωᵢ² − θ̇²) δᵢⱼ − θ̇² Gᵢⱼ,   ∂q̈ᵢ/∂q̇ⱼ = −(αωᵢ² + β) δᵢⱼ,
//!   ∂q̈ᵢ/∂θ̇ = 2θ̇ (qᵢ − Σⱼ Gᵢⱼ qⱼ),        ∂q̈ᵢ/∂θ̈ = −fᵢ,   ∂q̈ᵢ/∂M = bᵢ.

use nalgebra::DMatrix;

use super::ModalIntegrator;
use crate::state::LinkState;

/// The partial derivatives of the first n modes' q̈ of
/// [`ModalIntegrator::modal_accelerations`] at one (q, θ̇): row i is mode i.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalJacobian {
    /// ∂q̈ᵢ/∂qⱼ (n × n): −(ωᵢ² − θ̇²) δᵢⱼ − θ̇² Gᵢⱼ [1/s²].
    pub displacement: DMatrix<f64>,
    /// ∂q̈ᵢ/∂q̇ᵢ = −(αωᵢ² + β), the only non-zero ∂q̈ᵢ/∂q̇ⱼ [1/s].
    pub velocity: Vec<f64>,
    /// ∂q̈ᵢ/∂θ̇ = 2θ̇ (qᵢ − Σⱼ Gᵢⱼ qⱼ) [1/s].
    pub motor_speed: Vec<f64>,
    /// ∂q̈ᵢ/∂θ̈ = −(Φᵀf)ᵢ.
    pub motor_acceleration: Vec<f64>,
    /// ∂q̈ᵢ/∂M = (Φᵀb)ᵢ, M the actuator moment after the driver's saturation.
    pub moment: Vec<f64>,
}

impl ModalIntegrator {
    /// q̈ of the first `q.len()` modes (≤ [`ModalIntegrator::mode_count`]) into `q_ddot`, for
    /// modal displacements `q` and velocities `q_dot` of those modes (the others zero), hub
    /// speed θ̇, hub acceleration θ̈ and actuator moment M (after the driver's saturation).
    ///
    /// # Panics
    /// If the slices differ in length or are longer than the model has modes.
    pub fn modal_accelerations(
        &self,
        q: &[f64],
        q_dot: &[f64],
        motor_speed: f64,
        motor_acceleration: f64,
        moment: f64,
        q_ddot: &mut [f64],
    ) {
        let n = q.len();
        assert!(
            n == q_dot.len() && n == q_ddot.len() && n <= self.mode_count(),
            "modal_accelerations: {n} displacements, {} velocities, {} rates for {} modes",
            q_dot.len(),
            q_ddot.len(),
            self.mode_count()
        );
        let speed2 = motor_speed * motor_speed;
        for (i, rate) in q_ddot.iter_mut().enumerate() {
            *rate = self.rate(i, q, q_dot, speed2, motor_acceleration, moment);
        }
    }

    /// q̈ᵢ of [`ModalIntegrator::modal_acceleration`] for mode `i` alone: O(1), or one row of
    /// G q with stiffening, where the whole vector costs n times as much (a master reading the
    /// modal variables one by one would otherwise pay n² per step).
    ///
    /// # Panics
    /// If `i` is not a mode of the model or the state has fewer modes.
    pub fn modal_acceleration_of(
        &self,
        i: usize,
        state: &LinkState,
        motor_acceleration: f64,
        moment: f64,
    ) -> f64 {
        let speed2 = state.motor_speed * state.motor_speed;
        self.rate(
            i,
            &state.q,
            &state.q_dot,
            speed2,
            motor_acceleration,
            moment,
        )
    }

    /// q̈ᵢ of the module's equation with the modes past `q.len()` truncated.
    fn rate(
        &self,
        i: usize,
        q: &[f64],
        q_dot: &[f64],
        speed2: f64,
        motor_acceleration: f64,
        moment: f64,
    ) -> f64 {
        let stiffening = match &self.coupling {
            Some(g) if speed2 != 0.0 => (0..q.len()).map(|j| g[(i, j)] * q[j]).sum::<f64>(),
            _ => 0.0,
        };
        -self.damping[i] * q_dot[i]
            - (self.omega2[i] - speed2) * q[i]
            - speed2 * stiffening
            - motor_acceleration * self.rotation_load[i]
            + moment * self.moment_load[i]
    }

    /// The exact partial derivatives of [`ModalIntegrator::modal_accelerations`] of the first
    /// `q.len()` modes at modal displacements `q` (the others zero) and hub speed θ̇. q̈ is
    /// linear in q̇, θ̈ and M, so neither they nor the partials depend on them.
    ///
    /// # Panics
    /// If `q` is longer than the model has modes.
    pub fn jacobian(&self, q: &[f64], motor_speed: f64) -> ModalJacobian {
        let n = q.len();
        assert!(
            n <= self.mode_count(),
            "jacobian: {n} displacements for {} modes",
            self.mode_count()
        );
        let speed2 = motor_speed * motor_speed;
        let coupled = |i: usize, j: usize| self.coupling.as_ref().map_or(0.0, |g| g[(i, j)]);
        let displacement = DMatrix::from_fn(n, n, |i, j| {
            let diagonal = if i == j { speed2 - self.omega2[i] } else { 0.0 };
            diagonal - speed2 * coupled(i, j)
        });
        let motor_speed = (0..n)
            .map(|i| {
                let gq: f64 = (0..n).map(|j| coupled(i, j) * q[j]).sum();
                2.0 * motor_speed * (q[i] - gq)
            })
            .collect();
        ModalJacobian {
            displacement,
            velocity: self.damping[..n].iter().map(|d| -d).collect(),
            motor_speed,
            motor_acceleration: self.rotation_load[..n].iter().map(|f| -f).collect(),
            moment: self.moment_load[..n].to_vec(),
        }
    }

    /// Mode i's damping coefficient αωᵢ² + β [1/s].
    pub fn damping(&self) -> &[f64] {
        &self.damping
    }
}

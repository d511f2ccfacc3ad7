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

use super::ModalIntegrator;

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
        for i in 0..n {
            let stiffening = match &self.coupling {
                Some(g) if speed2 != 0.0 => (0..n).map(|j| g[(i, j)] * q[j]).sum::<f64>(),
                _ => 0.0,
            };
            q_ddot[i] = -self.damping[i] * q_dot[i]
                - (self.omega2[i] - speed2) * q[i]
                - speed2 * stiffening
                - motor_acceleration * self.rotation_load[i]
                + moment * self.moment_load[i];
        }
    }

    /// Mode i's damping coefficient αωᵢ² + β [1/s].
    pub fn damping(&self) -> &[f64] {
        &self.damping
    }
}

//! The hub's side of the model: the torque the motor shaft applies to the beam about the motor
//! axis, the beam's angular momentum about that axis, and the inertias they are made of
//! (docs/MODEL.md, section Hub torque).
//!
//! All of it comes from the one kinetic energy whose Lagrange equations for δ are the beam's
//! equations of motion,
//!
//! ```text
//! T = ½ θ̇² (J + δᵀM̃δ) + θ̇ fᵀδ̇ + ½ δ̇ᵀMδ̇,   M̃ = M (− K_G with geometric stiffening),
//! ```
//!
//! so the torque is the rate of the angular momentum H = ∂T/∂θ̇ = θ̇ (J + δᵀM̃δ) + fᵀδ̇, plus
//! the moment of the mass-proportional damping βMδ̇, a drag whose reaction is not on the shaft:
//!
//! ```text
//! τ = dH/dt + β fᵀδ̇ = (J + δᵀM̃δ) θ̈ + 2 θ̇ δᵀM̃δ̇ + fᵀδ̈ + β fᵀδ̇.
//! ```
//!
//! Here they are evaluated in the resting beam's mass-normalised modal coordinates, where M = I,
//! fᵀδ̈ = (Φᵀf)·q̈ and δᵀK_Gδ = qᵀGq; δ̈ is the beam's equation solved for it, so τ depends on
//! θ̈ directly with the coefficient J − fᵀM⁻¹f + δᵀM̃δ.

use nalgebra::DVector;

use super::assembly::Beam;
use super::integrator::ModalIntegrator;
use super::state::LinkState;

/// (qᵀM̃q, qᵀM̃q̇) in modal coordinates: M̃ = I, or I − G with geometric stiffening.
fn reduced_mass_products(integrator: &ModalIntegrator, state: &LinkState) -> (f64, f64) {
    let (q, v) = (&state.q, &state.q_dot);
    let mut qq = dot(q, q);
    let mut qv = dot(q, v);
    if let Some(g) = integrator.coupling() {
        let gq = g * DVector::from_column_slice(q);
        qq -= dot(gq.as_slice(), q);
        qv -= dot(gq.as_slice(), v);
    }
    (qq, qv)
}

/// The torque about the motor axis that the shaft applies to the beam (clamp part, link and
/// patch) at `state` of `beam`, under hub acceleration `motor_acceleration` [rad/s²] and
/// actuator moment `moment` [N·m].
pub fn hub_torque(
    beam: &Beam,
    integrator: &ModalIntegrator,
    state: &LinkState,
    motor_acceleration: f64,
    moment: f64,
) -> f64 {
    let q_ddot = integrator.modal_acceleration(state, motor_acceleration, moment);
    let (qq, qv) = reduced_mass_products(integrator, state);
    let f = integrator.modal_rotation_load();
    (beam.rigid_inertia + qq) * motor_acceleration
        + 2.0 * state.motor_speed * qv
        + dot(f, &q_ddot)
        + beam.mass_damping * dot(f, &state.q_dot)
}

/// The partial derivatives of [`hub_torque`] with respect to the Model Exchange knowns of a
/// prescribed hub: q and q̇ of the first n modes (the others held at zero), θ̇, θ̈ and the
/// actuator moment M (docs/MODEL.md, section Directional derivatives). θ does not enter τ.
#[derive(Clone, Debug, PartialEq)]
pub struct TorqueGradient {
    /// ∂τ/∂qⱼ = θ̈ ((M̃ + M̃ᵀ) q)ⱼ + 2θ̇ (M̃ q̇)ⱼ − (ωⱼ² − θ̇²) fⱼ − θ̇² (Gᵀf)ⱼ.
    pub q: Vec<f64>,
    /// ∂τ/∂q̇ⱼ = 2θ̇ (M̃ᵀq)ⱼ − (αωⱼ² + β) fⱼ + β fⱼ.
    pub q_dot: Vec<f64>,
    /// ∂τ/∂θ̇ = 2 qᵀM̃q̇ + 2θ̇ fᵀ(q − Gq).
    pub motor_speed: f64,
    /// ∂τ/∂θ̈ = J + qᵀM̃q − fᵀf.
    pub motor_acceleration: f64,
    /// ∂τ/∂M = fᵀb.
    pub moment: f64,
}

/// The exact partials of [`hub_torque`] at `state` under hub acceleration
/// `motor_acceleration`, over the first `n` modes (the state's modes past them must be zero,
/// as Model Exchange holds them). τ is linear in M and in θ̈ but for qᵀM̃q θ̈, so M does not
/// enter.
///
/// # Panics
/// If `n` exceeds the model's mode count.
pub fn hub_torque_gradient(
    beam: &Beam,
    integrator: &ModalIntegrator,
    state: &LinkState,
    motor_acceleration: f64,
    n: usize,
) -> TorqueGradient {
    let count = integrator.mode_count();
    assert!(n <= count, "hub_torque_gradient: {n} of {count} modes");
    let (q, v) = (&state.q, &state.q_dot);
    let (speed, accel) = (state.motor_speed, motor_acceleration);
    let speed2 = speed * speed;
    let f = integrator.modal_rotation_load();
    let (omega2, damping) = (integrator.eigenvalues(), integrator.damping());
    // M̃ = I − G: its products with q and q̇ on either side (G need not be taken symmetric).
    let g = integrator.coupling();
    let times = |x: &[f64], transpose: bool| -> Vec<f64> {
        (0..count)
            .map(|i| {
                let gx: f64 = g.map_or(0.0, |g| {
                    (0..count)
                        .map(|j| x[j] * if transpose { g[(j, i)] } else { g[(i, j)] })
                        .sum()
                });
                x[i] - gx
            })
            .collect()
    };
    let (mq, mtq, mv) = (times(q, false), times(q, true), times(v, false));
    let gtf: Vec<f64> = (0..count)
        .map(|j| g.map_or(0.0, |g| (0..count).map(|i| g[(i, j)] * f[i]).sum()))
        .collect();
    let gq: Vec<f64> = (0..count)
        .map(|i| g.map_or(0.0, |g| (0..count).map(|j| g[(i, j)] * q[j]).sum()))
        .collect();
    let beta = beam.mass_damping;
    TorqueGradient {
        q: (0..n)
            .map(|j| {
                accel * (mq[j] + mtq[j]) + 2.0 * speed * mv[j]
                    - (omega2[j] - speed2) * f[j]
                    - speed2 * gtf[j]
            })
            .collect(),
        q_dot: (0..n)
            .map(|j| 2.0 * speed * mtq[j] + (beta - damping[j]) * f[j])
            .collect(),
        motor_speed: 2.0 * dot(q, &mv)
            + 2.0 * speed * (0..count).map(|i| f[i] * (q[i] - gq[i])).sum::<f64>(),
        motor_acceleration: beam.rigid_inertia + dot(q, &mq) - dot(f, f),
        moment: dot(f, integrator.modal_moment_load()),
    }
}

/// The beam's angular momentum about the motor axis, H = θ̇ (J + δᵀM̃δ) + fᵀδ̇ [kg·m²/s].
pub fn angular_momentum(beam: &Beam, integrator: &ModalIntegrator, state: &LinkState) -> f64 {
    let (qq, _) = reduced_mass_products(integrator, state);
    state.motor_speed * (beam.rigid_inertia + qq)
        + dot(integrator.modal_rotation_load(), &state.q_dot)
}

/// J − fᵀM⁻¹f [kg·m²]: the inertia the hub feels for a jump of θ̈, before the elastic part
/// has moved (at rest; the state adds δᵀM̃δ).
pub fn effective_inertia(beam: &Beam, integrator: &ModalIntegrator) -> f64 {
    let f = integrator.modal_rotation_load();
    beam.rigid_inertia - dot(f, f)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

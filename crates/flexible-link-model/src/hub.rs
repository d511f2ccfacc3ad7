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

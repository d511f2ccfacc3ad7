//! `LinkState`: the model's complete dynamic state. It has a module of its own so that the
//! integrator, which advances it, and the device ([`crate::link`]), which owns it, both depend
//! on it without depending on each other.

use serde::{Deserialize, Serialize};

/// The model's complete dynamic state: motor kinematics and modal coordinates.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinkState {
    /// Motor angle θ [rad].
    pub motor_angle: f64,
    /// Motor speed θ̇ [rad/s].
    pub motor_speed: f64,
    /// Modal displacements q (δ = Φ q, Φ mass-normalised at rest).
    pub q: Vec<f64>,
    /// Modal velocities q̇.
    pub q_dot: Vec<f64>,
}

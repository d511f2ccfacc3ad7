//! What the link asks of the motor: its rigid and effective inertia, the torque the shaft
//! applies to it, the motor's torque, the hub's acceleration (an input, or in torque mode the
//! coupled equations'), and the angular momentum (docs/MODEL.md, sections Hub torque and
//! Torque-driven hub).

use super::{FlexibleLink, Inputs};
use crate::free_hub::FreeHub;
use crate::hub;

impl FlexibleLink {
    /// J = ∫ρS x² dx: the rigid inertia of the clamp part, link and patch about the motor
    /// axis [kg·m²].
    pub fn link_inertia(&self) -> f64 {
        self.beam.rigid_inertia
    }

    /// J − fᵀM⁻¹f: the inertia the hub feels for a jump of θ̈ at rest [kg·m²].
    pub fn effective_inertia(&self) -> f64 {
        hub::effective_inertia(&self.beam, &self.integrator)
    }

    /// The torque the shaft applies to the beam about the motor axis for the current state,
    /// with θ̈ = `inputs.motor_acceleration` and the actuator's moment for
    /// `inputs.actuator_voltage` now applied [N·m] (docs/MODEL.md, section Hub torque).
    /// In torque mode it is the hub equation's τ − bθ̇ − J_h θ̈ (section Torque-driven hub).
    pub fn hub_torque(&self, inputs: &Inputs) -> f64 {
        self.torques(inputs).0
    }

    /// The motor's torque: [`FlexibleLink::hub_torque`] plus `hub_inertia`·θ̈ [N·m]; in torque
    /// mode the drive torque less the bearing's friction.
    pub fn motor_torque(&self, inputs: &Inputs) -> f64 {
        self.torques(inputs).1
    }

    /// ([`FlexibleLink::hub_torque`], [`FlexibleLink::motor_torque`]), the beam's part computed
    /// once for both (it projects every mode's acceleration).
    pub fn torques(&self, inputs: &Inputs) -> (f64, f64) {
        match &self.free_hub {
            Some(_) => {
                let motor = inputs.drive_torque - self.params.hub_friction * self.state.motor_speed;
                let accel = self.hub_acceleration(inputs);
                (motor - self.params.hub_inertia * accel, motor)
            }
            None => {
                let hub = hub::hub_torque(
                    &self.beam,
                    &self.integrator,
                    &self.state,
                    inputs.motor_acceleration,
                    self.actuator_moment(inputs.actuator_voltage),
                );
                (
                    hub,
                    hub + self.params.hub_inertia * inputs.motor_acceleration,
                )
            }
        }
    }

    /// θ̈ [rad/s²]: the input when it is prescribed, else that of the coupled equations for
    /// the current state and inputs (docs/MODEL.md, section Torque-driven hub).
    pub fn hub_acceleration(&self, inputs: &Inputs) -> f64 {
        match &self.free_hub {
            Some(hub) => hub.acceleration(
                &self.state,
                inputs.drive_torque,
                self.actuator_moment(inputs.actuator_voltage),
            ),
            None => inputs.motor_acceleration,
        }
    }

    /// The coupled hub and beam in torque mode.
    pub fn free_hub(&self) -> Option<&FreeHub> {
        self.free_hub.as_ref()
    }

    /// The beam's angular momentum about the motor axis, θ̇ (J + δᵀM̃δ) + fᵀδ̇ [kg·m²/s].
    pub fn angular_momentum(&self) -> f64 {
        hub::angular_momentum(&self.beam, &self.integrator, &self.state)
    }
}

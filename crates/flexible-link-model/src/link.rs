//! `FlexibleLink`: the whole device (beam, actuator, gauge, motor kinematics) behind one small API.
//! This is what the FMI layer wraps; it knows nothing of FMI.

use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::actuator::PiezoPatch;
use super::assembly::Beam;
use super::free_hub::{FreeHub, TorqueExcitation};
use super::integrator::{Excitation, ModalIntegrator};
use super::mesh::Mesh;
use super::modes::Modes;
use super::params::{HubDrive, ParameterError, Parameters};
use nalgebra::DVector;

use super::sensor::{curvature_row, deflection_row, StrainGauge};
use super::state::LinkState;

mod load;

/// The inputs over one communication interval: values at its start and their rates of change
/// (zero rates = held constant, as a master that does not interpolate provides them).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Motor angular acceleration θ̈ [rad/s²].
    pub motor_acceleration: f64,
    /// dθ̈/dt [rad/s³].
    pub motor_acceleration_rate: f64,
    /// Voltage asked of the actuator driver [V] (before the driver's saturation).
    pub actuator_voltage: f64,
    /// dE/dt [V/s].
    pub actuator_voltage_rate: f64,
    /// Drive torque on the hub in torque mode [N·m] (ignored when θ̈ is prescribed).
    pub drive_torque: f64,
    /// dτ/dt [N·m/s].
    pub drive_torque_rate: f64,
}

/// What the model reports at a communication point.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Outputs {
    /// Surface strain at the gauge [1].
    pub strain: f64,
    /// Lateral deflection of the free end in the rotating frame [m].
    pub tip_deflection: f64,
    /// θ [rad].
    pub motor_angle: f64,
    /// θ̇ [rad/s].
    pub motor_speed: f64,
    /// Moment d1·E after the driver's saturation [N·m] (0 when the model has no actuator).
    pub actuator_moment: f64,
}

/// Why a step was refused or failed.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum StepError {
    /// The step size (carried) is not a positive number.
    #[error("step size h = {0} must be finite and > 0")]
    BadStepSize(f64),
    /// An input is NaN or infinite.
    #[error("input {name} = {value} is not finite")]
    NonFiniteInput {
        /// The input's name.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// The step produced a non-finite state.
    #[error("the state became non-finite at motor speed {motor_speed} rad/s (the model diverged)")]
    NonFiniteState {
        /// θ̇ at the step's end [rad/s].
        motor_speed: f64,
    },
    /// The tip left the range where the linear model means anything.
    #[error(
        "tip deflection {tip_deflection} m exceeds the link's length {bound} m: the linear \
         model is no longer valid (without geometric_stiffening a fast spin diverges)"
    )]
    OutOfBounds {
        /// The tip deflection reached [m].
        tip_deflection: f64,
        /// The link's length [m].
        bound: f64,
    },
    /// The step would need more than [`MAX_SUBSTEPS`] substeps.
    #[error(
        "step size h = {h} s would take {substeps:e} substeps of at most {max_substep} s while \
         the hub speed changes; at most {MAX_SUBSTEPS} per step: split the step"
    )]
    TooLong {
        /// The step size asked for [s].
        h: f64,
        /// Substeps it would take.
        substeps: f64,
        /// The longest substep [s].
        max_substep: f64,
    },
}

/// The most substeps one step may take (250 s of simulated time at the default 0.25 ms
/// substep): a step that needs more is refused rather than computed for minutes or, for an
/// absurd h, forever.
pub const MAX_SUBSTEPS: usize = 1_000_000;

/// How close to a mode's divergence speed the hub may spin, without geometric stiffening,
/// before [`FlexibleLink::softened_mode`] names the mode: within 10 % of ω_i.
pub const SOFTENING_MARGIN: f64 = 0.1;

/// A mode that the rotation has brought near its divergence (see
/// [`FlexibleLink::softened_mode`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SoftenedMode {
    /// The mode's number, 1 for the lowest.
    pub mode: usize,
    /// Its circular frequency on the resting beam, ω_i [rad/s]: the hub speed at which it
    /// diverges.
    pub divergence_speed: f64,
    /// The hub speed |θ̇| that came near it [rad/s].
    pub motor_speed: f64,
}

/// A state that does not belong to this model.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum StateMismatch {
    /// The state has the wrong number of modal coordinates.
    #[error("state has {got} modal coordinates, the model has {expected}")]
    Size {
        /// The model's mode count.
        expected: usize,
        /// The state's length.
        got: usize,
    },
    /// Non-finite values, or outputs the model could never reach (see `check_state`).
    #[error("state is not one the model can be in: {0}")]
    Unsound(StepError),
}

/// The device: beam, actuator, gauge and motor, advanced in time by the modal integrator.
#[derive(Clone, Debug)]
pub struct FlexibleLink {
    params: Parameters,
    beam: Beam,
    integrator: ModalIntegrator,
    patch: Option<PiezoPatch>,
    gauge: StrainGauge,
    /// Gauge strain and tip deflection as rows over the modal coordinates.
    strain_row: DVector<f64>,
    tip_row: DVector<f64>,
    /// The coupled hub and beam, when a torque drives the hub.
    free_hub: Option<FreeHub>,
    state: LinkState,
}

impl FlexibleLink {
    /// Validates the parameters, builds the mesh, assembles and analyses the beam.
    pub fn new(params: &Parameters) -> Result<Self, ParameterError> {
        params.validate()?;
        let mesh = Mesh::from_parameters(params)?;
        let beam = Beam::assemble(&mesh, params.stiffness_damping, params.mass_damping);
        let modes = Modes::try_at_rest(&beam).ok_or(ParameterError::Invalid {
            name: "parameters",
            value: params.mesh_refinement as f64,
            reason: "together give a beam whose eigen analysis overflows or whose mass matrix \
                     floating point cannot factor (lengths, sections or densities too extreme)",
        })?;
        let patch = mesh
            .actuator_span()
            .map(|span| PiezoPatch::new(&mesh, span, params));
        let gauge = StrainGauge::new(
            &mesh,
            params.gauge_position,
            params.link_thickness,
            params.gauge_element,
        );
        let integrator = ModalIntegrator::new(
            &beam,
            modes,
            params.geometric_stiffening,
            patch.as_ref().map(|p| &p.load_shape),
        );
        let strain_row = finite_strain_row(&integrator, &gauge, params)?;
        let tip_row = integrator.project_row(&deflection_row(&mesh, mesh.length()));
        let n = integrator.mode_count();
        let free_hub = (params.hub_drive == HubDrive::Torque)
            .then(|| FreeHub::new(&beam, &integrator, params.hub_inertia, params.hub_friction));
        Ok(FlexibleLink {
            free_hub,
            state: LinkState {
                motor_angle: params.initial_angle,
                motor_speed: params.initial_speed,
                q: vec![0.0; n],
                q_dot: vec![0.0; n],
            },
            params: params.clone(),
            beam,
            integrator,
            patch,
            gauge,
            strain_row,
            tip_row,
        })
    }

    /// The parameters the model was built (or last retuned) with.
    pub fn parameters(&self) -> &Parameters {
        &self.params
    }

    /// The assembled beam.
    pub fn beam(&self) -> &Beam {
        &self.beam
    }

    /// The modal integrator (modes, shapes, projections).
    pub fn integrator(&self) -> &ModalIntegrator {
        &self.integrator
    }

    /// Takes new values of the tunable parameters (piezo constant, driver limits, link
    /// thickness); refuses a change of any other parameter, naming it.
    pub fn retune(&mut self, params: &Parameters) -> Result<(), ParameterError> {
        let mut fixed = params.clone();
        fixed.piezo_constant = self.params.piezo_constant;
        fixed.voltage_min = self.params.voltage_min;
        fixed.voltage_max = self.params.voltage_max;
        fixed.link_thickness = self.params.link_thickness;
        if let Some(name) = self.params.first_difference(&fixed) {
            return Err(ParameterError::NotTunable { name });
        }
        params.validate_tunable()?;
        let mut gauge = self.gauge.clone();
        gauge.thickness = params.link_thickness;
        let strain_row = finite_strain_row(&self.integrator, &gauge, params)?;
        if let Some(patch) = &mut self.patch {
            patch.retune(params);
        }
        self.gauge = gauge;
        self.strain_row = strain_row;
        self.params = params.clone();
        Ok(())
    }

    /// Natural frequencies [Hz], lowest first, at hub speed `motor_speed` with the model's
    /// stiffening setting. Empty when the speed is so large that the eigen analysis overflows
    /// (every mode is then divergent). In torque mode they are the coupled hub and beam's
    /// ([`crate::free_hub::coupled_frequencies_hz`]), not the clamped beam's.
    pub fn natural_frequencies(&self, motor_speed: f64) -> Vec<f64> {
        if self.free_hub.is_some() {
            return crate::free_hub::coupled_frequencies_hz(
                &self.beam,
                self.params.hub_inertia,
                motor_speed,
                self.params.geometric_stiffening,
            );
        }
        if !self.params.geometric_stiffening {
            // (K − θ̇²M) φ = (λ − θ̇²) M φ: the resting modes, each λ shifted by −θ̇², with no
            // second eigen analysis (its Rayleigh quotients subtract the same θ̇²).
            let speed2 = motor_speed * motor_speed;
            if !speed2.is_finite() {
                return Vec::new();
            }
            let hz = |l: f64| (l - speed2).max(0.0).sqrt() / (2.0 * std::f64::consts::PI);
            return self
                .integrator
                .eigenvalues()
                .iter()
                .map(|&l| hz(l))
                .collect();
        }
        Modes::try_at_speed(&self.beam, motor_speed, self.params.geometric_stiffening)
            .map_or_else(Vec::new, |m| m.frequencies_hz)
    }

    /// The lowest mode whose divergence speed the hub speed `motor_speed` has come within
    /// [`SOFTENING_MARGIN`] of, when the model has no geometric stiffening; None otherwise.
    ///
    /// Without stiffening, the rotating frame's softening −θ̇²M makes mode i's stiffness
    /// ω_i² − θ̇² in mass-normalised coordinates (docs/MODEL.md, "Equation of motion"), so the
    /// mode stops oscillating at |θ̇| = ω_i and grows without bound beyond it. The modes are
    /// sorted, so this is mode 1 whenever any mode is near.
    pub fn softened_mode(&self, motor_speed: f64) -> Option<SoftenedMode> {
        if self.params.geometric_stiffening {
            return None;
        }
        let speed = motor_speed.abs();
        let near = |w2: f64| speed >= (1.0 - SOFTENING_MARGIN) * w2.max(0.0).sqrt();
        let i = self
            .integrator
            .eigenvalues()
            .iter()
            .position(|&w2| near(w2))?;
        Some(SoftenedMode {
            mode: i + 1,
            divergence_speed: self.integrator.eigenvalues()[i].sqrt(),
            motor_speed: speed,
        })
    }

    /// Frequencies at the initial hub speed: the FMU's calculated parameters.
    pub fn initial_natural_frequencies(&self) -> Vec<f64> {
        self.natural_frequencies(self.params.initial_speed)
    }

    /// The current state.
    pub fn state(&self) -> &LinkState {
        &self.state
    }

    /// Replaces the state (FMU state restore); the state must come from a model of this mesh
    /// and pass [`FlexibleLink::check_state`].
    pub fn set_state(&mut self, state: LinkState) -> Result<(), StateMismatch> {
        let expected = self.integrator.mode_count();
        for got in [state.q.len(), state.q_dot.len()] {
            if got != expected {
                return Err(StateMismatch::Size { expected, got });
            }
        }
        self.check_state(&state).map_err(StateMismatch::Unsound)?;
        self.state = state;
        Ok(())
    }

    /// Back to the initial state (fmi2Reset).
    pub fn reset(&mut self) {
        let n = self.integrator.mode_count();
        self.state = LinkState {
            motor_angle: self.params.initial_angle,
            motor_speed: self.params.initial_speed,
            q: vec![0.0; n],
            q_dot: vec![0.0; n],
        };
    }

    /// Moment the driver actually applies for a requested voltage [N·m].
    pub fn actuator_moment(&self, voltage: f64) -> f64 {
        self.patch.as_ref().map_or(0.0, |p| p.moment(voltage))
    }

    /// The slope of [`FlexibleLink::actuator_moment`] at `voltage` [N·m/V]
    /// ([`PiezoPatch::moment_slope`]; 0 without an actuator).
    pub fn actuator_moment_slope(&self, voltage: f64) -> f64 {
        self.patch.as_ref().map_or(0.0, |p| p.moment_slope(voltage))
    }

    /// The gauge strain and the tip deflection as rows over the modal coordinates
    /// (ε = s·q, w = t·q): their partials with respect to q.
    pub fn output_rows(&self) -> (&[f64], &[f64]) {
        (self.strain_row.as_slice(), self.tip_row.as_slice())
    }

    /// Outputs for the current state, with `voltage` the actuator input now applied.
    pub fn outputs(&self, voltage: f64) -> Outputs {
        Outputs {
            strain: dot(&self.strain_row, &self.state.q),
            tip_deflection: dot(&self.tip_row, &self.state.q),
            motor_angle: self.state.motor_angle,
            motor_speed: self.state.motor_speed,
            actuator_moment: self.actuator_moment(voltage),
        }
    }

    /// Surface strain −(h/2)·v″(x) at any x on the beam for the current state.
    pub fn strain_at(&self, x: f64) -> f64 {
        let row = curvature_row(&self.beam.mesh, x) * (-0.5 * self.params.link_thickness);
        dot(&self.integrator.project_row(&row), &self.state.q)
    }

    /// Lateral deflection v(x) in the rotating frame for the current state.
    pub fn deflection_at(&self, x: f64) -> f64 {
        dot(
            &self
                .integrator
                .project_row(&deflection_row(&self.beam.mesh, x)),
            &self.state.q,
        )
    }

    /// Nodal displacements δ of the current state (free DOFs, (v, ψ) per node from node 2).
    pub fn displacements(&self) -> Vec<f64> {
        self.integrator.to_physical(&self.state.q)
    }

    /// Computes now what steps of `h` seconds will need (the integrator's propagators for them),
    /// so that the first step of a run costs what the others do. Changes no result.
    pub fn prepare(&mut self, h: f64) {
        if self.free_hub.is_none() {
            self.integrator.prepare(h, self.state.motor_speed);
        }
    }

    /// Advances the state over `h` seconds with the given inputs. On error the state is unchanged.
    pub fn advance(&mut self, h: f64, inputs: &Inputs) -> Result<(), StepError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::BadStepSize(h));
        }
        for (name, value) in [
            ("motor_acceleration", inputs.motor_acceleration),
            ("motor_acceleration_rate", inputs.motor_acceleration_rate),
            ("actuator_voltage", inputs.actuator_voltage),
            ("actuator_voltage_rate", inputs.actuator_voltage_rate),
            ("drive_torque", inputs.drive_torque),
            ("drive_torque_rate", inputs.drive_torque_rate),
        ] {
            if !value.is_finite() {
                return Err(StepError::NonFiniteInput { name, value });
            }
        }
        let excitation = Excitation {
            motor_acceleration: inputs.motor_acceleration,
            motor_acceleration_rate: inputs.motor_acceleration_rate,
            moment_start: self.actuator_moment(inputs.actuator_voltage),
            moment_end: self
                .actuator_moment(inputs.actuator_voltage + inputs.actuator_voltage_rate * h),
        };
        let (substeps, max_substep) = match &self.free_hub {
            Some(hub) => (hub.substeps(h), hub.max_substep),
            None => (
                self.integrator.substeps(&self.state, h, &excitation),
                self.integrator.longest_substep(),
            ),
        };
        if substeps > MAX_SUBSTEPS as f64 {
            return Err(StepError::TooLong {
                h,
                substeps,
                max_substep,
            });
        }
        let mut next = self.state.clone();
        match &mut self.free_hub {
            Some(hub) => hub.advance(
                &mut next,
                h,
                &TorqueExcitation {
                    torque: inputs.drive_torque,
                    torque_rate: inputs.drive_torque_rate,
                    moment_start: excitation.moment_start,
                    moment_end: excitation.moment_end,
                },
            ),
            None => self.integrator.advance(&mut next, h, &excitation),
        }
        self.check_state(&next)?;
        self.state = next;
        Ok(())
    }

    /// A state the model may be in: finite, with finite outputs, and a tip deflection within
    /// the link's length (beyond it the linear model means nothing).
    pub fn check_state(&self, state: &LinkState) -> Result<(), StepError> {
        let finite = state.motor_angle.is_finite()
            && state.motor_speed.is_finite()
            && state.q.iter().chain(&state.q_dot).all(|v| v.is_finite())
            && dot(&self.strain_row, &state.q).is_finite();
        if !finite {
            return Err(StepError::NonFiniteState {
                motor_speed: state.motor_speed,
            });
        }
        let tip_deflection = dot(&self.tip_row, &state.q);
        let bound = self.params.link.length;
        if tip_deflection.is_nan() || tip_deflection.abs() > bound {
            return Err(StepError::OutOfBounds {
                tip_deflection,
                bound,
            });
        }
        Ok(())
    }
}

/// The gauge's strain row over the modal coordinates, refusing a link_thickness so large
/// that the row overflows (each value is finite, their product is not).
fn finite_strain_row(
    integrator: &ModalIntegrator,
    gauge: &StrainGauge,
    params: &Parameters,
) -> Result<DVector<f64>, ParameterError> {
    let row = integrator.project_row(&gauge.strain_row());
    if row.iter().all(|x| x.is_finite()) {
        Ok(row)
    } else {
        Err(ParameterError::Invalid {
            name: "link_thickness",
            value: params.link_thickness,
            reason: "is so large that the gauge's strain overflows",
        })
    }
}

fn dot(row: &DVector<f64>, q: &[f64]) -> f64 {
    row.iter().zip(q).map(|(a, b)| a * b).sum()
}

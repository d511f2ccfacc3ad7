//! The plant in Model Exchange: the master integrates the states, the plant gives their
//! derivatives. The states are θ (`motor_angle`), θ̇ (`motor_speed`) and, in the resting
//! beam's mass-normalised modes, the modal coordinates q and rates q̇ of the first `me_modes`
//! modes, in [`MODAL_SLOTS`] fixed slots each (FMI 2.0 fixes the state count in the XML):
//!
//!   x = [θ, θ̇, q₁ … q₄₄, q̇₁ … q̇₄₄],
//!
//! 44 slots being every mode of the default mesh, so that `me_modes` = 44 keeps them all.
//!
//! The derivatives are the model's equations ([`ModalIntegrator::modal_accelerations`]): θ̈ is
//! the input `motor_acceleration`, q̈ has the damping αK + βM, the rotating frame's −θ̇²M, the
//! stiffening when chosen, the hub's inertial load and the actuator's moment pair for the
//! saturated voltage; the modes from `me_modes` on are truncated. Slots past `me_modes` are
//! inactive: they read 0, what the master sets in them is ignored, their derivatives are 0.
//! The outputs are the model's, read from the states the master last set; with
//! `me_static_correction` strain and tip deflection add the truncated modes' quasi-static
//! response to θ̈ and the saturated voltage ([`StaticCorrection`]), which Co-Simulation, whose
//! modes are all states, ignores.
//!
//! Co-Simulation's divergence check (a tip deflection beyond the link's length) is an error
//! here: fmi2SetContinuousStates fails with the same message as fmi2DoStep would. The
//! torque-driven hub (`hub_drive` = 2) is Co-Simulation only: Model Exchange refuses it at
//! fmi2ExitInitializationMode.
//!
//! [`ModalIntegrator::modal_accelerations`]: crate::model::ModalIntegrator::modal_accelerations

use fmi2_export::{refuse, Context, Failure, Interface, Outcome};

use crate::model::link::StateMismatch;
use crate::model::{HubDrive, LinkState, StaticCorrection};
use crate::params::MODAL_SLOTS;
use crate::plant::Plant;

/// The number of continuous states: θ, θ̇ and the q and q̇ slots.
pub const STATES: usize = 2 + 2 * MODAL_SLOTS;

/// Which modal slot a local variable reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// `modal_displacement[k]`: q.
    Displacement,
    /// `modal_velocity[k]`: q̇.
    Velocity,
    /// `der(modal_velocity[k])`: q̈.
    Acceleration,
}

impl Plant {
    /// How many modes are states: `me_modes` in Model Exchange, the slots the mesh fills in
    /// Co-Simulation (whose locals show the first modes of all it integrates); never more
    /// than the mesh has.
    pub(crate) fn active_modes(&self, ctx: &Context) -> usize {
        let Some(link) = &self.link else {
            return 0;
        };
        let count = link.integrator().mode_count().min(MODAL_SLOTS);
        match ctx.interface() {
            Interface::ModelExchange => count.min(self.params.me_modes.max(0) as usize),
            Interface::CoSimulation => count,
        }
    }

    /// fmi2ExitInitializationMode's checks of Model Exchange: a prescribed hub, and no more
    /// active modes than the mesh has.
    pub(crate) fn check_exchange(&mut self, ctx: &Context) -> Outcome {
        if ctx.interface() != Interface::ModelExchange {
            return Ok(());
        }
        if self.params.hub_drive == HubDrive::Torque {
            return refuse(
                "fmi2ExitInitializationMode: hub_drive = 2 (torque mode) is not available in \
                 Model Exchange, whose states are the prescribed hub's: set hub_drive = 1 or \
                 use Co-Simulation",
            );
        }
        let me_modes = self.params.me_modes;
        let (model, refinement) = (self.params.preset, self.params.mesh_refinement);
        let count = self.link(ctx)?.integrator().mode_count();
        if me_modes as usize > count {
            return refuse(format!(
                "fmi2ExitInitializationMode: me_modes = {me_modes}, but the mesh (model = \
                 {model:?}, mesh_refinement = {refinement}) has only {count} modes"
            ));
        }
        self.static_correction(ctx).map(|_| ())
    }

    /// Model Exchange's static correction when `me_static_correction` is on (None otherwise,
    /// and always in Co-Simulation, which integrates every mode), computed once per model and
    /// parameters; refused, naming the parameter, if a gain overflows.
    pub(crate) fn static_correction(
        &mut self,
        ctx: &Context,
    ) -> Outcome<Option<&StaticCorrection>> {
        if ctx.interface() != Interface::ModelExchange || !self.params.me_static_correction {
            return Ok(None);
        }
        if self.correction.is_none() {
            let n = self.active_modes(ctx);
            let link = self.link(ctx)?;
            let correction = StaticCorrection::new(link, n).ok_or_else(|| {
                Failure::Refused(
                    "me_static_correction = true: the truncated modes' static gains overflow \
                     for these parameters; set me_static_correction = false"
                        .into(),
                )
            })?;
            self.correction = Some(correction);
        }
        Ok(self.correction.as_ref())
    }

    /// fmi2GetContinuousStates.
    pub(crate) fn exchange_states(&mut self, ctx: &Context, x: &mut [f64]) -> Outcome {
        let s = self.link(ctx)?.state().clone();
        let n = self.active_modes(ctx);
        x.fill(0.0);
        x[0] = s.motor_angle;
        x[1] = s.motor_speed;
        x[2..2 + n].copy_from_slice(&s.q[..n]);
        x[2 + MODAL_SLOTS..2 + MODAL_SLOTS + n].copy_from_slice(&s.q_dot[..n]);
        Ok(())
    }

    /// fmi2SetContinuousStates: the active slots become the model's state (the other modes
    /// 0); a state Co-Simulation's step would fail on fails here with the same message.
    pub(crate) fn set_exchange_states(&mut self, ctx: &Context, x: &[f64]) -> Outcome {
        let count = self.link(ctx)?.integrator().mode_count();
        let n = self.active_modes(ctx);
        let mut state = LinkState {
            motor_angle: x[0],
            motor_speed: x[1],
            q: vec![0.0; count],
            q_dot: vec![0.0; count],
        };
        state.q[..n].copy_from_slice(&x[2..2 + n]);
        state.q_dot[..n].copy_from_slice(&x[2 + MODAL_SLOTS..2 + MODAL_SLOTS + n]);
        let link = self.link.as_mut().expect("built above");
        match link.set_state(state) {
            Ok(()) => Ok(()),
            Err(StateMismatch::Unsound(e)) => Err(Failure::Failed(format!(
                "fmi2SetContinuousStates at t = {}: {e}",
                ctx.time()
            ))),
            Err(e) => Err(Failure::Failed(format!("fmi2SetContinuousStates: {e}"))),
        }
    }

    /// fmi2GetNominalsOfContinuousStates: 1 rad and 1 rad/s for the hub; for every modal
    /// slot the largest static response of a mode to a hub acceleration of 1 rad/s²,
    /// maxᵢ |fᵢ|/ωᵢ², and for every rate the largest maxᵢ |fᵢ|/ωᵢ. One scale for all modes
    /// rather than each its own: a master's absolute tolerance is its relative one times the
    /// nominal, and a high mode's own response (1e-11 here) would ask of it an accuracy below
    /// rounding, where the integrator's error test fails (fmpy's CVode does at t = 4 ms on the
    /// cycloidal move with 1e-9).
    pub(crate) fn exchange_nominals(&mut self, ctx: &Context, nominal: &mut [f64]) -> Outcome {
        let integrator = self.link(ctx)?.integrator();
        let (omega2, load) = (integrator.eigenvalues(), integrator.modal_rotation_load());
        let largest = |power: f64| {
            (0..omega2.len())
                .map(|i| load[i].abs() / omega2[i].powf(power))
                .filter(|a| a.is_finite())
                .fold(0.0, f64::max)
        };
        let (q, q_dot) = (largest(1.0), largest(0.5));
        nominal.fill(1.0);
        if q > 0.0 && q_dot > 0.0 {
            nominal[2..2 + MODAL_SLOTS].fill(q);
            nominal[2 + MODAL_SLOTS..].fill(q_dot);
        }
        Ok(())
    }

    /// fmi2GetDerivatives: ẋ = [θ̇, θ̈, q̇, q̈] at the states and inputs now.
    pub(crate) fn exchange_derivatives(&mut self, ctx: &Context, dx: &mut [f64]) -> Outcome {
        let inputs = self.inputs;
        let s = self.link(ctx)?.state().clone();
        let n = self.active_modes(ctx);
        let link = self.link.as_ref().expect("built above");
        dx.fill(0.0);
        dx[0] = s.motor_speed;
        dx[1] = link.hub_acceleration(&inputs);
        dx[2..2 + n].copy_from_slice(&s.q_dot[..n]);
        link.integrator().modal_accelerations(
            &s.q[..n],
            &s.q_dot[..n],
            s.motor_speed,
            dx[1],
            link.actuator_moment(inputs.actuator_voltage),
            &mut dx[2 + MODAL_SLOTS..2 + MODAL_SLOTS + n],
        );
        Ok(())
    }

    /// `der(motor_speed)`: θ̈, the input or in torque mode the coupled equations'.
    pub(crate) fn hub_rate(&mut self, ctx: &Context) -> Outcome<f64> {
        let inputs = self.inputs;
        Ok(self.link(ctx)?.hub_acceleration(&inputs))
    }

    /// The local variable of `slot` for mode `k` (1-based): in Model Exchange the states'
    /// (0 for an inactive slot), in Co-Simulation the first modes of every mode it
    /// integrates, with their accelerations from all of them.
    pub(crate) fn modal_slot(&mut self, ctx: &Context, slot: Slot, k: usize) -> Outcome<f64> {
        let i = k - 1;
        match slot {
            Slot::Displacement | Slot::Velocity => {
                // One entry of the state, not the whole state vector: a master that reads every
                // variable (libcosim's observers) reads the 88 slots one by one each step.
                self.link(ctx)?;
                let n = self.active_modes(ctx);
                let s = self.link.as_ref().expect("built above").state();
                Ok(match (i < n, slot) {
                    (false, _) => 0.0,
                    (true, Slot::Displacement) => s.q[i],
                    (true, _) => s.q_dot[i],
                })
            }
            Slot::Acceleration if ctx.interface() == Interface::ModelExchange => {
                let mut dx = [0.0; STATES];
                self.exchange_derivatives(ctx, &mut dx)?;
                Ok(dx[2 + MODAL_SLOTS + i])
            }
            Slot::Acceleration => {
                let inputs = self.inputs;
                let link = self.link(ctx)?;
                if i >= link.integrator().mode_count() {
                    return Ok(0.0);
                }
                let accel = link.hub_acceleration(&inputs);
                let moment = link.actuator_moment(inputs.actuator_voltage);
                Ok(link
                    .integrator()
                    .modal_acceleration_of(i, link.state(), accel, moment))
            }
        }
    }
}

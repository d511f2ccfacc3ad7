//! The plant as a [`Model`] of the generic glue: its [`Parameters`] and [`Inputs`], which the
//! glue gets and sets through the [field table](crate::fields), outputs and natural
//! frequencies of the built [`FlexibleLink`], its step and its part of an FMU state. It adds
//! no physics.

use fmi2_export::{
    refuse, Category, Context, Description, Failure, Field, Fields, Model, Outcome, Phase, Snapshot,
};
use serde::{Deserialize, Serialize};

use crate::fields::FIELDS;
use crate::model::{
    FlexibleLink, Inputs, LinkState, Outputs, StaticCorrection, StepError, SOFTENING_MARGIN,
};
pub use crate::params::PlantParameters;

/// The step size whose propagators are computed at fmi2ExitInitializationMode: the
/// description's DefaultExperiment stepSize, the step a master takes unless told otherwise
/// (fmpy's default output interval).
const PREPARED_STEP: f64 = 1e-3;

/// The plant FMU's model.
#[derive(Default)]
pub struct Plant {
    pub(crate) params: PlantParameters,
    /// Input values at the current time and their rates (fmi2SetRealInputDerivatives).
    pub(crate) inputs: Inputs,
    /// Built at fmi2ExitInitializationMode, or earlier when an output or calculated parameter
    /// is read in initialization mode; dropped when a fixed parameter changes before that.
    pub(crate) link: Option<FlexibleLink>,
    /// natural_frequency[1..5], computed once per built model (they need an eigen-analysis).
    frequencies: Option<Vec<f64>>,
    /// Model Exchange's static correction, computed once per built model and parameters.
    pub(crate) correction: Option<StaticCorrection>,
    /// Whether this run has logged that the hub speed came near a mode's divergence: the
    /// warning is given once (fmi2Reset clears it; a restored FMU state does not repeat it).
    softening_warned: bool,
}

/// What the plant reports: the model's outputs and the torques at the hub, which depend on
/// the inputs now applied (docs/MODEL.md, section Hub torque).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantOutputs {
    /// The model's outputs.
    pub link: Outputs,
    /// The torque the shaft applies to the beam [N·m].
    pub hub_torque: f64,
    /// hub_torque plus hub_inertia·θ̈ [N·m].
    pub motor_torque: f64,
    /// θ̈: the input, or the coupled equations' in torque mode [rad/s²].
    pub hub_acceleration: f64,
}

/// The plant's part of an FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantSnapshot {
    /// The parameters.
    pub params: PlantParameters,
    /// The inputs and their rates.
    pub inputs: Inputs,
    /// None before the model is built (instantiated or initialization mode).
    pub link: Option<LinkState>,
}

impl Plant {
    /// The model for the current parameters, built now if need be. A parameter the model
    /// cannot run with is refused here with its name and value.
    pub(crate) fn link(&mut self, ctx: &Context) -> Outcome<&mut FlexibleLink> {
        if self.link.is_none() {
            let link = FlexibleLink::new(&self.params)
                .map_err(|e| Failure::Refused(format!("invalid parameter: {e}")))?;
            ctx.log(
                Category::Events,
                &format!("model built: {} modes", link.integrator().mode_count()),
            );
            self.link = Some(link);
            self.frequencies = None;
            self.correction = None;
        }
        Ok(self.link.as_mut().expect("just built"))
    }

    /// Warns, once per run, when the hub speed at time `t` came near a mode's divergence.
    fn warn_softening(&mut self, ctx: &Context, t: f64) {
        if self.softening_warned {
            return;
        }
        let Some(link) = self.link.as_ref() else {
            return;
        };
        if let Some(m) = link.softened_mode(link.state().motor_speed) {
            self.softening_warned = true;
            ctx.log(
                Category::Warning,
                &format!(
                    "at t = {} s the motor speed {:.6} rad/s is within {:.0} % of mode {}'s \
                     divergence speed ω{} = {:.6} rad/s: without geometric_stiffening the \
                     rotating frame's softening −θ̇²M makes that mode diverge at |θ̇| = ω{}; \
                     set geometric_stiffening = true, or keep the speed lower",
                    t,
                    m.motor_speed,
                    100.0 * SOFTENING_MARGIN,
                    m.mode,
                    m.mode,
                    m.divergence_speed,
                    m.mode,
                ),
            );
        }
    }

    /// natural_frequency[k] for k = 1..=5 (0 for a mode that does not exist or diverged).
    pub(crate) fn natural_frequency(&mut self, ctx: &Context, k: usize) -> Outcome<f64> {
        if self.frequencies.is_none() {
            let f = self.link(ctx)?.initial_natural_frequencies();
            self.frequencies = Some(f);
        }
        let f = self.frequencies.as_ref().expect("just computed");
        Ok(f.get(k - 1).copied().unwrap_or(0.0))
    }

    /// link_inertia: J = ∫ρS x² dx of the built model.
    pub(crate) fn link_inertia(&mut self, ctx: &Context) -> Outcome<f64> {
        Ok(self.link(ctx)?.link_inertia())
    }

    /// Takes new parameter values: before initialisation ends they are stored (and checked at
    /// fmi2ExitInitializationMode); afterwards the model retunes, refusing what it cannot
    /// honour.
    fn commit_params(&mut self, ctx: &Context, params: PlantParameters) -> Outcome {
        if params == self.params {
            return Ok(());
        }
        match ctx.phase() {
            Phase::Instantiated | Phase::InitializationMode => {
                self.link = None;
                self.frequencies = None;
            }
            _ => {
                let link = self
                    .link
                    .as_mut()
                    .ok_or_else(|| Failure::Refused("no model to retune".into()))?;
                link.retune(&params)
                    .map_err(|e| Failure::Refused(format!("parameter refused: {e}")))?;
            }
        }
        self.params = params;
        self.correction = None;
        ctx.log(Category::Events, "parameters changed");
        Ok(())
    }
}

impl Model for Plant {
    const DESCRIPTION: Description = crate::DESCRIPTION;
    const STATE_MAGIC: [u8; 8] = crate::STATE_MAGIC;
    const STATE_FORMAT_VERSION: u32 = crate::STATE_FORMAT_VERSION;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = PlantParameters;
    type Inputs = Inputs;
    type Outputs = PlantOutputs;
    type Snapshot = PlantSnapshot;

    fn parameters(&mut self) -> &mut PlantParameters {
        &mut self.params
    }

    fn inputs(&mut self) -> &mut Inputs {
        &mut self.inputs
    }

    /// The outputs of the model for the current parameters, built now if need be.
    /// The torques use the inputs as they are now: the values last set, or after a step its
    /// inputs extrapolated to its end. In Model Exchange with `me_static_correction`, strain
    /// and tip deflection add the truncated modes' quasi-static response to those inputs.
    fn outputs(&mut self, ctx: &Context) -> Outcome<PlantOutputs> {
        let inputs = self.inputs;
        let link = self.link(ctx)?;
        let (hub_torque, motor_torque) = link.torques(&inputs);
        let mut outputs = PlantOutputs {
            link: link.outputs(inputs.actuator_voltage),
            hub_torque,
            motor_torque,
            hub_acceleration: link.hub_acceleration(&inputs),
        };
        if let Some(c) = self.static_correction(ctx)? {
            let (accel, voltage) = (outputs.hub_acceleration, inputs.actuator_voltage);
            outputs.link.strain += c.strain(accel, voltage);
            outputs.link.tip_deflection += c.tip_deflection(accel, voltage);
        }
        Ok(outputs)
    }

    /// New parameters first (refused as a whole if the model cannot honour them), then the
    /// inputs and their rates (fmi2SetRealInputDerivatives sets the rates through here too;
    /// a later fmi2SetReal of the same input resets its rate to zero).
    fn take(
        &mut self,
        ctx: &Context,
        params: Option<PlantParameters>,
        inputs: Option<Inputs>,
    ) -> Outcome {
        if let Some(params) = params {
            self.commit_params(ctx, params)?;
        }
        if let Some(inputs) = inputs {
            self.inputs = inputs;
        }
        Ok(())
    }

    fn exit_initialization(&mut self, ctx: &Context) -> Outcome {
        // The first step of the default size then costs what the others do.
        self.link(ctx)?.prepare(PREPARED_STEP);
        self.check_exchange(ctx)
    }

    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Outcome {
        let inputs = self.inputs;
        let link = self.link.as_mut().expect("a model exists in StepComplete");
        match link.advance(h, &inputs) {
            Ok(()) => {}
            // Too long a step changes nothing: the master may retry with shorter ones.
            Err(e @ StepError::TooLong { .. }) => return refuse(format!("{e}")),
            Err(e) => {
                return Err(Failure::Failed(format!(
                    "step from t = {t} with h = {h} failed: {e}"
                )))
            }
        }
        self.warn_softening(ctx, t + h);
        // The inputs are a first-order Taylor series valid until the master sets them again.
        let mut start = inputs;
        for (_, f) in FIELDS {
            if let Field::Input {
                value,
                rate: Some(rate),
            } = f
            {
                *value(&mut self.inputs) += *rate(&mut start) * h;
            }
        }
        Ok(())
    }

    fn snapshot(&self, ctx: &Context) -> PlantSnapshot {
        PlantSnapshot {
            params: self.params.clone(),
            inputs: self.inputs,
            // In initialization mode a model built early has not moved yet: it is rebuilt.
            link: match ctx.phase() {
                Phase::StepComplete
                | Phase::Terminated
                | Phase::EventMode
                | Phase::ContinuousTimeMode => self.link.as_ref().map(|l| l.state().clone()),
                _ => None,
            },
        }
    }

    /// The model is kept when its parameters are the snapshot's, retuned when only tunable
    /// ones differ, rebuilt otherwise; unchanged if the snapshot cannot be restored.
    fn restore(&mut self, _: &Context, s: &Snapshot<PlantSnapshot>) -> Outcome {
        let mut link = self.link.take();
        let result = restore_link(&mut link, s);
        self.link = link;
        if !result? {
            self.frequencies = None;
        }
        self.correction = None;
        self.params = s.params.clone();
        self.inputs = s.inputs;
        Ok(())
    }

    /// Finite numbers (the FMU never stores others), a model exactly where one exists.
    fn check_snapshot(s: &Snapshot<PlantSnapshot>) -> Outcome {
        let mut params = s.params.clone();
        let mut inputs = s.inputs;
        let mut reals = Vec::new();
        for (_, f) in FIELDS {
            match f {
                Field::Real(param) => reals.push(*param(&mut params)),
                Field::Input { value, rate } => {
                    reals.push(*value(&mut inputs));
                    if let Some(rate) = rate {
                        reals.push(*rate(&mut inputs));
                    }
                }
                _ => {}
            }
        }
        if let Some(x) = reals.into_iter().find(|x| !x.is_finite()) {
            return refuse(format!(
                "serialized state has a non-finite parameter or input ({x})"
            ));
        }
        let built = matches!(
            s.phase,
            Phase::StepComplete | Phase::Terminated | Phase::EventMode | Phase::ContinuousTimeMode
        );
        if built != s.link.is_some() {
            return refuse(format!(
                "serialized state is inconsistent (phase {:?})",
                s.phase
            ));
        }
        Ok(())
    }

    fn continuous_states(&mut self, ctx: &Context, x: &mut [f64]) -> Outcome {
        self.exchange_states(ctx, x)
    }

    fn set_continuous_states(&mut self, ctx: &Context, x: &[f64]) -> Outcome {
        self.set_exchange_states(ctx, x)
    }

    fn nominals(&mut self, ctx: &Context, nominal: &mut [f64]) -> Outcome {
        self.exchange_nominals(ctx, nominal)
    }

    fn derivatives(&mut self, ctx: &Context, dx: &mut [f64]) -> Outcome {
        self.exchange_derivatives(ctx, dx)
    }

    /// The exact Jacobians of the Model Exchange equations ([`crate::jacobian`]).
    fn directional_derivative(
        &mut self,
        ctx: &Context,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome {
        self.exchange_directional_derivative(ctx, unknowns, knowns, seed, out)
    }

    /// The softening warning of Co-Simulation's steps, at an accepted integrator step; never
    /// an event.
    fn completed_integrator_step(&mut self, ctx: &Context) -> Outcome<bool> {
        self.warn_softening(ctx, ctx.time());
        Ok(false)
    }
}

/// Makes `link` the snapshot's model; Ok(true) if the existing one was kept as it was.
/// On error `link` is left as it was.
fn restore_link(link: &mut Option<FlexibleLink>, s: &PlantSnapshot) -> Outcome<bool> {
    let Some(state) = &s.link else {
        let kept = link.is_none();
        *link = None;
        return Ok(kept);
    };
    let refused = |e: String| Failure::Refused(format!("cannot restore the FMU state: {e}"));
    if let Some(l) = link.as_mut() {
        if l.parameters() == &s.params.model {
            l.set_state(state.clone())
                .map_err(|e| refused(e.to_string()))?;
            return Ok(true);
        }
        let mut retuned = l.clone();
        if retuned.retune(&s.params).is_ok() && retuned.set_state(state.clone()).is_ok() {
            *link = Some(retuned);
            return Ok(true);
        }
    }
    let mut fresh = FlexibleLink::new(&s.params).map_err(|e| refused(e.to_string()))?;
    fresh
        .set_state(state.clone())
        .map_err(|e| refused(e.to_string()))?;
    *link = Some(fresh);
    Ok(false)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_prepared_step_is_the_default_experiments() {
        let description = include_str!("../modelDescription.xml");
        let step = format!("stepSize=\"{}\"", super::PREPARED_STEP);
        assert!(
            description.contains(&step),
            "{step} not in modelDescription.xml"
        );
    }
}

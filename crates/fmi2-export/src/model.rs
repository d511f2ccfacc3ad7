//! What an FMU implements on top of the glue: the [`Model`] trait, and the [`Context`] (the
//! glue's part of an instance) that each of its methods may read.
//!
//! A model supplies its generated description, a [field table](crate::table) saying where
//! each variable's value lives, and its behaviour (initialisation, step, state); it writes no
//! get/set dispatch. The glue makes every check that the description decides before calling
//! it: the state machine, unknown value references and wrong types, sets of outputs and of
//! fixed parameters after initialisation, non-finite Reals, Reals and Integers outside their
//! declared min/max, the time and step size of fmi2DoStep and the stop time. A model's methods
//! see only values that passed; what is left to a model are the checks that depend on several
//! parameters together, made at fmi2ExitInitializationMode (and, for tunable ones, in
//! [`Model::take`]) and refused with every parameter involved named.

use std::fmt::Debug;

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::logger::{Category, Logger};
use crate::outcome::Outcome;
use crate::phase::{Interface, Phase};
use crate::state::Snapshot;
use crate::table::Fields;
use crate::variables::{Description, Variable};

/// The glue's part of an instance: the master's logger, the interface, the phase and the
/// experiment's times.
#[derive(Debug)]
pub struct Context {
    pub(crate) logger: Logger,
    pub(crate) interface: Interface,
    pub(crate) phase: Phase,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
}

impl Context {
    pub(crate) fn new(logger: Logger, interface: Interface) -> Context {
        Context {
            logger,
            interface,
            phase: Phase::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
        }
    }

    /// The state machine's current state.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// The interface the instance was made for.
    pub fn interface(&self) -> Interface {
        self.interface
    }

    /// The FMU's time: the start time, then the end of the last successful step
    /// (Co-Simulation) or the time the master last set (Model Exchange, fmi2SetTime).
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The start time of fmi2SetupExperiment (0 when it was not called).
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// The stop time of fmi2SetupExperiment, if the master defined one.
    pub fn stop_time(&self) -> Option<f64> {
        self.stop_time
    }

    /// The master's logger.
    pub fn logger(&self) -> &Logger {
        &self.logger
    }

    /// Logs `message` under `category` (if the master enabled it).
    pub fn log(&self, category: Category, message: &str) {
        self.logger.log(category, message);
    }

    /// Moves the state machine, logging the change under `logEvents`.
    pub(crate) fn set_phase(&mut self, phase: Phase) {
        if self.phase != phase {
            self.log(
                Category::Events,
                &format!(
                    "state {} -> {}",
                    self.phase.name(self.logger.version()),
                    phase.name(self.logger.version())
                ),
            );
            self.phase = phase;
        }
    }
}

/// One FMU's model behind the generic glue. `Default` is the model right after fmi2Instantiate.
///
/// A model names its description ([`Model::DESCRIPTION`], generated) and says where each of
/// its variables lives ([`Model::FIELDS`]); the glue gets and sets every variable through that
/// table. A set call edits copies of [`Model::Parameters`] and [`Model::Inputs`] and hands
/// them to [`Model::take`], which takes all of them or none.
pub trait Model: Default + 'static {
    /// The description, as the build script generates it from `modelDescription.xml`
    /// (`description::DESCRIPTION`).
    const DESCRIPTION: Description;
    /// The description's GUID. Derived from [`Model::DESCRIPTION`]: not to be overridden.
    const GUID: &'static str = Self::DESCRIPTION.guid;
    /// The Co-Simulation model identifier. Derived: not to be overridden.
    const MODEL_IDENTIFIER: &'static str = Self::DESCRIPTION.model_identifier;
    /// The variable table. Derived: not to be overridden.
    const VARIABLES: &'static [Variable] = Self::DESCRIPTION.variables;
    /// The description's LogCategories. Derived: not to be overridden.
    const LOG_CATEGORIES: &'static [&'static str] = Self::DESCRIPTION.log_categories;
    /// The first 8 bytes of a serialized state; they should name the FMU. (Handles are
    /// tagged from [`Model::GUID`], see [`crate::handles`].)
    const STATE_MAGIC: [u8; 8];
    /// The serialized state's format version: bump it when [`Model::Snapshot`] changes, so
    /// older bytes are refused rather than misread.
    const STATE_FORMAT_VERSION: u32;
    /// Where each variable of the description lives: one field per value reference
    /// ([`crate::check::table_check`] proves it in each FMU's tests).
    const FIELDS: Fields<Self>;

    /// The parameters as the master sets them (the table's Real, Integer, Choice and Boolean
    /// fields point into it).
    type Parameters: Clone;
    /// The inputs as the master sets them (the table's Input fields), `()` for none.
    type Inputs: Clone;
    /// The outputs at the FMU's time (the table's Output fields), `()` for none.
    type Outputs;
    /// The model's part of an FMU state (serialized with postcard after the glue's part).
    type Snapshot: Clone + Debug + PartialEq + Serialize + DeserializeOwned;

    /// The parameters as set. The glue reads them through the table; it writes them only
    /// through [`Model::take`].
    fn parameters(&mut self) -> &mut Self::Parameters;

    /// The inputs as set, read like [`Model::parameters`].
    fn inputs(&mut self) -> &mut Self::Inputs;

    /// The outputs now; a refusal (outputs that cannot be computed yet) names the reason.
    fn outputs(&mut self, ctx: &Context) -> Outcome<Self::Outputs>;

    /// Takes the values of one set call, every one already checked by the glue against the
    /// description: new parameters when the call set any, new inputs when it set any. All or
    /// none: a refusal must leave the model as it was. The default stores them.
    fn take(
        &mut self,
        ctx: &Context,
        parameters: Option<Self::Parameters>,
        inputs: Option<Self::Inputs>,
    ) -> Outcome {
        let _ = ctx;
        if let Some(p) = parameters {
            *self.parameters() = p;
        }
        if let Some(i) = inputs {
            *self.inputs() = i;
        }
        Ok(())
    }

    /// fmi2ExitInitializationMode: build what stepping needs. A refusal (parameters that
    /// cannot go together: its message names every one involved, with its value) keeps the
    /// instance in initialization mode, where the master may set other values and call again;
    /// a failure puts it in `Error`.
    fn exit_initialization(&mut self, ctx: &Context) -> Outcome;

    /// fmi2DoStep from `t` (the FMU's time, checked) over `h` (finite, > 0, within the stop
    /// time). A refusal must change nothing; a failure puts the instance in `Error`.
    fn do_step(&mut self, ctx: &Context, t: f64, h: f64) -> Outcome;

    /// fmi2Reset: back to the model after fmi2Instantiate.
    fn reset(&mut self, ctx: &Context) {
        let _ = ctx;
        *self = Self::default();
    }

    /// The model's part of an FMU state taken in `ctx.phase()` (never Error or Fatal).
    fn snapshot(&self, ctx: &Context) -> Self::Snapshot;

    /// fmi2SetFMUstate: become the model of `state` (the glue then takes its phase and times).
    /// A refusal must leave the model as it was.
    fn restore(&mut self, ctx: &Context, state: &Snapshot<Self::Snapshot>) -> Outcome;

    /// Checks a deserialized state beyond its decoding (the glue has checked its times):
    /// finite numbers, parts present exactly where its phase has them.
    fn check_snapshot(state: &Snapshot<Self::Snapshot>) -> Outcome {
        let _ = state;
        Ok(())
    }

    // Model Exchange. The glue calls these only for an instance made with fmi2ModelExchange
    // of an FMU whose description declares it, with slices of exactly the description's
    // `continuous_states` (x) and `event_indicators` (z) elements; every slice a default
    // below fills is therefore empty unless the model declares states or indicators, in which
    // case it overrides them. The model reads the time, set by fmi2SetTime, from `ctx`.

    /// fmi2GetContinuousStates: the states now into `x`.
    fn continuous_states(&mut self, ctx: &Context, x: &mut [f64]) -> Outcome {
        let _ = (ctx, x);
        Ok(())
    }

    /// fmi2SetContinuousStates: the states the master's integrator proposes (finite, checked).
    /// A refusal must leave the model as it was.
    fn set_continuous_states(&mut self, ctx: &Context, x: &[f64]) -> Outcome {
        let _ = (ctx, x);
        Ok(())
    }

    /// fmi2GetNominalsOfContinuousStates: each state's typical magnitude (default 1).
    fn nominals(&mut self, ctx: &Context, nominal: &mut [f64]) -> Outcome {
        let _ = ctx;
        nominal.fill(1.0);
        Ok(())
    }

    /// fmi2GetDerivatives: ẋ at the time and states now.
    fn derivatives(&mut self, ctx: &Context, dx: &mut [f64]) -> Outcome {
        let _ = (ctx, dx);
        Ok(())
    }

    /// fmi2GetEventIndicators: the indicators now (an event where one changes sign).
    fn event_indicators(&mut self, ctx: &Context, z: &mut [f64]) -> Outcome {
        let _ = (ctx, z);
        Ok(())
    }

    /// fmi2NewDiscreteStates: the discrete update at an event at `ctx.time()` (a time event
    /// the model announced, a state event, or any event the master chose to make, such as an
    /// input change: a model must update only what is due). The default has no discrete
    /// states and no time events.
    fn update_discrete_states(&mut self, ctx: &Context) -> Outcome<EventUpdate> {
        let _ = ctx;
        Ok(EventUpdate::default())
    }

    /// fmi2CompletedIntegratorStep: whether the model asks for an event now (a step event).
    fn completed_integrator_step(&mut self, ctx: &Context) -> Outcome<bool> {
        let _ = ctx;
        Ok(false)
    }

    /// fmi2GetDirectionalDerivative ([`crate::directional`]): `out = J · seed`, J the partial
    /// derivatives of the `unknowns` (state derivatives, outputs) with respect to the
    /// `knowns` (continuous states, inputs) at the time, states and inputs now. The glue calls
    /// it on a Model Exchange instance in EventMode or ContinuousTimeMode only, with value
    /// references of Real variables of the description, finite seeds (`seed.len() ==
    /// knowns.len()`) and `out.len() == unknowns.len()`; a value reference in a role the model
    /// has no partial for is the model's to refuse, naming it. A model that declares
    /// `providesDirectionalDerivative="true"` in its `<ModelExchange>` overrides this; the
    /// default refuses every call ([`crate::directional::NOT_PROVIDED`]).
    fn directional_derivative(
        &mut self,
        ctx: &Context,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome {
        let _ = (ctx, unknowns, knowns, seed, out);
        crate::outcome::refuse(crate::directional::NOT_PROVIDED)
    }
}

/// What one discrete update (fmi2NewDiscreteStates) tells the master.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EventUpdate {
    /// Another update is needed at the same time (event iteration).
    pub again: bool,
    /// The model asks to end the simulation.
    pub terminate: bool,
    /// The continuous states' values changed (a re-initialisation).
    pub values_changed: bool,
    /// Their nominals changed.
    pub nominals_changed: bool,
    /// The next time event, if the model has one.
    pub next_time_event: Option<f64>,
}

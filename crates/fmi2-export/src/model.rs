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
use crate::phase::Phase;
use crate::state::Snapshot;
use crate::table::Fields;
use crate::variables::{Description, Variable};

/// The glue's part of an instance: the master's logger, the phase and the experiment's times.
#[derive(Debug)]
pub struct Context {
    pub(crate) logger: Logger,
    pub(crate) phase: Phase,
    pub(crate) time: f64,
    pub(crate) start_time: f64,
    pub(crate) stop_time: Option<f64>,
}

impl Context {
    pub(crate) fn new(logger: Logger) -> Context {
        Context {
            logger,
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

    /// The FMU's time: the start time, then the end of the last successful step.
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
                &format!("state {:?} -> {:?}", self.phase, phase),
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
}

//! What an FMU implements on top of the glue: the [`Model`] trait, and the [`Context`] (the
//! glue's part of an instance) that each of its methods may read.
//!
//! The glue makes every check that does not depend on the model before calling it: the state
//! machine, unknown value references and wrong types, sets of outputs and of fixed parameters
//! after initialisation, non-finite Reals, Integers outside their declared range, the time and
//! step size of fmi2DoStep and the stop time. A model's methods see only values that passed.

use std::fmt::Debug;

use serde::de::DeserializeOwned;
use serde::Serialize;

use crate::logger::{Category, Logger};
use crate::outcome::{refuse, Outcome};
use crate::phase::Phase;
use crate::state::Snapshot;
use crate::variables::{unhandled, Variable};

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
/// The `set_…` methods get every value of one call at once, already checked by the glue, and
/// must take all of them or none (a refusal leaves the model as it was).
pub trait Model: Default + 'static {
    /// The description's GUID (generated from `modelDescription.xml`).
    const GUID: &'static str;
    /// The Co-Simulation model identifier (generated).
    const MODEL_IDENTIFIER: &'static str;
    /// The variable table (generated).
    const VARIABLES: &'static [Variable];
    /// The description's LogCategories (generated).
    const LOG_CATEGORIES: &'static [&'static str];
    /// The first 8 bytes of a serialized state; they should name the FMU. (Handles are
    /// tagged from [`Model::GUID`], see [`crate::handles`].)
    const STATE_MAGIC: [u8; 8];
    /// The serialized state's format version: bump it when [`Model::Snapshot`] changes, so
    /// older bytes are refused rather than misread.
    const STATE_FORMAT_VERSION: u32;

    /// The model's part of an FMU state (serialized with postcard after the glue's part).
    type Snapshot: Clone + Debug + PartialEq + Serialize + DeserializeOwned;

    /// The value of a Real variable of the table.
    fn get_real(&mut self, ctx: &Context, var: &'static Variable) -> Outcome<f64>;

    /// The value of an Integer variable of the table.
    fn get_integer(&mut self, ctx: &Context, var: &'static Variable) -> Outcome<i32> {
        let _ = ctx;
        unhandled(var)
    }

    /// The value of a Boolean variable of the table.
    fn get_boolean(&mut self, ctx: &Context, var: &'static Variable) -> Outcome<bool> {
        let _ = ctx;
        unhandled(var)
    }

    /// Takes new values of settable Real variables (all or none).
    fn set_reals(&mut self, ctx: &Context, values: &[(&'static Variable, f64)]) -> Outcome;

    /// Takes new values of settable Integer variables (all or none), within their bounds.
    fn set_integers(&mut self, ctx: &Context, values: &[(&'static Variable, i32)]) -> Outcome {
        let _ = ctx;
        values.first().map_or(Ok(()), |(v, _)| unhandled(v))
    }

    /// Takes new values of settable Boolean variables (all or none).
    fn set_booleans(&mut self, ctx: &Context, values: &[(&'static Variable, bool)]) -> Outcome {
        let _ = ctx;
        values.first().map_or(Ok(()), |(v, _)| unhandled(v))
    }

    /// fmi2SetRealInputDerivatives: finite first derivatives of Real inputs (all or none).
    /// The default refuses (a description without canInterpolateInputs).
    fn set_input_derivatives(
        &mut self,
        ctx: &Context,
        values: &[(&'static Variable, f64)],
    ) -> Outcome {
        let _ = (ctx, values);
        refuse("input derivatives are not accepted (canInterpolateInputs=false)")
    }

    /// fmi2ExitInitializationMode: build what stepping needs. Any failure puts the instance
    /// in `Error` (it cannot step).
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

//! The generic FMI 2.0 Co-Simulation glue of the project's FMUs.
//!
//! An FMU crate implements [`Model`] (its variables, initialisation, step and state) and
//! invokes [`export_fmi2!`] once; the glue supplies everything else, the same for every FMU:
//!
//! - [`phase`]: the state machine and the one table of which function is allowed when;
//! - [`functions`]: the guard around every C entry point (components checked against the
//!   table of live instances, panics caught as fmi2Fatal, refusals vs failures) and the
//!   life-cycle functions;
//! - [`handles`]: the process-wide tables of live instances and live states: a component or
//!   state is a generation-counted handle, looked up before anything is read, so one the FMU
//!   never handed out or already freed is refused, never dereferenced; [`stray`] carries the
//!   message about a bad component (through a live instance's logger, else standard error);
//! - [`access`]: get/set of Real, Integer and Boolean variables through one generic path, input
//!   derivatives, the status functions;
//! - [`variables`]: the variable table generated from the description and the checks made
//!   against it (unknown VR, wrong type, set of an output or of a fixed parameter after
//!   initialisation, non-finite Real, Integer outside its declared range);
//! - [`state`] and [`states`]: FMU states, their handles and their versioned serialization
//!   (a state freed through any instance of the FMU; fmi2FreeInstance frees those left);
//! - [`logger`]: messages to the master, honouring the log categories, `%` escaped.

pub mod access;
mod export;
pub mod functions;
pub mod handles;
pub mod instance;
pub mod logger;
pub mod model;
pub mod outcome;
pub mod phase;
pub mod state;
pub mod states;
pub mod stray;
pub mod variables;

/// The FMI 2.0 C types the exported functions use (for [`export_fmi2!`]).
pub use fmi_sys;

pub use instance::{Instance, TIME_TOLERANCE};
pub use logger::{Category, Logger};
pub use model::{Context, Model};
pub use outcome::{fail, refuse, Failure, Outcome};
pub use phase::{Function, Phase};
pub use state::Snapshot;
pub use variables::{unhandled, Causality, Start, Type, Variability, Variable};

//! The generic FMI glue of the project's FMUs, FMI 2.0 and FMI 3.0: Co-Simulation, and (FMI
//! 2.0) Model Exchange for a model that opts in (its description declares `<ModelExchange>`, its [`Model`] supplies the
//! continuous states, derivatives, event indicators and discrete updates).
//!
//! An FMU crate implements [`Model`] (its generated [`Description`], a [field table](table)
//! saying where each variable lives, its initialisation, step and state), invokes
//! [`export_fmi2!`] once, and calls [`table_check`] from one test; the glue supplies
//! everything else, the same for every FMU:
//!
//! - [`phase`]: the state machine of both interfaces and the one table of which function is
//!   allowed when, and for which interface;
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
//!   initialisation, non-finite Real, Real or Integer outside its declared min/max);
//! - [`table`]: the model's half of the table, where each value lives ([`Field`]), and the one
//!   get/set dispatch through it; [`check`]: [`table_check`], which proves a model's table and
//!   defaults against its description;
//! - [`state`] and [`states`]: FMU states, their handles and their versioned serialization
//!   (a state freed through any instance of the FMU; fmi2FreeInstance frees those left);
//! - [`exchange`]: the Model Exchange functions (modes, time, continuous states, derivatives,
//!   event indicators, discrete updates), their sizes checked against the description;
//! - [`directional`]: fmi2GetDirectionalDerivative, the Jacobians of a Model Exchange model
//!   that provides them ([`Model::directional_derivative`]), refused with a message otherwise
//!   (FMI 3.0's fmi3GetDirectionalDerivative, [`fmi3::directional`], runs the same checks);
//! - [`logger`]: messages to the master, honouring the log categories, `%` escaped;
//! - [`fmi3`]: the same models as FMI 3.0 Co-Simulation (and Model Exchange) FMUs ([`export_fmi3!`], emitted by
//!   [`export_fmi2!`] beside the FMI 2.0 functions): the same instances, guard, phase table,
//!   refusals, handles and state format, under FMI 3.0's names and calls.

pub mod access;
pub mod check;
pub mod directional;
pub mod exchange;
mod export;
mod export_me;
mod export_states;
pub mod fmi3;
pub mod functions;
pub mod handles;
mod index;
pub mod instance;
pub mod logger;
pub mod model;
pub mod outcome;
pub mod phase;
pub mod state;
pub mod states;
pub mod stray;
pub mod table;
pub mod variables;

/// The FMI 2.0 C types the exported functions use (for [`export_fmi2!`]).
pub use fmi_sys;

pub use check::table_check;
pub use instance::{Instance, TIME_TOLERANCE};
pub use logger::{Category, Logger};
pub use model::{Context, EventUpdate, Model};
pub use outcome::{fail, refuse, Failure, Outcome};
pub use phase::{Function, Interface, Phase};
pub use state::Snapshot;
pub use table::{Field, FieldOf, Fields};
pub use variables::{unhandled, Causality, Description, Start, Type, Variability, Variable};

//! The FMI 3.0 layer of the glue: the same [`Model`](crate::Model)s as FMI 3.0 Co-Simulation
//! (and, where declared, Model Exchange) FMUs, through the same instances, guard, phase table, refusals, handle tables and state
//! format as FMI 2.0.
//!
//! Nothing of the FMI 2.0 glue is copied here. Each FMI 3.0 function is a [`Call`] (its C name
//! and the row of the one phase table that applies: fmi3GetFloat64 is allowed where
//! fmi2GetReal is, fmi3DoStep where fmi2DoStep is) run through the same
//! [`guard`](crate::functions::guard) on the same [`Instance`](crate::Instance); a Co-Simulation
//! instance made with eventModeUsed = false goes from initialization mode straight to Step
//! Mode, which is the FMI 2.0 state `StepComplete`. What FMI 3.0 adds:
//!
//! - [`functions`]: fmi3InstantiateCoSimulation (the instantiationToken checked as the GUID
//!   is; eventModeUsed = true and required intermediate variables refused with the reason:
//!   the descriptions declare hasEventMode = false and providesIntermediateUpdate = false),
//!   fmi3EnterInitializationMode (which also takes the experiment's times), fmi3DoStep with
//!   its out-arguments set truthfully (no event handling needed, never terminating, never
//!   returning early, the last successful time the FMU's time after the call), and the
//!   logger through FMI 3.0's `fmi3LogMessageCallback`;
//! - [`access`]: fmi3Get/Set of Float64, Int32 and Boolean with FMI 3.0's `nValues`, the
//!   array variables of the generated FMI 3.0 description (one value reference, its elements in
//!   order) and the independent variable `time`; every other type refused naming the
//!   variable's type;
//! - the FMU state functions are [`crate::states`]'s, so an FMU state serialized through FMI
//!   3.0 is the same bytes, in the same versioned format, as through FMI 2.0.
//!
//! The exported symbols ([`export_fmi3!`](crate::export_fmi3)) sit beside the FMI 2.0 ones in
//! the same library: their names do not clash, and one binary per FMU keeps one build and
//! makes both versions run the same machine code, so their results agree bit for bit.
//! - [`exchange`]: Model Exchange for an FMU whose description declares it, over the glue's
//!   FMI 2.0 Model Exchange functions: fmi3UpdateDiscreteStates is fmi2NewDiscreteStates (the
//!   controller's sample instants and the motion profile's time events), the states, their
//!   derivatives and nominals the same arrays.
//!
//! - [`directional`]: fmi3GetDirectionalDerivative over the model's Jacobian, the same one
//!   fmi2GetDirectionalDerivative gives (Model Exchange only; fmi3GetAdjointDerivative refused).
//!
//! Scheduled Execution is refused at instantiation.

pub mod access;
pub mod directional;
pub mod exchange;
mod export;
mod export_exchange;
mod export_refused;
mod export_values;
pub mod functions;

pub use crate::functions::Call;

use fmi_sys::fmi2::fmi2Status;
use fmi_sys::fmi3::fmi3Status;

/// An FMI 2.0 status as the FMI 3.0 one: OK, Warning, Discard, Error and Fatal have the same
/// codes in both versions, and the glue never returns fmi2Pending.
pub fn status(s: fmi2Status) -> fmi3Status {
    s as fmi3Status
}

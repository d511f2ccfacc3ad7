//! The beam model: a plain library with no FMI in it.
//!
//! [`params`] → [`mesh`] → [`assembly`] ([`element`] matrices) → [`modes`] → [`integrator`]
//! (exact per-mode [`propagator`]s), with the [`actuator`] and [`sensor`] as load and output
//! vectors; [`link::FlexibleLink`] puts them together and [`hub`] gives the torque on the
//! shaft. [`newmark`] is the independent check. [`static_correction`] gives a truncated modal
//! model (Model Exchange's) the quasi-static response of the modes it leaves out.

pub mod actuator;
pub mod assembly;
mod band;
mod band_lu;
pub mod calibrate;
pub mod element;
pub mod free_hub;
pub mod hub;
pub mod integrator;
mod inverse;
mod inverse_iteration;
pub mod linear;
pub mod link;
pub mod mesh;
pub mod modes;
pub mod newmark;
pub mod params;
pub mod propagator;
pub mod recent;
pub mod sensor;
pub mod state;
pub mod static_correction;

pub use actuator::PiezoPatch;
pub use assembly::Beam;
pub use free_hub::{FreeHub, TorqueExcitation};
pub use integrator::{Excitation, ModalIntegrator, ModalJacobian};
pub use link::{FlexibleLink, Inputs, Outputs, SoftenedMode, StepError, SOFTENING_MARGIN};
pub use mesh::{Mesh, Segment};
pub use modes::Modes;
pub use newmark::NewmarkIntegrator;
pub use params::{GaugeElement, HubDrive, ParameterError, Parameters, Preset, Section};
pub use sensor::StrainGauge;
pub use state::LinkState;
pub use static_correction::StaticCorrection;

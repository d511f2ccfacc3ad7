//! Test support for FlexibleLinkPiezo, shared by the integration tests, the memory-check
//! example and the fuzz targets (one copy of each helper, no `#[path]` includes).
//!
//! - [`recorder`]: the master's logger (fmi-sys's variadic C callback) and what it recorded;
//! - [`master`]: the plant in the shared in-process master (`fmi2_conformance::Fmu`);
//! - [`fuzz`]: the fuzz operations (decoded with `arbitrary`), their executor and checks;
//! - [`state_format`]: the serialized FMU state, read and written independently of the FMU;
//! - [`packed`]: the plant's packed `.fmu` (all FMUs packed once), and cargo's target directory;
//! - [`physics`]: helpers of the model tests.

pub mod fuzz;
#[cfg(feature = "plant")]
pub mod master;
pub mod packed;
#[cfg(feature = "plant")]
pub mod physics;
#[cfg(feature = "plant")]
pub mod state_format;

/// The shared master, the packed archives and the conformance suite over every FMU (the
/// plant-free crate `fmi2-conformance`).
pub use fmi2_conformance as conformance;
/// The master's logger and what it recorded (the plant-free crate `fmi2-recorder`).
pub use fmi2_recorder as recorder;

#[cfg(feature = "plant")]
pub use master::{Fmu, ERROR, OK, OUTPUTS, PLANT};
pub use recorder::Message;

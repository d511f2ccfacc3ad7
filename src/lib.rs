//! FlexibleLinkPiezo: the flexible link manipulator's beam model ([`model`], the
//! `flexible-link-model` crate) exported as an FMI 2.0 Co-Simulation FMU ([`fmi`]).
//!
//! The crate root is the FMU's surface for Rust callers (the tests, the in-process master):
//! the exported `fmi2…` functions, the value-reference constants [`vr`], the [`GUID`] and the
//! variable table generated from `modelDescription.xml`.

pub mod fmi;
pub use flexible_link_model as model;

pub use fmi::description::{LOG_CATEGORIES, MODEL_IDENTIFIER};
pub use fmi::functions::*;
pub use fmi::state::{FORMAT_VERSION as STATE_FORMAT_VERSION, MAGIC as STATE_MAGIC};
pub use fmi::{vr, Causality, Start, Type, Variability, Variable, GUID, VARIABLES};

//! Test support for every FMU the workspace packs.
//!
//! - [`functions`]: the table of an FMU's FMI 2.0 functions, from its crate's exports linked
//!   into a test ([`in_process_functions!`]) or from the shared library of its packed archive;
//! - [`master`]: the one in-process master every test drives an FMU with ([`Fmu`]), and
//!   [`exchange`], its Model Exchange calls and a small event-driven run;
//! - [`packed`]: the workspace's FMUs discovered from their manifests and packed once per test
//!   process;
//! - [`subject`]: one packed FMU loaded with the `fmi` crate's importer, and its own
//!   `modelDescription.xml` read with `fmi2_description`;
//! - [`cases`]: the glue-level conformance cases, each a function over a [`Subject`] (the
//!   Model Exchange ones for every FMU that declares it, and directional derivatives as each
//!   interface element declares them);
//! - [`probes`]: the handle probes, which a runner runs in child processes;
//! - [`fmi3`]: the FMI 3.0 master over each FMU's FMI 3.0 archive, which
//!   `tests/every_fmu_fmi3.rs` runs the suite's FMI 3.0 cases with.
//!
//! `tests/every_fmu.rs` runs every case and probe on every FMU [`fmu_discovery::discover`]
//! finds, so an FMU added to the workspace gets the suite with no new test file.

#[macro_use]
pub mod functions;
pub mod cases;
pub mod exchange;
pub mod fmi3;
pub mod master;
pub mod packed;
pub mod probes;
pub mod subject;

/// The master's logger and what it recorded (the crate `fmi2-recorder`).
pub use fmi2_recorder as recorder;
pub use functions::Functions;
pub use master::{Fmu, ERROR, OK, RESOURCES};
pub use recorder::Message;
pub use subject::{every_fmu, Subject};

//! The project's one reader of FMI 2.0 and FMI 3.0 `modelDescription.xml` files.
//!
//! - [`description`]: what a description says ([`ModelDescription`], its variables, units and
//!   model structure);
//! - [`reader`]: parses a description into it (quick-xml) for the packer, the generated
//!   documentation and the demo;
//! - [`guid`]: the content GUID, a hash of the description with its guid value blanked, so the
//!   GUID changes exactly when the interface does;
//! - [`codegen`]: the Rust source each FMU's build script writes from its description: the
//!   GUID, the model identifier, the log categories, one constant per value reference and the
//!   variable table. The FMI glue names variables only through these, so an FMU's XML and its
//!   code cannot drift apart;
//! - [`fmi3`]: the FMI 3.0 description generated from the FMI 2.0 one (Float64, Int32 and
//!   Boolean variables, runs of `name[k]` as one array variable, `time`, the model structure
//!   by value reference) and the check of one against the other;
//! - [`build_script`]: the build script every FMU crate runs, the same one call
//!   ([`write_model_description`]) over the two above, which also refuses a description whose
//!   `<CoSimulation modelIdentifier>` is not the `[package.metadata.fmu] model-identifier` of
//!   the crate's own `Cargo.toml`.

pub mod build_script;
pub mod codegen;
pub mod description;
pub mod fmi3;
pub mod guid;
pub mod reader;

pub use build_script::{
    check_model_identifier, generate_checked, manifest_model_identifier, write_model_description,
};
pub use codegen::{check_for_export, generate};
pub use description::{
    DefaultExperiment, DescriptionError, ModelDescription, UnitDefinition, Unknown, Variable,
};
pub use fmi3::{check_fmi3, fmi3_model_description, generate_fmi3};
pub use guid::{blank_guid, content_guid};

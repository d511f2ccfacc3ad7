//! The whole build script of an FMU crate: its `modelDescription.xml` checked and turned into
//! `$OUT_DIR/model_description.rs` (see [`crate::codegen`]), which the crate includes.

use std::path::PathBuf;

/// The description's file name, beside the crate's Cargo.toml.
pub const DESCRIPTION: &str = "modelDescription.xml";

/// Runs the build script of the FMU crate whose build.rs calls it: reads
/// `modelDescription.xml`, refuses a description the glue cannot serve (and a guid that is
/// not the content's hash, naming the value to write), checks the Co-Simulation model
/// identifier against `model_identifier` when one is given, and writes
/// `$OUT_DIR/model_description.rs`.
///
/// # Panics
/// With the reason, which is how a build script fails the build.
pub fn write_model_description(model_identifier: Option<&str>) {
    println!("cargo:rerun-if-changed={DESCRIPTION}");
    println!("cargo:rerun-if-changed=build.rs");
    let xml = std::fs::read_to_string(DESCRIPTION)
        .unwrap_or_else(|e| panic!("cannot read {DESCRIPTION}: {e}"));
    let md = crate::check_for_export(&xml).unwrap_or_else(|e| panic!("{DESCRIPTION}: {e}"));
    if let Some(expected) = model_identifier {
        assert_eq!(
            md.cs_model_identifier.as_deref(),
            Some(expected),
            "{DESCRIPTION}: this crate is packed as the FMU {expected}"
        );
    }
    let source = crate::generate(&md, DESCRIPTION).unwrap_or_else(|e| panic!("{DESCRIPTION}: {e}"));
    let out =
        PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("model_description.rs");
    std::fs::write(&out, source).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}

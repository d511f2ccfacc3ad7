//! Turns `modelDescription.xml`, the one description of the plant FMU's interface, into
//! `$OUT_DIR/model_description.rs` (the GUID, the value-reference constants and the variable
//! table) through the project's one description reader, `crates/description`. The glue and
//! the plant name variables only through these, and `cargo fmu` names the packed binary after
//! the generated `MODEL_IDENTIFIER`, so the XML and the code cannot drift apart.
//!
//! The build fails with the reason when the description is one the glue cannot serve, and,
//! when the guid is not the hash of the content, with the value to write there.

use std::path::PathBuf;

const DESCRIPTION: &str = "modelDescription.xml";

fn main() {
    println!("cargo:rerun-if-changed={DESCRIPTION}");
    println!("cargo:rerun-if-changed=build.rs");
    let xml = std::fs::read_to_string(DESCRIPTION)
        .unwrap_or_else(|e| panic!("cannot read {DESCRIPTION}: {e}"));
    let md =
        fmi2_description::check_for_export(&xml).unwrap_or_else(|e| panic!("{DESCRIPTION}: {e}"));
    let source = fmi2_description::generate(&md, DESCRIPTION)
        .unwrap_or_else(|e| panic!("{DESCRIPTION}: {e}"));
    let out =
        PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("model_description.rs");
    std::fs::write(&out, source).expect("write generated table");
}

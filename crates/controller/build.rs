//! Turns `modelDescription.xml`, the one description of the FlexibleLinkController FMU's interface, into
//! `$OUT_DIR/model_description.rs` (the GUID, the value-reference constants and the variable
//! table) through the project's one description reader, `crates/description`. The FMI layer
//! names variables only through these, so the XML and the code cannot drift apart.
//!
//! The build fails with the reason when the description is one the glue cannot serve, and,
//! when the guid is not the hash of the content, with the value to write there.

use std::path::PathBuf;

const DESCRIPTION: &str = "modelDescription.xml";
const MODEL_IDENTIFIER: &str = "FlexibleLinkController";

fn main() {
    println!("cargo:rerun-if-changed={DESCRIPTION}");
    println!("cargo:rerun-if-changed=build.rs");
    let xml = std::fs::read_to_string(DESCRIPTION)
        .unwrap_or_else(|e| panic!("cannot read {DESCRIPTION}: {e}"));
    let md =
        fmi2_description::check_for_export(&xml).unwrap_or_else(|e| panic!("{DESCRIPTION}: {e}"));
    assert_eq!(
        md.cs_model_identifier.as_deref(),
        Some(MODEL_IDENTIFIER),
        "{DESCRIPTION}: the library is built as lib{MODEL_IDENTIFIER}"
    );
    let source = fmi2_description::generate(&md, DESCRIPTION)
        .unwrap_or_else(|e| panic!("{DESCRIPTION}: {e}"));
    let out =
        PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("model_description.rs");
    std::fs::write(&out, source).expect("write generated table");
}

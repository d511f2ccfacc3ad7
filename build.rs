//! Turns `modelDescription.xml`, the one description of the plant FMU's interface, into
//! `$OUT_DIR/model_description.rs` (the GUID, the value-reference constants and the variable
//! table) through the project's one description reader, `crates/fmi2-description`. The code names
//! variables only through these, so the XML and the code cannot drift apart; the build fails
//! with the reason when the description is one the glue cannot serve, and, when the guid is
//! not the hash of the content, with the value to write there.

fn main() {
    fmi2_description::write_model_description(None);
}

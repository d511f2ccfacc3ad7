//! Turns `modelDescription.xml`, the one description of this FMU's interface, into
//! `$OUT_DIR/model_description.rs` (the GUID, the value-reference constants, the variable
//! table and the `DESCRIPTION` the glue takes) through the project's one description reader,
//! `crates/fmi2-description`. The build fails with the reason when the description is one the
//! glue cannot serve, when the guid is not the hash of the content (naming the value to write)
//! and when its model identifier is not `[package.metadata.fmu] model-identifier` of
//! Cargo.toml. Every FMU crate's build script is this same call.

fn main() {
    fmi2_description::write_model_description();
}

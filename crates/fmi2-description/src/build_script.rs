//! The whole build script of an FMU crate: its `modelDescription.xml` checked against the
//! crate's manifest and turned into `$OUT_DIR/model_description.rs` (see [`crate::codegen`]),
//! which the crate includes.

use std::path::{Path, PathBuf};

/// The description's file name, beside the crate's Cargo.toml.
pub const DESCRIPTION: &str = "modelDescription.xml";

/// The model identifier an FMU package's manifest declares:
///
/// ```toml
/// [package.metadata.fmu]
/// model-identifier = "FlexibleLinkController"
/// ```
///
/// # Errors
/// When the text is not TOML or the table or the key is missing or not a string, saying which.
pub fn manifest_model_identifier(manifest: &str) -> Result<String, String> {
    let doc: toml::Table = manifest
        .parse()
        .map_err(|e| format!("Cargo.toml is not TOML: {e}"))?;
    let id = doc
        .get("package")
        .and_then(|p| p.get("metadata"))
        .and_then(|m| m.get("fmu"))
        .ok_or("Cargo.toml declares no [package.metadata.fmu] (the FMU's model identifier)")?
        .get("model-identifier")
        .ok_or("Cargo.toml: [package.metadata.fmu] has no model-identifier")?;
    id.as_str()
        .map(str::to_string)
        .ok_or_else(|| format!("Cargo.toml: model-identifier = {id} is not a string"))
}

/// Checks the description's `<CoSimulation modelIdentifier>` against the manifest's, which is
/// the name `cargo fmu build` packs the crate under (and the shared library's base name).
///
/// # Errors
/// When they differ, naming both.
pub fn check_model_identifier(manifest: &str, description: Option<&str>) -> Result<(), String> {
    let declared = manifest_model_identifier(manifest)?;
    match description {
        Some(id) if id == declared => Ok(()),
        Some(id) => Err(format!(
            "{DESCRIPTION} declares <CoSimulation modelIdentifier=\"{id}\">, but Cargo.toml's \
             [package.metadata.fmu] model-identifier is \"{declared}\": the two must agree"
        )),
        None => Err(format!(
            "{DESCRIPTION} has no <CoSimulation modelIdentifier>; Cargo.toml's \
             [package.metadata.fmu] model-identifier is \"{declared}\""
        )),
    }
}

/// The generated source for the description `xml` of the package whose manifest is
/// `manifest`: refuses a description the glue cannot serve (and a guid that is not the
/// content's hash, naming the value to write) and one whose model identifier is not the
/// manifest's.
///
/// # Errors
/// The reason, prefixed with the file at fault.
pub fn generate_checked(manifest: &str, xml: &str) -> Result<String, String> {
    let md = crate::check_for_export(xml).map_err(|e| format!("{DESCRIPTION}: {e}"))?;
    check_model_identifier(manifest, md.cs_model_identifier.as_deref())?;
    crate::generate(&md, DESCRIPTION).map_err(|e| format!("{DESCRIPTION}: {e}"))
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
}

/// Runs the build script of the FMU crate whose build.rs calls it: reads the crate's
/// `modelDescription.xml` and `Cargo.toml` (from `CARGO_MANIFEST_DIR`), checks them with
/// [`generate_checked`] and writes `$OUT_DIR/model_description.rs`.
///
/// # Panics
/// With the reason, which is how a build script fails the build.
pub fn write_model_description() {
    println!("cargo:rerun-if-changed={DESCRIPTION}");
    println!("cargo:rerun-if-changed=Cargo.toml");
    println!("cargo:rerun-if-changed=build.rs");
    let dir = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("CARGO_MANIFEST_DIR"));
    let manifest = read(&dir.join("Cargo.toml"));
    let xml = read(&dir.join(DESCRIPTION));
    let source = generate_checked(&manifest, &xml).unwrap_or_else(|e| panic!("{e}"));
    let out =
        PathBuf::from(std::env::var("OUT_DIR").expect("OUT_DIR")).join("model_description.rs");
    std::fs::write(&out, source).unwrap_or_else(|e| panic!("cannot write {}: {e}", out.display()));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{blank_guid, content_guid};

    const MANIFEST: &str = r#"
[package]
name = "sample"

[package.metadata.fmu]
model-identifier = "Sample"
"#;

    /// A one-variable description with `id` as its model identifier and its guid set to the
    /// hash of its content (computed independently of the checker, by the guid module).
    fn description(id: &str) -> String {
        let xml = format!(
            r#"<fmiModelDescription fmiVersion="2.0" modelName="S" guid="{{x}}">
  <CoSimulation modelIdentifier="{id}"/>
  <ModelVariables>
    <ScalarVariable name="k" valueReference="1" description="a gain" causality="parameter"
        variability="fixed">
      <Real start="2" min="0" max="5"/>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#
        );
        rehash(&xml)
    }

    /// `xml` with its guid made the hash of its content again.
    fn rehash(xml: &str) -> String {
        let (declared, blanked) = blank_guid(xml).unwrap();
        xml.replace(
            &format!("guid=\"{declared}\""),
            &format!("guid=\"{}\"", content_guid(&blanked)),
        )
    }

    #[test]
    fn reads_the_model_identifier_of_the_manifest() {
        assert_eq!(manifest_model_identifier(MANIFEST).unwrap(), "Sample");
        let e = manifest_model_identifier("[package]\nname = \"x\"\n").unwrap_err();
        assert!(e.contains("[package.metadata.fmu]"), "{e}");
        let e = manifest_model_identifier("[package.metadata.fmu]\nmodel-identifier = 3\n")
            .unwrap_err();
        assert!(e.contains("model-identifier = 3"), "{e}");
    }

    #[test]
    fn a_description_that_agrees_with_its_manifest_is_generated() {
        let source = generate_checked(MANIFEST, &description("Sample")).unwrap();
        assert!(source.contains(r#"pub const MODEL_IDENTIFIER: &str = "Sample";"#));
        assert!(
            source.contains("min: Some(0.0), max: Some(5.0)"),
            "{source}"
        );
        assert!(source.contains("pub const DESCRIPTION: Description"));
    }

    #[test]
    fn a_model_identifier_other_than_the_manifests_is_refused_naming_both() {
        let e = generate_checked(MANIFEST, &description("Other")).unwrap_err();
        assert!(e.contains("modelIdentifier=\"Other\""), "{e}");
        assert!(e.contains("model-identifier is \"Sample\""), "{e}");
    }

    #[test]
    fn a_stale_guid_is_refused_with_the_value_to_write() {
        let fresh = description("Sample");
        let stale = fresh.replace("start=\"2\"", "start=\"3\"");
        let (_, blanked) = blank_guid(&stale).unwrap();
        let e = generate_checked(MANIFEST, &stale).unwrap_err();
        assert!(e.contains(&content_guid(&blanked)), "{e}");
        assert!(e.starts_with(DESCRIPTION), "{e}");
    }

    #[test]
    fn bounds_are_checked_against_the_start_and_each_other() {
        let outside = rehash(&description("Sample").replace("start=\"2\"", "start=\"7\""));
        let e = generate_checked(MANIFEST, &outside).unwrap_err();
        assert!(e.contains("start=7 lies outside [0, 5]"), "{e}");

        let crossed = rehash(&description("Sample").replace("min=\"0\"", "min=\"6\""));
        let e = generate_checked(MANIFEST, &crossed).unwrap_err();
        assert!(e.contains("min=6 exceeds max=5"), "{e}");
    }

    /// [`description`] with a Real state `x` of derivative `der_x`, and Model Exchange under
    /// `me_id` with `indicators` event indicators.
    fn with_model_exchange(me_id: &str, indicators: usize) -> String {
        rehash(
            &description("Sample")
                .replace(
                    "<CoSimulation",
                    &format!("<ModelExchange modelIdentifier=\"{me_id}\"/>\n  <CoSimulation"),
                )
                .replace(
                    "guid=",
                    &format!("numberOfEventIndicators=\"{indicators}\" guid="),
                )
                .replace(
                    "</ModelVariables>",
                    r#"<ScalarVariable name="x" valueReference="2" description="a state"
        causality="local" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="der_x" valueReference="3" description="its rate"
        causality="local" variability="continuous"><Real derivative="2"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Derivatives><Unknown index="3"/></Derivatives></ModelStructure>"#,
                ),
        )
    }

    #[test]
    fn model_exchange_is_generated_with_its_sizes() {
        let source = generate_checked(MANIFEST, &with_model_exchange("Sample", 2)).unwrap();
        assert!(
            source.contains("model_exchange: true, continuous_states: 1, event_indicators: 2"),
            "{source}"
        );
        let cs = generate_checked(MANIFEST, &description("Sample")).unwrap();
        assert!(
            cs.contains("model_exchange: false, continuous_states: 0, event_indicators: 0"),
            "{cs}"
        );
    }

    #[test]
    fn model_exchange_under_another_identifier_or_states_without_it_are_refused() {
        let e = generate_checked(MANIFEST, &with_model_exchange("Other", 0)).unwrap_err();
        assert!(e.contains("one binary serves both interfaces"), "{e}");
        let no_me = rehash(
            &with_model_exchange("Sample", 0)
                .replace("<ModelExchange modelIdentifier=\"Sample\"/>", ""),
        );
        let e = generate_checked(MANIFEST, &no_me).unwrap_err();
        assert!(
            e.contains("1 continuous states and 0 event indicators"),
            "{e}"
        );
        let bad_index =
            rehash(&with_model_exchange("Sample", 0).replace("index=\"3\"", "index=\"1\""));
        let e = generate_checked(MANIFEST, &bad_index).unwrap_err();
        assert!(e.contains("k is not a continuous Real"), "{e}");
    }
}

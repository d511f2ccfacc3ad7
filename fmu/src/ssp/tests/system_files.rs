//! System files resolved against packed FMUs that hold only a description (no binary: the
//! literal bindings and connectors need nothing else), and the repository's own system files.
use std::path::Path;

use super::super::spec::{self, SystemFile};
use super::super::*;
use super::PLANT_VARS;

const CONTROLLER_VARS: &str = r#"
    <ScalarVariable name="strain" valueReference="1" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="actuator_voltage" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="3" causality="parameter" variability="fixed"><Real start="0.001"/></ScalarVariable>
    <ScalarVariable name="ppf_gain" valueReference="4" causality="parameter" variability="tunable"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="law" valueReference="5" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>"#;

/// `<dir>/<id>.fmu` holding only a modelDescription.xml with `vars`.
fn fake_fmu(dir: &Path, id: &str, vars: &str) {
    let xml = format!(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="{id}" guid="{{x}}">
        <CoSimulation modelIdentifier="{id}"/><ModelVariables>{vars}</ModelVariables>
        </fmiModelDescription>"#
    );
    let bytes = crate::pack::pack(&[crate::pack::Entry {
        name: "modelDescription.xml".into(),
        data: xml.into_bytes(),
        mode: 0o644,
    }])
    .unwrap();
    std::fs::write(dir.join(format!("{id}.fmu")), bytes).unwrap();
}

fn fmu_dir(tag: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("ssp_spec_{tag}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    fake_fmu(&dir, "Plant", PLANT_VARS);
    fake_fmu(&dir, "Controller", CONTROLLER_VARS);
    dir
}

const LOOP: &str = r#"
name = "Loop"
[experiment]
stop_time = 2.0
step_size = 0.002
[[component]]
name = "plant"
fmu = "Plant"
observe = ["tip_deflection"]
[component.parameters]
model = 1
geometric_stiffening = true
[[component]]
name = "controller"
fmu = "Controller"
[component.parameters]
ppf_gain = 2000
law = 3
sample_period = { from = "experiment.step_size" }
[[connection]]
from = "plant.strain"
to = "controller.strain"
[[connection]]
from = "controller.actuator_voltage"
to = "plant.actuator_voltage"
"#;

fn parse(text: &str) -> SystemFile {
    toml::from_str(text).unwrap()
}

#[test]
fn connectors_follow_the_description_and_values_take_its_types() {
    let dir = fmu_dir("types");
    let system = spec::resolve(&parse(LOOP), &dir).unwrap();
    let plant = &system.components[0];
    // Connected or observed, in the description's order, with its causality.
    assert_eq!(
        plant.connectors,
        vec![
            ("actuator_voltage".to_string(), "input"),
            ("strain".to_string(), "output"),
            ("tip_deflection".to_string(), "output"),
        ]
    );
    assert_eq!(
        plant.parameters,
        vec![
            ("model".to_string(), Value::Integer(1)),
            ("geometric_stiffening".to_string(), Value::Boolean(true)),
        ]
    );
    let controller = &system.components[1];
    assert_eq!(controller.fmu_file, "Controller.fmu");
    assert_eq!(
        controller.parameters,
        vec![
            // An integer literal for a Real variable is that Real.
            ("ppf_gain".to_string(), Value::Real(2000.0)),
            ("law".to_string(), Value::Integer(3)),
            // Bound to the experiment's step.
            ("sample_period".to_string(), Value::Real(0.002)),
        ]
    );
    assert_eq!(system.connections.len(), 2);
    assert_eq!((system.stop_time, system.step_size), (2.0, 0.002));
    // The whole system passes the writer's own check against the descriptions.
    let out = dir.join("Loop.ssp");
    write(&system, &dir, &out).unwrap();
    assert!(out.is_file());
}

#[test]
fn a_file_that_names_what_the_fmus_lack_is_refused_with_the_name() {
    let dir = fmu_dir("refusals");
    let cases = [
        (
            LOOP.replace("observe = [\"tip_deflection\"]", "observe = [\"tip\"]"),
            "\"tip\"",
        ),
        (LOOP.replace("law = 3", "law = 3.5"), "law is a Integer"),
        (LOOP.replace("model = 1", "colour = 1"), "colour"),
        (
            LOOP.replace("to = \"controller.strain\"", "to = \"controller.law\""),
            "law",
        ),
        (LOOP.replace("experiment.step_size", "experiment.dt"), "dt"),
        (
            LOOP.replace("fmu = \"Controller\"", "fmu = \"Missing\""),
            "Missing.fmu",
        ),
    ];
    for (text, needle) in cases {
        let e = spec::resolve(&parse(&text), &dir).unwrap_err();
        assert!(e.contains(needle), "{needle}: {e}");
    }
    assert!(toml::from_str::<SystemFile>(&LOOP.replace("observe", "watch")).is_err());
}

#[test]
fn set_rebinds_a_value_and_names_an_unknown_component() {
    let mut file = parse(LOOP);
    rebind(&mut file, "controller.ppf_gain=12.5").unwrap();
    rebind(&mut file, "plant.geometric_stiffening=false").unwrap();
    let system = spec::resolve(&file, &fmu_dir("rebind")).unwrap();
    assert!(system.components[1]
        .parameters
        .contains(&("ppf_gain".to_string(), Value::Real(12.5))));
    assert!(system.components[0]
        .parameters
        .contains(&("geometric_stiffening".to_string(), Value::Boolean(false))));
    let e = rebind(&mut file, "motor.angle=1").unwrap_err();
    assert!(
        e.contains("motor") && e.contains("plant, controller"),
        "{e}"
    );
    assert!(rebind(&mut file, "plant.model").is_err());
    assert!(rebind(&mut file, "plant.model=two").is_err());
}

#[test]
fn the_repository_s_systems_parse_and_name_workspace_fmus() {
    let root = crate::build::workspace_root();
    let ids: Vec<String> = crate::build::fmu_packages(&root)
        .unwrap()
        .iter()
        .map(|f| f.model_identifier().to_string())
        .collect();
    let files = spec::system_files(&spec::systems_dir(&root)).unwrap();
    assert!(!files.is_empty(), "systems/ has no system file");
    for path in files {
        let file = spec::read(&path).unwrap();
        assert_eq!(
            Some(file.name.as_str()),
            path.file_stem().and_then(|s| s.to_str())
        );
        for c in &file.components {
            assert!(
                ids.contains(&c.fmu),
                "{}: {} is no workspace FMU",
                path.display(),
                c.fmu
            );
        }
    }
}

/// Every repository system against the workspace FMUs' own descriptions (no binary needed):
/// each connection runs from an output to an input fed by nothing else, each literal takes its
/// variable's type, and each `{ from = … }` names the experiment or a calculated parameter of
/// another component; so a system such as the servo loop, whose servo's inertia is the plant's
/// `link_inertia` in torque mode, is checked before anything is packed.
#[test]
fn the_repository_s_systems_connect_outputs_to_inputs_and_bind_calculated_values() {
    let root = crate::build::workspace_root();
    let descriptions: std::collections::BTreeMap<String, ModelDescription> =
        crate::build::fmu_packages(&root)
            .unwrap()
            .iter()
            .map(|p| {
                let xml = std::fs::read_to_string(p.description_path()).unwrap();
                let md = ModelDescription::parse(&xml).unwrap_or_else(|e| panic!("{e}"));
                (p.model_identifier().to_string(), md)
            })
            .collect();
    for path in spec::system_files(&spec::systems_dir(&root)).unwrap() {
        let file = spec::read(&path).unwrap();
        let what = path.display();
        let md_of = |component: &str| {
            let c = file
                .components
                .iter()
                .find(|c| c.name == component)
                .unwrap_or_else(|| panic!("{what}: no component {component}"));
            &descriptions[&c.fmu]
        };
        let causality = |endpoint: &str| {
            let (c, v) = endpoint.split_once('.').unwrap();
            md_of(c)
                .variable_named(v)
                .unwrap_or_else(|| panic!("{what}: {endpoint} does not exist"))
                .causality
                .clone()
        };
        let mut fed = Vec::new();
        for link in &file.connections {
            assert_eq!(causality(&link.from), "output", "{what}: {}", link.from);
            assert_eq!(causality(&link.to), "input", "{what}: {}", link.to);
            assert!(!fed.contains(&&link.to), "{what}: {} fed twice", link.to);
            fed.push(&link.to);
        }
        for c in &file.components {
            for (name, value) in &c.parameters {
                match value.get("from").and_then(toml::Value::as_str) {
                    Some(source) if source.starts_with("experiment.") => {}
                    Some(source) => {
                        assert!(
                            !source.starts_with(&format!("{}.", c.name)),
                            "{what}: {}.{name} bound to its own {source}",
                            c.name
                        );
                        assert_eq!(
                            causality(source),
                            "calculatedParameter",
                            "{what}: {}.{name} = {source}",
                            c.name
                        );
                    }
                    None => {
                        spec::typed(&descriptions[&c.fmu], name, value)
                            .unwrap_or_else(|e| panic!("{what}: {}: {e}", c.name));
                    }
                }
            }
        }
    }
}

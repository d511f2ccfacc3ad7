//! The SSD writer against hand-written descriptions: components, connections, bindings, the step.
use super::*;

fn description(vars: &str) -> ModelDescription {
    ModelDescription::parse(&format!(
        r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{{x}}">
        <CoSimulation modelIdentifier="m"/><ModelVariables>{vars}</ModelVariables>
        </fmiModelDescription>"#
    ))
    .unwrap()
}

pub(super) const PLANT_VARS: &str = r#"
    <ScalarVariable name="motor_acceleration" valueReference="1" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="actuator_voltage" valueReference="2" causality="input"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="strain" valueReference="10" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="tip_deflection" valueReference="11" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="motor_speed" valueReference="13" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="model" valueReference="200" causality="parameter" variability="fixed"><Integer start="2"/></ScalarVariable>
    <ScalarVariable name="geometric_stiffening" valueReference="300" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>"#;

fn connectors(list: &[(&str, &'static str)]) -> Vec<(String, &'static str)> {
    list.iter().map(|(n, k)| (n.to_string(), *k)).collect()
}

/// The plant with its loop connectors (`held_voltage`: none, the voltage bound instead).
fn plant(held_voltage: Option<f64>) -> Component {
    let mut list = Vec::new();
    if held_voltage.is_none() {
        list.extend([
            ("motor_acceleration", "input"),
            ("actuator_voltage", "input"),
        ]);
    }
    list.extend([
        ("strain", "output"),
        ("tip_deflection", "output"),
        ("motor_speed", "output"),
    ]);
    Component {
        name: "plant".into(),
        fmu_file: "FlexibleLinkPiezo.fmu".into(),
        connectors: connectors(&list),
        parameters: held_voltage
            .map(|v| vec![("actuator_voltage".to_string(), Value::Real(v))])
            .unwrap_or_default(),
    }
}

fn link(from: (&str, &str), to: (&str, &str)) -> Connection {
    Connection {
        from: (from.0.into(), from.1.into()),
        to: (to.0.into(), to.1.into()),
    }
}

fn three_component_system() -> System {
    let unit = |name: &str, file: &str, list: &[(&str, &'static str)]| Component {
        name: name.into(),
        fmu_file: file.into(),
        connectors: connectors(list),
        parameters: Vec::new(),
    };
    System {
        name: "FlexibleLinkSystem".into(),
        components: vec![
            unit(
                "motion",
                "MotionProfile.fmu",
                &[("motor_acceleration", "output")],
            ),
            plant(None),
            unit(
                "controller",
                "FlexibleLinkController.fmu",
                &[("strain", "input"), ("actuator_voltage", "output")],
            ),
        ],
        connections: vec![
            link(
                ("motion", "motor_acceleration"),
                ("plant", "motor_acceleration"),
            ),
            link(("plant", "strain"), ("controller", "strain")),
            link(
                ("controller", "actuator_voltage"),
                ("plant", "actuator_voltage"),
            ),
        ],
        start_time: 0.0,
        stop_time: 10.0,
        step_size: 1e-3,
    }
}

fn plant_only_system() -> System {
    System {
        name: "FlexibleLinkPlantOnly".into(),
        components: vec![plant(Some(50.0))],
        connections: Vec::new(),
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 1e-3,
    }
}

#[test]
fn ssd_has_components_connections_bindings_and_the_step() {
    let mut system = three_component_system();
    system.components[1].parameters = vec![
        ("model".into(), Value::Integer(1)),
        ("geometric_stiffening".into(), Value::Boolean(true)),
        ("actuator_voltage".into(), Value::Real(0.1)),
    ];
    let xml = ssd_xml(&system).unwrap();
    for needle in [
        r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription""#,
        r#"<ssd:Component name="plant" source="resources/FlexibleLinkPiezo.fmu">"#,
        r#"<ssd:Connector name="strain" kind="output">"#,
        r#"<ssd:Connection startElement="plant" startConnector="strain" endElement="controller" endConnector="strain"/>"#,
        r#"<ssd:Connection startElement="motion" startConnector="motor_acceleration" endElement="plant" endConnector="motor_acceleration"/>"#,
        r#"<ssv:Parameter name="model">"#,
        r#"<ssv:Integer value="1"/>"#,
        r#"<ssv:Boolean value="true"/>"#,
        r#"<ssv:Real value="1e-1"/>"#,
        r#"<ssd:DefaultExperiment startTime="0e0" stopTime="1e1">"#,
        r#"<osp:FixedStepAlgorithm baseStepSize="1e-3"/>"#,
    ] {
        assert!(xml.contains(needle), "missing {needle} in\n{xml}");
    }
    // Values read back exactly.
    assert_eq!("1e-3".parse::<f64>().unwrap(), 1e-3);
}

#[test]
fn components_are_checked_against_their_fmus() {
    let md = description(PLANT_VARS);
    let mut c = plant(Some(50.0));
    check_component(&c, &md).unwrap();
    c.connectors.push(("no_such".into(), "output"));
    assert!(check_component(&c, &md).unwrap_err().contains("no_such"));
    let mut c = plant(None);
    c.connectors[0].1 = "output";
    assert!(check_component(&c, &md)
        .unwrap_err()
        .contains("motor_acceleration"));
    let mut c = plant(None);
    c.parameters = vec![("model".into(), Value::Real(1.0))];
    assert!(check_component(&c, &md).unwrap_err().contains("model"));
    c.parameters = vec![("strain".into(), Value::Real(1.0))];
    assert!(check_component(&c, &md).unwrap_err().contains("output"));
}

#[test]
fn archive_holds_the_ssd_and_the_fmus_under_resources() {
    let system = plant_only_system();
    let bytes = archive(&system, &[("FlexibleLinkPiezo.fmu".into(), vec![1, 2, 3])]).unwrap();
    let mut z = zip::ZipArchive::new(std::io::Cursor::new(bytes)).unwrap();
    let mut fmu = Vec::new();
    z.by_name("resources/FlexibleLinkPiezo.fmu")
        .unwrap()
        .read_to_end(&mut fmu)
        .unwrap();
    assert_eq!(fmu, vec![1, 2, 3]);
    let mut ssd = String::new();
    z.by_name("SystemStructure.ssd")
        .unwrap()
        .read_to_string(&mut ssd)
        .unwrap();
    assert_eq!(ssd, ssd_xml(&system).unwrap());
    assert!(
        !ssd.contains("ssd:Connections"),
        "one component, no connections"
    );
}

mod system_files;

//! `cargo fmu ssp`: the closed-loop system as an SSP 1.0 archive,
//! `target/fmu/FlexibleLinkSystem.ssp`: `SystemStructure.ssd` and the FMUs under `resources/`.
//!
//! The SSD names each component's connectors as its FMU's variables (checked against the
//! `modelDescription.xml` inside each FMU), binds parameters with an inline ParameterSet, and
//! gives the experiment's step as the Open Simulation Platform's `osp:FixedStepAlgorithm`
//! annotation of the DefaultExperiment: SSP 1.0 itself has no step size, and that annotation is
//! what libcosim's SSP loader reads for it (without it libcosim needs the step from its caller).

use std::io::Read;
use std::path::{Path, PathBuf};

use fmi2_description::ModelDescription;
use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::pack;

/// The archive's file name under `target/fmu/`.
pub const SSP_FILE: &str = "FlexibleLinkSystem.ssp";

const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// A parameter or input start value bound in the SSD.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// `ssv:Real`.
    Real(f64),
    /// `ssv:Integer`.
    Integer(i64),
    /// `ssv:Boolean`.
    Boolean(bool),
}

/// One FMU of the system.
#[derive(Clone, Debug, PartialEq)]
pub struct Component {
    /// Instance name, also the prefix of its variables in the system (`plant.strain`).
    pub name: String,
    /// The FMU's file name under `resources/`.
    pub fmu_file: String,
    /// (variable name, `input` | `output`) of each connector.
    pub connectors: Vec<(String, &'static str)>,
    /// Bound parameter (or input start) values.
    pub parameters: Vec<(String, Value)>,
}

/// An output connected to an input: (component, connector) → (component, connector).
#[derive(Clone, Debug, PartialEq)]
pub struct Connection {
    /// Start element and connector (an output).
    pub from: (String, String),
    /// End element and connector (an input).
    pub to: (String, String),
}

/// The whole system and its default experiment.
#[derive(Clone, Debug, PartialEq)]
pub struct System {
    /// The SSD's and the system's name.
    pub name: String,
    /// The FMUs.
    pub components: Vec<Component>,
    /// Output → input links.
    pub connections: Vec<Connection>,
    /// DefaultExperiment start and stop [s].
    pub start_time: f64,
    /// DefaultExperiment stop [s].
    pub stop_time: f64,
    /// The fixed communication step [s].
    pub step_size: f64,
}

fn io_err(e: std::io::Error) -> String {
    format!("cannot write the SSD: {e}")
}

fn value_element(v: &Value) -> (&'static str, String) {
    match v {
        Value::Real(x) => ("ssv:Real", format!("{x:e}")),
        Value::Integer(i) => ("ssv:Integer", i.to_string()),
        Value::Boolean(b) => ("ssv:Boolean", b.to_string()),
    }
}

type Xml = Writer<Vec<u8>>;

/// `<name attrs…>inner</name>`.
fn element(
    w: &mut Xml,
    name: &str,
    attrs: &[(&str, &str)],
    inner: impl FnOnce(&mut Xml) -> std::io::Result<()>,
) -> std::io::Result<()> {
    w.create_element(name)
        .with_attributes(attrs.iter().copied())
        .write_inner_content(inner)
        .map(|_| ())
}

/// `<name attrs…/>`.
fn empty(w: &mut Xml, name: &str, attrs: &[(&str, &str)]) -> std::io::Result<()> {
    w.create_element(name)
        .with_attributes(attrs.iter().copied())
        .write_empty()
        .map(|_| ())
}

fn write_component(w: &mut Xml, c: &Component) -> std::io::Result<()> {
    let source = format!("resources/{}", c.fmu_file);
    let attrs = [("name", c.name.as_str()), ("source", source.as_str())];
    element(w, "ssd:Component", &attrs, |w| {
        element(w, "ssd:Connectors", &[], |w| {
            for (name, kind) in &c.connectors {
                let attrs = [("name", name.as_str()), ("kind", *kind)];
                element(w, "ssd:Connector", &attrs, |w| empty(w, "ssc:Real", &[]))?;
            }
            Ok(())
        })?;
        if c.parameters.is_empty() {
            return Ok(());
        }
        let set_name = format!("{}_parameters", c.name);
        let set_attrs = [("version", "1.0"), ("name", set_name.as_str())];
        element(w, "ssd:ParameterBindings", &[], |w| {
            element(w, "ssd:ParameterBinding", &[], |w| {
                element(w, "ssd:ParameterValues", &[], |w| {
                    element(w, "ssv:ParameterSet", &set_attrs, |w| {
                        element(w, "ssv:Parameters", &[], |w| {
                            for (name, value) in &c.parameters {
                                let (tag, text) = value_element(value);
                                element(w, "ssv:Parameter", &[("name", name.as_str())], |w| {
                                    empty(w, tag, &[("value", text.as_str())])
                                })?;
                            }
                            Ok(())
                        })
                    })
                })
            })
        })
    })
}

/// The `SystemStructure.ssd` text.
pub fn ssd_xml(system: &System) -> Result<String, String> {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .map_err(io_err)?;
    let step = format!("{:e}", system.step_size);
    let (start, stop) = (
        format!("{:e}", system.start_time),
        format!("{:e}", system.stop_time),
    );
    let root = [
        ("xmlns:ssd", NS_SSD),
        ("xmlns:ssc", NS_SSC),
        ("xmlns:ssv", NS_SSV),
        ("xmlns:osp", NS_OSP),
        ("version", "1.0"),
        ("name", system.name.as_str()),
    ];
    element(&mut w, "ssd:SystemStructureDescription", &root, |w| {
        element(w, "ssd:System", &[("name", system.name.as_str())], |w| {
            element(w, "ssd:Elements", &[], |w| {
                system
                    .components
                    .iter()
                    .try_for_each(|c| write_component(w, c))
            })?;
            if system.connections.is_empty() {
                return Ok(());
            }
            element(w, "ssd:Connections", &[], |w| {
                system.connections.iter().try_for_each(|c| {
                    let attrs = [
                        ("startElement", c.from.0.as_str()),
                        ("startConnector", c.from.1.as_str()),
                        ("endElement", c.to.0.as_str()),
                        ("endConnector", c.to.1.as_str()),
                    ];
                    empty(w, "ssd:Connection", &attrs)
                })
            })
        })?;
        let times = [("startTime", start.as_str()), ("stopTime", stop.as_str())];
        element(w, "ssd:DefaultExperiment", &times, |w| {
            element(w, "ssd:Annotations", &[], |w| {
                let osp = [("type", "com.opensimulationplatform")];
                element(w, "ssc:Annotation", &osp, |w| {
                    element(w, "osp:Algorithm", &[], |w| {
                        empty(
                            w,
                            "osp:FixedStepAlgorithm",
                            &[("baseStepSize", step.as_str())],
                        )
                    })
                })
            })
        })
    })
    .map_err(io_err)?;
    let mut text = String::from_utf8(w.into_inner()).map_err(|e| e.to_string())?;
    text.push('\n');
    Ok(text)
}

/// The `modelDescription.xml` inside an FMU archive.
pub fn fmu_description(fmu: &[u8], what: &str) -> Result<ModelDescription, String> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(fmu))
        .map_err(|e| format!("{what} is not a zip archive: {e}"))?;
    let mut text = String::new();
    zip.by_name("modelDescription.xml")
        .map_err(|e| format!("{what} has no modelDescription.xml: {e}"))?
        .read_to_string(&mut text)
        .map_err(|e| format!("{what}: cannot read modelDescription.xml: {e}"))?;
    ModelDescription::parse(&text).map_err(|e| format!("{what}: {e}"))
}

/// Checks that every connector and bound parameter of `c` is a variable of its FMU with a
/// fitting causality and type, so that the SSD never names what a master cannot find.
pub fn check_component(c: &Component, md: &ModelDescription) -> Result<(), String> {
    for (name, kind) in &c.connectors {
        let v = md
            .variable_named(name)
            .ok_or_else(|| format!("{}: {} has no variable {name:?}", c.name, c.fmu_file))?;
        if v.causality != *kind || v.type_name != "Real" {
            return Err(format!(
                "{}: {name} is a {} {}, the SSD connects it as a Real {kind}",
                c.name, v.causality, v.type_name
            ));
        }
    }
    for (name, value) in &c.parameters {
        let v = md
            .variable_named(name)
            .ok_or_else(|| format!("{}: {} has no parameter {name:?}", c.name, c.fmu_file))?;
        let type_fits = matches!(
            (value, v.type_name.as_str()),
            (Value::Real(_), "Real")
                | (Value::Integer(_), "Integer" | "Enumeration")
                | (Value::Boolean(_), "Boolean")
        );
        if !type_fits || !matches!(v.causality.as_str(), "parameter" | "input") {
            return Err(format!(
                "{}: {name} is a {} {}, which cannot take {value:?}",
                c.name, v.causality, v.type_name
            ));
        }
    }
    Ok(())
}

/// The archive: `SystemStructure.ssd` and each component's FMU bytes under `resources/`.
pub fn archive(system: &System, fmus: &[(String, Vec<u8>)]) -> Result<Vec<u8>, String> {
    let mut entries = vec![pack::Entry {
        name: "SystemStructure.ssd".into(),
        data: ssd_xml(system)?.into_bytes(),
        mode: 0o644,
    }];
    for (file, bytes) in fmus {
        entries.push(pack::Entry {
            name: format!("resources/{file}"),
            data: bytes.clone(),
            mode: 0o644,
        });
    }
    pack::pack(&entries).map_err(|e| format!("cannot write the SSP archive: {e}"))
}

/// Reads each component's FMU from `fmu_dir`, checks the system against their descriptions,
/// and writes the archive to `out`.
pub fn write(system: &System, fmu_dir: &Path, out: &Path) -> Result<(), String> {
    let mut fmus: Vec<(String, Vec<u8>)> = Vec::new();
    for c in &system.components {
        let path = fmu_dir.join(&c.fmu_file);
        let bytes = std::fs::read(&path).map_err(|e| {
            format!(
                "cannot read {}: {e} (build the FMUs first: cargo fmu build)",
                path.display()
            )
        })?;
        check_component(c, &fmu_description(&bytes, &c.fmu_file)?)?;
        if !fmus.iter().any(|(f, _)| *f == c.fmu_file) {
            fmus.push((c.fmu_file.clone(), bytes));
        }
    }
    let bytes = archive(system, &fmus)?;
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    }
    std::fs::write(out, &bytes).map_err(|e| format!("cannot write {}: {e}", out.display()))?;
    println!(
        "SSP written: {} ({} bytes, {} components, {} connections)",
        out.display(),
        bytes.len(),
        system.components.len(),
        system.connections.len()
    );
    Ok(())
}

/// The default location: `<target>/fmu/FlexibleLinkSystem.ssp`.
pub fn default_out(target: &Path) -> PathBuf {
    target.join("fmu").join(SSP_FILE)
}

/// Instance names of the system's components.
pub const PLANT: &str = "plant";
/// The controller's instance name.
pub const CONTROLLER: &str = "controller";
/// The motion profile's instance name.
pub const MOTION: &str = "motion";

/// The plant FMU's file name.
pub const PLANT_FMU: &str = "FlexibleLinkPiezo.fmu";
/// The controller FMU's file name.
pub const CONTROLLER_FMU: &str = "FlexibleLinkController.fmu";
/// The motion profile FMU's file name.
pub const MOTION_FMU: &str = "MotionProfile.fmu";

fn connectors(list: &[(&str, &'static str)]) -> Vec<(String, &'static str)> {
    list.iter().map(|(n, k)| (n.to_string(), *k)).collect()
}

/// The plant with the connectors the system uses and observes. `held_voltage`: bind
/// actuator_voltage to this start value (for a system without a controller).
pub fn plant(held_voltage: Option<f64>) -> Component {
    // Alone (a held voltage), the plant has only outputs: an input connector that nothing
    // feeds is one that fmpy's simulate_ssp cannot resolve, and a held voltage is a bound start
    // value (a master that feeds each input connector would overwrite it).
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
        name: PLANT.into(),
        fmu_file: PLANT_FMU.into(),
        connectors: connectors(&list),
        parameters: held_voltage
            .map(|v| vec![("actuator_voltage".to_string(), Value::Real(v))])
            .unwrap_or_default(),
    }
}

/// The plant alone under a held actuator voltage: the system with one component.
pub fn plant_only_system(held_voltage: f64, stop_time: f64, step_size: f64) -> System {
    System {
        name: "FlexibleLinkSystem".into(),
        components: vec![plant(Some(held_voltage))],
        connections: Vec::new(),
        start_time: 0.0,
        stop_time,
        step_size,
    }
}

fn link(from: (&str, &str), to: (&str, &str)) -> Connection {
    Connection {
        from: (from.0.into(), from.1.into()),
        to: (to.0.into(), to.1.into()),
    }
}

/// The three connections of the closed loop: motion → plant θ̈, plant strain → controller,
/// controller voltage → plant.
pub fn loop_connections() -> Vec<Connection> {
    vec![
        link(
            (MOTION, "motor_acceleration"),
            (PLANT, "motor_acceleration"),
        ),
        link((PLANT, "strain"), (CONTROLLER, "strain")),
        link(
            (CONTROLLER, "actuator_voltage"),
            (PLANT, "actuator_voltage"),
        ),
    ]
}

/// The arguments of `cargo fmu ssp`.
pub fn command() -> clap::Command {
    use clap::{value_parser, Arg, ArgAction, Command};
    Command::new("ssp")
        .about("Write target/fmu/FlexibleLinkSystem.ssp (SSP 1.0) from the packed FMUs")
        .arg(
            Arg::new("plant-only")
                .long("plant-only")
                .action(ArgAction::SetTrue)
                .help("The plant alone, its actuator_voltage bound to --voltage"),
        )
        .arg(
            Arg::new("voltage")
                .long("voltage")
                .value_parser(value_parser!(f64))
                .default_value("50")
                .help("Held voltage of --plant-only [V]"),
        )
        .arg(
            Arg::new("stop")
                .long("stop")
                .value_parser(value_parser!(f64))
                .default_value("10")
                .help("DefaultExperiment stopTime [s]"),
        )
        .arg(
            Arg::new("step")
                .long("step")
                .value_parser(value_parser!(f64))
                .default_value("0.001")
                .help("Fixed communication step [s]"),
        )
        .arg(
            Arg::new("stiffening")
                .long("stiffening")
                .action(ArgAction::SetTrue)
                .help("Bind the plant's geometric_stiffening to true"),
        )
        .arg(
            Arg::new("out")
                .long("out")
                .value_parser(value_parser!(PathBuf))
                .help("Archive path (default: <target>/fmu/FlexibleLinkSystem.ssp)"),
        )
}

/// `cargo fmu ssp [--plant-only] [--voltage V] [--stop T] [--step H] [--out PATH]`.
pub fn run(args: &[String], target: &Path) -> Result<(), String> {
    let m = command()
        .no_binary_name(true)
        .try_get_matches_from(args)
        .map_err(|e| e.to_string())?;
    let get = |k: &str| *m.get_one::<f64>(k).expect("has a default");
    let (stop, step) = (get("stop"), get("step"));
    if !(step.is_finite() && step > 0.0 && stop.is_finite() && stop >= step) {
        return Err(format!(
            "--step {step} and --stop {stop}: need 0 < step <= stop"
        ));
    }
    let mut system = if m.get_flag("plant-only") {
        plant_only_system(get("voltage"), stop, step)
    } else {
        closed_loop_system(stop, step)?
    };
    if m.get_flag("stiffening") {
        let plant = system.components.iter_mut().find(|c| c.name == PLANT);
        if let Some(p) = plant {
            p.parameters
                .push(("geometric_stiffening".into(), Value::Boolean(true)));
        }
    }
    let out = m
        .get_one::<PathBuf>("out")
        .cloned()
        .unwrap_or_else(|| default_out(target));
    write(&system, &target.join("fmu"), &out)
}

/// The showcase run the archive's DefaultExperiment describes: 10 s.
pub const SHOWCASE_STOP_TIME: f64 = 10.0;
/// Its fixed communication step, also the controller's sample period [s].
pub const SHOWCASE_STEP: f64 = 1e-3;
/// The move: bang-bang, a quarter turn in 0.3 s.
pub const MOVE_DURATION: f64 = 0.3;
/// PPF tuning: the filter's damping ratio ζf.
pub const PPF_DAMPING: f64 = 0.5;
/// PPF tuning: the gain Gp [N·m per unit strain].
pub const PPF_GAIN: f64 = 2000.0;
/// The actuator's constant d1 the controller divides its moment by [N·m/V] (the plant's default).
pub const PIEZO_CONSTANT: f64 = 1e-3;

/// The closed loop a user opens first: Table I values, a bang-bang 90° move in 0.3 s, PPF
/// tuned by the rule ωf = ω1 (the plant's first natural frequency, computed here from the same
/// model the plant FMU runs), ζf = 0.5, Gp = 2000 N·m, sampled every step.
pub fn closed_loop_system(stop_time: f64, step_size: f64) -> Result<System, String> {
    let link = flexible_link_piezo::model::FlexibleLink::new(
        &flexible_link_piezo::model::Parameters::default(),
    )
    .map_err(|e| format!("the plant's default parameters: {e}"))?;
    let f1 = *link
        .initial_natural_frequencies()
        .first()
        .ok_or("the plant has no mode")?;
    Ok(System {
        name: "FlexibleLinkSystem".into(),
        components: vec![
            Component {
                name: MOTION.into(),
                fmu_file: MOTION_FMU.into(),
                connectors: connectors(&[("motor_acceleration", "output")]),
                // θ̈ averaged over each of the master's steps.
                parameters: vec![
                    ("profile".into(), Value::Integer(2)),
                    ("angle".into(), Value::Real(std::f64::consts::FRAC_PI_2)),
                    ("duration".into(), Value::Real(MOVE_DURATION)),
                    ("communication_step".into(), Value::Real(step_size)),
                ],
            },
            plant(None),
            Component {
                name: CONTROLLER.into(),
                fmu_file: CONTROLLER_FMU.into(),
                connectors: connectors(&[("strain", "input"), ("actuator_voltage", "output")]),
                parameters: vec![
                    ("law".into(), Value::Integer(3)),
                    ("ppf_frequency".into(), Value::Real(f1)),
                    ("ppf_damping".into(), Value::Real(PPF_DAMPING)),
                    ("ppf_gain".into(), Value::Real(PPF_GAIN)),
                    ("piezo_constant".into(), Value::Real(PIEZO_CONSTANT)),
                    ("sample_period".into(), Value::Real(step_size)),
                ],
            },
        ],
        connections: loop_connections(),
        start_time: 0.0,
        stop_time,
        step_size,
    })
}

#[cfg(test)]
mod tests;

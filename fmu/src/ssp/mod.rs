//! `cargo fmu ssp`: a system of packed FMUs as an SSP 1.0 archive, `target/fmu/<name>.ssp`:
//! `SystemStructure.ssd` and the FMUs under `resources/`. The systems are data, one file each
//! in `systems/` ([`spec`]); `cargo fmu build` writes every one of them.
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

pub mod spec;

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

/// Where `cargo fmu` writes the system `name`: `<target>/fmu/<name>.ssp`.
pub fn default_out(target: &Path, name: &str) -> PathBuf {
    target.join("fmu").join(format!("{name}.ssp"))
}

/// Writes every system of `systems/` over the FMUs packed in `fmu_dir`, each as
/// `<fmu_dir>/<name>.ssp`; returns the archives' paths.
pub fn write_all(root: &Path, fmu_dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut written = Vec::new();
    for path in spec::system_files(&spec::systems_dir(root))? {
        let file = spec::read(&path)?;
        let system = spec::resolve(&file, fmu_dir)?;
        let out = fmu_dir.join(format!("{}.ssp", system.name));
        write(&system, fmu_dir, &out)?;
        written.push(out);
    }
    Ok(written)
}

/// `cargo fmu ssp`'s arguments.
#[derive(clap::Args, Debug)]
pub struct SspArgs {
    /// The system: a file stem of systems/ or a path to a system file.
    #[arg(long, default_value = SSP_SYSTEM)]
    pub system: String,
    /// Rebind a value: COMPONENT.VARIABLE=VALUE (true, false or a number); repeatable.
    #[arg(long = "set", value_name = "COMPONENT.VARIABLE=VALUE")]
    pub set: Vec<String>,
    /// DefaultExperiment stopTime [s] (default: the system file's).
    #[arg(long)]
    pub stop: Option<f64>,
    /// Fixed communication step [s] (default: the system file's).
    #[arg(long)]
    pub step: Option<f64>,
    /// Archive path (default: <target>/fmu/<system name>.ssp).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// The system `cargo fmu ssp` writes when none is named.
pub const SSP_SYSTEM: &str = "FlexibleLinkSystem";

/// Applies `--set COMPONENT.VARIABLE=VALUE` to a system file.
pub fn rebind(file: &mut spec::SystemFile, assignment: &str) -> Result<(), String> {
    let (path, text) = assignment
        .split_once('=')
        .ok_or_else(|| format!("--set {assignment:?}: expected COMPONENT.VARIABLE=VALUE"))?;
    let (component, variable) = path
        .split_once('.')
        .ok_or_else(|| format!("--set {assignment:?}: {path:?} is not COMPONENT.VARIABLE"))?;
    let names: Vec<&str> = file.components.iter().map(|c| c.name.as_str()).collect();
    let names = names.join(", ");
    let c = file
        .components
        .iter_mut()
        .find(|c| c.name == component)
        .ok_or_else(|| {
            format!("--set {assignment:?}: no component {component:?} (the system has {names})")
        })?;
    let value = spec::parse_literal(text).map_err(|e| format!("--set {assignment:?}: {e}"))?;
    c.parameters.insert(variable.to_string(), value);
    Ok(())
}

/// `cargo fmu ssp`: one system file, with its bindings and experiment overridden as asked,
/// written over the FMUs packed in `<target>/fmu/`.
pub fn run(args: &SspArgs, root: &Path, target: &Path) -> Result<(), String> {
    let path = spec::find_system(&spec::systems_dir(root), &args.system)?;
    let mut file = spec::read(&path)?;
    for assignment in &args.set {
        rebind(&mut file, assignment)?;
    }
    if let Some(stop) = args.stop {
        file.experiment.stop_time = stop;
    }
    if let Some(step) = args.step {
        file.experiment.step_size = step;
    }
    let (stop, step) = (file.experiment.stop_time, file.experiment.step_size);
    if !(step.is_finite() && step > 0.0 && stop.is_finite() && stop >= step) {
        return Err(format!(
            "--step {step} and --stop {stop}: need 0 < step <= stop"
        ));
    }
    let fmu_dir = target.join("fmu");
    let system = spec::resolve(&file, &fmu_dir)?;
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| default_out(target, &system.name));
    write(&system, &fmu_dir, &out)
}

#[cfg(test)]
mod tests;

//! The systems `cargo fmu` writes, read from `systems/<name>.toml` (one file a system, found by
//! listing the folder): components by FMU model identifier, their parameter bindings, the
//! outputs they show, the connections and the default experiment. The packager knows no
//! system and no FMU of its own; each file is resolved against the packed FMUs' descriptions.
//!
//! ```toml
//! name = "FlexibleLinkSystem"
//! [experiment]
//! stop_time = 10.0
//! step_size = 0.001
//! [[component]]
//! name = "controller"
//! fmu = "FlexibleLinkController"      # the FMU's model identifier
//! observe = []                        # outputs to expose besides the connected ones
//! [component.parameters]
//! ppf_gain = 2000.0                   # typed by the variable's declared type
//! sample_period = { from = "experiment.step_size" }
//! ppf_frequency = { from = "plant.natural_frequency[1]" }
//! [[connection]]
//! from = "plant.strain"
//! to = "controller.strain"
//! ```
//!
//! A `{ from = "component.variable" }` binding is read from that component's FMU, instantiated
//! with that component's own literal bindings and initialised, as a master would read it; so
//! a figure such as the plant's first natural frequency is computed by the plant itself, never
//! typed into the file.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use fmi2_description::ModelDescription;
use serde::Deserialize;

use super::{fmu_description, Component, Connection, System, Value};
use fmi2_importer as importer;

/// A system file as written.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SystemFile {
    /// The SSD's and the system's name; also the archive's base name.
    pub name: String,
    /// The default experiment.
    pub experiment: Experiment,
    /// The FMUs, in the SSD's order.
    #[serde(rename = "component")]
    pub components: Vec<ComponentFile>,
    /// Output → input links.
    #[serde(rename = "connection", default)]
    pub connections: Vec<ConnectionFile>,
}

/// `[experiment]`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Experiment {
    /// Start time [s] (default 0).
    #[serde(default)]
    pub start_time: f64,
    /// Stop time [s].
    pub stop_time: f64,
    /// The fixed communication step [s].
    pub step_size: f64,
}

/// One `[[component]]`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentFile {
    /// Instance name, the prefix of its variables in the system (`plant.strain`).
    pub name: String,
    /// The model identifier of its FMU (`<identifier>.fmu` in the FMU folder).
    pub fmu: String,
    /// Outputs that become connectors although nothing is connected to them.
    #[serde(default)]
    pub observe: Vec<String>,
    /// Bindings, in the file's order.
    #[serde(default)]
    pub parameters: toml::Table,
}

/// One `[[connection]]`: `component.variable` to `component.variable`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionFile {
    /// The output.
    pub from: String,
    /// The input it feeds.
    pub to: String,
}

/// The folder of system files: `systems/` at the workspace root.
pub fn systems_dir(root: &Path) -> PathBuf {
    root.join("systems")
}

/// Every system file in `dir`, by file name.
pub fn system_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    files.sort();
    Ok(files)
}

/// The system file named `name` (a file stem in `dir`) or the path `name` itself.
pub fn find_system(dir: &Path, name: &str) -> Result<PathBuf, String> {
    let as_path = PathBuf::from(name);
    if as_path.is_file() {
        return Ok(as_path);
    }
    let in_dir = dir.join(format!("{name}.toml"));
    if in_dir.is_file() {
        return Ok(in_dir);
    }
    let known: Vec<String> = system_files(dir)?
        .iter()
        .filter_map(|p| p.file_stem().map(|s| s.to_string_lossy().into_owned()))
        .collect();
    Err(format!(
        "no system {name:?}: neither a file nor one of {} in {}",
        known.join(", "),
        dir.display()
    ))
}

/// Reads and parses a system file.
pub fn read(path: &Path) -> Result<SystemFile, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// `component.variable` split at its first dot.
fn split(path: &str) -> Result<(&str, &str), String> {
    match path.split_once('.') {
        Some((c, v)) if !c.is_empty() && !v.is_empty() => Ok((c, v)),
        _ => Err(format!("{path:?} is not component.variable")),
    }
}

/// A TOML literal as the value of the variable `name` of `md`, typed by its declaration.
pub fn typed(md: &ModelDescription, name: &str, value: &toml::Value) -> Result<Value, String> {
    let v = md
        .variable_named(name)
        .ok_or_else(|| format!("the FMU has no variable {name:?}"))?;
    match (v.type_name.as_str(), value) {
        ("Real", toml::Value::Float(x)) => Ok(Value::Real(*x)),
        ("Real", toml::Value::Integer(i)) => Ok(Value::Real(*i as f64)),
        ("Integer" | "Enumeration", toml::Value::Integer(i)) => Ok(Value::Integer(*i)),
        ("Boolean", toml::Value::Boolean(b)) => Ok(Value::Boolean(*b)),
        (ty, other) => Err(format!("{name} is a {ty}, which cannot take {other}")),
    }
}

/// A command-line value (`true`, `false` or a number) as a TOML literal.
pub fn parse_literal(text: &str) -> Result<toml::Value, String> {
    match text.trim() {
        "true" => Ok(toml::Value::Boolean(true)),
        "false" => Ok(toml::Value::Boolean(false)),
        t => t
            .parse::<i64>()
            .map(toml::Value::Integer)
            .or_else(|_| t.parse::<f64>().map(toml::Value::Float))
            .map_err(|_| format!("{text:?} is neither true, false nor a number")),
    }
}

/// What the resolution needs of each packed FMU: its path and description.
pub struct Packed {
    /// `<dir>/<identifier>.fmu`.
    pub path: PathBuf,
    /// Its `modelDescription.xml`.
    pub description: ModelDescription,
}

fn packed(fmu_dir: &Path, id: &str) -> Result<Packed, String> {
    let path = fmu_dir.join(format!("{id}.fmu"));
    let bytes = std::fs::read(&path).map_err(|e| {
        format!(
            "cannot read {}: {e} (build the FMUs first: cargo fmu build)",
            path.display()
        )
    })?;
    let description = fmu_description(&bytes, &path.display().to_string())?;
    Ok(Packed { path, description })
}

/// The value of a `{ from = … }` binding.
fn bound_from(
    file: &SystemFile,
    fmus: &BTreeMap<String, Packed>,
    experiment: &Experiment,
    source: &str,
) -> Result<f64, String> {
    let (component, variable) = split(source)?;
    if component == "experiment" {
        return match variable {
            "step_size" => Ok(experiment.step_size),
            "stop_time" => Ok(experiment.stop_time),
            "start_time" => Ok(experiment.start_time),
            v => Err(format!("experiment has no {v:?}")),
        };
    }
    let c = file
        .components
        .iter()
        .find(|c| c.name == component)
        .ok_or_else(|| format!("{source:?}: no component {component:?}"))?;
    let packed = &fmus[&c.fmu];
    let mut literal = Vec::new();
    for (name, value) in &c.parameters {
        if !value.is_table() {
            literal.push((
                name.as_str(),
                importer_value(typed(&packed.description, name, value)?),
            ));
        }
    }
    let fmu = importer::Fmu::open(&packed.path)?;
    let mut inst = fmu.start(&format!("ssp_{component}"), &literal, experiment.stop_time)?;
    inst.real(variable).map_err(|e| format!("{source}: {e}"))
}

fn importer_value(v: Value) -> importer::Value {
    match v {
        Value::Real(x) => importer::Value::Real(x),
        // Bindings outside i32 are refused by the FMU's own range check with a message.
        Value::Integer(i) => importer::Value::Integer(i32::try_from(i).unwrap_or(i32::MAX)),
        Value::Boolean(b) => importer::Value::Boolean(b),
    }
}

/// The system of `file` over the FMUs packed in `fmu_dir`: bindings typed and resolved,
/// connectors those connected or observed (in each FMU's variable order, causality from its
/// description), each checked to exist.
pub fn resolve(file: &SystemFile, fmu_dir: &Path) -> Result<System, String> {
    let e = file.experiment;
    if !(e.step_size.is_finite() && e.step_size > 0.0 && e.stop_time >= e.start_time) {
        return Err(format!(
            "{}: experiment: need step_size > 0 and stop_time >= start_time",
            file.name
        ));
    }
    let mut fmus = BTreeMap::new();
    for c in &file.components {
        if !fmus.contains_key(&c.fmu) {
            fmus.insert(c.fmu.clone(), packed(fmu_dir, &c.fmu)?);
        }
    }
    let mut connections = Vec::new();
    let mut connected: Vec<(String, String)> = Vec::new();
    for link in &file.connections {
        let (fc, fv) = split(&link.from)?;
        let (tc, tv) = split(&link.to)?;
        connected.push((fc.into(), fv.into()));
        connected.push((tc.into(), tv.into()));
        connections.push(Connection {
            from: (fc.into(), fv.into()),
            to: (tc.into(), tv.into()),
        });
    }
    let mut components = Vec::new();
    for c in &file.components {
        let md = &fmus[&c.fmu].description;
        let wanted = |name: &str| {
            c.observe.iter().any(|o| o == name)
                || connected.iter().any(|(k, v)| *k == c.name && v == name)
        };
        let connectors = md
            .variables
            .iter()
            .filter(|v| wanted(&v.name))
            .map(|v| match v.causality.as_str() {
                "input" => Ok((v.name.clone(), "input")),
                "output" => Ok((v.name.clone(), "output")),
                other => Err(format!(
                    "{}.{}: a connector must be an input or an output, not {other}",
                    c.name, v.name
                )),
            })
            .collect::<Result<Vec<_>, String>>()?;
        for name in c.observe.iter().chain(
            connected
                .iter()
                .filter(|(k, _)| *k == c.name)
                .map(|(_, v)| v),
        ) {
            if !connectors.iter().any(|(n, _)| n == name) {
                return Err(format!(
                    "{}: {}.fmu has no variable {name:?}",
                    c.name, c.fmu
                ));
            }
        }
        let mut parameters = Vec::new();
        for (name, value) in &c.parameters {
            let bound = match value.get("from").and_then(toml::Value::as_str) {
                Some(source) => Value::Real(bound_from(file, &fmus, &e, source)?),
                None if value.is_table() => {
                    return Err(format!(
                        "{}.{name}: a table binding needs from = \"…\"",
                        c.name
                    ))
                }
                None => typed(md, name, value).map_err(|m| format!("{}: {m}", c.name))?,
            };
            parameters.push((name.clone(), bound));
        }
        components.push(Component {
            name: c.name.clone(),
            fmu_file: format!("{}.fmu", c.fmu),
            connectors,
            parameters,
        });
    }
    Ok(System {
        name: file.name.clone(),
        components,
        connections,
        start_time: e.start_time,
        stop_time: e.stop_time,
        step_size: e.step_size,
    })
}

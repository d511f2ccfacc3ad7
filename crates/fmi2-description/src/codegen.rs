//! The Rust source an FMU's build script generates from its `modelDescription.xml`.
//!
//! [`check_for_export`] refuses a description the FMI glue cannot serve (with the reason), and
//! [`generate`] writes, for `include!` in the FMU's crate:
//! `GUID`, `MODEL_IDENTIFIER`, `LOG_CATEGORIES`, a module `vr` with one constant per variable
//! (`natural_frequency[3]` → `vr::NATURAL_FREQUENCY_3`), `VARIABLES`, one `Variable` per
//! ScalarVariable in document order with its type, causality, variability, start value and
//! Real or Integer min/max, and `DESCRIPTION`, all of it in the one value the glue's `Model`
//! takes (`const DESCRIPTION: Description = description::DESCRIPTION;`). The generated code
//! names the types `Description`, `Variable`, `Type`, `Causality`, `Variability` and `Start`
//! unqualified: the including module brings them into scope (the FMI glue's variable types).

use std::collections::HashSet;
use std::fmt::Write as _;

use crate::description::{ModelDescription, Variable};
use crate::guid::{blank_guid, content_guid};

/// Parses `xml` and checks what the FMI glue relies on: FMI 2.0, Co-Simulation (and Model
/// Exchange under the same model identifier, if declared, with its continuous states and event
/// indicators; neither without it), the guid
/// equal to the content hash, unique value references and names, a description on every
/// variable, only Real, Integer and Boolean variables with parseable start values and bounds,
/// and every start value within its variable's bounds.
/// The error says what to change (for a stale guid, the right value).
pub fn check_for_export(xml: &str) -> Result<ModelDescription, String> {
    let (declared, blanked) = blank_guid(xml).ok_or("the description has no guid attribute")?;
    let guid = content_guid(&blanked);
    if declared != guid {
        return Err(format!(
            "guid=\"{declared}\" is not the hash of the description's content; set \
             guid=\"{guid}\" (it must change whenever the description does)"
        ));
    }
    let md = ModelDescription::parse(xml).map_err(|e| e.to_string())?;
    if md.fmi_version != "2.0" {
        return Err(format!("fmiVersion is {:?}, not 2.0", md.fmi_version));
    }
    if md.cs_model_identifier.is_none() {
        return Err("the description must declare <CoSimulation modelIdentifier=…>".into());
    }
    if md.has_model_exchange && md.me_model_identifier != md.cs_model_identifier {
        // One binary serves both interfaces, so both must name it.
        return Err(format!(
            "<ModelExchange modelIdentifier={:?}> must equal <CoSimulation modelIdentifier={:?}>: \
             one binary serves both interfaces",
            md.me_model_identifier.as_deref().unwrap_or_default(),
            md.cs_model_identifier.as_deref().unwrap_or_default()
        ));
    }
    let (states, indicators) = model_exchange_sizes(&md)?;
    if !md.has_model_exchange && (states > 0 || indicators > 0) {
        return Err(format!(
            "{states} continuous states and {indicators} event indicators are declared, but \
             no <ModelExchange>: a Co-Simulation-only FMU of the glue declares neither"
        ));
    }
    let mut vrs = HashSet::new();
    let mut names = HashSet::new();
    for v in &md.variables {
        // Value references are unique over all types, so a VR alone names a variable in logs.
        if !vrs.insert(v.value_reference) {
            return Err(format!(
                "value reference {} is used twice",
                v.value_reference
            ));
        }
        if !names.insert(v.name.as_str()) {
            return Err(format!("variable {} is declared twice", v.name));
        }
        if v.description.is_empty() {
            return Err(format!("variable {} has no description", v.name));
        }
        start(v)?;
        let (min, max) = bounds(v)?;
        if let (Some(lo), Some(hi)) = (min, max) {
            if lo > hi {
                return Err(format!("variable {}: min={lo} exceeds max={hi}", v.name));
            }
        }
        if let Some(x) = start_number(v)? {
            if min.is_some_and(|lo| x < lo) || max.is_some_and(|hi| x > hi) {
                return Err(format!(
                    "variable {}: start={x} lies outside [{}, {}]",
                    v.name,
                    min.map_or("-inf".into(), |m| m.to_string()),
                    max.map_or("inf".into(), |m| m.to_string())
                ));
            }
        }
    }
    Ok(md)
}

/// The number of continuous states (the `<Derivatives>` of the model structure, each the
/// index of a continuous Real variable) and of event indicators (`numberOfEventIndicators`,
/// 0 when absent).
pub fn model_exchange_sizes(md: &ModelDescription) -> Result<(usize, usize), String> {
    for index in &md.derivatives {
        let i: usize = index
            .trim()
            .parse()
            .map_err(|e| format!("<Derivatives><Unknown index=\"{index}\">: {e}"))?;
        let v = i
            .checked_sub(1)
            .and_then(|k| md.variables.get(k))
            .ok_or_else(|| {
                format!(
                    "<Derivatives><Unknown index=\"{i}\">: there are {} variables",
                    md.variables.len()
                )
            })?;
        if v.type_name != "Real" || v.variability != "continuous" {
            return Err(format!(
                "<Derivatives><Unknown index=\"{i}\">: {} is not a continuous Real",
                v.name
            ));
        }
    }
    let indicators = match md.number_of_event_indicators.as_deref() {
        None => 0,
        Some(n) => n
            .trim()
            .parse()
            .map_err(|e| format!("numberOfEventIndicators=\"{n}\": {e}"))?,
    };
    Ok((md.derivatives.len(), indicators))
}

/// `natural_frequency[3]` → `NATURAL_FREQUENCY_3`.
pub fn constant_name(name: &str) -> String {
    name.chars()
        .filter(|c| *c != ']')
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_uppercase()
            } else {
                '_'
            }
        })
        .collect()
}

fn parse<T: std::str::FromStr>(v: &Variable, what: &str, text: &str) -> Result<T, String>
where
    T::Err: std::fmt::Display,
{
    text.trim()
        .parse()
        .map_err(|e| format!("variable {}: {what}=\"{text}\": {e}", v.name))
}

/// The `start` of a variable as a Rust expression of the glue's `Start` type.
fn start(v: &Variable) -> Result<String, String> {
    let Some(text) = v.start.as_deref() else {
        return Ok("Start::None".into());
    };
    Ok(match v.type_name.as_str() {
        // `{:?}` keeps every digit of the f64 and always writes a decimal point.
        "Real" => format!("Start::Real({:?})", parse::<f64>(v, "start", text)?),
        "Integer" => format!("Start::Integer({})", parse::<i32>(v, "start", text)?),
        "Boolean" => match text.trim() {
            "true" | "1" => "Start::Boolean(true)".into(),
            "false" | "0" => "Start::Boolean(false)".into(),
            _ => {
                return Err(format!(
                    "variable {}: start=\"{text}\" is not a boolean",
                    v.name
                ))
            }
        },
        other => {
            return Err(format!(
                "variable {}: type {other}: the FMI glue has only Real, Integer and Boolean \
                 variables",
                v.name
            ))
        }
    })
}

/// A Real's or an Integer's start value as a number, for the check against its bounds.
fn start_number(v: &Variable) -> Result<Option<f64>, String> {
    let Some(text) = v.start.as_deref() else {
        return Ok(None);
    };
    Ok(match v.type_name.as_str() {
        "Real" => Some(parse::<f64>(v, "start", text)?),
        "Integer" => Some(f64::from(parse::<i32>(v, "start", text)?)),
        _ => None,
    })
}

/// A Real's or an Integer's declared bounds, which the glue enforces when it is set. An
/// Integer's are read as i32 (so `min="1.5"` is refused) and carried as f64, exact.
fn bounds(v: &Variable) -> Result<(Option<f64>, Option<f64>), String> {
    let read = |what: &str, text: &Option<String>| -> Result<Option<f64>, String> {
        let Some(t) = text.as_deref() else {
            return Ok(None);
        };
        let x = match v.type_name.as_str() {
            "Real" => parse::<f64>(v, what, t)?,
            "Integer" => f64::from(parse::<i32>(v, what, t)?),
            _ => return Ok(None),
        };
        // Written into the generated source, where `inf` and `NaN` are no literals.
        if !x.is_finite() {
            return Err(format!(
                "variable {}: {what}=\"{t}\" is not a finite number",
                v.name
            ));
        }
        Ok(Some(x))
    };
    Ok((read("min", &v.min)?, read("max", &v.max)?))
}

fn causality(c: &str) -> Result<&'static str, String> {
    Ok(match c {
        "parameter" => "Parameter",
        "calculatedParameter" => "CalculatedParameter",
        "input" => "Input",
        "output" => "Output",
        "local" => "Local",
        "independent" => "Independent",
        other => return Err(format!("unknown causality {other:?}")),
    })
}

fn variability(v: &str) -> Result<&'static str, String> {
    Ok(match v {
        "constant" => "Constant",
        "fixed" => "Fixed",
        "tunable" => "Tunable",
        "discrete" => "Discrete",
        "continuous" => "Continuous",
        other => return Err(format!("unknown variability {other:?}")),
    })
}

/// The generated source for a description that passed [`check_for_export`]; `source` names
/// the file in the header comment.
pub fn generate(md: &ModelDescription, source: &str) -> Result<String, String> {
    let mut s = String::new();
    let id = md.cs_model_identifier.as_deref().unwrap_or_default();
    let categories: Vec<String> = md
        .log_categories
        .iter()
        .map(|(name, _)| format!("{name:?}"))
        .collect();
    writeln!(s, "// Generated by build.rs from {source}; do not edit.").unwrap();
    writeln!(s, "/// The GUID of {source}, a hash of its content.").unwrap();
    writeln!(s, "pub const GUID: &str = {:?};", md.guid).unwrap();
    writeln!(s, "/// The Co-Simulation model identifier of {source}.").unwrap();
    writeln!(s, "pub const MODEL_IDENTIFIER: &str = {id:?};").unwrap();
    writeln!(s, "/// The LogCategories of the description, in its order.").unwrap();
    writeln!(
        s,
        "pub const LOG_CATEGORIES: &[&str] = &[{}];",
        categories.join(", ")
    )
    .unwrap();
    writeln!(
        s,
        "/// One constant per value reference, named after the variable."
    )
    .unwrap();
    writeln!(s, "pub mod vr {{").unwrap();
    for v in &md.variables {
        writeln!(
            s,
            "    /// `{}`: {}",
            v.name,
            v.description.replace('\n', " ")
        )
        .unwrap();
        writeln!(
            s,
            "    pub const {}: u32 = {};",
            constant_name(&v.name),
            v.value_reference
        )
        .unwrap();
    }
    writeln!(s, "}}").unwrap();
    writeln!(
        s,
        "/// Every ScalarVariable, in the description's order (index = position + 1)."
    )
    .unwrap();
    writeln!(s, "pub const VARIABLES: &[Variable] = &[").unwrap();
    for v in &md.variables {
        let (min, max) = bounds(v)?;
        writeln!(
            s,
            "    Variable {{ name: {:?}, vr: {}, ty: Type::{}, causality: Causality::{}, \
             variability: Variability::{}, start: {}, min: {min:?}, max: {max:?} }},",
            v.name,
            v.value_reference,
            v.type_name,
            causality(&v.causality)?,
            variability(&v.variability)?,
            start(v)?,
        )
        .unwrap();
    }
    writeln!(s, "];").unwrap();
    writeln!(
        s,
        "/// All of the above that the FMI glue takes, as `Model::DESCRIPTION`."
    )
    .unwrap();
    let (states, indicators) = model_exchange_sizes(md)?;
    let plan = crate::fmi3::plan(md);
    let arrays: Vec<String> = plan
        .arrays
        .iter()
        .map(|a| format!("({}, {})", a.vr, a.len))
        .collect();
    writeln!(
        s,
        "pub const DESCRIPTION: Description = Description {{ guid: GUID, model_identifier: \
         MODEL_IDENTIFIER, variables: VARIABLES, log_categories: LOG_CATEGORIES, \
         model_exchange: {}, continuous_states: {states}, event_indicators: {indicators}, \
         fmi3_time: {}, fmi3_arrays: &[{}] }};",
        md.has_model_exchange,
        plan.time_vr,
        arrays.join(", ")
    )
    .unwrap();
    Ok(s)
}

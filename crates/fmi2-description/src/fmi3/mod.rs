//! The FMI 3.0 `modelDescription.xml` of an FMU, generated from its one FMI 2.0 description
//! (there is no second hand-kept copy), and the check that an FMI 3.0 description says what
//! the FMI 2.0 one says.
//!
//! The mapping, variable by variable:
//!
//! - `Real` → `Float64` (unit, min, max, start and `derivative` carried; the derivative's state
//!   named by its value reference instead of its index), `Integer` → `Int32` (min, max, start:
//!   the glue's Integer parameters, the choices such as `model` or `law` included, stay 32-bit
//!   integers with their declared range, so one value means the same in both versions),
//!   `Boolean` → `Boolean`. The glue has no other types.
//! - A run of variables `base[1]`, `base[2]`, … `base[n]` (n ≥ 2) in document order, with
//!   consecutive value references, the same type, causality, variability, initial, unit and
//!   bounds, no start value, no part in the continuous states (neither a state nor a
//!   derivative), and descriptions that differ only in the index, becomes ONE array variable
//!   `base` with `<Dimension start="n"/>` whose value reference is the first element's
//!   (`natural_frequency[1..5]` → `natural_frequency`, vr 20, 5 elements). Its element k is the
//!   FMI 2.0 variable of value reference vr + k − 1, and fmi3GetFloat64 of vr returns the n
//!   elements in index order ([`Plan`] carries the mapping to the glue). The other value
//!   references of the run are no variables of the FMI 3.0 description.
//! - FMI 3.0 requires exactly one independent variable: `time` (Float64, unit `s` when the
//!   description defines it), under the value reference one above the largest one used.
//! - `instantiationToken` is the FMI 2.0 guid: one binary serves both versions and checks both
//!   against the same value. The unit definitions (with their base units), the log categories
//!   (the standard's FMI 3.0 names, described in FMI 3.0 terms), the default experiment and
//!   the model structure (`<Output>`, `<ContinuousStateDerivative>`, `<InitialUnknown>`, each
//!   dependency an FMI 3.0 value reference, the elements of an array collapsed into the
//!   array) are carried.
//! - Co-Simulation only (`<ModelExchange>` is not carried): no event mode, no intermediate
//!   update, never an early return.

use std::collections::HashSet;
use std::fmt::Write as _;

use quick_xml::escape::escape;

use crate::reader::{ModelDescription, Variable};

mod check;
pub use check::check_fmi3;

/// One array variable of the FMI 3.0 description: the FMI 2.0 variables `first..first + len`
/// (document positions) with value references `vr..vr + len`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Array {
    /// The array's name (the elements' common base, `natural_frequency`).
    pub name: String,
    /// Its value reference: the first element's.
    pub vr: u32,
    /// How many elements.
    pub len: usize,
    /// The document position of the first element in the FMI 2.0 description.
    pub first: usize,
}

/// How the FMI 2.0 variables map to FMI 3.0 ones.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Plan {
    /// The value reference of `time`, the independent variable.
    pub time_vr: u32,
    /// The arrays, in document order.
    pub arrays: Vec<Array>,
}

impl Plan {
    /// The array that the FMI 2.0 variable at document position `i` is an element of.
    pub fn array_of(&self, i: usize) -> Option<&Array> {
        self.arrays
            .iter()
            .find(|a| (a.first..a.first + a.len).contains(&i))
    }
}

/// `base[k]` → `(base, k)`, for a base without brackets of its own.
pub(crate) fn element(name: &str) -> Option<(&str, usize)> {
    let open = name.find('[')?;
    let inner = name[open + 1..].strip_suffix(']')?;
    let base = &name[..open];
    let k: usize = inner.parse().ok()?;
    (!base.is_empty() && !base.contains(['(', ')']) && inner.bytes().all(|b| b.is_ascii_digit()))
        .then_some((base, k))
}

/// `text` with the whole-word number `k` replaced by `k` the letter (None if `k` does not
/// occur as a word).
fn generic(text: &str, k: usize) -> Option<String> {
    let k = k.to_string();
    let mut out = String::new();
    let mut found = false;
    let bytes = text.as_bytes();
    let mut i = 0;
    while i < text.len() {
        let word = text[i..].starts_with(&k)
            && (i == 0 || !bytes[i - 1].is_ascii_alphanumeric())
            && bytes
                .get(i + k.len())
                .is_none_or(|b| !b.is_ascii_alphanumeric() && *b != b'.');
        if word {
            out.push('k');
            i += k.len();
            found = true;
        } else {
            let c = text[i..].chars().next().expect("in bounds");
            out.push(c);
            i += c.len_utf8();
        }
    }
    found.then_some(out)
}

/// Document positions (0-based) of the variables that take part in the continuous states.
fn state_positions(md: &ModelDescription) -> HashSet<usize> {
    let mut out = HashSet::new();
    for (i, v) in md.variables.iter().enumerate() {
        if let Some(d) = v
            .derivative
            .as_deref()
            .and_then(|d| d.trim().parse::<usize>().ok())
        {
            out.insert(i);
            out.insert(d.wrapping_sub(1));
        }
    }
    for d in &md.derivatives {
        if let Ok(k) = d.trim().parse::<usize>() {
            out.insert(k.wrapping_sub(1));
        }
    }
    out
}

/// The mapping of a description that passed [`crate::check_for_export`].
pub fn plan(md: &ModelDescription) -> Plan {
    let states = state_positions(md);
    let mut arrays = Vec::new();
    let mut i = 0;
    while i < md.variables.len() {
        let first = &md.variables[i];
        let run = match element(&first.name) {
            Some((base, 1)) if !states.contains(&i) && first.start.is_none() => {
                let same = |v: &Variable| {
                    v.type_name == first.type_name
                        && v.causality == first.causality
                        && v.variability == first.variability
                        && v.initial == first.initial
                        && v.unit == first.unit
                        && v.min == first.min
                        && v.max == first.max
                        && v.start.is_none()
                        && v.derivative.is_none()
                };
                let text = generic(&first.description, 1);
                let mut n = 0;
                while let Some(v) = md.variables.get(i + n) {
                    let k = n + 1;
                    let fits = element(&v.name) == Some((base, k))
                        && v.value_reference == first.value_reference + n as u32
                        && same(v)
                        && !states.contains(&(i + n))
                        && text.is_some()
                        && generic(&v.description, k) == text;
                    if !fits {
                        break;
                    }
                    n += 1;
                }
                (n >= 2).then(|| Array {
                    name: base.to_string(),
                    vr: first.value_reference,
                    len: n,
                    first: i,
                })
            }
            _ => None,
        };
        match run {
            Some(a) => {
                i += a.len;
                arrays.push(a);
            }
            None => i += 1,
        }
    }
    let time_vr = md
        .variables
        .iter()
        .map(|v| v.value_reference)
        .max()
        .map_or(0, |m| m + 1);
    Plan { time_vr, arrays }
}

fn attr(s: &mut String, name: &str, value: &str) {
    write!(s, " {name}=\"{}\"", escape(value)).unwrap();
}

fn flag<'a>(flags: &'a [(String, String)], name: &str) -> Option<&'a str> {
    flags
        .iter()
        .find(|(k, _)| k == name)
        .map(|(_, v)| v.as_str())
}

/// The FMI 3.0 description of the category `name` of the FMI 2.0 one.
fn category_description(name: &str, fmi2: &str) -> String {
    match name {
        "logEvents" => "Mode changes, parameter changes and other notable events".into(),
        "logCalls" => "Every FMI 3.0 function call".into(),
        "logStatusWarning" => "Messages of calls that return fmi3Warning".into(),
        "logStatusDiscard" => "Messages of calls that return fmi3Discard".into(),
        "logStatusError" => "Messages of calls that return fmi3Error (always logged)".into(),
        "logStatusFatal" => "Messages of calls that return fmi3Fatal (always logged)".into(),
        _ => fmi2.replace("fmi2", "fmi3"),
    }
}

/// The FMI 3.0 type of an FMI 2.0 type element.
pub(crate) fn fmi3_type(v: &Variable) -> Result<&'static str, String> {
    Ok(match v.type_name.as_str() {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        other => {
            return Err(format!(
                "variable {}: type {other} has no FMI 3.0 counterpart in the glue",
                v.name
            ))
        }
    })
}

/// The value reference an FMI 2.0 index (1-based, as written) stands for in FMI 3.0.
fn reference(md: &ModelDescription, plan: &Plan, index: &str) -> Result<u32, String> {
    let i: usize = index
        .trim()
        .parse()
        .map_err(|e| format!("model structure index \"{index}\": {e}"))?;
    let v = i
        .checked_sub(1)
        .and_then(|k| md.variables.get(k))
        .ok_or_else(|| format!("model structure index {i}: there is no such variable"))?;
    Ok(plan.array_of(i - 1).map_or(v.value_reference, |a| a.vr))
}

/// Writes one model-structure list (dependencies mapped, an array's elements collapsed).
fn structure(
    s: &mut String,
    md: &ModelDescription,
    plan: &Plan,
    fmi2_list: &str,
    fmi3_element: &str,
) -> Result<(), String> {
    let mut written = HashSet::new();
    for u in md.structure.iter().filter(|u| u.kind == fmi2_list) {
        let vr = reference(md, plan, &u.reference)?;
        if !written.insert(vr) {
            continue; // a later element of an array already listed
        }
        s.push_str("    <");
        s.push_str(fmi3_element);
        attr(s, "valueReference", &vr.to_string());
        if let Some(deps) = &u.dependencies {
            let kinds: Vec<&str> = u
                .dependencies_kind
                .as_deref()
                .map(|k| k.split_whitespace().collect())
                .unwrap_or_default();
            let mut refs: Vec<u32> = Vec::new();
            let mut kept: Vec<&str> = Vec::new();
            for (j, d) in deps.split_whitespace().enumerate() {
                let r = reference(md, plan, d)?;
                if !refs.contains(&r) {
                    refs.push(r);
                    if let Some(k) = kinds.get(j) {
                        kept.push(k);
                    }
                }
            }
            let list: Vec<String> = refs.iter().map(u32::to_string).collect();
            attr(s, "dependencies", &list.join(" "));
            if u.dependencies_kind.is_some() {
                attr(s, "dependenciesKind", &kept.join(" "));
            }
        }
        s.push_str("/>\n");
    }
    Ok(())
}

/// Writes one FMI 2.0 variable, or the array it begins, as an FMI 3.0 variable.
fn variable(s: &mut String, md: &ModelDescription, plan: &Plan, i: usize) -> Result<(), String> {
    let v = &md.variables[i];
    let ty = fmi3_type(v)?;
    let array = plan.arrays.iter().find(|a| a.first == i);
    let name = array.map_or(v.name.as_str(), |a| a.name.as_str());
    let description = match array {
        Some(a) => format!(
            "{}[k], k = 1..{}: {}",
            a.name,
            a.len,
            generic(&v.description, 1).expect("an array's descriptions name the index")
        ),
        None => v.description.clone(),
    };
    write!(s, "    <{ty}").unwrap();
    attr(s, "name", name);
    attr(s, "valueReference", &v.value_reference.to_string());
    attr(s, "description", &description);
    attr(s, "causality", &v.causality);
    attr(s, "variability", &v.variability);
    if let Some(initial) = &v.initial {
        attr(s, "initial", initial);
    }
    if let Some(unit) = &v.unit {
        attr(s, "unit", unit);
    }
    if let Some(min) = &v.min {
        attr(s, "min", min);
    }
    if let Some(max) = &v.max {
        attr(s, "max", max);
    }
    if let Some(start) = &v.start {
        let start = match (ty, start.trim()) {
            ("Boolean", "1") => "true",
            ("Boolean", "0") => "false",
            (_, x) => x,
        };
        attr(s, "start", start);
    }
    if let Some(d) = &v.derivative {
        attr(s, "derivative", &reference(md, plan, d)?.to_string());
    }
    match array {
        Some(a) => writeln!(s, ">\n      <Dimension start=\"{}\"/>\n    </{ty}>", a.len).unwrap(),
        None => s.push_str("/>\n"),
    }
    Ok(())
}

/// The FMI 3.0 description generated from the FMI 2.0 description `md` (one that passed
/// [`crate::check_for_export`]).
///
/// # Errors
/// A variable of a type the glue has no FMI 3.0 counterpart for, or a model structure naming
/// a variable that does not exist.
pub fn generate_fmi3(md: &ModelDescription) -> Result<String, String> {
    let plan = plan(md);
    let id = md
        .cs_model_identifier
        .as_deref()
        .ok_or("the description declares no <CoSimulation>")?;
    let mut s = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(
        "<!-- Generated by the project's description crate from the FMU's FMI 2.0 \
         modelDescription.xml; do not edit. -->\n",
    );
    s.push_str("<fmiModelDescription");
    attr(&mut s, "fmiVersion", "3.0");
    attr(&mut s, "modelName", &md.model_name);
    attr(&mut s, "instantiationToken", &md.guid);
    attr(&mut s, "description", &md.description);
    if let Some(v) = &md.version {
        attr(&mut s, "version", v);
    }
    if let Some(g) = &md.generation_tool {
        attr(&mut s, "generationTool", g);
    }
    if let Some(c) = &md.variable_naming_convention {
        attr(&mut s, "variableNamingConvention", c);
    }
    s.push_str(">\n  <CoSimulation");
    attr(&mut s, "modelIdentifier", id);
    let cs = &md.cs_flags;
    for (fmi2, fmi3) in [
        ("needsExecutionTool", "needsExecutionTool"),
        (
            "canBeInstantiatedOnlyOncePerProcess",
            "canBeInstantiatedOnlyOncePerProcess",
        ),
        ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
        ("canSerializeFMUstate", "canSerializeFMUState"),
        (
            "canHandleVariableCommunicationStepSize",
            "canHandleVariableCommunicationStepSize",
        ),
        ("maxOutputDerivativeOrder", "maxOutputDerivativeOrder"),
    ] {
        if let Some(x) = flag(cs, fmi2) {
            attr(&mut s, fmi3, x);
        }
    }
    // What the FMI 3.0 layer of the glue provides, whatever the FMI 2.0 flags say.
    for (name, value) in [
        ("providesDirectionalDerivatives", "false"),
        ("providesAdjointDerivatives", "false"),
        ("providesIntermediateUpdate", "false"),
        ("mightReturnEarlyFromDoStep", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("hasEventMode", "false"),
        ("providesEvaluateDiscreteStates", "false"),
    ] {
        attr(&mut s, name, value);
    }
    s.push_str("/>\n");
    if !md.unit_definitions.is_empty() {
        s.push_str("  <UnitDefinitions>\n");
        for u in &md.unit_definitions {
            s.push_str("    <Unit");
            attr(&mut s, "name", &u.name);
            match &u.base_unit {
                Some(base) => {
                    s.push_str("><BaseUnit");
                    for (k, x) in base {
                        attr(&mut s, k, x);
                    }
                    s.push_str("/></Unit>\n");
                }
                None => s.push_str("/>\n"),
            }
        }
        s.push_str("  </UnitDefinitions>\n");
    }
    if !md.log_categories.is_empty() {
        s.push_str("  <LogCategories>\n");
        for (name, d) in &md.log_categories {
            s.push_str("    <Category");
            attr(&mut s, "name", name);
            attr(&mut s, "description", &category_description(name, d));
            s.push_str("/>\n");
        }
        s.push_str("  </LogCategories>\n");
    }
    if let Some(de) = &md.default_experiment {
        s.push_str("  <DefaultExperiment");
        for (k, x) in [
            ("startTime", &de.start_time),
            ("stopTime", &de.stop_time),
            ("tolerance", &de.tolerance),
            ("stepSize", &de.step_size),
        ] {
            if let Some(x) = x {
                attr(&mut s, k, x);
            }
        }
        s.push_str("/>\n");
    }
    s.push_str("  <ModelVariables>\n    <Float64 name=\"time\"");
    attr(&mut s, "valueReference", &plan.time_vr.to_string());
    s.push_str(
        " description=\"Simulation time\" causality=\"independent\" variability=\"continuous\"",
    );
    if md.units.iter().any(|u| u == "s") {
        s.push_str(" unit=\"s\"");
    }
    s.push_str("/>\n");
    let mut i = 0;
    while i < md.variables.len() {
        variable(&mut s, md, &plan, i)?;
        i += plan
            .arrays
            .iter()
            .find(|a| a.first == i)
            .map_or(1, |a| a.len);
    }
    s.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    structure(&mut s, md, &plan, "Outputs", "Output")?;
    structure(
        &mut s,
        md,
        &plan,
        "Derivatives",
        "ContinuousStateDerivative",
    )?;
    structure(&mut s, md, &plan, "InitialUnknowns", "InitialUnknown")?;
    s.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    Ok(s)
}

/// The FMI 3.0 description of the FMI 2.0 description text `xml`: checked as the build script
/// checks it, generated, read back and checked against it ([`check_fmi3`]).
///
/// # Errors
/// Why the FMI 2.0 description cannot be served, or how the generated one disagrees with it.
pub fn fmi3_model_description(xml: &str) -> Result<String, String> {
    let md = crate::check_for_export(xml)?;
    let fmi3 = generate_fmi3(&md)?;
    let read = ModelDescription::parse(&fmi3).map_err(|e| format!("generated FMI 3.0: {e}"))?;
    check_fmi3(&md, &read)?;
    Ok(fmi3)
}

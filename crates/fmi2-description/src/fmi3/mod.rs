//! The FMI 3.0 `modelDescription.xml` of an FMU, generated from its one FMI 2.0 description
//! (there is no second hand-kept copy), and the check that an FMI 3.0 description says what
//! the FMI 2.0 one says.
//!
//! The mapping, variable by variable:
//!
//! - `Real` → `Float64` (min, max, start and `derivative` carried; the derivative's state
//!   named by its value reference instead of its index; the unit through a `<Float64Type>` of
//!   that unit named in `declaredType`, see `fmi3/types.rs`), `Integer` → `Int32` (min, max, start:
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
//! - Co-Simulation with no event mode, no intermediate update, never an early return; Model
//!   Exchange when the FMI 2.0 description declares it (`needsCompletedIntegratorStep` the
//!   negation of FMI 2.0's `completedIntegratorStepNotNeeded`, `providesDirectionalDerivatives`
//!   FMI 2.0's `providesDirectionalDerivative`). FMI 3.0 event indicators are
//!   variables, so a description with FMI 2.0 event indicators is refused (the FMUs have none).

use std::collections::HashSet;
use std::fmt::Write as _;

use quick_xml::escape::escape;

use crate::description::{ModelDescription, Variable};

mod check;
mod plan;
mod types;
pub use check::check_fmi3;
pub(crate) use plan::element;
use plan::generic;
pub use plan::{plan, Array, Plan};

fn attr(s: &mut String, name: &str, value: &str) {
    write!(s, " {name}=\"{}\"", escape(value)).unwrap();
}

fn flag<'a>(flags: &'a [(String, String)], name: &str) -> Option<&'a str> {
    flags
        .iter()
        .find(|(k, _)| k == name)
        .map(|(_, v)| v.as_str())
}

/// The FMI 2.0 capability flags both interface elements carry, with their FMI 3.0 names.
const SHARED_FLAGS: [(&str, &str); 4] = [
    ("needsExecutionTool", "needsExecutionTool"),
    (
        "canBeInstantiatedOnlyOncePerProcess",
        "canBeInstantiatedOnlyOncePerProcess",
    ),
    ("canGetAndSetFMUstate", "canGetAndSetFMUState"),
    ("canSerializeFMUstate", "canSerializeFMUState"),
];

/// Writes each (FMI 2.0 name, FMI 3.0 name) flag the FMI 2.0 element `flags` sets, under its
/// FMI 3.0 name.
fn copy_flags(s: &mut String, flags: &[(String, String)], names: &[(&str, &str)]) {
    for (fmi2, fmi3) in names {
        if let Some(x) = flag(flags, fmi2) {
            attr(s, fmi3, x);
        }
    }
}

/// The FMI 3.0 description of the category `name` of the FMI 2.0 one.
fn category_description(name: &str, fmi2: &str) -> String {
    match name {
        "logEvents" => "Mode changes, parameter changes and other notable events".into(),
        "logCalls" => "Every FMI 3.0 function call; off until fmi3SetDebugLogging names it, names \
                       logAll or passes no categories (loggingOn alone does not enable it)"
            .into(),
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
        attr(s, "declaredType", types::type_name(unit));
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
    s.push_str(">\n");
    if md.has_model_exchange {
        let indicators = md
            .number_of_event_indicators
            .as_deref()
            .unwrap_or("0")
            .trim();
        if indicators != "0" {
            return Err(format!(
                "numberOfEventIndicators=\"{indicators}\": FMI 3.0 event indicators are \
                 variables, which the FMI 2.0 description does not name"
            ));
        }
        s.push_str("  <ModelExchange");
        attr(
            &mut s,
            "modelIdentifier",
            md.me_model_identifier.as_deref().unwrap_or(id),
        );
        let me = &md.me_flags;
        copy_flags(&mut s, me, &SHARED_FLAGS);
        let not_needed = flag(me, "completedIntegratorStepNotNeeded") == Some("true");
        attr(
            &mut s,
            "needsCompletedIntegratorStep",
            if not_needed { "false" } else { "true" },
        );
        // The glue's fmi3GetDirectionalDerivative is fmi2GetDirectionalDerivative's Jacobian:
        // provided exactly where the FMI 2.0 description says so.
        let directional = flag(me, "providesDirectionalDerivative") == Some("true");
        for (name, value) in [
            (
                "providesDirectionalDerivatives",
                if directional { "true" } else { "false" },
            ),
            ("providesAdjointDerivatives", "false"),
            ("providesEvaluateDiscreteStates", "false"),
        ] {
            attr(&mut s, name, value);
        }
        s.push_str("/>\n");
    }
    s.push_str("  <CoSimulation");
    attr(&mut s, "modelIdentifier", id);
    let cs = &md.cs_flags;
    copy_flags(&mut s, cs, &SHARED_FLAGS);
    copy_flags(
        &mut s,
        cs,
        &[
            (
                "canHandleVariableCommunicationStepSize",
                "canHandleVariableCommunicationStepSize",
            ),
            ("maxOutputDerivativeOrder", "maxOutputDerivativeOrder"),
        ],
    );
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
    let time_unit = md.units.iter().any(|u| u == "s").then_some("s");
    types::write_type_definitions(&mut s, &types::float64_units(md, time_unit));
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
    if let Some(u) = time_unit {
        attr(&mut s, "declaredType", types::type_name(u));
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

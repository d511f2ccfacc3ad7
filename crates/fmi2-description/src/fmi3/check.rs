//! The check that an FMI 3.0 description says what the FMI 2.0 one it was generated from
//! says (see [`super`] for the mapping).

use std::collections::{BTreeMap, HashSet};

use super::{element, fmi3_type};
use crate::description::{ModelDescription, Variable};

/// Checks that the FMI 3.0 description `fmi3` says what the FMI 2.0 description `fmi2` says:
/// the same instantiation token, model identifier, units and Model Exchange directional
/// derivatives; `time` its one independent
/// variable; every FMI 2.0 variable present, as itself or as element k of an array whose value
/// reference is element 1's, with the same value reference, the type's counterpart, the same
/// causality, variability, initial, unit, bounds, start and derivative state (by value
/// reference); no other variable; and one `<Output>` per output.
///
/// # Errors
/// The first disagreement, naming the variable.
pub fn check_fmi3(fmi2: &ModelDescription, fmi3: &ModelDescription) -> Result<(), String> {
    if fmi3.fmi_version != "3.0" {
        return Err(format!("fmiVersion is {:?}, not 3.0", fmi3.fmi_version));
    }
    if fmi3.guid != fmi2.guid {
        return Err(format!(
            "instantiationToken {} is not the guid {}",
            fmi3.guid, fmi2.guid
        ));
    }
    if fmi3.cs_model_identifier != fmi2.cs_model_identifier {
        return Err("the Co-Simulation model identifiers differ".into());
    }
    if fmi3.me_model_identifier != fmi2.me_model_identifier {
        return Err("the Model Exchange model identifiers differ".into());
    }
    let me_flag = |md: &ModelDescription, name: &str| {
        md.me_flags
            .iter()
            .any(|(k, v)| k == name && v.trim() == "true")
    };
    if me_flag(fmi2, "providesDirectionalDerivative")
        != me_flag(fmi3, "providesDirectionalDerivatives")
    {
        return Err("<ModelExchange>'s providesDirectionalDerivative(s) differ".into());
    }
    if fmi3.derivatives.len() != fmi2.derivatives.len() {
        return Err("the numbers of continuous states differ".into());
    }
    if fmi3.unit_definitions != fmi2.unit_definitions {
        return Err("the unit definitions differ".into());
    }
    let independent: Vec<&Variable> = fmi3
        .variables
        .iter()
        .filter(|v| v.causality == "independent")
        .collect();
    if independent.len() != 1 || independent[0].name != "time" {
        return Err("the one independent variable must be time".into());
    }
    let by_name: BTreeMap<&str, &Variable> = fmi3
        .variables
        .iter()
        .map(|v| (v.name.as_str(), v))
        .collect();
    if by_name.len() != fmi3.variables.len() {
        return Err("a variable name is used twice".into());
    }
    let vr_of_index = |d: &str| -> Option<u32> {
        let i: usize = d.trim().parse().ok()?;
        let v = fmi2.variables.get(i.checked_sub(1)?)?;
        Some(v.value_reference)
    };
    let mut seen = HashSet::from([independent[0].name.as_str()]);
    for v in &fmi2.variables {
        let (name, k) = match element(&v.name) {
            Some((base, k)) if by_name.get(base).is_some_and(|a| !a.dimensions.is_empty()) => {
                (base, k)
            }
            _ => (v.name.as_str(), 0),
        };
        let w = by_name
            .get(name)
            .ok_or_else(|| format!("{} is missing from the FMI 3.0 description", v.name))?;
        seen.insert(name);
        let expected_vr = match k {
            0 => v.value_reference,
            k => v.value_reference - (k as u32 - 1),
        };
        let fail = |what: &str| Err(format!("{}: the {what} differs in FMI 3.0", v.name));
        if w.value_reference != expected_vr {
            return fail("value reference");
        }
        if k > 0 {
            let n: usize = w.dimensions[0].parse().map_err(|_| "a bad Dimension")?;
            if k > n || w.dimensions.len() != 1 {
                return fail("array dimension");
            }
        }
        if fmi3_type(v)? != w.type_name {
            return fail("type");
        }
        if (
            &v.causality,
            &v.variability,
            &v.initial,
            &v.unit,
            &v.min,
            &v.max,
        ) != (
            &w.causality,
            &w.variability,
            &w.initial,
            &w.unit,
            &w.min,
            &w.max,
        ) {
            return fail("causality, variability, initial, unit or bounds");
        }
        let boolean = v.type_name == "Boolean";
        let start = |x: &Option<String>| match x.as_deref().map(str::trim) {
            Some("1") if boolean => Some("true".to_string()),
            Some("0") if boolean => Some("false".to_string()),
            other => other.map(str::to_string),
        };
        if start(&v.start) != start(&w.start) {
            return fail("start value");
        }
        let state = v.derivative.as_deref().and_then(vr_of_index);
        let state3 = w.derivative.as_deref().and_then(|d| d.trim().parse().ok());
        if state != state3 {
            return fail("derivative's state");
        }
    }
    if let Some(extra) = fmi3
        .variables
        .iter()
        .find(|v| !seen.contains(v.name.as_str()))
    {
        return Err(format!("{} is not in the FMI 2.0 description", extra.name));
    }
    let outputs: HashSet<&str> = fmi3
        .structure
        .iter()
        .filter(|u| u.kind == "Output")
        .map(|u| u.reference.as_str())
        .collect();
    for v in fmi3.variables.iter().filter(|v| v.causality == "output") {
        if !outputs.contains(v.value_reference.to_string().as_str()) {
            return Err(format!("output {} has no <Output>", v.name));
        }
    }
    Ok(())
}

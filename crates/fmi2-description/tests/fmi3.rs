//! The FMI 3.0 descriptions generated from the FMUs' FMI 2.0 ones, compared with them variable
//! by variable, and the check of one against the other shown to refuse a disagreement.

use std::path::{Path, PathBuf};

use fmi2_description::{check_fmi3, fmi3_model_description, ModelDescription, Variable};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Every FMU's FMI 2.0 description: the root package's and one per folder of `fmus/`.
fn descriptions() -> Vec<(PathBuf, String)> {
    let mut out = vec![workspace().join("modelDescription.xml")];
    for entry in std::fs::read_dir(workspace().join("fmus")).unwrap() {
        let xml = entry.unwrap().path().join("modelDescription.xml");
        if xml.exists() {
            out.push(xml);
        }
    }
    out.into_iter()
        .map(|p| {
            let xml = read(&p);
            (p, xml)
        })
        .collect()
}

/// The FMI 3.0 type element the FMI 3.0 standard gives each FMI 2.0 type (FMI 3.0 §2.4.7).
fn fmi3_type(fmi2: &str) -> &'static str {
    match fmi2 {
        "Real" => "Float64",
        "Integer" => "Int32",
        "Boolean" => "Boolean",
        other => panic!("no FMI 3.0 type for {other}"),
    }
}

/// Compares the two descriptions variable by variable, writing out what each FMI 2.0 variable
/// must be in FMI 3.0: an array `natural_frequency` of 5 under element 1's value reference in
/// the plant, every other variable itself.
fn compare(fmi2: &ModelDescription, fmi3: &ModelDescription, arrays: &[(&str, u32, usize)]) {
    let named = |n: &str| -> &Variable {
        fmi3.variable_named(n)
            .unwrap_or_else(|| panic!("{n} missing in FMI 3.0"))
    };
    for v in &fmi2.variables {
        let array = arrays
            .iter()
            .find(|(base, _, len)| (1..=*len).any(|k| v.name == format!("{base}[{k}]")));
        let w = match array {
            Some(&(base, vr, len)) => {
                let w = named(base);
                assert_eq!(w.value_reference, vr, "{}", v.name);
                assert_eq!(w.dimensions, vec![len.to_string()], "{}", v.name);
                assert!(
                    fmi3.variable_named(&v.name).is_none(),
                    "{} is an element, not a variable",
                    v.name
                );
                w
            }
            None => {
                let w = named(&v.name);
                assert_eq!(w.value_reference, v.value_reference, "{}", v.name);
                assert!(w.dimensions.is_empty(), "{}", v.name);
                w
            }
        };
        assert_eq!(w.type_name, fmi3_type(&v.type_name), "{}", v.name);
        assert_eq!(w.causality, v.causality, "{}", v.name);
        assert_eq!(w.variability, v.variability, "{}", v.name);
        assert_eq!(w.initial, v.initial, "{}", v.name);
        assert_eq!(w.unit, v.unit, "{}", v.name);
        assert_eq!((&w.min, &w.max), (&v.min, &v.max), "{}", v.name);
        if v.type_name != "Boolean" {
            assert_eq!(w.start, v.start, "{}", v.name);
        }
        // The derivative's state by value reference, not by index.
        let state = v.derivative.as_ref().map(|d| {
            let i: usize = d.parse().unwrap();
            fmi2.variables[i - 1].value_reference.to_string()
        });
        assert_eq!(w.derivative, state, "{}", v.name);
    }
    let elements: usize = arrays.iter().map(|a| a.2 - 1).sum();
    // time, plus every variable, minus the elements folded into arrays.
    assert_eq!(fmi3.variables.len(), fmi2.variables.len() + 1 - elements);
    let time = fmi3.variable_named("time").expect("time");
    assert_eq!(
        (time.causality.as_str(), time.type_name.as_str()),
        ("independent", "Float64")
    );
    assert!(fmi2
        .variables
        .iter()
        .all(|v| v.value_reference != time.value_reference));
    assert_eq!(fmi3.guid, fmi2.guid, "instantiationToken = guid");
    assert_eq!(fmi3.unit_definitions, fmi2.unit_definitions);
    let kinds =
        |md: &ModelDescription, k: &str| md.structure.iter().filter(|u| u.kind == k).count();
    assert_eq!(kinds(fmi3, "Output"), kinds(fmi2, "Outputs"));
    assert_eq!(
        kinds(fmi3, "ContinuousStateDerivative"),
        kinds(fmi2, "Derivatives")
    );
    assert_eq!(
        kinds(fmi3, "InitialUnknown"),
        kinds(fmi2, "InitialUnknowns") - elements
    );
}

#[test]
fn the_plants_fmi3_description_has_the_fmi2_variables_one_by_one() {
    let xml = read(&workspace().join("modelDescription.xml"));
    let fmi2 = ModelDescription::parse(&xml).unwrap();
    let fmi3 = ModelDescription::parse(&fmi3_model_description(&xml).unwrap()).unwrap();
    assert_eq!(fmi3.fmi_version, "3.0");
    compare(&fmi2, &fmi3, &[("natural_frequency", 20, 5)]);
    // The plant's Model Exchange Jacobian is served through FMI 3.0 as through FMI 2.0.
    let me = |md: &ModelDescription, k: &str| {
        md.me_flags
            .iter()
            .find(|(n, _)| n == k)
            .map(|(_, v)| v.clone())
    };
    assert_eq!(
        me(&fmi2, "providesDirectionalDerivative").as_deref(),
        Some("true")
    );
    assert_eq!(
        me(&fmi3, "providesDirectionalDerivatives").as_deref(),
        Some("true")
    );
    // The modal states stay scalars: they are the Model Exchange states.
    assert!(fmi3.variable_named("modal_displacement[1]").is_some());
    // Dependencies on natural_frequency's elements name the array once; the strain's (on the
    // inputs and the modal displacements) name the value references of the variables the
    // FMI 2.0 indices (1-based, into ModelVariables) point at.
    let strain = fmi3
        .structure
        .iter()
        .find(|u| u.kind == "Output" && u.reference == "10")
        .unwrap();
    let strain_index = fmi2
        .variables
        .iter()
        .position(|v| v.value_reference == 10)
        .map(|i| (i + 1).to_string())
        .unwrap();
    let fmi2_strain = fmi2
        .structure
        .iter()
        .find(|u| u.kind == "Outputs" && u.reference == strain_index)
        .unwrap();
    let expected: Vec<String> = fmi2_strain
        .dependencies
        .as_deref()
        .unwrap()
        .split_whitespace()
        .map(|i| {
            let i: usize = i.parse().unwrap();
            fmi2.variables[i - 1].value_reference.to_string()
        })
        .collect();
    assert!(expected.contains(&"1001".to_string()), "{expected:?}");
    assert_eq!(
        strain.dependencies.as_deref(),
        Some(expected.join(" ").as_str())
    );
    let nf: Vec<_> = fmi3
        .structure
        .iter()
        .filter(|u| u.kind == "InitialUnknown" && u.reference == "20")
        .collect();
    assert_eq!(nf.len(), 1);
}

#[test]
fn every_fmus_fmi3_description_is_generated_and_matches() {
    let all = descriptions();
    assert!(all.len() >= 4, "{all:?}");
    for (path, xml) in all {
        let fmi2 = ModelDescription::parse(&xml).unwrap();
        let fmi3 = fmi3_model_description(&xml).unwrap_or_else(|e| panic!("{path:?}: {e}"));
        let fmi3 = ModelDescription::parse(&fmi3).unwrap();
        let arrays: &[(&str, u32, usize)] = if fmi2.variable_named("natural_frequency[1]").is_some()
        {
            &[("natural_frequency", 20, 5)]
        } else {
            &[]
        };
        compare(&fmi2, &fmi3, arrays);
        let flag =
            |md: &ModelDescription, k: &str| md.me_flags.iter().any(|(n, v)| n == k && v == "true");
        assert_eq!(
            flag(&fmi3, "providesDirectionalDerivatives"),
            flag(&fmi2, "providesDirectionalDerivative"),
            "{path:?}"
        );
    }
}

#[test]
fn the_check_refuses_a_description_that_disagrees() {
    let xml = read(&workspace().join("modelDescription.xml"));
    let fmi2 = ModelDescription::parse(&xml).unwrap();
    let good = fmi3_model_description(&xml).unwrap();
    check_fmi3(&fmi2, &ModelDescription::parse(&good).unwrap()).unwrap();
    for (from, to, why) in [
        (
            r#"name="link_length" valueReference="100""#,
            r#"name="link_length" valueReference="99""#,
            "link_length",
        ),
        (
            r#"<Dimension start="5"/>"#,
            r#"<Dimension start="4"/>"#,
            "natural_frequency[5]",
        ),
        (
            r#"start="70.3e9""#,
            r#"start="70.4e9""#,
            "link_youngs_modulus",
        ),
        (r#"<Int32 name="model""#, r#"<Int64 name="model""#, "model"),
        (r#"name="time""#, r#"name="t""#, "time"),
        (
            r#"needsCompletedIntegratorStep="true" providesDirectionalDerivatives="true""#,
            r#"needsCompletedIntegratorStep="true" providesDirectionalDerivatives="false""#,
            "providesDirectionalDerivative",
        ),
        (
            r#"<Float64Type name="rad/s" unit="rad/s"/>"#,
            r#"<Float64Type name="rad/s" unit="rad/s2"/>"#,
            "unit or bounds",
        ),
        (
            r#"declaredType="m" start="0.35""#,
            r#"declaredType="V" start="0.35""#,
            "unit or bounds",
        ),
    ] {
        assert!(good.contains(from), "{from}");
        let bad = ModelDescription::parse(&good.replacen(from, to, 1)).unwrap();
        let e = check_fmi3(&fmi2, &bad).unwrap_err();
        assert!(e.contains(why), "{from} -> {to}: {e}");
    }
}

/// The attribute `name="…"` of an element's text, if written.
fn attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let at = element.find(&key)? + key.len();
    Some(&element[at..at + element[at..].find('"')?])
}

#[test]
fn units_are_given_through_one_float64_type_per_unit() {
    for (path, xml) in descriptions() {
        let fmi2 = ModelDescription::parse(&xml).unwrap();
        let text = fmi3_model_description(&xml).unwrap();
        let (head, variables) = text.split_once("<ModelVariables>").unwrap();
        // The FMI 2.0 units of the Real variables, and time's, read from the FMI 2.0 side.
        let mut units: Vec<&str> = fmi2
            .variables
            .iter()
            .filter_map(|v| v.unit.as_deref())
            .chain(["s"])
            .collect();
        units.sort_unstable();
        units.dedup();
        let types: Vec<&str> = head
            .lines()
            .filter(|l| l.trim_start().starts_with("<Float64Type "))
            .collect();
        let mut named: Vec<&str> = types
            .iter()
            .map(|t| attribute(t, "unit").unwrap())
            .collect();
        named.sort_unstable();
        assert_eq!(named, units, "{path:?}: one Float64Type per unit used");
        for t in &types {
            assert_eq!(attribute(t, "name"), attribute(t, "unit"), "{path:?}: {t}");
        }
        for line in variables
            .lines()
            .filter(|l| l.trim_start().starts_with('<'))
        {
            assert!(attribute(line, "unit").is_none(), "{path:?}: {line}");
            if let Some(ty) = attribute(line, "declaredType") {
                assert!(
                    line.trim_start().starts_with("<Float64 "),
                    "{path:?}: {line}"
                );
                let name = attribute(line, "name").unwrap();
                let fmi2_unit = fmi2
                    .variables
                    .iter()
                    .find(|v| v.name == name || v.name.starts_with(&format!("{name}[")))
                    .map_or(Some("s"), |v| v.unit.as_deref());
                assert_eq!(Some(ty), fmi2_unit, "{path:?}: {name}");
            }
        }
    }
}

//! Reading an FMI 2.0 or FMI 3.0 `modelDescription.xml` with quick-xml: the model's identity,
//! its Co-Simulation and Model Exchange flags, the default experiment, the unit definitions,
//! the log categories, every variable with its causality, variability, type, unit, start value,
//! bounds, state derivative and array dimensions, and the model structure.
//!
//! Both versions land in the same [`ModelDescription`]: an FMI 3.0 `instantiationToken` is
//! read as the guid, a `<Float64 …>` variable as one of type `Float64`, and the model
//! structure's entries keep their element name and reference as written (an FMI 2.0
//! `<Outputs><Unknown index>` is an index into the variables, an FMI 3.0
//! `<Output valueReference>` a value reference).

use quick_xml::events::{BytesStart, Event};
use quick_xml::{Reader, XmlVersion};
use std::collections::BTreeMap;

use crate::description::{
    DefaultExperiment, DescriptionError, ModelDescription, UnitDefinition, Unknown, Variable,
};

fn err<T>(msg: impl Into<String>) -> Result<T, DescriptionError> {
    Err(DescriptionError(msg.into()))
}

fn attributes(e: &BytesStart<'_>) -> Result<BTreeMap<String, String>, DescriptionError> {
    let mut map = BTreeMap::new();
    for attr in e.attributes() {
        let attr = attr.map_err(|x| DescriptionError(format!("bad attribute: {x}")))?;
        let key = attr.key.as_ref().to_string();
        let value = attr
            .normalized_value(XmlVersion::Implicit1_0)
            .map_err(|x| DescriptionError(format!("bad value of attribute {key}: {x}")))?
            .into_owned();
        map.insert(key, value);
    }
    Ok(map)
}

/// Attributes of an element, by name.
type Attrs = BTreeMap<String, String>;

/// One unknown of `<ModelStructure>` (FMI 2.0's `<Unknown index>` in a list, FMI 3.0's element
/// named by its kind with a `valueReference`): recorded in the structure, and among the
/// derivatives when it is one.
fn push_unknown(
    md: &mut ModelDescription,
    kind: &str,
    reference: String,
    attrs: &Attrs,
    derivative: bool,
) {
    if derivative {
        md.derivatives.push(reference.clone());
    }
    md.structure.push(Unknown {
        kind: kind.to_string(),
        reference,
        dependencies: attrs.get("dependencies").cloned(),
        dependencies_kind: attrs.get("dependenciesKind").cloned(),
    });
}

const TYPE_ELEMENTS: [&str; 5] = ["Real", "Integer", "Boolean", "String", "Enumeration"];

/// The FMI 3.0 variable elements (each a variable itself, directly in `<ModelVariables>`).
const FMI3_TYPES: [&str; 15] = [
    "Float32",
    "Float64",
    "Int8",
    "UInt8",
    "Int16",
    "UInt16",
    "Int32",
    "UInt32",
    "Int64",
    "UInt64",
    "Boolean",
    "String",
    "Binary",
    "Enumeration",
    "Clock",
];

/// The FMI 3.0 model structure's elements.
const FMI3_STRUCTURE: [&str; 5] = [
    "Output",
    "ContinuousStateDerivative",
    "ClockedState",
    "InitialUnknown",
    "EventIndicator",
];

impl ModelDescription {
    /// Parses the text of a model description. Checks only what this tool relies on.
    pub fn parse(xml: &str) -> Result<Self, DescriptionError> {
        let mut reader = Reader::from_str(xml);
        let mut md = ModelDescription::default();
        // Element names from the root down to the current element.
        let mut path: Vec<String> = Vec::new();
        // Unit of each SimpleType (FMI 2.0) or Float64Type (FMI 3.0), for variables that only
        // give a declaredType.
        let mut type_units: BTreeMap<String, String> = BTreeMap::new();
        let mut current_simple_type: Option<String> = None;
        let mut current_var: Option<(Attrs, Option<Attrs>)> = None;
        let mut declared_types: Vec<Option<String>> = Vec::new();
        let mut dimensions: Vec<String> = Vec::new();
        let mut saw_root = false;

        loop {
            let event = reader
                .read_event()
                .map_err(|e| DescriptionError(format!("not well-formed XML: {e}")))?;
            let (start, is_empty) = match &event {
                Event::Start(e) => (Some(e), false),
                Event::Empty(e) => (Some(e), true),
                Event::End(_) => {
                    let closed = path.pop();
                    match closed.as_deref() {
                        Some("ScalarVariable") => {
                            let (attrs, ty) = current_var.take().expect("open ScalarVariable");
                            let (v, declared) = Self::variable(attrs, ty)?;
                            md.variables.push(v);
                            declared_types.push(declared);
                        }
                        Some("SimpleType") => current_simple_type = None,
                        Some(t)
                            if path.last().map(String::as_str) == Some("ModelVariables")
                                && FMI3_TYPES.contains(&t) =>
                        {
                            let (attrs, ty) = current_var.take().expect("open FMI 3.0 variable");
                            let dims = std::mem::take(&mut dimensions);
                            let (mut v, declared) = Self::variable(attrs, ty)?;
                            v.dimensions = dims;
                            md.variables.push(v);
                            declared_types.push(declared);
                        }
                        _ => {}
                    }
                    continue;
                }
                Event::Eof => {
                    if let Some(open) = path.last() {
                        return err(format!("document ends inside <{open}>"));
                    }
                    break;
                }
                _ => continue,
            };
            let e = start.expect("start or empty element");
            let name = e.name().as_ref().to_string();
            let attrs = attributes(e)?;
            let parent = path.last().map(String::as_str);
            match (parent, name.as_str()) {
                (None, "fmiModelDescription") => {
                    saw_root = true;
                    let get = |k: &str| attrs.get(k).cloned();
                    md.fmi_version = get("fmiVersion").unwrap_or_default();
                    md.model_name = get("modelName").unwrap_or_default();
                    md.guid = get("guid")
                        .or_else(|| get("instantiationToken"))
                        .unwrap_or_default();
                    md.variable_naming_convention = get("variableNamingConvention");
                    md.description = get("description").unwrap_or_default();
                    md.version = get("version");
                    md.generation_tool = get("generationTool");
                    md.number_of_event_indicators = get("numberOfEventIndicators");
                }
                (None, other) => {
                    return err(format!(
                        "root element is <{other}>, not <fmiModelDescription>"
                    ))
                }
                (Some("fmiModelDescription"), "CoSimulation") => {
                    md.cs_model_identifier = attrs.get("modelIdentifier").cloned();
                    md.cs_flags = attrs
                        .into_iter()
                        .filter(|(k, _)| k != "modelIdentifier")
                        .collect();
                }
                (Some("fmiModelDescription"), "ModelExchange") => {
                    md.has_model_exchange = true;
                    md.me_model_identifier = attrs.get("modelIdentifier").cloned();
                    md.me_flags = attrs
                        .into_iter()
                        .filter(|(k, _)| k != "modelIdentifier")
                        .collect();
                }
                (Some(list), "Unknown")
                    if path.len() >= 2 && path[path.len() - 2] == "ModelStructure" =>
                {
                    let reference = attrs.get("index").cloned().unwrap_or_default();
                    push_unknown(&mut md, list, reference, &attrs, list == "Derivatives");
                }
                (Some("ModelStructure"), kind) if FMI3_STRUCTURE.contains(&kind) => {
                    let reference = attrs.get("valueReference").cloned().unwrap_or_default();
                    let derivative = kind == "ContinuousStateDerivative";
                    push_unknown(&mut md, kind, reference, &attrs, derivative);
                }
                (Some("ModelVariables"), t) if FMI3_TYPES.contains(&t) => {
                    let mut a = attrs.clone();
                    a.insert("#type".into(), t.to_string());
                    current_var = Some((attrs, Some(a)));
                    if is_empty {
                        let (attrs, ty) = current_var.take().expect("just set");
                        let (v, declared) = Self::variable(attrs, ty)?;
                        md.variables.push(v);
                        declared_types.push(declared);
                    }
                }
                (Some(t), "Dimension") if FMI3_TYPES.contains(&t) => match attrs.get("start") {
                    Some(n) => dimensions.push(n.clone()),
                    None => {
                        return err(
                            "a <Dimension> without start (the glue's arrays have fixed sizes)",
                        )
                    }
                },
                (Some("fmiModelDescription"), "DefaultExperiment") => {
                    let get = |k: &str| attrs.get(k).cloned();
                    md.default_experiment = Some(DefaultExperiment {
                        start_time: get("startTime"),
                        stop_time: get("stopTime"),
                        tolerance: get("tolerance"),
                        step_size: get("stepSize"),
                    });
                }
                (Some("UnitDefinitions"), "Unit") => {
                    if let Some(n) = attrs.get("name") {
                        md.units.push(n.clone());
                        md.unit_definitions.push(UnitDefinition {
                            name: n.clone(),
                            base_unit: None,
                        });
                    }
                }
                (Some("Unit"), "BaseUnit") => {
                    if let Some(u) = md.unit_definitions.last_mut() {
                        u.base_unit = Some(attrs.into_iter().collect());
                    }
                }
                (Some("LogCategories"), "Category") => {
                    let n = attrs.get("name").cloned().unwrap_or_default();
                    let d = attrs.get("description").cloned().unwrap_or_default();
                    md.log_categories.push((n, d));
                }
                (Some("TypeDefinitions"), "SimpleType") => {
                    current_simple_type = attrs.get("name").cloned();
                }
                // FMI 3.0: the type definition is the element itself (`<Float64Type name="…"
                // unit="…"/>`), named by a variable's declaredType as in FMI 2.0.
                (Some("TypeDefinitions"), t) if t.ends_with("Type") => {
                    if let (Some(n), Some(u)) = (attrs.get("name"), attrs.get("unit")) {
                        type_units.insert(n.clone(), u.clone());
                    }
                }
                (Some("SimpleType"), _) => {
                    if let (Some(t), Some(u)) = (&current_simple_type, attrs.get("unit")) {
                        type_units.insert(t.clone(), u.clone());
                    }
                }
                (Some("ModelVariables"), "ScalarVariable") => {
                    current_var = Some((attrs, None));
                    if is_empty {
                        return err(format!(
                            "ScalarVariable {:?} has no type element",
                            current_var.unwrap().0.get("name")
                        ));
                    }
                }
                (Some("ScalarVariable"), t) if TYPE_ELEMENTS.contains(&t) => {
                    let (_, ty) = current_var.as_mut().expect("inside ScalarVariable");
                    if ty.is_some() {
                        return err("a ScalarVariable has two type elements");
                    }
                    let mut a = attrs;
                    a.insert("#type".into(), t.to_string());
                    *ty = Some(a);
                }
                _ => {}
            }
            if !is_empty {
                path.push(name);
            }
        }
        if !saw_root {
            return err("no <fmiModelDescription> element");
        }
        for (v, declared) in md.variables.iter_mut().zip(declared_types) {
            if v.unit.is_none() {
                if let Some(d) = declared {
                    v.unit = type_units.get(&d).cloned();
                }
            }
        }
        Ok(md)
    }

    fn variable(
        attrs: BTreeMap<String, String>,
        ty: Option<BTreeMap<String, String>>,
    ) -> Result<(Variable, Option<String>), DescriptionError> {
        let name = match attrs.get("name") {
            Some(n) => n.clone(),
            None => return err("a ScalarVariable has no name"),
        };
        let vr = match attrs.get("valueReference").map(|s| s.trim().parse::<u32>()) {
            Some(Ok(vr)) => vr,
            _ => return err(format!("{name}: missing or bad valueReference")),
        };
        let Some(mut ty) = ty else {
            return err(format!("{name}: no type element"));
        };
        let get = |k: &str| attrs.get(k).cloned();
        Ok((
            Variable {
                name,
                value_reference: vr,
                description: get("description").unwrap_or_default(),
                causality: get("causality").unwrap_or_else(|| "local".into()),
                variability: get("variability").unwrap_or_else(|| "continuous".into()),
                initial: get("initial"),
                type_name: ty.remove("#type").unwrap_or_default(),
                unit: ty.remove("unit"),
                start: ty.remove("start"),
                min: ty.remove("min"),
                max: ty.remove("max"),
                derivative: ty.remove("derivative"),
                dimensions: Vec::new(),
            },
            ty.remove("declaredType"),
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SAMPLE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Sample" guid="{abc}"
    description="A &lt;small&gt; sample" generationTool="hand">
  <CoSimulation modelIdentifier="Sample" canHandleVariableCommunicationStepSize="true"
      canGetAndSetFMUstate="true"/>
  <UnitDefinitions><Unit name="rad"/><Unit name="V"><BaseUnit kg="1"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Angle"><Real quantity="Angle" unit="rad"/></SimpleType>
  </TypeDefinitions>
  <LogCategories><Category name="logAll" description="everything"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="theta" valueReference="3" causality="output" variability="continuous"
        description="angle">
      <Real declaredType="Angle"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="1" causality="input" description="voltage">
      <Real unit="V" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="model" valueReference="7" causality="parameter" variability="fixed">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="9">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn reads_model_exchange_event_indicators_and_derivatives() {
        let md = ModelDescription::parse(SAMPLE).unwrap();
        assert!(!md.has_model_exchange);
        assert_eq!(md.me_model_identifier, None);
        assert!(md.derivatives.is_empty());
        let me = SAMPLE
            .replace(
                "generationTool=\"hand\">",
                "generationTool=\"hand\" numberOfEventIndicators=\"2\">\n  \
                 <ModelExchange modelIdentifier=\"Sample\" \
                 providesDirectionalDerivative=\"true\"/>",
            )
            .replace(
                "</Outputs></ModelStructure>",
                "</Outputs><Derivatives><Unknown index=\"4\"/><Unknown index=\"1\" \
                 dependencies=\"\"/></Derivatives></ModelStructure>",
            );
        let md = ModelDescription::parse(&me).unwrap();
        assert!(md.has_model_exchange);
        assert_eq!(md.me_model_identifier.as_deref(), Some("Sample"));
        assert_eq!(
            md.me_flags,
            vec![("providesDirectionalDerivative".into(), "true".into())]
        );
        assert_eq!(md.number_of_event_indicators.as_deref(), Some("2"));
        assert_eq!(md.derivatives, vec!["4", "1"]);
    }

    #[test]
    fn reads_identity_flags_and_experiment() {
        let md = ModelDescription::parse(SAMPLE).unwrap();
        assert_eq!(md.fmi_version, "2.0");
        assert_eq!(md.model_name, "Sample");
        assert_eq!(md.guid, "{abc}");
        assert_eq!(md.description, "A <small> sample");
        assert_eq!(md.cs_model_identifier.as_deref(), Some("Sample"));
        assert_eq!(md.cs_flags.len(), 2);
        assert!(md
            .cs_flags
            .contains(&("canGetAndSetFMUstate".into(), "true".into())));
        assert_eq!(md.units, vec!["rad", "V"]);
        assert_eq!(
            md.log_categories,
            vec![("logAll".into(), "everything".into())]
        );
        let de = md.default_experiment.unwrap();
        assert_eq!(de.stop_time.as_deref(), Some("5"));
        assert_eq!(de.step_size.as_deref(), Some("0.001"));
    }

    #[test]
    fn reads_variables_with_defaults_and_declared_units() {
        let md = ModelDescription::parse(SAMPLE).unwrap();
        assert_eq!(md.variables.len(), 4);
        let theta = md.variable_named("theta").unwrap();
        assert_eq!(theta.value_reference, 3);
        assert_eq!(
            theta.unit.as_deref(),
            Some("rad"),
            "unit from the declared type"
        );
        let u = md.variable_named("u").unwrap();
        assert_eq!(u.variability, "continuous", "FMI default variability");
        assert_eq!(u.start.as_deref(), Some("0"));
        let model = md.variable_named("model").unwrap();
        assert_eq!(model.type_name, "Integer");
        assert_eq!(model.min.as_deref(), Some("1"));
        assert_eq!(model.max.as_deref(), Some("2"));
        let x = md.variable_named("x").unwrap();
        assert_eq!(x.causality, "local", "FMI default causality");
        assert_eq!(x.unit, None);
    }

    #[test]
    fn display_order_groups_by_causality() {
        let md = ModelDescription::parse(SAMPLE).unwrap();
        let names: Vec<&str> = md
            .variables_for_display()
            .iter()
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(names, vec!["u", "theta", "model", "x"]);
    }

    #[test]
    fn refuses_what_it_cannot_use() {
        assert!(ModelDescription::parse("<notFmi/>").is_err());
        assert!(ModelDescription::parse("<fmiModelDescription><ModelVariables>").is_err());
        let no_vr = r#"<fmiModelDescription><ModelVariables>
            <ScalarVariable name="a"><Real/></ScalarVariable></ModelVariables></fmiModelDescription>"#;
        let e = ModelDescription::parse(no_vr).unwrap_err();
        assert!(e.0.contains("valueReference"), "{e}");
        let no_type = r#"<fmiModelDescription><ModelVariables>
            <ScalarVariable name="a" valueReference="1"></ScalarVariable></ModelVariables></fmiModelDescription>"#;
        assert!(ModelDescription::parse(no_type).is_err());
    }
}

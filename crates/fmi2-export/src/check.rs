//! [`table_check`]: the one check, the same for every FMU, that a model's [field
//! table](crate::table) serves its description and that its defaults are the description's
//! start values. Each FMU crate calls it from a test, so a variable added to the XML without a
//! field, a field of the wrong kind, or a default that drifted from the XML fails that crate's
//! tests with the variable named.

use crate::model::Model;
use crate::table::{Field, FieldOf};
use crate::variables::{Causality, Start, Type, Variable};

/// The value a field holds in a fresh model, when it holds one (outputs and calculated values
/// are computed, so they have no default to compare).
#[derive(Debug, PartialEq)]
enum Held {
    Real(f64),
    Integer(i32),
    Boolean(bool),
}

/// The description's type and the causalities a field of this kind may serve.
fn serves<M: Model>(f: &FieldOf<M>) -> (Type, &'static [Causality]) {
    match f {
        Field::Real(_) => (Type::Real, &[Causality::Parameter]),
        Field::Integer(_) | Field::Choice { .. } => (Type::Integer, &[Causality::Parameter]),
        Field::Boolean(_) => (Type::Boolean, &[Causality::Parameter]),
        Field::Input { .. } => (Type::Real, &[Causality::Input]),
        Field::Output(_) => (Type::Real, &[Causality::Output]),
        Field::Calculated(_) => (
            Type::Real,
            &[
                Causality::CalculatedParameter,
                Causality::Output,
                Causality::Local,
            ],
        ),
    }
}

fn held<M: Model>(m: &mut M, f: &FieldOf<M>) -> Option<Held> {
    Some(match f {
        Field::Real(get) => Held::Real(*get(m.parameters())),
        Field::Integer(get) => Held::Integer(*get(m.parameters())),
        Field::Choice { get, .. } => Held::Integer(get(m.parameters())),
        Field::Boolean(get) => Held::Boolean(*get(m.parameters())),
        Field::Input { value, .. } => Held::Real(*value(m.inputs())),
        Field::Output(_) | Field::Calculated(_) => return None,
    })
}

fn start(v: &Variable) -> Option<Held> {
    match v.start {
        Start::None => None,
        Start::Real(x) => Some(Held::Real(x)),
        Start::Integer(x) => Some(Held::Integer(x)),
        Start::Boolean(x) => Some(Held::Boolean(x)),
    }
}

/// Checks `M`'s [`Model::FIELDS`] against its description: every variable is served by
/// exactly one field, of its type and causality; no field serves a value reference the
/// description lacks; and `M::default()` holds every parameter's and input's start value
/// (Reals compared exactly: the generated start is the XML's decimal read as an f64).
///
/// # Errors
/// Every disagreement found, one per line, each naming the variable and both sides.
pub fn table_check<M: Model>() -> Result<(), String> {
    let mut problems = Vec::new();
    let mut model = M::default();
    for v in M::VARIABLES {
        let fields: Vec<&FieldOf<M>> = M::FIELDS
            .iter()
            .filter(|(r, _)| *r == v.vr)
            .map(|(_, f)| f)
            .collect();
        let [f] = fields[..] else {
            problems.push(format!(
                "{} is served by {} fields of the table, not exactly one",
                v.describe(),
                fields.len()
            ));
            continue;
        };
        let (ty, causalities) = serves(f);
        if ty != v.ty || !causalities.contains(&v.causality) {
            problems.push(format!(
                "{} is {:?} {:?} in the description, but its field serves {ty:?} {causalities:?}",
                v.describe(),
                v.causality,
                v.ty
            ));
            continue;
        }
        match (held(&mut model, f), start(v)) {
            (Some(default), Some(start)) if default != start => problems.push(format!(
                "{}: the model's default is {default:?}, the description's start is {start:?}",
                v.describe()
            )),
            (Some(default), None) => problems.push(format!(
                "{} has no start value in the description (the model's default is {default:?})",
                v.describe()
            )),
            _ => {}
        }
    }
    for (r, _) in M::FIELDS {
        if !M::VARIABLES.iter().any(|v| v.vr == *r) {
            problems.push(format!(
                "the table has a field for vr {r}, which the description does not declare"
            ));
        }
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} ({}): the field table disagrees with modelDescription.xml:\n{}",
            M::MODEL_IDENTIFIER,
            std::any::type_name::<M>(),
            problems.join("\n")
        ))
    }
}

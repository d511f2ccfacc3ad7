//! The variable table every FMU's build script generates from its `modelDescription.xml`
//! (through `fmi2_description::generate`, which names these types unqualified), and the checks
//! the glue makes against it before a model sees a value.

use crate::outcome::{refuse, Outcome};
use crate::phase::Phase;

/// A variable's FMI type.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Type {
    /// `<Real>`.
    Real,
    /// `<Integer>`.
    Integer,
    /// `<Boolean>`.
    Boolean,
}

/// A variable's causality.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    /// Set by the master (before initialisation ends, or when tunable).
    Parameter,
    /// Computed from parameters.
    CalculatedParameter,
    /// Set by the master before each step.
    Input,
    /// Computed by the model.
    Output,
    /// Internal, visible for inspection.
    Local,
    /// The independent variable (time).
    Independent,
}

/// A variable's variability.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed once initialisation ends.
    Fixed,
    /// May be changed between steps.
    Tunable,
    /// Changes at events only.
    Discrete,
    /// Changes continuously.
    Continuous,
}

/// A variable's `start` attribute.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// No start value.
    None,
    /// A Real start value.
    Real(f64),
    /// An Integer start value.
    Integer(i32),
    /// A Boolean start value.
    Boolean(bool),
}

/// One ScalarVariable of the description.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Variable {
    /// The variable's name.
    pub name: &'static str,
    /// Its value reference.
    pub vr: u32,
    /// Its type.
    pub ty: Type,
    /// Its causality.
    pub causality: Causality,
    /// Its variability.
    pub variability: Variability,
    /// Its start value.
    pub start: Start,
    /// An Integer's declared lower bound, enforced when it is set.
    pub min: Option<i32>,
    /// An Integer's declared upper bound, enforced when it is set.
    pub max: Option<i32>,
}

impl Variable {
    /// The variable for messages: `name (vr N)`.
    pub fn describe(&self) -> String {
        format!("{} (vr {})", self.name, self.vr)
    }
}

/// The variable with value reference `vr` in `table`, if there is one.
pub fn variable(table: &'static [Variable], vr: u32) -> Option<&'static Variable> {
    table.iter().find(|v| v.vr == vr)
}

/// The variable's name for messages, or a placeholder naming the unknown VR.
pub fn describe(table: &'static [Variable], vr: u32) -> String {
    match variable(table, vr) {
        Some(v) => v.describe(),
        None => format!("vr {vr}"),
    }
}

/// The refusal of a variable that is in the description but that the model does not serve
/// (a model's fallback arm: the description and the model disagree).
pub fn unhandled<T>(v: &Variable) -> Outcome<T> {
    refuse(format!(
        "{} is in modelDescription.xml but the FMI layer does not handle it",
        v.describe()
    ))
}

/// The table entry of `vr`, refusing an unknown VR or one of another type.
pub fn lookup(table: &'static [Variable], vr: u32, ty: Type) -> Outcome<&'static Variable> {
    let Some(v) = variable(table, vr) else {
        return refuse(format!("unknown value reference {vr}"));
    };
    if v.ty != ty {
        return refuse(format!(
            "{} is of type {:?}, not {ty:?}",
            v.describe(),
            v.ty
        ));
    }
    Ok(v)
}

/// The table entry of `vr` if it may be set in `phase` (FMI 2.0 §4.2.4: parameters and inputs
/// before initialisation ends; afterwards inputs and tunable parameters only).
pub fn settable(
    table: &'static [Variable],
    phase: Phase,
    vr: u32,
    ty: Type,
) -> Outcome<&'static Variable> {
    let v = lookup(table, vr, ty)?;
    match v.causality {
        Causality::Input => Ok(v),
        Causality::Parameter => match (phase, v.variability) {
            (Phase::Instantiated | Phase::InitializationMode, _) => Ok(v),
            (_, Variability::Tunable) => Ok(v),
            _ => refuse(format!(
                "{} is a fixed parameter: it cannot be set after initialisation",
                v.describe()
            )),
        },
        c => refuse(format!("{} is {c:?} and cannot be set", v.describe())),
    }
}

/// There are no String variables: any value reference is refused, saying what it is.
pub fn no_strings(table: &'static [Variable], vrs: &[u32]) -> Outcome {
    match vrs.first() {
        None => Ok(()),
        Some(&r) => match variable(table, r) {
            Some(v) => refuse(format!("{} is not a String variable", v.describe())),
            None => refuse(format!("unknown value reference {r}")),
        },
    }
}

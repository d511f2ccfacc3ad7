//! fmi3Get… and fmi3Set…: the FMI 2.0 get/set path (the same checks against the description,
//! the same field table, a set call's values all or none) over FMI 3.0's value references,
//! which add two things to FMI 2.0's: an array variable (one value reference standing for the
//! FMI 2.0 variables `vr`, `vr + 1`, … of its elements, its values in element order) and
//! `time`, the independent variable (read-only). `nValues` must be exactly the number of values
//! the value references stand for.
//!
//! Safety contract of every function: the FMI 3.0 standard's (see [`super::functions`]).
#![allow(clippy::missing_safety_doc)]

use fmi_sys::fmi2::fmi2Component;
use fmi_sys::fmi3::{fmi3Instance, fmi3Status, fmi3ValueReference};

use super::status;
use crate::access::Scalar;
use crate::functions::{guard, slice, slice_mut, Call};
use crate::model::Model;
use crate::outcome::{refuse, Outcome};
use crate::variables::{settable, variable, Type, Variable};

/// A variable type of the FMI 3.0 layer: its C value type and its FMI 3.0 name.
pub trait Value3: Scalar {
    /// The C type of the values as the glue reads and writes them (fmi3Boolean as a byte, so
    /// that any non-zero byte a master passes reads as true, never as an invalid `bool`).
    type C3: Copy;
    /// The FMI 3.0 type name, for messages.
    const NAME: &'static str;
    /// The value of a C value.
    fn from_c3(c: Self::C3) -> Self;
    /// The C value.
    fn to_c3(self) -> Self::C3;
    /// The value of `time` (refused for every type but Float64, which alone resolves to it).
    fn time(t: f64) -> Outcome<Self>;
}

impl Value3 for f64 {
    type C3 = f64;
    const NAME: &'static str = "Float64";
    fn from_c3(c: f64) -> f64 {
        c
    }
    fn to_c3(self) -> f64 {
        self
    }
    fn time(t: f64) -> Outcome<f64> {
        Ok(t)
    }
}

impl Value3 for i32 {
    type C3 = i32;
    const NAME: &'static str = "Int32";
    fn from_c3(c: i32) -> i32 {
        c
    }
    fn to_c3(self) -> i32 {
        self
    }
    fn time(_: f64) -> Outcome<i32> {
        refuse("time is a Float64")
    }
}

impl Value3 for bool {
    type C3 = u8;
    const NAME: &'static str = "Boolean";
    fn from_c3(c: u8) -> bool {
        c != 0
    }
    fn to_c3(self) -> u8 {
        u8::from(self)
    }
    fn time(_: f64) -> Outcome<bool> {
        refuse("time is a Float64")
    }
}

/// The FMI 3.0 name of a glue type.
pub fn type_name(ty: Type) -> &'static str {
    match ty {
        Type::Real => "Float64",
        Type::Integer => "Int32",
        Type::Boolean => "Boolean",
    }
}

/// What one FMI 3.0 value reference stands for.
#[derive(Clone, Copy, Debug)]
pub enum Target {
    /// `time`.
    Time,
    /// One FMI 2.0 variable.
    Scalar(&'static Variable),
    /// An array: its elements' FMI 2.0 variables, in order.
    Array(&'static [Variable]),
}

/// The elements of the array of value reference `vr` (`len` of them) in `M`'s table.
fn elements<M: Model>(vr: u32, len: u32) -> Outcome<&'static [Variable]> {
    let table = M::VARIABLES;
    let first = table.iter().position(|v| v.vr == vr);
    match first {
        Some(i) if i + len as usize <= table.len() => Ok(&table[i..i + len as usize]),
        _ => refuse(format!(
            "the description's array of vr {vr} has no {len} elements in the variable table"
        )),
    }
}

/// What `vr` stands for in `M`'s FMI 3.0 description, checked to be of type `asked` (an FMI
/// 3.0 type name): unknown value references, the elements of an array other than its first
/// (no variables of FMI 3.0) and variables of another type are refused, naming them.
pub fn resolve<M: Model>(vr: u32, ty: Option<Type>, asked: &str) -> Outcome<Target> {
    let d = M::DESCRIPTION;
    let (target, actual) = if vr == d.fmi3_time {
        (Target::Time, "Float64")
    } else if let Some(&(first, len)) = d.fmi3_arrays.iter().find(|a| a.0 == vr) {
        let vs = elements::<M>(first, len)?;
        (Target::Array(vs), type_name(vs[0].ty))
    } else if let Some(&(first, len)) = d
        .fmi3_arrays
        .iter()
        .find(|a| (a.0..a.0 + a.1).contains(&vr))
    {
        let vs = elements::<M>(first, len)?;
        let base = vs[0].name.strip_suffix("[1]").unwrap_or(vs[0].name);
        return refuse(format!(
            "vr {vr} is no variable of the FMI 3.0 description: {} is element {} of the \
             array {base} (vr {first})",
            vs[(vr - first) as usize].name,
            vr - first + 1
        ));
    } else {
        match variable(M::VARIABLES, vr) {
            Some(v) => (Target::Scalar(v), type_name(v.ty)),
            None => return refuse(format!("unknown value reference {vr}")),
        }
    };
    if ty.is_none_or(|t| type_name(t) != actual) {
        let what = match target {
            Target::Time => format!("time (vr {vr})"),
            Target::Scalar(v) => v.describe(),
            Target::Array(vs) => format!(
                "{} (vr {vr}, an array)",
                vs[0].name.strip_suffix("[1]").unwrap_or(vs[0].name)
            ),
        };
        return refuse(format!("{what} is a {actual}, not a {asked}"));
    }
    Ok(target)
}

/// fmi3GetFloat64, fmi3GetInt32, fmi3GetBoolean.
pub unsafe fn get<M: Model, T: Value3>(
    c: fmi3Instance,
    call: Call,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *mut T::C3,
    n_values: usize,
) -> fmi3Status {
    status(guard::<M>(c as fmi2Component, call, |inst| {
        let vrs = slice(vr, nvr, "valueReferences[]")?;
        let mut got: Vec<T> = Vec::with_capacity(n_values);
        // Nothing changes the model within one call: its outputs are computed at most once.
        let mut outputs = None;
        for &r in vrs {
            let mut one = |v: &'static Variable, got: &mut Vec<T>| -> Outcome {
                let x = T::get(&mut inst.model, &inst.ctx, v, &mut outputs)?;
                T::check_get(v, x)?;
                got.push(x);
                Ok(())
            };
            match resolve::<M>(r, Some(T::TYPE), T::NAME)? {
                Target::Time => got.push(T::time(inst.ctx.time())?),
                Target::Scalar(v) => one(v, &mut got)?,
                Target::Array(vs) => {
                    for v in vs {
                        one(v, &mut got)?;
                    }
                }
            }
        }
        if got.len() != n_values {
            return refuse(format!(
                "nValues = {n_values}, but the {nvr} value references stand for {} values",
                got.len()
            ));
        }
        let values = slice_mut(value, n_values, "values[]")?;
        for (slot, x) in values.iter_mut().zip(got) {
            *slot = x.to_c3();
        }
        Ok(())
    }))
}

/// fmi3SetFloat64, fmi3SetInt32, fmi3SetBoolean: every value checked as FMI 2.0's set checks
/// it, then the model takes all of them or none.
pub unsafe fn set<M: Model, T: Value3>(
    c: fmi3Instance,
    call: Call,
    vr: *const fmi3ValueReference,
    nvr: usize,
    value: *const T::C3,
    n_values: usize,
) -> fmi3Status {
    status(guard::<M>(c as fmi2Component, call, |inst| {
        let vrs = slice(vr, nvr, "valueReferences[]")?;
        let values = slice(value, n_values, "values[]")?;
        let mut next = values.iter();
        let mut checked = Vec::with_capacity(n_values);
        let phase = inst.ctx.phase();
        for &r in vrs {
            let targets: &[Variable] = match resolve::<M>(r, Some(T::TYPE), T::NAME)? {
                Target::Time => {
                    return refuse(format!(
                        "time (vr {r}) is the independent variable: it cannot be set"
                    ))
                }
                Target::Scalar(v) => std::slice::from_ref(v),
                Target::Array(vs) => vs,
            };
            for v in targets {
                let Some(&x) = next.next() else {
                    return refuse(format!(
                        "nValues = {n_values} is fewer than the values the {nvr} value \
                         references stand for"
                    ));
                };
                let v = settable(M::VARIABLES, phase, v.vr, T::TYPE)?;
                let x = T::from_c3(x);
                T::check_set(v, x)?;
                checked.push((v, x));
            }
        }
        if checked.len() != n_values {
            return refuse(format!(
                "nValues = {n_values}, but the {nvr} value references stand for {} values",
                checked.len()
            ));
        }
        T::set(&mut inst.model, &inst.ctx, &checked)
    }))
}

/// fmi3Get… and fmi3Set… of a type the FMUs have no variable of (`asked`: Float32, Int8, …,
/// String, Binary, Clock): the first value reference refused, naming its variable's type.
pub unsafe fn other_type<M: Model>(
    c: fmi3Instance,
    call: Call,
    vr: *const fmi3ValueReference,
    nvr: usize,
    asked: &'static str,
) -> fmi3Status {
    status(guard::<M>(c as fmi2Component, call, |_| {
        let vrs = slice(vr, nvr, "valueReferences[]")?;
        match vrs.first() {
            None => Ok(()),
            Some(&r) => resolve::<M>(r, None, asked).map(|_| ()),
        }
    }))
}

//! Getting and setting variables, input derivatives and status: one generic path per kind of
//! call, over the [`Scalar`] types Real, Integer and Boolean. Every value is checked against
//! the description here (type, causality and variability, finiteness, declared min/max), then
//! read or written through the model's [field table](crate::table).
//!
//! Safety contract of every function: the FMI 2.0 standard's (see [`crate::functions`]).
#![allow(clippy::missing_safety_doc)]

use std::fmt::Display;

use fmi_sys::fmi2::*;

use crate::functions::{guard, out, slice, slice_mut};
use crate::model::{Context, Model};
use crate::outcome::{refuse, Outcome};
use crate::phase::Function;
use crate::table;
use crate::variables::{lookup, no_strings, settable, Causality, Type, Variable};

/// A variable type of the glue: its C type, the glue's check of a value, and the table's
/// getter and setter for it.
pub trait Scalar: Copy + Display {
    /// The FMI type.
    const TYPE: Type;
    /// The C type of the values.
    type C: Copy;
    /// The value of a C value (any non-zero fmi2Boolean is true).
    fn from_c(c: Self::C) -> Self;
    /// The C value.
    fn to_c(self) -> Self::C;
    /// The glue's check of a value about to be set.
    fn check_set(v: &Variable, x: Self) -> Outcome;
    /// The glue's check of a value about to be handed out.
    fn check_get(v: &Variable, x: Self) -> Outcome {
        let _ = (v, x);
        Ok(())
    }
    /// The getter for this type, through the model's field table. `outputs` holds the
    /// model's outputs once one Real output of the call has asked for them, so that a call
    /// reading many outputs computes them once.
    fn get<M: Model>(
        m: &mut M,
        ctx: &Context,
        v: &'static Variable,
        outputs: &mut Option<M::Outputs>,
    ) -> Outcome<Self>;
    /// The setter for this type, through the model's field table (all or none).
    fn set<M: Model>(m: &mut M, ctx: &Context, values: &[(&'static Variable, Self)]) -> Outcome;
}

impl Scalar for f64 {
    const TYPE: Type = Type::Real;
    type C = fmi2Real;
    fn from_c(c: fmi2Real) -> f64 {
        c
    }
    fn to_c(self) -> fmi2Real {
        self
    }
    fn check_set(v: &Variable, x: f64) -> Outcome {
        if !x.is_finite() {
            return refuse(format!("{} = {x}: a Real must be finite", v.describe()));
        }
        v.check_bounds(x)
    }
    fn check_get(v: &Variable, x: f64) -> Outcome {
        // A backstop: models check their parameters and states so this cannot happen, but a
        // value is never handed out as NaN or infinite with fmi2OK.
        if !x.is_finite() {
            return refuse(format!("{} = {x} is not finite", v.describe()));
        }
        Ok(())
    }
    fn get<M: Model>(
        m: &mut M,
        ctx: &Context,
        v: &'static Variable,
        outputs: &mut Option<M::Outputs>,
    ) -> Outcome<f64> {
        table::get_real(m, ctx, v, outputs)
    }
    fn set<M: Model>(m: &mut M, ctx: &Context, values: &[(&'static Variable, f64)]) -> Outcome {
        table::set_reals(m, ctx, values)
    }
}

impl Scalar for i32 {
    const TYPE: Type = Type::Integer;
    type C = fmi2Integer;
    fn from_c(c: fmi2Integer) -> i32 {
        c
    }
    fn to_c(self) -> fmi2Integer {
        self
    }
    fn check_set(v: &Variable, x: i32) -> Outcome {
        // Every i32 is exact in an f64, so the comparison is the Integer one.
        v.check_bounds(f64::from(x))
    }
    fn get<M: Model>(
        m: &mut M,
        ctx: &Context,
        v: &'static Variable,
        _: &mut Option<M::Outputs>,
    ) -> Outcome<i32> {
        table::get_integer(m, ctx, v)
    }
    fn set<M: Model>(m: &mut M, ctx: &Context, values: &[(&'static Variable, i32)]) -> Outcome {
        table::set_integers(m, ctx, values)
    }
}

impl Scalar for bool {
    const TYPE: Type = Type::Boolean;
    type C = fmi2Boolean;
    fn from_c(c: fmi2Boolean) -> bool {
        // C truth: any non-zero fmi2Boolean is true.
        c != 0
    }
    fn to_c(self) -> fmi2Boolean {
        self as fmi2Boolean
    }
    fn check_set(_: &Variable, _: bool) -> Outcome {
        Ok(())
    }
    fn get<M: Model>(
        m: &mut M,
        ctx: &Context,
        v: &'static Variable,
        _: &mut Option<M::Outputs>,
    ) -> Outcome<bool> {
        table::get_boolean(m, ctx, v)
    }
    fn set<M: Model>(m: &mut M, ctx: &Context, values: &[(&'static Variable, bool)]) -> Outcome {
        table::set_booleans(m, ctx, values)
    }
}

/// fmi2GetReal, fmi2GetInteger, fmi2GetBoolean.
pub unsafe fn get<M: Model, T: Scalar>(
    c: fmi2Component,
    func: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T::C,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let vrs = slice(vr, nvr, "vr[]")?;
        let values = slice_mut(value, nvr, "value[]")?;
        // Nothing changes the model within one call: its outputs are computed at most once.
        let mut outputs = None;
        for (slot, &r) in values.iter_mut().zip(vrs) {
            let v = lookup(M::VARIABLES, r, T::TYPE)?;
            let x = T::get(&mut inst.model, &inst.ctx, v, &mut outputs)?;
            T::check_get(v, x)?;
            *slot = x.to_c();
        }
        Ok(())
    })
}

/// fmi2SetReal, fmi2SetInteger, fmi2SetBoolean: all values are checked, then the model takes
/// all of them or none.
pub unsafe fn set<M: Model, T: Scalar>(
    c: fmi2Component,
    func: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T::C,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let vrs = slice(vr, nvr, "vr[]")?;
        let values = slice(value, nvr, "value[]")?;
        let mut checked = Vec::with_capacity(nvr);
        for (&r, &x) in vrs.iter().zip(values) {
            let v = settable(M::VARIABLES, inst.ctx.phase(), r, T::TYPE)?;
            let x = T::from_c(x);
            T::check_set(v, x)?;
            checked.push((v, x));
        }
        T::set(&mut inst.model, &inst.ctx, &checked)
    })
}

/// fmi2GetString and fmi2SetString: the glue's FMUs have no String variables.
pub unsafe fn strings<M: Model, S>(
    c: fmi2Component,
    func: Function,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const S,
) -> fmi2Status {
    guard::<M>(c, func, |_| {
        let vrs = slice(vr, nvr, "vr[]")?;
        slice(value, nvr, "value[]")?;
        no_strings(M::VARIABLES, vrs)
    })
}

/// fmi2SetRealInputDerivatives: first derivatives of Real inputs, checked, then handed to the
/// model all at once through its field table.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    guard::<M>(c, Function::SetRealInputDerivatives, |inst| {
        let vrs = slice(vr, nvr, "vr[]")?;
        let orders = slice(order, nvr, "order[]")?;
        let values = slice(value, nvr, "value[]")?;
        let mut checked = Vec::with_capacity(nvr);
        for ((&r, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = lookup(M::VARIABLES, r, Type::Real)?;
            if v.causality != Causality::Input {
                return refuse(format!("{} is not a Real input", v.describe()));
            }
            if order != 1 {
                return refuse(format!(
                    "{}: derivative order {order} is not supported (only order 1)",
                    v.describe()
                ));
            }
            if !x.is_finite() {
                return refuse(format!("{}: derivative {x} must be finite", v.describe()));
            }
            checked.push((v, x));
        }
        table::set_input_derivatives(&mut inst.model, &inst.ctx, &checked)
    })
}

const NEVER_PENDING: &str = "fmi2DoStep never returns fmi2Pending, so there is no such status";

/// How one status function answers a status kind (the glue's FMUs step synchronously: the
/// last successful time and "not terminated" are the only answers there are).
pub type StatusAnswer<T> = fn(fmi2StatusKind, &Context) -> Outcome<T>;

/// fmi2GetStatus and fmi2GetStringStatus: no status of a pending step exists.
pub fn no_pending_status<T>(_: fmi2StatusKind, _: &Context) -> Outcome<T> {
    refuse(NEVER_PENDING)
}

/// fmi2GetRealStatus: the last successful time.
pub fn real_status(kind: fmi2StatusKind, ctx: &Context) -> Outcome<fmi2Real> {
    if kind != fmi2StatusKind_fmi2LastSuccessfulTime {
        return refuse(format!("status kind {kind} is not a Real status"));
    }
    Ok(ctx.time())
}

/// fmi2GetIntegerStatus: FMI 2.0 defines none.
pub fn integer_status(kind: fmi2StatusKind, _: &Context) -> Outcome<fmi2Integer> {
    refuse(format!(
        "status kind {kind}: FMI 2.0 defines no Integer status"
    ))
}

/// fmi2GetBooleanStatus: whether the FMU asks to end the simulation (never).
pub fn boolean_status(kind: fmi2StatusKind, _: &Context) -> Outcome<fmi2Boolean> {
    if kind != fmi2StatusKind_fmi2Terminated {
        return refuse(format!("status kind {kind} is not a Boolean status"));
    }
    Ok(fmi2False as fmi2Boolean)
}

/// The five status functions: the value slot is checked, then `answer` fills it.
pub unsafe fn get_status<M: Model, T>(
    c: fmi2Component,
    func: Function,
    kind: fmi2StatusKind,
    value: *mut T,
    answer: StatusAnswer<T>,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let slot = out(value, "value")?;
        *slot = answer(kind, &inst.ctx)?;
        Ok(())
    })
}

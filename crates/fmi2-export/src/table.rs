//! Where each variable of the description lives in a model: the [`Field`] table a model
//! supplies as [`Model::FIELDS`], and the one get/set path of the glue through it.
//!
//! Names, types, causality, variability, start values and bounds are the description's (the
//! generated [`Variable`] table); a model adds only an accessor per value reference, into its
//! [`Model::Parameters`], its [`Model::Inputs`] or its [`Model::Outputs`]. The glue then reads
//! and writes every variable the same way for every FMU: a set edits copies of the parameters
//! and inputs and hands them to [`Model::take`] whole, so a call takes all its values or none.
//! [`crate::check::table_check`] proves that a model's table serves its description.

use crate::model::{Context, Model};
use crate::outcome::{refuse, Outcome};
use crate::variables::{unhandled, Variable};

/// Where one variable's value lives in the model `M`, whose parameters, inputs and outputs
/// are `P`, `I` and `O` (the model's [`Model::Parameters`], [`Model::Inputs`] and
/// [`Model::Outputs`]; written out rather than projected from `M` so that the accessors of a
/// table can be closures whose argument types the compiler infers).
pub enum Field<P, I, O, M> {
    /// A Real parameter, stored in the parameters.
    Real(fn(&mut P) -> &mut f64),
    /// An Integer parameter stored as it is set (the glue has checked its declared range).
    Integer(fn(&mut P) -> &mut i32),
    /// An Integer parameter that codes a choice: read, and written or refused with the reason.
    Choice {
        /// The parameter's code.
        get: fn(&P) -> i32,
        /// Takes a code within the declared range, or says why the model cannot.
        set: fn(&mut P, i32) -> Result<(), &'static str>,
    },
    /// A Boolean parameter.
    Boolean(fn(&mut P) -> &mut bool),
    /// A Real input, and for a model that interpolates inputs its first derivative (set by
    /// fmi2SetRealInputDerivatives, reset to 0 when the value is set again).
    Input {
        /// The input's value at the FMU's time.
        value: fn(&mut I) -> &mut f64,
        /// Its first derivative, or None: derivatives are refused.
        rate: Option<fn(&mut I) -> &mut f64>,
    },
    /// A Real output, one of [`Model::outputs`].
    Output(fn(&O) -> f64),
    /// A Real the model computes on its own (a calculated parameter, say).
    Calculated(fn(&mut M, &Context) -> Outcome<f64>),
}

/// The field type of the model `M`.
pub type FieldOf<M> =
    Field<<M as Model>::Parameters, <M as Model>::Inputs, <M as Model>::Outputs, M>;

/// A model's field table: one value reference and its field per variable of the description.
pub type Fields<M> = &'static [(u32, FieldOf<M>)];

/// The field of value reference `vr` in `M`'s table, found through the table's index
/// (`index.rs`).
pub fn field<M: Model>(vr: u32) -> Option<&'static FieldOf<M>> {
    let fields = M::FIELDS;
    crate::index::position(fields, vr, |(r, _)| *r).map(|i| &fields[i].1)
}

/// The value of a Real variable of the table. An output is read from `outputs`, which
/// [`Model::outputs`] fills if it is empty (a get call of many outputs computes them once).
pub fn get_real<M: Model>(
    m: &mut M,
    ctx: &Context,
    v: &'static Variable,
    outputs: &mut Option<M::Outputs>,
) -> Outcome<f64> {
    match field::<M>(v.vr) {
        Some(Field::Real(f)) => Ok(*f(m.parameters())),
        Some(Field::Input { value, .. }) => Ok(*value(m.inputs())),
        Some(Field::Output(f)) => {
            if outputs.is_none() {
                *outputs = Some(m.outputs(ctx)?);
            }
            Ok(f(outputs.as_ref().expect("filled above")))
        }
        Some(Field::Calculated(f)) => f(m, ctx),
        _ => unhandled(v),
    }
}

/// The value of an Integer variable of the table.
pub fn get_integer<M: Model>(m: &mut M, _: &Context, v: &'static Variable) -> Outcome<i32> {
    match field::<M>(v.vr) {
        Some(Field::Integer(f)) => Ok(*f(m.parameters())),
        Some(Field::Choice { get, .. }) => Ok(get(m.parameters())),
        _ => unhandled(v),
    }
}

/// The value of a Boolean variable of the table.
pub fn get_boolean<M: Model>(m: &mut M, _: &Context, v: &'static Variable) -> Outcome<bool> {
    match field::<M>(v.vr) {
        Some(Field::Boolean(f)) => Ok(*f(m.parameters())),
        _ => unhandled(v),
    }
}

/// The copies one set call edits: made from the model's values on the first write of each
/// kind, handed to [`Model::take`] at the end.
struct Pending<M: Model> {
    parameters: Option<M::Parameters>,
    inputs: Option<M::Inputs>,
}

impl<M: Model> Pending<M> {
    fn new() -> Self {
        Pending {
            parameters: None,
            inputs: None,
        }
    }

    fn parameters(&mut self, m: &mut M) -> &mut M::Parameters {
        self.parameters
            .get_or_insert_with(|| m.parameters().clone())
    }

    fn inputs(&mut self, m: &mut M) -> &mut M::Inputs {
        self.inputs.get_or_insert_with(|| m.inputs().clone())
    }

    fn commit(self, m: &mut M, ctx: &Context) -> Outcome {
        if self.parameters.is_none() && self.inputs.is_none() {
            return Ok(());
        }
        m.take(ctx, self.parameters, self.inputs)
    }
}

/// Takes new values of settable Real variables (all or none).
pub fn set_reals<M: Model>(
    m: &mut M,
    ctx: &Context,
    values: &[(&'static Variable, f64)],
) -> Outcome {
    let mut pending = Pending::<M>::new();
    for &(v, x) in values {
        match field::<M>(v.vr) {
            Some(Field::Real(f)) => *f(pending.parameters(m)) = x,
            Some(Field::Input { value, rate }) => {
                let inputs = pending.inputs(m);
                *value(inputs) = x;
                // A newly set value starts a new Taylor series: its old rate no longer applies.
                if let Some(rate) = rate {
                    *rate(inputs) = 0.0;
                }
            }
            _ => return unhandled(v),
        }
    }
    pending.commit(m, ctx)
}

/// Takes new values of settable Integer variables (all or none), within their bounds.
pub fn set_integers<M: Model>(
    m: &mut M,
    ctx: &Context,
    values: &[(&'static Variable, i32)],
) -> Outcome {
    let mut pending = Pending::<M>::new();
    for &(v, x) in values {
        match field::<M>(v.vr) {
            Some(Field::Integer(f)) => *f(pending.parameters(m)) = x,
            Some(Field::Choice { set, .. }) => set(pending.parameters(m), x)
                .or_else(|why| refuse(format!("{} = {x}: {why}", v.describe())))?,
            _ => return unhandled(v),
        }
    }
    pending.commit(m, ctx)
}

/// Takes new values of settable Boolean variables (all or none).
pub fn set_booleans<M: Model>(
    m: &mut M,
    ctx: &Context,
    values: &[(&'static Variable, bool)],
) -> Outcome {
    let mut pending = Pending::<M>::new();
    for &(v, x) in values {
        match field::<M>(v.vr) {
            Some(Field::Boolean(f)) => *f(pending.parameters(m)) = x,
            _ => return unhandled(v),
        }
    }
    pending.commit(m, ctx)
}

/// fmi2SetRealInputDerivatives: finite first derivatives of Real inputs (all or none), refused
/// for an input whose field keeps no rate (a description without canInterpolateInputs).
pub fn set_input_derivatives<M: Model>(
    m: &mut M,
    ctx: &Context,
    values: &[(&'static Variable, f64)],
) -> Outcome {
    let mut pending = Pending::<M>::new();
    for &(v, x) in values {
        match field::<M>(v.vr) {
            Some(Field::Input {
                rate: Some(rate), ..
            }) => *rate(pending.inputs(m)) = x,
            Some(Field::Input { rate: None, .. }) => {
                return refuse(format!(
                    "{}: input derivatives are not accepted (canInterpolateInputs=false)",
                    v.describe()
                ))
            }
            _ => return unhandled(v),
        }
    }
    pending.commit(m, ctx)
}

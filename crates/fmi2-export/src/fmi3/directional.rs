//! fmi3GetDirectionalDerivative (FMI 3.0 §3.2.4.11, Model Exchange): `sensitivity = J · seed`
//! through the same checks and the same [`Model::directional_derivative`] as
//! fmi2GetDirectionalDerivative ([`crate::directional`]), so both versions give the same
//! numbers bit for bit.
//!
//! What FMI 3.0 adds is its value references: each of `unknowns` and `knowns` is resolved as
//! fmi3GetFloat64 resolves it ([`super::access::resolve`]), an array variable standing for its
//! elements in order, `time` and non-Float64 variables refused naming them; `nSeed` must be the
//! number of values the knowns stand for and `nSensitivity` the unknowns'. The FMUs' Jacobian
//! rows and columns (state derivatives, outputs, states, inputs) are scalars, so in practice
//! each value reference is one FMI 2.0 variable.
//!
//! fmi3GetAdjointDerivative stays refused (`providesAdjointDerivatives="false"`).
//!
//! Safety contract: the FMI 3.0 standard's (see [`super::functions`]).
#![allow(clippy::missing_safety_doc)]

use fmi_sys::fmi2::fmi2Component;
use fmi_sys::fmi3::{fmi3Float64, fmi3Instance, fmi3Status, fmi3ValueReference};

use super::access::{resolve, Target};
use super::status;
use crate::directional::{check_mode, evaluate, Names, NOT_PROVIDED};
use crate::functions::{guard, slice, slice_mut, Call};
use crate::model::Model;
use crate::outcome::{refuse, Failure, Outcome};
use crate::phase::Function;
use crate::variables::Type;

/// FMI 3.0's names of the arguments, the function leaving initialization and the flag.
const FMI3: Names = Names {
    unknowns: "unknowns",
    knowns: "knowns",
    seed: "seed",
    sensitivity: "sensitivity",
    exit: "fmi3ExitInitializationMode",
    flag: "providesDirectionalDerivatives",
};

/// The refusal of a model that provides no directional derivatives, in FMI 3.0's spelling of
/// the flag (the model's own refusal, [`NOT_PROVIDED`], quotes its FMI 2.0 description).
pub const NOT_PROVIDED_FMI3: &str = "the FMU does not provide directional derivatives \
     (providesDirectionalDerivatives=\"false\" in its <ModelExchange>)";

/// The FMI 2.0 value references the FMI 3.0 references `vrs` (the array `what`) stand for, in
/// order.
fn expand<M: Model>(vrs: &[u32], what: &str) -> Outcome<Vec<u32>> {
    let mut out = Vec::with_capacity(vrs.len());
    for (i, &vr) in vrs.iter().enumerate() {
        let named = |m: String| format!("{what}[{i}] = {vr}: {m}");
        match resolve::<M>(vr, Some(Type::Real), "Float64") {
            Ok(Target::Time) => {
                return refuse(named(
                    "time, the independent variable, is neither an unknown nor a known of a \
                     directional derivative"
                        .into(),
                ))
            }
            Ok(Target::Scalar(v)) => out.push(v.vr),
            Ok(Target::Array(vs)) => out.extend(vs.iter().map(|v| v.vr)),
            Err(Failure::Refused(m)) => return refuse(named(m)),
            Err(e) => return Err(e),
        }
    }
    Ok(out)
}

/// fmi3GetDirectionalDerivative.
#[allow(clippy::too_many_arguments)] // FMI 3.0's signature
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const fmi3Float64,
    n_seed: usize,
    sensitivity: *mut fmi3Float64,
    n_sensitivity: usize,
) -> fmi3Status {
    let call = Call::fmi3(
        Function::GetDirectionalDerivative,
        "fmi3GetDirectionalDerivative",
    );
    status(guard::<M>(c as fmi2Component, call, |inst| {
        check_mode(inst.ctx.interface(), inst.ctx.phase(), FMI3)?;
        let u = expand::<M>(slice(unknowns, n_unknowns, "unknowns[]")?, "unknowns")?;
        let k = expand::<M>(slice(knowns, n_knowns, "knowns[]")?, "knowns")?;
        if n_seed != k.len() {
            return refuse(format!(
                "nSeed = {n_seed}, but the {n_knowns} knowns stand for {} values",
                k.len()
            ));
        }
        if n_sensitivity != u.len() {
            return refuse(format!(
                "nSensitivity = {n_sensitivity}, but the {n_unknowns} unknowns stand for {} \
                 values",
                u.len()
            ));
        }
        let seed = slice(seed, n_seed, "seed[]")?;
        let slots = slice_mut(sensitivity, n_sensitivity, "sensitivity[]")?;
        let out = match evaluate(inst, &u, &k, seed, FMI3) {
            Err(Failure::Refused(m)) if m == NOT_PROVIDED => return refuse(NOT_PROVIDED_FMI3),
            other => other?,
        };
        slots.copy_from_slice(&out);
        Ok(())
    }))
}

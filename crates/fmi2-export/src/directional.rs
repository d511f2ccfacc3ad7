//! fmi2GetDirectionalDerivative (FMI 2.0 §2.1.9): `dvUnknown = J · dvKnown`, J the partial
//! derivatives of the unknowns with respect to the knowns at the current time, states and
//! inputs. The glue provides it for Model Exchange only, and only where J is the one of the
//! model's equations:
//!
//! - the unknowns are state derivatives and outputs, the knowns continuous states and inputs
//!   (FMI 2.0's ME Jacobians A, B, C and D); which value references play which role is the
//!   model's to say ([`Model::directional_derivative`]), as the glue's [`Description`] does not
//!   list the states;
//! - in `EventMode` and `ContinuousTimeMode`, where the states the master set are the model's;
//! - in `InitializationMode` (where FMI 2.0 would ask for the initial unknowns' partials with
//!   respect to the start values) it is refused with a message, as it is in `Terminated` and
//!   `Error`;
//! - a Co-Simulation instance is refused: every FMU of the glue declares
//!   `providesDirectionalDerivative="false"` in its `<CoSimulation>` element;
//! - a model that does not override [`Model::directional_derivative`] refuses every call, saying
//!   that the FMU does not provide directional derivatives (its `<ModelExchange>` declares
//!   `providesDirectionalDerivative="false"`).
//!
//! Before the model sees anything the glue checks the arrays (NULL with elements), every value
//! reference (in the description, of type Real: a refusal names the array, the index and the
//! value reference) and every seed (finite); after it, every element handed out (finite).
//!
//! [`Description`]: crate::Description
//!
//! Safety contract: the FMI 2.0 standard's (see [`crate::functions`]).
#![allow(clippy::missing_safety_doc)]

use fmi_sys::fmi2::*;

use crate::functions::{guard, slice, slice_mut};
use crate::instance::Instance;
use crate::model::Model;
use crate::outcome::{refuse, Failure, Outcome};
use crate::phase::{Function, Interface, Phase};
use crate::variables::{self, Type};

/// The refusal of every call to a model that does not override
/// [`Model::directional_derivative`].
pub const NOT_PROVIDED: &str = "the FMU does not provide directional derivatives \
     (providesDirectionalDerivative=\"false\" in its <ModelExchange>)";

/// Refuses a value reference of `refs` that the description does not have or that is not a
/// Real, naming the array, the index and the value reference.
fn check_refs<M: Model>(refs: &[u32], array: &str) -> Outcome {
    for (i, &vr) in refs.iter().enumerate() {
        if let Err(Failure::Refused(m) | Failure::Failed(m)) =
            variables::lookup(M::VARIABLES, vr, Type::Real)
        {
            return refuse(format!("{array}[{i}] = {vr}: {m}"));
        }
    }
    Ok(())
}

/// The names a version of the standard gives the arguments, functions and flags that the
/// refusals quote, so that an FMI 3.0 master reads FMI 3.0's.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Names {
    /// The array of the unknowns' value references (`vUnknown_ref`, `unknowns`).
    pub unknowns: &'static str,
    /// The array of the knowns' value references (`vKnown_ref`, `knowns`).
    pub knowns: &'static str,
    /// The seed (`dvKnown`, `seed`).
    pub seed: &'static str,
    /// The result (`dvUnknown`, `sensitivity`).
    pub sensitivity: &'static str,
    /// The function that leaves InitializationMode.
    pub exit: &'static str,
    /// The description's flag (`providesDirectionalDerivative`, FMI 3.0 with an `s`).
    pub flag: &'static str,
}

/// FMI 2.0's names.
pub(crate) const FMI2: Names = Names {
    unknowns: "vUnknown_ref",
    knowns: "vKnown_ref",
    seed: "dvKnown",
    sensitivity: "dvUnknown",
    exit: "fmi2ExitInitializationMode",
    flag: "providesDirectionalDerivative",
};

/// Refuses an interface or a mode in which the glue provides no directional derivatives.
pub(crate) fn check_mode(interface: Interface, phase: Phase, names: Names) -> Outcome {
    if interface == Interface::CoSimulation {
        return refuse(format!(
            "directional derivatives are not provided in Co-Simulation \
             ({}=\"false\" in <CoSimulation>): only a Model Exchange instance gives them",
            names.flag
        ));
    }
    match phase {
        Phase::EventMode | Phase::ContinuousTimeMode => Ok(()),
        Phase::InitializationMode => refuse(format!(
            "directional derivatives are not provided in InitializationMode (the partials of \
             the initial unknowns): call in EventMode or ContinuousTimeMode, after {}",
            names.exit
        )),
        other => refuse(format!(
            "directional derivatives are provided in EventMode and ContinuousTimeMode only, \
             not in {other:?}"
        )),
    }
}

/// `J · seed` of the model, the Real variables of value references `unknowns` with respect
/// to those of `knowns` (`seed.len() == knowns.len()`): every reference and seed checked
/// before the model sees them, every element of the result after.
pub(crate) fn evaluate<M: Model>(
    inst: &mut Instance<M>,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    names: Names,
) -> Outcome<Vec<f64>> {
    check_refs::<M>(unknowns, names.unknowns)?;
    check_refs::<M>(knowns, names.knowns)?;
    if let Some(i) = seed.iter().position(|x| !x.is_finite()) {
        return refuse(format!(
            "{}[{i}] = {} (seed of {}) is not finite",
            names.seed,
            seed[i],
            variables::describe(M::VARIABLES, knowns[i])
        ));
    }
    let mut out = vec![0.0; unknowns.len()];
    inst.model
        .directional_derivative(&inst.ctx, unknowns, knowns, seed, &mut out)?;
    if let Some(i) = out.iter().position(|x| !x.is_finite()) {
        return refuse(format!(
            "the model's {}[{i}] = {} (of {}) is not finite",
            names.sensitivity,
            out[i],
            variables::describe(M::VARIABLES, unknowns[i])
        ));
    }
    Ok(out)
}

/// fmi2GetDirectionalDerivative.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    v_unknown_ref: *const fmi2ValueReference,
    n_unknown: usize,
    v_known_ref: *const fmi2ValueReference,
    n_known: usize,
    dv_known: *const fmi2Real,
    dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guard::<M>(c, Function::GetDirectionalDerivative, |inst| {
        check_mode(inst.ctx.interface(), inst.ctx.phase(), FMI2)?;
        let unknowns = slice(v_unknown_ref, n_unknown, "vUnknown_ref[]")?;
        let knowns = slice(v_known_ref, n_known, "vKnown_ref[]")?;
        let seed = slice(dv_known, n_known, "dvKnown[]")?;
        let slots = slice_mut(dv_unknown, n_unknown, "dvUnknown[]")?;
        let out = evaluate(inst, unknowns, knowns, seed, FMI2)?;
        slots.copy_from_slice(&out);
        Ok(())
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_model_exchange_event_and_continuous_time_modes_pass() {
        let me = Interface::ModelExchange;
        assert!(check_mode(me, Phase::EventMode, FMI2).is_ok());
        assert!(check_mode(me, Phase::ContinuousTimeMode, FMI2).is_ok());
        for p in [Phase::InitializationMode, Phase::Terminated, Phase::Error] {
            let Err(Failure::Refused(m)) = check_mode(me, p, FMI2) else {
                panic!("{p:?} passed");
            };
            assert!(m.contains(&format!("{p:?}")), "{m}");
        }
        let Err(Failure::Refused(m)) =
            check_mode(Interface::CoSimulation, Phase::StepComplete, FMI2)
        else {
            panic!("Co-Simulation passed");
        };
        assert!(m.contains("not provided in Co-Simulation"), "{m}");
    }
}

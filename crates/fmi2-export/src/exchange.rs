//! The FMI 2.0 Model Exchange functions as generic Rust functions over a [`Model`] (the
//! [`export_fmi2!`](crate::export_fmi2) macro gives them their C names), behind the same
//! [`guard`] as every other function: the component looked up first, the call refused on a
//! Co-Simulation instance or in a state the Model Exchange table does not allow, then every
//! array checked (NULL with elements, a size other than the description's) before the model
//! sees anything, and every number the master hands in or the model hands out checked finite.
//!
//! Each takes the [`Call`] it runs as (its FMI 2.0 [`Function`](crate::Function), or an FMI
//! 3.0 name over the same row of the phase table: [`crate::fmi3`] serves FMI 3.0's Model
//! Exchange through these).
//!
//! Safety contract of every function: the FMI 2.0 standard's (see [`crate::functions`]).
#![allow(clippy::missing_safety_doc)]

use fmi_sys::fmi2::*;

use crate::functions::{guard, out, slice, slice_mut, Call};
use crate::instance::Instance;
use crate::logger::Category;
use crate::model::Model;
use crate::outcome::{refuse, Outcome};
use crate::phase::Phase;

/// Refuses an array size other than the description's `expected` count of `what`.
fn check_size(n: usize, expected: usize, name: &str, what: &str) -> Outcome {
    if n != expected {
        return refuse(format!(
            "{name} = {n}, but the FMU has {expected} {what} (modelDescription.xml)"
        ));
    }
    Ok(())
}

/// Refuses a non-finite element of `values`, naming the array and the index.
fn check_finite(values: &[f64], what: &str) -> Outcome {
    match values.iter().position(|x| !x.is_finite()) {
        Some(i) => refuse(format!("{what}[{i}] = {} is not finite", values[i])),
        None => Ok(()),
    }
}

/// fmi2EnterEventMode.
pub unsafe fn enter_event_mode<M: Model>(c: fmi2Component, func: impl Into<Call>) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        inst.set_phase(Phase::EventMode);
        Ok(())
    })
}

/// fmi2NewDiscreteStates: the model's discrete update at the current time, reported in
/// `event_info`.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    event_info: *mut fmi2EventInfo,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let info = out(event_info, "fmi2eventInfo")?;
        *info = discrete_update(inst)?;
        Ok(())
    })
}

/// The body of fmi2NewDiscreteStates and fmi3UpdateDiscreteStates, run inside the caller's
/// one guard (so a call is logged once): the model's discrete update at the current time and
/// its next time event, checked finite.
pub(crate) fn discrete_update<M: Model>(inst: &mut Instance<M>) -> Outcome<fmi2EventInfo> {
    let update = inst.model.update_discrete_states(&inst.ctx)?;
    let next = update.next_time_event;
    if let Some(t) = next.filter(|t| !t.is_finite()) {
        return refuse(format!("the model's next time event {t} is not finite"));
    }
    let flag = |b: bool| b as fmi2Boolean;
    if let Some(t) = next {
        inst.log(
            Category::Events,
            &format!("t = {}: next time event at {t}", inst.ctx.time()),
        );
    }
    Ok(fmi2EventInfo {
        newDiscreteStatesNeeded: flag(update.again),
        terminateSimulation: flag(update.terminate),
        nominalsOfContinuousStatesChanged: flag(update.nominals_changed),
        valuesOfContinuousStatesChanged: flag(update.values_changed),
        nextEventTimeDefined: flag(next.is_some()),
        nextEventTime: next.unwrap_or(0.0),
    })
}

/// fmi2EnterContinuousTimeMode.
pub unsafe fn enter_continuous_time_mode<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        inst.set_phase(Phase::ContinuousTimeMode);
        Ok(())
    })
}

/// fmi2CompletedIntegratorStep: whether the model asks for a step event. The FMU never asks
/// to terminate here.
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    enter_event_mode: *mut fmi2Boolean,
    terminate_simulation: *mut fmi2Boolean,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let enter = out(enter_event_mode, "enterEventMode")?;
        let terminate = out(terminate_simulation, "terminateSimulation")?;
        *enter = inst.model.completed_integrator_step(&inst.ctx)? as fmi2Boolean;
        *terminate = fmi2False as fmi2Boolean;
        Ok(())
    })
}

/// fmi2SetTime: any finite time (an integrator may try a step and go back).
pub unsafe fn set_time<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    time: fmi2Real,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        if !time.is_finite() {
            return refuse(format!("time = {time} is not finite"));
        }
        inst.ctx.time = time;
        Ok(())
    })
}

/// fmi2SetContinuousStates: all `nx` states, finite, or none.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    x: *const fmi2Real,
    nx: usize,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        check_size(
            nx,
            M::DESCRIPTION.continuous_states,
            "nx",
            "continuous states",
        )?;
        let x = slice(x, nx, "x[]")?;
        check_finite(x, "x")?;
        inst.model.set_continuous_states(&inst.ctx, x)
    })
}

/// The getters of `n` Reals the model fills, checked: size, NULL, and finite on the way out
/// (a value is never handed out as NaN with fmi2OK).
unsafe fn get_vector<M: Model>(
    c: fmi2Component,
    func: Call,
    values: *mut fmi2Real,
    n: usize,
    expected: usize,
    (size_name, what, array): (&str, &str, &str),
    fill: fn(&mut M, &crate::Context, &mut [f64]) -> Outcome,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        check_size(n, expected, size_name, what)?;
        let slots = slice_mut(values, n, array)?;
        let mut v = vec![0.0; n];
        fill(&mut inst.model, &inst.ctx, &mut v)?;
        check_finite(&v, array.trim_end_matches("[]"))?;
        slots.copy_from_slice(&v);
        Ok(())
    })
}

/// fmi2GetDerivatives.
pub unsafe fn get_derivatives<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    derivatives: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    get_vector::<M>(
        c,
        func.into(),
        derivatives,
        nx,
        M::DESCRIPTION.continuous_states,
        ("nx", "continuous states", "derivatives[]"),
        M::derivatives,
    )
}

/// fmi2GetEventIndicators.
pub unsafe fn get_event_indicators<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    indicators: *mut fmi2Real,
    ni: usize,
) -> fmi2Status {
    get_vector::<M>(
        c,
        func.into(),
        indicators,
        ni,
        M::DESCRIPTION.event_indicators,
        ("ni", "event indicators", "eventIndicators[]"),
        M::event_indicators,
    )
}

/// fmi2GetContinuousStates.
pub unsafe fn get_continuous_states<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    x: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    get_vector::<M>(
        c,
        func.into(),
        x,
        nx,
        M::DESCRIPTION.continuous_states,
        ("nx", "continuous states", "x[]"),
        M::continuous_states,
    )
}

/// fmi2GetNominalsOfContinuousStates.
pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    x_nominal: *mut fmi2Real,
    nx: usize,
) -> fmi2Status {
    get_vector::<M>(
        c,
        func.into(),
        x_nominal,
        nx,
        M::DESCRIPTION.continuous_states,
        ("nx", "continuous states", "x_nominal[]"),
        M::nominals,
    )
}

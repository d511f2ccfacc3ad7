//! FMI 3.0 Model Exchange over the glue's Model Exchange ([`crate::exchange`]): the same
//! functions, checks and phase-table rows under FMI 3.0's names, with FMI 3.0's arguments
//! (`fmi3Boolean` out-arguments, fmi3UpdateDiscreteStates' six out-arguments in place of
//! fmi2EventInfo, the two size queries). Only an FMU whose description declares Model Exchange
//! can be instantiated so.
//!
//! Safety contract of every function: the FMI 3.0 standard's (see [`super::functions`]).
#![allow(clippy::missing_safety_doc)]

use std::ptr::null_mut;

use fmi_sys::fmi2::fmi2Component;
use fmi_sys::fmi3::*;

use super::functions::make;
use super::status;
use crate::exchange;
use crate::functions::{guard, out, Call};
use crate::logger::Category;
use crate::model::Model;
use crate::phase::{Function, Interface};

/// fmi3InstantiateModelExchange: the instance, or null after logging why not.
pub unsafe fn instantiate_model_exchange<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let made = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        make::<M>(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            instance_name,
            token,
            resource_path,
            logging_on,
            (environment, log_message),
        )
    }));
    match made {
        Ok(Some((inst, fallback))) => inst.register(fallback).unwrap_or(null_mut()),
        _ => null_mut(),
    }
}

/// The Call of the FMI 3.0 function `name` over FMI 2.0's `function` row.
const fn call(function: Function, name: &'static str) -> Call {
    Call::fmi3(function, name)
}

/// fmi3EnterEventMode.
pub unsafe fn enter_event_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    let f = call(Function::EnterEventMode, "fmi3EnterEventMode");
    status(exchange::enter_event_mode::<M>(c as fmi2Component, f))
}

/// Where fmi3UpdateDiscreteStates writes what it tells the master.
#[derive(Clone, Copy, Debug)]
pub struct UpdateOut {
    /// `discreteStatesNeedUpdate`.
    pub again: *mut fmi3Boolean,
    /// `terminateSimulation`.
    pub terminate: *mut fmi3Boolean,
    /// `nominalsOfContinuousStatesChanged`.
    pub nominals_changed: *mut fmi3Boolean,
    /// `valuesOfContinuousStatesChanged`.
    pub values_changed: *mut fmi3Boolean,
    /// `nextEventTimeDefined`.
    pub next_defined: *mut fmi3Boolean,
    /// `nextEventTime`.
    pub next_time: *mut fmi3Float64,
}

/// fmi3UpdateDiscreteStates: fmi2NewDiscreteStates' update (the model's discrete update at
/// the current time, its time events) written into FMI 3.0's six out-arguments, all checked
/// non-NULL first; one guard, so logCalls logs the call once.
pub unsafe fn update_discrete_states<M: Model>(c: fmi3Instance, outs: UpdateOut) -> fmi3Status {
    let f = call(Function::NewDiscreteStates, "fmi3UpdateDiscreteStates");
    status(guard::<M>(c as fmi2Component, f, |inst| {
        let again = out(outs.again, "discreteStatesNeedUpdate")?;
        let terminate = out(outs.terminate, "terminateSimulation")?;
        let nominals = out(outs.nominals_changed, "nominalsOfContinuousStatesChanged")?;
        let values = out(outs.values_changed, "valuesOfContinuousStatesChanged")?;
        let defined = out(outs.next_defined, "nextEventTimeDefined")?;
        let next = out(outs.next_time, "nextEventTime")?;
        let info = exchange::discrete_update(inst)?;
        *again = info.newDiscreteStatesNeeded != 0;
        *terminate = info.terminateSimulation != 0;
        *nominals = info.nominalsOfContinuousStatesChanged != 0;
        *values = info.valuesOfContinuousStatesChanged != 0;
        *defined = info.nextEventTimeDefined != 0;
        *next = info.nextEventTime;
        Ok(())
    }))
}

/// fmi3EnterContinuousTimeMode.
pub unsafe fn enter_continuous_time_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    let f = call(
        Function::EnterContinuousTimeMode,
        "fmi3EnterContinuousTimeMode",
    );
    status(exchange::enter_continuous_time_mode::<M>(
        c as fmi2Component,
        f,
    ))
}

/// fmi3CompletedIntegratorStep: fmi2CompletedIntegratorStep's answer as fmi3Booleans (the
/// master's pointers checked as FMI 2.0's are, before anything is written; one guard, so
/// logCalls logs the call once).
pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    enter_event_mode: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
) -> fmi3Status {
    let f = call(
        Function::CompletedIntegratorStep,
        "fmi3CompletedIntegratorStep",
    );
    status(guard::<M>(c as fmi2Component, f, |inst| {
        let enter = out(enter_event_mode, "enterEventMode")?;
        let terminate = out(terminate_simulation, "terminateSimulation")?;
        *enter = inst.model.completed_integrator_step(&inst.ctx)?;
        *terminate = false;
        Ok(())
    }))
}

/// fmi3SetTime.
pub unsafe fn set_time<M: Model>(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
    let f = call(Function::SetTime, "fmi3SetTime");
    status(exchange::set_time::<M>(c as fmi2Component, f, time))
}

/// fmi3SetContinuousStates.
pub unsafe fn set_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    nx: usize,
) -> fmi3Status {
    let f = call(Function::SetContinuousStates, "fmi3SetContinuousStates");
    status(exchange::set_continuous_states::<M>(
        c as fmi2Component,
        f,
        x,
        nx,
    ))
}

/// fmi3GetContinuousStateDerivatives (fmi2GetDerivatives).
pub unsafe fn get_continuous_state_derivatives<M: Model>(
    c: fmi3Instance,
    dx: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    let f = call(
        Function::GetDerivatives,
        "fmi3GetContinuousStateDerivatives",
    );
    status(exchange::get_derivatives::<M>(
        c as fmi2Component,
        f,
        dx,
        nx,
    ))
}

/// fmi3GetEventIndicators.
pub unsafe fn get_event_indicators<M: Model>(
    c: fmi3Instance,
    z: *mut fmi3Float64,
    nz: usize,
) -> fmi3Status {
    let f = call(Function::GetEventIndicators, "fmi3GetEventIndicators");
    status(exchange::get_event_indicators::<M>(
        c as fmi2Component,
        f,
        z,
        nz,
    ))
}

/// fmi3GetContinuousStates.
pub unsafe fn get_continuous_states<M: Model>(
    c: fmi3Instance,
    x: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    let f = call(Function::GetContinuousStates, "fmi3GetContinuousStates");
    status(exchange::get_continuous_states::<M>(
        c as fmi2Component,
        f,
        x,
        nx,
    ))
}

/// fmi3GetNominalsOfContinuousStates.
pub unsafe fn get_nominals_of_continuous_states<M: Model>(
    c: fmi3Instance,
    nominals: *mut fmi3Float64,
    nx: usize,
) -> fmi3Status {
    let f = call(
        Function::GetNominalsOfContinuousStates,
        "fmi3GetNominalsOfContinuousStates",
    );
    status(exchange::get_nominals_of_continuous_states::<M>(
        c as fmi2Component,
        f,
        nominals,
        nx,
    ))
}

/// fmi3GetNumberOfContinuousStates and fmi3GetNumberOfEventIndicators: the description's
/// counts (`indicators` picks which).
pub unsafe fn get_number<M: Model>(c: fmi3Instance, n: *mut usize, indicators: bool) -> fmi3Status {
    let (name, count) = if indicators {
        (
            "fmi3GetNumberOfEventIndicators",
            M::DESCRIPTION.event_indicators,
        )
    } else {
        (
            "fmi3GetNumberOfContinuousStates",
            M::DESCRIPTION.continuous_states,
        )
    };
    // Any state but Fatal: FMI 3.0 asks for the counts before and after initialisation.
    let f = call(Function::SetDebugLogging, name);
    status(guard::<M>(c as fmi2Component, f, |inst| {
        *out(
            n,
            if indicators {
                "nEventIndicators"
            } else {
                "nContinuousStates"
            },
        )? = count;
        inst.log(Category::Events, &format!("{name}: {count}"));
        Ok(())
    }))
}

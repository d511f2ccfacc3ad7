//! The FMI 3.0 life cycle over the glue's instances: instantiation, initialization, stepping,
//! termination, and the functions the FMUs do not provide (refused with the reason).
//!
//! Safety contract of every function: the FMI 3.0 standard's for the pointers the master owns
//! (valid for the stated lengths). Instances and states need not be valid: they are looked up
//! in the glue's tables of live handles and refused otherwise.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use fmi_sys::fmi2::fmi2Component;
use fmi_sys::fmi3::*;

use super::status;
use crate::functions::{debug_logging, guard, out, release, Call};
use crate::instance::Instance;
use crate::logger::{c_str_lossy, Category, Logger};
use crate::model::Model;
use crate::outcome::refuse;
use crate::phase::{Function, Interface, Phase};

/// fmi3GetVersion.
pub fn get_version() -> *const c_char {
    fmi3Version.as_ptr().cast()
}

/// fmi3SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n_categories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let call = Call::fmi3(Function::SetDebugLogging, "fmi3SetDebugLogging");
    status(guard::<M>(c as fmi2Component, call, |inst| {
        debug_logging(inst, logging_on, n_categories, categories)
    }))
}

/// What the Co-Simulation instantiation asks beyond what every instantiation does.
#[derive(Clone, Copy, Debug)]
pub struct CoSimulationOptions {
    /// `eventModeUsed`.
    pub event_mode_used: bool,
    /// `earlyReturnAllowed`.
    pub early_return_allowed: bool,
    /// `nRequiredIntermediateVariables`.
    pub required_intermediate_variables: usize,
}

/// fmi3InstantiateCoSimulation: the instance, or null after logging why not (through the
/// master's callback if it gave one). The intermediate-update callback is never called (the
/// FMU provides no intermediate update).
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: fmi3Boolean,
    options: CoSimulationOptions,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let made = catch_unwind(AssertUnwindSafe(|| {
        make::<M>(
            "fmi3InstantiateCoSimulation",
            Interface::CoSimulation,
            instance_name,
            token,
            resource_path,
            logging_on,
            (environment, log_message),
        )
        .and_then(|(inst, fallback)| {
            let fail = |m: String| {
                inst.log(
                    Category::Error,
                    &format!("fmi3InstantiateCoSimulation: {m}"),
                );
                None
            };
            if options.event_mode_used {
                return fail(
                    "eventModeUsed = true: this FMU has no Event Mode in Co-Simulation \
                     (hasEventMode=\"false\" in its modelDescription.xml); instantiate it \
                     with eventModeUsed = false"
                        .into(),
                );
            }
            if options.required_intermediate_variables > 0 {
                return fail(format!(
                    "nRequiredIntermediateVariables = {}: this FMU provides no intermediate \
                     update (providesIntermediateUpdate=\"false\")",
                    options.required_intermediate_variables
                ));
            }
            if options.early_return_allowed {
                inst.log(
                    Category::Events,
                    "earlyReturnAllowed = true: fmi3DoStep never returns early \
                     (mightReturnEarlyFromDoStep=\"false\")",
                );
            }
            Some((inst, fallback))
        })
    }));
    match made {
        Ok(Some((inst, fallback))) => inst.register(fallback).unwrap_or(null_mut()),
        _ => null_mut(),
    }
}

/// The checks of every FMI 3.0 instantiation (instance name, instantiation token, Model
/// Exchange only for an FMU whose description declares it) and the instance of `interface`
/// with its logger and the fallback logger (see [`crate::functions::instantiate`]).
pub(crate) unsafe fn make<M: Model>(
    function: &str,
    interface: Interface,
    name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    logging_on: bool,
    (environment, log_message): (fmi3InstanceEnvironment, fmi3LogMessageCallback),
) -> Option<(Instance<M>, Logger)> {
    let inst_name = if name.is_null() {
        CString::new("(null)").expect("no NUL")
    } else {
        CStr::from_ptr(name).to_owned()
    };
    let logger = Logger::new_fmi3(
        log_message,
        environment,
        inst_name.clone(),
        logging_on,
        M::LOG_CATEGORIES,
    );
    let fallback = Logger::new_fmi3(
        log_message,
        environment,
        inst_name,
        false,
        M::LOG_CATEGORIES,
    );
    let inst = Instance::<M>::new(logger, interface);
    let fail = |m: String| {
        inst.log(Category::Error, &format!("{function}: {m}"));
        None
    };
    if name.is_null() {
        return fail("instanceName is NULL".into());
    }
    if interface == Interface::ModelExchange && !M::DESCRIPTION.model_exchange {
        return fail("this FMU implements Co-Simulation only".into());
    }
    let given = c_str_lossy(token);
    if given != M::GUID {
        return fail(format!(
            "instantiationToken {given} is not this binary's {}: the modelDescription.xml the \
             master read belongs to another build of the FMU",
            M::GUID
        ));
    }
    // The glue's FMUs need no resources, so the path is only reported.
    inst.log(
        Category::Events,
        &format!(
            "instantiated; resourcePath = {} (not used)",
            c_str_lossy(resource_path)
        ),
    );
    Some((inst, fallback))
}

/// fmi3InstantiateScheduledExecution: null, the reason logged through the master's callback.
pub unsafe fn instantiate_refused(
    function: &str,
    instance_name: fmi3String,
    environment: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    categories: &'static [&'static str],
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let name = if instance_name.is_null() {
            CString::new("(null)").expect("no NUL")
        } else {
            CStr::from_ptr(instance_name).to_owned()
        };
        let logger = Logger::new_fmi3(log_message, environment, name, false, categories);
        logger.log(
            Category::Error,
            &format!(
                "{function}: Scheduled Execution is not provided (the FMI 3.0 \
                 modelDescription.xml declares no <ScheduledExecution>)"
            ),
        );
    }));
    null_mut()
}

/// fmi3FreeInstance: as fmi2FreeInstance (the states the master left are freed too).
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    release::<M>(c as fmi2Component, "fmi3FreeInstance")
}

/// fmi3EnterInitializationMode: the experiment's start and stop times (fmi2SetupExperiment's
/// part in FMI 2.0), then initialization mode. The tolerance is not used: the models step
/// exactly or by their own error control.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    let call = Call::fmi3(
        Function::EnterInitializationMode,
        "fmi3EnterInitializationMode",
    );
    status(guard::<M>(c as fmi2Component, call, |inst| {
        inst.setup_experiment(start_time, stop_time_defined.then_some(stop_time))?;
        inst.enter_initialization_mode()
    }))
}

/// fmi3ExitInitializationMode: to Step Mode (eventModeUsed = false).
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    let call = Call::fmi3(
        Function::ExitInitializationMode,
        "fmi3ExitInitializationMode",
    );
    status(guard::<M>(c as fmi2Component, call, |inst| {
        inst.exit_initialization_mode()
    }))
}

/// fmi3Terminate.
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    let call = Call::fmi3(Function::Terminate, "fmi3Terminate");
    status(guard::<M>(c as fmi2Component, call, |inst| {
        inst.set_phase(Phase::Terminated);
        Ok(())
    }))
}

/// fmi3Reset.
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    let call = Call::fmi3(Function::Reset, "fmi3Reset");
    status(guard::<M>(c as fmi2Component, call, |inst| {
        inst.reset();
        Ok(())
    }))
}

/// Where fmi3DoStep writes what it tells the master.
#[derive(Clone, Copy, Debug)]
pub struct StepOut {
    /// `eventHandlingNeeded`.
    pub event_handling_needed: *mut fmi3Boolean,
    /// `terminateSimulation`.
    pub terminate_simulation: *mut fmi3Boolean,
    /// `earlyReturn`.
    pub early_return: *mut fmi3Boolean,
    /// `lastSuccessfulTime`.
    pub last_successful_time: *mut fmi3Float64,
}

/// fmi3DoStep: the step of fmi2DoStep (the same checks, the same model call). Its
/// out-arguments are written before the step and the time again after it, so they are true
/// whatever the outcome: no event handling is needed (no event mode), the FMU never asks to
/// terminate and never returns early, and the last successful time is the FMU's time after
/// the call (the step's end, or its start when the step was refused or failed).
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    current_communication_point: fmi3Float64,
    communication_step_size: fmi3Float64,
    outs: StepOut,
) -> fmi3Status {
    let call = Call::fmi3(Function::DoStep, "fmi3DoStep");
    status(guard::<M>(c as fmi2Component, call, |inst| {
        let event = out(outs.event_handling_needed, "eventHandlingNeeded")?;
        let terminate = out(outs.terminate_simulation, "terminateSimulation")?;
        let early = out(outs.early_return, "earlyReturn")?;
        let last = out(outs.last_successful_time, "lastSuccessfulTime")?;
        *event = false;
        *terminate = false;
        *early = false;
        *last = inst.ctx.time();
        let stepped = inst.do_step(current_communication_point, communication_step_size);
        *last = inst.ctx.time();
        stepped
    }))
}

/// An FMI 3.0 function the FMUs do not provide: fmi3Error with `why` logged, after the
/// guard's checks of the instance and of `call`'s phase-table row.
pub unsafe fn refused<M: Model>(c: fmi3Instance, call: Call, why: &'static str) -> fmi3Status {
    status(guard::<M>(c as fmi2Component, call, |_| refuse(why)))
}

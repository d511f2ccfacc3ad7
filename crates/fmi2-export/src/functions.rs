//! The exported FMI 2.0 functions as generic Rust functions over a [`Model`] (the
//! [`export_fmi2!`](crate::export_fmi2) macro gives them their C names): the life cycle here,
//! variables in [`crate::access`], FMU states in [`crate::states`], Model Exchange's own in
//! [`crate::exchange`].
//!
//! Each one runs its body through [`guard`]: the component is looked up in the process-wide
//! table of live instances ([`crate::handles`]) before anything is read through it, so a
//! component fmi2Instantiate never returned (null, any pointer) or one already freed gives
//! fmi2Error with a message naming the function and the handle, logged through a live
//! instance of the same FMU or else to standard error ([`crate::stray`]); a call of the other
//! interface's (fmi2DoStep on a Model Exchange instance, fmi2GetDerivatives on a
//! Co-Simulation one) or not allowed in the current state gives fmi2Error with a logged
//! message, a refusal or failure of the
//! body is logged and returned as fmi2Error, and a panic becomes fmi2Fatal (it never unwinds
//! into the master).
//!
//! Safety contract of every function: the FMI 2.0 standard's for the pointers the master
//! owns (valid for the stated lengths). Components and states need not be valid: they are
//! checked against the tables and refused when they are not live. Hence no per-function
//! `# Safety` sections.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr::null_mut;

use fmi_sys::fmi2::*;

use crate::instance::Instance;
use crate::logger::{c_str_lossy, Category, Logger};
use crate::model::Model;
use crate::outcome::{refuse, Failure, Outcome};
use crate::phase::{Function, Interface, Phase};

/// One call of an exported function as the guard sees it: the row of the phase table that
/// applies ([`Function`]) and the C name to log it under. An FMI 2.0 function is its own
/// row; an FMI 3.0 function names the row of its FMI 2.0 counterpart (fmi3GetFloat64 is
/// fmi2GetReal's), so both versions share the one table.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Call {
    /// The row of the phase table.
    pub function: Function,
    /// The C name, as logged.
    pub name: &'static str,
}

impl Call {
    /// The FMI 3.0 function `name`, allowed where `function` is.
    pub const fn fmi3(function: Function, name: &'static str) -> Call {
        Call { function, name }
    }
}

impl From<Function> for Call {
    fn from(function: Function) -> Call {
        Call {
            function,
            name: function.name(),
        }
    }
}

/// Runs `body` on `M`'s instance behind `c` if `func` is allowed in its current state.
pub unsafe fn guard<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    body: impl FnOnce(&mut Instance<M>) -> Outcome,
) -> fmi2Status {
    let Call {
        function: func,
        name,
    } = func.into();
    let inst = match Instance::<M>::from_component(c) {
        Ok(inst) => inst,
        Err(why) => {
            Instance::<M>::log_stray(name, c, why);
            return fmi2Status_fmi2Error;
        }
    };
    if let Some(only) = func.interface().filter(|&i| i != inst.ctx.interface()) {
        inst.log(
            Category::Error,
            &format!(
                "{name}: a {only:?} function, but this instance was made for {:?}",
                inst.ctx.interface()
            ),
        );
        return fmi2Status_fmi2Error;
    }
    if !func.allowed().contains(&inst.ctx.phase()) {
        inst.log(
            Category::Error,
            &format!(
                "{name}: not allowed in state {}",
                inst.ctx.phase().name(inst.ctx.logger.version())
            ),
        );
        return fmi2Status_fmi2Error;
    }
    inst.log(Category::Calls, name);
    match catch_unwind(AssertUnwindSafe(|| body(&mut *inst))) {
        Ok(Ok(())) => fmi2Status_fmi2OK,
        Ok(Err(Failure::Refused(m))) => {
            inst.log(Category::Error, &format!("{name}: {m}"));
            fmi2Status_fmi2Error
        }
        Ok(Err(Failure::Failed(m))) => {
            inst.log(Category::Error, &format!("{name}: {m}"));
            inst.set_phase(Phase::Error);
            fmi2Status_fmi2Error
        }
        Err(panic) => {
            let why = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            // The instance may be inconsistent now: only fmi2FreeInstance is allowed.
            inst.set_phase(Phase::Fatal);
            inst.log(Category::Fatal, &format!("{name}: internal error: {why}"));
            fmi2Status_fmi2Fatal
        }
    }
}

/// `n` elements at `p`, refusing a null pointer unless `n` is 0.
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Outcome<&'a [T]> {
    match (n, p.is_null()) {
        (0, _) => Ok(&[]),
        (_, true) => refuse(format!("{what} is NULL with {n} elements")),
        _ => Ok(std::slice::from_raw_parts(p, n)),
    }
}

/// `n` writable elements at `p`, refusing a null pointer unless `n` is 0.
pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Outcome<&'a mut [T]> {
    match (n, p.is_null()) {
        (0, _) => Ok(&mut []),
        (_, true) => refuse(format!("{what} is NULL with {n} elements")),
        _ => Ok(std::slice::from_raw_parts_mut(p, n)),
    }
}

/// The one element at `p`, refusing a null pointer.
pub(crate) unsafe fn out<'a, T>(p: *mut T, what: &str) -> Outcome<&'a mut T> {
    match p.as_mut() {
        Some(r) => Ok(r),
        None => refuse(format!("{what} is NULL")),
    }
}

/// fmi2GetTypesPlatform.
pub fn get_types_platform() -> *const c_char {
    fmi2TypesPlatform.as_ptr().cast()
}

/// fmi2GetVersion.
pub fn get_version() -> *const c_char {
    fmi2Version.as_ptr().cast()
}

/// fmi2SetDebugLogging.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guard::<M>(c, Function::SetDebugLogging, |inst| {
        debug_logging(inst, logging_on != 0, n_categories, categories)
    })
}

/// The body of fmi2SetDebugLogging and fmi3SetDebugLogging: the category names read, then
/// handed to the logger (an unknown one refused, nothing changed).
pub(crate) unsafe fn debug_logging<M: Model>(
    inst: &mut Instance<M>,
    on: bool,
    n_categories: usize,
    categories: *const fmi2String,
) -> Outcome {
    let ptrs = slice(categories, n_categories, "categories[]")?;
    let mut names = Vec::with_capacity(ptrs.len());
    for &p in ptrs {
        if p.is_null() {
            return refuse("a category name is NULL");
        }
        match CStr::from_ptr(p).to_str() {
            Ok(s) => names.push(s),
            Err(_) => return refuse("a category name is not UTF-8"),
        }
    }
    inst.ctx
        .logger
        .set_debug_logging(on, &names)
        .or_else(refuse)
}

/// fmi2Instantiate: the instance, or null after logging why not (through the master's logger
/// if it gave one).
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resources: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = catch_unwind(AssertUnwindSafe(|| {
        make::<M>(
            instance_name,
            fmu_type,
            guid,
            resources,
            functions,
            logging_on != 0,
        )
    }));
    match made {
        Ok(Some((inst, fallback))) => inst.register(fallback).unwrap_or(null_mut()),
        _ => null_mut(),
    }
}

unsafe fn make<M: Model>(
    name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resources: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: bool,
) -> Option<(Instance<M>, Logger)> {
    let inst_name = if name.is_null() {
        CString::new("(null)").expect("no NUL")
    } else {
        CStr::from_ptr(name).to_owned()
    };
    let logger = Logger::new(functions, inst_name.clone(), logging_on, M::LOG_CATEGORIES);
    // Errors only (they are always logged): the copy that carries messages about components
    // that are no live instance.
    let fallback = Logger::new(functions, inst_name, false, M::LOG_CATEGORIES);
    let interface = match fmu_type {
        x if x == fmi2Type_fmi2ModelExchange => Interface::ModelExchange,
        _ => Interface::CoSimulation,
    };
    let inst = Instance::<M>::new(logger, interface);
    let fail = |m: String| {
        inst.log(Category::Error, &format!("fmi2Instantiate: {m}"));
        None
    };
    if functions.is_null() {
        return None;
    }
    if name.is_null() {
        return fail("instanceName is NULL".into());
    }
    match fmu_type {
        x if x == fmi2Type_fmi2CoSimulation => {}
        x if x == fmi2Type_fmi2ModelExchange && M::DESCRIPTION.model_exchange => {}
        x if x == fmi2Type_fmi2ModelExchange => {
            return fail(format!(
                "fmuType = {fmu_type} (fmi2ModelExchange): this FMU implements Co-Simulation \
                 only"
            ))
        }
        _ => {
            return fail(format!(
                "fmuType = {fmu_type} is neither fmi2ModelExchange (0) nor fmi2CoSimulation (1)"
            ))
        }
    }
    let given = c_str_lossy(guid);
    if given != M::GUID {
        return fail(format!(
            "fmuGUID {given} is not this binary's GUID {}: the modelDescription.xml the \
             master read belongs to another build of the FMU",
            M::GUID
        ));
    }
    // The glue's FMUs need no resources, so the location (with or without a trailing slash,
    // maybe percent-encoded) is only reported.
    inst.log(
        Category::Events,
        &format!(
            "instantiated; fmuResourceLocation = {} (not used)",
            c_str_lossy(resources)
        ),
    );
    Some((inst, fallback))
}

/// fmi2FreeInstance: frees the instance and the states the master did not free (nothing could
/// free them after this call). A null component is ignored (FMI 2.0 §2.1.5); any other that
/// is no live instance (a second free) is refused with a message, and nothing is freed.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    release::<M>(c, "fmi2FreeInstance")
}

/// fmi2FreeInstance and fmi3FreeInstance (`name`, as logged).
pub(crate) unsafe fn release<M: Model>(c: fmi2Component, name: &str) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        match Instance::<M>::from_component(c) {
            Ok(inst) => inst.log(Category::Calls, name),
            Err(why) => return Instance::<M>::log_stray(name, c, why),
        }
        if let Err(why) = Instance::<M>::free(c) {
            // Freed by another thread between the two lines: the master's race, no harm done.
            Instance::<M>::log_stray(name, c, why);
        }
    }));
}

/// fmi2SetupExperiment. The tolerance is not used: models of the glue step exactly or by
/// their own error control.
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    guard::<M>(c, Function::SetupExperiment, |inst| {
        inst.setup_experiment(start_time, (stop_time_defined != 0).then_some(stop_time))
    })
}

/// fmi2EnterInitializationMode.
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, Function::EnterInitializationMode, |inst| {
        inst.enter_initialization_mode()
    })
}

/// fmi2ExitInitializationMode.
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, Function::ExitInitializationMode, |inst| {
        inst.exit_initialization_mode()
    })
}

/// fmi2Terminate.
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, Function::Terminate, |inst| {
        inst.set_phase(Phase::Terminated);
        Ok(())
    })
}

/// fmi2Reset.
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, Function::Reset, |inst| {
        inst.reset();
        Ok(())
    })
}

/// fmi2DoStep (synchronous: never fmi2Pending).
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
) -> fmi2Status {
    guard::<M>(c, Function::DoStep, |inst| {
        inst.do_step(current_communication_point, communication_step_size)
    })
}

/// fmi2CancelStep: there is never a step to cancel.
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, Function::CancelStep, |_| {
        refuse("no step to cancel: fmi2DoStep is synchronous (canRunAsynchronuously=false)")
    })
}

/// fmi2GetRealOutputDerivatives: not provided.
pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    guard::<M>(c, Function::GetRealOutputDerivatives, |_| {
        refuse("output derivatives are not provided (maxOutputDerivativeOrder=0)")
    })
}

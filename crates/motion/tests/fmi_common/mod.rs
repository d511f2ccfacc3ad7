//! Just enough of a master to drive this crate's exported fmi2 functions in process: callbacks
//! that record what the FMU logs, and instantiation. Each test binary links one FMU's rlib.

#![allow(dead_code)] // each test file uses its own part of this

use std::ffi::{c_char, c_int, CStr};
use std::ptr::null_mut;
use std::sync::Mutex;

use fmi2_export::fmi_sys::fmi2::*;

/// Every message logged, with its instance name, as printf would print it.
pub static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

extern "C" {
    fn snprintf(buf: *mut c_char, n: usize, fmt: *const c_char, ...) -> c_int;
}

/// The logger with only its fixed arguments: the glue escapes `%` and passes no variadic ones.
unsafe extern "C" fn record(
    _: fmi2ComponentEnvironment,
    instance: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    message: fmi2String,
) {
    let mut buf = vec![0 as c_char; 4096];
    snprintf(buf.as_mut_ptr(), buf.len(), message);
    let text = CStr::from_ptr(buf.as_ptr()).to_string_lossy().into_owned();
    let name = CStr::from_ptr(instance).to_string_lossy().into_owned();
    LOG.lock().unwrap().push(format!("{name}: {text}"));
}

/// The callbacks a test passes to fmi2Instantiate.
pub fn callbacks() -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    // SAFETY: called without variadic arguments, the fixed ones are passed alike on the
    // platforms the project builds for.
    let logger: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record)
    });
    fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

/// The messages logged by instance `name` so far.
pub fn messages(name: &str) -> Vec<String> {
    let prefix = format!("{name}: ");
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|m| m.starts_with(&prefix))
        .cloned()
        .collect()
}

/// fmi2OK.
pub const OK: fmi2Status = fmi2Status_fmi2OK;
/// fmi2Error.
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

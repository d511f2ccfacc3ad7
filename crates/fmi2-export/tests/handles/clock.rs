//! The clock test FMU (no variables: its state is the glue's time), its exported C functions, a
//! logger that keeps every message with its instance name, and the helpers the probes share.

use std::ffi::CStr;
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi2_export::fmi_sys::fmi2::*;
use fmi2_export::{export_fmi2, Context, Description, Fields, Model, Outcome, Snapshot};

/// The FMU's GUID.
pub const GUID: &str = "{00000000-0000-0000-0000-0000000000c1}";

/// The model: nothing but the glue's clock (no parameters, inputs or outputs).
#[derive(Default)]
pub struct Clock((), ());

impl Model for Clock {
    const DESCRIPTION: Description = Description {
        guid: GUID,
        model_identifier: "Clock",
        variables: &[],
        log_categories: &["logStatusError", "logAll"],
        model_exchange: false,
        continuous_states: 0,
        event_indicators: 0,
        fmi3_time: 9999,
        fmi3_arrays: &[],
    };
    const STATE_MAGIC: [u8; 8] = *b"CLOCKSTA";
    const STATE_FORMAT_VERSION: u32 = 1;
    const FIELDS: Fields<Self> = &[];
    type Parameters = ();
    type Inputs = ();
    type Outputs = ();
    type Snapshot = ();

    fn parameters(&mut self) -> &mut () {
        &mut self.0
    }

    fn inputs(&mut self) -> &mut () {
        &mut self.1
    }

    fn outputs(&mut self, _: &Context) -> Outcome<()> {
        Ok(())
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _: f64, _: f64) -> Outcome {
        Ok(())
    }

    fn snapshot(&self, _: &Context) {}

    fn restore(&mut self, _: &Context, _: &Snapshot<()>) -> Outcome {
        Ok(())
    }
}

export_fmi2!(Clock);

/// Every message logged: (instance name, message).
pub static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

/// The logger with only its fixed arguments (the glue passes no variadic ones, and escapes
/// `%` as `%%`).
unsafe extern "C" fn record(
    _: fmi2ComponentEnvironment,
    name: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    message: fmi2String,
) {
    let name = CStr::from_ptr(name).to_string_lossy().into_owned();
    let text = CStr::from_ptr(message).to_string_lossy().replace("%%", "%");
    LOG.lock()
        .unwrap_or_else(|e| e.into_inner())
        .push((name, text));
}

/// Callbacks whose logger is [`record`].
pub fn callbacks() -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    // SAFETY: see `record`.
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

/// fmi2OK.
pub const OK: fmi2Status = fmi2Status_fmi2OK;
/// fmi2Error.
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// An instance named `name`, initialised, at time 0.
pub fn instance(name: &str) -> fmi2Component {
    let name = std::ffi::CString::new(name).unwrap();
    let guid = std::ffi::CString::new(GUID).unwrap();
    let cb = callbacks();
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        c
    }
}

/// The instance's time (its last successful communication point).
pub fn time(c: fmi2Component) -> f64 {
    let mut t = f64::NAN;
    let kind = fmi2StatusKind_fmi2LastSuccessfulTime;
    assert_eq!(unsafe { fmi2GetRealStatus(c, kind, &mut t) }, OK);
    t
}

/// The state of `c` now.
pub fn get_state(c: fmi2Component) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, OK);
    assert!(!s.is_null());
    s
}

/// The messages logged since the last call, forgotten.
pub fn take_log() -> Vec<(String, String)> {
    std::mem::take(&mut *LOG.lock().unwrap_or_else(|e| e.into_inner()))
}

/// Asserts `status` is fmi2Error and that exactly `expected` was logged, under `instance`.
pub fn expect_refusal(status: fmi2Status, instance: &str, expected: &str) {
    let log = take_log();
    assert_eq!(status, ERROR, "log: {log:?}");
    assert_eq!(log, [(instance.to_string(), expected.to_string())]);
}

//! A minimal master for the FMI tests: calls the exported functions through the rlib and
//! records every log message, formatted by the C library's printf as a C master would.
#![allow(dead_code)]

use std::ffi::{c_char, c_int, CStr, CString};
use std::sync::Mutex;

use flexible_link_piezo::*;
use flexible_link_piezo::{vr, GUID};
use fmi_sys::fmi2::*;

extern "C" {
    fn snprintf(buf: *mut c_char, n: usize, fmt: *const c_char, ...) -> c_int;
}

#[derive(Clone, Debug)]
pub struct Message {
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

#[derive(Default)]
pub struct Recorder {
    pub messages: Mutex<Vec<Message>>,
}

/// The logger callback. FMI's typedef is variadic, which stable Rust cannot define; this
/// function takes only the fixed arguments, which every supported C ABI passes the same way,
/// and the FMU never passes variadic arguments (its messages are pre-formatted).
unsafe extern "C" fn record(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let recorder = &*(env as *const Recorder);
    let mut buf = vec![0 as c_char; 4096];
    snprintf(buf.as_mut_ptr(), buf.len(), message);
    let text = CStr::from_ptr(buf.as_ptr()).to_string_lossy().into_owned();
    let category = CStr::from_ptr(category).to_string_lossy().into_owned();
    recorder.messages.lock().unwrap().push(Message {
        status,
        category,
        text,
    });
}

pub fn callbacks(recorder: &Recorder) -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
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
        componentEnvironment: recorder as *const Recorder as *mut _,
    }
}

/// Every output's value reference, in the description's order.
pub const OUTS: [u32; 5] = [
    vr::STRAIN,
    vr::TIP_DEFLECTION,
    vr::MOTOR_ANGLE,
    vr::MOTOR_SPEED,
    vr::ACTUATOR_MOMENT,
];

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// One instance with its recorder; freed on drop.
pub struct Fmu {
    pub c: fmi2Component,
    pub recorder: Box<Recorder>,
}

impl Fmu {
    pub fn instantiate(name: &str, logging_on: bool) -> Fmu {
        Self::try_instantiate(name, GUID, c"file:///tmp/flp%20res/", logging_on)
            .expect("instantiation")
    }

    pub fn new() -> Fmu {
        Self::instantiate("test", false)
    }

    pub fn try_instantiate(
        name: &str,
        guid: &str,
        resources: &CStr,
        logging_on: bool,
    ) -> Result<Fmu, Vec<Message>> {
        let recorder = Box::new(Recorder::default());
        let functions = callbacks(&recorder);
        let name = CString::new(name).unwrap();
        let guid = CString::new(guid).unwrap();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                &functions,
                0,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            Err(recorder.messages.lock().unwrap().clone())
        } else {
            Ok(Fmu { c, recorder })
        }
    }

    /// Instantiated → initialised, starting at t = 0.
    pub fn initialized() -> Fmu {
        let f = Fmu::new();
        f.init();
        f
    }

    pub fn init(&self) {
        unsafe {
            assert_eq!(fmi2SetupExperiment(self.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(self.c), OK);
            assert_eq!(
                fmi2ExitInitializationMode(self.c),
                OK,
                "{:?}",
                self.messages()
            );
        }
    }

    pub fn messages(&self) -> Vec<Message> {
        self.recorder.messages.lock().unwrap().clone()
    }

    pub fn clear(&self) {
        self.recorder.messages.lock().unwrap().clear();
    }

    /// Asserts `status` is fmi2Error and that an error message containing every one of
    /// `words` was logged since the last check.
    pub fn expect_error(&self, status: fmi2Status, words: &[&str]) {
        let msgs = self.messages();
        self.clear();
        assert_eq!(status, ERROR, "expected fmi2Error; log: {msgs:?}");
        assert!(
            msgs.iter().any(|m| m.status == ERROR
                && m.category == "logStatusError"
                && words.iter().all(|w| m.text.contains(w))),
            "no error message containing {words:?}; log: {msgs:?}"
        );
    }

    pub fn set_real(&self, vr: u32, x: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
    }

    pub fn set_integer(&self, vr: u32, x: i32) -> fmi2Status {
        unsafe { fmi2SetInteger(self.c, &vr, 1, &x) }
    }

    pub fn set_boolean(&self, vr: u32, x: bool) -> fmi2Status {
        let b = x as fmi2Boolean;
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }
    }

    pub fn get_real(&self, vr: u32) -> f64 {
        let mut x = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut x) };
        assert_eq!(s, OK, "fmi2GetReal({vr}): {:?}", self.messages());
        x
    }

    pub fn try_get_real(&self, vr: u32) -> (fmi2Status, f64) {
        let mut x = f64::NAN;
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut x) };
        (s, x)
    }

    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) }
    }
}

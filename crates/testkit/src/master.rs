//! A minimal in-process master: calls the plant's exported `fmi2…` functions through the rlib,
//! as a C master would through the shared library, and reads back what the FMU logged.

use std::ffi::{CStr, CString};

use flexible_link_piezo::{
    fmi2DoStep, fmi2EnterInitializationMode, fmi2ExitInitializationMode, fmi2FreeInstance,
    fmi2GetReal, fmi2Instantiate, fmi2SetBoolean, fmi2SetInteger, fmi2SetReal, fmi2SetupExperiment,
    vr, GUID,
};
use fmi_sys::fmi2::{
    fmi2Boolean, fmi2Component, fmi2Status, fmi2Status_fmi2Error, fmi2Status_fmi2OK,
    fmi2Type_fmi2CoSimulation,
};

use crate::recorder::{self, Message};

/// Every output's value reference, in the description's order.
pub const OUTPUTS: [u32; 5] = [
    vr::STRAIN,
    vr::TIP_DEFLECTION,
    vr::MOTOR_ANGLE,
    vr::MOTOR_SPEED,
    vr::ACTUATOR_MOMENT,
];

/// fmi2OK.
pub const OK: fmi2Status = fmi2Status_fmi2OK;
/// fmi2Error.
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The resource location the helpers pass (a percent-encoded space, as masters write it).
pub const RESOURCES: &CStr = c"file:///tmp/flp%20res/";

/// One Co-Simulation instance under a unique name; freed on drop.
pub struct Fmu {
    /// The instance handle, for calling the exported functions directly.
    pub c: fmi2Component,
    /// The name it was instantiated with (unique in the process), under which it logs.
    pub name: String,
}

impl Fmu {
    /// An instance named after `prefix` (made unique), logging categories on or off.
    ///
    /// # Panics
    /// If the FMU refuses, with what it logged.
    pub fn instantiate(prefix: &str, logging_on: bool) -> Fmu {
        Self::try_instantiate(prefix, GUID, RESOURCES, logging_on)
            .unwrap_or_else(|log| panic!("fmi2Instantiate refused: {log:?}"))
    }

    /// An instance with logging off.
    #[allow(clippy::new_without_default)] // an FFI call, not a plain value
    pub fn new() -> Fmu {
        Self::instantiate("test", false)
    }

    /// fmi2Instantiate with the given GUID and resource location; the messages it logged if
    /// it refused.
    pub fn try_instantiate(
        prefix: &str,
        guid: &str,
        resources: &CStr,
        logging_on: bool,
    ) -> Result<Fmu, Vec<Message>> {
        let name = recorder::unique_name(prefix);
        let functions = recorder::callbacks();
        let c_name = CString::new(name.as_str()).expect("no NUL in an instance name");
        let guid = CString::new(guid).expect("no NUL in a GUID");
        // SAFETY: valid NUL-terminated strings and callbacks that outlive the call (the FMU
        // copies what it keeps).
        let c = unsafe {
            fmi2Instantiate(
                c_name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                &functions,
                0,
                logging_on as fmi2Boolean,
            )
        };
        if c.is_null() {
            let log = recorder::messages(&name);
            recorder::forget(&name);
            Err(log)
        } else {
            Ok(Fmu { c, name })
        }
    }

    /// Instantiated and initialised, starting at t = 0.
    pub fn initialized() -> Fmu {
        let f = Fmu::new();
        f.init();
        f
    }

    /// Setup (t = 0, no stop time), enter and exit initialisation; asserts each is fmi2OK.
    pub fn init(&self) {
        // SAFETY: a live instance.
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

    /// Every message logged since instantiation or the last [`clear`](Self::clear).
    pub fn messages(&self) -> Vec<Message> {
        recorder::messages(&self.name)
    }

    /// Forgets the messages logged so far.
    pub fn clear(&self) {
        recorder::truncate(&self.name, 0);
    }

    /// Asserts `status` is fmi2Error and that an error message containing every one of
    /// `words` was logged since the last check (then forgets the messages).
    pub fn expect_error(&self, status: fmi2Status, words: &[&str]) {
        let msgs = self.messages();
        self.clear();
        assert_eq!(status, ERROR, "expected fmi2Error; log: {msgs:?}");
        assert!(
            msgs.iter()
                .any(|m| m.is_error() && words.iter().all(|w| m.text.contains(w))),
            "no error message containing {words:?}; log: {msgs:?}"
        );
    }

    /// fmi2SetReal of one value.
    pub fn set_real(&self, vr: u32, x: f64) -> fmi2Status {
        // SAFETY: a live instance and one-element arrays.
        unsafe { fmi2SetReal(self.c, &vr, 1, &x) }
    }

    /// fmi2SetInteger of one value.
    pub fn set_integer(&self, vr: u32, x: i32) -> fmi2Status {
        // SAFETY: as above.
        unsafe { fmi2SetInteger(self.c, &vr, 1, &x) }
    }

    /// fmi2SetBoolean of one value.
    pub fn set_boolean(&self, vr: u32, x: bool) -> fmi2Status {
        let b = x as fmi2Boolean;
        // SAFETY: as above.
        unsafe { fmi2SetBoolean(self.c, &vr, 1, &b) }
    }

    /// fmi2GetReal of one value, asserting fmi2OK.
    pub fn get_real(&self, vr: u32) -> f64 {
        let (s, x) = self.try_get_real(vr);
        assert_eq!(s, OK, "fmi2GetReal({vr}): {:?}", self.messages());
        x
    }

    /// fmi2GetReal of one value and its status (NaN if it wrote none).
    pub fn try_get_real(&self, vr: u32) -> (fmi2Status, f64) {
        let mut x = f64::NAN;
        // SAFETY: as above.
        let s = unsafe { fmi2GetReal(self.c, &vr, 1, &mut x) };
        (s, x)
    }

    /// fmi2DoStep from `t` over `h` (noSetFMUStatePriorToCurrentPoint = true).
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: the handle came from fmi2Instantiate and is freed once.
        unsafe { fmi2FreeInstance(self.c) };
        recorder::forget(&self.name);
    }
}

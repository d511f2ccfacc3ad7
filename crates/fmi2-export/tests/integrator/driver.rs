//! One instance of the integrator FMU driven through its C functions, with the messages it
//! logged read back through the recorder (each instance under its own name, so the tests run in
//! parallel).

use std::ffi::CString;
use std::ptr::null;

use fmi2_export::fmi_sys::fmi2::*;

// The C functions export_fmi2! defines in `model`, and the GUID.
use crate::model::*;

/// fmi2OK.
pub const OK: fmi2Status = fmi2Status_fmi2OK;
/// fmi2Error.
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// One instance and the name its messages are logged under.
pub struct Fmu {
    /// The instance.
    pub c: fmi2Component,
    name: String,
}

impl Fmu {
    /// An instance for Co-Simulation, instantiated.
    pub fn new() -> Fmu {
        let name = fmi2_recorder::unique_name("integrator");
        let c_name = CString::new(name.as_str()).unwrap();
        let guid = CString::new(GUID).unwrap();
        let cb = fmi2_recorder::callbacks();
        let c = unsafe {
            fmi2Instantiate(
                c_name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Fmu { c, name }
    }

    /// An instance set up for [0, 10] s and initialised.
    pub fn initialized() -> Fmu {
        let f = Fmu::new();
        unsafe {
            assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 10.0), OK);
            assert_eq!(fmi2EnterInitializationMode(f.c), OK);
            assert_eq!(fmi2ExitInitializationMode(f.c), OK);
        }
        f
    }

    /// fmi2SetReal of one value.
    pub fn set_real(&self, r: u32, x: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.c, &r, 1, &x) }
    }

    /// fmi2GetReal of one value, which must succeed.
    pub fn get_real(&self, r: u32) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.c, &r, 1, &mut x) }, OK);
        x
    }

    /// fmi2DoStep from `t` over `h`.
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.c, t, h, 1) }
    }

    /// The last message this instance logged, and its log cleared.
    pub fn last_message(&self) -> String {
        let last = fmi2_recorder::texts(&self.name).pop().unwrap_or_default();
        fmi2_recorder::truncate(&self.name, 0);
        last
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.c) };
        fmi2_recorder::forget(&self.name);
    }
}

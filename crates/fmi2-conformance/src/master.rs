//! The in-process master every test drives an FMU with: one instance (Co-Simulation, or Model
//! Exchange through [`Fmu::try_instantiate_as`] and the calls of `exchange.rs`) called
//! through a [`Functions`] table (an FMU crate's exports or a loaded library, the same calls a
//! C master makes), logging through the recorder under a unique name.

use std::ffi::{CStr, CString};
use std::ptr::null_mut;

use fmi_sys::fmi2::*;

use crate::recorder::{self, Message};
use crate::Functions;

/// fmi2OK.
pub const OK: fmi2Status = fmi2Status_fmi2OK;
/// fmi2Error.
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The resource location instances get unless told otherwise (a percent-encoded space, as
/// masters write it; the project's FMUs read no resources).
pub const RESOURCES: &CStr = c"file:///tmp/fmu%20res/";

/// One instance under a unique name; freed on drop.
pub struct Fmu {
    /// The instance handle, for calling the functions directly.
    pub c: fmi2Component,
    /// The name it was instantiated with (unique in the process), under which it logs.
    pub name: String,
    /// The functions it is driven through.
    pub api: &'static Functions,
}

impl Fmu {
    /// fmi2Instantiate (Co-Simulation, not visible) under a unique name made from `prefix`; the
    /// messages the FMU logged if it refused.
    pub fn try_instantiate(
        api: &'static Functions,
        prefix: &str,
        guid: &str,
        resources: &CStr,
        logging_on: bool,
    ) -> Result<Fmu, Vec<Message>> {
        Self::try_instantiate_as(
            api,
            fmi2Type_fmi2CoSimulation,
            prefix,
            guid,
            resources,
            logging_on,
        )
    }

    /// fmi2Instantiate of `fmu_type` (fmi2ModelExchange or fmi2CoSimulation), otherwise as
    /// [`Fmu::try_instantiate`].
    pub fn try_instantiate_as(
        api: &'static Functions,
        fmu_type: fmi2Type,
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
            fmi!(api.fmi2Instantiate)(
                c_name.as_ptr(),
                fmu_type,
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
            Ok(Fmu { c, name, api })
        }
    }

    /// An instance with logging off.
    ///
    /// # Panics
    /// If the FMU refuses, with what it logged.
    pub fn instantiate(api: &'static Functions, guid: &str, prefix: &str) -> Fmu {
        Self::try_instantiate(api, prefix, guid, RESOURCES, false)
            .unwrap_or_else(|log| panic!("fmi2Instantiate({prefix}) refused: {log:?}"))
    }

    /// fmi2Instantiate as Model Exchange (not visible, logging off) under a unique name made
    /// from `prefix`; panics with the FMU's messages if it refused.
    pub fn instantiate_model_exchange(api: &'static Functions, guid: &str, prefix: &str) -> Fmu {
        Self::try_instantiate_as(api, fmi2Type_fmi2ModelExchange, prefix, guid, c"", false)
            .unwrap_or_else(|log| {
                panic!("fmi2Instantiate({prefix}, ModelExchange) refused: {log:?}")
            })
    }

    /// Setup (t = 0, no stop time), enter and exit initialisation; asserts each is fmi2OK.
    pub fn init(&self) {
        assert_eq!(self.initialise(&[]), OK, "{:?}", self.messages());
    }

    /// Setup (t = 0, no stop time) and initialisation with the Real `params` set, asserting
    /// those are fmi2OK; the status of fmi2ExitInitializationMode.
    pub fn initialise(&self, params: &[(u32, f64)]) -> fmi2Status {
        let api = self.api;
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                fmi!(api.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, 0, 0.0),
                OK,
                "fmi2SetupExperiment: {:?}",
                self.messages()
            );
            assert_eq!(
                fmi!(api.fmi2EnterInitializationMode)(self.c),
                OK,
                "fmi2EnterInitializationMode: {:?}",
                self.messages()
            );
        }
        for &(v, x) in params {
            assert_eq!(
                self.set_real(v, x),
                OK,
                "vr {v} = {x}: {:?}",
                self.messages()
            );
        }
        // SAFETY: as above.
        unsafe { fmi!(api.fmi2ExitInitializationMode)(self.c) }
    }

    /// Initialisation with the Real `bad` set is refused at fmi2ExitInitializationMode with a
    /// log naming every one of `names`; the instance stays in initialization mode, so setting
    /// `fix` there lets fmi2ExitInitializationMode succeed and a 1 ms step run. This is the
    /// "refused, not failed" contract of a parameter check the description's bounds cannot make.
    #[track_caller]
    pub fn refused_then_corrected(&self, bad: &[(u32, f64)], names: &[&str], fix: &[(u32, f64)]) {
        assert_eq!(self.initialise(bad), ERROR, "{:?}", self.messages());
        let log = self.log();
        for n in names {
            assert!(log.contains(n), "{n} not in {log}");
        }
        for &(v, x) in fix {
            assert_eq!(
                self.set_real(v, x),
                OK,
                "vr {v} = {x}: {:?}",
                self.messages()
            );
        }
        let api = self.api;
        // SAFETY: a live instance.
        let exit = unsafe { fmi!(api.fmi2ExitInitializationMode)(self.c) };
        assert_eq!(exit, OK, "after the correction: {:?}", self.messages());
        assert_eq!(self.step(0.0, 1e-3), OK, "{:?}", self.messages());
    }

    /// Every message logged since instantiation or the last [`clear`](Self::clear).
    pub fn messages(&self) -> Vec<Message> {
        recorder::messages(&self.name)
    }

    /// The texts of [`messages`](Self::messages), one per line.
    pub fn log(&self) -> String {
        recorder::texts(&self.name).join("\n")
    }

    /// Forgets the messages logged so far.
    pub fn clear(&self) {
        recorder::truncate(&self.name, 0);
    }

    /// Asserts `status` is fmi2Error and that an error message containing every one of
    /// `words` was logged since the last check (then forgets the messages).
    #[track_caller]
    pub fn expect_error(&self, status: fmi2Status, words: &[&str]) {
        let msgs = self.messages();
        self.clear();
        assert_eq!(
            status, ERROR,
            "expected fmi2Error ({words:?}); log: {msgs:?}"
        );
        assert!(
            msgs.iter()
                .any(|m| m.is_error() && words.iter().all(|w| m.text.contains(w))),
            "no error message containing {words:?}; log: {msgs:?}"
        );
    }

    /// fmi2SetReal of one value.
    pub fn set_real(&self, vr: u32, x: f64) -> fmi2Status {
        let api = self.api;
        // SAFETY: a live instance and one-element arrays.
        unsafe { fmi!(api.fmi2SetReal)(self.c, &vr, 1, &x) }
    }

    /// fmi2SetInteger of one value.
    pub fn set_integer(&self, vr: u32, x: i32) -> fmi2Status {
        let api = self.api;
        // SAFETY: as above.
        unsafe { fmi!(api.fmi2SetInteger)(self.c, &vr, 1, &x) }
    }

    /// fmi2SetBoolean of one value.
    pub fn set_boolean(&self, vr: u32, x: bool) -> fmi2Status {
        let api = self.api;
        let b = x as fmi2Boolean;
        // SAFETY: as above.
        unsafe { fmi!(api.fmi2SetBoolean)(self.c, &vr, 1, &b) }
    }

    /// fmi2GetReal of one value, asserting fmi2OK.
    #[track_caller]
    pub fn get_real(&self, vr: u32) -> f64 {
        let (s, x) = self.try_get_real(vr);
        assert_eq!(s, OK, "fmi2GetReal({vr}): {:?}", self.messages());
        x
    }

    /// fmi2GetReal of one value and its status (NaN if it wrote none).
    pub fn try_get_real(&self, vr: u32) -> (fmi2Status, f64) {
        let api = self.api;
        let mut x = f64::NAN;
        // SAFETY: as above.
        let s = unsafe { fmi!(api.fmi2GetReal)(self.c, &vr, 1, &mut x) };
        (s, x)
    }

    /// fmi2GetReal of several values, asserting fmi2OK.
    #[track_caller]
    pub fn get_reals(&self, vrs: &[u32]) -> Vec<f64> {
        let api = self.api;
        let mut x = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let s = unsafe { fmi!(api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), x.as_mut_ptr()) };
        assert_eq!(s, OK, "fmi2GetReal({vrs:?}): {:?}", self.messages());
        x
    }

    /// fmi2GetInteger of one value, asserting fmi2OK.
    #[track_caller]
    pub fn get_integer(&self, vr: u32) -> i32 {
        let api = self.api;
        let mut x = 0;
        // SAFETY: one-element arrays.
        let s = unsafe { fmi!(api.fmi2GetInteger)(self.c, &vr, 1, &mut x) };
        assert_eq!(s, OK, "fmi2GetInteger({vr}): {:?}", self.messages());
        x
    }

    /// fmi2DoStep from `t` over `h` (noSetFMUStatePriorToCurrentPoint = true).
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        let api = self.api;
        // SAFETY: a live instance.
        unsafe { fmi!(api.fmi2DoStep)(self.c, t, h, 1) }
    }

    /// fmi2GetFMUstate into a new state, asserting fmi2OK.
    #[track_caller]
    pub fn get_state(&self) -> fmi2FMUstate {
        let api = self.api;
        let mut s = null_mut();
        // SAFETY: a live instance and a NULL state pointer to fill.
        let status = unsafe { fmi!(api.fmi2GetFMUstate)(self.c, &mut s) };
        assert_eq!(status, OK, "fmi2GetFMUstate: {:?}", self.messages());
        s
    }

    /// fmi2SetFMUstate.
    // The state handle is opaque to the master: only the FMU reads through it, and it must
    // check it first (the handle probes pass it forged ones on purpose).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        let api = self.api;
        // SAFETY: the FMU checks the state handle it is given.
        unsafe { fmi!(api.fmi2SetFMUstate)(self.c, s) }
    }

    /// fmi2FreeFMUstate, asserting fmi2OK and that the handle was set to NULL.
    #[track_caller]
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        let api = self.api;
        // SAFETY: as above.
        let status = unsafe { fmi!(api.fmi2FreeFMUstate)(self.c, &mut s) };
        assert_eq!(status, OK, "fmi2FreeFMUstate: {:?}", self.messages());
        assert!(s.is_null(), "fmi2FreeFMUstate left the handle set");
    }

    /// The bytes of state `s` (fmi2SerializedFMUstateSize then fmi2SerializeFMUstate),
    /// asserting fmi2OK.
    #[track_caller]
    // The state handle is opaque to the master: only the FMU reads through it, and it must
    // check it first (the handle probes pass it forged ones on purpose).
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let api = self.api;
        let mut n = 0;
        // SAFETY: a state of this instance and a buffer of the size it gave.
        unsafe {
            let status = fmi!(api.fmi2SerializedFMUstateSize)(self.c, s, &mut n);
            assert_eq!(
                status,
                OK,
                "fmi2SerializedFMUstateSize: {:?}",
                self.messages()
            );
            let mut bytes = vec![0u8; n];
            let status = fmi!(api.fmi2SerializeFMUstate)(self.c, s, bytes.as_mut_ptr().cast(), n);
            assert_eq!(status, OK, "fmi2SerializeFMUstate: {:?}", self.messages());
            bytes
        }
    }

    /// fmi2DeSerializeFMUstate of `bytes`: the status and the state (NULL when refused).
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let api = self.api;
        let mut s = null_mut();
        // SAFETY: a buffer of bytes.len() bytes.
        let status = unsafe {
            fmi!(api.fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
        };
        (status, s)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let api = self.api;
        // SAFETY: the handle came from fmi2Instantiate and is freed once.
        unsafe { fmi!(api.fmi2FreeInstance)(self.c) };
        recorder::forget(&self.name);
    }
}

//! The FMI 3.0 layer without the plant: an integrator FMU, y' = u with y(0) = 0, exported by
//! `export_fmi2!` (which emits the FMI 3.0 functions too) in this test binary and driven
//! through its `fmi3…` C functions. Its variables: input `u`, output `y`, tunable parameter
//! `gain`, the calculated parameters `w[1..3]` = k · gain (an FMI 3.0 array of vr 3), Integer
//! `repeat` in [1, 3], Boolean `flag`; `time` is vr 9.

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi2_export::fmi_sys::fmi2::*;
use fmi2_export::fmi_sys::fmi3::*;
use fmi2_export::{
    export_fmi2, Causality, Context, Description, Field, Fields, Model, Outcome, Snapshot, Start,
    Type, Variability, Variable,
};
use serde::{Deserialize, Serialize};

const GUID: &str = "{00000000-0000-0000-0000-0000000000f3}";

const fn var(name: &'static str, vr: u32, ty: Type, c: Causality, v: Variability) -> Variable {
    Variable {
        name,
        vr,
        ty,
        causality: c,
        variability: v,
        start: Start::None,
        min: None,
        max: None,
    }
}

use Causality::{CalculatedParameter, Input, Output, Parameter};
use Variability::{Continuous, Fixed, Tunable};

const VARIABLES: &[Variable] = &[
    Variable {
        start: Start::Real(0.0),
        ..var("u", 1, Type::Real, Input, Continuous)
    },
    var("y", 2, Type::Real, Output, Continuous),
    var("w[1]", 3, Type::Real, CalculatedParameter, Fixed),
    var("w[2]", 4, Type::Real, CalculatedParameter, Fixed),
    var("w[3]", 5, Type::Real, CalculatedParameter, Fixed),
    Variable {
        start: Start::Real(1.0),
        min: Some(0.0),
        max: Some(10.0),
        ..var("gain", 6, Type::Real, Parameter, Tunable)
    },
    Variable {
        start: Start::Integer(1),
        min: Some(1.0),
        max: Some(3.0),
        ..var("repeat", 7, Type::Integer, Parameter, Fixed)
    },
    Variable {
        start: Start::Boolean(false),
        ..var("flag", 8, Type::Boolean, Parameter, Fixed)
    },
];

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Params {
    gain: f64,
    repeat: i32,
    flag: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    params: Params,
    u: f64,
    y: f64,
}

#[derive(Debug)]
struct Integrator(State);

impl Default for Integrator {
    fn default() -> Self {
        Integrator(State {
            params: Params {
                gain: 1.0,
                repeat: 1,
                flag: false,
            },
            u: 0.0,
            y: 0.0,
        })
    }
}

fn element(m: &mut Integrator, k: f64) -> Outcome<f64> {
    Ok(k * m.0.params.gain)
}

const FIELDS: Fields<Integrator> = &[
    (
        1,
        Field::Input {
            value: |u| u,
            rate: None,
        },
    ),
    (2, Field::Output(|y| *y)),
    (3, Field::Calculated(|m, _| element(m, 1.0))),
    (4, Field::Calculated(|m, _| element(m, 2.0))),
    (5, Field::Calculated(|m, _| element(m, 3.0))),
    (6, Field::Real(|p| &mut p.gain)),
    (7, Field::Integer(|p| &mut p.repeat)),
    (8, Field::Boolean(|p| &mut p.flag)),
];

impl Model for Integrator {
    const DESCRIPTION: Description = Description {
        guid: GUID,
        model_identifier: "Integrator3",
        variables: VARIABLES,
        log_categories: &["logEvents", "logCalls", "logStatusError", "logAll"],
        model_exchange: false,
        continuous_states: 0,
        event_indicators: 0,
        fmi3_time: 9,
        fmi3_arrays: &[(3, 3)],
    };
    const STATE_MAGIC: [u8; 8] = *b"INT3STAT";
    const STATE_FORMAT_VERSION: u32 = 1;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = Params;
    type Inputs = f64;
    type Outputs = f64;
    type Snapshot = State;

    fn parameters(&mut self) -> &mut Params {
        &mut self.0.params
    }

    fn inputs(&mut self) -> &mut f64 {
        &mut self.0.u
    }

    fn outputs(&mut self, _: &Context) -> Outcome<f64> {
        Ok(self.0.y)
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _: f64, h: f64) -> Outcome {
        self.0.y += self.0.u * h;
        Ok(())
    }

    fn snapshot(&self, _: &Context) -> State {
        self.0.clone()
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<State>) -> Outcome {
        self.0 = s.model.clone();
        Ok(())
    }
}

export_fmi2!(Integrator);

/// Every message logged: (status, category, message).
static LOG: Mutex<Vec<(fmi3Status, String, String)>> = Mutex::new(Vec::new());
/// One test at a time: they share LOG.
static SERIAL: Mutex<()> = Mutex::new(());

unsafe extern "C" fn record(
    _: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let category = CStr::from_ptr(category).to_string_lossy().into_owned();
    let text = CStr::from_ptr(message).to_string_lossy().into_owned();
    LOG.lock()
        .unwrap_or_else(|e| e.into_inner())
        .push((status, category, text));
}

fn take_log() -> Vec<String> {
    std::mem::take(&mut *LOG.lock().unwrap_or_else(|e| e.into_inner()))
        .into_iter()
        .map(|(_, _, m)| m)
        .collect()
}

fn logged(needle: &str) -> bool {
    take_log().iter().any(|m| m.contains(needle))
}

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

/// fmi3InstantiateCoSimulation with `token` and the two flags.
fn instantiate(token: &str, event_mode: bool, early_return: bool, n_iv: usize) -> fmi3Instance {
    let name = CString::new("int3").unwrap();
    let token = CString::new(token).unwrap();
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            true,
            event_mode,
            early_return,
            null(),
            n_iv,
            null_mut(),
            Some(record),
            None,
        )
    }
}

/// An instance in Step Mode from t = 0 (stop time 1) with u = 2.
fn stepping() -> fmi3Instance {
    let c = instantiate(GUID, false, false, 0);
    assert!(!c.is_null());
    into_step_mode(c)
}

/// `c`, just instantiated, taken into Step Mode from t = 0 (stop time 1) with u = 2.
fn into_step_mode(c: fmi3Instance) -> fmi3Instance {
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, 1.0),
            OK
        );
        assert_eq!(fmi3SetFloat64(c, [1].as_ptr(), 1, [2.0].as_ptr(), 1), OK);
        assert_eq!(fmi3ExitInitializationMode(c), OK);
    }
    c
}

/// fmi3DoStep's status and out-arguments (event handling, terminate, early return, time).
fn step(c: fmi3Instance, t: f64, h: f64) -> (fmi3Status, [bool; 3], f64) {
    let (mut e, mut term, mut early, mut last) = (true, true, true, f64::NAN);
    let s = unsafe { fmi3DoStep(c, t, h, false, &mut e, &mut term, &mut early, &mut last) };
    (s, [e, term, early], last)
}

fn get(c: fmi3Instance, vrs: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
    let mut out = vec![f64::NAN; n];
    let s = unsafe { fmi3GetFloat64(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
    (s, out)
}

#[test]
fn instantiation_checks_the_token_and_refuses_event_mode_and_intermediate_updates() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    take_log();
    assert!(instantiate("{wrong}", false, false, 0).is_null());
    assert!(logged("instantiationToken {wrong} is not this binary's"));
    assert!(instantiate(GUID, true, false, 0).is_null());
    assert!(logged("eventModeUsed = true"));
    assert!(instantiate(GUID, false, false, 2).is_null());
    assert!(logged("nRequiredIntermediateVariables = 2"));
    // Early return is only permitted: the FMU never takes it.
    let c = instantiate(GUID, false, true, 0);
    assert!(!c.is_null());
    assert!(logged("never returns early"));
    unsafe { fmi3FreeInstance(c) };
    let name = CString::new("me").unwrap();
    let token = CString::new(GUID).unwrap();
    let me = unsafe {
        fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            false,
            null_mut(),
            Some(record),
        )
    };
    assert!(me.is_null());
    assert!(logged("Co-Simulation only"));
}

#[test]
fn do_step_tells_the_truth_in_its_out_arguments() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let c = stepping();
    assert_eq!(step(c, 0.0, 0.25), (OK, [false; 3], 0.25));
    // y = u t in closed form, and time is readable as vr 9.
    assert_eq!(get(c, &[2, 9], 2), (OK, vec![0.5, 0.25]));
    // A step beyond the stop time is refused: the last successful time stays 0.25.
    take_log();
    assert_eq!(step(c, 0.25, 1.0), (ERROR, [false; 3], 0.25));
    assert!(logged(
        "fmi3DoStep: a step to 1.25 goes beyond stopTime = 1"
    ));
    // A null out-argument is refused before anything steps.
    let (mut e, mut t, mut early) = (false, false, false);
    let s = unsafe { fmi3DoStep(c, 0.25, 0.25, false, &mut e, &mut t, &mut early, null_mut()) };
    assert_eq!(s, ERROR);
    assert!(logged("lastSuccessfulTime is NULL"));
    assert_eq!(get(c, &[9], 1), (OK, vec![0.25]));
    unsafe {
        assert_eq!(fmi3EnterStepMode(c), ERROR);
        assert!(logged("there is no Event Mode to leave"));
        assert_eq!(fmi3Terminate(c), OK);
        fmi3FreeInstance(c);
    }
}

#[test]
fn an_array_is_one_value_reference_and_its_elements_are_no_variables() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let c = stepping();
    unsafe { assert_eq!(fmi3SetFloat64(c, [6].as_ptr(), 1, [2.0].as_ptr(), 1), OK) };
    assert_eq!(get(c, &[3, 2], 4), (OK, vec![2.0, 4.0, 6.0, 0.0]));
    take_log();
    assert_eq!(get(c, &[4], 1).0, ERROR);
    assert!(logged(
        "vr 4 is no variable of the FMI 3.0 description: w[2] is element 2 of the array w (vr 3)"
    ));
    assert_eq!(get(c, &[3], 2).0, ERROR);
    assert!(logged(
        "nValues = 2, but the 1 value references stand for 3 values"
    ));
    let mut i = [0i32];
    let s = unsafe { fmi3GetInt32(c, [3].as_ptr(), 1, i.as_mut_ptr(), 1) };
    assert_eq!(s, ERROR);
    assert!(logged("w (vr 3, an array) is a Float64, not a Int32"));
    let mut f = [0f32];
    let s = unsafe { fmi3GetFloat32(c, [2].as_ptr(), 1, f.as_mut_ptr(), 1) };
    assert_eq!(s, ERROR);
    assert!(logged("y (vr 2) is a Float64, not a Float32"));
    unsafe {
        assert_eq!(
            fmi3SetFloat64(c, [3].as_ptr(), 1, [1.0, 2.0, 3.0].as_ptr(), 3),
            ERROR
        );
        assert!(logged(
            "w[1] (vr 3) is CalculatedParameter and cannot be set"
        ));
        assert_eq!(fmi3SetFloat64(c, [9].as_ptr(), 1, [1.0].as_ptr(), 1), ERROR);
        assert!(logged("time (vr 9) is the independent variable"));
        fmi3FreeInstance(c);
    }
}

#[test]
fn int32_and_boolean_are_checked_as_in_fmi2() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let c = instantiate(GUID, false, false, 0);
    unsafe {
        take_log();
        assert_eq!(fmi3SetInt32(c, [7].as_ptr(), 1, [4].as_ptr(), 1), ERROR);
        assert!(logged(
            "repeat (vr 7) = 4 is outside its declared range [1, 3]"
        ));
        // A byte other than 0 or 1 is true, never an invalid bool.
        let byte: u8 = 2;
        let p = (&byte as *const u8).cast::<bool>();
        assert_eq!(fmi3SetBoolean(c, [8].as_ptr(), 1, p, 1), OK);
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            OK
        );
        let mut b = [false];
        assert_eq!(fmi3GetBoolean(c, [8].as_ptr(), 1, b.as_mut_ptr(), 1), OK);
        assert_eq!(b, [true]);
        fmi3FreeInstance(c);
    }
}

#[test]
fn fmu_states_are_the_fmi2_bytes_and_restore_the_run() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let c = stepping();
    assert_eq!(step(c, 0.0, 0.25).0, OK);
    unsafe {
        let mut s3: fmi3FMUState = null_mut();
        assert_eq!(fmi3GetFMUState(c, &mut s3), OK);
        let mut n3 = 0;
        assert_eq!(fmi3SerializedFMUStateSize(c, s3, &mut n3), OK);
        let mut bytes3 = vec![0u8; n3];
        assert_eq!(fmi3SerializeFMUState(c, s3, bytes3.as_mut_ptr(), n3), OK);
        // The same state through FMI 2.0's functions (the handle is the same kind).
        let mut n2 = 0;
        assert_eq!(
            fmi2SerializedFMUstateSize(c, s3, &mut n2),
            fmi2Status_fmi2OK
        );
        let mut bytes2 = vec![0 as fmi2Byte; n2];
        assert_eq!(
            fmi2SerializeFMUstate(c, s3, bytes2.as_mut_ptr(), n2),
            fmi2Status_fmi2OK
        );
        let bytes2: Vec<u8> = bytes2.iter().map(|&b| b as u8).collect();
        assert_eq!(bytes3, bytes2);
        assert_eq!(&bytes3[..8], b"INT3STAT");
        assert_eq!(step(c, 0.25, 0.5).0, OK);
        let after = get(c, &[2], 1);
        let mut back: fmi3FMUState = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(c, bytes3.as_ptr(), n3, &mut back),
            OK
        );
        assert_eq!(fmi3SetFMUState(c, back), OK);
        assert_eq!(get(c, &[2, 9], 2), (OK, vec![0.5, 0.25]));
        assert_eq!(step(c, 0.25, 0.5).0, OK);
        assert_eq!(get(c, &[2], 1), after);
        assert_eq!(fmi3FreeFMUState(c, &mut back), OK);
        assert!(back.is_null());
        assert_eq!(fmi3FreeFMUState(c, &mut s3), OK);
        fmi3FreeInstance(c);
    }
}

#[test]
fn the_logger_speaks_fmi3_and_the_guard_refuses_stray_instances() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let c = stepping();
    take_log();
    let cats = [CString::new("log%dThing").unwrap()];
    let ptrs: Vec<fmi3String> = cats.iter().map(|s| s.as_ptr()).collect();
    unsafe {
        assert_eq!(fmi3SetDebugLogging(c, true, 1, ptrs.as_ptr()), ERROR);
    }
    let log = std::mem::take(&mut *LOG.lock().unwrap());
    let (status, category, message) = log.last().unwrap().clone();
    assert_eq!((status, category.as_str()), (ERROR, "logStatusError"));
    // FMI 3.0's message is no format string: the % arrives as it is, not doubled.
    assert!(
        message.starts_with("fmi3SetDebugLogging: unknown log category \"log%dThing\""),
        "{message}"
    );
    unsafe {
        fmi3FreeInstance(c);
        // The freed instance is refused, named as freed, under the FMI 3.0 name.
        assert_eq!(fmi3Terminate(c), ERROR);
        assert_eq!(fmi3Terminate(0x1234 as fmi3Instance), ERROR);
    }
}

#[test]
fn states_are_named_in_fmi3_terms_and_each_call_is_logged_once() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    take_log();
    let c = instantiate(GUID, false, false, 0);
    assert!(!c.is_null());
    // loggingOn enables logEvents; logCalls is asked for (no categories: all of them).
    assert_eq!(unsafe { fmi3SetDebugLogging(c, true, 0, null()) }, OK);
    let c = into_step_mode(c);
    let log = take_log();
    // FMI 3.0's Step Mode, not FMI 2.0's StepComplete.
    assert!(
        log.iter()
            .any(|m| m == "state InitializationMode -> StepMode"),
        "{log:?}"
    );
    assert!(!log.iter().any(|m| m.contains("StepComplete")), "{log:?}");
    let once = |name: &str| log.iter().filter(|m| m.as_str() == name).count() == 1;
    assert!(
        once("fmi3EnterInitializationMode") && once("fmi3ExitInitializationMode"),
        "{log:?}"
    );
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            ERROR
        );
        fmi3FreeInstance(c);
    }
    assert!(logged(
        "fmi3EnterInitializationMode: not allowed in state StepMode"
    ));
}

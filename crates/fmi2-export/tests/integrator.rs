//! The glue without the plant: a one-state integrator FMU, y' = k·u with y(0) = y0, exported
//! by `export_fmi2!` in this test binary and driven through its C functions. Its variables:
//! input `u`, output `y`, tunable parameter `k`, fixed parameter `y0`, Integer `repeat`
//! declared in [1, 3] (each step is taken as that many equal substeps), Boolean `frozen`
//! (tunable: y is held while true).

use std::ffi::{c_char, c_int, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi2_export::fmi_sys::fmi2::*;
use fmi2_export::{
    export_fmi2, refuse, Causality, Context, Description, Field, Fields, Model, Outcome, Snapshot,
    Start, Type, Variability, Variable,
};
use serde::{Deserialize, Serialize};

const GUID: &str = "{00000000-0000-0000-0000-000000000001}";

mod vr {
    pub const U: u32 = 1;
    pub const Y: u32 = 2;
    pub const K: u32 = 3;
    pub const Y0: u32 = 4;
    pub const REPEAT: u32 = 5;
    pub const FROZEN: u32 = 6;
}

const fn var(
    name: &'static str,
    vr: u32,
    ty: Type,
    causality: Causality,
    variability: Variability,
    start: Start,
) -> Variable {
    Variable {
        name,
        vr,
        ty,
        causality,
        variability,
        start,
        min: None,
        max: None,
    }
}

const VARIABLES: &[Variable] = &[
    var(
        "u",
        vr::U,
        Type::Real,
        Causality::Input,
        Variability::Continuous,
        Start::Real(0.0),
    ),
    var(
        "y",
        vr::Y,
        Type::Real,
        Causality::Output,
        Variability::Continuous,
        Start::None,
    ),
    var(
        "k",
        vr::K,
        Type::Real,
        Causality::Parameter,
        Variability::Tunable,
        Start::Real(1.0),
    ),
    var(
        "y0",
        vr::Y0,
        Type::Real,
        Causality::Parameter,
        Variability::Fixed,
        Start::Real(0.0),
    ),
    Variable {
        min: Some(1.0),
        max: Some(3.0),
        ..var(
            "repeat",
            vr::REPEAT,
            Type::Integer,
            Causality::Parameter,
            Variability::Fixed,
            Start::Integer(1),
        )
    },
    var(
        "frozen",
        vr::FROZEN,
        Type::Boolean,
        Causality::Parameter,
        Variability::Tunable,
        Start::Boolean(false),
    ),
];

/// The parameters as set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Params {
    k: f64,
    y0: f64,
    repeat: i32,
    frozen: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct IntegratorState {
    params: Params,
    u: f64,
    y: f64,
}

/// The model: its state, starting from the description's start values.
struct Integrator(IntegratorState);

impl Default for Integrator {
    fn default() -> Self {
        Integrator(IntegratorState {
            params: Params {
                k: 1.0,
                y0: 0.0,
                repeat: 1,
                frozen: false,
            },
            u: 0.0,
            y: 0.0,
        })
    }
}

type IntegratorField = Field<Params, f64, f64, Integrator>;

/// Where each variable lives.
const FIELDS: &[(u32, IntegratorField)] = &[
    (
        vr::U,
        Field::Input {
            value: |u| u,
            rate: None,
        },
    ),
    (vr::Y, Field::Output(|y| *y)),
    (vr::K, Field::Real(|p| &mut p.k)),
    (vr::Y0, Field::Real(|p| &mut p.y0)),
    (vr::REPEAT, Field::Integer(|p| &mut p.repeat)),
    (vr::FROZEN, Field::Boolean(|p| &mut p.frozen)),
];

impl Model for Integrator {
    const DESCRIPTION: Description = Description {
        guid: GUID,
        model_identifier: "Integrator",
        variables: VARIABLES,
        log_categories: &[
            "logEvents",
            "logCalls",
            "logStatusWarning",
            "logStatusError",
            "logStatusFatal",
            "logAll",
        ],
        model_exchange: false,
        continuous_states: 0,
        event_indicators: 0,
        fmi3_time: 9999,
        fmi3_arrays: &[],
    };
    const STATE_MAGIC: [u8; 8] = *b"INTGSTAT";
    const STATE_FORMAT_VERSION: u32 = 7;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = Params;
    type Inputs = f64;
    type Outputs = f64;
    type Snapshot = IntegratorState;

    fn parameters(&mut self) -> &mut Params {
        &mut self.0.params
    }

    fn inputs(&mut self) -> &mut f64 {
        &mut self.0.u
    }

    fn outputs(&mut self, _: &Context) -> Outcome<f64> {
        OUTPUTS_COMPUTED.with(|n| n.set(n.get() + 1));
        Ok(self.0.y)
    }

    fn take(&mut self, _: &Context, params: Option<Params>, u: Option<f64>) -> Outcome {
        // The model's own refusal, after the glue's checks passed.
        if params.as_ref().is_some_and(|p| p.k == 13.0) {
            return refuse("k = 13 is unlucky");
        }
        if let Some(p) = params {
            self.0.params = p;
        }
        if let Some(u) = u {
            self.0.u = u;
        }
        Ok(())
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        self.0.y = self.0.params.y0;
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _t: f64, h: f64) -> Outcome {
        let s = &mut self.0;
        if !s.params.frozen {
            for _ in 0..s.params.repeat {
                s.y += s.params.k * s.u * h / s.params.repeat as f64;
            }
        }
        if h > 100.0 {
            panic!("a step of {h} s");
        }
        Ok(())
    }

    fn snapshot(&self, _: &Context) -> IntegratorState {
        self.0.clone()
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<IntegratorState>) -> Outcome {
        self.0 = s.model.clone();
        Ok(())
    }
}

export_fmi2!(Integrator);

extern "C" {
    fn snprintf(buf: *mut c_char, n: usize, fmt: *const c_char, ...) -> c_int;
}

/// Every message logged, as printf would print it.
static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

/// The logger with only its fixed arguments (the glue passes no variadic ones).
unsafe extern "C" fn record(
    _: fmi2ComponentEnvironment,
    _: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    message: fmi2String,
) {
    let mut buf = vec![0 as c_char; 1024];
    snprintf(buf.as_mut_ptr(), buf.len(), message);
    let text = CStr::from_ptr(buf.as_ptr()).to_string_lossy().into_owned();
    LOG.lock().unwrap().push(text);
}

fn callbacks() -> fmi2CallbackFunctions {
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

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

thread_local! {
    /// How often this thread's calls had `Integrator::outputs` compute the outputs.
    static OUTPUTS_COMPUTED: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// One instance; the tests run one at a time (the log is shared).
struct Fmu(fmi2Component);

static SERIAL: Mutex<()> = Mutex::new(());

impl Fmu {
    fn new() -> Fmu {
        let name = CString::new("integrator").unwrap();
        let guid = CString::new(GUID).unwrap();
        let cb = callbacks();
        let c = unsafe {
            fmi2Instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                &cb,
                0,
                0,
            )
        };
        assert!(!c.is_null());
        Fmu(c)
    }

    fn initialized() -> Fmu {
        let f = Fmu::new();
        unsafe {
            assert_eq!(fmi2SetupExperiment(f.0, 0, 0.0, 0.0, 1, 10.0), OK);
            assert_eq!(fmi2EnterInitializationMode(f.0), OK);
            assert_eq!(fmi2ExitInitializationMode(f.0), OK);
        }
        f
    }

    fn set_real(&self, r: u32, x: f64) -> fmi2Status {
        unsafe { fmi2SetReal(self.0, &r, 1, &x) }
    }

    fn get_real(&self, r: u32) -> f64 {
        let mut x = f64::NAN;
        assert_eq!(unsafe { fmi2GetReal(self.0, &r, 1, &mut x) }, OK);
        x
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2DoStep(self.0, t, h, 1) }
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2FreeInstance(self.0) }
    }
}

/// The last message logged, and the log cleared.
fn last_message() -> String {
    let mut log = LOG.lock().unwrap();
    let last = log.last().cloned().unwrap_or_default();
    log.clear();
    last
}

#[test]
fn the_table_serves_the_description() {
    fmi2_export::table_check::<Integrator>().unwrap();
}

#[test]
fn integrates_exactly_and_honours_the_tunable_parameter() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let f = Fmu::new();
    assert_eq!(f.set_real(vr::Y0, 0.5), OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.0), OK);
        assert_eq!(fmi2ExitInitializationMode(f.0), OK);
    }
    // y' = k u with u = 2, k = 1 over [0, 0.25] in steps of 1/8 (exact in binary): y = 0.5 + 0.5.
    assert_eq!(f.set_real(vr::U, 2.0), OK);
    assert_eq!(f.step(0.0, 0.125), OK);
    assert_eq!(f.step(0.125, 0.125), OK);
    assert_eq!(f.get_real(vr::Y), 1.0);
    // k is tunable: k = 3 over 0.25 s adds 3·2·0.25 = 1.5.
    assert_eq!(f.set_real(vr::K, 3.0), OK);
    assert_eq!(f.step(0.25, 0.25), OK);
    assert_eq!(f.get_real(vr::Y), 2.5);
    let mut t = 0.0;
    let kind = fmi2StatusKind_fmi2LastSuccessfulTime;
    assert_eq!(unsafe { fmi2GetRealStatus(f.0, kind, &mut t) }, OK);
    assert_eq!(t, 0.5);
}

#[test]
fn one_get_call_computes_the_outputs_once_however_many_it_reads() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let f = Fmu::initialized();
    assert_eq!(f.set_real(vr::U, 2.0), OK);
    assert_eq!(f.step(0.0, 0.125), OK);
    let computed = || OUTPUTS_COMPUTED.with(|n| n.get());
    let before = computed();
    let vrs = [vr::Y, vr::U, vr::Y, vr::K, vr::Y];
    let mut x = [f64::NAN; 5];
    assert_eq!(
        unsafe { fmi2GetReal(f.0, vrs.as_ptr(), 5, x.as_mut_ptr()) },
        OK
    );
    // y = 0 + k u h = 0.25, read three times from one computation.
    assert_eq!(x, [0.25, 2.0, 0.25, 1.0, 0.25]);
    assert_eq!(computed() - before, 1);
    // A call that reads no output computes none; the next call computes them afresh.
    assert_eq!(f.get_real(vr::U), 2.0);
    assert_eq!(computed() - before, 1);
    assert_eq!(f.get_real(vr::Y), 0.25);
    assert_eq!(computed() - before, 2);
}

#[test]
fn the_glue_checks_before_the_model_sees_a_value() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let f = Fmu::initialized();
    last_message();
    assert_eq!(f.set_real(vr::Y0, 1.0), ERROR);
    assert_eq!(
        last_message(),
        "fmi2SetReal: y0 (vr 4) is a fixed parameter: it cannot be set after initialisation"
    );
    assert_eq!(f.set_real(vr::Y, 1.0), ERROR);
    assert_eq!(
        last_message(),
        "fmi2SetReal: y (vr 2) is Output and cannot be set"
    );
    assert_eq!(f.set_real(vr::U, f64::NAN), ERROR);
    assert_eq!(
        last_message(),
        "fmi2SetReal: u (vr 1) = NaN: a Real must be finite"
    );
    assert_eq!(f.set_real(99, 1.0), ERROR);
    assert_eq!(last_message(), "fmi2SetReal: unknown value reference 99");
    let x = 2;
    assert_eq!(unsafe { fmi2SetInteger(f.0, &vr::U, 1, &x) }, ERROR);
    assert_eq!(
        last_message(),
        "fmi2SetInteger: u (vr 1) is of type Real, not Integer"
    );
    // The model's own refusal is logged the same way, and changes nothing.
    assert_eq!(f.set_real(vr::K, 13.0), ERROR);
    assert_eq!(last_message(), "fmi2SetReal: k = 13 is unlucky");
    assert_eq!(f.get_real(vr::K), 1.0);
    // A step beyond the stop time of 10 s, and one from the wrong time.
    assert_eq!(f.step(0.0, 11.0), ERROR);
    assert!(last_message().contains("beyond stopTime = 10"));
    assert_eq!(f.step(1.0, 1.0), ERROR);
    assert!(last_message().contains("disagrees with the FMU's time 0"));
}

#[test]
fn integers_out_of_their_declared_range_are_refused_and_a_set_is_all_or_nothing() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let f = Fmu::new();
    let x = 4;
    assert_eq!(unsafe { fmi2SetInteger(f.0, &vr::REPEAT, 1, &x) }, ERROR);
    assert_eq!(
        last_message(),
        "fmi2SetInteger: repeat (vr 5) = 4 is outside its declared range [1, 3]"
    );
    // u = 5 then an invalid k: neither is taken.
    let vrs = [vr::U, vr::K];
    let xs = [5.0, f64::INFINITY];
    unsafe {
        assert_eq!(fmi2SetReal(f.0, vrs.as_ptr(), 2, xs.as_ptr()), ERROR);
        assert_eq!(fmi2EnterInitializationMode(f.0), OK);
    }
    assert_eq!(f.get_real(vr::U), 0.0);
}

#[test]
fn a_state_taken_and_serialized_brings_the_instance_back() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let f = Fmu::initialized();
    assert_eq!(f.set_real(vr::U, 1.0), OK);
    assert_eq!(f.step(0.0, 0.5), OK);
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0;
    let bytes = unsafe {
        assert_eq!(fmi2GetFMUstate(f.0, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.0, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(f.0, s, bytes.as_mut_ptr().cast(), size),
            OK
        );
        bytes
    };
    // The header: magic, version, GUID, payload length.
    assert_eq!(&bytes[..8], b"INTGSTAT");
    assert_eq!(u32::from_le_bytes(bytes[8..12].try_into().unwrap()), 7);
    assert_eq!(&bytes[12..12 + GUID.len()], GUID.as_bytes());
    let len = u64::from_le_bytes(bytes[12 + GUID.len()..20 + GUID.len()].try_into().unwrap());
    assert_eq!(len as usize, bytes.len() - 20 - GUID.len());
    assert_eq!(f.step(0.5, 0.5), OK);
    assert_eq!(f.get_real(vr::Y), 1.0);
    // Restored through a second instance's deserialization, then freed through the first.
    let g = Fmu::initialized();
    let mut s2: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(g.0, bytes.as_ptr().cast(), size, &mut s2),
            OK
        );
        assert_eq!(fmi2SetFMUstate(f.0, s2), OK);
        assert_eq!(f.get_real(vr::Y), 0.5);
        let mut t = 0.0;
        let kind = fmi2StatusKind_fmi2LastSuccessfulTime;
        assert_eq!(fmi2GetRealStatus(f.0, kind, &mut t), OK);
        assert_eq!(t, 0.5);
        assert_eq!(fmi2FreeFMUstate(f.0, &mut s2), OK);
        assert!(s2.is_null());
        assert_eq!(fmi2FreeFMUstate(f.0, &mut s), OK);
    }
    // One flipped version byte is refused, naming the versions.
    let mut other = bytes.clone();
    other[8] = 8;
    let mut s3: fmi2FMUstate = null_mut();
    last_message();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(f.0, other.as_ptr().cast(), size, &mut s3) },
        ERROR
    );
    assert!(last_message().contains("format version 8; this FMU reads version 7"));
}

#[test]
fn a_panic_in_the_model_is_fatal_and_only_free_is_allowed_after_it() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let f = Fmu::new();
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.0, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(f.0), OK);
        assert_eq!(fmi2ExitInitializationMode(f.0), OK);
    }
    last_message();
    assert_eq!(f.step(0.0, 200.0), fmi2Status_fmi2Fatal);
    assert_eq!(
        last_message(),
        "fmi2DoStep: internal error: a step of 200 s"
    );
    assert_eq!(unsafe { fmi2Reset(f.0) }, ERROR);
    assert_eq!(last_message(), "fmi2Reset: not allowed in state Fatal");
}

#[test]
fn foreign_handles_and_strings_are_refused() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let f = Fmu::initialized();
    let mut not_an_instance = [0u64; 16];
    let foreign: fmi2Component = not_an_instance.as_mut_ptr().cast();
    assert_eq!(unsafe { fmi2Terminate(foreign) }, ERROR);
    assert_eq!(unsafe { fmi2SetFMUstate(f.0, foreign) }, ERROR);
    assert_eq!(
        last_message(),
        format!(
            "fmi2SetFMUstate: FMUstate {:#x} is not a state of this FMU (never handed out by it)",
            foreign as usize
        )
    );
    let mut s: fmi2String = null();
    assert_eq!(unsafe { fmi2GetString(f.0, &vr::U, 1, &mut s) }, ERROR);
    assert_eq!(
        last_message(),
        "fmi2GetString: u (vr 1) is not a String variable"
    );
    let mut frozen = 7;
    assert_eq!(
        unsafe { fmi2GetBoolean(f.0, &vr::FROZEN, 1, &mut frozen) },
        OK
    );
    assert_eq!(frozen, 0);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.0, &vr::U, 1, &1, &1.0) },
        ERROR
    );
    assert!(last_message().contains("canInterpolateInputs=false"));
}

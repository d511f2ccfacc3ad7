//! The glue's variable table without the plant: a clamp FMU, y = clamp(gain·x, low, high),
//! exported by `export_fmi2!` in this test binary and driven through its C functions. Its
//! model writes no get/set code: a field table only. Covered here: the table served through
//! it (parameters, an interpolated input, an output, a coded choice, a calculated parameter),
//! [`table_check`] accepting it and naming every fault of a drifted table, Real bounds refused
//! at fmi2SetReal, and fmi2ExitInitializationMode's refusal (instance kept in initialization
//! mode) versus its failure (instance in Error).

use fmi2_conformance::{in_process_functions, Fmu, Functions};
use fmi2_export::fmi_sys::fmi2::*;
use fmi2_export::{
    export_fmi2, fail, refuse, table_check, Causality, Context, Description, Field, Fields, Model,
    Outcome, Snapshot, Start, Type, Variability, Variable,
};
use serde::{Deserialize, Serialize};

const GUID: &str = "{00000000-0000-0000-0000-00000000c1a9}";

mod vr {
    pub const X: u32 = 1;
    pub const Y: u32 = 2;
    pub const GAIN: u32 = 3;
    pub const LOW: u32 = 4;
    pub const HIGH: u32 = 5;
    pub const MODE: u32 = 6;
    pub const SPAN: u32 = 7;
    pub const BROKEN: u32 = 8;
}

const fn var(
    name: &'static str,
    vr: u32,
    ty: Type,
    causality: Causality,
    start: Start,
) -> Variable {
    Variable {
        name,
        vr,
        ty,
        causality,
        variability: match causality {
            Causality::Parameter | Causality::CalculatedParameter => Variability::Fixed,
            _ => Variability::Continuous,
        },
        start,
        min: None,
        max: None,
    }
}

const VARIABLES: &[Variable] = &[
    var("x", vr::X, Type::Real, Causality::Input, Start::Real(0.0)),
    var("y", vr::Y, Type::Real, Causality::Output, Start::None),
    Variable {
        variability: Variability::Tunable,
        min: Some(0.0),
        max: Some(10.0),
        ..var(
            "gain",
            vr::GAIN,
            Type::Real,
            Causality::Parameter,
            Start::Real(1.0),
        )
    },
    var(
        "low",
        vr::LOW,
        Type::Real,
        Causality::Parameter,
        Start::Real(-1.0),
    ),
    var(
        "high",
        vr::HIGH,
        Type::Real,
        Causality::Parameter,
        Start::Real(1.0),
    ),
    Variable {
        min: Some(1.0),
        max: Some(3.0),
        ..var(
            "mode",
            vr::MODE,
            Type::Integer,
            Causality::Parameter,
            Start::Integer(1),
        )
    },
    var(
        "span",
        vr::SPAN,
        Type::Real,
        Causality::CalculatedParameter,
        Start::None,
    ),
    var(
        "broken",
        vr::BROKEN,
        Type::Boolean,
        Causality::Parameter,
        Start::Boolean(false),
    ),
];

const DESCRIPTION: Description = Description {
    guid: GUID,
    model_identifier: "Clamp",
    variables: VARIABLES,
    log_categories: &["logStatusError"],
    model_exchange: false,
    continuous_states: 0,
    event_indicators: 0,
    fmi3_time: 9999,
    fmi3_arrays: &[],
};

/// The parameters as set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Params {
    gain: f64,
    low: f64,
    high: f64,
    /// true: y is clamped (mode 1); false: y = gain·x (mode 2).
    clamped: bool,
    broken: bool,
}

/// The input and its rate.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
struct In {
    x: f64,
    rate: f64,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct State {
    params: Params,
    input: In,
}

struct Clamp(State);

impl Default for Clamp {
    /// The description's start values.
    fn default() -> Self {
        Clamp(State {
            params: Params {
                gain: 1.0,
                low: -1.0,
                high: 1.0,
                clamped: true,
                broken: false,
            },
            input: In::default(),
        })
    }
}

type ClampField = Field<Params, In, f64, Clamp>;

const FIELDS: &[(u32, ClampField)] = &[
    (
        vr::X,
        Field::Input {
            value: |i| &mut i.x,
            rate: Some(|i| &mut i.rate),
        },
    ),
    (vr::Y, Field::Output(|y| *y)),
    (vr::GAIN, Field::Real(|p| &mut p.gain)),
    (vr::LOW, Field::Real(|p| &mut p.low)),
    (vr::HIGH, Field::Real(|p| &mut p.high)),
    (
        vr::MODE,
        Field::Choice {
            get: |p| if p.clamped { 1 } else { 2 },
            set: |p, code| {
                p.clamped = match code {
                    1 => true,
                    2 => false,
                    _ => return Err("is reserved"),
                };
                Ok(())
            },
        },
    ),
    (
        vr::SPAN,
        Field::Calculated(|m, _| Ok(m.0.params.high - m.0.params.low)),
    ),
    (vr::BROKEN, Field::Boolean(|p| &mut p.broken)),
];

impl Model for Clamp {
    const DESCRIPTION: Description = DESCRIPTION;
    const STATE_MAGIC: [u8; 8] = *b"CLMPSTAT";
    const STATE_FORMAT_VERSION: u32 = 1;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = Params;
    type Inputs = In;
    type Outputs = f64;
    type Snapshot = State;

    fn parameters(&mut self) -> &mut Params {
        &mut self.0.params
    }

    fn inputs(&mut self) -> &mut In {
        &mut self.0.input
    }

    fn outputs(&mut self, _: &Context) -> Outcome<f64> {
        let p = &self.0.params;
        let y = p.gain * self.0.input.x;
        Ok(if p.clamped { y.clamp(p.low, p.high) } else { y })
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        let p = &self.0.params;
        if p.broken {
            return fail("broken = true: the model cannot start");
        }
        if p.low >= p.high {
            return refuse(format!("low = {} must be below high = {}", p.low, p.high));
        }
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _: f64, h: f64) -> Outcome {
        let i = &mut self.0.input;
        i.x += i.rate * h;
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

export_fmi2!(Clamp);

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// The clamp's exported functions, for the shared in-process master.
static FUNCTIONS: Functions = in_process_functions!();

/// An instance of the clamp named after `name` (made unique), logging off.
fn new_instance(name: &str) -> Fmu {
    Fmu::instantiate(&FUNCTIONS, GUID, name)
}

/// The last message `f` logged.
fn last(f: &Fmu) -> String {
    f.log().lines().last().unwrap_or_default().to_string()
}

/// fmi2SetupExperiment and fmi2EnterInitializationMode, both fmi2OK.
fn enter(f: &Fmu) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
    }
}

/// The status of fmi2ExitInitializationMode.
fn exit(f: &Fmu) -> fmi2Status {
    unsafe { fmi2ExitInitializationMode(f.c) }
}

#[test]
fn the_table_serves_the_description() {
    table_check::<Clamp>().unwrap();
}

#[test]
fn every_value_is_read_and_written_through_the_table() {
    let f = new_instance("through");
    enter(&f);
    assert_eq!(f.set_real(vr::GAIN, 3.0), OK);
    assert_eq!(f.set_real(vr::X, 0.25), OK);
    assert_eq!(f.set_real(vr::HIGH, 4.0), OK);
    assert_eq!(f.get_real(vr::GAIN), 3.0);
    assert_eq!(f.get_real(vr::X), 0.25);
    // y = clamp(3 · 0.25, -1, 4) = 0.75; span = 4 - (-1) = 5.
    assert_eq!(f.get_real(vr::Y), 0.75);
    assert_eq!(f.get_real(vr::SPAN), 5.0);
    assert_eq!(f.set_real(vr::X, 2.0), OK);
    assert_eq!(f.get_real(vr::Y), 4.0, "clamped to high");
    assert_eq!(f.set_integer(vr::MODE, 2), OK);
    assert_eq!(f.get_integer(vr::MODE), 2);
    assert_eq!(f.get_real(vr::Y), 6.0, "mode 2 does not clamp");
    // The model's reason for refusing a code inside the declared range, after the glue's
    // own refusal of one outside it.
    assert_eq!(f.set_integer(vr::MODE, 3), ERROR);
    assert_eq!(last(&f), "fmi2SetInteger: mode (vr 6) = 3: is reserved");
    assert_eq!(f.set_integer(vr::MODE, 4), ERROR);
    assert_eq!(
        last(&f),
        "fmi2SetInteger: mode (vr 6) = 4 is outside its declared range [1, 3]"
    );
    assert_eq!(f.get_integer(vr::MODE), 2, "unchanged");
}

#[test]
fn a_real_outside_its_declared_range_is_refused_at_set_naming_variable_value_and_range() {
    let f = new_instance("bounds");
    enter(&f);
    assert_eq!(f.set_real(vr::GAIN, -1.0), ERROR);
    assert_eq!(
        last(&f),
        "fmi2SetReal: gain (vr 3) = -1 is outside its declared range [0, 10]"
    );
    // Both bounds are inclusive.
    assert_eq!(f.set_real(vr::GAIN, 0.0), OK);
    assert_eq!(f.set_real(vr::GAIN, 10.0), OK);
    // All or nothing: x = 0.5 is not taken with gain = 10.5.
    let vrs = [vr::X, vr::GAIN];
    let xs = [0.5, 10.5];
    assert_eq!(
        unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, xs.as_ptr()) },
        ERROR
    );
    assert!(last(&f).contains("gain (vr 3) = 10.5 is outside"));
    assert_eq!(f.get_real(vr::X), 0.0);
    assert_eq!(f.get_real(vr::GAIN), 10.0);
    // The same check once initialisation has ended (gain is tunable).
    assert_eq!(exit(&f), OK);
    assert_eq!(f.set_real(vr::GAIN, 11.0), ERROR);
    assert!(last(&f).contains("gain (vr 3) = 11 is outside its declared range"));
}

#[test]
fn a_refusal_at_exit_initialization_keeps_initialization_mode_for_a_retry() {
    let f = new_instance("retry");
    enter(&f);
    assert_eq!(f.set_real(vr::LOW, 2.0), OK);
    assert_eq!(exit(&f), ERROR);
    assert_eq!(
        last(&f),
        "fmi2ExitInitializationMode: low = 2 must be below high = 1"
    );
    assert_eq!(f.step(0.0, 0.5), ERROR);
    assert_eq!(
        last(&f),
        "fmi2DoStep: not allowed in state InitializationMode"
    );
    // The master fixes the value named and ends initialisation.
    assert_eq!(f.set_real(vr::HIGH, 3.0), OK);
    assert_eq!(exit(&f), OK);
    assert_eq!(f.step(0.0, 0.5), OK);
}

#[test]
fn a_failure_at_exit_initialization_puts_the_instance_in_error() {
    let f = new_instance("broken");
    enter(&f);
    let on = fmi2True as fmi2Boolean;
    assert_eq!(unsafe { fmi2SetBoolean(f.c, &vr::BROKEN, 1, &on) }, OK);
    assert_eq!(exit(&f), ERROR);
    assert_eq!(
        last(&f),
        "fmi2ExitInitializationMode: broken = true: the model cannot start"
    );
    assert_eq!(exit(&f), ERROR);
    assert_eq!(
        last(&f),
        "fmi2ExitInitializationMode: not allowed in state Error"
    );
}

#[test]
fn an_input_rate_is_used_until_the_input_is_set_again() {
    let f = new_instance("rate");
    enter(&f);
    assert_eq!(exit(&f), OK);
    assert_eq!(f.set_real(vr::X, 1.0), OK);
    let (order, rate) = (1, 0.5);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr::X, 1, &order, &rate) },
        OK
    );
    assert_eq!(f.step(0.0, 0.5), OK);
    assert_eq!(f.get_real(vr::X), 1.25);
    // A new value starts a new series: its rate is 0 again.
    assert_eq!(f.set_real(vr::X, 2.0), OK);
    assert_eq!(f.step(0.5, 0.5), OK);
    assert_eq!(f.get_real(vr::X), 2.0);
    // A derivative of a parameter is refused by the glue before the table is consulted.
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr::GAIN, 1, &order, &rate) },
        ERROR
    );
    assert_eq!(
        last(&f),
        "fmi2SetRealInputDerivatives: gain (vr 3) is not a Real input"
    );
}

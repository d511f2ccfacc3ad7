//! `table_check` against one description and two models of it: one whose table and defaults
//! agree with it, and one that has drifted in every way the check looks for (a default that
//! is not the start value, a variable served twice, one not served, a field of the wrong type,
//! one of the wrong causality, a field for a value reference the description lacks).

use fmi2_export::{
    table_check, Causality, Context, Description, Field, Fields, Model, Outcome, Snapshot, Start,
    Type, Variability, Variable,
};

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
        variability: Variability::Fixed,
        start,
        min: None,
        max: None,
    }
}

const VARIABLES: &[Variable] = &[
    var("a", 1, Type::Real, Causality::Parameter, Start::Real(1.0)),
    var("b", 2, Type::Real, Causality::Parameter, Start::Real(2.0)),
    var(
        "c",
        3,
        Type::Integer,
        Causality::Parameter,
        Start::Integer(1),
    ),
    var("d", 4, Type::Real, Causality::Output, Start::None),
    var("e", 5, Type::Real, Causality::Input, Start::Real(0.0)),
];

const DESCRIPTION: Description = Description {
    guid: "{00000000-0000-0000-0000-0000000000cc}",
    model_identifier: "Checked",
    variables: VARIABLES,
    log_categories: &[],
    model_exchange: false,
    continuous_states: 0,
    event_indicators: 0,
    fmi3_time: 9999,
    fmi3_arrays: &[],
};

/// Parameters of both models.
#[derive(Clone, Debug, PartialEq)]
struct P {
    a: f64,
    b: f64,
    c: i32,
    flag: bool,
}

/// A model of the description over `P` and one Real input, whose table agrees with it.
#[derive(Debug)]
struct Good {
    p: P,
    e: f64,
}

/// The same model with a table and a default that have drifted from the description.
#[derive(Debug)]
struct Drifted {
    p: P,
    e: f64,
}

impl Default for Good {
    fn default() -> Self {
        Good {
            p: P {
                a: 1.0,
                b: 2.0,
                c: 1,
                flag: false,
            },
            e: 0.0,
        }
    }
}

impl Default for Drifted {
    fn default() -> Self {
        Drifted {
            // Not the description's start value.
            p: P {
                a: 1.5,
                ..Good::default().p
            },
            e: 0.0,
        }
    }
}

type GoodField = Field<P, f64, f64, Good>;
type DriftedField = Field<P, f64, f64, Drifted>;

const GOOD_FIELDS: &[(u32, GoodField)] = &[
    (1, Field::Real(|p| &mut p.a)),
    (2, Field::Real(|p| &mut p.b)),
    (3, Field::Integer(|p| &mut p.c)),
    (4, Field::Output(|y| *y)),
    (
        5,
        Field::Input {
            value: |e| e,
            rate: None,
        },
    ),
];

const DRIFTED_FIELDS: &[(u32, DriftedField)] = &[
    (1, Field::Real(|p| &mut p.a)),
    (2, Field::Real(|p| &mut p.b)),
    (2, Field::Real(|p| &mut p.b)),
    (3, Field::Boolean(|p| &mut p.flag)),
    (5, Field::Real(|p| &mut p.a)),
    (9, Field::Real(|p| &mut p.b)),
];

/// The `Model` of `$model` with the table `$fields`: the rest does nothing (the check never
/// runs the model).
macro_rules! model_with {
    ($model:ty, $fields:expr) => {
        impl Model for $model {
            const DESCRIPTION: Description = DESCRIPTION;
            const STATE_MAGIC: [u8; 8] = *b"CHEKSTAT";
            const STATE_FORMAT_VERSION: u32 = 1;
            const FIELDS: Fields<Self> = $fields;
            type Parameters = P;
            type Inputs = f64;
            type Outputs = f64;
            type Snapshot = ();

            fn parameters(&mut self) -> &mut P {
                &mut self.p
            }

            fn inputs(&mut self) -> &mut f64 {
                &mut self.e
            }

            fn outputs(&mut self, _: &Context) -> Outcome<f64> {
                Ok(self.p.a * self.e)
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
    };
}

model_with!(Good, GOOD_FIELDS);
model_with!(Drifted, DRIFTED_FIELDS);

#[test]
fn a_table_that_serves_its_description_passes() {
    table_check::<Good>().unwrap();
}

#[test]
fn every_drift_of_a_table_is_named() {
    let e = table_check::<Drifted>().unwrap_err();
    let lines: Vec<&str> = e.lines().collect();
    assert!(lines[0].starts_with("Checked ("), "{e}");
    assert_eq!(
        lines[1..],
        [
            "a (vr 1): the model's default is Real(1.5), the description's start is Real(1.0)",
            "b (vr 2) is served by 2 fields of the table, not exactly one",
            "c (vr 3) is Parameter Integer in the description, but its field serves Boolean \
             [Parameter]",
            "d (vr 4) is served by 0 fields of the table, not exactly one",
            "e (vr 5) is Input Real in the description, but its field serves Real [Parameter]",
            "the table has a field for vr 9, which the description does not declare",
        ],
        "{e}"
    );
}

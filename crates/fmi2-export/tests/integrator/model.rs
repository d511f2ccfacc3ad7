//! The integrator test FMU: its variables, its model and its exported C functions.

use fmi2_export::{
    export_fmi2, refuse, Causality, Context, Description, Field, Fields, Model, Outcome, Snapshot,
    Start, Type, Variability, Variable,
};
use serde::{Deserialize, Serialize};

/// The FMU's GUID, which its serialized states carry.
pub const GUID: &str = "{00000000-0000-0000-0000-000000000001}";

/// The value references.
pub mod vr {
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
pub struct Params {
    k: f64,
    y0: f64,
    repeat: i32,
    frozen: bool,
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IntegratorState {
    params: Params,
    u: f64,
    y: f64,
}

/// The model: its state, starting from the description's start values.
pub struct Integrator(IntegratorState);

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

thread_local! {
    /// How often this thread's calls had `Integrator::outputs` compute the outputs.
    pub static OUTPUTS_COMPUTED: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

export_fmi2!(Integrator);

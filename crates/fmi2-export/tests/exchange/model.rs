//! The decay test FMU: its variables, its model (continuous state, event indicator, time events)
//! and its exported C functions.

use fmi2_export::{
    export_fmi2, Causality, Context, Description, EventUpdate, Field, Fields, Model, Outcome,
    Snapshot, Start, Type, Variability, Variable,
};
use serde::{Deserialize, Serialize};

/// The FMU's GUID.
pub const GUID: &str = "{00000000-0000-0000-0000-0000000000de}";

/// The value references.
pub mod vr {
    pub const U: u32 = 1;
    pub const X: u32 = 2;
    pub const A: u32 = 3;
    pub const X0: u32 = 4;
    pub const TICKS: u32 = 5;
    pub const PERIOD: u32 = 6;
}

const fn var(name: &'static str, vr: u32, causality: Causality, v: Variability) -> Variable {
    Variable {
        name,
        vr,
        ty: Type::Real,
        causality,
        variability: v,
        start: match causality {
            Causality::Output => Start::None,
            _ => Start::Real(1.0),
        },
        min: None,
        max: None,
    }
}

const VARIABLES: &[Variable] = &[
    var("u", vr::U, Causality::Input, Variability::Continuous),
    var("x", vr::X, Causality::Output, Variability::Continuous),
    var("a", vr::A, Causality::Parameter, Variability::Tunable),
    var("x0", vr::X0, Causality::Parameter, Variability::Fixed),
    var("ticks", vr::TICKS, Causality::Output, Variability::Discrete),
    var(
        "period",
        vr::PERIOD,
        Causality::Parameter,
        Variability::Fixed,
    ),
];

/// Parameters as set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    a: f64,
    x0: f64,
    period: f64,
}

/// The whole model, also its FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DecayState {
    params: Params,
    u: f64,
    x: f64,
    ticks: f64,
}

#[derive(Clone, Debug)]
pub struct Decay(DecayState);

impl Default for Decay {
    fn default() -> Self {
        Decay(DecayState {
            params: Params {
                a: 1.0,
                x0: 1.0,
                period: 1.0,
            },
            u: 1.0,
            x: 1.0,
            ticks: 0.0,
        })
    }
}

/// The outputs: x and ticks.
type Outputs = (f64, f64);

/// The field of one of the model's variables.
type DecayField = Field<Params, f64, Outputs, Decay>;

const FIELDS: &[(u32, DecayField)] = &[
    (
        vr::U,
        Field::Input {
            value: |u| u,
            rate: None,
        },
    ),
    (vr::X, Field::Output(|y| y.0)),
    (vr::A, Field::Real(|p| &mut p.a)),
    (vr::X0, Field::Real(|p| &mut p.x0)),
    (vr::TICKS, Field::Output(|y| y.1)),
    (vr::PERIOD, Field::Real(|p| &mut p.period)),
];

impl Decay {
    /// The time of the next tick after `ticks` ticks.
    fn next_tick(&self, ctx: &Context) -> f64 {
        ctx.start_time() + (self.0.ticks + 1.0) * self.0.params.period
    }
}

impl Model for Decay {
    const DESCRIPTION: Description = Description {
        guid: GUID,
        model_identifier: "Decay",
        variables: VARIABLES,
        log_categories: &["logEvents", "logStatusError"],
        model_exchange: true,
        continuous_states: 1,
        event_indicators: 1,
        fmi3_time: 9999,
        fmi3_arrays: &[],
    };
    const STATE_MAGIC: [u8; 8] = *b"DECAYSTA";
    const STATE_FORMAT_VERSION: u32 = 1;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = Params;
    type Inputs = f64;
    type Outputs = Outputs;
    type Snapshot = DecayState;

    fn parameters(&mut self) -> &mut Params {
        &mut self.0.params
    }

    fn inputs(&mut self) -> &mut f64 {
        &mut self.0.u
    }

    fn outputs(&mut self, _: &Context) -> Outcome<Outputs> {
        Ok((self.0.x, self.0.ticks))
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        self.0.x = self.0.params.x0;
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _t: f64, h: f64) -> Outcome {
        let s = &mut self.0;
        let rest = s.u / s.params.a;
        s.x = rest + (s.x - rest) * (-s.params.a * h).exp();
        Ok(())
    }

    fn snapshot(&self, _: &Context) -> DecayState {
        self.0.clone()
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<DecayState>) -> Outcome {
        self.0 = s.model.clone();
        Ok(())
    }

    fn continuous_states(&mut self, _: &Context, x: &mut [f64]) -> Outcome {
        x[0] = self.0.x;
        Ok(())
    }

    fn set_continuous_states(&mut self, _: &Context, x: &[f64]) -> Outcome {
        self.0.x = x[0];
        Ok(())
    }

    fn nominals(&mut self, _: &Context, nominal: &mut [f64]) -> Outcome {
        nominal[0] = 2.0;
        Ok(())
    }

    fn derivatives(&mut self, _: &Context, dx: &mut [f64]) -> Outcome {
        dx[0] = -self.0.params.a * self.0.x + self.0.u;
        Ok(())
    }

    fn event_indicators(&mut self, _: &Context, z: &mut [f64]) -> Outcome {
        z[0] = self.0.x - 0.5;
        Ok(())
    }

    fn update_discrete_states(&mut self, ctx: &Context) -> Outcome<EventUpdate> {
        // Tick only when the tick is due: the master may make events of its own.
        let due = self.next_tick(ctx);
        if ctx.time() >= due - 1e-12 * due.abs().max(1.0) {
            self.0.ticks += 1.0;
        }
        Ok(EventUpdate {
            next_time_event: Some(self.next_tick(ctx)),
            ..EventUpdate::default()
        })
    }
}

export_fmi2!(Decay);

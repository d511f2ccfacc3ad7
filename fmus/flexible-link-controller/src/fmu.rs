//! The FlexibleLinkController FMU: the [`Controller`] behind the generic FMI 2.0 glue.
//!
//! At a communication point the output is the next sample's voltage for the strain now set
//! (direct feedthrough, [`Controller::preview`]); fmi2DoStep over h runs the h/T samples of the
//! step with that strain held and refuses a step that is not a whole multiple of T.
//!
//! In Model Exchange the samples are time events, one every T, and the output is the voltage
//! held between them ([`exchange`]).
//!
//! The glue gets and sets every variable through [`FIELDS`], checked against the description
//! (declared min/max included); [`ControllerParameters::validate`] makes the checks that
//! involve several parameters, at fmi2ExitInitializationMode.

use fmi2_export::{
    fail, refuse, Context, Description, EventUpdate, Field, Fields, Interface, Model, Outcome,
    Snapshot,
};
use serde::{Deserialize, Serialize};

use crate::description::vr;
use control_laws::{ControlError, Controller, ControllerParameters, ControllerState, Law};

pub mod exchange;

/// The model's part of an FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerSnapshot {
    /// The parameters as set.
    pub params: ControllerParameters,
    /// The strain input as set.
    pub strain: f64,
    /// The controller's state once initialisation has ended.
    pub state: Option<ControllerState>,
}

/// The FMU instance's model: parameters and input as set, and the controller once built.
#[derive(Clone, Debug, Default)]
pub struct ControllerFmu {
    params: ControllerParameters,
    strain: f64,
    controller: Option<Controller>,
}

fn message(e: ControlError) -> String {
    e.to_string()
}

/// The field of one of the controller's variables.
type ControllerField = Field<ControllerParameters, f64, f64, ControllerFmu>;

/// Where each variable of the description lives: the parameters, the strain input, the
/// voltage output (the model's only output, so the outputs are that one number).
pub const FIELDS: &[(u32, ControllerField)] = &[
    (
        vr::STRAIN,
        Field::Input {
            value: |strain| strain,
            rate: None,
        },
    ),
    (vr::ACTUATOR_VOLTAGE, Field::Output(|voltage| *voltage)),
    (
        vr::LAW,
        Field::Choice {
            get: |p| p.law as i32,
            set: |p, code| {
                p.law = Law::from_code(code).ok_or("must be 1 (P), 2 (strain rate) or 3 (PPF)")?;
                Ok(())
            },
        },
    ),
    (
        vr::PROPORTIONAL_GAIN,
        Field::Real(|p| &mut p.proportional_gain),
    ),
    (vr::RATE_GAIN, Field::Real(|p| &mut p.rate_gain)),
    (
        vr::DIFFERENTIATOR_FREQUENCY,
        Field::Real(|p| &mut p.differentiator_frequency),
    ),
    (
        vr::DIFFERENTIATOR_DAMPING,
        Field::Real(|p| &mut p.differentiator_damping),
    ),
    (vr::PPF_GAIN, Field::Real(|p| &mut p.ppf_gain)),
    (vr::PPF_FREQUENCY, Field::Real(|p| &mut p.ppf_frequency)),
    (vr::PPF_DAMPING, Field::Real(|p| &mut p.ppf_damping)),
    (vr::PIEZO_CONSTANT, Field::Real(|p| &mut p.piezo_constant)),
    (vr::VOLTAGE_MIN, Field::Real(|p| &mut p.voltage_min)),
    (vr::VOLTAGE_MAX, Field::Real(|p| &mut p.voltage_max)),
    (
        vr::STRAIN_REFERENCE,
        Field::Real(|p| &mut p.strain_reference),
    ),
    (vr::SAMPLE_PERIOD, Field::Real(|p| &mut p.sample_period)),
];

impl Model for ControllerFmu {
    const DESCRIPTION: Description = crate::description::DESCRIPTION;
    const STATE_MAGIC: [u8; 8] = *b"FLCTSTAT";
    const STATE_FORMAT_VERSION: u32 = 1;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = ControllerParameters;
    type Inputs = f64;
    type Outputs = f64;
    type Snapshot = ControllerSnapshot;

    fn parameters(&mut self) -> &mut ControllerParameters {
        &mut self.params
    }

    fn inputs(&mut self) -> &mut f64 {
        &mut self.strain
    }

    /// The output now: the built controller's preview, or before initialisation ends that of a
    /// controller built from the parameters as set.
    fn outputs(&mut self, ctx: &Context) -> Outcome<f64> {
        let preview = match &self.controller {
            Some(c) if ctx.interface() == Interface::ModelExchange => {
                exchange::output(ctx, c, self.strain)
            }
            Some(c) => c.preview(self.strain),
            None => Controller::new(&self.params).and_then(|c| c.preview(self.strain)),
        };
        preview.or_else(|e| refuse(message(e)))
    }

    /// Parameters the controller cannot run with are refused (the master may correct them and
    /// call again), each message naming every parameter involved.
    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        self.controller = Some(Controller::new(&self.params).or_else(|e| refuse(message(e)))?);
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _t: f64, h: f64) -> Outcome {
        let Some(c) = &mut self.controller else {
            return fail("the controller was not built (initialisation did not end)");
        };
        match c.advance(self.strain, h) {
            Ok(()) => Ok(()),
            Err(e @ ControlError::StepNotMultiple { .. }) => refuse(message(e)),
            Err(e) => fail(message(e)),
        }
    }

    /// The samples due now, then the next sample's time.
    fn update_discrete_states(&mut self, ctx: &Context) -> Outcome<EventUpdate> {
        let Some(c) = &mut self.controller else {
            return fail("the controller was not built (initialisation did not end)");
        };
        let next = exchange::update(ctx, c, self.strain).or_else(|e| fail(message(e)))?;
        Ok(EventUpdate {
            next_time_event: Some(next),
            ..EventUpdate::default()
        })
    }

    fn snapshot(&self, _: &Context) -> ControllerSnapshot {
        ControllerSnapshot {
            params: self.params.clone(),
            strain: self.strain,
            state: self.controller.as_ref().map(|c| *c.state()),
        }
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<ControllerSnapshot>) -> Outcome {
        let controller = match &s.state {
            None => None,
            Some(state) => {
                let mut c = Controller::new(&s.params).or_else(|e| refuse(message(e)))?;
                c.set_state(*state).or_else(|e| refuse(message(e)))?;
                Some(c)
            }
        };
        *self = ControllerFmu {
            params: s.params.clone(),
            strain: s.strain,
            controller,
        };
        Ok(())
    }

    fn check_snapshot(s: &Snapshot<ControllerSnapshot>) -> Outcome {
        if !s.strain.is_finite() {
            return refuse(format!("state: strain = {} is not finite", s.strain));
        }
        if let Some(state) = &s.state {
            let mut c = Controller::new(&s.params).or_else(|e| refuse(format!("state: {e}")))?;
            c.set_state(*state)
                .or_else(|e| refuse(format!("state: {e}")))?;
        }
        Ok(())
    }
}

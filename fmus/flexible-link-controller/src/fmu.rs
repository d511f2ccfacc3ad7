//! The FlexibleLinkController FMU: the [`Controller`] behind the generic FMI 2.0 glue.
//!
//! At a communication point the output is the next sample's voltage for the strain now set
//! (direct feedthrough, [`Controller::preview`]); fmi2DoStep over h runs the h/T samples of the
//! step with that strain held and refuses a step that is not a whole multiple of T.

use fmi2_export::{fail, refuse, unhandled, Context, Model, Outcome, Snapshot, Variable};
use serde::{Deserialize, Serialize};

use crate::description::vr;
use crate::law::{ControlError, Controller, ControllerParameters, ControllerState, Law};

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

impl ControllerFmu {
    /// The output now: the built controller's preview, or before initialisation ends that of a
    /// controller built from the parameters as set.
    fn voltage(&self) -> Outcome<f64> {
        let preview = match &self.controller {
            Some(c) => c.preview(self.strain),
            None => Controller::new(&self.params).and_then(|c| c.preview(self.strain)),
        };
        preview.or_else(|e| refuse(message(e)))
    }
}

impl Model for ControllerFmu {
    const GUID: &'static str = crate::description::GUID;
    const MODEL_IDENTIFIER: &'static str = crate::description::MODEL_IDENTIFIER;
    const VARIABLES: &'static [Variable] = crate::description::VARIABLES;
    const LOG_CATEGORIES: &'static [&'static str] = crate::description::LOG_CATEGORIES;
    const STATE_MAGIC: [u8; 8] = *b"FLCTSTAT";
    const STATE_FORMAT_VERSION: u32 = 1;
    type Snapshot = ControllerSnapshot;

    fn get_real(&mut self, _: &Context, v: &'static Variable) -> Outcome<f64> {
        let p = &self.params;
        Ok(match v.vr {
            vr::STRAIN => self.strain,
            vr::ACTUATOR_VOLTAGE => return self.voltage(),
            vr::PROPORTIONAL_GAIN => p.proportional_gain,
            vr::RATE_GAIN => p.rate_gain,
            vr::DIFFERENTIATOR_FREQUENCY => p.differentiator_frequency,
            vr::DIFFERENTIATOR_DAMPING => p.differentiator_damping,
            vr::PPF_GAIN => p.ppf_gain,
            vr::PPF_FREQUENCY => p.ppf_frequency,
            vr::PPF_DAMPING => p.ppf_damping,
            vr::PIEZO_CONSTANT => p.piezo_constant,
            vr::VOLTAGE_MIN => p.voltage_min,
            vr::VOLTAGE_MAX => p.voltage_max,
            vr::STRAIN_REFERENCE => p.strain_reference,
            vr::SAMPLE_PERIOD => p.sample_period,
            _ => return unhandled(v),
        })
    }

    fn get_integer(&mut self, _: &Context, v: &'static Variable) -> Outcome<i32> {
        match v.vr {
            vr::LAW => Ok(self.params.law as i32),
            _ => unhandled(v),
        }
    }

    fn set_reals(&mut self, _: &Context, values: &[(&'static Variable, f64)]) -> Outcome {
        let mut p = self.params.clone();
        let mut strain = self.strain;
        for &(v, x) in values {
            let field = match v.vr {
                vr::STRAIN => &mut strain,
                vr::PROPORTIONAL_GAIN => &mut p.proportional_gain,
                vr::RATE_GAIN => &mut p.rate_gain,
                vr::DIFFERENTIATOR_FREQUENCY => &mut p.differentiator_frequency,
                vr::DIFFERENTIATOR_DAMPING => &mut p.differentiator_damping,
                vr::PPF_GAIN => &mut p.ppf_gain,
                vr::PPF_FREQUENCY => &mut p.ppf_frequency,
                vr::PPF_DAMPING => &mut p.ppf_damping,
                vr::PIEZO_CONSTANT => &mut p.piezo_constant,
                vr::VOLTAGE_MIN => &mut p.voltage_min,
                vr::VOLTAGE_MAX => &mut p.voltage_max,
                vr::STRAIN_REFERENCE => &mut p.strain_reference,
                vr::SAMPLE_PERIOD => &mut p.sample_period,
                _ => return unhandled(v),
            };
            *field = x;
        }
        self.params = p;
        self.strain = strain;
        Ok(())
    }

    fn set_integers(&mut self, _: &Context, values: &[(&'static Variable, i32)]) -> Outcome {
        let mut law = self.params.law;
        for &(v, x) in values {
            match v.vr {
                vr::LAW => match Law::from_code(x) {
                    Some(l) => law = l,
                    None => return refuse(format!("law = {x}: must be 1 (P), 2 or 3")),
                },
                _ => return unhandled(v),
            }
        }
        self.params.law = law;
        Ok(())
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        match Controller::new(&self.params) {
            Ok(c) => {
                self.controller = Some(c);
                Ok(())
            }
            Err(e) => fail(message(e)),
        }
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

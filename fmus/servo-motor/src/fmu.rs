//! The ServoMotor FMU: the [`Servo`] behind the generic FMI 2.0 glue.
//!
//! At a communication point the output is the next sample's torque for the inputs now set
//! (direct feedthrough, [`Servo::preview`]); fmi2DoStep over h runs the h/T samples of the step
//! with those inputs held and refuses a step that is not a whole multiple of T.
//!
//! The glue gets and sets every variable through [`FIELDS`], checked against the description
//! (declared min/max included); [`ServoParameters::validate`] makes the checks that involve
//! several parameters (the sampled loop's stability), at fmi2ExitInitializationMode.

use control_laws::{ControlError, Servo, ServoInputs, ServoParameters, ServoState};
use fmi2_export::{fail, refuse, Context, Description, Field, Fields, Model, Outcome, Snapshot};
use serde::{Deserialize, Serialize};

use crate::description::vr;

/// The model's part of an FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ServoSnapshot {
    /// The parameters as set.
    pub params: ServoParameters,
    /// The inputs as set.
    pub inputs: ServoInputs,
    /// The servo's state once initialisation has ended.
    pub state: Option<ServoState>,
}

/// The FMU instance's model: parameters and inputs as set, and the servo once built.
#[derive(Clone, Debug, Default)]
pub struct ServoFmu {
    params: ServoParameters,
    inputs: ServoInputs,
    servo: Option<Servo>,
}

fn message(e: ControlError) -> String {
    e.to_string()
}

/// A derived gain, refused when the parameters as set overflow it.
fn gain(name: &str, value: f64, p: &ServoParameters) -> Outcome<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        refuse(format!(
            "{name} = {value}: inertia = {} and bandwidth = {} Hz overflow it",
            p.inertia, p.bandwidth
        ))
    }
}

/// The field of one of the servo's variables.
type ServoField = Field<ServoParameters, ServoInputs, f64, ServoFmu>;

/// Where each variable of the description lives: the five inputs, the torque output (the
/// model's only output, so the outputs are that one number), the parameters and the two
/// gains derived from them.
pub const FIELDS: &[(u32, ServoField)] = &[
    (
        vr::REFERENCE_ANGLE,
        Field::Input {
            value: |i| &mut i.reference_angle,
            rate: None,
        },
    ),
    (
        vr::REFERENCE_SPEED,
        Field::Input {
            value: |i| &mut i.reference_speed,
            rate: None,
        },
    ),
    (
        vr::REFERENCE_ACCELERATION,
        Field::Input {
            value: |i| &mut i.reference_acceleration,
            rate: None,
        },
    ),
    (
        vr::MOTOR_ANGLE,
        Field::Input {
            value: |i| &mut i.motor_angle,
            rate: None,
        },
    ),
    (
        vr::MOTOR_SPEED,
        Field::Input {
            value: |i| &mut i.motor_speed,
            rate: None,
        },
    ),
    (vr::MOTOR_TORQUE, Field::Output(|torque| *torque)),
    (vr::INERTIA, Field::Real(|p| &mut p.inertia)),
    (vr::BANDWIDTH, Field::Real(|p| &mut p.bandwidth)),
    (vr::DAMPING_RATIO, Field::Real(|p| &mut p.damping_ratio)),
    (vr::TORQUE_LIMIT, Field::Real(|p| &mut p.torque_limit)),
    (vr::SAMPLE_PERIOD, Field::Real(|p| &mut p.sample_period)),
    (
        vr::HIGH_FREQUENCY_INERTIA,
        Field::Real(|p| &mut p.high_frequency_inertia),
    ),
    (
        vr::PROPORTIONAL_GAIN,
        Field::Calculated(|m, _| {
            gain("proportional_gain", m.params.proportional_gain(), &m.params)
        }),
    ),
    (
        vr::DERIVATIVE_GAIN,
        Field::Calculated(|m, _| gain("derivative_gain", m.params.derivative_gain(), &m.params)),
    ),
];

impl Model for ServoFmu {
    const DESCRIPTION: Description = crate::description::DESCRIPTION;
    const STATE_MAGIC: [u8; 8] = *b"SRVOSTAT";
    const STATE_FORMAT_VERSION: u32 = 2;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = ServoParameters;
    type Inputs = ServoInputs;
    type Outputs = f64;
    type Snapshot = ServoSnapshot;

    fn parameters(&mut self) -> &mut ServoParameters {
        &mut self.params
    }

    fn inputs(&mut self) -> &mut ServoInputs {
        &mut self.inputs
    }

    /// The output now: the built servo's preview, or before initialisation ends that of a
    /// servo built from the parameters as set.
    fn outputs(&mut self, _: &Context) -> Outcome<f64> {
        let preview = match &self.servo {
            Some(s) => s.preview(&self.inputs),
            None => Servo::new(&self.params).and_then(|s| s.preview(&self.inputs)),
        };
        preview.or_else(|e| refuse(message(e)))
    }

    /// Parameters the servo cannot run with are refused (the master may correct them and call
    /// again), each message naming every parameter involved.
    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        self.servo = Some(Servo::new(&self.params).or_else(|e| refuse(message(e)))?);
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _t: f64, h: f64) -> Outcome {
        let Some(s) = &mut self.servo else {
            return fail("the servo was not built (initialisation did not end)");
        };
        match s.advance(&self.inputs, h) {
            Ok(()) => Ok(()),
            Err(e @ ControlError::StepNotMultiple { .. }) => refuse(message(e)),
            Err(e) => fail(message(e)),
        }
    }

    fn snapshot(&self, _: &Context) -> ServoSnapshot {
        ServoSnapshot {
            params: self.params.clone(),
            inputs: self.inputs,
            state: self.servo.as_ref().map(|s| *s.state()),
        }
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<ServoSnapshot>) -> Outcome {
        let servo = match &s.state {
            None => None,
            Some(state) => {
                let mut servo = Servo::new(&s.params).or_else(|e| refuse(message(e)))?;
                servo.set_state(*state).or_else(|e| refuse(message(e)))?;
                Some(servo)
            }
        };
        *self = ServoFmu {
            params: s.params.clone(),
            inputs: s.inputs,
            servo,
        };
        Ok(())
    }

    fn check_snapshot(s: &Snapshot<ServoSnapshot>) -> Outcome {
        for (name, value) in s.inputs.named() {
            if !value.is_finite() {
                return refuse(format!("state: {name} = {value} is not finite"));
            }
        }
        if let Some(state) = &s.state {
            let mut servo = Servo::new(&s.params).or_else(|e| refuse(format!("state: {e}")))?;
            servo
                .set_state(*state)
                .or_else(|e| refuse(format!("state: {e}")))?;
        }
        Ok(())
    }
}

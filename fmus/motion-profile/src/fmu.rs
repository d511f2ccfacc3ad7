//! The MotionProfile FMU: a [`Profile`] behind the generic FMI 2.0 glue.
//!
//! Its outputs at the FMU's time t are θ(t), θ̇(t) and the mean of θ̈ over
//! [t, t + communication_step]: a fixed-step master (libcosim and the like) reads the outputs at
//! t and then steps every FMU from t to t + h, so with communication_step = h the plant holds
//! exactly the mean θ̈ of the step it is taking and reaches θ̇(t + h) exactly. In
//! Co-Simulation the profile has no state but time, which the glue keeps.
//!
//! In Model Exchange motor_acceleration is θ̈(t) itself (the master integrates), and the
//! profile's corners are time events ([`exchange`]); its one discrete state, the time of the
//! last event handled, makes θ̈ at a corner the value after the jump once the event there is
//! done.
//!
//! The glue gets and sets every variable through [`FIELDS`], checked against the description
//! (declared min/max included); [`MotionParameters::build`] makes the checks that involve
//! several parameters, at fmi2ExitInitializationMode.

use fmi2_export::{
    refuse, Category, Context, Description, EventUpdate, Field, Fields, Interface, Model, Outcome,
    Snapshot,
};
use serde::{Deserialize, Serialize};

use crate::description::vr;
use motion_laws::{Profile, Shape};

pub mod exchange;

/// The parameters, as set; also the model's part of an FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionParameters {
    /// 1 = cycloidal, 2 = bang-bang, 3 = trapezoidal.
    pub profile: i32,
    /// Θ [rad].
    pub angle: f64,
    /// T [s].
    pub duration: f64,
    /// When the move starts [s].
    pub start_time: f64,
    /// The trapezoidal profile's acceleration share of T.
    pub acceleration_fraction: f64,
    /// The step the mean θ̈ is taken over [s].
    pub communication_step: f64,
}

impl Default for MotionParameters {
    /// The description's start values.
    fn default() -> Self {
        MotionParameters {
            profile: 2,
            angle: std::f64::consts::FRAC_PI_2,
            duration: 0.3,
            start_time: 0.0,
            acceleration_fraction: 0.25,
            communication_step: 1e-3,
        }
    }
}

impl MotionParameters {
    /// The profile these parameters define, or the reason they define none.
    pub fn build(&self) -> Result<Profile, String> {
        let shape = match self.profile {
            1 => Shape::Cycloidal,
            2 => Shape::BangBang,
            3 => Shape::Trapezoidal {
                acceleration_fraction: self.acceleration_fraction,
            },
            x => return Err(format!("profile = {x}: must be 1, 2 or 3")),
        };
        let h = self.communication_step;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communication_step = {h}: must be finite and > 0"));
        }
        Profile::new(shape, self.angle, self.duration, self.start_time).map_err(|e| e.to_string())
    }
}

/// The outputs at the FMU's time t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionOutputs {
    /// The mean θ̈ over [t, t + communication_step] (Co-Simulation), θ̈(t) (Model Exchange)
    /// [rad/s²].
    pub motor_acceleration: f64,
    /// θ̇(t) [rad/s].
    pub motor_speed: f64,
    /// θ(t) [rad].
    pub motor_angle: f64,
}

/// The model's part of an FMU state: the parameters as set and the discrete state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MotionState {
    /// The parameters.
    pub params: MotionParameters,
    /// The time of the last event handled by fmi2NewDiscreteStates (Model Exchange only;
    /// `None` before the first and always in Co-Simulation) [s].
    pub handled_event: Option<f64>,
}

/// The FMU instance's model.
#[derive(Clone, Debug, Default)]
pub struct MotionFmu {
    params: MotionParameters,
    /// The discrete state of Model Exchange: when the last event was handled, so that θ̈ at a
    /// corner is the left limit until the event there and the value after the jump from it
    /// on (the same instant in continuous-time mode on both sides of the event).
    handled_event: Option<f64>,
    /// The profile has no inputs: the glue's view of them is this empty value.
    inputs: (),
    profile: Option<Profile>,
    /// Whether a step other than communication_step has been logged already.
    warned: bool,
}

/// The field of one of the profile's variables.
type MotionField = Field<MotionParameters, (), MotionOutputs, MotionFmu>;

/// Where each variable of the description lives: the outputs and the parameters.
pub const FIELDS: &[(u32, MotionField)] = &[
    (
        vr::MOTOR_ACCELERATION,
        Field::Output(|y| y.motor_acceleration),
    ),
    (vr::MOTOR_SPEED, Field::Output(|y| y.motor_speed)),
    (vr::MOTOR_ANGLE, Field::Output(|y| y.motor_angle)),
    (vr::PROFILE, Field::Integer(|p| &mut p.profile)),
    (vr::ANGLE, Field::Real(|p| &mut p.angle)),
    (vr::DURATION, Field::Real(|p| &mut p.duration)),
    (vr::START_TIME, Field::Real(|p| &mut p.start_time)),
    (
        vr::ACCELERATION_FRACTION,
        Field::Real(|p| &mut p.acceleration_fraction),
    ),
    (
        vr::COMMUNICATION_STEP,
        Field::Real(|p| &mut p.communication_step),
    ),
];

impl MotionFmu {
    fn profile(&self) -> Outcome<Profile> {
        match self.profile {
            Some(p) => Ok(p),
            None => self.params.build().or_else(refuse),
        }
    }
}

impl Model for MotionFmu {
    const DESCRIPTION: Description = crate::description::DESCRIPTION;
    const STATE_MAGIC: [u8; 8] = *b"MOTNSTAT";
    /// Version 2 added the time of the last handled event to the parameters of version 1.
    const STATE_FORMAT_VERSION: u32 = 2;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = MotionParameters;
    type Inputs = ();
    type Outputs = MotionOutputs;
    type Snapshot = MotionState;

    fn parameters(&mut self) -> &mut MotionParameters {
        &mut self.params
    }

    fn inputs(&mut self) -> &mut () {
        &mut self.inputs
    }

    fn outputs(&mut self, ctx: &Context) -> Outcome<MotionOutputs> {
        let profile = self.profile()?;
        let t = ctx.time();
        let motor_acceleration = match ctx.interface() {
            Interface::CoSimulation => {
                profile.average_acceleration(t, self.params.communication_step)
            }
            // At a corner, the value before the jump until its event is handled, the value
            // after it from then on; in event mode the value after it.
            Interface::ModelExchange if ctx.phase() == fmi2_export::Phase::ContinuousTimeMode => {
                exchange::acceleration_in_continuous_time(&profile, t, self.handled_event)
            }
            Interface::ModelExchange => profile.acceleration_at(t),
        };
        Ok(MotionOutputs {
            motor_acceleration,
            motor_speed: profile.speed_at(t),
            motor_angle: profile.angle_at(t),
        })
    }

    /// Parameters that define no profile are refused (the master may correct them and call
    /// again), the message naming every parameter involved.
    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        self.profile = Some(self.params.build().or_else(refuse)?);
        Ok(())
    }

    fn do_step(&mut self, ctx: &Context, _t: f64, h: f64) -> Outcome {
        let step = self.params.communication_step;
        if !self.warned && (h - step).abs() > 1e-9 * step {
            // Not an error: the output is still the profile's mean θ̈ over communication_step,
            // only a plant stepping by h no longer reaches θ̇ exactly.
            ctx.log(
                Category::Warning,
                &format!(
                    "step h = {h} s differs from communication_step = {step} s: \
                     motor_acceleration is averaged over communication_step"
                ),
            );
            self.warned = true;
        }
        Ok(())
    }

    fn snapshot(&self, _: &Context) -> MotionState {
        MotionState {
            params: self.params.clone(),
            handled_event: self.handled_event,
        }
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<MotionState>) -> Outcome {
        let profile = match s.phase {
            fmi2_export::Phase::Instantiated | fmi2_export::Phase::InitializationMode => None,
            _ => Some(s.params.build().or_else(refuse)?),
        };
        *self = MotionFmu {
            params: s.params.clone(),
            handled_event: s.handled_event,
            inputs: (),
            profile,
            warned: false,
        };
        Ok(())
    }

    /// The event at `ctx.time()` is handled: θ̈ there is the value after the jump from now on
    /// (at a corner; elsewhere the closed form is continuous and nothing changes). The update
    /// announces the next corner. Repeated at the same time it changes nothing, so one update
    /// ends the event iteration.
    fn update_discrete_states(&mut self, ctx: &Context) -> Outcome<EventUpdate> {
        let next_time_event = exchange::next_corner(&self.profile()?, ctx.time());
        self.handled_event = Some(ctx.time());
        Ok(EventUpdate {
            next_time_event,
            ..EventUpdate::default()
        })
    }

    fn check_snapshot(s: &Snapshot<MotionState>) -> Outcome {
        match (s.phase, s.handled_event) {
            (_, Some(t)) if !t.is_finite() => refuse(format!(
                "state: the last handled event time {t} is not finite"
            )),
            (
                fmi2_export::Phase::Instantiated | fmi2_export::Phase::InitializationMode,
                Some(t),
            ) => refuse(format!(
                "state: an event handled at {t} before initialization ended (phase {:?})",
                s.phase
            )),
            (fmi2_export::Phase::Instantiated | fmi2_export::Phase::InitializationMode, None) => {
                Ok(())
            }
            _ => s
                .params
                .build()
                .map(|_| ())
                .or_else(|e| refuse(format!("state: {e}"))),
        }
    }
}

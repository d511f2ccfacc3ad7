//! The MotionProfile FMU: a [`Profile`] behind the generic FMI 2.0 glue.
//!
//! Its outputs at the FMU's time t are θ(t), θ̇(t) and the mean of θ̈ over
//! [t, t + communication_step]: a fixed-step master (libcosim and the like) reads the outputs at
//! t and then steps every FMU from t to t + h, so with communication_step = h the plant holds
//! exactly the mean θ̈ of the step it is taking and reaches θ̇(t + h) exactly. The profile has
//! no state but time, which the glue keeps.

use fmi2_export::{fail, refuse, unhandled, Category, Context, Model, Outcome, Snapshot, Variable};
use serde::{Deserialize, Serialize};

use crate::description::vr;
use crate::profile::{Profile, Shape};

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

/// The FMU instance's model.
#[derive(Clone, Debug, Default)]
pub struct MotionFmu {
    params: MotionParameters,
    profile: Option<Profile>,
    /// Whether a step other than communication_step has been logged already.
    warned: bool,
}

impl MotionFmu {
    fn profile(&self) -> Outcome<Profile> {
        match self.profile {
            Some(p) => Ok(p),
            None => self.params.build().or_else(refuse),
        }
    }
}

impl Model for MotionFmu {
    const GUID: &'static str = crate::description::GUID;
    const MODEL_IDENTIFIER: &'static str = crate::description::MODEL_IDENTIFIER;
    const VARIABLES: &'static [Variable] = crate::description::VARIABLES;
    const LOG_CATEGORIES: &'static [&'static str] = crate::description::LOG_CATEGORIES;
    const STATE_MAGIC: [u8; 8] = *b"MOTNSTAT";
    const STATE_FORMAT_VERSION: u32 = 1;
    type Snapshot = MotionParameters;

    fn get_real(&mut self, ctx: &Context, v: &'static Variable) -> Outcome<f64> {
        let p = &self.params;
        let t = ctx.time();
        Ok(match v.vr {
            vr::MOTOR_ACCELERATION => self
                .profile()?
                .average_acceleration(t, p.communication_step),
            vr::MOTOR_SPEED => self.profile()?.speed_at(t),
            vr::MOTOR_ANGLE => self.profile()?.angle_at(t),
            vr::ANGLE => p.angle,
            vr::DURATION => p.duration,
            vr::START_TIME => p.start_time,
            vr::ACCELERATION_FRACTION => p.acceleration_fraction,
            vr::COMMUNICATION_STEP => p.communication_step,
            _ => return unhandled(v),
        })
    }

    fn get_integer(&mut self, _: &Context, v: &'static Variable) -> Outcome<i32> {
        match v.vr {
            vr::PROFILE => Ok(self.params.profile),
            _ => unhandled(v),
        }
    }

    fn set_reals(&mut self, _: &Context, values: &[(&'static Variable, f64)]) -> Outcome {
        let mut p = self.params.clone();
        for &(v, x) in values {
            let field = match v.vr {
                vr::ANGLE => &mut p.angle,
                vr::DURATION => &mut p.duration,
                vr::START_TIME => &mut p.start_time,
                vr::ACCELERATION_FRACTION => &mut p.acceleration_fraction,
                vr::COMMUNICATION_STEP => &mut p.communication_step,
                _ => return unhandled(v),
            };
            *field = x;
        }
        self.params = p;
        Ok(())
    }

    fn set_integers(&mut self, _: &Context, values: &[(&'static Variable, i32)]) -> Outcome {
        let mut p = self.params.clone();
        for &(v, x) in values {
            match v.vr {
                vr::PROFILE => p.profile = x,
                _ => return unhandled(v),
            }
        }
        self.params = p;
        Ok(())
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        match self.params.build() {
            Ok(p) => {
                self.profile = Some(p);
                Ok(())
            }
            Err(e) => fail(e),
        }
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

    fn snapshot(&self, _: &Context) -> MotionParameters {
        self.params.clone()
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<MotionParameters>) -> Outcome {
        let profile = match s.phase {
            fmi2_export::Phase::Instantiated | fmi2_export::Phase::InitializationMode => None,
            _ => Some(s.model.build().or_else(refuse)?),
        };
        *self = MotionFmu {
            params: s.model.clone(),
            profile,
            warned: false,
        };
        Ok(())
    }

    fn check_snapshot(s: &Snapshot<MotionParameters>) -> Outcome {
        match s.phase {
            fmi2_export::Phase::Instantiated | fmi2_export::Phase::InitializationMode => Ok(()),
            _ => s
                .model
                .build()
                .map(|_| ())
                .or_else(|e| refuse(format!("state: {e}"))),
        }
    }
}

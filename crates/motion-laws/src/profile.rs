//! The three profile shapes and their closed forms.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// The shape of a rest-to-rest move.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub enum Shape {
    /// θ̈ is one sine period: θ̇ and θ̈ are zero at both ends, so the move starts and stops
    /// without an acceleration jump.
    Cycloidal,
    /// Full acceleration for the first half, full deceleration for the second: the shortest
    /// move for a given peak |θ̈|, with jumps of θ̈ at the start, the middle and the end.
    BangBang,
    /// Constant acceleration for `acceleration_fraction`·T, cruise at constant speed, then the
    /// mirror-image deceleration; a fraction of 0.5 is the bang-bang move.
    Trapezoidal {
        /// Share of the duration spent accelerating (as much decelerating), in (0, 0.5].
        acceleration_fraction: f64,
    },
}

/// A profile the closed forms cannot honour, naming the value.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ProfileError {
    /// A parameter outside its range.
    #[error("{name} = {value}: {reason}")]
    Invalid {
        /// The parameter's name as the FMU names it.
        name: &'static str,
        /// The refused value.
        value: f64,
        /// What the value must be.
        reason: &'static str,
    },
    /// A trapezoidal move's acceleration fraction outside (0, 0.5].
    #[error(
        "acceleration_fraction = {0} must be in (0, 0.5] for profile = 3 (trapezoidal): the \
         acceleration and deceleration phases cannot overlap"
    )]
    TrapezoidFraction(f64),
    /// A move so short for its angle that its peak acceleration overflows.
    #[error(
        "duration = {duration} is so short for angle = {angle} that the acceleration overflows"
    )]
    TooFast {
        /// The move's duration [s].
        duration: f64,
        /// The angle turned [rad].
        angle: f64,
    },
}

/// A rest-to-rest move of `angle` in `duration` from `start_time` on: at rest at 0 before,
/// at rest at `angle` after.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    shape: Shape,
    angle: f64,
    duration: f64,
    start_time: f64,
}

/// θ, θ̇, θ̈ at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Kinematics {
    /// θ [rad].
    pub angle: f64,
    /// θ̇ [rad/s].
    pub speed: f64,
    /// θ̈ [rad/s²].
    pub acceleration: f64,
}

impl Profile {
    /// Checks the values: a finite angle, a finite duration > 0, a finite start time and, for
    /// the trapezoidal shape, a fraction in (0, 0.5].
    pub fn new(
        shape: Shape,
        angle: f64,
        duration: f64,
        start_time: f64,
    ) -> Result<Self, ProfileError> {
        let invalid = |name, value, reason| {
            Err(ProfileError::Invalid {
                name,
                value,
                reason,
            })
        };
        if !angle.is_finite() {
            return invalid("angle", angle, "must be finite");
        }
        if !(duration.is_finite() && duration > 0.0) {
            return invalid("duration", duration, "must be finite and > 0");
        }
        if !start_time.is_finite() {
            return invalid("start_time", start_time, "must be finite");
        }
        if let Shape::Trapezoidal {
            acceleration_fraction: a,
        } = shape
        {
            if !(a > 0.0 && a <= 0.5) {
                return Err(ProfileError::TrapezoidFraction(a));
            }
        }
        // A move so short or so long that its peak acceleration overflows is no move.
        let profile = Profile {
            shape,
            angle,
            duration,
            start_time,
        };
        if !profile.peak_acceleration().is_finite() {
            return Err(ProfileError::TooFast { duration, angle });
        }
        Ok(profile)
    }

    /// The shape.
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// The angle turned [rad].
    pub fn angle(&self) -> f64 {
        self.angle
    }

    /// The move's duration [s].
    pub fn duration(&self) -> f64 {
        self.duration
    }

    /// When the move starts [s].
    pub fn start_time(&self) -> f64 {
        self.start_time
    }

    /// When the move ends [s].
    pub fn end_time(&self) -> f64 {
        self.start_time + self.duration
    }

    /// The largest |θ̈| of the move [rad/s²].
    pub fn peak_acceleration(&self) -> f64 {
        let t = self.duration;
        match self.shape {
            Shape::Cycloidal => 2.0 * PI * self.angle.abs() / (t * t),
            Shape::BangBang => 4.0 * self.angle.abs() / (t * t),
            Shape::Trapezoidal {
                acceleration_fraction: a,
            } => self.angle.abs() / (a * (1.0 - a) * t * t),
        }
    }

    /// θ, θ̇ and θ̈ at time `t`; θ̈ is taken right-continuous at its jumps.
    pub fn at(&self, t: f64) -> Kinematics {
        let tau = t - self.start_time;
        let big_t = self.duration;
        if tau.is_nan() || tau < 0.0 {
            return Kinematics::default();
        }
        if tau >= big_t {
            return Kinematics {
                angle: self.angle,
                ..Kinematics::default()
            };
        }
        match self.shape {
            Shape::Cycloidal => {
                let phase = 2.0 * PI * tau / big_t;
                Kinematics {
                    angle: self.angle * (tau / big_t - phase.sin() / (2.0 * PI)),
                    speed: self.angle / big_t * (1.0 - phase.cos()),
                    acceleration: 2.0 * PI * self.angle / (big_t * big_t) * phase.sin(),
                }
            }
            Shape::BangBang => self.trapezoidal(tau, 0.5),
            Shape::Trapezoidal {
                acceleration_fraction,
            } => self.trapezoidal(tau, acceleration_fraction),
        }
    }

    /// The trapezoidal-velocity closed form at 0 ≤ τ < T with acceleration fraction `a`:
    /// θ̈ = ±A over the two ramps, A = Θ/(a(1−a)T²), cruise speed V = A·aT.
    fn trapezoidal(&self, tau: f64, a: f64) -> Kinematics {
        let big_t = self.duration;
        let accel = self.angle / (a * (1.0 - a) * big_t * big_t);
        let ramp = a * big_t;
        if tau < ramp {
            Kinematics {
                angle: 0.5 * accel * tau * tau,
                speed: accel * tau,
                acceleration: accel,
            }
        } else if tau < big_t - ramp {
            let cruise = accel * ramp;
            Kinematics {
                angle: 0.5 * accel * ramp * ramp + cruise * (tau - ramp),
                speed: cruise,
                acceleration: 0.0,
            }
        } else {
            // Counted back from the end, so θ reaches Θ exactly at τ = T.
            let remaining = big_t - tau;
            Kinematics {
                angle: self.angle - 0.5 * accel * remaining * remaining,
                speed: accel * remaining,
                acceleration: -accel,
            }
        }
    }

    /// θ(t) [rad].
    pub fn angle_at(&self, t: f64) -> f64 {
        self.at(t).angle
    }

    /// θ̇(t) [rad/s].
    pub fn speed_at(&self, t: f64) -> f64 {
        self.at(t).speed
    }

    /// θ̈(t) [rad/s²].
    pub fn acceleration_at(&self, t: f64) -> f64 {
        self.at(t).acceleration
    }

    /// The mean of θ̈ over [t, t + h], (θ̇(t + h) − θ̇(t))/h, for h > 0. Held over that step, it
    /// carries a plant from θ̇(t) to exactly θ̇(t + h): over a sequence of steps the sum of
    /// these times h telescopes to the change of θ̇, with no drift.
    pub fn average_acceleration(&self, t: f64, h: f64) -> f64 {
        (self.speed_at(t + h) - self.speed_at(t)) / h
    }
}

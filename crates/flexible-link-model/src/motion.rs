//! Prescribed motor motions: the model's input is θ̈(t); these give it in closed form.

use std::f64::consts::PI;

/// A rest-to-rest move of `angle` in `duration` with a cycloidal profile: θ̈ is one sine period,
/// θ̇ and θ̈ are zero at both ends, so the move itself excites no jump.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CycloidalMove {
    /// Angle Θ turned [rad].
    pub angle: f64,
    /// Duration T [s].
    pub duration: f64,
}

impl CycloidalMove {
    /// θ̈(t) = (2πΘ/T²) sin(2πt/T) for 0 ≤ t < T, else 0.
    pub fn acceleration(&self, t: f64) -> f64 {
        if (0.0..self.duration).contains(&t) {
            2.0 * PI * self.angle / (self.duration * self.duration)
                * (2.0 * PI * t / self.duration).sin()
        } else {
            0.0
        }
    }

    /// θ(t) = Θ (t/T − sin(2πt/T)/2π), Θ after the move.
    pub fn angle_at(&self, t: f64) -> f64 {
        if t <= 0.0 {
            0.0
        } else if t >= self.duration {
            self.angle
        } else {
            let s = t / self.duration;
            self.angle * (s - (2.0 * PI * s).sin() / (2.0 * PI))
        }
    }
}

/// The spin-up of Kane, Ryan & Banerjee (1987): θ̇(t) = (Ωs/T)(t − (T/2π) sin(2πt/T)) for t < T,
/// then Ωs; so θ̈(t) = (Ωs/T)(1 − cos(2πt/T)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpinUp {
    /// Ωs [rad/s].
    pub final_speed: f64,
    /// T [s].
    pub duration: f64,
}

impl SpinUp {
    /// θ̈(t) = (Ωs/T)(1 − cos(2πt/T)) for 0 ≤ t < T, else 0.
    pub fn acceleration(&self, t: f64) -> f64 {
        if (0.0..self.duration).contains(&t) {
            self.final_speed / self.duration * (1.0 - (2.0 * PI * t / self.duration).cos())
        } else {
            0.0
        }
    }
}

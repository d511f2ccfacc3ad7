//! The profile in Model Exchange: no continuous state (θ, θ̇ and θ̈ are closed forms of time);
//! the instants where θ̈ or its rate jumps (the move's start and end, and for the bang-bang and
//! trapezoidal moves the ends of the ramps) are time events, so an integrator downstream never
//! steps across one.
//!
//! At a corner θ̈ has two values at the same instant: the left limit, which continuous-time
//! mode must give while the integrator reaches the corner, and the value after the jump, which
//! it must give once the event at that instant has been handled (FMI 2.0 §3.1: the event
//! iteration's result is the right limit, and the integration restarts from it). What tells
//! them apart is the model's one discrete state, the time of the last event its discrete
//! update handled ([`acceleration_in_continuous_time`]).

use motion_laws::{Profile, Shape};

/// The smallest time from `start_time` + `offset` on at which the profile's closed form, which
/// compares τ = t − start_time with `offset`, is past the corner: the corner as the closed
/// form sees it, so the value after the event is the value after the jump.
fn corner(start_time: f64, offset: f64) -> f64 {
    let mut t = start_time + offset;
    while t - start_time < offset {
        t = t.next_up();
    }
    // The smallest such time: the one before it is still before the corner.
    while t.next_down() - start_time >= offset {
        t = t.next_down();
    }
    t
}

/// The profile's corners, in time order (a cycloidal move has two, the others four; the
/// bang-bang move's two ramp ends coincide).
pub fn corners(profile: &Profile) -> Vec<f64> {
    let (t0, big_t) = (profile.start_time(), profile.duration());
    let ramps = match profile.shape() {
        Shape::Cycloidal => None,
        Shape::BangBang => Some(0.5),
        Shape::Trapezoidal {
            acceleration_fraction,
        } => Some(acceleration_fraction),
    };
    let mut times = vec![corner(t0, 0.0)];
    if let Some(a) = ramps {
        // The offsets as the closed form computes them: the ramp a·T, and T − a·T.
        let ramp = a * big_t;
        times.push(corner(t0, ramp));
        times.push(corner(t0, big_t - ramp));
    }
    times.push(corner(t0, big_t));
    times.dedup();
    times
}

/// θ̈ as continuous-time mode sees it at `t`, `handled` being the time of the last event the
/// discrete update handled: at a corner later than that, the left limit (the jump is its
/// event's, which comes after); at a corner whose event is handled (at or before `handled`),
/// and anywhere off the corners, the closed form, which is right-continuous (the value after
/// the jump).
pub fn acceleration_in_continuous_time(profile: &Profile, t: f64, handled: Option<f64>) -> f64 {
    let pending = handled.is_none_or(|h| h < t);
    if pending && corners(profile).contains(&t) {
        // The corner is the first time past the jump, so the time before it is before.
        profile.acceleration_at(t.next_down())
    } else {
        profile.acceleration_at(t)
    }
}

/// The first corner after `t`, if the move has one left.
pub fn next_corner(profile: &Profile, t: f64) -> Option<f64> {
    corners(profile).into_iter().find(|&c| c > t)
}

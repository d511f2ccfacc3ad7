//! Rest-to-rest profiles of the motor angle θ(t), in closed form.
//!
//! A profile turns the motor by `angle` in `duration` seconds from `start_time` on, starting
//! and ending at rest. Besides θ, θ̇ and θ̈ at any instant, [`Profile::average_acceleration`]
//! gives the mean of θ̈ over an interval, (θ̇(t + h) − θ̇(t))/h: a plant that integrates a
//! θ̈ held over [t, t + h] then reaches the profile's θ̇ exactly at every communication point,
//! whatever the profile's discontinuities inside the step.

pub mod profile;

pub use profile::{Kinematics, Profile, ProfileError, Shape};

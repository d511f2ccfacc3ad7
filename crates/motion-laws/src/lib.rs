//! Rest-to-rest profiles of the motor angle θ(t), in closed form.
//!
//! A profile turns the motor by `angle` in `duration` seconds from `start_time` on, starting
//! and ending at rest. Besides θ, θ̇ and θ̈ at any instant, [`Profile::average_acceleration`]
//! gives the mean of θ̈ over an interval, (θ̇(t + h) − θ̇(t))/h: a plant that integrates a
//! θ̈ held over [t, t + h] then reaches the profile's θ̇ exactly at every communication point,
//! whatever the profile's discontinuities inside the step.
//!
//! A plain library (no FMI in it): the MotionProfile FMU (`fmus/motion-profile`) serves these
//! profiles over the generic glue, and the plant's tests, the demo and the controllers' tests
//! take their moves from here, so no binary needs an FMU crate for a closed form.

pub mod profile;

pub use profile::{Kinematics, Profile, ProfileError, Shape};

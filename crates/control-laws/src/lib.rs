//! Sampled-data control of the flexible link: the vibration laws — the P law of the paper, a
//! band-limited strain-rate law and positive position feedback (PPF), each E = f(ε) at the
//! controller's own sample period, clamped to the driver's limits — and the motor's rigid-body
//! position servo.
//!
//! - [`filter`]: second-order filters and their Tustin discretisation, prewarped at the filter's
//!   frequency;
//! - [`law`]: the vibration laws, their parameters and the sampled [`Controller`];
//! - [`servo`]: PD plus inertia feedforward with a torque limit, the sampled [`Servo`].
//!
//! A plain library (no FMI in it): the FlexibleLinkController FMU
//! (`fmus/flexible-link-controller`) serves the [`Controller`] and the ServoMotor FMU
//! (`fmus/servo-motor`) the [`Servo`] over the generic glue, and the closed-loop tests here run
//! them against the physics crate and an exactly integrated rigid inertia.

pub mod filter;
pub mod law;
pub mod servo;

pub use filter::{Biquad, BiquadState, ContinuousSecondOrder};
pub use law::{
    samples_in, ControlError, Controller, ControllerParameters, ControllerState, Law,
    MAX_SAMPLES_PER_STEP,
};
pub use servo::{Servo, ServoInputs, ServoParameters, ServoState};

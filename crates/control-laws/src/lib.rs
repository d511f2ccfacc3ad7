//! Sampled-data vibration control of the flexible link: the P law of the paper, a band-limited
//! strain-rate law and positive position feedback (PPF), each E = f(ε) at the controller's own
//! sample period, clamped to the driver's limits.
//!
//! - [`filter`]: second-order filters and their Tustin discretisation, prewarped at the filter's
//!   frequency;
//! - [`law`]: the laws, their parameters and the sampled [`Controller`].
//!
//! A plain library (no FMI in it): the FlexibleLinkController FMU
//! (`fmus/flexible-link-controller`) serves the [`Controller`] over the generic glue, and the
//! closed-loop tests here run it against the physics crate directly.

pub mod filter;
pub mod law;

pub use filter::{Biquad, BiquadState, ContinuousSecondOrder};
pub use law::{
    samples_in, ControlError, Controller, ControllerParameters, ControllerState, Law,
    MAX_SAMPLES_PER_STEP,
};

//! Calibration of the link's bending stiffness to a measured first frequency.
//!
//! Table I's values give a Model I f1 of about 8.79 Hz, while the paper reports 6.10 Hz (and
//! measured 6.07 Hz): its calculation used a softer link. This finds the link Iz that gives a
//! chosen f1, everything else as given.

use super::assembly::Beam;
use super::mesh::Mesh;
use super::modes::Modes;
use super::params::{ParameterError, Parameters};

/// The relative difference between f1 and the target at which the calibration stops.
pub const CALIBRATION_TOLERANCE: f64 = 1e-14;

/// First natural frequency [Hz] of the mesh these parameters define, at rest.
pub fn first_frequency(p: &Parameters) -> Result<f64, ParameterError> {
    p.validate()?;
    let mesh = Mesh::from_parameters(p)?;
    let beam = Beam::assemble(&mesh, p.stiffness_damping, p.mass_damping);
    Ok(Modes::at_rest(&beam).frequencies_hz[0])
}

/// The link area moment Iz [m⁴] for which the first frequency is `target_hz`.
///
/// f1 is nearly ∝ √Iz (the clamp part's EI is 10⁷ times the link's), so the fixed-point update
/// Iz ← Iz·(target/f1)² converges fast: each iteration multiplies the relative error by about
/// the clamp part's share of the first mode's flexibility. It stops once f1 is within
/// [`CALIBRATION_TOLERANCE`] of the target, which the eigen analysis can resolve because it finds
/// the low modes to machine precision whatever the clamp part's stiffness (docs/MODEL.md,
/// section Eigen analysis), or after 60 iterations.
pub fn link_area_moment_for(p: &Parameters, target_hz: f64) -> Result<f64, ParameterError> {
    if !(target_hz.is_finite() && target_hz > 0.0) {
        return Err(ParameterError::Invalid {
            name: "target frequency",
            value: target_hz,
            reason: "must be finite and > 0",
        });
    }
    let mut q = p.clone();
    for _ in 0..60 {
        let f1 = first_frequency(&q)?;
        let ratio = target_hz / f1;
        q.link.area_moment *= ratio * ratio;
        if (ratio - 1.0).abs() < CALIBRATION_TOLERANCE {
            break;
        }
    }
    Ok(q.link.area_moment)
}

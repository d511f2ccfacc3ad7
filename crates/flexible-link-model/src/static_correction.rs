//! The static correction of a truncated modal model (the mode-acceleration method).
//!
//! A model that keeps only the first n of the resting beam's modes loses the others' response.
//! Those modes are stiff, so to the slow loads of the hub and the actuator they respond
//! quasi-statically: their part of the deflection is the residual flexibility
//!
//!   R = K⁻¹ − Σᵢ<ₙ φᵢφᵢᵀ/ωᵢ²
//!
//! times the load F = −θ̈ f + m b (f the hub's inertial load per unit θ̈, b the actuator's unit
//! moment pair, m = d1·E the moment of the saturated voltage E). The modes being complete and
//! mass-normalised, R = Σᵢ≥ₙ φᵢφᵢᵀ/ωᵢ², which is how it is computed: a sum of the small terms
//! of the modes left out rather than K⁻¹F less the kept modes' nearly equal share (whose
//! difference loses digits: 2.6e-8 of the tip's gain with two modes kept), and exactly 0 when
//! every mode is kept.
//!
//! K is the resting beam's stiffness: the modes are the resting beam's, and the rotating
//! frame's −θ̇²M and the
//! stiffening θ̇²K_G change a truncated mode's stiffness ωᵢ² by about θ̇², a part θ̇²/ωᵢ² of
//! an already small correction (at most 3.6e-5 with two modes kept, at the cycloidal quarter
//! turn's peak 6.3 rad/s against ω₃ = 1051 rad/s), while a constant R keeps the correction a
//! fixed linear map of (θ̈, E) (docs/MODEL.md, section Static correction).
//!
//! The gauge strain and the tip deflection are rows s and t over the nodal displacements, so
//! the correction is four numbers: s·R f, s·R b, t·R f, t·R b, scaled to the inputs.

use nalgebra::DVector;

use super::link::FlexibleLink;
use super::sensor::{deflection_row, StrainGauge};

/// The truncated modes' quasi-static contribution to the gauge strain and the tip deflection,
/// linear in the hub acceleration θ̈ and the saturated actuator voltage E:
///
///   Δε = `strain_per_acceleration`·θ̈ + `strain_per_voltage`·E,
///   Δw = `tip_per_acceleration`·θ̈ + `tip_per_voltage`·E,
///
/// E the requested voltage clamped to [`voltage_min`, `voltage_max`] (so ∂/∂E of the requested
/// voltage is the per-voltage gain inside the limits and 0 outside). Added to the outputs of
/// the first [`kept_modes`] modes, it gives the outputs of the full model's static response
/// to the same loads.
///
/// [`voltage_min`]: StaticCorrection::voltage_min
/// [`voltage_max`]: StaticCorrection::voltage_max
/// [`kept_modes`]: StaticCorrection::kept_modes
#[derive(Clone, Debug, PartialEq)]
pub struct StaticCorrection {
    /// How many of the lowest modes the truncated model keeps (the correction is the rest's).
    pub kept_modes: usize,
    /// ∂Δε/∂θ̈ [1/(rad/s²)].
    pub strain_per_acceleration: f64,
    /// ∂Δε/∂E [1/V] (0 without an actuator).
    pub strain_per_voltage: f64,
    /// ∂Δw/∂θ̈ [m/(rad/s²)].
    pub tip_per_acceleration: f64,
    /// ∂Δw/∂E [m/V] (0 without an actuator).
    pub tip_per_voltage: f64,
    /// The driver's lowest voltage [V].
    pub voltage_min: f64,
    /// The driver's highest voltage [V].
    pub voltage_max: f64,
}

impl StaticCorrection {
    /// The correction of `link`'s model truncated to its first `kept_modes` modes (all of
    /// them when `kept_modes` is larger), for its current tunable parameters (piezo constant,
    /// driver limits, link thickness). None if a gain overflows.
    pub fn new(link: &FlexibleLink, kept_modes: usize) -> Option<StaticCorrection> {
        let beam = link.beam();
        let mesh = &beam.mesh;
        let params = link.parameters();
        let integrator = link.integrator();
        let n = kept_modes.min(integrator.mode_count());
        let strain_row = StrainGauge::new(
            mesh,
            params.gauge_position,
            params.link_thickness,
            params.gauge_element,
        )
        .strain_row();
        let tip_row = deflection_row(mesh, mesh.length());
        let omega2 = integrator.eigenvalues();
        // row·R·load as the sum over the modes left out: no difference of large numbers, and
        // exactly 0 when every mode is kept.
        let residual = |row: &DVector<f64>, modal_load: &[f64]| {
            let modal_row = integrator.project_row(row);
            (n..omega2.len())
                .map(|i| modal_row[i] * modal_load[i] / omega2[i])
                .sum::<f64>()
        };
        let (f, b) = (
            integrator.modal_rotation_load(),
            integrator.modal_moment_load(),
        );
        // Φᵀb is zero without an actuator, and so are the voltage's gains.
        let d1 = params.piezo_constant;
        let strain_per_acceleration = -residual(&strain_row, f);
        let tip_per_acceleration = -residual(&tip_row, f);
        let strain_per_voltage = d1 * residual(&strain_row, b);
        let tip_per_voltage = d1 * residual(&tip_row, b);
        let correction = StaticCorrection {
            kept_modes: n,
            strain_per_acceleration,
            strain_per_voltage,
            tip_per_acceleration,
            tip_per_voltage,
            voltage_min: params.voltage_min,
            voltage_max: params.voltage_max,
        };
        let gains = [
            strain_per_acceleration,
            strain_per_voltage,
            tip_per_acceleration,
            tip_per_voltage,
        ];
        gains.iter().all(|g| g.is_finite()).then_some(correction)
    }

    /// The voltage the driver delivers for `requested` [V].
    pub fn applied_voltage(&self, requested: f64) -> f64 {
        requested.clamp(self.voltage_min, self.voltage_max)
    }

    /// d(applied voltage)/d(requested) at `requested`: 1 on the driver's range (its ends
    /// included, the side the driver follows), 0 beyond it and for a range of one voltage,
    /// the convention of the actuator's moment slope.
    pub fn applied_voltage_slope(&self, requested: f64) -> f64 {
        let (low, high) = (self.voltage_min, self.voltage_max);
        if low < high && (low..=high).contains(&requested) {
            1.0
        } else {
            0.0
        }
    }

    /// Δε for hub acceleration `motor_acceleration` and the `requested` actuator voltage.
    pub fn strain(&self, motor_acceleration: f64, requested: f64) -> f64 {
        self.strain_per_acceleration * motor_acceleration
            + self.strain_per_voltage * self.applied_voltage(requested)
    }

    /// Δw for hub acceleration `motor_acceleration` and the `requested` actuator voltage [m].
    pub fn tip_deflection(&self, motor_acceleration: f64, requested: f64) -> f64 {
        self.tip_per_acceleration * motor_acceleration
            + self.tip_per_voltage * self.applied_voltage(requested)
    }
}

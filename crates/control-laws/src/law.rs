//! The control laws, sampled at the controller's own period, and their parameters.
//!
//! Signs (docs/MODEL.md, "Sign conventions"): a positive voltage gives v″ > 0 over the patch,
//! the gauge reads ε = −(h/2)·v″. Mode 1's curvature keeps one sign over the root, where both
//! patch and gauge sit, so with q1 its coordinate ε = −g·q1 and the moment m = d1·E drives it
//! with +b·m (g, b > 0). Hence:
//! - P, m = Kp·ε = −Kp·g·q1: a stiffness, which cannot damp;
//! - strain rate, m = Kd·ε̇ = −Kd·g·q̇1 below the differentiator's corner: a damper for Kd > 0;
//! - PPF, m = −Gp·ξ with ξ the filtered ε = −g·(filtered q1): the positive position feedback
//!   +Gp·g·(filtered q1) of the textbook form, which damps for Gp > 0.
//!
//! The closed-loop tests prove each sign with the plant in the loop.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use thiserror::Error;

use crate::filter::{Biquad, BiquadState, ContinuousSecondOrder};

/// Which law the controller runs (the FMU's `law` parameter: 1, 2, 3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Law {
    /// E = (Kp/d1)(ε − ε_d), the paper's law.
    Proportional = 1,
    /// E = (Kd/d1)·F(s)·(ε − ε_d), F(s) = s·ωc²/(s² + 2ζc·ωc·s + ωc²).
    StrainRate = 2,
    /// ξ̈ + 2ζf·ωf·ξ̇ + ωf²·ξ = ωf²·(ε − ε_d), E = −(Gp/d1)·ξ.
    PositivePositionFeedback = 3,
}

impl Law {
    /// The law for the FMU's integer code, if it is one.
    pub fn from_code(code: i32) -> Option<Law> {
        match code {
            1 => Some(Law::Proportional),
            2 => Some(Law::StrainRate),
            3 => Some(Law::PositivePositionFeedback),
            _ => None,
        }
    }
}

/// Everything that defines the controller. Gains are in moment units, so the same tuning
/// holds for any piezo constant d1.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ControllerParameters {
    /// The law to run.
    pub law: Law,
    /// Kp [N·m per unit strain].
    pub proportional_gain: f64,
    /// Kd [N·m·s per unit strain].
    pub rate_gain: f64,
    /// ωc/2π, the differentiator's corner [Hz].
    pub differentiator_frequency: f64,
    /// ζc, the differentiator's damping [1].
    pub differentiator_damping: f64,
    /// Gp [N·m per unit strain].
    pub ppf_gain: f64,
    /// ωf/2π, the PPF filter's frequency [Hz].
    pub ppf_frequency: f64,
    /// ζf, the PPF filter's damping [1].
    pub ppf_damping: f64,
    /// d1 [N·m/V].
    pub piezo_constant: f64,
    /// Lower output limit [V].
    pub voltage_min: f64,
    /// Upper output limit [V].
    pub voltage_max: f64,
    /// ε_d [1].
    pub strain_reference: f64,
    /// The sampling period T [s].
    pub sample_period: f64,
}

impl Default for ControllerParameters {
    /// The PPF tuning measured for Table I's Model II at 1 kHz (ωf at its f1 = 9.615 Hz at
    /// rest, ζf = 0.5, Gp = 2000 N·m); the strain-rate and P gains are the measured ones too.
    fn default() -> Self {
        ControllerParameters {
            law: Law::PositivePositionFeedback,
            proportional_gain: 600.0,
            rate_gain: 20.0,
            differentiator_frequency: 20.0,
            differentiator_damping: 0.7,
            ppf_gain: 2000.0,
            ppf_frequency: 9.615,
            ppf_damping: 0.5,
            piezo_constant: 1.0e-3,
            voltage_min: -150.0,
            voltage_max: 150.0,
            strain_reference: 0.0,
            sample_period: 1.0e-3,
        }
    }
}

/// A parameter or input the controller refuses, naming the value.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum ControlError {
    /// A parameter outside its range.
    #[error("{name} = {value}: {reason}")]
    Invalid {
        /// The FMU name of the parameter.
        name: &'static str,
        /// The refused value.
        value: f64,
        /// What it must be.
        reason: &'static str,
    },
    /// Driver limits that cross (each finite on its own).
    #[error("voltage_min = {min} must not exceed voltage_max = {max}")]
    CrossedLimits {
        /// voltage_min [V].
        min: f64,
        /// voltage_max [V].
        max: f64,
    },
    /// A filter frequency at or above the Nyquist frequency of the sample period.
    #[error(
        "{name} = {value} Hz must be below the Nyquist frequency 1/(2·sample_period) = \
         {nyquist} Hz of sample_period = {period} s"
    )]
    AboveNyquist {
        /// The FMU name of the frequency.
        name: &'static str,
        /// Its value [Hz].
        value: f64,
        /// 1/(2·sample_period) [Hz].
        nyquist: f64,
        /// sample_period [s].
        period: f64,
    },
    /// A non-finite strain sample.
    #[error("strain = {0} is not finite")]
    NonFiniteStrain(f64),
    /// A non-finite input sample other than the strain.
    #[error("{name} = {value} is not finite")]
    NonFiniteInput {
        /// The FMU name of the input.
        name: &'static str,
        /// Its value.
        value: f64,
    },
    /// A servo design whose sampled loop is unstable (docs of [`crate::servo`]).
    #[error(
        "bandwidth = {bandwidth} Hz with damping_ratio = {damping_ratio} makes the sampled loop \
         unstable at sample_period = {period} s: 2π·bandwidth·sample_period must stay below \
         min(4·damping_ratio, (high_frequency_inertia/inertia)/damping_ratio) = {limit} \
         (high_frequency_inertia/inertia = {inertia_ratio})"
    )]
    UnstableSampledLoop {
        /// The loop's bandwidth [Hz].
        bandwidth: f64,
        /// Its damping ratio [1].
        damping_ratio: f64,
        /// The sample period [s].
        period: f64,
        /// J_N/J: the inertia the load presents at the sampling rate over the rigid one.
        inertia_ratio: f64,
        /// min(4ζ, (J_N/J)/ζ), the bound on ωb·T.
        limit: f64,
    },
    /// A communication step that is not a whole multiple of the sample period.
    #[error(
        "communication step {step} s is not a whole multiple of sample_period = {period} s \
         (the controller samples only at its own period)"
    )]
    StepNotMultiple {
        /// The refused step [s].
        step: f64,
        /// The sample period [s].
        period: f64,
    },
}

/// The most samples one communication step may run: far beyond any sensible step, and a
/// bound on the time a call may take.
pub const MAX_SAMPLES_PER_STEP: u64 = 100_000_000;

/// How many samples a communication step of `step` seconds spans: n with n·T = step to a
/// relative 1e-9 (the rounding of a step the master computed as a sum of periods), n ≥ 1.
pub fn samples_in(step: f64, period: f64) -> Result<u64, ControlError> {
    let refuse = Err(ControlError::StepNotMultiple { step, period });
    if !(step.is_finite() && step > 0.0) {
        return refuse;
    }
    let n = (step / period).round();
    if !(n >= 1.0 && n <= MAX_SAMPLES_PER_STEP as f64) {
        return refuse;
    }
    if (n * period - step).abs() > 1e-9 * step {
        return refuse;
    }
    Ok(n as u64)
}

impl ControllerParameters {
    /// Checks every value, so the controller never starts from one it cannot honour.
    pub fn validate(&self) -> Result<(), ControlError> {
        let invalid = |name, value, reason| {
            Err(ControlError::Invalid {
                name,
                value,
                reason,
            })
        };
        for (name, value) in [
            ("proportional_gain", self.proportional_gain),
            ("rate_gain", self.rate_gain),
            ("ppf_gain", self.ppf_gain),
            ("strain_reference", self.strain_reference),
        ] {
            if !value.is_finite() {
                return invalid(name, value, "must be finite");
            }
        }
        let d1 = self.piezo_constant;
        if !(d1.is_finite() && d1 != 0.0 && (1.0 / d1).is_finite()) {
            return invalid("piezo_constant", d1, "must be finite and nonzero");
        }
        let t = self.sample_period;
        if !(t.is_finite() && t > 0.0) {
            return invalid("sample_period", t, "must be finite and > 0");
        }
        for (name, value) in [
            ("voltage_min", self.voltage_min),
            ("voltage_max", self.voltage_max),
        ] {
            if !value.is_finite() {
                return invalid(name, value, "must be finite");
            }
        }
        if self.voltage_min > self.voltage_max {
            return Err(ControlError::CrossedLimits {
                min: self.voltage_min,
                max: self.voltage_max,
            });
        }
        let nyquist = 0.5 / t;
        for (name, value) in [
            ("differentiator_frequency", self.differentiator_frequency),
            ("ppf_frequency", self.ppf_frequency),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return invalid(name, value, "must be finite and > 0");
            }
            if value >= nyquist {
                return Err(ControlError::AboveNyquist {
                    name,
                    value,
                    nyquist,
                    period: t,
                });
            }
        }
        for (name, value) in [
            ("differentiator_damping", self.differentiator_damping),
            ("ppf_damping", self.ppf_damping),
        ] {
            if !(value.is_finite() && value > 0.0 && value <= 1e3) {
                return invalid(name, value, "must be in (0, 1000]");
            }
        }
        Ok(())
    }

    /// The law's discrete filter, if it has one, and the gain from its output to volts.
    fn discretise(&self) -> (Option<Biquad>, f64) {
        let d1 = self.piezo_constant;
        match self.law {
            Law::Proportional => (None, self.proportional_gain / d1),
            Law::StrainRate => {
                let w = 2.0 * PI * self.differentiator_frequency;
                let f =
                    ContinuousSecondOrder::band_limited_derivative(w, self.differentiator_damping);
                let q = Biquad::tustin_prewarped(&f, w, self.sample_period);
                (Some(q), self.rate_gain / d1)
            }
            Law::PositivePositionFeedback => {
                let w = 2.0 * PI * self.ppf_frequency;
                let f = ContinuousSecondOrder::low_pass(w, self.ppf_damping);
                let q = Biquad::tustin_prewarped(&f, w, self.sample_period);
                (Some(q), -self.ppf_gain / d1)
            }
        }
    }
}

/// The controller's dynamic state: the filter's state and the last output.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    /// The filter's two state values (zero for the P law).
    pub filter: BiquadState,
    /// The last voltage put out [V].
    pub voltage: f64,
    /// Samples taken since the start.
    pub samples: u64,
}

/// The sampled controller: one call of [`Controller::sample`] per sample period.
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    params: ControllerParameters,
    filter: Option<Biquad>,
    output_gain: f64,
    state: ControllerState,
}

impl Controller {
    /// Validates the parameters and discretises the law's filter.
    pub fn new(params: &ControllerParameters) -> Result<Self, ControlError> {
        params.validate()?;
        let (filter, output_gain) = params.discretise();
        Ok(Controller {
            params: params.clone(),
            filter,
            output_gain,
            state: ControllerState::default(),
        })
    }

    /// The parameters it runs with.
    pub fn parameters(&self) -> &ControllerParameters {
        &self.params
    }

    /// The discrete filter (None for the P law).
    pub fn filter(&self) -> Option<&Biquad> {
        self.filter.as_ref()
    }

    /// Volts per unit of the filter's output (per unit of ε − ε_d for the P law).
    pub fn output_gain(&self) -> f64 {
        self.output_gain
    }

    /// The dynamic state.
    pub fn state(&self) -> &ControllerState {
        &self.state
    }

    /// Replaces the dynamic state (FMU state restore); refuses non-finite values.
    pub fn set_state(&mut self, state: ControllerState) -> Result<(), ControlError> {
        for (name, value) in [
            ("filter state", state.filter.0[0]),
            ("filter state", state.filter.0[1]),
            ("actuator_voltage", state.voltage),
        ] {
            if !value.is_finite() {
                return Err(ControlError::Invalid {
                    name,
                    value,
                    reason: "must be finite",
                });
            }
        }
        self.state = state;
        Ok(())
    }

    /// Back to rest.
    pub fn reset(&mut self) {
        self.state = ControllerState::default();
    }

    /// The voltage the next sample would put out for `strain`, without taking the sample: the
    /// output at a communication point, where the current input feeds through.
    pub fn preview(&self, strain: f64) -> Result<f64, ControlError> {
        self.clone().sample(strain)
    }

    /// A communication step of `step` seconds with `strain` held over it: runs the step's
    /// samples (the first at the step's start). Refuses a step that is not a whole multiple of
    /// the sample period, leaving the state unchanged.
    pub fn advance(&mut self, strain: f64, step: f64) -> Result<(), ControlError> {
        let n = samples_in(step, self.params.sample_period)?;
        let mut next = self.clone();
        for _ in 0..n {
            next.sample(strain)?;
        }
        *self = next;
        Ok(())
    }

    /// Takes one strain sample and returns the voltage to hold until the next sample, clamped
    /// to [voltage_min, voltage_max]. The current sample feeds through at once. On error the
    /// state is unchanged.
    pub fn sample(&mut self, strain: f64) -> Result<f64, ControlError> {
        if !strain.is_finite() {
            return Err(ControlError::NonFiniteStrain(strain));
        }
        let error = strain - self.params.strain_reference;
        let mut filter_state = self.state.filter;
        let filtered = match &self.filter {
            Some(q) => q.step(&mut filter_state, error),
            None => error,
        };
        let voltage =
            (self.output_gain * filtered).clamp(self.params.voltage_min, self.params.voltage_max);
        // A finite strain through stable filters stays finite unless it is near f64::MAX.
        if !(voltage.is_finite() && filter_state.0.iter().all(|s| s.is_finite())) {
            return Err(ControlError::NonFiniteStrain(strain));
        }
        self.state = ControllerState {
            filter: filter_state,
            voltage,
            samples: self.state.samples + 1,
        };
        Ok(voltage)
    }
}

//! The rigid-body position servo of the motor: PD on the tracking error plus feedforward of the
//! rigid inertia, clamped to a symmetric torque limit, sampled at the servo's own period.
//!
//! τ = clamp(J·θ̈_r + Kp·(θ_r − θ) + Kd·(θ̇_r − θ̇), −τ_max, τ_max),
//! Kp = J·ωb², Kd = 2ζ·J·ωb, ωb = 2π·bandwidth.
//!
//! **The inertia J** is the rigid body the motor turns: the hub's own inertia (rotor, shaft
//! and clamp hardware, from the motor's data sheet or a run-down test) plus the link's as a rigid
//! body about the motor axis, ∫ρS·x² dx over the clamp part, the actuator and the link, with x
//! measured from the axis. For Table I's Model II (clamp 0–0.041 m, actuator 0.041–0.061 m on
//! the link, link 0.041–0.391 m) that integral is 1.0605e-3 kg·m² (clamp 1.77e-5, actuator
//! 2.8e-6, link 1.0401e-3), the default here; add the hub's to it.
//!
//! **The design**: with that J exact, the continuous loop from θ_r to θ is
//! ωb²/(s² + 2ζωb·s + ωb²) — the bandwidth and damping asked for — and the feedforward makes
//! the tracking error of any twice-differentiable reference zero. The gains know nothing of the
//! link's flexibility: keep the bandwidth well below the link's first natural frequency (the
//! vibration is the other controller's business).
//!
//! **What sampling does to it.** The servo samples the inputs at a sample instant and holds the
//! torque until the next (the current sample feeds through at once, so no computation delay);
//! the hold lags the loop by about half a period, T/2. To first order in ωb·T that moves the
//! closed loop's natural frequency to ωb·(1 + ζ·ωb·T/2) and its damping ratio to
//! ζ − (1 − 2ζ²)·ωb·T/4 (none at ζ = 1/√2, less damping below it), and takes ωc·T/2 off the
//! phase margin at the crossover ωc = ωb·√(2ζ² + √(4ζ⁴ + 1)) (1.54·ωb at ζ = 0.7, where the
//! continuous margin is 65.2°). At 2 Hz and 1 ms, ωb·T = 0.0126: +0.44 % on the frequency,
//! −6e-5 on ζ = 0.7, 0.56° of margin. The sampled loop of an exact J
//! is unstable once ωb·T ≥ min(4ζ, 1/ζ) (Jury's test of its characteristic polynomial
//! z² − (2 − a²/2 − 2ζa)·z + 1 − 2ζa + a²/2, a = ωb·T), so such a design is refused. The
//! feedforward, held over a sample, should be the reference's mean acceleration over it (what
//! the MotionProfile FMU puts out): the motor then reaches the reference speed exactly at each
//! sample, and what remains is the angle's −j·T³/12 per sample (j the reference's jerk), a
//! tracking error of order ζ·j·T²/(6ωb).
//!
//! A communication step of n samples holds its inputs over all n, so the loop then runs at the
//! communication step's period: what is said above holds with T = n·sample_period.
//!
//! **What the servo drives.** The gains are J's, but a flexible load is J only for slow
//! torques. Driven through a rigid J_x, the loop's characteristic polynomial is
//! z² − (2 − p/2 − d)·z + 1 − d + p/2 with p = Kp·T²/J_x, d = Kd·T/J_x, stable (Jury) for
//! d < 2 and p < 2d: with J_x = J/κ, ωb·T < 1/(κζ) and ωb·T < 4ζ. The first bound is the loop's
//! crossing at z = −1, where the torque alternates from sample to sample; what matters there is
//! the inertia J_N the load presents to such a torque, `high_frequency_inertia`. For a hub
//! carrying a flexible link it lies between the instantaneous J − fᵀM⁻¹f (no elastic part
//! moving yet) and J: the link's modes slower than the sampling lag behind the hub and do not
//! count, the stiff ones (the clamp part's) follow it and do. So the check bounds ωb·T by
//! min(4ζ, (J_N/J)/ζ), which is min(4ζ, 1/ζ) for a load rigid at the sampling rate (J_N = J,
//! `high_frequency_inertia` = 0). The plant's physics crate computes J_N from its coupled
//! modes (`FreeHub::sampled_inertia`, docs/MODEL.md, "What a sampled servo drives"); for Table
//! I's link on a bare hub at T = 1 ms it is 2.88e-5 kg·m², 1/37 of J, which bounds a ζ = 0.7
//! loop to 6.18 Hz: simulated on the torque-driven plant, 6.0 Hz settles and 6.2 Hz grows
//! into a limit cycle at the torque limit. A 0.05 kg·m² rotor makes J_N nearly J again.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use crate::law::{samples_in, ControlError};

/// Everything that defines the servo.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ServoParameters {
    /// J, the rigid inertia about the motor axis [kg·m²].
    pub inertia: f64,
    /// ωb/2π, the rigid-body loop's bandwidth (its natural frequency) [Hz].
    pub bandwidth: f64,
    /// ζ, the rigid-body loop's damping ratio [1].
    pub damping_ratio: f64,
    /// τ_max, the symmetric torque limit [N·m].
    pub torque_limit: f64,
    /// The sampling period T [s].
    pub sample_period: f64,
    /// J_N, the inertia the motor's load presents to a torque alternating from sample to
    /// sample (see the module docs, "What the servo drives"); 0 for a load rigid at the
    /// sampling rate, whose J_N is J [kg·m²].
    #[serde(default)]
    pub high_frequency_inertia: f64,
}

impl Default for ServoParameters {
    /// Table I's Model II link as a rigid body (no hub), a 2 Hz loop at ζ = 0.7 (a fifth of the
    /// link's 9.6 Hz first mode), 0.5 N·m (6.75 times the 0.074 N·m a 90° bang-bang move in
    /// 0.3 s needs), 1 kHz.
    fn default() -> Self {
        ServoParameters {
            inertia: 1.0605e-3,
            bandwidth: 2.0,
            damping_ratio: 0.7,
            torque_limit: 0.5,
            sample_period: 1.0e-3,
            high_frequency_inertia: 0.0,
        }
    }
}

impl ServoParameters {
    /// Checks every value, so the servo never starts from one it cannot honour.
    pub fn validate(&self) -> Result<(), ControlError> {
        for (name, value) in [
            ("inertia", self.inertia),
            ("bandwidth", self.bandwidth),
            ("damping_ratio", self.damping_ratio),
            ("torque_limit", self.torque_limit),
            ("sample_period", self.sample_period),
        ] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ControlError::Invalid {
                    name,
                    value,
                    reason: "must be finite and > 0",
                });
            }
        }
        let (kp, kd) = (self.proportional_gain(), self.derivative_gain());
        for (name, value) in [("proportional_gain", kp), ("derivative_gain", kd)] {
            if !value.is_finite() {
                return Err(ControlError::Invalid {
                    name,
                    value,
                    reason: "overflows: inertia or bandwidth too large",
                });
            }
        }
        let j_n = self.high_frequency_inertia;
        if !(j_n.is_finite() && (0.0..=self.inertia).contains(&j_n)) {
            return Err(ControlError::Invalid {
                name: "high_frequency_inertia",
                value: j_n,
                reason: "must be finite, ≥ 0 (0: the rigid inertia) and at most inertia (a load \
                         cannot present more than its rigid inertia)",
            });
        }
        let limit = self.stability_limit();
        if 2.0 * PI * self.bandwidth * self.sample_period >= limit {
            return Err(ControlError::UnstableSampledLoop {
                bandwidth: self.bandwidth,
                damping_ratio: self.damping_ratio,
                period: self.sample_period,
                inertia_ratio: self.sampled_inertia() / self.inertia,
                limit,
            });
        }
        Ok(())
    }

    /// J_N: `high_frequency_inertia`, or J for a load rigid at the sampling rate (0) [kg·m²].
    pub fn sampled_inertia(&self) -> f64 {
        if self.high_frequency_inertia > 0.0 {
            self.high_frequency_inertia
        } else {
            self.inertia
        }
    }

    /// The bound on ωb·T below which the sampled loop is stable: min(4ζ, (J_N/J)/ζ) (the
    /// module docs derive it).
    pub fn stability_limit(&self) -> f64 {
        let z = self.damping_ratio;
        (4.0 * z).min(self.sampled_inertia() / self.inertia / z)
    }

    /// ωb = 2π·bandwidth [rad/s].
    pub fn angular_bandwidth(&self) -> f64 {
        2.0 * PI * self.bandwidth
    }

    /// Kp = J·ωb² [N·m/rad].
    pub fn proportional_gain(&self) -> f64 {
        let w = self.angular_bandwidth();
        self.inertia * w * w
    }

    /// Kd = 2ζ·J·ωb [N·m·s/rad].
    pub fn derivative_gain(&self) -> f64 {
        2.0 * self.damping_ratio * self.inertia * self.angular_bandwidth()
    }
}

/// What the servo reads at a sample instant.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ServoInputs {
    /// θ_r [rad].
    pub reference_angle: f64,
    /// θ̇_r [rad/s].
    pub reference_speed: f64,
    /// θ̈_r, the feedforward's acceleration [rad/s²].
    pub reference_acceleration: f64,
    /// θ, the measured motor angle [rad].
    pub motor_angle: f64,
    /// θ̇, the measured motor speed [rad/s].
    pub motor_speed: f64,
}

impl ServoInputs {
    /// The inputs with their FMU names.
    pub fn named(&self) -> [(&'static str, f64); 5] {
        [
            ("reference_angle", self.reference_angle),
            ("reference_speed", self.reference_speed),
            ("reference_acceleration", self.reference_acceleration),
            ("motor_angle", self.motor_angle),
            ("motor_speed", self.motor_speed),
        ]
    }
}

/// The servo's dynamic state: the torque it holds and how many samples it took.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ServoState {
    /// The torque put out at the last sample [N·m].
    pub torque: f64,
    /// Samples taken since the start.
    pub samples: u64,
}

/// The sampled servo: one call of [`Servo::sample`] per sample period.
#[derive(Clone, Debug, PartialEq)]
pub struct Servo {
    params: ServoParameters,
    kp: f64,
    kd: f64,
    state: ServoState,
}

impl Servo {
    /// Validates the parameters and derives the gains.
    pub fn new(params: &ServoParameters) -> Result<Self, ControlError> {
        params.validate()?;
        Ok(Servo {
            params: params.clone(),
            kp: params.proportional_gain(),
            kd: params.derivative_gain(),
            state: ServoState::default(),
        })
    }

    /// The parameters it runs with.
    pub fn parameters(&self) -> &ServoParameters {
        &self.params
    }

    /// The dynamic state.
    pub fn state(&self) -> &ServoState {
        &self.state
    }

    /// Replaces the dynamic state (FMU state restore); refuses a torque that is not finite or
    /// beyond the limit.
    pub fn set_state(&mut self, state: ServoState) -> Result<(), ControlError> {
        if !(state.torque.is_finite() && state.torque.abs() <= self.params.torque_limit) {
            return Err(ControlError::Invalid {
                name: "motor_torque",
                value: state.torque,
                reason: "must be finite and within ±torque_limit",
            });
        }
        self.state = state;
        Ok(())
    }

    /// The torque the law gives for `inputs`, clamped to ±torque_limit, without taking a
    /// sample: the output at a communication point, where the current inputs feed through.
    pub fn preview(&self, inputs: &ServoInputs) -> Result<f64, ControlError> {
        for (name, value) in inputs.named() {
            if !value.is_finite() {
                return Err(ControlError::NonFiniteInput { name, value });
            }
        }
        let i = inputs;
        let torque = self.params.inertia * i.reference_acceleration
            + self.kp * (i.reference_angle - i.motor_angle)
            + self.kd * (i.reference_speed - i.motor_speed);
        // Finite inputs near f64::MAX can still make ∞ − ∞.
        if torque.is_nan() {
            return Err(ControlError::Invalid {
                name: "motor_torque",
                value: torque,
                reason: "the inputs overflow the law",
            });
        }
        let limit = self.params.torque_limit;
        Ok(torque.clamp(-limit, limit))
    }

    /// Takes one sample and returns the torque to hold until the next. On error the state is
    /// unchanged.
    pub fn sample(&mut self, inputs: &ServoInputs) -> Result<f64, ControlError> {
        let torque = self.preview(inputs)?;
        self.state = ServoState {
            torque,
            samples: self.state.samples + 1,
        };
        Ok(torque)
    }

    /// A communication step of `step` seconds with `inputs` held over it: runs the step's
    /// samples, which all read the same inputs and so put out the same torque. Refuses a step
    /// that is not a whole multiple of the sample period, leaving the state unchanged.
    pub fn advance(&mut self, inputs: &ServoInputs, step: f64) -> Result<(), ControlError> {
        let n = samples_in(step, self.params.sample_period)?;
        let torque = self.preview(inputs)?;
        self.state = ServoState {
            torque,
            samples: self.state.samples + n,
        };
        Ok(())
    }
}

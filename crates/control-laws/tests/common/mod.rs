//! The plant in the loop, in process: `FlexibleLink` stepped at the controller's period, the
//! motion profile's exact step-average θ̈ as its input, and the figures the tuning is judged by.
//! Also the sampled linear model of the loop, built by probing the plant and the controller
//! through their public state, whose eigenvalues give the closed-loop damping exactly.

#![allow(dead_code)] // each test file uses its own part of this

use control_laws::{Controller, ControllerParameters, ControllerState};
use flexible_link_model::{FlexibleLink, Inputs, LinkState, Parameters};
use motion_laws::{Profile, Shape};
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// The communication and sample period [s].
pub const PERIOD: f64 = 1e-3;

/// The 90° bang-bang move in 0.3 s, from t = 0.
pub fn bang_bang_move() -> Profile {
    Profile::new(Shape::BangBang, PI / 2.0, 0.3, 0.0).expect("valid move")
}

/// Model II with Table I values.
pub fn table_i() -> Parameters {
    Parameters::model_ii()
}

/// Model II with the link's Iz calibrated to the measured first frequency.
pub fn calibrated() -> Parameters {
    let mut p = Parameters::model_ii();
    p.link.area_moment = 1.325539e-12;
    p
}

/// The plant's first natural frequency at rest [Hz].
pub fn first_frequency(p: &Parameters) -> f64 {
    FlexibleLink::new(p)
        .expect("plant")
        .initial_natural_frequencies()[0]
}

/// A recorded run: strain and voltage at every sample.
pub struct Run {
    /// ε at t_k = k·PERIOD.
    pub strain: Vec<f64>,
    /// The voltage applied over [t_k, t_k+1).
    pub voltage: Vec<f64>,
    /// When the move ends [s].
    pub move_end: f64,
}

/// Runs the loop for `duration` seconds; `delay` samples between the controller's output and
/// the plant's input (0: the current sample's voltage is applied at once). None: open loop.
pub fn simulate(
    plant: &Parameters,
    controller: Option<&ControllerParameters>,
    profile: &Profile,
    duration: f64,
    delay: usize,
) -> Run {
    let mut link = FlexibleLink::new(plant).expect("plant");
    let mut ctrl = controller.map(|c| Controller::new(c).expect("controller"));
    let steps = (duration / PERIOD).round() as usize;
    let mut queue = std::collections::VecDeque::from(vec![0.0; delay]);
    let mut run = Run {
        strain: Vec::with_capacity(steps),
        voltage: Vec::with_capacity(steps),
        move_end: profile.end_time(),
    };
    let mut applied = 0.0;
    for k in 0..steps {
        let t = k as f64 * PERIOD;
        let strain = link.outputs(applied).strain;
        let wanted = match &mut ctrl {
            Some(c) => c.sample(strain).expect("finite strain"),
            None => 0.0,
        };
        queue.push_back(wanted);
        applied = queue.pop_front().expect("queue holds delay + 1 values");
        let inputs = Inputs {
            motor_acceleration: profile.average_acceleration(t, PERIOD),
            actuator_voltage: applied,
            ..Inputs::default()
        };
        run.strain.push(strain);
        run.voltage.push(applied);
        if link.advance(PERIOD, &inputs).is_err() {
            // The loop diverged: record it as an unbounded strain.
            run.strain.push(f64::INFINITY);
            break;
        }
    }
    run
}

impl Run {
    /// Peak |ε|.
    pub fn peak(&self) -> f64 {
        self.strain.iter().fold(0.0, |m, s| m.max(s.abs()))
    }

    /// The last time |ε| exceeds 2 % of the run's peak [s].
    pub fn settling_time(&self) -> f64 {
        let bound = 0.02 * self.peak();
        let last = self.strain.iter().rposition(|s| s.abs() > bound);
        last.map_or(0.0, |k| k as f64 * PERIOD)
    }

    /// RMS of ε over [T, T + 2 s].
    pub fn residual_rms(&self) -> f64 {
        let from = (self.move_end / PERIOD).round() as usize;
        let to = ((self.move_end + 2.0) / PERIOD).round() as usize;
        let window = &self.strain[from..to.min(self.strain.len())];
        (window.iter().map(|s| s * s).sum::<f64>() / window.len() as f64).sqrt()
    }

    /// Peak |E| [V].
    pub fn peak_voltage(&self) -> f64 {
        self.voltage.iter().fold(0.0, |m, v| m.max(v.abs()))
    }

    /// Whether the run stayed bounded and decayed: finite, and its last second below 2 % of
    /// its peak.
    pub fn decays(&self) -> bool {
        let peak = self.peak();
        let tail = &self.strain[self.strain.len() - 1000..];
        peak.is_finite() && tail.iter().all(|s| s.abs() < 0.02 * peak)
    }

    /// ζ1 from the residual vibration after the move: the largest |ε| of each half cycle
    /// (between sign changes, so the higher modes' ripple adds no extrema), ln|ε| against time
    /// fitted by least squares (slope −σ), the damped frequency ω_d from the half-cycle
    /// spacing; ζ = σ/√(σ² + ω_d²). Uses at most `max_peaks` half cycles, down to 1 % of the
    /// first.
    pub fn log_decrement_damping(&self, max_peaks: usize) -> Option<f64> {
        let from = (self.move_end / PERIOD).round() as usize;
        let s = &self.strain[from..];
        let mut peaks: Vec<(f64, f64)> = Vec::new();
        let mut current: Option<(usize, f64)> = None;
        for k in 1..s.len() {
            if s[k].signum() != s[k - 1].signum() {
                // A half cycle ended at k − 1; the first, cut by the move's end, is skipped.
                if let (Some((i, p)), true) = (current, k > 1) {
                    if peaks.is_empty() && i == 0 {
                    } else {
                        peaks.push(((from + i) as f64 * PERIOD, p));
                    }
                }
                current = None;
            }
            if current.is_none_or(|(_, p)| s[k].abs() > p) {
                current = Some((k, s[k].abs()));
            }
            if peaks.len() == max_peaks || peaks.last().is_some_and(|&(_, p)| p < 0.01 * peaks[0].1)
            {
                break;
            }
        }
        if peaks.len() < 3 {
            return None;
        }
        let n = peaks.len() as f64;
        let (mt, ml) = peaks
            .iter()
            .fold((0.0, 0.0), |(a, b), (t, p)| (a + t / n, b + p.ln() / n));
        let (sxy, sxx) = peaks.iter().fold((0.0, 0.0), |(a, b), (t, p)| {
            (a + (t - mt) * (p.ln() - ml), b + (t - mt) * (t - mt))
        });
        let sigma = -sxy / sxx;
        let half_period = (peaks[peaks.len() - 1].0 - peaks[0].0) / (n - 1.0);
        let omega_d = PI / half_period;
        Some(sigma / (sigma * sigma + omega_d * omega_d).sqrt())
    }
}

/// The sampled loop as x_{k+1} = A·x_k, from the plant at rest (θ̇ = 0, where it is linear and
/// time invariant) and the controller, each probed through its public state: one step from
/// each unit state gives a column. `delay` adds that many held-voltage states.
pub fn closed_loop_matrix(
    plant: &Parameters,
    controller: &ControllerParameters,
    delay: usize,
) -> DMatrix<f64> {
    let mut link = FlexibleLink::new(plant).expect("plant");
    let modes = link.state().q.len();
    let np = 2 * modes;
    // Small probes keep the plant's deflection and the controller's output within their
    // bounds, where both are linear.
    let scale = 1e-7;
    let mut ap = DMatrix::zeros(np, np);
    let mut cp = DMatrix::zeros(1, np);
    let zero_state = |_: &FlexibleLink| LinkState {
        motor_angle: 0.0,
        motor_speed: 0.0,
        q: vec![0.0; modes],
        q_dot: vec![0.0; modes],
    };
    let read = |s: &LinkState| s.q.iter().chain(&s.q_dot).copied().collect::<Vec<f64>>();
    for j in 0..np {
        let mut x = zero_state(&link);
        if j < modes {
            x.q[j] = scale;
        } else {
            x.q_dot[j - modes] = scale;
        }
        link.set_state(x).expect("probe state");
        cp[(0, j)] = link.outputs(0.0).strain / scale;
        link.advance(PERIOD, &Inputs::default())
            .expect("probe step");
        for (i, v) in read(link.state()).into_iter().enumerate() {
            ap[(i, j)] = v / scale;
        }
    }
    link.set_state(zero_state(&link)).expect("zero state");
    let volts = 1.0;
    link.advance(
        PERIOD,
        &Inputs {
            actuator_voltage: volts,
            ..Inputs::default()
        },
    )
    .expect("input probe");
    let bp = DMatrix::from_column_slice(np, 1, &read(link.state())) / volts;

    // The controller: x_c' = Ac x_c + Bc ε, E = Cc x_c + Dc ε.
    let mut ctrl = Controller::new(controller).expect("controller");
    let mut ac = DMatrix::zeros(2, 2);
    let mut cc = DMatrix::zeros(1, 2);
    for j in 0..2 {
        let mut s = ControllerState::default();
        s.filter.0[j] = scale;
        ctrl.set_state(s).expect("probe");
        let reference = controller.strain_reference;
        cc[(0, j)] = ctrl.sample(reference).expect("sample") / scale;
        for i in 0..2 {
            ac[(i, j)] = ctrl.state().filter.0[i] / scale;
        }
    }
    ctrl.reset();
    let dc = ctrl
        .sample(controller.strain_reference + scale)
        .expect("sample")
        / scale;
    let bc = DMatrix::from_column_slice(2, 1, &ctrl.state().filter.0) / scale;
    // A law without a filter (P) leaves the filter's two states as they are, with no input
    // and no output: they are not part of its loop, and their identity block would show as
    // a spurious |z| = 1. Zeroing it puts them at z = 0, out of the way.
    if bc.iter().all(|v| *v == 0.0) && cc.iter().all(|v| *v == 0.0) {
        ac.fill(0.0);
    }

    // State: plant (np), controller (2), held voltages (delay), newest last.
    let n = np + 2 + delay;
    let mut a = DMatrix::zeros(n, n);
    a.view_mut((np, 0), (2, np)).copy_from(&(&bc * &cp));
    a.view_mut((np, np), (2, 2)).copy_from(&ac);
    a.view_mut((0, 0), (np, np)).copy_from(&ap);
    // What the controller puts out this sample: E = Cc x_c + Dc Cp x_p.
    let out_p = &cp * dc;
    if delay == 0 {
        let bp_out_p = &bp * &out_p;
        let bp_cc = &bp * &cc;
        let mut block = a.view_mut((0, 0), (np, np));
        block += bp_out_p;
        a.view_mut((0, np), (np, 2)).copy_from(&bp_cc);
    } else {
        // The plant takes the oldest held voltage; the newest is this sample's output.
        a.view_mut((0, np + 2), (np, 1)).copy_from(&bp);
        for d in 0..delay - 1 {
            a[(np + 2 + d, np + 3 + d)] = 1.0;
        }
        let newest = np + 2 + delay - 1;
        a.view_mut((newest, 0), (1, np)).copy_from(&out_p);
        a.view_mut((newest, np), (1, 2)).copy_from(&cc);
    }
    a
}

/// Closed-loop poles as s = ln(z)/T: (damping ratio, natural frequency [Hz]) for the poles with
/// Im s > 0, and the spectral radius (< 1: stable).
pub fn loop_poles(a: &DMatrix<f64>) -> (Vec<(f64, f64)>, f64) {
    let eig = a.complex_eigenvalues();
    let radius = eig.iter().fold(0.0, |m: f64, z| m.max(z.norm()));
    let poles = eig
        .iter()
        .filter(|z| z.im > 0.0)
        .map(|z| {
            let s = z.ln() / PERIOD;
            (-s.re / s.norm(), s.norm() / (2.0 * PI))
        })
        .collect();
    (poles, radius)
}

/// The least damping ratio among the loop's poles in the mode-1 band, [f1/3, 2·f1]: the plant's
/// first mode and, for PPF, the filter it is coupled with.
pub fn mode1_damping(a: &DMatrix<f64>, f1: f64) -> f64 {
    let (poles, _) = loop_poles(a);
    poles
        .iter()
        .filter(|(_, f)| *f > f1 / 3.0 && *f < 2.0 * f1)
        .fold(f64::INFINITY, |m, (z, _)| m.min(*z))
}

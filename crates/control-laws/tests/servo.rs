//! The servo in the loop with a rigid inertia integrated exactly (the torque held over each
//! sample, so θ and θ̇ at the next sample are closed forms): the step response against the
//! second-order closed form of the design (overshoot, peak time, 10–90 % rise time), the
//! sampling delay's effect against its first-order prediction, the feedforward's tracking of
//! a cycloid against the sample-hold bound, the torque limit, the stability bound the design
//! check enforces, and the refusals.

use control_laws::{Servo, ServoInputs, ServoParameters};
use motion_laws::{Profile, Shape};
use std::f64::consts::PI;

/// J of the loops below [kg·m²].
const J: f64 = 1.0605e-3;

/// The rigid inertia J under a torque held over a sample.
#[derive(Clone, Copy, Debug, Default)]
struct Rigid {
    angle: f64,
    speed: f64,
}

impl Rigid {
    /// θ and θ̇ after `period` seconds of `torque`: exact for a constant torque.
    fn hold(&mut self, torque: f64, period: f64) {
        let a = torque / J;
        self.angle += self.speed * period + 0.5 * a * period * period;
        self.speed += a * period;
    }
}

fn servo(bandwidth: f64, damping_ratio: f64, period: f64, torque_limit: f64) -> Servo {
    Servo::new(&ServoParameters {
        inertia: J,
        bandwidth,
        damping_ratio,
        torque_limit,
        sample_period: period,
        high_frequency_inertia: 0.0,
    })
    .expect("a stable design")
}

/// θ at each sample instant of `n` samples, and each sample's torque, for a reference given
/// at each instant as (θ_r, θ̇_r, θ̈_r held over the next sample).
fn run(s: &mut Servo, n: usize, reference: impl Fn(f64) -> (f64, f64, f64)) -> Vec<(f64, f64)> {
    let period = s.parameters().sample_period;
    let mut body = Rigid::default();
    (0..n)
        .map(|k| {
            let (r, rs, ra) = reference(k as f64 * period);
            let torque = s
                .sample(&ServoInputs {
                    reference_angle: r,
                    reference_speed: rs,
                    reference_acceleration: ra,
                    motor_angle: body.angle,
                    motor_speed: body.speed,
                })
                .unwrap();
            let before = body.angle;
            body.hold(torque, period);
            (before, torque)
        })
        .collect()
}

/// The unit step response of ωn²/(s² + 2ζωn·s + ωn²), ζ < 1.
fn second_order_step(zeta: f64, wn: f64, t: f64) -> f64 {
    let s = (1.0 - zeta * zeta).sqrt();
    1.0 - (-zeta * wn * t).exp() * ((wn * s * t).cos() + zeta / s * (wn * s * t).sin())
}

/// The first time `f` reaches `level`, by bisection on [0, t_max] (f rises through it once
/// before its first peak).
fn first_crossing(f: impl Fn(f64) -> f64, level: f64, t_max: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, t_max);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < level {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Peak overshoot, peak time and 10–90 % rise time of a sampled unit step response (the
/// crossings interpolated linearly between samples).
fn step_figures(y: &[f64], period: f64) -> (f64, f64, f64) {
    let (k, peak) = y
        .iter()
        .enumerate()
        .fold((0, f64::MIN), |m, (k, &v)| if v > m.1 { (k, v) } else { m });
    let cross = |level: f64| {
        let k = y.iter().position(|&v| v >= level).unwrap();
        (k as f64 - 1.0 + (level - y[k - 1]) / (y[k] - y[k - 1])) * period
    };
    (peak - 1.0, k as f64 * period, cross(0.9) - cross(0.1))
}

fn step_response(bandwidth: f64, zeta: f64, period: f64) -> Vec<f64> {
    let mut s = servo(bandwidth, zeta, period, 1e3);
    let n = (1.5 / period).round() as usize;
    run(&mut s, n, |_| (1.0, 0.0, 0.0))
        .iter()
        .map(|x| x.0)
        .collect()
}

/// The continuous design's overshoot e^(−πζ/√(1−ζ²)).
fn overshoot(zeta: f64) -> f64 {
    (-PI * zeta / (1.0 - zeta * zeta).sqrt()).exp()
}

#[test]
fn a_step_has_the_designed_overshoot_peak_time_and_rise_time() {
    let (fb, period) = (2.0, 1e-4);
    let wb = 2.0 * PI * fb;
    for zeta in [0.5, 0.7] {
        let (mp, tp, tr) = step_figures(&step_response(fb, zeta, period), period);
        let peak_time = PI / (wb * (1.0 - zeta * zeta).sqrt());
        let f = |t| second_order_step(zeta, wb, t);
        let rise = first_crossing(f, 0.9, peak_time) - first_crossing(f, 0.1, peak_time);
        println!("ζ = {zeta}: overshoot {mp:.6} ({:.6}), peak {tp:.5} s ({peak_time:.5}), rise {tr:.6} s ({rise:.6})", overshoot(zeta));
        assert!((mp - overshoot(zeta)).abs() < 3e-4, "ζ = {zeta}: {mp}");
        assert!((tp - peak_time).abs() < 3.0 * period, "ζ = {zeta}: {tp}");
        assert!((tr - rise).abs() < period, "ζ = {zeta}: {tr} vs {rise}");
    }
}

#[test]
fn the_sampling_delay_moves_the_overshoot_as_its_first_order_prediction() {
    // The hold's T/2 makes the damping ζ − (1 − 2ζ²)·ωb·T/4 (servo docs).
    let fb = 2.0;
    let wb = 2.0 * PI * fb;
    for zeta in [0.3, 0.5] {
        let mut previous = None;
        for period in [1e-3, 2e-3, 4e-3] {
            let (mp, _, tr) = step_figures(&step_response(fb, zeta, period), period);
            let shifted = zeta - (1.0 - 2.0 * zeta * zeta) * wb * period / 4.0;
            let (measured, predicted) =
                (mp - overshoot(zeta), overshoot(shifted) - overshoot(zeta));
            println!(
                "ζ = {zeta}, T = {period}: overshoot moved {measured:.6}, predicted {predicted:.6}"
            );
            assert!(
                (measured - predicted).abs() < 0.05 * predicted,
                "ζ = {zeta}, T = {period}: {measured} vs {predicted}"
            );
            if let Some(p) = previous {
                let ratio = measured / p;
                assert!((1.9..2.1).contains(&ratio), "not linear in T: {ratio}");
            }
            previous = Some(measured);
            // The loop is faster, never slower, and by less than a sample.
            let f = |t| second_order_step(zeta, wb, t);
            let peak_time = PI / (wb * (1.0 - zeta * zeta).sqrt());
            let rise = first_crossing(f, 0.9, peak_time) - first_crossing(f, 0.1, peak_time);
            assert!(
                tr < rise && rise - tr < period,
                "T = {period}: {tr} vs {rise}"
            );
        }
    }
}

/// The largest tracking error over a 90° cycloid in 0.3 s from t = 0.1 s (and 0.6 s after),
/// with the reference's mean acceleration over each sample as feedforward, or none; and the
/// largest |torque|.
fn cycloid_tracking(period: f64, feedforward: bool) -> (f64, f64) {
    let cycloid = Profile::new(Shape::Cycloidal, PI / 2.0, 0.3, 0.1).unwrap();
    let mut s = servo(2.0, 0.7, period, 0.5);
    let n = (1.0 / period).round() as usize;
    let out = run(&mut s, n, |t| {
        let ff = if feedforward {
            cycloid.average_acceleration(t, period)
        } else {
            0.0
        };
        (cycloid.angle_at(t), cycloid.speed_at(t), ff)
    });
    let error = (0..n)
        .map(|k| (cycloid.angle_at(k as f64 * period) - out[k].0).abs())
        .fold(0.0, f64::max);
    (error, out.iter().map(|x| x.1.abs()).fold(0.0, f64::max))
}

#[test]
fn feedforward_tracks_a_cycloid_to_the_sample_hold_bound() {
    // Held over a sample, the mean θ̈_r leaves −j·T³/12 of angle per sample, a tracking error
    // of order ζ·j·T²/(6ωb) with j = 4π²Θ/D³ the cycloid's peak jerk (servo docs).
    let (angle, duration, zeta, wb) = (PI / 2.0, 0.3_f64, 0.7, 2.0 * PI * 2.0);
    let jerk = 4.0 * PI * PI * angle / duration.powi(3);
    let mut previous = None;
    for period in [1e-3, 5e-4, 2.5e-4] {
        let (error, torque) = cycloid_tracking(period, true);
        let bound = zeta * jerk * period * period / (6.0 * wb);
        println!("T = {period}: max error {error:.3e} rad (bound {bound:.3e}), max torque {torque:.4} N·m");
        assert!(error < bound, "T = {period}: {error} ≥ {bound}");
        assert!(torque < 0.5, "the limit was hit: {torque}");
        if let Some(p) = previous {
            let ratio: f64 = p / error;
            assert!(
                (3.8..4.2).contains(&ratio),
                "not second order in T: {ratio}"
            );
        }
        previous = Some(error);
    }
    // Without feedforward the PD alone lags by a sizeable part of the move.
    let (error, _) = cycloid_tracking(1e-3, false);
    println!("no feedforward: max error {error:.4} rad");
    assert!(error > 0.1, "{error}");
}

#[test]
fn the_torque_limit_holds_and_saturated_the_motor_accelerates_at_the_limit() {
    let (limit, period) = (0.02, 1e-3);
    let mut s = servo(2.0, 0.7, period, limit);
    let out = run(&mut s, 20_000, |_| (10.0, 0.0, 0.0));
    assert!(out.iter().all(|x| x.1.abs() <= limit));
    // While the torque is at the limit, θ = ½·(τ_max/J)·t².
    let saturated = out.iter().take_while(|x| x.1 == limit).count();
    assert!(saturated > 100, "{saturated} samples at the limit");
    for (k, x) in out.iter().take(saturated + 1).enumerate() {
        let t = k as f64 * period;
        let exact = 0.5 * limit / J * t * t;
        assert!((x.0 - exact).abs() <= 1e-12 * exact.max(1.0), "k = {k}");
    }
    assert!(
        out.iter().any(|x| x.1 == -limit),
        "it brakes at the limit too"
    );
    let last = out.last().unwrap();
    assert!((last.0 - 10.0).abs() < 1e-6, "settles: {}", last.0);
}

/// The size of (θ, θ̇·T) after 20 000 samples of the regulator from θ = 1 (or once it passes
/// 1e6), with Kp = J·ωb², Kd = 2ζ·J·ωb computed here, not by the servo.
fn regulated(wb: f64, zeta: f64, period: f64) -> f64 {
    let (kp, kd) = (J * wb * wb, 2.0 * zeta * J * wb);
    let mut body = Rigid {
        angle: 1.0,
        speed: 0.0,
    };
    let size = |b: &Rigid| b.angle.abs().max(b.speed.abs() * period);
    for _ in 0..20_000 {
        body.hold(-kp * body.angle - kd * body.speed, period);
        if size(&body) > 1e6 {
            break;
        }
    }
    size(&body)
}

#[test]
fn the_design_check_refuses_exactly_the_unstable_sampled_loops() {
    let period = 1e-3;
    for zeta in [0.3_f64, 0.7, 1.5] {
        let limit = (4.0 * zeta).min(1.0 / zeta);
        for (factor, stable) in [(0.98, true), (1.02, false)] {
            let wb = factor * limit / period;
            let grows = regulated(wb, zeta, period);
            assert_eq!(
                grows < 1e-3,
                stable,
                "ζ = {zeta}, ωb·T = {factor}·limit: {grows}"
            );
            assert_eq!(
                grows > 1e3,
                !stable,
                "ζ = {zeta}, ωb·T = {factor}·limit: {grows}"
            );
            let p = ServoParameters {
                bandwidth: wb / (2.0 * PI),
                damping_ratio: zeta,
                sample_period: period,
                ..ServoParameters::default()
            };
            match Servo::new(&p) {
                Ok(_) => assert!(stable, "ζ = {zeta}: an unstable loop accepted"),
                Err(e) => {
                    assert!(!stable, "ζ = {zeta}: a stable loop refused: {e}");
                    let msg = e.to_string();
                    for part in [
                        format!("bandwidth = {} Hz", p.bandwidth),
                        format!("damping_ratio = {zeta}"),
                        "sample_period = 0.001 s".to_string(),
                    ] {
                        assert!(msg.contains(&part), "{part} not in {msg}");
                    }
                }
            }
        }
    }
}

#[test]
fn bad_parameters_and_inputs_are_refused_by_name() {
    type Set = fn(&mut ServoParameters, f64);
    let fields: [(&str, Set); 5] = [
        ("inertia", |p, x| p.inertia = x),
        ("bandwidth", |p, x| p.bandwidth = x),
        ("damping_ratio", |p, x| p.damping_ratio = x),
        ("torque_limit", |p, x| p.torque_limit = x),
        ("sample_period", |p, x| p.sample_period = x),
    ];
    for (name, set) in fields {
        for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let mut p = ServoParameters::default();
            set(&mut p, bad);
            let msg = Servo::new(&p).unwrap_err().to_string();
            assert!(msg.starts_with(&format!("{name} = {bad}")), "{msg}");
        }
    }
    // J_N may be 0 (the rigid J), never negative, non-finite or above J.
    let j = ServoParameters::default().inertia;
    for bad in [-1e-6, f64::NAN, f64::INFINITY, 1.01 * j] {
        let p = ServoParameters {
            high_frequency_inertia: bad,
            ..ServoParameters::default()
        };
        let msg = Servo::new(&p).unwrap_err().to_string();
        assert!(
            msg.starts_with(&format!("high_frequency_inertia = {bad}")),
            "{msg}"
        );
    }
    let mut s = Servo::new(&ServoParameters::default()).unwrap();
    let good = ServoInputs::default();
    type Put = fn(&mut ServoInputs, f64);
    let inputs: [(&str, Put); 5] = [
        ("reference_angle", |i, x| i.reference_angle = x),
        ("reference_speed", |i, x| i.reference_speed = x),
        ("reference_acceleration", |i, x| {
            i.reference_acceleration = x
        }),
        ("motor_angle", |i, x| i.motor_angle = x),
        ("motor_speed", |i, x| i.motor_speed = x),
    ];
    for (name, put) in inputs {
        let mut i = good;
        put(&mut i, f64::NAN);
        let msg = s.sample(&i).unwrap_err().to_string();
        assert_eq!(msg, format!("{name} = NaN is not finite"));
        assert_eq!(s.state().samples, 0, "a refused sample changes nothing");
    }
    // Finite, but θ_r − θ = +∞ and θ̇_r − θ̇ = −∞.
    let huge = ServoInputs {
        reference_angle: f64::MAX,
        motor_angle: -f64::MAX,
        reference_speed: -f64::MAX,
        motor_speed: f64::MAX,
        ..good
    };
    let msg = s.sample(&huge).unwrap_err().to_string();
    assert!(msg.contains("motor_torque = NaN"), "{msg}");
}

#[test]
fn the_torque_is_the_law_held_over_whole_samples() {
    let p = ServoParameters::default();
    let wb = 2.0 * PI * p.bandwidth;
    let i = ServoInputs {
        reference_angle: 0.3,
        reference_speed: -0.2,
        reference_acceleration: 5.0,
        motor_angle: 0.25,
        motor_speed: 0.1,
    };
    let law = p.inertia * 5.0
        + p.inertia * wb * wb * 0.05
        + 2.0 * p.damping_ratio * p.inertia * wb * (-0.3);
    let mut s = Servo::new(&p).unwrap();
    let preview = s.preview(&i).unwrap();
    assert!((preview - law).abs() < 1e-15, "{preview} vs {law}");
    assert_eq!(s.state().samples, 0, "preview takes no sample");
    s.advance(&i, 10.0 * p.sample_period).unwrap();
    assert_eq!((s.state().torque, s.state().samples), (preview, 10));
    let before = *s.state();
    let msg = s
        .advance(&i, 1.5 * p.sample_period)
        .unwrap_err()
        .to_string();
    assert!(
        msg.contains("not a whole multiple of sample_period"),
        "{msg}"
    );
    assert_eq!(*s.state(), before);
}

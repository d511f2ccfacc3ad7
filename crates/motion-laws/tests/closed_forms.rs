//! The profiles against facts that hold independently of how they are computed: the end angle,
//! rest at both ends, symmetry, peak values from the textbook formulas, θ̇ as the derivative
//! of θ and θ̈ as that of θ̇ (central differences), and the exactness of the step averages.

use motion_laws::{Profile, Shape};
use std::f64::consts::PI;

const ANGLE: f64 = PI / 2.0;
const DURATION: f64 = 0.3;
const START: f64 = 0.2;

fn shapes() -> [Shape; 4] {
    [
        Shape::Cycloidal,
        Shape::BangBang,
        Shape::Trapezoidal {
            acceleration_fraction: 0.25,
        },
        Shape::Trapezoidal {
            acceleration_fraction: 0.1,
        },
    ]
}

fn profile(shape: Shape) -> Profile {
    Profile::new(shape, ANGLE, DURATION, START).expect("valid profile")
}

#[test]
fn rest_before_and_after_and_the_end_angle() {
    for shape in shapes() {
        let p = profile(shape);
        for t in [-1.0, 0.0, START - 1e-12, START] {
            let k = p.at(t);
            assert_eq!((k.angle, k.speed), (0.0, 0.0), "{shape:?} at {t}");
        }
        for t in [START + DURATION, START + DURATION + 1e-9, 10.0] {
            let k = p.at(t);
            assert_eq!(k.angle, ANGLE, "{shape:?} at {t}");
            assert_eq!((k.speed, k.acceleration), (0.0, 0.0), "{shape:?} at {t}");
        }
        // Approaching the end from inside, θ → Θ and θ̇ → 0 continuously.
        let k = p.at(START + DURATION - 1e-9);
        assert!((k.angle - ANGLE).abs() < 1e-12, "{shape:?}: {}", k.angle);
        assert!(k.speed.abs() < 1e-6, "{shape:?}: {}", k.speed);
    }
}

#[test]
fn peaks_match_the_textbook_formulas_and_are_symmetric() {
    let mid = START + DURATION / 2.0;
    // Cycloidal: θ̇max = 2Θ/T at mid-move, θ̈max = 2πΘ/T² at T/4.
    let c = profile(Shape::Cycloidal);
    assert!((c.speed_at(mid) - 2.0 * ANGLE / DURATION).abs() < 1e-12);
    let a_max = 2.0 * PI * ANGLE / (DURATION * DURATION);
    assert!((c.acceleration_at(START + DURATION / 4.0) - a_max).abs() < 1e-9 * a_max);
    // Bang-bang: θ̈ = ±4Θ/T², θ̇max = 2Θ/T, θ = Θ/2 at mid-move.
    let b = profile(Shape::BangBang);
    let a_bb = 4.0 * ANGLE / (DURATION * DURATION);
    assert!((b.acceleration_at(START + 0.01) - a_bb).abs() < 1e-12 * a_bb);
    assert!((b.acceleration_at(mid + 0.01) + a_bb).abs() < 1e-12 * a_bb);
    assert!((b.speed_at(mid) - 2.0 * ANGLE / DURATION).abs() < 1e-12);
    // Trapezoidal with fraction a: cruise speed Θ/((1 − a)T).
    let a = 0.25;
    let t = profile(Shape::Trapezoidal {
        acceleration_fraction: a,
    });
    assert!((t.speed_at(mid) - ANGLE / ((1.0 - a) * DURATION)).abs() < 1e-12);
    for shape in shapes() {
        let p = profile(shape);
        assert!((p.angle_at(mid) - ANGLE / 2.0).abs() < 1e-12, "{shape:?}");
        for s in [0.03, 0.07, 0.11, 0.149] {
            let (early, late) = (p.at(START + s), p.at(START + DURATION - s));
            assert!((early.speed - late.speed).abs() < 1e-9, "{shape:?} at {s}");
            assert!(
                (early.angle + late.angle - ANGLE).abs() < 1e-12,
                "{shape:?} at {s}"
            );
        }
        let sampled_peak = (0..3000)
            .map(|i| {
                p.acceleration_at(START + DURATION * i as f64 / 3000.0)
                    .abs()
            })
            .fold(0.0, f64::max);
        let rel = (sampled_peak - p.peak_acceleration()).abs() / p.peak_acceleration();
        assert!(rel < 1e-5, "{shape:?}: sampled {sampled_peak}");
    }
}

#[test]
fn speed_and_acceleration_are_the_derivatives() {
    let d = 1e-6;
    for shape in shapes() {
        let p = profile(shape);
        for i in 1..60 {
            let t = START + DURATION * (i as f64 + 0.37) / 60.0;
            let speed = (p.angle_at(t + d) - p.angle_at(t - d)) / (2.0 * d);
            let accel = (p.speed_at(t + d) - p.speed_at(t - d)) / (2.0 * d);
            let scale = p.peak_acceleration();
            assert!(
                (speed - p.speed_at(t)).abs() < 1e-6 * scale * DURATION,
                "{shape:?} θ̇ at {t}"
            );
            assert!(
                (accel - p.acceleration_at(t)).abs() < 1e-5 * scale,
                "{shape:?} θ̈ at {t}"
            );
        }
    }
}

#[test]
fn step_averages_carry_the_speed_exactly() {
    for shape in shapes() {
        let p = profile(shape);
        // A step that does not divide the move's phase boundaries: the averages must absorb
        // the acceleration jumps inside steps.
        for h in [1e-3, 7.3e-3, 0.0417] {
            let mut speed = 0.0_f64;
            let mut angle = 0.0_f64;
            let mut t = 0.0_f64;
            let mut worst = 0.0_f64;
            while t < START + DURATION + 0.1 {
                let a = p.average_acceleration(t, h);
                // The plant's exact integration of a held θ̈ over the step.
                angle += speed * h + 0.5 * a * h * h;
                speed += a * h;
                t += h;
                let scale = 2.0 * ANGLE / DURATION;
                worst = worst.max((speed - p.speed_at(t)).abs() / scale);
            }
            assert!(worst < 1e-15 * 64.0, "{shape:?} h = {h}: {worst:e}");
            assert!(speed.abs() < 1e-13, "{shape:?} h = {h}: at rest {speed:e}");
            // θ is only second-order exact under a held θ̈; it ends within h²·θ̈max.
            assert!(
                (angle - ANGLE).abs() < h * h * p.peak_acceleration(),
                "{shape:?} h = {h}: {angle}"
            );
        }
    }
}

#[test]
fn sum_of_averages_is_the_speed_change_to_1e_15() {
    for shape in shapes() {
        let p = profile(shape);
        let h = 1e-3;
        let (t0, steps) = (START + 0.0123, 97);
        let total: f64 = (0..steps)
            .map(|k| p.average_acceleration(t0 + k as f64 * h, h) * h)
            .sum();
        let change = p.speed_at(t0 + steps as f64 * h) - p.speed_at(t0);
        // Each product (Δθ̇/h)·h rounds by an ulp or two, so the sum is exact only to
        // ~steps·ulp absolutely; relative to the change it is 1e-15-class.
        let rel = (total - change).abs() / change.abs();
        assert!(rel < 1e-15 * steps as f64, "{shape:?}: {rel:e}");
    }
}

#[test]
fn bad_values_are_refused_by_name() {
    let msg = |r: Result<Profile, motion_laws::ProfileError>| r.unwrap_err().to_string();
    assert!(msg(Profile::new(Shape::Cycloidal, f64::NAN, 1.0, 0.0)).starts_with("angle = NaN"));
    assert!(msg(Profile::new(Shape::Cycloidal, 1.0, 0.0, 0.0)).starts_with("duration = 0"));
    assert!(msg(Profile::new(Shape::BangBang, 1.0, -1.0, 0.0)).starts_with("duration = -1"));
    assert!(
        msg(Profile::new(Shape::BangBang, 1.0, 1.0, f64::INFINITY)).starts_with("start_time = inf")
    );
    assert!(msg(Profile::new(Shape::BangBang, 1e300, 1e-300, 0.0)).starts_with("duration"));
    for a in [0.0, 0.6, f64::NAN] {
        let shape = Shape::Trapezoidal {
            acceleration_fraction: a,
        };
        assert!(msg(Profile::new(shape, 1.0, 1.0, 0.0)).starts_with("acceleration_fraction"));
    }
    assert!(Profile::new(Shape::Cycloidal, -2.0, 1.0, -5.0).is_ok());
}

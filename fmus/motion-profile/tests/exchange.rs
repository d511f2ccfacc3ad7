//! The MotionProfile FMU in Model Exchange, in process: its corners are the time events it
//! announces, θ̈ jumps at them by the closed form's amounts (written here from the move's
//! definition, not taken from the library), a Runge–Kutta integration of the θ̈ it puts out,
//! stopping at its events, reaches its θ̇ and θ, and its θ and θ̇ are Co-Simulation's, whose
//! motor_acceleration is Model Exchange's θ̇ difference over the step.

use fmi2_conformance::{in_process_functions, Fmu, Functions, OK};
use motion_profile::description::{vr, GUID};
use motion_profile::*;

static FUNCTIONS: Functions = in_process_functions!();

/// A Model Exchange instance with `profile`, initialised with `params` (now in event mode).
fn me(name: &str, profile: i32, params: &[(u32, f64)]) -> Fmu {
    let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, name);
    assert_eq!(f.set_integer(vr::PROFILE, profile), OK);
    assert_eq!(f.initialise(params), OK, "{}", f.log());
    f
}

#[test]
fn the_corners_are_time_events_where_the_acceleration_jumps() {
    // A trapezoidal move of Θ = 1 rad in T = 0.4 s from 0.1 s, ramps of a·T = 0.1 s:
    // θ̈ = ±A, A = Θ/(a(1 − a)T²), corners at 0.1, 0.2, 0.4 and 0.5 s.
    let (theta, big_t, a, t0) = (1.0, 0.4, 0.25, 0.1);
    let accel = theta / (a * (1.0 - a) * big_t * big_t);
    let f = me(
        "corners",
        3,
        &[
            (vr::ANGLE, theta),
            (vr::DURATION, big_t),
            (vr::ACCELERATION_FRACTION, a),
            (vr::START_TIME, t0),
        ],
    );
    let expected = [
        (0.1, 0.0, accel),
        (0.2, accel, 0.0),
        (0.4, 0.0, -accel),
        (0.5, -accel, 0.0),
    ];
    let mut next = f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    for (corner, before, after) in expected {
        let te = next.expect("a corner left");
        assert!(
            (te - corner).abs() < 1e-15,
            "event at {te}, corner {corner}"
        );
        assert_eq!(f.set_time(te - 1e-9), OK);
        let left = f.get_real(vr::MOTOR_ACCELERATION);
        assert!(
            (left - before).abs() < 1e-9 * accel,
            "before {corner}: {left}"
        );
        assert_eq!(f.set_time(te), OK);
        assert_eq!(f.enter_event_mode(), OK);
        next = f.event_iteration();
        let right = f.get_real(vr::MOTOR_ACCELERATION);
        assert!(
            (right - after).abs() < 1e-9 * accel,
            "after {corner}: {right}"
        );
        assert_eq!(f.enter_continuous_time_mode(), OK);
    }
    assert_eq!(next, None, "no event after the move");
}

#[test]
fn integrating_the_acceleration_between_events_reaches_speed_and_angle() {
    for profile in [1, 2, 3] {
        let f = me(&format!("rk{profile}"), profile, &[(vr::START_TIME, 0.05)]);
        let mut next = f.event_iteration();
        assert_eq!(f.enter_continuous_time_mode(), OK);
        let acc = |t: f64| {
            assert_eq!(f.set_time(t), OK);
            f.get_real(vr::MOTOR_ACCELERATION)
        };
        // Classic RK4 of (θ, θ̇)' = (θ̇, θ̈(t)), its steps ending at every event.
        let (mut t, mut angle, mut speed, h, stop) = (0.0_f64, 0.0, 0.0, 1e-4, 0.5);
        while t < stop - 1e-12 {
            let end = next.map_or(stop, |te| te.min(stop)).min(t + h);
            let dt = end - t;
            let (a1, a2, a4) = (acc(t), acc(t + dt / 2.0), acc(end));
            angle += dt * speed + dt * dt / 6.0 * (a1 + 2.0 * a2);
            speed += dt / 6.0 * (a1 + 4.0 * a2 + a4);
            t = end;
            if next.is_some_and(|te| te <= t) {
                assert_eq!(f.set_time(t), OK);
                assert_eq!(f.enter_event_mode(), OK);
                next = f.event_iteration();
                assert_eq!(f.enter_continuous_time_mode(), OK);
            }
        }
        assert_eq!(f.set_time(t), OK);
        let (fmu_angle, fmu_speed) = (f.get_real(vr::MOTOR_ANGLE), f.get_real(vr::MOTOR_SPEED));
        assert!(
            (speed - fmu_speed).abs() < 1e-9,
            "profile {profile}: {speed} vs {fmu_speed}"
        );
        assert!(
            (angle - fmu_angle).abs() < 1e-9,
            "profile {profile}: {angle} vs {fmu_angle}"
        );
        assert!((fmu_angle - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
    }
}

#[test]
fn model_exchange_agrees_with_co_simulation() {
    let h = 1e-3;
    for profile in [1, 2, 3] {
        let f = me(&format!("me{profile}"), profile, &[(vr::START_TIME, 0.05)]);
        let outputs = [vr::MOTOR_ANGLE, vr::MOTOR_SPEED];
        let rows = f.run_me(0, 0.5, h, &outputs, &|_| Vec::new());
        let cs = Fmu::instantiate(&FUNCTIONS, GUID, &format!("cs{profile}"));
        assert_eq!(cs.set_integer(vr::PROFILE, profile), OK);
        assert_eq!(cs.initialise(&[(vr::START_TIME, 0.05)]), OK);
        for (k, row) in rows.iter().enumerate() {
            let t = k as f64 * h;
            let y = cs.get_reals(&[vr::MOTOR_ANGLE, vr::MOTOR_SPEED, vr::MOTOR_ACCELERATION]);
            assert!(
                (y[0] - row[0]).abs() < 1e-15,
                "θ at {t}: {} vs {}",
                y[0],
                row[0]
            );
            assert!(
                (y[1] - row[1]).abs() < 1e-14,
                "θ̇ at {t}: {} vs {}",
                y[1],
                row[1]
            );
            if let Some(after) = rows.get(k + 1) {
                let mean = (after[1] - row[1]) / h;
                assert!(
                    (mean - y[2]).abs() < 1e-9 * y[2].abs().max(1.0),
                    "profile {profile}, mean θ̈ over [{t}, {t} + h]: {mean} vs {}",
                    y[2]
                );
                assert_eq!(cs.step(t, h), OK);
            }
        }
    }
}

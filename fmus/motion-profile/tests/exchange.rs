//! The MotionProfile FMU in Model Exchange, in process: its corners are the time events it
//! announces, θ̈ jumps at them by the closed form's amounts (written here from the move's
//! definition, not taken from the library), from the value before the jump while the event is
//! pending to the value after it once handled (the same instant, in continuous-time mode on
//! both sides, FMU states included), a Runge–Kutta integration of the θ̈ it puts out,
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

/// At each announced corner (`expected`: the corner, θ̈ before it, θ̈ after it, in time order,
/// from the time event `next` on), in continuous-time mode: just before the corner and at the
/// corner itself before its event, the value before the jump; in event mode after the update,
/// and back in continuous-time mode at the same instant, the value after it. Returns the time
/// event announced after the last corner.
fn check_corners(
    f: &Fmu,
    mut next: Option<f64>,
    expected: &[(f64, f64, f64)],
    scale: f64,
) -> Option<f64> {
    let near = |x: f64, y: f64| (x - y).abs() < 1e-9 * scale;
    for &(corner, before, after) in expected {
        let te = next.expect("a corner left");
        assert!(
            (te - corner).abs() < 1e-15,
            "event at {te}, corner {corner}"
        );
        assert_eq!(f.set_time(te - 1e-9), OK);
        let left = f.get_real(vr::MOTOR_ACCELERATION);
        assert!(near(left, before), "before {corner}: {left}");
        assert_eq!(f.set_time(te), OK);
        let left = f.get_real(vr::MOTOR_ACCELERATION);
        assert!(near(left, before), "at {corner}, before its event: {left}");
        let motion = f.get_reals(&[vr::MOTOR_ANGLE, vr::MOTOR_SPEED]);
        assert_eq!(f.enter_event_mode(), OK);
        next = f.event_iteration();
        let right = f.get_real(vr::MOTOR_ACCELERATION);
        assert!(near(right, after), "at {corner}, event mode: {right}");
        assert_eq!(f.enter_continuous_time_mode(), OK);
        let right = f.get_real(vr::MOTOR_ACCELERATION);
        assert!(
            near(right, after),
            "at {corner}, continuous-time mode after its event: {right}"
        );
        // θ and θ̇ are continuous: the event leaves them as they were.
        assert_eq!(
            f.get_reals(&[vr::MOTOR_ANGLE, vr::MOTOR_SPEED]),
            motion,
            "θ, θ̇ at {corner}"
        );
        assert_eq!(f.set_time(te + 1e-9), OK);
        let later = f.get_real(vr::MOTOR_ACCELERATION);
        assert!(near(later, after), "just after {corner}: {later}");
    }
    next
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
    let next = f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    let next = check_corners(&f, next, &expected, accel);
    assert_eq!(next, None, "no event after the move");
}

#[test]
fn the_bang_bang_move_gives_the_value_after_each_jump_once_its_event_is_handled() {
    // The description's move: bang-bang, Θ = π/2 in T = 0.3 s from 0: θ̈ = +4Θ/T² over the
    // first half, −4Θ/T² over the second. Its start is the initial instant, whose event is
    // the initialisation's: θ̈(0) is already the value after that jump.
    let (theta, big_t) = (std::f64::consts::FRAC_PI_2, 0.3);
    let accel = 4.0 * theta / (big_t * big_t);
    let f = me("bangbang", 2, &[]);
    let next = f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    let start = f.get_real(vr::MOTOR_ACCELERATION);
    assert!((start - accel).abs() < 1e-9 * accel, "at 0: {start}");
    let expected = [(big_t / 2.0, accel, -accel), (big_t, -accel, 0.0)];
    let next = check_corners(&f, next, &expected, accel);
    assert_eq!(next, None, "no event after the move");
}

#[test]
fn a_state_taken_at_a_corner_keeps_which_side_of_its_event_it_is() {
    // Bang-bang of Θ = π/2 in 0.3 s: at 0.15 s θ̈ jumps from +4Θ/T² to −4Θ/T².
    let accel = 4.0 * std::f64::consts::FRAC_PI_2 / (0.3 * 0.3);
    let f = me("state", 2, &[]);
    let te = f.event_iteration().expect("the mid-move corner");
    assert_eq!(f.enter_continuous_time_mode(), OK);
    assert_eq!(f.set_time(te), OK);
    let before = f.get_state();
    assert_eq!(f.enter_event_mode(), OK);
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    let after = f.get_state();
    let bytes = f.serialize(after);
    let near = |x: f64, y: f64| (x - y).abs() < 1e-9 * accel;
    assert_eq!(f.set_state(before), OK);
    let left = f.get_real(vr::MOTOR_ACCELERATION);
    assert!(near(left, accel), "restored before the event: {left}");
    let (s, restored) = f.deserialize(&bytes);
    assert_eq!(s, OK, "{}", f.log());
    assert_eq!(f.set_state(restored), OK);
    let right = f.get_real(vr::MOTOR_ACCELERATION);
    assert!(near(right, -accel), "deserialized after the event: {right}");
    // The handled event's time is the state's last 8 bytes (postcard writes an f64 as is,
    // the model's part last): not finite, the state is refused by name.
    let mut spoilt = bytes.clone();
    let n = spoilt.len();
    spoilt[n - 8..].copy_from_slice(&f64::NAN.to_le_bytes());
    let (s, _) = f.deserialize(&spoilt);
    assert_eq!(s, fmi2_conformance::ERROR);
    assert!(
        f.log()
            .contains("last handled event time NaN is not finite"),
        "{}",
        f.log()
    );
    for s in [before, after, restored] {
        f.free_state(s);
    }
}

#[test]
fn every_sample_of_a_model_exchange_run_is_the_value_after_the_jumps() {
    // As fmusim and fmi-sim sample it: every 1 ms, the corners 0, 0.15 and 0.3 s among the
    // samples, each read after its event. The description's bang-bang move, θ̈ = ±4Θ/T².
    let (theta, big_t, h) = (std::f64::consts::FRAC_PI_2, 0.3, 1e-3);
    let accel = 4.0 * theta / (big_t * big_t);
    let f = me("samples", 2, &[]);
    let rows = f.run_me(0, 0.5, h, &[vr::MOTOR_ACCELERATION], &|_| Vec::new());
    assert_eq!(rows.len(), 501);
    for (k, row) in rows.iter().enumerate() {
        // θ̈ in force from sample k on, by the move's definition (the corners are samples
        // 150 and 300).
        let expected = match k {
            0..150 => accel,
            150..300 => -accel,
            _ => 0.0,
        };
        assert!(
            (row[0] - expected).abs() < 1e-9 * accel,
            "sample {k}: {} vs {expected}",
            row[0]
        );
    }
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

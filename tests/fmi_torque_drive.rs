//! The torque-driven hub through the FMI functions (hub_drive = 2): motor_acceleration is
//! ignored, a state taken with fmi2GetFMUstate replays bit for bit, the drive's torque balance
//! holds at the outputs, and the softening warning still comes before a fast spin diverges.

use flexible_link_piezo::vr;
use testkit::{Fmu, OK};

fn torque_instance() -> Fmu {
    let f = Fmu::instantiate("torque", false);
    assert_eq!(f.set_integer(vr::HUB_DRIVE, 2), OK);
    assert_eq!(
        f.initialise(&[(vr::HUB_INERTIA, 1e-3), (vr::HUB_FRICTION, 1e-3)]),
        OK
    );
    f
}

/// The outputs after each of `n` steps of 1 ms from t0 with drive_torque `tau(t)`.
fn run(f: &Fmu, t0: f64, n: usize, tau: impl Fn(f64) -> f64) -> Vec<[u64; 4]> {
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * 1e-3;
            assert_eq!(f.set_real(vr::DRIVE_TORQUE, tau(t)), OK);
            assert_eq!(f.step(t, 1e-3), OK, "{:?}", f.messages());
            [
                vr::STRAIN,
                vr::MOTOR_ANGLE,
                vr::MOTOR_SPEED,
                vr::HUB_ACCELERATION,
            ]
            .map(|r| f.get_real(r).to_bits())
        })
        .collect()
}

#[test]
fn torque_mode_ignores_motor_acceleration_and_replays_a_state_bit_for_bit() {
    let tau = |t: f64| 0.02 * (8.0 * t).sin();
    let f = torque_instance();
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, 1e3), OK);
    let first = run(&f, 0.0, 100, tau);
    let g = torque_instance();
    let second = run(&g, 0.0, 100, tau);
    assert_eq!(
        first, second,
        "motor_acceleration must not matter in torque mode"
    );
    let s = f.get_state();
    let ahead = run(&f, 0.1, 50, tau);
    assert_eq!(f.set_state(s), OK);
    assert_eq!(run(&f, 0.1, 50, tau), ahead);
    f.free_state(s);
}

/// hub_torque + hub_inertia·θ̈ = drive_torque − friction·θ̇ at every read, and a positive
/// torque turns the hub forwards.
#[test]
fn the_outputs_balance_the_drive_torque() {
    let f = torque_instance();
    for k in 0..200 {
        let t = k as f64 * 1e-3;
        let tau = 0.01;
        assert_eq!(f.set_real(vr::DRIVE_TORQUE, tau), OK);
        assert_eq!(f.step(t, 1e-3), OK);
        let (hub, accel, speed) = (
            f.get_real(vr::HUB_TORQUE),
            f.get_real(vr::HUB_ACCELERATION),
            f.get_real(vr::MOTOR_SPEED),
        );
        let want = tau - 1e-3 * speed;
        assert!(
            (hub + 1e-3 * accel - want).abs() < 1e-12,
            "{hub} {accel} {speed}"
        );
        assert!(
            (f.get_real(vr::MOTOR_TORQUE) - want).abs() < 1e-15,
            "motor_torque"
        );
    }
    assert!(f.get_real(vr::MOTOR_ANGLE) > 0.0);
}

/// A large torque spins the hub up past 0.9 ω1: the softening warning comes once, as when θ̈ is
/// prescribed.
#[test]
fn torque_mode_warns_before_the_softening_divergence() {
    let f = torque_instance();
    let mut t = 0.0;
    while f.get_real(vr::MOTOR_SPEED) < 0.95 * 2.0 * std::f64::consts::PI * 9.6 && t < 5.0 {
        assert_eq!(f.set_real(vr::DRIVE_TORQUE, 0.5), OK);
        if f.step(t, 1e-3) != OK {
            break;
        }
        t += 1e-3;
    }
    let warnings: Vec<String> = f
        .messages()
        .into_iter()
        .filter(|m| m.level == log::Level::Warn)
        .map(|m| m.text)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("mode 1"), "{warnings:?}");
}

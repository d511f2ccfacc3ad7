//! The ServoMotor FMU through its exported functions, in process (the shared master,
//! `fmi2_conformance::Fmu`): feedthrough of the current inputs, whole-sample steps and the
//! refusal of others, agreement with the library's servo, the derived gains, the torque limit.
//! What every FMU must do (phases, types, ranges, non-finite values, FMU states, threads,
//! handles) is the conformance suite's, crates/fmi2-conformance.

use control_laws::{Servo, ServoInputs, ServoParameters};
use fmi2_conformance::{in_process_functions, Fmu, Functions, OK};
use servo_motor::description::{vr, GUID};
use servo_motor::*;
use std::f64::consts::PI;

/// The servo's exported functions, for the shared master.
static FUNCTIONS: Functions = in_process_functions!();

/// An instance named after `name` (made unique), logging off.
fn instance(name: &str) -> Fmu {
    Fmu::instantiate(&FUNCTIONS, GUID, name)
}

/// Inputs that move every term of the law: a 1 Hz reference and a motor lagging it.
fn inputs_at(k: usize) -> ServoInputs {
    let t = k as f64 * 2e-3;
    let w = 2.0 * PI;
    ServoInputs {
        reference_angle: (w * t).sin(),
        reference_speed: w * (w * t).cos(),
        reference_acceleration: -w * w * (w * t).sin(),
        motor_angle: 0.9 * (w * t - 0.1).sin(),
        motor_speed: 0.9 * w * (w * t - 0.1).cos(),
    }
}

fn set_inputs(fmu: &Fmu, i: &ServoInputs) {
    for (r, x) in [
        (vr::REFERENCE_ANGLE, i.reference_angle),
        (vr::REFERENCE_SPEED, i.reference_speed),
        (vr::REFERENCE_ACCELERATION, i.reference_acceleration),
        (vr::MOTOR_ANGLE, i.motor_angle),
        (vr::MOTOR_SPEED, i.motor_speed),
    ] {
        assert_eq!(fmu.set_real(r, x), OK);
    }
}

#[test]
fn steps_agree_with_the_library_and_the_inputs_feed_through() {
    let fmu = instance("agree");
    assert_eq!(fmu.initialise(&[]), OK);
    let mut lib = Servo::new(&ServoParameters::default()).unwrap();
    // Steps of 2 ms: two samples each, the inputs held.
    for k in 0..500 {
        let i = inputs_at(k);
        set_inputs(&fmu, &i);
        let expected = lib.sample(&i).unwrap();
        assert_eq!(fmu.get_real(vr::MOTOR_TORQUE), expected, "at {k}");
        lib.sample(&i).unwrap();
        assert_eq!(fmu.step(k as f64 * 2e-3, 2e-3), OK);
    }
}

#[test]
fn the_gains_are_derived_from_inertia_bandwidth_and_damping() {
    let fmu = instance("gains");
    let (j, fb, zeta) = (2e-3, 3.0, 0.5);
    assert_eq!(
        fmu.initialise(&[
            (vr::INERTIA, j),
            (vr::BANDWIDTH, fb),
            (vr::DAMPING_RATIO, zeta)
        ]),
        OK
    );
    let wb = 2.0 * PI * fb;
    let (kp, kd) = (
        fmu.get_real(vr::PROPORTIONAL_GAIN),
        fmu.get_real(vr::DERIVATIVE_GAIN),
    );
    assert!((kp - j * wb * wb).abs() < 1e-14 * kp, "{kp}");
    assert!((kd - 2.0 * zeta * j * wb).abs() < 1e-14 * kd, "{kd}");
    // The torque is the law with those gains: an angle error alone gives Kp times it.
    assert_eq!(fmu.set_real(vr::REFERENCE_ANGLE, 0.01), OK);
    let torque = fmu.get_real(vr::MOTOR_TORQUE);
    assert!((torque - kp * 0.01).abs() < 1e-15, "{torque}");
}

#[test]
fn the_torque_stays_within_the_limit() {
    let fmu = instance("limit");
    assert_eq!(fmu.initialise(&[(vr::TORQUE_LIMIT, 0.05)]), OK);
    for (r, x) in [
        (vr::REFERENCE_ANGLE, 100.0),
        (vr::REFERENCE_ANGLE, -100.0),
        (vr::REFERENCE_ACCELERATION, 1e4),
        (vr::MOTOR_SPEED, 1e4),
    ] {
        assert_eq!(fmu.set_real(r, x), OK);
        let torque = fmu.get_real(vr::MOTOR_TORQUE);
        assert_eq!(torque.abs(), 0.05, "{r} = {x}: {torque}");
    }
}

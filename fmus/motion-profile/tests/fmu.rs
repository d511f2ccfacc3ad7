//! The MotionProfile FMU through its exported functions, in process (the shared master,
//! `fmi2_conformance::Fmu`), driven as a fixed-step master drives it: the plant's exact
//! integration of the held motor_acceleration reaches the FMU's motor_speed at every
//! communication point; parameters the model refuses are named. What every FMU must do
//! (phases, types, ranges, FMU states, threads, handles) is the conformance suite's,
//! crates/fmi2-conformance.

use fmi2_conformance::{in_process_functions, Fmu, Functions, ERROR, OK};
use motion_laws::{Profile, Shape};
use motion_profile::description::{vr, GUID};
use motion_profile::*;

/// The motion profile's exported functions, for the shared master.
static FUNCTIONS: Functions = in_process_functions!();

/// An instance named after `name` (made unique), logging off.
fn instance(name: &str) -> Fmu {
    Fmu::instantiate(&FUNCTIONS, GUID, name)
}

#[test]
fn a_held_acceleration_carries_the_plant_to_the_profile_speed() {
    for (profile, h) in [(1, 1e-3), (2, 1e-3), (3, 7e-3)] {
        let fmu = instance(&format!("exact{profile}"));
        assert_eq!(fmu.set_integer(vr::PROFILE, profile), OK);
        assert_eq!(
            fmu.initialise(&[(vr::COMMUNICATION_STEP, h), (vr::START_TIME, 0.05)]),
            OK
        );
        let (mut speed, mut angle) = (0.0_f64, 0.0_f64);
        let mut t = 0.0;
        for _ in 0..(0.5 / h) as usize {
            assert_eq!(fmu.get_real(vr::MOTOR_SPEED), speed);
            let a = fmu.get_real(vr::MOTOR_ACCELERATION);
            assert_eq!(fmu.step(t, h), OK);
            // The plant: θ̈ held over [t, t + h], integrated exactly.
            angle += speed * h + 0.5 * a * h * h;
            speed += a * h;
            t += h;
            let fmu_speed = fmu.get_real(vr::MOTOR_SPEED);
            assert!(
                (speed - fmu_speed).abs() < 1e-13,
                "profile {profile} at {t}: {speed} vs {fmu_speed}"
            );
            // Keep the plant's θ̇ exactly the profile's, as the FMU's own output.
            speed = fmu_speed;
        }
        assert_eq!(fmu.get_real(vr::MOTOR_ANGLE), std::f64::consts::FRAC_PI_2);
        assert_eq!(fmu.get_real(vr::MOTOR_SPEED), 0.0);
        assert!(
            (angle - std::f64::consts::FRAC_PI_2).abs() < 1e-3,
            "{angle}"
        );
    }
}

#[test]
fn outputs_are_the_library_profile() {
    let fmu = instance("library");
    assert_eq!(fmu.initialise(&[]), OK);
    let p = Profile::new(Shape::BangBang, std::f64::consts::FRAC_PI_2, 0.3, 0.0).unwrap();
    // The master's time, a running sum of steps, as the FMU's own.
    let mut t = 0.0;
    for _ in 0..400 {
        assert_eq!(fmu.get_real(vr::MOTOR_ANGLE), p.angle_at(t));
        assert_eq!(
            fmu.get_real(vr::MOTOR_ACCELERATION),
            p.average_acceleration(t, 1e-3)
        );
        assert_eq!(fmu.step(t, 1e-3), OK);
        t += 1e-3;
    }
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let fmu = instance("duration");
    assert_eq!(fmu.initialise(&[(vr::DURATION, 0.0)]), ERROR);
    assert!(fmu.log().contains("duration = 0"));
    let fmu = instance("fraction");
    assert_eq!(fmu.set_integer(vr::PROFILE, 3), OK);
    assert_eq!(fmu.initialise(&[(vr::ACCELERATION_FRACTION, 0.0)]), ERROR);
    assert!(fmu.log().contains("acceleration_fraction = 0"));
    let fmu = instance("step");
    assert_eq!(fmu.initialise(&[(vr::COMMUNICATION_STEP, 0.0)]), ERROR);
    assert!(fmu.log().contains("communication_step = 0"));
}

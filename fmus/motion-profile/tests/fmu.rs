//! The MotionProfile FMU through its exported functions, in process, driven as a fixed-step
//! master drives it: the plant's exact integration of the held motor_acceleration reaches the
//! FMU's motor_speed at every communication point; bad parameters are refused by name; FMU
//! states restore time and outputs.

use std::ptr::null_mut;

use fmi2_export::fmi_sys::fmi2::*;
use fmi2_recorder::texts;
use motion_profile::description::{vr, GUID};
use motion_profile::*;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

fmi2_recorder::in_process_fmu!(GUID);

#[test]
fn a_held_acceleration_carries_the_plant_to_the_profile_speed() {
    for (profile, h) in [(1, 1e-3), (2, 1e-3), (3, 7e-3)] {
        let fmu = Fmu::new(&format!("exact{profile}"));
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
    let fmu = Fmu::new("library");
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
    let fmu = Fmu::new("duration");
    assert_eq!(fmu.initialise(&[(vr::DURATION, 0.0)]), ERROR);
    assert!(texts("duration").join("\n").contains("duration = 0"));
    let fmu = Fmu::new("fraction");
    assert_eq!(fmu.set_integer(vr::PROFILE, 3), OK);
    assert_eq!(fmu.initialise(&[(vr::ACCELERATION_FRACTION, 0.0)]), ERROR);
    assert!(texts("fraction")
        .join("\n")
        .contains("acceleration_fraction = 0"));
    let fmu = Fmu::new("step");
    assert_eq!(fmu.initialise(&[(vr::COMMUNICATION_STEP, 0.0)]), ERROR);
    assert!(texts("step").join("\n").contains("communication_step = 0"));
    let fmu = Fmu::new("shape");
    assert_eq!(fmu.set_integer(vr::PROFILE, 0), ERROR);
    assert!(texts("shape").join("\n").contains("profile"));
}

#[test]
fn states_restore_time_and_outputs() {
    let fmu = Fmu::new("states");
    assert_eq!(fmu.initialise(&[]), OK);
    for k in 0..100 {
        assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), OK);
    }
    let mut state: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, OK);
    let at_state =
        [vr::MOTOR_ACCELERATION, vr::MOTOR_SPEED, vr::MOTOR_ANGLE].map(|v| fmu.get_real(v));
    assert!(at_state[1] > 0.0);
    for k in 100..200 {
        assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), OK);
    }
    assert_ne!(fmu.get_real(vr::MOTOR_ANGLE), at_state[2]);
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    let back = [vr::MOTOR_ACCELERATION, vr::MOTOR_SPEED, vr::MOTOR_ANGLE].map(|v| fmu.get_real(v));
    assert_eq!(back, at_state);
    // The restored time is the state's: stepping from 0.1 s is accepted.
    assert_eq!(fmu.step(0.1, 1e-3), OK);
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) },
        OK
    );
    let mut bytes = vec![0 as fmi2Byte; size];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(fmu.c, state, bytes.as_mut_ptr(), size) },
        OK
    );
    let other = Fmu::new("states2");
    let mut restored: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut restored) },
        OK
    );
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, OK);
    let there =
        [vr::MOTOR_ACCELERATION, vr::MOTOR_SPEED, vr::MOTOR_ANGLE].map(|v| other.get_real(v));
    assert_eq!(there, at_state);
    unsafe {
        fmi2FreeFMUstate(fmu.c, &mut state);
        fmi2FreeFMUstate(other.c, &mut restored);
    }
}

//! The profile's field table against its description, and the checks of its parameters that
//! the description's bounds cannot make (several parameters together), through the exported
//! functions: refused at fmi2ExitInitializationMode with every parameter named, the instance
//! left in initialization mode so the values can be corrected.

use fmi2_conformance::{in_process_functions, Fmu, Functions};
use fmi2_export::fmi_sys::fmi2::*;
use motion_profile::description::{vr, GUID};
use motion_profile::fmu::MotionFmu;
use motion_profile::*;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// This FMU's exported functions, for the shared in-process master.
static FUNCTIONS: Functions = in_process_functions!();

/// An instance named after `name` (made unique), logging off.
fn new_instance(name: &str) -> Fmu {
    Fmu::instantiate(&FUNCTIONS, GUID, name)
}

#[test]
fn the_field_table_serves_the_description() {
    fmi2_export::table_check::<MotionFmu>().unwrap();
}

#[test]
fn reals_outside_their_declared_range_are_refused_when_set() {
    let fmu = new_instance("range");
    unsafe {
        assert_eq!(fmi2SetupExperiment(fmu.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(fmu.c), OK);
    }
    assert_eq!(fmu.set_real(vr::DURATION, -0.1), ERROR);
    assert_eq!(fmu.set_real(vr::ACCELERATION_FRACTION, 0.6), ERROR);
    let log = fmu.log();
    assert!(
        log.contains("duration (vr 5) = -0.1 is outside its declared range [0, inf]"),
        "{log}"
    );
    assert!(
        log.contains("acceleration_fraction (vr 7) = 0.6 is outside its declared range [0, 0.5]"),
        "{log}"
    );
    assert_eq!(fmu.get_real(vr::DURATION), 0.3, "unchanged");
    // The bounds are inclusive: 0.5 is taken.
    assert_eq!(fmu.set_real(vr::ACCELERATION_FRACTION, 0.5), OK);
}

#[test]
fn a_zero_trapezoid_fraction_is_refused_naming_the_profile_and_can_be_corrected() {
    let fmu = new_instance("trapezoid");
    assert_eq!(fmu.set_integer(vr::PROFILE, 3), OK);
    assert_eq!(fmu.initialise(&[(vr::ACCELERATION_FRACTION, 0.0)]), ERROR);
    let log = fmu.log();
    assert!(
        log.contains("acceleration_fraction = 0 must be in (0, 0.5] for profile = 3"),
        "{log}"
    );
    // Still in initialization mode: a corrected value lets it end.
    assert_eq!(fmu.set_real(vr::ACCELERATION_FRACTION, 0.2), OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
    assert_eq!(fmu.step(0.0, 1e-3), OK);
}

#[test]
fn a_move_too_short_for_its_angle_is_refused_naming_both() {
    // θ̈ = 4Θ/T² = 4/(1e-155)² = 4e310 overflows.
    let fmu = new_instance("overflow");
    assert_eq!(
        fmu.initialise(&[(vr::DURATION, 1e-155), (vr::ANGLE, 1.0)]),
        ERROR
    );
    let log = fmu.log();
    assert!(log.contains("duration = 0.000"), "{log}");
    assert!(log.contains("is so short for angle = 1 that"), "{log}");
    assert_eq!(fmu.set_real(vr::DURATION, 0.3), OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(fmu.c) }, OK);
}

//! The plant's checks that involve several parameters together, which the description's
//! bounds cannot express: refused at fmi2ExitInitializationMode (or, for tunable parameters,
//! at fmi2SetReal) with every parameter involved named with its value, and the instance left
//! where the master can correct the values and go on.

use flexible_link_piezo::*;
use testkit::*;

/// Setup and initialization mode, `bad` set, fmi2ExitInitializationMode refused with `words`;
/// then `fix` set and initialisation ended, and one step taken.
fn refused_then_fixed(bad: &[(u32, f64)], words: &[&str], fix: &[(u32, f64)]) {
    let f = Fmu::new();
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
    }
    for &(r, x) in bad {
        assert_eq!(f.set_real(r, x), OK);
    }
    f.expect_error(unsafe { fmi2ExitInitializationMode(f.c) }, words);
    for &(r, x) in fix {
        assert_eq!(f.set_real(r, x), OK);
    }
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.step(0.0, 1e-3), OK);
}

#[test]
fn crossed_voltage_limits_name_both() {
    refused_then_fixed(
        &[(vr::VOLTAGE_MIN, 10.0), (vr::VOLTAGE_MAX, 0.0)],
        &["voltage_min = 10 must not exceed voltage_max = 0"],
        &[(vr::VOLTAGE_MAX, 20.0)],
    );
}

#[test]
fn a_gauge_off_the_link_names_the_lengths_it_must_lie_between() {
    // Table I: clamp_length = 0.041 m, link_length = 0.35 m; the sum as f64 arithmetic
    // gives it.
    let end = format!("clamp_length + link_length = {}", 0.041 + 0.35);
    refused_then_fixed(
        &[(vr::GAUGE_POSITION, 0.5)],
        &[
            "gauge_position = 0.5 must lie on the link",
            "clamp_length = 0.041",
            &end,
        ],
        &[(vr::GAUGE_POSITION, 0.111)],
    );
}

#[test]
fn an_actuator_beyond_the_model_ii_gauge_node_names_both_lengths() {
    refused_then_fixed(
        &[(vr::ACTUATOR_LENGTH, 0.08)],
        &[
            "Model II needs clamp_length + actuator_length < 0.111 m",
            "clamp_length = 0.041",
            "actuator_length = 0.08",
        ],
        &[(vr::ACTUATOR_LENGTH, 0.02)],
    );
}

#[test]
fn a_driver_moment_that_overflows_names_the_constant_and_both_limits() {
    let f = Fmu::initialized();
    f.expect_error(
        f.set_real(vr::PIEZO_CONSTANT, f64::MAX),
        &[
            "piezo_constant = 1797",
            "times voltage_min = -150 or voltage_max = 150 overflows",
        ],
    );
    // Tunable and refused as a whole: the old value is kept and stepping goes on.
    assert_eq!(f.get_real(vr::PIEZO_CONSTANT), 1e-3);
    assert_eq!(f.step(0.0, 1e-3), OK);
}

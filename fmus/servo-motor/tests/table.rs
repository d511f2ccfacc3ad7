//! The servo's field table against its description, and the checks of its parameters that the
//! description's bounds cannot make, through the exported functions: zero values and an
//! unstable sampled design refused at fmi2ExitInitializationMode with every parameter named,
//! the instance left in initialization mode so the values can be corrected (a design too fast
//! for the load's high_frequency_inertia among them). (A value outside
//! its declared range, refused at the set call, is the conformance suite's case for every FMU.)

use fmi2_conformance::{in_process_functions, Fmu, Functions};
use servo_motor::description::{vr, GUID};
use servo_motor::fmu::ServoFmu;
use servo_motor::*;

/// This FMU's exported functions, for the shared in-process master.
static FUNCTIONS: Functions = in_process_functions!();

/// An instance named after `name` (made unique), logging off.
fn new_instance(name: &str) -> Fmu {
    Fmu::instantiate(&FUNCTIONS, GUID, name)
}

#[test]
fn the_field_table_serves_the_description() {
    fmi2_export::table_check::<ServoFmu>().unwrap();
}

#[test]
fn zero_parameters_are_refused_by_name_and_can_be_corrected() {
    for (r, name, fix) in [
        (vr::INERTIA, "inertia = 0", 1e-3),
        (vr::BANDWIDTH, "bandwidth = 0", 2.0),
        (vr::DAMPING_RATIO, "damping_ratio = 0", 0.7),
        (vr::TORQUE_LIMIT, "torque_limit = 0", 0.5),
        (vr::SAMPLE_PERIOD, "sample_period = 0", 1e-3),
    ] {
        new_instance(name).refused_then_corrected(
            &[(r, 0.0)],
            &[name, "must be finite and > 0"],
            &[(r, fix)],
        );
    }
}

#[test]
fn an_unstable_sampled_design_is_refused_naming_bandwidth_damping_and_period() {
    // ωb·T = 2π·100·0.004 = 2.51 > 1/0.7 = 1.43.
    new_instance("unstable").refused_then_corrected(
        &[(vr::BANDWIDTH, 100.0), (vr::SAMPLE_PERIOD, 4e-3)],
        &[
            "bandwidth = 100 Hz",
            "damping_ratio = 0.7",
            "sample_period = 0.004 s",
            "unstable",
        ],
        &[(vr::SAMPLE_PERIOD, 1e-3), (vr::BANDWIDTH, 10.0)],
    );
}

#[test]
fn a_design_too_fast_for_the_high_frequency_inertia_is_refused_naming_it() {
    // Table I's bare hub at 1 ms: J_N = 2.88e-5 kg·m² bounds a ζ = 0.7 loop to 6.18 Hz; the
    // rigid check alone would pass 10 Hz, which limit-cycles on that hub.
    new_instance("flexible").refused_then_corrected(
        &[(vr::HIGH_FREQUENCY_INERTIA, 2.88e-5), (vr::BANDWIDTH, 10.0)],
        &[
            "bandwidth = 10 Hz",
            "unstable",
            "high_frequency_inertia/inertia",
        ],
        &[(vr::BANDWIDTH, 5.0)],
    );
}

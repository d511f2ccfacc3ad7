//! The controller's field table against its description, and the checks of its parameters
//! that the description's bounds cannot make (several parameters together), through the
//! exported functions: refused at fmi2ExitInitializationMode with every parameter named, the
//! instance left in initialization mode so the values can be corrected.

use flexible_link_controller::description::{vr, GUID};
use flexible_link_controller::fmu::ControllerFmu;
use flexible_link_controller::*;
use fmi2_conformance::{in_process_functions, Fmu, Functions};

/// This FMU's exported functions, for the shared in-process master.
static FUNCTIONS: Functions = in_process_functions!();

/// An instance named after `name` (made unique), logging off.
fn new_instance(name: &str) -> Fmu {
    Fmu::instantiate(&FUNCTIONS, GUID, name)
}

#[test]
fn the_field_table_serves_the_description() {
    fmi2_export::table_check::<ControllerFmu>().unwrap();
}

#[test]
fn crossed_voltage_limits_are_refused_naming_both_and_can_be_corrected() {
    new_instance("crossed").refused_then_corrected(
        &[(vr::VOLTAGE_MIN, 10.0), (vr::VOLTAGE_MAX, 0.0)],
        &["voltage_min = 10 must not exceed voltage_max = 0"],
        &[(vr::VOLTAGE_MAX, 20.0)],
    );
}

#[test]
fn a_filter_above_the_nyquist_frequency_is_refused_naming_the_sample_period() {
    // 1/(2·0.004 s) = 125 Hz.
    new_instance("nyquist2").refused_then_corrected(
        &[
            (vr::SAMPLE_PERIOD, 4e-3),
            (vr::DIFFERENTIATOR_FREQUENCY, 200.0),
        ],
        &[
            "differentiator_frequency = 200 Hz",
            "Nyquist frequency 1/(2·sample_period) = 125 Hz",
            "sample_period = 0.004 s",
        ],
        &[(vr::SAMPLE_PERIOD, 1e-3)],
    );
}

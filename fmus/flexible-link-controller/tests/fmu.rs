//! The FlexibleLinkController FMU through its exported functions, in process (the shared
//! master, `fmi2_conformance::Fmu`): feedthrough of the current strain, whole-sample steps and
//! the refusal of others, agreement with the library's controller, parameters the model refuses
//! by name. What every FMU must do (phases, types, ranges, non-finite values, FMU states,
//! threads, handles) is the conformance suite's, crates/fmi2-conformance.

use control_laws::{Controller, ControllerParameters, Law};
use flexible_link_controller::description::{vr, GUID};
use flexible_link_controller::*;
use fmi2_conformance::{in_process_functions, Fmu, Functions, ERROR, OK};

/// The controller's exported functions, for the shared master.
static FUNCTIONS: Functions = in_process_functions!();

/// An instance named after `name` (made unique), logging off.
fn instance(name: &str) -> Fmu {
    Fmu::instantiate(&FUNCTIONS, GUID, name)
}

/// A strain history that excites the filter: a decaying 9.6 Hz oscillation.
fn strain_at(k: usize) -> f64 {
    let t = k as f64 * 1e-3;
    2e-4 * (-t).exp() * (2.0 * std::f64::consts::PI * 9.6 * t).sin()
}

#[test]
fn steps_agree_with_the_library_and_the_strain_feeds_through() {
    for law in [1, 2, 3] {
        let fmu = instance(&format!("agree{law}"));
        assert_eq!(fmu.set_integer(vr::LAW, law), OK);
        assert_eq!(fmu.initialise(&[]), OK);
        let mut lib = Controller::new(&ControllerParameters {
            law: Law::from_code(law).unwrap(),
            ..ControllerParameters::default()
        })
        .unwrap();
        // Steps of 2 ms: two samples each, the strain held.
        for k in 0..200 {
            let strain = strain_at(2 * k);
            assert_eq!(fmu.set_real(vr::STRAIN, strain), OK);
            let expected = lib.sample(strain).unwrap();
            assert_eq!(
                fmu.get_real(vr::ACTUATOR_VOLTAGE),
                expected,
                "law {law} at {k}"
            );
            lib.sample(strain).unwrap();
            assert_eq!(fmu.step(k as f64 * 2e-3, 2e-3), OK);
        }
    }
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let fmu = instance("nyquist");
    assert_eq!(fmu.initialise(&[(vr::PPF_FREQUENCY, 600.0)]), ERROR);
    let log = fmu.log();
    assert!(log.contains("ppf_frequency = 600"), "{log}");
    let fmu = instance("limits");
    assert_eq!(
        fmu.initialise(&[(vr::VOLTAGE_MIN, 10.0), (vr::VOLTAGE_MAX, 0.0)]),
        ERROR
    );
    assert!(fmu.log().contains("voltage_min = 10"));
}

//! The FlexibleLinkController FMU through its exported functions, in process: feedthrough of
//! the current strain, whole-sample steps and the refusal of others, agreement with the
//! library's controller, bad parameters refused by name, FMU states.

use std::ptr::null_mut;

use flexible_link_controller::description::{vr, GUID};
use flexible_link_controller::*;
use fmi2_export::fmi_sys::fmi2::*;
use fmi2_recorder::texts;

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

fmi2_recorder::in_process_fmu!(GUID);

/// A strain history that excites the filter: a decaying 9.6 Hz oscillation.
fn strain_at(k: usize) -> f64 {
    let t = k as f64 * 1e-3;
    2e-4 * (-t).exp() * (2.0 * std::f64::consts::PI * 9.6 * t).sin()
}

#[test]
fn steps_agree_with_the_library_and_the_strain_feeds_through() {
    for law in [1, 2, 3] {
        let fmu = Fmu::new(&format!("agree{law}"));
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
fn a_step_that_is_not_a_whole_number_of_samples_is_refused() {
    let fmu = Fmu::new("fractional");
    assert_eq!(fmu.initialise(&[]), OK);
    assert_eq!(fmu.set_real(vr::STRAIN, 1e-4), OK);
    let before = fmu.get_real(vr::ACTUATOR_VOLTAGE);
    assert_eq!(fmu.step(0.0, 1.5e-3), ERROR);
    let log = texts("fractional").join("\n");
    assert!(log.contains("step 0.0015 s"), "{log}");
    assert!(
        log.contains("not a whole multiple of sample_period"),
        "{log}"
    );
    // Refused, not failed: nothing changed and stepping goes on.
    assert_eq!(fmu.get_real(vr::ACTUATOR_VOLTAGE), before);
    assert_eq!(fmu.step(0.0, 1e-3), OK);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let fmu = Fmu::new("badlaw");
    assert_eq!(fmu.set_integer(vr::LAW, 4), ERROR);
    assert!(texts("badlaw").join("\n").contains("law"));
    let fmu = Fmu::new("nyquist");
    assert_eq!(fmu.initialise(&[(vr::PPF_FREQUENCY, 600.0)]), ERROR);
    let log = texts("nyquist").join("\n");
    assert!(log.contains("ppf_frequency = 600"), "{log}");
    let fmu = Fmu::new("limits");
    assert_eq!(
        fmu.initialise(&[(vr::VOLTAGE_MIN, 10.0), (vr::VOLTAGE_MAX, 0.0)]),
        ERROR
    );
    assert!(texts("limits").join("\n").contains("voltage_min = 10"));
    let fmu = Fmu::new("nan");
    assert_eq!(fmu.initialise(&[]), OK);
    assert_eq!(fmu.set_real(vr::STRAIN, f64::NAN), ERROR);
    assert!(texts("nan").join("\n").contains("strain"));
}

#[test]
fn states_restore_and_serialize() {
    let fmu = Fmu::new("states");
    assert_eq!(fmu.initialise(&[]), OK);
    for k in 0..50 {
        assert_eq!(fmu.set_real(vr::STRAIN, strain_at(k)), OK);
        assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), OK);
    }
    let mut state: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, OK);
    let run = |from: usize| {
        (from..from + 30)
            .map(|k| {
                assert_eq!(fmu.set_real(vr::STRAIN, strain_at(k)), OK);
                let v = fmu.get_real(vr::ACTUATOR_VOLTAGE);
                assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), OK);
                v
            })
            .collect::<Vec<f64>>()
    };
    let first = run(50);
    assert!(first.iter().any(|v| *v != 0.0));
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, OK);
    assert_eq!(run(50), first);
    // Through bytes, into a fresh instance.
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
    let replay: Vec<f64> = (50..80)
        .map(|k| {
            assert_eq!(other.set_real(vr::STRAIN, strain_at(k)), OK);
            let v = other.get_real(vr::ACTUATOR_VOLTAGE);
            assert_eq!(other.step(k as f64 * 1e-3, 1e-3), OK);
            v
        })
        .collect();
    assert_eq!(replay, first);
    unsafe {
        fmi2FreeFMUstate(fmu.c, &mut state);
        fmi2FreeFMUstate(other.c, &mut restored);
    }
}

//! The FlexibleLinkController FMU in Model Exchange, in process: its samples are time events
//! one sample_period apart, the voltage is held between them, an event the master makes
//! between samples takes no sample, and for every law the voltages are Co-Simulation's (and
//! the library controller's) sample for sample when the strain is set at each sample instant.

use control_laws::{Controller, ControllerParameters, Law};
use flexible_link_controller::description::{vr, GUID};
use flexible_link_controller::*;
use fmi2_conformance::{in_process_functions, Fmu, Functions, OK};

static FUNCTIONS: Functions = in_process_functions!();

/// A Model Exchange instance with `law`, initialised (now in event mode at t = 0).
fn me(name: &str, law: i32) -> Fmu {
    let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, name);
    assert_eq!(f.set_integer(vr::LAW, law), OK);
    assert_eq!(f.initialise(&[]), OK, "{}", f.log());
    f
}

/// A strain history that excites the filter: a decaying 9.6 Hz oscillation.
fn strain_at(t: f64) -> f64 {
    2e-4 * (-t).exp() * (2.0 * std::f64::consts::PI * 9.6 * t).sin()
}

#[test]
fn model_exchange_samples_as_co_simulation_and_the_library_do() {
    let period = ControllerParameters::default().sample_period;
    for law in [1, 2, 3] {
        let f = me(&format!("me{law}"), law);
        let rows = f.run_me(0, 0.4, period, &[vr::ACTUATOR_VOLTAGE], &|t| {
            vec![(vr::STRAIN, strain_at(t))]
        });
        let cs = Fmu::instantiate(&FUNCTIONS, GUID, &format!("cs{law}"));
        assert_eq!(cs.set_integer(vr::LAW, law), OK);
        cs.init();
        let mut lib = Controller::new(&ControllerParameters {
            law: Law::from_code(law).unwrap(),
            ..ControllerParameters::default()
        })
        .unwrap();
        let mut moved = false;
        for (k, row) in rows.iter().enumerate() {
            let t = k as f64 * period;
            assert_eq!(cs.set_real(vr::STRAIN, strain_at(t)), OK);
            let v = cs.get_real(vr::ACTUATOR_VOLTAGE);
            let expected = lib.sample(strain_at(t)).unwrap();
            assert_eq!(row[0], v, "law {law}, sample {k}: ME vs CS");
            assert_eq!(row[0], expected, "law {law}, sample {k}: ME vs the library");
            moved |= v != rows[0][0];
            assert_eq!(cs.step(t, period), OK);
        }
        assert!(moved, "law {law}: the voltage never changed");
    }
}

#[test]
fn samples_are_time_events_and_the_voltage_is_held_between_them() {
    let f = me("events", 1);
    let period = f.get_real(vr::SAMPLE_PERIOD);
    assert_eq!(f.set_real(vr::STRAIN, 1e-4), OK);
    let before = f.get_real(vr::ACTUATOR_VOLTAGE);
    assert_eq!(f.event_iteration(), Some(period), "the sample at 0 taken");
    assert_eq!(
        f.get_real(vr::ACTUATOR_VOLTAGE),
        before,
        "the sample previewed"
    );
    assert_eq!(f.enter_continuous_time_mode(), OK);
    // The strain moves between samples; the voltage does not.
    assert_eq!(f.set_time(0.4 * period), OK);
    assert_eq!(f.set_real(vr::STRAIN, -3e-4), OK);
    assert_eq!(f.get_real(vr::ACTUATOR_VOLTAGE), before);
    // An event the master makes between samples (an input change) takes no sample.
    assert_eq!(f.enter_event_mode(), OK);
    assert_eq!(f.get_real(vr::ACTUATOR_VOLTAGE), before);
    assert_eq!(f.event_iteration(), Some(period));
    assert_eq!(f.get_real(vr::ACTUATOR_VOLTAGE), before);
    assert_eq!(f.enter_continuous_time_mode(), OK);
    // At the next sample instant: held in continuous-time mode, the new sample at the event.
    assert_eq!(f.set_time(period), OK);
    assert_eq!(f.get_real(vr::ACTUATOR_VOLTAGE), before);
    assert_eq!(f.enter_event_mode(), OK);
    assert_eq!(f.event_iteration(), Some(2.0 * period));
    let after = f.get_real(vr::ACTUATOR_VOLTAGE);
    assert!(
        after != before && after.signum() == -before.signum(),
        "{before} → {after}"
    );
}

//! Misuse of the plant a master can commit gives fmi2Error and a logged message naming the
//! problem. What every FMU must refuse alike (calls in the wrong phase, a NULL component, NULL
//! arrays, unknown references and wrong types, non-finite and out-of-range values, fixed
//! parameters after initialisation) is the conformance suite's: crates/fmi2-conformance, run on
//! every packed FMU by its tests/every_fmu.rs.

use std::ptr::null;

use flexible_link_piezo::*;
use fmi_sys::fmi2::*;
use testkit::*;

/// The plant's tunable parameters act at once after initialisation (that fixed ones are refused
/// and tunable ones accepted is the conformance suite's, for every FMU).
#[test]
fn tunable_parameters_retune_the_actuator() {
    let f = Fmu::initialized();
    // 10 V at d1 = 1e-3 N.m/V is 0.01 N.m; at d1 = 2e-3 it is 0.02 N.m.
    assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, 10.0), OK);
    assert!((f.get_real(vr::ACTUATOR_MOMENT) - 0.01).abs() < 1e-15);
    assert_eq!(f.set_real(vr::PIEZO_CONSTANT, 2e-3), OK);
    assert!((f.get_real(vr::ACTUATOR_MOMENT) - 0.02).abs() < 1e-15);
    // Driver saturation follows the tuned limit: 10 V is clipped to 5 V.
    assert_eq!(f.set_real(vr::VOLTAGE_MAX, 5.0), OK);
    assert!((f.get_real(vr::ACTUATOR_MOMENT) - 0.01).abs() < 1e-15);
    // A tunable value the model cannot honour is refused, naming it.
    f.expect_error(f.set_real(vr::VOLTAGE_MIN, 6.0), &["voltage_min = 6"]);
    assert_eq!(f.get_real(vr::VOLTAGE_MIN), -150.0);
}

#[test]
fn bad_step_sizes_and_communication_points_are_refused() {
    let f = Fmu::initialized();
    f.expect_error(f.step(0.0, 0.0), &["communicationStepSize = 0"]);
    f.expect_error(f.step(0.0, -1e-3), &["communicationStepSize = -0.001"]);
    f.expect_error(f.step(0.0, f64::NAN), &["communicationStepSize = NaN"]);
    f.expect_error(
        f.step(0.5, 1e-3),
        &["currentCommunicationPoint = 0.5", "time 0"],
    );
    assert_eq!(f.step(0.0, 1e-3), OK);
    f.expect_error(
        f.step(0.0, 1e-3),
        &["currentCommunicationPoint = 0", "0.001"],
    );
    // A master's own rounding of the communication point is accepted.
    assert_eq!(f.step(1e-3 + 1e-15, 1e-3), OK);
}

#[test]
fn stepping_beyond_the_stop_time_is_refused() {
    let f = Fmu::new();
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 1, 0.01), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
    }
    f.expect_error(f.step(0.0, 0.02), &["stopTime = 0.01"]);
    assert_eq!(f.step(0.0, 0.01), OK);
}

#[test]
fn invalid_parameters_fail_initialisation_naming_variable_and_value() {
    let f = Fmu::new();
    assert_eq!(f.set_real(vr::LINK_AREA_MOMENT, -1.0), OK); // checked at initialisation
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
    }
    // Reading a calculated parameter early already names it.
    let (s, _) = f.try_get_real(vr::NATURAL_FREQUENCY_1);
    f.expect_error(s, &["link_area_moment = -1"]);
    f.expect_error(
        unsafe { fmi2ExitInitializationMode(f.c) },
        &["fmi2ExitInitializationMode", "link_area_moment = -1"],
    );
    // Refused, not failed: the instance is still in initialization mode, where the value can
    // be corrected and initialisation ended.
    f.expect_error(
        f.step(0.0, 1e-3),
        &["not allowed in state InitializationMode"],
    );
    assert_eq!(f.set_real(vr::LINK_AREA_MOMENT, 2.75e-12), OK);
    assert_eq!(unsafe { fmi2ExitInitializationMode(f.c) }, OK);
    assert_eq!(f.step(0.0, 1e-3), OK);
}

#[test]
fn a_diverging_step_is_an_error() {
    // Spun at 200 rad/s, far above the first mode's 2π·9.6 rad/s, the linear model without
    // geometric stiffening has divergent modes: the deflection grows until the step fails.
    let f = Fmu::new();
    assert_eq!(f.set_real(vr::INITIAL_SPEED, 200.0), OK);
    f.init();
    assert_eq!(
        f.get_real(vr::NATURAL_FREQUENCY_1),
        0.0,
        "mode 1 is divergent"
    );
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, 1.0), OK);
    let h = 1e-3;
    let failed = (0..2000).find(|&n| f.step(n as f64 * h, h) != OK);
    assert!(failed.is_some(), "the model should have diverged");
    let msgs = f.messages();
    assert!(
        msgs.iter().any(|m| m.is_error()
            && m.text.contains("fmi2DoStep")
            && (m.text.contains("tip deflection") || m.text.contains("non-finite"))),
        "{msgs:?}"
    );
    f.clear();
    f.expect_error(f.step(0.0, h), &["not allowed in state Error"]);
}

#[test]
fn instantiate_refuses_a_wrong_guid_and_takes_model_exchange() {
    let msgs = Fmu::try_instantiate("x", "{00000000-0000-0000-0000-000000000000}", c"", true)
        .err()
        .expect("a wrong GUID is refused");
    assert!(
        msgs.iter().any(|m| m.is_error()
            && m.text.contains(GUID)
            && m.text.contains("{00000000-0000-0000-0000-000000000000}")),
        "{msgs:?}"
    );
    let name = recorder::unique_name("me");
    let c_name = std::ffi::CString::new(name.as_str()).unwrap();
    let functions = recorder::callbacks();
    let c = unsafe {
        fmi2Instantiate(
            c_name.as_ptr(),
            0, // fmi2ModelExchange
            std::ffi::CString::new(GUID).unwrap().as_ptr(),
            null(),
            &functions,
            0,
            0,
        )
    };
    // The description declares <ModelExchange>: the instance is made.
    assert!(!c.is_null(), "{:?}", recorder::messages(&name));
    unsafe { fmi2FreeInstance(c) };
}

#[test]
fn any_resource_location_is_accepted() {
    for loc in [
        c"file:///opt/fmu/resources",
        c"file:///opt/fmu/resources/",
        c"file:///C:/My%20FMUs/r%C3%A9s/",
        c"",
    ] {
        let f = Fmu::try_instantiate("r", GUID, loc, false)
            .unwrap_or_else(|m| panic!("{loc:?}: {m:?}"));
        f.init();
    }
}

#[test]
fn debug_logging_and_categories_are_honoured_and_percent_survives_printf() {
    let f = Fmu::instantiate("log", false);
    f.init();
    assert_eq!(f.step(0.0, 1e-3), OK);
    assert!(
        f.messages().is_empty(),
        "logging is off: {:?}",
        f.messages()
    );
    // Errors are logged even with logging off; '%' reaches the master intact through printf.
    let cat = std::ffi::CString::new("100%d").unwrap();
    let cats = [cat.as_ptr()];
    f.expect_error(
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, cats.as_ptr()) },
        &["unknown log category \"100%d\""],
    );
    let calls = [c"logCalls".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, calls.as_ptr()) },
        OK
    );
    f.clear();
    assert_eq!(f.step(1e-3, 1e-3), OK);
    // The master's C logger does not pass categories on; what tells them apart is what each
    // logs: logCalls the bare name of each call (at fmi2OK), logEvents what happened.
    let msgs = f.messages();
    assert!(msgs.iter().any(|m| m.text == "fmi2DoStep"), "{msgs:?}");
    assert!(
        msgs.iter()
            .all(|m| m.level == recorder::Level::Info && m.text.starts_with("fmi2")),
        "only logCalls enabled: {msgs:?}"
    );
    assert_eq!(unsafe { fmi2SetDebugLogging(f.c, 0, 0, null()) }, OK);
    f.clear();
    assert_eq!(f.step(2e-3, 1e-3), OK);
    assert!(f.messages().is_empty());
    // Only logEvents: a phase change is reported, the call itself is not.
    let events = [c"logEvents".as_ptr()];
    assert_eq!(
        unsafe { fmi2SetDebugLogging(f.c, 1, 1, events.as_ptr()) },
        OK
    );
    assert_eq!(unsafe { fmi2Terminate(f.c) }, OK);
    let msgs = f.messages();
    assert!(
        msgs.iter().any(|m| m.text.contains("Terminated")),
        "{msgs:?}"
    );
    assert!(
        !msgs.iter().any(|m| m.text == "fmi2Terminate"),
        "only logEvents enabled: {msgs:?}"
    );
}

#[test]
fn missing_capabilities_say_so() {
    let f = Fmu::initialized();
    let mut x = 0.0;
    let mut st = OK;
    let r = vr::STRAIN;
    f.expect_error(
        unsafe { fmi2GetDirectionalDerivative(f.c, &r, 1, &vr::ACTUATOR_VOLTAGE, 1, &1.0, &mut x) },
        &["directional derivatives are not provided"],
    );
    f.expect_error(
        unsafe { fmi2GetRealOutputDerivatives(f.c, &r, 1, &1, &mut x) },
        &["output derivatives are not provided"],
    );
    f.expect_error(unsafe { fmi2CancelStep(f.c) }, &["no step to cancel"]);
    f.expect_error(
        unsafe { fmi2GetStatus(f.c, fmi2StatusKind_fmi2DoStepStatus, &mut st) },
        &["fmi2Pending"],
    );
    f.expect_error(
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr::ACTUATOR_VOLTAGE, 1, &2, &1.0) },
        &["order 2"],
    );
    f.expect_error(
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr::LINK_LENGTH, 1, &1, &1.0) },
        &["link_length", "not a Real input"],
    );
}

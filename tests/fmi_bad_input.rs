//! Every misuse a master can commit gives fmi2Error and a logged message naming the problem.

use std::ptr::{null, null_mut};

use flexible_link_piezo::*;
use fmi_sys::fmi2::*;
use testkit::*;

#[test]
fn calls_in_the_wrong_state_are_refused() {
    let f = Fmu::new();
    f.expect_error(f.step(0.0, 1e-3), &["fmi2DoStep", "Instantiated"]);
    let (s, _) = f.try_get_real(vr::STRAIN);
    f.expect_error(s, &["fmi2GetReal", "Instantiated"]);
    f.expect_error(
        unsafe { fmi2ExitInitializationMode(f.c) },
        &["Instantiated"],
    );
    f.expect_error(unsafe { fmi2Terminate(f.c) }, &["fmi2Terminate"]);
    unsafe { assert_eq!(fmi2EnterInitializationMode(f.c), OK) };
    f.expect_error(
        unsafe { fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0) },
        &["fmi2SetupExperiment", "InitializationMode"],
    );
    unsafe { assert_eq!(fmi2ExitInitializationMode(f.c), OK) };
    f.expect_error(
        unsafe { fmi2EnterInitializationMode(f.c) },
        &["StepComplete"],
    );
    unsafe { assert_eq!(fmi2Terminate(f.c), OK) };
    f.expect_error(f.step(0.0, 1e-3), &["fmi2DoStep", "Terminated"]);
    f.expect_error(f.set_real(vr::ACTUATOR_VOLTAGE, 1.0), &["Terminated"]);
    // Reading results after termination is allowed.
    f.get_real(vr::STRAIN);
}

#[test]
fn a_null_component_is_refused_by_every_function() {
    let c = null_mut();
    let mut x = 0.0;
    let mut i = 0;
    let mut s = null_mut();
    let mut n = 0usize;
    let mut st = OK;
    unsafe {
        assert_eq!(fmi2SetDebugLogging(c, 1, 0, null()), ERROR);
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), ERROR);
        assert_eq!(fmi2EnterInitializationMode(c), ERROR);
        assert_eq!(fmi2ExitInitializationMode(c), ERROR);
        assert_eq!(fmi2Terminate(c), ERROR);
        assert_eq!(fmi2Reset(c), ERROR);
        assert_eq!(fmi2GetReal(c, &0, 1, &mut x), ERROR);
        assert_eq!(fmi2GetInteger(c, &0, 1, &mut i), ERROR);
        assert_eq!(fmi2GetBoolean(c, &0, 1, &mut i), ERROR);
        assert_eq!(fmi2GetString(c, &0, 1, &mut null()), ERROR);
        assert_eq!(fmi2SetReal(c, &0, 1, &x), ERROR);
        assert_eq!(fmi2SetInteger(c, &0, 1, &i), ERROR);
        assert_eq!(fmi2SetBoolean(c, &0, 1, &i), ERROR);
        assert_eq!(fmi2SetString(c, &0, 1, &null()), ERROR);
        assert_eq!(fmi2GetFMUstate(c, &mut s), ERROR);
        assert_eq!(fmi2SetFMUstate(c, s), ERROR);
        assert_eq!(fmi2FreeFMUstate(c, &mut s), ERROR);
        assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), ERROR);
        assert_eq!(fmi2SerializeFMUstate(c, s, null_mut(), 0), ERROR);
        assert_eq!(fmi2DeSerializeFMUstate(c, null(), 0, &mut s), ERROR);
        assert_eq!(
            fmi2GetDirectionalDerivative(c, null(), 0, null(), 0, null(), null_mut()),
            ERROR
        );
        assert_eq!(fmi2SetRealInputDerivatives(c, &0, 1, &1, &x), ERROR);
        assert_eq!(fmi2GetRealOutputDerivatives(c, &0, 1, &1, &mut x), ERROR);
        assert_eq!(fmi2DoStep(c, 0.0, 1e-3, 1), ERROR);
        assert_eq!(fmi2CancelStep(c), ERROR);
        assert_eq!(fmi2GetStatus(c, 0, &mut st), ERROR);
        assert_eq!(fmi2GetRealStatus(c, 2, &mut x), ERROR);
        assert_eq!(fmi2GetIntegerStatus(c, 0, &mut i), ERROR);
        assert_eq!(fmi2GetBooleanStatus(c, 3, &mut i), ERROR);
        assert_eq!(fmi2GetStringStatus(c, 1, &mut null()), ERROR);
        fmi2FreeInstance(c); // must simply return
    }
}

#[test]
fn null_arrays_with_elements_are_refused() {
    let f = Fmu::initialized();
    let mut x = 0.0;
    let r = vr::STRAIN;
    f.expect_error(
        unsafe { fmi2GetReal(f.c, null(), 1, &mut x) },
        &["vr[]", "NULL"],
    );
    f.expect_error(
        unsafe { fmi2GetReal(f.c, &r, 1, null_mut()) },
        &["value[]", "NULL"],
    );
    f.expect_error(
        unsafe { fmi2SetReal(f.c, &vr::ACTUATOR_VOLTAGE, 2, null()) },
        &["value[]", "NULL", "2"],
    );
    f.expect_error(
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr::ACTUATOR_VOLTAGE, 1, null(), &x) },
        &["order[]", "NULL"],
    );
    // Zero elements with null arrays is a valid (empty) call.
    assert_eq!(unsafe { fmi2GetReal(f.c, null(), 0, null_mut()) }, OK);
    assert_eq!(unsafe { fmi2SetInteger(f.c, null(), 0, null()) }, OK);
}

#[test]
fn unknown_value_references_and_wrong_types_are_refused() {
    let f = Fmu::initialized();
    let (s, _) = f.try_get_real(999);
    f.expect_error(s, &["unknown value reference 999"]);
    f.expect_error(f.set_real(5, 1.0), &["unknown value reference 5"]);
    let (s, _) = f.try_get_real(vr::MODEL);
    f.expect_error(s, &["model", "Integer"]);
    let mut b = 0;
    f.expect_error(
        unsafe { fmi2GetBoolean(f.c, &vr::STRAIN, 1, &mut b) },
        &["strain", "Real", "Boolean"],
    );
    let mut p = null();
    f.expect_error(
        unsafe { fmi2GetString(f.c, &vr::STRAIN, 1, &mut p) },
        &["strain", "not a String"],
    );
}

#[test]
fn non_finite_reals_are_refused_and_change_nothing() {
    let f = Fmu::new();
    f.expect_error(
        f.set_real(vr::LINK_LENGTH, f64::NAN),
        &["link_length", "NaN"],
    );
    f.expect_error(
        f.set_real(vr::MOTOR_ACCELERATION, f64::INFINITY),
        &["motor_acceleration", "inf"],
    );
    // All-or-nothing: the valid first value of a refused call is not taken either.
    let vrs = [vr::LINK_LENGTH, vr::LINK_AREA];
    let xs = [0.5, f64::NEG_INFINITY];
    f.expect_error(
        unsafe { fmi2SetReal(f.c, vrs.as_ptr(), 2, xs.as_ptr()) },
        &["link_area"],
    );
    unsafe { assert_eq!(fmi2EnterInitializationMode(f.c), OK) };
    assert_eq!(f.get_real(vr::LINK_LENGTH), 0.35);
    let vrs = [vr::ACTUATOR_VOLTAGE];
    f.expect_error(
        unsafe { fmi2SetRealInputDerivatives(f.c, vrs.as_ptr(), 1, &1, &f64::NAN) },
        &["actuator_voltage", "finite"],
    );
}

#[test]
fn fixed_parameters_are_refused_after_initialisation_tunable_ones_retune() {
    let f = Fmu::initialized();
    f.expect_error(f.set_real(vr::LINK_LENGTH, 0.4), &["link_length", "fixed"]);
    f.expect_error(f.set_integer(vr::MODEL, 1), &["model", "fixed"]);
    f.expect_error(
        f.set_boolean(vr::GEOMETRIC_STIFFENING, true),
        &["geometric_stiffening"],
    );
    f.expect_error(
        f.set_integer(vr::GAUGE_ELEMENT, 2),
        &["gauge_element", "fixed"],
    );
    f.expect_error(
        f.set_boolean(vr::ACTUATOR_STIFFNESS, false),
        &["actuator_stiffness", "fixed"],
    );
    f.expect_error(f.set_real(vr::STRAIN, 0.0), &["strain", "cannot be set"]);
    f.expect_error(
        f.set_real(vr::NATURAL_FREQUENCY_1, 1.0),
        &["natural_frequency[1]"],
    );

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
fn integer_parameters_outside_their_declared_range_are_refused() {
    let f = Fmu::new();
    f.expect_error(f.set_integer(vr::MODEL, 3), &["model", "3", "range"]);
    f.expect_error(
        f.set_integer(vr::MESH_REFINEMENT, 0),
        &["mesh_refinement", "0"],
    );
    for bad in [0, 4] {
        f.expect_error(
            f.set_integer(vr::GAUGE_ELEMENT, bad),
            &["gauge_element", &bad.to_string(), "range"],
        );
    }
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
fn instantiate_refuses_a_wrong_guid_and_model_exchange() {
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
    assert!(c.is_null());
    let msgs = recorder::messages(&name);
    assert!(
        msgs.iter().any(|m| m.text.contains("Co-Simulation only")),
        "{msgs:?}"
    );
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

//! The glue's Model Exchange without the plant: a one-state decay FMU, x' = −a·x + u with
//! x(0) = x0, exported by `export_fmi2!` in this test binary and driven through its C
//! functions by the shared in-process master. It declares one continuous state (x), one event
//! indicator (x − 1/2) and a time event every `period` s, where a discrete update counts
//! `ticks`; in Co-Simulation it steps x exactly. Covered: the mode machine, sizes, NULLs and
//! non-finite values refused with messages, nominals, states round trips, time events (and
//! extra events that must not tick), the indicator's sign change, the solution itself
//! against its closed form, and the default refusal of directional derivatives.

mod model;

use fmi2_conformance::{in_process_functions, Fmu, Functions, ERROR, OK};
use fmi2_export::fmi_sys::fmi2::*;

// The C functions export_fmi2! defines in `model` (which in_process_functions! names), its
// variables and GUID.
use model::*;

static FUNCTIONS: Functions = in_process_functions!();

/// A Model Exchange instance of the decay model, logging on.
fn me(prefix: &str) -> Fmu {
    Fmu::try_instantiate_as(
        &FUNCTIONS,
        fmi2Type_fmi2ModelExchange,
        prefix,
        GUID,
        c"",
        true,
    )
    .unwrap_or_else(|log| panic!("{log:?}"))
}

#[test]
fn euler_through_the_interface_meets_the_closed_form_and_ticks_at_time_events() {
    let f = me("euler");
    assert_eq!(f.initialise(&[(vr::A, 2.0), (vr::PERIOD, 0.25)]), OK);
    // u = 0: x = x0 e^(−2t); explicit Euler at h has a global error below h·a²·x0·t/2.
    let h = 1e-4;
    let rows = f.run_me(1, 1.0, h, &[vr::X, vr::TICKS], &|_| vec![(vr::U, 0.0)]);
    let exact = (-2.0f64).exp();
    let last = rows.last().unwrap();
    assert!(
        (last[0] - exact).abs() < h * 4.0 / 2.0,
        "x(1) = {}, exact {exact}",
        last[0]
    );
    // Ticks at 0.25, 0.5, 0.75 and 1: four time events.
    assert_eq!(last[1], 4.0, "{}", f.log());
    assert_eq!(rows[2499][1], 0.0, "no tick before 0.25");
    assert_eq!(rows[2500][1], 1.0, "the tick at 0.25 is seen at 0.25");
}

#[test]
fn an_event_the_master_makes_between_ticks_changes_no_discrete_state() {
    let f = me("extra");
    assert_eq!(f.initialise(&[(vr::PERIOD, 0.25)]), OK);
    assert_eq!(
        f.event_iteration(),
        Some(0.25),
        "the first tick is announced"
    );
    assert_eq!(f.enter_continuous_time_mode(), OK);
    assert_eq!(f.set_time(0.1), OK);
    assert_eq!(f.enter_event_mode(), OK);
    assert_eq!(f.event_iteration(), Some(0.25), "{}", f.log());
    assert_eq!(f.get_real(vr::TICKS), 0.0);
}

#[test]
fn the_indicator_and_derivative_follow_the_states_the_master_sets() {
    let f = me("indicator");
    assert_eq!(f.initialise(&[(vr::A, 3.0)]), OK);
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    assert_eq!(f.set_real(vr::U, 0.5), OK, "a continuous input");
    for x in [0.2, 0.9] {
        assert_eq!(f.set_continuous_states(&[x]), OK);
        assert_eq!(f.continuous_states(1), (OK, vec![x]));
        assert_eq!(f.event_indicators(1), (OK, vec![x - 0.5]));
        assert_eq!(f.derivatives(1), (OK, vec![-3.0 * x + 0.5]));
        assert_eq!(f.get_real(vr::X), x);
    }
    assert_eq!(f.nominals(1), (OK, vec![2.0]));
}

#[test]
fn sizes_nulls_non_finite_values_and_modes_are_refused_with_messages() {
    let f = me("refused");
    f.expect_error(f.derivatives(1).0, &["fmi2GetDerivatives", "Instantiated"]);
    assert_eq!(
        f.nominals(1),
        (OK, vec![2.0]),
        "nominals before initialisation"
    );
    f.init();
    f.expect_error(
        f.set_continuous_states(&[1.0]),
        &["fmi2SetContinuousStates", "EventMode"],
    );
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    f.expect_error(
        f.derivatives(2).0,
        &["fmi2GetDerivatives", "nx = 2", "1 continuous"],
    );
    f.expect_error(
        f.event_indicators(0).0,
        &["fmi2GetEventIndicators", "ni = 0"],
    );
    f.expect_error(f.set_continuous_states(&[f64::NAN]), &["x[0] = NaN"]);
    f.expect_error(f.set_time(f64::INFINITY), &["fmi2SetTime", "inf"]);
    // A tunable parameter changes at events, not in continuous-time mode.
    f.expect_error(
        f.set_real(vr::A, 2.0),
        &["a (vr 3)", "continuous-time mode"],
    );
    unsafe {
        f.expect_error(
            fmi2GetDerivatives(f.c, std::ptr::null_mut(), 1),
            &["derivatives[] is NULL"],
        );
    }
    f.expect_error(f.step(0.0, 0.1), &["fmi2DoStep", "CoSimulation function"]);
    assert_eq!(f.enter_event_mode(), OK);
    assert_eq!(
        f.set_real(vr::A, 2.0),
        OK,
        "a tunable parameter at an event"
    );
}

#[test]
fn a_state_restores_the_continuous_state_and_is_refused_by_the_other_interface() {
    let f = me("state");
    f.init();
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    assert_eq!(f.set_continuous_states(&[0.7]), OK);
    let s = f.get_state();
    assert_eq!(f.set_continuous_states(&[0.1]), OK);
    assert_eq!(f.set_state(s), OK);
    assert_eq!(f.continuous_states(1), (OK, vec![0.7]));
    let bytes = f.serialize(s);
    f.free_state(s);
    let cs = Fmu::instantiate(&FUNCTIONS, GUID, "cs-state");
    let (st, from_bytes) = cs.deserialize(&bytes);
    assert_eq!(st, OK);
    cs.expect_error(
        cs.set_state(from_bytes),
        &["ContinuousTimeMode", "CoSimulation"],
    );
    cs.free_state(from_bytes);
}

#[test]
fn co_simulation_is_unchanged_and_refuses_model_exchange_calls() {
    let cs = Fmu::instantiate(&FUNCTIONS, GUID, "cs");
    cs.init();
    assert_eq!(cs.step(0.0, 0.5), OK);
    // u = 1, a = 1, x0 = 1: x stays at its rest value 1.
    assert_eq!(cs.get_real(vr::X), 1.0);
    cs.expect_error(cs.derivatives(1).0, &["ModelExchange function"]);
    let (st, _) = cs.new_discrete_states();
    assert_eq!(st, ERROR);
}

#[test]
fn a_model_without_directional_derivatives_refuses_them_saying_so() {
    let f = me("no-jacobian");
    f.init();
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    f.expect_error(
        f.directional_derivative(&[vr::X], &[vr::U], &[1.0]).0,
        &[
            "fmi2GetDirectionalDerivative",
            "does not provide directional derivatives",
        ],
    );
}

/// FMI 3.0's Model Exchange over the same functions: the same modes, sizes and time events,
/// under FMI 3.0's calls (fmi3UpdateDiscreteStates for fmi2NewDiscreteStates, fmi3Boolean
/// out-arguments, the two size queries).
#[test]
fn fmi3_model_exchange_runs_the_same_model() {
    use fmi2_export::fmi_sys::fmi3::*;
    use std::ffi::CString;
    use std::ptr::{null, null_mut};
    const OK3: fmi3Status = fmi3Status_fmi3OK;
    const ERROR3: fmi3Status = fmi3Status_fmi3Error;
    /// What the instance logs (loggingOn: logEvents; logCalls asked for by
    /// fmi3SetDebugLogging with no categories, all of them).
    static LOG: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());
    unsafe extern "C" fn record(
        _: fmi3InstanceEnvironment,
        _: fmi3Status,
        _: fmi3String,
        m: fmi3String,
    ) {
        let text = std::ffi::CStr::from_ptr(m).to_string_lossy().into_owned();
        LOG.lock().unwrap_or_else(|e| e.into_inner()).push(text);
    }
    let calls = |name: &str| {
        LOG.lock()
            .unwrap()
            .iter()
            .filter(|m| m.as_str() == name)
            .count()
    };
    let name = CString::new("decay3").unwrap();
    let token = CString::new(GUID).unwrap();
    unsafe {
        let c = fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            false,
            true,
            null_mut(),
            Some(record),
        );
        assert!(!c.is_null());
        assert_eq!(fmi3SetDebugLogging(c, true, 0, null()), OK3);
        let (mut e, mut t, mut early, mut last) = (false, false, false, 0.0);
        // A Co-Simulation function on a Model Exchange instance.
        assert_eq!(
            fmi3DoStep(c, 0.0, 0.1, false, &mut e, &mut t, &mut early, &mut last),
            ERROR3
        );
        assert_eq!(
            fmi3SetFloat64(c, [vr::A].as_ptr(), 1, [2.0].as_ptr(), 1),
            OK3
        );
        assert_eq!(
            fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0),
            OK3
        );
        assert_eq!(fmi3ExitInitializationMode(c), OK3);
        let update = |c| {
            let (mut again, mut term, mut nom, mut val, mut def, mut next) =
                (true, true, true, true, false, f64::NAN);
            let s = fmi3UpdateDiscreteStates(
                c, &mut again, &mut term, &mut nom, &mut val, &mut def, &mut next,
            );
            (s, [again, term, nom, val, def], next)
        };
        assert_eq!(update(c), (OK3, [false, false, false, false, true], 1.0));
        assert_eq!(fmi3EnterContinuousTimeMode(c), OK3);
        // One call, one logCalls line; the state changes in FMI 3.0's names.
        assert_eq!(calls("fmi3UpdateDiscreteStates"), 1);
        assert!(LOG
            .lock()
            .unwrap()
            .iter()
            .any(|m| m == "state EventMode -> ContinuousTimeMode"));
        let (mut nx, mut nz) = (0, 0);
        assert_eq!(fmi3GetNumberOfContinuousStates(c, &mut nx), OK3);
        assert_eq!(fmi3GetNumberOfEventIndicators(c, &mut nz), OK3);
        assert_eq!((nx, nz), (1, 1));
        let mut x = [f64::NAN];
        assert_eq!(fmi3GetContinuousStates(c, x.as_mut_ptr(), 1), OK3);
        assert_eq!(x, [1.0]);
        // x' = -a x + u with a = 2, u = 1.
        let mut dx = [f64::NAN];
        assert_eq!(
            fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), 1),
            OK3
        );
        assert_eq!(dx, [-1.0]);
        assert_eq!(fmi3SetTime(c, 0.5), OK3);
        assert_eq!(fmi3SetContinuousStates(c, [0.25].as_ptr(), 1), OK3);
        assert_eq!(
            fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), 1),
            OK3
        );
        assert_eq!(dx, [0.5]);
        let mut z = [f64::NAN];
        assert_eq!(fmi3GetEventIndicators(c, z.as_mut_ptr(), 1), OK3);
        assert_eq!(z, [-0.25]);
        let mut nominal = [f64::NAN];
        assert_eq!(
            fmi3GetNominalsOfContinuousStates(c, nominal.as_mut_ptr(), 1),
            OK3
        );
        assert_eq!(nominal, [2.0]);
        let (mut enter, mut terminate) = (true, true);
        assert_eq!(
            fmi3CompletedIntegratorStep(c, false, &mut enter, &mut terminate),
            OK3
        );
        assert_eq!((enter, terminate), (false, false));
        assert_eq!(calls("fmi3CompletedIntegratorStep"), 1);
        assert_eq!(
            fmi3CompletedIntegratorStep(c, false, null_mut(), &mut terminate),
            ERROR3
        );
        let mut two = [0.0; 2];
        assert_eq!(fmi3GetContinuousStates(c, two.as_mut_ptr(), 2), ERROR3);
        // The time event at 1: the tick counts, the next one is announced.
        assert_eq!(fmi3SetTime(c, 1.0), OK3);
        assert_eq!(fmi3EnterEventMode(c), OK3);
        assert_eq!(update(c), (OK3, [false, false, false, false, true], 2.0));
        let mut ticks = [f64::NAN];
        assert_eq!(
            fmi3GetFloat64(c, [vr::TICKS].as_ptr(), 1, ticks.as_mut_ptr(), 1),
            OK3
        );
        assert_eq!(ticks, [1.0]);
        assert_eq!(fmi3Terminate(c), OK3);
        fmi3FreeInstance(c);
    }
}

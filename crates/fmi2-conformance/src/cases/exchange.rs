//! Model Exchange: the cases run on every FMU whose description declares it (an FMU that
//! declares none must refuse fmi2ModelExchange at fmi2Instantiate, and that is all it is
//! asked). Sizes come from the description: `<Derivatives>` for the continuous states,
//! `numberOfEventIndicators` for the indicators.

use std::ptr::{null, null_mut};

use fmi_sys::fmi2::*;

use crate::master::{Fmu, OK};
use crate::subject::Subject;

/// An ME instance set up at t = 0, initialised with every start value (now in event mode).
fn initialised_me(s: &Subject, prefix: &str) -> Fmu {
    let f = s.instantiate_me(prefix);
    f.init();
    f
}

/// fmi2Instantiate with fmi2ModelExchange: refused with a message by an FMU that does not
/// declare it; otherwise the instance runs the initial event iteration, enters continuous-time
/// mode, reads states, derivatives, indicators and nominals of the declared sizes, and
/// terminates.
pub fn instantiate_model_exchange(s: &Subject) {
    if !s.model_exchange() {
        let refused = Fmu::try_instantiate_as(
            s.api,
            fmi2Type_fmi2ModelExchange,
            &format!("{}:me", s.id),
            s.guid(),
            &s.resources,
            false,
        );
        let log = refused.err().expect("fmi2ModelExchange must be refused");
        assert!(
            log.iter()
                .any(|m| m.is_error() && m.text.contains("Co-Simulation only")),
            "{log:?}"
        );
        return;
    }
    let (nx, ni) = (s.continuous_states(), s.event_indicators());
    let f = s.instantiate_me("me");
    let (st, nominal) = f.nominals(nx);
    assert_eq!(st, OK, "nominals before initialisation: {}", f.log());
    assert!(
        nominal.iter().all(|x| x.is_finite() && *x > 0.0),
        "{nominal:?}"
    );
    f.init();
    let next = f.event_iteration();
    if let Some(t) = next {
        assert!(t > 0.0, "the next time event {t} is not after the start");
    }
    assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
    for (what, (st, v)) in [
        ("states", f.continuous_states(nx)),
        ("derivatives", f.derivatives(nx)),
        ("indicators", f.event_indicators(ni)),
    ] {
        assert_eq!(st, OK, "{what}: {}", f.log());
        assert!(v.iter().all(|x| x.is_finite()), "{what}: {v:?}");
    }
    f.get_reals(&s.real_outputs());
    let (st, _) = f.completed_integrator_step();
    assert_eq!(st, OK, "{}", f.log());
    {
        let api = s.api;
        // SAFETY: a live instance.
        unsafe { assert_eq!(fmi!(api.fmi2Terminate)(f.c), OK, "{}", f.log()) };
    }
    f.get_reals(&s.real_outputs());
}

/// Each Model Exchange call out of its mode, and each interface's call on an instance of the
/// other, is refused with a message naming the function and the state or interface.
pub fn model_exchange_calls_in_the_wrong_phase(s: &Subject) {
    if !s.model_exchange() {
        return;
    }
    let nx = s.continuous_states();
    let h = s.step_size();
    let f = s.instantiate_me("me-phase");
    f.expect_error(f.derivatives(nx).0, &["fmi2GetDerivatives", "Instantiated"]);
    f.expect_error(f.set_time(0.0), &["fmi2SetTime", "Instantiated"]);
    f.expect_error(
        f.enter_event_mode(),
        &["fmi2EnterEventMode", "Instantiated"],
    );
    f.init();
    f.expect_error(
        f.completed_integrator_step().0,
        &["fmi2CompletedIntegratorStep", "EventMode"],
    );
    f.expect_error(
        f.set_continuous_states(&vec![0.0; nx]),
        &["fmi2SetContinuousStates", "EventMode"],
    );
    // Co-Simulation's own functions are not Model Exchange's.
    f.expect_error(f.step(0.0, h), &["fmi2DoStep", "CoSimulation function"]);
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
    f.expect_error(
        f.new_discrete_states().0,
        &["fmi2NewDiscreteStates", "ContinuousTimeMode"],
    );
    f.expect_error(
        f.enter_continuous_time_mode(),
        &["fmi2EnterContinuousTimeMode", "ContinuousTimeMode"],
    );
    // A parameter changes at events only.
    if let Some(p) = s
        .settable("Real")
        .iter()
        .find(|v| v.causality == "parameter")
    {
        f.expect_error(
            f.set_real(p.value_reference, 0.0),
            &[&p.name, "continuous-time mode"],
        );
    }
    assert_eq!(f.enter_event_mode(), OK, "{}", f.log());
    {
        let api = s.api;
        // SAFETY: a live instance.
        unsafe { assert_eq!(fmi!(api.fmi2Terminate)(f.c), OK, "{}", f.log()) };
    }
    f.expect_error(f.enter_event_mode(), &["fmi2EnterEventMode", "Terminated"]);

    let cs = s.instantiate("cs-me");
    cs.init();
    cs.expect_error(
        cs.derivatives(nx).0,
        &["fmi2GetDerivatives", "ModelExchange function"],
    );
    cs.expect_error(
        cs.nominals(nx).0,
        &[
            "fmi2GetNominalsOfContinuousStates",
            "ModelExchange function",
        ],
    );
}

/// Arrays of another size than the description's are refused, naming the size.
pub fn model_exchange_bad_sizes(s: &Subject) {
    if !s.model_exchange() {
        return;
    }
    let (nx, ni) = (s.continuous_states(), s.event_indicators());
    let f = initialised_me(s, "me-size");
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
    let said = format!("nx = {}", nx + 1);
    f.expect_error(f.derivatives(nx + 1).0, &["fmi2GetDerivatives", &said]);
    f.expect_error(
        f.continuous_states(nx + 1).0,
        &["fmi2GetContinuousStates", &said],
    );
    f.expect_error(
        f.nominals(nx + 1).0,
        &["fmi2GetNominalsOfContinuousStates", &said],
    );
    f.expect_error(
        f.set_continuous_states(&vec![1.0; nx + 1]),
        &["fmi2SetContinuousStates", &said],
    );
    f.expect_error(
        f.event_indicators(ni + 1).0,
        &["fmi2GetEventIndicators", &format!("ni = {}", ni + 1)],
    );
    // Still usable: a refusal changes nothing.
    assert_eq!(f.derivatives(nx).0, OK, "{}", f.log());
}

/// NULL where the FMU must write or read elements, NULL components, and non-finite times and
/// states are refused with a message.
pub fn model_exchange_null_pointers_and_non_finite_values(s: &Subject) {
    if !s.model_exchange() {
        return;
    }
    let api = s.api;
    let (nx, ni) = (s.continuous_states(), s.event_indicators());
    let f = initialised_me(s, "me-null");
    // SAFETY: NULL is what the FMU must refuse; the rest are valid.
    unsafe {
        f.expect_error(
            fmi!(api.fmi2NewDiscreteStates)(f.c, null_mut()),
            &["fmi2NewDiscreteStates", "NULL"],
        );
        f.event_iteration();
        assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
        let mut flag = 0;
        f.expect_error(
            fmi!(api.fmi2CompletedIntegratorStep)(f.c, 1, null_mut(), &mut flag),
            &["fmi2CompletedIntegratorStep", "enterEventMode is NULL"],
        );
        f.expect_error(
            fmi!(api.fmi2CompletedIntegratorStep)(f.c, 1, &mut flag, null_mut()),
            &["terminateSimulation is NULL"],
        );
        if nx > 0 {
            f.expect_error(
                fmi!(api.fmi2GetDerivatives)(f.c, null_mut(), nx),
                &["fmi2GetDerivatives", "NULL"],
            );
            f.expect_error(
                fmi!(api.fmi2SetContinuousStates)(f.c, null(), nx),
                &["fmi2SetContinuousStates", "NULL"],
            );
            f.expect_error(
                fmi!(api.fmi2GetContinuousStates)(f.c, null_mut(), nx),
                &["fmi2GetContinuousStates", "NULL"],
            );
            f.expect_error(
                fmi!(api.fmi2GetNominalsOfContinuousStates)(f.c, null_mut(), nx),
                &["fmi2GetNominalsOfContinuousStates", "NULL"],
            );
            let mut x = vec![1.0; nx];
            x[nx - 1] = f64::NAN;
            f.expect_error(
                f.set_continuous_states(&x),
                &["fmi2SetContinuousStates", "not finite"],
            );
        }
        if ni > 0 {
            f.expect_error(
                fmi!(api.fmi2GetEventIndicators)(f.c, null_mut(), ni),
                &["fmi2GetEventIndicators", "NULL"],
            );
        }
        for t in [f64::NAN, f64::INFINITY] {
            f.expect_error(f.set_time(t), &["fmi2SetTime", "not finite"]);
        }
        let c = null_mut();
        let mut x = 0.0;
        let mut info = std::mem::zeroed::<fmi2EventInfo>();
        for (name, st) in [
            ("fmi2EnterEventMode", fmi!(api.fmi2EnterEventMode)(c)),
            (
                "fmi2NewDiscreteStates",
                fmi!(api.fmi2NewDiscreteStates)(c, &mut info),
            ),
            (
                "fmi2EnterContinuousTimeMode",
                fmi!(api.fmi2EnterContinuousTimeMode)(c),
            ),
            (
                "fmi2CompletedIntegratorStep",
                fmi!(api.fmi2CompletedIntegratorStep)(c, 1, &mut flag, &mut flag),
            ),
            ("fmi2SetTime", fmi!(api.fmi2SetTime)(c, 0.0)),
            (
                "fmi2SetContinuousStates",
                fmi!(api.fmi2SetContinuousStates)(c, &x, 1),
            ),
            (
                "fmi2GetDerivatives",
                fmi!(api.fmi2GetDerivatives)(c, &mut x, 1),
            ),
            (
                "fmi2GetEventIndicators",
                fmi!(api.fmi2GetEventIndicators)(c, &mut x, 1),
            ),
            (
                "fmi2GetContinuousStates",
                fmi!(api.fmi2GetContinuousStates)(c, &mut x, 1),
            ),
            (
                "fmi2GetNominalsOfContinuousStates",
                fmi!(api.fmi2GetNominalsOfContinuousStates)(c, &mut x, 1),
            ),
        ] {
            assert_eq!(st, fmi2Status_fmi2Error, "{name}(NULL component)");
        }
    }
    // The instance is still fine.
    assert_eq!(f.derivatives(nx).0, OK, "{}", f.log());
}

/// A state taken from a Model Exchange instance in continuous-time mode restores there, and
/// is refused by a Co-Simulation instance.
pub fn model_exchange_states(s: &Subject) {
    if !s.model_exchange() {
        return;
    }
    let f = initialised_me(s, "me-state");
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
    let st = f.get_state();
    let bytes = f.serialize(st);
    assert_eq!(f.set_state(st), OK, "{}", f.log());
    f.free_state(st);
    let cs = s.instantiate("cs-state");
    let (status, from_bytes) = cs.deserialize(&bytes);
    assert_eq!(status, OK, "{}", cs.log());
    cs.expect_error(
        cs.set_state(from_bytes),
        &["ContinuousTimeMode", "CoSimulation"],
    );
    cs.free_state(from_bytes);
}

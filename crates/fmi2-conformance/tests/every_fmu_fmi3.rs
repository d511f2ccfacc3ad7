//! The conformance suite with FMI 3.0's calls, on every FMU's FMI 3.0 archive: each case runs
//! on every FMU `fmu_discovery` finds (packed once, loaded from `target/fmu/fmi3/<id>.fmu`),
//! reading what it checks from the archive's own description. A failure names the FMU and the
//! case; every FMU is tried before the test fails.

use std::panic::{catch_unwind, AssertUnwindSafe};

use fmi2_conformance::fmi3::{every_fmu3, Subject3, ERROR3, OK3};
use fmi2_description::Variable;

fn on_every_fmu(what: &str, check: impl Fn(&Subject3)) {
    let fmus = every_fmu3();
    assert!(fmus.len() >= 3, "discovered {}", fmus.len());
    let failures: Vec<String> = fmus
        .iter()
        .filter_map(|s| {
            catch_unwind(AssertUnwindSafe(|| check(s))).err().map(|p| {
                let text = p
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| p.downcast_ref::<&str>().map(|s| (*s).to_owned()))
                    .unwrap_or_default();
                format!("{}: {what}: {text}", s.id)
            })
        })
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The settable variables (parameters and inputs) of FMI 3.0 type `ty`, arrays excluded.
fn settable<'a>(s: &'a Subject3, ty: &str) -> Vec<&'a Variable> {
    s.md.variables
        .iter()
        .filter(|v| v.type_name == ty && v.dimensions.is_empty())
        .filter(|v| v.causality == "parameter" || v.causality == "input")
        .collect()
}

#[test]
fn instantiation_checks_the_token_and_refuses_event_mode() {
    on_every_fmu("instantiation", |s| {
        let bad = s.co_simulation("{00000000-0000-0000-0000-000000000000}", false);
        assert!(bad.c.is_null());
        assert!(bad
            .take_log()
            .iter()
            .any(|m| m.contains("instantiationToken")));
        let event = s.co_simulation(&s.md.guid, true);
        assert!(event.c.is_null());
        assert!(event
            .take_log()
            .iter()
            .any(|m| m.contains("eventModeUsed = true")));
        assert!(!s.co_simulation(&s.md.guid, false).c.is_null());
    });
}

#[test]
fn calls_in_the_wrong_phase_and_unknown_references_are_refused() {
    on_every_fmu("phases", |s| {
        let f = s.co_simulation(&s.md.guid, false);
        f.expect_error(f.step(0.0, 1e-3).0, &["fmi3DoStep", "not allowed in state"]);
        f.expect_error(
            f.exit_init(),
            &["fmi3ExitInitializationMode", "not allowed"],
        );
        assert_eq!(f.enter_init(None), OK3);
        f.expect_error(
            f.get(&[u32::MAX - 7], 1).0,
            &["fmi3GetFloat64", "unknown value reference"],
        );
        // The independent variable is read, never set.
        let time = s.vr("time");
        assert_eq!(f.get(&[time], 1), (OK3, vec![0.0]));
        f.expect_error(f.set(time, 1.0), &["time", "independent variable"]);
    });
}

#[test]
fn int32_out_of_range_and_non_finite_float64_are_refused_naming_the_variable() {
    on_every_fmu("values", |s| {
        let f = s.co_simulation(&s.md.guid, false);
        let mut checked = 0;
        for v in settable(s, "Int32") {
            if let Some(max) = v.max.as_deref().and_then(|m| m.parse::<i32>().ok()) {
                let vr = v.value_reference.to_string();
                let x = (max + 1).to_string();
                f.expect_error(
                    f.set_int(v.value_reference, max + 1),
                    &[&v.name, &vr, &x, "range"],
                );
                checked += 1;
            }
        }
        for v in settable(s, "Float64") {
            f.expect_error(
                f.set(v.value_reference, f64::NAN),
                &[&v.name, "NaN", "finite"],
            );
            checked += 1;
        }
        assert!(checked > 0, "nothing to check");
        // A type the FMUs have none of names the variable's own type (a getter: after
        // fmi3EnterInitializationMode, the glue's phase table).
        assert_eq!(f.enter_init(None), OK3);
        let v = settable(s, "Float64")[0];
        let mut x = [0f32];
        // SAFETY: one value reference and one value.
        let status = unsafe {
            s.lib
                .fmi3GetFloat32(f.c, &v.value_reference, 1, x.as_mut_ptr(), 1)
        };
        f.expect_error(status, &[&v.name, "is a Float64, not a Float32"]);
    });
}

#[test]
fn arrays_are_one_value_reference_of_all_their_elements() {
    on_every_fmu("arrays", |s| {
        let f = s.co_simulation(&s.md.guid, false);
        assert_eq!(f.enter_init(None), OK3);
        assert_eq!(f.exit_init(), OK3);
        for v in s.md.variables.iter().filter(|v| !v.dimensions.is_empty()) {
            let n: usize = v.dimensions[0].parse().unwrap();
            let (status, values) = f.get(&[v.value_reference], n);
            assert_eq!(status, OK3, "{}: {:?}", v.name, f.take_log());
            assert!(
                values.iter().all(|x| x.is_finite()),
                "{}: {values:?}",
                v.name
            );
            f.expect_error(f.get(&[v.value_reference], n + 1).0, &["nValues"]);
            f.expect_error(
                f.get(&[v.value_reference + 1], 1).0,
                &["no variable of the FMI 3.0 description", &v.name],
            );
        }
    });
}

#[test]
fn do_step_is_truthful_and_states_round_trip_bit_for_bit() {
    on_every_fmu("steps and states", |s| {
        let de = s.md.default_experiment.clone().unwrap_or_default();
        let h: f64 = de.step_size.as_deref().unwrap_or("0.001").parse().unwrap();
        let f = s.co_simulation(&s.md.guid, false);
        assert_eq!(f.enter_init(Some(100.0 * h)), OK3);
        assert_eq!(f.exit_init(), OK3);
        let outputs: Vec<u32> =
            s.md.variables
                .iter()
                .filter(|v| v.causality == "output")
                .map(|v| v.value_reference)
                .collect();
        for k in 0..10 {
            let t = f64::from(k) * h;
            let (status, flags, last) = f.step(t, h);
            assert_eq!((status, flags), (OK3, [false; 3]), "{:?}", f.take_log());
            assert_eq!(last, t + h);
        }
        let bytes = f.serialized_state();
        let run = |from: u32| {
            for k in from..from + 5 {
                let t = f64::from(k) * h;
                assert_eq!(f.step(t, h).0, OK3, "{:?}", f.take_log());
            }
            f.get(&outputs, outputs.len()).1
        };
        let first = run(10);
        assert_eq!(f.restore(&bytes), OK3, "{:?}", f.take_log());
        let again = run(10);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&again), bits(&first));
        // Beyond the stop time: refused, and the last successful time says where it stopped.
        let t = 15.0 * h;
        let (status, _, last) = f.step(t, 1000.0 * h);
        f.expect_error(status, &["fmi3DoStep", "stopTime"]);
        assert_eq!(last, t);
        // Damaged bytes are refused with the reason.
        let mut bad = bytes.clone();
        bad[0] ^= 0xff;
        f.expect_error(f.restore(&bad), &["fmi3DeserializeFMUState", "magic"]);
    });
}

#[test]
fn model_exchange_where_declared_and_refused_elsewhere() {
    on_every_fmu("model exchange", |s| {
        let me = s.model_exchange();
        if !s.md.has_model_exchange {
            assert!(me.c.is_null());
            assert!(me
                .take_log()
                .iter()
                .any(|m| m.contains("Co-Simulation only")));
            return;
        }
        assert!(!me.c.is_null(), "{:?}", me.take_log());
        assert_eq!(me.enter_init(None), OK3);
        assert_eq!(me.exit_init(), OK3);
        let (mut n, mut need, mut term, mut nom, mut val, mut def, mut next) =
            (0usize, true, true, true, true, false, f64::NAN);
        // SAFETY: valid out-arguments.
        unsafe {
            assert_eq!(s.lib.fmi3GetNumberOfContinuousStates(me.c, &mut n), OK3);
            assert_eq!(n, s.md.derivatives.len());
            let status = s.lib.fmi3UpdateDiscreteStates(
                me.c, &mut need, &mut term, &mut nom, &mut val, &mut def, &mut next,
            );
            assert_eq!(status, OK3, "{:?}", me.take_log());
            assert!(!term);
            if def {
                assert!(next.is_finite() && next >= 0.0, "next event {next}");
            }
            assert_eq!(s.lib.fmi3EnterContinuousTimeMode(me.c), OK3);
            let mut dx = vec![f64::NAN; n];
            assert_eq!(
                s.lib
                    .fmi3GetContinuousStateDerivatives(me.c, dx.as_mut_ptr(), n),
                OK3
            );
            assert!(dx.iter().all(|x| x.is_finite()));
            let mut x = vec![0.0; n + 1];
            me.expect_error(
                s.lib.fmi3GetContinuousStates(me.c, x.as_mut_ptr(), n + 1),
                &["fmi3GetContinuousStates", "continuous states"],
            );
            // A Co-Simulation call on a Model Exchange instance.
            assert_eq!(me.step(0.0, 1e-3).0, ERROR3);
        }
    });
}

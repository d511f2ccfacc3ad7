//! fmi3GetDirectionalDerivative on every FMU's FMI 3.0 archive, what it checks read from the
//! archive's own description: a Co-Simulation instance refuses; a `<ModelExchange>` that does
//! not declare `providesDirectionalDerivatives="true"` refuses, saying so; one that does gives
//! the whole Jacobian of the state derivatives and outputs over the states and inputs, equal bit
//! for bit to the FMI 2.0 archive's fmi2GetDirectionalDerivative at the same states (the
//! independent truth: the FMI 2.0 suite checks that one against central differences), and
//! refuses a seed of the wrong size, `time` as a known, and every adjoint derivative.

use fmi2_conformance::fmi3::{every_fmu3, Instance3, Subject3, OK3};
use fmi2_conformance::{every_fmu, OK};
use fmi_sys::fmi3::fmi3Status;

/// Whether the FMI 3.0 description's `<ModelExchange>` declares directional derivatives.
fn declared(s: &Subject3) -> bool {
    s.md.me_flags
        .iter()
        .any(|(k, v)| k == "providesDirectionalDerivatives" && v == "true")
}

/// fmi3GetDirectionalDerivative with the sizes given (`n_sensitivity` values out).
fn directional(
    f: &Instance3,
    unknowns: &[u32],
    knowns: &[u32],
    seed: &[f64],
    n_sensitivity: usize,
) -> (fmi3Status, Vec<f64>) {
    let mut out = vec![f64::NAN; n_sensitivity];
    // SAFETY: arrays of the lengths passed.
    let status = unsafe {
        f.s.lib.fmi3GetDirectionalDerivative(
            f.c,
            unknowns.as_ptr(),
            unknowns.len(),
            knowns.as_ptr(),
            knowns.len(),
            seed.as_ptr(),
            seed.len(),
            out.as_mut_ptr(),
            n_sensitivity,
        )
    };
    (status, out)
}

/// A Model Exchange instance in Continuous-Time Mode at the states `x` (or the initial ones).
fn continuous_time<'a>(s: &'a Subject3, x: Option<&[f64]>) -> Instance3<'a> {
    let me = s.model_exchange();
    assert!(!me.c.is_null(), "{:?}", me.take_log());
    assert_eq!(me.enter_init(None), OK3, "{:?}", me.take_log());
    assert_eq!(me.exit_init(), OK3, "{:?}", me.take_log());
    let (mut need, mut term, mut nom, mut val, mut def, mut next) =
        (true, false, false, false, false, 0.0);
    // SAFETY: valid out-arguments and arrays of the lengths passed.
    unsafe {
        for _ in 0..100 {
            let st = s.lib.fmi3UpdateDiscreteStates(
                me.c, &mut need, &mut term, &mut nom, &mut val, &mut def, &mut next,
            );
            assert_eq!(st, OK3, "{:?}", me.take_log());
            if !need {
                break;
            }
        }
        assert_eq!(s.lib.fmi3EnterContinuousTimeMode(me.c), OK3);
        if let Some(x) = x {
            let st = s.lib.fmi3SetContinuousStates(me.c, x.as_ptr(), x.len());
            assert_eq!(st, OK3, "{:?}", me.take_log());
        }
    }
    me
}

#[test]
fn directional_derivatives_where_declared_equal_to_fmi2_bit_for_bit() {
    let fmus = every_fmu3();
    assert!(fmus.len() >= 3, "discovered {}", fmus.len());
    let mut compared = 0;
    for s in fmus {
        let any =
            s.md.variables
                .iter()
                .find(|v| v.type_name == "Float64" && v.causality != "independent")
                .expect("a Float64 variable")
                .value_reference;
        let cs = s.co_simulation(&s.md.guid, false);
        assert_eq!(cs.enter_init(None), OK3, "{}", s.id);
        assert_eq!(cs.exit_init(), OK3, "{}", s.id);
        cs.expect_error(
            directional(&cs, &[any], &[any], &[1.0], 1).0,
            &[
                "fmi3GetDirectionalDerivative",
                "not provided in Co-Simulation",
                "providesDirectionalDerivatives",
            ],
        );
        if !s.md.has_model_exchange {
            continue;
        }
        if !declared(s) {
            let me = continuous_time(s, None);
            me.expect_error(
                directional(&me, &[any], &[any], &[1.0], 1).0,
                &[
                    "fmi3GetDirectionalDerivative",
                    "does not provide directional derivatives",
                    "providesDirectionalDerivatives=\"false\"",
                ],
            );
            continue;
        }
        // The Jacobian's rows and columns, from the FMI 3.0 description: the state
        // derivatives (their `derivative` naming the state) and outputs; the states and inputs.
        let scalar = |causality: &str| -> Vec<u32> {
            s.md.variables
                .iter()
                .filter(|v| v.type_name == "Float64" && v.dimensions.is_empty())
                .filter(|v| v.causality == causality)
                .map(|v| v.value_reference)
                .collect()
        };
        let derivatives: Vec<u32> =
            s.md.derivatives
                .iter()
                .map(|r| r.parse().unwrap())
                .collect();
        let states: Vec<u32> = derivatives
            .iter()
            .map(|d| {
                let v = s.md.variables.iter().find(|v| v.value_reference == *d);
                v.and_then(|v| v.derivative.as_deref())
                    .expect("a derivative names its state")
                    .parse()
                    .unwrap()
            })
            .collect();
        let unknowns: Vec<u32> = derivatives
            .iter()
            .copied()
            .chain(scalar("output"))
            .collect();
        let knowns: Vec<u32> = states.iter().copied().chain(scalar("input")).collect();
        let nx = states.len();
        // States away from rest (each a small, distinct value), the same in both versions.
        let x: Vec<f64> = (0..nx).map(|k| 1e-4 * (k as f64 + 1.0)).collect();
        let me = continuous_time(s, Some(&x));
        let fmi2 = every_fmu()
            .iter()
            .find(|t| t.id == s.id)
            .expect("FMI 2.0 archive");
        let f = fmi2.instantiate_me("dd-fmi3");
        f.init();
        f.event_iteration();
        assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
        assert_eq!(f.set_continuous_states(&x), OK, "{}", f.log());
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        let mut seeds: Vec<Vec<f64>> = (0..knowns.len())
            .map(|j| {
                (0..knowns.len())
                    .map(|i| f64::from(u8::from(i == j)))
                    .collect()
            })
            .collect();
        seeds.push((0..knowns.len()).map(|j| 1.0 / (j as f64 + 1.0)).collect());
        let mut nonzero = 0;
        for seed in &seeds {
            let (st3, j3) = directional(&me, &unknowns, &knowns, seed, unknowns.len());
            assert_eq!(st3, OK3, "{}: {:?}", s.id, me.take_log());
            let (st2, j2) = f.directional_derivative(&unknowns, &knowns, seed);
            assert_eq!(st2, OK, "{}: {}", s.id, f.log());
            assert_eq!(bits(&j3), bits(&j2), "{}: seed {seed:?}", s.id);
            nonzero += j3.iter().filter(|x| **x != 0.0).count();
        }
        assert!(nonzero > unknowns.len(), "{}: a Jacobian of zeros", s.id);
        // The sizes FMI 3.0 adds, time and the adjoint are refused, naming what is wrong.
        let (k, u) = (knowns[0], unknowns[0]);
        me.expect_error(
            directional(&me, &[u], &[k], &[1.0, 2.0], 1).0,
            &["fmi3GetDirectionalDerivative", "nSeed = 2", "1 values"],
        );
        me.expect_error(
            directional(&me, &[u], &[k], &[1.0], 2).0,
            &["fmi3GetDirectionalDerivative", "nSensitivity = 2"],
        );
        let time = s.vr("time");
        me.expect_error(
            directional(&me, &[u], &[time], &[1.0], 1).0,
            &[
                "fmi3GetDirectionalDerivative",
                &format!("knowns[0] = {time}"),
                "time",
            ],
        );
        let mut out = [f64::NAN];
        // SAFETY: arrays of the lengths passed.
        let adjoint = unsafe {
            s.lib.fmi3GetAdjointDerivative(
                me.c,
                [u].as_ptr(),
                1,
                [k].as_ptr(),
                1,
                [1.0].as_ptr(),
                1,
                out.as_mut_ptr(),
                1,
            )
        };
        me.expect_error(adjoint, &["fmi3GetAdjointDerivative", "adjoint"]);
        compared += 1;
    }
    assert!(
        compared >= 1,
        "no FMI 3.0 archive declares directional derivatives"
    );
}

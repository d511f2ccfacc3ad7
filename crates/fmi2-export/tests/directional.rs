//! fmi2GetDirectionalDerivative without the plant: a two-state oscillator with a cubic
//! damper, exported by `export_fmi2!` in this test binary and driven through its C functions,
//!
//!   p' = v,   v' = −k p − c v³ + u,   y = p² + 2u,
//!
//! states p and v (locals), input u, output y. Its Jacobian is checked against central
//! differences of fmi2GetDerivatives and fmi2GetReal through the same interface, and every
//! refusal the glue and the model make is checked to name the function and the value
//! reference: unknown and non-Real references, knowns and unknowns in no Jacobian role,
//! non-finite seeds and results, NULL arrays, the modes and the interface the glue refuses.

use std::ptr::{null, null_mut};

use fmi2_conformance::{in_process_functions, Fmu, Functions, OK};
use fmi2_export::fmi_sys::fmi2::*;
use fmi2_export::{
    export_fmi2, refuse, Causality, Context, Description, Field, Fields, Model, Outcome, Snapshot,
    Start, Type, Variability, Variable,
};
use serde::{Deserialize, Serialize};

const GUID: &str = "{00000000-0000-0000-0000-0000000000dd}";

mod vr {
    pub const U: u32 = 1;
    pub const P: u32 = 2;
    pub const V: u32 = 3;
    pub const DER_V: u32 = 4;
    pub const Y: u32 = 5;
    pub const K: u32 = 6;
    pub const COUNT: u32 = 7;
}

const C: f64 = 0.8;

const fn var(name: &'static str, vr: u32, causality: Causality, v: Variability) -> Variable {
    Variable {
        name,
        vr,
        ty: Type::Real,
        causality,
        variability: v,
        start: match causality {
            Causality::Input | Causality::Parameter => Start::Real(1.0),
            _ => Start::None,
        },
        min: None,
        max: None,
    }
}

const VARIABLES: &[Variable] = &[
    var("u", vr::U, Causality::Input, Variability::Continuous),
    var("p", vr::P, Causality::Local, Variability::Continuous),
    var("v", vr::V, Causality::Local, Variability::Continuous),
    var(
        "der(v)",
        vr::DER_V,
        Causality::Local,
        Variability::Continuous,
    ),
    var("y", vr::Y, Causality::Output, Variability::Continuous),
    var("k", vr::K, Causality::Parameter, Variability::Tunable),
    Variable {
        ty: Type::Integer,
        start: Start::Integer(1),
        ..var("count", vr::COUNT, Causality::Parameter, Variability::Fixed)
    },
];

/// Parameters as set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Params {
    k: f64,
    count: i32,
}

/// The whole model, also its FMU state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct Oscillator {
    params: Params,
    u: f64,
    p: f64,
    v: f64,
}

impl Default for Oscillator {
    fn default() -> Self {
        Oscillator {
            params: Params { k: 1.0, count: 1 },
            u: 1.0,
            p: 0.0,
            v: 0.0,
        }
    }
}

type OscField = Field<Params, f64, f64, Oscillator>;

const FIELDS: &[(u32, OscField)] = &[
    (
        vr::U,
        Field::Input {
            value: |u| u,
            rate: None,
        },
    ),
    (vr::P, Field::Calculated(|m, _| Ok(m.p))),
    (vr::V, Field::Calculated(|m, _| Ok(m.v))),
    (vr::DER_V, Field::Calculated(|m, _| Ok(m.accel()))),
    (vr::Y, Field::Output(|y| *y)),
    (vr::K, Field::Real(|p| &mut p.k)),
    (vr::COUNT, Field::Integer(|p| &mut p.count)),
];

impl Oscillator {
    fn accel(&self) -> f64 {
        -self.params.k * self.p - C * self.v.powi(3) + self.u
    }

    /// The Jacobian row of `unknown` over (p, v, u), or the refusal naming it.
    fn row(&self, unknown: u32) -> Outcome<[f64; 3]> {
        match unknown {
            vr::V => Ok([0.0, 1.0, 0.0]),
            vr::DER_V => Ok([-self.params.k, -3.0 * C * self.v * self.v, 1.0]),
            vr::Y => Ok([2.0 * self.p, 0.0, 2.0]),
            other => refuse(format!(
                "vr {other} is neither a state derivative nor an output"
            )),
        }
    }
}

impl Model for Oscillator {
    const DESCRIPTION: Description = Description {
        guid: GUID,
        model_identifier: "Oscillator",
        variables: VARIABLES,
        log_categories: &["logStatusError"],
        model_exchange: true,
        continuous_states: 2,
        event_indicators: 0,
        fmi3_time: 9999,
        fmi3_arrays: &[],
    };
    const STATE_MAGIC: [u8; 8] = *b"OSCILLAT";
    const STATE_FORMAT_VERSION: u32 = 1;
    const FIELDS: Fields<Self> = FIELDS;
    type Parameters = Params;
    type Inputs = f64;
    type Outputs = f64;
    type Snapshot = Oscillator;

    fn parameters(&mut self) -> &mut Params {
        &mut self.params
    }

    fn inputs(&mut self) -> &mut f64 {
        &mut self.u
    }

    fn outputs(&mut self, _: &Context) -> Outcome<f64> {
        Ok(self.p * self.p + 2.0 * self.u)
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _t: f64, _h: f64) -> Outcome {
        Ok(())
    }

    fn snapshot(&self, _: &Context) -> Oscillator {
        self.clone()
    }

    fn restore(&mut self, _: &Context, s: &Snapshot<Oscillator>) -> Outcome {
        *self = s.model.clone();
        Ok(())
    }

    fn continuous_states(&mut self, _: &Context, x: &mut [f64]) -> Outcome {
        x.copy_from_slice(&[self.p, self.v]);
        Ok(())
    }

    fn set_continuous_states(&mut self, _: &Context, x: &[f64]) -> Outcome {
        (self.p, self.v) = (x[0], x[1]);
        Ok(())
    }

    fn derivatives(&mut self, _: &Context, dx: &mut [f64]) -> Outcome {
        dx.copy_from_slice(&[self.v, self.accel()]);
        Ok(())
    }

    fn directional_derivative(
        &mut self,
        _: &Context,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome {
        let mut columns = Vec::with_capacity(knowns.len());
        for &k in knowns {
            columns.push(match k {
                vr::P => 0,
                vr::V => 1,
                vr::U => 2,
                other => {
                    return refuse(format!(
                        "vKnown_ref: vr {other} is neither a state nor an input"
                    ))
                }
            });
        }
        for (slot, &unknown) in out.iter_mut().zip(unknowns) {
            let row = self.row(unknown)?;
            *slot = columns.iter().zip(seed).map(|(&j, s)| row[j] * s).sum();
        }
        Ok(())
    }
}

export_fmi2!(Oscillator);

static FUNCTIONS: Functions = in_process_functions!();

/// A Model Exchange instance in continuous-time mode at p, v with input u.
fn running(prefix: &str, (p, v, u): (f64, f64, f64)) -> Fmu {
    let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, prefix);
    f.init();
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
    assert_eq!(f.set_continuous_states(&[p, v]), OK, "{}", f.log());
    assert_eq!(f.set_real(vr::U, u), OK, "{}", f.log());
    f
}

/// [der(p), der(v), y] at the instance's states and input now.
fn unknowns_now(f: &Fmu) -> [f64; 3] {
    let (s, dx) = f.derivatives(2);
    assert_eq!(s, OK, "{}", f.log());
    [dx[0], dx[1], f.get_real(vr::Y)]
}

#[test]
fn each_column_meets_central_differences_and_a_seed_combines_them() {
    let x = (0.3, -0.7, 0.4);
    let f = running("fd", x);
    let unknowns = [vr::V, vr::DER_V, vr::Y];
    let knowns = [vr::P, vr::V, vr::U];
    // The functions are at most cubic: a central difference errs by h²·|f'''|/6 = 0.8 h² on
    // v' w.r.t. v, 8e-9 at h = 1e-4, and by rounding ~1e-16/h elsewhere.
    let h = 1e-4;
    let mut columns = Vec::new();
    for (j, &known) in knowns.iter().enumerate() {
        let (st, col) = f.directional_derivative(&unknowns, &[known], &[1.0]);
        assert_eq!(st, OK, "{}", f.log());
        let at = |d: f64| {
            let mut y = [x.0, x.1, x.2];
            y[j] += d;
            assert_eq!(f.set_continuous_states(&y[..2]), OK);
            assert_eq!(f.set_real(vr::U, y[2]), OK);
            unknowns_now(&f)
        };
        let (up, down) = (at(h), at(-h));
        for i in 0..3 {
            let fd = (up[i] - down[i]) / (2.0 * h);
            assert!(
                (col[i] - fd).abs() < 1e-7,
                "∂{}/∂{}: {} against {fd}",
                unknowns[i],
                known,
                col[i]
            );
        }
        assert_eq!(f.set_continuous_states(&[x.0, x.1]), OK);
        assert_eq!(f.set_real(vr::U, x.2), OK);
        columns.push(col);
    }
    // J·s is linear in the seed, and a known listed twice adds its seeds.
    let seed = [0.5, -2.0, 3.0];
    let (st, combined) = f.directional_derivative(&unknowns, &knowns, &seed);
    assert_eq!(st, OK, "{}", f.log());
    let (st, twice) = f.directional_derivative(
        &unknowns,
        &[vr::P, vr::P, vr::V, vr::U],
        &[0.25, 0.25, -2.0, 3.0],
    );
    assert_eq!(st, OK, "{}", f.log());
    for i in 0..3 {
        let expected: f64 = (0..3).map(|j| columns[j][i] * seed[j]).sum();
        assert!((combined[i] - expected).abs() < 1e-12, "{combined:?}");
        assert!((twice[i] - expected).abs() < 1e-12, "{twice:?}");
    }
    // No unknowns: nothing to compute, and fmi2OK.
    assert_eq!(f.directional_derivative(&[], &knowns, &seed).0, OK);
}

#[test]
fn bad_references_seeds_and_results_are_refused_naming_them() {
    let f = running("refs", (0.3, -0.7, 0.4));
    let name = "fmi2GetDirectionalDerivative";
    f.expect_error(
        f.directional_derivative(&[vr::Y, 99], &[vr::U], &[1.0]).0,
        &[name, "vUnknown_ref[1] = 99", "unknown value reference 99"],
    );
    f.expect_error(
        f.directional_derivative(&[vr::Y], &[vr::COUNT], &[1.0]).0,
        &[name, "vKnown_ref[0] = 7", "count (vr 7)", "Integer"],
    );
    // Real variables in no Jacobian role: the model names them.
    f.expect_error(
        f.directional_derivative(&[vr::Y], &[vr::K], &[1.0]).0,
        &[name, "vr 6", "neither a state nor an input"],
    );
    f.expect_error(
        f.directional_derivative(&[vr::P], &[vr::U], &[1.0]).0,
        &[name, "vr 2", "neither a state derivative nor an output"],
    );
    f.expect_error(
        f.directional_derivative(&[vr::Y], &[vr::P, vr::U], &[1.0, f64::NAN])
            .0,
        &[name, "dvKnown[1] = NaN", "u (vr 1)"],
    );
    // ∂y/∂u = 2: a finite seed whose image overflows is not handed out.
    f.expect_error(
        f.directional_derivative(&[vr::Y], &[vr::U], &[f64::MAX]).0,
        &[name, "dvUnknown[0] = inf", "y (vr 5)"],
    );
    let (mut out, unknown, known, seed) = (0.0, vr::Y, vr::U, 1.0);
    // SAFETY: NULL where the FMU must refuse it; the rest valid one-element arrays.
    unsafe {
        f.expect_error(
            fmi2GetDirectionalDerivative(f.c, null(), 1, &known, 1, &seed, &mut out),
            &[name, "vUnknown_ref[] is NULL"],
        );
        f.expect_error(
            fmi2GetDirectionalDerivative(f.c, &unknown, 1, &known, 1, null(), &mut out),
            &[name, "dvKnown[] is NULL"],
        );
        f.expect_error(
            fmi2GetDirectionalDerivative(f.c, &unknown, 1, &known, 1, &seed, null_mut()),
            &[name, "dvUnknown[] is NULL"],
        );
        // A NULL component's message goes to whichever live instance logs strays.
        assert_eq!(
            fmi2GetDirectionalDerivative(null_mut(), &unknown, 1, &known, 1, &seed, &mut out),
            fmi2Status_fmi2Error
        );
        f.clear();
    }
    // The instance is unchanged by the refusals.
    let (st, col) = f.directional_derivative(&[vr::Y], &[vr::U], &[1.0]);
    assert_eq!((st, col), (OK, vec![2.0]), "{}", f.log());
}

#[test]
fn only_model_exchange_at_events_and_in_continuous_time_gives_derivatives() {
    let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, "modes");
    let call = |f: &Fmu| f.directional_derivative(&[vr::Y], &[vr::U], &[1.0]).0;
    let name = "fmi2GetDirectionalDerivative";
    f.expect_error(call(&f), &[name, "Instantiated"]);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
    }
    f.expect_error(call(&f), &[name, "InitializationMode", "EventMode"]);
    // SAFETY: as above.
    unsafe { assert_eq!(fmi2ExitInitializationMode(f.c), OK) };
    assert_eq!(call(&f), OK, "event mode: {}", f.log());
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK);
    assert_eq!(call(&f), OK, "continuous-time mode: {}", f.log());
    // SAFETY: as above.
    unsafe { assert_eq!(fmi2Terminate(f.c), OK) };
    f.expect_error(call(&f), &[name, "Terminated"]);

    let cs = Fmu::instantiate(&FUNCTIONS, GUID, "modes-cs");
    cs.init();
    cs.expect_error(call(&cs), &[name, "not provided in Co-Simulation"]);
}

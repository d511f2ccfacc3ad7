//! fmi2GetDirectionalDerivative on every FMU: each interface element of the description
//! declares what the FMU does. `<CoSimulation>` never declares it (the glue gives directional
//! derivatives to Model Exchange instances only), and a Co-Simulation instance refuses; a
//! `<ModelExchange>` that does not declare it refuses, saying so; one that does gives
//! derivatives and outputs over the inputs (the B and D Jacobians) that agree with central
//! differences of fmi2GetDerivatives and fmi2GetReal, and refuses a value reference it lacks.

use crate::master::OK;
use crate::subject::Subject;

/// Whether `flags` set `name` to true (FMI 2.0's default is false).
fn declared(flags: &[(String, String)], name: &str) -> bool {
    flags.iter().any(|(k, v)| k == name && v == "true")
}

const FLAG: &str = "providesDirectionalDerivative";
const NAME: &str = "fmi2GetDirectionalDerivative";

/// The case (module docs).
pub fn directional_derivatives(s: &Subject) {
    assert!(
        !declared(&s.description.cs_flags, FLAG),
        "{}: <CoSimulation> declares {FLAG}=\"true\", which the glue never provides",
        s.id
    );
    let any = s
        .description
        .variables
        .iter()
        .find(|v| v.type_name == "Real")
        .expect("a Real variable")
        .value_reference;
    let cs = s.initialized("dd-cs");
    cs.expect_error(
        cs.directional_derivative(&[any], &[any], &[1.0]).0,
        &[NAME, "not provided in Co-Simulation"],
    );
    if !s.model_exchange() {
        return;
    }
    let nx = s.continuous_states();
    let f = s.instantiate_me("dd-me");
    f.init();
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
    if !declared(&s.description.me_flags, FLAG) {
        f.expect_error(
            f.directional_derivative(&[any], &[any], &[1.0]).0,
            &[NAME, "does not provide directional derivatives"],
        );
        return;
    }
    let derivative = |index: &String| {
        let i: usize = index.parse().expect("a <Derivatives> index");
        s.description.variables[i - 1].value_reference
    };
    let outputs = s.real_outputs();
    let mut unknowns: Vec<u32> = s.description.derivatives.iter().map(derivative).collect();
    unknowns.extend(&outputs);
    let now = || {
        let (st, mut y) = f.derivatives(nx);
        assert_eq!(st, OK, "{}", f.log());
        y.extend(f.get_reals(&outputs));
        y
    };
    for input in s.real_inputs() {
        let r = input.value_reference;
        let (st, column) = f.directional_derivative(&unknowns, &[r], &[1.0]);
        assert_eq!(st, OK, "{}: over {}: {}", s.id, input.name, f.log());
        let u: f64 = input
            .start
            .as_deref()
            .map_or(0.0, |x| x.parse().unwrap_or(0.0));
        let h = 1e-3 * u.abs().max(1.0);
        let at = |d: f64| {
            assert_eq!(f.set_real(r, u + d), OK, "{}", f.log());
            now()
        };
        let (up, down) = (at(h), at(-h));
        assert_eq!(f.set_real(r, u), OK);
        for (i, &j) in column.iter().enumerate() {
            let fd = (up[i] - down[i]) / (2.0 * h);
            assert!(
                (j - fd).abs() <= 1e-6 * (j.abs() + fd.abs()) + 1e-12,
                "{}: ∂(vr {})/∂{}: {j} against the central difference {fd}",
                s.id,
                unknowns[i],
                input.name
            );
        }
    }
    let bad = s.unknown_vr();
    f.expect_error(
        f.directional_derivative(&[bad], &[any], &[1.0]).0,
        &[NAME, &format!("unknown value reference {bad}")],
    );
}

//! The plant's directional derivatives through its C functions (in process): every column of
//! the Model Exchange Jacobians, for every unknown (state derivatives and outputs) against
//! central differences of fmi2GetDerivatives and fmi2GetReal over every known (states and
//! inputs), at a spinning hub, with geometric stiffening off and on, the voltage inside and
//! outside the driver's range and at its limit, and with inactive modal slots; then the
//! refusals.
//!
//! The step: every function the plant evaluates is at most quadratic in any one known (q̈ in
//! θ̇ through θ̇² and θ̇²G, the hub torque in q through qᵀM̃q θ̈ and in θ̇ through fᵀq̈; the rest
//! linear) away from the driver's limits, so a central difference has no truncation error
//! and errs by rounding alone, about ε|f|/h. The step is therefore large: 1e-2 of each known's
//! scale, its nominal (1 for the inputs) or its value if larger (0.4 V at 40 V, far from the
//! limits at ±150 V). The disagreement measured is printed by `assert_agrees`.

use flexible_link_piezo::*;
use fmi2_conformance::{in_process_functions, Fmu, Functions, OK};

static FUNCTIONS: Functions = in_process_functions!();

/// The modal slots of each kind.
const SLOTS: u32 = MODAL_SLOTS as u32;

/// θ, θ̇ and the slots of q and q̇.
const N: usize = 2 + 2 * MODAL_SLOTS;

/// The unknowns: the state derivatives in the states' order (der(θ) = motor_speed,
/// der(motor_speed), der(q) = modal_velocity, der(modal_velocity)), then the outputs but
/// motor_speed.
fn unknowns() -> Vec<u32> {
    let mut u = vec![vr::MOTOR_SPEED, vr::DER_MOTOR_SPEED_];
    u.extend(vr::MODAL_VELOCITY_1..vr::MODAL_VELOCITY_1 + SLOTS);
    u.extend(vr::DER_MODAL_VELOCITY_1_..vr::DER_MODAL_VELOCITY_1_ + SLOTS);
    u.extend([
        vr::STRAIN,
        vr::TIP_DEFLECTION,
        vr::MOTOR_ANGLE,
        vr::ACTUATOR_MOMENT,
        vr::HUB_TORQUE,
        vr::MOTOR_TORQUE,
        vr::HUB_ACCELERATION,
    ]);
    u
}

/// The outputs among [`unknowns`], read with fmi2GetReal.
const OUTPUTS: [u32; 7] = [
    vr::STRAIN,
    vr::TIP_DEFLECTION,
    vr::MOTOR_ANGLE,
    vr::ACTUATOR_MOMENT,
    vr::HUB_TORQUE,
    vr::MOTOR_TORQUE,
    vr::HUB_ACCELERATION,
];

/// The inputs, after the states as knowns.
const INPUTS: [u32; 3] = [
    vr::MOTOR_ACCELERATION,
    vr::ACTUATOR_VOLTAGE,
    vr::DRIVE_TORQUE,
];

/// The knowns: the states in their order, then the inputs.
fn knowns() -> Vec<u32> {
    let mut k = vec![vr::MOTOR_ANGLE, vr::MOTOR_SPEED];
    k.extend(vr::MODAL_DISPLACEMENT_1..vr::MODAL_DISPLACEMENT_1 + SLOTS);
    k.extend(vr::MODAL_VELOCITY_1..vr::MODAL_VELOCITY_1 + SLOTS);
    k.extend(INPUTS);
    k
}

/// One operating point: parameters, states (from the nominals) and inputs.
struct Case {
    name: &'static str,
    stiffening: bool,
    me_modes: i32,
    voltage: f64,
    /// `me_static_correction`: strain and tip deflection gain direct θ̈ and E terms.
    static_correction: bool,
}

/// The point's knowns: θ = 0.3 rad, θ̇ = 6 rad/s, q and q̇ of the nominals' size and mixed
/// signs, θ̈ = 2.5 rad/s², drive_torque 0.7 N·m (ignored), and the case's voltage.
fn point(nominal: &[f64], voltage: f64) -> Vec<f64> {
    let mut x = vec![0.3, 6.0];
    let slots = MODAL_SLOTS;
    x.extend((0..slots).map(|k| 0.4 * nominal[2 + k] * (1.3 * k as f64 + 0.5).sin()));
    x.extend((0..slots).map(|k| 0.3 * nominal[2 + slots + k] * (0.7 * k as f64 + 0.2).cos()));
    x.extend([2.5, voltage, 0.7]);
    x
}

/// A Model Exchange instance of `case` in continuous-time mode (β = 2/s so that the mass
/// damping's torque enters, a hub inertia so that motor_torque differs from hub_torque), and
/// the scale of each known.
fn instance(case: &Case) -> (Fmu, Vec<f64>) {
    let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, case.name);
    assert_eq!(f.set_integer(vr::ME_MODES, case.me_modes), OK);
    assert_eq!(f.set_boolean(vr::GEOMETRIC_STIFFENING, case.stiffening), OK);
    let correction = case.static_correction;
    assert_eq!(f.set_boolean(vr::ME_STATIC_CORRECTION, correction), OK);
    let params = [(vr::MASS_DAMPING, 2.0), (vr::HUB_INERTIA, 3e-3)];
    assert_eq!(f.initialise(&params), OK, "{}", f.log());
    f.event_iteration();
    assert_eq!(f.enter_continuous_time_mode(), OK, "{}", f.log());
    let (st, nominal) = f.nominals(N);
    assert_eq!(st, OK, "{}", f.log());
    let mut scale = nominal;
    scale.extend([1.0, 1.0, 1.0]);
    (f, scale)
}

/// Sets the knowns `x` (states, then inputs).
fn set(f: &Fmu, x: &[f64]) {
    assert_eq!(f.set_continuous_states(&x[..N]), OK, "{}", f.log());
    for (r, v) in INPUTS.iter().zip(&x[N..]) {
        assert_eq!(f.set_real(*r, *v), OK, "{}", f.log());
    }
}

/// The unknowns' values at `x`: the derivatives, then the outputs.
fn values(f: &Fmu, x: &[f64]) -> Vec<f64> {
    set(f, x);
    let (st, mut y) = f.derivatives(N);
    assert_eq!(st, OK, "{}", f.log());
    y.extend(f.get_reals(&OUTPUTS));
    y
}

/// The Jacobian column by column through fmi2GetDirectionalDerivative at `x`.
fn columns(f: &Fmu, x: &[f64]) -> Vec<Vec<f64>> {
    set(f, x);
    let u = unknowns();
    knowns()
        .iter()
        .map(|&k| {
            let (st, col) = f.directional_derivative(&u, &[k], &[1.0]);
            assert_eq!(st, OK, "known {k}: {}", f.log());
            col
        })
        .collect()
}

/// The largest disagreement of `jac` with `fd` (both column-major), each entry's error
/// times its known's scale over its unknown's spread Σⱼ |Jᵢⱼ| scaleⱼ (the first-order change
/// over a move of every known by its scale); an entry that is exactly zero must be exactly
/// zero in both (a known the unknown does not depend on). Returns the error and where.
fn disagreement(jac: &[Vec<f64>], fd: &[Vec<f64>], scale: &[f64]) -> (f64, usize, usize) {
    let rows = jac[0].len();
    let mut worst = (0.0, 0, 0);
    for i in 0..rows {
        let spread: f64 = (0..jac.len()).map(|j| jac[j][i].abs() * scale[j]).sum();
        for j in 0..jac.len() {
            let (a, b) = (jac[j][i], fd[j][i]);
            if a == 0.0 || b == 0.0 {
                assert_eq!(a, b, "unknown {i}, known {j}: exact zero in one only");
                continue;
            }
            let e = (a - b).abs() * scale[j] / spread;
            if e > worst.0 {
                worst = (e, i, j);
            }
        }
    }
    worst
}

/// Central differences of every unknown over known `j` at `x`, step `h`.
fn central(f: &Fmu, x: &[f64], j: usize, h: f64) -> Vec<f64> {
    let at = |d: f64| {
        let mut y = x.to_vec();
        y[j] += d;
        values(f, &y)
    };
    let (up, down) = (at(h), at(-h));
    up.iter()
        .zip(&down)
        .map(|(a, b)| (a - b) / (2.0 * h))
        .collect()
}

/// Asserts the Jacobian of `case` at its point agrees with central differences within
/// `tol` (module docs); returns the disagreement.
fn assert_agrees(case: &Case, tol: f64) -> f64 {
    let (f, scale) = instance(case);
    let x = point(&scale, case.voltage);
    let jac = columns(&f, &x);
    let fd: Vec<Vec<f64>> = (0..x.len())
        .map(|j| central(&f, &x, j, 1e-2 * scale[j].max(x[j].abs())))
        .collect();
    let (e, i, j) = disagreement(&jac, &fd, &scale);
    eprintln!(
        "{}: largest disagreement {e:.2e} (unknown {}, known {})",
        case.name,
        unknowns()[i],
        knowns()[j]
    );
    assert!(e <= tol, "{}: {e:e} at unknown {i}, known {j}", case.name);
    e
}

#[test]
fn every_column_meets_central_differences_with_and_without_stiffening() {
    for stiffening in [false, true] {
        assert_agrees(
            &Case {
                name: if stiffening { "stiff-40V" } else { "soft-40V" },
                stiffening,
                me_modes: 10,
                voltage: 40.0,
                static_correction: false,
            },
            1e-9,
        );
    }
}

#[test]
fn beyond_the_drivers_limits_the_voltage_has_no_effect() {
    for voltage in [400.0, -400.0] {
        let case = Case {
            name: if voltage > 0.0 {
                "stiff+400V"
            } else {
                "stiff-400V"
            },
            stiffening: true,
            me_modes: 10,
            voltage,
            static_correction: false,
        };
        assert_agrees(&case, 1e-9);
        let (f, scale) = instance(&case);
        set(&f, &point(&scale, voltage));
        let (st, col) = f.directional_derivative(&unknowns(), &[vr::ACTUATOR_VOLTAGE], &[1.0]);
        assert_eq!(st, OK, "{}", f.log());
        assert!(col.iter().all(|&d| d == 0.0), "{col:?}");
    }
}

#[test]
fn at_the_drivers_limit_the_derivative_is_the_one_from_inside() {
    let case = Case {
        name: "limit",
        stiffening: true,
        me_modes: 10,
        voltage: 150.0,
        static_correction: false,
    };
    let (f, scale) = instance(&case);
    let x = point(&scale, 150.0);
    let jac = columns(&f, &x);
    // Everything is linear in the applied moment: a difference from inside the range is exact
    // to rounding; one from outside is 0.
    let v = N + 1;
    let h = 100.0;
    let mut below = x.clone();
    below[v] -= h;
    let (at, inside) = (values(&f, &x), values(&f, &below));
    let mut above = x.clone();
    above[v] += h;
    let outside = values(&f, &above);
    let mut moved = 0;
    for i in 0..at.len() {
        let one_sided = (at[i] - inside[i]) / h;
        let scale_i = jac[v][i].abs().max(1e-300);
        assert!(
            (jac[v][i] - one_sided).abs() <= 1e-9 * scale_i,
            "unknown {}: {} against {one_sided}",
            unknowns()[i],
            jac[v][i]
        );
        assert_eq!(outside[i], at[i], "beyond the limit nothing moves");
        moved += (jac[v][i] != 0.0) as usize;
    }
    // The moment, the hub torques and every active mode's q̈ see the voltage.
    assert!(moved >= 13, "{moved} unknowns depend on the voltage");
}

#[test]
fn inactive_slots_are_knowns_and_unknowns_of_nothing() {
    let case = Case {
        name: "four-modes",
        stiffening: true,
        me_modes: 4,
        voltage: -25.0,
        static_correction: false,
    };
    assert_agrees(&case, 1e-9);
    let (f, scale) = instance(&case);
    set(&f, &point(&scale, -25.0));
    let u = unknowns();
    for k in 4..SLOTS {
        for known in [vr::MODAL_DISPLACEMENT_1 + k, vr::MODAL_VELOCITY_1 + k] {
            let (st, col) = f.directional_derivative(&u, &[known], &[1.0]);
            assert_eq!(st, OK, "{}", f.log());
            assert!(col.iter().all(|&d| d == 0.0), "known {known}: {col:?}");
        }
        let rows = [vr::MODAL_VELOCITY_1 + k, vr::DER_MODAL_VELOCITY_1_ + k];
        let (st, row) = f.directional_derivative(&rows, &knowns(), &vec![1.0; knowns().len()]);
        assert_eq!((st, row), (OK, vec![0.0, 0.0]), "{}", f.log());
    }
}

#[test]
fn other_references_modes_and_interfaces_are_refused_naming_them() {
    let case = Case {
        name: "refusals",
        stiffening: false,
        me_modes: 10,
        voltage: 0.0,
        static_correction: false,
    };
    let (f, _) = instance(&case);
    let name = "fmi2GetDirectionalDerivative";
    f.expect_error(
        f.directional_derivative(&[vr::STRAIN], &[vr::LINK_LENGTH], &[1.0])
            .0,
        &[
            name,
            "link_length (vr 100)",
            "neither a continuous state nor an input",
        ],
    );
    f.expect_error(
        f.directional_derivative(&[vr::STRAIN], &[vr::STRAIN], &[1.0])
            .0,
        &[
            name,
            "strain (vr 10)",
            "neither a continuous state nor an input",
        ],
    );
    for r in [vr::NATURAL_FREQUENCY_1, vr::MODAL_DISPLACEMENT_3] {
        f.expect_error(
            f.directional_derivative(&[r], &[vr::MOTOR_SPEED], &[1.0]).0,
            &[
                name,
                &format!("(vr {r})"),
                "neither a state derivative nor an output",
            ],
        );
    }
    f.expect_error(
        f.directional_derivative(&[vr::STRAIN], &[vr::ME_MODES], &[1.0])
            .0,
        &[name, "me_modes (vr 210)", "Integer"],
    );

    let init = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, "refusals-init");
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi2SetupExperiment(init.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(init.c), OK);
    }
    init.expect_error(
        init.directional_derivative(&[vr::STRAIN], &[vr::ACTUATOR_VOLTAGE], &[1.0])
            .0,
        &[name, "InitializationMode"],
    );

    let cs = Fmu::instantiate(&FUNCTIONS, GUID, "refusals-cs");
    cs.init();
    cs.expect_error(
        cs.directional_derivative(&[vr::STRAIN], &[vr::ACTUATOR_VOLTAGE], &[1.0])
            .0,
        &[name, "not provided in Co-Simulation"],
    );
}

/// With `me_static_correction` the strain and the tip deflection depend directly on θ̈ and,
/// inside the driver's range, on E: the columns still meet central differences of the
/// corrected outputs (four modes kept, so the correction is large), and those direct terms
/// are there (the partials of strain over θ̈ and E differ from the uncorrected ones).
#[test]
fn the_static_correction_adds_its_direct_terms() {
    let at = |static_correction: bool, voltage: f64| {
        let case = Case {
            name: if static_correction {
                "corrected"
            } else {
                "plain"
            },
            stiffening: true,
            me_modes: 4,
            voltage,
            static_correction,
        };
        assert_agrees(&case, 1e-9);
        let (f, scale) = instance(&case);
        set(&f, &point(&scale, voltage));
        let knowns = [vr::MOTOR_ACCELERATION, vr::ACTUATOR_VOLTAGE];
        let outputs = [vr::STRAIN, vr::TIP_DEFLECTION];
        let mut d = Vec::new();
        for k in knowns {
            let (st, col) = f.directional_derivative(&outputs, &[k], &[1.0]);
            assert_eq!(st, OK, "{}", f.log());
            d.extend(col);
        }
        d
    };
    let (plain, corrected) = (at(false, 40.0), at(true, 40.0));
    assert_eq!(
        plain,
        vec![0.0; 4],
        "without it the gauge reads the states alone"
    );
    assert!(corrected.iter().all(|&d| d != 0.0), "{corrected:?}");
    // Beyond the driver's range only θ̈'s terms remain.
    let saturated = at(true, 400.0);
    assert_eq!(saturated[0..2], corrected[0..2]);
    assert_eq!(saturated[2..4], [0.0, 0.0]);
}

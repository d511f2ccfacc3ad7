//! The accelerating step's promises, without geometric stiffening: fourth order in the substep
//! (refinement), and the low modes in agreement with classical Runge–Kutta of their own
//! equations (a second method) over a strong acceleration ramp.

use flexible_link_model::{Excitation, FlexibleLink, LinkState, ModalIntegrator, Parameters};

/// The interval [s] and its excitation: a hub already turning at 8 rad/s that keeps
/// accelerating at 150 rad/s², less 2000 rad/s³ (θ̇² changes by a quarter over it), with an
/// actuator moment ramp.
const INTERVAL: f64 = 0.04;
const SPEED0: f64 = 8.0;
fn excitation() -> Excitation {
    Excitation {
        motor_acceleration: 150.0,
        motor_acceleration_rate: -2000.0,
        moment_start: 0.02,
        moment_end: -0.01,
    }
}

/// Model II with every mode ringing, the hub at `SPEED0`.
fn start() -> (ModalIntegrator, LinkState) {
    let link = FlexibleLink::new(&Parameters::model_ii()).unwrap();
    let integrator = link.integrator().clone();
    let n = integrator.mode_count();
    let state = LinkState {
        motor_angle: 0.0,
        motor_speed: SPEED0,
        q: (0..n).map(|i| 1e-4 / (1.0 + i as f64).powi(2)).collect(),
        q_dot: (0..n).map(|i| 3e-3 / (1.0 + i as f64)).collect(),
    };
    (integrator, state)
}

/// The state after the interval, advanced in one call with substeps of at most `longest`.
fn advanced(longest: f64) -> LinkState {
    let (mut integrator, mut state) = start();
    integrator.max_substep = longest;
    integrator.advance(&mut state, INTERVAL, &excitation());
    state
}

/// The largest difference of the first `n` modes' (q, q̇ / ω) relative to their largest value.
fn difference(a: &LinkState, b: &LinkState, omega2: &[f64], n: usize) -> f64 {
    let values = |s: &LinkState| -> Vec<f64> {
        (0..n)
            .flat_map(|i| [s.q[i], s.q_dot[i] / omega2[i].sqrt()])
            .collect()
    };
    let (x, y) = (values(a), values(b));
    let scale = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    x.iter()
        .zip(&y)
        .fold(0.0_f64, |m, (p, q)| m.max((p - q).abs()))
        / scale
}

/// Halving the substep cuts the error sixteenfold (against a run with substeps 400 times
/// shorter), in the modes that carry the strain.
#[test]
fn fourth_order_in_the_substep() {
    let (integrator, _) = start();
    let omega2 = integrator.eigenvalues().to_vec();
    let reference = advanced(1e-5);
    let errors: Vec<f64> = [4e-3, 2e-3, 1e-3]
        .iter()
        .map(|&h| difference(&advanced(h), &reference, &omega2, 6))
        .collect();
    eprintln!("substep 4 / 2 / 1 ms: errors {errors:?}");
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!(
            (3.5..4.5).contains(&order),
            "order {order} between errors {:e} and {:e}",
            pair[0],
            pair[1]
        );
    }
}

/// The first three modes (uncoupled: their equations involve no other mode) by classical
/// Runge–Kutta of `modal_accelerations` in steps of 2 µs, against one call of the integrator
/// with its default substep.
#[test]
fn low_modes_match_runge_kutta() {
    const N: usize = 3;
    let (mut integrator, start_state) = start();
    let omega2 = integrator.eigenvalues().to_vec();
    let exc = excitation();
    let mut state = start_state.clone();
    integrator.advance(&mut state, INTERVAL, &exc);

    let accel = |t: f64| exc.motor_acceleration + exc.motor_acceleration_rate * t;
    let speed =
        |t: f64| SPEED0 + exc.motor_acceleration * t + 0.5 * exc.motor_acceleration_rate * t * t;
    let moment = |t: f64| exc.moment_start + (exc.moment_end - exc.moment_start) * t / INTERVAL;
    // y = [q₀…, q̇₀…] of the first N modes.
    let rhs = |t: f64, y: &[f64]| -> Vec<f64> {
        let mut d = vec![0.0; 2 * N];
        d[..N].copy_from_slice(&y[N..]);
        let (q, v) = y.split_at(N);
        integrator.modal_accelerations(q, v, speed(t), accel(t), moment(t), &mut d[N..]);
        d
    };
    let mut y: Vec<f64> = start_state.q[..N]
        .iter()
        .chain(&start_state.q_dot[..N])
        .copied()
        .collect();
    let steps = 20_000;
    let h = INTERVAL / steps as f64;
    for k in 0..steps {
        let t = k as f64 * h;
        let at = |s: &[f64], c: f64| y.iter().zip(s).map(|(a, b)| a + c * b).collect::<Vec<_>>();
        let k1 = rhs(t, &y);
        let k2 = rhs(t + h / 2.0, &at(&k1, h / 2.0));
        let k3 = rhs(t + h / 2.0, &at(&k2, h / 2.0));
        let k4 = rhs(t + h, &at(&k3, h));
        for i in 0..y.len() {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    let mut by_rk4 = state.clone();
    by_rk4.q[..N].copy_from_slice(&y[..N]);
    by_rk4.q_dot[..N].copy_from_slice(&y[N..]);
    let diff = difference(&state, &by_rk4, &omega2, N);
    eprintln!("first {N} modes against RK4: {diff:e} of their largest value");
    assert!(diff < 1e-10, "{diff:e}");
}

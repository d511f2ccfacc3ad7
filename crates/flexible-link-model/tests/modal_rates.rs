//! The modal equations' right-hand side (`ModalIntegrator::modal_accelerations`) integrated by
//! classical Runge–Kutta, a second method, against the model's own exact per-mode integrator
//! over a cycloidal move; and the truncation to the first n modes measured.

use std::f64::consts::PI;

use flexible_link_model::{FlexibleLink, Inputs, LinkState, Parameters};

/// θ̈ of a cycloidal rest-to-rest move of `angle` in `duration` [rad/s²].
fn cycloid(angle: f64, duration: f64, t: f64) -> f64 {
    if (0.0..duration).contains(&t) {
        2.0 * PI * angle / (duration * duration) * (2.0 * PI * t / duration).sin()
    } else {
        0.0
    }
}

/// The same by RK4 of (θ, θ̇, q, q̇) with the first `n` modes, `sub` RK steps per `dt`.
fn rk4_strain(
    link: &FlexibleLink,
    n: usize,
    acc: &dyn Fn(f64) -> f64,
    dt: f64,
    stop: f64,
    sub: usize,
) -> Vec<f64> {
    let integrator = link.integrator();
    let total = integrator.mode_count();
    let steps = (stop / dt).round() as usize;
    let h = dt / sub as f64;
    // y = [θ, θ̇, q₀…, q̇₀…]
    let rhs = |t: f64, y: &[f64], k: usize| -> Vec<f64> {
        // θ̈ linear over the step [k dt, (k + 1) dt], as the exact integrator takes it.
        let (a0, a1) = (acc(k as f64 * dt), acc((k + 1) as f64 * dt));
        let a = a0 + (a1 - a0) * (t - k as f64 * dt) / dt;
        let mut d = vec![0.0; y.len()];
        d[0] = y[1];
        d[1] = a;
        d[2..2 + n].copy_from_slice(&y[2 + n..]);
        let (q, v) = y[2..].split_at(n);
        integrator.modal_accelerations(q, v, y[1], a, 0.0, &mut d[2 + n..]);
        d
    };
    let strain = |y: &[f64]| {
        let mut q = vec![0.0; total];
        q[..n].copy_from_slice(&y[2..2 + n]);
        let mut l = link.clone();
        l.set_state(LinkState {
            motor_angle: y[0],
            motor_speed: y[1],
            q,
            q_dot: vec![0.0; total],
        })
        .unwrap();
        l.outputs(0.0).strain
    };
    let mut y = vec![0.0; 2 + 2 * n];
    let mut out = vec![strain(&y)];
    for k in 0..steps {
        for j in 0..sub {
            let t = k as f64 * dt + j as f64 * h;
            let k1 = rhs(t, &y, k);
            let at =
                |s: &[f64], c: f64| y.iter().zip(s).map(|(a, b)| a + c * b).collect::<Vec<_>>();
            let k2 = rhs(t + h / 2.0, &at(&k1, h / 2.0), k);
            let k3 = rhs(t + h / 2.0, &at(&k2, h / 2.0), k);
            let k4 = rhs(t + h, &at(&k3, h), k);
            for i in 0..y.len() {
                y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        out.push(strain(&y));
    }
    out
}

/// The strain of the exact integrator's states every `dt` with only the first `n` modes kept
/// (all: `n` = the mode count).
fn truncated_strains(link: &FlexibleLink, states: &[LinkState], n: usize) -> Vec<f64> {
    states
        .iter()
        .map(|s| {
            let mut q = s.q.clone();
            q[n..].iter_mut().for_each(|x| *x = 0.0);
            let mut l = link.clone();
            l.set_state(LinkState { q, ..s.clone() }).unwrap();
            l.outputs(0.0).strain
        })
        .collect()
}

/// The exact integrator's states every `dt` over [0, stop], θ̈ linear in each step.
fn exact_states(
    link: &mut FlexibleLink,
    acc: &dyn Fn(f64) -> f64,
    dt: f64,
    stop: f64,
) -> Vec<LinkState> {
    let steps = (stop / dt).round() as usize;
    let mut out = vec![link.state().clone()];
    for k in 0..steps {
        let (a0, a1) = (acc(k as f64 * dt), acc((k + 1) as f64 * dt));
        let inputs = Inputs {
            motor_acceleration: a0,
            motor_acceleration_rate: (a1 - a0) / dt,
            ..Inputs::default()
        };
        link.advance(dt, &inputs).unwrap();
        out.push(link.state().clone());
    }
    out
}

/// max |a − b| over max |b|.
fn relative_error(a: &[f64], b: &[f64]) -> f64 {
    let peak = b.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()))
        / peak
}

/// Without stiffening the modes are uncoupled, so RK4 of the first n modes' equations must
/// reproduce the exact integrator's first n modes: the right-hand side is the model's.
#[test]
fn runge_kutta_of_the_rates_meets_the_exact_integrator() {
    let mut link = FlexibleLink::new(&Parameters::default()).unwrap();
    let acc = |t: f64| cycloid(PI / 2.0, 0.5, t);
    let states = exact_states(&mut link.clone(), &acc, 1e-3, 1.0);
    for n in [2, 4, 6] {
        let rk = rk4_strain(&link, n, &acc, 1e-3, 1.0, 10);
        let exact = truncated_strains(&link, &states, n);
        let e = relative_error(&rk, &exact);
        assert!(e < 1e-6, "{n} modes: RK4 vs exact {e:e} of the peak");
    }
    // The same with the actuator's moment: a held 100 V.
    let voltage = 100.0;
    let moment = link.actuator_moment(voltage);
    assert!(moment != 0.0);
    let integrator = link.integrator().clone();
    let mut q_ddot = vec![0.0; 3];
    integrator.modal_accelerations(&[0.0; 3], &[0.0; 3], 0.0, 0.0, moment, &mut q_ddot);
    // From rest, one short exact step: q̇(h) ≈ h q̈.
    let h = 1e-7;
    link.advance(
        h,
        &Inputs {
            actuator_voltage: voltage,
            ..Inputs::default()
        },
    )
    .unwrap();
    for (i, rate) in q_ddot.iter().enumerate() {
        let fd = link.state().q_dot[i] / h;
        assert!(
            (fd - rate).abs() < 1e-4 * rate.abs(),
            "mode {i}: {fd} vs {rate}"
        );
    }
}

/// With geometric stiffening the modes couple through θ̇²G: the rates of the low modes at a
/// spinning state match the exact integrator's velocity change over short steps (Richardson
/// extrapolation of two forward differences, error O(h²)).
#[test]
fn the_stiffening_coupling_matches_the_exact_integrator() {
    let p = Parameters {
        geometric_stiffening: true,
        ..Parameters::default()
    };
    let mut link = FlexibleLink::new(&p).unwrap();
    let total = link.integrator().mode_count();
    let mut q = vec![0.0; total];
    let mut q_dot = vec![0.0; total];
    (q[0], q[1], q[2], q_dot[0], q_dot[1]) = (2e-3, -3e-4, 5e-5, 0.05, -0.02);
    let start = LinkState {
        motor_angle: 0.0,
        motor_speed: 12.0,
        q: q.clone(),
        q_dot: q_dot.clone(),
    };
    link.set_state(start.clone()).unwrap();
    let inputs = Inputs {
        motor_acceleration: 3.0,
        ..Inputs::default()
    };
    let mut rates = vec![0.0; total];
    link.integrator()
        .modal_accelerations(&q, &q_dot, 12.0, 3.0, 0.0, &mut rates);
    let velocity_after = |h: f64| {
        let mut l = link.clone();
        l.set_state(start.clone()).unwrap();
        l.advance(h, &inputs).unwrap();
        l.state().q_dot.clone()
    };
    let h = 2e-6;
    let (full, half) = (velocity_after(h), velocity_after(h / 2.0));
    for i in 0..3 {
        let d = |v: &[f64], step: f64| (v[i] - q_dot[i]) / step;
        let estimate = 2.0 * d(&half, h / 2.0) - d(&full, h);
        assert!(
            (estimate - rates[i]).abs() < 1e-5 * rates[i].abs(),
            "mode {i}: {estimate} vs {}",
            rates[i]
        );
    }
}

/// The smallest mode count whose gauge strain stays within 1e-4 of the peak of the full
/// model's over both moves below: the default a truncated modal model should keep (measured
/// by [`truncation_error_by_mode_count`]).
const SMALLEST_MODE_COUNT_WITHIN_1E_4: usize = 10;

/// The gauge strain of the first n modes against all of them (the exact integrator's states,
/// truncated: without stiffening the modes are uncoupled, so this is the truncated model's
/// exact solution), over 2 s of a cycloidal 90° move in 0.5 s and a bang-bang one in 0.3 s;
/// the table is printed (`--nocapture`). The strain converges slowly and not monotonically in
/// n: the gauge reads a curvature, to which the high modes' quasi-static response contributes.
#[test]
fn truncation_error_by_mode_count() {
    let link = FlexibleLink::new(&Parameters::default()).unwrap();
    let total = link.integrator().mode_count();
    let bang_bang = |t: f64| {
        let a = 4.0 * (PI / 2.0) / (0.3 * 0.3);
        if t < 0.15 {
            a
        } else if t < 0.3 {
            -a
        } else {
            0.0
        }
    };
    let cycloidal = |t: f64| cycloid(PI / 2.0, 0.5, t);
    let moves: [(&str, &dyn Fn(f64) -> f64); 2] = [
        ("cycloidal 90° in 0.5 s", &cycloidal),
        ("bang-bang 90° in 0.3 s", &bang_bang),
    ];
    let mut worst = vec![0.0_f64; total + 1];
    for (name, acc) in moves {
        let states = exact_states(&mut link.clone(), acc, 1e-3, 2.0);
        let all = truncated_strains(&link, &states, total);
        print!("{name}:");
        for (n, w) in worst.iter_mut().enumerate().skip(1) {
            let e = relative_error(&truncated_strains(&link, &states, n), &all);
            if n <= 12 || n == total {
                print!(" n={n}: {e:.3e}");
            }
            *w = w.max(e);
        }
        println!();
    }
    assert_eq!(worst[total], 0.0);
    let first_within = (1..=total).find(|&n| worst[n] <= 1e-4).unwrap();
    assert_eq!(first_within, SMALLEST_MODE_COUNT_WITHIN_1E_4, "{worst:?}");
}

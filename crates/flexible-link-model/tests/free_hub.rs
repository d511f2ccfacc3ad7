//! The torque-driven hub (docs/MODEL.md, section Torque-driven hub) against independent
//! truths: the frequency equation of a uniform beam hinged at a hub with rotary inertia, the
//! conservation of angular momentum and energy with no torque and no damping, a stiff position
//! servo against the prescribed motion, step-cut independence, and rollback.

use flexible_link_model::{
    Beam, FlexibleLink, FreeHub, HubDrive, Inputs, LinkState, Mesh, ModalIntegrator, Modes,
    Parameters, Segment, TorqueExcitation,
};
use nalgebra::{DMatrix, DVector};

/// sin λ cosh λ − cos λ sinh λ + μλ³(1 + cos λ cosh λ), divided by (1 + μ) to keep it bounded.
fn frequency_equation(l: f64, mu: f64) -> f64 {
    ((l.sin() * l.cosh() - l.cos() * l.sinh()) + mu * l.powi(3) * (1.0 + l.cos() * l.cosh()))
        / (1.0 + mu)
}

/// The lowest positive root of the frequency equation: scan for the first sign change above
/// 0.5 (λ = 0 is the rigid rotation), then bisect.
fn lowest_root(mu: f64) -> f64 {
    let mut a = 0.5;
    while frequency_equation(a, mu).signum() == frequency_equation(a + 0.01, mu).signum() {
        a += 0.01;
    }
    let mut b = a + 0.01;
    for _ in 0..100 {
        let m = 0.5 * (a + b);
        if frequency_equation(m, mu).signum() == frequency_equation(a, mu).signum() {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// A uniform aluminium-like beam of 0.35 m in `elements` elements, with Rayleigh damping α, β.
fn uniform_beam(elements: usize, refinement: usize, alpha: f64, beta: f64) -> Beam {
    let segment = Segment {
        length: 0.35,
        bending_stiffness: 0.19,
        mass_per_length: 0.052,
        elements,
    };
    let mesh = Mesh::build(&[segment], None, refinement).unwrap();
    Beam::assemble(&mesh, alpha, beta)
}

/// A uniform beam hinged at the hub (x = 0) with the hub's inertia μρSL³, 5·8 elements (r = 8
/// of a 5-element preset): λ₁ of the coupled modes against the frequency equation to 1e-6, from
/// the hinged-free limit μ = 0 (3.9266) to the clamped-free one μ → ∞ (1.8751).
#[test]
fn a_hinged_beam_on_a_hub_obeys_the_frequency_equation() {
    let (length, ei, rho_s): (f64, f64, f64) = (0.35, 0.19, 0.052);
    let beam = uniform_beam(5, 8, 0.0, 0.0);
    let integrator = ModalIntegrator::new(&beam, Modes::at_rest(&beam), false, None);
    assert!((lowest_root(0.0) - 3.9266).abs() < 1e-4);
    assert!((lowest_root(1e9) - 1.8751).abs() < 1e-4);
    for mu in [0.0, 0.01, 0.1, 1.0, 10.0, 1e9] {
        let hub = FreeHub::new(&beam, &integrator, mu * rho_s * length.powi(3), 0.0);
        let omega = hub.eigenvalues()[1].sqrt();
        let got = (omega * omega * rho_s * length.powi(4) / ei).powf(0.25);
        let want = lowest_root(mu);
        eprintln!("μ = {mu:e}: λ₁ = {got:.9} (frequency equation {want:.9})");
        assert!(
            (got - want).abs() < 1e-6 * want,
            "μ = {mu}: {got} vs {want}"
        );
        assert_eq!(hub.eigenvalues()[0], 0.0);
    }
}

fn torque_params(hub_inertia: f64, friction: f64) -> Parameters {
    Parameters {
        hub_drive: HubDrive::Torque,
        hub_inertia,
        hub_friction: friction,
        ..Parameters::model_ii()
    }
}

/// (J_h + J)θ̇ + fᵀδ̇ and the energy of the linear coupled system, in the resting beam's modal
/// coordinates (M = I, K = diag(ω²)), where no entry of the stiff clamp part's K cancels another.
fn momentum_and_energy(link: &FlexibleLink, hub_inertia: f64) -> (f64, f64) {
    let integrator = link.integrator();
    let state = link.state();
    let j_t = hub_inertia + link.link_inertia();
    let w = state.motor_speed;
    let g = integrator.modal_rotation_load();
    let coupling: f64 = g.iter().zip(&state.q_dot).map(|(a, b)| a * b).sum();
    let elastic: f64 = (0..g.len())
        .map(|i| state.q_dot[i].powi(2) + integrator.eigenvalues()[i] * state.q[i].powi(2))
        .sum();
    (
        j_t * w + coupling,
        0.5 * j_t * w * w + w * coupling + 0.5 * elastic,
    )
}

/// With no damping and no torque after a short pulse, angular momentum and energy stay
/// constant to 1e-10 over 10 s of 1 ms steps. The pulse is small (θ̇ ≈ 3e-5 rad/s), so the
/// softening θ̇²Mδ, the one term that does not conserve the linear system's energy, is ~1e-13
/// of it; the shapes' mass-orthonormality, which the energy rests on, is checked too.
#[test]
fn a_free_hub_keeps_its_angular_momentum_and_energy() {
    let hub_inertia = 1e-3;
    let p = Parameters {
        stiffness_damping: 0.0,
        ..torque_params(hub_inertia, 0.0)
    };
    let mut link = FlexibleLink::new(&p).unwrap();
    let defect = link.free_hub().unwrap().orthogonality_defect();
    assert!(
        defect < 1e-14,
        "coupled shapes' orthogonality defect {defect:e}"
    );
    let h = 1e-3;
    for k in 0..10_050 {
        let drive_torque = if k < 50 { 1e-6 } else { 0.0 };
        let inputs = Inputs {
            drive_torque,
            ..Inputs::default()
        };
        link.advance(h, &inputs).unwrap();
        if k == 49 {
            let start = momentum_and_energy(&link, hub_inertia);
            assert!(start.0 > 0.0 && start.1 > 0.0);
            let mut worst = (0.0_f64, 0.0_f64);
            for _ in 0..10_000 {
                link.advance(h, &Inputs::default()).unwrap();
                let now = momentum_and_energy(&link, hub_inertia);
                worst.0 = worst.0.max((now.0 / start.0 - 1.0).abs());
                worst.1 = worst.1.max((now.1 / start.1 - 1.0).abs());
            }
            eprintln!(
                "free hub over 10 s: momentum {:e}, energy {:e} relative; θ̇ = {:e} rad/s",
                worst.0,
                worst.1,
                link.state().motor_speed
            );
            assert!(worst.0 < 1e-10 && worst.1 < 1e-10, "{worst:?}");
            return;
        }
    }
}

/// The gauge strain after each of `steps` steps of h with the drive torque held at
/// `torque(t)` from t to t + h.
fn strain_run(p: &Parameters, h: f64, steps: usize, torque: impl Fn(f64) -> f64) -> Vec<f64> {
    let mut link = FlexibleLink::new(p).unwrap();
    (0..steps)
        .map(|k| {
            let inputs = Inputs {
                drive_torque: torque(k as f64 * h),
                ..Inputs::default()
            };
            link.advance(h, &inputs).unwrap();
            link.outputs(0.0).strain
        })
        .collect()
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// A torque held per 10 ms advanced in 10 ms steps and in 0.1 ms steps: the strains agree
/// within 1e-6 of the peak, with a strong bearing friction (b/J_t ≈ 16 /s) and mass damping
/// on, and on a frictionless hub, which the torque's mean spins up to 6.5 rad/s. The update
/// holds the friction's coupling exactly (measured 2.2e-8 with it); what is left is the
/// softening θ̇²(I − G)q, carried as a forcing predicted and corrected per substep (4.0e-7
/// without friction, third order in the substep).
#[test]
fn torque_mode_does_not_depend_on_how_the_steps_are_cut() {
    let torque = |t: f64| {
        let held = (t / 0.01 + 1e-9).floor() * 0.01;
        0.2 * (20.0 * held).sin()
    };
    for friction in [0.05, 0.0] {
        let p = Parameters {
            mass_damping: 0.3,
            ..torque_params(2e-3, friction)
        };
        let coarse = strain_run(&p, 1e-2, 100, torque);
        let fine = strain_run(&p, 1e-4, 10_000, torque);
        let worst = coarse
            .iter()
            .enumerate()
            .map(|(k, c)| (c - fine[100 * k + 99]).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "friction {friction}: step cut 10 ms vs 0.1 ms: {:e} of the peak",
            worst / peak(&fine)
        );
        assert!(worst < 1e-6 * peak(&fine), "{:e}", worst / peak(&fine));
    }
}

/// A hub turning at 5 rad/s with the drive torque balancing its friction and the link
/// unbent turns on steadily: over 1 s of 10 ms steps θ = θ̇t and θ̇ holds to 1e-10 (the
/// rounding of 4000 substeps; measured 1e-12) and the link stays unbent (the softening acts on a zero deflection, the friction's force on each mode
/// cancels the torque's).
#[test]
fn a_hub_turning_against_its_friction_turns_steadily() {
    let (speed, friction) = (5.0, 0.05);
    let p = Parameters {
        initial_speed: speed,
        mass_damping: 0.3,
        ..torque_params(2e-3, friction)
    };
    let mut link = FlexibleLink::new(&p).unwrap();
    let inputs = Inputs {
        drive_torque: friction * speed,
        ..Inputs::default()
    };
    for _ in 0..100 {
        link.advance(1e-2, &inputs).unwrap();
    }
    let s = link.state();
    let bend =
        s.q.iter()
            .chain(&s.q_dot)
            .fold(0.0_f64, |m, x| m.max(x.abs()));
    eprintln!(
        "steady turn: θ − θ̇t = {:e}, θ̇ − θ̇₀ = {:e}, largest modal coordinate {bend:e}",
        s.motor_angle - speed,
        s.motor_speed - speed
    );
    assert!((s.motor_angle - speed).abs() < 1e-10 * speed);
    assert!((s.motor_speed - speed).abs() < 1e-10 * speed);
    assert!(bend < 1e-12, "{bend:e}");
}

/// A state taken and put back gives the same step, bit for bit.
#[test]
fn torque_mode_rolls_back_bit_for_bit() {
    let mut link = FlexibleLink::new(&torque_params(1e-3, 0.01)).unwrap();
    let inputs = Inputs {
        drive_torque: 0.05,
        drive_torque_rate: -0.3,
        actuator_voltage: 30.0,
        ..Inputs::default()
    };
    for _ in 0..20 {
        link.advance(1e-3, &inputs).unwrap();
    }
    let saved = link.state().clone();
    link.advance(7e-3, &inputs).unwrap();
    let first = link.state().clone();
    link.set_state(saved).unwrap();
    link.advance(7e-3, &inputs).unwrap();
    assert_eq!(link.state(), &first);
}

/// A stiff PD servo with inertia feedforward, closed in a 0.1 ms test loop on the
/// torque-driven hub, tracks a cycloidal quarter turn in 0.5 s; the gauge strain is the one of
/// the same move prescribed, within 1 % of its peak.
#[test]
fn a_stiff_position_servo_reproduces_the_prescribed_strain() {
    let (angle, duration, h) = (std::f64::consts::FRAC_PI_2, 0.5, 1e-4);
    let w = 2.0 * std::f64::consts::PI / duration;
    let reference = |t: f64| {
        if t >= duration {
            return (angle, 0.0, 0.0);
        }
        let a = angle / duration;
        (
            a * (t - (w * t).sin() / w),
            a * (1.0 - (w * t).cos()),
            a * w * (w * t).sin(),
        )
    };
    let hub_inertia = 0.05;
    let mut servo = FlexibleLink::new(&torque_params(hub_inertia, 0.0)).unwrap();
    let mut prescribed = FlexibleLink::new(&Parameters::model_ii()).unwrap();
    let j_t = hub_inertia + servo.link_inertia();
    let wc = 2.0 * std::f64::consts::PI * 100.0;
    let (kp, kd) = (j_t * wc * wc, 2.0 * 0.9 * j_t * wc);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for k in 0..(1.0 / h) as usize {
        let t = k as f64 * h;
        let (theta, speed, accel) = reference(t);
        let s = servo.state();
        let drive_torque =
            j_t * accel + kp * (theta - s.motor_angle) + kd * (speed - s.motor_speed);
        servo
            .advance(
                h,
                &Inputs {
                    drive_torque,
                    ..Inputs::default()
                },
            )
            .unwrap();
        let mean_accel = (reference(t + h).1 - speed) / h;
        prescribed
            .advance(
                h,
                &Inputs {
                    motor_acceleration: mean_accel,
                    ..Inputs::default()
                },
            )
            .unwrap();
        a.push(servo.outputs(0.0).strain);
        b.push(prescribed.outputs(0.0).strain);
    }
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "servo vs prescribed: {:e} of the peak strain {:e}, final angle {}",
        worst / peak(&b),
        peak(&b),
        servo.state().motor_angle
    );
    assert!(worst < 1e-2 * peak(&b), "{:e}", worst / peak(&b));
}

/// (θ, δ) of the linear coupled system over (0, t_end) from rest under the drive torque
/// τ₀ + τ₁t, by classical RK4 with step `h` on the physical equations
/// [[J_t, fᵀ], [f, M]] ẍ + [[b, βfᵀ], [0, αK + βM]] ẋ + diag(0, K) x = (τ, 0): no modes.
fn rk4_physical(
    beam: &Beam,
    hub_inertia: f64,
    friction: f64,
    torque: (f64, f64),
    t_end: f64,
    h: f64,
) -> DVector<f64> {
    let n = beam.mass.nrows();
    let (alpha, beta) = (beam.stiffness_damping, beam.mass_damping);
    let f = &beam.rotation_load;
    let mut mass = DMatrix::zeros(n + 1, n + 1);
    let mut damping = DMatrix::zeros(n + 1, n + 1);
    let mut stiffness = DMatrix::zeros(n + 1, n + 1);
    mass[(0, 0)] = hub_inertia + beam.rigid_inertia;
    damping[(0, 0)] = friction;
    for i in 0..n {
        mass[(0, i + 1)] = f[i];
        mass[(i + 1, 0)] = f[i];
        damping[(0, i + 1)] = beta * f[i];
        for j in 0..n {
            mass[(i + 1, j + 1)] = beam.mass[(i, j)];
            damping[(i + 1, j + 1)] = alpha * beam.stiffness[(i, j)] + beta * beam.mass[(i, j)];
            stiffness[(i + 1, j + 1)] = beam.stiffness[(i, j)];
        }
    }
    let inverse = mass.try_inverse().unwrap();
    let rate = |t: f64, x: &DVector<f64>, v: &DVector<f64>| {
        let mut force = -(&damping * v) - &stiffness * x;
        force[0] += torque.0 + torque.1 * t;
        (v.clone(), &inverse * force)
    };
    let (mut x, mut v) = (DVector::zeros(n + 1), DVector::zeros(n + 1));
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        let (k1x, k1v) = rate(t, &x, &v);
        let (k2x, k2v) = rate(
            t + h / 2.0,
            &(&x + &k1x * (h / 2.0)),
            &(&v + &k1v * (h / 2.0)),
        );
        let (k3x, k3v) = rate(
            t + h / 2.0,
            &(&x + &k2x * (h / 2.0)),
            &(&v + &k2v * (h / 2.0)),
        );
        let (k4x, k4v) = rate(t + h, &(&x + &k3x * h), &(&v + &k3v * h));
        x += (k1x + k2x * 2.0 + k3x * 2.0 + k4x) * (h / 6.0);
        v += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
    }
    x
}

/// (θ, δ) after `steps` steps of h of the torque-driven hub from rest under τ₀ + τ₁t.
fn free_hub_physical(
    beam: &Beam,
    hub_inertia: f64,
    friction: f64,
    torque: (f64, f64),
    h: f64,
    steps: usize,
) -> DVector<f64> {
    let integrator = ModalIntegrator::new(beam, Modes::at_rest(beam), false, None);
    let mut hub = FreeHub::new(beam, &integrator, hub_inertia, friction);
    let n = integrator.mode_count();
    let mut state = LinkState {
        motor_angle: 0.0,
        motor_speed: 0.0,
        q: vec![0.0; n],
        q_dot: vec![0.0; n],
    };
    for k in 0..steps {
        let excitation = TorqueExcitation {
            torque: torque.0 + torque.1 * (k as f64 * h),
            torque_rate: torque.1,
            ..TorqueExcitation::default()
        };
        hub.advance(&mut state, h, &excitation);
    }
    DVector::from_iterator(
        n + 1,
        std::iter::once(state.motor_angle).chain(integrator.to_physical(&state.q)),
    )
}

/// With θ̇ too small for the softening to count (θ̇²/ω₁² ≈ 1e-14), the coupled system is
/// linear, and its update holds the bearing friction, the mass damping's moment and the
/// stiffness damping exactly: one 50 ms step and 500 steps of 0.1 ms both agree with RK4 on
/// the physical (θ, δ) equations (1 µs steps, no modes) within 1e-9 of the largest coordinate,
/// and with each other within 1e-11. A scheme that carries the friction's coupling (as a
/// forcing predicted and corrected per substep) misses both by orders of magnitude.
#[test]
fn the_linear_coupled_system_is_advanced_exactly() {
    let beam = uniform_beam(5, 1, 2.5e-4, 0.3);
    let (hub_inertia, friction, torque) = (2e-3, 0.05, (1e-6, -1e-5));
    let truth = rk4_physical(&beam, hub_inertia, friction, torque, 0.05, 1e-6);
    let one = free_hub_physical(&beam, hub_inertia, friction, torque, 0.05, 1);
    let many = free_hub_physical(&beam, hub_inertia, friction, torque, 1e-4, 500);
    let scale = truth.amax();
    let rk4_gap = (&one - &truth).amax().max((&many - &truth).amax()) / scale;
    let cut_gap = (&one - &many).amax() / scale;
    eprintln!("linear coupled system: {rk4_gap:e} from RK4, {cut_gap:e} between the step cuts (of {scale:e})");
    assert!(rk4_gap < 1e-9, "{rk4_gap:e}");
    assert!(cut_gap < 1e-11, "{cut_gap:e}");
}

/// Torque mode's natural frequencies are the coupled hub and beam's, at rest and at a steady
/// speed: against a second method, the dense generalised eigenproblem of the physical coupled
/// matrices [[J_t, fᵀ], [f, M]] and diag(0, K − θ̇²M), to 1e-6 (modes 1 to 5, Model II, a bare
/// hub and a 2e-3 kg·m² one); above the clamped beam's, since the hub turns back.
#[test]
fn torque_mode_natural_frequencies_are_the_coupled_system_s() {
    for (hub_inertia, speed) in [(0.0, 0.0), (2e-3, 0.0), (2e-3, 20.0)] {
        let p = Parameters {
            initial_speed: speed,
            ..torque_params(hub_inertia, 0.0)
        };
        let link = FlexibleLink::new(&p).unwrap();
        let beam = link.beam();
        let n = beam.mass.nrows();
        let stiffness = beam.stiffness_at_speed(speed, false);
        let (mut mass, mut coupled_k) =
            (DMatrix::zeros(n + 1, n + 1), DMatrix::zeros(n + 1, n + 1));
        mass[(0, 0)] = hub_inertia + beam.rigid_inertia;
        for i in 0..n {
            mass[(0, i + 1)] = beam.rotation_load[i];
            mass[(i + 1, 0)] = beam.rotation_load[i];
            for j in 0..n {
                mass[(i + 1, j + 1)] = beam.mass[(i, j)];
                coupled_k[(i + 1, j + 1)] = stiffness[(i, j)];
            }
        }
        let dense = Modes::solve(&coupled_k, &mass);
        let got = link.initial_natural_frequencies();
        let clamped = Parameters {
            initial_speed: speed,
            ..Parameters::model_ii()
        };
        let clamped = FlexibleLink::new(&clamped)
            .unwrap()
            .initial_natural_frequencies();
        for k in 0..5 {
            // The dense solve's lowest root is the rigid rotation's (0 to rounding).
            let want = dense.frequencies_hz[k + 1];
            eprintln!(
                "J_h = {hub_inertia}, θ̇ = {speed}: f{} = {:.6} Hz (dense {want:.6}, clamped {:.6})",
                k + 1,
                got[k],
                clamped[k]
            );
            assert!((got[k] - want).abs() < 1e-6 * want, "{} vs {want}", got[k]);
            assert!(got[k] > clamped[k]);
        }
    }
}

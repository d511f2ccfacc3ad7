//! The torque-driven hub (docs/MODEL.md, section Torque-driven hub) against independent
//! truths: the frequency equation of a uniform beam hinged at a hub with rotary inertia, the
//! conservation of angular momentum and energy with no torque and no damping, a stiff position
//! servo against the prescribed motion, step-cut independence, and rollback.

use flexible_link_model::{
    Beam, FlexibleLink, FreeHub, HubDrive, Inputs, Mesh, ModalIntegrator, Modes, Parameters,
    Segment,
};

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

/// A uniform beam hinged at the hub (x = 0) with the hub's inertia μρSL³, 5·8 elements (r = 8
/// of a 5-element preset): λ₁ of the coupled modes against the frequency equation to 1e-6, from
/// the hinged-free limit μ = 0 (3.9266) to the clamped-free one μ → ∞ (1.8751).
#[test]
fn a_hinged_beam_on_a_hub_obeys_the_frequency_equation() {
    let (length, ei, rho_s) = (0.35, 0.19, 0.052);
    let segment = Segment {
        length,
        bending_stiffness: ei,
        mass_per_length: rho_s,
        elements: 5,
    };
    let mesh = Mesh::build(&[segment], None, 8).unwrap();
    let beam = Beam::assemble(&mesh, 0.0, 0.0);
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

/// A torque held per 10 ms advanced in 10 ms steps and in 0.1 ms steps (friction and mass
/// damping on, so the carried forcing works): the strains agree within 3e-6 of the peak. The
/// measured 1.9e-6 is the bearing friction's: its part off the coupled modes' diagonal is carried
/// by the predictor-corrector, second order in the substep (without friction 4e-7).
#[test]
fn torque_mode_does_not_depend_on_how_the_steps_are_cut() {
    let p = Parameters {
        mass_damping: 0.3,
        ..torque_params(2e-3, 0.05)
    };
    let torque = |t: f64| {
        let held = (t / 0.01 + 1e-9).floor() * 0.01;
        0.2 * (20.0 * held).sin()
    };
    let coarse = strain_run(&p, 1e-2, 100, torque);
    let fine = strain_run(&p, 1e-4, 10_000, torque);
    let worst = coarse
        .iter()
        .enumerate()
        .map(|(k, c)| (c - fine[100 * k + 99]).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "step cut 10 ms vs 0.1 ms: {:e} of the peak",
        worst / peak(&fine)
    );
    assert!(worst < 3e-6 * peak(&fine), "{:e}", worst / peak(&fine));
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

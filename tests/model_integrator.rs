//! The modal integrator's promises: stable at any step, independent of how an interval is cut,
//! energy-exact where the physics is, exact motor kinematics, and in agreement with an
//! independent full-order Newmark integration.

use flexible_link_piezo::model::*;
use motion_laws::{Profile, Shape};
use nalgebra::DVector;
use std::f64::consts::FRAC_PI_2;
use testkit::physics::{run, uniform_beam};

/// The Kane–Ryan–Banerjee spin-up beam (J. Guidance 10(2), 1987), length `length`.
fn kane_beam(length: f64) -> Section {
    Section {
        length,
        youngs_modulus: 6.8952e10,
        area: 7.2968e-5,
        area_moment: 8.2189e-9,
        density: 2766.67,
    }
}

/// The largest magnitude in `xs`.
fn peak(xs: &[f64]) -> f64 {
    xs.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

/// The cycloidal π/2 move of `duration` seconds (the motion crate's, as the MotionProfile FMU
/// and the demo compute it).
fn cycloidal(duration: f64) -> Profile {
    Profile::new(Shape::Cycloidal, FRAC_PI_2, duration, 0.0).expect("a valid move")
}

/// The paper's literal move: π/2 in 2.05 s.
fn paper_move() -> Profile {
    cycloidal(2.05)
}

/// A fast servo-like move that rings the link.
fn fast_move() -> Profile {
    cycloidal(0.25)
}

/// Kane, Ryan & Banerjee's spin-up (1987), θ̇(t) = (Ωs/T)(t − (T/2π) sin(2πt/T)) for t < T, then
/// Ωs: not a rest-to-rest move, so not the motion crate's; only this file's spin-up test uses it.
struct SpinUp {
    /// Ωs [rad/s].
    final_speed: f64,
    /// T [s].
    duration: f64,
}

impl SpinUp {
    /// θ̈(t) = (Ωs/T)(1 − cos(2πt/T)) for 0 ≤ t < T, else 0.
    fn acceleration(&self, t: f64) -> f64 {
        if (0.0..self.duration).contains(&t) {
            self.final_speed / self.duration
                * (1.0 - (2.0 * std::f64::consts::PI * t / self.duration).cos())
        } else {
            0.0
        }
    }
}

/// 30 s of a move, θ̈ sampled every 10 ms and held: advancing in 10 ms steps or in 0.1 ms steps
/// gives the same strains at the 10 ms points within 1e-6 of the peak.
#[test]
fn result_does_not_depend_on_how_an_interval_is_cut() {
    for mv in [paper_move(), fast_move()] {
        let held = |t: f64| mv.acceleration_at((t / 0.01 + 1e-9).floor() * 0.01);
        let p = Parameters::model_ii();
        let coarse = run(
            &mut FlexibleLink::new(&p).unwrap(),
            0.01,
            3000,
            held,
            |_| 0.0,
        );
        let fine = run(
            &mut FlexibleLink::new(&p).unwrap(),
            1e-4,
            300_000,
            held,
            |_| 0.0,
        );
        let scale = peak(&coarse);
        let worst = coarse
            .iter()
            .zip(fine.iter().skip(99).step_by(100))
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "T = {}: coarse vs fine {:e} of peak",
            mv.duration(),
            worst / scale
        );
        assert!(
            worst < 1e-6 * scale,
            "T = {}: {worst:e} of peak {scale:e}",
            mv.duration()
        );
    }
}

fn energy(beam: &Beam, integrator: &ModalIntegrator, s: &LinkState) -> f64 {
    let d = DVector::from_vec(integrator.to_physical(&s.q));
    let v = DVector::from_vec(integrator.to_physical(&s.q_dot));
    0.5 * (v.dot(&(&beam.mass * &v)) + d.dot(&(&beam.stiffness * &d)))
}

/// Some motion in every mode, largest in the lowest.
fn excited_state(link: &FlexibleLink) -> LinkState {
    let n = link.integrator().mode_count();
    LinkState {
        motor_angle: 0.0,
        motor_speed: 0.0,
        q: (0..n).map(|i| 1e-3 / (1.0 + i as f64)).collect(),
        q_dot: (0..n).map(|i| 0.05 / (1.0 + i as f64)).collect(),
    }
}

#[test]
fn undamped_free_vibration_keeps_its_energy_over_1e5_steps() {
    let p = Parameters {
        stiffness_damping: 0.0,
        ..Parameters::model_ii()
    };
    let mut link = FlexibleLink::new(&p).unwrap();
    link.set_state(excited_state(&link)).unwrap();
    let e0 = energy(link.beam(), link.integrator(), link.state());
    let mut worst: f64 = 0.0;
    for k in 0..100_000 {
        link.advance(1e-3, &Inputs::default()).unwrap();
        if k % 1000 == 999 {
            let e = energy(link.beam(), link.integrator(), link.state());
            worst = worst.max(((e - e0) / e0).abs());
        }
    }
    assert!(worst < 1e-9, "relative energy drift {worst:e}");
}

/// Damped, at rest, no input: the energy never grows, for any step from 10 µs to 1 s, on a
/// 220-element mesh whose stiffest modes are far beyond any explicit scheme's reach.
#[test]
fn stable_for_every_mode_at_any_step() {
    let p = Parameters {
        mesh_refinement: 10,
        ..Parameters::model_ii()
    };
    for h in [1e-5, 1e-3, 0.1, 1.0] {
        let mut link = FlexibleLink::new(&p).unwrap();
        link.set_state(excited_state(&link)).unwrap();
        let mut last = energy(link.beam(), link.integrator(), link.state());
        for _ in 0..200 {
            link.advance(h, &Inputs::default()).unwrap();
            let e = energy(link.beam(), link.integrator(), link.state());
            assert!(
                e.is_finite() && e <= last * (1.0 + 1e-12),
                "h = {h}: {last} -> {e}"
            );
            last = e;
        }
    }
}

/// θ and θ̇ are polynomials of t under constant θ̈ (or a θ̈ ramp): exact to rounding.
#[test]
fn motor_kinematics_are_exact() {
    let p = Parameters {
        initial_angle: 0.3,
        initial_speed: -0.2,
        ..Parameters::model_ii()
    };
    let mut link = FlexibleLink::new(&p).unwrap();
    let (a, j) = (2.5, -0.7);
    let h = 1e-3;
    for k in 0..1000 {
        let t = k as f64 * h;
        let inputs = Inputs {
            motor_acceleration: a + j * t,
            motor_acceleration_rate: j,
            ..Inputs::default()
        };
        link.advance(h, &inputs).unwrap();
    }
    let t: f64 = 1.0;
    let speed = -0.2 + a * t + j * t * t / 2.0;
    let angle = 0.3 - 0.2 * t + a * t * t / 2.0 + j * t.powi(3) / 6.0;
    let out = link.outputs(0.0);
    assert!(
        (out.motor_speed - speed).abs() < 1e-12,
        "{} vs {speed}",
        out.motor_speed
    );
    assert!(
        (out.motor_angle - angle).abs() < 1e-12,
        "{} vs {angle}",
        out.motor_angle
    );
}

/// The worst difference between the modal integrator's and a full-order Newmark integration's
/// gauge strain over the fast move's transient (0.4 s), relative to the peak, at Newmark step h.
fn newmark_difference(h: f64) -> f64 {
    let p = Parameters::model_ii();
    let mut link = FlexibleLink::new(&p).unwrap();
    let patch = PiezoPatch::new(&link.beam().mesh, (1, 2), &p);
    let mut newmark = NewmarkIntegrator::new(link.beam(), false, Some(&patch.load_shape), 0.0);
    let gauge = StrainGauge::new(
        &link.beam().mesh,
        p.gauge_position,
        p.link_thickness,
        p.gauge_element,
    );
    let steps = (0.4 / h).round() as usize;
    // the actuator joins in after the move, so both load paths are compared
    let voltage = |t: f64| if t > 0.3 { 50.0 } else { 0.0 };
    let (mut modal, mut full) = (Vec::new(), Vec::new());
    let fast = fast_move();
    for k in 0..steps {
        let t = k as f64 * h;
        let accel = fast.acceleration_at(t);
        let moment = p.piezo_constant * voltage(t);
        let inputs = Inputs {
            motor_acceleration: accel,
            actuator_voltage: voltage(t),
            ..Inputs::default()
        };
        link.advance(h, &inputs).unwrap();
        let excitation = Excitation {
            motor_acceleration: accel,
            moment_start: moment,
            moment_end: moment,
            ..Excitation::default()
        };
        newmark.step(h, &excitation);
        modal.push(link.outputs(0.0).strain);
        full.push(gauge.strain(&newmark.displacement));
    }
    assert!((link.outputs(0.0).motor_speed - newmark.motor_speed).abs() < 1e-12);
    let worst = modal
        .iter()
        .zip(&full)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    worst / peak(&modal)
}

/// The modal integrator and a full-order Newmark integration of M, C, K in nodal coordinates
/// agree within 1e-4 of the peak strain, and Newmark closes in on the modal result at its
/// second order as its step halves.
#[test]
fn modal_and_full_order_newmark_agree() {
    let (coarse, fine) = (newmark_difference(2e-5), newmark_difference(1e-5));
    eprintln!("Newmark vs modal: h = 20 µs {coarse:e}, h = 10 µs {fine:e} of peak");
    assert!(fine < 1e-4, "{fine:e} of peak");
    let order = (coarse / fine).log2();
    assert!(
        (order - 2.0).abs() < 0.3,
        "Newmark converges to the modal result at order {order}"
    );
}

/// Kane, Ryan & Banerjee's spin-up (L = 10 m, Ωs = 4 rad/s > ω1 = 1.86 rad/s, T = 15 s): with
/// geometric stiffening the tip stays bounded and settles; the softening-only model diverges.
#[test]
fn spin_up_beyond_the_first_frequency_needs_stiffening() {
    let s = kane_beam(10.0);
    let beam = uniform_beam(&s, 10);
    let spin = SpinUp {
        final_speed: 4.0,
        duration: 15.0,
    };
    let tip = sensor::deflection_row(&beam.mesh, s.length);
    let tip_at = |stiffening: bool| {
        let mut integrator = ModalIntegrator::new(&beam, Modes::at_rest(&beam), stiffening, None);
        let row = integrator.project_row(&tip);
        let n = integrator.mode_count();
        let mut state = LinkState {
            motor_angle: 0.0,
            motor_speed: 0.0,
            q: vec![0.0; n],
            q_dot: vec![0.0; n],
        };
        let h = 5e-3;
        let mut history = Vec::new();
        for k in 0..6000 {
            let excitation = Excitation {
                motor_acceleration: spin.acceleration(k as f64 * h),
                ..Excitation::default()
            };
            integrator.advance(&mut state, h, &excitation);
            history.push(row.iter().zip(&state.q).map(|(a, b)| a * b).sum::<f64>());
        }
        history
    };
    // The slow load's scale: the static tip deflection of the resting cantilever under the
    // spin-up's largest θ̈ = 2Ωs/T, 11 q₀L⁴/(120 EI) with q₀ = ρS θ̈ L.
    let q0 = s.mass_per_length() * 2.0 * spin.final_speed / spin.duration * s.length;
    let static_tip = 11.0 * q0 * s.length.powi(4) / (120.0 * s.bending_stiffness());
    let stiffened = tip_at(true);
    let p = peak(&stiffened);
    assert!(stiffened.iter().all(|v| v.is_finite()));
    assert!(
        p > 0.5 * static_tip && p < 1.5 * static_tip,
        "peak {p}, static {static_tip}"
    );
    let after = peak(&stiffened[5000..]);
    assert!(after < 0.05, "tip after the spin-up {after}");
    let softened = tip_at(false);
    let last = softened.last().unwrap();
    assert!(
        !last.is_finite() || last.abs() > 10.0,
        "softening-only tip {last}"
    );
}

/// The fast move's peak gauge strain converges under mesh refinement r = 1, 2, 4, 8 at the rate
/// of the element's nodal curvature, h².
#[test]
fn move_strain_converges_under_mesh_refinement() {
    let peaks: Vec<f64> = [1, 2, 4, 8]
        .iter()
        .map(|&r| {
            let p = Parameters {
                mesh_refinement: r,
                ..Parameters::model_ii()
            };
            let mut link = FlexibleLink::new(&p).unwrap();
            peak(&run(
                &mut link,
                1e-3,
                600,
                |t| fast_move().acceleration_at(t),
                |_| 0.0,
            ))
        })
        .collect();
    let d: Vec<f64> = peaks.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
    let rates: Vec<f64> = d.windows(2).map(|w| (w[0] / w[1]).log2()).collect();
    eprintln!("peaks {peaks:?} rates {rates:?}");
    for rate in &rates {
        assert!(
            *rate > 1.7 && *rate < 2.5,
            "peaks {peaks:?}, rates {rates:?}"
        );
    }
}

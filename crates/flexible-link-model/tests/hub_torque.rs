//! The hub torque (docs/MODEL.md, section Hub torque) against independent truths: the rigid
//! link's J·θ̈ with J by quadrature of the parameters, the root section's moment from the
//! element forces, the energy balance of a fast move, and the full-order Newmark integration.

use flexible_link_model::element::{self, GAUSS_4};
use flexible_link_model::{
    Excitation, FlexibleLink, Inputs, NewmarkIntegrator, Parameters, PiezoPatch, Preset,
};
use nalgebra::{DMatrix, DVector, Vector4};

/// θ̈ of a cycloidal rest-to-rest move of `angle` in `duration` (zero after it) and its rate.
fn cycloid(t: f64, duration: f64, angle: f64) -> (f64, f64) {
    if !(0.0..duration).contains(&t) {
        return (0.0, 0.0);
    }
    let w = 2.0 * std::f64::consts::PI / duration;
    let a = angle * w / duration;
    (a * (w * t).sin(), a * w * (w * t).cos())
}

/// J = ∫ρS x² dx straight from the parameters: composite Simpson over each uniform part
/// (clamp part, patch over the link, bare link), exact for the quadratic integrand.
fn rigid_inertia_by_quadrature(p: &Parameters, with_patch: bool) -> f64 {
    let simpson = |a: f64, b: f64, rho_s: f64| {
        let n = 64;
        let h = (b - a) / n as f64;
        let g = |x: f64| rho_s * x * x;
        let inner: f64 = (1..n)
            .map(|i| g(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (g(a) + inner + g(b)) * h / 3.0
    };
    let (c, l) = (p.clamp.length, p.total_length());
    let link = p.link.mass_per_length();
    let mut j = simpson(0.0, c, p.clamp.mass_per_length());
    if with_patch {
        let e = c + p.actuator.length;
        j += simpson(c, e, link + p.actuator.mass_per_length()) + simpson(e, l, link);
    } else {
        j += simpson(c, l, link);
    }
    j
}

fn peak(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |m, v| m.max(v.abs()))
}

/// Link and patch 1e4 times stiffer and a slow move: the hub torque is J·θ̈ within 1e-3 of
/// the peak, J by quadrature of ρS x² over the parameters (Model I and Model II).
#[test]
fn a_rigid_link_needs_j_times_the_acceleration() {
    for mut p in [Parameters::model_i(), Parameters::model_ii()] {
        p.link.youngs_modulus *= 1e4;
        p.actuator.youngs_modulus *= 1e4;
        let with_patch = p.preset == Preset::ModelII;
        let j = rigid_inertia_by_quadrature(&p, with_patch);
        let mut link = FlexibleLink::new(&p).unwrap();
        assert!((link.link_inertia() - j).abs() < 1e-12 * j);
        let (h, duration) = (1e-3, 2.0);
        let (mut torque, mut rigid) = (Vec::new(), Vec::new());
        for k in 0..2500 {
            let (a, rate) = cycloid(k as f64 * h, duration, std::f64::consts::FRAC_PI_2);
            let inputs = Inputs {
                motor_acceleration: a,
                motor_acceleration_rate: rate,
                ..Inputs::default()
            };
            link.advance(h, &inputs).unwrap();
            let end = Inputs {
                motor_acceleration: a + rate * h,
                ..Inputs::default()
            };
            torque.push(link.hub_torque(&end));
            rigid.push(j * end.motor_acceleration);
        }
        let worst = torque
            .iter()
            .zip(&rigid)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        eprintln!(
            "rigid limit {:?}: J = {j:e} kg·m², worst |τ − Jθ̈| = {:e} of the peak",
            p.preset,
            worst / peak(&rigid)
        );
        assert!(worst < 1e-3 * peak(&rigid), "{:e}", worst / peak(&rigid));
    }
}

/// The fields v, v′ at a Gauss point of element `e` for nodal values `d`.
fn field(link: &FlexibleLink, e: usize, xi: f64, d: &DVector<f64>) -> (f64, f64) {
    let mesh = &link.beam().mesh;
    let el = mesh.elements()[e];
    let local =
        Vector4::from_iterator(mesh.element_dofs(e).iter().map(|i| i.map_or(0.0, |i| d[i])));
    (
        element::shape(xi, el.length).dot(&local),
        element::slope(xi, el.length).dot(&local),
    )
}

/// The torque about the motor axis in the root section, from the clamp element's forces, and
/// the moments of the radial loads that the transverse equations do not carry.
fn root_section_torque(link: &FlexibleLink, p: &Parameters, accel: f64, moment: f64) -> f64 {
    let beam = link.beam();
    let mesh = &beam.mesh;
    let s = if p.geometric_stiffening { 1.0 } else { 0.0 };
    let state = link.state();
    let (speed, speed2) = (state.motor_speed, state.motor_speed * state.motor_speed);
    let d = DVector::from_vec(link.displacements());
    let v = DVector::from_vec(link.integrator().to_physical(&state.q_dot));
    // δ̈ from the nodal equations, not from the modal ones.
    let patch = PiezoPatch::new(mesh, (1, 2), p);
    let rhs = &beam.rotation_load * (-accel) + &patch.load_shape * moment
        - beam.damping() * &v
        - beam.stiffness_at_speed(speed, p.geometric_stiffening) * &d;
    let a = beam.mass.clone().cholesky().unwrap().solve(&rhs);
    // Centrifugal tension per unit θ̇² beyond each element, ∫ ρS x dx from its end to the tip.
    let elements = mesh.elements();
    let tension_end: Vec<f64> = (0..elements.len())
        .map(|e| {
            elements[e + 1..]
                .iter()
                .map(|n| {
                    0.5 * n.mass_per_length * ((n.x_start + n.length).powi(2) - n.x_start.powi(2))
                })
                .sum()
        })
        .collect();
    // The clamp element's end forces; row 1 is the moment on the root's ψ, which is the torque
    // about the axis (the root's shear has no lever arm at x = 0).
    let root = elements[0];
    let local = |x: &DVector<f64>| {
        Vector4::from_iterator(mesh.element_dofs(0).iter().map(|i| i.map_or(0.0, |i| x[i])))
    };
    let ke = element::stiffness(root.bending_stiffness, root.length);
    let me = element::mass(root.mass_per_length, root.length);
    let kge = element::geometric_stiffness(root.mass_per_length, 0.0, root.length, tension_end[0]);
    let ce = ke * p.stiffness_damping + me * p.mass_damping;
    let fe = element::rotation_load(root.mass_per_length, 0.0, root.length);
    let forces = ke * local(&d) + ce * local(&v) + me * local(&a) + fe * accel
        - (me - kge * s) * local(&d) * speed2;
    let bending = forces[1];
    // The radial loads (centrifugal, Euler, Coriolis) at the lever arm v, and the foreshortening
    // of the deflected beam: second order in δ, by quadrature of the FE fields.
    let mut radial = 0.0;
    for (e, el) in elements.iter().enumerate() {
        let x_end = el.x_start + el.length;
        for &(xi, w) in &GAUSS_4 {
            let x = el.x_start + xi * el.length;
            let tension = 0.5 * el.mass_per_length * (x_end * x_end - x * x) + tension_end[e];
            let (u, du) = field(link, e, xi, &d);
            let (ud, dud) = field(link, e, xi, &v);
            let rs = el.mass_per_length;
            let per_length = (rs * u * u - s * tension * du * du) * accel
                + 2.0 * speed * (rs * u * ud - s * tension * du * dud)
                + speed2 * (rs * x * u - s * tension * du);
            radial += per_length * w * el.length;
        }
    }
    bending + radial
}

/// The hub torque in modal coordinates against the root section's moment from the element
/// forces plus the radial loads' moments, mid-move and in the free vibration after it, with
/// and without stiffening, mass damping and the actuator: within 1e-9 of the rigid peak J·θ̈.
#[test]
fn the_root_section_carries_the_hub_torque() {
    for stiffening in [false, true] {
        let p = Parameters {
            geometric_stiffening: stiffening,
            mass_damping: 0.5,
            ..Parameters::model_ii()
        };
        let mut link = FlexibleLink::new(&p).unwrap();
        let (h, duration, angle): (f64, f64, f64) = (1e-4, 0.25, std::f64::consts::FRAC_PI_2);
        let scale = link.link_inertia() * angle * 2.0 * std::f64::consts::PI / duration.powi(2);
        let (mut worst, mut radial_peak) = (0.0_f64, 0.0_f64);
        for k in 0..4000 {
            let t = k as f64 * h;
            let voltage = 40.0 * (30.0 * t).sin();
            let inputs = Inputs {
                motor_acceleration: cycloid(t, duration, angle).0,
                actuator_voltage: voltage,
                ..Inputs::default()
            };
            link.advance(h, &inputs).unwrap();
            if k % 250 == 249 {
                let moment = link.actuator_moment(voltage);
                let root = root_section_torque(&link, &p, inputs.motor_acceleration, moment);
                let hub = link.hub_torque(&inputs);
                worst = worst.max((hub - root).abs());
                radial_peak = radial_peak.max(hub.abs());
            }
        }
        eprintln!(
            "stiffening {stiffening}: |τ_hub − τ_root| ≤ {:e} of J·θ̈max, peak |τ| {radial_peak:e}",
            worst / scale
        );
        assert!(worst < 1e-9 * scale, "{:e}", worst / scale);
    }
}

/// Kinetic and strain energy from the nodal matrices, J by quadrature: T + V [J].
fn energy(link: &FlexibleLink, j: f64, stiffening: bool) -> f64 {
    let beam = link.beam();
    let state = link.state();
    let d = DVector::from_vec(link.displacements());
    let v = DVector::from_vec(link.integrator().to_physical(&state.q_dot));
    let mut reduced: DMatrix<f64> = beam.mass.clone();
    if stiffening {
        reduced -= &beam.geometric_stiffness;
    }
    let w = state.motor_speed;
    let kinetic = 0.5 * w * w * (j + d.dot(&(&reduced * &d)))
        + w * beam.rotation_load.dot(&v)
        + 0.5 * v.dot(&(&beam.mass * &v));
    kinetic + 0.5 * d.dot(&(&beam.stiffness * &d))
}

/// (the power into the beam from the shaft and the actuator, the damping's dissipation) [W].
fn powers(link: &FlexibleLink, p: &Parameters, inputs: &Inputs) -> (f64, f64) {
    let beam = link.beam();
    let state = link.state();
    let v = DVector::from_vec(link.integrator().to_physical(&state.q_dot));
    let patch = PiezoPatch::new(&beam.mesh, (1, 2), p);
    let moment = link.actuator_moment(inputs.actuator_voltage);
    let supplied = link.hub_torque(inputs) * state.motor_speed + moment * patch.load_shape.dot(&v);
    // The mass-proportional drag also works on the frame's motion θ̇·x.
    let dissipated = v.dot(&(beam.damping() * &v))
        + p.mass_damping * state.motor_speed * beam.rotation_load.dot(&v);
    (supplied, dissipated)
}

/// Over a fast move and the free vibration after it, with the actuator driven, the shaft's and
/// the actuator's work equal the change of kinetic plus strain energy plus the damping's
/// dissipation, to 1e-6 of the peak energy (Simpson's rule over 50 µs steps, θ̈ and the
/// voltage linear over each step). What is left is the integrator's error, second order in the
/// step (with stiffening 1.9e-6 at 0.1 ms, 5.8e-7 at 50 µs).
#[test]
fn the_hub_torque_balances_the_energy() {
    for (stiffening, mass_damping) in [(false, 0.0), (true, 0.0), (false, 0.5), (true, 0.5)] {
        let p = Parameters {
            geometric_stiffening: stiffening,
            mass_damping,
            ..Parameters::model_ii()
        };
        let j = rigid_inertia_by_quadrature(&p, true);
        let mut link = FlexibleLink::new(&p).unwrap();
        let (h, duration, angle): (f64, f64, f64) = (5e-5, 0.25, std::f64::consts::FRAC_PI_2);
        let input = |t: f64| {
            let (a, _) = cycloid(t, duration, angle);
            Inputs {
                motor_acceleration: a,
                actuator_voltage: 60.0 * (40.0 * t).sin(),
                ..Inputs::default()
            }
        };
        let steps = 10000;
        let e0 = energy(&link, j, stiffening);
        let (mut supplied, mut dissipated) = (Vec::new(), Vec::new());
        let (mut energies, mut top) = (vec![e0], 0.0_f64);
        let record = |link: &FlexibleLink, t: f64, s: &mut Vec<f64>, d: &mut Vec<f64>| {
            let (a, b) = powers(link, &p, &input(t));
            s.push(a);
            d.push(b);
        };
        record(&link, 0.0, &mut supplied, &mut dissipated);
        for k in 0..steps {
            let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
            let (a, b) = (input(t0), input(t1));
            let inputs = Inputs {
                motor_acceleration_rate: (b.motor_acceleration - a.motor_acceleration) / h,
                actuator_voltage_rate: (b.actuator_voltage - a.actuator_voltage) / h,
                ..a
            };
            link.advance(h, &inputs).unwrap();
            record(&link, t1, &mut supplied, &mut dissipated);
            let e = energy(&link, j, stiffening);
            top = top.max(e);
            energies.push(e);
        }
        let simpson = |y: &[f64]| {
            (0..y.len() / 2)
                .map(|i| (y[2 * i] + 4.0 * y[2 * i + 1] + y[2 * i + 2]) * h / 3.0)
                .sum::<f64>()
        };
        let balance = simpson(&supplied) - simpson(&dissipated) - (energies[steps] - e0);
        let lost: f64 = simpson(&dissipated);
        eprintln!(
            "stiffening {stiffening}, β = {mass_damping}: work − dissipation − ΔE = {:e} of the \
             peak energy {top:e} J (dissipated {lost:e} J)",
            balance / top
        );
        assert!(balance.abs() < 1e-6 * top, "{:e}", balance / top);
    }
}

/// The worst difference between the modal and the full-order Newmark hub torque over the fast
/// move and the actuator's ramp after it (θ̈ and the voltage linear over each step), relative to
/// the peak, at Newmark step h. Compared as each step's mean torque, the change of angular
/// momentum over the step divided by h: Newmark's average-acceleration rule does not damp the
/// stiff modes (their amplification is −1 at ωh ≫ 1), so its δ̈ carries a sawtooth that its
/// δ̇, the average of two consecutive δ̈, does not.
fn newmark_torque_difference(h: f64) -> f64 {
    let p = Parameters::model_ii();
    let mut link = FlexibleLink::new(&p).unwrap();
    let patch = PiezoPatch::new(&link.beam().mesh, (1, 2), &p);
    let mut newmark = NewmarkIntegrator::new(link.beam(), false, Some(&patch.load_shape), 0.0);
    let voltage = |t: f64| 50.0 * ((t - 0.3) / 0.01).clamp(0.0, 1.0);
    let (mut modal, mut full) = (Vec::new(), Vec::new());
    for k in 0..(0.4 / h).round() as usize {
        let (t0, t1) = (k as f64 * h, (k + 1) as f64 * h);
        let (a, rate) = cycloid(t0, 0.25, std::f64::consts::FRAC_PI_2);
        let a1 = cycloid(t1, 0.25, std::f64::consts::FRAC_PI_2).0;
        // The chord of θ̈ over the step, continuous from step to step.
        let rate = if rate == 0.0 && a1 == 0.0 {
            0.0
        } else {
            (a1 - a) / h
        };
        let inputs = Inputs {
            motor_acceleration: a,
            motor_acceleration_rate: rate,
            actuator_voltage: voltage(t0),
            actuator_voltage_rate: (voltage(t1) - voltage(t0)) / h,
            ..Inputs::default()
        };
        let (h_modal, h_full) = (link.angular_momentum(), newmark.angular_momentum());
        link.advance(h, &inputs).unwrap();
        newmark.step(
            h,
            &Excitation {
                motor_acceleration: a,
                motor_acceleration_rate: rate,
                moment_start: p.piezo_constant * voltage(t0),
                moment_end: p.piezo_constant * voltage(t1),
            },
        );
        modal.push((link.angular_momentum() - h_modal) / h);
        full.push((newmark.angular_momentum() - h_full) / h);
    }
    let worst = modal
        .iter()
        .zip(&full)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    worst / peak(&modal)
}

/// The modal hub torque and the full-order Newmark one agree within 1e-4 of the peak, and
/// closer as the step halves (at about order 1.5 here: the cycloid's θ̈ has kinks at the
/// move's ends and the voltage ramp two more, where Newmark's rule is first order locally).
#[test]
fn modal_and_newmark_hub_torques_agree() {
    let (coarse, fine) = (
        newmark_torque_difference(2e-5),
        newmark_torque_difference(1e-5),
    );
    eprintln!("hub torque, Newmark vs modal: h = 20 µs {coarse:e}, 10 µs {fine:e} of the peak");
    assert!(fine < 1e-4, "{fine:e}");
    let order = (coarse / fine).log2();
    assert!(order > 1.2, "order {order}");
}

//! The plant's hub torque outputs through the FMI functions: link_inertia against the closed
//! form of ∫ρS x² dx, the direct dependence on motor_acceleration (the effective inertia
//! J − fᵀM⁻¹f, with M⁻¹ from the nodal mass matrix), motor_torque's rotor term, and which
//! inputs an output read after fmi2DoStep uses (docs/MODEL.md, section Hub torque).

use flexible_link_piezo::model::{FlexibleLink, Inputs, Parameters};
use flexible_link_piezo::vr;
use testkit::{Fmu, OK};

/// J of Table I's Model II, part by part: ρS (b³ − a³)/3 over the clamp part, the patch on the
/// link and the bare link.
fn table_i_inertia() -> f64 {
    let p = Parameters::model_ii();
    let cube = |a: f64, b: f64, rho_s: f64| rho_s * (b.powi(3) - a.powi(3)) / 3.0;
    let (c, e, l) = (
        p.clamp.length,
        p.clamp.length + p.actuator.length,
        p.total_length(),
    );
    let link = p.link.mass_per_length();
    cube(0.0, c, p.clamp.mass_per_length())
        + cube(c, e, link + p.actuator.mass_per_length())
        + cube(e, l, link)
}

#[test]
fn link_inertia_is_the_integral_of_rho_s_x_squared() {
    let f = Fmu::initialized();
    let j = table_i_inertia();
    let got = f.get_real(vr::LINK_INERTIA);
    assert!((got - j).abs() < 1e-14, "{got} vs {j}");
}

/// At rest, a jump of θ̈ read right after fmi2SetReal meets J − fᵀM⁻¹f, and motor_torque adds
/// hub_inertia·θ̈.
#[test]
fn the_torque_follows_a_jump_of_the_acceleration_at_once() {
    let f = Fmu::new();
    let hub_inertia = 2.5e-3;
    assert_eq!(f.initialise(&[(vr::HUB_INERTIA, hub_inertia)]), OK);
    let link = FlexibleLink::new(&Parameters::model_ii()).unwrap();
    let beam = link.beam();
    let m_inv_f = beam
        .mass
        .clone()
        .cholesky()
        .unwrap()
        .solve(&beam.rotation_load);
    let effective = table_i_inertia() - beam.rotation_load.dot(&m_inv_f);
    let accel = 40.0;
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, accel), OK);
    let tau = f.get_real(vr::HUB_TORQUE);
    // J − fᵀM⁻¹f cancels most of J: the rounding is J's, not the small difference's.
    eprintln!(
        "J = {:e}, J − fᵀM⁻¹f = {effective:e} kg·m²",
        table_i_inertia()
    );
    assert!(
        (tau - effective * accel).abs() < 1e-12 * table_i_inertia() * accel,
        "{tau} vs {}",
        effective * accel
    );
    // The elastic part's share of J is most of it: the clamp part alone moves at once.
    assert!(
        effective > 0.0 && effective < 0.5 * table_i_inertia(),
        "{effective}"
    );
    let motor = f.get_real(vr::MOTOR_TORQUE);
    assert!((motor - tau - hub_inertia * accel).abs() < 1e-15, "{motor}");
}

/// After fmi2DoStep the torque is the state at the step's end with the step's inputs; setting
/// new inputs changes it at the same time point.
#[test]
fn after_a_step_the_torque_uses_that_steps_inputs() {
    let f = Fmu::initialized();
    let mut link = FlexibleLink::new(&Parameters::model_ii()).unwrap();
    let h = 1e-3;
    for k in 0..50 {
        let inputs = Inputs {
            motor_acceleration: 30.0,
            actuator_voltage: 20.0 * k as f64,
            ..Inputs::default()
        };
        assert_eq!(
            f.set_real(vr::MOTOR_ACCELERATION, inputs.motor_acceleration),
            OK
        );
        assert_eq!(
            f.set_real(vr::ACTUATOR_VOLTAGE, inputs.actuator_voltage),
            OK
        );
        assert_eq!(f.step(k as f64 * h, h), OK);
        link.advance(h, &inputs).unwrap();
        let want = link.hub_torque(&inputs);
        assert_eq!(
            f.get_real(vr::HUB_TORQUE).to_bits(),
            want.to_bits(),
            "step {k}"
        );
    }
    let next = Inputs {
        motor_acceleration: -30.0,
        actuator_voltage: 0.0,
        ..Inputs::default()
    };
    assert_eq!(
        f.set_real(vr::MOTOR_ACCELERATION, next.motor_acceleration),
        OK
    );
    assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, 0.0), OK);
    let tau = f.get_real(vr::HUB_TORQUE);
    assert_eq!(tau.to_bits(), link.hub_torque(&next).to_bits());
    assert!(tau < 0.0, "braking needs a negative torque: {tau}");
}

/// The showcase move (systems/FlexibleLinkSystem.toml: a bang-bang quarter turn in 0.3 s, θ̈
/// averaged over each 1 ms step, Table I, no control), then 1.7 s of free vibration: the peak
/// torques, read both right after each step's inputs are set and after each step, against the
/// rigid link's J·max|θ̈| (README, section Results).
#[test]
fn showcase_move_torque() {
    let hub_inertia = 1e-3;
    let f = Fmu::new();
    assert_eq!(f.initialise(&[(vr::HUB_INERTIA, hub_inertia)]), OK);
    // Bang-bang: ±4θ/T² over each half; its mean over [t, t + h] as the motion profile gives
    // it. (This binary cannot link the motion profile's crate: its fmi2 symbols would stand in
    // for the plant's.)
    let (angle, duration) = (std::f64::consts::FRAC_PI_2, 0.3);
    let full = 4.0 * angle / (duration * duration);
    let overlap = |t: f64, h: f64, a: f64, b: f64| ((t + h).min(b) - t.max(a)).max(0.0);
    let h = 1e-3;
    let mean = |t: f64| {
        full * (overlap(t, h, 0.0, duration / 2.0) - overlap(t, h, duration / 2.0, duration)) / h
    };
    let (mut hub, mut motor, mut accel) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut read = |f: &Fmu, a: f64| {
        let tau = f.get_real(vr::HUB_TORQUE);
        hub = hub.max(tau.abs());
        motor = motor.max(f.get_real(vr::MOTOR_TORQUE).abs());
        accel = accel.max(a.abs());
    };
    for k in 0..2000 {
        let t = k as f64 * h;
        let a = mean(t);
        assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, a), OK);
        read(&f, a);
        assert_eq!(f.step(t, h), OK);
        read(&f, a);
    }
    let rigid = f.get_real(vr::LINK_INERTIA) * accel;
    eprintln!(
        "showcase: peak hub_torque {hub:.6} N·m, motor_torque (hub_inertia {hub_inertia} kg·m²) \
         {motor:.6} N·m, rigid J·θ̈ {rigid:.6} N·m at θ̈ = {accel:.4} rad/s²: {:.3}×",
        hub / rigid
    );
    // The flexible link needs more than the rigid one at its worst moment, and its motor more
    // than the link.
    assert!(hub > rigid && motor > hub, "{hub} {motor} {rigid}");
}

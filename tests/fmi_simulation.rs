//! Running the FMU as masters do: independent instances, variable steps, interpolated inputs,
//! and the paper's closed loop (P control of the voltage from the strain).

use std::f64::consts::PI;

use flexible_link_piezo::*;
use fmi_sys::fmi2::*;
use testkit::*;

/// Cycloidal profile turning the motor by `angle` in `duration`: θ̈ = (2π·angle/T²) sin(2πt/T),
/// so θ̇(T) = 0 and θ(T) = angle.
fn cycloid(t: f64, angle: f64, duration: f64) -> f64 {
    if t < duration {
        2.0 * PI * angle / (duration * duration) * (2.0 * PI * t / duration).sin()
    } else {
        0.0
    }
}

/// A 90° move in 0.5 s at 1 kHz, then 1 s of free vibration. With `kp` the voltage is
/// E = (Kp/d1)·(ε − 0) from the strain read at each communication point. Returns the strain
/// history's bits, its peak |ε| and the final motor angle.
fn move_90(f: &Fmu, kp: Option<f64>) -> (Vec<u64>, f64, f64) {
    let h = 1e-3;
    let d1 = f.get_real(vr::PIEZO_CONSTANT);
    let mut strains = Vec::new();
    let mut peak: f64 = 0.0;
    for n in 0..1500 {
        let t = n as f64 * h;
        let strain = f.get_real(vr::STRAIN);
        let voltage = kp.map_or(0.0, |kp| kp / d1 * strain);
        assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, voltage), OK);
        assert_eq!(
            f.set_real(vr::MOTOR_ACCELERATION, cycloid(t, PI / 2.0, 0.5)),
            OK
        );
        assert_eq!(f.step(t, h), OK, "{:?}", f.messages());
        let strain = f.get_real(vr::STRAIN);
        strains.push(strain.to_bits());
        peak = peak.max(strain.abs());
    }
    (strains, peak, f.get_real(vr::MOTOR_ANGLE))
}

#[test]
fn p_control_lowers_the_peak_strain_of_a_90_degree_move() {
    let (free, free_peak, free_angle) = move_90(&Fmu::initialized(), None);
    let (controlled, controlled_peak, angle) = move_90(&Fmu::initialized(), Some(600.0));
    // Residual vibration: peak |ε| once the move is over (t > 0.6 s).
    let residual = |bits: &[u64]| {
        bits[600..]
            .iter()
            .map(|&b| f64::from_bits(b).abs())
            .fold(0.0, f64::max)
    };
    // Held-constant samples of the cycloid integrate to π/2 within O(h).
    assert!((free_angle - PI / 2.0).abs() < 5e-3, "θ = {free_angle}");
    assert!((angle - PI / 2.0).abs() < 5e-3, "θ = {angle}");
    assert!(free_peak > 1e-6, "the move must bend the link: {free_peak}");
    // During the move the strain is mostly the quasi-static bending by the hub's inertial
    // load, which P control only trims (the peak drops by a few per cent); the vibration
    // left after the move is what the controller damps strongly.
    assert!(
        controlled_peak < 0.97 * free_peak,
        "peak: controlled {controlled_peak} vs free {free_peak}"
    );
    let (free_residual, controlled_residual) = (residual(&free), residual(&controlled));
    assert!(
        controlled_residual < 0.3 * free_residual,
        "residual: controlled {controlled_residual} vs free {free_residual}"
    );
}

#[test]
fn two_instances_agree_with_one_alone() {
    let (alone, _, _) = move_90(&Fmu::initialized(), Some(600.0));
    // Interleaved in one thread, step by step.
    let a = Fmu::initialized();
    let b = Fmu::initialized();
    assert_eq!(b.set_real(vr::PIEZO_CONSTANT, 3e-3), OK); // b differs; a must not notice
    let h = 1e-3;
    let mut from_a = Vec::new();
    for n in 0..1500 {
        let t = n as f64 * h;
        for (f, kp) in [(&a, 600.0), (&b, 100.0)] {
            let d1 = f.get_real(vr::PIEZO_CONSTANT);
            let e = kp / d1 * f.get_real(vr::STRAIN);
            assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, e), OK);
            assert_eq!(
                f.set_real(vr::MOTOR_ACCELERATION, cycloid(t, PI / 2.0, 0.5)),
                OK
            );
            assert_eq!(f.step(t, h), OK);
        }
        from_a.push(a.get_real(vr::STRAIN).to_bits());
    }
    assert_eq!(from_a, alone);
    // In two threads at once.
    let runs: Vec<_> = (0..2)
        .map(|_| std::thread::spawn(|| move_90(&Fmu::initialized(), Some(600.0)).0))
        .collect();
    for r in runs {
        assert_eq!(r.join().unwrap(), alone);
    }
}

#[test]
fn time_is_the_communication_point_plus_the_step() {
    let f = Fmu::initialized();
    // Steps t(n+1) − t(n) of a master's grid, not one constant, and a shortened last step.
    let grid: Vec<f64> = (0..=7).map(|n| n as f64 * 0.1).chain([0.75]).collect();
    let mut last = f64::NAN;
    for w in grid.windows(2) {
        assert_eq!(f.step(w[0], w[1] - w[0]), OK, "{:?}", f.messages());
        assert_eq!(
            unsafe { fmi2GetRealStatus(f.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last) },
            OK
        );
        assert_eq!(last, w[0] + (w[1] - w[0]));
    }
}

#[test]
fn input_derivatives_interpolate_and_a_new_value_resets_them() {
    // θ̈(t) = r·t from rest: θ̇(h) = r·h²/2 and θ(h) = r·h³/6.
    let f = Fmu::initialized();
    let (r, h) = (3.0, 0.2);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr::MOTOR_ACCELERATION, 1, &1, &r) },
        OK
    );
    assert_eq!(f.step(0.0, h), OK);
    assert!((f.get_real(vr::MOTOR_SPEED) - r * h * h / 2.0).abs() < 1e-12);
    assert!((f.get_real(vr::MOTOR_ANGLE) - r * h * h * h / 6.0).abs() < 1e-12);
    // The series continues: the input now reads r·h.
    assert!((f.get_real(vr::MOTOR_ACCELERATION) - r * h).abs() < 1e-12);

    // Setting the value again drops the derivative: θ̈ held at 2 over the next step.
    let g = Fmu::initialized();
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(g.c, &vr::MOTOR_ACCELERATION, 1, &1, &r) },
        OK
    );
    assert_eq!(g.set_real(vr::MOTOR_ACCELERATION, 2.0), OK);
    assert_eq!(g.step(0.0, h), OK);
    assert!((g.get_real(vr::MOTOR_SPEED) - 2.0 * h).abs() < 1e-12);
}

#[test]
fn inputs_set_while_instantiated_are_used() {
    let f = Fmu::new();
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, 4.0), OK);
    f.init();
    assert_eq!(f.get_real(vr::MOTOR_ACCELERATION), 4.0);
    assert_eq!(f.step(0.0, 0.5), OK);
    assert!((f.get_real(vr::MOTOR_SPEED) - 2.0).abs() < 1e-12);
}

#[test]
fn reset_returns_to_defaults() {
    let f = Fmu::new();
    assert_eq!(f.set_integer(vr::MODEL, 1), OK);
    assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, 10.0), OK);
    f.init();
    assert_eq!(f.step(0.0, 1e-3), OK);
    assert_eq!(
        f.get_real(vr::ACTUATOR_MOMENT),
        0.0,
        "Model I has no actuator"
    );
    assert_eq!(unsafe { fmi2Reset(f.c) }, OK);
    f.init();
    assert_eq!(f.get_real(vr::ACTUATOR_VOLTAGE), 0.0);
    assert_eq!(f.get_real(vr::MOTOR_SPEED), 0.0);
    let mut model = 0;
    assert_eq!(
        unsafe { fmi2GetInteger(f.c, &vr::MODEL, 1, &mut model) },
        OK
    );
    assert_eq!(model, 2);
    assert_eq!(f.step(0.0, 1e-3), OK, "time restarts at 0");
}

/// `gauge_element` and `actuator_stiffness` reach the model as the description says: for each
/// setting, a gauge on the actuator's outer node under a voltage and a hub acceleration reads
/// bit for bit what the library gives for the same parameters, and the settings differ.
#[test]
fn gauge_element_and_actuator_stiffness_reach_the_model() {
    use flexible_link_piezo::model::{FlexibleLink, GaugeElement, Parameters};
    let mut seen = Vec::new();
    for (code, which) in [
        (1, GaugeElement::Outboard),
        (2, GaugeElement::Inboard),
        (3, GaugeElement::Mean),
    ] {
        for stiff in [true, false] {
            let f = Fmu::new();
            assert_eq!(f.set_real(vr::GAUGE_POSITION, 0.061), OK);
            assert_eq!(f.set_integer(vr::GAUGE_ELEMENT, code), OK);
            assert_eq!(f.set_boolean(vr::ACTUATOR_STIFFNESS, stiff), OK);
            f.init();
            let mut link = FlexibleLink::new(&Parameters {
                gauge_position: 0.061,
                gauge_element: which,
                actuator_stiffness: stiff,
                ..Parameters::model_ii()
            })
            .unwrap();
            let mut fmu_strains = Vec::new();
            let library = testkit::physics::run(&mut link, 1e-3, 40, |_| 2.0, |_| 30.0);
            assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, 2.0), OK);
            assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, 30.0), OK);
            for k in 0..40 {
                assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK);
                fmu_strains.push(f.get_real(vr::STRAIN));
            }
            assert_eq!(
                fmu_strains, library,
                "gauge_element {code}, stiffness {stiff}"
            );
            seen.push(fmu_strains[39]);
        }
    }
    for (i, a) in seen.iter().enumerate() {
        for b in &seen[i + 1..] {
            assert_ne!(a, b, "two settings read the same strain: {seen:?}");
        }
    }
}

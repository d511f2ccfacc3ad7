//! The plant's static correction (`me_static_correction`) in process: under a static load two
//! modes and the correction give the full model's static strain and tip deflection K⁻¹F
//! (solved here by LU of the assembled stiffness), the outputs then follow the inputs
//! directly, with all modes the correction changes nothing, it follows the tunable thickness
//! and piezo constant, and Co-Simulation ignores it.

use flexible_link_piezo::model::{FlexibleLink, Parameters};
use flexible_link_piezo::*;
use fmi2_conformance::{in_process_functions, Fmu, Functions, OK};
use nalgebra::DVector;

static FUNCTIONS: Functions = in_process_functions!();

const N: usize = exchange::STATES;
const V: usize = 2 + MODAL_SLOTS;

/// A Model Exchange instance with `me_modes` and the correction on or off, in continuous-time
/// mode.
fn me(me_modes: i32, correction: bool) -> Fmu {
    let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, "static");
    assert_eq!(f.set_integer(vr::ME_MODES, me_modes), OK);
    assert_eq!(f.set_boolean(vr::ME_STATIC_CORRECTION, correction), OK);
    assert_eq!(f.initialise(&[]), OK, "{}", f.log());
    assert_eq!(f.event_iteration(), None);
    assert_eq!(f.enter_continuous_time_mode(), OK);
    f
}

/// Strain and tip deflection at states `x` and inputs (θ̈, E).
fn sensors(f: &Fmu, x: &[f64], accel: f64, volts: f64) -> [f64; 2] {
    assert_eq!(f.set_continuous_states(x), OK, "{}", f.log());
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, accel), OK);
    assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, volts), OK);
    let y = f.get_reals(&[vr::STRAIN, vr::TIP_DEFLECTION]);
    [y[0], y[1]]
}

#[test]
fn two_modes_and_the_correction_give_the_static_response() {
    // A hub acceleration and a voltage beyond the driver's limit (saturated to 150 V) held,
    // the hub at rest: the full model's static deflection K⁻¹F, F = −θ̈ f + m b.
    let (accel, volts) = (3.0, 400.0);
    let link = FlexibleLink::new(&Parameters::default()).unwrap();
    let beam = link.beam();
    let mesh = &beam.mesh;
    let (inner, outer) = mesh.actuator_span().unwrap();
    let mut b = DVector::zeros(mesh.dof_count());
    b[mesh.rotation_dof(inner).unwrap()] = -1.0;
    b[mesh.rotation_dof(outer).unwrap()] = 1.0;
    let load = &beam.rotation_load * -accel + b * link.actuator_moment(volts);
    let deflection = beam.stiffness.clone().lu().solve(&load).unwrap();
    let p = link.parameters();
    let gauge = model::StrainGauge::new(mesh, p.gauge_position, p.link_thickness, p.gauge_element);
    let strain = gauge.strain(&deflection);
    let tip = model::sensor::deflection_row(mesh, mesh.length()).dot(&deflection);

    // The two kept modes at their static values: the FMU's own equations hold them there.
    let integrator = link.integrator();
    let modal_load = integrator.shapes().transpose() * &load;
    let mut x = [0.0; N];
    for i in 0..2 {
        x[2 + i] = modal_load[i] / integrator.eigenvalues()[i];
    }
    let on = me(2, true);
    let off = me(2, false);
    for f in [&on, &off] {
        sensors(f, &x, accel, volts);
        let (status, dx) = f.derivatives(N);
        assert_eq!(status, OK);
        for i in 0..2 {
            let force = modal_load[i].abs();
            assert!(
                dx[V + i].abs() <= 1e-12 * force,
                "mode {}: {}",
                i + 1,
                dx[V + i]
            );
        }
    }
    let [s_on, t_on] = sensors(&on, &x, accel, volts);
    let [s_off, _] = sensors(&off, &x, accel, volts);
    let gap = |a: f64, b: f64| (a - b).abs() / b.abs();
    println!(
        "static strain {strain:e}: two modes {:.2e} off, corrected {:.1e}; tip {:.1e}",
        gap(s_off, strain),
        gap(s_on, strain),
        gap(t_on, tip)
    );
    assert!(gap(s_on, strain) <= 1e-9 && gap(t_on, tip) <= 1e-9);
    assert!(
        gap(s_off, strain) > 1.0,
        "two modes alone miss the local bending"
    );
}

#[test]
fn the_corrected_outputs_follow_the_inputs_directly() {
    // At fixed states a change of θ̈ or of the voltage moves strain and tip deflection at once
    // (the dependencies the description declares), the voltage only inside the driver's limits.
    let f = me(10, true);
    let x = [0.0; N];
    let base = sensors(&f, &x, 0.0, 0.0);
    assert_eq!(base, [0.0, 0.0]);
    let accel = sensors(&f, &x, 5.0, 0.0);
    let volts = sensors(&f, &x, 0.0, 100.0);
    for k in 0..2 {
        assert!(
            accel[k] != 0.0 && volts[k] != 0.0,
            "{k}: {accel:?} {volts:?}"
        );
    }
    assert_eq!(sensors(&f, &x, 0.0, 400.0), sensors(&f, &x, 0.0, 150.0));
    let off = me(10, false);
    assert_eq!(sensors(&off, &x, 5.0, 100.0), [0.0, 0.0]);
}

#[test]
fn with_all_modes_the_correction_changes_nothing() {
    let on = me(MODAL_SLOTS as i32, true);
    let off = me(MODAL_SLOTS as i32, false);
    let mut x = [0.0; N];
    x[1] = 2.0;
    for i in 0..MODAL_SLOTS {
        x[2 + i] = 1e-7 / (i + 1) as f64;
    }
    assert_eq!(sensors(&on, &x, 4.0, 120.0), sensors(&off, &x, 4.0, 120.0));
}

#[test]
fn co_simulation_ignores_the_correction() {
    // Every mode is integrated in Co-Simulation: the parameter changes no output, bit for bit.
    let run = |correction: bool| {
        let f = Fmu::instantiate(&FUNCTIONS, GUID, "cs");
        assert_eq!(f.set_boolean(vr::ME_STATIC_CORRECTION, correction), OK);
        assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, 80.0), OK);
        f.init();
        let mut rows = Vec::new();
        for k in 0..50 {
            assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, 20.0), OK);
            assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK);
            rows.push(f.get_reals(&[vr::STRAIN, vr::TIP_DEFLECTION]));
        }
        rows
    };
    assert_eq!(run(true), run(false));
}

#[test]
fn a_retuned_thickness_or_piezo_constant_retunes_the_correction() {
    // The strain's gains are proportional to the link thickness (the gauge reads h/2 times
    // the curvature) and the voltage's to d1: both tunable, so the correction follows them.
    let f = me(4, true);
    let x = [0.0; N];
    let [strain_a, tip_a] = sensors(&f, &x, 5.0, 0.0);
    let [strain_v, tip_v] = sensors(&f, &x, 0.0, 100.0);
    let h = f.get_real(vr::LINK_THICKNESS);
    let d1 = f.get_real(vr::PIEZO_CONSTANT);
    // Tunable parameters change in event mode.
    assert_eq!(f.enter_event_mode(), OK);
    assert_eq!(f.set_real(vr::LINK_THICKNESS, 2.0 * h), OK, "{}", f.log());
    assert_eq!(f.set_real(vr::PIEZO_CONSTANT, 3.0 * d1), OK, "{}", f.log());
    assert_eq!(f.event_iteration(), None);
    assert_eq!(f.enter_continuous_time_mode(), OK);
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs();
    let [s, t] = sensors(&f, &x, 5.0, 0.0);
    assert!(close(s, 2.0 * strain_a) && close(t, tip_a), "{s:e} {t:e}");
    let [s, t] = sensors(&f, &x, 0.0, 100.0);
    assert!(
        close(s, 6.0 * strain_v) && close(t, 3.0 * tip_v),
        "{s:e} {t:e}"
    );
}

//! The plant in Model Exchange, in process: its states integrated by RK4 against its own
//! Co-Simulation steps on the cycloidal move (the same θ̈ in both, held over each 1 ms), the
//! saturated moment pair, the inactive modal slots, the refusals (torque mode, a diverged
//! state), an FMU state and the softening warning.

use std::f64::consts::FRAC_PI_2;

use flexible_link_piezo::*;
use fmi2_conformance::{in_process_functions, Fmu, Functions, ERROR, OK};
use fmi2_export::fmi_sys::fmi2::fmi2Type_fmi2ModelExchange;
use motion_laws::{Profile, Shape};

static FUNCTIONS: Functions = in_process_functions!();

/// θ, θ̇ and the slots of q and q̇.
const N: usize = flexible_link_piezo::exchange::STATES;
/// Where the slots of q̇ start in the state vector.
const V: usize = 2 + MODAL_SLOTS;
/// The communication step of the Co-Simulation run and the input's sampling [s].
const H: f64 = 1e-3;

/// A Model Exchange instance initialised with `me_modes`, in continuous-time mode at t = 0.
fn me(name: &str, me_modes: i32) -> Fmu {
    me_with(name, me_modes, |_| {})
}

/// [`me`], with `setup` called on the instance before it is initialised.
fn me_with(name: &str, me_modes: i32, setup: impl Fn(&Fmu)) -> Fmu {
    let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, name);
    assert_eq!(f.set_integer(vr::ME_MODES, me_modes), OK);
    setup(&f);
    assert_eq!(f.initialise(&[]), OK, "{}", f.log());
    assert_eq!(f.event_iteration(), None, "the plant has no time events");
    assert_eq!(f.enter_continuous_time_mode(), OK);
    f
}

/// ẋ at (t, x) with θ̈ = `accel`.
fn rates(f: &Fmu, t: f64, x: &[f64], accel: f64) -> Vec<f64> {
    assert_eq!(f.set_time(t), OK);
    assert_eq!(f.set_continuous_states(x), OK, "{}", f.log());
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, accel), OK);
    let (status, dx) = f.derivatives(N);
    assert_eq!(status, OK, "{}", f.log());
    dx
}

/// Sets a case's stiffening and the voltage held through the run, before initialisation.
fn configure(f: &Fmu, stiffening: bool, voltage: f64) {
    assert_eq!(f.set_boolean(vr::GEOMETRIC_STIFFENING, stiffening), OK);
    assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, voltage), OK);
}

#[test]
fn rk4_on_the_states_follows_co_simulation_on_the_cycloidal_move() {
    // The paper's model, then with stiffening: within 1e-4 of the peak strain, the ten
    // modes' truncation (2.1e-5 and 2.3e-5 measured).
    for stiffening in [false, true] {
        let strain_gap = rk4_against_co_simulation(stiffening, 0.0);
        assert!(
            strain_gap <= 1e-4,
            "stiffening {stiffening}: {strain_gap:e}"
        );
    }
    // A voltage beyond the driver's 150 V, held: both interfaces saturate it (unsaturated, the
    // moment would be 2.7 times Co-Simulation's). The actuator's moment pair bends the beam
    // locally, near the gauge, where ten modes leave 6.3e-2 of the peak strain out
    // (docs/MODEL.md, section Model Exchange).
    let (strain_gap, settled) = rk4_against_co_simulation_with(false, 400.0, false);
    assert!(strain_gap <= 0.1, "400 V: {strain_gap:e}");
    // The static correction adds the left-out modes' static response to the saturated
    // voltage: from 0.1 s on, once the kept modes have settled, it removes the gap; at the
    // voltage's step at t = 0 the beam has not moved yet and it cannot (docs/MODEL.md, section
    // Static correction).
    let (whole, corrected) = rk4_against_co_simulation_with(false, 400.0, true);
    println!("400 V from 0.1 s on: {settled:.2e} plain, {corrected:.2e} corrected ({whole:.2e} over the run)");
    assert!(settled >= 1e-2, "{settled:e}");
    assert!(corrected <= 1e-6, "{corrected:e}");
}

/// The largest strain gap of an RK4 run of the states against Co-Simulation, over the peak
/// strain; asserts the tip deflection's and θ's agreement.
fn rk4_against_co_simulation(stiffening: bool, voltage: f64) -> f64 {
    rk4_against_co_simulation_with(stiffening, voltage, false).0
}

/// [`rk4_against_co_simulation`] with or without `me_static_correction`: the strain gap over
/// the run and from 0.1 s on.
fn rk4_against_co_simulation_with(stiffening: bool, voltage: f64, correction: bool) -> (f64, f64) {
    let case = format!("stiffening {stiffening}, {voltage} V, correction {correction}");
    let profile = Profile::new(Shape::Cycloidal, FRAC_PI_2, 0.5, 0.0).expect("a valid move");
    let steps = 600; // 0.6 s: the move and the ring-down after it.
    let a: Vec<f64> = (0..=steps)
        .map(|k| profile.acceleration_at(k as f64 * H))
        .collect();
    let outputs = [vr::STRAIN, vr::TIP_DEFLECTION, vr::MOTOR_ANGLE];

    let cs = Fmu::instantiate(&FUNCTIONS, GUID, "cs");
    configure(&cs, stiffening, voltage);
    cs.init();
    let mut cs_rows = vec![cs.get_reals(&outputs)];
    for (k, &ak) in a.iter().enumerate().take(steps) {
        assert_eq!(cs.set_real(vr::MOTOR_ACCELERATION, ak), OK);
        assert_eq!(cs.step(k as f64 * H, H), OK, "{}", cs.log());
        cs_rows.push(cs.get_reals(&outputs));
    }

    // RK4 with 20 steps per input segment: h ω is 0.75 for the tenth mode (ω ≈ 1.5e4
    // rad/s), inside RK4's stability, and its error is far below the truncation's.
    let f = me_with("rk4", 10, |f| {
        configure(f, stiffening, voltage);
        assert_eq!(f.set_boolean(vr::ME_STATIC_CORRECTION, correction), OK);
    });
    let (_, mut x) = f.continuous_states(N);
    let sub = 20;
    let h = H / sub as f64;
    let mut worst = [0.0f64; 3];
    let mut settled = 0.0f64;
    for k in 0..steps {
        for j in 0..sub {
            let t = k as f64 * H + j as f64 * h;
            let add = |x: &[f64], d: &[f64], s: f64| -> Vec<f64> {
                x.iter().zip(d).map(|(x, d)| x + s * d).collect()
            };
            let k1 = rates(&f, t, &x, a[k]);
            let k2 = rates(&f, t + h / 2.0, &add(&x, &k1, h / 2.0), a[k]);
            let k3 = rates(&f, t + h / 2.0, &add(&x, &k2, h / 2.0), a[k]);
            let k4 = rates(&f, t + h, &add(&x, &k3, h), a[k]);
            for i in 0..N {
                x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
            }
        }
        assert_eq!(f.set_time((k + 1) as f64 * H), OK);
        assert_eq!(f.set_continuous_states(&x), OK);
        let row = f.get_reals(&outputs);
        for (w, (me, cs)) in worst.iter_mut().zip(row.iter().zip(&cs_rows[k + 1])) {
            *w = w.max((me - cs).abs());
        }
        if k + 1 >= 100 {
            settled = settled.max((row[0] - cs_rows[k + 1][0]).abs());
        }
    }
    let peak = |i: usize| cs_rows.iter().map(|r| r[i].abs()).fold(0.0, f64::max);
    assert!(peak(0) > 1e-5, "{case}: the move bends the link");
    println!(
        "{case}: strain gap {:.2e} of the peak, tip {:.2e}, angle {:.1e} rad",
        worst[0] / peak(0),
        worst[1] / peak(1),
        worst[2]
    );
    let tip = if voltage == 0.0 { 1e-4 } else { 1e-3 };
    assert!(worst[1] <= tip * peak(1), "{case}: tip");
    assert!(worst[2] <= 1e-9, "{case}: motor angle");
    (worst[0] / peak(0), settled / peak(0))
}

#[test]
fn the_modal_forcing_is_the_saturated_moment_pair() {
    // At rest (q = q' = 0, no hub motion) q'' is the moment pair alone: linear in the voltage
    // up to the driver's limit, the limit's beyond it.
    let f = me("moment", 10);
    let at = |volts: f64| {
        assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, volts), OK);
        rates(&f, 0.0, &[0.0; N], 0.0)
    };
    let (d50, d100, d150, d400) = (at(50.0), at(100.0), at(150.0), at(400.0));
    assert!(d100[V].abs() > 0.0, "the actuator loads mode 1");
    for i in V..N {
        assert!(
            (d100[i] - 2.0 * d50[i]).abs() <= 1e-12 * d100[i].abs(),
            "state {i}"
        );
        assert_eq!(d400[i], d150[i], "state {i}: saturated at 150 V");
    }
}

#[test]
fn all_modes_give_every_mode_the_model_s_equations() {
    // me_modes = 44 keeps every mode of the default mesh. With stiffening, which couples
    // every mode to every other, q'' of the states is the physics crate's full-state modal
    // acceleration (the one Co-Simulation's locals read), a second evaluation of the same
    // equations: to rounding of the largest term, ω²q.
    let f = me_with("all", MODAL_SLOTS as i32, |f| configure(f, true, 80.0));
    let params = model::Parameters {
        geometric_stiffening: true,
        ..model::Parameters::default()
    };
    let link = model::FlexibleLink::new(&params).unwrap();
    assert_eq!(
        link.integrator().mode_count(),
        MODAL_SLOTS,
        "44 = all modes"
    );
    let mut x = [0.0; N];
    x[0] = 0.2;
    x[1] = 3.0;
    for i in 0..MODAL_SLOTS {
        x[2 + i] = 1e-7 / (i + 1) as f64;
        x[V + i] = -1e-5 / (i + 1) as f64;
    }
    let dx = rates(&f, 0.1, &x, 7.0);
    let state = model::LinkState {
        motor_angle: x[0],
        motor_speed: x[1],
        q: x[2..V].to_vec(),
        q_dot: x[V..].to_vec(),
    };
    let expected = link
        .integrator()
        .modal_acceleration(&state, 7.0, link.actuator_moment(80.0));
    let omega2 = link.integrator().eigenvalues();
    for i in 0..MODAL_SLOTS {
        assert_eq!(dx[2 + i], x[V + i], "q' of mode {}", i + 1);
        let scale = omega2[i] * x[2 + i].abs();
        assert!(
            (dx[V + i] - expected[i]).abs() <= 1e-12 * scale,
            "mode {}: {} against {}",
            i + 1,
            dx[V + i],
            expected[i]
        );
    }
}

#[test]
fn slots_past_me_modes_stay_zero_with_zero_derivative() {
    let three = me("three", 3);
    let ten = me("ten", 10);
    let mut x = [0.0; N];
    x[1] = 2.0;
    for i in 0..10 {
        x[2 + i] = 1e-6 / (i + 1) as f64;
        x[V + i] = 1e-4 / (i + 1) as f64;
    }
    let d3 = rates(&three, 0.1, &x, 5.0);
    let d10 = rates(&ten, 0.1, &x, 5.0);
    let (_, x3) = three.continuous_states(N);
    for i in 3..10 {
        assert_eq!((x3[2 + i], x3[V + i]), (0.0, 0.0), "slot {}", i + 1);
        assert_eq!((d3[2 + i], d3[V + i]), (0.0, 0.0), "slot {}", i + 1);
        let q = three.get_real(1001 + i as u32);
        assert_eq!(q, 0.0, "modal_displacement[{}]", i + 1);
    }
    // Without stiffening the modes are uncoupled: an active mode's rate is the same with
    // three modes kept as with ten, and so are θ̇ and θ̈.
    for i in [0, 1, 2, V, V + 1, V + 2] {
        assert_eq!(d3[i], d10[i], "state {i}");
    }
    assert_eq!(d3[1], 5.0);
    assert_eq!(three.get_real(vr::DER_MOTOR_SPEED_), 5.0);
    assert_eq!(three.get_real(1201), d3[V], "der(modal_velocity[1])");
}

#[test]
fn torque_mode_and_me_modes_out_of_range_are_refused() {
    let f = Fmu::try_instantiate_as(
        &FUNCTIONS,
        fmi2Type_fmi2ModelExchange,
        "torque",
        GUID,
        c"",
        false,
    )
    .unwrap();
    assert_eq!(f.set_integer(vr::HUB_DRIVE, 2), OK);
    assert_eq!(f.initialise(&[]), ERROR);
    assert!(f.log().contains("hub_drive = 2"), "{}", f.log());
    assert_eq!(f.set_integer(vr::ME_MODES, 45), ERROR, "max is 44");
    assert_eq!(f.set_integer(vr::ME_MODES, 0), ERROR, "min is 1");
}

#[test]
fn more_modes_than_the_mesh_has_are_refused_at_initialisation() {
    // Model I's mesh has 12 modes: 12 is all of them, 13 is refused, naming me_modes and 13.
    for (me_modes, status) in [(12, OK), (13, ERROR)] {
        let f = Fmu::instantiate_model_exchange(&FUNCTIONS, GUID, "model I");
        assert_eq!(f.set_integer(vr::MODEL, 1), OK);
        assert_eq!(f.set_integer(vr::ME_MODES, me_modes), OK);
        assert_eq!(f.initialise(&[]), status, "{me_modes}: {}", f.log());
        if status == ERROR {
            assert!(
                f.log()
                    .contains("fmi2ExitInitializationMode: me_modes = 13")
                    && f.log().contains("only 12 modes"),
                "{}",
                f.log()
            );
        }
    }
}

#[test]
fn a_diverged_state_fails_as_the_co_simulation_step_does() {
    let f = me("diverged", 10);
    let mut x = [0.0; N];
    x[2] = 1.0; // far beyond a tip deflection of the link's length
    assert_eq!(f.set_continuous_states(&x), ERROR);
    assert!(
        f.log().contains("fmi2SetContinuousStates") && f.log().contains("tip deflection"),
        "{}",
        f.log()
    );
}

#[test]
fn an_fmu_state_keeps_the_continuous_states() {
    let f = me("state", 10);
    let mut x = [0.0; N];
    x[0] = 0.3;
    x[1] = 1.5;
    x[2] = 1e-5;
    x[V] = -2e-4;
    assert_eq!(f.set_continuous_states(&x), OK);
    let s = f.get_state();
    let moved = [0.0; N];
    assert_eq!(f.set_continuous_states(&moved), OK);
    assert_eq!(f.set_state(s), OK, "{}", f.log());
    assert_eq!(f.continuous_states(N).1, x.to_vec());
    f.free_state(s);
}

#[test]
fn the_softening_warning_comes_once_at_an_accepted_integrator_step() {
    let f = me("soft", 10);
    let omega1 = 2.0 * std::f64::consts::PI * f.get_real(vr::NATURAL_FREQUENCY_1);
    let warnings = || {
        f.messages()
            .into_iter()
            .filter(|m| m.level == log::Level::Warn)
            .map(|m| m.text)
            .collect::<Vec<_>>()
    };
    let mut x = [0.0; N];
    x[1] = 0.8 * omega1; // outside the 10 % margin: no warning
    assert_eq!(f.set_time(0.2), OK);
    assert_eq!(f.set_continuous_states(&x), OK);
    assert_eq!(f.completed_integrator_step(), (OK, false));
    assert!(warnings().is_empty(), "{:?}", warnings());
    x[1] = 0.95 * omega1;
    assert_eq!(f.set_time(0.25), OK);
    assert_eq!(f.set_continuous_states(&x), OK);
    assert_eq!(f.completed_integrator_step(), (OK, false), "never an event");
    assert_eq!(f.completed_integrator_step(), (OK, false));
    let w = warnings();
    assert_eq!(w.len(), 1, "once: {w:?}");
    assert!(
        w[0].contains("at t = 0.25 s") && w[0].contains("mode 1"),
        "{w:?}"
    );
}

/// In Co-Simulation the modal locals read the state the step left, one slot at a time, and
/// der(modal_velocity[k]) is mode k's rate there: the same as Model Exchange's derivative at
/// that state and those inputs, with stiffening (each slot's rate a row of G q) and a held
/// voltage, for all 44 modes.
#[test]
fn co_simulation_locals_are_the_state_and_rates_model_exchange_sees() {
    let (accel, voltage) = (40.0, 60.0);
    let cs = Fmu::instantiate(&FUNCTIONS, GUID, "locals");
    configure(&cs, true, voltage);
    cs.init();
    assert_eq!(cs.set_real(vr::MOTOR_ACCELERATION, accel), OK);
    let steps = 150;
    for k in 0..steps {
        assert_eq!(cs.step(k as f64 * H, H), OK, "{}", cs.log());
    }
    let slots = |base: u32| -> Vec<f64> {
        (1..=MODAL_SLOTS as u32)
            .map(|k| cs.get_real(base + k))
            .collect()
    };
    let (q, q_dot, rates_cs) = (slots(1000), slots(1100), slots(1200));
    let mut x = [0.0; N];
    x[0] = cs.get_real(vr::MOTOR_ANGLE);
    x[1] = cs.get_real(vr::MOTOR_SPEED);
    x[2..V].copy_from_slice(&q);
    x[V..].copy_from_slice(&q_dot);
    assert!(x[1] > 5.0, "the hub turns fast enough to stiffen: {}", x[1]);
    assert!(q.iter().all(|&v| v != 0.0), "every mode moved: {q:?}");

    let me = me_with("locals-me", MODAL_SLOTS as i32, |f| {
        configure(f, true, voltage)
    });
    let dx = rates(&me, steps as f64 * H, &x, accel);
    for i in 0..MODAL_SLOTS {
        let scale = dx[V + i].abs().max(1e-300);
        assert!(
            (rates_cs[i] - dx[V + i]).abs() <= 1e-12 * scale,
            "mode {}: Co-Simulation {} against Model Exchange {}",
            i + 1,
            rates_cs[i],
            dx[V + i]
        );
    }
}

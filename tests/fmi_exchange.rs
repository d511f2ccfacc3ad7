//! The plant in Model Exchange, in process: its states integrated by RK4 against its own
//! Co-Simulation steps on the cycloidal move (the same θ̈ in both, held over each 1 ms), the
//! inactive modal slots, the refusals (torque mode, a diverged state) and the FMU state.

use std::f64::consts::FRAC_PI_2;

use flexible_link_piezo::*;
use fmi2_conformance::{in_process_functions, Fmu, Functions, ERROR, OK};
use fmi2_export::fmi_sys::fmi2::fmi2Type_fmi2ModelExchange;
use motion_laws::{Profile, Shape};

static FUNCTIONS: Functions = in_process_functions!();

/// θ, θ̇ and ten slots each of q and q̇.
const N: usize = 22;
/// The communication step of the Co-Simulation run and the input's sampling [s].
const H: f64 = 1e-3;

/// A Model Exchange instance initialised with `me_modes`, in continuous-time mode at t = 0.
fn me(name: &str, me_modes: i32) -> Fmu {
    let f = Fmu::try_instantiate_as(
        &FUNCTIONS,
        fmi2Type_fmi2ModelExchange,
        name,
        GUID,
        c"",
        false,
    )
    .unwrap_or_else(|log| panic!("{log:?}"));
    assert_eq!(f.set_integer(vr::ME_MODES, me_modes), OK);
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

#[test]
fn rk4_on_the_states_follows_co_simulation_on_the_cycloidal_move() {
    let profile = Profile::new(Shape::Cycloidal, FRAC_PI_2, 0.5, 0.0).expect("a valid move");
    let steps = 600; // 0.6 s: the move and the ring-down after it.
    let a: Vec<f64> = (0..=steps)
        .map(|k| profile.acceleration_at(k as f64 * H))
        .collect();
    let outputs = [vr::STRAIN, vr::TIP_DEFLECTION, vr::MOTOR_ANGLE];

    let cs = Fmu::instantiate(&FUNCTIONS, GUID, "cs");
    cs.init();
    let mut cs_rows = vec![cs.get_reals(&outputs)];
    for (k, &ak) in a.iter().enumerate().take(steps) {
        assert_eq!(cs.set_real(vr::MOTOR_ACCELERATION, ak), OK);
        assert_eq!(cs.step(k as f64 * H, H), OK, "{}", cs.log());
        cs_rows.push(cs.get_reals(&outputs));
    }

    // RK4 with 20 steps per input segment: h ω is 0.75 for the tenth mode (ω ≈ 1.5e4
    // rad/s), inside RK4's stability, and its error is far below the truncation's.
    let f = me("rk4", 10);
    let (_, mut x) = f.continuous_states(N);
    let sub = 20;
    let h = H / sub as f64;
    let mut worst = [0.0f64; 3];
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
    }
    let peak = |i: usize| cs_rows.iter().map(|r| r[i].abs()).fold(0.0, f64::max);
    assert!(peak(0) > 1e-5, "the move bends the link");
    // Ten modes against every mode: docs/MODEL.md measures the truncation below 1e-4.
    assert!(
        worst[0] <= 1e-4 * peak(0),
        "strain: {} of {}",
        worst[0],
        peak(0)
    );
    assert!(
        worst[1] <= 1e-4 * peak(1),
        "tip: {} of {}",
        worst[1],
        peak(1)
    );
    assert!(worst[2] <= 1e-9, "motor angle: {}", worst[2]);
}

#[test]
fn slots_past_me_modes_stay_zero_with_zero_derivative() {
    let three = me("three", 3);
    let ten = me("ten", 10);
    let mut x = [0.0; N];
    x[1] = 2.0;
    for i in 0..10 {
        x[2 + i] = 1e-6 / (i + 1) as f64;
        x[12 + i] = 1e-4 / (i + 1) as f64;
    }
    let d3 = rates(&three, 0.1, &x, 5.0);
    let d10 = rates(&ten, 0.1, &x, 5.0);
    let (_, x3) = three.continuous_states(N);
    for i in 3..10 {
        assert_eq!((x3[2 + i], x3[12 + i]), (0.0, 0.0), "slot {}", i + 1);
        assert_eq!((d3[2 + i], d3[12 + i]), (0.0, 0.0), "slot {}", i + 1);
        let q = three.get_real(1001 + i as u32);
        assert_eq!(q, 0.0, "modal_displacement[{}]", i + 1);
    }
    // Without stiffening the modes are uncoupled: an active mode's rate is the same with
    // three modes kept as with ten, and so are θ̇ and θ̈.
    for i in [0, 1, 2, 12, 13, 14] {
        assert_eq!(d3[i], d10[i], "state {i}");
    }
    assert_eq!(d3[1], 5.0);
    assert_eq!(three.get_real(vr::DER_MOTOR_SPEED_), 5.0);
    assert_eq!(three.get_real(1021), d3[12], "der(modal_velocity[1])");
}

#[test]
fn torque_mode_and_too_many_modes_are_refused_at_initialisation() {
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
    assert_eq!(f.set_integer(vr::ME_MODES, 11), ERROR, "max is 10");
    assert_eq!(f.set_integer(vr::ME_MODES, 0), ERROR, "min is 1");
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
    x[12] = -2e-4;
    assert_eq!(f.set_continuous_states(&x), OK);
    let s = f.get_state();
    let moved = [0.0; N];
    assert_eq!(f.set_continuous_states(&moved), OK);
    assert_eq!(f.set_state(s), OK, "{}", f.log());
    assert_eq!(f.continuous_states(N).1, x.to_vec());
    f.free_state(s);
}

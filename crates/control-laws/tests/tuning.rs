//! The tuning, measured with the plant in the loop (Table I values, 90° bang-bang move in
//! 0.3 s, 1 kHz, |E| ≤ 150 V, d1 = 1e-3 N·m/V). The targets are the specification, so they are
//! asserted; `cargo test -p control-laws --test tuning -- --nocapture` prints the
//! whole table.

mod common;

use common::*;
use control_laws::{ControllerParameters, Law};
use flexible_link_model::Parameters;
use std::f64::consts::PI;

/// The PPF rule: ωf at the plant's first natural frequency, then ζf and Gp from a sweep of the
/// sampled loop (ζf ∈ 0.1…1, Gp ∈ 30…12000 N·m): ζf = 0.5 and Gp = 2000 give ζ1 > 0.2 with
/// the peak strain still under 500 µε (larger gains saturate the driver during the move and
/// raise the peak).
fn ppf(plant: &Parameters, gain_factor: f64) -> ControllerParameters {
    ControllerParameters {
        law: Law::PositivePositionFeedback,
        ppf_frequency: first_frequency(plant),
        ppf_damping: 0.5,
        ppf_gain: 2000.0 * gain_factor,
        ..ControllerParameters::default()
    }
}

/// The best strain-rate tuning found (corner 20 Hz, ζc = 0.7, Kd ∈ 2…40 N·m·s; a corner of
/// 40 Hz or more lets the loop destabilise higher modes at Kd ≥ 10–20).
fn strain_rate(gain_factor: f64) -> ControllerParameters {
    ControllerParameters {
        law: Law::StrainRate,
        differentiator_frequency: 20.0,
        differentiator_damping: 0.7,
        rate_gain: 20.0 * gain_factor,
        ..ControllerParameters::default()
    }
}

fn proportional(kp: f64) -> ControllerParameters {
    ControllerParameters {
        law: Law::Proportional,
        proportional_gain: kp,
        ..ControllerParameters::default()
    }
}

/// One row of the table.
struct Figures {
    zeta_eig: f64,
    radius: f64,
    zeta_log: Option<f64>,
    zeta_log_small: Option<f64>,
    peak: f64,
    settling: f64,
    rms: f64,
    peak_voltage: f64,
}

fn measure(plant: &Parameters, c: Option<&ControllerParameters>, delay: usize) -> Figures {
    let f1 = first_frequency(plant);
    let run = simulate(plant, c, &bang_bang_move(), 25.0, delay);
    // The same move at 1/100 of the angle keeps the driver out of saturation: the loop is
    // then linear and its log decrement must agree with the eigenvalues.
    let small = motion_laws::Profile::new(motion_laws::Shape::BangBang, PI / 200.0, 0.3, 0.0)
        .expect("move");
    let small_run = simulate(plant, c, &small, 6.0, delay);
    let (zeta_eig, radius) = match c {
        Some(c) => {
            let a = closed_loop_matrix(plant, c, delay);
            (mode1_damping(&a, f1), loop_poles(&a).1)
        }
        None => (f64::NAN, f64::NAN),
    };
    Figures {
        zeta_eig,
        radius,
        zeta_log: run.log_decrement_damping(8),
        zeta_log_small: small_run.log_decrement_damping(8),
        peak: run.peak(),
        settling: run.settling_time(),
        rms: run.residual_rms(),
        peak_voltage: run.peak_voltage(),
    }
}

fn print(name: &str, f: &Figures) {
    let z = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.3}"));
    println!(
        "{name:<34} {:>7.3} {:>9.6} {:>7} {:>7} {:>7.1} {:>7.3} {:>7.1} {:>5.0}",
        f.zeta_eig,
        f.radius,
        z(f.zeta_log),
        z(f.zeta_log_small),
        f.peak * 1e6,
        f.settling,
        f.rms * 1e6,
        f.peak_voltage
    );
}

#[test]
fn ppf_meets_the_targets_and_the_other_laws_are_measured() {
    println!(
        "{:<34} {:>7} {:>9} {:>7} {:>7} {:>7} {:>7} {:>7} {:>5}",
        "loop", "ζ1 eig", "|z|max", "ζ1 log", "ζ1 lin", "peak µε", "Ts2% s", "rms µε", "|E|V"
    );
    let table = table_i();
    let open = measure(&table, None, 0);
    print("open loop, Table I", &open);
    // The open loop's own damping, as a check of the measurement: ζ1 = α·ω1/2.
    let zeta_open = table.stiffness_damping * 2.0 * PI * first_frequency(&table) / 2.0;
    let zeta_log = open.zeta_log.expect("open loop rings");
    assert!(
        (zeta_log - zeta_open).abs() < 0.02 * zeta_open,
        "{zeta_log}"
    );

    for delay in [0, 1] {
        let f = measure(&table, Some(&ppf(&table, 1.0)), delay);
        print(&format!("PPF, Table I, delay {delay}"), &f);
        assert!(f.radius < 1.0);
        assert!(f.zeta_eig >= 0.20, "ζ1 = {}", f.zeta_eig);
        assert!(f.settling <= 1.0, "settling {}", f.settling);
        assert!(f.rms <= 90e-6, "rms {}", f.rms);
        assert!(f.peak <= 500e-6, "peak {}", f.peak);
        let lin = f.zeta_log_small.expect("rings");
        assert!(lin > 0.15, "linear-regime log decrement {lin}");
        // 6 dB of gain margin: twice the gain is still stable, in the eigenvalues and in time.
        let f2 = measure(&table, Some(&ppf(&table, 2.0)), delay);
        print(&format!("PPF ×2 gain, Table I, delay {delay}"), &f2);
        assert!(
            f2.radius < 1.0,
            "2× gain, delay {delay}: |z| = {}",
            f2.radius
        );
        assert!(f2.settling < 2.0);
    }

    let cal = calibrated();
    let open_cal = measure(&cal, None, 0);
    print("open loop, calibrated Iz", &open_cal);
    for delay in [0, 1] {
        let f = measure(&cal, Some(&ppf(&cal, 1.0)), delay);
        print(&format!("PPF, calibrated Iz, delay {delay}"), &f);
        assert!(f.radius < 1.0);
        assert!(f.zeta_eig >= 0.20, "ζ1 = {}", f.zeta_eig);
        assert!(f.settling <= 0.6, "settling {}", f.settling);
    }

    for gain in [1.0, 2.0] {
        for delay in [0, 1] {
            let f = measure(&table, Some(&strain_rate(gain)), delay);
            print(&format!("strain rate ×{gain}, delay {delay}"), &f);
            assert!(f.radius < 1.0, "strain rate ×{gain} delay {delay}");
        }
    }
    for kp in [600.0, 1000.0] {
        for delay in [0, 1] {
            for (name, plant) in [("Table I", &table), ("calibrated", &cal)] {
                let f = measure(plant, Some(&proportional(kp)), delay);
                print(&format!("P Kp={kp}, {name}, delay {delay}"), &f);
                // The P law cannot damp mode 1 (its moment pair only stiffens it).
                assert!(f.zeta_eig < 0.02, "P ζ1 = {}", f.zeta_eig);
            }
        }
    }
}

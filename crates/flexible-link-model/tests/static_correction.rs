//! The static correction of the truncated modes (`StaticCorrection`) against independent
//! truths: the full model's static deflection K⁻¹F by a linear solve of the assembled
//! stiffness (LU, not the correction's Cholesky), the sum over the truncated modes' shapes (a
//! second formula for the residual flexibility), zero when every mode is kept; and what it
//! buys on moves, measured against the exact integrator with every mode.

use std::f64::consts::PI;

use flexible_link_model::sensor::{deflection_row, StrainGauge};
use flexible_link_model::{FlexibleLink, Inputs, LinkState, Parameters, StaticCorrection};
use nalgebra::DVector;

/// θ̈ of a cycloidal rest-to-rest move of `angle` in `duration` [rad/s²].
fn cycloid(angle: f64, duration: f64, t: f64) -> f64 {
    if (0.0..duration).contains(&t) {
        2.0 * PI * angle / (duration * duration) * (2.0 * PI * t / duration).sin()
    } else {
        0.0
    }
}

/// θ̈ of the bang-bang 90° move in 0.3 s (the showcase's) [rad/s²].
fn bang_bang(t: f64) -> f64 {
    let a = 4.0 * (PI / 2.0) / (0.3 * 0.3);
    if t < 0.15 {
        a
    } else if t < 0.3 {
        -a
    } else {
        0.0
    }
}

/// The gauge's and the tip's rows over the nodal displacements, and the hub's load f and the
/// actuator's unit moment pair b: the pieces of K δ = −θ̈ f + m b and its outputs.
fn rows_and_loads(link: &FlexibleLink) -> [DVector<f64>; 4] {
    let (beam, p) = (link.beam(), link.parameters());
    let mesh = &beam.mesh;
    let gauge = StrainGauge::new(mesh, p.gauge_position, p.link_thickness, p.gauge_element);
    let (inner, outer) = mesh.actuator_span().expect("Model II has the actuator");
    let mut b = DVector::zeros(mesh.dof_count());
    b[mesh.rotation_dof(inner).unwrap()] = -1.0;
    b[mesh.rotation_dof(outer).unwrap()] = 1.0;
    [
        gauge.strain_row(),
        deflection_row(mesh, mesh.length()),
        beam.rotation_load.clone(),
        b,
    ]
}

/// Kept modes' share and the full static response of `row` to `load`: Σᵢ<ₙ (Φᵀr)ᵢ(Φᵀl)ᵢ/ωᵢ²
/// and r·K⁻¹l, the latter by LU of the assembled stiffness; and the size of the terms,
/// Σᵢ |(Φᵀr)ᵢ(Φᵀl)ᵢ/ωᵢ²| over every mode, against which both are rounded.
fn kept_and_full(
    link: &FlexibleLink,
    n: usize,
    row: &DVector<f64>,
    load: &DVector<f64>,
) -> (f64, f64, f64) {
    let integrator = link.integrator();
    let phi = integrator.shapes();
    let (r, l) = (phi.transpose() * row, phi.transpose() * load);
    let omega2 = integrator.eigenvalues();
    let term = |i: usize| r[i] * l[i] / omega2[i];
    let kept = (0..n).map(term).sum::<f64>();
    let size = (0..omega2.len()).map(|i| term(i).abs()).sum::<f64>();
    let full = row.dot(&link.beam().stiffness.clone().lu().solve(load).unwrap());
    (kept, full, size)
}

/// The residual flexibility against its definition K⁻¹ − Σᵢ<ₙ φᵢφᵢᵀ/ωᵢ², K⁻¹ by LU: with no
/// mode kept the correction is the full static response (the modes are complete and
/// mass-normalised), with some kept it is the rest, and with every mode kept it is zero.
/// The bound is rounding of the terms' size (the actuator's static strain at the gauge, outside
/// the patch, is zero: its modal terms cancel).
#[test]
fn the_residual_is_k_inverse_less_the_kept_modes() {
    let link = FlexibleLink::new(&Parameters::default()).unwrap();
    let [strain_row, tip_row, f, b] = rows_and_loads(&link);
    let d1 = link.parameters().piezo_constant;
    let total = link.integrator().mode_count();
    for n in [0, 1, 2, 4, 6, 10, 20, total] {
        let c = StaticCorrection::new(&link, n).unwrap();
        assert_eq!(c.kept_modes, n);
        let cases = [
            (
                "strain per θ''",
                c.strain_per_acceleration,
                -1.0,
                &strain_row,
                &f,
            ),
            ("strain per volt", c.strain_per_voltage, d1, &strain_row, &b),
            ("tip per θ''", c.tip_per_acceleration, -1.0, &tip_row, &f),
            ("tip per volt", c.tip_per_voltage, d1, &tip_row, &b),
        ];
        for (name, got, scale, row, load) in cases {
            let (kept, full, size) = kept_and_full(&link, n, row, load);
            let want = scale * (full - kept);
            let gap = (got - want).abs() / (scale.abs() * size);
            assert!(
                gap <= 1e-10,
                "n = {n}, {name}: {got:e} against {want:e} ({gap:.1e})"
            );
            if n == total {
                assert_eq!(got, 0.0, "{name}: every mode kept");
            }
        }
    }
}

/// Under a static load (θ̈ and a voltage beyond the driver's limit held, the hub at rest), two
/// modes at their static values plus the correction give the full model's static strain and
/// tip deflection K⁻¹F, solved here by LU of the assembled stiffness; two modes alone do not.
#[test]
fn two_modes_and_the_correction_are_the_full_static_response() {
    let link = FlexibleLink::new(&Parameters::default()).unwrap();
    let integrator = link.integrator();
    let [strain_row, tip_row, f, b] = rows_and_loads(&link);
    let (accel, volts) = (3.0, 400.0);
    let moment = link.actuator_moment(volts);
    assert_eq!(
        moment,
        link.parameters().piezo_constant * 150.0,
        "saturated"
    );
    let load = &f * -accel + &b * moment;
    let static_deflection = link.beam().stiffness.clone().lu().solve(&load).unwrap();
    let (strain, tip) = (
        strain_row.dot(&static_deflection),
        tip_row.dot(&static_deflection),
    );
    let n = 2;
    let total = integrator.mode_count();
    let modal_load = integrator.shapes().transpose() * &load;
    let mut q = vec![0.0; total];
    for i in 0..n {
        q[i] = modal_load[i] / integrator.eigenvalues()[i];
    }
    let mut two = link.clone();
    two.set_state(LinkState {
        motor_angle: 0.0,
        motor_speed: 0.0,
        q,
        q_dot: vec![0.0; total],
    })
    .unwrap();
    let truncated = two.outputs(volts);
    let c = StaticCorrection::new(&link, n).unwrap();
    let corrected = (
        truncated.strain + c.strain(accel, volts),
        truncated.tip_deflection + c.tip_deflection(accel, volts),
    );
    let strain_gap = (corrected.0 - strain).abs() / strain.abs();
    let tip_gap = (corrected.1 - tip).abs() / tip.abs();
    let uncorrected = (truncated.strain - strain).abs() / strain.abs();
    println!(
        "static strain {strain:e}: two modes {uncorrected:.2e} off, corrected {strain_gap:.1e}; \
         tip {tip_gap:.1e}"
    );
    assert!(uncorrected > 1e-2, "two modes alone miss the local bending");
    assert!(strain_gap <= 1e-9, "{strain_gap:e}");
    assert!(tip_gap <= 1e-9, "{tip_gap:e}");
}

/// The sampling of the runs below [s] and their length (2 s).
const DT: f64 = 1e-3;
const STEPS: usize = 2000;

/// One run of the table: the hub's θ̈(t), the requested voltage E(t), and from when on the
/// error counts [s].
struct Case<'a> {
    name: &'a str,
    acceleration: &'a dyn Fn(f64) -> f64,
    voltage: &'a dyn Fn(f64) -> f64,
    from: f64,
}

/// The exact integrator's states every [`DT`] over the run with every mode, θ̈ and E linear
/// in each step.
fn exact_states(link: &FlexibleLink, case: &Case) -> Vec<LinkState> {
    let mut link = link.clone();
    let mut out = vec![link.state().clone()];
    for k in 0..STEPS {
        let (t0, t1) = (k as f64 * DT, (k + 1) as f64 * DT);
        let (a0, a1) = ((case.acceleration)(t0), (case.acceleration)(t1));
        let (v0, v1) = ((case.voltage)(t0), (case.voltage)(t1));
        let inputs = Inputs {
            motor_acceleration: a0,
            motor_acceleration_rate: (a1 - a0) / DT,
            actuator_voltage: v0,
            actuator_voltage_rate: (v1 - v0) / DT,
            ..Inputs::default()
        };
        link.advance(DT, &inputs).unwrap();
        out.push(link.state().clone());
    }
    out
}

/// max |ε_n − ε| / max |ε| over the run from `case.from` on (the peak over the whole run),
/// ε_n the first n modes' strain of the exact states (without stiffening the truncated
/// model's exact solution), with the correction for θ̈ and E at each instant when
/// `corrected`.
fn strain_error(
    link: &FlexibleLink,
    states: &[LinkState],
    case: &Case,
    n: usize,
    corrected: bool,
) -> f64 {
    let c = StaticCorrection::new(link, n).unwrap();
    let total = link.integrator().mode_count();
    let strain = |s: &LinkState, keep: usize, volts: f64| {
        let mut q = s.q.clone();
        q[keep..].iter_mut().for_each(|x| *x = 0.0);
        let mut l = link.clone();
        l.set_state(LinkState { q, ..s.clone() }).unwrap();
        l.outputs(volts).strain
    };
    let (mut worst, mut peak) = (0.0_f64, 0.0_f64);
    for (k, s) in states.iter().enumerate() {
        let t = k as f64 * DT;
        let volts = (case.voltage)(t);
        let full = strain(s, total, volts);
        let mut truncated = strain(s, n, volts);
        if corrected {
            truncated += c.strain((case.acceleration)(t), volts);
        }
        if t >= case.from {
            worst = worst.max((truncated - full).abs());
        }
        peak = peak.max(full.abs());
    }
    worst / peak
}

/// The bound on the default's figure: ten modes without the correction on the cycloidal move
/// (2.1e-5 measured, docs/MODEL.md's truncation table).
const DEFAULT_BOUND: f64 = 1e-4;

/// The truncation table with and without the static correction (printed with
/// `--nocapture`; docs/MODEL.md, section Static correction, quotes it): n = 2, 4, 6, 10 and all
/// on the cycloidal 90° in 0.5 s, the showcase's bang-bang 90° in 0.3 s (over the run and
/// from 1 ms on), the cycloidal move with 400 V held from the start (saturated to 150 V; from
/// 1 ms on, past the instant of the voltage's step where the beam has not moved and the
/// correction is already static, and from 0.1 s on) and the actuator alone, driven by a smooth
/// 0.5 s pulse of 400 sin²(πt/0.5) V (saturated between 0.13 and 0.37 s). Fails if the
/// default's figure leaves its bound, if the correction does not improve ten modes tenfold on
/// the cycloidal move, under 400 V from 1 ms on and under the pulse, or if all modes are not
/// exact.
#[test]
fn truncation_table_with_and_without_the_static_correction() {
    let link = FlexibleLink::new(&Parameters::default()).unwrap();
    let total = link.integrator().mode_count();
    let cycloidal = |t: f64| cycloid(PI / 2.0, 0.5, t);
    let (rest, none, held) = (|_: f64| 0.0, |_: f64| 0.0, |_: f64| 400.0);
    let pulse = |t: f64| {
        if t < 0.5 {
            400.0 * (PI * t / 0.5).sin().powi(2)
        } else {
            0.0
        }
    };
    let cases = [
        Case {
            name: "cycloidal 90° in 0.5 s",
            acceleration: &cycloidal,
            voltage: &none,
            from: 0.0,
        },
        Case {
            name: "bang-bang 90° in 0.3 s",
            acceleration: &bang_bang,
            voltage: &none,
            from: 0.0,
        },
        Case {
            name: "bang-bang, from 1 ms on",
            acceleration: &bang_bang,
            voltage: &none,
            from: 1e-3,
        },
        Case {
            name: "cycloidal, 400 V held, from 1 ms on",
            acceleration: &cycloidal,
            voltage: &held,
            from: 1e-3,
        },
        Case {
            name: "cycloidal, 400 V held, from 0.1 s on",
            acceleration: &cycloidal,
            voltage: &held,
            from: 0.1,
        },
        Case {
            name: "actuator pulse, hub at rest",
            acceleration: &rest,
            voltage: &pulse,
            from: 0.0,
        },
    ];
    let counts = [2, 4, 6, 10, total];
    let mut table = Vec::new();
    for case in &cases {
        let states = exact_states(&link, case);
        let row: Vec<(f64, f64)> = counts
            .iter()
            .map(|&n| {
                (
                    strain_error(&link, &states, case, n, false),
                    strain_error(&link, &states, case, n, true),
                )
            })
            .collect();
        print!("{}:", case.name);
        for (n, (off, on)) in counts.iter().zip(&row) {
            print!(" n={n}: {off:.2e} / {on:.2e}");
        }
        println!();
        table.push(row);
    }
    let ten = counts.iter().position(|&n| n == 10).unwrap();
    assert!(table[0][ten].0 <= DEFAULT_BOUND, "{:e}", table[0][ten].0);
    for case in [0, 3, 5] {
        let (off, on) = table[case][ten];
        assert!(on <= 0.1 * off, "{}: {off:e} / {on:e}", cases[case].name);
    }
    for row in &table {
        assert_eq!(row[counts.len() - 1], (0.0, 0.0));
    }
}

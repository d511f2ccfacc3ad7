//! Each law's sign, proved with the plant in the loop at 1 ms: the sign derived from the
//! plant's conventions damps mode 1 (closed-loop ζ1 above the open loop's, the residual
//! vibration smaller), the opposite sign does not (ζ1 below the open loop's, or unstable).

mod common;

use common::*;
use control_laws::{ControllerParameters, Law};

fn law(law: Law, gain: f64) -> ControllerParameters {
    ControllerParameters {
        law,
        proportional_gain: gain,
        rate_gain: gain / 100.0,
        differentiator_frequency: 20.0,
        ppf_gain: gain,
        ppf_frequency: first_frequency(&table_i()),
        ppf_damping: 0.5,
        ..ControllerParameters::default()
    }
}

/// ζ1 of the sampled loop and the residual RMS of the 90° move.
fn judge(c: &ControllerParameters) -> (f64, f64, f64) {
    let plant = table_i();
    let a = closed_loop_matrix(&plant, c, 0);
    let zeta = mode1_damping(&a, first_frequency(&plant));
    let (_, radius) = loop_poles(&a);
    let run = simulate(&plant, Some(c), &bang_bang_move(), 3.0, 0);
    (zeta, radius, run.residual_rms())
}

#[test]
fn derived_signs_damp_and_opposite_signs_do_not() {
    let plant = table_i();
    let open = simulate(&plant, None, &bang_bang_move(), 3.0, 0);
    // The open loop's ζ1 = α·ω1/2 (stiffness-proportional damping).
    let zeta_open =
        plant.stiffness_damping * 2.0 * std::f64::consts::PI * first_frequency(&plant) / 2.0;
    for (which, gain) in [
        (Law::StrainRate, 500.0),
        (Law::PositivePositionFeedback, 500.0),
    ] {
        let (zeta, radius, rms) = judge(&law(which, gain));
        assert!(radius < 1.0, "{which:?}: unstable with the derived sign");
        assert!(zeta > 3.0 * zeta_open, "{which:?}: ζ1 = {zeta}");
        assert!(rms < 0.7 * open.residual_rms(), "{which:?}: rms {rms}");
        let (zeta_wrong, radius_wrong, _) = judge(&law(which, -gain));
        assert!(
            radius_wrong >= 1.0 || zeta_wrong < zeta_open,
            "{which:?} with the opposite sign: ζ1 = {zeta_wrong}, |z| = {radius_wrong}"
        );
    }
    // P is negative feedback with the derived sign, yet cannot damp: it only stiffens mode 1
    // and the hold takes damping away; the opposite sign softens mode 1.
    let f1 = first_frequency(&plant);
    let mode1_frequency = |c: &ControllerParameters| {
        let (poles, _) = loop_poles(&closed_loop_matrix(&plant, c, 0));
        poles
            .iter()
            .filter(|(_, f)| *f > f1 / 3.0 && *f < 2.0 * f1)
            .map(|(_, f)| *f)
            .fold(f64::NAN, f64::min)
    };
    let stiffer = mode1_frequency(&law(Law::Proportional, 600.0));
    let softer = mode1_frequency(&law(Law::Proportional, -600.0));
    assert!(stiffer > f1 && softer < f1, "{softer} < {f1} < {stiffer}");
    let (zeta_p, _, _) = judge(&law(Law::Proportional, 600.0));
    assert!(zeta_p < zeta_open, "P: ζ1 = {zeta_p}");
}

//! Static truths reached through the time integrator: loads held until the damped response
//! settles, against closed-form beam theory.

use flexible_link_piezo::model::*;
use testkit::physics::run;

/// Strain at x_s of a cantilever link (from the clamp part's end to L) under the hub-acceleration
/// load q(x) = −θ̈ ρS x: the moment is statically determinate, M(x_s) = ∫ q(s)(s − x_s) ds over
/// the link outboard of x_s, so ε = −(h/2)·M/EI whatever the clamp part's stiffness.
fn closed_form_strain(p: &Parameters, accel: f64, xs: f64) -> f64 {
    let l = p.total_length();
    let integral = l.powi(3) / 3.0 - xs * l * l / 2.0 + xs.powi(3) / 6.0;
    let moment = -accel * p.link.mass_per_length() * integral;
    -0.5 * p.link_thickness * moment / p.link.bending_stiffness()
}

/// Holds θ̈ (small, so the hub speed stays negligible against ω1) with heavy mass-proportional
/// damping until the transient has died out, and returns the gauge strain.
fn settled_strain(p: &Parameters, accel: f64, voltage: f64) -> FlexibleLink {
    let p = Parameters {
        mass_damping: 80.0,
        ..p.clone()
    };
    let mut link = FlexibleLink::new(&p).unwrap();
    run(&mut link, 0.01, 400, |_| accel, |_| voltage);
    link
}

#[test]
fn held_hub_acceleration_gives_the_cantilever_strain_and_converges() {
    let accel = 1e-3;
    let mut errors = Vec::new();
    for r in [1, 2, 4, 8] {
        let p = Parameters {
            mesh_refinement: r,
            ..Parameters::model_i()
        };
        let exact = closed_form_strain(&p, accel, p.gauge_position);
        let got = settled_strain(&p, accel, 0.0).outputs(0.0).strain;
        errors.push((got - exact) / exact);
    }
    eprintln!("relative gauge-strain error, r = 1, 2, 4, 8: {errors:?}");
    // Five link elements read a few tenths of a percent low at the gauge node …
    assert!(
        errors[0] < 0.0 && errors[0] > -0.01,
        "r = 1: {:e}",
        errors[0]
    );
    // … and the error shrinks steadily with refinement (nodal curvature converges as h²).
    for w in errors.windows(2) {
        let rate = (w[0] / w[1]).log2();
        assert!(rate > 1.8, "errors {errors:?}");
    }
    assert!(errors[3].abs() < 1e-4, "r = 8: {:e}", errors[3]);
}

/// The same truth on Model II, whose actuator patch sits inboard of the gauge.
#[test]
fn model_ii_gauge_reads_the_statically_determinate_moment() {
    let p = Parameters {
        mesh_refinement: 8,
        ..Parameters::model_ii()
    };
    let exact = closed_form_strain(&p, 2e-3, p.gauge_position);
    let got = settled_strain(&p, 2e-3, 0.0).outputs(0.0).strain;
    assert!(((got - exact) / exact).abs() < 2e-4, "{got} vs {exact}");
}

/// A held voltage bends the patch with v″ = d1 E / EI_patch and leaves the rest of the link
/// straight, so the gauge outside the patch reads zero.
#[test]
fn held_voltage_bends_only_the_patch() {
    let p = Parameters::model_ii();
    let voltage = 100.0;
    let link = settled_strain(&p, 0.0, voltage);
    let ei_patch = p.link.bending_stiffness() + p.actuator.bending_stiffness();
    let curvature = p.piezo_constant * voltage / ei_patch;
    let h = p.link_thickness;
    for x in [0.042, 0.051, 0.06] {
        let strain = link.strain_at(x);
        assert!(
            (strain + 0.5 * h * curvature).abs() < 1e-6 * (0.5 * h * curvature),
            "x = {x}: {strain}"
        );
    }
    let gauge = link.outputs(voltage).strain;
    assert!(gauge.abs() < 1e-9 * 0.5 * h * curvature, "gauge {gauge}");
    assert!(
        curvature > 0.0,
        "a positive voltage makes v″ > 0 over the patch"
    );
}

/// A gauge on the actuator's outer node (0.061 m) reads the element it is told to: inboard, the
/// patch's curvature d1 E / EI_patch; outboard, the unloaded link's zero; the mean, half. With
/// `actuator_stiffness` off, EI_patch is the link's alone. Under a held hub acceleration the
/// moment is continuous at the node, so the inboard reading is the outboard one times
/// EI_link / EI_patch.
#[test]
fn a_gauge_on_the_actuators_node_reads_the_chosen_element() {
    let voltage = 100.0;
    for stiff in [true, false] {
        let base = Parameters {
            gauge_position: 0.061,
            actuator_stiffness: stiff,
            mesh_refinement: 4,
            ..Parameters::model_ii()
        };
        let ei_link = base.link.bending_stiffness();
        let ei_patch = ei_link
            + if stiff {
                base.actuator.bending_stiffness()
            } else {
                0.0
            };
        let patch_strain = -0.5 * base.link_thickness * base.piezo_constant * voltage / ei_patch;
        let cantilever = closed_form_strain(&base, 2e-3, 0.061);
        for (which, voltage_share, accel_ratio) in [
            (GaugeElement::Outboard, 0.0, 1.0),
            (GaugeElement::Inboard, 1.0, ei_link / ei_patch),
            (GaugeElement::Mean, 0.5, 0.5 * (1.0 + ei_link / ei_patch)),
        ] {
            let p = Parameters {
                gauge_element: which,
                ..base.clone()
            };
            let held = settled_strain(&p, 0.0, voltage).outputs(voltage).strain;
            let want = voltage_share * patch_strain;
            assert!(
                (held - want).abs() < 1e-6 * patch_strain.abs(),
                "{which:?}, stiffness {stiff}: {held} under {voltage} V, want {want}"
            );
            let accel = settled_strain(&p, 2e-3, 0.0).outputs(0.0).strain;
            let want = accel_ratio * cantilever;
            assert!(
                ((accel - want) / want).abs() < 2e-3,
                "{which:?}, stiffness {stiff}: {accel} under θ̈, want {want}"
            );
        }
    }
}

/// The collocated loop's static gain: with the gauge inside the actuator element and
/// E = (Kp/d1)·ε, a held hub acceleration's strain ε_f settles at ε_f / (1 + r),
/// r = Kp·(h/2)/EI_patch (the held moment pair bends the patch by d1 E / EI_patch), for the
/// patch with and without its own stiffness. The loop is sampled at 1 kHz with the stiff patch;
/// with the soft one 1 kHz is unstable (the demo's study 8), so it is sampled at 10 kHz.
#[test]
fn collocated_proportional_feedback_divides_the_static_strain_by_one_plus_r() {
    let (accel, kp) = (2e-3, 600.0);
    for (stiff, h) in [(true, 1e-3), (false, 1e-4)] {
        let p = Parameters {
            gauge_position: 0.061,
            gauge_element: GaugeElement::Inboard,
            actuator_stiffness: stiff,
            mass_damping: 80.0,
            ..Parameters::model_ii()
        };
        let ei_patch = p.link.bending_stiffness()
            + if stiff {
                p.actuator.bending_stiffness()
            } else {
                0.0
            };
        let r = kp * 0.5 * p.link_thickness / ei_patch;
        let open = settled_strain(&p, accel, 0.0).outputs(0.0).strain;
        let mut link = FlexibleLink::new(&p).unwrap();
        let gain = kp / p.piezo_constant;
        let steps = (4.0 / h) as usize;
        let strains = run(&mut link, h, steps, |_| accel, |strain| gain * strain);
        let closed = *strains.last().unwrap();
        let want = open / (1.0 + r);
        assert!(
            ((closed - want) / want).abs() < 1e-6,
            "stiffness {stiff}: r = {r}, open {open}, closed {closed}, want {want}"
        );
    }
}

/// Off the nodes there is no choice to make: every reading gives the same strain.
#[test]
fn off_a_node_the_gauge_element_changes_nothing() {
    let strains: Vec<f64> = [
        GaugeElement::Outboard,
        GaugeElement::Inboard,
        GaugeElement::Mean,
    ]
    .into_iter()
    .map(|which| {
        let p = Parameters {
            gauge_position: 0.08,
            gauge_element: which,
            ..Parameters::model_ii()
        };
        settled_strain(&p, 2e-3, 50.0).outputs(50.0).strain
    })
    .collect();
    assert!(strains[0] != 0.0);
    assert!(strains.iter().all(|s| *s == strains[0]), "{strains:?}");
}

#[test]
fn driver_saturates_the_voltage() {
    let p = Parameters {
        voltage_min: 0.0,
        ..Parameters::model_ii()
    };
    let link = FlexibleLink::new(&p).unwrap();
    assert_eq!(link.actuator_moment(-40.0), 0.0);
    assert_eq!(link.actuator_moment(1000.0), 150.0 * 1e-3);
    assert_eq!(link.actuator_moment(20.0), 20.0 * 1e-3);
    let m1 = FlexibleLink::new(&Parameters::model_i()).unwrap();
    assert_eq!(m1.actuator_moment(100.0), 0.0, "Model I has no actuator");
}

//! The low modes to full relative precision whatever the stiffness contrast between elements
//! (docs/MODEL.md, section Eigen analysis), against closed-form cantilever frequencies.

use std::f64::consts::PI;

use flexible_link_model::{calibrate, Beam, Mesh, Modes, Parameters, Preset, Section, Segment};

/// β₁L, the first root of cos βL cosh βL = −1.
const BETA1_L: f64 = 1.875_104_068_711_961;

/// The uniform beam of Kane, Ryan & Banerjee (docs/MODEL.md, section Independent truths).
const KANE: Section = Section {
    length: 10.0,
    youngs_modulus: 6.8952e10,
    area: 7.2968e-5,
    area_moment: 8.2189e-9,
    density: 2766.67,
};

/// ω₁ of a uniform clamped–free beam of `length` with the section of `s` [rad/s].
fn cantilever_omega1(s: &Section, length: f64) -> f64 {
    BETA1_L * BETA1_L * (s.bending_stiffness() / (s.mass_per_length() * length.powi(4))).sqrt()
}

fn first_omega(segments: &[Segment]) -> f64 {
    let mesh = Mesh::build(segments, None, 1).unwrap();
    Modes::at_rest(&Beam::assemble(&mesh, 0.0, 0.0)).eigenvalues[0].sqrt()
}

/// A 1 mm clamp piece of the link's own section ahead of 1 m–scale elements: the beam is the
/// uniform 10 m cantilever. Cubic elements are a Rayleigh–Ritz discretisation, so ω₁ lies above
/// the exact value, and 100 link elements bring it within 3e-10 of it: a result 1e-9 from the
/// closed form is right to that precision. (The QR solve of L⁻¹KL⁻ᵀ alone gave 0.5 % low.)
#[test]
fn one_millimetre_clamp_piece_keeps_the_uniform_cantilevers_frequency() {
    let clamp = 1e-3;
    let exact = cantilever_omega1(&KANE, KANE.length);
    for (clamp_elements, link_elements, tolerance) in [(2, 100, 1e-9), (2, 10, 1e-5)] {
        let omega = first_omega(&[
            Segment::of(&KANE, clamp, clamp_elements),
            Segment::of(&KANE, KANE.length - clamp, link_elements),
        ]);
        let rel = omega / exact - 1.0;
        assert!(
            (0.0..tolerance).contains(&rel),
            "{clamp_elements} + {link_elements} elements: ω1 = {omega}, exact {exact} ({rel:e})"
        );
    }
}

/// The FMU's Model I mesh at mesh_refinement 2 with the same 1 mm clamp piece.
#[test]
fn model_i_mesh_with_a_one_millimetre_clamp_piece() {
    let clamp = Section {
        length: 1e-3,
        ..KANE
    };
    let p = Parameters {
        preset: Preset::ModelI,
        mesh_refinement: 2,
        link: Section {
            length: KANE.length - clamp.length,
            ..KANE
        },
        clamp,
        gauge_position: 1.0,
        ..Parameters::default()
    };
    let omega = 2.0 * PI * calibrate::first_frequency(&p).unwrap();
    let exact = cantilever_omega1(&KANE, KANE.length);
    let rel = omega / exact - 1.0;
    assert!(
        (0.0..1e-5).contains(&rel),
        "ω1 = {omega}, exact {exact} ({rel:e})"
    );
}

/// Table I's link behind a clamp part of the link's section but r times its E, r = 1 … 1e9.
/// r = 1 is the uniform 0.391 m cantilever; as r grows the clamp part turns rigid and the link
/// becomes a 0.350 m cantilever clamped at x = 0.041 m, approached as 1/r (the clamp part's
/// compliance), so r·(1 − ω₁(r)/ω₁(∞)) tends to a constant. Both the limits and that constant
/// need the low mode to a relative precision far beyond what QR of L⁻¹KL⁻ᵀ gives at r = 1e9.
#[test]
fn stiffness_ratio_sweep_meets_both_cantilever_limits() {
    let link = flexible_link_model::params::TABLE_I_LINK;
    let clamp_length = 0.041;
    let clamp = |ratio: f64| Section {
        length: clamp_length,
        youngs_modulus: ratio * link.youngs_modulus,
        ..link
    };
    // 12 clamp elements and 100 link elements: all about 3.5 mm long.
    let link_segment = Segment::of(&link, link.length, 100);
    let omega =
        |ratio: f64| first_omega(&[Segment::of(&clamp(ratio), clamp_length, 12), link_segment]);
    // ω₁(∞) on the same link elements, so the discretisation cancels in the ratio.
    let rigid = first_omega(&[link_segment]);

    let uniform = cantilever_omega1(&link, clamp_length + link.length);
    let rel = omega(1.0) / uniform - 1.0;
    assert!(
        (0.0..1e-9).contains(&rel),
        "r = 1: {rel:e} from the uniform cantilever"
    );
    let short = cantilever_omega1(&link, link.length);
    let rel = rigid / short - 1.0;
    assert!(
        (0.0..1e-9).contains(&rel),
        "rigid clamp: {rel:e} from the short cantilever"
    );

    let mut previous = 0.0;
    let mut scaled_gaps = Vec::new();
    for k in 0..=9 {
        let ratio = 10f64.powi(k);
        let w = omega(ratio);
        assert!(
            w > previous,
            "ω1 must grow with the clamp's stiffness: r = {ratio:e}"
        );
        assert!(
            w < rigid,
            "r = {ratio:e}: ω1 = {w} above the rigid clamp's {rigid}"
        );
        previous = w;
        if k >= 4 {
            scaled_gaps.push((ratio, ratio * (1.0 - w / rigid)));
        }
    }
    let (_, limit) = scaled_gaps[scaled_gaps.len() - 1];
    for (ratio, g) in &scaled_gaps {
        assert!(
            (g / limit - 1.0).abs() < 1e-3,
            "r = {ratio:e}: r·gap = {g}, at r = 1e9 {limit} ({scaled_gaps:?})"
        );
    }
}

/// The calibration converges to 1e-12: the calibrated Iz gives the target f1 that closely.
/// With a clamp part made 1e6 times stiffer still (1e13 × the link's EI), f1 ∝ √Iz holds to
/// about 1e-13, so the calibrated Iz must be Iz·(target/f1)² in closed form.
#[test]
fn calibration_converges_to_1e_12() {
    let target = 6.10;
    let p = Parameters::model_i();
    let iz = calibrate::link_area_moment_for(&p, target).unwrap();
    let mut q = p.clone();
    q.link.area_moment = iz;
    let f1 = calibrate::first_frequency(&q).unwrap();
    assert!(
        (f1 / target - 1.0).abs() < 1e-12,
        "f1 = {f1} Hz for target {target} Hz"
    );

    let mut rigid = Parameters::model_i();
    rigid.clamp.youngs_modulus *= 1e6;
    let f0 = calibrate::first_frequency(&rigid).unwrap();
    let expected = rigid.link.area_moment * (target / f0).powi(2);
    let iz = calibrate::link_area_moment_for(&rigid, target).unwrap();
    assert!(
        (iz / expected - 1.0).abs() < 1e-12,
        "rigid clamp: Iz = {iz:e}, f1 ∝ √Iz gives {expected:e}"
    );
}

/// The shapes stay mass-normalised and K-orthogonal with the 1 mm piece: the low ones come from
/// the inverse problem, the high ones from the direct one.
#[test]
fn shapes_stay_mass_normalised_with_a_one_millimetre_clamp_piece() {
    let mesh = Mesh::build(
        &[
            Segment::of(&KANE, 1e-3, 2),
            Segment::of(&KANE, KANE.length - 1e-3, 10),
        ],
        None,
        1,
    )
    .unwrap();
    let beam = Beam::assemble(&mesh, 0.0, 0.0);
    let modes = Modes::at_rest(&beam);
    let phi = &modes.shapes;
    let gram = phi.transpose() * &beam.mass * phi;
    let n = gram.nrows();
    let off = (gram - nalgebra::DMatrix::<f64>::identity(n, n)).amax();
    assert!(off < 1e-9, "ΦᵀMΦ − I up to {off:e}");
    for i in 1..n {
        assert!(
            modes.eigenvalues[i] > modes.eigenvalues[i - 1],
            "modes out of order at {i}"
        );
    }
    for i in 0..n {
        let rayleigh = (phi.column(i).transpose() * &beam.stiffness * phi.column(i))[0];
        let rel = rayleigh / modes.eigenvalues[i] - 1.0;
        assert!(rel.abs() < 1e-6, "mode {i}: φᵀKφ / λ − 1 = {rel:e}");
    }
}

//! Eigen analysis against closed-form Euler–Bernoulli solutions and the paper's figures.

use flexible_link_piezo::model::*;
use testkit::physics::uniform_beam;

/// The link of Table I as a uniform beam's section.
fn table_i_link() -> Section {
    params::TABLE_I_LINK
}

/// √(EI/(ρS L⁴)): ω = λ · this.
fn frequency_scale(s: &Section) -> f64 {
    (s.bending_stiffness() / (s.mass_per_length() * s.length.powi(4))).sqrt()
}

const BETA_L: [f64; 4] = [1.875104, 4.694091, 7.854757, 10.995541];

#[test]
fn uniform_cantilever_matches_euler_bernoulli_roots() {
    let s = table_i_link();
    let modes = Modes::at_rest(&uniform_beam(&s, 20));
    let scale = frequency_scale(&s);
    for (n, bl) in BETA_L.iter().enumerate() {
        let exact = bl * bl * scale;
        let fe = modes.eigenvalues[n].sqrt();
        let rel = (fe - exact).abs() / exact;
        let tol = if n < 3 { 1e-4 } else { 1e-3 };
        assert!(
            rel < tol,
            "mode {}: FE {fe} vs exact {exact} ({rel:e})",
            n + 1
        );
        assert!(
            fe >= exact * (1.0 - 1e-9),
            "a conforming FE model is stiffer, never softer"
        );
    }
}

/// Cubic Hermite elements converge in frequency as h⁴: halving the elements cuts the error 16×.
#[test]
fn frequency_error_falls_as_fourth_power_of_element_size() {
    let s = table_i_link();
    let exact = BETA_L[1].powi(2) * frequency_scale(&s);
    let err = |n| (Modes::at_rest(&uniform_beam(&s, n)).eigenvalues[1].sqrt() - exact) / exact;
    let rate = (err(4) / err(8)).log2();
    assert!((rate - 4.0).abs() < 0.3, "observed rate {rate}");
}

/// Table I as published, Model I: an independent FE code with the same mesh gave about
/// 8.786, 55.09 and 154.7 Hz (docs/MODEL.md, "Calibration": the known discrepancy with the paper's 6.10 Hz).
#[test]
fn model_i_with_table_i_values() {
    let f = FlexibleLink::new(&Parameters::model_i())
        .unwrap()
        .initial_natural_frequencies();
    for (got, want) in f.iter().zip([8.786, 55.09, 154.7]) {
        assert!((got - want).abs() / want < 5e-4, "{got} Hz vs {want} Hz");
    }
}

/// With the link Iz calibrated to the paper's f1 = 6.10 Hz, f2 and f3 land on its 38.22 and
/// 107.19 Hz: the paper's calculation used a link about half as stiff as Table I's.
#[test]
fn calibrated_link_reproduces_the_papers_frequencies() {
    let p = Parameters::model_i();
    let iz = calibrate::link_area_moment_for(&p, 6.10).unwrap();
    let ratio = iz / p.link.area_moment;
    assert!((ratio - 0.482).abs() < 0.002, "Iz ratio {ratio}");
    let q = Parameters {
        link: Section {
            area_moment: iz,
            ..p.link
        },
        ..p
    };
    let f = FlexibleLink::new(&q).unwrap().initial_natural_frequencies();
    assert!((f[0] - 6.10).abs() < 1e-6);
    assert!((f[1] - 38.22).abs() / 38.22 < 5e-3, "f2 = {}", f[1]);
    assert!((f[2] - 107.19).abs() / 107.19 < 5e-3, "f3 = {}", f[2]);
}

/// In-plane bending of a rotating cantilever with geometric stiffening, λ = ω√(ρSL⁴/EI) against
/// γ = θ̇√(ρSL⁴/EI) (docs/MODEL.md, "Independent truths").
#[test]
fn rotating_cantilever_with_stiffening_matches_reference() {
    let s = table_i_link();
    let beam = uniform_beam(&s, 40);
    let scale = frequency_scale(&s);
    for (gamma, lambda) in [(0.0, 3.5160), (2.0, 3.6218), (4.0, 3.8977), (10.0, 5.0490)] {
        let modes = Modes::at_speed(&beam, gamma * scale, true);
        let got = modes.eigenvalues[0].sqrt() / scale;
        assert!(
            (got - lambda).abs() / lambda < 1e-4,
            "γ = {gamma}: λ = {got}, want {lambda}"
        );
    }
}

/// Without stiffening the in-plane λ² falls by exactly γ² and reaches zero at γ = 3.516: the
/// spurious instability of the softening-only model.
#[test]
fn rotating_cantilever_without_stiffening_softens_by_speed_squared() {
    let s = table_i_link();
    let beam = uniform_beam(&s, 40);
    let scale = frequency_scale(&s);
    for gamma in [0.0, 1.0, 2.0, 3.0, 3.5] {
        let modes = Modes::at_speed(&beam, gamma * scale, false);
        let got = modes.eigenvalues[0] / (scale * scale);
        let want = 3.5160_f64.powi(2) - gamma * gamma;
        assert!(
            (got - want).abs() < 1e-3,
            "γ = {gamma}: λ² = {got}, want {want}"
        );
    }
    let beyond = Modes::at_speed(&beam, 3.6 * scale, false);
    assert!(beyond.eigenvalues[0] < 0.0 && beyond.frequencies_hz[0] == 0.0);
}

#[test]
fn mode_shapes_are_mass_normalised() {
    let link = FlexibleLink::new(&Parameters::model_ii()).unwrap();
    let beam = link.beam();
    let phi = link.integrator().shapes();
    let gram = phi.transpose() * &beam.mass * phi;
    let identity = nalgebra::DMatrix::<f64>::identity(gram.nrows(), gram.ncols());
    assert!((gram - identity).amax() < 1e-9);
}

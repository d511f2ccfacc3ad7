//! The linear model against independent truths: a time-domain run of `FlexibleLink`, the
//! closed-form modal damping ζ = (αω² + β)/(2ω), the softening ω1² − θ̇², the stiffened
//! beam's own eigen analysis, the single mode's closed-form update, and hand-derived
//! characteristic polynomials of a P loop.

use flexible_link_model::linear::{
    closed_loop_modes, damping_ratio, Controller, DiscreteModel, LinearModel,
};
use flexible_link_model::modes::Modes;
use flexible_link_model::propagator::Propagator;
use flexible_link_model::{FlexibleLink, Inputs, Parameters};
use nalgebra::{Complex, DMatrix, DVector};

const H: f64 = 1e-3;

/// The held voltage of step k: a staircase of steps of both signs inside the driver's limits.
fn voltage(k: usize) -> f64 {
    [0.0, 100.0, -60.0, 140.0, 20.0][(k / 200) % 5]
}

/// Runs `link` and the discrete model side by side; returns the largest differences of the
/// strain and the tip deflection relative to their peaks.
fn compare_runs(link: &mut FlexibleLink, dm: &DiscreteModel, steps: usize) -> (f64, f64) {
    let n = link.integrator().mode_count();
    let mut x = DVector::zeros(2 * n);
    let (mut peak, mut err) = ([0.0_f64; 2], [0.0_f64; 2]);
    for k in 0..steps {
        let e = voltage(k);
        let inputs = Inputs {
            actuator_voltage: e,
            ..Inputs::default()
        };
        link.advance(H, &inputs).unwrap();
        x = &dm.phi * &x + &dm.gamma * DVector::from_column_slice(&[0.0, e]);
        let out = link.outputs(e);
        let y = &dm.c * &x;
        for (i, got) in [out.strain, out.tip_deflection].into_iter().enumerate() {
            peak[i] = peak[i].max(got.abs());
            err[i] = err[i].max((got - y[i]).abs());
        }
        assert_eq!(
            (&dm.d * DVector::from_column_slice(&[0.0, e]))[2],
            out.actuator_moment
        );
    }
    assert!(
        peak[0] > 1e-6,
        "the run moves the beam: peak strain {}",
        peak[0]
    );
    (err[0] / peak[0], err[1] / peak[1])
}

#[test]
fn discrete_model_reproduces_the_integrator_at_rest() {
    for stiffening in [false, true] {
        let params = Parameters {
            geometric_stiffening: stiffening,
            ..Parameters::model_ii()
        };
        let mut link = FlexibleLink::new(&params).unwrap();
        let dm = LinearModel::new(&link, 0.0).unwrap().discretize(H).unwrap();
        let (strain, tip) = compare_runs(&mut link, &dm, 1000);
        assert!(strain < 1e-12 && tip < 1e-12, "{strain:e} {tip:e}");
    }
}

#[test]
fn discrete_model_reproduces_the_integrator_at_a_constant_speed() {
    let params = Parameters {
        initial_speed: 5.0,
        ..Parameters::model_ii()
    };
    let mut link = FlexibleLink::new(&params).unwrap();
    let dm = LinearModel::new(&link, 5.0).unwrap().discretize(H).unwrap();
    let (strain, tip) = compare_runs(&mut link, &dm, 1000);
    assert!(strain < 1e-12 && tip < 1e-12, "{strain:e} {tip:e}");
}

/// Underdamped eigenvalues λ = −ζω ± iω√(1 − ζ²): ω = |λ|, ζ = −Re λ / |λ|.
fn underdamped(eigs: &[Complex<f64>]) -> Vec<(f64, f64)> {
    let mut v: Vec<(f64, f64)> = eigs
        .iter()
        .filter(|l| l.im > 0.0)
        .map(|l| (l.norm(), -l.re / l.norm()))
        .collect();
    v.sort_by(|a, b| a.0.total_cmp(&b.0));
    v
}

#[test]
fn eigenvalues_give_natural_frequencies_and_modal_damping() {
    for (alpha, beta) in [(2.5e-4, 0.0), (1e-5, 0.8)] {
        let params = Parameters {
            stiffness_damping: alpha,
            mass_damping: beta,
            ..Parameters::model_ii()
        };
        let link = FlexibleLink::new(&params).unwrap();
        let lm = LinearModel::new(&link, 0.0).unwrap();
        let freqs = link.natural_frequencies(0.0);
        let modes = underdamped(&lm.eigenvalues().unwrap());
        assert!(modes.len() >= 3, "{} underdamped modes", modes.len());
        for (i, &(w, zeta)) in modes.iter().enumerate() {
            let w_n = 2.0 * std::f64::consts::PI * freqs[i];
            let zeta_closed = (alpha * w_n * w_n + beta) / (2.0 * w_n);
            assert!((w - w_n).abs() < 1e-9 * w_n, "mode {i}: ω {w} vs {w_n}");
            assert!(
                (zeta - zeta_closed).abs() < 1e-9 * zeta_closed,
                "mode {i}: ζ {zeta} vs {zeta_closed}"
            );
        }
        // The discrete model's eigenvalues are z = e^{λh}, with the same ζ.
        let z = lm.discretize(H).unwrap().eigenvalues().unwrap();
        for (i, &(w, zeta)) in modes.iter().take(3).enumerate() {
            let lambda = Complex::new(-zeta * w, w * (1.0 - zeta * zeta).sqrt());
            let want = (lambda * H).exp();
            let got = z
                .iter()
                .min_by(|a, b| (*a - want).norm().total_cmp(&(*b - want).norm()))
                .unwrap();
            assert!((got - want).norm() < 1e-12, "mode {i}: z {got} vs {want}");
            let zd = damping_ratio(*got);
            assert!(
                (zeta - zd).abs() < 1e-9 * zeta,
                "mode {i}: ζ {zeta} vs {zd}"
            );
        }
    }
}

#[test]
fn rotation_softens_mode_one_by_the_speed_squared() {
    let link = FlexibleLink::new(&Parameters::model_ii()).unwrap();
    let w1 = 2.0 * std::f64::consts::PI * link.natural_frequencies(0.0)[0];
    for speed in [3.0, 0.5 * w1, -0.9 * w1] {
        let lm = LinearModel::new(&link, speed).unwrap();
        let (w, _) = underdamped(&lm.eigenvalues().unwrap())[0];
        // Mode 1's block: λ² + αω1² λ + (ω1² − θ̇²) = 0, so |λ|² = ω1² − θ̇².
        let want = w1 * w1 - speed * speed;
        assert!(
            (w * w - want).abs() < 1e-9 * want,
            "θ̇ {speed}: {} vs {want}",
            w * w
        );
    }
}

#[test]
fn stiffened_model_matches_the_beams_eigen_analysis_at_speed() {
    let params = Parameters {
        geometric_stiffening: true,
        // C = βI commutes with any stiffness: each eigenvalue pair has |λ|² = ω² of the
        // stiffened beam exactly.
        stiffness_damping: 0.0,
        mass_damping: 1.0,
        ..Parameters::model_ii()
    };
    let link = FlexibleLink::new(&params).unwrap();
    let speed = 30.0;
    let full = Modes::at_speed(link.beam(), speed, true);
    // Truncated to the 8 lowest modes: the coupling to the dropped ones is θ̇²G against gaps of
    // 10⁴ rad/s and more, so it shifts the three lowest frequencies by far less than 1e-6.
    let lm = LinearModel::new(&link, speed).unwrap().truncated(8);
    assert!(lm.coupled());
    let modes = underdamped(&lm.eigenvalues().unwrap());
    for (i, (&(w, _), w2)) in modes
        .iter()
        .zip(full.eigenvalues.iter())
        .take(3)
        .enumerate()
    {
        let want = w2.sqrt();
        assert!((w - want).abs() < 1e-6 * want, "mode {i}: {w} vs {want}");
    }
    // Stiffening raises mode 1 above the unstiffened ω1² − θ̇².
    let w1 = 2.0 * std::f64::consts::PI * link.natural_frequencies(0.0)[0];
    assert!(modes[0].0.powi(2) > w1 * w1 - speed * speed);
}

#[test]
fn one_mode_discretisation_is_the_closed_form_update() {
    let lm = LinearModel::from_parameters(&Parameters::model_ii(), 0.0)
        .unwrap()
        .truncated(1);
    assert_eq!(
        (lm.a.shape(), lm.b.shape(), lm.c.shape()),
        ((2, 2), (2, 2), (3, 2))
    );
    let dm = lm.discretize(H).unwrap();
    let p = Propagator::new(lm.omega2[0], lm.damping[0], H);
    let (f, b) = (lm.b[(1, 0)], lm.b[(1, 1)]);
    let want = [
        (dm.phi[(0, 0)], p.u),
        (dm.phi[(0, 1)], p.w),
        (dm.phi[(1, 0)], -p.k * p.w),
        (dm.phi[(1, 1)], p.w_dot),
        (dm.gamma[(0, 0)], p.w1 * f),
        (dm.gamma[(1, 0)], p.w * f),
        (dm.gamma[(0, 1)], p.w1 * b),
        (dm.gamma[(1, 1)], p.w * b),
    ];
    for (i, (got, expected)) in want.into_iter().enumerate() {
        assert!(
            (got - expected).abs() <= 1e-12 * expected.abs(),
            "entry {i}: {got} vs {expected}"
        );
    }
}

#[test]
fn open_loop_eigenvalues_carry_the_plants_modal_damping() {
    let lm = LinearModel::from_parameters(&Parameters::model_ii(), 0.0).unwrap();
    let dm = lm.discretize(H).unwrap();
    let strain = dm.c.rows(0, 1).into_owned();
    let voltage = dm.gamma.columns(1, 1).into_owned();
    let modes = closed_loop_modes(&dm.phi, &voltage, &strain, &Controller::gain(0.0), 0).unwrap();
    assert_eq!(modes.len(), 2 * lm.mode_count());
    let mut oscillating: Vec<f64> = modes
        .iter()
        .filter(|m| m.z.im > 0.0)
        .map(|m| m.damping_ratio)
        .collect();
    oscillating.sort_by(f64::total_cmp);
    let alpha = Parameters::model_ii().stiffness_damping;
    let mut closed_form: Vec<f64> = lm
        .omega2
        .iter()
        .map(|w2| alpha * w2 / (2.0 * w2.sqrt()))
        .filter(|&z| z < 1.0)
        .collect();
    closed_form.truncate(3);
    for (i, want) in closed_form.iter().enumerate() {
        let got = oscillating[i];
        assert!(
            (got - want).abs() < 1e-8 * want,
            "mode {i}: ζ {got} vs {want}"
        );
    }
    // Least damped first.
    assert!(modes
        .windows(2)
        .all(|w| w[0].damping_ratio <= w[1].damping_ratio));
}

/// One mode, C = [s, 0], Γ = [g1, g2]ᵀ, u = K y.
struct OneMode {
    phi: DMatrix<f64>,
    gamma: DMatrix<f64>,
    c: DMatrix<f64>,
}

fn one_mode() -> OneMode {
    let dm = LinearModel::from_parameters(&Parameters::model_ii(), 0.0)
        .unwrap()
        .truncated(1)
        .discretize(H)
        .unwrap();
    OneMode {
        phi: dm.phi.clone(),
        gamma: dm.gamma.columns(1, 1).into_owned(),
        c: dm.c.rows(0, 1).into_owned(),
    }
}

#[test]
fn p_control_without_delay_matches_the_hand_derived_roots() {
    let p = one_mode();
    let (s, g1, g2) = (p.c[(0, 0)], p.gamma[0], p.gamma[1]);
    let f = &p.phi;
    // Gains around the scale at which K s g stays a fraction of Φ's entries.
    let unit = 1.0 / (s * g2).abs();
    for k in [0.2 * unit, -0.2 * unit, 0.01 * unit] {
        // Φ + Γ K C = [[φ11 + K s g1, φ12], [φ21 + K s g2, φ22]]
        let tr = f[(0, 0)] + f[(1, 1)] + k * s * g1;
        let det = f[(0, 0)] * f[(1, 1)] - f[(0, 1)] * f[(1, 0)]
            + k * s * (g1 * f[(1, 1)] - g2 * f[(0, 1)]);
        let disc = det - 0.25 * tr * tr;
        assert!(disc > 0.0, "complex pair expected");
        let want = Complex::new(0.5 * tr, disc.sqrt());
        let modes = closed_loop_modes(&p.phi, &p.gamma, &p.c, &Controller::gain(k), 0).unwrap();
        let got = modes.iter().find(|m| m.z.im > 0.0).unwrap();
        assert!((got.z - want).norm() < 1e-12, "K {k}: {} vs {want}", got.z);
        let zeta = -want.norm().ln() / (want.norm().ln().powi(2) + want.arg().powi(2)).sqrt();
        assert!((got.damping_ratio - zeta).abs() < 1e-9 * zeta.abs().max(1e-6));
    }
}

#[test]
fn p_control_with_one_sample_delay_solves_its_cubic() {
    let p = one_mode();
    let (s, g1, g2) = (p.c[(0, 0)], p.gamma[0], p.gamma[1]);
    let f = &p.phi;
    let k = 0.1 / (s * g2).abs();
    let tr = f[(0, 0)] + f[(1, 1)];
    let det = f[(0, 0)] * f[(1, 1)] - f[(0, 1)] * f[(1, 0)];
    // det(zI − [[Φ, Γ], [K C, 0]]) = z(z² − tr z + det) − K s((z − φ22) g1 + φ12 g2)
    let poly = |z: Complex<f64>| {
        z * (z * z - z * tr + det) - k * s * ((z - f[(1, 1)]) * g1 + f[(0, 1)] * g2)
    };
    let modes = closed_loop_modes(&p.phi, &p.gamma, &p.c, &Controller::gain(k), 1).unwrap();
    assert_eq!(modes.len(), 3);
    // Vieta: the roots' product is −K s (φ22 g1 − φ12 g2).
    let product = modes.iter().fold(Complex::new(1.0, 0.0), |a, m| a * m.z);
    let want = -k * s * (f[(1, 1)] * g1 - f[(0, 1)] * g2);
    assert!(
        (product.re - want).abs() < 1e-10 * want.abs().max(1e-12),
        "{product} vs {want}"
    );
    for m in &modes {
        assert!(poly(m.z).norm() < 1e-12, "z = {} leaves {}", m.z, poly(m.z));
    }
}

#[test]
fn mismatched_shapes_and_bad_steps_are_refused() {
    let p = one_mode();
    let wrong = Controller {
        d: DMatrix::zeros(2, 1),
        ..Controller::gain(1.0)
    };
    assert!(closed_loop_modes(&p.phi, &p.gamma, &p.c, &wrong, 0).is_err());
    assert!(closed_loop_modes(&p.phi, &p.gamma, &p.c, &Controller::gain(1.0), 2).is_err());
    let lm = LinearModel::from_parameters(&Parameters::model_i(), 0.0).unwrap();
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        let e = lm.discretize(h).unwrap_err().to_string();
        assert!(e.contains("step"), "{e}");
    }
    assert!(LinearModel::from_parameters(&Parameters::model_i(), f64::NAN).is_err());
    // Model I has no actuator: its voltage column and moment feedthrough are zero.
    assert!(lm.b.column(1).iter().all(|&x| x == 0.0) && lm.d[(2, 1)] == 0.0);
}

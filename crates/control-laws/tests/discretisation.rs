//! The Tustin-prewarped filters against the continuous ones: the discrete frequency response,
//! measured by running the difference equation on a sinusoid, equals F at the warped frequency
//! (and F itself at the prewarp frequency); the step response converges to the closed form at
//! second order in T; the controller's output is the law's formula, clamped.

use control_laws::{
    Biquad, BiquadState, ContinuousSecondOrder, Controller, ControllerParameters, Law,
};
use std::f64::consts::PI;

/// Steady-state gain of running `q` on sin(ωkT): amplitude and phase by least squares on the
/// last whole periods, as (re, im) of the response.
fn measured_response(q: &Biquad, omega: f64, period: f64) -> (f64, f64) {
    let mut state = BiquadState::default();
    let samples_per_cycle = 2.0 * PI / (omega * period);
    let settle = (40.0 * samples_per_cycle).max(20000.0) as usize;
    let window = (10.0 * samples_per_cycle).round() as usize;
    let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for k in 0..settle + window {
        let phase = omega * k as f64 * period;
        let y = q.step(&mut state, phase.sin());
        if k >= settle {
            let (s, c) = phase.sin_cos();
            ss += s * s;
            sc += s * c;
            cc += c * c;
            ys += y * s;
            yc += y * c;
        }
    }
    // y ≈ a·sin + b·cos = Re·sin + Im·cos for H = Re + j·Im.
    let det = ss * cc - sc * sc;
    ((ys * cc - yc * sc) / det, (yc * ss - ys * sc) / det)
}

#[test]
fn frequency_response_is_the_continuous_one_at_the_warped_frequency() {
    let period = 1e-3;
    let w0 = 2.0 * PI * 9.6;
    for (name, f, w_p) in [
        ("PPF", ContinuousSecondOrder::low_pass(w0, 0.5), w0),
        (
            "differentiator",
            ContinuousSecondOrder::band_limited_derivative(2.0 * PI * 20.0, 0.7),
            2.0 * PI * 20.0,
        ),
    ] {
        let q = Biquad::tustin_prewarped(&f, w_p, period);
        let k = w_p / (w_p * period / 2.0).tan();
        for hz in [1.0, 5.0, 9.6, 20.0, 60.0, 200.0] {
            let w = 2.0 * PI * hz;
            let warped = k * (w * period / 2.0).tan();
            let expected = f.response((0.0, warped));
            let got = measured_response(&q, w, period);
            let err = ((got.0 - expected.0).powi(2) + (got.1 - expected.1).powi(2)).sqrt();
            let mag = expected.0.hypot(expected.1);
            assert!(
                err < 1e-6 * mag,
                "{name} at {hz} Hz: {got:?} vs {expected:?}"
            );
            // The coefficients' own evaluation agrees with the simulation.
            let h = q.response(w, period);
            assert!((h.0 - got.0).abs() + (h.1 - got.1).abs() < 1e-6 * mag);
        }
        // At the prewarp frequency the discrete filter is exactly F(jω_p).
        let at_p = q.response(w_p, period);
        let exact = f.response((0.0, w_p));
        assert!(
            (at_p.0 - exact.0).abs() + (at_p.1 - exact.1).abs() < 1e-12,
            "{name}"
        );
    }
}

#[test]
fn step_response_converges_to_the_closed_form_at_second_order() {
    // ω²/(s² + 2ζω s + ω²) step response: 1 − e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t).
    let (w, zeta): (f64, f64) = (2.0 * PI * 9.6, 0.3);
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let exact =
        |t: f64| 1.0 - (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
    let worst = |period: f64| {
        let q = Biquad::tustin_prewarped(&ContinuousSecondOrder::low_pass(w, zeta), w, period);
        let mut s = BiquadState::default();
        let steps = (0.5 / period).round() as usize;
        (0..steps)
            .map(|k| {
                // The sample at t = 0 is the step's midpoint value for the trapezoid rule.
                let x = if k == 0 { 0.5 } else { 1.0 };
                (q.step(&mut s, x) - exact(k as f64 * period)).abs()
            })
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (worst(2e-3), worst(1e-3));
    assert!(fine < 2e-3, "error at 1 ms: {fine}");
    let order = (coarse / fine).log2();
    assert!((order - 2.0).abs() < 0.2, "observed order {order}");
}

#[test]
fn the_laws_outputs_are_their_formulas_clamped() {
    let base = ControllerParameters {
        strain_reference: 1e-5,
        ..ControllerParameters::default()
    };
    // P: E = (Kp/d1)(ε − ε_d).
    let mut p = Controller::new(&ControllerParameters {
        law: Law::Proportional,
        ..base.clone()
    })
    .unwrap();
    let e = p.sample(5e-5).unwrap();
    assert!((e - 600.0 / 1e-3 * 4e-5).abs() < 1e-9);
    assert_eq!(p.sample(1.0).unwrap(), 150.0);
    assert_eq!(p.sample(-1.0).unwrap(), -150.0);
    // PPF: a constant error ε − ε_d settles ξ at it, so E → −(Gp/d1)(ε − ε_d).
    let mut f = Controller::new(&ControllerParameters {
        law: Law::PositivePositionFeedback,
        ..base.clone()
    })
    .unwrap();
    let mut e = 0.0;
    for _ in 0..5000 {
        e = f.sample(1e-5 + 1e-7).unwrap();
    }
    assert!((e + 2000.0 / 1e-3 * 1e-7).abs() < 1e-9, "{e}");
    // Strain rate: a ramp ε = r·t settles at E = (Kd/d1)·r·x/tan(x), x = ωc·T/2: the Tustin
    // map's slope at DC, dω_w/dω = k·T/2, when prewarped at ωc.
    let mut d = Controller::new(&ControllerParameters {
        law: Law::StrainRate,
        ..base
    })
    .unwrap();
    let rate = 1e-4;
    for k in 0..5000 {
        e = d.sample(1e-5 + rate * k as f64 * 1e-3).unwrap();
    }
    let x = 2.0 * PI * 20.0 * 1e-3 / 2.0;
    assert!((e - 20.0 / 1e-3 * rate * x / x.tan()).abs() < 1e-9, "{e}");
}

#[test]
fn bad_values_are_refused_by_name() {
    let msg = |c: ControllerParameters| Controller::new(&c).unwrap_err().to_string();
    let d = ControllerParameters::default;
    assert!(msg(ControllerParameters {
        piezo_constant: 0.0,
        ..d()
    })
    .starts_with("piezo_constant = 0"));
    assert!(msg(ControllerParameters {
        sample_period: -1.0,
        ..d()
    })
    .starts_with("sample_period = -1"));
    assert!(msg(ControllerParameters {
        ppf_frequency: 600.0,
        ..d()
    })
    .starts_with("ppf_frequency = 600"));
    assert!(msg(ControllerParameters {
        ppf_gain: f64::NAN,
        ..d()
    })
    .starts_with("ppf_gain = NaN"));
    assert!(msg(ControllerParameters {
        voltage_min: 10.0,
        voltage_max: 0.0,
        ..d()
    })
    .starts_with("voltage_min = 10"));
    assert!(msg(ControllerParameters {
        differentiator_damping: 0.0,
        ..d()
    })
    .starts_with("differentiator_damping = 0"));
    let mut c = Controller::new(&d()).unwrap();
    assert_eq!(
        c.sample(f64::NAN).unwrap_err().to_string(),
        "strain = NaN is not finite"
    );
    assert_eq!(c.state().samples, 0);
}

#[test]
fn a_step_runs_whole_samples_or_is_refused() {
    use control_laws::samples_in;
    assert_eq!(samples_in(1e-3, 1e-3).unwrap(), 1);
    assert_eq!(samples_in(0.01, 1e-3).unwrap(), 10);
    // 0.1 + 0.2 style rounding of a master's summed steps is accepted.
    assert_eq!(samples_in(0.1 + 0.2, 1e-3).unwrap(), 300);
    for bad in [1.5e-3, 5e-4, 0.0, -1e-3, f64::NAN, 1e12] {
        let msg = samples_in(bad, 1e-3).unwrap_err().to_string();
        assert!(
            msg.contains("not a whole multiple of sample_period"),
            "{bad}: {msg}"
        );
    }
    // Ten samples in one step equal ten steps of one sample; preview does not change state.
    let p = ControllerParameters::default();
    let (mut one, mut ten) = (Controller::new(&p).unwrap(), Controller::new(&p).unwrap());
    for _ in 0..10 {
        one.advance(3e-5, 1e-3).unwrap();
    }
    ten.advance(3e-5, 1e-2).unwrap();
    assert_eq!(one.state(), ten.state());
    let before = *ten.state();
    let v = ten.preview(-2e-5).unwrap();
    assert_eq!(*ten.state(), before);
    assert_eq!(v, ten.clone().sample(-2e-5).unwrap());
    assert!(ten.advance(3e-5, 1.5e-3).is_err());
    assert_eq!(*ten.state(), before);
}

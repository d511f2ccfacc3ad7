//! Each figure on records whose answer is known by construction.

use super::*;

/// t_k = k·h, as the demo computes its communication points (never accumulated).
fn times(n: usize, h: f64) -> Vec<f64> {
    (0..n).map(|k| k as f64 * h).collect()
}

#[test]
fn peak_is_the_largest_magnitude_and_signed_peak_keeps_its_sign() {
    let x = [0.5, -4.0, 3.0, 4.0];
    assert_eq!(peak(&x), 4.0);
    // −4 comes first: a tie keeps the earlier sample.
    assert_eq!(signed_peak(&x), -4.0);
    assert_eq!(signed_peak(&[1.0, 2.0, -1.5]), 2.0);
    assert_eq!(peak(&[]), 0.0);
    assert!(peak(&[1.0, f64::NAN]).is_nan());
    assert!(signed_peak(&[f64::INFINITY]).is_nan());
}

#[test]
fn settling_time_is_the_last_sample_outside_the_band() {
    let t = times(6, 1.0);
    // Own peak 5: band 0.1; the last sample above it is x₄ = 0.5 at t = 4.
    let x = [0.0, 5.0, -3.0, 1.5, 0.5, -0.05];
    assert_eq!(settling_time(&t, &x, None), Some(4.0));
    // Against a peak of 50 the band is 1: the last sample above it is x₃ = 1.5 at t = 3.
    assert_eq!(settling_time(&t, &x, Some(-50.0)), Some(3.0));
    // Against a peak of 500 (band 10) nothing is outside.
    assert_eq!(settling_time(&t, &x, Some(500.0)), Some(0.0));
    // Exactly on the band is inside it: |x| must exceed 2 %.
    assert_eq!(
        settling_time(&t, &[0.0, 100.0, 2.0, 0.0, 0.0, 0.0], None),
        Some(1.0)
    );
    // Still outside at the last sample: unsettled.
    assert_eq!(settling_time(&t[..3], &[0.0, 1.0, 0.5], None), None);
    assert_eq!(settling_time(&t[..2], &[1.0, f64::NAN], None), None);
}

#[test]
#[should_panic(expected = "settling_time: 2 times for 3 samples")]
fn settling_time_refuses_times_that_do_not_match() {
    settling_time(&[0.0, 1.0], &[0.0, 1.0, 2.0], None);
}

#[test]
fn residual_rms_averages_the_half_open_window_after_the_move() {
    let h = 1e-3;
    let t = times(3301, h); // 0 … 3.3 s
    let move_end = 0.3;
    // 3 inside the window [0.3, 2.3), 100 at its excluded end and 7 before it.
    let x: Vec<f64> = t
        .iter()
        .map(|&s| {
            if s < 0.3 - 1e-9 {
                7.0
            } else if s < 2.3 - 1e-9 {
                3.0
            } else {
                100.0
            }
        })
        .collect();
    let w = residual_window(&t, move_end).unwrap();
    assert_eq!(
        (w.start, w.end),
        (300, 2300),
        "2 s at 1 kHz is 2000 samples"
    );
    assert_eq!(residual_rms(&t, &x, move_end), Some(3.0));
    // A sine over whole periods: RMS = A/√2.
    let s: Vec<f64> = t
        .iter()
        .map(|&s| 0.01 * (2.0 * std::f64::consts::PI * 5.0 * s).sin())
        .collect();
    let rms = residual_rms(&t, &s, move_end).unwrap();
    assert!((rms / (0.01 / 2f64.sqrt()) - 1.0).abs() < 1e-12, "{rms}");
}

#[test]
fn residual_rms_is_none_when_the_record_stops_before_the_window_ends() {
    let t = times(2300, 1e-3); // the last sample is 2.299 s < 2.3 s
    let x = vec![1.0; t.len()];
    assert_eq!(residual_window(&t, 0.3), None);
    assert_eq!(residual_rms(&t, &x, 0.3), None);
    // With the sample at 2.3 s the window is covered, though that sample is not in it.
    let t = times(2301, 1e-3);
    let mut x = vec![1.0; t.len()];
    x[2300] = 1e9;
    assert_eq!(residual_rms(&t, &x, 0.3), Some(1.0));
    assert_eq!(residual_rms(&t, &x, f64::NAN), None);
}

#[test]
fn saturation_counts_the_steps_held_at_the_limits_magnitude() {
    let h = 1e-3;
    let v = [0.0, 150.0, 150.0 * (1.0 - 1e-13), -150.0, 149.9, 0.0, 10.0];
    // Two steps at +150 V (one of them within the tolerance), one at −150 V; 149.9 V is not.
    assert_eq!(saturation_time(&v, h, 150.0), 3.0 * h);
    assert_eq!(saturation_time(&v, h, 200.0), 0.0);
    assert_eq!(max_voltage(&v), 150.0);
    assert!(saturation_time(&[f64::NAN], h, 150.0).is_nan());
}

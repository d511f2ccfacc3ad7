//! Step sizes that differ in their last bits, as a master passes them when it computes
//! h = t₊ − t from an integer clock (libcosim counts nanoseconds), must give the results of
//! the step size it means, to within what those bits change.

use flexible_link_model::{FlexibleLink, Inputs, Parameters};

const STEPS: usize = 2000;

/// The bang-bang 90° move in 0.3 s, as constant accelerations over 1 ms steps.
fn motor_acceleration(k: usize) -> f64 {
    let a = 4.0 * std::f64::consts::FRAC_PI_2 / 0.3_f64.powi(2);
    match k {
        0..150 => a,
        150..300 => -a,
        _ => 0.0,
    }
}

/// Strain after each step, the steps from `times` (STEPS + 1 communication points).
fn strains(times: &[f64]) -> Vec<f64> {
    let mut link = FlexibleLink::new(&Parameters::default()).unwrap();
    (0..STEPS)
        .map(|k| {
            let inputs = Inputs {
                motor_acceleration: motor_acceleration(k),
                ..Inputs::default()
            };
            link.advance(times[k + 1] - times[k], &inputs).unwrap();
            link.outputs(0.0).strain
        })
        .collect()
}

#[test]
fn a_nanosecond_clock_gives_the_one_millisecond_results() {
    let exact: Vec<f64> = (0..=STEPS).map(|k| k as f64 * 1e-3).collect();
    let nanoseconds: Vec<f64> = (0..=STEPS).map(|k| (k * 1_000_000) as f64 / 1e9).collect();
    let longest = nanoseconds
        .windows(2)
        .map(|t| (t[1] - t[0]) / 1e-3 - 1.0)
        .fold(0.0, f64::max);
    assert!(longest > 0.0, "some steps are longer than 1 ms");
    let (a, b) = (strains(&exact), strains(&nanoseconds));
    let peak = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let diff = a
        .iter()
        .zip(&b)
        .fold(0.0_f64, |m, (x, y)| m.max((x - y).abs()));
    // Steps differ by at most ~1e-13 relative, and the strain is a smooth function of them:
    // a difference beyond 1e-11 of the peak is a jump (one more substep took 2.4e-9).
    assert!(
        diff <= 1e-11 * peak,
        "{:.2e} of the peak (steps up to {longest:.1e} longer than 1 ms)",
        diff / peak
    );
}

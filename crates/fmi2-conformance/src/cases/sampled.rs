//! Sampled FMUs (those with a `sample_period` parameter, the controller and the servo): a
//! communication step that is not a whole number of samples is refused, naming the step and
//! the period, and refused rather than failed: the outputs stay as they were and a whole step
//! then goes on.

use crate::master::OK;
use crate::subject::{real_start, Subject};

/// A step of 1.5 sample periods is refused with fmi2Error, its message naming the step and
/// `sample_period`; every Real output keeps its bits, and a step of one period then succeeds.
/// FMUs without a `sample_period` parameter have nothing to check.
pub fn fractional_steps(s: &Subject) {
    let Some(period) = s.description.variable_named("sample_period") else {
        return;
    };
    let period = real_start(period);
    let f = s.initialized("fractional");
    // Non-zero inputs, so that a step taken by mistake would move the outputs.
    for (i, v) in s.real_inputs().iter().enumerate() {
        assert_eq!(
            f.set_real(v.value_reference, 1e-4 * (i + 1) as f64),
            OK,
            "{}",
            f.log()
        );
    }
    let outputs = s.real_outputs();
    let before = f.get_reals(&outputs);
    let h = 1.5 * period;
    f.expect_error(
        f.step(0.0, h),
        &[
            &format!("step {h} s"),
            "not a whole multiple of sample_period",
        ],
    );
    let after = f.get_reals(&outputs);
    let bits = |x: &[f64]| x.iter().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(
        bits(&after),
        bits(&before),
        "a refused step moved the outputs"
    );
    assert_eq!(f.step(0.0, period), OK, "{}", f.log());
}

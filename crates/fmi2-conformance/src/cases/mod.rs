//! The conformance cases: glue-level behaviour every FMU of the workspace must show, each a
//! function over a loaded [`Subject`] that panics with what it found wrong. They read what they
//! need of the FMU (variables, causalities, types, bounds, start values, the step size) from its
//! description; model-specific expectations stay in each model's own tests.
//!
//! [`CASES`] lists them for a runner; `tests/every_fmu.rs` runs each on every discovered FMU.

pub mod access;
pub mod directional;
pub mod exchange;
pub mod phase;
pub mod sampled;
pub mod state;
pub mod threads;
pub mod values;

use crate::master::{Fmu, OK};
use crate::subject::Subject;

/// A case: its name and its function.
pub type Case = (&'static str, fn(&Subject));

/// Every case, by name.
pub const CASES: &[Case] = &[
    ("calls_in_the_wrong_phase", phase::calls_in_the_wrong_phase),
    ("a_null_component", phase::a_null_component),
    (
        "unknown_vrs_and_wrong_types",
        access::unknown_vrs_and_wrong_types,
    ),
    ("null_arrays", access::null_arrays),
    (
        "parameters_after_initialisation",
        access::parameters_after_initialisation,
    ),
    ("non_finite_reals", values::non_finite_reals),
    ("integers_out_of_range", values::integers_out_of_range),
    ("reals_out_of_range", values::reals_out_of_range),
    ("state_round_trips", state::round_trips),
    ("refused_state_bytes", state::refused_bytes),
    ("state_handles", state::handles),
    ("threads", threads::eight_instances_on_four_threads),
    (
        "instantiate_model_exchange",
        exchange::instantiate_model_exchange,
    ),
    (
        "model_exchange_calls_in_the_wrong_phase",
        exchange::model_exchange_calls_in_the_wrong_phase,
    ),
    (
        "model_exchange_bad_sizes",
        exchange::model_exchange_bad_sizes,
    ),
    (
        "model_exchange_null_pointers_and_non_finite_values",
        exchange::model_exchange_null_pointers_and_non_finite_values,
    ),
    ("model_exchange_states", exchange::model_exchange_states),
    (
        "directional_derivatives",
        directional::directional_derivatives,
    ),
    ("fractional_steps", sampled::fractional_steps),
];

/// Drives `f` from step `n0` for `count` steps of the description's step size, every Real
/// input following its own slow sine (scaled by `scale`; inputs declare no useful amplitude, so
/// a small one keeps every model in its valid range); returns every Real output's bits after
/// each step.
pub fn drive(s: &Subject, f: &Fmu, n0: usize, count: usize, scale: f64) -> Vec<u64> {
    let h = s.step_size();
    let inputs = s.real_inputs();
    let outputs = s.real_outputs();
    let mut bits = Vec::with_capacity(count * outputs.len());
    for n in n0..n0 + count {
        let t = n as f64 * h;
        for (i, v) in inputs.iter().enumerate() {
            let x = 1e-4 * scale * (0.05 * (i + 1) as f64 * n as f64 + 0.3 * scale).sin();
            assert_eq!(
                f.set_real(v.value_reference, x),
                OK,
                "fmi2SetReal({} = {x}): {:?}",
                v.name,
                f.messages()
            );
        }
        assert_eq!(f.step(t, h), OK, "fmi2DoStep({t}, {h}): {:?}", f.messages());
        bits.extend(f.get_reals(&outputs).iter().map(|x| x.to_bits()));
    }
    bits
}

/// Asserts a trace of [`drive`] is not constant: a run that does not move could not show a
/// state mix-up.
#[track_caller]
pub fn assert_moves(trace: &[u64], width: usize) {
    assert!(width > 0, "the FMU has no Real output to compare");
    let first = &trace[..width];
    assert!(
        trace.chunks(width).any(|c| c != first),
        "the outputs never change over the run"
    );
}

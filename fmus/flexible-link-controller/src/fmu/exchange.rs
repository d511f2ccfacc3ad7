//! The controller in Model Exchange: no continuous state; its discrete states (the filter's
//! state and the held voltage) change at time events, one every sample_period from the start
//! time, when fmi2NewDiscreteStates takes the strain sample. Between samples the output is the
//! voltage held; at a sample instant, before the update, it is the voltage the sample will
//! give, as in Co-Simulation at a communication point.

use fmi2_export::{Context, Phase, TIME_TOLERANCE};

use control_laws::{ControlError, Controller};

/// The time of the controller's next sample: the start time plus one period per sample taken
/// (counted, never accumulated, so sample instants do not drift).
pub fn next_sample(ctx: &Context, c: &Controller) -> f64 {
    ctx.start_time() + c.state().samples as f64 * c.parameters().sample_period
}

/// Whether a sample is due at the FMU's time (within the glue's time tolerance).
pub fn sample_due(ctx: &Context, c: &Controller) -> bool {
    let t = ctx.time();
    t >= next_sample(ctx, c) - TIME_TOLERANCE * t.abs().max(1.0)
}

/// The output as Model Exchange sees it: the voltage held between samples, and at a sample
/// instant in event mode the voltage that sample gives for `strain`.
pub fn output(ctx: &Context, c: &Controller, strain: f64) -> Result<f64, ControlError> {
    if ctx.phase() != Phase::ContinuousTimeMode && sample_due(ctx, c) {
        c.preview(strain)
    } else {
        Ok(c.state().voltage)
    }
}

/// The discrete update at an event: every sample due by now, with `strain` (one, unless the
/// master let time pass sample instants without an event); the time of the next sample.
pub fn update(ctx: &Context, c: &mut Controller, strain: f64) -> Result<f64, ControlError> {
    while sample_due(ctx, c) {
        c.sample(strain)?;
    }
    Ok(next_sample(ctx, c))
}

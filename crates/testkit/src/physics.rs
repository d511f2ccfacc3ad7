//! Helpers of the model tests (several of them use these), over `flexible_link_piezo::model`.

use flexible_link_piezo::model::{Beam, FlexibleLink, Inputs, Mesh, Section, Segment};

/// A uniform clamped–free beam of `n` elements of `section`, no hub radius.
///
/// # Panics
/// If the mesh cannot be built (`n` = 0 or an invalid section).
pub fn uniform_beam(section: &Section, n: usize) -> Beam {
    let mesh = Mesh::build(&[Segment::of(section, section.length, n)], None, 1)
        .expect("a uniform mesh of a valid section");
    Beam::assemble(&mesh, 0.0, 0.0)
}

/// Runs `link` with θ̈ sampled from `accel` at the start of each step of `h` for `steps`
/// steps and a voltage law of the strain; returns the gauge strain after every step.
///
/// # Panics
/// If a step fails.
pub fn run(
    link: &mut FlexibleLink,
    h: f64,
    steps: usize,
    accel: impl Fn(f64) -> f64,
    voltage: impl Fn(f64) -> f64,
) -> Vec<f64> {
    let mut out = Vec::with_capacity(steps);
    let mut strain = link.outputs(0.0).strain;
    for k in 0..steps {
        let t = k as f64 * h;
        let inputs = Inputs {
            motor_acceleration: accel(t),
            actuator_voltage: voltage(strain),
            ..Inputs::default()
        };
        link.advance(h, &inputs).expect("a step of the model");
        strain = link.outputs(inputs.actuator_voltage).strain;
        out.push(strain);
    }
    out
}

//! Speed of the beam model: one communication step, steady and during a move, on Model II
//! (22 elements) and refined ×10 (220 elements), and with the step sizes of a nanosecond
//! clock (libcosim's); a whole 90° move; the 30 s scenario (a fast
//! move, then free vibration with the actuator driven from the gauge); and the cost of
//! building the model. `cargo bench --bench model` prints the medians.
// criterion_group! and criterion_main! define functions that cannot carry doc comments.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, BatchSize, Criterion};
use flexible_link_piezo::model::{FlexibleLink, Inputs, LinkState, Parameters};
use motion_laws::{Profile, Shape};
use std::f64::consts::FRAC_PI_2;

/// The communication step of the run cases [s].
const STEP: f64 = 1e-3;
/// 90° in 0.3 s: 300 steps of 1 ms, every one of them accelerating (the motion crate's cycloid).
fn cycloidal_move() -> Profile {
    Profile::new(Shape::Cycloidal, FRAC_PI_2, 0.3, 0.0).expect("a valid move")
}
/// Gauge-to-voltage gain of the 30 s scenario's stand-in controller [V per unit strain]; the
/// driver's ±150 V limit keeps the loop bounded whatever its sign does.
const FEEDBACK_GAIN: f64 = -1e6;

fn model(refinement: usize) -> FlexibleLink {
    let p = Parameters {
        mesh_refinement: refinement,
        ..Parameters::model_ii()
    };
    let mut link = FlexibleLink::new(&p).unwrap();
    let n = link.integrator().mode_count();
    // A ringing link, so no step works on zeros.
    link.set_state(LinkState {
        motor_angle: 0.0,
        motor_speed: 0.0,
        q: (0..n).map(|i| 1e-4 / (1.0 + i as f64)).collect(),
        q_dot: vec![0.0; n],
    })
    .unwrap();
    link
}

/// Steps of a link between resets to its ringing start: 0.5 s of simulated time, so that the
/// free vibration never decays into subnormal numbers (after some 100 s it does, and a step
/// then costs several times as much: a property of the arithmetic, not of the model).
const RESET_EVERY: u64 = 500;

/// Times `iters` calls of `step` on `link`, resetting its state every [`RESET_EVERY`] steps
/// (the resets are not timed).
fn timed_steps(
    link: &mut FlexibleLink,
    iters: u64,
    mut step: impl FnMut(&mut FlexibleLink),
) -> std::time::Duration {
    let start = link.state().clone();
    let mut total = std::time::Duration::ZERO;
    let mut left = iters;
    while left > 0 {
        let batch = left.min(RESET_EVERY);
        link.set_state(start.clone()).unwrap();
        let t = std::time::Instant::now();
        for _ in 0..batch {
            step(link);
        }
        total += t.elapsed();
        left -= batch;
    }
    total
}

fn steps(c: &mut Criterion) {
    for refinement in [1, 10] {
        let elements = 22 * refinement;
        // Hub at rest or turning steadily: the step reuses its propagators.
        let mut link = model(refinement);
        let held = Inputs {
            actuator_voltage: 20.0,
            ..Inputs::default()
        };
        c.bench_function(&format!("step 1 ms, {elements} elements, steady"), |b| {
            b.iter_custom(|iters| {
                timed_steps(&mut link, iters, |link| {
                    link.advance(black_box(1e-3), &held).unwrap();
                    black_box(link.outputs(held.actuator_voltage).strain);
                })
            })
        });
        // Hub accelerating: θ̇² changes within the step, which is then one fourth-order
        // substep whose propagators change with θ̇².
        let mut link = model(refinement);
        let moving = Inputs {
            motor_acceleration: 1e-3,
            actuator_voltage: 20.0,
            ..Inputs::default()
        };
        c.bench_function(
            &format!("step 1 ms, {elements} elements, accelerating"),
            |b| {
                b.iter_custom(|iters| {
                    timed_steps(&mut link, iters, |link| {
                        link.advance(black_box(1e-3), &moving).unwrap();
                        black_box(link.outputs(moving.actuator_voltage).strain);
                    })
                })
            },
        );
    }
    // The same accelerating step with h = t₊ − t from a nanosecond clock near t = 30 s, as
    // libcosim passes it: 1 ms to within a few ulps, changing on two steps in three.
    let clock: Vec<f64> = (30_000..31_000_u64)
        .map(|k| (k * 1_000_000) as f64 / 1e9)
        .collect();
    let sizes: Vec<f64> = clock.windows(2).map(|t| t[1] - t[0]).collect();
    let mut link = model(1);
    let moving = Inputs {
        motor_acceleration: 1e-3,
        actuator_voltage: 20.0,
        ..Inputs::default()
    };
    let mut k = 0;
    c.bench_function(
        "step 1 ms from a nanosecond clock, 22 elements, accelerating",
        |b| {
            b.iter_custom(|iters| {
                timed_steps(&mut link, iters, |link| {
                    k = (k + 1) % sizes.len();
                    link.advance(black_box(sizes[k]), &moving).unwrap();
                    black_box(link.outputs(moving.actuator_voltage).strain);
                })
            })
        },
    );
}

/// Runs `steps` steps of 1 ms from rest: the move's θ̈ held over each step, the actuator
/// driven from the gauge strain at the step's start. Returns the last strain.
fn run(link: &mut FlexibleLink, steps: usize) -> f64 {
    let mut strain = 0.0;
    let mv = cycloidal_move();
    for k in 0..steps {
        let inputs = Inputs {
            motor_acceleration: mv.acceleration_at(k as f64 * STEP),
            actuator_voltage: FEEDBACK_GAIN * strain,
            ..Inputs::default()
        };
        link.advance(STEP, &inputs).unwrap();
        strain = link.outputs(inputs.actuator_voltage).strain;
    }
    strain
}

fn runs(c: &mut Criterion) {
    let fresh = FlexibleLink::new(&Parameters::model_ii()).unwrap();
    let mut group = c.benchmark_group("run");
    group.sample_size(10);
    // Each iteration starts from a freshly built model at rest (the clone is not timed), so
    // whatever the integrator prepares on its first accelerating step is counted.
    group.bench_function("90° move, 300 steps of 1 ms, 22 elements", |b| {
        b.iter_batched(
            || fresh.clone(),
            |mut link| run(&mut link, 300),
            BatchSize::LargeInput,
        )
    });
    group.bench_function("30 s scenario, 30000 steps of 1 ms, 22 elements", |b| {
        b.iter_batched(
            || fresh.clone(),
            |mut link| run(&mut link, 30_000),
            BatchSize::LargeInput,
        )
    });
    group.finish();
}

fn build(c: &mut Criterion) {
    let p = Parameters::model_ii();
    c.bench_function("build Model II (assembly + modes)", |b| {
        b.iter(|| FlexibleLink::new(black_box(&p)).unwrap())
    });
}

criterion_group!(benches, steps, runs, build);
criterion_main!(benches);

//! Speed of the torque-driven hub (hub_drive = 2) on Model II (22 elements): one 1 ms
//! communication step (four 0.25 ms substeps) and one 10 ms step, the hub turning under a
//! changing drive torque with bearing friction and mass damping on, so every part of the
//! step's scheme works; building the coupled system, and that with a first step, which builds
//! the substep's update. `cargo bench --bench torque` prints the medians.
// criterion_group! and criterion_main! define functions that cannot carry doc comments.
#![allow(missing_docs)]

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use flexible_link_piezo::model::{FlexibleLink, HubDrive, Inputs, Parameters};

fn params() -> Parameters {
    Parameters {
        hub_drive: HubDrive::Torque,
        hub_inertia: 2e-3,
        hub_friction: 0.05,
        mass_damping: 0.3,
        ..Parameters::model_ii()
    }
}

/// The link after 0.1 s of a torque pulse: turning, bent and ringing.
fn moving_link() -> FlexibleLink {
    let mut link = FlexibleLink::new(&params()).unwrap();
    let pulse = Inputs {
        drive_torque: 0.1,
        actuator_voltage: 20.0,
        ..Inputs::default()
    };
    for _ in 0..100 {
        link.advance(1e-3, &pulse).unwrap();
    }
    link
}

fn steps(c: &mut Criterion) {
    let inputs = Inputs {
        drive_torque: 0.05,
        drive_torque_rate: -0.5,
        actuator_voltage: 20.0,
        ..Inputs::default()
    };
    for (name, h) in [("1 ms", 1e-3), ("10 ms", 1e-2)] {
        let start = moving_link();
        let mut link = start.clone();
        let mut k = 0;
        c.bench_function(&format!("torque mode: step {name}, 22 elements"), |b| {
            b.iter(|| {
                // Back to the same state now and then, so the hub never spins far away.
                k += 1;
                if k % 1000 == 0 {
                    link = start.clone();
                }
                link.advance(black_box(h), &inputs).unwrap();
                black_box(link.outputs(inputs.actuator_voltage).strain)
            })
        });
    }
}

fn build(c: &mut Criterion) {
    c.bench_function("torque mode: build Model II with its coupled modes", |b| {
        b.iter(|| black_box(FlexibleLink::new(&params()).unwrap()))
    });
    // The first step of a substep length also builds that length's update.
    let inputs = Inputs {
        drive_torque: 0.05,
        ..Inputs::default()
    };
    c.bench_function("torque mode: build Model II and take one 1 ms step", |b| {
        b.iter(|| {
            let mut link = FlexibleLink::new(&params()).unwrap();
            link.advance(1e-3, &inputs).unwrap();
            black_box(link.outputs(0.0).strain)
        })
    });
}

criterion_group!(benches, steps, build);
criterion_main!(benches);

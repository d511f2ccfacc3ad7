//! The cost of building the model, which is almost all eigen analysis: Model II (22 elements)
//! refined 1, 5, 10 and 20 times (44 to 880 DOFs). `cargo bench -p flexible-link-model --bench
//! eigen` prints the medians.
// criterion_group! and criterion_main! define functions that cannot carry doc comments.
#![allow(missing_docs)]

use std::time::Duration;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use flexible_link_model::{FlexibleLink, Parameters};

fn build(c: &mut Criterion) {
    let mut group = c.benchmark_group("build");
    // The finest meshes take a second or more per build: ten samples, no long warm-up.
    group.sample_size(10).warm_up_time(Duration::from_secs(1));
    for refinement in [1, 5, 10, 20] {
        let p = Parameters {
            mesh_refinement: refinement,
            ..Parameters::model_ii()
        };
        let name = format!("Model II r = {refinement} ({} elements)", 22 * refinement);
        group.bench_function(&name, |b| {
            b.iter(|| FlexibleLink::new(black_box(&p)).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, build);
criterion_main!(benches);

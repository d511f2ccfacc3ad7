//! The worst-case step: per-step times of the model over the 30 s showcase (the bang-bang 90°
//! move in 0.3 s, then free vibration), 1 ms steps on fmpy's clock (h = t₊ − t with
//! t = n · 1 ms, a dozen values that differ in their last bits), in-process: the model's
//! `advance` and `outputs`, without the FMI layer or a Python master, whose own costs would
//! drown the model's outliers.
//!
//! `cargo bench --bench step_times` prints, for Model II (22 elements) and refined ×20:
//! the initialisation (build, and the propagators of 1 ms steps computed ahead), the first
//! step, and over the other steps the median, p99.9 and max. On a shared machine a step that
//! is preempted is slow for reasons of its own, so the run is repeated and each step's time
//! taken as its minimum over the repeats: what remains slow is slow in every run (work the
//! step does), which is what the bound is about. The raw max of each run is printed too.
#![allow(missing_docs)]

use flexible_link_piezo::model::{FlexibleLink, Inputs, Parameters};
use motion_laws::{Profile, Shape};
use std::f64::consts::FRAC_PI_2;
use std::hint::black_box;
use std::time::Instant;

/// 30 s of 1 ms steps.
const STEPS: usize = 30_000;
const STEP: f64 = 1e-3;

fn percentile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

/// Per-step times [s] of one showcase run on a model built from `params`, and the time to
/// build and prepare it.
fn run(params: &Parameters, prepare: bool) -> (f64, Vec<f64>) {
    let mv = Profile::new(Shape::BangBang, FRAC_PI_2, 0.3, 0.0).expect("a valid move");
    let start = Instant::now();
    let mut link = FlexibleLink::new(params).unwrap();
    if prepare {
        link.prepare(STEP);
    }
    let init = start.elapsed().as_secs_f64();
    let mut times = Vec::with_capacity(STEPS);
    for n in 0..STEPS {
        // fmpy's clock: the communication points start + n · interval.
        let (t, t_next) = (n as f64 * STEP, (n + 1) as f64 * STEP);
        let inputs = Inputs {
            motor_acceleration: mv.acceleration_at(t),
            ..Inputs::default()
        };
        let begin = Instant::now();
        link.advance(black_box(t_next - t), &inputs).unwrap();
        black_box(link.outputs(0.0).strain);
        times.push(begin.elapsed().as_secs_f64());
    }
    (init, times)
}

fn report(name: &str, params: &Parameters, repeats: usize, prepare: bool) {
    let mut best = vec![f64::INFINITY; STEPS];
    let (mut inits, mut raw_max) = (Vec::new(), Vec::new());
    for _ in 0..repeats {
        let (init, times) = run(params, prepare);
        inits.push(init);
        raw_max.push(times[1..].iter().copied().fold(0.0, f64::max));
        for (b, t) in best.iter_mut().zip(&times) {
            *b = b.min(*t);
        }
    }
    let mut rest = best[1..].to_vec();
    rest.sort_by(f64::total_cmp);
    let (median, p999, max) = (
        percentile(&rest, 0.5),
        percentile(&rest, 0.999),
        rest[rest.len() - 1],
    );
    let worst_step = 1 + best[1..]
        .iter()
        .enumerate()
        .fold(0, |w, (i, t)| if *t > best[1 + w] { i } else { w });
    let us = |s: f64| s * 1e6;
    inits.sort_by(f64::total_cmp);
    raw_max.sort_by(f64::total_cmp);
    println!(
        "{name}{}: init {:.1} ms, first step {:.2} µs; steps 2..{STEPS}: median {:.2} µs, \
         p99.9 {:.2} µs, max {:.2} µs (step {worst_step}) = {:.1}× the median; \
         raw max per run {:.1}–{:.1} µs ({repeats} runs)",
        if prepare { "" } else { ", not prepared" },
        inits[inits.len() / 2] * 1e3,
        us(best[0]),
        us(median),
        us(p999),
        us(max),
        max / median,
        us(raw_max[0]),
        us(raw_max[raw_max.len() - 1]),
    );
}

fn main() {
    // `cargo bench` passes --bench; a filter argument is not supported.
    for (refinement, repeats) in [(1, 7), (20, 5)] {
        let params = Parameters {
            mesh_refinement: refinement,
            ..Parameters::model_ii()
        };
        let name = format!("{} elements", 22 * refinement);
        report(&name, &params, repeats, true);
        report(&name, &params, repeats, false);
    }
}

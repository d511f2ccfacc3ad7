//! Eight instances stepped from four threads at once give, bit for bit, what each gives alone.
//! Every instance runs its own scenario, so state shared between instances by mistake would
//! show as a difference.

use std::sync::{Arc, Barrier};
use std::thread;

use fmi2_description::Variable;

use crate::cases::{assert_moves, drive};
use crate::master::{Fmu, OK};
use crate::subject::{real_start, Subject};

const STEPS: usize = 600;
const CHUNK: usize = 100;

/// What makes scenario k its own: its inputs' amplitude and phase (see [`drive`]), and for an
/// FMU without inputs one fixed Real parameter scaled by 1 + k/100.
struct Scenarios<'a> {
    subject: &'a Subject,
    parameter: Option<&'a Variable>,
}

impl Scenarios<'_> {
    fn scale(k: usize) -> f64 {
        1.0 + k as f64
    }

    /// Instantiated, set up for scenario k and initialised.
    fn instance(&self, k: usize, prefix: &str) -> Fmu {
        let f = self.subject.instantiate(prefix);
        if let Some(p) = self.parameter {
            let x = real_start(p) * (1.0 + 0.01 * k as f64);
            assert_eq!(
                f.set_real(p.value_reference, x),
                OK,
                "{} = {x}: {}",
                p.name,
                f.log()
            );
        }
        f.init();
        f
    }

    fn alone(&self, k: usize) -> Vec<u64> {
        let f = self.instance(k, &format!("alone{k}"));
        drive(self.subject, &f, 0, STEPS, Self::scale(k))
    }
}

/// For an FMU without Real inputs, the first fixed Real parameter with a nonzero start that
/// still initialises and steps when scaled by 1.07 (the largest scenario's change).
fn scenario_parameter(s: &Subject) -> Option<&Variable> {
    if !s.real_inputs().is_empty() {
        return None;
    }
    let candidate = |p: &&Variable| {
        let f = s.instantiate("probe-parameter");
        f.set_real(p.value_reference, real_start(p) * 1.07) == OK
            && f.initialise(&[]) == OK
            && f.step(0.0, s.step_size()) == OK
    };
    let found = s
        .variables("Real", "parameter")
        .into_iter()
        .filter(|p| p.variability == "fixed" && real_start(p) != 0.0)
        .find(candidate);
    Some(found.expect("no input and no fixed Real parameter to vary between scenarios"))
}

/// The eight scenarios alone, then two per thread on four threads, compared bit for bit.
pub fn eight_instances_on_four_threads(s: &Subject) {
    let scenarios = Scenarios {
        subject: s,
        parameter: scenario_parameter(s),
    };
    let width = s.real_outputs().len();
    let reference: Vec<Vec<u64>> = (0..8).map(|k| scenarios.alone(k)).collect();
    for i in 0..8 {
        assert_moves(&reference[i], width);
        for j in 0..i {
            assert_ne!(reference[i], reference[j], "scenarios {i} and {j} coincide");
        }
    }
    let barrier = Arc::new(Barrier::new(4));
    let threaded: Vec<(usize, Vec<u64>)> = thread::scope(|scope| {
        let handles: Vec<_> = (0..4)
            .map(|t| {
                let barrier = Arc::clone(&barrier);
                let scenarios = &scenarios;
                scope.spawn(move || {
                    // Thread t owns scenarios t and t + 4, instantiated on this thread at once
                    // with the others, and steps them in turn, a chunk at a time.
                    let ks = [t, t + 4];
                    barrier.wait();
                    let fmus: Vec<Fmu> = ks
                        .iter()
                        .map(|&k| scenarios.instance(k, &format!("thread{t}-{k}")))
                        .collect();
                    let mut traces = vec![Vec::new(), Vec::new()];
                    for n in (0..STEPS).step_by(CHUNK) {
                        for i in 0..2 {
                            let scale = Scenarios::scale(ks[i]);
                            traces[i].extend(drive(s, &fmus[i], n, CHUNK, scale));
                        }
                        barrier.wait();
                    }
                    ks.into_iter().zip(traces).collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a stepping thread panicked"))
            .collect()
    });
    assert_eq!(threaded.len(), 8);
    for (k, trace) in threaded {
        if let Some(i) = trace.iter().zip(&reference[k]).position(|(a, b)| a != b) {
            let (step, out) = (i / width, i % width);
            panic!(
                "scenario {k}: output vr {} after step {step} is {} threaded, {} alone",
                s.real_outputs()[out],
                f64::from_bits(trace[i]),
                f64::from_bits(reference[k][i])
            );
        }
        assert_eq!(trace.len(), reference[k].len());
    }
}

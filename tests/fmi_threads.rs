//! Eight instances stepped from four threads at once give, bit for bit, what each gives when it
//! runs alone. Every instance runs its own scenario (model, stiffening, damping, piezo constant,
//! inputs), so state shared between instances by mistake would show as a difference.

mod fmi_common;

use std::sync::{Arc, Barrier};
use std::thread;

use flexible_link_piezo::vr;
use flexible_link_piezo::*;
use fmi_common::*;
use fmi_sys::fmi2::*;

const H: f64 = 1e-3;
const STEPS: usize = 1500;
/// Scenario k of 0..8: its parameters and its inputs at time t.
struct Scenario {
    k: usize,
}

impl Scenario {
    fn setup(&self, f: &Fmu) {
        let k = self.k;
        assert_eq!(f.set_integer(vr::MODEL, 1 + (k % 2) as i32), OK);
        assert_eq!(f.set_boolean(vr::GEOMETRIC_STIFFENING, k % 4 >= 2), OK);
        assert_eq!(f.set_real(vr::STIFFNESS_DAMPING, 1e-4 * (1 + k) as f64), OK);
        assert_eq!(
            f.set_real(vr::PIEZO_CONSTANT, 1e-3 * (1.0 + 0.1 * k as f64)),
            OK
        );
        assert_eq!(f.set_real(vr::INITIAL_SPEED, 0.5 * k as f64), OK);
        if k >= 4 {
            assert_eq!(f.set_integer(vr::MESH_REFINEMENT, 2), OK);
        }
        f.init();
    }

    fn inputs(&self, t: f64) -> (f64, f64) {
        let k = self.k as f64;
        let accel = (10.0 + 5.0 * k) * (2.0 * std::f64::consts::PI * (1.0 + 0.7 * k) * t).sin();
        let volts = 20.0 * (k + 1.0) * (2.0 * std::f64::consts::PI * (3.0 + k) * t).cos();
        (accel, volts)
    }

    /// One step n: set the inputs, step, and append every output's bits to `trace`.
    fn step(&self, f: &Fmu, n: usize, trace: &mut Vec<u64>) {
        let t = n as f64 * H;
        let (a, v) = self.inputs(t);
        assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, a), OK);
        assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, v), OK);
        let s = unsafe { fmi2DoStep(f.c, t, H, fmi2True as fmi2Boolean) };
        assert_eq!(s, OK, "scenario {}: {:?}", self.k, f.messages());
        let mut y = [0.0; OUTS.len()];
        let s = unsafe { fmi2GetReal(f.c, OUTS.as_ptr(), OUTS.len(), y.as_mut_ptr()) };
        assert_eq!(s, OK);
        trace.extend(y.iter().map(|x| x.to_bits()));
    }
}

/// Scenario k alone on this thread.
fn alone(k: usize) -> Vec<u64> {
    let f = Fmu::instantiate(&format!("alone{k}"), false);
    let s = Scenario { k };
    s.setup(&f);
    let mut trace = Vec::new();
    for n in 0..STEPS {
        s.step(&f, n, &mut trace);
    }
    trace
}

#[test]
fn eight_instances_on_four_threads_match_their_runs_alone() {
    let reference: Vec<Vec<u64>> = (0..8).map(alone).collect();
    // The scenarios differ, so a mix-up between instances could not go unnoticed.
    for i in 0..8 {
        for j in 0..i {
            assert_ne!(reference[i], reference[j], "scenarios {i} and {j} coincide");
        }
    }

    let barrier = Arc::new(Barrier::new(4));
    let handles: Vec<_> = (0..4)
        .map(|t| {
            let barrier = Arc::clone(&barrier);
            thread::spawn(move || {
                // Thread t owns scenarios t and t + 4, instantiated on this thread at once
                // with the others, and steps them in turn.
                let ks = [t, t + 4];
                let fmus: Vec<Fmu> = ks
                    .iter()
                    .map(|k| Fmu::instantiate(&format!("thread{t}-{k}"), false))
                    .collect();
                let scenarios: Vec<Scenario> = ks.iter().map(|&k| Scenario { k }).collect();
                barrier.wait();
                for (f, s) in fmus.iter().zip(&scenarios) {
                    s.setup(f);
                }
                let mut traces = vec![Vec::new(), Vec::new()];
                for n in 0..STEPS {
                    for i in 0..2 {
                        scenarios[i].step(&fmus[i], n, &mut traces[i]);
                    }
                    if n % 100 == 0 {
                        // Also meet at the barrier now and then, so threads stay interleaved.
                        barrier.wait();
                    }
                }
                ks.into_iter().zip(traces).collect::<Vec<_>>()
            })
        })
        .collect();

    let mut checked = 0;
    for h in handles {
        for (k, trace) in h.join().expect("a stepping thread panicked") {
            assert_eq!(trace.len(), reference[k].len());
            if let Some(i) = trace.iter().zip(&reference[k]).position(|(a, b)| a != b) {
                let (step, out) = (i / OUTS.len(), i % OUTS.len());
                panic!(
                    "scenario {k}: output vr {} at step {step} is {} threaded, {} alone",
                    OUTS[out],
                    f64::from_bits(trace[i]),
                    f64::from_bits(reference[k][i])
                );
            }
            checked += 1;
        }
    }
    assert_eq!(checked, 8);
}

//! The handle probes: calls with handles a master should never pass (the state handle where a
//! pointer to it belongs, freed or forged states, forged or freed components). Each must come
//! back as fmi2Error with a logged message, not a crash. A crash would take the test process
//! down, so a runner runs each probe in a child process of its own ([`PROBE_ENV`]) and checks
//! that the child finished cleanly.

use std::mem::ManuallyDrop;

use fmi_sys::fmi2::*;

use crate::master::{Fmu, ERROR};
use crate::subject::Subject;

/// The environment variable a runner sets in a child to `<modelIdentifier>:<probe>` to make
/// it run one probe.
pub const PROBE_ENV: &str = "FMI2_CONFORMANCE_PROBE";

/// What a child prints once its probe passed, so the parent knows the probe ran.
pub fn passed_marker(id: &str, probe: usize) -> String {
    format!("handle probe {probe} on {id} passed")
}

/// The probes, numbered from 1, by what they pass.
pub const PROBES: [&str; 6] = [
    "fmi2FreeFMUstate(c, state) with the handle itself for the pointer to it",
    "fmi2SetFMUstate with a state already freed",
    "fmi2SetFMUstate with a pointer to 64 zero bytes",
    "fmi2SetFMUstate with (fmi2FMUstate)0x10",
    "fmi2DoStep on (fmi2Component)0x10",
    "fmi2DoStep on a component after fmi2FreeInstance",
];

/// Asserts a probe's call gave fmi2Error and that an error was logged through `logger` (the
/// instance called, or for a call on no live instance the witness).
#[track_caller]
fn expect_refused(what: &str, status: fmi2Status, logger: &Fmu) {
    assert_eq!(status, ERROR, "{what}: returned {status}, not fmi2Error");
    let msgs = logger.messages();
    assert!(
        msgs.iter().any(|m| m.is_error()),
        "{what}: fmi2Error but no error message logged: {msgs:?}"
    );
}

/// Runs probe `n` (1 to 6) on `s`, panicking if the FMU does not refuse it as it should.
///
/// # Panics
/// If `n` is not a probe's number, or the probe fails.
pub fn run(s: &Subject, n: usize) {
    let api = s.api;
    let what = PROBES[n - 1];
    let f = s.initialized(&format!("probe{n}"));
    // A call on no live instance has no logger of its own; the glue reports it through a live
    // instance of the same FMU (standard error when none is left). This one stays live
    // through the probe, as a master's other instances would, so the message can be seen.
    let witness = s.instantiate(&format!("witness{n}"));
    f.clear();
    // SAFETY: these are the calls under test; a conforming FMU refuses each without touching
    // what it was given beyond checking it.
    unsafe {
        match n {
            1 => {
                let st = f.get_state();
                let status = fmi!(api.fmi2FreeFMUstate)(f.c, st as *mut fmi2FMUstate);
                expect_refused(what, status, &f);
                f.free_state(st);
            }
            2 => {
                let st = f.get_state();
                f.free_state(st);
                expect_refused(what, f.set_state(st), &f);
            }
            3 => {
                let mut zeros = [0u8; 64];
                let status = f.set_state(zeros.as_mut_ptr().cast());
                expect_refused(what, status, &f);
            }
            4 => {
                let status = f.set_state(0x10 as fmi2FMUstate);
                expect_refused(what, status, &f);
            }
            5 => {
                witness.clear();
                let status = fmi!(api.fmi2DoStep)(0x10 as fmi2Component, 0.0, s.step_size(), 1);
                expect_refused(what, status, &witness);
            }
            6 => {
                let f = ManuallyDrop::new(f);
                let c = f.c;
                witness.clear();
                fmi!(api.fmi2FreeInstance)(c);
                let status = fmi!(api.fmi2DoStep)(c, 0.0, s.step_size(), 1);
                expect_refused(what, status, &witness);
            }
            _ => panic!("there is no handle probe {n}"),
        }
    }
    drop(witness);
    println!("{}", passed_marker(&s.id, n));
}

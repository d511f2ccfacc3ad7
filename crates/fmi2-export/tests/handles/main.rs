//! Handles that cannot crash the process: components and FMU states the FMU did not hand out,
//! or already freed, are refused with fmi2Error and a message naming the function and the
//! handle, and nothing is read through them.
//!
//! The model is a clock with no variables (its state is the glue's time, read back through
//! fmi2GetRealStatus), exported by `export_fmi2!` in this test binary. Each of the six probes
//! runs in a child process (this binary again, running the ignored test `probe` with
//! `PROBE` set), so a crash shows as the child's signal rather than killing the test run;
//! the parent asserts the child's clean exit and the message it reports.

mod clock;
mod probes;

use std::process::{Command, Output};
use std::ptr::null_mut;
use std::sync::Mutex;

use fmi2_export::fmi_sys::fmi2::*;

// The C functions export_fmi2! defines in `clock`, and the helpers.
use clock::*;
use probes::run_probe;
/// The child's side: runs the probe named by `PROBE` (only when the parent asks for it).
#[test]
#[ignore = "run in a child process by the probe tests"]
fn probe() {
    let name = std::env::var("PROBE").expect("PROBE names the probe to run");
    run_probe(&name);
}

/// Runs probe `name` in a child process and asserts it exited cleanly after passing.
fn in_child(name: &str) -> Output {
    let out = Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "probe",
            "--ignored",
            "--nocapture",
            "--test-threads=1",
        ])
        .env("PROBE", name)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "probe {name}: child ended with {:?}\nstdout: {stdout}\nstderr: {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains(&format!("probe {name} passed")), "{stdout}");
    out
}

#[test]
fn probe_1_free_given_the_state_itself() {
    in_child("free-state-handle-itself");
}

#[test]
fn probe_2_set_a_freed_state() {
    in_child("set-freed-state");
}

#[test]
fn probe_3_set_a_pointer_to_zeros() {
    in_child("set-zeros");
}

#[test]
fn probe_4_set_a_pointer_into_unmapped_memory() {
    in_child("set-unmapped");
}

#[test]
fn probe_5_step_a_component_that_is_no_instance() {
    in_child("step-unmapped");
}

#[test]
fn probe_6_step_a_freed_component() {
    in_child("step-freed");
}

#[test]
fn probe_6_with_no_live_instance_reports_on_standard_error() {
    let out = in_child("step-freed-alone");
    let stdout = String::from_utf8_lossy(&out.stdout);
    // libtest prints "test probe ... " before the test's own output, on the same line.
    let c = stdout
        .split("component ")
        .nth(1)
        .and_then(|rest| rest.split_whitespace().next())
        .expect("the child names the component");
    let stderr = String::from_utf8_lossy(&out.stderr);
    let expected = format!(
        "Clock: fmi2DoStep: component {c} was freed by fmi2FreeInstance; the call is refused"
    );
    assert!(stderr.lines().any(|l| l == expected), "stderr: {stderr}");
}

#[test]
fn a_second_free_instance_is_refused() {
    in_child("free-instance-twice");
}

/// The in-process tests share the log: one at a time.
static SERIAL: Mutex<()> = Mutex::new(());

/// Steps `c` once from its time by `h`.
fn step(c: fmi2Component, h: f64) {
    assert_eq!(unsafe { fmi2DoStep(c, time(c), h, 0) }, OK);
}

#[test]
fn a_state_freed_through_another_instance_works_and_a_double_free_is_refused() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (a, b) = (instance("a"), instance("b"));
    step(a, 1.0);
    let mut s = get_state(a);
    let handle = s;
    step(a, 1.0);
    unsafe {
        // a's state brings b to a's time, and b frees it.
        assert_eq!(fmi2SetFMUstate(b, s), OK);
        assert_eq!(time(b), 1.0);
        assert_eq!(fmi2FreeFMUstate(b, &mut s), OK);
        assert!(s.is_null());
        // Freed again, through a: refused, naming the handle.
        let mut again = handle;
        take_log();
        expect_refusal(
            fmi2FreeFMUstate(a, &mut again),
            "a",
            &format!(
                "fmi2FreeFMUstate: FMUstate {:#x} was freed (by fmi2FreeFMUstate or \
                 fmi2FreeInstance)",
                handle as usize
            ),
        );
        assert_eq!(
            again, handle,
            "a refused free leaves the master's handle alone"
        );
        // a's end frees nothing twice (its registry no longer lists the state).
        fmi2FreeInstance(a);
        fmi2FreeInstance(b);
    }
    assert_eq!(take_log(), []);
}

#[test]
fn free_instance_frees_the_states_left_and_they_are_refused_after() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let (a, b) = (instance("a"), instance("b"));
    step(a, 0.5);
    let left = get_state(a);
    unsafe {
        fmi2FreeInstance(a);
        take_log();
        expect_refusal(
            fmi2SetFMUstate(b, left),
            "b",
            &format!(
                "fmi2SetFMUstate: FMUstate {:#x} was freed (by fmi2FreeFMUstate or \
                 fmi2FreeInstance)",
                left as usize
            ),
        );
        assert_eq!(time(b), 0.0);
        fmi2FreeInstance(b);
    }
}

#[test]
fn instances_and_states_on_eight_threads_do_not_mix() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let threads: Vec<_> = (0..8)
        .map(|k| {
            std::thread::spawn(move || {
                // Each thread its own step, exact in binary, so times compare exactly.
                let h = (k + 1) as f64 / 8.0;
                let c = instance(&format!("t{k}"));
                for n in 0..500 {
                    step(c, h);
                    let mut s = get_state(c);
                    step(c, h);
                    assert_eq!(unsafe { fmi2SetFMUstate(c, s) }, OK);
                    assert_eq!(time(c), (n + 1) as f64 * h, "thread {k}, step {n}");
                    assert_eq!(unsafe { fmi2FreeFMUstate(c, &mut s) }, OK);
                }
                unsafe { fmi2FreeInstance(c) };
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
    assert_eq!(take_log(), []);
}

#[test]
fn a_null_component_is_refused_and_free_instance_of_null_is_ignored() {
    let _serial = SERIAL.lock().unwrap_or_else(|e| e.into_inner());
    let c = instance("live");
    take_log();
    unsafe {
        expect_refusal(
            fmi2DoStep(null_mut(), 0.0, 1.0, 1),
            "live",
            "fmi2DoStep: component is NULL; the call is refused",
        );
        fmi2FreeInstance(null_mut());
        assert_eq!(take_log(), []);
        fmi2FreeInstance(c);
    }
}

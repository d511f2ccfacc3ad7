//! Handles that cannot crash the process: components and FMU states the FMU did not hand out,
//! or already freed, are refused with fmi2Error and a message naming the function and the
//! handle, and nothing is read through them.
//!
//! The model is a clock with no variables (its state is the glue's time, read back through
//! fmi2GetRealStatus), exported by `export_fmi2!` in this test binary. Each of the six probes
//! runs in a child process (this binary again, running the ignored test `probe` with
//! `PROBE` set), so a crash shows as the child's signal rather than killing the test run;
//! the parent asserts the child's clean exit and the message it reports.

use std::ffi::CStr;
use std::process::{Command, Output};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi2_export::fmi_sys::fmi2::*;
use fmi2_export::{export_fmi2, Context, Description, Fields, Model, Outcome, Snapshot};

const GUID: &str = "{00000000-0000-0000-0000-0000000000c1}";

/// The model: nothing but the glue's clock (no parameters, inputs or outputs).
#[derive(Default)]
struct Clock((), ());

impl Model for Clock {
    const DESCRIPTION: Description = Description {
        guid: GUID,
        model_identifier: "Clock",
        variables: &[],
        log_categories: &["logStatusError", "logAll"],
        model_exchange: false,
        continuous_states: 0,
        event_indicators: 0,
        fmi3_time: 9999,
        fmi3_arrays: &[],
    };
    const STATE_MAGIC: [u8; 8] = *b"CLOCKSTA";
    const STATE_FORMAT_VERSION: u32 = 1;
    const FIELDS: Fields<Self> = &[];
    type Parameters = ();
    type Inputs = ();
    type Outputs = ();
    type Snapshot = ();

    fn parameters(&mut self) -> &mut () {
        &mut self.0
    }

    fn inputs(&mut self) -> &mut () {
        &mut self.1
    }

    fn outputs(&mut self, _: &Context) -> Outcome<()> {
        Ok(())
    }

    fn exit_initialization(&mut self, _: &Context) -> Outcome {
        Ok(())
    }

    fn do_step(&mut self, _: &Context, _: f64, _: f64) -> Outcome {
        Ok(())
    }

    fn snapshot(&self, _: &Context) {}

    fn restore(&mut self, _: &Context, _: &Snapshot<()>) -> Outcome {
        Ok(())
    }
}

export_fmi2!(Clock);

/// Every message logged: (instance name, message).
static LOG: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

/// The logger with only its fixed arguments (the glue passes no variadic ones, and escapes
/// `%` as `%%`).
unsafe extern "C" fn record(
    _: fmi2ComponentEnvironment,
    name: fmi2String,
    _: fmi2Status,
    _: fmi2String,
    message: fmi2String,
) {
    let name = CStr::from_ptr(name).to_string_lossy().into_owned();
    let text = CStr::from_ptr(message).to_string_lossy().replace("%%", "%");
    LOG.lock()
        .unwrap_or_else(|e| e.into_inner())
        .push((name, text));
}

fn callbacks() -> fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
    );
    // SAFETY: see `record`.
    let logger: fmi2CallbackLogger = Some(unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(record)
    });
    fmi2CallbackFunctions {
        logger,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: null_mut(),
    }
}

const OK: fmi2Status = fmi2Status_fmi2OK;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// An instance named `name`, initialised, at time 0.
fn instance(name: &str) -> fmi2Component {
    let name = std::ffi::CString::new(name).unwrap();
    let guid = std::ffi::CString::new(GUID).unwrap();
    let cb = callbacks();
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            null(),
            &cb,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(c), OK);
        assert_eq!(fmi2ExitInitializationMode(c), OK);
        c
    }
}

/// The instance's time (its last successful communication point).
fn time(c: fmi2Component) -> f64 {
    let mut t = f64::NAN;
    let kind = fmi2StatusKind_fmi2LastSuccessfulTime;
    assert_eq!(unsafe { fmi2GetRealStatus(c, kind, &mut t) }, OK);
    t
}

/// The state of `c` now.
fn get_state(c: fmi2Component) -> fmi2FMUstate {
    let mut s: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(c, &mut s) }, OK);
    assert!(!s.is_null());
    s
}

/// The messages logged since the last call, forgotten.
fn take_log() -> Vec<(String, String)> {
    std::mem::take(&mut *LOG.lock().unwrap_or_else(|e| e.into_inner()))
}

/// Asserts `status` is fmi2Error and that exactly `expected` was logged, under `instance`.
fn expect_refusal(status: fmi2Status, instance: &str, expected: &str) {
    let log = take_log();
    assert_eq!(status, ERROR, "log: {log:?}");
    assert_eq!(log, [(instance.to_string(), expected.to_string())]);
}

/// Probe `name`, in the child process: asserts the refusal and prints the message.
fn run_probe(name: &str) {
    unsafe {
        match name {
            // 1: the state itself where a pointer to it belongs (fmusim 0.0.39's
            // --final-fmu-state-file does this). The state stays live and usable.
            "free-state-handle-itself" => {
                let c = instance("a");
                let mut s = get_state(c);
                take_log();
                expect_refusal(
                    fmi2FreeFMUstate(c, s.cast()),
                    "a",
                    &format!(
                        "fmi2FreeFMUstate: FMUstate* = {:#x} is a live state handle, not a \
                         pointer to one: the master passed the state where a pointer to it \
                         belongs (the state is left as it was)",
                        s as usize
                    ),
                );
                assert_eq!(fmi2SetFMUstate(c, s), OK);
                assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
                assert!(s.is_null());
                fmi2FreeInstance(c);
            }
            // 2: a state already freed.
            "set-freed-state" => {
                let c = instance("a");
                let mut s = get_state(c);
                let freed = s;
                assert_eq!(fmi2FreeFMUstate(c, &mut s), OK);
                take_log();
                expect_refusal(
                    fmi2SetFMUstate(c, freed),
                    "a",
                    &format!(
                        "fmi2SetFMUstate: FMUstate {:#x} was freed (by fmi2FreeFMUstate or \
                         fmi2FreeInstance)",
                        freed as usize
                    ),
                );
                fmi2FreeInstance(c);
            }
            // 3: a pointer to 64 zero bytes.
            "set-zeros" => {
                let c = instance("a");
                let mut zeros = [0u8; 64];
                let p: fmi2FMUstate = zeros.as_mut_ptr().cast();
                take_log();
                expect_refusal(
                    fmi2SetFMUstate(c, p),
                    "a",
                    &format!(
                        "fmi2SetFMUstate: FMUstate {:#x} is not a state of this FMU (never \
                         handed out by it)",
                        p as usize
                    ),
                );
                assert_eq!(zeros, [0u8; 64], "nothing is written through it either");
                fmi2FreeInstance(c);
            }
            // 4: a pointer into unmapped memory.
            "set-unmapped" => {
                let c = instance("a");
                take_log();
                expect_refusal(
                    fmi2SetFMUstate(c, 0x10 as fmi2FMUstate),
                    "a",
                    "fmi2SetFMUstate: FMUstate 0x10 is not a state of this FMU (never handed \
                     out by it)",
                );
                fmi2FreeInstance(c);
            }
            // 5: a component that is no instance: the message goes through the live one's
            // logger.
            "step-unmapped" => {
                let c = instance("live");
                take_log();
                expect_refusal(
                    fmi2DoStep(0x10 as fmi2Component, 0.0, 1.0, 1),
                    "live",
                    "fmi2DoStep: component 0x10 is not an instance of this FMU (fmi2Instantiate \
                     never returned it); the call is refused",
                );
                assert_eq!(time(c), 0.0, "the live instance did not step");
                fmi2FreeInstance(c);
            }
            // 6: a freed component, while another instance is live (it carries the message).
            "step-freed" => {
                let old = instance("old");
                let live = instance("live");
                fmi2FreeInstance(old);
                take_log();
                expect_refusal(
                    fmi2DoStep(old, 0.0, 1.0, 1),
                    "live",
                    &format!(
                        "fmi2DoStep: component {:#x} was freed by fmi2FreeInstance; the call \
                         is refused",
                        old as usize
                    ),
                );
                fmi2FreeInstance(live);
            }
            // 6 with no live instance left: the message goes to standard error.
            "step-freed-alone" => {
                let c = instance("only");
                fmi2FreeInstance(c);
                take_log();
                assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), ERROR);
                assert_eq!(take_log(), []);
                println!("component {:#x}", c as usize);
            }
            // fmi2FreeInstance twice: the second is refused, nothing freed twice.
            "free-instance-twice" => {
                let c = instance("twice");
                let keep = instance("keep");
                let _left = get_state(c);
                fmi2FreeInstance(c);
                take_log();
                fmi2FreeInstance(c);
                assert_eq!(
                    take_log(),
                    [(
                        "keep".to_string(),
                        format!(
                            "fmi2FreeInstance: component {:#x} was freed by fmi2FreeInstance; \
                             the call is refused",
                            c as usize
                        )
                    )]
                );
                fmi2FreeInstance(keep);
            }
            other => panic!("no probe {other}"),
        }
    }
    println!("probe {name} passed");
}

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

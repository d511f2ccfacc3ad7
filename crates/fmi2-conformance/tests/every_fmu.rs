//! The conformance suite on every FMU the workspace packs: each case of
//! `fmi2_conformance::cases` and each handle probe, run on every FMU `fmu_discovery` finds
//! (packed once, loaded from its archive). A failure names the FMU and the case; every FMU is
//! tried before the test fails.

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::process::Command;

use fmi2_conformance::cases::{self, Case};
use fmi2_conformance::probes::{self, PROBES, PROBE_ENV};
use fmi2_conformance::{every_fmu, packed, Subject};

/// The text of a panic's payload.
fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    payload
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| payload.downcast_ref::<&str>().map(|s| (*s).to_owned()))
        .unwrap_or_else(|| "a panic without a message".into())
}

/// Runs `check` on every FMU; fails listing each FMU it failed on.
fn on_every_fmu(what: &str, check: impl Fn(&Subject)) {
    let fmus = every_fmu();
    assert!(!fmus.is_empty(), "no FMU discovered");
    let failures: Vec<String> = fmus
        .iter()
        .filter_map(|s| {
            catch_unwind(AssertUnwindSafe(|| check(s)))
                .err()
                .map(|p| format!("{}: {what}: {}", s.id, panic_text(&*p)))
        })
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} FMUs failed:\n{}",
        failures.len(),
        fmus.len(),
        failures.join("\n")
    );
}

/// The case named `name` of the suite.
fn case(name: &str) -> Case {
    *cases::CASES
        .iter()
        .find(|c| c.0 == name)
        .unwrap_or_else(|| panic!("no case {name}"))
}

macro_rules! suite {
    ($($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                let (name, f) = case(stringify!($name));
                on_every_fmu(name, f);
            }
        )*

        #[test]
        fn every_case_has_a_test() {
            let tested = [$(stringify!($name)),*];
            for (name, _) in cases::CASES {
                assert!(tested.contains(name), "case {name} is not run");
            }
        }
    };
}

suite!(
    calls_in_the_wrong_phase,
    a_null_component,
    unknown_vrs_and_wrong_types,
    null_arrays,
    parameters_after_initialisation,
    non_finite_reals,
    integers_out_of_range,
    reals_out_of_range,
    state_round_trips,
    refused_state_bytes,
    state_handles,
    threads,
    instantiate_model_exchange,
    model_exchange_calls_in_the_wrong_phase,
    model_exchange_bad_sizes,
    model_exchange_null_pointers_and_non_finite_values,
    model_exchange_states,
    directional_derivatives,
    fractional_steps,
);

/// Runs handle probe `n` on every FMU, each in a child process: this test binary again, told
/// by [`PROBE_ENV`] to run [`probe_child`] only. A crash shows as the child's signal.
fn probe_in_children(n: usize) {
    let exe = std::env::current_exe().expect("the test binary's path");
    on_every_fmu(PROBES[n - 1], |s| {
        let out = Command::new(&exe)
            .args(["--exact", "probe_child", "--nocapture", "--test-threads=1"])
            .env(PROBE_ENV, format!("{}:{n}", s.id))
            // The archives this process packed: the child loads them as they are.
            .env("FMU_ARCHIVE_DIR", packed::archive_dir())
            .output()
            .expect("cannot run the test binary as a child");
        let stdout = String::from_utf8_lossy(&out.stdout);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && stdout.contains(&probes::passed_marker(&s.id, n)),
            "the child ended with {}:\n{stdout}\n{stderr}",
            out.status
        );
    });
}

/// The child's side: the probe [`PROBE_ENV`] names, or nothing when it is unset.
#[test]
fn probe_child() {
    let Ok(which) = std::env::var(PROBE_ENV) else {
        return;
    };
    let (id, n) = which.rsplit_once(':').expect("<modelIdentifier>:<probe>");
    let s = every_fmu()
        .iter()
        .find(|s| s.id == id)
        .unwrap_or_else(|| panic!("no FMU {id}"));
    probes::run(s, n.parse().expect("a probe number"));
}

#[test]
fn probe_1_free_state_given_the_handle() {
    probe_in_children(1);
}

#[test]
fn probe_2_set_a_freed_state() {
    probe_in_children(2);
}

#[test]
fn probe_3_set_zero_bytes_as_a_state() {
    probe_in_children(3);
}

#[test]
fn probe_4_set_a_forged_state_pointer() {
    probe_in_children(4);
}

#[test]
fn probe_5_step_a_forged_component() {
    probe_in_children(5);
}

#[test]
fn probe_6_step_a_freed_component() {
    probe_in_children(6);
}

//! Replays every committed fuzz corpus file (fuzz/corpus/<package>/<target>/ and
//! fuzz/seeds/<package>/<target>/) through the same harness the cargo-fuzz targets run
//! (`testkit::fuzz`), under plain `cargo test`: no nightly, no libFuzzer. The FMUs are the
//! workspace's, as `fmu_discovery::discover` finds them; each one's harness comes from
//! `testkit::fuzz::linked` by model identifier. A file that makes the harness panic names
//! itself in the failure.
//!
//! `cargo test --test fuzz_regression -- --ignored write_seeds` rewrites the seed sets of every
//! FMU (the starting points of a campaign; scripts in fuzz/README.md).

mod findings;

use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::ptr::null_mut;

use flexible_link_piezo::*;
use fmi_sys::fmi2::*;
use testkit::fuzz::{
    call_sequence, call_sequence_seeds, deserialize_state, encode_ops, real, run_ops, state_seeds,
    step_now, var, workspace_fmus, Description, FuzzFmu, Master, Op, Slot, StepSize,
};
use testkit::state_format;
use testkit::*;

/// A fuzz target's harness.
type Target = fn(FuzzFmu, &[u8]);

/// The two fuzz targets, by the names of their corpus folders.
const TARGETS: [(&str, Target); 2] = [
    ("call_sequence", call_sequence),
    ("deserialize_state", deserialize_state),
];

/// The harness of the plant, for the plant's own tests below.
fn plant() -> FuzzFmu {
    let mut all = fmus().into_iter();
    all.find(|f| f.1.model_identifier() == MODEL_IDENTIFIER)
        .expect("the plant is an FMU of the workspace")
        .1
}

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz")
}

/// Every FMU package of the workspace with its harness.
fn fmus() -> Vec<(String, FuzzFmu)> {
    workspace_fmus().unwrap_or_else(|e| panic!("{e}"))
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .collect();
    v.sort();
    v
}

/// Runs every file of fuzz/corpus/<package>/<target> and fuzz/seeds/<package>/<target>
/// through `run`; at least `min` corpus files must be there, so a missing corpus cannot pass
/// as an empty one. Returns the failures, each naming its file.
fn replay(package: &str, target: &str, min: usize, run: impl Fn(&[u8])) -> Vec<String> {
    let mut all = files(&fuzz_dir().join("corpus").join(package).join(target));
    if all.len() < min {
        return vec![format!(
            "fuzz/corpus/{package}/{target} has {} files, expected at least {min}",
            all.len()
        )];
    }
    all.extend(files(&fuzz_dir().join("seeds").join(package).join(target)));
    let mut failed = Vec::new();
    for path in &all {
        let data = std::fs::read(path).unwrap();
        if let Err(e) = catch_unwind(AssertUnwindSafe(|| run(&data))) {
            let why = e
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            failed.push(format!("{}: {why}", path.display()));
        }
    }
    eprintln!("{package}/{target}: replayed {} inputs", all.len());
    failed
}

/// Replays one target's corpus of every FMU.
fn replay_all(target: &str) {
    let run = TARGETS.iter().find(|t| t.0 == target).expect("a target").1;
    let mut failed = Vec::new();
    for (package, fmu) in fmus() {
        failed.extend(replay(&package, target, 10, |d| run(fmu, d)));
    }
    assert!(
        failed.is_empty(),
        "{} inputs failed:\n{}",
        failed.len(),
        failed.join("\n")
    );
}

#[test]
fn deserialize_state_corpus() {
    replay_all("deserialize_state");
}

#[test]
fn call_sequence_corpus() {
    replay_all("call_sequence");
}

/// Every corpus folder belongs to a discovered FMU and a target (none left over from a
/// renamed package), and every FMU has both targets in fuzz/fuzz_targets/.
#[test]
fn corpora_and_targets_match_the_discovered_fmus() {
    let packages: Vec<String> = fmus().into_iter().map(|f| f.0).collect();
    for kind in ["corpus", "seeds"] {
        for dir in std::fs::read_dir(fuzz_dir().join(kind)).unwrap() {
            let dir = dir.unwrap().path();
            let name = dir.file_name().unwrap().to_string_lossy().into_owned();
            assert!(
                packages.contains(&name),
                "fuzz/{kind}/{name} is no FMU package of the workspace ({packages:?})"
            );
            for sub in std::fs::read_dir(&dir).unwrap() {
                let sub = sub.unwrap().file_name().to_string_lossy().into_owned();
                assert!(
                    TARGETS.iter().any(|t| t.0 == sub),
                    "fuzz/{kind}/{name}/{sub} is no fuzz target"
                );
            }
        }
    }
    for package in &packages {
        for (target, _) in TARGETS {
            let file = fuzz_dir()
                .join("fuzz_targets")
                .join(format!("{target}-{package}.rs"));
            assert!(file.is_file(), "{} is missing", file.display());
        }
    }
}

/// The harness itself must catch what it claims to: a state the FMU accepts is fine, but an
/// error without a log line, or NaN from fmi2GetReal with fmi2OK, makes it panic. Checked on
/// a logger that drops messages: every refusal then lacks its log line. On every FMU.
#[test]
fn harness_rejects_a_refusal_without_a_log_line() {
    for (package, fmu) in fmus() {
        // The outputs of a fresh instance are refused before initialisation, with a log
        // line: the harness accepts that.
        run_ops(fmu, &[Op::GetOutputs(Slot::First)]);
        // The same with the recorder's messages swallowed must fail the harness's check.
        let r = catch_unwind(|| {
            let mut m = Master::new(fmu);
            m.instantiate_valid(0);
            m.drop_log_for_test(Slot::First);
            m.get_outputs(0);
            m.finish();
        });
        let e = r.expect_err(&format!(
            "{package}: the harness accepted fmi2Error without a log line"
        ));
        let text = e.downcast_ref::<String>().cloned().unwrap_or_default();
        assert!(
            text.contains("without an error log line"),
            "{package}: {text}"
        );
    }
}

/// What the replay reads of each FMU at run time (its modelDescription.xml, the state prefix
/// learnt from a state it writes) is what its build script generated: checked on the plant,
/// whose tables this binary links, and against the plant's independent state reading.
#[test]
fn the_descriptions_read_at_run_time_are_the_generated_tables() {
    let read = plant().description;
    assert_eq!(read, Description::of::<Plant>());
    assert_eq!(
        plant().with_header(b"xyz"),
        state_format::with_header(b"xyz")
    );
    for (package, fmu) in fmus() {
        // Every FMU's own states carry the header the harness writes.
        for (_, bytes) in state_seeds(fmu) {
            let head = fmu.with_header(&[]).len();
            assert_eq!(
                fmu.with_header(&bytes[head..]),
                bytes,
                "{package}: the FMU's own state"
            );
        }
    }
}
// ---- seeds ---------------------------------------------------------------------------------

fn serialized(f: &Fmu) -> Vec<u8> {
    let mut s: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
        let mut n = 0;
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut n), OK);
        let mut bytes = vec![0u8; n];
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr().cast(), n),
            OK
        );
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
        bytes
    }
}

#[test]
#[ignore = "writes fuzz/seeds/; run by hand"]
fn write_seeds() {
    for (package, fmu) in fmus() {
        let root = fuzz_dir().join("seeds").join(&package);
        let dir = root.join("deserialize_state");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let header_len = fmu.with_header(&[]).len();
        for (i, (mode, s)) in state_seeds(fmu).iter().enumerate() {
            // Bit 3 (logging) on every other seed; bits 1 and 2 as the state was made.
            let mode = mode | if i % 2 == 1 { 8 } else { 0 };
            let mut raw = vec![mode];
            raw.extend_from_slice(s);
            std::fs::write(dir.join(format!("state-{i:02}-raw")), raw).unwrap();
            let mut payload = vec![mode | 1];
            payload.extend_from_slice(&s[header_len..]);
            std::fs::write(dir.join(format!("state-{i:02}-payload")), payload).unwrap();
        }
        std::fs::write(dir.join("garbage"), b"\x00not a state at all").unwrap();

        let dir = root.join("call_sequence");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        for (name, ops) in call_sequence_seeds(&fmu) {
            std::fs::write(dir.join(name), encode_ops(&ops)).unwrap();
        }
    }
}

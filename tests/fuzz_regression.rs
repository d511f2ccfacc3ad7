//! Replays every committed fuzz corpus file (fuzz/corpus/<package>/<target>/ and
//! fuzz/seeds/<package>/<target>/) through the same harness the cargo-fuzz targets run
//! (`testkit::fuzz`), under plain `cargo test`: no nightly, no libFuzzer. The FMUs are the
//! workspace's, as `fmu_discovery::discover` finds them; each one's harness comes from
//! `testkit::fuzz::linked` by model identifier. A file that makes the harness panic names
//! itself in the failure.
//!
//! `cargo test --test fuzz_regression -- --ignored write_seeds` rewrites the seed sets of every
//! FMU (the starting points of a campaign; scripts in fuzz/README.md).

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

// ---- defects the fuzzers found ---------------------------------------------------------------

/// call_sequence found fmi2DoStep(h = 5e153) with a non-zero motor_acceleration hanging: the
/// integrator took h / 0.25 ms substeps (saturated to usize::MAX). Now a step needing more than
/// MAX_SUBSTEPS substeps is refused at once, changing nothing.
#[test]
fn a_step_too_long_to_compute_is_refused_at_once() {
    let f = Fmu::initialized();
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, 0.111), OK);
    let start = std::time::Instant::now();
    for h in [5e153, 1e300, 1e6] {
        f.expect_error(f.step(0.0, h), &["fmi2DoStep", "split the step"]);
    }
    assert!(start.elapsed().as_secs_f64() < 1.0, "{:?}", start.elapsed());
    // Refused, not failed: the instance steps on from where it was.
    assert_eq!(f.step(0.0, 1e-3), OK, "{:?}", f.messages());
    assert_eq!(f.step(1e-3, 10.0), OK, "{:?}", f.messages());
    // Without a changing hub speed one substep does, so a long step is still taken.
    let g = Fmu::initialized();
    assert_eq!(g.step(0.0, 1e6), OK, "{:?}", g.messages());
}

/// deserialize_state found a state whose (individually valid) parameters make a mass matrix
/// that Cholesky cannot factor: the eigen analysis panicked ("the mass matrix is positive
/// definite") and the FMU returned fmi2Fatal. The same parameters set through fmi2SetReal did
/// so at fmi2ExitInitializationMode. Now they are refused with fmi2Error and a message.
#[test]
fn parameters_the_eigen_analysis_cannot_handle_are_refused() {
    let extreme = [
        (vr::LINK_LENGTH, 1e-300),
        (vr::LINK_DENSITY, 1e-300),
        (vr::LINK_AREA, 1e-300),
        (vr::LINK_YOUNGS_MODULUS, 1e300),
        (vr::LINK_AREA_MOMENT, 1e300),
        (vr::CLAMP_LENGTH, 1e-300),
        (vr::CLAMP_DENSITY, 5e-324),
        (vr::CLAMP_YOUNGS_MODULUS, 1.7e308),
    ];
    let mut refused = 0;
    for (r, x) in extreme {
        let f = Fmu::new();
        assert_eq!(f.set_integer(vr::MODEL, 1), OK);
        assert_eq!(f.set_real(r, x), OK);
        unsafe {
            assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(f.c), OK);
            let s = fmi2ExitInitializationMode(f.c);
            if s == OK {
                // Accepted: outputs and frequencies are finite, and a step either works or
                // fails with a message (a diverging state), never fmi2Fatal.
                for q in [vr::STRAIN, vr::TIP_DEFLECTION, vr::NATURAL_FREQUENCY_1] {
                    assert!(f.get_real(q).is_finite(), "vr {r} = {x}: vr {q}");
                }
                let s = f.step(0.0, 1e-3);
                if s != OK {
                    f.expect_error(s, &["fmi2DoStep", "failed"]);
                }
                assert!(f.get_real(vr::STRAIN).is_finite());
            } else {
                f.expect_error(s, &["fmi2ExitInitializationMode", "invalid parameter"]);
                refused += 1;
            }
        }
    }
    assert!(
        refused > 0,
        "none of the extreme parameter sets was refused"
    );
}

/// deserialize_state found serialized states with NaN (or huge) modal coordinates accepted:
/// fmi2SetFMUstate took them and fmi2GetReal then returned NaN strain with fmi2OK. Now
/// fmi2DeSerializeFMUstate refuses non-finite numbers anywhere in a state, and
/// fmi2SetFMUstate refuses a model state whose outputs are not finite or whose tip is beyond
/// the link (what fmi2DoStep already refused to step into).
#[test]
fn states_with_non_finite_or_unreachable_values_are_refused() {
    let f = Fmu::initialized();
    assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, 30.0), OK);
    for k in 0..5 {
        assert_eq!(f.step(k as f64 * 1e-3, 1e-3), OK);
    }
    let bytes = serialized(&f);
    let good = state_format::decode(&bytes).expect("the FMU's own state");
    // The independent reading is faithful: written again, it is the FMU's bytes.
    assert_eq!(state_format::encode(&good), bytes);
    let before = f.get_real(vr::STRAIN);
    type Spoil = fn(&mut state_format::SerializedState);
    let bad: [(&str, Spoil); 6] = [
        ("NaN q", |s| s.link.as_mut().unwrap().q[0] = f64::NAN),
        ("inf q_dot", |s| {
            s.link.as_mut().unwrap().q_dot[3] = f64::INFINITY
        }),
        ("NaN input", |s| s.inputs.motor_acceleration = f64::NAN),
        ("inf parameter", |s| s.params.piezo_constant = f64::INFINITY),
        ("NaN stop time", |s| s.stop_time = Some(f64::NAN)),
        ("huge q", |s| s.link.as_mut().unwrap().q.fill(1e300)),
    ];
    for (what, spoil) in bad {
        let mut s = good.clone();
        spoil(&mut s);
        let bytes = state_format::encode(&s);
        let mut st: fmi2FMUstate = null_mut();
        let status =
            unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut st) };
        if status == OK {
            // Finite but unreachable: refused when set, leaving the instance as it was.
            f.clear();
            let set = unsafe { fmi2SetFMUstate(f.c, st) };
            unsafe { assert_eq!(fmi2FreeFMUstate(f.c, &mut st), OK) };
            f.expect_error(set, &["fmi2SetFMUstate", "cannot restore"]);
        } else {
            assert!(st.is_null());
            f.expect_error(status, &["fmi2DeSerializeFMUstate", "non-finite"]);
        }
        assert_eq!(f.get_real(vr::STRAIN).to_bits(), before.to_bits(), "{what}");
    }
    assert_eq!(f.step(5e-3, 1e-3), OK);
}

/// call_sequence found link_thickness = f64::MAX (finite, > 0) accepted by fmi2SetReal after
/// initialisation: the strain row overflowed and fmi2GetReal(strain) gave NaN with fmi2OK.
/// piezo_constant = f64::MAX did the same to actuator_moment (× 150 V). Both are now refused
/// when set, naming the parameter, and fmi2GetReal refuses any non-finite output as a backstop.
#[test]
fn tunable_parameters_that_overflow_the_outputs_are_refused() {
    for (r, name) in [
        (vr::LINK_THICKNESS, "link_thickness"),
        (vr::PIEZO_CONSTANT, "piezo_constant"),
    ] {
        let f = Fmu::initialized();
        assert_eq!(f.step(0.0, 1e-3), OK);
        let before = f.get_real(vr::STRAIN);
        f.expect_error(f.set_real(r, f64::MAX), &["fmi2SetReal", name]);
        // Also refused before initialisation ends (at fmi2ExitInitializationMode).
        let g = Fmu::new();
        assert_eq!(g.set_real(r, f64::MAX), OK);
        unsafe {
            assert_eq!(fmi2SetupExperiment(g.c, 0, 0.0, 0.0, 0, 0.0), OK);
            assert_eq!(fmi2EnterInitializationMode(g.c), OK);
            g.expect_error(fmi2ExitInitializationMode(g.c), &[name]);
        }
        for q in [vr::STRAIN, vr::ACTUATOR_MOMENT] {
            assert!(f.get_real(q).is_finite());
        }
        assert_eq!(f.get_real(vr::STRAIN).to_bits(), before.to_bits());
    }
}

/// The two call sequences that found defects (fuzz/corpus/flexible-link-piezo/call_sequence/regress-*), written as
/// operations through the harness: θ̈ ≠ 0 then a step of 5e153 s (it hung), and
/// link_thickness = f64::MAX after initialisation (the strain became NaN with fmi2OK).
#[test]
fn the_call_sequences_that_found_defects_pass_the_harness() {
    use Slot::First as A;
    let start = std::time::Instant::now();
    let p = plant();
    run_ops(
        p,
        &[
            Op::Initialize(A),
            Op::SetReal(A, vec![(var(&p, "motor_acceleration"), real(0.111))]),
            step_now(A, StepSize::Raw(5e153)),
            step_now(A, StepSize::Usual(0)),
        ],
    );
    assert!(start.elapsed().as_secs_f64() < 5.0, "{:?}", start.elapsed());
    run_ops(
        p,
        &[
            Op::Initialize(A),
            Op::SetReal(A, vec![(var(&p, "link_thickness"), real(f64::MAX))]),
            Op::Run {
                slot: A,
                steps: 3,
                amplitude: real(10.0),
            },
            Op::GetReal(A, vec![var(&p, "strain")]),
        ],
    );
}

/// Live heap bytes allocated by this thread (a counting allocator, for the leak test below;
/// per thread, so tests running in parallel do not disturb each other).
mod counting {
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;

    thread_local! {
        static LIVE: Cell<isize> = const { Cell::new(0) };
    }

    pub struct Counting;

    fn add(n: isize) {
        let _ = LIVE.try_with(|l| l.set(l.get() + n));
    }

    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            add(layout.size() as isize);
            System.alloc(layout)
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            add(-(layout.size() as isize));
            System.dealloc(ptr, layout)
        }
        unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
            add(new_size as isize - layout.size() as isize);
            System.realloc(ptr, layout, new_size)
        }
    }

    #[global_allocator]
    static ALLOCATOR: Counting = Counting;

    pub fn live() -> isize {
        LIVE.with(|l| l.get())
    }
}

/// FMU states left to fmi2FreeInstance used to leak (it freed the instance only; FMI 2.0 has
/// it free all memory the FMU allocated, and nothing can free them after it). One lifecycle
/// with three unfreed states (got, deserialized, got again into the first) now ends with
/// exactly the heap it started with.
#[test]
fn states_left_unfreed_are_freed_with_their_instance() {
    fn lifecycle() {
        let f = Fmu::initialized();
        assert_eq!(f.step(0.0, 1e-3), OK);
        let bytes = serialized(&f);
        unsafe {
            let (mut a, mut b): (fmi2FMUstate, fmi2FMUstate) = (null_mut(), null_mut());
            assert_eq!(fmi2GetFMUstate(f.c, &mut a), OK);
            assert_eq!(
                fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut b),
                OK
            );
            assert_eq!(fmi2GetFMUstate(f.c, &mut a), OK);
            // A state freed by the master is not freed twice.
            let mut c: fmi2FMUstate = null_mut();
            assert_eq!(fmi2GetFMUstate(f.c, &mut c), OK);
            assert_eq!(fmi2FreeFMUstate(f.c, &mut c), OK);
        }
        drop(bytes);
        drop(f); // fmi2FreeInstance with a and b outstanding
    }
    lifecycle(); // warm-up: one-time allocations of std and the libraries
    let before = counting::live();
    lifecycle();
    let leaked = counting::live() - before;
    assert_eq!(
        leaked, 0,
        "{leaked} bytes still allocated after fmi2FreeInstance"
    );
}

/// natural_frequency at an absurd (finite) initial_speed: K − θ̇²M overflows; the frequencies
/// are then 0 (every mode divergent), never NaN, and the call returns. (Not a defect found:
/// this held before the eigen analysis became fallible, and must go on holding.)
#[test]
fn natural_frequencies_at_an_absurd_speed_are_zero_not_nan() {
    let f = Fmu::new();
    assert_eq!(f.set_real(vr::INITIAL_SPEED, 1e300), OK);
    f.init();
    for q in [vr::NATURAL_FREQUENCY_1, vr::NATURAL_FREQUENCY_5] {
        assert_eq!(f.get_real(q), 0.0);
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

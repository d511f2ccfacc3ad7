//! Defects the fuzzers found in the plant, each kept as a test of the refusal that fixed it.

use super::*;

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

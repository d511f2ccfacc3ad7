//! The glue without the plant: a one-state integrator FMU, y' = k·u with y(0) = y0, exported
//! by `export_fmi2!` in this test binary and driven through its C functions. Its variables:
//! input `u`, output `y`, tunable parameter `k`, fixed parameter `y0`, Integer `repeat`
//! declared in [1, 3] (each step is taken as that many equal substeps), Boolean `frozen`
//! (tunable: y is held while true).

mod driver;
mod model;

use std::ptr::{null, null_mut};

use fmi2_export::fmi_sys::fmi2::*;

use driver::{Fmu, ERROR, OK};
// The C functions export_fmi2! defines in `model`, beside its variables and GUID.
use model::*;

#[test]
fn the_table_serves_the_description() {
    fmi2_export::table_check::<Integrator>().unwrap();
}

#[test]
fn integrates_exactly_and_honours_the_tunable_parameter() {
    let f = Fmu::new();
    assert_eq!(f.set_real(vr::Y0, 0.5), OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
    }
    // y' = k u with u = 2, k = 1 over [0, 0.25] in steps of 1/8 (exact in binary): y = 0.5 + 0.5.
    assert_eq!(f.set_real(vr::U, 2.0), OK);
    assert_eq!(f.step(0.0, 0.125), OK);
    assert_eq!(f.step(0.125, 0.125), OK);
    assert_eq!(f.get_real(vr::Y), 1.0);
    // k is tunable: k = 3 over 0.25 s adds 3·2·0.25 = 1.5.
    assert_eq!(f.set_real(vr::K, 3.0), OK);
    assert_eq!(f.step(0.25, 0.25), OK);
    assert_eq!(f.get_real(vr::Y), 2.5);
    let mut t = 0.0;
    let kind = fmi2StatusKind_fmi2LastSuccessfulTime;
    assert_eq!(unsafe { fmi2GetRealStatus(f.c, kind, &mut t) }, OK);
    assert_eq!(t, 0.5);
}

#[test]
fn one_get_call_computes_the_outputs_once_however_many_it_reads() {
    let f = Fmu::initialized();
    assert_eq!(f.set_real(vr::U, 2.0), OK);
    assert_eq!(f.step(0.0, 0.125), OK);
    let computed = || OUTPUTS_COMPUTED.with(|n| n.get());
    let before = computed();
    let vrs = [vr::Y, vr::U, vr::Y, vr::K, vr::Y];
    let mut x = [f64::NAN; 5];
    assert_eq!(
        unsafe { fmi2GetReal(f.c, vrs.as_ptr(), 5, x.as_mut_ptr()) },
        OK
    );
    // y = 0 + k u h = 0.25, read three times from one computation.
    assert_eq!(x, [0.25, 2.0, 0.25, 1.0, 0.25]);
    assert_eq!(computed() - before, 1);
    // A call that reads no output computes none; the next call computes them afresh.
    assert_eq!(f.get_real(vr::U), 2.0);
    assert_eq!(computed() - before, 1);
    assert_eq!(f.get_real(vr::Y), 0.25);
    assert_eq!(computed() - before, 2);
}

#[test]
fn the_glue_checks_before_the_model_sees_a_value() {
    let f = Fmu::initialized();
    f.last_message();
    assert_eq!(f.set_real(vr::Y0, 1.0), ERROR);
    assert_eq!(
        f.last_message(),
        "fmi2SetReal: y0 (vr 4) is a fixed parameter: it cannot be set after initialisation"
    );
    assert_eq!(f.set_real(vr::Y, 1.0), ERROR);
    assert_eq!(
        f.last_message(),
        "fmi2SetReal: y (vr 2) is Output and cannot be set"
    );
    assert_eq!(f.set_real(vr::U, f64::NAN), ERROR);
    assert_eq!(
        f.last_message(),
        "fmi2SetReal: u (vr 1) = NaN: a Real must be finite"
    );
    assert_eq!(f.set_real(99, 1.0), ERROR);
    assert_eq!(f.last_message(), "fmi2SetReal: unknown value reference 99");
    let x = 2;
    assert_eq!(unsafe { fmi2SetInteger(f.c, &vr::U, 1, &x) }, ERROR);
    assert_eq!(
        f.last_message(),
        "fmi2SetInteger: u (vr 1) is of type Real, not Integer"
    );
    // The model's own refusal is logged the same way, and changes nothing.
    assert_eq!(f.set_real(vr::K, 13.0), ERROR);
    assert_eq!(f.last_message(), "fmi2SetReal: k = 13 is unlucky");
    assert_eq!(f.get_real(vr::K), 1.0);
    // A step beyond the stop time of 10 s, and one from the wrong time.
    assert_eq!(f.step(0.0, 11.0), ERROR);
    assert!(f.last_message().contains("beyond stopTime = 10"));
    assert_eq!(f.step(1.0, 1.0), ERROR);
    assert!(f.last_message().contains("disagrees with the FMU's time 0"));
}

#[test]
fn integers_out_of_their_declared_range_are_refused_and_a_set_is_all_or_nothing() {
    let f = Fmu::new();
    let x = 4;
    assert_eq!(unsafe { fmi2SetInteger(f.c, &vr::REPEAT, 1, &x) }, ERROR);
    assert_eq!(
        f.last_message(),
        "fmi2SetInteger: repeat (vr 5) = 4 is outside its declared range [1, 3]"
    );
    // u = 5 then an invalid k: neither is taken.
    let vrs = [vr::U, vr::K];
    let xs = [5.0, f64::INFINITY];
    unsafe {
        assert_eq!(fmi2SetReal(f.c, vrs.as_ptr(), 2, xs.as_ptr()), ERROR);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
    }
    assert_eq!(f.get_real(vr::U), 0.0);
}

#[test]
fn a_state_taken_and_serialized_brings_the_instance_back() {
    let f = Fmu::initialized();
    assert_eq!(f.set_real(vr::U, 1.0), OK);
    assert_eq!(f.step(0.0, 0.5), OK);
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0;
    let bytes = unsafe {
        assert_eq!(fmi2GetFMUstate(f.c, &mut s), OK);
        assert_eq!(fmi2SerializedFMUstateSize(f.c, s, &mut size), OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr().cast(), size),
            OK
        );
        bytes
    };
    // The header: magic, version, GUID, payload length.
    assert_eq!(&bytes[..8], b"INTGSTAT");
    assert_eq!(u32::from_le_bytes(bytes[8..12].try_into().unwrap()), 7);
    assert_eq!(&bytes[12..12 + GUID.len()], GUID.as_bytes());
    let len = u64::from_le_bytes(bytes[12 + GUID.len()..20 + GUID.len()].try_into().unwrap());
    assert_eq!(len as usize, bytes.len() - 20 - GUID.len());
    assert_eq!(f.step(0.5, 0.5), OK);
    assert_eq!(f.get_real(vr::Y), 1.0);
    // Restored through a second instance's deserialization, then freed through the first.
    let g = Fmu::initialized();
    let mut s2: fmi2FMUstate = null_mut();
    unsafe {
        assert_eq!(
            fmi2DeSerializeFMUstate(g.c, bytes.as_ptr().cast(), size, &mut s2),
            OK
        );
        assert_eq!(fmi2SetFMUstate(f.c, s2), OK);
        assert_eq!(f.get_real(vr::Y), 0.5);
        let mut t = 0.0;
        let kind = fmi2StatusKind_fmi2LastSuccessfulTime;
        assert_eq!(fmi2GetRealStatus(f.c, kind, &mut t), OK);
        assert_eq!(t, 0.5);
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s2), OK);
        assert!(s2.is_null());
        assert_eq!(fmi2FreeFMUstate(f.c, &mut s), OK);
    }
    // One flipped version byte is refused, naming the versions.
    let mut other = bytes.clone();
    other[8] = 8;
    let mut s3: fmi2FMUstate = null_mut();
    f.last_message();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(f.c, other.as_ptr().cast(), size, &mut s3) },
        ERROR
    );
    assert!(f
        .last_message()
        .contains("format version 8; this FMU reads version 7"));
}

#[test]
fn a_panic_in_the_model_is_fatal_and_only_free_is_allowed_after_it() {
    let f = Fmu::new();
    unsafe {
        assert_eq!(fmi2SetupExperiment(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(fmi2EnterInitializationMode(f.c), OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), OK);
    }
    f.last_message();
    assert_eq!(f.step(0.0, 200.0), fmi2Status_fmi2Fatal);
    assert_eq!(
        f.last_message(),
        "fmi2DoStep: internal error: a step of 200 s"
    );
    assert_eq!(unsafe { fmi2Reset(f.c) }, ERROR);
    assert_eq!(f.last_message(), "fmi2Reset: not allowed in state Fatal");
}

#[test]
fn foreign_handles_and_strings_are_refused() {
    let f = Fmu::initialized();
    let mut not_an_instance = [0u64; 16];
    let foreign: fmi2Component = not_an_instance.as_mut_ptr().cast();
    assert_eq!(unsafe { fmi2Terminate(foreign) }, ERROR);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, foreign) }, ERROR);
    assert_eq!(
        f.last_message(),
        format!(
            "fmi2SetFMUstate: FMUstate {:#x} is not a state of this FMU (never handed out by it)",
            foreign as usize
        )
    );
    let mut s: fmi2String = null();
    assert_eq!(unsafe { fmi2GetString(f.c, &vr::U, 1, &mut s) }, ERROR);
    assert_eq!(
        f.last_message(),
        "fmi2GetString: u (vr 1) is not a String variable"
    );
    let mut frozen = 7;
    assert_eq!(
        unsafe { fmi2GetBoolean(f.c, &vr::FROZEN, 1, &mut frozen) },
        OK
    );
    assert_eq!(frozen, 0);
    assert_eq!(
        unsafe { fmi2SetRealInputDerivatives(f.c, &vr::U, 1, &1, &1.0) },
        ERROR
    );
    assert!(f.last_message().contains("canInterpolateInputs=false"));
}

//! FMU state: rollback continues bit-identically, serialization round-trips, and bytes that
//! are not a state of this FMU are refused.

mod fmi_common;

use std::ptr::null_mut;

use flexible_link_piezo::vr;
use flexible_link_piezo::*;
use fmi_common::*;
use fmi_sys::fmi2::*;

const H: f64 = 1e-3;
/// Steps n..n+count with a varying input, returning the outputs' bits after every step.
fn run(f: &Fmu, n0: usize, count: usize) -> Vec<u64> {
    let mut bits = Vec::new();
    for n in n0..n0 + count {
        let t = n as f64 * H;
        assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, (20.0 * t).sin()), OK);
        assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, 50.0 * (7.0 * t).cos()), OK);
        assert_eq!(f.step(t, H), OK, "{:?}", f.messages());
        bits.extend(OUTS.iter().map(|&r| f.get_real(r).to_bits()));
    }
    bits
}

fn get_state(f: &Fmu) -> fmi2FMUstate {
    let mut s = null_mut();
    assert_eq!(unsafe { fmi2GetFMUstate(f.c, &mut s) }, OK);
    s
}

fn serialize(f: &Fmu, s: fmi2FMUstate) -> Vec<u8> {
    let mut n = 0;
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(f.c, s, &mut n) }, OK);
    let mut bytes = vec![0u8; n];
    assert_eq!(
        unsafe { fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr().cast(), n) },
        OK
    );
    bytes
}

#[test]
fn rollback_continues_bit_identically() {
    let f = Fmu::initialized();
    run(&f, 0, 100);
    let mut s = get_state(&f);
    let first = run(&f, 100, 200);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    let again = run(&f, 100, 200);
    assert_eq!(first, again);
    assert!(
        first.iter().any(|&b| f64::from_bits(b) != 0.0),
        "the run must move"
    );
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut s) }, OK);
    assert!(s.is_null());
}

#[test]
fn rollback_restores_tuned_parameters_after_a_refused_step() {
    let f = Fmu::initialized();
    run(&f, 0, 10);
    let s = get_state(&f);
    let expected = run(&f, 10, 50);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    assert_eq!(f.set_real(vr::PIEZO_CONSTANT, 5e-3), OK);
    f.expect_error(f.step(0.5, H), &["currentCommunicationPoint"]);
    assert_eq!(unsafe { fmi2SetFMUstate(f.c, s) }, OK);
    assert_eq!(f.get_real(vr::PIEZO_CONSTANT), 1e-3);
    assert_eq!(run(&f, 10, 50), expected);
}

#[test]
fn a_deserialized_state_continues_identically_in_another_instance() {
    let a = Fmu::initialized();
    run(&a, 0, 100);
    let s = get_state(&a);
    let bytes = serialize(&a, s);
    let expected = run(&a, 100, 100);

    // Another instance with other (valid) parameters and the model not yet built.
    let b = Fmu::new();
    assert_eq!(b.set_integer(vr::MODEL, 1), OK);
    let mut t = null_mut();
    assert_eq!(
        unsafe { fmi2DeSerializeFMUstate(b.c, bytes.as_ptr().cast(), bytes.len(), &mut t) },
        OK
    );
    assert_eq!(unsafe { fmi2SetFMUstate(b.c, t) }, OK, "{:?}", b.messages());
    assert_eq!(run(&b, 100, 100), expected);
    // Serializing the deserialized state gives the same bytes.
    assert_eq!(serialize(&b, t), bytes);
}

#[test]
fn bytes_that_are_not_a_state_are_refused() {
    let f = Fmu::initialized();
    run(&f, 0, 5);
    let s = get_state(&f);
    let good = serialize(&f, s);
    let try_bytes = |bytes: &[u8]| {
        let mut t = null_mut();
        let status =
            unsafe { fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), bytes.len(), &mut t) };
        if status == OK {
            assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut t) }, OK);
        } else {
            assert!(t.is_null(), "no state may come out of refused bytes");
        }
        status
    };
    // Every truncation.
    for n in 0..good.len() {
        f.expect_error(try_bytes(&good[..n]), &["fmi2DeSerializeFMUstate"]);
    }
    let mut long = good.clone();
    long.push(0);
    f.expect_error(try_bytes(&long), &["payload"]);
    let mut magic = good.clone();
    magic[0] ^= 1;
    f.expect_error(try_bytes(&magic), &["magic"]);
    let mut version = good.clone();
    version[8] = 99;
    f.expect_error(try_bytes(&version), &["version 99"]);
    let mut guid = good.clone();
    guid[13] ^= 0x20;
    f.expect_error(try_bytes(&guid), &["GUID"]);
    // Garbage payloads under a valid header (a fixed pseudo-random sequence).
    let header = good.len() - (u64::from_le_bytes(good[50..58].try_into().unwrap()) as usize);
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    for len in [1usize, 7, 64, 300, 1000] {
        let mut bytes = good[..header - 8].to_vec();
        bytes.extend_from_slice(&(len as u64).to_le_bytes());
        for _ in 0..len {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            bytes.push(x as u8);
        }
        assert_eq!(try_bytes(&bytes), ERROR, "garbage of {len} bytes");
    }
    // The good bytes still work; a too-small buffer is refused.
    assert_eq!(try_bytes(&good), OK);
    let mut small = vec![0u8; good.len() - 1];
    f.expect_error(
        unsafe { fmi2SerializeFMUstate(f.c, s, small.as_mut_ptr().cast(), small.len()) },
        &["too small"],
    );
}

#[test]
fn foreign_state_pointers_are_refused() {
    let f = Fmu::initialized();
    let mut not_a_state = [0u64; 16];
    f.expect_error(
        unsafe { fmi2SetFMUstate(f.c, not_a_state.as_mut_ptr().cast()) },
        &["not a state of this FMU"],
    );
    f.expect_error(unsafe { fmi2SetFMUstate(f.c, null_mut()) }, &["NULL"]);
    let mut none: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2FreeFMUstate(f.c, &mut none) }, OK);
}

//! FMU states: rollback and serialization round trips that continue bit-identically, also in
//! another instance; bytes that are no state of this FMU (truncated, another FMU's, another
//! format version or GUID, garbage) refused; the buffer and handle checks.

use std::ptr::null_mut;

use crate::cases::{assert_moves, drive};
use crate::master::OK;
use crate::subject::{every_fmu, number, Subject};

/// A state taken after 50 steps: restored, the next 100 steps repeat bit for bit; serialized
/// and deserialized into a fresh instance (never initialised), they repeat there too, and the
/// deserialized state serializes to the same bytes.
pub fn round_trips(s: &Subject) {
    let width = s.real_outputs().len();
    let f = s.initialized("rollback");
    drive(s, &f, 0, 50, 1.0);
    let st = f.get_state();
    let first = drive(s, &f, 50, 100, 1.0);
    assert_moves(&first, width);
    assert_eq!(f.set_state(st), OK, "fmi2SetFMUstate: {}", f.log());
    assert_eq!(drive(s, &f, 50, 100, 1.0), first, "the rollback diverged");

    let bytes = f.serialize(st);
    // Another instance, never initialised, with other (valid) Integer parameters: the state
    // must bring its own.
    let g = s.instantiate("restored");
    for v in s.variables("Integer", "parameter") {
        let (min, max) = (
            number::<i32>(v, "min", &v.min),
            number::<i32>(v, "max", &v.max),
        );
        let start = number::<i32>(v, "start", &v.start);
        if let Some(other) = [min, max].into_iter().flatten().find(|&x| Some(x) != start) {
            assert_eq!(
                g.set_integer(v.value_reference, other),
                OK,
                "{} = {other}: {}",
                v.name,
                g.log()
            );
        }
    }
    let (status, t) = g.deserialize(&bytes);
    assert_eq!(status, OK, "fmi2DeSerializeFMUstate: {}", g.log());
    assert_eq!(g.set_state(t), OK, "fmi2SetFMUstate: {}", g.log());
    assert_eq!(
        drive(s, &g, 50, 100, 1.0),
        first,
        "the state restored in another instance diverged"
    );
    assert_eq!(
        g.serialize(t),
        bytes,
        "the deserialized state serializes differently"
    );
    f.free_state(st);
    g.free_state(t);
}

/// A fixed pseudo-random byte sequence (xorshift64), for garbage.
fn garbage(len: usize, seed: u64) -> Vec<u8> {
    let mut x = seed | 1;
    (0..len)
        .map(|_| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x as u8
        })
        .collect()
}

/// Every truncation of a good serialized state, one byte more, a changed first byte, every
/// other FMU's state and garbage are refused by fmi2DeSerializeFMUstate, with no state coming
/// out; the good bytes still deserialize; serializing into a buffer one byte short is refused.
pub fn refused_bytes(s: &Subject) {
    let f = s.initialized("bytes");
    drive(s, &f, 0, 5, 1.0);
    let st = f.get_state();
    let good = f.serialize(st);
    // Refused, no state out, and a message naming the function (and `word`, when given).
    let refuse_saying = |bytes: &[u8], what: &str, word: &str| {
        let (status, t) = f.deserialize(bytes);
        assert!(t.is_null(), "{what}: a state came out of refused bytes");
        f.expect_error(status, &["fmi2DeSerializeFMUstate", word]);
    };
    let refuse = |bytes: &[u8], what: &str| refuse_saying(bytes, what, "");
    for n in 0..good.len() {
        refuse(
            &good[..n],
            &format!("truncated to {n} of {} bytes", good.len()),
        );
    }
    let mut long = good.clone();
    long.push(0);
    refuse_saying(&long, "one byte appended", "payload");
    let mut magic = good.clone();
    magic[0] ^= 1;
    refuse_saying(&magic, "first byte changed", "magic");
    for other in every_fmu().iter().filter(|o| o.id != s.id) {
        let g = other.initialized("foreign");
        let gs = g.get_state();
        let foreign = g.serialize(gs);
        g.free_state(gs);
        refuse(&foreign, &format!("{}'s state", other.id));
    }
    for (len, seed) in [(1, 1), (16, 2), (64, 3), (300, 4), (good.len(), 5)] {
        refuse(&garbage(len, seed), &format!("{len} bytes of garbage"));
    }
    // The glue's header: magic (8 bytes), format version (u32), the GUID, payload length (u64).
    let version_at = 8;
    let guid_at = version_at + 4;
    let header = guid_at + s.guid().len() + 8;
    assert_eq!(
        &good[guid_at..header - 8],
        s.guid().as_bytes(),
        "the serialized state does not carry the GUID where the glue writes it"
    );
    let mut version = good.clone();
    version[version_at] = version[version_at].wrapping_add(99);
    refuse_saying(&version, "another format version", "version");
    let mut guid = good.clone();
    guid[guid_at + 1] ^= 0x20;
    refuse_saying(&guid, "another GUID", "GUID");
    // Garbage payloads under a valid header declaring their length.
    for len in [1usize, 7, 64, 300, 1000] {
        let mut bytes = good[..header - 8].to_vec();
        bytes.extend_from_slice(&(len as u64).to_le_bytes());
        bytes.extend(garbage(len, len as u64));
        refuse(
            &bytes,
            &format!("a valid header and {len} bytes of garbage"),
        );
    }

    let (status, t) = f.deserialize(&good);
    assert_eq!(status, OK, "the good bytes: {}", f.log());
    f.free_state(t);
    let api = s.api;
    let mut small = vec![0u8; good.len() - 1];
    // SAFETY: a buffer of small.len() bytes, as declared.
    let status =
        unsafe { fmi!(api.fmi2SerializeFMUstate)(f.c, st, small.as_mut_ptr().cast(), small.len()) };
    f.expect_error(status, &["too small"]);
    f.free_state(st);
}

/// fmi2SetFMUstate(NULL) is refused saying so; freeing a NULL state is a no-op; a state can be
/// taken into an existing handle and a freed one reads as NULL.
pub fn handles(s: &Subject) {
    let api = s.api;
    let f = s.initialized("handles");
    f.expect_error(f.set_state(null_mut()), &["NULL"]);
    let mut none = null_mut();
    // SAFETY: a pointer to a NULL handle.
    assert_eq!(unsafe { fmi!(api.fmi2FreeFMUstate)(f.c, &mut none) }, OK);
    let mut st = f.get_state();
    let at_start = f.serialize(st);
    drive(s, &f, 0, 3, 1.0);
    // Taken again into the existing handle: it now holds the current state.
    // SAFETY: an existing state of this instance, overwritten in place.
    assert_eq!(
        unsafe { fmi!(api.fmi2GetFMUstate)(f.c, &mut st) },
        OK,
        "{}",
        f.log()
    );
    let fresh = f.get_state();
    let now = f.serialize(fresh);
    assert_eq!(
        f.serialize(st),
        now,
        "the reused handle holds another state"
    );
    assert_ne!(now, at_start, "three steps changed nothing in the state");
    f.free_state(st);
    f.free_state(fresh);
}

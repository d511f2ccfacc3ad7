//! Fuzz target `deserialize_state` of the FMU servo-motor: bytes as a serialized FMU state (`testkit::fuzz::deserialize_state`);
//! tests/fuzz_regression.rs replays fuzz/corpus/servo-motor/deserialize_state/. The harness is generic; this file
//! only names the FMU crate to link.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    testkit::fuzz::deserialize_state(
        testkit::linked_fmu!(servo_motor, servo_motor::fmu::ServoFmu),
        data,
    )
});

//! Fuzz target `call_sequence` of the FMU servo-motor: a sequence of FMI calls (`testkit::fuzz::Op`, decoded with
//! `arbitrary`), checked as `testkit::fuzz` describes;
//! tests/fuzz_regression.rs replays fuzz/corpus/servo-motor/call_sequence/. The harness is generic; this file
//! only names the FMU crate to link.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    testkit::fuzz::call_sequence(
        testkit::linked_fmu!(servo_motor, servo_motor::fmu::ServoFmu),
        data,
    )
});

//! Fuzz target `call_sequence` of the FMU motion-profile: a sequence of FMI calls (`testkit::fuzz::Op`, decoded with
//! `arbitrary`), checked as `testkit::fuzz` describes;
//! tests/fuzz_regression.rs replays fuzz/corpus/motion-profile/call_sequence/. The harness is generic; this file
//! only names the FMU crate to link.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    testkit::fuzz::call_sequence(
        testkit::linked_fmu!(motion_profile, motion_profile::fmu::MotionFmu),
        data,
    )
});

//! Fuzz target `deserialize_state` of the FMU flexible-link-piezo: bytes as a serialized FMU state (`testkit::fuzz::deserialize_state`);
//! tests/fuzz_regression.rs replays fuzz/corpus/flexible-link-piezo/deserialize_state/. The harness is generic; this file
//! only names the FMU crate to link.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    testkit::fuzz::deserialize_state(
        testkit::linked_fmu!(flexible_link_piezo, flexible_link_piezo::Plant),
        data,
    )
});

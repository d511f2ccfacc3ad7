//! Fuzz target `deserialize_state`: bytes as a serialized FMU state (`testkit::fuzz::
//! deserialize_state`); tests/fuzz_regression.rs replays the corpus.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| testkit::fuzz::deserialize_state(data));

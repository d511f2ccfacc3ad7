//! Fuzz target `call_sequence`: a sequence of FMI calls (`testkit::fuzz::Op`, decoded with
//! `arbitrary`), checked as `testkit::fuzz` describes; tests/fuzz_regression.rs replays the corpus.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| testkit::fuzz::call_sequence(data));

//! The fuzz harness, run by the cargo-fuzz targets in `fuzz/` and by
//! `tests/fuzz_regression.rs`, which replays the committed corpora under plain `cargo test`:
//! what the fuzzer checked is what CI replays.
//!
//! Both entry points act as a master that keeps the FMI 2.0 contract for pointers (it never
//! passes a freed instance or state, buffers are as long as it says) and breaks every other
//! rule it can: calls in any state, any value reference, any value (NaN, ±inf, huge, subnormal),
//! any step size and communication point. After every call they check:
//!
//! - the status is fmi2OK or fmi2Error (fmi2Fatal only comes from a caught internal panic, which
//!   is a defect; the fuzzer's panic hook aborts on the panic itself);
//! - every fmi2Error came with at least one error message logged by that very call;
//! - every fmi2GetReal that returns fmi2OK gives finite values;
//! - an FMU state the FMU made serializes, and its bytes deserialize again (on the same
//!   instance) into a state that serializes to the same bytes.
//!
//! At the end of each input every state and instance is freed, so LeakSanitizer (on by default
//! under `cargo fuzz run`) sees any leak.

mod encode;
mod exec;
mod master;
mod op;
mod seeds;

use arbitrary::Unstructured;
use flexible_link_piezo::{fmi2SetBoolean, fmi2SetInteger, fmi2SetReal, vr};
use fmi_sys::fmi2::{fmi2Boolean, fmi2Integer, fmi2Status_fmi2OK};

pub use encode::{encode_ops, Encode};
pub use master::Master;
pub use op::*;
pub use seeds::{call_sequence_seeds, real, step_now, var};

use crate::state_format::with_header;

/// The most operations one `call_sequence` input runs.
pub const MAX_OPS: usize = 256;

/// The operations `data` decodes to (at most [`MAX_OPS`]): each behind a byte with bit 0 set;
/// a byte with bit 0 clear, or the end of the data, ends the sequence.
pub fn decode_ops(data: &[u8]) -> Vec<Op> {
    let mut u = Unstructured::new(data);
    let Ok(ops) = u.arbitrary_iter::<Op>() else {
        return Vec::new();
    };
    ops.take(MAX_OPS).map_while(Result::ok).collect()
}

/// Runs `ops` on a fresh master, then frees everything.
pub fn run_ops(ops: &[Op]) {
    let mut master = Master::new();
    for op in ops {
        master.run(op);
    }
    master.finish();
}

/// Target `call_sequence`: the input is a sequence of [`Op`]s ([`decode_ops`]).
pub fn call_sequence(data: &[u8]) {
    run_ops(&decode_ops(data));
}

/// Target `deserialize_state`: arbitrary bytes through fmi2DeSerializeFMUstate on an
/// initialised instance that has stepped; if accepted, the state is set and stepped.
///
/// First byte: bit 0 set = the rest is a payload behind a correct header (so the fuzzer
/// explores the postcard payload rather than the header); clear = the rest as it is.
/// Bit 1: the instance is Model I instead of Model II; bit 2: geometric stiffening; bit 3:
/// logging on.
pub fn deserialize_state(data: &[u8]) {
    let mut master = Master::new();
    let mode = data.first().copied().unwrap_or(0);
    let rest = data.get(1..).unwrap_or(&[]);
    assert!(master.instantiate(
        0,
        InstanceArguments::Valid,
        ResourceLocation::FileUri,
        mode & 8 != 0
    ));
    let model: fmi2Integer = if mode & 2 != 0 { 1 } else { 2 };
    let stiff = (mode & 4 != 0) as fmi2Boolean;
    let ok = Some(fmi2Status_fmi2OK);
    assert_eq!(
        master.call(0, "fmi2SetInteger", |c| unsafe {
            fmi2SetInteger(c, &vr::MODEL, 1, &model)
        }),
        ok
    );
    assert_eq!(
        master.call(0, "fmi2SetBoolean", |c| unsafe {
            fmi2SetBoolean(c, &vr::GEOMETRIC_STIFFENING, 1, &stiff)
        }),
        ok
    );
    assert!(master.initialize(0), "default initialisation");
    master.call(0, "fmi2SetReal", |c| unsafe {
        fmi2SetReal(c, &vr::MOTOR_ACCELERATION, 1, &30.0)
    });
    for _ in 0..3 {
        assert_eq!(master.step(0, 1e-3), ok);
    }
    let bytes = if mode & 1 != 0 {
        with_header(rest)
    } else {
        rest.to_vec()
    };
    if let Some(st) = master.deserialize(0, &bytes) {
        // An accepted state round-trips and can be set; then the instance must behave.
        master.round_trip(0, st);
        if master.set_state(0, st) == ok {
            master.get_outputs(0);
            for h in [1e-3, 1e-3, 0.01] {
                if master.step(0, h) != ok {
                    break;
                }
                master.get_outputs(0);
            }
        }
    }
    master.finish();
}

#[cfg(test)]
mod tests;

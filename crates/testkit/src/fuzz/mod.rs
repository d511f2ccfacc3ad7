//! The fuzz harness, run by the cargo-fuzz targets in `fuzz/` and by
//! `tests/fuzz_regression.rs`, which replays the committed corpora under plain `cargo test`:
//! what the fuzzer checked is what CI replays.
//!
//! It is generic over the FMU: a [`FuzzFmu`] gives the harness the FMU's exported functions
//! ([`Api`], from the linked crate or its loaded library) and its description's generated
//! tables ([`Description`]: variables, GUID, log categories, state header); every operation draws its value
//! references, inputs and outputs from those tables. [`workspace_fmus`] finds the
//! workspace's FMUs for the replay test.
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

mod api;
mod encode;
mod exec;
mod linked;
mod master;
mod op;
mod seeds;

use arbitrary::Unstructured;
use fmi2_export::{Causality, Type};
use fmi_sys::fmi2::{fmi2Boolean, fmi2Integer, fmi2Status_fmi2OK};

pub use api::{Api, Description, FuzzFmu, Var};
pub use encode::{encode_ops, Encode};
pub use linked::workspace_fmus;
pub use master::Master;
pub use op::*;
pub use seeds::{call_sequence_seeds, real, state_seeds, step_now, var};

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

/// Runs `ops` on a fresh master of `fmu`, then frees everything.
pub fn run_ops(fmu: FuzzFmu, ops: &[Op]) {
    let mut master = Master::new(fmu);
    for op in ops {
        master.run(op);
    }
    master.finish();
}

/// Target `call_sequence`: the input is a sequence of [`Op`]s ([`decode_ops`]) on `fmu`.
pub fn call_sequence(fmu: FuzzFmu, data: &[u8]) {
    run_ops(fmu, &decode_ops(data));
}

/// The parameter choice of a `deserialize_state` mode byte (bits 1 and 2): bit 1 sets every
/// Integer parameter that declares a minimum to it (the plant's Model I), bit 2 every Boolean
/// parameter to true (the plant's geometric stiffening). Each set is checked like any call.
pub(crate) fn set_parameters(master: &mut Master, slot: usize, mode: u8) {
    let fmu = master.fmu;
    if mode & 2 != 0 {
        for v in fmu.variables() {
            if let (Type::Integer, Causality::Parameter, Some(min)) = (v.ty, v.causality, v.min) {
                let x: fmi2Integer = min;
                master.call(slot, "fmi2SetInteger", |api, c| unsafe {
                    (api.set_integer)(c, &v.vr, 1, &x)
                });
            }
        }
    }
    if mode & 4 != 0 {
        let on: fmi2Boolean = 1;
        for r in fmu.vrs(Type::Boolean, Causality::Parameter) {
            master.call(slot, "fmi2SetBoolean", |api, c| unsafe {
                (api.set_boolean)(c, &r, 1, &on)
            });
        }
    }
}

/// Sets every Real input of the slot's instance to `x`.
pub(crate) fn set_inputs(master: &mut Master, slot: usize, x: f64) {
    let inputs = master.fmu.vrs(Type::Real, Causality::Input);
    if inputs.is_empty() {
        return;
    }
    let xs = vec![x; inputs.len()];
    master.call(slot, "fmi2SetReal", |api, c| unsafe {
        (api.set_real)(c, inputs.as_ptr(), inputs.len(), xs.as_ptr())
    });
}

/// Target `deserialize_state`: arbitrary bytes through fmi2DeSerializeFMUstate on an
/// initialised instance of `fmu` that has stepped; if accepted, the state is set and stepped.
///
/// First byte: bit 0 set = the rest is a payload behind a correct header (so the fuzzer
/// explores the postcard payload rather than the header); clear = the rest as it is.
/// Bits 1 and 2: the parameters ([`set_parameters`]); bit 3: logging on.
pub fn deserialize_state(fmu: FuzzFmu, data: &[u8]) {
    let mut master = Master::new(fmu);
    let mode = data.first().copied().unwrap_or(0);
    let rest = data.get(1..).unwrap_or(&[]);
    assert!(
        master.instantiate(
            0,
            InstanceArguments::Valid,
            ResourceLocation::FileUri,
            mode & 8 != 0
        ),
        "deserialize_state: {} refused valid fmi2Instantiate arguments",
        fmu.model_identifier()
    );
    set_parameters(&mut master, 0, mode);
    assert!(
        master.initialize(0),
        "deserialize_state: {} refused the default initialisation (mode {mode:#x})",
        fmu.model_identifier()
    );
    set_inputs(&mut master, 0, 30.0);
    let ok = Some(fmi2Status_fmi2OK);
    for _ in 0..3 {
        assert_eq!(
            master.step(0, 1e-3),
            ok,
            "deserialize_state: {} refused a 1 ms step after initialisation",
            fmu.model_identifier()
        );
    }
    let bytes = if mode & 1 != 0 {
        fmu.with_header(rest)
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

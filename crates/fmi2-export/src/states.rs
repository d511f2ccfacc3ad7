//! The FMU state functions (fmi2GetFMUstate … fmi2DeSerializeFMUstate, and FMI 3.0's
//! fmi3GetFMUState … fmi3DeserializeFMUState, the same functions under the [`Call`] naming
//! them) over [`crate::state`].
//!
//! A state argument is looked up in the table of live states before anything is read
//! (`StateBox::with`); an `fmi2FMUstate*` argument is first checked not to be a state
//! handle itself (a master passing the state where a pointer to it belongs), then read.
#![allow(clippy::missing_safety_doc)]

use std::ptr::null_mut;

use fmi_sys::fmi2::*;

use crate::functions::{guard, out, slice, slice_mut, Call};
use crate::instance::Instance;
use crate::model::Model;
use crate::outcome::{refuse, Outcome};
use crate::state::{self, Snapshot, StateBox};

/// The master's `fmi2FMUstate` at `p`, refusing null and a `p` that is one of the FMU's state
/// handles: that is the state passed where a pointer to it belongs, and reading through it
/// would read an address that is none.
///
/// # Safety
/// Unless refused, `p` must point to an `fmi2FMUstate` the master owns (the standard's rule).
unsafe fn state_slot<'a, M: Model>(p: *mut fmi2FMUstate) -> Outcome<&'a mut fmi2FMUstate> {
    match StateBox::<M>::is_handle(p as usize) {
        Some(live) => refuse(format!(
            "FMUstate* = {:#x} is {} state handle, not a pointer to one: the master passed \
             the state where a pointer to it belongs (the state is left as it was)",
            p as usize,
            if live { "a live" } else { "a freed" }
        )),
        None => out(p, "FMUstate"),
    }
}

/// Puts `snapshot` in `*slot`: into the state it already holds, or a new one if it is null
/// (registered with `inst`, which frees it at fmi2FreeInstance unless the master does first).
fn store<M: Model>(
    inst: &mut Instance<M>,
    slot: &mut fmi2FMUstate,
    snapshot: Snapshot<M::Snapshot>,
) -> Outcome {
    if slot.is_null() {
        *slot = StateBox::<M>::allocate(snapshot, &inst.states)?;
        Ok(())
    } else {
        StateBox::<M>::with(*slot, |b| b.snapshot = snapshot)
    }
}

/// fmi2GetFMUstate.
pub unsafe fn get_fmu_state<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let slot = state_slot::<M>(fmu_state)?;
        let snapshot = inst.capture()?;
        store(inst, slot, snapshot)
    })
}

/// fmi2SetFMUstate.
pub unsafe fn set_fmu_state<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    fmu_state: fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let snapshot = StateBox::<M>::with(fmu_state, |b| b.snapshot.clone())?;
        inst.restore(&snapshot)
    })
}

/// fmi2FreeFMUstate: also a state another instance of the FMU allocated; a state already
/// freed is refused (a double free is the master's error, and nothing is freed twice).
pub unsafe fn free_fmu_state<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, func, |_| {
        let slot = state_slot::<M>(fmu_state)?;
        if slot.is_null() {
            return Ok(());
        }
        StateBox::<M>::free(*slot)?;
        *slot = null_mut();
        Ok(())
    })
}

/// fmi2SerializedFMUstateSize.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard::<M>(c, func, |_| {
        let size = out(size, "size")?;
        *size = StateBox::<M>::with(fmu_state, |b| state::serialize::<M>(&b.snapshot))?.len();
        Ok(())
    })
}

/// fmi2SerializeFMUstate.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard::<M>(c, func, |_| {
        let bytes = StateBox::<M>::with(fmu_state, |b| state::serialize::<M>(&b.snapshot))?;
        if size < bytes.len() {
            return refuse(format!(
                "buffer of {size} bytes is too small for the state's {} bytes",
                bytes.len()
            ));
        }
        let buffer = slice_mut(serialized_state.cast::<u8>(), size, "serializedState")?;
        buffer[..bytes.len()].copy_from_slice(&bytes);
        Ok(())
    })
}

/// fmi2DeSerializeFMUstate.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    func: impl Into<Call>,
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, func, |inst| {
        let bytes = slice(serialized_state.cast::<u8>(), size, "serializedState")?;
        let slot = state_slot::<M>(fmu_state)?;
        let snapshot = state::deserialize::<M>(bytes)?;
        store(inst, slot, snapshot)
    })
}

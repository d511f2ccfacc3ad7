//! The FMU state functions (fmi2GetFMUstate … fmi2DeSerializeFMUstate) over [`crate::state`].
#![allow(clippy::missing_safety_doc)]

use std::ptr::null_mut;

use fmi_sys::fmi2::*;

use crate::functions::{guard, out, slice, slice_mut};
use crate::instance::Instance;
use crate::model::Model;
use crate::outcome::{refuse, Outcome};
use crate::phase::Function;
use crate::state::{self, Snapshot, StateBox};

/// Puts `snapshot` in `*slot`: into the state it already holds, or a new one if it is null
/// (registered with `inst`, which frees it at fmi2FreeInstance unless the master does first).
unsafe fn store<M: Model>(
    inst: &mut Instance<M>,
    slot: &mut fmi2FMUstate,
    snapshot: Snapshot<M::Snapshot>,
) -> Outcome {
    if slot.is_null() {
        *slot = StateBox::<M>::allocate(snapshot, &inst.states).cast();
    } else {
        StateBox::<M>::from_handle(*slot)?.snapshot = snapshot;
    }
    Ok(())
}

/// fmi2GetFMUstate.
pub unsafe fn get_fmu_state<M: Model>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, Function::GetFMUstate, |inst| {
        let slot = out(fmu_state, "FMUstate")?;
        let snapshot = inst.capture()?;
        store(inst, slot, snapshot)
    })
}

/// fmi2SetFMUstate.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, fmu_state: fmi2FMUstate) -> fmi2Status {
    guard::<M>(c, Function::SetFMUstate, |inst| {
        let snapshot = StateBox::<M>::from_handle(fmu_state)?.snapshot.clone();
        inst.restore(&snapshot)
    })
}

/// fmi2FreeFMUstate: also a state another instance of the FMU allocated.
pub unsafe fn free_fmu_state<M: Model>(
    c: fmi2Component,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, Function::FreeFMUstate, |_| {
        let slot = out(fmu_state, "FMUstate")?;
        if slot.is_null() {
            return Ok(());
        }
        let b: *mut StateBox<M> = StateBox::<M>::from_handle(*slot)?;
        StateBox::free(b);
        *slot = null_mut();
        Ok(())
    })
}

/// fmi2SerializedFMUstateSize.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    guard::<M>(c, Function::SerializedFMUstateSize, |_| {
        let size = out(size, "size")?;
        *size = state::serialize::<M>(&StateBox::<M>::from_handle(fmu_state)?.snapshot).len();
        Ok(())
    })
}

/// fmi2SerializeFMUstate.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    fmu_state: fmi2FMUstate,
    serialized_state: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    guard::<M>(c, Function::SerializeFMUstate, |_| {
        let bytes = state::serialize::<M>(&StateBox::<M>::from_handle(fmu_state)?.snapshot);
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
    serialized_state: *const fmi2Byte,
    size: usize,
    fmu_state: *mut fmi2FMUstate,
) -> fmi2Status {
    guard::<M>(c, Function::DeSerializeFMUstate, |inst| {
        let bytes = slice(serialized_state.cast::<u8>(), size, "serializedState")?;
        let slot = out(fmu_state, "FMUstate")?;
        let snapshot = state::deserialize::<M>(bytes)?;
        store(inst, slot, snapshot)
    })
}

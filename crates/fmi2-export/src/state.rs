//! FMU states (fmi2GetFMUstate …): the snapshot, its handle, and its versioned serialization.
//!
//! A state is everything that determines the instance's future: the glue's phase and times and
//! the model's [`Model::Snapshot`]. Serialized form (little-endian):
//! `STATE_MAGIC (8 bytes) | STATE_FORMAT_VERSION (u32) | GUID | payload length (u64) | payload`,
//! the payload being the [`Snapshot`] in postcard (which concatenates the fields, the model's
//! last). Bytes that are not exactly that (truncated, another version or FMU, garbage) are
//! refused with a message, never misread.
//!
//! Handles: a state is a handle of the process-wide table of live states
//! ([`crate::handles::STATES`]), looked up before anything is read. Each instance has a
//! [`Registry`] of the states it allocated, and each state keeps its registry (not its
//! instance), so a state can be freed through any instance of the FMU, and fmi2FreeInstance
//! frees what the master left ("all the allocated memory", FMI 2.0 §2.1.5).

use std::ops::{Deref, DerefMut};
use std::sync::{Arc, Mutex};

use fmi_sys::fmi2::fmi2FMUstate;
use serde::{Deserialize, Serialize};

use crate::handles::{self, Kind, Refused, STATES};
use crate::model::Model;
use crate::outcome::{refuse, Failure, Outcome};
use crate::phase::Phase;

/// A whole FMU state: the glue's part, then the model's.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Snapshot<S> {
    /// The state machine's state.
    pub phase: Phase,
    /// The FMU's time.
    pub time: f64,
    /// fmi2SetupExperiment's start time.
    pub start_time: f64,
    /// fmi2SetupExperiment's stop time, if defined.
    pub stop_time: Option<f64>,
    /// The model's part.
    pub model: S,
}

/// The model's fields read as the snapshot's (`s.params` for `s.model.params`).
impl<S> Deref for Snapshot<S> {
    type Target = S;
    fn deref(&self) -> &S {
        &self.model
    }
}

impl<S> DerefMut for Snapshot<S> {
    fn deref_mut(&mut self) -> &mut S {
        &mut self.model
    }
}

/// The handles of the live states one instance allocated. Shared with those states, so
/// whichever instance frees a state removes it here.
#[derive(Debug, Default)]
pub struct Registry {
    live: Mutex<Vec<usize>>,
}

impl Registry {
    fn lock(&self) -> std::sync::MutexGuard<'_, Vec<usize>> {
        // A panic while the lock was held left a plain Vec behind: still usable.
        self.live.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// What an `fmi2FMUstate` stands for (the handle is not its address).
pub struct StateBox<M: Model> {
    /// The state.
    pub snapshot: Snapshot<M::Snapshot>,
    registry: Arc<Registry>,
}

impl<M: Model> StateBox<M> {
    /// The tag of `M`'s states.
    pub(crate) fn tag() -> u16 {
        handles::tag(M::GUID, Kind::State)
    }

    /// A new state registered with `registry`, as the handle handed to the master.
    pub(crate) fn allocate(
        snapshot: Snapshot<M::Snapshot>,
        registry: &Arc<Registry>,
    ) -> Outcome<fmi2FMUstate> {
        let b = Box::into_raw(Box::new(StateBox::<M> {
            snapshot,
            registry: Arc::clone(registry),
        }));
        let Some(h) = STATES.insert(Self::tag(), b.cast()) else {
            // SAFETY: `b` was never handed out.
            drop(unsafe { Box::from_raw(b) });
            return refuse("too many live FMU states in this process: free some first");
        };
        registry.lock().push(h);
        Ok(h as fmi2FMUstate)
    }

    /// Why `h` is refused as a state, as a message naming it.
    fn refusal<T>(h: fmi2FMUstate, why: Refused) -> Outcome<T> {
        match (h.is_null(), why) {
            (true, _) => refuse("FMUstate is NULL"),
            (false, Refused::Freed) => refuse(format!(
                "FMUstate {:#x} was freed (by fmi2FreeFMUstate or fmi2FreeInstance)",
                h as usize
            )),
            (false, Refused::Foreign) => refuse(format!(
                "FMUstate {:#x} is not a state of this FMU (never handed out by it)",
                h as usize
            )),
        }
    }

    /// Runs `f` on the live state `h`, which no other thread frees meanwhile; refuses any
    /// other value, reading nothing through it.
    pub(crate) fn with<R>(h: fmi2FMUstate, f: impl FnOnce(&mut Self) -> R) -> Outcome<R> {
        // SAFETY: a live state handle of `M`'s tag stands for a `Box<StateBox<M>>`, and the
        // table's lock keeps it alive and unshared for the call.
        STATES
            .with(Self::tag(), h as usize, |p| {
                f(unsafe { &mut *p.cast::<Self>() })
            })
            .or_else(|why| Self::refusal(h, why))
    }

    /// Whether `p` carries the tag of `M`'s state handles (live or not): such a value is a
    /// handle, never an address, and nothing may be read through it.
    pub(crate) fn is_handle(p: usize) -> Option<bool> {
        handles::Table::has_tag(Self::tag(), p).then(|| STATES.is_live(Self::tag(), p))
    }

    /// Frees the live state `h`, unregistering it from the registry it was allocated in.
    pub(crate) fn free(h: fmi2FMUstate) -> Outcome {
        let p = STATES
            .remove(Self::tag(), h as usize)
            .or_else(|why| Self::refusal(h, why))?;
        // SAFETY: the table gave the object up: nobody else can reach it.
        let b = unsafe { Box::from_raw(p.cast::<Self>()) };
        b.registry.lock().retain(|&s| s != h as usize);
        Ok(())
    }

    /// Frees every state still registered in `registry` (fmi2FreeInstance); those freed
    /// meanwhile through another instance are skipped.
    pub(crate) fn free_all(registry: &Registry) {
        let live = std::mem::take(&mut *registry.lock());
        for h in live {
            if let Ok(p) = STATES.remove(Self::tag(), h) {
                // SAFETY: as in `free`.
                drop(unsafe { Box::from_raw(p.cast::<Self>()) });
            }
        }
    }
}

/// The serialized bytes of `s`.
pub fn serialize<M: Model>(s: &Snapshot<M::Snapshot>) -> Vec<u8> {
    let payload = postcard::to_stdvec(s).expect("a Snapshot always serializes");
    let mut out = Vec::with_capacity(8 + 4 + M::GUID.len() + 8 + payload.len());
    out.extend_from_slice(&M::STATE_MAGIC);
    out.extend_from_slice(&M::STATE_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(M::GUID.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    out
}

/// The state serialized in `bytes`, refusing anything but exactly [`serialize`]'s output of a
/// state that passes the checks.
pub fn deserialize<M: Model>(bytes: &[u8]) -> Outcome<Snapshot<M::Snapshot>> {
    let mut rest = bytes;
    let mut take = |n: usize, what: &str| -> Outcome<&[u8]> {
        if rest.len() < n {
            return refuse(format!(
                "serialized state of {} bytes is truncated: it ends in the {what}",
                bytes.len()
            ));
        }
        let (head, tail) = rest.split_at(n);
        rest = tail;
        Ok(head)
    };
    if take(M::STATE_MAGIC.len(), "header")? != M::STATE_MAGIC {
        return refuse("the bytes are not a serialized state of this FMU (wrong magic)");
    }
    let version = u32::from_le_bytes(take(4, "header")?.try_into().expect("4 bytes"));
    if version != M::STATE_FORMAT_VERSION {
        return refuse(format!(
            "serialized state has format version {version}; this FMU reads version {}",
            M::STATE_FORMAT_VERSION
        ));
    }
    if take(M::GUID.len(), "header")? != M::GUID.as_bytes() {
        return refuse("serialized state comes from an FMU with another GUID");
    }
    let len = u64::from_le_bytes(take(8, "header")?.try_into().expect("8 bytes"));
    if len != rest.len() as u64 {
        return refuse(format!(
            "serialized state declares a payload of {len} bytes but has {}",
            rest.len()
        ));
    }
    let s: Snapshot<M::Snapshot> = postcard::from_bytes(rest)
        .map_err(|e| Failure::Refused(format!("serialized state is corrupt: {e}")))?;
    if postcard::to_stdvec(&s).map(|v| v.len()) != Ok(rest.len()) {
        return refuse("serialized state has trailing bytes");
    }
    check::<M>(&s)?;
    Ok(s)
}

/// A decoded state must also make sense: finite times (the FMU never stores others), the
/// model's own checks, and a phase a state can be taken in.
fn check<M: Model>(s: &Snapshot<M::Snapshot>) -> Outcome {
    if !(s.time.is_finite() && s.start_time.is_finite() && s.stop_time.is_none_or(f64::is_finite)) {
        return refuse("serialized state has a non-finite time");
    }
    M::check_snapshot(s)?;
    if matches!(s.phase, Phase::Error | Phase::Fatal) {
        return refuse(format!(
            "serialized state is inconsistent (phase {:?})",
            s.phase
        ));
    }
    Ok(())
}

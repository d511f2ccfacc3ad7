//! The process-wide tables of live instances and live FMU states: what an `fmi2Component` or
//! an `fmi2FMUstate` is, and the one check made before anything is read through it.
//!
//! A handle is not an address but a number the glue made up: `tag (16 bits) | generation
//! (24 bits) | slot + 1 (24 bits)`. Looking it up compares it with the value stored in its
//! slot, so a handle the glue did not hand out (any pointer, null, 64 zero bytes, another
//! FMU's handle: the tag is derived from the FMU's GUID and the kind of handle) or one already
//! freed (its slot's generation moved on) is refused without anything being read through it.
//! A freed slot is reused with the next generation, so a stale handle is told apart from the
//! new one for 2^24 reuses of the same slot (a set of addresses could not: the allocator
//! reuses a freed address for the next instance).
//!
//! Lookups take no lock: the slots live in chunks that are allocated once and never moved or
//! freed, and a slot's handle is an atomic word. Inserting and removing take the table's
//! mutex, which also makes a removal the one place where ownership of the object moves, so a
//! double free by two threads frees once. The state table's mutex is also held while a
//! state is read or written ([`Table::with`]), so a state freed through one instance while
//! another reads it is never read after being freed.

use std::ptr::null_mut;
use std::sync::atomic::{AtomicPtr, AtomicU32, AtomicUsize, Ordering};
use std::sync::{Mutex, MutexGuard};

const _: () = assert!(usize::BITS == 64, "handles are laid out for 64-bit targets");

/// Bits of the slot number (plus one, so that no handle is a small number).
const SLOT_BITS: u32 = 24;
/// Bits of the generation.
const GENERATION_BITS: u32 = 24;
/// Where the tag starts.
const TAG_SHIFT: u32 = SLOT_BITS + GENERATION_BITS;
/// Slots per chunk, and chunks per table: 2^24 slots in all.
const CHUNK_BITS: u32 = 12;
const CHUNK: usize = 1 << CHUNK_BITS;
const CHUNKS: usize = 1 << (SLOT_BITS - CHUNK_BITS);
/// Slot numbers are stored plus one: the largest one fits.
const MAX_SLOTS: usize = (1 << SLOT_BITS) - 1;

/// The two kinds of handles; each has its own table and its own tag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `fmi2Component`.
    Instance,
    /// `fmi2FMUstate`.
    State,
}

/// The 16-bit tag of `kind`'s handles of the FMU with `guid`: a hash of both, top bit set so
/// that a handle is never mistaken for a small number or a user-space address.
pub fn tag(guid: &str, kind: Kind) -> u16 {
    // FNV-1a: stable across builds, so the tag of a build's handles depends on its GUID only.
    let mut h: u32 = 0x811c_9dc5;
    for b in guid.bytes().chain([kind as u8]) {
        h = (h ^ u32::from(b)).wrapping_mul(0x0100_0193);
    }
    ((h ^ (h >> 16)) as u16) | 0x8000
}

/// One slot: the live handle stored there (0 if none) and the object it stands for.
struct Slot {
    handle: AtomicUsize,
    object: AtomicPtr<()>,
    /// The generation of the slot's last handle; only touched under the table's mutex.
    generation: AtomicU32,
}

/// What only inserting and removing touch, under the mutex.
struct Free {
    /// Slots freed, to be reused.
    slots: Vec<usize>,
    /// Slots ever used (the next new one).
    used: usize,
}

/// A table of live handles of one kind (see the module's documentation).
pub struct Table {
    chunks: [AtomicPtr<Slot>; CHUNKS],
    free: Mutex<Free>,
}

/// The live instances.
pub static INSTANCES: Table = Table::new();
/// The live FMU states.
pub static STATES: Table = Table::new();

/// Why a handle was refused.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refused {
    /// The glue never handed it out (not of this FMU, or not a handle at all).
    Foreign,
    /// It was a handle of this FMU, freed since.
    Freed,
}

impl Table {
    /// An empty table (no chunk allocated yet).
    pub const fn new() -> Table {
        Table {
            chunks: [const { AtomicPtr::new(null_mut()) }; CHUNKS],
            free: Mutex::new(Free {
                slots: Vec::new(),
                used: 0,
            }),
        }
    }

    fn lock(&self) -> MutexGuard<'_, Free> {
        // Nothing here panics with the lock held but a failed allocation; the counters are
        // consistent at every point where one could.
        self.free.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Slot `i` if its chunk exists.
    fn slot(&self, i: usize) -> Option<&Slot> {
        let chunk = self.chunks.get(i >> CHUNK_BITS)?.load(Ordering::Acquire);
        if chunk.is_null() {
            return None;
        }
        // SAFETY: a chunk is CHUNK slots, allocated once and never freed or moved.
        Some(unsafe { &*chunk.add(i & (CHUNK - 1)) })
    }

    /// Slot `i`, allocating its chunk if needed (under the mutex).
    fn slot_or_allocate(&self, i: usize, _: &mut Free) -> &Slot {
        let cell = &self.chunks[i >> CHUNK_BITS];
        if cell.load(Ordering::Acquire).is_null() {
            let chunk: Box<[Slot]> = (0..CHUNK)
                .map(|_| Slot {
                    handle: AtomicUsize::new(0),
                    object: AtomicPtr::new(null_mut()),
                    generation: AtomicU32::new(0),
                })
                .collect();
            // Leaked on purpose: lookups read chunks without a lock, so none is ever freed.
            cell.store(Box::leak(chunk).as_mut_ptr(), Ordering::Release);
        }
        self.slot(i).expect("the chunk was just allocated")
    }

    /// Registers `object` under a new handle tagged `tag`; None if the table is full.
    pub fn insert(&self, tag: u16, object: *mut ()) -> Option<usize> {
        let mut free = self.lock();
        let i = match free.slots.pop() {
            Some(i) => i,
            None if free.used < MAX_SLOTS => {
                free.used += 1;
                free.used - 1
            }
            None => return None,
        };
        let slot = self.slot_or_allocate(i, &mut free);
        // Generations run 1, 2, … and wrap to 1: 0 stays "never used".
        let generation = slot.generation.load(Ordering::Relaxed) % ((1 << GENERATION_BITS) - 1) + 1;
        slot.generation.store(generation, Ordering::Relaxed);
        let handle =
            (usize::from(tag) << TAG_SHIFT) | ((generation as usize) << SLOT_BITS) | (i + 1);
        slot.object.store(object, Ordering::Relaxed);
        // Release: whoever sees the handle sees the object stored before it.
        slot.handle.store(handle, Ordering::Release);
        Some(handle)
    }

    /// The slot of `handle` if it has the tag `tag` (its live handle may be another).
    fn slot_of(&self, tag: u16, handle: usize) -> Option<&Slot> {
        if !Self::has_tag(tag, handle) {
            return None;
        }
        let i = (handle & ((1 << SLOT_BITS) - 1)).checked_sub(1)?;
        self.slot(i)
    }

    /// The object of the live `handle` tagged `tag`, without a lock.
    pub fn get(&self, tag: u16, handle: usize) -> Result<*mut (), Refused> {
        let slot = self.slot_of(tag, handle).ok_or(Refused::Foreign)?;
        if slot.handle.load(Ordering::Acquire) != handle {
            return Err(self.why(tag, handle));
        }
        Ok(slot.object.load(Ordering::Relaxed))
    }

    /// Why `handle`, not live, is refused: freed if it has this FMU's tag, a slot that was
    /// used and a generation the slot had (after a wrap of the generations, a handle never
    /// handed out may be called freed: only the message's wording depends on it).
    fn why(&self, tag: u16, handle: usize) -> Refused {
        match self.slot_of(tag, handle) {
            Some(slot) => {
                let generation = (handle >> SLOT_BITS) & ((1 << GENERATION_BITS) - 1);
                let current = slot.generation.load(Ordering::Relaxed) as usize;
                if generation != 0 && generation <= current {
                    Refused::Freed
                } else {
                    Refused::Foreign
                }
            }
            None => Refused::Foreign,
        }
    }

    /// Runs `f` on the object of the live `handle` with the mutex held, so that no removal
    /// frees the object meanwhile.
    pub fn with<R>(
        &self,
        tag: u16,
        handle: usize,
        f: impl FnOnce(*mut ()) -> R,
    ) -> Result<R, Refused> {
        let _free = self.lock();
        let object = self.get(tag, handle)?;
        Ok(f(object))
    }

    /// Unregisters the live `handle`, giving its object back to the caller (who frees it).
    pub fn remove(&self, tag: u16, handle: usize) -> Result<*mut (), Refused> {
        let mut free = self.lock();
        let object = self.get(tag, handle)?;
        let slot = self.slot_of(tag, handle).expect("a live handle has a slot");
        slot.handle.store(0, Ordering::Release);
        slot.object.store(null_mut(), Ordering::Relaxed);
        free.slots.push((handle & ((1 << SLOT_BITS) - 1)) - 1);
        Ok(object)
    }

    /// Whether `handle` carries `tag`, live or not: such a value is a handle of the glue, not
    /// an address, whatever else its bits are.
    pub fn has_tag(tag: u16, handle: usize) -> bool {
        handle >> TAG_SHIFT == usize::from(tag)
    }

    /// Whether `handle` is live and tagged `tag`.
    pub fn is_live(&self, tag: u16, handle: usize) -> bool {
        self.get(tag, handle).is_ok()
    }
}

impl Default for Table {
    fn default() -> Self {
        Table::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TAG: u16 = 0x8123;

    #[test]
    fn a_handle_is_live_until_removed_and_stale_after() {
        let t = Table::new();
        let mut x = 5u8;
        let p: *mut () = (&mut x as *mut u8).cast();
        let h = t.insert(TAG, p).unwrap();
        assert_eq!(h >> 48, 0x8123);
        assert_eq!(t.get(TAG, h), Ok(p));
        assert_eq!(t.get(TAG ^ 1, h), Err(Refused::Foreign));
        assert_eq!(t.remove(TAG, h), Ok(p));
        assert_eq!(t.get(TAG, h), Err(Refused::Freed));
        assert_eq!(t.remove(TAG, h), Err(Refused::Freed));
        // The slot is reused under the next generation: the old handle stays refused.
        let h2 = t.insert(TAG, p).unwrap();
        assert_eq!(h2 & 0xff_ffff, h & 0xff_ffff);
        assert_ne!(h2, h);
        assert_eq!(t.get(TAG, h), Err(Refused::Freed));
        assert_eq!(t.get(TAG, h2), Ok(p));
    }

    #[test]
    fn numbers_that_were_never_handed_out_are_foreign() {
        let t = Table::new();
        let h = t.insert(TAG, null_mut()).unwrap();
        for bad in [0, 0x10, h + 1, h + (1 << 24) * 5, h ^ (1 << 60), usize::MAX] {
            assert_eq!(t.get(TAG, bad), Err(Refused::Foreign), "{bad:#x}");
        }
    }

    #[test]
    fn tags_differ_by_kind_and_guid() {
        let g = "{00000000-0000-0000-0000-000000000001}";
        assert_ne!(tag(g, Kind::Instance), tag(g, Kind::State));
        assert_ne!(
            tag(g, Kind::State),
            tag("{00000000-0000-0000-0000-000000000002}", Kind::State)
        );
        assert!(tag(g, Kind::State) & 0x8000 != 0);
    }

    #[test]
    fn slots_beyond_one_chunk_work() {
        let t = Table::new();
        let hs: Vec<usize> = (0..CHUNK + 10)
            .map(|i| t.insert(TAG, i as *mut ()).unwrap())
            .collect();
        for (i, &h) in hs.iter().enumerate() {
            assert_eq!(t.get(TAG, h), Ok(i as *mut ()));
        }
    }
}

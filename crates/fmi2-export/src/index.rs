//! Value reference → position in one of the static tables (a description's variables, a
//! model's fields), for the lookups on every get and set.
//!
//! A linear search of the table made every fmi2GetReal of n variables cost O(n) per value,
//! O(n²) for a master that reads every variable each step (libcosim's last-value observer
//! reads the plant's 184 every step: the search was most of the step). Each table is sorted
//! once per process, on its first lookup, into a list of (value reference, position) that a
//! binary search reads, found again without a lock; the lists are kept for the life of the
//! process (a table is `'static`, so its index is never stale).

use std::any::TypeId;
use std::ptr::null_mut;
use std::sync::atomic::{AtomicPtr, Ordering};
use std::sync::Mutex;

/// One table's index: the table (its address, length and element type) and where each value
/// reference is in it.
struct Index {
    table: (usize, usize, TypeId),
    positions: Positions,
}

/// Value reference → position.
enum Positions {
    /// Indexed by the value reference itself (`ABSENT`: no entry), when the largest value
    /// reference is at most `DENSE_FACTOR` times the table's length: one load per lookup.
    Dense(Box<[u32]>),
    /// (value reference, position) sorted by value reference, for sparse value references.
    Sorted(Box<[(u32, usize)]>),
}

/// The position a dense index holds for a value reference no entry has.
const ABSENT: u32 = u32::MAX;

/// How much larger than the table a dense index may be (the plant: 184 variables, value
/// references up to 1244).
const DENSE_FACTOR: usize = 8;

impl Positions {
    fn get(&self, vr: u32) -> Option<usize> {
        match self {
            Positions::Dense(at) => at
                .get(vr as usize)
                .filter(|&&i| i != ABSENT)
                .map(|&i| i as usize),
            Positions::Sorted(sorted) => {
                let i = sorted.partition_point(|&(r, _)| r < vr);
                sorted.get(i).filter(|&&(r, _)| r == vr).map(|&(_, at)| at)
            }
        }
    }
}

/// How many tables get an index: an FMU's library has two (its variables and its fields);
/// a test binary holding several models a few more. Beyond, lookups search linearly.
const SLOTS: usize = 64;

/// The indexes built so far, read without a lock (each is written once, then never moved or
/// freed), appended to under `BUILD`.
static INDEXES: [AtomicPtr<Index>; SLOTS] = [const { AtomicPtr::new(null_mut()) }; SLOTS];
static BUILD: Mutex<()> = Mutex::new(());

/// The position in `table` of the first entry whose value reference (`vr_of`) is `vr`, as a
/// linear search from the start would find it.
pub(crate) fn position<T: 'static>(
    table: &'static [T],
    vr: u32,
    vr_of: impl Fn(&T) -> u32,
) -> Option<usize> {
    let key = (table.as_ptr() as usize, table.len(), TypeId::of::<T>());
    let Some(index) = find(key).or_else(|| build(key, table, &vr_of)) else {
        return table.iter().position(|t| vr_of(t) == vr);
    };
    index.positions.get(vr)
}

/// The index of `key`'s table, if built.
fn find(key: (usize, usize, TypeId)) -> Option<&'static Index> {
    for slot in &INDEXES {
        let p = slot.load(Ordering::Acquire);
        if p.is_null() {
            return None;
        }
        // SAFETY: a non-null slot holds a leaked `Index`, never freed or changed.
        let index = unsafe { &*p };
        if index.table == key {
            return Some(index);
        }
    }
    None
}

/// Builds and registers the index of `table` (None: every slot taken).
fn build<T>(
    key: (usize, usize, TypeId),
    table: &'static [T],
    vr_of: &impl Fn(&T) -> u32,
) -> Option<&'static Index> {
    // Nothing panics with the lock held; a poisoned lock guards nothing inconsistent.
    let _build = BUILD.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(index) = find(key) {
        return Some(index);
    }
    let slot = INDEXES
        .iter()
        .find(|s| s.load(Ordering::Acquire).is_null())?;
    let mut sorted: Vec<(u32, usize)> = table
        .iter()
        .enumerate()
        .map(|(i, t)| (vr_of(t), i))
        .collect();
    // Stable, then the first of equal value references kept: the entry a linear search finds.
    sorted.sort_by_key(|&(r, _)| r);
    sorted.dedup_by_key(|&mut (r, _)| r);
    let largest = sorted.last().map_or(0, |&(r, _)| r as usize);
    let positions = if largest < DENSE_FACTOR * table.len() + 64 && table.len() < ABSENT as usize {
        let mut at = vec![ABSENT; largest + 1];
        for &(r, i) in &sorted {
            at[r as usize] = i as u32;
        }
        Positions::Dense(at.into_boxed_slice())
    } else {
        Positions::Sorted(sorted.into_boxed_slice())
    };
    let index = Box::leak(Box::new(Index {
        table: key,
        positions,
    }));
    // Release: whoever loads the pointer sees the index written before it.
    slot.store(index, Ordering::Release);
    Some(index)
}

#[cfg(test)]
mod tests {
    use super::*;

    static TABLE: [(u32, char); 6] = [(7, 'a'), (3, 'b'), (7, 'c'), (100, 'd'), (0, 'e'), (3, 'f')];

    #[test]
    fn finds_what_a_linear_search_finds() {
        for vr in 0..=101 {
            let linear = TABLE.iter().position(|&(r, _)| r == vr);
            assert_eq!(position(&TABLE, vr, |&(r, _)| r), linear, "vr {vr}");
        }
        // A second table of the same type has its own index.
        static OTHER: [(u32, char); 2] = [(100, 'x'), (1, 'y')];
        assert_eq!(position(&OTHER, 100, |&(r, _)| r), Some(0));
        assert_eq!(position(&TABLE, 100, |&(r, _)| r), Some(3));
        assert_eq!(position(&OTHER, 7, |&(r, _)| r), None);
        // Value references too sparse for a dense index: the sorted one.
        static SPARSE: [(u32, char); 3] = [(4_000_000_000, 'p'), (5, 'q'), (90_000, 'r')];
        for (vr, at) in [
            (4_000_000_000, Some(0)),
            (5, Some(1)),
            (90_000, Some(2)),
            (6, None),
        ] {
            assert_eq!(position(&SPARSE, vr, |&(r, _)| r), at, "vr {vr}");
        }
        assert_eq!(position(&SPARSE, u32::MAX, |&(r, _)| r), None);
    }
}

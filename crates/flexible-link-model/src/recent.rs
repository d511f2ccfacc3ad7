//! [`Recent`]: the values last computed for a few exact keys.
//!
//! The modal integrator keys its propagators by the exact bits of the substep length. A master
//! that passes h = t₊ − t as a difference of doubles (libcosim does: its time is an integer
//! count of nanoseconds) hands out a dozen step sizes that differ in their last bits, in no
//! particular order: over 30 s of 1 ms steps, 14 distinct values and a change on two steps in
//! three. Keeping the last few keys' values turns those changes into look-ups (with stiffening;
//! without it the integrator first rounds the step to one key, `integrator/step_key.rs`, and
//! the cache holds the few step lengths a run uses). A value depends on its key alone, so what
//! the cache holds never changes a result.

/// At most `capacity` (key, value) pairs, the most recently used first.
#[derive(Clone, Debug)]
pub struct Recent<K, V> {
    entries: Vec<(K, V)>,
    capacity: usize,
}

impl<K: Copy + PartialEq, V> Recent<K, V> {
    /// An empty cache that keeps the values of the last `capacity` keys used (at least one).
    pub fn new(capacity: usize) -> Self {
        Recent {
            entries: Vec::new(),
            capacity: capacity.max(1),
        }
    }

    /// The value for `key`: the kept one, or `make()` kept in place of the least recently
    /// used.
    pub fn get_or_insert_with(&mut self, key: K, make: impl FnOnce() -> V) -> &V {
        match self.entries.iter().position(|(k, _)| *k == key) {
            Some(i) => self.entries[..=i].rotate_right(1),
            None => {
                if self.entries.len() == self.capacity {
                    self.entries.pop();
                }
                self.entries.insert(0, (key, make()));
            }
        }
        &self.entries[0].1
    }

    /// How many keys are kept.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether no key is kept.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::Recent;

    #[test]
    fn keeps_the_most_recent_keys_and_computes_each_once_while_kept() {
        let mut made = Vec::new();
        let mut cache = Recent::new(2);
        let mut get = |cache: &mut Recent<u32, u32>, k: u32| {
            *cache.get_or_insert_with(k, || {
                made.push(k);
                10 * k
            })
        };
        assert_eq!(get(&mut cache, 1), 10);
        assert_eq!(get(&mut cache, 2), 20);
        assert_eq!(get(&mut cache, 1), 10); // kept: 1 is now the most recent
        assert_eq!(get(&mut cache, 3), 30); // evicts 2, the least recent
        assert_eq!(get(&mut cache, 1), 10);
        assert_eq!(get(&mut cache, 2), 20); // made again
        assert_eq!(made, [1, 2, 3, 2]);
        assert_eq!(cache.len(), 2);
    }
}

//! A sorted, keyed list of entries along a path (SEGMENT attributes, profile spots, signs,
//! stubs), O(1) to append in offset order, idempotent on repeated keys.

/// What an upsert did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Upsert {
    /// A new key.
    Inserted,
    /// An existing key with another value: replaced.
    Replaced,
    /// An existing key with the same value: nothing changed.
    Unchanged,
}

impl Upsert {
    /// Whether the content changed.
    pub(crate) fn changed(self) -> bool {
        self != Upsert::Unchanged
    }
}

/// Entries sorted by key; one entry per key.
#[derive(Debug, Clone)]
pub(crate) struct Track<K, V> {
    entries: Vec<(K, V)>,
    /// Index of the entry last looked up: retransmissions come in key order, so the next
    /// key is usually at or just after it.
    hint: usize,
}

impl<K, V> Default for Track<K, V> {
    fn default() -> Self {
        Track {
            entries: Vec::new(),
            hint: 0,
        }
    }
}

/// Entries probed forward from the hint before a binary search.
const PROBE: usize = 4;

impl<K: Ord + Copy, V: PartialEq + Copy> Track<K, V> {
    /// Inserts or replaces the entry of `key`.
    #[inline]
    pub(crate) fn upsert(&mut self, key: K, value: V) -> Upsert {
        match self.entries.last_mut() {
            None => {
                self.entries.push((key, value));
                return Upsert::Inserted;
            }
            Some(last) if last.0 < key => {
                self.entries.push((key, value));
                return Upsert::Inserted;
            }
            Some(last) if last.0 == key => return Self::replace(&mut last.1, value),
            Some(_) => {}
        }
        let found = self
            .probe(key)
            .unwrap_or_else(|| self.entries.binary_search_by(|entry| entry.0.cmp(&key)));
        match found {
            Ok(index) => {
                self.hint = index;
                Self::replace(&mut self.entries[index].1, value)
            }
            Err(index) => {
                self.hint = index;
                self.entries.insert(index, (key, value));
                Upsert::Inserted
            }
        }
    }

    /// `key`'s place found within a few entries after the hint, as `binary_search` gives
    /// it; `None` if it is not there.
    #[inline]
    fn probe(&self, key: K) -> Option<Result<usize, usize>> {
        let start = self.hint;
        if start >= self.entries.len() || (start > 0 && self.entries[start - 1].0 >= key) {
            return None;
        }
        for index in start..(start + PROBE).min(self.entries.len()) {
            let here = self.entries[index].0;
            if here == key {
                return Some(Ok(index));
            }
            if here > key {
                return Some(Err(index));
            }
        }
        None
    }

    /// As [`Track::upsert`] for a track that is pruned at `start`: an entry behind `start`
    /// matters only if it is the one in force there, so one older than the entry in force
    /// is obsolete (`Unchanged`), and a newer one replaces the older entries.
    #[inline]
    pub(crate) fn upsert_from(&mut self, start: K, key: K, value: V) -> Upsert {
        if key >= start {
            return self.upsert(key, value);
        }
        if let Some(index) = self.last_at_or_before(start) {
            if self.entries[index].0 > key {
                return Upsert::Unchanged;
            }
        }
        let upsert = self.upsert(key, value);
        self.prune_before(start, true);
        upsert
    }

    fn replace(slot: &mut V, value: V) -> Upsert {
        if *slot == value {
            Upsert::Unchanged
        } else {
            *slot = value;
            Upsert::Replaced
        }
    }

    /// The entries, in key order.
    pub(crate) fn entries(&self) -> &[(K, V)] {
        &self.entries
    }

    /// Index of the first entry whose key is not below `key`.
    pub(crate) fn first_at_or_after(&self, key: K) -> usize {
        self.entries.partition_point(|entry| entry.0 < key)
    }

    /// Index of the last entry whose key is at or below `key`.
    pub(crate) fn last_at_or_before(&self, key: K) -> Option<usize> {
        self.entries
            .partition_point(|entry| entry.0 <= key)
            .checked_sub(1)
    }

    /// Removes every entry below `key`; `keep_governing` keeps the last of them (the one
    /// in force at `key`) when no entry is at `key`. Returns how many were removed.
    pub(crate) fn prune_before(&mut self, key: K, keep_governing: bool) -> usize {
        let below = self.first_at_or_after(key);
        let at_key = self.entries.get(below).is_some_and(|entry| entry.0 == key);
        let remove = if keep_governing && !at_key {
            below.saturating_sub(1)
        } else {
            below
        };
        self.entries.drain(..remove);
        self.hint = self.hint.saturating_sub(remove);
        remove
    }
}

#[cfg(test)]
mod tests {
    use super::{Track, Upsert};

    #[test]
    fn upserts_are_idempotent_and_ordered() {
        let mut track: Track<i64, u8> = Track::default();
        let cases = [
            (10, 1, Upsert::Inserted),
            (20, 2, Upsert::Inserted),
            (20, 2, Upsert::Unchanged),
            (20, 3, Upsert::Replaced),
            (15, 9, Upsert::Inserted),
            (10, 1, Upsert::Unchanged),
            (5, 0, Upsert::Inserted),
        ];
        for (key, value, expected) in cases {
            assert_eq!(track.upsert(key, value), expected, "{key} = {value}");
        }
        assert_eq!(track.entries(), &[(5, 0), (10, 1), (15, 9), (20, 3)]);
        assert_eq!(track.last_at_or_before(14), Some(1));
        assert_eq!(track.last_at_or_before(4), None);
    }

    #[test]
    fn upserts_match_a_sorted_map() {
        use std::collections::BTreeMap;
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        let mut track: Track<i64, u8> = Track::default();
        let mut oracle = BTreeMap::new();
        for step in 0..20_000 {
            // Mostly ascending runs (like a carousel), some random keys, some pruning.
            let key = match next() % 4 {
                0 => (next() % 3000) as i64,
                _ => (step / 4 % 3000) as i64,
            };
            let value = (next() % 3) as u8;
            let expected = match oracle.insert(key, value) {
                None => Upsert::Inserted,
                Some(old) if old == value => Upsert::Unchanged,
                Some(_) => Upsert::Replaced,
            };
            assert_eq!(track.upsert(key, value), expected, "step {step}");
            if step % 5000 == 4999 {
                let start = (next() % 1000) as i64;
                track.prune_before(start, false);
                oracle.retain(|&k, _| k >= start);
            }
        }
        let expected: Vec<(i64, u8)> = oracle.into_iter().collect();
        assert_eq!(track.entries(), expected.as_slice());
    }

    #[test]
    fn entries_behind_the_start_matter_only_if_in_force() {
        let mut track: Track<i64, u8> = Track::default();
        track.upsert(50, 5);
        track.upsert(120, 12);
        // Start 100: 50 is in force there; 30 is older (obsolete), 80 newer (replaces 50).
        assert_eq!(track.upsert_from(100, 30, 3), Upsert::Unchanged);
        assert_eq!(track.upsert_from(100, 50, 5), Upsert::Unchanged);
        assert_eq!(track.upsert_from(100, 80, 8), Upsert::Inserted);
        assert_eq!(track.entries(), &[(80, 8), (120, 12)]);
        assert_eq!(track.upsert_from(100, 130, 13), Upsert::Inserted);
    }

    #[test]
    fn pruning_keeps_the_governing_entry() {
        let build = || {
            let mut track: Track<i64, u8> = Track::default();
            for key in [0, 10, 20, 30] {
                track.upsert(key, key as u8);
            }
            track
        };
        let cases = [
            (25, true, 2, vec![20, 30]),
            (25, false, 3, vec![30]),
            (20, true, 2, vec![20, 30]),
            (0, true, 0, vec![0, 10, 20, 30]),
            (99, true, 3, vec![30]),
        ];
        for (key, keep, removed, left) in cases {
            let mut track = build();
            assert_eq!(track.prune_before(key, keep), removed, "{key} {keep}");
            let keys: Vec<i64> = track.entries().iter().map(|entry| entry.0).collect();
            assert_eq!(keys, left, "{key} {keep}");
        }
    }
}

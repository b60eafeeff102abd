//! Where lost frames may have left holes in the data (spec §5.1, §5.8).
//!
//! rtdas's provider sends the new data of each message type in offset order, and its
//! retransmission carousel re-sends, in offset order, everything from the messages in
//! force at the vehicle onwards (see `docs/adasis.md`). So a counter gap of type T between
//! new frames says: frames of type T with offsets from the last new offset before the gap
//! (`lo`) to the first new offset after it (`hi`) may be missing. The horizon ends at the
//! first such hole. Retransmissions repair it: a gap-free run of retransmitted frames of
//! type T that began at a carousel pass start (a retransmitted offset below the one before)
//! has re-sent everything of type T from the pass start (at or behind the messages in
//! force at the vehicle) to its last offset, so a hole shrinks to start there, closes when
//! the run passes its `hi`, and every hole closes when the run reaches the next pass start.
//! A hole also closes when the vehicle has passed it and the entries in force come from
//! after it. (A loss of 4k consecutive frames of one type leaves the counter in step and
//! goes unseen until the carousel re-sends the content.)

use crate::reconstruct::below_bound::BelowBound;

/// Data message types with holes: SEGMENT, STUB, PROFILE SHORT, PROFILE LONG.
pub(crate) const DATA_TYPES: usize = 4;

/// How a data frame relates to the stream.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Carriage {
    /// New data (neither Retr nor Update).
    New,
    /// A retransmission.
    Retransmission,
    /// An update of earlier data.
    Update,
}

/// Offsets of type T that may be missing: `[lo, hi]` (`hi` unknown until the next new
/// frame), m.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Hole {
    pub(crate) lo_m: i64,
    pub(crate) hi_m: Option<i64>,
}

#[derive(Debug, Clone, Default)]
struct TypeLoss {
    last_new_m: Option<i64>,
    last_retransmission_m: Option<i64>,
    /// Whether a gap-free run of retransmissions that began at a pass start is going on.
    in_run: bool,
    holes: Vec<Hole>,
}

/// Holes of every data type.
#[derive(Debug, Clone, Default)]
pub(crate) struct LossTracker {
    types: [TypeLoss; DATA_TYPES],
}

/// What a call changed: holes opened and closed (or shrunk).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub(crate) struct HoleChange {
    pub(crate) opened: u64,
    pub(crate) closed: u64,
    pub(crate) changed: bool,
}

impl LossTracker {
    /// A counter gap of data type `slot`.
    pub(crate) fn gap(&mut self, slot: usize) -> HoleChange {
        let Some(state) = self.types.get_mut(slot) else {
            return HoleChange::default();
        };
        state.in_run = false;
        state.holes.push(Hole {
            lo_m: state.last_new_m.unwrap_or(i64::MIN),
            hi_m: None,
        });
        HoleChange {
            opened: 1,
            closed: 0,
            changed: true,
        }
    }

    /// A frame of data type `slot` at `offset_m`, the vehicle at `vehicle_m`.
    #[inline]
    pub(crate) fn frame(&mut self, slot: usize, offset_m: i64, carriage: Carriage) -> HoleChange {
        let Some(state) = self.types.get_mut(slot) else {
            return HoleChange::default();
        };
        let mut change = HoleChange::default();
        match carriage {
            Carriage::Update => {}
            Carriage::New => {
                if state.last_new_m.is_none_or_below(offset_m) {
                    state.last_new_m = Some(offset_m);
                }
                for hole in state.holes.iter_mut().filter(|hole| hole.hi_m.is_none()) {
                    hole.hi_m = Some(offset_m.max(hole.lo_m));
                }
            }
            Carriage::Retransmission => {
                let wrapped = state
                    .last_retransmission_m
                    .is_some_and(|last_m| offset_m < last_m);
                state.last_retransmission_m = Some(offset_m);
                if wrapped {
                    if state.in_run {
                        change.closed += state.holes.len() as u64;
                        state.holes.clear();
                    }
                    state.in_run = true;
                } else if state.in_run {
                    let before = state.holes.len();
                    state.holes.retain_mut(|hole| {
                        if hole.hi_m.is_some_and(|hi_m| hi_m <= offset_m) {
                            return false;
                        }
                        if hole.lo_m < offset_m {
                            hole.lo_m = offset_m;
                            change.changed = true;
                        }
                        true
                    });
                    change.closed += (before - state.holes.len()) as u64;
                }
            }
        }
        change.changed |= change.closed > 0;
        change
    }

    /// Closes the holes of `slot` that lie wholly behind `start_m`, where `in_force_m` (the
    /// smallest offset of the entries of that type in force at `start_m`) comes from after
    /// them.
    pub(crate) fn passed(
        &mut self,
        slot: usize,
        start_m: i64,
        in_force_m: Option<i64>,
    ) -> HoleChange {
        let Some(state) = self.types.get_mut(slot) else {
            return HoleChange::default();
        };
        let before = state.holes.len();
        state.holes.retain(|hole| match (hole.hi_m, in_force_m) {
            (Some(hi_m), Some(in_force_m)) => !(hi_m < start_m && in_force_m >= hi_m),
            _ => true,
        });
        let closed = (before - state.holes.len()) as u64;
        HoleChange {
            opened: 0,
            closed,
            changed: closed > 0,
        }
    }

    /// The lowest offset any hole may start at, m.
    pub(crate) fn limit_m(&self) -> Option<i64> {
        self.types
            .iter()
            .flat_map(|state| state.holes.iter())
            .map(|hole| hole.lo_m)
            .min()
    }

    /// Forgets everything (a new path tree).
    pub(crate) fn reset(&mut self) {
        *self = LossTracker::default();
    }
}

#[cfg(test)]
mod tests {
    use super::{Carriage, Hole, LossTracker};

    #[test]
    fn a_gap_opens_a_hole_that_new_data_bounds() {
        let mut tracker = LossTracker::default();
        tracker.frame(2, 100, Carriage::New);
        tracker.gap(2);
        assert_eq!(tracker.limit_m(), Some(100));
        tracker.frame(2, 140, Carriage::New);
        assert_eq!(
            tracker.types[2].holes,
            vec![Hole {
                lo_m: 100,
                hi_m: Some(140)
            }]
        );
        // Passed, but what is in force still comes from inside the hole: kept.
        assert!(!tracker.passed(2, 200, Some(120)).changed);
        assert!(tracker.passed(2, 200, Some(150)).changed);
        assert_eq!(tracker.limit_m(), None);
    }

    #[test]
    fn a_gap_free_carousel_pass_closes_holes() {
        let mut tracker = LossTracker::default();
        for offset_m in [0, 50, 100] {
            tracker.frame(2, offset_m, Carriage::New);
        }
        tracker.gap(2);
        tracker.frame(2, 300, Carriage::New);
        // A run that is not known to start at a pass start does not count.
        tracker.frame(2, 60, Carriage::Retransmission);
        tracker.frame(2, 200, Carriage::Retransmission);
        assert_eq!(tracker.limit_m(), Some(100));
        // The wrap starts a run at 0: it shrinks the hole, then closes it.
        tracker.frame(2, 0, Carriage::Retransmission);
        tracker.frame(2, 120, Carriage::Retransmission);
        assert_eq!(tracker.limit_m(), Some(120));
        let change = tracker.frame(2, 300, Carriage::Retransmission);
        assert_eq!(change.closed, 1);
        assert_eq!(tracker.limit_m(), None);
        // A hole whose end is unknown closes at the next pass start.
        tracker.gap(2);
        tracker.frame(2, 320, Carriage::Retransmission);
        assert_eq!(tracker.limit_m(), Some(300));
        tracker.frame(2, 0, Carriage::Retransmission);
        tracker.frame(2, 400, Carriage::Retransmission);
        assert_eq!(tracker.limit_m(), Some(400));
        assert_eq!(tracker.frame(2, 10, Carriage::Retransmission).closed, 1);
        assert_eq!(tracker.limit_m(), None);
    }

    #[test]
    fn a_gap_inside_a_run_ends_it() {
        let mut tracker = LossTracker::default();
        tracker.frame(1, 100, Carriage::New);
        tracker.gap(1);
        tracker.frame(1, 200, Carriage::Retransmission);
        tracker.frame(1, 0, Carriage::Retransmission);
        tracker.gap(1);
        tracker.frame(1, 250, Carriage::Retransmission);
        assert_eq!(tracker.limit_m(), Some(100));
    }
}

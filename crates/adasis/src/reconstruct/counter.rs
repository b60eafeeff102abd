//! The 2-bit cyclic counter of one message type (spec §1, §5.1): in order, duplicate, late
//! (reordered) or a gap of lost frames.

/// What a frame's counter says about it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Arrival {
    /// The first frame of this type.
    First,
    /// The next counter value.
    InOrder,
    /// The same word as the last frame of this type: a repeat.
    Duplicate,
    /// A counter a recent gap had missed: the frame arrived late (reordered).
    Late,
    /// `missing` frames (1..=3) were skipped before this one.
    Gap {
        /// Frames missing.
        missing: u8,
    },
}

/// Counter state of one message type.
#[derive(Debug, Clone, Default)]
pub(crate) struct CounterState {
    last: Option<u8>,
    /// The last word received: a duplicate repeats it.
    last_word: Option<u64>,
    /// Counters a gap skipped, with the time of the gap, s.
    missing: [Option<(u8, f64)>; 3],
}

impl CounterState {
    /// Classifies a frame with counter `counter` and word `word` received at `time_s`.
    pub(crate) fn observe(
        &mut self,
        counter: u8,
        word: u64,
        time_s: f64,
        reorder_window_s: f64,
    ) -> Arrival {
        let counter = counter & 3;
        // The same word again: the same counter, so a repeat (or exactly 3 frames of the
        // same content lost, which changes nothing either).
        if self.last_word == Some(word) {
            return Arrival::Duplicate;
        }
        self.last_word = Some(word);
        let Some(last) = self.last else {
            self.last = Some(counter);
            return Arrival::First;
        };
        let step = counter.wrapping_sub(last) & 3;
        if step == 1 {
            self.last = Some(counter);
            return Arrival::InOrder;
        }
        // A counter a recent gap skipped: late, and the counter does not move back.
        for slot in &mut self.missing {
            if let Some((missed, gap_time_s)) = *slot {
                if missed == counter && time_s - gap_time_s <= reorder_window_s {
                    *slot = None;
                    return Arrival::Late;
                }
            }
        }
        let missing = if step == 0 { 3 } else { step - 1 };
        self.missing = [None; 3];
        for index in 0..missing {
            self.missing[usize::from(index)] = Some(((last + 1 + index) & 3, time_s));
        }
        self.last = Some(counter);
        Arrival::Gap { missing }
    }
}

#[cfg(test)]
mod tests {
    use super::{Arrival, CounterState};

    /// Feeds `(counter, word, time)` and returns the arrivals.
    fn check(frames: &[(u8, u64, f64)]) -> Vec<Arrival> {
        let mut state = CounterState::default();
        frames
            .iter()
            .map(|&(counter, word, time_s)| state.observe(counter, word, time_s, 0.1))
            .collect()
    }

    #[test]
    fn counters_classify_frames() {
        use Arrival::*;
        type Case = (&'static str, Vec<(u8, u64, f64)>, Vec<Arrival>);
        let cases: Vec<Case> = vec![
            (
                "in order with wrap",
                vec![(2, 1, 0.0), (3, 2, 0.0), (0, 3, 0.0), (1, 4, 0.0)],
                vec![First, InOrder, InOrder, InOrder],
            ),
            (
                "one lost",
                vec![(0, 1, 0.0), (2, 3, 0.0), (3, 4, 0.0)],
                vec![First, Gap { missing: 1 }, InOrder],
            ),
            (
                "three lost",
                vec![(1, 1, 0.0), (1, 5, 0.0)],
                vec![First, Gap { missing: 3 }],
            ),
            (
                "duplicate",
                vec![(0, 1, 0.0), (0, 1, 0.0), (1, 2, 0.0), (1, 2, 0.0)],
                vec![First, Duplicate, InOrder, Duplicate],
            ),
            (
                "swapped pair is a gap then a late frame",
                vec![(0, 1, 0.0), (2, 3, 0.01), (1, 2, 0.02), (3, 4, 0.03)],
                vec![First, Gap { missing: 1 }, Late, InOrder],
            ),
            (
                "too late is a gap",
                vec![(0, 1, 0.0), (2, 3, 0.0), (1, 2, 0.5)],
                vec![First, Gap { missing: 1 }, Gap { missing: 2 }],
            ),
            (
                "a stationary vehicle repeats its word four frames later",
                vec![
                    (0, 7, 0.0),
                    (1, 8, 0.0),
                    (2, 9, 0.0),
                    (3, 10, 0.0),
                    (0, 7, 0.0),
                ],
                vec![First, InOrder, InOrder, InOrder, InOrder],
            ),
        ];
        for (name, frames, expected) in cases {
            assert_eq!(check(&frames), expected, "{name}");
        }
    }
}

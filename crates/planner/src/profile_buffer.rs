//! The backward pass's output buffer: profile points written last first, from the end of
//! the buffer towards its start, and read in offset order as one slice.
//!
//! Writing from the back saves reversing the profile after the pass (on the benchmark's
//! 1,000 km horizon, reading and writing its 24 MB once more: 10 instructions per segment
//! of 137 with neutral coasting, measured with callgrind). The
//! buffer is filled with placeholder points once, when it grows; a pass that reuses it
//! writes each point once.

use crate::mode::ProfileMode;
use crate::profile::ProfilePoint;

/// What the unwritten part of the buffer holds (never read).
const PLACEHOLDER: ProfilePoint = ProfilePoint {
    offset_m: 0.0,
    speed_mps: 0.0,
    mode: ProfileMode::Cruise,
};

/// Profile points in offset order, written last first (see the module's documentation).
#[derive(Debug, Clone, Default)]
pub struct ProfileBuffer {
    /// Placeholders in `..start`, the points in `start..`.
    buffer: Vec<ProfilePoint>,
    /// Index of the first point (the last written).
    start: usize,
}

impl PartialEq for ProfileBuffer {
    /// Two buffers are equal when they hold the same points (whatever their capacity).
    fn eq(&self, other: &Self) -> bool {
        self.as_slice() == other.as_slice()
    }
}

impl ProfileBuffer {
    /// The points, in offset order.
    pub fn as_slice(&self) -> &[ProfilePoint] {
        &self.buffer[self.start..]
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.buffer.len() - self.start
    }

    /// Whether there is no point.
    pub fn is_empty(&self) -> bool {
        self.start == self.buffer.len()
    }

    /// The points as a vector in offset order (moving them to the front of the buffer).
    pub fn into_vec(mut self) -> Vec<ProfilePoint> {
        self.buffer.drain(..self.start);
        self.buffer
    }

    /// Empties the buffer and makes room for at least `capacity` points without growing.
    pub(crate) fn reset(&mut self, capacity: usize) {
        if self.buffer.len() < capacity {
            self.buffer.resize(capacity, PLACEHOLDER);
        }
        self.start = self.buffer.len();
    }

    /// The point written last (the first in offset order).
    #[inline(always)]
    pub(crate) fn latest(&self) -> Option<&ProfilePoint> {
        self.buffer.get(self.start)
    }

    /// Writes `point` before the others.
    #[inline(always)]
    pub(crate) fn push_front(&mut self, point: ProfilePoint) {
        if self.start == 0 {
            self.grow();
        }
        self.start -= 1;
        self.buffer[self.start] = point;
    }

    /// The `count` free slots just before the points: a run that writes up to `count`
    /// points fills them from the back and then [`Self::commit_front`]s them.
    #[inline(always)]
    pub(crate) fn free_front(&mut self, count: usize) -> &mut [ProfilePoint] {
        while self.start < count {
            self.grow();
        }
        &mut self.buffer[self.start - count..self.start]
    }

    /// Takes the last `count` free slots (written through [`Self::free_front`]) as points.
    #[inline(always)]
    pub(crate) fn commit_front(&mut self, count: usize) {
        self.start -= count;
    }

    /// Removes the last point in offset order (the first written), if any.
    pub(crate) fn pop_back(&mut self) {
        if !self.is_empty() {
            self.buffer.pop();
        }
    }

    /// Room for a thirty-second more points (not the usual doubling: the profile is the
    /// pass's whole working memory), the points moved to the new end.
    #[cold]
    #[inline(never)]
    fn grow(&mut self) {
        let old_len = self.buffer.len();
        let extra = old_len / 32 + 64;
        self.buffer.reserve_exact(extra);
        self.buffer.resize(old_len + extra, PLACEHOLDER);
        self.buffer
            .copy_within(self.start..old_len, self.start + extra);
        self.start += extra;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(offset_m: f64) -> ProfilePoint {
        ProfilePoint {
            offset_m,
            speed_mps: 2.0 * offset_m,
            mode: ProfileMode::Coast,
        }
    }

    /// Points pushed last first, through several growths from empty and from a reserved
    /// size, read back in order; equal buffers compare equal whatever their capacity.
    #[test]
    fn points_pushed_last_first_read_in_order() {
        for capacity in [0, 1, 10, 1000] {
            let mut buffer = ProfileBuffer::default();
            buffer.reset(capacity);
            assert!(buffer.is_empty());
            for index in (0..500).rev() {
                buffer.push_front(point(index as f64));
                assert_eq!(buffer.latest(), Some(&point(index as f64)));
            }
            let expected: Vec<ProfilePoint> = (0..500).map(|index| point(index as f64)).collect();
            assert_eq!(buffer.as_slice(), expected.as_slice());
            assert_eq!(buffer.len(), 500);
            buffer.pop_back();
            assert_eq!(buffer.as_slice(), &expected[..499]);
            let copy = buffer.clone().into_vec();
            assert_eq!(copy.as_slice(), &expected[..499]);
            // Reused: empty again, then the same points.
            buffer.reset(capacity);
            assert!(buffer.is_empty());
            assert_eq!(buffer.latest(), None);
            for index in (0..499).rev() {
                buffer.push_front(point(index as f64));
            }
            let mut fresh = ProfileBuffer::default();
            for index in (0..499).rev() {
                fresh.push_front(point(index as f64));
            }
            assert_eq!(buffer, fresh);
        }
    }
}

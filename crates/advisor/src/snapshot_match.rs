//! How a new snapshot continues the profile's: where its start lies among the old
//! boundaries, and up to where its road, envelope and critical points are the old ones.

use rtdas_horizon::Segment;

use crate::path_profile::{PathCritical, PathProfile};

/// Two critical points, features or path starts closer than this are the same, m.
const SAME_OFFSET_M: f64 = 1e-6;

impl PathProfile {
    /// The first new segment from which the road may differ from the old one: segments
    /// and features (in path offsets, `next_features`) the same before it.
    pub(crate) fn same_until(&self, old_index: usize, segments: &[Segment]) -> usize {
        let overlap = (self.segments.len() - old_index).min(segments.len());
        let mut until = (0..overlap)
            .find(|&k| segments[k] != self.segments[old_index + k])
            .unwrap_or(overlap);
        let boundaries_m = &self.next_boundaries_m;
        let (start_m, limit_m) = (boundaries_m[0], boundaries_m[until]);
        let old = &self.features;
        let first_old = old.partition_point(|feature| feature.0 < start_m - SAME_OFFSET_M);
        let new = self
            .next_features
            .iter()
            .take_while(|feature| feature.0 < limit_m);
        let mut old = old[first_old..]
            .iter()
            .take_while(|feature| feature.0 < limit_m);
        for a in new {
            match old.next() {
                Some(b) if (a.0 - b.0).abs() <= SAME_OFFSET_M && a.1 == b.1 => {}
                Some(b) => {
                    until = until.min(segment_at(boundaries_m, a.0.min(b.0)));
                    return until;
                }
                None => return until.min(segment_at(boundaries_m, a.0)),
            }
        }
        if let Some(b) = old.next() {
            until = until.min(segment_at(boundaries_m, b.0));
        }
        until
    }

    /// Index of the old boundary at `path_offset_m`, if there is one.
    pub(crate) fn old_boundary_index(&self, path_offset_m: f64) -> Option<usize> {
        let index = self
            .boundaries_m
            .partition_point(|&boundary| boundary < path_offset_m - SAME_OFFSET_M);
        // The old end is no use as a start (nothing would be kept).
        (index + 1 < self.boundaries_m.len()
            && (self.boundaries_m[index] - path_offset_m).abs() <= SAME_OFFSET_M)
            .then_some(index)
    }

    /// Where the new road matches the old: `(head, far)` such that new segments
    /// `head..far` are old segments `old_index + head..` with the same envelope, and the
    /// critical points in `[B_head, B_far)` are the same (at the start itself they do not
    /// count: the planner finds no envelope drop at a horizon's start, and they change
    /// nothing after it). A changed head (`head > 0`: segments before `head - 1` differ)
    /// is where forgetting road at the start cut a bend run and so changed its envelope.
    pub(crate) fn divergence(
        &self,
        old_index: usize,
        segments: &[Segment],
        cruise_speed_mps: &[f64],
    ) -> (usize, usize) {
        let overlap = (self.segments.len() - old_index).min(segments.len());
        let same = |k: usize| {
            segments[k] == self.segments[old_index + k]
                && cruise_speed_mps[k] == self.cruise_speed_mps[old_index + k]
        };
        let first_same = (0..overlap).find(|&k| same(k)).unwrap_or(overlap);
        let mut far = (first_same..overlap).find(|&k| !same(k)).unwrap_or(overlap);
        // A changed head is re-passed with one matching segment more: the profile points at
        // its end boundary then depend on matching road only (the step up from the segment
        // before a boundary is that segment's).
        let head = if first_same == 0 { 0 } else { first_same + 1 };
        if far < head {
            return (head, far);
        }
        let boundaries_m = &self.next_boundaries_m;
        let from_m = boundaries_m[head];
        let limit_m = boundaries_m[far];
        let new = &self.next_critical;
        let old = &self.critical;
        let skip = |list: &[PathCritical]| {
            if head == 0 {
                list.partition_point(|point| point.path_offset_m <= from_m + SAME_OFFSET_M)
            } else {
                list.partition_point(|point| point.path_offset_m < from_m - SAME_OFFSET_M)
            }
        };
        let (mut next_new, mut next_old) = (skip(new), skip(old));
        loop {
            let a = new
                .get(next_new)
                .filter(|point| point.path_offset_m < limit_m);
            let b = old
                .get(next_old)
                .filter(|point| point.path_offset_m < limit_m);
            let differ_m = match (a, b) {
                (None, None) => break,
                (Some(a), Some(b))
                    if (a.path_offset_m - b.path_offset_m).abs() <= SAME_OFFSET_M
                        && a.speed_mps == b.speed_mps
                        && a.kind == b.kind =>
                {
                    next_new += 1;
                    next_old += 1;
                    continue;
                }
                (Some(a), Some(b)) => a.path_offset_m.min(b.path_offset_m),
                (Some(a), None) => a.path_offset_m,
                (None, Some(b)) => b.path_offset_m,
            };
            far = far.min(segment_at(boundaries_m, differ_m).max(head));
            break;
        }
        (head, far)
    }
}

/// Index of the segment containing path offset `offset_m` (clamped to the boundaries).
pub(crate) fn segment_at(boundaries_m: &[f64], offset_m: f64) -> usize {
    boundaries_m
        .partition_point(|&boundary| boundary <= offset_m)
        .saturating_sub(1)
        .min(boundaries_m.len().saturating_sub(2))
}

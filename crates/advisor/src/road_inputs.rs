//! The planner's inputs for a snapshot, the envelope and the critical points, computed
//! only where the road may have changed.
//!
//! The envelope of a segment depends on its bend run only, and a segment whose own speed
//! is its legal speed ([`Limiter::Legal`]) belongs to no run: such segments cut the road
//! into independent parts. When a snapshot keeps the old road from segment `L` to segment
//! `T` (both legal, the same segments and features), the envelope between them is the old
//! one; only the head `..=L` (where forgetting road at the start may have cut a run) and
//! the tail `T..` (where the new road is) are built, on sub-horizons. The critical points
//! between `L + 1` and `T` are the old ones too: an envelope drop at a boundary depends on
//! the two segments beside it, a feature on the segment it lies on.

use rtdas_horizon::{Horizon, PointFeature, Segment};
use rtdas_planner::critical_points::{find_critical_points, CriticalPoint};
use rtdas_planner::envelope::{legal_speed_mps, limiter, Limiter, SpeedEnvelope};
use rtdas_planner::style::DriverStyle;

use crate::path_profile::PathCritical;

/// What the previous snapshot gives for the new one.
pub(crate) struct OldRoad<'a> {
    /// Old segments from the one the new snapshot starts with.
    pub segments: &'a [Segment],
    /// Their envelope, m/s.
    pub cruise_speed_mps: &'a [f64],
    /// Old critical points, path offsets.
    pub critical: &'a [PathCritical],
    /// New segments `..same_until` are the old ones, with the same features.
    pub same_until: usize,
}

/// The envelope and critical points of a snapshot.
pub(crate) struct RoadInputs {
    /// One speed per segment, m/s.
    pub cruise_speed_mps: Vec<f64>,
    /// Critical points, horizon offsets, sorted.
    pub critical_points: Vec<CriticalPoint>,
    /// Segments whose envelope was built (all of them without an old road).
    pub built_segments: usize,
}

/// The envelope and critical points of `horizon` (whose boundaries in path offsets are
/// `path_boundaries_m`), reusing `old` where it can.
pub(crate) fn road_inputs(
    horizon: &Horizon,
    path_boundaries_m: &[f64],
    style: &DriverStyle,
    old: Option<OldRoad<'_>>,
) -> RoadInputs {
    let full = || {
        let envelope = SpeedEnvelope::build(horizon, style);
        let critical_points = find_critical_points(horizon, style, &envelope);
        RoadInputs {
            built_segments: envelope.cruise_speed_mps.len(),
            cruise_speed_mps: envelope.cruise_speed_mps,
            critical_points,
        }
    };
    let Some(old) = old else { return full() };
    let count = horizon.segments().len();
    let legal = |k: usize| {
        let segment = &old.segments[k];
        limiter(
            segment,
            legal_speed_mps(segment, style),
            old.cruise_speed_mps[k],
        ) == Limiter::Legal
    };
    let same_until = old.same_until.min(old.segments.len()).min(count);
    let Some(head_end) = (0..same_until).find(|&k| legal(k)) else {
        return full();
    };
    let Some(tail_start) = (head_end + 1..same_until).rev().find(|&k| legal(k)) else {
        return full();
    };
    // Envelope: head built, middle kept, tail built.
    let mut cruise_speed_mps = Vec::with_capacity(count);
    let Some(head) = sub_horizon(horizon, 0, head_end + 2) else {
        return full();
    };
    let head_envelope = SpeedEnvelope::build(&head, style);
    cruise_speed_mps.extend_from_slice(&head_envelope.cruise_speed_mps[..=head_end]);
    cruise_speed_mps.extend_from_slice(&old.cruise_speed_mps[head_end + 1..tail_start]);
    let Some(tail) = sub_horizon(horizon, tail_start - 1, count) else {
        return full();
    };
    let tail_envelope = SpeedEnvelope::build(&tail, style);
    cruise_speed_mps.extend_from_slice(&tail_envelope.cruise_speed_mps[1..]);
    // Critical points: head and tail found on their sub-horizons with the true envelope.
    let boundaries_m = horizon.boundaries_m();
    let mut critical_points = Vec::with_capacity(old.critical.len() + 16);
    let head_envelope = SpeedEnvelope {
        cruise_speed_mps: cruise_speed_mps[..head_end + 2].to_vec(),
    };
    let head_limit_m = boundaries_m[head_end + 1];
    critical_points.extend(
        find_critical_points(&head, style, &head_envelope)
            .into_iter()
            .filter(|point| point.offset_m < head_limit_m),
    );
    let middle_from_m = path_boundaries_m[head_end + 1];
    let middle_to_m = path_boundaries_m[tail_start];
    let first = old
        .critical
        .partition_point(|point| point.path_offset_m < middle_from_m);
    for point in &old.critical[first..] {
        if point.path_offset_m >= middle_to_m {
            break;
        }
        let index = segment_at(path_boundaries_m, point.path_offset_m);
        critical_points.push(CriticalPoint {
            offset_m: (boundaries_m[index] + (point.path_offset_m - path_boundaries_m[index]))
                .min(boundaries_m[index + 1]),
            speed_mps: point.speed_mps,
            kind: point.kind,
            reason: String::new(),
        });
    }
    let tail_envelope = SpeedEnvelope {
        cruise_speed_mps: cruise_speed_mps[tail_start - 1..].to_vec(),
    };
    let tail_boundaries_m = tail.boundaries_m();
    let tail_from_m = tail_boundaries_m[1];
    let length_m = horizon.length_m();
    for point in find_critical_points(&tail, style, &tail_envelope) {
        if point.offset_m < tail_from_m {
            continue;
        }
        let index = tail.segment_index_at(point.offset_m);
        let offset_m = if point.offset_m >= tail.length_m() {
            length_m
        } else {
            (boundaries_m[tail_start - 1 + index] + (point.offset_m - tail_boundaries_m[index]))
                .min(boundaries_m[tail_start + index])
        };
        critical_points.push(CriticalPoint { offset_m, ..point });
    }
    RoadInputs {
        cruise_speed_mps,
        critical_points,
        built_segments: (head_end + 2) + (count - tail_start + 1),
    }
}

/// Segments `start..end` of `horizon` with their features, as a horizon of its own
/// (offsets from its start; boundaries and features at them map exactly).
fn sub_horizon(horizon: &Horizon, start: usize, end: usize) -> Option<Horizon> {
    let end = end.min(horizon.segments().len());
    let segments = horizon.segments()[start..end].to_vec();
    let boundaries_m = horizon.boundaries_m();
    let whole = end == horizon.segments().len();
    let (from_m, to_m) = (boundaries_m[start], boundaries_m[end]);
    let mut sub_boundaries_m = Vec::with_capacity(segments.len() + 1);
    sub_boundaries_m.push(0.0);
    for segment in &segments {
        let last = sub_boundaries_m[sub_boundaries_m.len() - 1];
        sub_boundaries_m.push(last + segment.length_m);
    }
    let sub_length_m = sub_boundaries_m[segments.len()];
    let points: Vec<PointFeature> = horizon
        .points()
        .iter()
        .filter(|point| point.offset_m >= from_m && (point.offset_m < to_m || whole))
        .map(|point| {
            let index = horizon.segment_index_at(point.offset_m);
            let offset_m = if point.offset_m >= horizon.length_m() {
                sub_length_m
            } else {
                (sub_boundaries_m[index - start] + (point.offset_m - boundaries_m[index]))
                    .min(sub_boundaries_m[index - start + 1])
            };
            PointFeature {
                offset_m,
                kind: point.kind,
            }
        })
        .collect();
    Horizon::new(segments, points).ok()
}

/// Index of the segment containing path offset `offset_m`.
fn segment_at(boundaries_m: &[f64], offset_m: f64) -> usize {
    boundaries_m
        .partition_point(|&boundary| boundary <= offset_m)
        .saturating_sub(1)
        .min(boundaries_m.len().saturating_sub(2))
}

//! The planner's backward pass over the tail of a horizon (its segments from one index to
//! the end), with the result placed in path offsets.
//!
//! The backward pass is a function of the road downstream only: the profile it computes
//! over the tail from segment `start` on equals the full horizon's there, as long as the
//! tail gets the full horizon's envelope and critical points (computed once on the whole
//! horizon, then sliced here). Offsets are mapped segment-wise, so a point at a segment
//! boundary lands exactly on the path boundary the advisor keeps.

use rtdas_horizon::Horizon;
use rtdas_planner::critical_points::{CriticalKind, CriticalPoint};
use rtdas_planner::profile::{backward_pass_into, BackwardPass};
use rtdas_planner::Planner;

use crate::path_profile::PathPoint;

/// Buffers reused between tail passes.
#[derive(Debug, Default)]
pub(crate) struct TailScratch {
    pass: BackwardPass,
    critical: Vec<CriticalPoint>,
}

/// What one tail pass needs of the full horizon.
pub(crate) struct FullHorizon<'a> {
    /// The whole horizon.
    pub horizon: &'a Horizon,
    /// Its segment boundaries in path offsets, m (`segments + 1` values).
    pub path_boundaries_m: &'a [f64],
    /// Its envelope, one speed per segment, m/s.
    pub cruise_speed_mps: &'a [f64],
    /// Its critical points, horizon offsets.
    pub critical_points: &'a [CriticalPoint],
}

/// Runs the backward pass over segments `start..` of `full` into `out` (path offsets).
/// With `stop_at_end`, the tail ends at a stop (0 m/s): the lowest profile any unknown road
/// after the end could produce.
pub(crate) fn run_tail(
    full: &FullHorizon<'_>,
    start: usize,
    stop_at_end: bool,
    planner: &Planner,
    scratch: &mut TailScratch,
    out: &mut Vec<PathPoint>,
) {
    let end = full.horizon.segments().len();
    let end_speed_mps = stop_at_end.then_some(0.0);
    run_range(full, start..end, end_speed_mps, planner, scratch, out);
}

/// Runs the backward pass over segments `range` of `full` into `out` (path offsets). With
/// `end_speed_mps`, the pass enters the range's last segment with that speed at the most
/// (a critical point at the range's end): for a range that stops before the horizon's
/// end, the speed with which the whole pass enters it makes the range's profile the
/// whole pass's. Critical points at the range's end belong to the segment after it.
pub(crate) fn run_range(
    full: &FullHorizon<'_>,
    range: std::ops::Range<usize>,
    end_speed_mps: Option<f64>,
    planner: &Planner,
    scratch: &mut TailScratch,
    out: &mut Vec<PathPoint>,
) {
    let (start, end) = (range.start, range.end);
    let whole = end == full.horizon.segments().len();
    let owned;
    let tail: &Horizon = if start == 0 && whole {
        full.horizon
    } else {
        match Horizon::new(full.horizon.segments()[start..end].to_vec(), Vec::new()) {
            Ok(horizon) => {
                owned = horizon;
                &owned
            }
            // Cannot happen (the segments were validated with the full horizon); a pass
            // over the whole horizon is the safe fallback.
            Err(_) => {
                let count = full.horizon.segments().len();
                return run_range(full, 0..count, end_speed_mps, planner, scratch, out);
            }
        }
    };
    let full_boundaries_m = full.horizon.boundaries_m();
    let tail_boundaries_m = tail.boundaries_m();
    let full_length_m = full.horizon.length_m();
    let tail_length_m = tail.length_m();
    let first = full
        .critical_points
        .partition_point(|point| point.offset_m < full_boundaries_m[start]);
    let last = if whole {
        full.critical_points.len()
    } else {
        full.critical_points
            .partition_point(|point| point.offset_m < full_boundaries_m[end])
    };
    scratch.critical.clear();
    for point in &full.critical_points[first..last] {
        let index = full.horizon.segment_index_at(point.offset_m);
        let offset_m = if point.offset_m >= full_length_m {
            tail_length_m
        } else {
            (tail_boundaries_m[index - start] + (point.offset_m - full_boundaries_m[index]))
                .min(tail_boundaries_m[index - start + 1])
        };
        scratch.critical.push(CriticalPoint {
            offset_m,
            speed_mps: point.speed_mps,
            kind: point.kind,
            reason: String::new(),
        });
    }
    if let Some(end_speed_mps) = end_speed_mps {
        match scratch.critical.last_mut() {
            Some(last) if last.offset_m >= tail_length_m => {
                last.speed_mps = last.speed_mps.min(end_speed_mps)
            }
            _ => scratch.critical.push(CriticalPoint {
                offset_m: tail_length_m,
                speed_mps: end_speed_mps,
                kind: CriticalKind::EndOfRoute,
                reason: String::new(),
            }),
        }
    }
    backward_pass_into(
        &mut scratch.pass,
        tail,
        &full.cruise_speed_mps[start..end],
        &scratch.critical,
        planner.retardation(),
        planner.thresholds(),
    );
    out.clear();
    let last_segment = tail.segments().len() - 1;
    let path_end_m = full.path_boundaries_m[end];
    let mut segment = 0;
    for point in scratch.pass.points.as_slice() {
        while segment < last_segment && tail_boundaries_m[segment + 1] <= point.offset_m {
            segment += 1;
        }
        let path_offset_m = if point.offset_m >= tail_length_m {
            path_end_m
        } else if point.offset_m == tail_boundaries_m[segment] {
            full.path_boundaries_m[start + segment]
        } else {
            (full.path_boundaries_m[start + segment]
                + (point.offset_m - tail_boundaries_m[segment]))
                .min(full.path_boundaries_m[start + segment + 1])
        };
        out.push(PathPoint {
            path_offset_m,
            speed_mps: point.speed_mps,
            mode: point.mode,
        });
    }
}

/// The speed with which the profile `points` enters the segment upstream of the path
/// boundary `boundary_m` (the first, lowest point there): everything upstream of the
/// boundary depends on the road downstream only through it. `None` if no point is there.
pub(crate) fn entry_speed_at(points: &[PathPoint], boundary_m: f64) -> Option<f64> {
    let index = points.partition_point(|point| point.path_offset_m < boundary_m);
    points
        .get(index)
        .filter(|point| point.path_offset_m == boundary_m)
        .map(|point| point.speed_mps)
}

//! The deceleration profile of the known road, in path offsets, kept up to date as the
//! horizon grows at its far end and forgets road at its start.
//!
//! # Incremental replanning
//!
//! The planner's backward pass is a function of the road downstream: the profile upstream
//! of a segment boundary depends on everything after it only through the speed with which
//! the pass enters the segment before it (the first, lowest profile point at the
//! boundary, [`crate::tail_pass::entry_speed_at`]). So when a new snapshot keeps the old
//! road up to some boundary `d` (same segments, envelope and critical points; the
//! *divergence*), the advisor runs the pass only over a tail from a segment `s < d` to the
//! new end, finds the last boundary `b` in `(s, d]` where the tail's entry speed equals the
//! old profile's (the new pass has merged into the old profile: it no longer lowers it),
//! and keeps the old points before `b`. If no boundary matches it doubles the tail
//! (1 km, 2 km, ...) down to a full pass. The result equals `Planner::plan` on the new
//! horizon (the property test checks 1e-9 km/h); the envelope and the critical points
//! are kept too between two segments of legal speed that bound the changes
//! ([`crate::road_inputs`]), and built on the head and the tail only.
//!
//! # Certainty
//!
//! The horizon's end is where knowledge ends, not a stop: the profile there assumes the
//! road goes on at cruise. Whatever follows, the truth lies between that and a stop at the
//! end, so the advisor also runs the pass with a stop at the end (on a tail, doubled as
//! above) and finds the last boundary where both agree: up to [`PathProfile::certain_end_m`]
//! no unknown road can change the profile; advice that needs the profile beyond it is
//! `horizon_incomplete`. With an end-of-route point at the end, the whole profile is certain.

use rtdas_horizon::{PathHorizon, PointKind, Segment};
use rtdas_planner::critical_points::CriticalKind;
use rtdas_planner::envelope::SpeedEnvelope;
use rtdas_planner::{Planner, ProfileMode};

use crate::road_inputs::{road_inputs, OldRoad};
use crate::snapshot_match::segment_at;
use crate::tail_pass::{entry_speed_at, run_range, run_tail, FullHorizon, TailScratch};

/// Length of the first tail tried before the divergence (and before the end for the
/// certainty pass), m; doubled until the passes merge.
const INITIAL_TAIL_M: f64 = 1000.0;

/// A profile point in path offsets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPoint {
    /// Offset along the path, m.
    pub path_offset_m: f64,
    /// Profile speed, m/s.
    pub speed_mps: f64,
    /// Mode of the stretch that starts here.
    pub mode: ProfileMode,
}

/// A critical point in path offsets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathCritical {
    /// Offset along the path, m.
    pub path_offset_m: f64,
    /// Critical speed, m/s.
    pub speed_mps: f64,
    /// What it is.
    pub kind: CriticalKind,
}

/// What the last replan did.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ReplanReport {
    /// The old profile was kept before [`ReplanReport::splice_path_offset_m`].
    pub incremental: bool,
    /// Where the new pass merged into the old profile, m along the path (the start for a
    /// full replan).
    pub splice_path_offset_m: f64,
    /// Where the snapshot first differs from the previous one, m along the path (`None`
    /// when it does not continue it: another path, or a start that is no old boundary).
    pub divergence_path_offset_m: Option<f64>,
    /// Segments the main backward pass went over (the tail, or all for a full replan).
    pub tail_segments: usize,
    /// Segments re-passed at the start because forgetting road there changed their
    /// envelope (0 when nothing changed there).
    pub head_segments: usize,
    /// Segments whose envelope and critical points were computed (the rest kept).
    pub envelope_segments: usize,
    /// Segments the certainty pass went over.
    pub certainty_segments: usize,
}

/// The profile of the current snapshot, with what advice lookups need.
#[derive(Debug, Default)]
pub struct PathProfile {
    pub(crate) valid: bool,
    pub(crate) path_id: u64,
    pub(crate) revision: u64,
    pub(crate) segments: Vec<Segment>,
    /// Segment boundaries, m along the path (`segments + 1`).
    pub(crate) boundaries_m: Vec<f64>,
    pub(crate) cruise_speed_mps: Vec<f64>,
    pub(crate) critical: Vec<PathCritical>,
    /// Point features, path offsets.
    pub(crate) features: Vec<(f64, PointKind)>,
    pub(crate) next_features: Vec<(f64, PointKind)>,
    pub(crate) points: Vec<PathPoint>,
    /// Per point: index of the point where the descent through it ends (its target).
    pub(crate) stretch_end: Vec<u32>,
    /// Per point: time to drive the profile from the first point, s.
    pub(crate) time_prefix_s: Vec<f64>,
    /// Per point: brake length from the first point, m.
    pub(crate) brake_prefix_m: Vec<f64>,
    pub(crate) certain_end_m: f64,
    report: ReplanReport,
    scratch: TailScratch,
    tail: Vec<PathPoint>,
    head: Vec<PathPoint>,
    spliced: Vec<PathPoint>,
    pub(crate) next_boundaries_m: Vec<f64>,
    pub(crate) next_critical: Vec<PathCritical>,
}

impl PathProfile {
    /// Whether a snapshot has been planned.
    pub fn is_valid(&self) -> bool {
        self.valid
    }

    /// The snapshot's path.
    pub fn path_id(&self) -> u64 {
        self.path_id
    }

    /// The snapshot's revision.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The profile, in path-offset order (two points may share an offset where the profile
    /// steps up, like the planner's).
    pub fn points(&self) -> &[PathPoint] {
        &self.points
    }

    /// The critical points, in path-offset order.
    pub fn critical_points(&self) -> &[PathCritical] {
        &self.critical
    }

    /// Start of the known road, m along the path.
    pub fn start_m(&self) -> f64 {
        self.boundaries_m.first().copied().unwrap_or(0.0)
    }

    /// End of the known road, m along the path.
    pub fn end_m(&self) -> f64 {
        self.boundaries_m.last().copied().unwrap_or(0.0)
    }

    /// Up to here no road after the horizon's end can change the profile, m along the path.
    pub fn certain_end_m(&self) -> f64 {
        self.certain_end_m
    }

    /// What the last replan did.
    pub fn last_replan(&self) -> ReplanReport {
        self.report
    }

    /// Forgets the profile (the next update is a full replan).
    pub fn invalidate(&mut self) {
        self.valid = false;
    }

    /// Plans `path`, incrementally when it continues the current snapshot.
    pub fn update(&mut self, path: &PathHorizon, planner: &Planner) -> ReplanReport {
        let horizon = &path.horizon;
        let segments = horizon.segments();
        let count = segments.len();
        let matched = if self.valid && self.path_id == path.path_id {
            self.old_boundary_index(path.start_offset_m)
        } else {
            None
        };
        let start_m = matched.map_or(path.start_offset_m, |index| self.boundaries_m[index]);
        let boundaries_m = &mut self.next_boundaries_m;
        boundaries_m.clear();
        boundaries_m.push(start_m);
        let mut offset_m = start_m;
        for segment in segments {
            offset_m += segment.length_m;
            boundaries_m.push(offset_m);
        }
        let horizon_boundaries_m = horizon.boundaries_m();
        let to_path = |offset_m: f64| {
            let index = horizon.segment_index_at(offset_m);
            if offset_m >= horizon.length_m() {
                boundaries_m[count]
            } else {
                (boundaries_m[index] + (offset_m - horizon_boundaries_m[index]))
                    .min(boundaries_m[index + 1])
            }
        };
        self.next_features.clear();
        self.next_features.extend(
            horizon
                .points()
                .iter()
                .map(|point| (to_path(point.offset_m), point.kind)),
        );
        let old = matched.map(|old_index| OldRoad {
            segments: &self.segments[old_index..],
            cruise_speed_mps: &self.cruise_speed_mps[old_index..],
            critical: &self.critical,
            same_until: self.same_until(old_index, segments),
        });
        let inputs = road_inputs(horizon, &self.next_boundaries_m, planner.style(), old);
        let envelope = SpeedEnvelope {
            cruise_speed_mps: inputs.cruise_speed_mps,
        };
        let critical_points = inputs.critical_points;
        let envelope_segments = inputs.built_segments;
        let count = segments.len();
        let boundaries_m = &self.next_boundaries_m;
        let horizon_boundaries_m = horizon.boundaries_m();
        self.next_critical.clear();
        self.next_critical
            .extend(critical_points.iter().map(|point| {
                let index = horizon.segment_index_at(point.offset_m);
                let path_offset_m = if point.offset_m >= horizon.length_m() {
                    boundaries_m[count]
                } else {
                    (boundaries_m[index] + (point.offset_m - horizon_boundaries_m[index]))
                        .min(boundaries_m[index + 1])
                };
                PathCritical {
                    path_offset_m,
                    speed_mps: point.speed_mps,
                    kind: point.kind,
                }
            }));
        let divergence = matched
            .map(|old_index| self.divergence(old_index, segments, &envelope.cruise_speed_mps));
        let full = FullHorizon {
            horizon,
            path_boundaries_m: &self.next_boundaries_m,
            cruise_speed_mps: &envelope.cruise_speed_mps,
            critical_points: &critical_points,
        };
        let boundaries_m = &self.next_boundaries_m;
        let mut report = ReplanReport {
            splice_path_offset_m: start_m,
            divergence_path_offset_m: divergence.map(|(_, far)| boundaries_m[far]),
            envelope_segments,
            ..ReplanReport::default()
        };
        self.spliced.clear();
        let mut spliced_done = false;
        if let Some((head, far)) = divergence.filter(|&(head, far)| far >= head.max(1)) {
            let lowest = head.max(1);
            let mut back_m = INITIAL_TAIL_M;
            loop {
                let start = segment_at(boundaries_m, boundaries_m[far] - back_m).min(far - 1);
                run_tail(
                    &full,
                    start,
                    false,
                    planner,
                    &mut self.scratch,
                    &mut self.tail,
                );
                report.tail_segments = count - start;
                let merge = ((start + 1).max(lowest)..=far).rev().find(|&boundary| {
                    let tail_entry = entry_speed_at(&self.tail, boundaries_m[boundary]);
                    tail_entry.is_some()
                        && tail_entry == entry_speed_at(&self.points, boundaries_m[boundary])
                });
                if let Some(boundary) = merge {
                    let merge_m = boundaries_m[boundary];
                    let head_m = boundaries_m[head];
                    // The changed head: its pass enters the kept road as the whole pass does.
                    let head_entry = if boundary > head {
                        entry_speed_at(&self.points, head_m)
                    } else {
                        entry_speed_at(&self.tail, head_m)
                    };
                    if head > 0 {
                        let Some(entry_mps) = head_entry else { break };
                        let range = 0..head;
                        run_range(
                            &full,
                            range,
                            Some(entry_mps),
                            planner,
                            &mut self.scratch,
                            &mut self.head,
                        );
                        report.head_segments = head;
                        self.spliced.extend(
                            self.head
                                .iter()
                                .filter(|point| point.path_offset_m < head_m),
                        );
                    }
                    self.spliced.extend(self.points.iter().filter(|point| {
                        point.path_offset_m >= head_m && point.path_offset_m < merge_m
                    }));
                    self.spliced.extend(
                        self.tail
                            .iter()
                            .filter(|point| point.path_offset_m >= merge_m),
                    );
                    report.incremental = true;
                    report.splice_path_offset_m = merge_m;
                    spliced_done = true;
                    break;
                }
                // Below `lowest` the tail's entry speeds are exact already: no merge.
                if start < lowest {
                    break;
                }
                back_m *= 2.0;
            }
        }
        if !spliced_done {
            run_tail(
                &full,
                0,
                false,
                planner,
                &mut self.scratch,
                &mut self.spliced,
            );
            report.tail_segments = count;
        }
        // Certainty: the pass with a stop at the end, until it agrees with the profile.
        let mut back_m = INITIAL_TAIL_M;
        let certain_end_m = loop {
            let start = segment_at(boundaries_m, boundaries_m[count] - back_m).min(count - 1);
            run_tail(
                &full,
                start,
                true,
                planner,
                &mut self.scratch,
                &mut self.tail,
            );
            report.certainty_segments += count - start;
            let first = if start == 0 { 0 } else { start + 1 };
            let agree = (first..=count).rev().find(|&boundary| {
                let pessimistic = entry_speed_at(&self.tail, boundaries_m[boundary]);
                pessimistic.is_some()
                    && pessimistic == entry_speed_at(&self.spliced, boundaries_m[boundary])
            });
            if let Some(boundary) = agree {
                break boundaries_m[boundary];
            }
            if start == 0 {
                break boundaries_m[0];
            }
            back_m *= 2.0;
        };
        std::mem::swap(&mut self.points, &mut self.spliced);
        std::mem::swap(&mut self.boundaries_m, &mut self.next_boundaries_m);
        std::mem::swap(&mut self.critical, &mut self.next_critical);
        std::mem::swap(&mut self.features, &mut self.next_features);
        self.segments.clear();
        self.segments.extend_from_slice(segments);
        self.cruise_speed_mps = envelope.cruise_speed_mps;
        self.certain_end_m = certain_end_m;
        self.path_id = path.path_id;
        self.revision = path.revision;
        self.valid = true;
        self.derive();
        self.report = report;
        report
    }

    /// Per-point lookups: where each descent ends, running time and brake length.
    fn derive(&mut self) {
        let points = &self.points;
        let count = points.len();
        self.time_prefix_s.clear();
        self.brake_prefix_m.clear();
        let (mut time_s, mut brake_m) = (0.0, 0.0);
        for (index, point) in points.iter().enumerate() {
            if index > 0 {
                let before = &points[index - 1];
                let length_m = point.path_offset_m - before.path_offset_m;
                let mean_mps = 0.5 * (before.speed_mps + point.speed_mps);
                if length_m > 0.0 && mean_mps > 0.0 {
                    time_s += length_m / mean_mps;
                }
                if before.mode == ProfileMode::Brake {
                    brake_m += length_m;
                }
            }
            self.time_prefix_s.push(time_s);
            self.brake_prefix_m.push(brake_m);
        }
        self.stretch_end.clear();
        self.stretch_end.resize(count, 0);
        if count == 0 {
            return;
        }
        self.stretch_end[count - 1] = (count - 1) as u32;
        for index in (0..count - 1).rev() {
            let next = index + 1;
            let ends = next == count - 1
                || points[next + 1].speed_mps > points[next].speed_mps
                || points[next].mode == ProfileMode::Cruise;
            self.stretch_end[index] = if ends {
                next as u32
            } else {
                self.stretch_end[next]
            };
        }
    }
}

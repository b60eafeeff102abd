//! Advice at one position and speed: lookups in the profile, no replanning.
//!
//! Between two profile points the square of the speed is interpolated linearly in offset,
//! which is exact under constant deceleration (the seed's eq. 5.30) and within a few
//! millimetres per second on the planner's points (at every segment boundary and mode
//! change) for the other models.
//!
//! The rules, at position `x` with speed `v` (the profile `p`, its mode `m` at `x`):
//!
//! 1. `x` beyond the certain end: `horizon_incomplete`.
//! 2. **brake_needed** if `m` is coast or regen and `v > p(x) + brake_margin_mps` (the
//!    coasting curve from a higher speed stays above the profile to its target: releasing
//!    is not enough), or `m` is brake and `v >= p(x)` (the profile itself brakes here).
//! 3. The release point for `v` is `y = min { y >= x : p < v just after y }`, where the
//!    profile drops below the current speed (at cruise speed it is the planner's release
//!    point; below it, the point on the coasting curve where its speed is `v`).
//!    **release_gas** if `y - x <= v * preview_s` and `y` is certain; `due` when
//!    `y - x <= v * reaction_time_s` (the seed's trigger `v >= p`, one reaction time early).
//! 4. **clear** if no such `y` lies within the preview and the preview is certain;
//!    otherwise `horizon_incomplete`.

use rtdas_planner::critical_points::CriticalKind;
use rtdas_planner::ProfileMode;

use crate::advisory::{Advisory, BrakeNeeded, Clear, NoAdvice, NoAdviceReason, ReleaseGas};
use crate::path_profile::PathProfile;
use crate::settings::AdvisorSettings;

/// Longest forward walk of the position cursor before a binary search, points.
const CURSOR_WALK: usize = 32;

/// Where a deceleration ends.
struct TargetInfo {
    kind: Option<CriticalKind>,
    path_offset_m: f64,
    critical_speed_mps: f64,
    arrival_speed_mps: f64,
}

impl PathProfile {
    /// Index of the last point at or before `x` (`cursor` keeps it constant-time for a
    /// vehicle moving forwards).
    fn locate(&self, x: f64, cursor: &mut usize) -> usize {
        let points = &self.points;
        let last = points.len() - 1;
        let mut index = (*cursor).min(last);
        let search = |x: f64| {
            points
                .partition_point(|point| point.path_offset_m <= x)
                .saturating_sub(1)
        };
        if points[index].path_offset_m > x {
            index = search(x);
        } else {
            let mut walked = 0;
            while index < last && points[index + 1].path_offset_m <= x {
                index += 1;
                walked += 1;
                if walked == CURSOR_WALK {
                    index = search(x);
                    break;
                }
            }
        }
        *cursor = index;
        index
    }

    /// Speed^2 of the profile at `x` inside the stretch starting at point `index`.
    fn speed_sq_at(&self, index: usize, x: f64) -> f64 {
        let here = &self.points[index];
        let here_sq = here.speed_mps * here.speed_mps;
        match self.points.get(index + 1) {
            Some(next) if next.path_offset_m > here.path_offset_m => {
                let fraction = ((x - here.path_offset_m)
                    / (next.path_offset_m - here.path_offset_m))
                    .clamp(0.0, 1.0);
                here_sq + (next.speed_mps * next.speed_mps - here_sq) * fraction
            }
            _ => here_sq,
        }
    }

    /// The target of the descent through the stretch starting at point `index`.
    fn target(&self, index: usize) -> (usize, TargetInfo) {
        let end = self.stretch_end[index] as usize;
        let point = &self.points[end];
        let near = self
            .critical
            .partition_point(|critical| critical.path_offset_m < point.path_offset_m - 1e-6);
        let critical = self
            .critical
            .get(near)
            .filter(|critical| critical.path_offset_m <= point.path_offset_m + 1e-6);
        let info = TargetInfo {
            kind: critical.map(|critical| critical.kind),
            path_offset_m: point.path_offset_m,
            critical_speed_mps: critical.map_or(point.speed_mps, |critical| critical.speed_mps),
            arrival_speed_mps: point.speed_mps,
        };
        (end, info)
    }

    /// The advice at path offset `x` with speed `v` (both valid, `x` inside the horizon);
    /// `braking` says whether `brake_needed` holds from the last update (the hysteresis).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn advise(
        &self,
        time_s: f64,
        x: f64,
        v: f64,
        braking: bool,
        settings: &AdvisorSettings,
        reaction_time_s: f64,
        cursor: &mut usize,
    ) -> Advisory {
        let incomplete = |needed_m: f64| {
            Advisory::NoAdvice(NoAdvice {
                time_s: Some(time_s),
                reason: NoAdviceReason::HorizonIncomplete,
                detail: format!(
                    "advice at {x:.1} m needs the profile to {needed_m:.1} m; it is certain to \
                     {:.1} m (horizon ends at {:.1} m)",
                    self.certain_end_m,
                    self.end_m()
                ),
            })
        };
        if x > self.certain_end_m {
            return incomplete(x);
        }
        let index = self.locate(x, cursor);
        let here = &self.points[index];
        let profile_sq = self.speed_sq_at(index, x);
        let profile_mps = profile_sq.max(0.0).sqrt();
        let v_sq = v * v;
        let hysteresis_mps = if braking {
            settings.brake_hysteresis_mps
        } else {
            0.0
        };
        let brake = match here.mode {
            ProfileMode::Coast | ProfileMode::Regen => {
                v > profile_mps + settings.brake_margin_mps - hysteresis_mps
            }
            ProfileMode::Brake => v >= profile_mps - hysteresis_mps,
            ProfileMode::Cruise => false,
        };
        if brake {
            let (_, target) = self.target(index);
            let distance_m = target.path_offset_m - x;
            let target_sq = target.arrival_speed_mps * target.arrival_speed_mps;
            return Advisory::BrakeNeeded(BrakeNeeded {
                time_s,
                path_offset_m: x,
                speed_mps: v,
                profile_speed_mps: profile_mps,
                mode: here.mode,
                critical_kind: target.kind,
                critical_distance_m: distance_m,
                critical_speed_mps: target.critical_speed_mps,
                required_deceleration_mps2: if distance_m > 0.0 {
                    ((v_sq - target_sq) / (2.0 * distance_m)).max(0.0)
                } else {
                    0.0
                },
            });
        }
        let preview_m = v * settings.preview_s;
        let limit_m = x + preview_m;
        let decided_m = limit_m.min(self.certain_end_m);
        // Walk the stretches from x for the first place the profile goes below v.
        let mut stretch = index;
        let mut from_m = x;
        let mut from_sq = profile_sq;
        let release = loop {
            if from_sq < v_sq {
                break Some((stretch, from_m));
            }
            if from_m > decided_m {
                break None;
            }
            let Some(next) = self.points.get(stretch + 1) else {
                break None;
            };
            let next_sq = next.speed_mps * next.speed_mps;
            if next_sq < v_sq {
                let length_m = next.path_offset_m - from_m;
                let fraction = if from_sq > next_sq {
                    ((from_sq - v_sq) / (from_sq - next_sq)).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                break Some((stretch, from_m + fraction * length_m));
            }
            stretch += 1;
            from_m = next.path_offset_m;
            from_sq = next_sq;
        };
        match release {
            Some((stretch, release_m)) if release_m <= decided_m => {
                let (end, target) = self.target(stretch);
                let distance_m = release_m - x;
                let start = &self.points[stretch];
                let release_speed_mps = v;
                let into_stretch_m = release_m - start.path_offset_m;
                let lead_in_s = {
                    let mean_mps = 0.5 * (start.speed_mps + release_speed_mps);
                    if into_stretch_m > 0.0 && mean_mps > 0.0 {
                        into_stretch_m / mean_mps
                    } else {
                        0.0
                    }
                };
                let brake_into_m = if start.mode == ProfileMode::Brake {
                    into_stretch_m
                } else {
                    0.0
                };
                Advisory::ReleaseGas(ReleaseGas {
                    time_s,
                    path_offset_m: x,
                    speed_mps: v,
                    release_path_offset_m: release_m,
                    distance_to_release_m: distance_m,
                    time_to_release_s: if v > 0.0 { distance_m / v } else { 0.0 },
                    due: distance_m <= v * reaction_time_s,
                    mode: start.mode,
                    critical_kind: target.kind,
                    critical_path_offset_m: target.path_offset_m,
                    critical_distance_m: target.path_offset_m - x,
                    critical_speed_mps: target.critical_speed_mps,
                    arrival_speed_mps: target.arrival_speed_mps,
                    coast_duration_s: (self.time_prefix_s[end]
                        - self.time_prefix_s[stretch]
                        - lead_in_s)
                        .max(0.0),
                    brake_length_m: (self.brake_prefix_m[end]
                        - self.brake_prefix_m[stretch]
                        - brake_into_m)
                        .max(0.0),
                })
            }
            _ if limit_m <= self.certain_end_m => Advisory::Clear(Clear {
                time_s,
                path_offset_m: x,
                speed_mps: v,
                preview_m,
            }),
            _ => incomplete(limit_m),
        }
    }
}

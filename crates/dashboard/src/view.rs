//! What the page shows at one sample, computed here (plain functions, tested) so that the
//! page's script only draws: the cue, the speeds, and the road ahead within a window.
//!
//! Speeds on the page are km/h (what a speedometer reads); distances m; times s.

use rtdas_advisor::{Advisory, NoAdviceReason};
use rtdas_planner::critical_points::CriticalKind;
use rtdas_planner::ProfileMode;
use serde::Serialize;

use crate::labels::{kind_label, no_advice_title};
use crate::replay::{ProfileMark, ReplayHeader, Sample};

/// km/h per m/s.
const KMH_PER_MPS: f64 = 3.6;

/// A critical point this close to the advisory's target is its cause, m (the advisor's
/// path offsets come from the reconstructed horizon, whole metres on the wire).
const SAME_POINT_M: f64 = 3.0;

/// How much road ahead the strip shows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewSettings {
    /// Road ahead of the vehicle, m.
    pub ahead_m: f64,
    /// Road behind it, m.
    pub behind_m: f64,
}

impl Default for ViewSettings {
    /// 1500 m ahead (about a minute at 90 km/h, several release points on a mountain
    /// road), 100 m behind.
    fn default() -> Self {
        ViewSettings {
            ahead_m: 1500.0,
            behind_m: 100.0,
        }
    }
}

/// Everything the page shows at one moment (one `frame` event).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DisplayFrame {
    /// Index of the sample in the replay.
    pub index: usize,
    /// Drive time, s.
    pub time_s: f64,
    /// Vehicle offset along the route, m.
    pub offset_m: f64,
    /// Vehicle speed, km/h.
    pub speed_kmh: f64,
    /// The profile's speed at the vehicle (the advised speed), km/h.
    pub profile_speed_kmh: Option<f64>,
    /// The speed the driver would drive without advice there, km/h.
    pub cruise_speed_kmh: Option<f64>,
    /// The cue.
    pub cue: Cue,
    /// The road ahead, distances from the vehicle (`None` without a header).
    pub ahead: Option<Ahead>,
}

/// The cue as the driver sees it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "state", rename_all = "snake_case")]
pub enum Cue {
    /// Release the gas pedal: a countdown, or now.
    Release {
        /// The release point is here (within one reaction time).
        due: bool,
        /// Distance to the release point, m.
        distance_m: f64,
        /// Time to it at the current speed, s.
        time_s: f64,
        /// The speed to slow to, km/h.
        target_speed_kmh: f64,
        /// Speed at which the car arrives there coasting from the release point, km/h.
        arrival_speed_kmh: f64,
        /// What to slow down for (the critical point's kind, in words).
        reason: String,
        /// The critical point's kind (`null`: an envelope drop).
        critical_kind: Option<CriticalKind>,
        /// The planner's sentence about it, if known.
        detail: String,
        /// Distance to the critical point, m.
        critical_distance_m: f64,
        /// Mode after the release (coast, regen or brake).
        mode: ProfileMode,
        /// Length of braking needed after the release, m.
        brake_length_m: f64,
    },
    /// Braking is needed.
    Brake {
        /// The profile's speed here, km/h.
        profile_speed_kmh: f64,
        /// The speed to slow to, km/h.
        target_speed_kmh: f64,
        /// What for.
        reason: String,
        /// The critical point's kind.
        critical_kind: Option<CriticalKind>,
        /// The planner's sentence about it, if known.
        detail: String,
        /// Distance to the critical point, m.
        critical_distance_m: f64,
        /// Deceleration that meets the profile, m/s².
        deceleration_mps2: f64,
    },
    /// Nothing to do within the preview.
    Clear {
        /// Length of the preview, m.
        preview_m: f64,
    },
    /// No advice, and why.
    NoAdvice {
        /// The reason's code.
        reason: NoAdviceReason,
        /// The reason in words.
        title: String,
        /// The advisor's numbers behind it.
        detail: String,
    },
}

/// The road in the strip, in distances from the vehicle (negative behind).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Ahead {
    /// The strip's extent behind, m (negative).
    pub from_m: f64,
    /// Its extent ahead, m.
    pub to_m: f64,
    /// Profile points (the bracketing ones outside the window included, for drawing).
    pub profile: Vec<AheadPoint>,
    /// Cruise steps (the one the window starts in first).
    pub cruise: Vec<AheadStep>,
    /// Critical points in the window.
    pub critical: Vec<AheadCritical>,
    /// Release points in the window, m.
    pub release_m: Vec<f64>,
    /// The route's end, if in the window, m.
    pub end_m: Option<f64>,
}

/// A profile point in the strip.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AheadPoint {
    /// Distance from the vehicle, m.
    pub distance_m: f64,
    /// Speed, km/h.
    pub speed_kmh: f64,
    /// Mode of the stretch that starts here.
    pub mode: ProfileMode,
}

/// A cruise step in the strip.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AheadStep {
    /// Distance from the vehicle to where it starts, m.
    pub distance_m: f64,
    /// Speed, km/h.
    pub speed_kmh: f64,
}

/// A critical point in the strip.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AheadCritical {
    /// Distance from the vehicle, m.
    pub distance_m: f64,
    /// Critical speed, km/h.
    pub speed_kmh: f64,
    /// Kind.
    pub kind: CriticalKind,
    /// Kind in words.
    pub label: String,
}

/// The display at `sample` (index `index` of the replay), with the road from `header`.
pub fn display_frame(
    header: Option<&ReplayHeader>,
    index: usize,
    sample: &Sample,
    settings: &ViewSettings,
) -> DisplayFrame {
    let offset_m = sample.offset_m;
    DisplayFrame {
        index,
        time_s: sample.time_s,
        offset_m,
        speed_kmh: sample.speed_mps * KMH_PER_MPS,
        profile_speed_kmh: header
            .and_then(|header| profile_speed_mps(&header.profile, offset_m))
            .map(|speed| speed * KMH_PER_MPS),
        cruise_speed_kmh: header
            .and_then(|header| {
                let at = header
                    .cruise
                    .partition_point(|step| step.from_m <= offset_m);
                at.checked_sub(1).map(|step| header.cruise[step].speed_mps)
            })
            .map(|speed| speed * KMH_PER_MPS),
        cue: cue(header, &sample.advisory),
        ahead: header.map(|header| ahead(header, offset_m, settings)),
    }
}

/// The profile's speed at `offset_m`, m/s: the square of the speed linear in distance
/// between points (exact under constant deceleration); at a step up, the higher speed
/// downstream; clamped to the profile's ends. `None` for an empty profile.
pub fn profile_speed_mps(profile: &[ProfileMark], offset_m: f64) -> Option<f64> {
    let first = profile.first()?;
    let after = profile.partition_point(|mark| mark.offset_m <= offset_m);
    let Some(before) = after.checked_sub(1) else {
        return Some(first.speed_mps);
    };
    let from = profile[before];
    Some(match profile.get(after) {
        Some(to) if to.offset_m > from.offset_m => {
            let share = (offset_m - from.offset_m) / (to.offset_m - from.offset_m);
            let (from_sq, to_sq) = (from.speed_mps.powi(2), to.speed_mps.powi(2));
            (from_sq + (to_sq - from_sq) * share).max(0.0).sqrt()
        }
        _ => from.speed_mps,
    })
}

/// The planner's sentence for the critical point of `kind` nearest `offset_m` (within
/// [`SAME_POINT_M`]), or an empty string.
fn detail(header: Option<&ReplayHeader>, kind: Option<CriticalKind>, offset_m: f64) -> String {
    let (Some(header), Some(kind)) = (header, kind) else {
        return String::new();
    };
    let from = header
        .critical_points
        .partition_point(|point| point.offset_m < offset_m - SAME_POINT_M);
    header.critical_points[from..]
        .iter()
        .take_while(|point| point.offset_m <= offset_m + SAME_POINT_M)
        .filter(|point| point.kind == kind)
        .min_by(|a, b| {
            (a.offset_m - offset_m)
                .abs()
                .total_cmp(&(b.offset_m - offset_m).abs())
        })
        .map(|point| point.reason.clone())
        .unwrap_or_default()
}

/// The cue for an advisory.
pub fn cue(header: Option<&ReplayHeader>, advisory: &Advisory) -> Cue {
    match advisory {
        Advisory::ReleaseGas(release) => Cue::Release {
            due: release.due,
            distance_m: release.distance_to_release_m,
            time_s: release.time_to_release_s,
            target_speed_kmh: release.critical_speed_mps * KMH_PER_MPS,
            arrival_speed_kmh: release.arrival_speed_mps * KMH_PER_MPS,
            reason: kind_label(release.critical_kind).to_owned(),
            critical_kind: release.critical_kind,
            detail: detail(
                header,
                release.critical_kind,
                release.critical_path_offset_m,
            ),
            critical_distance_m: release.critical_distance_m,
            mode: release.mode,
            brake_length_m: release.brake_length_m,
        },
        Advisory::BrakeNeeded(brake) => Cue::Brake {
            profile_speed_kmh: brake.profile_speed_mps * KMH_PER_MPS,
            target_speed_kmh: brake.critical_speed_mps * KMH_PER_MPS,
            reason: kind_label(brake.critical_kind).to_owned(),
            critical_kind: brake.critical_kind,
            detail: detail(
                header,
                brake.critical_kind,
                brake.path_offset_m + brake.critical_distance_m,
            ),
            critical_distance_m: brake.critical_distance_m,
            deceleration_mps2: brake.required_deceleration_mps2,
        },
        Advisory::Clear(clear) => Cue::Clear {
            preview_m: clear.preview_m,
        },
        Advisory::NoAdvice(no_advice) => Cue::NoAdvice {
            reason: no_advice.reason,
            title: no_advice_title(no_advice.reason).to_owned(),
            detail: no_advice.detail.clone(),
        },
    }
}

/// The road within the window around `offset_m`.
pub fn ahead(header: &ReplayHeader, offset_m: f64, settings: &ViewSettings) -> Ahead {
    let from_m = offset_m - settings.behind_m;
    let to_m = offset_m + settings.ahead_m;
    let profile = &header.profile;
    let first = profile
        .partition_point(|mark| mark.offset_m < from_m)
        .saturating_sub(1);
    let last = profile.partition_point(|mark| mark.offset_m <= to_m);
    let points = profile[first..(last + 1).min(profile.len())]
        .iter()
        .map(|mark| AheadPoint {
            distance_m: mark.offset_m - offset_m,
            speed_kmh: mark.speed_mps * KMH_PER_MPS,
            mode: mark.mode,
        })
        .collect();
    let cruise_first = header
        .cruise
        .partition_point(|step| step.from_m <= from_m)
        .saturating_sub(1);
    let cruise = header.cruise[cruise_first..]
        .iter()
        .take_while(|step| step.from_m <= to_m)
        .map(|step| AheadStep {
            distance_m: step.from_m - offset_m,
            speed_kmh: step.speed_mps * KMH_PER_MPS,
        })
        .collect();
    let critical = header
        .critical_points
        .iter()
        .filter(|point| (from_m..=to_m).contains(&point.offset_m))
        .map(|point| AheadCritical {
            distance_m: point.offset_m - offset_m,
            speed_kmh: point.speed_mps * KMH_PER_MPS,
            kind: point.kind,
            label: kind_label(Some(point.kind)).to_owned(),
        })
        .collect();
    let release_m = header
        .release_points
        .iter()
        .filter(|point| (from_m..=to_m).contains(&point.offset_m))
        .map(|point| point.offset_m - offset_m)
        .collect();
    Ahead {
        from_m: -settings.behind_m,
        to_m: settings.ahead_m,
        profile: points,
        cruise,
        critical,
        release_m,
        end_m: (header.length_m <= to_m).then_some(header.length_m - offset_m),
    }
}

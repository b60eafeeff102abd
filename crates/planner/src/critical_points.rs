//! Critical points: places on the horizon that demand a lower speed than the car may have
//! on approach, each with its critical speed (seed chapter 5: the backward profile is
//! lowered to each of them).
//!
//! Two sources:
//!
//! * **Envelope drops.** Wherever the [`SpeedEnvelope`] drops from one segment to the next,
//!   a point at the start of the lower segment with its speed. The kind is what sets the
//!   lower speed ([`limiter`]): a speed-limit sign ([`CriticalKind::SpeedLimit`]), a curve
//!   run ([`CriticalKind::Curve`], one point at the run's start with the run's speed), or
//!   a roundabout run ([`CriticalKind::Roundabout`], its entry). Every roundabout entry is a
//!   critical point even where the approach is slower already (an entry flare, a give-way
//!   line): it demands its speed whatever came before. The first segment has no
//!   predecessor, so nothing drops at offset 0: the envelope there is the current state,
//!   and the profile is capped by the envelope everywhere anyway.
//! * **Point features.** Stop (0 m/s), give way, traffic signals (0 under
//!   [`SignalPolicy::Stop`], the policy's speed under [`SignalPolicy::Passable`]),
//!   pedestrian crossing, speed bump, junction turn (from the turn angle's magnitude via
//!   [`DriverStyle::junction_turn_speed_mps`]; none under
//!   [`DriverStyle::min_turn_angle_deg`]) and end of route (0 m/s). A feature is a
//!   critical point only if it constrains: its speed is below the envelope at its offset
//!   ([`SpeedEnvelope::speed_at_mps`], the lower side at a segment boundary). A feature
//!   the driver passes at the cruise speed anyway changes nothing in the profile.
//!
//! Points within [`SAME_OFFSET_TOLERANCE_M`] of each other are one point: the one with the
//! lowest speed is kept (on a tie the envelope drop, then the feature listed first), since
//! the profile must meet the lowest speed there and the others are then met too.

use rtdas_horizon::units::mps_to_kmh;
use rtdas_horizon::{Horizon, PointFeature, PointKind, RoadForm};
use serde::{Deserialize, Serialize};

use crate::envelope::{legal_speed_mps, limiter, Limiter, SpeedEnvelope};
use crate::style::{DriverStyle, SignalPolicy};

/// Critical points closer than this, m, are at the same offset (one is kept).
pub const SAME_OFFSET_TOLERANCE_M: f64 = 1e-6;

/// What makes a critical point.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CriticalKind {
    /// The speed limit drops (at the sign: the start of the segment).
    SpeedLimit,
    /// A curve run starts: its lowest comfortable speed.
    Curve,
    /// A roundabout is entered.
    Roundabout,
    /// The route turns at a junction.
    JunctionTurn,
    /// A stop sign or line.
    Stop,
    /// A give-way line.
    GiveWay,
    /// Traffic signals.
    TrafficSignals,
    /// A pedestrian crossing.
    PedestrianCrossing,
    /// A speed bump.
    SpeedBump,
    /// The end of the route.
    EndOfRoute,
}

impl CriticalKind {
    /// The snake_case name used in output (`speed_limit`, `junction_turn`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            CriticalKind::SpeedLimit => "speed_limit",
            CriticalKind::Curve => "curve",
            CriticalKind::Roundabout => "roundabout",
            CriticalKind::JunctionTurn => "junction_turn",
            CriticalKind::Stop => "stop",
            CriticalKind::GiveWay => "give_way",
            CriticalKind::TrafficSignals => "traffic_signals",
            CriticalKind::PedestrianCrossing => "pedestrian_crossing",
            CriticalKind::SpeedBump => "speed_bump",
            CriticalKind::EndOfRoute => "end_of_route",
        }
    }
}

/// A place with a critical speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CriticalPoint {
    /// Distance from the start of the horizon, m.
    pub offset_m: f64,
    /// Highest speed allowed at the point, m/s (0 for a stop).
    pub speed_mps: f64,
    /// What the point is.
    pub kind: CriticalKind,
    /// A short sentence for people, with numbers: "speed limit drops from 90 to 50 km/h".
    pub reason: String,
}

impl CriticalPoint {
    /// The critical speed, km/h.
    pub fn speed_kmh(&self) -> f64 {
        mps_to_kmh(self.speed_mps)
    }
}

/// The critical points of `horizon` for `style` over its `envelope` (built from the same
/// horizon and style), sorted by offset (see the module documentation).
pub fn find_critical_points(
    horizon: &Horizon,
    style: &DriverStyle,
    envelope: &SpeedEnvelope,
) -> Vec<CriticalPoint> {
    let mut points = Vec::with_capacity(horizon.points().len() + 16);
    push_envelope_drops(horizon, style, envelope, &mut points);
    for feature in horizon.points() {
        if let Some(point) = feature_point(feature, style) {
            if point.speed_mps < envelope.speed_at_mps(horizon, point.offset_m) {
                points.push(point);
            }
        }
    }
    // Both parts are in offset order; the stable sort merges them keeping drops first.
    points.sort_by(|a, b| a.offset_m.total_cmp(&b.offset_m));
    points.dedup_by(|later, kept| {
        let same = later.offset_m - kept.offset_m <= SAME_OFFSET_TOLERANCE_M;
        if same && later.speed_mps < kept.speed_mps {
            std::mem::swap(later, kept);
        }
        same
    });
    points
}

/// Appends a point at every segment start where the envelope drops.
fn push_envelope_drops(
    horizon: &Horizon,
    style: &DriverStyle,
    envelope: &SpeedEnvelope,
    points: &mut Vec<CriticalPoint>,
) {
    let segments = horizon.segments();
    let cruise = &envelope.cruise_speed_mps;
    for index in 1..segments.len().min(cruise.len()) {
        let speed_mps = cruise[index];
        let segment = &segments[index];
        // Every roundabout entry is a critical point, even where the approach is slower
        // already (an entry flare, a give-way line): it is a place that demands the speed.
        let roundabout_entry = segment.road_form == RoadForm::Roundabout
            && segments[index - 1].road_form != RoadForm::Roundabout;
        if speed_mps >= cruise[index - 1] && !roundabout_entry {
            continue;
        }
        let kind = if roundabout_entry {
            Limiter::Roundabout
        } else {
            limiter(segment, legal_speed_mps(segment, style), speed_mps)
        };
        let (kind, reason) = match kind {
            Limiter::Legal => (
                CriticalKind::SpeedLimit,
                speed_limit_reason(
                    segments[index - 1].speed_limit_mps,
                    segment.speed_limit_mps,
                    style,
                ),
            ),
            Limiter::Curve { left } => {
                let side = if left { "left" } else { "right" };
                let radius_m = 1.0 / tightest_curvature_per_m(horizon, style, envelope, index);
                (
                    CriticalKind::Curve,
                    format!(
                        "{side}-hand curve, {}",
                        bend_text(radius_m, speed_mps, style)
                    ),
                )
            }
            Limiter::Roundabout => {
                let reason = if speed_mps < style.roundabout_speed_mps {
                    let radius_m = 1.0 / tightest_curvature_per_m(horizon, style, envelope, index);
                    format!(
                        "roundabout entry, {}",
                        bend_text(radius_m, speed_mps, style)
                    )
                } else {
                    format!("roundabout entry: {:.0} km/h", mps_to_kmh(speed_mps))
                };
                (CriticalKind::Roundabout, reason)
            }
        };
        points.push(CriticalPoint {
            offset_m: horizon.segment_start_m(index),
            speed_mps,
            kind,
            reason,
        });
    }
}

/// Largest curvature magnitude, 1/m, of the bend run starting at segment `start`.
fn tightest_curvature_per_m(
    horizon: &Horizon,
    style: &DriverStyle,
    envelope: &SpeedEnvelope,
    start: usize,
) -> f64 {
    let segments = horizon.segments();
    let cruise = &envelope.cruise_speed_mps;
    let run_limiter = limiter(
        &segments[start],
        legal_speed_mps(&segments[start], style),
        cruise[start],
    );
    segments[start..]
        .iter()
        .zip(&cruise[start..])
        .take_while(|(segment, &speed_mps)| {
            limiter(segment, legal_speed_mps(segment, style), speed_mps) == run_limiter
        })
        .map(|(segment, _)| segment.curvature_per_m.abs())
        .fold(0.0, f64::max)
}

/// "radius 85 m: 48 km/h at 2.0 m/s² lateral".
fn bend_text(radius_m: f64, speed_mps: f64, style: &DriverStyle) -> String {
    let lateral_mps2 = style.lateral_acceleration_mps2.eval(speed_mps);
    format!(
        "radius {radius_m:.0} m: {:.0} km/h at {lateral_mps2:.1} m/s² lateral",
        mps_to_kmh(speed_mps)
    )
}

/// Why the legal speed dropped from a segment with limit `before` to one with `after`.
fn speed_limit_reason(before: Option<f64>, after: Option<f64>, style: &DriverStyle) -> String {
    let kmh = |speed_mps: f64| format!("{:.0}", mps_to_kmh(speed_mps));
    let free = kmh(style.free_speed_mps);
    let text = match (before, after) {
        (Some(before_mps), Some(after_mps)) => {
            format!(
                "speed limit drops from {} to {} km/h",
                kmh(before_mps),
                kmh(after_mps)
            )
        }
        (None, Some(after_mps)) => {
            format!(
                "speed limit {} km/h begins (free speed {free} km/h before)",
                kmh(after_mps)
            )
        }
        (Some(before_mps), None) => {
            format!(
                "speed limit {} km/h ends (free speed {free} km/h)",
                kmh(before_mps)
            )
        }
        (None, None) => format!("free speed {free} km/h"),
    };
    match after {
        Some(after_mps) if style.speed_limit_factor != 1.0 => format!(
            "{text}, driven at {} km/h (factor {})",
            kmh(after_mps * style.speed_limit_factor),
            style.speed_limit_factor
        ),
        _ => text,
    }
}

/// The critical point a feature would be, before comparing with the envelope.
fn feature_point(feature: &PointFeature, style: &DriverStyle) -> Option<CriticalPoint> {
    let kmh = |speed_mps: f64| mps_to_kmh(speed_mps);
    let (kind, speed_mps, reason) = match feature.kind {
        PointKind::Stop => (CriticalKind::Stop, 0.0, "stop sign".to_owned()),
        PointKind::GiveWay => {
            let speed_mps = style.give_way_speed_mps;
            (
                CriticalKind::GiveWay,
                speed_mps,
                format!("give way: {:.0} km/h", kmh(speed_mps)),
            )
        }
        PointKind::TrafficSignals => match style.signal_policy {
            SignalPolicy::Stop => (
                CriticalKind::TrafficSignals,
                0.0,
                "traffic signals: stop (their state is unknown)".to_owned(),
            ),
            SignalPolicy::Passable { speed_mps } => (
                CriticalKind::TrafficSignals,
                speed_mps,
                format!("traffic signals, passable at {:.0} km/h", kmh(speed_mps)),
            ),
        },
        PointKind::PedestrianCrossing => {
            let speed_mps = style.crossing_speed_mps;
            let reason = format!("pedestrian crossing: {:.0} km/h", kmh(speed_mps));
            (CriticalKind::PedestrianCrossing, speed_mps, reason)
        }
        PointKind::SpeedBump => {
            let speed_mps = style.speed_bump_speed_mps;
            (
                CriticalKind::SpeedBump,
                speed_mps,
                format!("speed bump: {:.0} km/h", kmh(speed_mps)),
            )
        }
        PointKind::JunctionTurn { turn_angle_deg } => {
            let speed_mps = style.junction_turn_speed_mps(turn_angle_deg)?;
            let magnitude_deg = turn_angle_deg.abs();
            let turn = if magnitude_deg >= 180.0 {
                "U-turn".to_owned()
            } else if turn_angle_deg > 0.0 {
                "turn left".to_owned()
            } else {
                "turn right".to_owned()
            };
            let reason = format!("{turn} {magnitude_deg:.0}°: {:.0} km/h", kmh(speed_mps));
            (CriticalKind::JunctionTurn, speed_mps, reason)
        }
        PointKind::EndOfRoute => (CriticalKind::EndOfRoute, 0.0, "end of route".to_owned()),
        // A road the route does not take demands no speed of the vehicle passing it (the
        // junction's own demand, if any, is the JunctionTurn or the sign at the node).
        PointKind::SideRoad { .. } => return None,
    };
    Some(CriticalPoint {
        offset_m: feature.offset_m,
        speed_mps,
        kind,
        reason,
    })
}

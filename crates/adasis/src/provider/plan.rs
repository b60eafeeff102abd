//! The provider's plan: every message of a route, in offset order, built once from the
//! route's [`Horizon`] (the stream a production provider would send as the vehicle advances).

use rtdas_horizon::{Horizon, PointKind, Segment as HorizonSegment};

use crate::codes::{EffectiveSpeedLimitType, TriState};
use crate::curvature;
use crate::message::Message;
use crate::profile_long::ProfileLong;
use crate::profile_short::ProfileShort;
use crate::profile_type::{ProfileLongType, ProfileShortType};
use crate::provider::config::{ProviderConfig, SlopeProfile};
use crate::provider::error::ProviderError;
use crate::provider::junctions::junction_stubs;
use crate::provider::mapping::{
    form_of_way, speed_in_units, traffic_sign_value, tri_state, wire_offset_m, MAIN_PATH_IDX,
};
use crate::segment::Segment;
use crate::slope;

/// Largest Distance1 of a PROFILE SHORT, m (1023 is not available).
const MAX_DISTANCE1_M: i64 = 1022;

/// What a planned message carries: the carousel re-sends, before the rest, the latest
/// message of each *governing* kind at or behind the vehicle (the attributes in force).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Kind {
    /// SEGMENT attributes (governing).
    Segment,
    /// PROFILE LONG speed-limit sign (governing).
    SpeedSign,
    /// PROFILE SHORT curvature (governing).
    Curvature,
    /// PROFILE SHORT slope (governing).
    Slope,
    /// STUB of the main path's continuation at a junction (SubPathIdx 6).
    Stub,
    /// STUB of a side road (a sub-path, or SubPathIdx 5 when none is free).
    SideRoad,
    /// PROFILE LONG point feature.
    Point,
}

impl Kind {
    /// The governing kinds, in the carousel's order.
    pub(crate) const GOVERNING: [Kind; 4] =
        [Kind::Segment, Kind::SpeedSign, Kind::Curvature, Kind::Slope];

    /// Sort rank at equal offsets: attributes first, then profiles, then points.
    fn rank(self) -> u8 {
        match self {
            Kind::Segment => 0,
            Kind::SpeedSign => 1,
            Kind::Curvature => 2,
            Kind::Slope => 3,
            // A node's STUBs keep their order (the stable sort): continuation first.
            Kind::Stub | Kind::SideRoad => 4,
            Kind::Point => 5,
        }
    }
}

/// One message of the plan.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Planned {
    /// The message's (header) offset along the route, m (integer metres, unwrapped).
    pub(crate) offset_m: i64,
    /// What it carries.
    pub(crate) kind: Kind,
    /// The message, counter 0 and Retr clear (set when sent).
    pub(crate) message: Message,
}

/// Integer metres of a route offset.
pub(crate) fn metres(offset_m: f64) -> i64 {
    offset_m.round() as i64
}

/// Pushes `(offset, value)`, replacing the last entry if it has the same offset.
fn push_spot(spots: &mut Vec<(i64, u16)>, offset_m: i64, code: u16) {
    match spots.last_mut() {
        Some(last) if last.0 == offset_m => last.1 = code,
        _ => spots.push((offset_m, code)),
    }
}

/// The spots of one profile: a spot where the code differs from the one last sent by more
/// than `deadband`, or `max_spacing_m` after the last spot, and one at the end.
fn spots(
    horizon: &Horizon,
    code_of: impl Fn(&HorizonSegment) -> u16,
    deadband: u16,
    max_spacing_m: i64,
) -> Vec<(i64, u16)> {
    let mut spots: Vec<(i64, u16)> = Vec::new();
    for (index, segment) in horizon.segments().iter().enumerate() {
        let offset_m = metres(horizon.boundaries_m()[index]);
        let code = code_of(segment);
        let due = match spots.last() {
            None => true,
            Some(&(last_m, last_code)) => {
                last_code.abs_diff(code) > deadband || offset_m - last_m >= max_spacing_m
            }
        };
        if due {
            push_spot(&mut spots, offset_m, code);
        }
    }
    // A last spot at the end (the held value), so that knowledge reaches the end.
    if let Some(&(last_m, code)) = spots.last() {
        let end_m = metres(horizon.length_m());
        if end_m > last_m {
            push_spot(&mut spots, end_m, code);
        }
    }
    spots
}

/// PROFILE SHORT messages of a spot list: consecutive spots paired when at most
/// `max_pair_m` apart (so that a message in force is never more than `max_pair_m` plus the
/// spot spacing behind the vehicle).
fn profile_messages(
    spots: &[(i64, u16)],
    max_pair_m: i64,
    profile_type: ProfileShortType,
    kind: Kind,
    plan: &mut Vec<Planned>,
) {
    let mut index = 0;
    while index < spots.len() {
        let (offset_m, value0) = spots[index];
        let pair = spots
            .get(index + 1)
            .filter(|&&(next_m, _)| next_m - offset_m <= max_pair_m.min(MAX_DISTANCE1_M));
        let message = ProfileShort {
            offset_m: Some(wire_offset_m(offset_m)),
            cyc_cnt: 0,
            path_idx: MAIN_PATH_IDX,
            profile_type,
            control_point: false,
            retr: false,
            update: false,
            accuracy: Some(0),
            distance1_m: pair.map(|&(next_m, _)| (next_m - offset_m) as u16),
            value0: Some(value0),
            value1: pair.map(|&(_, value1)| value1),
        };
        plan.push(Planned {
            offset_m,
            kind,
            message: Message::ProfileShort(message),
        });
        index += if pair.is_some() { 2 } else { 1 };
    }
}

/// A PROFILE LONG traffic sign.
fn sign(offset_m: i64, kind: Kind, value: u32) -> Planned {
    Planned {
        offset_m,
        kind,
        message: Message::ProfileLong(ProfileLong {
            offset_m: Some(wire_offset_m(offset_m)),
            cyc_cnt: 0,
            path_idx: MAIN_PATH_IDX,
            profile_type: ProfileLongType::TrafficSign,
            control_point: false,
            retr: false,
            update: false,
            value: Some(value),
        }),
    }
}

/// The speed-limit value byte of a limit, or an error naming the segment.
fn limit_value(
    index: usize,
    limit_mps: Option<f64>,
    config: &ProviderConfig,
) -> Result<Option<u8>, ProviderError> {
    let Some(limit_mps) = limit_mps else {
        return Ok(None);
    };
    let value = speed_in_units(limit_mps, config.speed_units).round();
    if !(1.0..=254.0).contains(&value) {
        return Err(ProviderError::SpeedLimit {
            segment: index,
            limit_mps,
        });
    }
    Ok(Some(value as u8))
}

/// The SEGMENT message of horizon segment `segment` starting at `offset_m`.
fn segment_message(
    offset_m: i64,
    segment: &HorizonSegment,
    limit: Option<u8>,
    config: &ProviderConfig,
) -> Planned {
    let code = config.speed_limit_classes.code_of(limit.map(f64::from));
    Planned {
        offset_m,
        kind: Kind::Segment,
        message: Message::Segment(Segment {
            offset_m: Some(wire_offset_m(offset_m)),
            cyc_cnt: 0,
            path_idx: MAIN_PATH_IDX,
            tunnel: Some(tri_state(segment.flags.tunnel)),
            bridge: Some(tri_state(segment.flags.bridge)),
            built_up_area: Some(tri_state(segment.flags.built_up_area)),
            retr: false,
            update: false,
            relative_probability_percent: Some(100.0),
            functional_road_class: Some(0),
            part_of_calculated_route: Some(TriState::Yes),
            complex_intersection: Some(TriState::Unknown),
            form_of_way: Some(form_of_way(segment.road_form)),
            effective_speed_limit: code,
            effective_speed_limit_type: EffectiveSpeedLimitType::Unknown,
            divided_road: Some(TriState::Unknown),
            num_lanes_opposite_dir: 0,
            num_lanes_driving_dir: 0,
        }),
    }
}

/// Every message of a route horizon, sorted by offset (then attributes before profiles
/// before points).
pub(crate) fn plan(
    horizon: &Horizon,
    config: &ProviderConfig,
) -> Result<Vec<Planned>, ProviderError> {
    let mut plan = Vec::new();
    let signs = &config.traffic_signs;
    let max_spacing_m = metres(config.max_spot_spacing_m).max(1);
    let mut previous: Option<(&HorizonSegment, Option<u8>)> = None;
    // Index in `plan` of the last SEGMENT and of the last speed sign: a change at the same
    // integer metre as the previous one replaces it.
    let (mut last_segment, mut last_sign): (Option<usize>, Option<usize>) = (None, None);
    for (index, segment) in horizon.segments().iter().enumerate() {
        let offset_m = metres(horizon.boundaries_m()[index]);
        let limit = limit_value(index, segment.speed_limit_mps, config)?;
        let mut changed = previous.is_none_or_changed(segment, limit);
        // Repeated at least every `max_spot_spacing_m`: what is in force at the vehicle is
        // never further behind it than that (the carousel re-sends it; see
        // `ReconstructorConfig::unwrap_behind_m`).
        let due = |last: Option<usize>, plan: &[Planned]| {
            last.is_some_and(|index| offset_m - plan[index].offset_m >= max_spacing_m)
        };
        changed.attributes |= due(last_segment, &plan);
        changed.limit |= due(last_sign, &plan);
        if changed.attributes {
            let message = segment_message(offset_m, segment, limit, config);
            place(&mut plan, &mut last_segment, message);
        }
        if changed.limit {
            let value = match limit {
                Some(value) => traffic_sign_value(signs.speed_limit, value),
                None => traffic_sign_value(signs.no_speed_limit, 0),
            };
            place(
                &mut plan,
                &mut last_sign,
                sign(offset_m, Kind::SpeedSign, value),
            );
        }
        previous = Some((segment, limit));
    }
    let curvature_spots = spots(
        horizon,
        |segment| {
            curvature::code_from_curvature_left_positive(segment.curvature_per_m)
                .unwrap_or(curvature::STRAIGHT_CODE)
        },
        config.curvature_deadband_codes,
        max_spacing_m,
    );
    let max_pair_m = max_spacing_m / 2;
    profile_messages(
        &curvature_spots,
        max_pair_m,
        ProfileShortType::Curvature,
        Kind::Curvature,
        &mut plan,
    );
    let slope_spots = spots(
        horizon,
        |segment| {
            slope::code_from_slope_percent(segment.slope_percent).unwrap_or(slope::LEVEL_CODE)
        },
        config.slope_deadband_codes,
        max_spacing_m,
    );
    let slope_type = match config.slope_profile {
        SlopeProfile::Step => ProfileShortType::SlopeStep,
        SlopeProfile::Linear => ProfileShortType::SlopeLinear,
    };
    profile_messages(&slope_spots, max_pair_m, slope_type, Kind::Slope, &mut plan);
    plan.extend(junction_stubs(horizon, config));
    for point in horizon.points() {
        let offset_m = metres(point.offset_m);
        let code = match point.kind {
            // STUBs (above).
            PointKind::JunctionTurn { .. } | PointKind::SideRoad { .. } => continue,
            PointKind::Stop => signs.stop,
            PointKind::GiveWay => signs.give_way,
            PointKind::TrafficSignals => signs.traffic_signals,
            PointKind::PedestrianCrossing => signs.pedestrian_crossing,
            PointKind::SpeedBump => signs.speed_bump,
            PointKind::EndOfRoute => signs.end_of_route,
        };
        plan.push(sign(offset_m, Kind::Point, traffic_sign_value(code, 0)));
    }
    plan.sort_by_key(|planned| (planned.offset_m, planned.kind.rank()));
    Ok(plan)
}

/// Pushes `message`, or replaces the message at `*last` if that has the same offset.
fn place(plan: &mut Vec<Planned>, last: &mut Option<usize>, message: Planned) {
    match *last {
        Some(index) if plan[index].offset_m == message.offset_m => plan[index] = message,
        _ => {
            *last = Some(plan.len());
            plan.push(message);
        }
    }
}

/// What changed from the previous segment.
#[derive(Debug, Clone, Copy)]
struct Changes {
    /// Road form or flags or speed limit (a new SEGMENT).
    attributes: bool,
    /// The speed limit (a new speed sign).
    limit: bool,
}

/// Comparison with the previous segment (everything changed for the first).
trait ChangedFrom {
    fn is_none_or_changed(&self, segment: &HorizonSegment, limit: Option<u8>) -> Changes;
}

impl ChangedFrom for Option<(&HorizonSegment, Option<u8>)> {
    fn is_none_or_changed(&self, segment: &HorizonSegment, limit: Option<u8>) -> Changes {
        match self {
            None => Changes {
                attributes: true,
                limit: true,
            },
            Some((previous, previous_limit)) => {
                let limit_changed = *previous_limit != limit;
                Changes {
                    attributes: limit_changed
                        || previous.road_form != segment.road_form
                        || previous.flags != segment.flags,
                    limit: limit_changed,
                }
            }
        }
    }
}

//! What rtdas reads from the content of data messages: SEGMENT attributes, profile spots,
//! traffic signs, and which loss-tracker slot a message type has.

use rtdas_horizon::SegmentFlags;

use crate::message_type::MessageType;
use crate::profile_long::ProfileLong;
use crate::profile_short::ProfileShort;
use crate::profile_type::{ProfileLongType, ProfileShortType};
use crate::provider::mapping::{flag, road_form, traffic_sign_fields};
use crate::reconstruct::build;
use crate::reconstruct::config::ReconstructorConfig;
use crate::reconstruct::path_tree::{SegmentAttributes, Spot};
use crate::segment::Segment;

/// The offset of the first entry.
pub(crate) fn first<V>(entries: &[(i64, V)]) -> Option<i64> {
    entries.first().map(|entry| entry.0)
}

/// The loss-tracker slot of a data type.
#[inline]
pub(crate) fn data_slot(message: MessageType) -> Option<usize> {
    match message {
        MessageType::Segment => Some(0),
        MessageType::Stub => Some(1),
        MessageType::ProfileShort => Some(2),
        MessageType::ProfileLong => Some(3),
        MessageType::Position | MessageType::MetaData => None,
    }
}

/// The attributes of a SEGMENT.
#[inline]
pub(crate) fn segment_attributes(segment: &Segment) -> SegmentAttributes {
    SegmentAttributes {
        road_form: road_form(segment.form_of_way),
        flags: SegmentFlags {
            tunnel: flag(segment.tunnel),
            bridge: flag(segment.bridge),
            built_up_area: flag(segment.built_up_area),
        },
        speed_limit_class: segment.effective_speed_limit,
    }
}

/// Whether a PROFILE SHORT is curvature (`true`) or slope, and its spot 0; `None` for
/// control points and profile types rtdas does not use.
#[inline]
pub(crate) fn profile_spot(profile: &ProfileShort) -> Option<(bool, Spot)> {
    if profile.control_point {
        return None;
    }
    let (curvature, linear) = match profile.profile_type {
        ProfileShortType::Curvature => (true, false),
        ProfileShortType::SlopeStep => (false, false),
        ProfileShortType::SlopeLinear => (false, true),
        _ => return None,
    };
    let value = if curvature {
        profile.curvature_per_m_left_positive()[0]
    } else {
        profile.slope_percent()[0]
    };
    Some((curvature, Spot { value, linear }))
}

/// Spot 1 of a usable PROFILE SHORT.
#[inline]
pub(crate) fn profile_spot1(profile: &ProfileShort) -> Option<Spot> {
    let linear = profile.profile_type == ProfileShortType::SlopeLinear;
    let value = match profile.profile_type {
        ProfileShortType::Curvature => profile.curvature_per_m_left_positive()[1],
        _ => profile.slope_percent()[1],
    };
    Some(Spot { value, linear })
}

/// A PROFILE LONG traffic sign as rtdas reads it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Sign {
    /// A speed limit value byte, `None` for no limit.
    SpeedLimit(Option<u8>),
    /// A point feature's sign-type code.
    Point(u8),
}

/// The sign of a PROFILE LONG, `None` for other types and codes not in the table.
#[inline]
pub(crate) fn sign(profile: &ProfileLong, config: &ReconstructorConfig) -> Option<Sign> {
    if profile.profile_type != ProfileLongType::TrafficSign || profile.control_point {
        return None;
    }
    let (sign_type, value) = traffic_sign_fields(profile.value?);
    let codes = &config.traffic_signs;
    if sign_type == codes.speed_limit {
        return (value > 0).then_some(Sign::SpeedLimit(Some(value)));
    }
    if sign_type == codes.no_speed_limit {
        return Some(Sign::SpeedLimit(None));
    }
    build::point_kind(sign_type, codes).map(|_| Sign::Point(sign_type))
}

//! Layout A of the spec (§2, the deployed layout of the Baidu encoder, the FAW/Hirain TBOX
//! DBC and the Fisker head-unit DBC), as one `const` table per message type.
//!
//! Positions are `W` bits (`FieldSpec::new(name, lsb, len, ..)` is `W[lsb+len-1 : lsb]`);
//! the spec's DBC columns follow from them (`FieldSpec::dbc_start_bit`, checked by tests).

use crate::field::{Coding, FieldSpec, InvalidCodes};
use crate::layout::{
    LaneCountsLayout, Layout, LinkAttributesLayout, MetaDataLayout, PositionLayout,
    ProfileHeaderLayout, ProfileLongLayout, ProfileShortLayout, SegmentLayout, StubLayout,
};

/// `physical = (raw + raw_offset) × numerator / denominator` in `unit`.
const fn linear(raw_offset: i64, numerator: f64, denominator: f64, unit: &'static str) -> Coding {
    Coding::Linear {
        raw_offset,
        numerator,
        denominator,
        unit,
    }
}

/// The 5-bit probabilities: 0..=30 ↔ 0..=100 %.
const PERCENT: Coding = linear(0, 100.0, 30.0, "%");
/// The 8-bit angles: 254 steps per turn.
const DEGREES: Coding = linear(0, 360.0, 254.0, "deg");

// Common header (spec §2.1).
const MESSAGE_TYPE: FieldSpec = FieldSpec::new("message_type", 61, 3, Coding::Enum);
const OFFSET: FieldSpec = FieldSpec::new("offset_m", 48, 13, Coding::Integer).not_available(8191);
const CYC_CNT: FieldSpec = FieldSpec::new("cyc_cnt", 46, 2, Coding::Integer);
const PATH_IDX: FieldSpec = FieldSpec::new("path_idx", 40, 6, Coding::Integer);
const RETR: FieldSpec = FieldSpec::new("retr", 33, 1, Coding::Flag);
const UPDATE: FieldSpec = FieldSpec::new("update", 32, 1, Coding::Flag);

// Fields SEGMENT and STUB share (spec §2.3, §2.4).
const LINK_ATTRIBUTES: LinkAttributesLayout = LinkAttributesLayout {
    relative_probability_percent: FieldSpec::new("relative_probability_percent", 27, 5, PERCENT)
        .not_available(31),
    functional_road_class: FieldSpec::new("functional_road_class", 24, 3, Coding::Integer)
        .not_available(7),
    part_of_calculated_route: FieldSpec::new("part_of_calculated_route", 22, 2, Coding::Enum)
        .not_available(3),
    complex_intersection: FieldSpec::new("complex_intersection", 20, 2, Coding::Enum)
        .not_available(3),
    form_of_way: FieldSpec::new("form_of_way", 16, 4, Coding::Enum)
        .not_available(15)
        .invalid(&[InvalidCodes {
            first: 6,
            last: 7,
            why: "reserved",
        }]),
};
const LANE_COUNTS: LaneCountsLayout = LaneCountsLayout {
    num_lanes_opposite_dir: FieldSpec::new("num_lanes_opposite_dir", 3, 2, Coding::Integer),
    num_lanes_driving_dir: FieldSpec::new("num_lanes_driving_dir", 0, 3, Coding::Integer),
};

// Fields both profiles share (spec §2.5, §2.6).
const PROFILE_HEADER: ProfileHeaderLayout = ProfileHeaderLayout {
    offset_m: OFFSET,
    cyc_cnt: CYC_CNT,
    path_idx: PATH_IDX,
    profile_type: FieldSpec::new("profile_type", 35, 5, Coding::Enum),
    control_point: FieldSpec::new("control_point", 34, 1, Coding::Flag),
    retr: RETR,
    update: UPDATE,
};

/// Layout A: the deployed ADASIS v2 CAN layout (spec §2). All positions \[H\].
pub const LAYOUT_A: Layout = Layout {
    message_type: MESSAGE_TYPE,
    position: PositionLayout {
        offset_m: OFFSET,
        cyc_cnt: CYC_CNT,
        path_idx: PATH_IDX.invalid(&[
            InvalidCodes {
                first: 4,
                last: 6,
                why: "invalid in POSITION",
            },
            InvalidCodes {
                first: 7,
                last: 7,
                why: "reserved",
            },
        ]),
        position_index: FieldSpec::new("position_index", 38, 2, Coding::Integer),
        position_probability_percent: FieldSpec::new(
            "position_probability_percent",
            33,
            5,
            PERCENT,
        )
        .not_available(31),
        position_age_ms: FieldSpec::new("position_age_ms", 24, 9, linear(0, 5.0, 1.0, "ms"))
            .not_available(511),
        reserved: FieldSpec::new("reserved", 23, 1, Coding::Reserved),
        position_confidence: FieldSpec::new("position_confidence", 20, 3, Coding::Integer)
            .not_available(7),
        current_lane: FieldSpec::new("current_lane", 17, 3, Coding::Enum)
            .not_available(7)
            .invalid(&[InvalidCodes {
                first: 6,
                last: 6,
                why: "reserved",
            }]),
        speed_mps: FieldSpec::new("speed_mps", 8, 9, linear(-64, 1.0, 5.0, "m/s"))
            .not_available(511),
        relative_heading_deg: FieldSpec::new("relative_heading_deg", 0, 8, DEGREES)
            .not_available(255)
            .invalid(&[InvalidCodes {
                first: 254,
                last: 254,
                why: "reserved (probably special, spec §2.2)",
            }]),
    },
    segment: SegmentLayout {
        offset_m: OFFSET,
        cyc_cnt: CYC_CNT,
        path_idx: PATH_IDX,
        tunnel: FieldSpec::new("tunnel", 38, 2, Coding::Enum).not_available(3),
        bridge: FieldSpec::new("bridge", 36, 2, Coding::Enum).not_available(3),
        built_up_area: FieldSpec::new("built_up_area", 34, 2, Coding::Enum).not_available(3),
        retr: RETR,
        update: UPDATE,
        link_attributes: LINK_ATTRIBUTES,
        effective_speed_limit: FieldSpec::new("effective_speed_limit", 11, 5, Coding::Integer),
        effective_speed_limit_type: FieldSpec::new(
            "effective_speed_limit_type",
            8,
            3,
            Coding::Enum,
        ),
        reserved: FieldSpec::new("reserved", 7, 1, Coding::Reserved),
        divided_road: FieldSpec::new("divided_road", 5, 2, Coding::Enum).not_available(3),
        lane_counts: LANE_COUNTS,
    },
    stub: StubLayout {
        offset_m: OFFSET,
        cyc_cnt: CYC_CNT,
        path_idx: PATH_IDX,
        sub_path_idx: FieldSpec::new("sub_path_idx", 34, 6, Coding::Enum).invalid(&[
            InvalidCodes {
                first: 1,
                last: 4,
                why: "invalid in STUB",
            },
            InvalidCodes {
                first: 7,
                last: 7,
                why: "reserved",
            },
        ]),
        retr: RETR,
        update: UPDATE,
        link_attributes: LINK_ATTRIBUTES,
        turn_angle_deg: FieldSpec::new("turn_angle_deg", 8, 8, DEGREES).not_available(255),
        last_stub_at_offset: FieldSpec::new("last_stub_at_offset", 7, 1, Coding::Flag),
        right_of_way: FieldSpec::new("right_of_way", 5, 2, Coding::Integer),
        lane_counts: LANE_COUNTS,
    },
    profile_short: ProfileShortLayout {
        header: PROFILE_HEADER,
        accuracy: FieldSpec::new("accuracy", 30, 2, Coding::Integer).not_available(3),
        distance1_m: FieldSpec::new("distance1_m", 20, 10, Coding::Integer).not_available(1023),
        value0: FieldSpec::new("value0", 10, 10, Coding::Integer).not_available(1023),
        value1: FieldSpec::new("value1", 0, 10, Coding::Integer).not_available(1023),
    },
    profile_long: ProfileLongLayout {
        header: PROFILE_HEADER,
        value: FieldSpec::new("value", 0, 32, Coding::Integer).not_available(0xFFFF_FFFF),
    },
    meta_data: MetaDataLayout {
        map_provider: FieldSpec::new("map_provider", 58, 3, Coding::Enum).not_available(7),
        country_code: FieldSpec::new("country_code", 48, 10, Coding::Integer),
        cyc_cnt: CYC_CNT,
        protocol_version_major: FieldSpec::new("protocol_version_major", 44, 2, Coding::Integer),
        protocol_version_minor_sub: FieldSpec::new(
            "protocol_version_minor_sub",
            41,
            3,
            Coding::Integer,
        ),
        hardware_version: FieldSpec::new("hardware_version", 32, 9, Coding::Integer),
        driving_side: FieldSpec::new("driving_side", 31, 1, Coding::Enum),
        region_code: FieldSpec::new("region_code", 16, 15, Coding::Integer),
        map_version_quarter: FieldSpec::new("map_version_quarter", 14, 2, Coding::Enum),
        map_version_year: FieldSpec::new("map_version_year", 8, 6, Coding::Integer)
            .not_available(63),
        reserved: FieldSpec::new("reserved", 5, 3, Coding::Reserved),
        speed_units: FieldSpec::new("speed_units", 4, 1, Coding::Enum),
        protocol_version_minor: FieldSpec::new("protocol_version_minor", 0, 4, Coding::Integer),
    },
};

//! The bit map of every message type as data: one table of [`FieldSpec`]s per message.
//!
//! A vehicle whose DBC moves or resizes fields is another [`Layout`] value, not new code:
//! decoding and encoding read positions, lengths, not-available and invalid codes and scales
//! from the table. Layout A of the spec is [`crate::LAYOUT_A`].

use crate::field::FieldSpec;

/// The bit map of POSITION (type 1).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name (spec §2.2)
pub struct PositionLayout {
    pub offset_m: FieldSpec,
    pub cyc_cnt: FieldSpec,
    pub path_idx: FieldSpec,
    pub position_index: FieldSpec,
    pub position_probability_percent: FieldSpec,
    pub position_age_ms: FieldSpec,
    pub reserved: FieldSpec,
    pub position_confidence: FieldSpec,
    pub current_lane: FieldSpec,
    pub speed_mps: FieldSpec,
    pub relative_heading_deg: FieldSpec,
}

/// The bit map of the link attributes SEGMENT and STUB share, after their `update` flag
/// (spec §2.3, §2.4).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name
pub struct LinkAttributesLayout {
    pub relative_probability_percent: FieldSpec,
    pub functional_road_class: FieldSpec,
    pub part_of_calculated_route: FieldSpec,
    pub complex_intersection: FieldSpec,
    pub form_of_way: FieldSpec,
}

impl LinkAttributesLayout {
    /// The fields, in the order of the typed messages' fields.
    pub(crate) const fn fields(&self) -> [FieldSpec; 5] {
        [
            self.relative_probability_percent,
            self.functional_road_class,
            self.part_of_calculated_route,
            self.complex_intersection,
            self.form_of_way,
        ]
    }
}

/// The bit map of the lane counts SEGMENT and STUB end with (spec §2.3, §2.4).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name
pub struct LaneCountsLayout {
    pub num_lanes_opposite_dir: FieldSpec,
    pub num_lanes_driving_dir: FieldSpec,
}

impl LaneCountsLayout {
    /// The fields, in the order of the typed messages' fields.
    pub(crate) const fn fields(&self) -> [FieldSpec; 2] {
        [self.num_lanes_opposite_dir, self.num_lanes_driving_dir]
    }
}

/// The bit map of the header PROFILE SHORT and PROFILE LONG share, from `offset_m` to
/// `update` (spec §2.5, §2.6).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name
pub struct ProfileHeaderLayout {
    pub offset_m: FieldSpec,
    pub cyc_cnt: FieldSpec,
    pub path_idx: FieldSpec,
    pub profile_type: FieldSpec,
    pub control_point: FieldSpec,
    pub retr: FieldSpec,
    pub update: FieldSpec,
}

impl ProfileHeaderLayout {
    /// The fields, in the order of the typed messages' fields.
    pub(crate) const fn fields(&self) -> [FieldSpec; 7] {
        [
            self.offset_m,
            self.cyc_cnt,
            self.path_idx,
            self.profile_type,
            self.control_point,
            self.retr,
            self.update,
        ]
    }
}

/// The bit map of SEGMENT (type 2).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name (spec §2.3)
pub struct SegmentLayout {
    pub offset_m: FieldSpec,
    pub cyc_cnt: FieldSpec,
    pub path_idx: FieldSpec,
    pub tunnel: FieldSpec,
    pub bridge: FieldSpec,
    pub built_up_area: FieldSpec,
    pub retr: FieldSpec,
    pub update: FieldSpec,
    /// The fields from `relative_probability_percent` to `form_of_way`, shared with STUB.
    pub link_attributes: LinkAttributesLayout,
    pub effective_speed_limit: FieldSpec,
    pub effective_speed_limit_type: FieldSpec,
    pub reserved: FieldSpec,
    pub divided_road: FieldSpec,
    /// The last fields, shared with STUB.
    pub lane_counts: LaneCountsLayout,
}

/// The bit map of STUB (type 3).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name (spec §2.4)
pub struct StubLayout {
    pub offset_m: FieldSpec,
    pub cyc_cnt: FieldSpec,
    pub path_idx: FieldSpec,
    pub sub_path_idx: FieldSpec,
    pub retr: FieldSpec,
    pub update: FieldSpec,
    /// The fields from `relative_probability_percent` to `form_of_way`, shared with
    /// SEGMENT.
    pub link_attributes: LinkAttributesLayout,
    pub turn_angle_deg: FieldSpec,
    pub last_stub_at_offset: FieldSpec,
    pub right_of_way: FieldSpec,
    /// The last fields, shared with SEGMENT.
    pub lane_counts: LaneCountsLayout,
}

/// The bit map of PROFILE SHORT (type 4).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name (spec §2.5)
pub struct ProfileShortLayout {
    /// The fields from `offset_m` to `update`, shared with PROFILE LONG.
    pub header: ProfileHeaderLayout,
    pub accuracy: FieldSpec,
    pub distance1_m: FieldSpec,
    pub value0: FieldSpec,
    pub value1: FieldSpec,
}

/// The bit map of PROFILE LONG (type 5).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name (spec §2.6)
pub struct ProfileLongLayout {
    /// The fields from `offset_m` to `update`, shared with PROFILE SHORT.
    pub header: ProfileHeaderLayout,
    pub value: FieldSpec,
}

/// The bit map of META-DATA (type 6).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)] // every field is the spec field of the same name (spec §2.7)
pub struct MetaDataLayout {
    pub map_provider: FieldSpec,
    pub country_code: FieldSpec,
    pub cyc_cnt: FieldSpec,
    pub protocol_version_major: FieldSpec,
    pub protocol_version_minor_sub: FieldSpec,
    pub hardware_version: FieldSpec,
    pub driving_side: FieldSpec,
    pub region_code: FieldSpec,
    pub map_version_quarter: FieldSpec,
    pub map_version_year: FieldSpec,
    pub reserved: FieldSpec,
    pub speed_units: FieldSpec,
    pub protocol_version_minor: FieldSpec,
}

/// The bit maps of all six message types and the message-type field they share.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    /// The 3-bit message type every message starts with; decoding dispatches on it.
    pub message_type: FieldSpec,
    /// POSITION.
    pub position: PositionLayout,
    /// SEGMENT.
    pub segment: SegmentLayout,
    /// STUB.
    pub stub: StubLayout,
    /// PROFILE SHORT.
    pub profile_short: ProfileShortLayout,
    /// PROFILE LONG.
    pub profile_long: ProfileLongLayout,
    /// META-DATA.
    pub meta_data: MetaDataLayout,
}

impl Layout {
    /// Every message's table, with the message-type field first, in the order of the
    /// typed message's fields: for checks (coverage, overlaps) and DBC export.
    pub fn tables(&self) -> [(crate::MessageType, Vec<FieldSpec>); 6] {
        use crate::MessageType;
        let t = self.message_type;
        let p = &self.position;
        let s = &self.segment;
        let b = &self.stub;
        let ps = &self.profile_short;
        let pl = &self.profile_long;
        let m = &self.meta_data;
        [
            (
                MessageType::Position,
                vec![
                    t,
                    p.offset_m,
                    p.cyc_cnt,
                    p.path_idx,
                    p.position_index,
                    p.position_probability_percent,
                    p.position_age_ms,
                    p.reserved,
                    p.position_confidence,
                    p.current_lane,
                    p.speed_mps,
                    p.relative_heading_deg,
                ],
            ),
            (
                MessageType::Segment,
                [
                    &[
                        t,
                        s.offset_m,
                        s.cyc_cnt,
                        s.path_idx,
                        s.tunnel,
                        s.bridge,
                        s.built_up_area,
                        s.retr,
                        s.update,
                    ][..],
                    &s.link_attributes.fields(),
                    &[
                        s.effective_speed_limit,
                        s.effective_speed_limit_type,
                        s.reserved,
                        s.divided_road,
                    ],
                    &s.lane_counts.fields(),
                ]
                .concat(),
            ),
            (
                MessageType::Stub,
                [
                    &[
                        t,
                        b.offset_m,
                        b.cyc_cnt,
                        b.path_idx,
                        b.sub_path_idx,
                        b.retr,
                        b.update,
                    ][..],
                    &b.link_attributes.fields(),
                    &[b.turn_angle_deg, b.last_stub_at_offset, b.right_of_way],
                    &b.lane_counts.fields(),
                ]
                .concat(),
            ),
            (
                MessageType::ProfileShort,
                [
                    &[t][..],
                    &ps.header.fields(),
                    &[ps.accuracy, ps.distance1_m, ps.value0, ps.value1],
                ]
                .concat(),
            ),
            (
                MessageType::ProfileLong,
                [&[t][..], &pl.header.fields(), &[pl.value]].concat(),
            ),
            (
                MessageType::MetaData,
                vec![
                    t,
                    m.map_provider,
                    m.country_code,
                    m.cyc_cnt,
                    m.protocol_version_major,
                    m.protocol_version_minor_sub,
                    m.hardware_version,
                    m.driving_side,
                    m.region_code,
                    m.map_version_quarter,
                    m.map_version_year,
                    m.reserved,
                    m.speed_units,
                    m.protocol_version_minor,
                ],
            ),
        ]
    }
}

//! SEGMENT (type 2): attributes of a path from an offset on (spec §2.3).

use serde::Serialize;

use crate::codec::{Reader, Writer};
use crate::codes::{EffectiveSpeedLimitType, FormOfWay, TriState};
use crate::error::{DecodeError, EncodeError};
use crate::layout::SegmentLayout;
use crate::link_fields::{with_link_fields, write_tri_state, LinkFields};

/// A decoded SEGMENT message: attributes valid from `offset_m` on `path_idx` until the next
/// SEGMENT of that path. Not-available codes are `None`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Segment {
    /// Start of the attributes on `path_idx`, m (0..=8190, cyclic).
    pub offset_m: Option<u16>,
    /// Cyclic counter of SEGMENT messages, 0..=3.
    pub cyc_cnt: u8,
    /// Path index, 0..=63 (8..=63 paths; 4 "ADASIS v2 Mini": only the current link).
    pub path_idx: u8,
    /// In a tunnel.
    pub tunnel: Option<TriState>,
    /// On a bridge.
    pub bridge: Option<TriState>,
    /// In a built-up area.
    pub built_up_area: Option<TriState>,
    /// The message repeats one sent before.
    pub retr: bool,
    /// The message revises one sent before.
    pub update: bool,
    /// Probability of this path, percent (0..=100 in steps of 100/30 %).
    pub relative_probability_percent: Option<f64>,
    /// Functional road class, 0 unknown, 1 (most important) ..= 6.
    pub functional_road_class: Option<u8>,
    /// On the active route.
    pub part_of_calculated_route: Option<TriState>,
    /// Part of a complex intersection.
    pub complex_intersection: Option<TriState>,
    /// Form of way.
    pub form_of_way: Option<FormOfWay>,
    /// Effective speed limit as its raw 5-bit class code, 0..=31, **not** km/h: the code
    /// table is unverified (spec §4.1 \[L\]), the unit is META-DATA `speed_units`.
    pub effective_speed_limit: u8,
    /// Kind of the effective speed limit.
    pub effective_speed_limit_type: EffectiveSpeedLimitType,
    /// Carriageways divided.
    pub divided_road: Option<TriState>,
    /// Lanes in the opposite direction, raw 0..=3 (code meanings \[L\]).
    pub num_lanes_opposite_dir: u8,
    /// Lanes in the driving direction, raw 0..=7 (code meanings \[L\]).
    pub num_lanes_driving_dir: u8,
}

impl Segment {
    pub(crate) fn read(reader: &Reader, layout: &SegmentLayout) -> Result<Self, DecodeError> {
        // In wire order, so that an error names the first invalid field.
        let tri = |spec| reader.optional_code(spec, TriState::from_code);
        let mut link_fields = LinkFields::default();
        let offset_m = reader.optional(&layout.offset_m)?.map(|raw| raw as u16);
        let cyc_cnt = reader.integer(&layout.cyc_cnt)? as u8;
        let path_idx = reader.integer(&layout.path_idx)? as u8;
        let tunnel = tri(&layout.tunnel)?;
        let bridge = tri(&layout.bridge)?;
        let built_up_area = tri(&layout.built_up_area)?;
        let retr = reader.flag(&layout.retr);
        let update = reader.flag(&layout.update);
        link_fields.read_attributes(reader, &layout.link_attributes)?;
        let effective_speed_limit = reader.integer(&layout.effective_speed_limit)? as u8;
        let effective_speed_limit_type = reader.code(
            &layout.effective_speed_limit_type,
            EffectiveSpeedLimitType::from_code,
        )?;
        let divided_road = tri(&layout.divided_road)?;
        link_fields.read_lane_counts(reader, &layout.lane_counts)?;
        Ok(with_link_fields!(
            Segment {
                offset_m,
                cyc_cnt,
                path_idx,
                tunnel,
                bridge,
                built_up_area,
                retr,
                update,
                effective_speed_limit,
                effective_speed_limit_type,
                divided_road,
            },
            link_fields
        ))
    }

    pub(crate) fn write(
        &self,
        writer: &mut Writer,
        layout: &SegmentLayout,
    ) -> Result<(), EncodeError> {
        let link_fields = with_link_fields!(LinkFields {}, self);
        writer.optional(&layout.offset_m, self.offset_m.map(u64::from))?;
        writer.integer(&layout.cyc_cnt, u64::from(self.cyc_cnt))?;
        writer.integer(&layout.path_idx, u64::from(self.path_idx))?;
        write_tri_state(writer, &layout.tunnel, self.tunnel)?;
        write_tri_state(writer, &layout.bridge, self.bridge)?;
        write_tri_state(writer, &layout.built_up_area, self.built_up_area)?;
        writer.flag(&layout.retr, self.retr);
        writer.flag(&layout.update, self.update);
        link_fields.write_attributes(writer, &layout.link_attributes)?;
        writer.integer(
            &layout.effective_speed_limit,
            u64::from(self.effective_speed_limit),
        )?;
        writer.code(
            &layout.effective_speed_limit_type,
            self.effective_speed_limit_type,
            self.effective_speed_limit_type.code(),
            EffectiveSpeedLimitType::from_code,
        )?;
        write_tri_state(writer, &layout.divided_road, self.divided_road)?;
        link_fields.write_lane_counts(writer, &layout.lane_counts)
    }
}

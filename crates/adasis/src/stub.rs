//! STUB (type 3): a branch of a path at an offset, starting a sub-path (spec §2.4).

use serde::Serialize;

use crate::codec::{Reader, Writer};
use crate::codes::{FormOfWay, TriState};
use crate::error::{DecodeError, EncodeError};
use crate::layout::StubLayout;
use crate::link_fields::{with_link_fields, LinkFields};
use crate::path_codes::SubPath;

/// A decoded STUB message. Not-available codes are `None`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Stub {
    /// The branch point on the parent path, m (0..=8190, cyclic).
    pub offset_m: Option<u16>,
    /// Cyclic counter of STUB messages, 0..=3.
    pub cyc_cnt: u8,
    /// The parent path, 0..=63.
    pub path_idx: u8,
    /// The path the branch starts, or a special code.
    pub sub_path_idx: SubPath,
    /// The message repeats one sent before.
    pub retr: bool,
    /// The message revises one sent before.
    pub update: bool,
    /// Probability of taking the branch, percent (0..=100 in steps of 100/30 %; 0 means not
    /// allowed).
    pub relative_probability_percent: Option<f64>,
    /// Functional road class of the branch, 0 unknown, 1 (most important) ..= 6.
    pub functional_road_class: Option<u8>,
    /// The branch is on the active route.
    pub part_of_calculated_route: Option<TriState>,
    /// Part of a complex intersection.
    pub complex_intersection: Option<TriState>,
    /// Form of way of the branch.
    pub form_of_way: Option<FormOfWay>,
    /// Turn angle into the branch, degrees (0..=360 in steps of 360/254 °); the reference
    /// and sense are unconfirmed (spec \[L\]: likely clockwise from the parent's direction).
    pub turn_angle_deg: Option<f64>,
    /// This is the last STUB sent for this offset (the intersection is complete).
    pub last_stub_at_offset: bool,
    /// Right of way, raw 0..=3 (code meanings \[L\]).
    pub right_of_way: u8,
    /// Lanes in the opposite direction, raw 0..=3.
    pub num_lanes_opposite_dir: u8,
    /// Lanes in the driving direction, raw 0..=7.
    pub num_lanes_driving_dir: u8,
}

impl Stub {
    pub(crate) fn read(reader: &Reader, layout: &StubLayout) -> Result<Self, DecodeError> {
        // In wire order, so that an error names the first invalid field.
        let mut link_fields = LinkFields::default();
        let offset_m = reader.optional(&layout.offset_m)?.map(|raw| raw as u16);
        let cyc_cnt = reader.integer(&layout.cyc_cnt)? as u8;
        let path_idx = reader.integer(&layout.path_idx)? as u8;
        let sub_path_idx = reader.code(&layout.sub_path_idx, SubPath::from_code)?;
        let retr = reader.flag(&layout.retr);
        let update = reader.flag(&layout.update);
        link_fields.read_attributes(reader, &layout.link_attributes)?;
        let turn_angle_deg = reader.linear(&layout.turn_angle_deg)?;
        let last_stub_at_offset = reader.flag(&layout.last_stub_at_offset);
        let right_of_way = reader.integer(&layout.right_of_way)? as u8;
        link_fields.read_lane_counts(reader, &layout.lane_counts)?;
        Ok(with_link_fields!(
            Stub {
                offset_m,
                cyc_cnt,
                path_idx,
                sub_path_idx,
                retr,
                update,
                turn_angle_deg,
                last_stub_at_offset,
                right_of_way,
            },
            link_fields
        ))
    }

    pub(crate) fn write(
        &self,
        writer: &mut Writer,
        layout: &StubLayout,
    ) -> Result<(), EncodeError> {
        let link_fields = with_link_fields!(LinkFields {}, self);
        writer.optional(&layout.offset_m, self.offset_m.map(u64::from))?;
        writer.integer(&layout.cyc_cnt, u64::from(self.cyc_cnt))?;
        writer.integer(&layout.path_idx, u64::from(self.path_idx))?;
        writer.code(
            &layout.sub_path_idx,
            self.sub_path_idx,
            self.sub_path_idx.code(),
            SubPath::from_code,
        )?;
        writer.flag(&layout.retr, self.retr);
        writer.flag(&layout.update, self.update);
        link_fields.write_attributes(writer, &layout.link_attributes)?;
        writer.linear(&layout.turn_angle_deg, self.turn_angle_deg)?;
        writer.flag(&layout.last_stub_at_offset, self.last_stub_at_offset);
        writer.integer(&layout.right_of_way, u64::from(self.right_of_way))?;
        link_fields.write_lane_counts(writer, &layout.lane_counts)
    }
}

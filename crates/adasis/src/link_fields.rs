//! The fields SEGMENT and STUB share (spec §2.3, §2.4): the link attributes after the
//! `update` flag, from the relative probability to the form of way, and the lane counts
//! both messages end with. Read and written here for both.

use crate::codec::{Reader, Writer};
use crate::codes::{FormOfWay, TriState};
use crate::error::{DecodeError, EncodeError};
use crate::field::FieldSpec;
use crate::layout::{LaneCountsLayout, LinkAttributesLayout};

/// The fields SEGMENT and STUB share, under their names in both messages (see
/// [`crate::Segment`] and [`crate::Stub`] for what they mean in each).
///
/// On the wire they are two groups with each message's own fields between them, read and
/// written in that order: the link attributes, then the lane counts.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct LinkFields {
    /// Probability of the path or of taking the branch, percent (0..=100 in steps of
    /// 100/30 %).
    pub(crate) relative_probability_percent: Option<f64>,
    /// Functional road class, 0 unknown, 1 (most important) ..= 6.
    pub(crate) functional_road_class: Option<u8>,
    /// On the active route.
    pub(crate) part_of_calculated_route: Option<TriState>,
    /// Part of a complex intersection.
    pub(crate) complex_intersection: Option<TriState>,
    /// Form of way.
    pub(crate) form_of_way: Option<FormOfWay>,
    /// Lanes in the opposite direction, raw 0..=3.
    pub(crate) num_lanes_opposite_dir: u8,
    /// Lanes in the driving direction, raw 0..=7.
    pub(crate) num_lanes_driving_dir: u8,
}

impl LinkFields {
    /// Reads the link attributes; the lane counts stay as they are.
    #[inline]
    pub(crate) fn read_attributes(
        &mut self,
        reader: &Reader,
        layout: &LinkAttributesLayout,
    ) -> Result<(), DecodeError> {
        let tri = |spec| reader.optional_code(spec, TriState::from_code);
        self.relative_probability_percent = reader.linear(&layout.relative_probability_percent)?;
        self.functional_road_class = reader
            .optional(&layout.functional_road_class)?
            .map(|raw| raw as u8);
        self.part_of_calculated_route = tri(&layout.part_of_calculated_route)?;
        self.complex_intersection = tri(&layout.complex_intersection)?;
        self.form_of_way = reader.optional_code(&layout.form_of_way, FormOfWay::from_code)?;
        Ok(())
    }

    /// Reads the lane counts; the link attributes stay as they are.
    #[inline]
    pub(crate) fn read_lane_counts(
        &mut self,
        reader: &Reader,
        layout: &LaneCountsLayout,
    ) -> Result<(), DecodeError> {
        self.num_lanes_opposite_dir = reader.integer(&layout.num_lanes_opposite_dir)? as u8;
        self.num_lanes_driving_dir = reader.integer(&layout.num_lanes_driving_dir)? as u8;
        Ok(())
    }

    /// Writes the link attributes.
    #[inline]
    pub(crate) fn write_attributes(
        &self,
        writer: &mut Writer,
        layout: &LinkAttributesLayout,
    ) -> Result<(), EncodeError> {
        writer.linear(
            &layout.relative_probability_percent,
            self.relative_probability_percent,
        )?;
        writer.optional(
            &layout.functional_road_class,
            self.functional_road_class.map(u64::from),
        )?;
        write_tri_state(
            writer,
            &layout.part_of_calculated_route,
            self.part_of_calculated_route,
        )?;
        write_tri_state(
            writer,
            &layout.complex_intersection,
            self.complex_intersection,
        )?;
        writer.optional_code(
            &layout.form_of_way,
            self.form_of_way,
            |form| form.code(),
            FormOfWay::from_code,
        )
    }

    /// Writes the lane counts.
    #[inline]
    pub(crate) fn write_lane_counts(
        &self,
        writer: &mut Writer,
        layout: &LaneCountsLayout,
    ) -> Result<(), EncodeError> {
        writer.integer(
            &layout.num_lanes_opposite_dir,
            u64::from(self.num_lanes_opposite_dir),
        )?;
        writer.integer(
            &layout.num_lanes_driving_dir,
            u64::from(self.num_lanes_driving_dir),
        )
    }
}

/// Writes a yes/no attribute; `None` writes the not-available code. For SEGMENT's own
/// attributes too.
pub(crate) fn write_tri_state(
    writer: &mut Writer,
    spec: &FieldSpec,
    value: Option<TriState>,
) -> Result<(), EncodeError> {
    writer.optional_code(spec, value, |tri| tri.code(), TriState::from_code)
}

/// [`crate::shared_fields::with_fields!`] with the [`LinkFields`]: a SEGMENT or STUB from
/// its own fields and the shared ones, or `LinkFields {}` from a SEGMENT or STUB.
macro_rules! with_link_fields {
    ($target:ident { $($own:tt)* }, $source:ident) => {
        $crate::shared_fields::with_fields!(
            $target { $($own)* },
            $source,
            [
                relative_probability_percent, functional_road_class, part_of_calculated_route,
                complex_intersection, form_of_way, num_lanes_opposite_dir, num_lanes_driving_dir,
            ]
        )
    };
}

pub(crate) use with_link_fields;

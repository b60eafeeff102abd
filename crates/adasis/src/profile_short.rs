//! PROFILE SHORT (type 4): two 10-bit profile spots (spec §2.5).

use serde::Serialize;

use crate::codec::{Reader, Writer};
use crate::curvature;
use crate::error::{DecodeError, EncodeError};
use crate::layout::ProfileShortLayout;
use crate::profile_header::{with_profile_header, ProfileHeader};
use crate::profile_type::ProfileShortType;
use crate::slope;

/// A decoded PROFILE SHORT message: spot 0 at `offset_m`, spot 1 at `offset_m +
/// distance1_m`. Values are raw 10-bit codes whose meaning depends on `profile_type`; the
/// accessors convert curvature and slope. Not-available codes are `None`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProfileShort {
    /// Position of spot 0 on `path_idx`, m (0..=8190, cyclic).
    pub offset_m: Option<u16>,
    /// Cyclic counter of PROFILE SHORT messages, 0..=3.
    pub cyc_cnt: u8,
    /// Path index, 0..=63.
    pub path_idx: u8,
    /// What the values are.
    pub profile_type: ProfileShortType,
    /// The spots are control points, not samples.
    pub control_point: bool,
    /// The message repeats one sent before.
    pub retr: bool,
    /// The message revises one sent before.
    pub update: bool,
    /// Accuracy class 0..=2; `None` for code 3, unknown.
    pub accuracy: Option<u8>,
    /// Distance from spot 0 to spot 1, m (0..=1022); `None`: only spot 0.
    pub distance1_m: Option<u16>,
    /// Raw value at spot 0, 0..=1022.
    pub value0: Option<u16>,
    /// Raw value at spot 1, 0..=1022.
    pub value1: Option<u16>,
}

impl ProfileShort {
    /// The raw values of spots 0 and 1 converted by `convert` if the type is `wanted`.
    fn spots(
        &self,
        wanted: &[ProfileShortType],
        convert: fn(u16) -> Option<f64>,
    ) -> [Option<f64>; 2] {
        if !wanted.contains(&self.profile_type) {
            return [None, None];
        }
        [self.value0.and_then(convert), self.value1.and_then(convert)]
    }

    /// Curvature at spots 0 and 1, 1/m, **positive for a right-hand curve** (the wire sense,
    /// spec §4.4); `None` unless this is a curvature profile with the value available.
    pub fn curvature_per_m_right_positive(&self) -> [Option<f64>; 2] {
        self.spots(
            &[ProfileShortType::Curvature],
            curvature::curvature_per_m_right_positive,
        )
    }

    /// Curvature at spots 0 and 1, 1/m, **positive for a left-hand curve** (rtdas's horizon
    /// sense); `None` unless this is a curvature profile with the value available.
    pub fn curvature_per_m_left_positive(&self) -> [Option<f64>; 2] {
        self.spots(
            &[ProfileShortType::Curvature],
            curvature::curvature_per_m_left_positive,
        )
    }

    /// Slope at spots 0 and 1, percent (uphill positive, assumed); `None` unless this is a
    /// slope profile (step or linear) with the value available.
    pub fn slope_percent(&self) -> [Option<f64>; 2] {
        self.spots(
            &[ProfileShortType::SlopeStep, ProfileShortType::SlopeLinear],
            slope::slope_percent,
        )
    }

    pub(crate) fn read(reader: &Reader, layout: &ProfileShortLayout) -> Result<Self, DecodeError> {
        let header = ProfileHeader::read(reader, &layout.header, ProfileShortType::from_code)?;
        let ten = |spec| reader.optional(spec).map(|raw| raw.map(|raw| raw as u16));
        Ok(with_profile_header!(
            ProfileShort {
                accuracy: reader.optional(&layout.accuracy)?.map(|raw| raw as u8),
                distance1_m: ten(&layout.distance1_m)?,
                value0: ten(&layout.value0)?,
                value1: ten(&layout.value1)?,
            },
            header
        ))
    }

    pub(crate) fn write(
        &self,
        writer: &mut Writer,
        layout: &ProfileShortLayout,
    ) -> Result<(), EncodeError> {
        with_profile_header!(ProfileHeader {}, self).write(
            writer,
            &layout.header,
            ProfileShortType::code,
            ProfileShortType::from_code,
        )?;
        writer.optional(&layout.accuracy, self.accuracy.map(u64::from))?;
        writer.optional(&layout.distance1_m, self.distance1_m.map(u64::from))?;
        writer.optional(&layout.value0, self.value0.map(u64::from))?;
        writer.optional(&layout.value1, self.value1.map(u64::from))
    }
}

//! PROFILE LONG (type 5): one 32-bit profile spot (spec §2.6).

use serde::Serialize;

use crate::codec::{Reader, Writer};
use crate::error::{DecodeError, EncodeError};
use crate::layout::ProfileLongLayout;
use crate::profile_header::{with_profile_header, ProfileHeader};
use crate::profile_type::ProfileLongType;

/// A decoded PROFILE LONG message. The value is the raw 32-bit word whose meaning depends on
/// `profile_type` (spec §4.3, mostly \[L\]). Not-available codes are `None`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProfileLong {
    /// Position of the spot on `path_idx`, m (0..=8190, cyclic).
    pub offset_m: Option<u16>,
    /// Cyclic counter of PROFILE LONG messages, 0..=3.
    pub cyc_cnt: u8,
    /// Path index, 0..=63.
    pub path_idx: u8,
    /// What the value is.
    pub profile_type: ProfileLongType,
    /// The spot is a control point, not a sample.
    pub control_point: bool,
    /// The message repeats one sent before.
    pub retr: bool,
    /// The message revises one sent before.
    pub update: bool,
    /// Raw value, 0..=0xFFFF_FFFE.
    pub value: Option<u32>,
}

impl ProfileLong {
    pub(crate) fn read(reader: &Reader, layout: &ProfileLongLayout) -> Result<Self, DecodeError> {
        let header = ProfileHeader::read(reader, &layout.header, ProfileLongType::from_code)?;
        Ok(with_profile_header!(
            ProfileLong {
                value: reader.optional(&layout.value)?.map(|raw| raw as u32),
            },
            header
        ))
    }

    pub(crate) fn write(
        &self,
        writer: &mut Writer,
        layout: &ProfileLongLayout,
    ) -> Result<(), EncodeError> {
        with_profile_header!(ProfileHeader {}, self).write(
            writer,
            &layout.header,
            ProfileLongType::code,
            ProfileLongType::from_code,
        )?;
        writer.optional(&layout.value, self.value.map(u64::from))
    }
}

//! The fields PROFILE SHORT and PROFILE LONG start with (spec §2.5, §2.6): the common
//! header, the profile type and the control-point flag. Read and written here for both.

use std::fmt::Debug;

use crate::codec::{Reader, Writer};
use crate::error::{DecodeError, EncodeError};
use crate::layout::ProfileHeaderLayout;

/// The header of a profile message, under its names in both messages (see
/// [`crate::ProfileShort`] and [`crate::ProfileLong`]); `T` is the message's profile type,
/// [`crate::ProfileShortType`] or [`crate::ProfileLongType`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ProfileHeader<T> {
    /// Position of the (first) spot on `path_idx`, m (0..=8190, cyclic).
    pub(crate) offset_m: Option<u16>,
    /// Cyclic counter of the message type, 0..=3.
    pub(crate) cyc_cnt: u8,
    /// Path index, 0..=63.
    pub(crate) path_idx: u8,
    /// What the values are.
    pub(crate) profile_type: T,
    /// The spots are control points, not samples.
    pub(crate) control_point: bool,
    /// The message repeats one sent before.
    pub(crate) retr: bool,
    /// The message revises one sent before.
    pub(crate) update: bool,
}

impl<T: Copy + PartialEq + Debug> ProfileHeader<T> {
    /// Reads the header; `type_of_code` is the profile type's `from_code`.
    #[inline]
    pub(crate) fn read(
        reader: &Reader,
        layout: &ProfileHeaderLayout,
        type_of_code: fn(u64) -> Option<T>,
    ) -> Result<Self, DecodeError> {
        Ok(ProfileHeader {
            offset_m: reader.optional(&layout.offset_m)?.map(|raw| raw as u16),
            cyc_cnt: reader.integer(&layout.cyc_cnt)? as u8,
            path_idx: reader.integer(&layout.path_idx)? as u8,
            profile_type: reader.code(&layout.profile_type, type_of_code)?,
            control_point: reader.flag(&layout.control_point),
            retr: reader.flag(&layout.retr),
            update: reader.flag(&layout.update),
        })
    }

    /// Writes the header; `code_of_type` and `type_of_code` are the profile type's `code`
    /// and `from_code`.
    #[inline]
    pub(crate) fn write(
        &self,
        writer: &mut Writer,
        layout: &ProfileHeaderLayout,
        code_of_type: fn(T) -> u64,
        type_of_code: fn(u64) -> Option<T>,
    ) -> Result<(), EncodeError> {
        writer.optional(&layout.offset_m, self.offset_m.map(u64::from))?;
        writer.integer(&layout.cyc_cnt, u64::from(self.cyc_cnt))?;
        writer.integer(&layout.path_idx, u64::from(self.path_idx))?;
        writer.code(
            &layout.profile_type,
            self.profile_type,
            code_of_type(self.profile_type),
            type_of_code,
        )?;
        writer.flag(&layout.control_point, self.control_point);
        writer.flag(&layout.retr, self.retr);
        writer.flag(&layout.update, self.update);
        Ok(())
    }
}

/// [`crate::shared_fields::with_fields!`] with the [`ProfileHeader`]: a profile message
/// from its own fields and the header, or `ProfileHeader {}` from a profile message.
macro_rules! with_profile_header {
    ($target:ident { $($own:tt)* }, $source:ident) => {
        $crate::shared_fields::with_fields!(
            $target { $($own)* },
            $source,
            [offset_m, cyc_cnt, path_idx, profile_type, control_point, retr, update]
        )
    };
}

pub(crate) use with_profile_header;

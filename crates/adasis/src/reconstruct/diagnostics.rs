//! What the reconstructor has seen: counts of frames, faults and repairs (serialisable for
//! logs and reports).

use serde::Serialize;

use crate::message_type::MessageType;

/// One count per message type.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct PerType {
    /// POSITION.
    pub position: u64,
    /// SEGMENT.
    pub segment: u64,
    /// STUB.
    pub stub: u64,
    /// PROFILE SHORT.
    pub profile_short: u64,
    /// PROFILE LONG.
    pub profile_long: u64,
    /// META-DATA.
    pub meta_data: u64,
}

impl PerType {
    /// The count of `message`, mutable.
    #[inline]
    pub fn slot(&mut self, message: MessageType) -> &mut u64 {
        match message {
            MessageType::Position => &mut self.position,
            MessageType::Segment => &mut self.segment,
            MessageType::Stub => &mut self.stub,
            MessageType::ProfileShort => &mut self.profile_short,
            MessageType::ProfileLong => &mut self.profile_long,
            MessageType::MetaData => &mut self.meta_data,
        }
    }

    /// The count of `message`.
    pub fn get(&self, message: MessageType) -> u64 {
        match message {
            MessageType::Position => self.position,
            MessageType::Segment => self.segment,
            MessageType::Stub => self.stub,
            MessageType::ProfileShort => self.profile_short,
            MessageType::ProfileLong => self.profile_long,
            MessageType::MetaData => self.meta_data,
        }
    }

    /// The sum over all types.
    pub fn total(&self) -> u64 {
        MessageType::ALL
            .iter()
            .map(|&message| self.get(message))
            .sum()
    }
}

/// Frames that did not decode, by kind.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct DecodeErrors {
    /// Message type 0 (system-specific) or 7 (reserved).
    pub unsupported_type: u64,
    /// A field with an invalid or reserved code.
    pub invalid_code: u64,
}

/// The reconstructor's counters.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct Diagnostics {
    /// Every frame pushed.
    pub frames: u64,
    /// Frames decoded, by type.
    pub decoded: PerType,
    /// Frames that did not decode.
    pub decode_errors: DecodeErrors,
    /// Frames missing by the cyclic counters, by type (net of late arrivals).
    pub counter_gaps: PerType,
    /// Repeats of the last frame of a type (the same word), ignored.
    pub duplicates: PerType,
    /// Frames that arrived after a later one of their type (reordered), used.
    pub out_of_order: PerType,
    /// Data frames with the Retr flag.
    pub retransmissions: u64,
    /// Retransmissions that brought data not held (a loss repaired).
    pub retransmissions_filled: u64,
    /// Retransmissions that differed from the data held (which they replaced).
    pub retransmissions_corrected: u64,
    /// Data frames with the Update flag.
    pub updates: u64,
    /// Times POSITION stopped for longer than the stale limit.
    pub stale_episodes: u64,
    /// POSITIONs saying the vehicle is on no path (PathIdx 0..=3) or without an offset.
    pub positions_off_path: u64,
    /// POSITIONs of a candidate other than index 0, ignored.
    pub position_candidates_ignored: u64,
    /// Backward jumps of the vehicle on its path (over 50 m): the tree was reset.
    pub position_jumps: u64,
    /// Data frames without an offset (8191), ignored.
    pub offsets_not_available: u64,
    /// Data frames of content rtdas does not use (other profile types, control points,
    /// sign types not in the table, STUBs of SubPathIdx 0, paths 0..=7), ignored.
    pub ignored: u64,
    /// Data frames received before any POSITION that did not fit the pending buffer.
    pub pending_dropped: u64,
    /// Paths created.
    pub paths_created: u64,
    /// Paths removed (unreachable, passed, reused indices, resets).
    pub paths_removed: u64,
    /// Holes opened by counter gaps of data types.
    pub holes_opened: u64,
    /// Holes closed by retransmission or passed.
    pub holes_closed: u64,
}

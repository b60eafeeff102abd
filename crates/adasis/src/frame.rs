//! A CAN frame as the codec sees it: an identifier and an 8-byte payload (no IO).

use std::fmt;

use serde::{Deserialize, Serialize};

/// A CAN identifier: 11-bit standard or 29-bit extended. ADASIS v2 dispatches on the
/// in-band message type, not on the identifier (several types may share one id).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CanId {
    /// 11-bit identifier, 0..=0x7FF.
    Standard(u16),
    /// 29-bit identifier, 0..=0x1FFF_FFFF.
    Extended(u32),
}

impl CanId {
    /// A standard identifier, `None` above 0x7FF.
    pub const fn standard(id: u16) -> Option<Self> {
        if id <= 0x7FF {
            Some(CanId::Standard(id))
        } else {
            None
        }
    }

    /// An extended identifier, `None` above 0x1FFF_FFFF.
    pub const fn extended(id: u32) -> Option<Self> {
        if id <= 0x1FFF_FFFF {
            Some(CanId::Extended(id))
        } else {
            None
        }
    }

    /// The numeric identifier.
    pub const fn raw(self) -> u32 {
        match self {
            CanId::Standard(id) => id as u32,
            CanId::Extended(id) => id,
        }
    }
}

impl fmt::Display for CanId {
    /// As can-utils writes it: 3 hex digits for standard, 8 for extended.
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CanId::Standard(id) => write!(formatter, "{id:03X}"),
            CanId::Extended(id) => write!(formatter, "{id:08X}"),
        }
    }
}

/// One CAN frame carrying one ADASIS v2 message.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Frame {
    /// The frame's identifier.
    pub id: CanId,
    /// The 8 data bytes, in wire order.
    pub payload: [u8; 8],
}

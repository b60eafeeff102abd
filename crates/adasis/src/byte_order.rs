//! The byte order of a bus: how the 8 payload bytes form the 64-bit message word.

use serde::{Deserialize, Serialize};

/// How the 8 bytes of a CAN payload form the 64-bit ADASIS word `W` (spec §1).
///
/// Both occur in production, so it is a per-bus setting. Field positions (`W[hi:lo]`) are the
/// same in both orders; only the mapping of `W` to bytes differs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ByteOrder {
    /// Motorola (big-endian): byte 0 holds `W[63:56]`, the message type is in byte 0.
    /// DBC signals are `start|len@0+` with the start bit naming the field's MSB.
    Motorola,
    /// Intel (little-endian): byte 7 holds `W[63:56]`, byte 0 holds `W[7:0]`.
    /// DBC signals are `start|len@1+` with the start bit naming the field's LSB.
    Intel,
}

impl ByteOrder {
    /// The 64-bit word `W` of a payload.
    #[inline]
    pub const fn word(self, payload: &[u8; 8]) -> u64 {
        match self {
            ByteOrder::Motorola => u64::from_be_bytes(*payload),
            ByteOrder::Intel => u64::from_le_bytes(*payload),
        }
    }

    /// The payload that carries the 64-bit word `W`.
    #[inline]
    pub const fn payload(self, word: u64) -> [u8; 8] {
        match self {
            ByteOrder::Motorola => word.to_be_bytes(),
            ByteOrder::Intel => word.to_le_bytes(),
        }
    }
}

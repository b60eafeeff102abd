//! Where a DBC signal sits in a classical CAN frame and how its bits read: start bit,
//! length, byte order, sign, factor and offset (no IO, no DBC text: the CLI reads the file).
//!
//! # Bit numbering
//!
//! DBC numbers the bits of a frame byte by byte: bit `8 b + i` is bit `i` (0 the least
//! significant) of data byte `b` (0 the first on the wire).
//!
//! * Intel (little-endian, `start|length@1`): the start bit is the signal's least
//!   significant bit; the signal runs up through bits `start .. start + length`, so from
//!   one byte into the *next* one.
//! * Motorola (big-endian, `start|length@0`): the start bit is the signal's most
//!   significant bit; going to less significant bits the numbering runs down within a
//!   byte and then jumps to bit 7 of the next byte (DBC's sawtooth: from bit 8 the next
//!   bit is 23).
//!
//! Both read as one shift of a 64-bit word, as the ADASIS codec reads its messages: the
//! 8 bytes (zero-padded) taken little-endian for Intel and big-endian for Motorola, in
//! which DBC bit `8 b + i` is word bit `8 b + i` (Intel) or `8 (7 - b) + i` (Motorola).

use rtdas_adasis::ByteOrder;
use thiserror::Error;

/// Bytes of a classical CAN frame, at most.
const FRAME_BYTES: u8 = 8;

/// A signal as a DBC declares it (`SG_ name : start|length@order sign (factor,offset)`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignalSpec {
    /// The DBC start bit: the least significant bit for Intel, the most significant for
    /// Motorola, in DBC's numbering (byte × 8 + bit within the byte).
    pub start_bit: u64,
    /// Length, bits (1 to 64).
    pub length_bits: u64,
    /// Intel (`@1`) or Motorola (`@0`).
    pub byte_order: ByteOrder,
    /// Two's complement (`-`) or unsigned (`+`).
    pub signed: bool,
    /// Physical units per raw step: `physical = raw × factor + offset`.
    pub factor: f64,
    /// Physical value of raw 0, in the signal's unit.
    pub offset: f64,
}

/// A validated [`SignalSpec`]: it fits its frame and its scale is finite.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SignalLayout {
    spec: SignalSpec,
    /// Bit of the 64-bit word (see the module documentation) holding the signal's least
    /// significant bit.
    word_lsb: u32,
    /// Data bytes a frame must carry to hold the whole signal.
    bytes_needed: u8,
}

/// Why a [`SignalSpec`] cannot be read from its frame.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LayoutError {
    /// A length of 0 or above 64 bits.
    #[error("length {length_bits} bits: a signal has 1 to 64 bits")]
    Length {
        /// The declared length, bits.
        length_bits: u64,
    },
    /// The signal's bits run past the end of the frame.
    #[error(
        "start bit {start_bit}, {length_bits} bits, {order}: the signal runs past the end of \
         the {frame_bytes}-byte frame (it needs {needed})",
        order = order_name(*byte_order),
        needed = bytes_needed_text(*bytes_needed)
    )]
    OutsideFrame {
        /// The DBC start bit.
        start_bit: u64,
        /// The length, bits.
        length_bits: u64,
        /// The byte order.
        byte_order: ByteOrder,
        /// The frame's length, bytes (the message's DLC in the DBC, at most 8).
        frame_bytes: u8,
        /// The bytes the signal would need, `None` when it runs past any classical frame.
        bytes_needed: Option<u8>,
    },
    /// A frame longer than 8 bytes (CAN FD).
    #[error("{frame_bytes}-byte frame: only classical CAN frames (at most 8 bytes) are read")]
    FrameLength {
        /// The message's declared length, bytes.
        frame_bytes: u64,
    },
    /// A factor of 0 or a factor or offset that is not finite.
    #[error(
        "factor {factor}, offset {offset}: the factor must be a finite number other than 0 \
         and the offset finite"
    )]
    Scale {
        /// The declared factor.
        factor: f64,
        /// The declared offset.
        offset: f64,
    },
}

/// A frame with fewer data bytes than its signal needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Error)]
#[error("the frame carries {data_bytes} of the {bytes_needed} data bytes the signal needs")]
pub struct ShortFrame {
    /// The frame's data bytes.
    pub data_bytes: usize,
    /// The bytes the signal needs.
    pub bytes_needed: u8,
}

fn order_name(order: ByteOrder) -> &'static str {
    match order {
        ByteOrder::Intel => "Intel (little-endian, @1)",
        ByteOrder::Motorola => "Motorola (big-endian, @0)",
    }
}

fn bytes_needed_text(bytes_needed: Option<u8>) -> String {
    match bytes_needed {
        Some(bytes) => format!("{bytes} bytes"),
        None => "more than 8 bytes".to_owned(),
    }
}

impl SignalLayout {
    /// Checks `spec` against a frame of `frame_bytes` data bytes (the message's length in
    /// the DBC, 0 to 8).
    pub fn new(spec: SignalSpec, frame_bytes: u64) -> Result<Self, LayoutError> {
        if frame_bytes > u64::from(FRAME_BYTES) {
            return Err(LayoutError::FrameLength { frame_bytes });
        }
        let frame_bytes = frame_bytes as u8;
        let SignalSpec {
            start_bit,
            length_bits,
            byte_order,
            ..
        } = spec;
        if !(1..=64).contains(&length_bits) {
            return Err(LayoutError::Length { length_bits });
        }
        if !(spec.factor.is_finite() && spec.factor != 0.0 && spec.offset.is_finite()) {
            return Err(LayoutError::Scale {
                factor: spec.factor,
                offset: spec.offset,
            });
        }
        let outside = |bytes_needed| LayoutError::OutsideFrame {
            start_bit,
            length_bits,
            byte_order,
            frame_bytes,
            bytes_needed,
        };
        if start_bit >= 64 {
            return Err(outside(None));
        }
        // Word bits of the signal's least and most significant bits.
        let (word_lsb, word_msb) = match byte_order {
            ByteOrder::Intel => (start_bit, start_bit + length_bits - 1),
            ByteOrder::Motorola => {
                let msb = 8 * (7 - start_bit / 8) + start_bit % 8;
                let Some(lsb) = (msb + 1).checked_sub(length_bits) else {
                    return Err(outside(None));
                };
                (lsb, msb)
            }
        };
        if word_msb >= 64 {
            return Err(outside(None));
        }
        // The data byte farthest from byte 0 that the signal touches, plus one.
        let bytes_needed = match byte_order {
            ByteOrder::Intel => word_msb / 8 + 1,
            ByteOrder::Motorola => 8 - word_lsb / 8,
        } as u8;
        if bytes_needed > frame_bytes {
            return Err(outside(Some(bytes_needed)));
        }
        Ok(SignalLayout {
            spec,
            word_lsb: word_lsb as u32,
            bytes_needed,
        })
    }

    /// The signal as declared.
    pub fn spec(&self) -> &SignalSpec {
        &self.spec
    }

    /// Data bytes a frame must carry to hold the whole signal (1 to 8).
    pub fn bytes_needed(&self) -> u8 {
        self.bytes_needed
    }

    /// The signal's raw bits in `data` (a frame's data bytes), right-aligned.
    pub fn raw_bits(&self, data: &[u8]) -> Result<u64, ShortFrame> {
        if data.len() < usize::from(self.bytes_needed) {
            return Err(ShortFrame {
                data_bytes: data.len(),
                bytes_needed: self.bytes_needed,
            });
        }
        let mut payload = [0u8; 8];
        let used = data.len().min(payload.len());
        payload[..used].copy_from_slice(&data[..used]);
        let word = self.spec.byte_order.word(&payload);
        let mask = u64::MAX >> (64 - self.spec.length_bits);
        Ok((word >> self.word_lsb) & mask)
    }

    /// The signal's raw value in `data`: its bits, sign-extended if the signal is signed.
    pub fn raw_value(&self, data: &[u8]) -> Result<i128, ShortFrame> {
        let bits = self.raw_bits(data)?;
        let length = self.spec.length_bits as u32;
        Ok(if self.spec.signed && bits >> (length - 1) == 1 {
            i128::from(bits) - (1i128 << length)
        } else {
            i128::from(bits)
        })
    }

    /// The physical value in `data`, `raw × factor + offset`, in the signal's unit.
    pub fn value(&self, data: &[u8]) -> Result<f64, ShortFrame> {
        Ok(self.physical(self.raw_value(data)?))
    }

    /// The physical value of the raw value `raw`, `raw × factor + offset`.
    pub fn physical(&self, raw: i128) -> f64 {
        raw as f64 * self.spec.factor + self.spec.offset
    }
}

//! One field of a message's bit map ([`FieldSpec`]) and the generic bit extractor and
//! inserter over the 64-bit message word.

use crate::byte_order::ByteOrder;

/// How a field's raw code becomes a value of the typed message.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Coding {
    /// A plain integer: a count, an index, metres, a version number.
    Integer,
    /// A one-bit flag (0 = false, 1 = true).
    Flag,
    /// A coded value; the typed message maps each code to an enumeration variant.
    Enum,
    /// A scaled value: `physical = (raw + raw_offset) × numerator / denominator`, in
    /// `unit`. The scale is a ratio of integers (`100 / 30` %, `360 / 254` °, `1 / 5` m/s)
    /// so that a code reads as the correctly rounded value of its exact rational meaning:
    /// speed code 164 is 20 m/s, not 20.000000000000004.
    Linear {
        /// The raw code of physical 0 is `-raw_offset`.
        raw_offset: i64,
        /// Numerator of the physical units per raw step (an integer, exact in `f64`).
        numerator: f64,
        /// Denominator of the physical units per raw step (an integer, exact in `f64`).
        denominator: f64,
        /// Unit of the physical value, e.g. `"m/s"`.
        unit: &'static str,
    },
    /// Bits the sender sets to 0 and the receiver ignores.
    Reserved,
}

/// A range of raw codes a field must not carry, with the reason decode errors give.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct InvalidCodes {
    /// First invalid raw code.
    pub first: u64,
    /// Last invalid raw code (inclusive).
    pub last: u64,
    /// Why, e.g. `"reserved"`.
    pub why: &'static str,
}

/// One field of a message's bit map: where it sits in the 64-bit word `W` and how its raw
/// code reads.
///
/// Positions are in `W` bits (spec §1.1): the field is `W[lsb + len - 1 : lsb]`, the same for
/// both byte orders; [`FieldSpec::dbc_start_bit`] gives the DBC start bit of either order.
/// Built with `const` functions that check the position at compile time, so a layout is a
/// `const` table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldSpec {
    name: &'static str,
    lsb: u8,
    len: u8,
    signed: bool,
    coding: Coding,
    not_available: Option<u64>,
    invalid: &'static [InvalidCodes],
}

impl FieldSpec {
    /// An unsigned field `W[lsb + len - 1 : lsb]` named `name` (the typed message's field
    /// name, with its unit). Panics (at compile time in a `const`) unless `1 <= len` and
    /// `lsb + len <= 64`.
    pub const fn new(name: &'static str, lsb: u8, len: u8, coding: Coding) -> Self {
        assert!(
            len >= 1 && lsb as u32 + len as u32 <= 64,
            "field outside the 64-bit word"
        );
        FieldSpec {
            name,
            lsb,
            len,
            signed: false,
            coding,
            not_available: None,
            invalid: &[],
        }
    }

    /// This field as a two's-complement signed field.
    pub const fn signed(mut self) -> Self {
        self.signed = true;
        self
    }

    /// This field with the raw code that means "not available".
    pub const fn not_available(mut self, raw: u64) -> Self {
        assert!(
            raw <= self.max_raw(),
            "not-available code does not fit the field"
        );
        self.not_available = Some(raw);
        self
    }

    /// This field with raw codes that are invalid or reserved.
    pub const fn invalid(mut self, codes: &'static [InvalidCodes]) -> Self {
        self.invalid = codes;
        self
    }

    /// The field's name, as in the typed message and its JSON (`speed_mps`).
    pub const fn name(&self) -> &'static str {
        self.name
    }

    /// `W` bit of the field's least significant bit (= the DBC Intel start bit).
    pub const fn lsb(&self) -> u8 {
        self.lsb
    }

    /// `W` bit of the field's most significant bit.
    pub const fn msb(&self) -> u8 {
        self.lsb + self.len - 1
    }

    /// Length of the field, bits.
    pub const fn len_bits(&self) -> u8 {
        self.len
    }

    /// Whether the raw bits are two's complement.
    pub const fn is_signed(&self) -> bool {
        self.signed
    }

    /// How the raw code reads.
    pub const fn coding(&self) -> Coding {
        self.coding
    }

    /// The raw code meaning "not available", if the field has one.
    pub const fn not_available_code(&self) -> Option<u64> {
        self.not_available
    }

    /// The invalid or reserved raw codes.
    pub const fn invalid_codes(&self) -> &'static [InvalidCodes] {
        self.invalid
    }

    /// The largest raw bit pattern, `2^len - 1`.
    pub const fn max_raw(&self) -> u64 {
        u64::MAX >> (64 - self.len as u32)
    }

    /// The field's bits in `W`.
    pub const fn mask(&self) -> u64 {
        self.max_raw() << self.lsb
    }

    /// The Vector DBC start bit of this field for a bus of `order`: the LSB position for
    /// Intel (`start|len@1+`), the MSB position in DBC's byte-wise numbering (byte × 8 + bit
    /// in byte, byte 0 first on the wire) for Motorola (`start|len@0+`).
    pub const fn dbc_start_bit(&self, order: ByteOrder) -> u8 {
        match order {
            ByteOrder::Intel => self.lsb,
            ByteOrder::Motorola => {
                let msb = self.msb();
                (7 - msb / 8) * 8 + msb % 8
            }
        }
    }

    /// The raw bits of this field in the word `W`.
    #[inline]
    pub const fn extract(&self, word: u64) -> u64 {
        (word >> self.lsb) & self.max_raw()
    }

    /// The raw value of this field in `W`, sign-extended if the field is signed.
    #[inline]
    pub const fn extract_value(&self, word: u64) -> i128 {
        let raw = self.extract(word);
        if self.signed && raw >> (self.len - 1) == 1 {
            raw as i128 - (1i128 << self.len)
        } else {
            raw as i128
        }
    }

    /// `W` with this field set to the raw bits `raw`, or `None` if `raw` does not fit.
    #[inline]
    pub const fn insert(&self, word: u64, raw: u64) -> Option<u64> {
        if raw > self.max_raw() {
            return None;
        }
        Some((word & !self.mask()) | (raw << self.lsb))
    }

    /// The raw bits that carry `value` (two's complement if signed), or `None` if it does
    /// not fit the field.
    pub const fn raw_of(&self, value: i128) -> Option<u64> {
        let (low, high) = self.value_range();
        if value < low || value > high {
            return None;
        }
        Some((value as u64) & self.max_raw())
    }

    /// The smallest and largest value the field's bits can hold.
    pub const fn value_range(&self) -> (i128, i128) {
        if self.signed {
            let half = 1i128 << (self.len - 1);
            (-half, half - 1)
        } else {
            (0, self.max_raw() as i128)
        }
    }

    /// Reads this field from a payload of a bus of `order`.
    #[inline]
    pub const fn read(&self, payload: &[u8; 8], order: ByteOrder) -> u64 {
        self.extract(order.word(payload))
    }

    /// Writes the raw bits `raw` into a payload of a bus of `order`; `None` (and the payload
    /// unchanged) if `raw` does not fit.
    pub fn write(&self, payload: &mut [u8; 8], order: ByteOrder, raw: u64) -> Option<()> {
        let word = self.insert(order.word(payload), raw)?;
        *payload = order.payload(word);
        Some(())
    }

    /// Why `raw` is invalid for this field, if it is.
    #[inline]
    pub fn invalid_reason(&self, raw: u64) -> Option<&'static str> {
        self.invalid
            .iter()
            .find(|codes| codes.first <= raw && raw <= codes.last)
            .map(|codes| codes.why)
    }
}

//! Field-level reading and writing of the 64-bit word, driven by [`FieldSpec`]s: invalid
//! codes, not-available codes, scaling and range checks in one place for every message.

use std::fmt::{Debug, Display};

use crate::error::{DecodeError, EncodeError};
use crate::field::{Coding, FieldSpec};
use crate::message_type::MessageType;

/// Rounds a physical value for messages (`89.20000000000002` reads `89.2`).
fn tidy(value: f64) -> f64 {
    (value * 1e6).round() / 1e6
}

/// The scale of a linear field (the identity for any other coding).
#[derive(Clone, Copy)]
struct Scale {
    raw_offset: i64,
    numerator: f64,
    denominator: f64,
    unit: &'static str,
}

impl Scale {
    fn of(spec: &FieldSpec) -> Scale {
        match spec.coding() {
            Coding::Linear {
                raw_offset,
                numerator,
                denominator,
                unit,
            } => Scale {
                raw_offset,
                numerator,
                denominator,
                unit,
            },
            _ => Scale {
                raw_offset: 0,
                numerator: 1.0,
                denominator: 1.0,
                unit: "",
            },
        }
    }

    /// The physical value of a (sign-extended) code: one rounding, in the division.
    fn physical(self, value: i128) -> f64 {
        (value + i128::from(self.raw_offset)) as f64 * self.numerator / self.denominator
    }

    /// The nearest code of a physical value, unclamped.
    fn steps(self, physical: f64) -> f64 {
        (physical * self.denominator / self.numerator).round() - self.raw_offset as f64
    }
}

/// Whether `raw` is a code carrying a value: neither not-available nor invalid.
fn is_value_code(spec: &FieldSpec, raw: u64) -> bool {
    spec.not_available_code() != Some(raw) && spec.invalid_reason(raw).is_none()
}

/// The smallest and largest values (sign-extended) of codes that carry a value.
fn valid_value_range(spec: &FieldSpec) -> (i128, i128) {
    let (mut low, mut high) = spec.value_range();
    while low < high && !spec.raw_of(low).is_some_and(|raw| is_value_code(spec, raw)) {
        low += 1;
    }
    while high > low
        && !spec
            .raw_of(high)
            .is_some_and(|raw| is_value_code(spec, raw))
    {
        high -= 1;
    }
    (low, high)
}

/// Reads the fields of one message from its word.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Reader {
    pub(crate) word: u64,
    pub(crate) message: MessageType,
}

impl Reader {
    /// The raw bits, rejected if the layout marks them invalid.
    #[inline]
    fn raw(&self, spec: &FieldSpec) -> Result<u64, DecodeError> {
        let raw = spec.extract(self.word);
        match spec.invalid_reason(raw) {
            None => Ok(raw),
            Some(problem) => Err(DecodeError::InvalidCode {
                message: self.message,
                field: spec.name(),
                raw,
                problem,
            }),
        }
    }

    /// An integer field without a not-available code.
    #[inline]
    pub(crate) fn integer(&self, spec: &FieldSpec) -> Result<u64, DecodeError> {
        self.raw(spec)
    }

    /// An integer field; the not-available code reads `None`.
    #[inline]
    pub(crate) fn optional(&self, spec: &FieldSpec) -> Result<Option<u64>, DecodeError> {
        let raw = self.raw(spec)?;
        Ok((spec.not_available_code() != Some(raw)).then_some(raw))
    }

    /// A one-bit flag.
    #[inline]
    pub(crate) fn flag(&self, spec: &FieldSpec) -> bool {
        spec.extract(self.word) != 0
    }

    /// A linear field in its physical unit; the not-available code reads `None`.
    #[inline]
    pub(crate) fn linear(&self, spec: &FieldSpec) -> Result<Option<f64>, DecodeError> {
        let raw = self.raw(spec)?;
        if spec.not_available_code() == Some(raw) {
            return Ok(None);
        }
        Ok(Some(
            Scale::of(spec).physical(spec.extract_value(self.word)),
        ))
    }

    /// A coded field read through `from_code`; a code it does not know is an error.
    #[inline]
    pub(crate) fn code<T>(
        &self,
        spec: &FieldSpec,
        from_code: fn(u64) -> Option<T>,
    ) -> Result<T, DecodeError> {
        let raw = self.raw(spec)?;
        from_code(raw).ok_or(DecodeError::InvalidCode {
            message: self.message,
            field: spec.name(),
            raw,
            problem: "not a defined code",
        })
    }

    /// A coded field whose not-available code reads `None`.
    #[inline]
    pub(crate) fn optional_code<T>(
        &self,
        spec: &FieldSpec,
        from_code: fn(u64) -> Option<T>,
    ) -> Result<Option<T>, DecodeError> {
        if spec.not_available_code() == Some(spec.extract(self.word)) {
            return Ok(None);
        }
        self.code(spec, from_code).map(Some)
    }
}

/// Writes the fields of one message into a word.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Writer {
    pub(crate) word: u64,
    pub(crate) message: MessageType,
}

impl Writer {
    /// A writer for `message` with all bits 0.
    pub(crate) fn new(message: MessageType) -> Self {
        Writer { word: 0, message }
    }

    /// An error for `spec` with the offending `value`.
    pub(crate) fn error(
        &self,
        spec: &FieldSpec,
        value: impl Display,
        problem: String,
    ) -> EncodeError {
        EncodeError::Value {
            message: self.message,
            field: spec.name(),
            value: value.to_string(),
            problem,
        }
    }

    fn put(&mut self, spec: &FieldSpec, raw: u64) {
        // Callers have checked that `raw` fits; a bug would leave the word unchanged.
        self.word = spec.insert(self.word, raw).unwrap_or(self.word);
    }

    /// An integer field without a not-available code (or with `value` a real value).
    pub(crate) fn integer(&mut self, spec: &FieldSpec, value: u64) -> Result<(), EncodeError> {
        let raw = spec.raw_of(i128::from(value));
        match raw {
            Some(raw) if is_value_code(spec, raw) => {
                self.put(spec, raw);
                Ok(())
            }
            Some(raw) if spec.not_available_code() == Some(raw) => Err(self.error(
                spec,
                value,
                "is the not-available code; give none (null) instead".to_owned(),
            )),
            Some(raw) => {
                let why = spec.invalid_reason(raw).unwrap_or("invalid");
                Err(self.error(spec, value, format!("is {why}")))
            }
            None => {
                let (low, high) = valid_value_range(spec);
                Err(self.error(spec, value, format!("out of range {low}..={high}")))
            }
        }
    }

    /// An integer field; `None` writes the not-available code.
    pub(crate) fn optional(
        &mut self,
        spec: &FieldSpec,
        value: Option<u64>,
    ) -> Result<(), EncodeError> {
        match (value, spec.not_available_code()) {
            (Some(value), _) => self.integer(spec, value),
            (None, Some(raw)) => {
                self.put(spec, raw);
                Ok(())
            }
            (None, None) => Err(self.error(
                spec,
                "none",
                "the field has no not-available code".to_owned(),
            )),
        }
    }

    /// A one-bit flag.
    pub(crate) fn flag(&mut self, spec: &FieldSpec, value: bool) {
        self.put(spec, u64::from(value));
    }

    /// An enumeration value: its `code` must fit the field and read back as `value`
    /// (`PositionPath::Path(3)` does not: code 3 is `NotCalibrated`).
    pub(crate) fn code<T: PartialEq + Debug>(
        &mut self,
        spec: &FieldSpec,
        value: T,
        code: u64,
        from_code: fn(u64) -> Option<T>,
    ) -> Result<(), EncodeError> {
        let fits = spec.raw_of(i128::from(code)).is_some() && is_value_code(spec, code);
        if fits && from_code(code).as_ref() == Some(&value) {
            self.put(spec, code);
            Ok(())
        } else {
            Err(self.error(
                spec,
                format!("{value:?}"),
                format!("has no code in this field (code {code} is not {value:?})"),
            ))
        }
    }

    /// An optional enumeration value; `None` writes the not-available code.
    pub(crate) fn optional_code<T: PartialEq + Debug>(
        &mut self,
        spec: &FieldSpec,
        value: Option<T>,
        code: fn(&T) -> u64,
        from_code: fn(u64) -> Option<T>,
    ) -> Result<(), EncodeError> {
        match value {
            Some(value) => {
                let raw = code(&value);
                self.code(spec, value, raw, from_code)
            }
            None => self.optional(spec, None),
        }
    }

    /// A linear field, rounded to the nearest step; `None` writes the not-available code.
    pub(crate) fn linear(
        &mut self,
        spec: &FieldSpec,
        value: Option<f64>,
    ) -> Result<(), EncodeError> {
        let Some(value) = value else {
            return self.optional(spec, None);
        };
        let scale = Scale::of(spec);
        let (low, high) = valid_value_range(spec);
        if !value.is_finite() {
            return Err(self.error(spec, value, "is not a finite number".to_owned()));
        }
        let steps = scale.steps(value);
        let raw = (steps >= low as f64 && steps <= high as f64)
            .then(|| spec.raw_of(steps as i128))
            .flatten()
            .filter(|&raw| is_value_code(spec, raw));
        match raw {
            Some(raw) => {
                self.put(spec, raw);
                Ok(())
            }
            None => {
                let low = tidy(scale.physical(low));
                let high = tidy(scale.physical(high));
                let unit = scale.unit;
                Err(self.error(
                    spec,
                    value,
                    format!("out of range {low}..={high} {unit}")
                        .trim_end()
                        .to_owned(),
                ))
            }
        }
    }
}

//! Why a provider could not be built or stepped.

use thiserror::Error;

use crate::error::EncodeError;

/// A provider error: the route or a vehicle state cannot be expressed on the wire.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ProviderError {
    /// A segment's speed limit does not fit the sign's value byte (1..=254 in the
    /// configured speed units).
    #[error("segments[{segment}].speed_limit = {limit_mps} m/s does not fit a traffic-sign value (1..=254 in the configured units)")]
    SpeedLimit {
        /// Index of the segment in the route horizon.
        segment: usize,
        /// The limit, m/s.
        limit_mps: f64,
    },
    /// A planned message did not encode (a bug or a configuration out of range).
    #[error("message at route offset {offset_m} m: {source}")]
    Encode {
        /// Route offset of the message, m.
        offset_m: i64,
        /// The codec's error.
        source: EncodeError,
    },
    /// A vehicle state with a number that is not finite, or time going backwards.
    #[error("vehicle state {field} = {value}: {problem}")]
    State {
        /// `time_s`, `offset_m` or `speed_mps`.
        field: &'static str,
        /// The value given.
        value: f64,
        /// What is wrong.
        problem: &'static str,
    },
    /// A configuration value out of range.
    #[error("provider config {key} = {value}: {problem}")]
    Config {
        /// The key.
        key: &'static str,
        /// The value given.
        value: String,
        /// What is wrong.
        problem: &'static str,
    },
}

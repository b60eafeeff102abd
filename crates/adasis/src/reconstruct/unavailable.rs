//! Why there is no horizon: no horizon rather than a wrong one.

use thiserror::Error;

use crate::path_codes::PositionPath;

/// Why [`crate::reconstruct::Reconstructor::path_horizon`] gives no horizon.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Unavailable {
    /// No POSITION has been received.
    #[error("no POSITION received yet")]
    NoPosition,
    /// No META-DATA yet and the configuration requires one.
    #[error("no META-DATA received yet (required by the configuration)")]
    NoMetaData,
    /// The last POSITION is too old.
    #[error("stale: no POSITION for {silent_s:.2} s (limit {limit_s} s)")]
    Stale {
        /// Time since the last POSITION, s.
        silent_s: f64,
        /// The configured limit, s.
        limit_s: f64,
    },
    /// The provider says the vehicle is on no path (PathIdx 0..=3) or gives no offset.
    #[error("the vehicle is on no path: {status:?}")]
    OffPath {
        /// The POSITION's path code.
        status: PositionPath,
    },
    /// The vehicle's path has no data.
    #[error("no data for the vehicle's path {path_idx}")]
    UnknownPath {
        /// The path index.
        path_idx: u8,
    },
    /// What is in force at the vehicle is not known (joined late, data not yet received).
    #[error("path {path_idx}: no {what} in force at the vehicle (offset {vehicle_offset_m} m)")]
    Incomplete {
        /// The path index.
        path_idx: u8,
        /// What is missing: `segment`, `curvature`, `slope` or `speed limit`.
        what: &'static str,
        /// The vehicle's offset, m.
        vehicle_offset_m: i64,
    },
    /// Frames were lost where the horizon would start, and no retransmission has repaired
    /// it yet.
    #[error("frames lost from offset {hole_offset_m} m, at or behind the vehicle ({vehicle_offset_m} m)")]
    DataLost {
        /// Where the data may be incomplete from, m.
        hole_offset_m: i64,
        /// The vehicle's offset, m.
        vehicle_offset_m: i64,
    },
    /// The known road ahead is too short and does not end at the end of the route.
    #[error("only {ahead_m:.0} m known ahead of the vehicle (at least {required_m} m needed)")]
    TooShort {
        /// Known road ahead of the vehicle, m.
        ahead_m: f64,
        /// The configured minimum, m.
        required_m: f64,
    },
    /// The data did not make a valid horizon (e.g. a slope beyond ±40 %).
    #[error("inconsistent data: {problem}")]
    Inconsistent {
        /// What the horizon validation said.
        problem: String,
    },
}

//! The reconstructor's settings: a plain struct with defaults (serde, unknown keys rejected).

use serde::{Deserialize, Serialize};

use crate::byte_order::ByteOrder;
use crate::codes::SpeedUnits;
use crate::provider::mapping::{SpeedLimitClasses, TrafficSignCodes};

/// How values between two spots of a profile are read.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Interpolation {
    /// A spot's value holds until the next spot.
    Step,
    /// Linear between consecutive spots (a horizon segment takes the value at its middle).
    Linear,
}

/// Where speed limits come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedLimitCarrier {
    /// PROFILE LONG traffic signs of [`TrafficSignCodes::speed_limit`] (exact, rtdas's
    /// provider sends them).
    TrafficSign,
    /// SEGMENT EffectiveSpeedLimit classes through [`SpeedLimitClasses`] (spec §4.1 \[L\]).
    SegmentClass,
}

/// Everything a [`crate::reconstruct::Reconstructor`] can be told.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ReconstructorConfig {
    /// Byte order of the bus.
    pub byte_order: ByteOrder,
    /// No POSITION for longer than this makes the horizon stale, s.
    pub stale_after_s: f64,
    /// Road kept behind the vehicle, m.
    pub trailing_length_m: f64,
    /// The horizon's start moves in steps of this, m (so that it does not change at every
    /// POSITION: the revision changes only with content).
    pub start_step_m: f64,
    /// Wire offsets are unwrapped into `[vehicle − unwrap_behind_m, vehicle −
    /// unwrap_behind_m + 8191)` m, the vehicle extrapolated to the frame's time: data
    /// further behind than this cannot be told from data 8191 m further ahead. Must exceed
    /// how far behind the vehicle the provider's messages in force start (its
    /// retransmissions re-send them; rtdas's provider: 1.5 × `max_spot_spacing_m` = 120 m),
    /// and the provider's horizon must stay below `8191 − unwrap_behind_m` (8031 m).
    pub unwrap_behind_m: f64,
    /// A horizon shorter than this ahead of the vehicle (and not ending at the end of the
    /// route) is unavailable, m.
    pub min_ahead_m: f64,
    /// A frame arriving this long after the gap that missed it is late, not lost, s.
    pub reorder_window_s: f64,
    /// Speed units until a META-DATA arrives.
    pub default_speed_units: SpeedUnits,
    /// Give no horizon before a META-DATA has arrived.
    pub require_meta_data: bool,
    /// Curvature between spots.
    pub curvature_interpolation: Interpolation,
    /// Where speed limits come from.
    pub speed_limit_carrier: SpeedLimitCarrier,
    /// PROFILE LONG traffic-sign codes (must match the provider's).
    pub traffic_signs: TrafficSignCodes,
    /// SEGMENT EffectiveSpeedLimit code table.
    pub speed_limit_classes: SpeedLimitClasses,
    /// Data frames kept until the first POSITION allows unwrapping their offsets.
    pub pending_capacity: usize,
}

impl Default for ReconstructorConfig {
    fn default() -> Self {
        ReconstructorConfig {
            byte_order: ByteOrder::Motorola,
            stale_after_s: 2.0,
            trailing_length_m: 40.0,
            start_step_m: 40.0,
            unwrap_behind_m: 160.0,
            min_ahead_m: 300.0,
            reorder_window_s: 0.1,
            default_speed_units: SpeedUnits::Kmh,
            require_meta_data: false,
            curvature_interpolation: Interpolation::Step,
            speed_limit_carrier: SpeedLimitCarrier::TrafficSign,
            traffic_signs: TrafficSignCodes::default(),
            speed_limit_classes: SpeedLimitClasses::default(),
            pending_capacity: 4096,
        }
    }
}

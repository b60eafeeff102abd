//! The vehicle's own speed from its CAN bus: one DBC signal of one message, decoded from
//! each frame of that message into m/s, with the plausibility checks that keep a bad
//! sample away from the advisor (no IO: the CLI reads the DBC file and the frames).
//!
//! A sample is not used when its raw value is one of the signal's value codes (the DBC's
//! `VAL_` entries, such as `8191 "Not available"`: a raw value with a meaning of its own is
//! not a speed), when it is not a number, below `-NEGATIVE_TOLERANCE_MPS` (a signed signal
//! of a car reversing, or a layout read wrong) or above `MAX_PLAUSIBLE_SPEED_MPS` (typically
//! a "signal not available" code the DBC does not list, such as all ones). Slightly
//! negative readings around standstill count as 0.

use std::fmt;

use rtdas_adasis::CanId;
use thiserror::Error;

use crate::signal_layout::{ShortFrame, SignalLayout};

/// Readings down to this far below 0 are taken as standstill (0 m/s), m/s.
pub const NEGATIVE_TOLERANCE_MPS: f64 = 0.1;

/// Readings above this are not a road vehicle's speed, m/s (360 km/h).
pub const MAX_PLAUSIBLE_SPEED_MPS: f64 = 100.0;

/// The units a speed signal may be in (the DBC's unit string, case-insensitive).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpeedUnit {
    /// `km/h` or `kph`.
    KilometresPerHour,
    /// `m/s`.
    MetresPerSecond,
    /// `mph` (international mile per hour, exactly 0.44704 m/s).
    MilesPerHour,
}

/// A unit string that is not a speed unit rtdas converts.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("unit \"{unit}\" is not a speed unit rtdas converts (km/h, kph, m/s or mph, any case)")]
pub struct UnitError {
    /// The unit as given.
    pub unit: String,
}

impl SpeedUnit {
    /// The unit named `unit` (surrounding spaces ignored, any case).
    pub fn parse(unit: &str) -> Result<Self, UnitError> {
        match unit.trim().to_ascii_lowercase().as_str() {
            "km/h" | "kph" => Ok(SpeedUnit::KilometresPerHour),
            "m/s" => Ok(SpeedUnit::MetresPerSecond),
            "mph" => Ok(SpeedUnit::MilesPerHour),
            _ => Err(UnitError {
                unit: unit.to_owned(),
            }),
        }
    }

    /// `value` in this unit as m/s.
    pub fn to_mps(self, value: f64) -> f64 {
        match self {
            // Divided, not multiplied by 1/3.6, so that 36 km/h is exactly 10 m/s.
            SpeedUnit::KilometresPerHour => value / 3.6,
            SpeedUnit::MetresPerSecond => value,
            SpeedUnit::MilesPerHour => value * 0.44704,
        }
    }
}

impl fmt::Display for SpeedUnit {
    /// `km/h`, `m/s` or `mph`.
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        formatter.write_str(match self {
            SpeedUnit::KilometresPerHour => "km/h",
            SpeedUnit::MetresPerSecond => "m/s",
            SpeedUnit::MilesPerHour => "mph",
        })
    }
}

/// Why a frame of the speed message gave no speed sample.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpeedFrameError {
    /// The frame is too short for the signal (the DBC does not describe this bus).
    #[error(transparent)]
    Short(#[from] ShortFrame),
    /// The raw value is one of the signal's value codes; the sample is not used.
    #[error("raw value {raw} is the DBC's code \"{description}\" (VAL_), not a speed")]
    Coded {
        /// The raw value.
        raw: i128,
        /// The code's description in the DBC.
        description: String,
    },
    /// The decoded value is not a plausible speed; the sample is not used.
    #[error("decoded speed {value} {unit} ({speed_mps:.3} m/s) is {problem}")]
    Implausible {
        /// The physical value, in the signal's unit.
        value: f64,
        /// The signal's unit.
        unit: SpeedUnit,
        /// The value in m/s.
        speed_mps: f64,
        /// What is wrong with it.
        problem: &'static str,
    },
}

/// A raw value with a meaning of its own (a DBC `VAL_` entry of the signal).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ValueCode {
    /// The raw value (sign-extended for a signed signal).
    pub raw: i128,
    /// What it means.
    pub description: String,
}

/// The vehicle speed signal: the CAN id of its message, where the signal sits in the
/// frame, its unit and its value codes.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedSignal {
    id: CanId,
    layout: SignalLayout,
    unit: SpeedUnit,
    codes: Vec<ValueCode>,
}

impl SpeedSignal {
    /// The signal `layout` in `unit`, carried by frames with identifier `id`, with no value
    /// codes.
    pub fn new(id: CanId, layout: SignalLayout, unit: SpeedUnit) -> Self {
        SpeedSignal {
            id,
            layout,
            unit,
            codes: Vec::new(),
        }
    }

    /// The same signal with `codes`: raw values that are not speeds.
    pub fn with_codes(self, codes: Vec<ValueCode>) -> Self {
        SpeedSignal { codes, ..self }
    }

    /// Its value codes.
    pub fn codes(&self) -> &[ValueCode] {
        &self.codes
    }

    /// The identifier of the frames that carry it.
    pub fn id(&self) -> CanId {
        self.id
    }

    /// Where it sits in the frame.
    pub fn layout(&self) -> &SignalLayout {
        &self.layout
    }

    /// Its unit.
    pub fn unit(&self) -> SpeedUnit {
        self.unit
    }

    /// The speed in `data` (the data bytes of a frame with [`SpeedSignal::id`]), m/s:
    /// readings from [`NEGATIVE_TOLERANCE_MPS`] below 0 up to 0 are 0; a value code, a
    /// reading below that, above [`MAX_PLAUSIBLE_SPEED_MPS`] or not a number, an error and
    /// no sample.
    pub fn speed_mps(&self, data: &[u8]) -> Result<f64, SpeedFrameError> {
        let raw = self.layout.raw_value(data)?;
        if let Some(code) = self.codes.iter().find(|code| code.raw == raw) {
            return Err(SpeedFrameError::Coded {
                raw,
                description: code.description.clone(),
            });
        }
        let value = self.layout.physical(raw);
        let speed_mps = self.unit.to_mps(value);
        let implausible = |problem| SpeedFrameError::Implausible {
            value,
            unit: self.unit,
            speed_mps,
            problem,
        };
        if speed_mps.is_nan() {
            Err(implausible("not a number"))
        } else if speed_mps < -NEGATIVE_TOLERANCE_MPS {
            Err(implausible("negative (below -0.1 m/s)"))
        } else if speed_mps > MAX_PLAUSIBLE_SPEED_MPS {
            Err(implausible("above 100 m/s (360 km/h), not a road speed"))
        } else {
            Ok(speed_mps.max(0.0))
        }
    }
}

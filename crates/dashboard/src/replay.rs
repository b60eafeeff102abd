//! The replay model: a drive as the driver display plays it back, a header with the road
//! ahead (what the horizon strip draws) and timestamped samples (where the vehicle was,
//! how fast, and what the advisor said then). Serialised as JSON lines
//! ([`crate::write_replay`], [`crate::parse_replay`]; `docs/formats.md`).

use rtdas_advisor::Advisory;
use rtdas_planner::critical_points::CriticalKind;
use rtdas_planner::ProfileMode;
use serde::{Deserialize, Serialize};

/// The `format` value of a replay header.
pub const REPLAY_FORMAT: &str = "rtdas-replay";

/// The replay format version this crate writes and reads.
pub const REPLAY_VERSION: u32 = 1;

/// The first line of a replay: what was driven and the road along it, in route offsets
/// (m from the start of the route; the advisor's path offsets are the same numbers, the
/// provider's path starting at the route's start).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReplayHeader {
    /// Always [`REPLAY_FORMAT`].
    pub format: String,
    /// Always [`REPLAY_VERSION`].
    pub version: u32,
    /// What was driven, for people (the route's name and description).
    pub label: String,
    /// The vehicle, for people.
    pub vehicle: String,
    /// The attribution the map data requires (OpenStreetMap's ODbL notice), if any.
    pub attribution: Option<String>,
    /// Length of the route, m.
    pub length_m: f64,
    /// The plan's deceleration profile, by offset (two points may share an offset where
    /// the profile steps up).
    pub profile: Vec<ProfileMark>,
    /// The speed the driver would drive without advice, as steps by offset.
    pub cruise: Vec<CruiseStep>,
    /// The plan's critical points, by offset.
    pub critical_points: Vec<CriticalMark>,
    /// The plan's release points, by offset.
    pub release_points: Vec<ReleaseMark>,
}

/// A point of the deceleration profile.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileMark {
    /// Offset, m.
    pub offset_m: f64,
    /// Profile speed, m/s.
    pub speed_mps: f64,
    /// Mode of the stretch that starts here.
    pub mode: ProfileMode,
}

/// A step of the cruise speed: from `from_m` to the next step's start.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CruiseStep {
    /// Where the step starts, m.
    pub from_m: f64,
    /// Cruise speed on it, m/s.
    pub speed_mps: f64,
}

/// A critical point.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriticalMark {
    /// Offset, m.
    pub offset_m: f64,
    /// Critical speed, m/s.
    pub speed_mps: f64,
    /// What the point is.
    pub kind: CriticalKind,
    /// The planner's sentence for people ("speed limit drops from 90 to 50 km/h").
    pub reason: String,
}

/// A release point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReleaseMark {
    /// Where the gas pedal is released at the cruise speed, m.
    pub offset_m: f64,
    /// The cruise speed there, m/s.
    pub speed_mps: f64,
    /// Where the deceleration ends, m.
    pub critical_offset_m: f64,
}

/// One moment of the drive.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sample {
    /// Time since the start of the drive, s.
    pub time_s: f64,
    /// The vehicle's offset along the route, m.
    pub offset_m: f64,
    /// The vehicle's speed, m/s.
    pub speed_mps: f64,
    /// What the advisor said at that moment (its JSON, tagged by `type`).
    pub advisory: Advisory,
}

/// A whole replay.
#[derive(Debug, Clone, PartialEq)]
pub struct Replay {
    /// The header.
    pub header: ReplayHeader,
    /// The samples, in time order.
    pub samples: Vec<Sample>,
}

/// A value of a header or sample that is out of range: its key path, the value and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{key} = {value}: {problem}")]
pub struct ValueProblem {
    /// Key path (`profile[3].offset_m`).
    pub key: String,
    /// The value.
    pub value: f64,
    /// What is wrong with it.
    pub problem: String,
}

impl ValueProblem {
    fn new(key: impl Into<String>, value: f64, problem: impl Into<String>) -> Self {
        ValueProblem {
            key: key.into(),
            value,
            problem: problem.into(),
        }
    }
}

/// Tolerance on offsets beyond the route's end, m (the profile's last point and the drive's
/// last sample are at the end, computed in floating point).
const END_TOLERANCE_M: f64 = 1e-6;

fn check_offset(key: String, value: f64, length_m: f64) -> Result<(), ValueProblem> {
    if !value.is_finite() {
        return Err(ValueProblem::new(key, value, "not a finite number"));
    }
    if !(-END_TOLERANCE_M..=length_m + END_TOLERANCE_M).contains(&value) {
        return Err(ValueProblem::new(
            key,
            value,
            "outside the route (0 to length_m)",
        ));
    }
    Ok(())
}

fn check_speed(key: String, value: f64) -> Result<(), ValueProblem> {
    if !(value.is_finite() && value >= 0.0) {
        return Err(ValueProblem::new(
            key,
            value,
            "not a finite speed of at least 0",
        ));
    }
    Ok(())
}

fn check_ascending(key: String, value: f64, previous: Option<f64>) -> Result<(), ValueProblem> {
    match previous {
        Some(before) if value < before => Err(ValueProblem::new(
            key,
            value,
            "smaller than the previous entry's (entries go by offset)",
        )),
        _ => Ok(()),
    }
}

impl ReplayHeader {
    /// Checks every number: the length positive, offsets on the route and ascending,
    /// speeds finite and at least 0, a profile that is not empty.
    pub fn validate(&self) -> Result<(), ValueProblem> {
        let length_m = self.length_m;
        if !(length_m.is_finite() && length_m > 0.0) {
            return Err(ValueProblem::new(
                "length_m",
                length_m,
                "not a finite length above 0",
            ));
        }
        if self.profile.is_empty() {
            return Err(ValueProblem::new(
                "profile",
                0.0,
                "the profile has no point",
            ));
        }
        let mut previous = None;
        for (index, mark) in self.profile.iter().enumerate() {
            let key = |field: &str| format!("profile[{index}].{field}");
            check_offset(key("offset_m"), mark.offset_m, length_m)?;
            check_ascending(key("offset_m"), mark.offset_m, previous)?;
            check_speed(key("speed_mps"), mark.speed_mps)?;
            previous = Some(mark.offset_m);
        }
        previous = None;
        for (index, step) in self.cruise.iter().enumerate() {
            let key = |field: &str| format!("cruise[{index}].{field}");
            check_offset(key("from_m"), step.from_m, length_m)?;
            check_ascending(key("from_m"), step.from_m, previous)?;
            check_speed(key("speed_mps"), step.speed_mps)?;
            previous = Some(step.from_m);
        }
        previous = None;
        for (index, mark) in self.critical_points.iter().enumerate() {
            let key = |field: &str| format!("critical_points[{index}].{field}");
            check_offset(key("offset_m"), mark.offset_m, length_m)?;
            check_ascending(key("offset_m"), mark.offset_m, previous)?;
            check_speed(key("speed_mps"), mark.speed_mps)?;
            previous = Some(mark.offset_m);
        }
        previous = None;
        for (index, mark) in self.release_points.iter().enumerate() {
            let key = |field: &str| format!("release_points[{index}].{field}");
            check_offset(key("offset_m"), mark.offset_m, length_m)?;
            check_ascending(key("offset_m"), mark.offset_m, previous)?;
            check_speed(key("speed_mps"), mark.speed_mps)?;
            check_offset(key("critical_offset_m"), mark.critical_offset_m, length_m)?;
            previous = Some(mark.offset_m);
        }
        Ok(())
    }
}

impl Sample {
    /// Checks the sample's own numbers against the header (if there is one) and the
    /// previous sample's time: a finite time not before `previous_time_s`, an offset on the
    /// route, a finite speed of at least 0.
    pub fn validate(
        &self,
        header: Option<&ReplayHeader>,
        previous_time_s: Option<f64>,
    ) -> Result<(), ValueProblem> {
        if !self.time_s.is_finite() {
            return Err(ValueProblem::new(
                "time_s",
                self.time_s,
                "not a finite number",
            ));
        }
        if let Some(before_s) = previous_time_s.filter(|&before_s| self.time_s < before_s) {
            return Err(ValueProblem::new(
                "time_s",
                self.time_s,
                format!("earlier than the previous sample's {before_s} s (samples go by time)"),
            ));
        }
        match header {
            Some(header) => check_offset("offset_m".into(), self.offset_m, header.length_m)?,
            None if !(self.offset_m.is_finite() && self.offset_m >= 0.0) => {
                return Err(ValueProblem::new(
                    "offset_m",
                    self.offset_m,
                    "not a finite offset of at least 0",
                ))
            }
            None => {}
        }
        check_speed("speed_mps".into(), self.speed_mps)
    }
}

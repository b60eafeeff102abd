//! The versioned JSON horizon file (`"format": "rtdas-horizon", "version": 1`).
//!
//! The serde records here mirror the file one to one, with units in key names; they are
//! converted to the validated domain types ([`Horizon`]) once, at load.

use serde::{Deserialize, Serialize};

use crate::error::HorizonError;
use crate::file_error::key_path;
use crate::horizon::{functional_road_class_error, Horizon};
use crate::point::{PointFeature, PointKind};
use crate::segment::{RoadForm, Segment, SegmentFlags};
use crate::units::{kmh_to_mps, mps_to_kmh};

/// Value of the `format` key of a horizon file.
pub const HORIZON_FORMAT_NAME: &str = "rtdas-horizon";
/// Version of the horizon file format this build reads and writes.
pub const HORIZON_FORMAT_VERSION: u32 = 1;

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct HorizonFile {
    format: String,
    version: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    description: Option<String>,
    segments: Vec<SegmentRecord>,
    #[serde(default)]
    points: Vec<PointRecord>,
}

fn is_false(value: &bool) -> bool {
    !*value
}

fn is_normal(form: &RoadForm) -> bool {
    *form == RoadForm::Normal
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentRecord {
    length_m: f64,
    slope_percent: f64,
    curvature_per_m: f64,
    /// Required key; `null` means no limit. `Option::deserialize` keeps serde from treating
    /// a missing key as `null`.
    #[serde(deserialize_with = "Option::deserialize")]
    speed_limit_kmh: Option<f64>,
    #[serde(default, skip_serializing_if = "is_normal")]
    road_form: RoadForm,
    #[serde(default, skip_serializing_if = "is_false")]
    tunnel: bool,
    #[serde(default, skip_serializing_if = "is_false")]
    bridge: bool,
    #[serde(default, skip_serializing_if = "is_false")]
    built_up_area: bool,
}

#[derive(Debug, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
enum PointRecord {
    Stop {
        offset_m: f64,
    },
    GiveWay {
        offset_m: f64,
    },
    TrafficSignals {
        offset_m: f64,
    },
    PedestrianCrossing {
        offset_m: f64,
    },
    SpeedBump {
        offset_m: f64,
    },
    JunctionTurn {
        offset_m: f64,
        turn_angle_deg: f64,
    },
    EndOfRoute {
        offset_m: f64,
    },
    SideRoad {
        offset_m: f64,
        turn_angle_deg: f64,
        /// Wider than the domain's `u8` so that an out-of-range class is reported with
        /// its key, not as a type error of the point.
        functional_road_class: i64,
        #[serde(default, skip_serializing_if = "is_normal")]
        road_form: RoadForm,
    },
}

impl PointRecord {
    /// The point of record `index` (side roads with a class beyond `u8` are refused here;
    /// [`Horizon::new`] validates the rest).
    fn into_domain(self, index: usize) -> Result<PointFeature, HorizonError> {
        let (offset_m, kind) = match self {
            PointRecord::Stop { offset_m } => (offset_m, PointKind::Stop),
            PointRecord::GiveWay { offset_m } => (offset_m, PointKind::GiveWay),
            PointRecord::TrafficSignals { offset_m } => (offset_m, PointKind::TrafficSignals),
            PointRecord::PedestrianCrossing { offset_m } => {
                (offset_m, PointKind::PedestrianCrossing)
            }
            PointRecord::SpeedBump { offset_m } => (offset_m, PointKind::SpeedBump),
            PointRecord::JunctionTurn {
                offset_m,
                turn_angle_deg,
            } => (offset_m, PointKind::JunctionTurn { turn_angle_deg }),
            PointRecord::EndOfRoute { offset_m } => (offset_m, PointKind::EndOfRoute),
            PointRecord::SideRoad {
                offset_m,
                turn_angle_deg,
                functional_road_class,
                road_form,
            } => (
                offset_m,
                PointKind::SideRoad {
                    turn_angle_deg,
                    functional_road_class: u8::try_from(functional_road_class)
                        .map_err(|_| functional_road_class_error(index, functional_road_class))?,
                    road_form,
                },
            ),
        };
        Ok(PointFeature { offset_m, kind })
    }

    fn from_domain(point: &PointFeature) -> Self {
        let offset_m = point.offset_m;
        match point.kind {
            PointKind::Stop => PointRecord::Stop { offset_m },
            PointKind::GiveWay => PointRecord::GiveWay { offset_m },
            PointKind::TrafficSignals => PointRecord::TrafficSignals { offset_m },
            PointKind::PedestrianCrossing => PointRecord::PedestrianCrossing { offset_m },
            PointKind::SpeedBump => PointRecord::SpeedBump { offset_m },
            PointKind::JunctionTurn { turn_angle_deg } => PointRecord::JunctionTurn {
                offset_m,
                turn_angle_deg,
            },
            PointKind::EndOfRoute => PointRecord::EndOfRoute { offset_m },
            PointKind::SideRoad {
                turn_angle_deg,
                functional_road_class,
                road_form,
            } => PointRecord::SideRoad {
                offset_m,
                turn_angle_deg,
                functional_road_class: i64::from(functional_road_class),
                road_form,
            },
        }
    }
}

/// Rounds a km/h value converted back from m/s to 1e-9 km/h so that `50` stays `50`.
fn tidy_kmh(speed_kmh: f64) -> f64 {
    (speed_kmh * 1e9).round() / 1e9
}

impl Horizon {
    /// Parses and validates a horizon file's text.
    ///
    /// Errors name the key path (`segments[3].slope_percent`), the value and, for syntax
    /// errors, the line and column.
    pub fn from_json_str(text: &str) -> Result<Self, HorizonError> {
        let mut deserializer = serde_json::Deserializer::from_str(text);
        let file: HorizonFile =
            serde_path_to_error::deserialize(&mut deserializer).map_err(|error| {
                let path = key_path(error.path());
                let inner = error.into_inner();
                HorizonError::Syntax {
                    path,
                    message: strip_position(&inner.to_string()),
                    line: inner.line(),
                    column: inner.column(),
                }
            })?;
        if file.format != HORIZON_FORMAT_NAME {
            return Err(HorizonError::Format {
                key: "format",
                value: format!("{:?}", file.format),
                expected: format!("{HORIZON_FORMAT_NAME:?}"),
            });
        }
        if file.version != HORIZON_FORMAT_VERSION {
            return Err(HorizonError::Format {
                key: "version",
                value: file.version.to_string(),
                expected: format!("{HORIZON_FORMAT_VERSION} (this build of rtdas reads version {HORIZON_FORMAT_VERSION} only)"),
            });
        }
        let mut segments = Vec::with_capacity(file.segments.len());
        for (index, record) in file.segments.into_iter().enumerate() {
            if let Some(limit_kmh) = record.speed_limit_kmh {
                if !(limit_kmh.is_finite() && limit_kmh > 0.0) {
                    return Err(HorizonError::value(
                        format!("segments[{index}].speed_limit_kmh"),
                        limit_kmh,
                        "speed limit must be a number above 0, or null for none",
                    ));
                }
            }
            segments.push(Segment {
                length_m: record.length_m,
                slope_percent: record.slope_percent,
                curvature_per_m: record.curvature_per_m,
                speed_limit_mps: record.speed_limit_kmh.map(kmh_to_mps),
                road_form: record.road_form,
                flags: SegmentFlags {
                    tunnel: record.tunnel,
                    bridge: record.bridge,
                    built_up_area: record.built_up_area,
                },
            });
        }
        let points = file
            .points
            .into_iter()
            .enumerate()
            .map(|(index, record)| record.into_domain(index))
            .collect::<Result<Vec<_>, _>>()?;
        Horizon::new(segments, points)
    }

    /// Writes the horizon as a version-1 horizon file (pretty-printed JSON).
    pub fn to_json_string(&self) -> String {
        let file = HorizonFile {
            format: HORIZON_FORMAT_NAME.to_owned(),
            version: HORIZON_FORMAT_VERSION,
            description: None,
            segments: self
                .segments()
                .iter()
                .map(|segment| SegmentRecord {
                    length_m: segment.length_m,
                    slope_percent: segment.slope_percent,
                    curvature_per_m: segment.curvature_per_m,
                    speed_limit_kmh: segment.speed_limit_mps.map(|mps| tidy_kmh(mps_to_kmh(mps))),
                    road_form: segment.road_form,
                    tunnel: segment.flags.tunnel,
                    bridge: segment.flags.bridge,
                    built_up_area: segment.flags.built_up_area,
                })
                .collect(),
            points: self.points().iter().map(PointRecord::from_domain).collect(),
        };
        // Serialising plain records of numbers, strings and booleans cannot fail.
        serde_json::to_string_pretty(&file).unwrap_or_default()
    }
}

/// serde_json appends " at line L column C" to its messages; the error carries those apart.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(index) => message[..index].to_owned(),
        None => message.to_owned(),
    }
}

//! The validated horizon: contiguous segments plus point features sorted by offset.

use crate::error::HorizonError;
use crate::point::{PointFeature, PointKind, MAX_FUNCTIONAL_ROAD_CLASS, MIN_FUNCTIONAL_ROAD_CLASS};
use crate::segment::{Segment, MAX_SLOPE_PERCENT};
use crate::units;

/// Largest curvature magnitude accepted, 1/m (a 2 m radius: tighter than any drivable turn).
const MAX_CURVATURE_PER_M: f64 = 0.5;

/// The road ahead: contiguous [`Segment`]s from offset 0 and [`PointFeature`]s along them.
///
/// Built only through [`Horizon::new`] (or the file parser, which calls it), so every
/// horizon in the program is valid: finite numbers, positive lengths, slopes within
/// +-40 %, points inside `[0, length_m]` in offset order.
#[derive(Debug, Clone, PartialEq)]
pub struct Horizon {
    segments: Vec<Segment>,
    /// Start offset of each segment, m, plus the total length as the last entry.
    boundaries_m: Vec<f64>,
    /// Sine and cosine of each segment's road angle, as one contiguous column: every plan
    /// of the horizon needs them, the planner's backward pass reads only these of each
    /// segment, and 16 bytes beat the 48 of a `Segment` when memory bandwidth is the limit.
    slope_sin_cos: Vec<[f64; 2]>,
    points: Vec<PointFeature>,
}

impl Horizon {
    /// Validates and builds a horizon. Points may come in any order; they are sorted by
    /// offset (stably, so equal offsets keep their order).
    pub fn new(
        segments: Vec<Segment>,
        mut points: Vec<PointFeature>,
    ) -> Result<Self, HorizonError> {
        if segments.is_empty() {
            return Err(HorizonError::value(
                "segments",
                "[]",
                "a horizon needs at least one segment",
            ));
        }
        let mut boundaries_m = Vec::with_capacity(segments.len() + 1);
        let mut offset_m = 0.0;
        for (index, segment) in segments.iter().enumerate() {
            validate_segment(index, segment)?;
            boundaries_m.push(offset_m);
            offset_m += segment.length_m;
        }
        boundaries_m.push(offset_m);
        let length_m = offset_m;
        for (index, point) in points.iter().enumerate() {
            validate_point(index, point, length_m)?;
        }
        points.sort_by(|a, b| a.offset_m.total_cmp(&b.offset_m));
        let slope_sin_cos = segments
            .iter()
            .map(|segment| {
                let (sin, cos) = units::slope_sin_cos(segment.slope_percent);
                [sin, cos]
            })
            .collect();
        Ok(Horizon {
            segments,
            boundaries_m,
            slope_sin_cos,
            points,
        })
    }

    /// The segments, in order from the start.
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// The point features, sorted by offset.
    pub fn points(&self) -> &[PointFeature] {
        &self.points
    }

    /// Total length, m.
    pub fn length_m(&self) -> f64 {
        self.boundaries_m[self.segments.len()]
    }

    /// Start offset of every segment followed by the total length, m (`segments().len() + 1`
    /// values, strictly increasing from 0).
    pub fn boundaries_m(&self) -> &[f64] {
        &self.boundaries_m
    }

    /// `[sin, cos]` of each segment's road angle, in order
    /// ([`units::slope_sin_cos`] of `segments()[i].slope_percent`, computed once).
    pub fn slope_sin_cos(&self) -> &[[f64; 2]] {
        &self.slope_sin_cos
    }

    /// Start offset of segment `index`, m.
    pub fn segment_start_m(&self, index: usize) -> f64 {
        self.boundaries_m[index]
    }

    /// Index of the segment containing `offset_m` (a boundary belongs to the segment that
    /// starts there; the end of the horizon to the last segment). Offsets outside the horizon
    /// are clamped to it.
    pub fn segment_index_at(&self, offset_m: f64) -> usize {
        let upper = self
            .boundaries_m
            .partition_point(|&start| start <= offset_m);
        upper.saturating_sub(1).min(self.segments.len() - 1)
    }
}

fn validate_segment(index: usize, segment: &Segment) -> Result<(), HorizonError> {
    let path = |key: &str| format!("segments[{index}].{key}");
    if !(segment.length_m.is_finite() && segment.length_m > 0.0) {
        return Err(HorizonError::value(
            path("length_m"),
            segment.length_m,
            "length must be a finite number above 0",
        ));
    }
    if !segment.slope_percent.is_finite() || segment.slope_percent.abs() > MAX_SLOPE_PERCENT {
        return Err(HorizonError::value(
            path("slope_percent"),
            segment.slope_percent,
            format!("slope must be finite and within +-{MAX_SLOPE_PERCENT} %"),
        ));
    }
    if !segment.curvature_per_m.is_finite() || segment.curvature_per_m.abs() > MAX_CURVATURE_PER_M {
        return Err(HorizonError::value(
            path("curvature_per_m"),
            segment.curvature_per_m,
            format!("curvature must be finite and within +-{MAX_CURVATURE_PER_M} 1/m (radius 2 m)"),
        ));
    }
    if let Some(limit_mps) = segment.speed_limit_mps {
        if !(limit_mps.is_finite() && limit_mps > 0.0) {
            return Err(HorizonError::value(
                path("speed_limit"),
                limit_mps,
                "speed limit must be a finite number above 0, or null for none",
            ));
        }
    }
    Ok(())
}

fn validate_point(index: usize, point: &PointFeature, length_m: f64) -> Result<(), HorizonError> {
    if !point.offset_m.is_finite() || point.offset_m < 0.0 || point.offset_m > length_m {
        return Err(HorizonError::value(
            format!("points[{index}].offset_m"),
            point.offset_m,
            format!("point lies outside the horizon [0, {length_m}] m"),
        ));
    }
    let turn_angle_deg = match point.kind {
        PointKind::JunctionTurn { turn_angle_deg } => Some(turn_angle_deg),
        PointKind::SideRoad {
            turn_angle_deg,
            functional_road_class,
            ..
        } => {
            if !(MIN_FUNCTIONAL_ROAD_CLASS..=MAX_FUNCTIONAL_ROAD_CLASS)
                .contains(&functional_road_class)
            {
                return Err(functional_road_class_error(index, functional_road_class));
            }
            Some(turn_angle_deg)
        }
        _ => None,
    };
    if let Some(turn_angle_deg) = turn_angle_deg {
        if !turn_angle_deg.is_finite() || turn_angle_deg <= -180.0 || turn_angle_deg > 180.0 {
            return Err(HorizonError::value(
                format!("points[{index}].turn_angle_deg"),
                turn_angle_deg,
                "turn angle must be in (-180, 180] degrees",
            ));
        }
    }
    Ok(())
}

/// The error of side road `index` with functional road class `value` out of range.
pub(crate) fn functional_road_class_error(index: usize, value: impl ToString) -> HorizonError {
    HorizonError::value(
        format!("points[{index}].functional_road_class"),
        value,
        format!(
            "functional road class must be {MIN_FUNCTIONAL_ROAD_CLASS} (most important) ..= {MAX_FUNCTIONAL_ROAD_CLASS}"
        ),
    )
}

#[cfg(test)]
mod tests {
    use super::Horizon;
    use crate::point::{PointFeature, PointKind};
    use crate::segment::Segment;

    fn three_segments() -> Horizon {
        let segments = vec![
            Segment::straight(100.0),
            Segment::straight(50.0),
            Segment::straight(25.0),
        ];
        let points = vec![
            PointFeature {
                offset_m: 175.0,
                kind: PointKind::EndOfRoute,
            },
            PointFeature {
                offset_m: 10.0,
                kind: PointKind::Stop,
            },
        ];
        Horizon::new(segments, points).expect("valid")
    }

    #[test]
    fn boundaries_and_lookup() {
        let horizon = three_segments();
        assert_eq!(horizon.boundaries_m(), &[0.0, 100.0, 150.0, 175.0]);
        assert_eq!(horizon.length_m(), 175.0);
        let cases = [
            (-5.0, 0),
            (0.0, 0),
            (99.9, 0),
            (100.0, 1),
            (149.0, 1),
            (150.0, 2),
            (175.0, 2),
            (900.0, 2),
        ];
        for (offset_m, expected) in cases {
            assert_eq!(
                horizon.segment_index_at(offset_m),
                expected,
                "offset {offset_m}"
            );
        }
    }

    #[test]
    fn points_are_sorted() {
        let horizon = three_segments();
        let offsets: Vec<f64> = horizon.points().iter().map(|p| p.offset_m).collect();
        assert_eq!(offsets, vec![10.0, 175.0]);
    }
}

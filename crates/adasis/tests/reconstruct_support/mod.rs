//! Helpers of the provider and reconstructor tests: the bundled routes' horizons, driving
//! a provider along a route, and comparing a reconstructed horizon with the original.

#![allow(dead_code)] // each test file uses a part

use std::path::{Path, PathBuf};

use rtdas_adasis::curvature;
use rtdas_adasis::provider::mapping::TURN_ANGLE_STEP_DEG;
use rtdas_adasis::{Provider, TimedFrame, VehicleState};
use rtdas_horizon::{Horizon, PathHorizon, PointKind};

/// The repository root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The horizon of every route of `data/routes.toml`, by name, built like the map and CLI
/// tests build them (bundled OSM extract and SRTM tile, default settings).
pub fn route_horizons() -> Vec<(String, Horizon)> {
    rtdas_test_support::bundled_route_horizons(&[])
}

/// The frames of a provider driving the whole route at `speed_mps` (states at 10 Hz from
/// time 0), then standing at the end for `dwell_s`.
pub fn drive(
    provider: &mut Provider,
    length_m: f64,
    speed_mps: f64,
    dwell_s: f64,
) -> Vec<TimedFrame> {
    let mut frames = Vec::new();
    let period_s = 0.1;
    let drive_s = length_m / speed_mps;
    let steps = ((drive_s + dwell_s) / period_s).ceil() as usize;
    for step in 0..=steps {
        let time_s = step as f64 * period_s;
        let offset_m = (time_s * speed_mps).min(length_m);
        let speed = if offset_m >= length_m { 0.0 } else { speed_mps };
        provider
            .step(
                VehicleState {
                    time_s,
                    offset_m,
                    speed_mps: speed,
                },
                &mut frames,
            )
            .expect("valid state");
    }
    frames
}

/// The worst errors found by [`compare`].
#[derive(Debug, Clone, Copy, Default)]
pub struct Comparison {
    /// Segments compared.
    pub segments: usize,
    /// Points compared.
    pub points: usize,
    /// Largest |slope error|, percent.
    pub slope_error_percent: f64,
    /// Largest |curvature error| relative to the half code step there, (1 = half a step).
    pub curvature_error_half_steps: f64,
    /// Largest |curvature error|, 1/m.
    pub curvature_error_per_m: f64,
    /// Largest |point offset error|, m.
    pub point_offset_error_m: f64,
    /// Largest |turn angle error| of junction turns and side roads, degrees.
    pub turn_angle_error_deg: f64,
    /// Side roads compared (class and form exact).
    pub side_roads: usize,
}

impl Comparison {
    /// The worst of two comparisons.
    pub fn worst(self, other: Comparison) -> Comparison {
        Comparison {
            segments: self.segments + other.segments,
            points: self.points + other.points,
            slope_error_percent: self.slope_error_percent.max(other.slope_error_percent),
            curvature_error_half_steps: self
                .curvature_error_half_steps
                .max(other.curvature_error_half_steps),
            curvature_error_per_m: self.curvature_error_per_m.max(other.curvature_error_per_m),
            point_offset_error_m: self.point_offset_error_m.max(other.point_offset_error_m),
            turn_angle_error_deg: self.turn_angle_error_deg.max(other.turn_angle_error_deg),
            side_roads: self.side_roads + other.side_roads,
        }
    }
}

/// Half the curvature code step at the code of `curvature_per_m` (the wire resolution),
/// 1/m; 0 beyond the code's range (clamped).
pub fn half_curvature_step_per_m(curvature_per_m: f64) -> f64 {
    let code = curvature::code_from_curvature_left_positive(curvature_per_m).expect("finite");
    let here = curvature::curvature_per_m_left_positive(code).expect("valid");
    let neighbour = [code.saturating_sub(1), (code + 1).min(1022)]
        .into_iter()
        .filter(|&other| other != code)
        .map(|other| (curvature::curvature_per_m_left_positive(other).expect("valid") - here).abs())
        .fold(0.0, f64::max);
    neighbour / 2.0
}

/// Compares the reconstructed `path` (path offsets = route offsets) with the `original`
/// route horizon over their overlap, with the curvature/slope tolerances of the wire
/// resolution (`curvature_deadband_codes` extra codes allowed). `Err` names the first
/// difference.
pub fn compare(
    original: &Horizon,
    path: &PathHorizon,
    curvature_deadband_codes: u16,
) -> Result<Comparison, String> {
    let start_m = path.start_offset_m;
    let end_m = path.end_offset_m();
    let mut comparison = Comparison::default();
    let boundaries = original.boundaries_m();
    for (index, segment) in original.segments().iter().enumerate() {
        let (from_m, to_m) = (boundaries[index], boundaries[index + 1]);
        if to_m - from_m < 2.0 || from_m < start_m || to_m > end_m {
            continue;
        }
        let middle_m = (from_m + to_m) / 2.0;
        let got = &path.horizon.segments()[path.horizon.segment_index_at(middle_m - start_m)];
        let at = || format!("segment {index} at {from_m:.1} m");
        let slope_error = (got.slope_percent - segment.slope_percent).abs();
        if slope_error > 0.05 + 1e-9 {
            return Err(format!(
                "{}: slope {} vs {}",
                at(),
                got.slope_percent,
                segment.slope_percent
            ));
        }
        let clamped = segment.curvature_per_m.clamp(
            -curvature::MAX_CURVATURE_PER_M,
            curvature::MAX_CURVATURE_PER_M,
        );
        let curvature_error = (got.curvature_per_m - clamped).abs();
        let half_step = half_curvature_step_per_m(clamped);
        let allowed = half_step * (1.0 + 2.0 * f64::from(curvature_deadband_codes)) + 1e-12;
        if curvature_error > allowed {
            return Err(format!(
                "{}: curvature {} vs {} (allowed {allowed})",
                at(),
                got.curvature_per_m,
                segment.curvature_per_m
            ));
        }
        if got.speed_limit_mps != segment.speed_limit_mps {
            return Err(format!(
                "{}: speed limit {:?} vs {:?}",
                at(),
                got.speed_limit_mps,
                segment.speed_limit_mps
            ));
        }
        if got.road_form != segment.road_form || got.flags != segment.flags {
            return Err(format!(
                "{}: {:?} {:?} vs {:?} {:?}",
                at(),
                got.road_form,
                got.flags,
                segment.road_form,
                segment.flags
            ));
        }
        comparison.segments += 1;
        comparison.slope_error_percent = comparison.slope_error_percent.max(slope_error);
        comparison.curvature_error_per_m = comparison.curvature_error_per_m.max(curvature_error);
        if half_step > 0.0 {
            comparison.curvature_error_half_steps = comparison
                .curvature_error_half_steps
                .max(curvature_error / half_step);
        }
    }
    // Points: every original point inside the overlap (1 m margin) is there, and every
    // reconstructed point (2 m margin: offsets are rounded to metres) is an original one.
    let inside = |offset_m: f64, margin_m: f64| {
        offset_m >= start_m + margin_m && offset_m <= end_m - margin_m
    };
    let same = |a: &rtdas_horizon::PointFeature,
                a_start_m: f64,
                b: &rtdas_horizon::PointFeature,
                b_start_m: f64| {
        std::mem::discriminant(&a.kind) == std::mem::discriminant(&b.kind)
            && (a.offset_m + a_start_m - b.offset_m - b_start_m).abs() <= 1.0
    };
    let expected: Vec<_> = original
        .points()
        .iter()
        .filter(|point| inside(point.offset_m, 1.0))
        .collect();
    let got: Vec<_> = path.horizon.points().iter().collect();
    for point in &got {
        if inside(point.offset_m + start_m, 2.0)
            && !original
                .points()
                .iter()
                .any(|candidate| same(candidate, 0.0, point, start_m))
        {
            return Err(format!(
                "point {point:?} (+{start_m} m) is not in the original"
            ));
        }
    }
    for point in expected {
        // Of the points of the kind at the offset (a node may have several side roads),
        // the one nearest in angle.
        let found = got
            .iter()
            .filter(|candidate| same(candidate, start_m, point, 0.0))
            .min_by(|a, b| {
                angle_error_deg(point.kind, a.kind).total_cmp(&angle_error_deg(point.kind, b.kind))
            });
        let Some(found) = found else {
            return Err(format!("point {point:?} missing"));
        };
        comparison.points += 1;
        comparison.point_offset_error_m = comparison
            .point_offset_error_m
            .max((found.offset_m + start_m - point.offset_m).abs());
        let error = angle_error_deg(point.kind, found.kind);
        if error > TURN_ANGLE_STEP_DEG / 2.0 + 1e-9 {
            return Err(format!(
                "{:?} at {} m: {:?} differs by {error} degrees",
                point.kind, point.offset_m, found.kind
            ));
        }
        comparison.turn_angle_error_deg = comparison.turn_angle_error_deg.max(error);
        if let (
            PointKind::SideRoad {
                functional_road_class: want_class,
                road_form: want_form,
                ..
            },
            PointKind::SideRoad {
                functional_road_class: have_class,
                road_form: have_form,
                ..
            },
        ) = (point.kind, found.kind)
        {
            if (want_class, want_form) != (have_class, have_form) {
                return Err(format!(
                    "side road at {} m: {:?} vs {:?}",
                    point.offset_m, found.kind, point.kind
                ));
            }
            comparison.side_roads += 1;
        }
    }
    Ok(comparison)
}

/// The angle of a junction turn or side road, degrees (`None` for other kinds).
fn angle_deg(kind: PointKind) -> Option<f64> {
    match kind {
        PointKind::JunctionTurn { turn_angle_deg } | PointKind::SideRoad { turn_angle_deg, .. } => {
            Some(turn_angle_deg)
        }
        _ => None,
    }
}

/// |angle difference| of two points of the same kind, degrees, across the ±180° seam (0
/// for kinds without an angle).
fn angle_error_deg(want: PointKind, have: PointKind) -> f64 {
    match (angle_deg(want), angle_deg(have)) {
        (Some(want), Some(have)) => ((have - want + 540.0).rem_euclid(360.0) - 180.0).abs(),
        _ => 0.0,
    }
}

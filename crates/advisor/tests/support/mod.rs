//! Shared fixtures of the advisor's tests and benchmark: the shipped vehicles, seeded
//! random roads, windows cut from a long horizon as a receiver would deliver them, and the
//! Andorra route horizon.

#![allow(dead_code)]

use rtdas_horizon::{Horizon, PathHorizon, PointFeature, PointKind, RoadForm, Segment};
use rtdas_planner::synthetic::XorShift;
use rtdas_vehicle::Vehicle;

/// The shipped hybrid (the seed's 25 kW / 100 Nm generator).
pub fn hybrid() -> Vehicle {
    Vehicle::from_toml_str(include_str!("../../../../vehicles/hybrid-thesis.toml"))
        .unwrap_or_else(|error| panic!("vehicles/hybrid-thesis.toml: {error}"))
}

/// The shipped conventional compact.
pub fn compact() -> Vehicle {
    Vehicle::from_toml_str(include_str!("../../../../vehicles/ice-compact.toml"))
        .unwrap_or_else(|error| panic!("vehicles/ice-compact.toml: {error}"))
}

/// A seeded random road of `segment_count` segments: lengths from `min_length_m` to
/// `max_length_m`, rolling slopes within +-9 % (steep descents need brake stretches),
/// speed limits of 50-110 km/h changing now and then, curve runs, roundabouts, and stops,
/// give-way lines, crossings, speed bumps and junction turns, some at segment boundaries.
pub fn random_road(
    seed: u64,
    segment_count: usize,
    min_length_m: f64,
    max_length_m: f64,
) -> Horizon {
    let mut random = XorShift::new(seed);
    let limits_kmh = [50.0, 70.0, 90.0, 110.0];
    let mut limit_kmh = 90.0;
    let mut slope_percent: f64 = 0.0;
    let mut segments = Vec::with_capacity(segment_count);
    let mut points = Vec::new();
    let mut offset_m = 0.0;
    let mut curve_left = 0usize;
    let mut curvature_per_m = 0.0;
    let mut roundabout_left = 0usize;
    for _ in 0..segment_count {
        let length_m = random.uniform(min_length_m, max_length_m);
        if random.next_unit() < 0.04 {
            limit_kmh = limits_kmh[(random.next_unit() * 4.0) as usize % 4];
        }
        slope_percent = (slope_percent + random.uniform(-1.5, 1.5)).clamp(-9.0, 9.0);
        if curve_left == 0 && random.next_unit() < 0.05 {
            curve_left = 1 + (random.next_unit() * 6.0) as usize;
            curvature_per_m = random.uniform(-0.02, 0.02);
        }
        let mut segment = Segment::straight(length_m)
            .with_slope_percent(slope_percent)
            .with_speed_limit_mps(Some(limit_kmh / 3.6));
        if curve_left > 0 {
            curve_left -= 1;
            segment = segment.with_curvature_per_m(curvature_per_m * random.uniform(0.6, 1.0));
        }
        if roundabout_left == 0 && random.next_unit() < 0.01 {
            roundabout_left = 2;
        }
        if roundabout_left > 0 {
            roundabout_left -= 1;
            segment = segment
                .with_road_form(RoadForm::Roundabout)
                .with_curvature_per_m(0.05);
        }
        segments.push(segment);
        let roll = random.next_unit();
        let kind = if roll < 0.02 {
            Some(PointKind::Stop)
        } else if roll < 0.04 {
            Some(PointKind::GiveWay)
        } else if roll < 0.06 {
            Some(PointKind::PedestrianCrossing)
        } else if roll < 0.07 {
            Some(PointKind::SpeedBump)
        } else if roll < 0.09 {
            Some(PointKind::JunctionTurn {
                turn_angle_deg: random.uniform(-150.0, 150.0),
            })
        } else {
            None
        };
        if let Some(kind) = kind {
            let at_boundary = random.next_unit() < 0.4;
            let point_offset_m = if at_boundary {
                offset_m
            } else {
                offset_m + random.uniform(0.0, length_m)
            };
            points.push(PointFeature {
                offset_m: point_offset_m,
                kind,
            });
        }
        offset_m += length_m;
    }
    Horizon::new(segments, points).unwrap_or_else(|error| panic!("random road {seed}: {error}"))
}

/// What a receiver knows at one moment: the segments of `full` from `first` on, up to
/// `end_m` (the last one cut there if `end_m` falls inside it), with the features in that
/// stretch, anchored at the path offset of segment `first` (path offsets are `full`'s).
pub fn window(
    full: &Horizon,
    first: usize,
    end_m: f64,
    path_id: u64,
    revision: u64,
) -> PathHorizon {
    let boundaries_m = full.boundaries_m();
    let start_m = boundaries_m[first];
    let end_m = end_m.min(full.length_m());
    let mut segments = Vec::new();
    for (index, segment) in full.segments().iter().enumerate().skip(first) {
        let segment_start_m = boundaries_m[index];
        if segment_start_m >= end_m {
            break;
        }
        let mut segment = *segment;
        if boundaries_m[index + 1] > end_m {
            segment.length_m = end_m - segment_start_m;
        }
        segments.push(segment);
    }
    // The window's own boundaries (as `Horizon::new` sums them): a feature at a segment
    // boundary of `full` is put on the window's boundary, as a receiver would; others are
    // shifted, and clamped to the window where rounding puts them a hair outside.
    let mut window_boundaries_m = vec![0.0];
    for segment in &segments {
        let last = window_boundaries_m[window_boundaries_m.len() - 1];
        window_boundaries_m.push(last + segment.length_m);
    }
    let length_m = window_boundaries_m[segments.len()];
    let points = full
        .points()
        .iter()
        .filter(|point| point.offset_m >= start_m && point.offset_m <= end_m)
        .map(|point| {
            let index = full.segment_index_at(point.offset_m);
            let offset_m = if point.offset_m == boundaries_m[index]
                && index - first < window_boundaries_m.len()
            {
                window_boundaries_m[index - first]
            } else {
                (point.offset_m - start_m).clamp(0.0, length_m)
            };
            PointFeature {
                offset_m,
                kind: point.kind,
            }
        })
        .collect::<Vec<_>>();
    let horizon = Horizon::new(segments, points).expect("window of a valid horizon");
    PathHorizon {
        path_id,
        start_offset_m: start_m,
        horizon,
        revision,
    }
}

/// A horizon of `count` level straight segments of `length_m` with a speed limit, and
/// the given features.
pub fn flat_road(
    count: usize,
    length_m: f64,
    limit_kmh: f64,
    points: Vec<PointFeature>,
) -> Horizon {
    let segments =
        vec![Segment::straight(length_m).with_speed_limit_mps(Some(limit_kmh / 3.6)); count];
    Horizon::new(segments, points).expect("valid flat road")
}

/// The horizons of named routes of `data/routes.toml` on the bundled Andorra extract and
/// SRTM tile (5 m segments), as `rtdas route` builds them.
pub fn andorra_route_horizons(names: &[&str]) -> Vec<Horizon> {
    rtdas_test_support::bundled_route_horizons(names)
        .into_iter()
        .map(|(_, horizon)| horizon)
        .collect()
}

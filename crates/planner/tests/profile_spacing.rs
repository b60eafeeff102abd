//! The profile between its points: read by linear interpolation of V^2, as the advisor and
//! the simulator read it, it must be the integrated profile. Oracle: the same road cut into
//! 1 m segments, whose profile has a point every metre (its values are the integration's
//! own at each boundary). Before the points every `PROFILE_POINT_SPACING_M` on decelerating
//! stretches, `town-and-motorway` was 2.3 km/h (neutral) and 8.1 km/h (in gear) off; now
//! 0.075 km/h at most (in gear, a gear change between two points 2 m apart).

use rtdas_horizon::{Horizon, Segment};
use rtdas_planner::profile::{ProfilePoint, PROFILE_POINT_SPACING_M};
use rtdas_planner::style::DriverStyle;
use rtdas_planner::{DecelerationModelKind, Planner, ProfileMode};
use rtdas_vehicle::Vehicle;

/// Largest accepted difference between the interpolated profile and the fine one, km/h.
const TOLERANCE_KMH: f64 = 0.1;

fn load_horizon(name: &str) -> Horizon {
    let path = format!("../../test-data/horizons/{name}.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"));
    Horizon::from_json_str(&text).unwrap_or_else(|error| panic!("{path}: {error}"))
}

fn load_vehicle(file: &str) -> Vehicle {
    let path = format!("../../vehicles/{file}");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"));
    Vehicle::from_toml_str(&text).unwrap_or_else(|error| panic!("{path}: {error}"))
}

/// `horizon` with every segment cut into pieces of at most 1 m (the same road).
fn cut_into_metres(horizon: &Horizon) -> Horizon {
    let segments: Vec<Segment> = horizon
        .segments()
        .iter()
        .flat_map(|segment| {
            let pieces = segment.length_m.ceil().max(1.0) as usize;
            let piece = Segment {
                length_m: segment.length_m / pieces as f64,
                ..*segment
            };
            std::iter::repeat(piece).take(pieces)
        })
        .collect();
    Horizon::new(segments, horizon.points().to_vec()).expect("the same road, cut")
}

/// `profile`'s speed at `offset_m`, interpolated linearly in V^2 between the points around
/// it (the lower one where two points share the offset).
fn interpolated_mps(profile: &[ProfilePoint], offset_m: f64) -> f64 {
    let after = profile.partition_point(|point| point.offset_m <= offset_m);
    let (a, b) = (
        &profile[after.saturating_sub(1)],
        &profile[after.min(profile.len() - 1)],
    );
    if b.offset_m <= a.offset_m {
        return a.speed_mps;
    }
    let t = (offset_m - a.offset_m) / (b.offset_m - a.offset_m);
    (a.speed_mps.powi(2) * (1.0 - t) + b.speed_mps.powi(2) * t).sqrt()
}

/// One case: the largest difference, km/h, and the longest gap between points on a
/// decelerating stretch, m.
fn check(horizon_name: &str, vehicle_file: &str, model: DecelerationModelKind) -> (f64, f64) {
    let horizon = load_horizon(horizon_name);
    let fine = cut_into_metres(&horizon);
    let vehicle = load_vehicle(vehicle_file);
    let planner = Planner::new(&vehicle, DriverStyle::normal(), model).expect("planner");
    let (coarse_plan, fine_plan) = (planner.plan(&horizon), planner.plan(&fine));
    assert_eq!(
        coarse_plan.critical_points, fine_plan.critical_points,
        "{horizon_name}: cutting the segments changed the critical points"
    );
    let mut worst = (0.0_f64, 0.0);
    for point in &fine_plan.profile {
        let error_kmh = (interpolated_mps(&coarse_plan.profile, point.offset_m)
            - interpolated_mps(&fine_plan.profile, point.offset_m))
        .abs()
            * 3.6;
        if error_kmh > worst.0 {
            worst = (error_kmh, point.offset_m);
        }
    }
    assert!(
        worst.0 < TOLERANCE_KMH,
        "{horizon_name} {vehicle_file} {model:?}: the interpolated profile is {:.3} km/h off \
         the 1 m road's at {} m",
        worst.0,
        worst.1
    );
    let longest_gap_m = coarse_plan
        .profile
        .windows(2)
        .filter(|pair| pair[0].mode != ProfileMode::Cruise)
        .map(|pair| pair[1].offset_m - pair[0].offset_m)
        .fold(0.0_f64, f64::max);
    assert!(
        longest_gap_m <= PROFILE_POINT_SPACING_M + 1e-9,
        "{horizon_name} {model:?}: {longest_gap_m} m between two points of a decelerating stretch"
    );
    (worst.0, longest_gap_m)
}

#[test]
fn the_interpolated_profile_is_the_integrated_one() {
    let cases = [
        ("ice-compact.toml", DecelerationModelKind::NeutralCoasting),
        ("ice-compact.toml", DecelerationModelKind::InGearCoasting),
        ("hybrid-thesis.toml", DecelerationModelKind::ExactRegen),
        ("hybrid-thesis.toml", DecelerationModelKind::SeedRegen),
    ];
    for horizon_name in ["town-and-motorway", "mountain-road"] {
        for (vehicle_file, model) in cases {
            let (error_kmh, gap_m) = check(horizon_name, vehicle_file, model);
            eprintln!(
                "{horizon_name} {model:?}: largest difference {error_kmh:.4} km/h, longest \
                 decelerating gap {gap_m:.2} m"
            );
        }
    }
}

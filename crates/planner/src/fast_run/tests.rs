//! The fast paths write exactly what the general path writes: the backward pass with and
//! without them, over long seeded horizons that visit every regime (brake on descents,
//! capped on climbs, free coasting), piece changes, critical points and envelope steps,
//! for the four shipped models.

use rtdas_horizon::{Horizon, Segment};
use rtdas_vehicle::Vehicle;

use crate::critical_points::{CriticalKind, CriticalPoint};
use crate::deceleration::DecelerationModelKind;
use crate::plan::Planner;
use crate::profile::{backward_pass_with, BackwardPass};
use crate::style::DriverStyle;
use crate::synthetic::{SyntheticHorizon, XorShift};
use crate::ProfileMode;

fn shipped_models() -> Vec<(Vehicle, DecelerationModelKind)> {
    let ice = Vehicle::from_toml_str(include_str!("../../../../vehicles/ice-compact.toml"))
        .expect("vehicles/ice-compact.toml");
    let hybrid = Vehicle::from_toml_str(include_str!("../../../../vehicles/hybrid-thesis.toml"))
        .expect("vehicles/hybrid-thesis.toml");
    vec![
        (ice.clone(), DecelerationModelKind::NeutralCoasting),
        (ice, DecelerationModelKind::InGearCoasting),
        (hybrid.clone(), DecelerationModelKind::SeedRegen),
        (hybrid, DecelerationModelKind::ExactRegen),
    ]
}

/// Segments of random length (0.3-40 m: single Taylor steps and multi-step ones), slopes of
/// -10 to +10 % in runs, an envelope of 30-130 km/h changing every few segments, critical
/// points of 0-60 km/h at random offsets (some on segment boundaries).
fn rough_horizon(seed: u64) -> SyntheticHorizon {
    let mut random = XorShift::new(seed);
    let mut segments = Vec::new();
    let mut cruise_speed_mps = Vec::new();
    let (mut slope_percent, mut cruise_kmh) = (0.0, 90.0);
    for index in 0..20_000 {
        if index % 37 == 0 {
            slope_percent = random.uniform(-10.0, 10.0);
        }
        if index % 23 == 0 {
            cruise_kmh = random.uniform(30.0, 130.0);
        }
        let length_m = if random.next_unit() < 0.7 {
            random.uniform(0.3, 2.0)
        } else {
            random.uniform(2.0, 40.0)
        };
        segments.push(
            Segment::straight(length_m)
                .with_slope_percent(slope_percent + random.uniform(-0.5, 0.5)),
        );
        cruise_speed_mps.push(cruise_kmh / 3.6);
    }
    let horizon = Horizon::new(segments, Vec::new()).expect("rough horizon");
    let length_m = horizon.length_m();
    let mut critical_points: Vec<CriticalPoint> = (0..400)
        .map(|index| {
            let offset_m = if index % 5 == 0 {
                horizon.boundaries_m()[(random.next_unit() * 20_000.0) as usize]
            } else {
                random.uniform(0.0, length_m)
            };
            CriticalPoint {
                offset_m,
                speed_mps: random.uniform(0.0, 60.0 / 3.6),
                kind: CriticalKind::Stop,
                reason: String::new(),
            }
        })
        .collect();
    critical_points.sort_by(|a, b| a.offset_m.total_cmp(&b.offset_m));
    SyntheticHorizon {
        horizon,
        cruise_speed_mps,
        critical_points,
    }
}

/// Runs the pass both ways on `synthetic` and compares; returns the profile's mode counts
/// (cruise, coast, regen, brake) so that the caller can check the regimes were visited.
fn check(planner: &Planner, synthetic: &SyntheticHorizon, what: &str) -> [usize; 4] {
    let run = |fast: bool| {
        let mut pass = BackwardPass::default();
        let args = (
            &synthetic.horizon,
            synthetic.cruise_speed_mps.as_slice(),
            synthetic.critical_points.as_slice(),
            planner.retardation(),
            planner.thresholds(),
        );
        if fast {
            backward_pass_with::<true>(&mut pass, args.0, args.1, args.2, args.3, args.4);
        } else {
            backward_pass_with::<false>(&mut pass, args.0, args.1, args.2, args.3, args.4);
        }
        pass
    };
    let (fast, general) = (run(true), run(false));
    let (fast_points, general_points) = (fast.points.as_slice(), general.points.as_slice());
    if let Some(index) = (0..fast_points.len().min(general_points.len()))
        .find(|&index| fast_points[index] != general_points[index])
    {
        panic!(
            "{what}, {:?}: point {index} differs: fast {:?}, general {:?}",
            planner.model(),
            fast_points[index],
            general_points[index]
        );
    }
    assert_eq!(
        fast_points.len(),
        general_points.len(),
        "{what}: point count"
    );
    assert_eq!(
        fast.departures.len(),
        general.departures.len(),
        "{what}: departures"
    );
    for (index, (fast, general)) in fast.departures.iter().zip(&general.departures).enumerate() {
        assert_eq!(
            fast,
            general,
            "{what}, {:?}: departure {index}",
            planner.model()
        );
    }
    let mut counts = [0; 4];
    for point in fast_points {
        counts[point.mode as usize] += 1;
    }
    counts
}

/// The normal style, and the normal and eco styles with a coasting window (eco's braking
/// rate is below the cap, normal's equal to it: a free range of one value).
fn styles() -> Vec<DriverStyle> {
    let windowed = |style: DriverStyle| DriverStyle {
        name: format!("{} with a 25 km/h coasting window", style.name),
        min_coasting_speed_mps: 25.0 / 3.6,
        ..style
    };
    vec![
        DriverStyle::normal(),
        windowed(DriverStyle::normal()),
        windowed(DriverStyle::eco()),
    ]
}

#[test]
fn fast_paths_write_what_the_general_path_writes() {
    for style in styles() {
        for (vehicle, model) in shipped_models() {
            let planner = Planner::new(&vehicle, style.clone(), model).expect("planner");
            let what = |horizon: &str| format!("{horizon}, style {}", style.name);
            check(
                &planner,
                &SyntheticHorizon::generate(60_000, 600, 7),
                &what("benchmark horizon"),
            );
            let counts = check(&planner, &rough_horizon(0xfa57), &what("rough horizon"));
            let slowing = counts[ProfileMode::Coast as usize] + counts[ProfileMode::Regen as usize];
            assert!(
                counts[ProfileMode::Brake as usize] > 0 && slowing > 1000,
                "{model:?}, {}: the rough horizon should brake and coast or regenerate: {counts:?}",
                style.name
            );
        }
    }
}

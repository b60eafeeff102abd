//! The coasting window (`DriverStyle::min_coasting_speed_mps`): below it the profile
//! neither coasts nor regenerates at less than the comfortable braking rate (or the cap,
//! if lower). Checked against the closed form on a flat road, and as properties of the
//! four shipped models on seeded rough horizons.

#[path = "support/shipped.rs"]
mod shipped;
mod support;

use rtdas_horizon::units::STANDARD_GRAVITY_MPS2;
use rtdas_horizon::Horizon;
use rtdas_planner::style::DriverStyle;
use rtdas_planner::synthetic::XorShift;
use rtdas_planner::{DecelerationModelKind, Planner, ProfileMode};

use shipped::shipped_models;
use support::{compact_ice, critical, horizon_of, plan_with_criticals};

/// `style` with a coasting window at `window_kmh`.
fn windowed(style: DriverStyle, window_kmh: f64) -> DriverStyle {
    DriverStyle {
        min_coasting_speed_mps: window_kmh / 3.6,
        ..style
    }
}

#[test]
fn a_flat_road_stop_brakes_up_to_the_window_and_coasts_from_it() {
    let vehicle = compact_ice();
    // Neutral coasting on a flat road, written out independently of the library:
    // m_eff V dV/dx = f m g + C_AD V^2, i.e. d(u) = alpha + beta u with u = V^2.
    let wheels_kg = f64::from(vehicle.body.wheel_count) * vehicle.body.wheel_inertia_kg_m2
        / vehicle.body.wheel_radius_m.powi(2);
    let effective_kg = vehicle.body.mass_kg + wheels_kg;
    let air = 0.5
        * vehicle.air_density_kg_m3
        * vehicle.body.drag_coefficient
        * vehicle.body.frontal_area_m2;
    let alpha =
        vehicle.body.rolling_resistance_coefficient * vehicle.body.mass_kg * STANDARD_GRAVITY_MPS2
            / effective_kg;
    let beta = air / effective_kg;
    // Below the window: the normal style's comfortable braking, 1.5 m/s^2, the Golf's cap.
    let rate = DriverStyle::normal()
        .comfortable_braking_mps2
        .min(vehicle.max_deceleration_mps2);
    let window_mps: f64 = 25.0 / 3.6;
    let cruise_mps: f64 = 90.0 / 3.6;
    let window_m = window_mps.powi(2) / (2.0 * rate);
    let expected_mps = |to_go_m: f64| {
        if to_go_m <= window_m {
            (2.0 * rate * to_go_m).sqrt()
        } else {
            let u_window = window_mps.powi(2);
            let u = u_window
                + (alpha + beta * u_window) * (2.0 * beta * (to_go_m - window_m)).exp_m1() / beta;
            u.sqrt().min(cruise_mps)
        }
    };
    let length_m = 2000.0;
    let horizon = horizon_of(&vec![(100.0, 0.0, Some(90.0)); 20], vec![]);
    let style = windowed(DriverStyle::normal(), 25.0);
    let result = plan_with_criticals(
        &vehicle,
        DecelerationModelKind::NeutralCoasting,
        style,
        &horizon,
        90.0,
        &[(length_m, 0.0)],
    );
    let (mut braking, mut coasting) = (0, 0);
    for pair in result.profile.windows(2) {
        let (point, next) = (pair[0], pair[1]);
        let to_go_m = length_m - point.offset_m;
        let expected = expected_mps(to_go_m);
        let error = (point.speed_mps - expected).abs() / expected.max(1e-300);
        assert!(
            error < 1e-9,
            "at {} m: {} m/s, expected {expected}",
            point.offset_m,
            point.speed_mps
        );
        // A point's mode is its stretch's (up to the next point).
        let stretch_mid_to_go_m = length_m - 0.5 * (point.offset_m + next.offset_m);
        if next.offset_m > point.offset_m && expected < cruise_mps {
            let mode = if stretch_mid_to_go_m < window_m {
                braking += 1;
                ProfileMode::Brake
            } else {
                coasting += 1;
                ProfileMode::Coast
            };
            assert_eq!(point.mode, mode, "stretch from {} m", point.offset_m);
        }
    }
    assert!(
        braking >= 1 && coasting >= 10,
        "stretches: {braking} braking, {coasting} coasting"
    );
    // The release point: where the closed form reaches the cruise speed.
    let u_window = window_mps.powi(2);
    let coast_m =
        (beta * (cruise_mps.powi(2) - u_window) / (alpha + beta * u_window)).ln_1p() / (2.0 * beta);
    let release = &result.release_points[0];
    let release_to_go_m = length_m - release.offset_m;
    assert!(
        (release_to_go_m - (window_m + coast_m)).abs() < 1e-6,
        "release {release_to_go_m} m before the stop, expected {}",
        window_m + coast_m
    );
    assert_eq!(release.mode, ProfileMode::Coast);
    // Without the window the same stop is coasted all the way, from much further out.
    let seed = plan_with_criticals(
        &vehicle,
        DecelerationModelKind::NeutralCoasting,
        DriverStyle::normal(),
        &horizon,
        90.0,
        &[(length_m, 0.0)],
    );
    let seed_to_go_m = length_m - seed.release_points[0].offset_m;
    assert!(
        seed_to_go_m > release_to_go_m + 100.0,
        "without the window the release is {seed_to_go_m} m before the stop, with it {release_to_go_m} m"
    );
    assert!(seed
        .profile
        .iter()
        .all(|point| point.mode != ProfileMode::Brake));
}

/// Segments of 0.5-60 m on slopes of -8 to +8 %, a cruise speed of 30-110 km/h, and
/// critical points of 0-40 km/h: most coasts end below a 25 km/h window.
fn rough_horizon(random: &mut XorShift) -> (Horizon, Vec<f64>, Vec<(f64, f64)>) {
    let mut segments = Vec::new();
    let mut cruise_mps = Vec::new();
    let mut offset_m = 0.0;
    let mut criticals = Vec::new();
    for index in 0..600 {
        let length_m = random.uniform(0.5, 60.0);
        let slope_percent = random.uniform(-8.0, 8.0);
        segments.push((length_m, slope_percent, None));
        cruise_mps.push(if index % 40 == 0 {
            random.uniform(30.0, 110.0) / 3.6
        } else {
            *cruise_mps.last().unwrap_or(&(80.0 / 3.6))
        });
        offset_m += length_m;
        if random.next_unit() < 0.03 {
            criticals.push((
                offset_m - random.uniform(0.0, length_m),
                random.uniform(0.0, 40.0) / 3.6,
            ));
        }
    }
    criticals.sort_by(|a, b| a.0.total_cmp(&b.0));
    (horizon_of(&segments, vec![]), cruise_mps, criticals)
}

#[test]
fn below_the_window_no_stretch_slows_less_than_the_window_rate() {
    let window_mps: f64 = 25.0 / 3.6;
    let mut random = XorShift::new(0xc0a57);
    let mut checked = 0;
    for case in 0..6 {
        let (horizon, cruise_mps, criticals) = rough_horizon(&mut random);
        for (vehicle, model) in shipped_models() {
            for base in [
                DriverStyle::eco(),
                DriverStyle::normal(),
                DriverStyle::sporty(),
            ] {
                let rate = base
                    .comfortable_braking_mps2
                    .min(vehicle.max_deceleration_mps2);
                let style = windowed(base, 25.0);
                let name = style.name.clone();
                let planner = Planner::new(&vehicle, style, model).expect("planner");
                let critical_points = criticals
                    .iter()
                    .map(|&(offset_m, speed_mps)| critical(offset_m, speed_mps))
                    .collect();
                let result = planner.plan_with(&horizon, cruise_mps.clone(), critical_points);
                for pair in result.profile.windows(2) {
                    let (point, next) = (pair[0], pair[1]);
                    assert!(point.speed_mps.is_finite() && point.speed_mps >= 0.0);
                    let length_m = next.offset_m - point.offset_m;
                    // The stretch from `point` to `next`, slowing downstream, below the window.
                    if length_m < 1e-6
                        || point.mode == ProfileMode::Cruise
                        || point.speed_mps.max(next.speed_mps) > window_mps * (1.0 + 1e-12)
                    {
                        continue;
                    }
                    let deceleration =
                        (point.speed_mps.powi(2) - next.speed_mps.powi(2)) / (2.0 * length_m);
                    let cap = vehicle.max_deceleration_mps2;
                    assert!(
                        deceleration >= rate * (1.0 - 1e-6) && deceleration <= cap * (1.0 + 1e-6),
                        "case {case}, {model:?}, {name}: {deceleration} m/s^2 from {} m \
                         ({} to {} m/s, {:?}), window rate {rate}",
                        point.offset_m,
                        point.speed_mps,
                        next.speed_mps,
                        point.mode
                    );
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000, "only {checked} stretches below the window");
}

//! The backward pass against closed-form solutions and an independent integration.

mod support;

use rtdas_horizon::units::{slope_sin_cos, STANDARD_GRAVITY_MPS2};
use rtdas_horizon::Horizon;
use rtdas_planner::profile::ProfilePoint;
use rtdas_planner::style::DriverStyle;
use rtdas_planner::{DecelerationModelKind, Plan, ProfileMode};
use rtdas_vehicle::Vehicle;

use support::{compact_ice, horizon_of, plan_with_criticals, seed_hybrid};

/// Plans `horizon` in the normal style (see [`plan_with_criticals`]).
fn plan(
    vehicle: &Vehicle,
    model: DecelerationModelKind,
    horizon: &Horizon,
    cruise_kmh: f64,
    criticals: &[(f64, f64)],
) -> Plan {
    plan_with_criticals(
        vehicle,
        model,
        DriverStyle::normal(),
        horizon,
        cruise_kmh,
        criticals,
    )
}

/// The profile's lowest speed at `offset_m` (an offset may carry two points).
fn speed_at(profile: &[ProfilePoint], offset_m: f64) -> f64 {
    profile
        .iter()
        .filter(|point| (point.offset_m - offset_m).abs() < 1e-9)
        .map(|point| point.speed_mps)
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn flat_road_hybrid_stop_follows_equation_5_30_with_the_seed_deceleration() {
    let vehicle = seed_hybrid();
    // Eq. 5.22-5.29, written out independently of the library.
    let c_ad = 0.5
        * vehicle.air_density_kg_m3
        * vehicle.body.drag_coefficient
        * vehicle.body.frontal_area_m2;
    let c_p = 9.548 * 0.10472 * 25_000.0;
    let v_star = (c_p / (2.0 * c_ad)).powf(1.0 / 3.0);
    let f_const = c_ad * v_star.powi(2) + c_p / v_star;
    let m = vehicle.body.mass_kg;
    let a = ((vehicle.body.rolling_resistance_coefficient * m * STANDARD_GRAVITY_MPS2 + f_const)
        / m)
        .min(1.5);
    let length_m = 2000.0;
    let horizon = horizon_of(&vec![(100.0, 0.0, Some(90.0)); 20], vec![]);
    let result = plan(
        &vehicle,
        DecelerationModelKind::SeedRegen,
        &horizon,
        90.0,
        &[(length_m, 0.0)],
    );
    let coast_m = 25.0_f64.powi(2) / (2.0 * a);
    let mut checked = 0;
    for point in &result.profile {
        let to_go_m = length_m - point.offset_m;
        let expected = (2.0 * a * to_go_m).sqrt().min(25.0);
        let error = (point.speed_mps - expected).abs() / expected.max(1e-300);
        assert!(
            error < 1e-9 || (expected == 0.0 && point.speed_mps == 0.0),
            "at {} m: {} vs {expected}",
            point.offset_m,
            point.speed_mps
        );
        if to_go_m < coast_m {
            assert_eq!(
                point.mode,
                if to_go_m == 0.0 {
                    point.mode
                } else {
                    ProfileMode::Regen
                }
            );
            checked += 1;
        }
    }
    assert!(
        checked >= 3,
        "too few points inside the regen stretch: {checked}"
    );
    let release = &result.release_points[0];
    assert!(
        ((length_m - release.offset_m) - coast_m).abs() / coast_m < 1e-9,
        "release at {}",
        release.offset_m
    );
    assert_eq!(release.mode, ProfileMode::Regen);
    assert!((release.speed_mps - 25.0).abs() < 1e-12);
    // Constant deceleration from 25 m/s to 0: t = v / a.
    assert!((release.coast_duration_s - 25.0 / a).abs() / (25.0 / a) < 1e-9);
}

#[test]
fn neutral_coasting_on_several_slopes_matches_rk4_within_a_hundredth_of_a_kmh() {
    let vehicle = compact_ice();
    let segments = [
        (400.0, 1.5),
        (250.0, -0.4),
        (300.0, 0.0),
        (180.0, 3.0),
        (500.0, 0.3),
        (220.0, -0.2),
    ];
    let horizon = horizon_of(
        &segments
            .iter()
            .map(|&(l, s)| (l, s, Some(110.0)))
            .collect::<Vec<_>>(),
        vec![],
    );
    let end_m = horizon.length_m();
    let end_speed_mps = 30.0 / 3.6;
    let result = plan(
        &vehicle,
        DecelerationModelKind::NeutralCoasting,
        &horizon,
        110.0,
        &[(end_m, end_speed_mps)],
    );
    // The wheels' inertia, written out: m + 4 J / r^2.
    let m_eff = vehicle.body.mass_kg
        + 4.0 * vehicle.body.wheel_inertia_kg_m2 / vehicle.body.wheel_radius_m.powi(2);
    let c_ad = 0.5
        * vehicle.air_density_kg_m3
        * vehicle.body.drag_coefficient
        * vehicle.body.frontal_area_m2;
    let reference = rk4_reference(
        &segments,
        end_speed_mps,
        vehicle.body.mass_kg,
        vehicle.body.rolling_resistance_coefficient,
        &|v| (c_ad * v * v, m_eff),
    );
    for (index, &start_m) in horizon.boundaries_m().iter().enumerate() {
        let expected_mps = reference[index];
        if expected_mps >= 110.0 / 3.6 {
            continue;
        }
        let got_mps = speed_at(&result.profile, start_m);
        let error_kmh = (got_mps - expected_mps).abs() * 3.6;
        assert!(
            error_kmh < 0.01,
            "boundary {index} at {start_m} m: {got_mps} vs RK4 {expected_mps} m/s"
        );
        eprintln!("neutral boundary {index}: difference from RK4 {error_kmh:.2e} km/h");
    }
    // The coast spans several segments before it merges into cruise.
    assert!(
        reference[0] > 110.0 / 3.6 && reference[1] < 110.0 / 3.6,
        "{reference:?}"
    );
    assert_eq!(result.release_points.len(), 1);
    let release_m = result.release_points[0].offset_m;
    assert!(
        release_m > 0.0 && release_m < 400.0,
        "release in the first segment, not at {release_m}"
    );
    assert!(
        result
            .profile
            .iter()
            .filter(|p| p.mode == ProfileMode::Coast)
            .count()
            >= 4
    );
}

#[test]
fn neutral_release_point_on_a_flat_road_is_the_closed_form() {
    let vehicle = compact_ice();
    let horizon = horizon_of(&[(3000.0, 0.0, Some(90.0))], vec![]);
    let result = plan(
        &vehicle,
        DecelerationModelKind::NeutralCoasting,
        &horizon,
        90.0,
        &[(3000.0, 50.0 / 3.6)],
    );
    // u(x) + a/b = (u0 + a/b) e^(2 b x), a = f g m / m_eff, b = C_AD / m_eff.
    let m_eff = vehicle.effective_mass_kg();
    let (sin, cos) = slope_sin_cos(0.0);
    let a = vehicle.body.mass_kg
        * STANDARD_GRAVITY_MPS2
        * (vehicle.body.rolling_resistance_coefficient * cos + sin)
        / m_eff;
    let b = vehicle.air_drag_constant() / m_eff;
    let distance_m =
        ((25.0_f64.powi(2) + a / b) / ((50.0_f64 / 3.6).powi(2) + a / b)).ln() / (2.0 * b);
    let release = &result.release_points[0];
    assert!(
        (3000.0 - release.offset_m - distance_m).abs() < 1e-6,
        "{} vs {distance_m}",
        3000.0 - release.offset_m
    );
    assert_eq!(release.mode, ProfileMode::Coast);
    assert!((release.advice_offset_m - (release.offset_m - 25.0 * 1.0)).abs() < 1e-9);
    assert!((release.arrival_speed_mps - 50.0 / 3.6).abs() < 1e-9);
}

#[test]
fn an_eight_percent_descent_produces_a_labelled_brake_stretch() {
    for (vehicle, model) in [
        (compact_ice(), DecelerationModelKind::NeutralCoasting),
        (compact_ice(), DecelerationModelKind::InGearCoasting),
    ] {
        let horizon = horizon_of(
            &[(1000.0, 0.0, Some(90.0)), (800.0, -8.0, Some(90.0))],
            vec![],
        );
        let result = plan(&vehicle, model, &horizon, 90.0, &[(1800.0, 0.0)]);
        let brake: Vec<&ProfilePoint> = result
            .profile
            .iter()
            .filter(|p| p.mode == ProfileMode::Brake)
            .collect();
        assert!(
            !brake.is_empty(),
            "{model:?}: no brake stretch in {:?}",
            result.profile
        );
        assert!(
            brake.iter().all(|p| p.offset_m >= 1000.0),
            "{model:?}: braking on the flat"
        );
        for pair in result.profile.windows(2) {
            let length_m = pair[1].offset_m - pair[0].offset_m;
            if pair[0].mode == ProfileMode::Brake && length_m > 0.0 {
                let rate =
                    (pair[0].speed_mps.powi(2) - pair[1].speed_mps.powi(2)) / (2.0 * length_m);
                assert!(
                    (rate - DriverStyle::normal().comfortable_braking_mps2).abs() < 1e-9,
                    "{model:?}: brake rate {rate}"
                );
            }
        }
    }
}

/// Independent reference for any model: backward RK4 in V with 1 mm steps of
/// `dV/dx = min(d(V), d_max) / V`, with `d(V) = (F_road + F(V)) / m_eff(V)` from the vehicle
/// physics directly (no brake stretches: the test roads keep `d` above the floor).
fn rk4_reference(
    segments: &[(f64, f64)],
    end_speed_mps: f64,
    gravity_mass_kg: f64,
    rolling_coefficient: f64,
    force_and_mass: &dyn Fn(f64) -> (f64, f64),
) -> Vec<f64> {
    let mut speeds = vec![end_speed_mps];
    let mut speed = end_speed_mps;
    for &(length_m, slope_percent) in segments.iter().rev() {
        let angle = (slope_percent / 100.0_f64).atan();
        let road_n = gravity_mass_kg
            * STANDARD_GRAVITY_MPS2
            * (rolling_coefficient * angle.cos() + angle.sin());
        let slope = |v: f64| {
            let (force_n, mass_kg) = force_and_mass(v);
            ((road_n + force_n) / mass_kg).min(1.5) / v
        };
        let steps = (length_m / 0.001).round() as usize;
        let h = length_m / steps as f64;
        for _ in 0..steps {
            let k1 = slope(speed);
            let k2 = slope(speed + 0.5 * h * k1);
            let k3 = slope(speed + 0.5 * h * k2);
            let k4 = slope(speed + h * k3);
            speed += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        }
        speeds.push(speed);
    }
    speeds.reverse();
    speeds
}

fn check_against_reference(
    vehicle: &Vehicle,
    model: DecelerationModelKind,
    force_and_mass: &dyn Fn(f64) -> (f64, f64),
) {
    let segments = [
        (300.0, 2.0),
        (200.0, 0.0),
        (350.0, 1.0),
        (150.0, 4.0),
        (300.0, 0.5),
    ];
    let horizon = horizon_of(
        &segments
            .iter()
            .map(|&(l, s)| (l, s, Some(130.0)))
            .collect::<Vec<_>>(),
        vec![],
    );
    let end_speed_mps = 20.0 / 3.6;
    let result = plan(
        vehicle,
        model,
        &horizon,
        130.0,
        &[(horizon.length_m(), end_speed_mps)],
    );
    let reference = rk4_reference(
        &segments,
        end_speed_mps,
        vehicle.body.mass_kg,
        vehicle.body.rolling_resistance_coefficient,
        force_and_mass,
    );
    let mut compared = 0;
    let mut worst_kmh = 0.0_f64;
    for (index, &start_m) in horizon.boundaries_m().iter().enumerate() {
        if reference[index] >= 130.0 / 3.6 {
            continue;
        }
        let got_mps = speed_at(&result.profile, start_m);
        let error_kmh = (got_mps - reference[index]).abs() * 3.6;
        assert!(
            error_kmh < 0.01,
            "{model:?} boundary {index}: {got_mps} vs RK4 {} m/s",
            reference[index]
        );
        worst_kmh = worst_kmh.max(error_kmh);
        compared += 1;
    }
    eprintln!(
        "{model:?}: largest difference from RK4 {worst_kmh:.2e} km/h over {compared} boundaries"
    );
    assert!(
        compared >= 3,
        "{model:?}: only {compared} boundaries under the envelope"
    );
}

#[test]
fn exact_regen_matches_rk4_on_the_machine_characteristic() {
    let vehicle = seed_hybrid();
    let drag = vehicle.air_drag_constant();
    check_against_reference(&vehicle, DecelerationModelKind::ExactRegen, &|v| {
        let braking = vehicle.regenerative_braking(v).expect("hybrid");
        (
            braking.max_force_n + drag * v * v,
            braking.effective_mass_kg,
        )
    });
}

#[test]
fn in_gear_coasting_matches_rk4_on_the_engine_drag() {
    let vehicle = compact_ice();
    let drag = vehicle.air_drag_constant();
    check_against_reference(
        &vehicle,
        DecelerationModelKind::InGearCoasting,
        &|v| match vehicle.engine_braking(v) {
            Some(braking) => (braking.force_n + drag * v * v, braking.effective_mass_kg),
            None => (drag * v * v, vehicle.effective_mass_kg()),
        },
    );
}

//! The drive that honours a plan (`rtdas_planner::drive`): kinematics checked against closed
//! forms and against the plan it follows.

mod support;

use rtdas_horizon::{PointFeature, PointKind};
use rtdas_planner::drive::{advised_drive, DriveSample, DriveSettings};
use rtdas_planner::style::DriverStyle;
use rtdas_planner::{DecelerationModelKind, Plan, Planner};

use support::{compact_ice, horizon_of, seed_hybrid};

/// A 3 km flat road of 10 m segments limited to 90 km/h with a stop at 2 km, planned for
/// the compact car (neutral coasting) or the seed's hybrid. The drive interpolates the
/// profile between its points (segment boundaries), so short segments, as route horizons
/// have, keep it on the profile.
fn stop_road_plan(hybrid: bool) -> Plan {
    let vehicle = if hybrid { seed_hybrid() } else { compact_ice() };
    let horizon = horizon_of(
        &[(10.0, 0.0, Some(90.0)); 300],
        vec![PointFeature {
            offset_m: 2000.0,
            kind: PointKind::Stop,
        }],
    );
    let model = DecelerationModelKind::for_vehicle(
        &vehicle,
        rtdas_planner::CoastMode::Neutral,
        rtdas_planner::RegenModel::Seed,
    );
    Planner::new(&vehicle, DriverStyle::normal(), model)
        .expect("planner")
        .plan(&horizon)
}

/// The profile speed at `offset_m`, interpolating the square of the speed.
fn profile_speed(plan: &Plan, offset_m: f64) -> f64 {
    let points = &plan.profile;
    let index = points
        .partition_point(|point| point.offset_m <= offset_m)
        .saturating_sub(1);
    match (points.get(index), points.get(index + 1)) {
        (Some(from), Some(to)) if to.offset_m > from.offset_m => {
            let share = (offset_m - from.offset_m) / (to.offset_m - from.offset_m);
            let sq =
                from.speed_mps.powi(2) + (to.speed_mps.powi(2) - from.speed_mps.powi(2)) * share;
            sq.sqrt()
        }
        (Some(from), _) => from.speed_mps,
        _ => f64::NAN,
    }
}

fn check(plan: &Plan, settings: DriveSettings, samples: &[DriveSample]) {
    let end_m = plan.profile.last().expect("profile").offset_m;
    assert_eq!(samples.first().map(|s| s.offset_m), Some(0.0));
    assert_eq!(samples.last().map(|s| s.offset_m), Some(end_m));
    for pair in samples.windows(2) {
        let [before, after] = pair else {
            unreachable!()
        };
        assert!((after.time_s - before.time_s - settings.period_s).abs() < 1e-9);
        let expected = (before.offset_m + before.speed_mps * settings.period_s).min(end_m);
        assert!(
            (after.offset_m - expected).abs() < 1e-9,
            "{before:?} -> {after:?}"
        );
    }
    for sample in samples {
        assert!(
            sample.speed_mps >= settings.creep_speed_mps - 1e-12,
            "{sample:?}"
        );
        let allowed = profile_speed(plan, sample.offset_m).max(settings.creep_speed_mps);
        assert!(
            sample.speed_mps <= allowed + 1e-9,
            "{sample:?} above {allowed}"
        );
    }
}

#[test]
fn the_drive_accelerates_in_closed_form_then_follows_the_profile_through_the_stop() {
    for hybrid in [false, true] {
        let plan = stop_road_plan(hybrid);
        let settings = DriveSettings::default();
        let samples = advised_drive(&plan, settings);
        check(&plan, settings, &samples);
        let cruise_mps = 25.0;
        // Acceleration from the creep speed: v(x)² = c² + 2 a x until the limit binds.
        let mut accelerating = 0;
        for sample in samples
            .iter()
            .take_while(|s| s.speed_mps < cruise_mps - 1e-9)
        {
            let expected = (1.0 + 2.0 * settings.acceleration_mps2 * sample.offset_m).sqrt();
            if sample.offset_m < 250.0 {
                accelerating += 1;
                assert!(
                    (sample.speed_mps - expected).abs() < 1e-9,
                    "{sample:?} vs {expected}"
                );
            }
        }
        assert!(accelerating > 150, "{accelerating} samples accelerating");
        // Once the ramp has reached the cruise speed (at (25² - 1) / 2 = 312 m), the drive is
        // the profile itself up to the stop, and it passes the stop at the creep speed.
        let stop = samples
            .iter()
            .min_by(|a, b| {
                (a.offset_m - 2000.0)
                    .abs()
                    .total_cmp(&(b.offset_m - 2000.0).abs())
            })
            .expect("samples");
        assert!(stop.speed_mps < 1.5, "{stop:?}");
        let release = plan
            .release_points
            .first()
            .expect("a release point")
            .offset_m;
        for sample in samples
            .iter()
            .filter(|s| s.offset_m > release.max(320.0) && s.offset_m < 1990.0)
        {
            let profile = profile_speed(&plan, sample.offset_m);
            assert!(
                (sample.speed_mps - profile.max(1.0)).abs() < 1e-9,
                "{sample:?} vs {profile}"
            );
        }
    }
}

#[test]
fn settings_that_are_not_positive_give_no_drive() {
    let plan = stop_road_plan(false);
    let base = DriveSettings::default();
    let cases = [
        DriveSettings {
            acceleration_mps2: 0.0,
            ..base
        },
        DriveSettings {
            creep_speed_mps: -1.0,
            ..base
        },
        DriveSettings {
            period_s: f64::NAN,
            ..base
        },
    ];
    for settings in cases {
        assert!(advised_drive(&plan, settings).is_empty(), "{settings:?}");
    }
}

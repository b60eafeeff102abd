//! Incremental replanning equals a full replan: seeded random roads delivered as windows
//! that grow at their far end (the last segment sometimes cut and completed later) and
//! forget road at their start; after every update the advisor's profile must equal
//! `Planner::plan` on the same window, and its certain end must be one the unknown road
//! cannot move.

mod support;

use rtdas_advisor::{PathPoint, PathProfile};
use rtdas_horizon::{Horizon, PathHorizon, PointFeature, PointKind};
use rtdas_planner::profile::ProfilePoint;
use rtdas_planner::style::DriverStyle;
use rtdas_planner::synthetic::XorShift;
use rtdas_planner::{DecelerationModelKind, Planner};

use support::{compact, hybrid, random_road, window};

/// Speeds must agree to this, km/h (the figure).
const SPEED_TOLERANCE_KMH: f64 = 1e-9;
/// Offsets must agree to this, m (path offsets are sums along a different origin).
const OFFSET_TOLERANCE_M: f64 = 1e-6;

/// Merges neighbours closer than the tolerances with the same mode (rounding of offsets
/// measured from different origins may split one point into two a few ulps apart).
fn merge_near(points: Vec<(f64, f64, &'static str)>) -> Vec<(f64, f64, &'static str)> {
    let mut merged: Vec<(f64, f64, &'static str)> = Vec::with_capacity(points.len());
    for point in points {
        if let Some(last) = merged.last() {
            if (point.0 - last.0).abs() <= OFFSET_TOLERANCE_M
                && (point.1 - last.1).abs() * 3.6 <= SPEED_TOLERANCE_KMH
                && point.2 == last.2
            {
                continue;
            }
        }
        merged.push(point);
    }
    merged
}

/// The profile points after the start (the start point may keep an upstream step of the
/// previous snapshot), as (offset from the start, speed, mode).
fn after_start_advisor(points: &[PathPoint], start_m: f64) -> Vec<(f64, f64, &'static str)> {
    points
        .iter()
        .filter(|point| point.path_offset_m > start_m + OFFSET_TOLERANCE_M)
        .map(|point| {
            (
                point.path_offset_m - start_m,
                point.speed_mps,
                point.mode.name(),
            )
        })
        .collect()
}

fn after_start_planner(points: &[ProfilePoint]) -> Vec<(f64, f64, &'static str)> {
    points
        .iter()
        .filter(|point| point.offset_m > OFFSET_TOLERANCE_M)
        .map(|point| (point.offset_m, point.speed_mps, point.mode.name()))
        .collect()
}

/// The advisor's profile of `path` against the planner's; `label` names the case.
fn check_equal(profile: &PathProfile, planner: &Planner, path: &PathHorizon, label: &str) {
    let reference = planner.plan(&path.horizon);
    let expected = merge_near(after_start_planner(&reference.profile));
    let actual = merge_near(after_start_advisor(profile.points(), path.start_offset_m));
    assert_eq!(
        actual.len(),
        expected.len(),
        "{label}: {} points vs the planner's {}",
        actual.len(),
        expected.len()
    );
    for (index, (a, e)) in actual.iter().zip(&expected).enumerate() {
        assert!(
            (a.0 - e.0).abs() <= OFFSET_TOLERANCE_M
                && (a.1 - e.1).abs() * 3.6 <= SPEED_TOLERANCE_KMH
                && a.2 == e.2,
            "{label}: point {index}: advisor {a:?} vs planner {e:?}"
        );
    }
}

/// The certain end is sound: the plan with a stop at the window's end has the same
/// profile before it.
fn check_certain(profile: &PathProfile, planner: &Planner, path: &PathHorizon, label: &str) {
    let horizon = &path.horizon;
    let mut points = horizon.points().to_vec();
    points.push(PointFeature {
        offset_m: horizon.length_m(),
        kind: PointKind::EndOfRoute,
    });
    let stopped = Horizon::new(horizon.segments().to_vec(), points).expect("valid");
    let optimistic = planner.plan(horizon).profile;
    let pessimistic = planner.plan(&stopped).profile;
    let certain_m = profile.certain_end_m() - path.start_offset_m;
    assert!(
        certain_m >= -OFFSET_TOLERANCE_M && certain_m <= horizon.length_m() + OFFSET_TOLERANCE_M,
        "{label}: certain end {certain_m} m outside the window"
    );
    let before = |profile: &[ProfilePoint]| -> Vec<(f64, f64)> {
        profile
            .iter()
            .filter(|point| point.offset_m < certain_m - OFFSET_TOLERANCE_M)
            .map(|point| (point.offset_m, point.speed_mps))
            .collect()
    };
    assert_eq!(
        before(&optimistic),
        before(&pessimistic),
        "{label}: a stop after the end changes the profile before the certain end {certain_m} m"
    );
}

/// Drives one random road through growing, trimmed windows; returns (updates, incremental).
fn check_growing(
    seed: u64,
    planner: &Planner,
    min_length_m: f64,
    max_length_m: f64,
) -> (usize, usize, usize) {
    let full = random_road(seed, 260, min_length_m, max_length_m);
    let mut random = XorShift::new(seed ^ 0x5eed);
    let mut profile = PathProfile::default();
    let mut first = 0;
    let mut end_m = random.uniform(300.0, 2500.0);
    let (mut updates, mut incremental, mut heads) = (0, 0, 0);
    let mut partial_envelopes = 0;
    let mut revision = 0;
    loop {
        revision += 1;
        let path = window(&full, first, end_m, 11, revision);
        let report = profile.update(&path, planner);
        updates += 1;
        if report.incremental {
            incremental += 1;
        }
        if report.head_segments > 0 {
            heads += 1;
        }
        if report.envelope_segments < path.horizon.segments().len() {
            partial_envelopes += 1;
        }
        let label = format!(
            "seed {seed}, revision {revision}, window [{:.1}, {end_m:.1}] m",
            path.start_offset_m
        );
        check_equal(&profile, planner, &path, &label);
        check_certain(&profile, planner, &path, &label);
        if end_m >= full.length_m() {
            break;
        }
        // Grow, sometimes by a part of a segment; sometimes forget whole segments.
        end_m += random.uniform(5.0, 900.0);
        if random.next_unit() < 0.5 {
            let last_allowed = full
                .segment_index_at(end_m.min(full.length_m()))
                .saturating_sub(1);
            first = (first + (random.next_unit() * 6.0) as usize)
                .min(last_allowed)
                .max(first);
        }
    }
    // Most updates after the first kept part of the old envelope and critical points.
    assert!(
        partial_envelopes * 2 >= updates - 1,
        "seed {seed}: only {partial_envelopes} of {updates} updates kept the old envelope"
    );
    (updates, incremental, heads)
}

#[test]
fn incremental_replans_equal_full_plans_on_random_growing_windows() {
    let cases = [
        (
            "compact, neutral",
            compact(),
            DecelerationModelKind::NeutralCoasting,
            5.0,
            120.0,
        ),
        (
            "compact, in gear",
            compact(),
            DecelerationModelKind::InGearCoasting,
            5.0,
            60.0,
        ),
        (
            "hybrid, seed",
            hybrid(),
            DecelerationModelKind::SeedRegen,
            5.0,
            200.0,
        ),
        (
            "hybrid, exact",
            hybrid(),
            DecelerationModelKind::ExactRegen,
            2.0,
            40.0,
        ),
    ];
    let mut total_updates = 0;
    let mut total_incremental = 0;
    let mut total_heads = 0;
    for (label, vehicle, model, min_length_m, max_length_m) in cases {
        let planner = Planner::new(&vehicle, DriverStyle::normal(), model).expect(label);
        for seed in 1..=12 {
            let (updates, incremental, heads) =
                check_growing(seed, &planner, min_length_m, max_length_m);
            total_updates += updates;
            total_incremental += incremental;
            total_heads += heads;
        }
    }
    // Most updates must have kept the old profile (else the test checks full replans only).
    assert!(
        total_incremental * 10 >= total_updates * 7,
        "only {total_incremental} of {total_updates} updates were incremental"
    );
    // Some kept the road but re-passed a head whose bend run the trimming cut.
    assert!(total_heads > 0, "no update re-passed a changed head");
    eprintln!("{total_updates} updates, {total_incremental} incremental, {total_heads} with a changed head");
}

/// `path` with a stop `offset_m` after its start.
fn with_stop(path: PathHorizon, offset_m: f64) -> PathHorizon {
    let mut points = path.horizon.points().to_vec();
    points.push(PointFeature {
        offset_m,
        kind: PointKind::Stop,
    });
    let horizon = Horizon::new(path.horizon.segments().to_vec(), points).expect("valid");
    PathHorizon { horizon, ..path }
}

#[test]
fn a_new_path_or_a_changed_road_is_a_full_replan() {
    let vehicle = compact();
    let planner = Planner::new(
        &vehicle,
        DriverStyle::normal(),
        DecelerationModelKind::NeutralCoasting,
    )
    .expect("planner");
    let full = random_road(3, 200, 10.0, 80.0);
    let other = random_road(4, 200, 10.0, 80.0);
    let mut profile = PathProfile::default();
    // (snapshot, expected incremental)
    let cases: Vec<(&str, PathHorizon, bool)> = vec![
        ("first snapshot", window(&full, 0, 3000.0, 1, 1), false),
        ("extension", window(&full, 0, 4000.0, 1, 2), true),
        ("another path id", window(&full, 0, 5000.0, 2, 3), false),
        (
            "same id, another road",
            window(&other, 0, 5000.0, 2, 4),
            false,
        ),
        ("trimmed and grown", window(&other, 5, 6000.0, 2, 5), true),
        (
            "a stop appears in the middle",
            with_stop(window(&other, 5, 6000.0, 2, 6), 2500.0),
            true,
        ),
        ("the stop goes again", window(&other, 5, 6000.0, 2, 7), true),
    ];
    for (label, path, expected) in cases {
        let report = profile.update(&path, &planner);
        assert_eq!(report.incremental, expected, "{label}: {report:?}");
        check_equal(&profile, &planner, &path, label);
    }
}

//! The whole chain on the real bundled routes: route horizon → ADASIS v2 provider frames →
//! candump text → parsed back → reconstructor → advisor. The release points the advisor
//! announces from the reconstructed horizon must be within 5 m of the planner's release
//! points from the original route horizon (issue 4's acceptance), for the conventional car
//! and the hybrid.
//!
//! The vehicle drives the plan's advised drive (`rtdas_planner::drive`); the advisor gets
//! its wheel speed as a car's advisor would (POSITION carries speed in 0.2 m/s steps only,
//! and the release point for a speed moves by several metres per 0.1 m/s on a gentle
//! coast).

mod support;

use rtdas_adasis::candump::{parse_log, write_log_line};
use rtdas_adasis::provider::{Provider, ProviderConfig, TimedFrame, VehicleState};
use rtdas_adasis::reconstruct::{Reconstructor, ReconstructorConfig};
use rtdas_adasis::{ByteOrder, LoggedFrame};
use rtdas_advisor::{Advisor, AdvisorSettings, Advisory, CanAdvisor};
use rtdas_horizon::Horizon;
use rtdas_planner::drive::{advised_drive, DriveSettings};
use rtdas_planner::style::DriverStyle;
use rtdas_planner::{DecelerationModelKind, Planner};

use support::{andorra_route_horizons, compact, hybrid};

const AGREEMENT_M: f64 = 5.0;

/// One `release_gas` heard: where the vehicle was, its speed, the announced release point.
#[derive(Debug, Clone, Copy)]
struct Heard {
    at_m: f64,
    speed_mps: f64,
    release_m: f64,
    critical_m: f64,
}

/// A wheel speed reading: time, s, and speed, m/s.
type WheelSpeed = (f64, f64);

/// The provider's frames for a drive along `horizon`, through candump text and back.
fn frames_through_candump(
    horizon: &Horizon,
    planner: &Planner,
    order: ByteOrder,
) -> (Vec<(f64, LoggedFrame)>, Vec<WheelSpeed>) {
    let plan = planner.plan(horizon);
    let drive = advised_drive(
        &plan,
        DriveSettings {
            period_s: 0.05,
            ..DriveSettings::default()
        },
    );
    let config = ProviderConfig {
        byte_order: order,
        ..ProviderConfig::default()
    };
    let mut provider = Provider::new(horizon, config).expect("provider");
    let mut text = String::new();
    let mut timed: Vec<TimedFrame> = Vec::new();
    let mut speeds = Vec::with_capacity(drive.len());
    for sample in &drive {
        provider
            .step(
                VehicleState {
                    time_s: sample.time_s,
                    offset_m: sample.offset_m,
                    speed_mps: sample.speed_mps,
                },
                &mut timed,
            )
            .expect("provider step");
        speeds.push((sample.time_s, sample.speed_mps));
    }
    for frame in &timed {
        let logged = LoggedFrame {
            timestamp_us: Some((frame.time_s * 1e6).round() as u64),
            interface: "can0".to_owned(),
            frame: frame.frame,
            len: 8,
        };
        text.push_str(&write_log_line(&logged));
        text.push('\n');
    }
    let parsed = parse_log(&text).expect("the written log parses");
    let frames = parsed
        .into_iter()
        .map(|logged| {
            (
                logged.timestamp_us.expect("timestamp") as f64 * 1e-6,
                logged,
            )
        })
        .collect();
    (frames, speeds)
}

fn check(name: &str, horizon: &Horizon, planner: &Planner, order: ByteOrder) -> (usize, f64) {
    let plan = planner.plan(horizon);
    let (frames, speeds) = frames_through_candump(horizon, planner, order);
    let advisor = Advisor::new(planner.clone(), AdvisorSettings::default()).expect("advisor");
    let config = ReconstructorConfig {
        byte_order: order,
        ..ReconstructorConfig::default()
    };
    let mut chain = CanAdvisor::new(Reconstructor::new(config), advisor);
    let mut heard: Vec<Heard> = Vec::new();
    let mut no_advice = Vec::new();
    let mut speed_index = 0;
    let end_s = speeds.last().expect("a drive").0;
    let mut next_tick_s = 0.0;
    for (time_s, logged) in &frames {
        // Ticks and wheel speeds due before this frame, in time order.
        loop {
            let speed_s = speeds
                .get(speed_index + 1)
                .map(|&(at_s, _)| at_s)
                .filter(|&at_s| at_s < *time_s);
            let tick_s = Some(next_tick_s).filter(|&at_s| at_s < *time_s);
            match (speed_s, tick_s) {
                (Some(at_s), tick) if tick.map_or(true, |tick_s| at_s <= tick_s) => {
                    speed_index += 1;
                    chain.vehicle_speed(at_s, speeds[speed_index].1);
                }
                (_, Some(at_s)) => {
                    chain.tick(at_s);
                    next_tick_s += 0.1;
                }
                _ => break,
            }
        }
        chain.frame(*time_s, &logged.frame);
        match chain.advisor().current() {
            Advisory::ReleaseGas(release) if release.distance_to_release_m > 0.5 => {
                heard.push(Heard {
                    at_m: release.path_offset_m,
                    speed_mps: release.speed_mps,
                    release_m: release.release_path_offset_m,
                    critical_m: release.critical_path_offset_m,
                })
            }
            Advisory::NoAdvice(no) if *time_s > 1.0 && *time_s < end_s - 1.0 => {
                no_advice.push(no.clone())
            }
            _ => {}
        }
    }
    assert!(
        no_advice.is_empty(),
        "{name}: no advice on clean data: {:?}",
        &no_advice[..no_advice.len().min(3)]
    );
    let diagnostics = chain.diagnostics();
    assert_eq!(
        diagnostics.decode_errors.invalid_code + diagnostics.decode_errors.unsupported_type,
        0
    );
    assert_eq!(
        diagnostics.counter_gaps.total(),
        0,
        "{name}: no frame was lost"
    );
    // Announcements made at the cruise speed, the cruise unchanged up to the release point:
    // each must be a planner release point of the original horizon, within 5 m. A release
    // whose deceleration is at most 5 m long is, within 5 m, no release at all: the
    // curvature code's bands turn a curve at 40.0 km/h into one at 39.97 km/h, and such
    // "releases" 0.1 m before a curve appear on one side only.
    let cruise_at = |offset_m: f64| {
        plan.cruise_speed_mps[horizon.segment_index_at(offset_m.clamp(0.0, horizon.length_m()))]
    };
    let at_cruise = |at_m: f64, speed_mps: f64, release_m: f64| {
        (cruise_at(at_m) - speed_mps).abs() <= 1e-6
            && (cruise_at(release_m - 0.01) - speed_mps).abs() <= 1e-6
    };
    let mut matched = 0;
    let mut negligible = 0;
    let mut worst_m: f64 = 0.0;
    for announcement in &heard {
        if !at_cruise(
            announcement.at_m,
            announcement.speed_mps,
            announcement.release_m,
        ) {
            continue;
        }
        let nearest_m = plan
            .release_points
            .iter()
            .map(|release| (release.offset_m - announcement.release_m).abs())
            .fold(f64::INFINITY, f64::min);
        if nearest_m > AGREEMENT_M
            && announcement.critical_m - announcement.release_m <= AGREEMENT_M
        {
            negligible += 1;
            continue;
        }
        matched += 1;
        worst_m = worst_m.max(nearest_m);
        assert!(
            nearest_m <= AGREEMENT_M,
            "{name}: announced release at {:.1} m (vehicle at {:.1} m, {:.1} km/h) is {nearest_m:.1} m from the nearest planner release: {announcement:?}",
            announcement.release_m,
            announcement.at_m,
            announcement.speed_mps * 3.6
        );
    }
    // And the other way: every planner release point with more than 5 m of deceleration
    // that the drive reaches at the cruise speed (it follows the profile) was announced.
    let mut announced = 0;
    for release in &plan.release_points {
        let reached = heard.iter().any(|h| {
            (h.at_m - (release.offset_m - 20.0)).abs() < 20.0
                && (h.speed_mps - release.speed_mps).abs() <= 1e-6
        });
        if release.coast_length_m <= AGREEMENT_M || !reached {
            continue;
        }
        announced += 1;
        let nearest_m = heard
            .iter()
            .map(|h| (h.release_m - release.offset_m).abs())
            .fold(f64::INFINITY, f64::min);
        worst_m = worst_m.max(nearest_m);
        assert!(
            nearest_m <= AGREEMENT_M,
            "{name}: the planner's release at {:.1} m ({:.1} km/h, {:?}) was announced {nearest_m:.1} m away at best",
            release.offset_m,
            release.speed_mps * 3.6,
            release.critical_kind
        );
    }
    eprintln!("{name}: {announced} planner releases announced, {negligible} announcements of at most {AGREEMENT_M} m of deceleration without a planner release");
    (matched, worst_m)
}

#[test]
fn release_points_through_can_match_the_planner_on_the_bundled_routes() {
    let names = [
        "andorra-la-vella--pas-de-la-casa",
        "andorra-la-vella--sant-julia-de-loria",
    ];
    let horizons = andorra_route_horizons(&names);
    let cases = [
        (
            compact(),
            DecelerationModelKind::NeutralCoasting,
            ByteOrder::Motorola,
        ),
        (
            hybrid(),
            DecelerationModelKind::ExactRegen,
            ByteOrder::Intel,
        ),
    ];
    for (vehicle, model, order) in cases {
        let planner = Planner::new(&vehicle, DriverStyle::normal(), model).expect("planner");
        for (name, horizon) in names.iter().zip(&horizons) {
            let label = format!("{name}, {}, {order:?}", model.name());
            let (matched, worst_m) = check(&label, horizon, &planner, order);
            eprintln!("{label}: {matched} announcements at cruise checked, worst {worst_m:.2} m from a planner release");
            assert!(
                matched >= 50,
                "{label}: only {matched} announcements checked"
            );
        }
    }
}

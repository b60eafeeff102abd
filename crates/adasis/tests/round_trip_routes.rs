//! The bundled routes through the whole chain: route horizon → provider → frames →
//! candump text → parsed frames → reconstructor → path horizon, compared with the original
//! at many vehicle positions, for both byte orders and both CAN-id schemes.

#[path = "reconstruct_support/mod.rs"]
mod support;

use rtdas_adasis::candump::{parse_log, write_log};
use rtdas_adasis::{
    ByteOrder, CanIds, LoggedFrame, Provider, ProviderConfig, Reconstructor, ReconstructorConfig,
};
use rtdas_horizon::{Horizon, PointKind};

use support::{compare, drive, route_horizons, Comparison};

/// The candump epoch of the drives, s.
const EPOCH_S: u64 = 1_765_000_000;

struct Outcome {
    comparison: Comparison,
    checks: usize,
    unavailable: usize,
    frames: usize,
    frames_per_km: f64,
    paths_created: u64,
    paths_removed: u64,
}

/// Drives `horizon` at 20 m/s, through candump text, and compares every 5 s of driving.
fn round_trip(name: &str, horizon: &Horizon, order: ByteOrder, can_ids: CanIds) -> Outcome {
    let config = ProviderConfig {
        byte_order: order,
        can_ids,
        ..ProviderConfig::default()
    };
    let mut provider = Provider::new(horizon, config).expect(name);
    let frames = drive(&mut provider, horizon.length_m(), 20.0, 5.0);
    let logged: Vec<LoggedFrame> = frames
        .iter()
        .map(|timed| {
            let timestamp_us = EPOCH_S * 1_000_000 + (timed.time_s * 1e6).round() as u64;
            LoggedFrame::new(
                Some(timestamp_us),
                "can0",
                timed.frame.id,
                &timed.frame.payload,
            )
            .expect("8 bytes")
        })
        .collect();
    let parsed = parse_log(&write_log(&logged)).expect("candump text parses back");
    assert_eq!(parsed, logged, "{name}: candump round trip");
    let mut reconstructor = Reconstructor::new(ReconstructorConfig {
        byte_order: order,
        ..ReconstructorConfig::default()
    });
    let mut comparison = Comparison::default();
    let (mut checks, mut unavailable) = (0, 0);
    let mut next_check_s = 5.0;
    let length_m = horizon.length_m();
    for frame in &parsed {
        let time_s = (frame.timestamp_us.expect("timed") - EPOCH_S * 1_000_000) as f64 / 1e6;
        if time_s >= next_check_s {
            next_check_s += 5.0;
            let vehicle_m = (time_s * 20.0).min(length_m);
            match reconstructor.path_horizon(time_s) {
                Ok(path) => {
                    let found = compare(horizon, &path, 0).unwrap_or_else(|problem| {
                        panic!("{name} {order:?} at {vehicle_m:.0} m: {problem}")
                    });
                    comparison = comparison.worst(found);
                    // Known ahead: up to the provider's 8 km edge (less the spot spacing
                    // and what the cycle's budget has not sent yet), or the route's end.
                    let wanted_m = (vehicle_m + 8000.0 - 400.0).min(length_m - 1.0);
                    assert!(
                        path.end_offset_m() >= wanted_m,
                        "{name} at {vehicle_m:.0} m: known to {:.0} m only",
                        path.end_offset_m()
                    );
                    assert!(path.start_offset_m <= vehicle_m - 1.0 || vehicle_m < 41.0);
                    checks += 1;
                }
                Err(why) => {
                    assert!(time_s < 3.0, "{name} {order:?} at {time_s} s: {why}");
                    unavailable += 1;
                }
            }
        }
        reconstructor.push(time_s, &frame.frame);
    }
    let diagnostics = reconstructor.diagnostics();
    assert_eq!(diagnostics.counter_gaps.total(), 0);
    assert_eq!(
        diagnostics.decode_errors.invalid_code + diagnostics.decode_errors.unsupported_type,
        0
    );
    assert_eq!(diagnostics.holes_opened, 0);
    assert!(diagnostics.retransmissions > 0);
    assert_eq!(
        diagnostics.retransmissions_filled + diagnostics.retransmissions_corrected,
        0
    );
    // Side paths: one created per side road with a sub-path (plus the main path), each
    // pruned once the horizon start has passed its node (all but those of the last 80 m,
    // where the drive ends). Not one was created twice (recycling of indices included).
    let counts = provider.planned_counts();
    let with_path = (counts.side_road - counts.side_road_without_path) as u64;
    assert_eq!(diagnostics.paths_created, 1 + with_path, "{name}");
    let near_end = horizon
        .points()
        .iter()
        .filter(|point| {
            matches!(point.kind, PointKind::SideRoad { .. }) && point.offset_m > length_m - 80.0
        })
        .count() as u64;
    assert!(
        diagnostics.paths_removed <= with_path && diagnostics.paths_removed + near_end >= with_path,
        "{name}: {} of {with_path} side paths removed",
        diagnostics.paths_removed
    );
    let stats = provider.stats();
    Outcome {
        paths_created: diagnostics.paths_created,
        paths_removed: diagnostics.paths_removed,
        comparison,
        checks,
        unavailable,
        frames: frames.len(),
        frames_per_km: stats.data as f64 / (length_m / 1000.0),
    }
}

#[test]
fn bundled_routes_round_trip_through_candump() {
    let routes = route_horizons();
    assert_eq!(routes.len(), 3);
    let schemes = [
        (ByteOrder::Motorola, CanIds::FISKER),
        (ByteOrder::Intel, CanIds::SINGLE_EXTENDED),
        (ByteOrder::Intel, CanIds::FISKER),
        (ByteOrder::Motorola, CanIds::SINGLE_EXTENDED),
    ];
    let mut total = Comparison::default();
    for (index, (name, horizon)) in routes.iter().enumerate() {
        // Every scheme once: the CG-2 (33 km, across four offset wraps) in the first two,
        // the other routes in one each.
        let used: Vec<_> = if index == 0 {
            schemes[..2].to_vec()
        } else {
            vec![schemes[index + 1]]
        };
        for (order, can_ids) in used {
            let outcome = round_trip(name, horizon, order, can_ids);
            println!(
                "{name} {order:?} {can_ids:?}: {:.1} km, {} checks ({} unavailable at start), {} frames, {:.1} new data frames/km, paths created {} removed {}, worst {:?}",
                horizon.length_m() / 1000.0,
                outcome.checks,
                outcome.unavailable,
                outcome.frames,
                outcome.frames_per_km,
                outcome.paths_created,
                outcome.paths_removed,
                outcome.comparison
            );
            assert!(outcome.checks as f64 >= horizon.length_m() / 20.0 / 5.0 - 2.0);
            assert!(outcome.comparison.points > 0);
            total = total.worst(outcome.comparison);
        }
    }
    assert!(
        routes[0].1.length_m() > 3.0 * 8191.0,
        "the CG-2 crosses the offset wrap"
    );
    assert!(total.curvature_error_half_steps <= 1.0 + 1e-9);
    assert!(total.point_offset_error_m <= 1.0);
    assert!(total.side_roads > 0, "side roads compared");
}

//! A replay built from a real bundled route (Andorra la Vella to Sant Julià de Lòria on
//! the CG-1, 7.1 km; OpenStreetMap and SRTM) through the whole CAN chain: the header
//! carries the plan, the samples follow the advised drive, and the cue sequence is the
//! advisor's: countdowns that end in `due` (or brake_needed or clear), no `no_advice` on
//! clean data after the first horizon, and release points where the planner puts them.

mod support;

use rtdas_advisor::Advisory;
use rtdas_dashboard::{display_frame, Cue, ViewSettings, REPLAY_FORMAT, REPLAY_VERSION};
use rtdas_planner::drive::advised_drive;

const ROUTE: &str = "andorra-la-vella--sant-julia-de-loria";

/// Within this distance an announced release point is the planner's, m (issue 4's
/// acceptance figure).
const AGREEMENT_M: f64 = 5.0;

#[test]
fn the_replay_of_a_bundled_route_carries_the_plan_the_drive_and_the_advisors_cues() {
    let horizon = support::andorra_route_horizon(ROUTE);
    let planner = support::compact_planner();
    let plan = planner.plan(&horizon);
    let replay = support::andorra_replay(ROUTE);
    let header = &replay.header;

    // The header is the plan of the same horizon.
    assert_eq!(
        (header.format.as_str(), header.version),
        (REPLAY_FORMAT, REPLAY_VERSION)
    );
    assert_eq!(header.length_m, horizon.length_m());
    assert_eq!(
        header.attribution.as_deref(),
        Some(rtdas_map::OSM_ATTRIBUTION)
    );
    assert_eq!(header.profile.len(), plan.profile.len());
    assert_eq!(header.critical_points.len(), plan.critical_points.len());
    assert_eq!(header.release_points.len(), plan.release_points.len());
    for (mark, point) in header.profile.iter().zip(&plan.profile) {
        assert_eq!(
            (mark.offset_m, mark.speed_mps, mark.mode),
            (point.offset_m, point.speed_mps, point.mode)
        );
    }
    header.validate().expect("a valid header");

    // The samples are the advised drive at 10 Hz (the drive runs at 20 Hz), to its end.
    let drive = advised_drive(&plan, rtdas_dashboard::BuildSettings::default().drive);
    let end_s = drive.last().expect("a drive").time_s;
    let ticks_before_end = (0..)
        .take_while(|&tick| f64::from(tick) * 0.1 < end_s)
        .count();
    assert_eq!(replay.samples.len(), ticks_before_end + 1);
    for (index, sample) in replay.samples.iter().enumerate() {
        assert_eq!(sample.time_s, index as f64 * 0.1);
        let driven = drive[(2 * index).min(drive.len() - 1)];
        assert_eq!(
            (sample.offset_m, sample.speed_mps),
            (driven.offset_m, driven.speed_mps)
        );
    }
    assert_eq!(
        replay.samples.last().expect("samples").offset_m,
        horizon.length_m()
    );

    // No advice only before the first horizon has come in (the provider's first cycle).
    let first_advice = replay
        .samples
        .iter()
        .position(|sample| !matches!(sample.advisory, Advisory::NoAdvice(_)))
        .expect("some advice");
    assert!(
        replay.samples[first_advice].time_s <= 0.5,
        "first advice at {first_advice}"
    );
    let late_no_advice: Vec<_> = replay.samples[first_advice..]
        .iter()
        .filter(|sample| matches!(sample.advisory, Advisory::NoAdvice(_)))
        .collect();
    assert!(
        late_no_advice.is_empty(),
        "no advice on clean data: {:?}",
        &late_no_advice[..late_no_advice.len().min(3)]
    );

    // Countdowns: each release_gas sample's time is its distance at the current speed;
    // a countdown (due = false) ends in due, brake_needed, clear or a countdown to another
    // target; never in no advice.
    let mut endings = [0usize; 4]; // due, brake, clear, another target
    for pair in replay.samples.windows(2) {
        if let Advisory::ReleaseGas(release) = &pair[0].advisory {
            let expected_s = release.distance_to_release_m / release.speed_mps;
            assert!(
                (release.time_to_release_s - expected_s).abs() <= 1e-9 * expected_s.max(1.0),
                "{release:?}"
            );
            assert!(
                release.distance_to_release_m >= 0.0
                    && release.critical_distance_m >= release.distance_to_release_m
            );
            if release.due {
                continue;
            }
            match &pair[1].advisory {
                Advisory::ReleaseGas(next) if next.due => endings[0] += 1,
                Advisory::ReleaseGas(next) => {
                    // Still counting down to the same target: the distance shrinks.
                    if (next.critical_path_offset_m - release.critical_path_offset_m).abs() <= 1.0 {
                        assert!(
                            next.distance_to_release_m < release.distance_to_release_m + 1.0,
                            "{release:?} then {next:?}"
                        );
                    } else {
                        endings[3] += 1;
                    }
                }
                Advisory::BrakeNeeded(_) => endings[1] += 1,
                Advisory::Clear(_) => endings[2] += 1,
                Advisory::NoAdvice(no) => panic!("a countdown ended in no advice: {no:?}"),
            }
        }
    }
    eprintln!(
        "{ROUTE}: countdowns ending in due {}, brake_needed {}, clear {}, another target {}",
        endings[0], endings[1], endings[2], endings[3]
    );
    assert!(endings[0] >= 20, "countdowns ending in due: {endings:?}");

    // Where the drive reaches a planner release point at the planner's cruise speed, the
    // advisor said `due` for that release point (within 5 m).
    let mut checked = 0;
    for release in plan
        .release_points
        .iter()
        .filter(|release| release.coast_length_m > AGREEMENT_M)
    {
        let at = replay
            .samples
            .partition_point(|sample| sample.offset_m < release.offset_m - 10.0);
        let cruising = replay.samples[at..]
            .iter()
            .take_while(|sample| sample.offset_m <= release.offset_m)
            .all(|sample| (sample.speed_mps - release.speed_mps).abs() <= 1e-6);
        if !cruising || at == replay.samples.len() {
            continue;
        }
        checked += 1;
        let nearest_m = replay
            .samples
            .iter()
            .filter_map(|sample| match &sample.advisory {
                Advisory::ReleaseGas(due) if due.due => {
                    Some((due.release_path_offset_m - release.offset_m).abs())
                }
                _ => None,
            })
            .fold(f64::INFINITY, f64::min);
        assert!(
            nearest_m <= AGREEMENT_M,
            "release at {:.1} m: nearest due {nearest_m:.1} m away",
            release.offset_m
        );
    }
    eprintln!("{ROUTE}: {checked} of {} planner release points reached at cruise speed, each announced due within {AGREEMENT_M} m", plan.release_points.len());
    assert!(checked >= 15, "only {checked} release points checked");

    // The display: every release cue names its critical point with the planner's sentence.
    let view = ViewSettings::default();
    for (index, sample) in replay.samples.iter().enumerate() {
        let frame = display_frame(Some(header), index, sample, &view);
        match (&frame.cue, &sample.advisory) {
            (
                Cue::Release {
                    critical_kind: Some(_),
                    detail,
                    target_speed_kmh,
                    ..
                },
                Advisory::ReleaseGas(release),
            ) => {
                assert!(!detail.is_empty(), "no sentence for {release:?}");
                assert_eq!(*target_speed_kmh, release.critical_speed_mps * 3.6);
            }
            (Cue::Release { .. }, Advisory::ReleaseGas(_))
            | (Cue::Brake { .. }, Advisory::BrakeNeeded(_))
            | (Cue::Clear { .. }, Advisory::Clear(_))
            | (Cue::NoAdvice { .. }, Advisory::NoAdvice(_)) => {}
            (cue, advisory) => panic!("{cue:?} for {advisory:?}"),
        }
        let ahead = frame.ahead.expect("the strip");
        assert!(ahead.profile.len() >= 2);
    }
}

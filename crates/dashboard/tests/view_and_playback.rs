//! The state the page shows and when: the profile speed between points (closed form),
//! the strip's window, the cue's words, the page header, and the playback schedule.

use rtdas_advisor::{Advisory, Clear, NoAdvice, NoAdviceReason, ReleaseGas};
use rtdas_dashboard::{
    ahead, cue, page_header, parse_replay, profile_speed_mps, CriticalMark, CruiseStep, Cue,
    ParsedReplay, Playback, ProfileMark, ReleaseMark, ReplayHeader, Sample, ViewSettings,
    PROBLEMS_SHOWN, REPLAY_FORMAT, REPLAY_VERSION,
};
use rtdas_planner::critical_points::CriticalKind;
use rtdas_planner::ProfileMode;

fn mark(offset_m: f64, speed_mps: f64, mode: ProfileMode) -> ProfileMark {
    ProfileMark {
        offset_m,
        speed_mps,
        mode,
    }
}

/// A 3 km road: cruise at 25 m/s, a coast from 800 m down to a 10 m/s curve at 1000 m, a
/// step back up to 25 m/s at 1200 m (two points at one offset), a stop at the end.
fn road() -> ReplayHeader {
    ReplayHeader {
        format: REPLAY_FORMAT.into(),
        version: REPLAY_VERSION,
        label: "test road".into(),
        vehicle: "test car".into(),
        attribution: None,
        length_m: 3000.0,
        profile: vec![
            mark(0.0, 25.0, ProfileMode::Cruise),
            mark(800.0, 25.0, ProfileMode::Coast),
            mark(1000.0, 10.0, ProfileMode::Cruise),
            mark(1200.0, 10.0, ProfileMode::Cruise),
            mark(1200.0, 25.0, ProfileMode::Cruise),
            mark(2900.0, 25.0, ProfileMode::Brake),
            mark(3000.0, 0.0, ProfileMode::Cruise),
        ],
        cruise: vec![
            CruiseStep {
                from_m: 0.0,
                speed_mps: 25.0,
            },
            CruiseStep {
                from_m: 1000.0,
                speed_mps: 10.0,
            },
            CruiseStep {
                from_m: 1200.0,
                speed_mps: 25.0,
            },
        ],
        critical_points: vec![
            CriticalMark {
                offset_m: 1000.0,
                speed_mps: 10.0,
                kind: CriticalKind::Curve,
                reason: "curve: 36 km/h".into(),
            },
            CriticalMark {
                offset_m: 3000.0,
                speed_mps: 0.0,
                kind: CriticalKind::EndOfRoute,
                reason: "end of the route".into(),
            },
        ],
        release_points: vec![ReleaseMark {
            offset_m: 800.0,
            speed_mps: 25.0,
            critical_offset_m: 1000.0,
        }],
    }
}

#[test]
fn the_profile_speed_is_linear_in_the_square_of_the_speed_between_points() {
    let header = road();
    let cases = [
        (-5.0, 25.0),                               // before the start: the first point
        (400.0, 25.0),                              // cruise
        (900.0, ((625.0f64 + 100.0) / 2.0).sqrt()), // half-way down the coast
        (950.0, (625.0f64 + (100.0 - 625.0) * 0.75).sqrt()),
        (1200.0, 25.0), // at the step: the higher speed after it
        (1199.0, 10.0),
        (2950.0, (625.0f64 / 2.0).sqrt()), // braking to the stop
        (3000.0, 0.0),
        (3500.0, 0.0), // past the end: the last point
    ];
    for (offset_m, expected_mps) in cases {
        let speed_mps = profile_speed_mps(&header.profile, offset_m).expect("a profile");
        assert!(
            (speed_mps - expected_mps).abs() <= 1e-12,
            "at {offset_m} m: {speed_mps} m/s, expected {expected_mps}"
        );
    }
    assert_eq!(profile_speed_mps(&[], 10.0), None);
}

#[test]
fn the_strip_shows_the_window_ahead_in_distances_from_the_vehicle() {
    let header = road();
    let view = ViewSettings {
        ahead_m: 1500.0,
        behind_m: 100.0,
    };
    let strip = ahead(&header, 500.0, &view);
    assert_eq!((strip.from_m, strip.to_m), (-100.0, 1500.0));
    // Profile: the points from 0 (bracketing the window's start at 400 m) to 2900 m
    // (bracketing its end at 2000 m).
    let distances: Vec<f64> = strip.profile.iter().map(|point| point.distance_m).collect();
    assert_eq!(distances, [-500.0, 300.0, 500.0, 700.0, 700.0, 2400.0]);
    assert_eq!(strip.profile[2].speed_kmh, 36.0);
    let cruise: Vec<(f64, f64)> = strip
        .cruise
        .iter()
        .map(|step| (step.distance_m, step.speed_kmh))
        .collect();
    assert_eq!(cruise, [(-500.0, 90.0), (500.0, 36.0), (700.0, 90.0)]);
    assert_eq!(strip.critical.len(), 1);
    assert_eq!(
        (
            strip.critical[0].distance_m,
            strip.critical[0].label.as_str()
        ),
        (500.0, "Curve")
    );
    assert_eq!(strip.release_m, [300.0]);
    assert_eq!(strip.end_m, None);
    // Near the end, the end and the stop are in the window, the release point is behind it.
    let strip = ahead(&header, 2000.0, &view);
    assert_eq!(strip.end_m, Some(1000.0));
    assert_eq!(strip.critical[0].label, "End of route");
    assert!(strip.release_m.is_empty());
}

fn release(
    due: bool,
    critical_kind: Option<CriticalKind>,
    critical_path_offset_m: f64,
) -> Advisory {
    Advisory::ReleaseGas(ReleaseGas {
        time_s: 10.0,
        path_offset_m: 600.0,
        speed_mps: 25.0,
        release_path_offset_m: 800.0,
        distance_to_release_m: 200.0,
        time_to_release_s: 8.0,
        due,
        mode: ProfileMode::Coast,
        critical_kind,
        critical_path_offset_m,
        critical_distance_m: critical_path_offset_m - 600.0,
        critical_speed_mps: 10.0,
        arrival_speed_mps: 10.0,
        coast_duration_s: 11.4,
        brake_length_m: 0.0,
    })
}

fn clear(time_s: f64) -> Advisory {
    Advisory::Clear(Clear {
        time_s,
        path_offset_m: 0.0,
        speed_mps: 20.0,
        preview_m: 160.0,
    })
}

fn no_advice(reason: NoAdviceReason) -> Advisory {
    Advisory::NoAdvice(NoAdvice {
        time_s: Some(0.0),
        reason,
        detail: "position 2.5 s old".into(),
    })
}

#[test]
fn the_cue_says_what_to_do_for_what_in_words() {
    let header = road();
    let check = |advisory: Advisory, expected: Cue| {
        assert_eq!(cue(Some(&header), &advisory), expected, "{advisory:?}");
    };
    let release_cue = |due, kind, detail: &str| Cue::Release {
        due,
        distance_m: 200.0,
        time_s: 8.0,
        target_speed_kmh: 36.0,
        arrival_speed_kmh: 36.0,
        reason: rtdas_dashboard::kind_label(kind).into(),
        critical_kind: kind,
        detail: detail.into(),
        critical_distance_m: 400.0 + (if detail.is_empty() { 10.0 } else { 2.0 }),
        mode: ProfileMode::Coast,
        brake_length_m: 0.0,
    };
    // The critical point 2 m from the advisor's target (whole metres on the wire) is found.
    check(
        release(false, Some(CriticalKind::Curve), 1002.0),
        release_cue(false, Some(CriticalKind::Curve), "curve: 36 km/h"),
    );
    check(
        release(true, Some(CriticalKind::Curve), 1002.0),
        release_cue(true, Some(CriticalKind::Curve), "curve: 36 km/h"),
    );
    // 10 m off, or of another kind: no sentence; no kind: the envelope's words.
    check(
        release(false, Some(CriticalKind::Curve), 1010.0),
        release_cue(false, Some(CriticalKind::Curve), ""),
    );
    check(release(false, None, 1010.0), release_cue(false, None, ""));
    assert_eq!(rtdas_dashboard::kind_label(None), "Slower road ahead");
    check(clear(1.0), Cue::Clear { preview_m: 160.0 });
    check(
        no_advice(NoAdviceReason::PositionStale),
        Cue::NoAdvice {
            reason: NoAdviceReason::PositionStale,
            title: "Position lost".into(),
            detail: "position 2.5 s old".into(),
        },
    );
}

#[test]
fn the_page_header_lists_the_first_bad_lines_with_the_file_name() {
    let text: String = (0..25).map(|index| format!("bad {index}\n")).collect();
    let parsed = parse_replay(&text);
    let header = page_header("drive.jsonl", &parsed, 8.0);
    assert_eq!(header.problem_count, 25);
    assert_eq!(header.problems.len(), PROBLEMS_SHOWN);
    assert!(
        header.problems[0].starts_with("drive.jsonl: line 1: not JSON"),
        "{}",
        header.problems[0]
    );
    assert_eq!(
        (header.sample_count, header.length_m, header.speedup),
        (0, None, 8.0)
    );
    let fine = page_header(
        "built",
        &ParsedReplay {
            header: Some(road()),
            ..ParsedReplay::default()
        },
        1.0,
    );
    assert_eq!(
        (fine.problem_count, fine.length_m, fine.label.as_str()),
        (0, Some(3000.0), "test road")
    );
}

fn sample(time_s: f64, advisory: Advisory) -> Sample {
    Sample {
        time_s,
        offset_m: time_s * 20.0,
        speed_mps: 20.0,
        advisory,
    }
}

#[test]
fn the_playback_sends_every_change_of_cue_and_the_newest_sample() {
    // 0.1 s samples: no advice, clear, clear, release x2, release due, clear x4.
    let samples: Vec<Sample> = vec![
        sample(0.0, no_advice(NoAdviceReason::NoData)),
        sample(0.1, clear(0.1)),
        sample(0.2, clear(0.2)),
        sample(0.3, release(false, None, 1000.0)),
        sample(0.4, release(false, None, 1000.0)),
        sample(0.5, release(true, None, 1000.0)),
        sample(0.6, clear(0.6)),
        sample(0.7, clear(0.7)),
        sample(0.8, clear(0.8)),
        sample(0.9, clear(0.9)),
    ];
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(Playback::new(&samples, bad).is_err(), "speedup {bad}");
    }
    // Real time.
    let mut playback = Playback::new(&samples, 1.0).expect("playback");
    assert_eq!(playback.due(0.0), [0]);
    assert!((playback.wait_s(0.0).expect("more") - 0.1).abs() < 1e-12);
    assert_eq!(playback.due(0.25), [1, 2]); // a change, then the newest
    assert_eq!(playback.due(0.25), Vec::<usize>::new());
    assert_eq!(playback.due(0.45), [3, 4]);
    assert_eq!(playback.due(5.0), [5, 6, 9]); // due is a change of its own
    assert_eq!(playback.wait_s(5.0), None);
    assert!(playback.is_finished());
    // Ten times real time: 0.03 s of wall time is 0.3 s of replay.
    let mut fast = Playback::new(&samples, 10.0).expect("playback");
    assert!((fast.replay_time_s(0.03) - 0.3).abs() < 1e-12);
    assert_eq!(fast.due(0.03), [0, 1, 3]);
    assert!((fast.wait_s(0.03).expect("more") - 0.01).abs() < 1e-12);
    assert_eq!(fast.due(0.1), [5, 6, 9]);
}

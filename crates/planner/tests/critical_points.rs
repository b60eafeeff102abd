//! Critical points: table-driven cases for every kind, the envelope's runs, the signal
//! policy, de-duplication, and snapshots of the test-data horizons.

use rtdas_horizon::units::kmh_to_mps;
use rtdas_horizon::{Horizon, PointFeature, PointKind, RoadForm, Segment};
use rtdas_planner::critical_points::{find_critical_points, CriticalKind, CriticalPoint};
use rtdas_planner::envelope::SpeedEnvelope;
use rtdas_planner::style::{DriverStyle, SignalPolicy};
use rtdas_vehicle::Curve;
use serde::Serialize;

/// The normal style with a constant 2.0 m/s^2 lateral acceleration, so that curve speeds
/// have the closed form `sqrt(2 / kappa)`.
fn constant_lateral() -> DriverStyle {
    DriverStyle {
        lateral_acceleration_mps2: Curve::new(vec![0.0], vec![2.0]).expect("valid"),
        ..DriverStyle::normal()
    }
}

/// A straight segment with a limit in km/h (`None`: no limit).
fn road(length_m: f64, limit_kmh: Option<f64>) -> Segment {
    Segment::straight(length_m).with_speed_limit_mps(limit_kmh.map(kmh_to_mps))
}

fn bend(length_m: f64, limit_kmh: f64, curvature_per_m: f64) -> Segment {
    road(length_m, Some(limit_kmh)).with_curvature_per_m(curvature_per_m)
}

fn ring(length_m: f64, curvature_per_m: f64) -> Segment {
    bend(length_m, 50.0, curvature_per_m).with_road_form(RoadForm::Roundabout)
}

fn at(offset_m: f64, kind: PointKind) -> PointFeature {
    PointFeature { offset_m, kind }
}

fn turn(offset_m: f64, turn_angle_deg: f64) -> PointFeature {
    at(offset_m, PointKind::JunctionTurn { turn_angle_deg })
}

fn side_road(
    offset_m: f64,
    turn_angle_deg: f64,
    functional_road_class: u8,
    road_form: RoadForm,
) -> PointFeature {
    at(
        offset_m,
        PointKind::SideRoad {
            turn_angle_deg,
            functional_road_class,
            road_form,
        },
    )
}

/// An expected critical point: kind, offset m, speed m/s, reason.
type Expected = (CriticalKind, f64, f64, &'static str);

struct Case {
    name: &'static str,
    style: DriverStyle,
    segments: Vec<Segment>,
    points: Vec<PointFeature>,
    expected: Vec<Expected>,
}

/// Finds the case's critical points and describes every difference from the expected ones.
fn check(case: &Case) -> Option<String> {
    let horizon = Horizon::new(case.segments.clone(), case.points.clone()).expect("valid horizon");
    let envelope = SpeedEnvelope::build(&horizon, &case.style);
    let found = find_critical_points(&horizon, &case.style, &envelope);
    let matches = found.len() == case.expected.len()
        && found
            .iter()
            .zip(&case.expected)
            .all(|(point, &(kind, offset_m, speed_mps, reason))| {
                point.kind == kind
                    && (point.offset_m - offset_m).abs() < 1e-9
                    && (point.speed_mps - speed_mps).abs() < 1e-9
                    && point.reason == reason
            });
    let list = |points: Vec<String>| points.join("\n    ");
    (!matches).then(|| {
        let found = found.iter().map(|p| {
            format!(
                "{:?} at {} m, {} m/s: {}",
                p.kind, p.offset_m, p.speed_mps, p.reason
            )
        });
        let expected = case
            .expected
            .iter()
            .map(|(kind, offset_m, speed_mps, reason)| {
                format!("{kind:?} at {offset_m} m, {speed_mps} m/s: {reason}")
            });
        format!(
            "{}:\n  found:\n    {}\n  expected:\n    {}",
            case.name,
            list(found.collect()),
            list(expected.collect())
        )
    })
}

fn run(cases: &[Case]) {
    let failures: Vec<String> = cases.iter().filter_map(check).collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn envelope_drops() {
    use CriticalKind::{Curve, Roundabout, SpeedLimit};
    let kmh = kmh_to_mps;
    let style = constant_lateral();
    run(&[
        Case {
            name: "speed limit drop and rise: one point at the drop's sign",
            style: style.clone(),
            segments: vec![
                road(500.0, Some(90.0)),
                road(300.0, Some(50.0)),
                road(500.0, Some(90.0)),
            ],
            points: vec![],
            expected: vec![(
                SpeedLimit,
                500.0,
                kmh(50.0),
                "speed limit drops from 90 to 50 km/h",
            )],
        },
        Case {
            name: "a limit after an unlimited stretch, and its end",
            style: style.clone(),
            segments: vec![
                road(500.0, None),
                road(500.0, Some(80.0)),
                road(500.0, Some(150.0)),
                road(9.0, None),
            ],
            points: vec![],
            expected: vec![
                (
                    SpeedLimit,
                    500.0,
                    kmh(80.0),
                    "speed limit 80 km/h begins (free speed 130 km/h before)",
                ),
                (
                    SpeedLimit,
                    1500.0,
                    kmh(130.0),
                    "speed limit 150 km/h ends (free speed 130 km/h)",
                ),
            ],
        },
        Case {
            name: "speed limit factor",
            style: DriverStyle {
                speed_limit_factor: 0.9,
                ..style.clone()
            },
            segments: vec![road(100.0, Some(100.0)), road(100.0, Some(50.0))],
            points: vec![],
            expected: vec![(
                SpeedLimit,
                100.0,
                12.5,
                "speed limit drops from 100 to 50 km/h, driven at 45 km/h (factor 0.9)",
            )],
        },
        Case {
            name: "nothing drops at the start of the horizon",
            style: style.clone(),
            segments: vec![bend(100.0, 90.0, 0.02), road(100.0, Some(90.0))],
            points: vec![],
            expected: vec![],
        },
        Case {
            name: "left-hand curve",
            style: style.clone(),
            segments: vec![
                road(300.0, Some(90.0)),
                bend(200.0, 90.0, 1.0 / 200.0),
                road(300.0, Some(90.0)),
            ],
            points: vec![],
            expected: vec![(
                Curve,
                300.0,
                20.0,
                "left-hand curve, radius 200 m: 72 km/h at 2.0 m/s² lateral",
            )],
        },
        Case {
            name: "right-hand curve",
            style: style.clone(),
            segments: vec![road(300.0, Some(90.0)), bend(100.0, 90.0, -1.0 / 85.0)],
            points: vec![],
            expected: vec![(
                Curve,
                300.0,
                170.0_f64.sqrt(),
                "right-hand curve, radius 85 m: 47 km/h at 2.0 m/s² lateral",
            )],
        },
        Case {
            name: "a curve gentler than the limit is no critical point",
            style: style.clone(),
            segments: vec![road(300.0, Some(50.0)), bend(200.0, 50.0, 1.0 / 200.0)],
            points: vec![],
            expected: vec![],
        },
        Case {
            name: "multi-segment curve run: its minimum, at the run's start",
            style: style.clone(),
            segments: vec![
                road(300.0, Some(90.0)),
                bend(50.0, 90.0, 1.0 / 250.0),
                bend(50.0, 90.0, 1.0 / 200.0),
                bend(50.0, 90.0, 1.0 / 100.0),
                bend(50.0, 90.0, 1.0 / 300.0),
                road(300.0, Some(90.0)),
            ],
            points: vec![],
            expected: vec![(
                Curve,
                300.0,
                200.0_f64.sqrt(),
                "left-hand curve, radius 100 m: 51 km/h at 2.0 m/s² lateral",
            )],
        },
        Case {
            name: "S-bend: a tighter right after a left is its own drop, a gentler one is not",
            style: style.clone(),
            segments: vec![
                road(300.0, Some(90.0)),
                bend(60.0, 90.0, 1.0 / 100.0),
                bend(60.0, 90.0, -1.0 / 50.0),
                road(300.0, Some(90.0)),
                bend(60.0, 90.0, 1.0 / 100.0),
                bend(60.0, 90.0, -1.0 / 200.0),
            ],
            points: vec![],
            expected: vec![
                (
                    Curve,
                    300.0,
                    200.0_f64.sqrt(),
                    "left-hand curve, radius 100 m: 51 km/h at 2.0 m/s² lateral",
                ),
                (
                    Curve,
                    360.0,
                    10.0,
                    "right-hand curve, radius 50 m: 36 km/h at 2.0 m/s² lateral",
                ),
                (
                    Curve,
                    720.0,
                    200.0_f64.sqrt(),
                    "left-hand curve, radius 100 m: 51 km/h at 2.0 m/s² lateral",
                ),
            ],
        },
        Case {
            name: "speed limit drop inside a curve run is hidden; after it, a drop below the run",
            style: style.clone(),
            segments: vec![
                road(300.0, Some(90.0)),
                bend(50.0, 90.0, 1.0 / 100.0),
                bend(50.0, 70.0, 1.0 / 100.0),
                road(300.0, Some(40.0)),
            ],
            points: vec![],
            expected: vec![
                (
                    Curve,
                    300.0,
                    200.0_f64.sqrt(),
                    "left-hand curve, radius 100 m: 51 km/h at 2.0 m/s² lateral",
                ),
                (
                    SpeedLimit,
                    400.0,
                    kmh(40.0),
                    "speed limit drops from 70 to 40 km/h",
                ),
            ],
        },
        Case {
            name: "roundabout entry at the roundabout speed",
            style: style.clone(),
            segments: vec![
                road(300.0, Some(50.0)),
                ring(30.0, 1.0 / 40.0),
                ring(30.0, 0.0),
                road(300.0, Some(50.0)),
            ],
            points: vec![],
            expected: vec![(Roundabout, 300.0, kmh(30.0), "roundabout entry: 30 km/h")],
        },
        Case {
            name: "roundabout tighter than the roundabout speed",
            style: style.clone(),
            segments: vec![
                road(300.0, Some(50.0)),
                ring(20.0, 1.0 / 40.0),
                ring(20.0, 1.0 / 12.0),
                road(300.0, Some(50.0)),
            ],
            points: vec![],
            expected: vec![(
                Roundabout,
                300.0,
                24.0_f64.sqrt(),
                "roundabout entry, radius 12 m: 18 km/h at 2.0 m/s² lateral",
            )],
        },
        Case {
            name: "a curve straight into a roundabout: two runs",
            style: style.clone(),
            segments: vec![
                road(300.0, Some(90.0)),
                bend(100.0, 90.0, -1.0 / 100.0),
                ring(30.0, 1.0 / 40.0),
            ],
            points: vec![],
            expected: vec![
                (
                    Curve,
                    300.0,
                    200.0_f64.sqrt(),
                    "right-hand curve, radius 100 m: 51 km/h at 2.0 m/s² lateral",
                ),
                (Roundabout, 400.0, kmh(30.0), "roundabout entry: 30 km/h"),
            ],
        },
    ]);
}

#[test]
fn point_features() {
    use CriticalKind::{
        EndOfRoute, GiveWay, JunctionTurn, PedestrianCrossing, SpeedBump, Stop, TrafficSignals,
    };
    let kmh = kmh_to_mps;
    let style = DriverStyle::normal();
    let passable = |speed_kmh: f64| DriverStyle {
        signal_policy: SignalPolicy::Passable {
            speed_mps: kmh(speed_kmh),
        },
        ..DriverStyle::normal()
    };
    let town = || vec![road(1000.0, Some(50.0))];
    run(&[
        Case {
            name: "each point kind",
            style: style.clone(),
            segments: town(),
            points: vec![
                at(100.0, PointKind::Stop),
                at(200.0, PointKind::GiveWay),
                at(300.0, PointKind::TrafficSignals),
                at(400.0, PointKind::PedestrianCrossing),
                at(500.0, PointKind::SpeedBump),
                turn(600.0, 90.0),
                turn(700.0, -45.0),
                turn(800.0, 180.0),
                at(1000.0, PointKind::EndOfRoute),
            ],
            expected: vec![
                (Stop, 100.0, 0.0, "stop sign"),
                (GiveWay, 200.0, kmh(20.0), "give way: 20 km/h"),
                (
                    TrafficSignals,
                    300.0,
                    0.0,
                    "traffic signals: stop (their state is unknown)",
                ),
                (
                    PedestrianCrossing,
                    400.0,
                    kmh(30.0),
                    "pedestrian crossing: 30 km/h",
                ),
                (SpeedBump, 500.0, kmh(20.0), "speed bump: 20 km/h"),
                (JunctionTurn, 600.0, kmh(20.0), "turn left 90°: 20 km/h"),
                (JunctionTurn, 700.0, kmh(40.0), "turn right 45°: 40 km/h"),
                (JunctionTurn, 800.0, kmh(10.0), "U-turn 180°: 10 km/h"),
                (EndOfRoute, 1000.0, 0.0, "end of route"),
            ],
        },
        Case {
            name: "side roads demand nothing; the turn at their node keeps its point",
            style: style.clone(),
            segments: town(),
            points: vec![
                side_road(100.0, 90.0, 6, RoadForm::Normal),
                side_road(100.0, -90.0, 6, RoadForm::Service),
                side_road(300.0, 179.0, 1, RoadForm::Motorway),
                side_road(400.0, -5.0, 4, RoadForm::SlipRoad),
                turn(400.0, 90.0),
                side_road(500.0, 45.0, 5, RoadForm::Roundabout),
            ],
            expected: vec![(JunctionTurn, 400.0, kmh(20.0), "turn left 90°: 20 km/h")],
        },
        Case {
            name: "passable signals below the envelope",
            style: passable(40.0),
            segments: town(),
            points: vec![at(300.0, PointKind::TrafficSignals)],
            expected: vec![(
                TrafficSignals,
                300.0,
                kmh(40.0),
                "traffic signals, passable at 40 km/h",
            )],
        },
        Case {
            name: "passable signals at or above the envelope do not constrain",
            style: passable(50.0),
            segments: town(),
            points: vec![at(300.0, PointKind::TrafficSignals)],
            expected: vec![],
        },
        Case {
            name:
                "small-angle turns are driven straight on; a turn as fast as the road is no point",
            style: style.clone(),
            segments: town(),
            points: vec![
                turn(100.0, 15.0),
                turn(200.0, -19.99),
                turn(300.0, 30.0),
                turn(400.0, 20.0),
            ],
            expected: vec![],
        },
        Case {
            name: "a crossing in a 30 km/h zone does not constrain, a speed bump does",
            style: style.clone(),
            segments: vec![road(500.0, Some(30.0))],
            points: vec![
                at(100.0, PointKind::PedestrianCrossing),
                at(200.0, PointKind::SpeedBump),
            ],
            expected: vec![(SpeedBump, 200.0, kmh(20.0), "speed bump: 20 km/h")],
        },
        Case {
            name: "a feature at a boundary is compared with the lower side",
            style: style.clone(),
            segments: vec![
                road(100.0, Some(15.0)),
                road(100.0, Some(50.0)),
                road(100.0, Some(10.0)),
            ],
            points: vec![
                at(100.0, PointKind::GiveWay),
                at(200.0, PointKind::SpeedBump),
            ],
            expected: vec![(
                CriticalKind::SpeedLimit,
                200.0,
                kmh(10.0),
                "speed limit drops from 50 to 10 km/h",
            )],
        },
    ]);
}

#[test]
fn one_point_per_offset_keeps_the_lowest_speed() {
    use CriticalKind::{Curve, GiveWay, SpeedLimit, Stop};
    let kmh = kmh_to_mps;
    let style = constant_lateral();
    run(&[
        Case {
            name: "a stop at a limit drop",
            style: style.clone(),
            segments: vec![road(500.0, Some(90.0)), road(500.0, Some(50.0))],
            points: vec![at(500.0, PointKind::Stop), at(500.0, PointKind::GiveWay)],
            expected: vec![(Stop, 500.0, 0.0, "stop sign")],
        },
        Case {
            name: "a give way at a tighter curve's start",
            style: style.clone(),
            segments: vec![road(500.0, Some(90.0)), bend(100.0, 90.0, 1.0 / 10.0)],
            points: vec![at(500.0, PointKind::GiveWay)],
            expected: vec![(
                Curve,
                500.0,
                20.0_f64.sqrt(),
                "left-hand curve, radius 10 m: 16 km/h at 2.0 m/s² lateral",
            )],
        },
        Case {
            name: "a give way lower than a curve at the same place",
            style: style.clone(),
            segments: vec![road(500.0, Some(90.0)), bend(100.0, 90.0, 1.0 / 20.0)],
            points: vec![at(500.0, PointKind::GiveWay)],
            expected: vec![(GiveWay, 500.0, kmh(20.0), "give way: 20 km/h")],
        },
        Case {
            name: "a give way lower than a limit drop at the same place",
            style: style.clone(),
            segments: vec![road(500.0, Some(90.0)), road(500.0, Some(30.0))],
            points: vec![at(500.0, PointKind::GiveWay)],
            expected: vec![(GiveWay, 500.0, kmh(20.0), "give way: 20 km/h")],
        },
        Case {
            name: "a tie keeps the envelope drop",
            style: style.clone(),
            segments: vec![road(500.0, Some(90.0)), road(500.0, Some(20.0))],
            points: vec![
                at(500.0, PointKind::GiveWay),
                at(500.0 + 1e-7, PointKind::GiveWay),
            ],
            expected: vec![(
                SpeedLimit,
                500.0,
                kmh(20.0),
                "speed limit drops from 90 to 20 km/h",
            )],
        },
    ]);
}

#[test]
fn kind_names_match_serde() {
    let kinds = [
        CriticalKind::SpeedLimit,
        CriticalKind::Curve,
        CriticalKind::Roundabout,
        CriticalKind::JunctionTurn,
        CriticalKind::Stop,
        CriticalKind::GiveWay,
        CriticalKind::TrafficSignals,
        CriticalKind::PedestrianCrossing,
        CriticalKind::SpeedBump,
        CriticalKind::EndOfRoute,
    ];
    for kind in kinds {
        assert_eq!(serde_json::to_value(kind).expect("serialises"), kind.name());
    }
    let point = CriticalPoint {
        offset_m: 1.0,
        speed_mps: 12.5,
        kind: CriticalKind::Stop,
        reason: String::new(),
    };
    assert!((point.speed_kmh() - 45.0).abs() < 1e-12);
}

/// A critical point as reviewed in the snapshots: km/h rounded to 0.01, offsets to 1 mm.
#[derive(Serialize)]
struct Reviewed<'a> {
    offset_m: f64,
    speed_kmh: f64,
    kind: CriticalKind,
    reason: &'a str,
}

fn load(name: &str) -> Horizon {
    let path = format!(
        "{}/../../test-data/horizons/{name}.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(&path).unwrap_or_else(|error| panic!("{path}: {error}"));
    Horizon::from_json_str(&text).unwrap_or_else(|error| panic!("{path}: {error}"))
}

#[test]
fn test_data_horizons_snapshot() {
    for horizon_name in ["mountain-road", "town-and-motorway"] {
        let horizon = load(horizon_name);
        for style_name in DriverStyle::BUILTIN_NAMES {
            let style = DriverStyle::builtin(style_name).expect("built-in");
            let envelope = SpeedEnvelope::build(&horizon, &style);
            assert_eq!(envelope.cruise_speed_mps.len(), horizon.segments().len());
            let points = find_critical_points(&horizon, &style, &envelope);
            assert!(
                points
                    .windows(2)
                    .all(|pair| pair[0].offset_m < pair[1].offset_m),
                "sorted, no duplicates"
            );
            for point in &points {
                let envelope_mps = envelope.speed_at_mps(&horizon, point.offset_m);
                assert!(
                    point.speed_mps < envelope_mps + 1e-12,
                    "{point:?} above the envelope"
                );
            }
            let reviewed: Vec<Reviewed> = points
                .iter()
                .map(|point| Reviewed {
                    offset_m: (point.offset_m * 1000.0).round() / 1000.0,
                    speed_kmh: (point.speed_kmh() * 100.0).round() / 100.0,
                    kind: point.kind,
                    reason: &point.reason,
                })
                .collect();
            insta::assert_json_snapshot!(format!("{horizon_name}-{style_name}"), reviewed);
        }
    }
}

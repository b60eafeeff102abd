//! The horizon file: round trips and every rejection with its message.

use rtdas_horizon::{Horizon, PointKind, RoadForm};

const VALID: &str = r#"{"format": "rtdas-horizon", "version": 1,
  "segments": [
    {"length_m": 250.0, "slope_percent": -2.0, "curvature_per_m": 0.0, "speed_limit_kmh": 90},
    {"length_m": 40.0, "slope_percent": 0.5, "curvature_per_m": 0.04, "speed_limit_kmh": null,
     "road_form": "roundabout", "built_up_area": true},
    {"length_m": 1000.0, "slope_percent": 3.0, "curvature_per_m": -0.002, "speed_limit_kmh": 50,
     "tunnel": true, "bridge": true}
  ],
  "points": [
    {"offset_m": 1200.0, "kind": "stop"},
    {"offset_m": 100.0, "kind": "junction_turn", "turn_angle_deg": -90.0},
    {"offset_m": 100.0, "kind": "side_road", "turn_angle_deg": 80.5, "functional_road_class": 5, "road_form": "slip_road"},
    {"offset_m": 1290.0, "kind": "end_of_route"}
  ]}"#;

#[test]
fn valid_file_loads_with_units_converted() {
    let horizon = Horizon::from_json_str(VALID).expect("valid file");
    assert_eq!(horizon.segments().len(), 3);
    assert_eq!(horizon.length_m(), 1290.0);
    assert_eq!(horizon.segments()[0].speed_limit_mps, Some(25.0));
    assert_eq!(horizon.segments()[1].speed_limit_mps, None);
    assert_eq!(horizon.segments()[1].road_form, RoadForm::Roundabout);
    assert!(horizon.segments()[1].flags.built_up_area);
    assert!(horizon.segments()[2].flags.tunnel && horizon.segments()[2].flags.bridge);
    assert_eq!(
        horizon.points()[0].kind,
        PointKind::JunctionTurn {
            turn_angle_deg: -90.0
        }
    );
    assert_eq!(
        horizon.points()[1].kind,
        PointKind::SideRoad {
            turn_angle_deg: 80.5,
            functional_road_class: 5,
            road_form: RoadForm::SlipRoad,
        }
    );
    assert_eq!(horizon.points()[3].kind, PointKind::EndOfRoute);
}

#[test]
fn round_trip_is_identity() {
    let horizon = Horizon::from_json_str(VALID).expect("valid file");
    let text = horizon.to_json_string();
    let again = Horizon::from_json_str(&text).expect("written file reads back");
    assert_eq!(horizon, again);
    assert_eq!(text, again.to_json_string());
}

/// Replaces `from` by `to` in the valid file (once, and it must be there), loads it and
/// returns a description of the mismatch, if any.
fn check_rejected(from: &str, to: &str, expected: &str) -> Option<String> {
    assert!(
        VALID.contains(from),
        "test case edits text that is not there: {from}"
    );
    let text = VALID.replacen(from, to, 1);
    match Horizon::from_json_str(&text) {
        Ok(_) => Some(format!("accepted a file with {to:?}")),
        Err(error) => {
            let message = error.to_string();
            (!message.contains(expected))
                .then(|| format!("for {to:?}\n  got:      {message}\n  expected: {expected}"))
        }
    }
}

#[test]
fn invalid_files_are_rejected_with_path_and_value() {
    let cases = [
        (
            r#""rtdas-horizon""#,
            r#""rtdas-route""#,
            r#"format = "rtdas-route": expected "rtdas-horizon""#,
        ),
        (
            r#""version": 1"#,
            r#""version": 2"#,
            "version = 2: expected 1",
        ),
        (
            r#""length_m": 250.0"#,
            r#""length_m": 0.0"#,
            "segments[0].length_m = 0: length must be a finite number above 0",
        ),
        (
            r#""length_m": 40.0"#,
            r#""length_m": -4.0"#,
            "segments[1].length_m = -4: length must",
        ),
        (
            r#""slope_percent": 3.0"#,
            r#""slope_percent": 41.5"#,
            "segments[2].slope_percent = 41.5: slope must be finite and within +-40 %",
        ),
        (
            r#""slope_percent": -2.0"#,
            r#""slope_percent": -40.01"#,
            "segments[0].slope_percent = -40.01",
        ),
        (
            r#""curvature_per_m": 0.04"#,
            r#""curvature_per_m": 0.9"#,
            "segments[1].curvature_per_m = 0.9",
        ),
        (
            r#""speed_limit_kmh": 90"#,
            r#""speed_limit_kmh": 0"#,
            "segments[0].speed_limit_kmh = 0: speed limit must be",
        ),
        (
            r#""speed_limit_kmh": 90"#,
            r#""speed_limit_kmh": "90""#,
            "segments[0].speed_limit_kmh: invalid type: string \"90\", expected f64",
        ),
        (
            r#""speed_limit_kmh": 90"#,
            r#""speed_limt_kmh": 90"#,
            "segments[0].speed_limt_kmh: unknown field `speed_limt_kmh`, expected one of",
        ),
        (
            r#", "speed_limit_kmh": 50"#,
            "",
            "segments[2]: missing field `speed_limit_kmh`",
        ),
        (
            r#""slope_percent": -2.0"#,
            r#""slope_percent": NaN"#,
            "segments[0].slope_percent: expected value (line 3",
        ),
        (
            r#""road_form": "roundabout""#,
            r#""road_form": "circle""#,
            "segments[1].road_form: unknown variant `circle`",
        ),
        (
            r#"{"offset_m": 1200.0, "kind": "stop"}"#,
            r#"{"offset_m": 1300.0, "kind": "stop"}"#,
            "points[0].offset_m = 1300: point lies outside the horizon [0, 1290] m",
        ),
        (
            r#"{"offset_m": 1200.0, "kind": "stop"}"#,
            r#"{"offset_m": -1.0, "kind": "stop"}"#,
            "points[0].offset_m = -1: point lies outside",
        ),
        (
            r#""kind": "stop""#,
            r#""kind": "stop", "speed_kmh": 3"#,
            "points[0]: unknown field `speed_kmh`",
        ),
        (
            r#""kind": "stop""#,
            r#""kind": "halt""#,
            "points[0].kind: unknown variant `halt`, expected one of `stop`",
        ),
        (
            r#""turn_angle_deg": -90.0"#,
            r#""turn_angle_deg": 270.0"#,
            "points[1].turn_angle_deg = 270: turn angle must be in (-180, 180]",
        ),
        (
            r#""turn_angle_deg": 80.5"#,
            r#""turn_angle_deg": -180.0"#,
            "points[2].turn_angle_deg = -180: turn angle must be in (-180, 180]",
        ),
        (
            r#""functional_road_class": 5"#,
            r#""functional_road_class": 0"#,
            "points[2].functional_road_class = 0: functional road class must be 1 (most important) ..= 6",
        ),
        (
            r#""functional_road_class": 5"#,
            r#""functional_road_class": -2"#,
            "points[2].functional_road_class = -2: functional road class must be 1",
        ),
        (
            r#""functional_road_class": 5"#,
            r#""functional_road_class": 7"#,
            "points[2].functional_road_class = 7: functional road class must be 1",
        ),
        (
            r#""functional_road_class": 5"#,
            r#""functional_road_class": 300"#,
            "points[2].functional_road_class = 300: functional road class must be 1",
        ),
        (
            r#", "functional_road_class": 5"#,
            "",
            "points[2]: missing field `functional_road_class`",
        ),
        (
            r#""road_form": "slip_road""#,
            r#""road_form": "ramp""#,
            "points[2]: unknown variant `ramp`, expected one of `normal`",
        ),
        (
            r#""version": 1,"#,
            r#""version": 1, "author": "x","#,
            "author: unknown field `author`, expected one of `format`",
        ),
        (
            "\n  ]}",
            "\n  ]",
            "file: EOF while parsing an object (line 14, column 3)",
        ),
    ];
    let failures: Vec<String> = cases
        .iter()
        .filter_map(|(from, to, expected)| check_rejected(from, to, expected))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn empty_segment_list_is_rejected() {
    let error =
        Horizon::from_json_str(r#"{"format": "rtdas-horizon", "version": 1, "segments": []}"#)
            .expect_err("no segments");
    assert_eq!(
        error.to_string(),
        "segments = []: a horizon needs at least one segment"
    );
}

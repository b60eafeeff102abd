//! Named routes on the bundled Andorra data, end to end through the binary, and the
//! planner's critical points at every roundabout of the routes' horizons.

use std::path::{Path, PathBuf};
use std::process::Command;

use rtdas_horizon::RoadForm;
use rtdas_planner::critical_points::find_critical_points;
use rtdas_planner::envelope::SpeedEnvelope;
use rtdas_planner::style::DriverStyle;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn rtdas(args: &[&str]) -> (bool, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_rtdas"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("run rtdas");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

#[test]
fn every_roundabout_on_the_named_routes_makes_a_critical_point() {
    let style = DriverStyle::normal();
    let mut entries_seen = 0;
    for (name, horizon) in rtdas_test_support::bundled_route_horizons(&[]) {
        let envelope = SpeedEnvelope::build(&horizon, &style);
        let critical = find_critical_points(&horizon, &style, &envelope);
        let segments = horizon.segments();
        for index in 0..segments.len() {
            let entry = segments[index].road_form == RoadForm::Roundabout
                && (index == 0 || segments[index - 1].road_form != RoadForm::Roundabout);
            if !entry || index == 0 {
                continue;
            }
            entries_seen += 1;
            let offset_m = horizon.boundaries_m()[index];
            assert!(
                critical
                    .iter()
                    .any(|point| (point.offset_m - offset_m).abs() < 1.0
                        && point.speed_mps <= style.roundabout_speed_mps),
                "{name}: no critical point at the roundabout entry at {offset_m:.0} m"
            );
        }
    }
    assert!(
        entries_seen >= 30,
        "only {entries_seen} roundabout entries on the named routes"
    );
}

#[test]
fn route_command_summarises_and_writes_horizon_and_geojson() {
    let folder = repo().join("target/cli-test-routes");
    let _ = std::fs::remove_dir_all(&folder);
    let horizon_path = folder.join("cg2.json");
    let geojson_path = folder.join("cg2.geojson");
    let (ok, stdout, stderr) = rtdas(&[
        "route",
        "--route",
        "andorra-la-vella--pas-de-la-casa",
        "--vehicle",
        "vehicles/ice-compact.toml",
        "--format",
        "json",
        "--out",
        horizon_path.to_str().expect("path"),
        "--geojson",
        geojson_path.to_str().expect("path"),
    ]);
    assert!(ok, "{stderr}");
    let summary: serde_json::Value = serde_json::from_str(&stdout).expect("json");
    let length_m = summary["length_m"].as_f64().expect("length");
    assert!((30_000.0..36_000.0).contains(&length_m), "{length_m}");
    assert!((summary["max_elevation_m"].as_f64().expect("max") - 2408.0).abs() < 15.0);
    assert!(summary["references"]
        .as_array()
        .expect("refs")
        .iter()
        .any(|r| r == "CG-2"));
    assert!(summary["release_points"].as_u64().expect("release") > 10);
    assert!(summary["attribution"]
        .as_str()
        .expect("attribution")
        .contains("OpenStreetMap contributors"));
    // The horizon file reads back, and the GeoJSON is a FeatureCollection with the attribution.
    let horizon = rtdas_horizon::Horizon::from_json_str(
        &std::fs::read_to_string(&horizon_path).expect("written"),
    )
    .expect("valid");
    assert!((horizon.length_m() - length_m).abs() < 1e-6);
    let geojson: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&geojson_path).expect("written"))
            .expect("json");
    assert_eq!(geojson["type"], "FeatureCollection");
    assert!(geojson["attribution"]
        .as_str()
        .expect("attribution")
        .contains("ODbL"));
    let features = geojson["features"].as_array().expect("features");
    let count = |kind: &str| {
        features
            .iter()
            .filter(|f| f["properties"]["feature"] == kind)
            .count()
    };
    assert_eq!(count("segment"), horizon.segments().len());
    assert!(count("critical_point") > 100 && count("release_point") > 10);
}

#[test]
fn plan_takes_a_route_and_route_errors_are_clear() {
    let (ok, stdout, stderr) = rtdas(&[
        "plan",
        "--route",
        "andorra-la-vella--sant-julia-de-loria",
        "--vehicle",
        "vehicles/hybrid-thesis.toml",
        "--format",
        "json",
    ]);
    assert!(ok, "{stderr}");
    let plan: serde_json::Value = serde_json::from_str(&stdout).expect("json");
    assert!(plan["release_points"].as_array().expect("release").len() > 5);
    assert!(stderr.contains("OpenStreetMap contributors"), "{stderr}");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["route", "--route", "nowhere"],
            "no route \"nowhere\" in data/routes.toml: it names andorra-la-vella--pas-de-la-casa",
        ),
        (
            vec![
                "route",
                "--osm",
                "data/osm/andorra-latest.osm.pbf",
                "--from",
                "42.5066,1.5218",
            ],
            "give --route NAME, or --osm FILE",
        ),
        (
            vec!["route", "--from", "42.5,abc", "--to", "42.5,1.5"],
            "\"42.5,abc\": longitude \"abc\" is not a number",
        ),
        (
            vec![
                "route",
                "--osm",
                "data/osm/andorra-latest.osm.pbf",
                "--dem",
                "data/dem/N42E001.hgt.zip",
                "--from",
                "42.5066,1.5218",
                "--to",
                "42.4637,1.4913",
                "--via",
                "41.9,1.5",
            ],
            "no route in data/osm/andorra-latest.osm.pbf",
        ),
        (
            vec![
                "plan",
                "--horizon",
                "test-data/horizons/mountain-road.json",
                "--route",
                "andorra-la-vella--pas-de-la-casa",
                "--vehicle",
                "vehicles/ice-compact.toml",
            ],
            "give either --horizon FILE or a route",
        ),
        (
            vec![
                "route",
                "--route",
                "andorra-la-vella--pas-de-la-casa",
                "--dem",
                "data/routes.toml",
            ],
            "invalid elevation file data/routes.toml",
        ),
    ];
    // A DEM that does not cover the route: a real-format tile of the wrong place.
    let folder = repo().join("target/cli-test-routes-dem");
    std::fs::create_dir_all(&folder).expect("folder");
    let wrong_tile = folder.join("N41E001.hgt");
    std::fs::write(&wrong_tile, vec![0u8; 2 * 1201 * 1201]).expect("write tile");
    let wrong_tile = wrong_tile.to_str().expect("path").to_owned();
    let mut cases = cases;
    cases.push((
        vec![
            "route",
            "--route",
            "andorra-la-vella--sant-julia-de-loria",
            "--dem",
            &wrong_tile,
        ],
        "tile N42E001.hgt is not loaded",
    ));
    for (args, expected) in cases {
        let (ok, _, stderr) = rtdas(&args);
        assert!(!ok, "rtdas {args:?} succeeded");
        assert!(
            stderr.contains(expected),
            "rtdas {args:?}\n  stderr: {stderr}\n  expected: {expected}"
        );
    }
}

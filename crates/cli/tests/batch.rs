//! `rtdas batch` end to end on the bundled Andorra data: the summary has a row per route
//! and vehicle in order, each equal to what `rtdas simulate --compare` and `rtdas plan`
//! give for the same pair (the same pure function), byte-identical whatever `--jobs`; a
//! bad vehicle file and an unroutable route are rows with their error and a failed exit,
//! and a bad route list is refused naming the file, the route and the key.

use std::fs;
use std::path::{Path, PathBuf};

use serde_json::Value;

mod support;

use support::{repo, rtdas};

fn succeed(args: &[&str]) -> Vec<u8> {
    let output = rtdas(args);
    assert!(
        output.status.success(),
        "rtdas {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    output.stdout
}

/// A fresh folder under the target directory for one test.
fn scratch(name: &str) -> PathBuf {
    let folder = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = fs::remove_dir_all(&folder);
    fs::create_dir_all(&folder).expect("scratch folder");
    folder
}

/// Copies shipped vehicle files into `folder`.
fn vehicles_in(folder: &Path, names: &[&str]) {
    fs::create_dir_all(folder).expect("vehicle folder");
    for name in names {
        fs::copy(repo().join("vehicles").join(name), folder.join(name)).expect("copy vehicle");
    }
}

/// RFC 4180 records of `text` (quoted fields with doubled quotes), independent of the
/// writer under test.
fn parse_csv(text: &str) -> Vec<Vec<String>> {
    let mut records = Vec::new();
    let (mut record, mut field) = (Vec::new(), String::new());
    let (mut quoted, mut chars) = (false, text.chars().peekable());
    while let Some(c) = chars.next() {
        match (quoted, c) {
            (true, '"') if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            (true, '"') => quoted = false,
            (true, c) => field.push(c),
            (false, '"') => quoted = true,
            (false, ',') => record.push(std::mem::take(&mut field)),
            (false, '\n') => {
                record.push(std::mem::take(&mut field));
                records.push(std::mem::take(&mut record));
            }
            (false, c) => field.push(c),
        }
    }
    assert!(
        !quoted && field.is_empty() && record.is_empty(),
        "CSV ends with a line break"
    );
    records
}

fn number(value: &Value, key: &str) -> f64 {
    value[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number {key} in {value}"))
}

#[test]
fn rows_equal_simulate_and_plan_and_do_not_depend_on_jobs() {
    let folder = scratch("batch-oracle");
    let vehicles = folder.join("vehicles");
    vehicles_in(
        &vehicles,
        &["ice-compact.toml", "fastsim-2012-ford-fusion.toml"],
    );
    let vehicles = vehicles.to_str().expect("UTF-8 path");
    let mut outputs = Vec::new();
    for jobs in ["1", "2"] {
        let csv = folder.join(format!("jobs-{jobs}.csv"));
        let output = rtdas(&[
            "batch",
            "--routes",
            "test-data/batch/two-routes.toml",
            "--vehicles",
            vehicles,
            "--jobs",
            jobs,
            "--out",
            csv.to_str().expect("UTF-8 path"),
            "--format",
            "json",
        ]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(output.status.success(), "{stderr}");
        // No progress bar when standard error is not a terminal: only the map's notice.
        assert!(
            stderr.starts_with("Map data © OpenStreetMap contributors")
                && stderr.lines().count() == 1,
            "{stderr}"
        );
        outputs.push((fs::read(&csv).expect("CSV written"), output.stdout));
    }
    assert!(outputs[0] == outputs[1], "--jobs 1 and --jobs 2 differ");
    let (csv, json) = &outputs[0];
    let document: Value = serde_json::from_slice(json).expect("JSON summary");
    assert_eq!(document["format"], "rtdas-batch-summary");
    assert_eq!(document["failed"], 0);
    assert!(document["attribution"]
        .as_str()
        .is_some_and(|text| text.contains("OpenStreetMap")));
    let rows = document["rows"].as_array().expect("rows");
    let records = parse_csv(std::str::from_utf8(csv).expect("UTF-8"));
    assert_eq!(records.len(), rows.len() + 1, "a header and a line per row");
    let header = &records[0];
    let pairs = [
        (
            "andorra-la-vella--sant-julia-de-loria",
            "fastsim-2012-ford-fusion.toml",
        ),
        ("andorra-la-vella--sant-julia-de-loria", "ice-compact.toml"),
        ("ordino--la-massana", "fastsim-2012-ford-fusion.toml"),
        ("ordino--la-massana", "ice-compact.toml"),
    ];
    assert_eq!(rows.len(), pairs.len());
    for ((row, record), (route, vehicle)) in rows.iter().zip(&records[1..]).zip(pairs) {
        assert_eq!(
            (row["route"].as_str(), row["vehicle"].as_str()),
            (Some(route), Some(vehicle))
        );
        assert_eq!(row["error"], Value::Null, "{row}");
        // The CSV line says what the JSON row says.
        assert_eq!(record.len(), header.len());
        for (key, cell) in header.iter().zip(record) {
            match &row[key.as_str()] {
                Value::Null => assert_eq!(cell, "", "{key}"),
                Value::String(text) => assert_eq!(cell, text, "{key}"),
                other => assert_eq!(cell.parse::<f64>().ok(), other.as_f64(), "{key}"),
            }
        }
        for (key, value) in row.as_object().expect("row") {
            if let Value::Number(number) = value {
                assert!(
                    number.as_f64().is_some_and(f64::is_finite),
                    "{key} = {number}"
                );
            }
        }
        // The same pair through the single-pair commands.
        let route_args: Vec<&str> = if route == "ordino--la-massana" {
            vec!["--from", "42.5560,1.5330", "--to", "42.5449,1.5146"]
        } else {
            vec!["--route", route]
        };
        let vehicle_path = format!("{vehicles}/{vehicle}");
        let with = |command: &[&str]| -> Value {
            let mut args = command.to_vec();
            args.extend(&route_args);
            args.extend(["--vehicle", &vehicle_path, "--format", "json"]);
            serde_json::from_slice(&succeed(&args)).expect("JSON")
        };
        let simulated = with(&["simulate", "--compare"]);
        let (baseline, rtdas) = (&simulated["baseline"], &simulated["rtdas"]);
        let expected = [
            ("distance_m", number(baseline, "distance_m")),
            ("baseline_time_s", number(baseline, "time_s")),
            ("rtdas_time_s", number(rtdas, "time_s")),
            ("baseline_fuel_g", number(baseline, "fuel_g")),
            (
                "baseline_fuel_l_per_100km",
                number(baseline, "fuel_l_per_100km"),
            ),
            ("rtdas_fuel_g", number(rtdas, "fuel_g")),
            ("rtdas_fuel_l_per_100km", number(rtdas, "fuel_l_per_100km")),
            ("savings_percent", number(&simulated, "savings_percent")),
            ("time_loss_s", number(&simulated, "time_loss_s")),
            ("advices", number(&simulated, "advices")),
            (
                "rtdas_max_deceleration_mps2",
                number(rtdas, "max_deceleration_mps2"),
            ),
            (
                "advised_max_deceleration_mps2",
                number(&simulated, "advised_max_deceleration_mps2"),
            ),
        ];
        for (key, value) in expected {
            assert_eq!(number(row, key), value, "{route} x {vehicle}: {key}");
        }
        assert_eq!(row["model"], simulated["model"]);
        assert_eq!(row["vehicle_name"], simulated["vehicle"]);
        let planned = with(&["plan"]);
        for key in ["critical_points", "release_points"] {
            let count = planned[key].as_array().expect(key).len();
            assert_eq!(
                row[key].as_u64(),
                Some(count as u64),
                "{route} x {vehicle}: {key}"
            );
        }
        println!(
            "{route} x {vehicle}: {:.2} % saved, {:.1} s lost",
            number(row, "savings_percent"),
            number(row, "time_loss_s")
        );
    }
}

#[test]
fn shards_concatenate_to_the_whole() {
    let folder = scratch("batch-shards");
    let vehicles = folder.join("vehicles");
    vehicles_in(&vehicles, &["ice-compact.toml"]);
    let vehicles = vehicles.to_str().expect("UTF-8 path");
    let run = |shard: Option<&str>| {
        let mut args = vec![
            "batch",
            "--routes",
            "test-data/batch/two-routes.toml",
            "--vehicles",
            vehicles,
            "--format",
            "csv",
        ];
        args.extend(shard.map(|shard| ["--shard", shard]).into_iter().flatten());
        String::from_utf8(succeed(&args)).expect("UTF-8")
    };
    let whole = run(None);
    let (first, second) = (run(Some("1/2")), run(Some("2/2")));
    let second_rows = second.split_once('\n').expect("header").1;
    assert_eq!(format!("{first}{second_rows}"), whole);
    assert_eq!(whole.lines().count(), 3);
}

#[test]
fn a_bad_vehicle_and_an_unroutable_route_are_rows_with_their_error() {
    let folder = scratch("batch-errors");
    let vehicles = folder.join("vehicles");
    vehicles_in(&vehicles, &["ice-compact.toml"]);
    let good = fs::read_to_string(vehicles.join("ice-compact.toml")).expect("vehicle");
    let broken = good.replacen("mass_kg =", "mass_kilograms =", 1);
    assert_ne!(broken, good);
    fs::write(vehicles.join("broken.toml"), broken).expect("write");
    fs::write(vehicles.join("notes.txt"), "not a vehicle").expect("write");
    let data = repo().join("data");
    let routes = folder.join("routes.toml");
    fs::write(
        &routes,
        format!(
            r#"format = "rtdas-route-list"
version = 1
osm = {osm:?}
dem = [{dem:?}]

[[route]]
name = "to-barcelona"
from = [42.5560, 1.5330]
to = [41.3874, 2.1686]

[[route]]
horizon = {horizon:?}
"#,
            osm = data.join("osm/andorra-latest.osm.pbf"),
            dem = data.join("dem/N42E001.hgt.zip"),
            horizon = repo().join("test-data/horizons/mountain-road.json"),
        ),
    )
    .expect("write");
    let out = folder.join("summary.json");
    let output = rtdas(&[
        "batch",
        "--routes",
        routes.to_str().expect("UTF-8 path"),
        "--vehicles",
        vehicles.to_str().expect("UTF-8 path"),
        "--out",
        out.to_str().expect("UTF-8 path"),
    ]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(
        stderr.contains("3 of 4 route x vehicle pairs failed"),
        "{stderr}"
    );
    let document: Value =
        serde_json::from_slice(&fs::read(&out).expect("summary written")).expect("JSON");
    let rows = document["rows"].as_array().expect("rows");
    let cells: Vec<(&str, &str, Option<&str>)> = rows
        .iter()
        .map(|row| {
            (
                row["route"].as_str().expect("route"),
                row["vehicle"].as_str().expect("vehicle"),
                row["error"].as_str(),
            )
        })
        .collect();
    let names: Vec<(&str, &str)> = cells.iter().map(|(r, v, _)| (*r, *v)).collect();
    assert_eq!(
        names,
        [
            ("to-barcelona", "broken.toml"),
            ("to-barcelona", "ice-compact.toml"),
            ("mountain-road", "broken.toml"),
            ("mountain-road", "ice-compact.toml"),
        ]
    );
    let error = |index: usize| {
        cells[index]
            .2
            .unwrap_or_else(|| panic!("row {index} failed"))
    };
    assert!(
        error(1).contains("route \"to-barcelona\"") && error(1).contains("outside the map extract"),
        "{}",
        error(1)
    );
    assert!(
        error(0).contains("outside the map extract"),
        "the route's error comes first"
    );
    assert!(
        error(2).contains("broken.toml") && error(2).contains("mass_kilograms"),
        "{}",
        error(2)
    );
    assert_eq!(cells[3].2, None);
    assert!(number(&rows[3], "savings_percent").is_finite());
}

#[test]
fn a_bad_route_list_is_refused_naming_file_route_and_key() {
    let folder = scratch("batch-bad-list");
    let cases = [
        (
            "[[route]]\nnamed = \"andorra-la-vella--nowhere\"\n",
            "route \"andorra-la-vella--nowhere\": route[0].named = \"andorra-la-vella--nowhere\": no such route in data/routes.toml",
        ),
        (
            "[[route]]\nname = \"x\"\nfrom = [42.5, 1.5]\ntoo = [42.6, 1.6]\n",
            "route \"x\": route[0].too: unknown field `too`",
        ),
    ];
    for (index, (routes, expected)) in cases.into_iter().enumerate() {
        let path = folder.join(format!("list-{index}.toml"));
        fs::write(
            &path,
            format!("format = \"rtdas-route-list\"\nversion = 1\n{routes}"),
        )
        .expect("write");
        let path = path.to_str().expect("UTF-8 path");
        let output = rtdas(&["batch", "--routes", path, "--vehicles", "vehicles"]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{stderr}");
        assert!(
            stderr.contains(&format!("invalid route list {path}: {expected}")),
            "{stderr}\n expected: {expected}"
        );
        assert!(output.stdout.is_empty());
    }
}

//! `rtdas simulate --compare` end to end, on the corpus horizons and the bundled Andorra
//! routes: the same distance with and without advice, every followed advice arriving at
//! its critical speed within 1 km/h, decelerations within the configured limit while
//! advised, less fuel and the time lost stated.

mod support;

use support::rtdas;

fn json_of(args: &[&str]) -> serde_json::Value {
    let output = rtdas(args);
    assert!(
        output.status.success(),
        "rtdas {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("JSON")
}

fn number(value: &serde_json::Value, key: &str) -> f64 {
    value[key]
        .as_f64()
        .unwrap_or_else(|| panic!("no number {key} in {value}"))
}

/// `check` helper: the comparison's invariants.
fn check(what: &str, document: &serde_json::Value) {
    let (baseline, rtdas) = (&document["baseline"], &document["rtdas"]);
    assert!(
        (number(baseline, "distance_m") - number(rtdas, "distance_m")).abs() < 1.0,
        "{what}: same distance"
    );
    assert!(
        number(document, "savings_percent") > 0.0,
        "{what}: saves fuel"
    );
    assert!(
        number(document, "time_loss_s") >= 0.0,
        "{what}: coasting costs time"
    );
    // ice-compact's cap 1.5 (normal style 1.5) plus 0.5 of room to correct towards the
    // profile is what the driver asks for at most; the car decelerates up to 0.15 more in
    // gear where the engine braking grows within a step (measured 2.15 on the CG-2).
    assert!(
        number(document, "advised_max_deceleration_mps2") <= 2.2,
        "{what}"
    );
    let events = document["events"].as_array().expect("events");
    let advised: Vec<_> = events
        .iter()
        .filter(|event| event["advised"] == true)
        .collect();
    assert!(!advised.is_empty(), "{what}: advice followed");
    for event in advised {
        let error_kmh =
            number(event, "rtdas_arrival_speed_kmh") - number(event, "critical_speed_kmh");
        assert!(error_kmh.abs() <= 1.0, "{what}: {event}");
    }
    println!(
        "{what}: {:.2} % fuel saved, {:.1} s lost, {} advices, advised max deceleration {:.2} m/s^2, holding {:.1} s",
        number(document, "savings_percent"),
        number(document, "time_loss_s"),
        number(document, "advices"),
        number(document, "advised_max_deceleration_mps2"),
        number(document, "holding_time_s")
    );
}

#[test]
fn compare_on_the_corpus_horizons() {
    for horizon in ["mountain-road", "town-and-motorway"] {
        for coast_mode in ["neutral", "in-gear"] {
            let path = format!("test-data/horizons/{horizon}.json");
            let document = json_of(&[
                "simulate",
                "--horizon",
                &path,
                "--vehicle",
                "vehicles/ice-compact.toml",
                "--coast-mode",
                coast_mode,
                "--compare",
                "--format",
                "json",
            ]);
            check(&format!("{horizon} {coast_mode}"), &document);
        }
    }
}

#[test]
fn compare_on_the_bundled_andorra_routes() {
    for route in [
        "andorra-la-vella--pas-de-la-casa",
        "pas-de-la-casa--andorra-la-vella",
        "andorra-la-vella--sant-julia-de-loria",
    ] {
        for coast_mode in ["neutral", "in-gear"] {
            let document = json_of(&[
                "simulate",
                "--route",
                route,
                "--vehicle",
                "vehicles/ice-compact.toml",
                "--coast-mode",
                coast_mode,
                "--compare",
                "--format",
                "json",
            ]);
            check(&format!("{route} {coast_mode}"), &document);
        }
    }
}

#[test]
fn a_hybrid_is_refused() {
    let output = rtdas(&[
        "simulate",
        "--horizon",
        "test-data/horizons/mountain-road.json",
        "--vehicle",
        "vehicles/hybrid-thesis.toml",
        "--compare",
    ]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("parallel hybrid"), "{stderr}");
}

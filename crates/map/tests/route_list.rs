//! Route lists (`rtdas-route-list`): a valid list of every kind of entry, every rejection
//! with the route and key path it names, and the shipped batch example resolved against
//! the bundled routes file.

use std::path::PathBuf;

use rtdas_map::named_routes::parse_routes;
use rtdas_map::route_list::{
    parse_route_list, RouteInput, RouteListError, RoutePositions, RouteSource,
};

const VALID: &str = r#"format = "rtdas-route-list"
version = 1
osm = "map.osm.pbf"
dem = ["N42E001.hgt.zip"]
named_routes = "routes.toml"

[[route]]
named = "up"

[[route]]
name = "la-massana--arinsal"
from = [42.5449, 1.5146]
to = [42.5722, 1.4841]
via = [[42.55, 1.50]]

[[route]]
horizon = "horizons/mountain-road.json"

[[route]]
name = "down-again"
named = "down"
"#;

const NAMED: &str = r#"format = "rtdas-routes"
version = 1

[[route]]
name = "up"
description = "the climb"
from = [42.5, 1.5]
to = [42.6, 1.7]

[[route]]
name = "down"
from = [42.6, 1.7]
to = [42.5, 1.5]
via = [[42.55, 1.6]]
"#;

#[test]
fn a_valid_list_of_every_kind() {
    let list = parse_route_list(VALID).expect("valid");
    assert_eq!(list.osm, Some(PathBuf::from("map.osm.pbf")));
    assert_eq!(list.dem, [PathBuf::from("N42E001.hgt.zip")]);
    assert_eq!(list.named_routes, Some(PathBuf::from("routes.toml")));
    let names: Vec<&str> = list
        .routes
        .iter()
        .map(|route| route.name.as_str())
        .collect();
    assert_eq!(
        names,
        ["up", "la-massana--arinsal", "mountain-road", "down-again"]
    );
    assert_eq!(
        list.routes[1].source,
        RouteSource::Positions(RoutePositions {
            from_deg: (42.5449, 1.5146),
            to_deg: (42.5722, 1.4841),
            via_deg: vec![(42.55, 1.50)],
        })
    );
    assert!(list.needs_named_routes());
    let resolved = list
        .resolve(&parse_routes(NAMED).expect("named"), "routes.toml")
        .expect("resolves");
    assert_eq!(resolved[0].description, "the climb");
    assert_eq!(
        resolved[3].input,
        RouteInput::Positions(RoutePositions {
            from_deg: (42.6, 1.7),
            to_deg: (42.5, 1.5),
            via_deg: vec![(42.55, 1.6)],
        })
    );
    assert_eq!(
        resolved[2].input,
        RouteInput::Horizon(PathBuf::from("horizons/mountain-road.json"))
    );
    let horizons_only = parse_route_list(
        "format = \"rtdas-route-list\"\nversion = 1\n[[route]]\nhorizon = \"a.json\"\n",
    )
    .expect("valid");
    assert!(!horizons_only.needs_named_routes());
}

/// `(replace this, with this, the route named, the message contains)` on [`VALID`].
const REJECTIONS: &[(&str, &str, Option<&str>, &str)] = &[
    (
        "version = 1",
        "version = 2",
        None,
        "format = \"rtdas-route-list\" version 2: expected \"rtdas-route-list\" version 1",
    ),
    (
        "osm = ",
        "map = ",
        None,
        "map: unknown field `map`, expected one of `format`, `version`, `osm`",
    ),
    (
        "via = [[42.55, 1.50]]",
        "vias = [[42.55, 1.50]]",
        Some("la-massana--arinsal"),
        "route[1].vias: unknown field `vias`, expected one of",
    ),
    (
        "to = [42.5722, 1.4841]\n",
        "",
        Some("la-massana--arinsal"),
        "route[1].to: missing field `to`",
    ),
    (
        "from = [42.5449, 1.5146]\n",
        "",
        Some("la-massana--arinsal"),
        "route[1].from: missing field `from`",
    ),
    (
        "name = \"la-massana--arinsal\"\n",
        "",
        None,
        "route[1].name: missing field `name`",
    ),
    (
        "to = [42.5722, 1.4841]",
        "to = [42.5722, 181.0]",
        Some("la-massana--arinsal"),
        "route[1].to = [42.5722, 181]: expected [latitude, longitude] in degrees",
    ),
    (
        "via = [[42.55, 1.50]]",
        "via = [[-90.5, 1.50]]",
        Some("la-massana--arinsal"),
        "route[1].via[0] = [-90.5, 1.5]: expected [latitude, longitude]",
    ),
    (
        "from = [42.5449, 1.5146]",
        "from = [42.5449]",
        Some("la-massana--arinsal"),
        "route[1].from: invalid length 1, expected an array of length 2",
    ),
    (
        "from = [42.5449, 1.5146]",
        "from = \"Ordino\"",
        Some("la-massana--arinsal"),
        "route[1].from: invalid type: string \"Ordino\"",
    ),
    (
        "horizon = \"horizons/mountain-road.json\"",
        "horizon = \"horizons/mountain-road.json\"\nnamed = \"up\"",
        Some("up"),
        "route[2]: give exactly one source",
    ),
    (
        "horizon = \"horizons/mountain-road.json\"",
        "name = \"nothing\"",
        Some("nothing"),
        "route[2]: give exactly one source",
    ),
    (
        "horizon = \"horizons/mountain-road.json\"",
        "horizon = \"horizons/mountain-road.json\"\nlength_m = 3",
        Some("mountain-road"),
        "route[2].length_m: unknown field `length_m`",
    ),
    (
        "named = \"up\"",
        "named = \"up\"\nvia = [[42.55, 1.6]]",
        Some("up"),
        "route[0].via: `via` goes with `from` and `to`",
    ),
    (
        "name = \"down-again\"",
        "name = \"la-massana--arinsal\"",
        Some("la-massana--arinsal"),
        "route[3].name = \"la-massana--arinsal\": names must be unique",
    ),
    (
        "name = \"down-again\"",
        "name = \" \"",
        Some(" "),
        "route[3].name = \" \": names must be non-empty",
    ),
];

#[test]
fn every_rejection_names_the_route_and_the_key() {
    for &(from, to, route, expected) in REJECTIONS {
        let text = VALID.replacen(from, to, 1);
        assert_ne!(text, VALID, "{from:?} is in the valid list");
        let error: RouteListError = parse_route_list(&text).expect_err(to);
        assert_eq!(error.route.as_deref(), route, "{to:?}: {error}");
        let message = error.to_string();
        assert!(
            message.contains(expected),
            "{to:?}: {message}\n expected: {expected}"
        );
        if let Some(route) = route {
            assert!(
                message.starts_with(&format!("route {route:?}: ")),
                "{message}"
            );
        }
    }
}

#[test]
fn syntax_errors_carry_the_line() {
    let text = VALID.replacen("via = [[42.55, 1.50]]", "vias = [[42.55, 1.50]]", 1);
    let message = parse_route_list(&text)
        .expect_err("unknown key")
        .to_string();
    assert!(message.contains("(line 14, column 1)"), "{message}");
}

#[test]
fn an_unknown_named_route_names_the_entry_and_the_routes_file() {
    let text = VALID.replacen("named = \"down\"", "named = \"sideways\"", 1);
    let list = parse_route_list(&text).expect("parses");
    let error = list
        .resolve(&parse_routes(NAMED).expect("named"), "data/routes.toml")
        .expect_err("unknown name");
    assert_eq!(error.route.as_deref(), Some("down-again"));
    assert_eq!(
        error.to_string(),
        "route \"down-again\": route[3].named = \"sideways\": no such route in data/routes.toml; it names up, down"
    );
}

#[test]
fn an_empty_list_is_refused() {
    let error =
        parse_route_list("format = \"rtdas-route-list\"\nversion = 1\n").expect_err("no routes");
    assert_eq!(
        error.to_string(),
        "route: no routes: give at least one [[route]]"
    );
}

#[test]
fn the_shipped_batch_example_resolves_against_the_bundled_routes() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let read = |path: &str| std::fs::read_to_string(root.join(path)).expect(path);
    let list = parse_route_list(&read("data/batch/andorra.toml")).expect("data/batch/andorra.toml");
    let named = parse_routes(&read("data/routes.toml")).expect("data/routes.toml");
    let resolved = list.resolve(&named, "data/routes.toml").expect("resolves");
    let kinds = |want: fn(&RouteInput) -> bool| resolved.iter().filter(|r| want(&r.input)).count();
    assert!(kinds(|input| matches!(input, RouteInput::Positions(_))) >= 5);
    for name in named.iter().map(|route| route.name.as_str()) {
        assert!(
            list.routes
                .iter()
                .any(|entry| entry.source == RouteSource::Named(name.to_owned())),
            "{name} is in the example"
        );
    }
}

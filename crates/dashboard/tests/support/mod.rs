//! Shared fixtures of the dashboard's tests: the shipped compact car, the test corpus's
//! mountain road and the bundled Andorra routes, and replays of them built through the
//! whole CAN chain.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

use rtdas_dashboard::{build_replay, BuildSettings, Replay, ReplaySource};
use rtdas_horizon::Horizon;
use rtdas_planner::style::DriverStyle;
use rtdas_planner::{DecelerationModelKind, Planner};
use rtdas_vehicle::Vehicle;

/// The repository's root.
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The planner of the shipped conventional compact (VW Golf VII 1.4 TSI), normal style,
/// neutral coasting.
pub fn compact_planner() -> Planner {
    let vehicle = Vehicle::from_toml_str(include_str!("../../../../vehicles/ice-compact.toml"))
        .unwrap_or_else(|error| panic!("vehicles/ice-compact.toml: {error}"));
    Planner::new(
        &vehicle,
        DriverStyle::normal(),
        DecelerationModelKind::NeutralCoasting,
    )
    .expect("planner")
}

/// The corpus's 4.26 km mountain road.
pub fn mountain_road() -> Horizon {
    Horizon::from_json_str(include_str!(
        "../../../../test-data/horizons/mountain-road.json"
    ))
    .expect("test-data/horizons/mountain-road.json")
}

/// The replay of the compact's advised drive over the mountain road.
pub fn mountain_road_replay() -> Replay {
    build_replay(
        &mountain_road(),
        &compact_planner(),
        ReplaySource {
            label: "mountain-road: test-data/horizons/mountain-road.json",
            vehicle: "VW Golf VII 1.4 TSI",
            attribution: None,
        },
        &BuildSettings::default(),
    )
    .expect("replay of the mountain road")
}

/// The horizon of a named route of `data/routes.toml` on the bundled Andorra extract and
/// SRTM tile.
pub fn andorra_route_horizon(name: &str) -> Horizon {
    use rtdas_map::dem::{ElevationModel, SrtmTile};
    use rtdas_map::named_routes::parse_routes;
    use rtdas_map::osm::import_pbf;
    use rtdas_map::route_horizon::{build_route_horizon, RouteHorizonConfig};
    use rtdas_map::routing::{LatLon, Router};
    let read = |path: &str| {
        std::fs::read(root().join(path)).unwrap_or_else(|error| panic!("{path}: {error}"))
    };
    let network = import_pbf(&read("data/osm/andorra-latest.osm.pbf")).expect("import");
    let mut elevation = ElevationModel::new();
    elevation.add(
        SrtmTile::from_file_bytes("N42E001.hgt.zip", &read("data/dem/N42E001.hgt.zip"))
            .expect("tile"),
    );
    let routes_text = String::from_utf8(read("data/routes.toml")).expect("utf-8");
    let routes = parse_routes(&routes_text).expect("routes");
    let named = routes
        .iter()
        .find(|route| route.name == name)
        .unwrap_or_else(|| panic!("no route {name} in data/routes.toml"));
    let vias: Vec<LatLon> = named
        .via_deg
        .iter()
        .map(|&(lat, lon)| LatLon::new(lat, lon))
        .collect();
    let route = Router::new(&network)
        .route(
            LatLon::new(named.from_deg.0, named.from_deg.1),
            LatLon::new(named.to_deg.0, named.to_deg.1),
            &vias,
        )
        .expect(name);
    build_route_horizon(&route, &elevation, &RouteHorizonConfig::default())
        .expect(name)
        .horizon
}

/// The replay of the compact's advised drive over a named Andorra route.
pub fn andorra_replay(name: &str) -> Replay {
    let label = format!("{name} (bundled Andorra data)");
    build_replay(
        &andorra_route_horizon(name),
        &compact_planner(),
        ReplaySource {
            label: &label,
            vehicle: "VW Golf VII 1.4 TSI",
            attribution: Some(rtdas_map::OSM_ATTRIBUTION),
        },
        &BuildSettings::default(),
    )
    .expect("replay of the route")
}

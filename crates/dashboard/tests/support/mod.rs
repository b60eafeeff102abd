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
    rtdas_test_support::bundled_route_horizons(&[name])
        .remove(0)
        .1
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

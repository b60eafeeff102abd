//! Test fixtures over the repository's bundled real data, for the tests of every crate: the
//! Andorra OpenStreetMap extract (© OpenStreetMap contributors, ODbL 1.0), the SRTM tile
//! covering it and the named routes of `data/routes.toml`.
//!
//! This is the one place tests read those files; the libraries themselves stay sans-IO.
//! Every failure panics with the file and the reason: these are fixtures, not user input.

use std::path::{Path, PathBuf};

use rtdas_horizon::Horizon;
use rtdas_map::dem::{ElevationModel, SrtmTile};
use rtdas_map::named_routes::{parse_routes, NamedRoute};
use rtdas_map::osm::{import_pbf, RoadNetwork};
use rtdas_map::route_horizon::{build_route_horizon, RouteHorizonConfig};
use rtdas_map::routing::Router;

/// The bundled OpenStreetMap extract, relative to the repository root.
pub const BUNDLED_OSM: &str = "data/osm/andorra-latest.osm.pbf";
/// The bundled SRTM tile, relative to the repository root.
pub const BUNDLED_DEM: &str = "data/dem/N42E001.hgt.zip";
/// The named routes, relative to the repository root.
pub const BUNDLED_ROUTES: &str = "data/routes.toml";

/// The repository root (two levels above this crate).
pub fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../..")
        .canonicalize()
        .expect("the repository root")
}

/// The bytes of a file given relative to the repository root.
pub fn read_repo_file(path: &str) -> Vec<u8> {
    std::fs::read(repo_root().join(path)).unwrap_or_else(|error| panic!("{path}: {error}"))
}

/// The road network of the bundled extract.
pub fn bundled_network() -> RoadNetwork {
    import_pbf(&read_repo_file(BUNDLED_OSM))
        .unwrap_or_else(|error| panic!("{BUNDLED_OSM}: {error}"))
}

/// The elevation model of the bundled tile.
pub fn bundled_elevation() -> ElevationModel {
    let mut elevation = ElevationModel::new();
    let name = Path::new(BUNDLED_DEM)
        .file_name()
        .and_then(|name| name.to_str())
        .expect("a file name");
    elevation.add(
        SrtmTile::from_file_bytes(name, &read_repo_file(BUNDLED_DEM))
            .unwrap_or_else(|error| panic!("{BUNDLED_DEM}: {error}")),
    );
    elevation
}

/// The named routes of the bundled routes file, in file order.
pub fn bundled_routes() -> Vec<NamedRoute> {
    let text = String::from_utf8(read_repo_file(BUNDLED_ROUTES)).expect("UTF-8");
    parse_routes(&text).unwrap_or_else(|error| panic!("{BUNDLED_ROUTES}: {error}"))
}

/// The horizons of the named routes `names` (all of them, in file order, if empty), each
/// with its name, routed over the bundled extract with the default horizon configuration.
pub fn bundled_route_horizons(names: &[&str]) -> Vec<(String, Horizon)> {
    let network = bundled_network();
    let elevation = bundled_elevation();
    let routes = bundled_routes();
    let router = Router::new(&network);
    let chosen: Vec<&NamedRoute> = if names.is_empty() {
        routes.iter().collect()
    } else {
        names
            .iter()
            .map(|&name| {
                routes
                    .iter()
                    .find(|route| route.name == name)
                    .unwrap_or_else(|| panic!("no route {name} in {BUNDLED_ROUTES}"))
            })
            .collect()
    };
    chosen
        .into_iter()
        .map(|named| {
            let route = named
                .route(&router)
                .unwrap_or_else(|error| panic!("{}: {error}", named.name));
            let horizon = build_route_horizon(&route, &elevation, &RouteHorizonConfig::default())
                .unwrap_or_else(|error| panic!("{}: {error}", named.name))
                .horizon;
            (named.name.clone(), horizon)
        })
        .collect()
}

//! Where a horizon comes from: a horizon file, or a route over OpenStreetMap data with
//! SRTM elevation (by name from a routes file, or by positions).

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::Args;
use rtdas_horizon::Horizon;
use rtdas_map::dem::{ElevationModel, SrtmTile};
use rtdas_map::named_routes::{parse_routes, NamedRoute};
use rtdas_map::osm::{import_pbf, RoadNetwork};
use rtdas_map::route_horizon::{build_route_horizon, RouteHorizon, RouteHorizonConfig};
use rtdas_map::routing::{LatLon, Router};

use crate::load;

/// The bundled OpenStreetMap extract, used with `--route` when no `--osm` is given.
pub const BUNDLED_OSM: &str = "data/osm/andorra-latest.osm.pbf";
/// The bundled SRTM tile, used with `--route` when no `--dem` is given.
pub const BUNDLED_DEM: &str = "data/dem/N42E001.hgt.zip";
/// The bundled routes file.
pub const BUNDLED_ROUTES: &str = "data/routes.toml";

/// A position on the command line: `LAT,LON` in degrees.
pub fn parse_position(text: &str) -> Result<LatLon, String> {
    let (lat, lon) = text
        .split_once(',')
        .ok_or_else(|| format!("{text:?}: expected LAT,LON in degrees, e.g. 42.5078,1.5211"))?;
    let lat: f64 = lat
        .trim()
        .parse()
        .map_err(|_| format!("{text:?}: latitude {lat:?} is not a number"))?;
    let lon: f64 = lon
        .trim()
        .parse()
        .map_err(|_| format!("{text:?}: longitude {lon:?} is not a number"))?;
    if !(lat.abs() <= 90.0 && lon.abs() <= 180.0) {
        return Err(format!(
            "{text:?}: latitude must be within +-90 and longitude within +-180 degrees"
        ));
    }
    Ok(LatLon::new(lat, lon))
}

/// The files routes are built from: the routes file, the OpenStreetMap extract and the
/// elevation tiles (the bundled Andorra data by default).
#[derive(Debug, Args)]
pub struct MapFiles {
    /// Routes file (the named routes of --route).
    #[arg(long, value_name = "FILE", default_value = BUNDLED_ROUTES)]
    pub routes: PathBuf,
    /// OpenStreetMap extract (PBF); the bundled Andorra extract by default.
    #[arg(long, value_name = "FILE")]
    pub osm: Option<PathBuf>,
    /// SRTM elevation tile(s), .hgt or .hgt.zip, named like N42E001.hgt (repeat for more);
    /// the bundled N42E001 tile by default.
    #[arg(long, value_name = "FILE")]
    pub dem: Vec<PathBuf>,
}

/// The route-building options shared by `route` and `plan`.
#[derive(Debug, Args)]
pub struct MapArgs {
    /// A named route from the routes file (e.g. andorra-la-vella--pas-de-la-casa); uses the
    /// bundled Andorra data unless --osm/--dem say otherwise.
    #[arg(long, value_name = "NAME", conflicts_with_all = ["from", "to", "via"])]
    pub route: Option<String>,
    /// The data files.
    #[command(flatten)]
    pub files: MapFiles,
    /// Origin, LAT,LON in degrees.
    #[arg(long, value_name = "LAT,LON", value_parser = parse_position, allow_hyphen_values = true)]
    pub from: Option<LatLon>,
    /// Destination, LAT,LON in degrees.
    #[arg(long, value_name = "LAT,LON", value_parser = parse_position, allow_hyphen_values = true)]
    pub to: Option<LatLon>,
    /// A point to pass on the way, LAT,LON (repeat for more, in order).
    #[arg(long, value_name = "LAT,LON", value_parser = parse_position, allow_hyphen_values = true)]
    pub via: Vec<LatLon>,
}

/// A horizon built from a route, with its geometry.
pub struct RoutedHorizon {
    /// What was asked for, for people.
    pub label: String,
    /// The horizon and what was measured building it.
    pub built: RouteHorizon,
    /// The `ref=*` values of the ways used, in order.
    pub references: Vec<String>,
}

impl MapArgs {
    /// Whether any route option was given.
    pub fn is_given(&self) -> bool {
        self.route.is_some()
            || self.files.osm.is_some()
            || self.from.is_some()
            || self.to.is_some()
            || !self.files.dem.is_empty()
    }

    /// Builds the route's horizon.
    pub fn build(&self) -> Result<RoutedHorizon> {
        let request = match &self.route {
            Some(name) => {
                let routes = load_routes(&self.files.routes)?;
                RouteRequest::named(find_route(&routes, name, &self.files.routes)?)
            }
            None => match (self.from, self.to) {
                (Some(from), Some(to)) => RouteRequest {
                    label: format!("{from} to {to}"),
                    from,
                    to,
                    vias: self.via.clone(),
                },
                _ => {
                    bail!("give --route NAME, or --osm FILE --dem FILE --from LAT,LON --to LAT,LON")
                }
            },
        };
        let map = MapData::load(&self.files)?;
        map.route(&Router::new(&map.network), &request)
    }
}

/// What to route: a label for people, the origin, the destination and the points between.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteRequest {
    /// What was asked for, for people.
    pub label: String,
    /// Origin.
    pub from: LatLon,
    /// Destination.
    pub to: LatLon,
    /// Points to pass on the way, in order.
    pub vias: Vec<LatLon>,
}

impl RouteRequest {
    /// The request of a named route: labelled `name: description`.
    pub fn named(named: &NamedRoute) -> Self {
        RouteRequest {
            label: format!("{}: {}", named.name, named.description),
            from: named.from_deg.into(),
            to: named.to_deg.into(),
            vias: named.via_deg.iter().copied().map(LatLon::from).collect(),
        }
    }
}

/// Reads and validates a routes file.
pub fn load_routes(path: &Path) -> Result<Vec<NamedRoute>> {
    let text = fs::read_to_string(path)
        .with_context(|| format!("cannot read routes file {}", path.display()))?;
    parse_routes(&text).with_context(|| format!("invalid routes file {}", path.display()))
}

/// The route called `name` in `routes` (read from `path`), or an error listing the names.
pub fn find_route<'a>(routes: &'a [NamedRoute], name: &str, path: &Path) -> Result<&'a NamedRoute> {
    routes
        .iter()
        .find(|route| route.name == name)
        .with_context(|| {
            let names: Vec<&str> = routes.iter().map(|route| route.name.as_str()).collect();
            format!(
                "no route {name:?} in {}: it names {}",
                path.display(),
                names.join(", ")
            )
        })
}

/// A road network and an elevation model, with the files they came from (for errors).
pub struct MapData {
    /// The imported road network.
    pub network: RoadNetwork,
    /// The elevation tiles.
    pub elevation: ElevationModel,
    /// The OpenStreetMap file.
    pub osm_path: PathBuf,
    /// The elevation files.
    pub dem_paths: Vec<PathBuf>,
}

impl MapData {
    /// Reads and imports the OpenStreetMap extract and the SRTM tiles (the bundled Andorra
    /// data where none are given).
    pub fn load(files: &MapFiles) -> Result<Self> {
        let osm_path = files
            .osm
            .clone()
            .unwrap_or_else(|| PathBuf::from(BUNDLED_OSM));
        let dem_paths = if files.dem.is_empty() {
            vec![PathBuf::from(BUNDLED_DEM)]
        } else {
            files.dem.clone()
        };
        let bytes = fs::read(&osm_path)
            .with_context(|| format!("cannot read OpenStreetMap file {}", osm_path.display()))?;
        let network =
            import_pbf(&bytes).with_context(|| format!("cannot import {}", osm_path.display()))?;
        let elevation = load_dem(&dem_paths)?;
        Ok(MapData {
            network,
            elevation,
            osm_path,
            dem_paths,
        })
    }

    /// Routes `request` with `router` (made over [`MapData::network`]) and builds the
    /// route's horizon.
    pub fn route(&self, router: &Router<'_>, request: &RouteRequest) -> Result<RoutedHorizon> {
        let label = &request.label;
        let route = router
            .route(request.from, request.to, &request.vias)
            .with_context(|| format!("no route in {} for {label}", self.osm_path.display()))?;
        let built = build_route_horizon(&route, &self.elevation, &RouteHorizonConfig::default())
            .with_context(|| {
                format!(
                    "cannot build the horizon of {label} (elevation from {})",
                    list(&self.dem_paths)
                )
            })?;
        let references = route.references().into_iter().map(str::to_owned).collect();
        Ok(RoutedHorizon {
            label: label.clone(),
            built,
            references,
        })
    }
}

/// Paths for people: `a, b, c`.
pub fn list(paths: &[PathBuf]) -> String {
    paths
        .iter()
        .map(|path| path.display().to_string())
        .collect::<Vec<_>>()
        .join(", ")
}

/// Loads SRTM tiles.
pub fn load_dem(paths: &[PathBuf]) -> Result<ElevationModel> {
    let mut model = ElevationModel::new();
    for path in paths {
        let bytes = fs::read(path)
            .with_context(|| format!("cannot read elevation file {}", path.display()))?;
        let name = path
            .file_name()
            .and_then(|name| name.to_str())
            .unwrap_or_default();
        model.add(
            SrtmTile::from_file_bytes(name, &bytes)
                .with_context(|| format!("invalid elevation file {}", path.display()))?,
        );
    }
    Ok(model)
}

/// A horizon from a file or from a route; with the route's geometry when routed.
pub fn horizon(file: Option<&Path>, map: &MapArgs) -> Result<(Horizon, Option<RoutedHorizon>)> {
    match (file, map.is_given()) {
        (Some(path), false) => Ok((load::horizon(path)?, None)),
        (None, true) => {
            let routed = map.build()?;
            Ok((routed.built.horizon.clone(), Some(routed)))
        }
        (Some(_), true) => bail!("give either --horizon FILE or a route (--route, --osm/--dem/--from/--to), not both"),
        (None, false) => bail!("give --horizon FILE, or a route: --route NAME or --osm FILE --dem FILE --from LAT,LON --to LAT,LON"),
    }
}

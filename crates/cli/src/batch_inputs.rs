//! The inputs of `rtdas batch`: the routes of a route list (each routed once over a map
//! imported once, or read from its horizon file) and the vehicle files of a folder. A
//! problem with the list as a whole is an error; a route that does not route or a vehicle
//! file that does not load is kept with its error, for its rows of the summary.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use rayon::prelude::{IntoParallelRefIterator, ParallelIterator};
use rtdas_horizon::Horizon;
use rtdas_map::route_list::{parse_route_list, ResolvedRoute, RouteInput, RouteList};
use rtdas_map::routing::{LatLon, Router};
use rtdas_vehicle::Vehicle;

use crate::horizon_source::{load_routes, MapData, MapFiles, RouteRequest, BUNDLED_ROUTES};
use crate::load;

/// A route list read from its file, with its named routes looked up.
pub struct RouteListFile {
    /// The list as parsed (its map and named-routes files as written).
    pub list: RouteList,
    /// The routes, in file order.
    pub routes: Vec<ResolvedRoute>,
    /// The folder paths in the list are relative to.
    pub folder: PathBuf,
}

/// Reads, validates and resolves a route list; every error names `path`.
pub fn read_route_list(path: &Path) -> Result<RouteListFile> {
    let text = fs::read_to_string(path)
        .with_context(|| format!("cannot read route list {}", path.display()))?;
    let list = parse_route_list(&text)
        .with_context(|| format!("invalid route list {}", path.display()))?;
    let folder = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let routes = if list.needs_named_routes() {
        let named_path = list
            .named_routes
            .as_ref()
            .map_or_else(|| PathBuf::from(BUNDLED_ROUTES), |file| folder.join(file));
        let named = load_routes(&named_path)?;
        list.resolve(&named, &named_path.display().to_string())
    } else {
        list.resolve(&[], "")
    }
    .with_context(|| format!("invalid route list {}", path.display()))?;
    Ok(RouteListFile {
        list,
        routes,
        folder,
    })
}

/// A route ready to evaluate: its horizon, or why there is none.
pub struct BatchRoute {
    /// Its name in the list.
    pub name: String,
    /// The horizon, or the error (with its causes) that kept it from being built.
    pub horizon: Result<Horizon, String>,
}

impl RouteListFile {
    /// Whether any of `routes` (indices into [`RouteListFile::routes`]) is built from
    /// OpenStreetMap data (the output then carries its attribution).
    pub fn uses_map(&self, routes: &[usize]) -> bool {
        routes
            .iter()
            .any(|&index| matches!(self.routes[index].input, RouteInput::Positions(_)))
    }

    /// Builds the horizons of `routes` (indices into [`RouteListFile::routes`]) in
    /// parallel on the current rayon pool: the map is imported once (an error if it cannot
    /// be) and each route routed once.
    pub fn build(&self, routes: &[usize]) -> Result<Vec<BatchRoute>> {
        let map = if self.uses_map(routes) {
            let in_folder = |path: &PathBuf| self.folder.join(path);
            Some(MapData::load(&MapFiles {
                routes: PathBuf::from(BUNDLED_ROUTES),
                osm: self.list.osm.as_ref().map(in_folder),
                dem: self.list.dem.iter().map(in_folder).collect(),
            })?)
        } else {
            None
        };
        let router = map.as_ref().map(|map| Router::new(&map.network));
        Ok(routes
            .par_iter()
            .map(|&index| {
                let route = &self.routes[index];
                let horizon = match (&route.input, &map, &router) {
                    (RouteInput::Positions(positions), Some(map), Some(router)) => {
                        let request = RouteRequest {
                            label: format!("route {:?}", route.name),
                            from: positions.from_deg.into(),
                            to: positions.to_deg.into(),
                            vias: positions
                                .via_deg
                                .iter()
                                .copied()
                                .map(LatLon::from)
                                .collect(),
                        };
                        map.route(router, &request)
                            .map(|routed| routed.built.horizon)
                    }
                    (RouteInput::Horizon(file), _, _) => load::horizon(&self.folder.join(file)),
                    (RouteInput::Positions(_), _, _) => Err(anyhow::anyhow!(
                        "internal error: no map loaded for a routed entry"
                    )),
                };
                BatchRoute {
                    name: route.name.clone(),
                    horizon: horizon.map_err(|error| format!("{error:#}")),
                }
            })
            .collect())
    }
}

/// A vehicle file of the folder: the vehicle, or why it did not load.
pub struct BatchVehicle {
    /// The file's name in the folder, e.g. `ice-compact.toml`.
    pub file_name: String,
    /// The vehicle, or the error naming the file.
    pub vehicle: Result<Vehicle, String>,
}

/// Every `*.toml` file of `folder`, sorted by name, each loaded (or with its error). An
/// error if the folder cannot be read or holds no such file.
pub fn read_vehicles(folder: &Path) -> Result<Vec<BatchVehicle>> {
    let entries = fs::read_dir(folder)
        .with_context(|| format!("cannot read vehicle folder {}", folder.display()))?;
    let mut paths: Vec<PathBuf> = Vec::new();
    for entry in entries {
        let path = entry
            .with_context(|| format!("cannot read vehicle folder {}", folder.display()))?
            .path();
        if path
            .extension()
            .is_some_and(|extension| extension == "toml")
            && path.is_file()
        {
            paths.push(path);
        }
    }
    paths.sort();
    if paths.is_empty() {
        bail!("no vehicle files (*.toml) in {}", folder.display());
    }
    Ok(paths
        .iter()
        .map(|path| BatchVehicle {
            file_name: path
                .file_name()
                .map(|name| name.to_string_lossy().into_owned())
                .unwrap_or_default(),
            vehicle: load::vehicle(path).map_err(|error| format!("{error:#}")),
        })
        .collect())
}

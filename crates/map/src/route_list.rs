//! Route lists: the routes a batch evaluates (`rtdas batch --routes FILE`), each a named
//! route of a routes file ([`crate::named_routes`]), positions to route between over the
//! list's map, or a horizon file.
//!
//! ```toml
//! format = "rtdas-route-list"
//! version = 1
//! # optional, relative to this file; default: the bundled Andorra data and routes
//! osm = "../osm/andorra-latest.osm.pbf"
//! dem = ["../dem/N42E001.hgt.zip"]
//! named_routes = "../routes.toml"
//!
//! [[route]]
//! named = "andorra-la-vella--pas-de-la-casa"   # name defaults to this
//!
//! [[route]]
//! name = "la-massana--arinsal"
//! from = [42.5449, 1.5146]                     # latitude, longitude in degrees
//! to = [42.5722, 1.4841]
//! via = []                                     # optional
//!
//! [[route]]
//! horizon = "../../test-data/horizons/mountain-road.json"   # name defaults to the stem
//! ```
//!
//! Sans-IO: [`parse_route_list`] takes the text, [`RouteList::resolve`] the named routes
//! the caller has read; paths are returned as written.

use std::fmt;
use std::path::{Path, PathBuf};

use rtdas_horizon::{key_path, FileError};
use serde::Deserialize;
use thiserror::Error;

use crate::named_routes::{position, NamedRoute};

/// Value of the `format` key of a route list.
pub const ROUTE_LIST_FORMAT_NAME: &str = "rtdas-route-list";

/// A parsed and validated route list.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteList {
    /// OpenStreetMap extract for routed entries, as written (relative to the list's file).
    pub osm: Option<PathBuf>,
    /// SRTM tiles for routed entries, as written; empty if not given.
    pub dem: Vec<PathBuf>,
    /// Routes file for `named` entries, as written.
    pub named_routes: Option<PathBuf>,
    /// The routes, in file order.
    pub routes: Vec<RouteListEntry>,
}

/// One route of a list.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteListEntry {
    /// Unique name in the list.
    pub name: String,
    /// Where its horizon comes from.
    pub source: RouteSource,
}

/// Where a route's horizon comes from, as the list says.
#[derive(Debug, Clone, PartialEq)]
pub enum RouteSource {
    /// A route of the named-routes file, by name.
    Named(String),
    /// Positions to route between over the list's map.
    Positions(RoutePositions),
    /// A horizon file (rtdas-horizon JSON), as written.
    Horizon(PathBuf),
}

/// Origin, destination and via points of a route, degrees (latitude, longitude).
#[derive(Debug, Clone, PartialEq)]
pub struct RoutePositions {
    /// Origin, degrees.
    pub from_deg: (f64, f64),
    /// Destination, degrees.
    pub to_deg: (f64, f64),
    /// Points to pass on the way, in order, degrees.
    pub via_deg: Vec<(f64, f64)>,
}

/// A route of a list with its named route looked up: routed or read from a file.
#[derive(Debug, Clone, PartialEq)]
pub struct ResolvedRoute {
    /// Its name in the list.
    pub name: String,
    /// What it is, for people (the named route's description, else empty).
    pub description: String,
    /// Where its horizon comes from.
    pub input: RouteInput,
}

/// Where a resolved route's horizon comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum RouteInput {
    /// Route between these positions over the list's map.
    Positions(RoutePositions),
    /// Read this horizon file (as written in the list).
    Horizon(PathBuf),
}

/// Why a route list was rejected: the shared [`FileError`] (key path, value, line and
/// column) and, when the problem is in one route, that route's name.
#[derive(Debug, Clone, PartialEq, Error)]
pub struct RouteListError {
    /// Name of the route the problem is in (its `name`, `named` or `horizon` as written),
    /// when known.
    pub route: Option<String>,
    /// The problem, at its key path (`route[2].from`).
    #[source]
    pub error: FileError,
}

impl fmt::Display for RouteListError {
    fn fmt(&self, formatter: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.route {
            Some(route) => write!(formatter, "route {route:?}: {}", self.error),
            None => write!(formatter, "{}", self.error),
        }
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RouteListFile {
    format: String,
    version: u32,
    osm: Option<PathBuf>,
    #[serde(default)]
    dem: Vec<PathBuf>,
    named_routes: Option<PathBuf>,
    #[serde(default)]
    route: Vec<EntryRecord>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct EntryRecord {
    name: Option<String>,
    named: Option<String>,
    from: Option<[f64; 2]>,
    to: Option<[f64; 2]>,
    via: Option<Vec<[f64; 2]>>,
    horizon: Option<PathBuf>,
}

impl EntryRecord {
    /// The name the entry goes by (see [`label`]).
    fn label(&self) -> Option<String> {
        label(
            self.name.as_deref(),
            self.named.as_deref(),
            self.horizon.as_deref(),
        )
    }
}

/// The name an entry goes by: `name`, else `named`, else the horizon file's stem.
fn label(name: Option<&str>, named: Option<&str>, horizon: Option<&Path>) -> Option<String> {
    name.or(named).map(str::to_owned).or_else(|| {
        horizon
            .and_then(Path::file_stem)
            .and_then(|stem| stem.to_str())
            .map(str::to_owned)
    })
}

fn shape(path: String, message: &str) -> FileError {
    FileError::Syntax {
        path,
        message: message.to_owned(),
    }
}

/// The name of entry `index` from a loose reading of `text` (for errors in entries that do
/// not deserialize).
fn loose_label(text: &str, index: usize) -> Option<String> {
    let table: toml::Table = text.parse().ok()?;
    let entry = table.get("route")?.as_array()?.get(index)?.as_table()?;
    let text_of = |key: &str| entry.get(key).and_then(toml::Value::as_str);
    label(
        text_of("name"),
        text_of("named"),
        text_of("horizon").map(Path::new),
    )
}

/// Parses and validates a route list's text.
pub fn parse_route_list(text: &str) -> Result<RouteList, RouteListError> {
    let file: RouteListFile = serde_path_to_error::deserialize(toml::Deserializer::new(text))
        .map_err(|error| {
            let index = error
                .path()
                .iter()
                .nth(1)
                .and_then(|segment| match segment {
                    serde_path_to_error::Segment::Seq { index } => Some(*index),
                    _ => None,
                });
            let route = index.and_then(|index| loose_label(text, index));
            let path = key_path(error.path());
            let inner = error.into_inner();
            RouteListError {
                route,
                error: FileError::syntax_at(
                    path,
                    inner.message(),
                    text,
                    inner.span().map(|span| span.start),
                ),
            }
        })?;
    let whole = |error| RouteListError { route: None, error };
    if file.format != ROUTE_LIST_FORMAT_NAME || file.version != 1 {
        return Err(whole(FileError::value(
            "format",
            format!("{:?} version {}", file.format, file.version),
            format!("expected {ROUTE_LIST_FORMAT_NAME:?} version 1"),
        )));
    }
    if file.route.is_empty() {
        return Err(whole(shape(
            "route".to_owned(),
            "no routes: give at least one [[route]]",
        )));
    }
    let mut routes: Vec<RouteListEntry> = Vec::with_capacity(file.route.len());
    for (index, record) in file.route.into_iter().enumerate() {
        let label = record.label();
        let in_entry = |error| RouteListError {
            route: label.clone(),
            error,
        };
        let entry = entry(index, record).map_err(in_entry)?;
        if routes.iter().any(|route| route.name == entry.name) {
            return Err(in_entry(FileError::value(
                format!("route[{index}].name"),
                format!("{:?}", entry.name),
                "names must be unique (give `name` to tell two routes apart)",
            )));
        }
        routes.push(entry);
    }
    Ok(RouteList {
        osm: file.osm,
        dem: file.dem,
        named_routes: file.named_routes,
        routes,
    })
}

/// Entry `index` from its record: exactly one source, valid positions, a name.
fn entry(index: usize, record: EntryRecord) -> Result<RouteListEntry, FileError> {
    let path = |key: &str| format!("route[{index}].{key}");
    let label = record.label();
    let sources = [
        record.named.is_some(),
        record.from.is_some() || record.to.is_some(),
        record.horizon.is_some(),
    ];
    if sources.iter().filter(|given| **given).count() != 1 {
        return Err(shape(
            format!("route[{index}]"),
            "give exactly one source: `named`, `from` and `to` (with `via`), or `horizon`",
        ));
    }
    if record.via.is_some() && record.from.is_none() && record.to.is_none() {
        return Err(shape(
            path("via"),
            "`via` goes with `from` and `to`, not with `named` or `horizon`",
        ));
    }
    let source = if let Some(named) = record.named {
        RouteSource::Named(named)
    } else if let Some(horizon) = record.horizon {
        RouteSource::Horizon(horizon)
    } else {
        let (Some(from), Some(to)) = (record.from, record.to) else {
            let missing = if record.from.is_none() { "from" } else { "to" };
            return Err(shape(path(missing), &format!("missing field `{missing}`")));
        };
        RouteSource::Positions(RoutePositions {
            from_deg: position(path("from"), from)?,
            to_deg: position(path("to"), to)?,
            via_deg: record
                .via
                .unwrap_or_default()
                .into_iter()
                .enumerate()
                .map(|(via_index, via)| position(format!("route[{index}].via[{via_index}]"), via))
                .collect::<Result<_, _>>()?,
        })
    };
    let name = match (record.name, &source) {
        (Some(name), _) => name,
        (None, RouteSource::Positions(_)) => {
            return Err(shape(
                path("name"),
                "missing field `name` (a route between positions needs one)",
            ))
        }
        (None, _) => label.unwrap_or_default(),
    };
    if name.trim().is_empty() {
        return Err(FileError::value(
            path("name"),
            format!("{name:?}"),
            "names must be non-empty",
        ));
    }
    Ok(RouteListEntry { name, source })
}

impl RouteList {
    /// Whether any entry is a named route (the caller then reads the named-routes file).
    pub fn needs_named_routes(&self) -> bool {
        self.routes
            .iter()
            .any(|route| matches!(route.source, RouteSource::Named(_)))
    }

    /// The routes with their named routes looked up in `named` (from the file
    /// `named_file`, named in the error of a name it lacks).
    pub fn resolve(
        &self,
        named: &[NamedRoute],
        named_file: &str,
    ) -> Result<Vec<ResolvedRoute>, RouteListError> {
        self.routes
            .iter()
            .enumerate()
            .map(|(index, entry)| {
                let (description, input) = match &entry.source {
                    RouteSource::Named(name) => {
                        let Some(route) = named.iter().find(|route| &route.name == name) else {
                            let names: Vec<&str> =
                                named.iter().map(|route| route.name.as_str()).collect();
                            return Err(RouteListError {
                                route: Some(entry.name.clone()),
                                error: FileError::value(
                                    format!("route[{index}].named"),
                                    format!("{name:?}"),
                                    format!(
                                        "no such route in {named_file}; it names {}",
                                        names.join(", ")
                                    ),
                                ),
                            });
                        };
                        (
                            route.description.clone(),
                            RouteInput::Positions(RoutePositions {
                                from_deg: route.from_deg,
                                to_deg: route.to_deg,
                                via_deg: route.via_deg.clone(),
                            }),
                        )
                    }
                    RouteSource::Positions(positions) => {
                        (String::new(), RouteInput::Positions(positions.clone()))
                    }
                    RouteSource::Horizon(path) => {
                        (String::new(), RouteInput::Horizon(path.clone()))
                    }
                };
                Ok(ResolvedRoute {
                    name: entry.name.clone(),
                    description,
                    input,
                })
            })
            .collect()
    }
}

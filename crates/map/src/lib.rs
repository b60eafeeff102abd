//! Map inputs for rtdas: OpenStreetMap road networks (PBF), SRTM elevation tiles, routing
//! over the road network, and the electronic horizon of a route.
//!
//! Sans-IO: parsers take bytes the caller has read; nothing here opens files.
//!
//! Data: OpenStreetMap data is © OpenStreetMap contributors, ODbL 1.0
//! (<https://www.openstreetmap.org/copyright>); anything derived from it carries that
//! attribution ([`OSM_ATTRIBUTION`]). SRTM data courtesy of NASA/JPL and the USGS.

pub mod dem;
pub mod named_routes;
pub mod osm;
pub mod route;
pub mod route_horizon;
pub mod route_list;
pub mod routing;

/// The attribution every output derived from OpenStreetMap data must carry (ODbL 1.0).
pub const OSM_ATTRIBUTION: &str =
    "© OpenStreetMap contributors, licensed under the Open Database License (ODbL) 1.0, https://www.openstreetmap.org/copyright";

/// The attribution of SRTM elevation data.
pub const SRTM_ATTRIBUTION: &str = "SRTM data courtesy of NASA/JPL and the U.S. Geological Survey";

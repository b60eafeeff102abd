//! GeoJSON of a routed horizon: the route line with per-segment properties, critical points
//! and release points, with the OpenStreetMap attribution (ODbL) as a foreign member.

use std::fs;
use std::path::Path;

use anyhow::{Context, Result};
use rtdas_horizon::units::mps_to_kmh;
use rtdas_map::route_horizon::RouteHorizon;
use rtdas_map::OSM_ATTRIBUTION;
use rtdas_planner::critical_points::CriticalPoint;
use rtdas_planner::release::ReleasePoint;
use rtdas_report::input::position_at;
use serde_json::{json, Value};

use crate::load;

/// The GeoJSON coordinates (longitude, latitude) at `offset_m` along the route.
fn coordinates_at(route: &RouteHorizon, offset_m: f64) -> [f64; 2] {
    let (lat, lon) = position_at(route, offset_m);
    [lon, lat]
}

fn rounded(value: f64, decimals: i32) -> f64 {
    let scale = 10f64.powi(decimals);
    (value * scale).round() / scale
}

/// The GeoJSON document.
pub fn document(
    label: &str,
    route: &RouteHorizon,
    critical_points: &[CriticalPoint],
    release_points: &[ReleasePoint],
) -> Value {
    let horizon = &route.horizon;
    let mut features =
        Vec::with_capacity(horizon.segments().len() + critical_points.len() + release_points.len());
    for (index, segment) in horizon.segments().iter().enumerate() {
        let (lat0, lon0) = route.positions_deg[index];
        let (lat1, lon1) = route.positions_deg[index + 1];
        features.push(json!({
            "type": "Feature",
            "geometry": {"type": "LineString", "coordinates": [[rounded(lon0, 7), rounded(lat0, 7)], [rounded(lon1, 7), rounded(lat1, 7)]]},
            "properties": {
                "feature": "segment",
                "offset_m": rounded(horizon.boundaries_m()[index], 2),
                "length_m": rounded(segment.length_m, 2),
                "elevation_m": rounded(route.elevations_m[index], 1),
                "slope_percent": rounded(segment.slope_percent, 2),
                "curvature_per_m": rounded(segment.curvature_per_m, 5),
                "speed_limit_kmh": segment.speed_limit_mps.map(|v| rounded(mps_to_kmh(v), 1)),
                "road_form": segment.road_form,
                "tunnel": segment.flags.tunnel,
                "bridge": segment.flags.bridge,
                "built_up_area": segment.flags.built_up_area,
            }
        }));
    }
    for point in critical_points {
        features.push(json!({
            "type": "Feature",
            "geometry": {"type": "Point", "coordinates": coordinates_at(route, point.offset_m)},
            "properties": {"feature": "critical_point", "kind": point.kind, "offset_m": rounded(point.offset_m, 2),
                           "speed_kmh": rounded(mps_to_kmh(point.speed_mps), 1), "reason": point.reason}
        }));
    }
    for point in release_points {
        features.push(json!({
            "type": "Feature",
            "geometry": {"type": "Point", "coordinates": coordinates_at(route, point.offset_m)},
            "properties": {"feature": "release_point", "offset_m": rounded(point.offset_m, 2),
                           "speed_kmh": rounded(mps_to_kmh(point.speed_mps), 1), "mode": point.mode,
                           "critical_kind": point.critical_kind, "critical_offset_m": rounded(point.critical_offset_m, 2),
                           "critical_speed_kmh": rounded(mps_to_kmh(point.critical_speed_mps), 1),
                           "coast_length_m": rounded(point.coast_length_m, 1)}
        }));
    }
    json!({
        "type": "FeatureCollection",
        "name": label,
        "attribution": OSM_ATTRIBUTION,
        "features": features,
    })
}

/// Writes the GeoJSON document to `path`.
pub fn write(
    path: &Path,
    label: &str,
    route: &RouteHorizon,
    critical_points: &[CriticalPoint],
    release_points: &[ReleasePoint],
) -> Result<()> {
    load::ensure_parent_dir(path)?;
    let text = serde_json::to_string(&document(label, route, critical_points, release_points))?;
    fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

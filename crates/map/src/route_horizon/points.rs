//! Point features of a route's horizon: node tags, junction turns, side roads, the end of
//! the route.

use rtdas_horizon::{PointFeature, PointKind};

use super::geometry::{point_offsets_m, wrap_deg, Sample};
use super::{road_form_of, RouteHorizonConfig};
use crate::route::{NodeFeature, Route, WayAttributes};

/// Whether two ways are the same road (the same `ref` and name, at least one of them set):
/// following a road through a junction is not a turn, whatever its bend.
fn same_road(a: &WayAttributes, b: &WayAttributes) -> bool {
    a.way_id == b.way_id
        || ((a.reference.is_some() || a.name.is_some())
            && a.reference == b.reference
            && a.name == b.name)
}

/// The position `distance_m` along the route from offset `route_offset_m` (negative:
/// backwards), clamped to the route.
fn position_at(route: &Route, offsets_m: &[f64], route_offset_m: f64) -> (f64, f64) {
    let target = route_offset_m.clamp(0.0, offsets_m.last().copied().unwrap_or(0.0));
    let edge = offsets_m
        .partition_point(|&offset| offset <= target)
        .saturating_sub(1)
        .min(route.points.len() - 1);
    let from = &route.points[edge];
    match route.points.get(edge + 1) {
        Some(to) if from.segment_length_m > 0.0 => {
            let fraction = ((target - offsets_m[edge]) / from.segment_length_m).clamp(0.0, 1.0);
            (
                from.lat_deg + fraction * (to.lat_deg - from.lat_deg),
                from.lon_deg + fraction * (to.lon_deg - from.lon_deg),
            )
        }
        _ => (from.lat_deg, from.lon_deg),
    }
}

/// The azimuth of arrival at route point `index` from `window_m` before it, degrees
/// clockwise from north.
fn heading_in_deg(route: &Route, offsets_m: &[f64], index: usize, window_m: f64) -> f64 {
    let node = &route.points[index];
    let (before_lat, before_lon) = position_at(route, offsets_m, offsets_m[index] - window_m);
    let (_, heading_in, _) = azimuths_deg(before_lat, before_lon, node.lat_deg, node.lon_deg);
    heading_in
}

/// (azimuth at the first point, azimuth at the second, distance m) of the geodesic between
/// two WGS84 positions.
fn azimuths_deg(from_lat: f64, from_lon: f64, to_lat: f64, to_lon: f64) -> (f64, f64, f64) {
    use geographiclib_rs::{Geodesic, InverseGeodesic};
    let (_, azimuth_from, azimuth_to, distance_m): (f64, f64, f64, f64) =
        Geodesic::wgs84().inverse(from_lat, from_lon, to_lat, to_lon);
    (azimuth_from, azimuth_to, distance_m)
}

/// The signed turn from `heading_in_deg` to `heading_out_deg` (azimuths), degrees, positive
/// to the left, in (-180, 180].
fn left_turn_deg(heading_in_deg: f64, heading_out_deg: f64) -> f64 {
    // Azimuths grow clockwise: a left turn lowers them.
    wrap_deg(heading_in_deg - heading_out_deg)
}

/// Turn angle at route point `index`, degrees, positive to the left: the change of heading
/// from `window_m` before the node to `window_m` after it.
fn turn_angle_deg(route: &Route, offsets_m: &[f64], index: usize, window_m: f64) -> f64 {
    let node = &route.points[index];
    let (after_lat, after_lon) = position_at(route, offsets_m, offsets_m[index] + window_m);
    let (heading_out, _, _) = azimuths_deg(node.lat_deg, node.lon_deg, after_lat, after_lon);
    left_turn_deg(
        heading_in_deg(route, offsets_m, index, window_m),
        heading_out,
    )
}

/// The side roads of route point `index` (a junction), each as a [`PointKind::SideRoad`]:
/// the angle from the arrival heading (over `window_m` before the node) to the side road's
/// first segment, its functional road class and form.
fn side_roads(route: &Route, offsets_m: &[f64], index: usize, window_m: f64) -> Vec<PointKind> {
    let node = &route.points[index];
    if node.side_roads.is_empty() {
        return Vec::new();
    }
    let heading_in = heading_in_deg(route, offsets_m, index, window_m);
    node.side_roads
        .iter()
        .map(|side| {
            let (heading_out, _, _) = azimuths_deg(
                node.lat_deg,
                node.lon_deg,
                side.toward_lat_deg,
                side.toward_lon_deg,
            );
            PointKind::SideRoad {
                turn_angle_deg: left_turn_deg(heading_in, heading_out),
                functional_road_class: side.way.highway.functional_road_class(),
                road_form: road_form_of(&side.way),
            }
        })
        .collect()
}

/// The point features inside the horizon, by offset, ending with the end of the route.
pub(super) fn point_features(
    route: &Route,
    samples: &[Sample],
    config: &RouteHorizonConfig,
) -> Vec<PointFeature> {
    let offsets_m = point_offsets_m(route);
    let start_m = samples[0].route_offset_m;
    let length_m = samples[samples.len() - 1].offset_m;
    let mut features = Vec::new();
    for (index, point) in route.points.iter().enumerate() {
        let offset_m = offsets_m[index] - start_m;
        // Features at the origin itself or past the destination are behind or beyond us.
        if offset_m <= 0.0 || offset_m >= length_m {
            continue;
        }
        if let Some(feature) = point.feature {
            let kind = match feature {
                NodeFeature::Stop => PointKind::Stop,
                NodeFeature::GiveWay => PointKind::GiveWay,
                NodeFeature::TrafficSignals => PointKind::TrafficSignals,
                NodeFeature::Crossing => PointKind::PedestrianCrossing,
                NodeFeature::TrafficCalming => PointKind::SpeedBump,
            };
            features.push(PointFeature { offset_m, kind });
        }
        if point.junction_degree >= 3 {
            for kind in side_roads(route, &offsets_m, index, config.junction_turn_window_m) {
                features.push(PointFeature { offset_m, kind });
            }
        }
        let incoming = index
            .checked_sub(1)
            .and_then(|previous| route.points[previous].way.as_ref());
        let outgoing = point.way.as_ref();
        if let (true, Some(incoming), Some(outgoing)) =
            (point.junction_degree >= 3, incoming, outgoing)
        {
            if incoming.roundabout || outgoing.roundabout || same_road(incoming, outgoing) {
                continue;
            }
            let angle_deg = turn_angle_deg(route, &offsets_m, index, config.junction_turn_window_m);
            if angle_deg.abs() >= config.junction_turn_min_deg {
                features.push(PointFeature {
                    offset_m,
                    kind: PointKind::JunctionTurn {
                        turn_angle_deg: angle_deg,
                    },
                });
            }
        }
    }
    features.push(PointFeature {
        offset_m: length_m,
        kind: PointKind::EndOfRoute,
    });
    features
}

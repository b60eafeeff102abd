//! The router: snaps waypoints, finds the fastest legs and assembles the [`Route`].

use super::error::{LatLon, RoutingError};
use super::search::{edge_tail, fastest_path, EdgePath, EdgePlace};
use super::snap::{SegmentIndex, Snap};
use super::speed::routing_speed_kmh;
use super::{features::route_features, MAX_SNAP_DISTANCE_M};
use crate::osm::{Oneway, RoadNetwork};
use crate::route::{Route, RoutePoint, SideRoadEdge, WayAttributes};

/// Routes over one network: holds its segment R-tree and the edges' travel times.
#[derive(Debug)]
pub struct Router<'a> {
    network: &'a RoadNetwork,
    index: SegmentIndex,
    edge_time_s: Vec<f64>,
    top_speed_mps: f64,
}

impl<'a> Router<'a> {
    /// Prepares routing over `network` (builds the R-tree and the edge times).
    pub fn new(network: &'a RoadNetwork) -> Self {
        let edge_time_s: Vec<f64> = network
            .all_edges()
            .iter()
            .map(|edge| {
                let segment = network.segments()[edge.segment as usize];
                let forward = segment.b == edge.head;
                let speed_mps =
                    routing_speed_kmh(&network.ways()[segment.way as usize], forward) / 3.6;
                segment.length_m / speed_mps
            })
            .collect();
        let top_speed_mps = network
            .all_edges()
            .iter()
            .zip(&edge_time_s)
            .map(|(edge, time)| network.segments()[edge.segment as usize].length_m / time)
            .fold(1.0, f64::max);
        Self {
            network,
            index: SegmentIndex::new(network),
            edge_time_s,
            top_speed_mps,
        }
    }

    /// The network routed over.
    pub fn network(&self) -> &'a RoadNetwork {
        self.network
    }

    /// The fastest routing speed of any edge, in m/s (the heuristic's speed).
    pub fn top_speed_mps(&self) -> f64 {
        self.top_speed_mps
    }

    /// Snaps a position to the nearest drivable road: errors if it is not a WGS84 position,
    /// outside the extract's bounding box, or farther than [`MAX_SNAP_DISTANCE_M`] from a road.
    pub fn snap(&self, point: LatLon) -> Result<Snap, RoutingError> {
        let LatLon { lat_deg, lon_deg } = point;
        if !(lat_deg.is_finite()
            && lon_deg.is_finite()
            && lat_deg.abs() <= 90.0
            && lon_deg.abs() <= 180.0)
        {
            return Err(RoutingError::InvalidCoordinate { lat_deg, lon_deg });
        }
        let bbox = self.network.bbox();
        if !bbox.contains(lat_deg, lon_deg) {
            return Err(RoutingError::OutsideExtract {
                lat_deg,
                lon_deg,
                bbox,
            });
        }
        let snap = self
            .index
            .nearest(self.network, lat_deg, lon_deg)
            .ok_or(RoutingError::EmptyNetwork)?;
        if snap.distance_m > MAX_SNAP_DISTANCE_M {
            return Err(RoutingError::TooFarFromRoad {
                lat_deg,
                lon_deg,
                distance_m: snap.distance_m,
            });
        }
        Ok(snap)
    }

    /// The directed edges of a snapped segment, with the snap's fraction in each direction.
    fn places(&self, snap: &Snap) -> Vec<EdgePlace> {
        let segment = self.network.segments()[snap.segment as usize];
        let mut places = Vec::with_capacity(2);
        for (tail, fraction) in [(segment.a, snap.fraction), (segment.b, 1.0 - snap.fraction)] {
            for edge in self.network.out_edge_range(tail) {
                if self.network.all_edges()[edge].segment == snap.segment {
                    places.push(EdgePlace {
                        edge: edge as u32,
                        fraction,
                    });
                }
            }
        }
        places
    }

    /// The fastest legal route from `from` through every via, in order, to `to`.
    ///
    /// Each point is snapped ([`Router::snap`]); the route never drives a oneway way against
    /// its direction, makes no U-turn except at dead ends, and obeys the network's turn
    /// restrictions ([`RoadNetwork::restrictions`]: no `no_*` turn, only the `to` way of an
    /// `only_*` one; restrictions through via ways are not read); it goes on through a via in
    /// the direction it arrived, the restrictions at the next node applying to the edge it
    /// arrived on. Errors name the point that could not be snapped, or the leg
    /// with no route.
    pub fn route(&self, from: LatLon, to: LatLon, vias: &[LatLon]) -> Result<Route, RoutingError> {
        let waypoints: Vec<LatLon> = std::iter::once(from)
            .chain(vias.iter().copied())
            .chain([to])
            .collect();
        let snaps = waypoints
            .iter()
            .map(|point| self.snap(*point))
            .collect::<Result<Vec<_>, _>>()?;
        let mut edges: Vec<u32> = Vec::new();
        let mut time_s = 0.0;
        let mut starts = self.places(&snaps[0]);
        let mut first_fraction = None;
        let mut last_fraction = 0.0;
        for leg in 0..snaps.len() - 1 {
            let ends = self.places(&snaps[leg + 1]);
            let target = (snaps[leg + 1].lat_deg, snaps[leg + 1].lon_deg);
            let EdgePath {
                edges: leg_edges,
                time_s: leg_time_s,
            } = fastest_path(
                self.network,
                &self.edge_time_s,
                self.top_speed_mps,
                &starts,
                &ends,
                target,
            )
            .ok_or(RoutingError::NoRoute {
                from: waypoints[leg],
                to: waypoints[leg + 1],
            })?;
            let first = leg_edges[0];
            first_fraction.get_or_insert_with(|| {
                starts
                    .iter()
                    .find(|place| place.edge == first)
                    .map_or(0.0, |place| place.fraction)
            });
            let last = *leg_edges.last().unwrap_or(&first);
            last_fraction = ends
                .iter()
                .find(|place| place.edge == last)
                .map_or(1.0, |place| place.fraction);
            let skip = usize::from(!edges.is_empty());
            edges.extend_from_slice(&leg_edges[skip..]);
            time_s += leg_time_s;
            starts = vec![EdgePlace {
                edge: last,
                fraction: last_fraction,
            }];
        }
        Ok(self.assemble(&edges, first_fraction.unwrap_or(0.0), last_fraction, time_s))
    }

    /// Turns a sequence of directed edges into a route.
    fn assemble(
        &self,
        edges: &[u32],
        first_fraction: f64,
        last_fraction: f64,
        duration_s: f64,
    ) -> Route {
        let network = self.network;
        let mut points = Vec::with_capacity(edges.len() + 1);
        let mut nodes = Vec::with_capacity(edges.len() + 1);
        for &edge in edges {
            let directed = network.all_edges()[edge as usize];
            let segment = network.segments()[directed.segment as usize];
            let tail = edge_tail(network, edge);
            let way = way_attributes(network, directed.segment, tail);
            nodes.push(tail);
            points.push(self.point(tail, Some(way), segment.length_m));
        }
        if let Some(&last) = edges.last() {
            let head = network.all_edges()[last as usize].head;
            nodes.push(head);
            points.push(self.point(head, None, 0.0));
        }
        for (index, point) in points.iter_mut().enumerate() {
            // Interior points only: the first and last have no way behind or ahead.
            if index == 0 || index + 1 >= nodes.len() || point.junction_degree < 3 {
                continue;
            }
            point.side_roads =
                side_roads(network, nodes[index], nodes[index - 1], nodes[index + 1]);
        }
        let features = route_features(network, edges, &nodes, &points);
        for (point, feature) in points.iter_mut().zip(features) {
            point.feature = feature;
        }
        let length_m: f64 = points.iter().map(|point| point.segment_length_m).sum();
        let first_length_m = points.first().map_or(0.0, |point| point.segment_length_m);
        let last_length_m = points
            .len()
            .checked_sub(2)
            .map_or(0.0, |i| points[i].segment_length_m);
        Route {
            start_offset_m: first_fraction * first_length_m,
            end_offset_m: length_m - (1.0 - last_fraction) * last_length_m,
            length_m,
            duration_s,
            points,
        }
    }

    fn point(&self, node: u32, way: Option<WayAttributes>, segment_length_m: f64) -> RoutePoint {
        let (lat_deg, lon_deg) = self.network.node_lat_lon_deg(node);
        RoutePoint {
            node_id: self.network.node_id(node),
            lat_deg,
            lon_deg,
            way,
            segment_length_m,
            feature: None,
            junction_degree: self.network.junction_degree(node),
            side_roads: Vec::new(),
        }
    }
}

/// The attributes of the way of `segment`, driven away from its end `from`.
fn way_attributes(network: &RoadNetwork, segment: u32, from: u32) -> WayAttributes {
    let segment = network.segments()[segment as usize];
    let forward = segment.a == from;
    let record = &network.ways()[segment.way as usize];
    let limit = if forward {
        &record.forward
    } else {
        &record.backward
    };
    WayAttributes {
        way_id: record.way_id,
        highway: record.highway,
        maxspeed_kmh: limit.speed_kmh,
        maxspeed_source: limit.source.clone(),
        roundabout: record.roundabout,
        oneway: record.oneway != Oneway::No,
        bridge: record.bridge,
        tunnel: record.tunnel,
        built_up_area: limit.built_up_area,
        name: record.name.clone(),
        reference: record.reference.clone(),
    }
}

/// The roads leaving `node` other than those to the nodes `behind` (the way back) and `ahead`
/// (the route's next segment, and any way overlapping it), in the network's edge order.
fn side_roads(network: &RoadNetwork, node: u32, behind: u32, ahead: u32) -> Vec<SideRoadEdge> {
    network
        .out_edges(node)
        .iter()
        .filter(|edge| edge.head != behind && edge.head != ahead)
        .map(|edge| {
            let (toward_lat_deg, toward_lon_deg) = network.node_lat_lon_deg(edge.head);
            SideRoadEdge {
                toward_node_id: network.node_id(edge.head),
                toward_lat_deg,
                toward_lon_deg,
                way: way_attributes(network, edge.segment, node),
            }
        })
        .collect()
}

//! Side roads of the named routes on the real Andorra data (© OpenStreetMap contributors,
//! ODbL 1.0): per junction node, the count against an independent formula over the node's
//! incident segments and their oneways; every side-road point of the horizon at a junction
//! offset, with an angle in (-180, 180], a class in 1..=6, and never the route's own way.
//!
//! `cargo test -p rtdas-map --test route_side_roads -- --nocapture` prints the counts.

mod andorra_support;

use rtdas_horizon::{PointKind, RoadForm};
use rtdas_map::named_routes::parse_routes;
use rtdas_map::route_horizon::{build_route_horizon, RouteHorizonConfig};
use rtdas_map::routing::Router;

const ROUTES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/routes.toml");

#[test]
fn side_roads_of_the_named_routes() {
    let network = andorra_support::network();
    let elevation = andorra_support::elevation();
    let routes = parse_routes(&std::fs::read_to_string(ROUTES).expect("routes")).expect("parse");
    let router = Router::new(&network);
    let mut report = Vec::new();
    for named in &routes {
        let name = &named.name;
        let route = named.route(&router).expect(name);
        let built =
            build_route_horizon(&route, &elevation, &RouteHorizonConfig::default()).expect(name);
        let horizon = &built.horizon;
        // The route's node offsets in horizon metres (the horizon starts at the origin).
        let mut offsets_m = vec![0.0];
        for point in &route.points[..route.points.len() - 1] {
            offsets_m.push(offsets_m.last().copied().unwrap_or(0.0) + point.segment_length_m);
        }
        let to_horizon = |index: usize| offsets_m[index] - route.start_offset_m;
        let mut expected_points = 0;
        for index in 1..route.points.len() - 1 {
            let point = &route.points[index];
            let node = network.node_index(point.node_id).expect("route node");
            let (behind, ahead) = (
                route.points[index - 1].node_id,
                route.points[index + 1].node_id,
            );
            // Independent count: the node's incident segments other than the route's two,
            // less those whose oneway forbids leaving the node on them.
            let expected = if point.junction_degree >= 3 {
                network
                    .incident_segments(node)
                    .iter()
                    .filter(|&&segment| {
                        let s = network.segments()[segment as usize];
                        let other = if s.a == node { s.b } else { s.a };
                        let other_id = network.node_id(other);
                        other_id != behind
                            && other_id != ahead
                            && network.segment_allows(segment, node)
                    })
                    .count()
            } else {
                0
            };
            assert_eq!(
                point.side_roads.len(),
                expected,
                "{name}: node {} (degree {})",
                point.node_id,
                point.junction_degree
            );
            for side in &point.side_roads {
                assert!(
                    side.toward_node_id != behind && side.toward_node_id != ahead,
                    "{name}: node {}: a side road is the route's own way",
                    point.node_id
                );
            }
            let offset_m = to_horizon(index);
            if offset_m > 0.0 && offset_m < horizon.length_m() {
                expected_points += point.side_roads.len();
            }
        }
        let junction_offsets_m: Vec<f64> = (1..route.points.len() - 1)
            .filter(|&index| route.points[index].junction_degree >= 3)
            .map(to_horizon)
            .collect();
        let mut count = 0;
        let mut by_class = [0usize; 7];
        let mut slip_or_roundabout = 0;
        let mut near_own_direction = 0;
        for point in horizon.points() {
            let PointKind::SideRoad {
                turn_angle_deg,
                functional_road_class,
                road_form,
            } = point.kind
            else {
                continue;
            };
            count += 1;
            assert!(
                junction_offsets_m
                    .iter()
                    .any(|&junction_m| (junction_m - point.offset_m).abs() < 1e-6),
                "{name}: side road at {} m is at no junction",
                point.offset_m
            );
            assert!(
                turn_angle_deg > -180.0 && turn_angle_deg <= 180.0,
                "{name}: side road at {} m: angle {turn_angle_deg}",
                point.offset_m
            );
            assert!((1..=6).contains(&functional_road_class));
            by_class[usize::from(functional_road_class)] += 1;
            if matches!(road_form, RoadForm::SlipRoad | RoadForm::Roundabout) {
                slip_or_roundabout += 1;
            }
            // Straight on is the route's own direction only where the route goes straight:
            // a side road within 5 degrees of straight ahead is a fork (counted, printed).
            if turn_angle_deg.abs() < 5.0 {
                near_own_direction += 1;
            }
        }
        assert_eq!(count, expected_points, "{name}: side-road points");
        let junctions = junction_offsets_m
            .iter()
            .filter(|&&offset_m| offset_m > 0.0 && offset_m < horizon.length_m())
            .count();
        // Plausibility: a junction has at least one other way end; oneways into the
        // junction are not side roads, so some junctions have none, but most have one.
        assert!(
            count >= junctions / 2 && count <= 3 * junctions,
            "{name}: {count} side roads at {junctions} junctions"
        );
        report.push(format!(
            "{name}: {:.1} km, {junctions} junctions, {count} side roads ({:.1}/km), by class 1..6 {:?}, slip road or roundabout {slip_or_roundabout}, within 5 degrees of straight on {near_own_direction}",
            horizon.length_m() / 1000.0,
            count as f64 / (horizon.length_m() / 1000.0),
            &by_class[1..],
        ));
    }
    println!("{}", report.join("\n"));
}

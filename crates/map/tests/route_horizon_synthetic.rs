//! The route-to-horizon conversion on synthetic routes with closed-form answers: a circle,
//! a straight climb on a planar DEM, a bridge over a valley, a junction turn, node features.

use rtdas_horizon::{PointKind, RoadForm};
use rtdas_map::dem::{ElevationModel, SrtmTile, TileId};
use rtdas_map::route::{
    HighwayClass, MaxspeedSource, NodeFeature, Route, RoutePoint, WayAttributes,
};
use rtdas_map::route_horizon::{build_route_horizon, geodesic_distance_m, RouteHorizonConfig};

/// Tile N42E001 whose elevation is `elevation(row, column)` (row 0 at 43 N, column 0 at 1 E).
fn dem(elevation: impl Fn(usize, usize) -> f64) -> ElevationModel {
    let side = 1201;
    let mut bytes = Vec::with_capacity(2 * side * side);
    for row in 0..side {
        for column in 0..side {
            bytes.extend_from_slice(&(elevation(row, column).round() as i16).to_be_bytes());
        }
    }
    let mut model = ElevationModel::new();
    model.add(
        SrtmTile::from_hgt_bytes(TileId::from_name("N42E001").expect("name"), &bytes)
            .expect("tile"),
    );
    model
}

fn way(way_id: i64, name: &str) -> WayAttributes {
    WayAttributes {
        way_id,
        highway: HighwayClass::Secondary,
        maxspeed_kmh: Some(70.0),
        maxspeed_source: MaxspeedSource::Explicit,
        roundabout: false,
        oneway: false,
        bridge: false,
        tunnel: false,
        built_up_area: false,
        name: Some(name.to_owned()),
        reference: None,
    }
}

/// A route through `positions` on the ways given per edge, origin and destination at its
/// ends.
fn route(positions: &[(f64, f64)], ways: &[WayAttributes]) -> Route {
    let mut points = Vec::new();
    let mut length_m = 0.0;
    for (index, &(lat_deg, lon_deg)) in positions.iter().enumerate() {
        let segment_length_m = positions
            .get(index + 1)
            .map_or(0.0, |&(next_lat, next_lon)| {
                geodesic_distance_m(lat_deg, lon_deg, next_lat, next_lon)
            });
        length_m += segment_length_m;
        points.push(RoutePoint {
            node_id: index as i64,
            lat_deg,
            lon_deg,
            way: (index + 1 < positions.len()).then(|| ways[index.min(ways.len() - 1)].clone()),
            segment_length_m,
            feature: None,
            junction_degree: 2,
            side_roads: Vec::new(),
        });
    }
    Route {
        points,
        start_offset_m: 0.0,
        end_offset_m: length_m,
        length_m,
        duration_s: length_m / 20.0,
    }
}

/// Metres per degree of latitude and longitude at 42.5 N (WGS84, local).
fn metres_per_degree() -> (f64, f64) {
    (
        geodesic_distance_m(42.5, 1.5, 42.501, 1.5) * 1000.0,
        geodesic_distance_m(42.5, 1.5, 42.5, 1.501) * 1000.0,
    )
}

#[test]
fn a_circle_has_the_curvature_of_its_radius_with_the_sign_of_its_direction() {
    let (per_lat, per_lon) = metres_per_degree();
    let flat = dem(|_, _| 1200.0);
    for (radius_m, counter_clockwise) in [(25.0, true), (60.0, false), (300.0, true)] {
        // Three quarters of a circle, a node every 4 degrees.
        let positions: Vec<(f64, f64)> = (0..=68)
            .map(|step| {
                // Start heading north; the centre lies west (left, counter-clockwise) or east.
                let angle = f64::from(step) * 4.0_f64.to_radians();
                let side = if counter_clockwise { -1.0 } else { 1.0 };
                (
                    42.5 + radius_m * angle.sin() / per_lat,
                    1.5 + side * radius_m * (1.0 - angle.cos()) / per_lon,
                )
            })
            .collect();
        let built = build_route_horizon(
            &route(&positions, &[way(1, "ring")]),
            &flat,
            &RouteHorizonConfig::default(),
        )
        .expect("horizon");
        let segments = built.horizon.segments();
        // Away from the ends (where the window is one-sided), the radius within 2 %.
        for segment in &segments[3..segments.len() - 3] {
            let radius = 1.0 / segment.curvature_per_m.abs();
            assert!(
                (radius - radius_m).abs() < 0.02 * radius_m,
                "R {radius_m}: {radius}"
            );
            assert_eq!(
                segment.curvature_per_m > 0.0,
                counter_clockwise,
                "sign for R {radius_m}"
            );
            assert_eq!(segment.slope_percent, 0.0);
        }
        let expected_length_m = 0.75 * 2.0 * std::f64::consts::PI * radius_m;
        assert!((built.horizon.length_m() - expected_length_m).abs() < 0.01 * expected_length_m);
    }
}

#[test]
fn a_straight_climb_on_a_planar_dem_has_the_plane_grade() {
    // Elevation rises 3 m per row southwards: heading south, a constant climb.
    let plane = dem(|row, _| 500.0 + 3.0 * row as f64);
    let positions: Vec<(f64, f64)> = (0..=20)
        .map(|step| (42.60 - 0.001 * f64::from(step), 1.5))
        .collect();
    let built = build_route_horizon(
        &route(&positions, &[way(1, "climb")]),
        &plane,
        &RouteHorizonConfig::default(),
    )
    .expect("horizon");
    let row_m = geodesic_distance_m(42.60, 1.5, 42.60 - 1.0 / 1200.0, 1.5);
    let grade_percent = 100.0 * 3.0 / row_m;
    for segment in built.horizon.segments() {
        assert!(
            (segment.slope_percent - grade_percent).abs() < 0.02 * grade_percent,
            "{}",
            segment.slope_percent
        );
        assert!(segment.curvature_per_m.abs() < 1e-5);
        assert_eq!(segment.speed_limit_mps, Some(70.0 / 3.6));
    }
    assert!((built.climb_m - grade_percent / 100.0 * built.horizon.length_m()).abs() < 1.0);
    assert_eq!(built.descent_m, 0.0);
}

#[test]
fn a_bridge_spans_the_valley_below_it() {
    // A 40 m deep valley across columns 595-605 (about 0.5 km wide), the road on a bridge.
    let valley = dem(|_, column| {
        if (595..=605).contains(&column) {
            960.0
        } else {
            1000.0
        }
    });
    let positions: Vec<(f64, f64)> = vec![
        (42.5, 1.480),
        (42.5, 1.490),
        (42.5, 1.493),
        (42.5, 1.512),
        (42.5, 1.515),
        (42.5, 1.525),
    ];
    let road = way(1, "road");
    let bridge = WayAttributes {
        bridge: true,
        way_id: 2,
        ..way(2, "road")
    };
    let built = build_route_horizon(
        &route(
            &positions,
            &[road.clone(), road.clone(), bridge, road.clone(), road],
        ),
        &valley,
        &RouteHorizonConfig {
            elevation_smoothing_m: 0.0,
            ..RouteHorizonConfig::default()
        },
    )
    .expect("horizon");
    assert!(
        built
            .elevations_m
            .iter()
            .all(|&z| (z - 1000.0).abs() < 1e-9),
        "no dip: {:?}",
        built.elevations_m
    );
    assert!(built
        .horizon
        .segments()
        .iter()
        .any(|segment| segment.flags.bridge));
}

#[test]
fn junction_turns_features_and_the_end_of_the_route() {
    let (per_lat, per_lon) = metres_per_degree();
    let flat = dem(|_, _| 800.0);
    // 200 m east, then a right turn (south) onto another road for 200 m.
    let positions: Vec<(f64, f64)> = (0..=10)
        .map(|step| (42.5, 1.5 + 20.0 * f64::from(step) / per_lon))
        .chain((1..=10).map(|step| {
            (
                42.5 - 20.0 * f64::from(step) / per_lat,
                1.5 + 200.0 / per_lon,
            )
        }))
        .collect();
    let ways: Vec<WayAttributes> = (0..20)
        .map(|edge| {
            if edge < 10 {
                way(1, "Carrer Major")
            } else {
                way(2, "Avinguda")
            }
        })
        .collect();
    let mut route = route(&positions, &ways);
    route.points[10].junction_degree = 3;
    route.points[5].feature = Some(NodeFeature::Crossing);
    route.points[9].feature = Some(NodeFeature::Stop);
    let built =
        build_route_horizon(&route, &flat, &RouteHorizonConfig::default()).expect("horizon");
    let points = built.horizon.points();
    let kinds: Vec<&str> = points.iter().map(|point| point.kind.name()).collect();
    assert_eq!(
        kinds,
        [
            "pedestrian_crossing",
            "stop",
            "junction_turn",
            "end_of_route"
        ]
    );
    assert!((points[0].offset_m - 100.0).abs() < 0.5 && (points[1].offset_m - 180.0).abs() < 0.5);
    match points[2].kind {
        PointKind::JunctionTurn { turn_angle_deg } => {
            assert!((turn_angle_deg + 90.0).abs() < 1.0, "{turn_angle_deg}")
        }
        other => panic!("{other:?}"),
    }
    assert!((points[3].offset_m - built.horizon.length_m()).abs() < 1e-9);
    // The same geometry on one road (same name) is a bend, not a junction turn.
    for point in route
        .points
        .iter_mut()
        .filter_map(|point| point.way.as_mut())
    {
        point.name = Some("Carrer Major".to_owned());
    }
    let built =
        build_route_horizon(&route, &flat, &RouteHorizonConfig::default()).expect("horizon");
    assert!(built
        .horizon
        .points()
        .iter()
        .all(|point| point.kind.name() != "junction_turn"));
}

#[test]
fn roundabouts_trimming_and_missing_elevation() {
    let flat = dem(|_, _| 800.0);
    let positions: Vec<(f64, f64)> = (0..=10)
        .map(|step| (42.5, 1.5 + 0.001 * f64::from(step)))
        .collect();
    let ring = WayAttributes {
        roundabout: true,
        oneway: true,
        ..way(3, "ring")
    };
    let mut route = route(
        &positions,
        &[way(1, "a"), way(1, "a"), ring.clone(), ring, way(4, "b")],
    );
    route.start_offset_m = 30.0;
    route.end_offset_m = route.length_m - 40.0;
    let built =
        build_route_horizon(&route, &flat, &RouteHorizonConfig::default()).expect("horizon");
    assert!((built.horizon.length_m() - (route.length_m - 70.0)).abs() < 1e-6);
    assert!(built
        .horizon
        .segments()
        .iter()
        .any(|segment| segment.road_form == RoadForm::Roundabout));
    let far: Vec<(f64, f64)> = (0..=3)
        .map(|step| (42.5, 1.999 + 0.001 * f64::from(step)))
        .collect();
    let error = build_route_horizon(
        &self::route(&far, &[way(1, "a")]),
        &flat,
        &RouteHorizonConfig::default(),
    )
    .expect_err("leaves the tile");
    assert!(
        error.to_string().contains("tile N42E002.hgt is not loaded"),
        "{error}"
    );
}

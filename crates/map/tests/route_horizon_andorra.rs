//! Route horizons on the real Andorra data: altitudes of known places, roundabout and
//! hairpin radii against circles fitted to the OSM nodes, a critical point at every
//! roundabout, finite numbers everywhere.

mod andorra_support;

use rtdas_horizon::{Horizon, RoadForm};
use rtdas_map::route::Route;
use rtdas_map::route_horizon::{
    build_route_horizon, geodesic_distance_m, RouteHorizon, RouteHorizonConfig,
};
use rtdas_map::routing::{LatLon, Router};

/// Andorra la Vella (Plaça del Poble), the Port d'Envalira, Pas de la Casa, Sant Julià.
const ANDORRA_LA_VELLA: (f64, f64) = (42.5066, 1.5218);
const PORT_D_ENVALIRA: (f64, f64) = (42.5404, 1.7195);
const PAS_DE_LA_CASA: (f64, f64) = (42.5425, 1.7334);
const SANT_JULIA: (f64, f64) = (42.4637, 1.4913);

/// A stretch of a route: its nodes (latitude, longitude) and its route offsets, m.
type Stretch = (Vec<(f64, f64)>, f64, f64);

struct Routed {
    route: Route,
    built: RouteHorizon,
}

fn routes() -> Vec<(&'static str, Routed)> {
    let network = andorra_support::network();
    let elevation = andorra_support::elevation();
    let router = Router::new(&network);
    let at = |(lat, lon): (f64, f64)| LatLon::new(lat, lon);
    let cases = [
        (
            "CG-2 up",
            ANDORRA_LA_VELLA,
            PAS_DE_LA_CASA,
            vec![at(PORT_D_ENVALIRA)],
        ),
        (
            "CG-2 down",
            PAS_DE_LA_CASA,
            ANDORRA_LA_VELLA,
            vec![at(PORT_D_ENVALIRA)],
        ),
        ("CG-1", ANDORRA_LA_VELLA, SANT_JULIA, vec![]),
    ];
    cases
        .into_iter()
        .map(|(name, from, to, vias)| {
            let route = router.route(at(from), at(to), &vias).expect(name);
            let built = build_route_horizon(&route, &elevation, &RouteHorizonConfig::default())
                .expect(name);
            (name, Routed { route, built })
        })
        .collect()
}

/// Offset of the horizon boundary nearest to a position, and its elevation.
fn elevation_near(built: &RouteHorizon, (lat, lon): (f64, f64)) -> (f64, f64) {
    let (index, distance) = built
        .positions_deg
        .iter()
        .enumerate()
        .map(|(index, &(p_lat, p_lon))| (index, geodesic_distance_m(lat, lon, p_lat, p_lon)))
        .fold((0, f64::INFINITY), |best, candidate| {
            if candidate.1 < best.1 {
                candidate
            } else {
                best
            }
        });
    assert!(
        distance < 300.0,
        "the route passes {distance:.0} m from {lat}, {lon}"
    );
    (
        built.horizon.boundaries_m()[index],
        built.elevations_m[index],
    )
}

/// Least-squares circle through positions (Kasa's algebraic fit in a local plane), radius m.
fn fitted_radius_m(positions: &[(f64, f64)]) -> f64 {
    let (lat0, lon0) = positions[0];
    let per_lat = geodesic_distance_m(lat0 - 0.0005, lon0, lat0 + 0.0005, lon0) * 1000.0;
    let per_lon = geodesic_distance_m(lat0, lon0 - 0.0005, lat0, lon0 + 0.0005) * 1000.0;
    let points: Vec<(f64, f64)> = positions
        .iter()
        .map(|&(lat, lon)| ((lon - lon0) * per_lon, (lat - lat0) * per_lat))
        .collect();
    // Solve [x y 1] [D E F]^T = -(x^2 + y^2) in least squares via the normal equations.
    let mut normal = [[0.0_f64; 4]; 3];
    for &(x, y) in &points {
        let row = [x, y, 1.0];
        let rhs = -(x * x + y * y);
        for i in 0..3 {
            for j in 0..3 {
                normal[i][j] += row[i] * row[j];
            }
            normal[i][3] += row[i] * rhs;
        }
    }
    for pivot in 0..3 {
        let best = (pivot..3)
            .max_by(|&a, &b| normal[a][pivot].abs().total_cmp(&normal[b][pivot].abs()))
            .unwrap_or(pivot);
        normal.swap(pivot, best);
        let pivot_row = normal[pivot];
        for (row_index, row) in normal.iter_mut().enumerate() {
            if row_index != pivot {
                let factor = row[pivot] / pivot_row[pivot];
                for (value, pivot_value) in row.iter_mut().zip(pivot_row).skip(pivot) {
                    *value -= factor * pivot_value;
                }
            }
        }
    }
    let (d, e, f) = (
        normal[0][3] / normal[0][0],
        normal[1][3] / normal[1][1],
        normal[2][3] / normal[2][2],
    );
    (d * d / 4.0 + e * e / 4.0 - f).sqrt()
}

/// Runs of consecutive route edges matching `on` with at least `min_nodes` nodes: their
/// node positions and route offsets.
fn runs(route: &Route, on: impl Fn(usize) -> bool, min_nodes: usize) -> Vec<Stretch> {
    let mut found = Vec::new();
    let mut offset_m = 0.0;
    let mut current: Option<(Vec<(f64, f64)>, f64)> = None;
    for (index, point) in route.points.iter().enumerate() {
        if on(index) {
            let run = current.get_or_insert_with(|| (Vec::new(), offset_m));
            run.0.push((point.lat_deg, point.lon_deg));
        } else if let Some((mut nodes, start)) = current.take() {
            nodes.push((point.lat_deg, point.lon_deg));
            if nodes.len() >= min_nodes {
                found.push((nodes, start, offset_m));
            }
        }
        offset_m += point.segment_length_m;
    }
    found
}

/// Median radius implied by the horizon's curvature over the interior segments wholly inside
/// route offsets [start, end] (a roundabout's interior, away from the entry and exit), m.
fn median_radius_m(routed: &Routed, start_m: f64, end_m: f64) -> f64 {
    let horizon: &Horizon = &routed.built.horizon;
    let shift = routed.route.start_offset_m;
    let mut radii: Vec<f64> = horizon
        .segments()
        .iter()
        .zip(horizon.boundaries_m())
        .filter(|(segment, &offset)| {
            offset + shift >= start_m && offset + segment.length_m + shift <= end_m
        })
        .map(|(segment, _)| 1.0 / segment.curvature_per_m.abs())
        .collect();
    // The first and last segment straddle the entry and exit (the curvature is measured over
    // a few metres around each segment): the interior is what the radius is.
    if radii.len() >= 3 {
        radii.remove(radii.len() - 1);
        radii.remove(0);
    }
    radii.sort_by(f64::total_cmp);
    radii.get(radii.len() / 2).copied().unwrap_or(f64::INFINITY)
}

/// Radius implied by the horizon's curvature over route offsets [start, end]: the length
/// over the heading change (the integral of the curvature), m.
fn horizon_radius_m(routed: &Routed, start_m: f64, end_m: f64) -> f64 {
    let horizon: &Horizon = &routed.built.horizon;
    let shift = routed.route.start_offset_m;
    let (mut length_m, mut turn_rad) = (0.0, 0.0);
    for (segment, &offset) in horizon.segments().iter().zip(horizon.boundaries_m()) {
        let (from, to) = (
            (offset + shift).max(start_m),
            (offset + segment.length_m + shift).min(end_m),
        );
        if to > from {
            length_m += to - from;
            turn_rad += segment.curvature_per_m * (to - from);
        }
    }
    length_m / turn_rad.abs()
}

#[test]
fn andorra_routes_have_the_places_altitudes_curves_and_roundabouts() {
    let routes = routes();
    let mut report = Vec::new();
    let mut failures = Vec::new();
    let mut roundabouts_checked = 0;
    let mut hairpins_checked = 0;
    let mut hairpins_within = 0;
    for (name, routed) in &routes {
        let horizon = &routed.built.horizon;
        // Finite everywhere (Horizon::new rejects NaN; the GeoJSON side data too).
        assert!(
            routed.built.elevations_m.iter().all(|z| z.is_finite()),
            "{name}"
        );
        assert!(
            routed
                .built
                .positions_deg
                .iter()
                .all(|(a, b)| a.is_finite() && b.is_finite()),
            "{name}"
        );
        // Length: the route between origin and destination.
        let expected_m = routed.route.end_offset_m - routed.route.start_offset_m;
        assert!(
            (horizon.length_m() - expected_m).abs() < 1e-6 * expected_m,
            "{name}: {}",
            horizon.length_m()
        );
        report.push(format!(
            "{name}: {:.0} m, climb {:.0}, descent {:.0}",
            horizon.length_m(),
            routed.built.climb_m,
            routed.built.descent_m
        ));
        // Roundabouts: each traversal a run of roundabout edges; radius against a circle fit.
        let roundabouts = runs(
            &routed.route,
            |i| {
                routed.route.points[i]
                    .way
                    .as_ref()
                    .is_some_and(|w| w.roundabout)
            },
            5,
        );
        for (nodes, start_m, end_m) in &roundabouts {
            let fitted = fitted_radius_m(nodes);
            let from_horizon = median_radius_m(routed, *start_m, *end_m);
            report.push(format!("  roundabout at {start_m:.0} m: fitted {fitted:.1} m, horizon {from_horizon:.1} m ({} nodes)", nodes.len()));
            if fitted < 60.0 && end_m - start_m > 20.0 {
                roundabouts_checked += 1;
                if (from_horizon - fitted).abs() > 0.2 * fitted {
                    failures.push(format!("{name}: roundabout at {start_m:.0} m: horizon radius {from_horizon:.1} vs fitted {fitted:.1}"));
                }
            }
        }
        // Roundabout entries (the planner's critical points at them are tested in the CLI).
        let entries: Vec<f64> = horizon
            .segments()
            .iter()
            .zip(horizon.boundaries_m())
            .enumerate()
            .filter(|(index, (segment, _))| {
                segment.road_form == RoadForm::Roundabout
                    && (*index == 0
                        || horizon.segments()[index - 1].road_form != RoadForm::Roundabout)
            })
            .map(|(_, (_, &offset))| offset)
            .collect();
        report.push(format!("  {} roundabout entries", entries.len()));
    }
    // Altitudes of known places on the CG-2.
    let cg2 = &routes[0].1;
    let (_, start_z) = elevation_near(&cg2.built, ANDORRA_LA_VELLA);
    let (_, pass_z) = elevation_near(&cg2.built, PORT_D_ENVALIRA);
    let highest = cg2
        .built
        .elevations_m
        .iter()
        .copied()
        .fold(f64::NEG_INFINITY, f64::max);
    report.push(format!("CG-2: Andorra la Vella {start_z:.0} m, Port d'Envalira {pass_z:.0} m, highest {highest:.0} m"));
    for (place, got, expected) in [
        ("Andorra la Vella", start_z, 1023.0),
        ("Port d'Envalira", highest, 2408.0),
    ] {
        if (got - expected).abs() > 15.0 {
            failures.push(format!("{place}: {got:.0} m, expected {expected} +- 15"));
        }
    }
    // Hairpins on the CG-2: stretches off roundabouts where the road turns back on itself
    // (the heading changes by 150 degrees or more within 150 m), against circles fitted to
    // the OSM nodes of the turn.
    let hairpins = hairpins(&cg2.route, 150.0, 150.0);
    report.push(format!(
        "CG-2: {} turns of 150 degrees or more",
        hairpins.len()
    ));
    for (nodes, start_m, end_m) in &hairpins {
        let fitted = fitted_radius_m(nodes);
        let from_horizon = horizon_radius_m(cg2, *start_m, *end_m);
        report.push(format!("  hairpin at {start_m:.0}-{end_m:.0} m: fitted {fitted:.1} m, horizon {from_horizon:.1} m ({} nodes)", nodes.len()));
        // Tight hairpins drawn with enough nodes for a fit (wider turns are rarely circular).
        if nodes.len() >= 6 && fitted < 35.0 {
            hairpins_checked += 1;
            if (from_horizon - fitted).abs() <= 0.2 * fitted {
                hairpins_within += 1;
            } else {
                report.push(format!(
                    "    outside 20 %: {:.0} %",
                    100.0 * (from_horizon - fitted).abs() / fitted
                ));
            }
        }
    }
    report.push(format!(
        "{hairpins_within} of {hairpins_checked} tight hairpins within 20 %"
    ));
    eprintln!("{}", report.join("\n"));
    assert!(
        roundabouts_checked >= 3,
        "only {roundabouts_checked} roundabouts checked"
    );
    // Hairpins are drawn with few nodes and are not all circles: at least two, and three in
    // four, within 20 % (the figures are printed above with --nocapture).
    assert!(
        hairpins_within >= 2 && 4 * hairpins_within >= 3 * hairpins_checked,
        "{hairpins_within} of {hairpins_checked} hairpins within 20 %"
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Turns of the route off roundabouts where the heading (in a local plane, independent of
/// the library's geodesics) changes by at least `min_turn_deg` within `max_length_m`: the
/// nodes of each turn and its route offsets. Turns do not overlap.
fn hairpins(route: &Route, min_turn_deg: f64, max_length_m: f64) -> Vec<Stretch> {
    let mut headings = Vec::new();
    let mut offset_m = 0.0;
    let mut previous: Option<f64> = None;
    for (index, pair) in route.points.windows(2).enumerate() {
        let (a, b) = (&pair[0], &pair[1]);
        let east = (b.lon_deg - a.lon_deg) * a.lat_deg.to_radians().cos();
        let north = b.lat_deg - a.lat_deg;
        if a.segment_length_m > 0.0 && !a.way.as_ref().is_some_and(|way| way.roundabout) {
            let raw = east.atan2(north).to_degrees();
            let unwrapped = match previous {
                Some(last) => last + (raw - last + 540.0).rem_euclid(360.0) - 180.0,
                None => raw,
            };
            previous = Some(unwrapped);
            headings.push((index, offset_m, offset_m + a.segment_length_m, unwrapped));
        } else {
            previous = None;
        }
        offset_m += a.segment_length_m;
    }
    let mut found = Vec::new();
    let mut first = 0;
    while first < headings.len() {
        let start_heading = headings[first].3;
        let turn = (first + 1..headings.len())
            .take_while(|&j| {
                headings[j].2 - headings[first].1 <= max_length_m
                    && headings[j].0 == headings[j - 1].0 + 1
            })
            .find(|&j| (headings[j].3 - start_heading).abs() >= min_turn_deg);
        match turn {
            Some(last) => {
                // The tightest stretch ending there that still turns that much.
                while first + 1 < last
                    && (headings[last].3 - headings[first + 1].3).abs() >= min_turn_deg
                {
                    first += 1;
                }
                let (start_index, start_m) = (headings[first].0, headings[first].1);
                let (end_index, _, end_m, _) = headings[last];
                let nodes = (start_index..=end_index + 1)
                    .map(|i| (route.points[i].lat_deg, route.points[i].lon_deg))
                    .collect();
                found.push((nodes, start_m, end_m));
                first = last + 1;
            }
            None => first += 1,
        }
    }
    found
}

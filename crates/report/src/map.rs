//! The map of a route, drawn from its geometry as inline SVG (no tiles, nothing from the
//! network): the road in a local equirectangular projection ([`LocalProjection`], north
//! up, one scale for both axes), its start and end, the critical points and every
//! vehicle's release points (each with a tooltip), a scale bar and a north arrow.

use std::fmt::Write;

use crate::escape::escape_html;
use crate::input::RouteRun;
use crate::projection::{LocalProjection, PlanePoint};
use crate::scale::scale_bar;

/// Width of the map, px.
pub const MAP_WIDTH_PX: f64 = 760.0;
/// Smallest and largest height of the map, px (the route's shape sets it in between).
const MAP_HEIGHT_RANGE_PX: (f64, f64) = (300.0, 620.0);
/// Room around the road, px.
const MARGIN_PX: f64 = 36.0;
/// A vertex closer than this to the last one drawn is skipped, px.
const MIN_STEP_PX: f64 = 0.75;
/// Colours of the release points, by vehicle (in the order the vehicles are given).
pub const VEHICLE_COLOURS: [&str; 4] = ["#149640", "#7b3fb5", "#008c9e", "#b5651d"];
/// Colour of the critical points.
const CRITICAL_COLOUR: &str = "#c82828";
/// Height of a line of the legend under the map, px.
const LEGEND_LINE_PX: f64 = 16.0;

/// Where plane points go on the map.
struct Viewport {
    projection: LocalProjection,
    west_m: f64,
    north_m: f64,
    px_per_m: f64,
    left_px: f64,
    top_px: f64,
    height_px: f64,
}

impl Viewport {
    /// The viewport that fits every position of the route into the map.
    fn fit(positions_deg: &[(f64, f64)]) -> Option<Self> {
        let projection = LocalProjection::centred_on(positions_deg)?;
        let points: Vec<PlanePoint> = positions_deg
            .iter()
            .map(|&(lat, lon)| projection.project(lat, lon))
            .collect();
        let fold = |pick: fn(&PlanePoint) -> f64, better: fn(f64, f64) -> f64| {
            points.iter().map(pick).fold(pick(&points[0]), better)
        };
        let (west_m, east_m) = (fold(|p| p.east_m, f64::min), fold(|p| p.east_m, f64::max));
        let (south_m, north_m) = (fold(|p| p.north_m, f64::min), fold(|p| p.north_m, f64::max));
        let (span_east_m, span_north_m) =
            ((east_m - west_m).max(1.0), (north_m - south_m).max(1.0));
        let inner_width_px = MAP_WIDTH_PX - 2.0 * MARGIN_PX;
        let height_px = (span_north_m * inner_width_px / span_east_m + 2.0 * MARGIN_PX)
            .clamp(MAP_HEIGHT_RANGE_PX.0, MAP_HEIGHT_RANGE_PX.1);
        let inner_height_px = height_px - 2.0 * MARGIN_PX;
        let px_per_m = (inner_width_px / span_east_m).min(inner_height_px / span_north_m);
        Some(Viewport {
            projection,
            west_m,
            north_m,
            px_per_m,
            left_px: MARGIN_PX + (inner_width_px - span_east_m * px_per_m) / 2.0,
            top_px: MARGIN_PX + (inner_height_px - span_north_m * px_per_m) / 2.0,
            height_px,
        })
    }

    /// The pixel of a position, (x right, y down).
    fn pixel(&self, (lat_deg, lon_deg): (f64, f64)) -> (f64, f64) {
        let point = self.projection.project(lat_deg, lon_deg);
        (
            self.left_px + (point.east_m - self.west_m) * self.px_per_m,
            self.top_px + (self.north_m - point.north_m) * self.px_per_m,
        )
    }
}

/// The road as an SVG `points` list, vertices closer than [`MIN_STEP_PX`] skipped.
fn road_points(viewport: &Viewport, positions_deg: &[(f64, f64)]) -> String {
    let mut out = String::new();
    let mut last: Option<(f64, f64)> = None;
    for (index, &position) in positions_deg.iter().enumerate() {
        let (x, y) = viewport.pixel(position);
        let far = match last {
            Some((lx, ly)) => (x - lx).hypot(y - ly) >= MIN_STEP_PX,
            None => true,
        };
        if far || index + 1 == positions_deg.len() {
            let _ = write!(out, "{x:.1},{y:.1} ");
            last = Some((x, y));
        }
    }
    out.trim_end().to_owned()
}

/// The map of `route` as an `<svg>` element.
pub fn route_map(route: &RouteRun) -> String {
    let positions = &route.route.positions_deg;
    let Some(viewport) = Viewport::fit(positions) else {
        return String::new();
    };
    let (width, height) = (MAP_WIDTH_PX, viewport.height_px + legend_height_px(route));
    let mut svg = String::new();
    let _ = write!(
        svg,
        r##"<svg class="route-map" xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" role="img" aria-label="map of {name}"><title>Map of {name}</title><rect width="{width:.0}" height="{map_height:.0}" fill="#f5f2ea"/>"##,
        name = escape_html(&route.name),
        map_height = viewport.height_px,
    );
    let _ = write!(
        svg,
        r##"<polyline points="{}" fill="none" stroke="#ffffff" stroke-width="6" stroke-linejoin="round" stroke-linecap="round"/><polyline class="road" points="{0}" fill="none" stroke="#3c3c3c" stroke-width="2.5" stroke-linejoin="round" stroke-linecap="round"/>"##,
        road_points(&viewport, positions)
    );
    for (label, position) in [
        ("start", positions[0]),
        ("end", positions[positions.len() - 1]),
    ] {
        let (x, y) = viewport.pixel(position);
        let _ = write!(
            svg,
            r##"<circle class="{label}" cx="{x:.1}" cy="{y:.1}" r="6" fill="#ffffff" stroke="#000000" stroke-width="2"><title>{label}</title></circle><text x="{:.1}" y="{:.1}" font-size="12" font-family="sans-serif">{label}</text>"##,
            x + 9.0,
            y - 8.0
        );
    }
    for point in route.critical_points() {
        let (x, y) = viewport.pixel(route.position_at(point.offset_m));
        let _ = write!(
            svg,
            r##"<circle class="critical-point" cx="{x:.1}" cy="{y:.1}" r="3.5" fill="{CRITICAL_COLOUR}"><title>critical point: {} at {:.2} km, {:.0} km/h ({})</title></circle>"##,
            point.kind.name(),
            point.offset_m / 1000.0,
            point.speed_kmh(),
            escape_html(&point.reason)
        );
    }
    for (index, run) in route.runs.iter().enumerate() {
        let Ok(plan) = &run.plan else { continue };
        for release in &plan.release_points {
            let (x, y) = viewport.pixel(route.position_at(release.offset_m));
            let title = format!(
                "{}: release at {:.2} km for the {} at {:.2} km",
                escape_html(&run.vehicle_name),
                release.offset_m / 1000.0,
                release
                    .critical_kind
                    .map_or("envelope drop", |kind| kind.name()),
                release.critical_offset_m / 1000.0,
            );
            svg.push_str(&release_mark(x, y, index, "release-point", &title));
        }
    }
    svg.push_str(&decorations(&viewport, route));
    svg.push_str("</svg>");
    svg
}

/// The scale bar, the north arrow and the legend (under the map).
fn decorations(viewport: &Viewport, route: &RouteRun) -> String {
    let mut svg = String::new();
    let bar = scale_bar((MAP_WIDTH_PX - 2.0 * MARGIN_PX) / 4.0 / viewport.px_per_m);
    let bar_px = bar.length_m * viewport.px_per_m;
    let (x0, y0) = (MARGIN_PX / 2.0, viewport.height_px - MARGIN_PX / 2.0);
    let _ = write!(
        svg,
        r##"<g class="scale-bar"><path d="M{x0:.1},{:.1}V{y0:.1}H{:.1}V{:.1}" fill="none" stroke="#000000" stroke-width="2"/><text x="{:.1}" y="{:.1}" font-size="12" font-family="sans-serif" text-anchor="middle">{}</text></g>"##,
        y0 - 6.0,
        x0 + bar_px,
        y0 - 6.0,
        x0 + bar_px / 2.0,
        y0 - 8.0,
        bar.label
    );
    let (nx, ny) = (MAP_WIDTH_PX - MARGIN_PX / 2.0 - 6.0, MARGIN_PX / 2.0 + 4.0);
    let _ = write!(
        svg,
        r##"<g class="north-arrow"><path d="M{nx:.1},{ny:.1}L{:.1},{:.1}L{nx:.1},{:.1}L{:.1},{:.1}Z" fill="#000000"/><text x="{nx:.1}" y="{:.1}" font-size="13" font-weight="bold" font-family="sans-serif" text-anchor="middle">N</text></g>"##,
        nx + 7.0,
        ny + 22.0,
        ny + 16.0,
        nx - 7.0,
        ny + 22.0,
        ny + 36.0
    );
    let mut y = viewport.height_px + LEGEND_LINE_PX - 4.0;
    let x = MARGIN_PX / 2.0 + 6.0;
    svg.push_str(r#"<g class="legend" font-size="12" font-family="sans-serif">"#);
    let _ = write!(
        svg,
        r#"<circle cx="{x:.1}" cy="{:.1}" r="3.5" fill="{CRITICAL_COLOUR}"/><text x="{:.1}" y="{y:.1}">critical point</text>"#,
        y - 4.0,
        x + 12.0
    );
    for (index, run) in route.runs.iter().enumerate() {
        if run.plan.is_err() {
            continue;
        }
        y += LEGEND_LINE_PX;
        let _ = write!(
            svg,
            r#"{}<text x="{:.1}" y="{y:.1}">release point, {}</text>"#,
            release_mark(x, y - 4.0, index, "legend-mark", ""),
            x + 12.0,
            escape_html(&run.vehicle_name)
        );
    }
    svg.push_str("</g>");
    svg
}

/// The release mark of vehicle number `index` centred on (`x`, `y`): a triangle in the
/// vehicle's colour, smaller for each later vehicle so that marks at one place nest, with
/// an SVG class and a tooltip (HTML already escaped).
fn release_mark(x: f64, y: f64, index: usize, class: &str, title_html: &str) -> String {
    let size = (6.5 - 2.0 * index as f64).max(2.5);
    let colour = VEHICLE_COLOURS[index % VEHICLE_COLOURS.len()];
    format!(
        r#"<path class="{class}" d="M{x:.1},{:.1}L{:.1},{:.1}L{:.1},{:.1}Z" fill="{colour}"><title>{title_html}</title></path>"#,
        y - size,
        x + 0.9 * size,
        y + 0.7 * size,
        x - 0.9 * size,
        y + 0.7 * size,
    )
}

/// The height of the legend under the map for `route`, px.
fn legend_height_px(route: &RouteRun) -> f64 {
    let planned = route.runs.iter().filter(|run| run.plan.is_ok()).count();
    LEGEND_LINE_PX * (1 + planned) as f64 + 8.0
}

#[cfg(test)]
mod tests {
    use super::Viewport;

    #[test]
    fn the_map_keeps_one_scale_and_north_up() {
        // 0.1 degree east-west and 0.02 degree north-south at 42.5 N.
        let positions = [(42.50, 1.50), (42.52, 1.55), (42.51, 1.60)];
        let viewport = Viewport::fit(&positions).expect("positions");
        let (x0, y0) = viewport.pixel(positions[0]);
        let (x1, y1) = viewport.pixel(positions[1]);
        let (x2, _) = viewport.pixel(positions[2]);
        assert!(x0 < x1 && x1 < x2, "east is right");
        assert!(y1 < y0, "north is up");
        // Width 8.2 km, height 2.2 km: the width sets the scale.
        let width_m = 0.10_f64.to_radians() * 6_371_008.8 * 42.51_f64.to_radians().cos();
        assert!(((x2 - x0) / viewport.px_per_m - width_m).abs() < 1.0);
        assert!((x2 - x0 - (super::MAP_WIDTH_PX - 2.0 * super::MARGIN_PX)).abs() < 1e-6);
        let north_m = 0.02_f64.to_radians() * 6_371_008.8;
        assert!(((y0 - y1) / viewport.px_per_m - north_m).abs() < 1.0);
    }
}

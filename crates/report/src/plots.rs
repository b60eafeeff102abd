//! The plots against distance, as SVG text (plotters' SVG backend writing to a string):
//! the route's altitude, the speeds of one vehicle (speed limit, the planner's profile, the
//! baseline and RTDAS runs, critical points) and the cumulative fuel of both runs. Every
//! axis says its quantity and unit.

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::{
    Cartesian2d, ChartBuilder, ChartContext, DrawingAreaErrorKind, IntoDrawingArea, LineSeries,
    PathElement, SVGBackend, SeriesLabelPosition, TriangleMarker, BLACK, WHITE,
};
use plotters::style::{Color, RGBColor};
use rtdas_horizon::units::mps_to_kmh;

use crate::decimate::decimate;
use crate::error::ReportError;
use crate::input::{RouteRun, VehicleRun};
use crate::scale::{extent, padded_range};
use crate::series::{altitude_m, profile_kmh, speed_limit_kmh, trace_fuel_g, trace_speed_kmh};

/// Width of every plot, px.
pub const PLOT_WIDTH_PX: u32 = 960;
/// Bins a line is thinned to (see [`decimate`]): about one per pixel of the plot.
const LINE_BINS: usize = 800;

/// The label of the distance axis.
pub const DISTANCE_LABEL: &str = "distance along the route (km)";
/// The label of the altitude axis.
pub const ALTITUDE_LABEL: &str = "altitude (m)";
/// The label of the speed axis.
pub const SPEED_LABEL: &str = "speed (km/h)";
/// The label of the cumulative fuel axis.
pub const FUEL_LABEL: &str = "fuel burnt since the start (g)";

/// Grey of the legal speed limit.
const LIMIT_COLOUR: RGBColor = RGBColor(150, 150, 150);
/// Black of the planner's profile.
const PROFILE_COLOUR: RGBColor = RGBColor(30, 30, 30);
/// Blue of the run without advice.
pub const BASELINE_COLOUR: RGBColor = RGBColor(50, 100, 200);
/// Orange of the run with advice.
pub const RTDAS_COLOUR: RGBColor = RGBColor(230, 120, 0);
/// Red of critical points.
pub const CRITICAL_COLOUR: RGBColor = RGBColor(200, 40, 40);
/// Brown of the terrain.
const TERRAIN_COLOUR: RGBColor = RGBColor(120, 80, 40);

type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;
type DrawError = DrawingAreaErrorKind<std::io::Error>;

/// One plot's frame: its caption, size, axis ranges and where the legend goes.
struct Frame<'a> {
    caption: &'a str,
    height_px: u32,
    x_range: (f64, f64),
    y_range: (f64, f64),
    y_label: &'a str,
    legend: Option<SeriesLabelPosition>,
}

/// Draws a plot with `draw` into an SVG string.
fn plot(
    frame: Frame<'_>,
    draw: impl FnOnce(&mut Chart<'_, '_>) -> Result<(), DrawError>,
) -> Result<String, ReportError> {
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (PLOT_WIDTH_PX, frame.height_px)).into_drawing_area();
        let drawn = (|| -> Result<(), DrawError> {
            root.fill(&WHITE)?;
            let mut chart = ChartBuilder::on(&root)
                .caption(frame.caption, ("sans-serif", 17))
                .margin(10)
                .x_label_area_size(42)
                .y_label_area_size(64)
                .build_cartesian_2d(
                    frame.x_range.0..frame.x_range.1,
                    frame.y_range.0..frame.y_range.1,
                )?;
            chart
                .configure_mesh()
                .x_desc(DISTANCE_LABEL)
                .y_desc(frame.y_label)
                .axis_desc_style(("sans-serif", 15))
                .label_style(("sans-serif", 13))
                .light_line_style(WHITE.mix(0.0))
                .draw()?;
            draw(&mut chart)?;
            if let Some(position) = frame.legend {
                chart
                    .configure_series_labels()
                    .position(position)
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()?;
            }
            root.present()
        })();
        drawn.map_err(|error| ReportError::Plot {
            plot: frame.caption.to_owned(),
            message: error.to_string(),
        })?;
    }
    Ok(svg)
}

/// Draws `lines` (thinned) in one colour, the first labelled `label` in the legend.
fn lines(
    chart: &mut Chart<'_, '_>,
    lines: Vec<Vec<(f64, f64)>>,
    colour: RGBColor,
    width: u32,
    label: &str,
) -> Result<(), DrawError> {
    for (index, line) in lines.into_iter().enumerate() {
        let series = chart.draw_series(LineSeries::new(
            decimate(&line, LINE_BINS),
            colour.stroke_width(width),
        ))?;
        if index == 0 {
            series.label(label).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(width))
            });
        }
    }
    Ok(())
}

/// The lines of the baseline and the RTDAS run.
fn both_runs(
    chart: &mut Chart<'_, '_>,
    baseline: Vec<(f64, f64)>,
    rtdas: Vec<(f64, f64)>,
    width: u32,
) -> Result<(), DrawError> {
    lines(
        chart,
        vec![baseline],
        BASELINE_COLOUR,
        width,
        "baseline run (no advice)",
    )?;
    lines(
        chart,
        vec![rtdas],
        RTDAS_COLOUR,
        width,
        "RTDAS run (advice followed)",
    )
}

/// The distance axis of a route, km.
fn distance_range(route: &RouteRun) -> (f64, f64) {
    (0.0, (route.route.horizon.length_m() / 1000.0).max(1e-3))
}

/// The route's altitude against distance.
pub fn altitude_plot(route: &RouteRun) -> Result<String, ReportError> {
    let altitude = altitude_m(&route.route);
    let (low, high) = extent(altitude.iter().map(|point| point.1)).unwrap_or((0.0, 100.0));
    let caption = format!("{}: altitude (SRTM)", route.name);
    let frame = Frame {
        caption: &caption,
        height_px: 260,
        x_range: distance_range(route),
        y_range: padded_range(low, high, 0.08, 50.0),
        y_label: ALTITUDE_LABEL,
        legend: None,
    };
    plot(frame, |chart| {
        lines(chart, vec![altitude], TERRAIN_COLOUR, 2, "altitude")
    })
}

/// One vehicle's speeds against distance: speed limit, the planner's profile, the baseline
/// and RTDAS runs where there are runs, and the critical points.
pub fn speed_plot(route: &RouteRun, run: &VehicleRun) -> Result<String, ReportError> {
    let limits = speed_limit_kmh(&route.route.horizon);
    let profile = run.plan.as_ref().map(profile_kmh).unwrap_or_default();
    let traces = run
        .comparison
        .as_ref()
        .map(|comparison| {
            (
                trace_speed_kmh(&comparison.baseline_trace),
                trace_speed_kmh(&comparison.rtdas_trace),
            )
        })
        .ok();
    let mut speeds: Vec<f64> = limits
        .iter()
        .flatten()
        .chain(&profile)
        .map(|point| point.1)
        .collect();
    if let Some((baseline, rtdas)) = &traces {
        speeds.extend(baseline.iter().chain(rtdas).map(|point| point.1));
    }
    let top_kmh = extent(speeds).map_or(100.0, |(_, high)| high.max(30.0) * 1.12);
    let caption = format!("{}: {}, speeds", route.name, run.vehicle_name);
    let frame = Frame {
        caption: &caption,
        height_px: 380,
        x_range: distance_range(route),
        y_range: (0.0, top_kmh),
        y_label: SPEED_LABEL,
        legend: Some(SeriesLabelPosition::LowerLeft),
    };
    plot(frame, |chart| {
        lines(chart, limits, LIMIT_COLOUR, 2, "speed limit")?;
        if let Some((baseline, rtdas)) = traces {
            both_runs(chart, baseline, rtdas, 1)?;
        }
        if let Ok(plan) = &run.plan {
            lines(chart, vec![profile], PROFILE_COLOUR, 1, "planner's profile")?;
            chart
                .draw_series(plan.critical_points.iter().map(|point| {
                    TriangleMarker::new(
                        (point.offset_m / 1000.0, mps_to_kmh(point.speed_mps)),
                        5,
                        CRITICAL_COLOUR.filled(),
                    )
                }))?
                .label("critical point")
                .legend(|(x, y)| TriangleMarker::new((x + 10, y), 5, CRITICAL_COLOUR.filled()));
        }
        Ok(())
    })
}

/// The fuel both runs burnt since the start against distance (`None` without runs).
pub fn fuel_plot(route: &RouteRun, run: &VehicleRun) -> Option<Result<String, ReportError>> {
    let comparison = run.comparison.as_ref().ok()?;
    let heating_value = run.fuel_lower_heating_value_j_per_kg;
    let baseline = trace_fuel_g(&comparison.baseline_trace, heating_value);
    let rtdas = trace_fuel_g(&comparison.rtdas_trace, heating_value);
    let top_g = extent(baseline.iter().chain(&rtdas).map(|point| point.1))
        .map_or(1.0, |(_, high)| high.max(1.0) * 1.08);
    let caption = format!("{}: {}, cumulative fuel", route.name, run.vehicle_name);
    let frame = Frame {
        caption: &caption,
        height_px: 300,
        x_range: distance_range(route),
        y_range: (0.0, top_g),
        y_label: FUEL_LABEL,
        legend: Some(SeriesLabelPosition::UpperLeft),
    };
    Some(plot(frame, |chart| both_runs(chart, baseline, rtdas, 2)))
}

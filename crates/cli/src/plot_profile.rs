//! The `plan --plot` figure: speed limit, envelope, profile, critical and release points
//! against distance.

use std::path::Path;

use anyhow::{anyhow, Result};
use plotters::prelude::{
    ChartBuilder, Circle, Cross, IntoDrawingArea, LineSeries, PathElement, SVGBackend,
    SeriesLabelPosition, TriangleMarker, BLACK, WHITE,
};
use plotters::style::{Color, RGBColor};
use rtdas_horizon::units::mps_to_kmh;
use rtdas_horizon::Horizon;
use rtdas_planner::{Plan, ProfileMode};
use rtdas_report::series::segment_steps;

/// Grey of the legal speed limit.
const LIMIT_COLOUR: RGBColor = RGBColor(150, 150, 150);
/// Blue of the envelope (what the driver would drive).
const CRUISE_COLOUR: RGBColor = RGBColor(60, 110, 200);
/// Red of critical points.
const CRITICAL_COLOUR: RGBColor = RGBColor(200, 40, 40);
/// Green of release points.
const RELEASE_COLOUR: RGBColor = RGBColor(20, 150, 60);

/// Colour of a profile stretch by mode.
fn mode_colour(mode: ProfileMode) -> RGBColor {
    match mode {
        ProfileMode::Cruise => RGBColor(30, 30, 30),
        ProfileMode::Coast => RGBColor(230, 140, 0),
        ProfileMode::Regen => RGBColor(0, 160, 170),
        ProfileMode::Brake => RGBColor(200, 0, 120),
    }
}

/// Draws the plan figure to an SVG file.
pub fn draw(path: &Path, horizon: &Horizon, plan: &Plan, vehicle: &str) -> Result<()> {
    crate::load::ensure_parent_dir(path)?;
    let root = SVGBackend::new(path, (1200, 600)).into_drawing_area();
    root.fill(&WHITE).map_err(|error| anyhow!("{error}"))?;
    let length_km = horizon.length_m() / 1000.0;
    let top_kmh = plan
        .cruise_speed_mps
        .iter()
        .copied()
        .fold(30.0_f64, |top, v| top.max(mps_to_kmh(v)))
        * 1.15;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!(
                "rtdas plan: {vehicle} ({}, style {})",
                plan.model.name(),
                plan.style
            ),
            ("sans-serif", 22),
        )
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..length_km.max(1e-3), 0.0..top_kmh)
        .map_err(|error| anyhow!("{error}"))?;
    chart
        .configure_mesh()
        .x_desc("distance along the horizon (km)")
        .y_desc("speed (km/h)")
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|error| anyhow!("{error}"))?;
    let limits = segment_steps(horizon, |index| {
        horizon.segments()[index].speed_limit_mps.map(mps_to_kmh)
    });
    for (run_index, run) in limits.into_iter().enumerate() {
        let series = chart
            .draw_series(LineSeries::new(run, LIMIT_COLOUR.stroke_width(2)))
            .map_err(|error| anyhow!("{error}"))?;
        if run_index == 0 {
            series.label("speed limit").legend(|(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], LIMIT_COLOUR.stroke_width(2))
            });
        }
    }
    let cruise = segment_steps(horizon, |index| {
        Some(mps_to_kmh(plan.cruise_speed_mps[index]))
    });
    for (run_index, run) in cruise.into_iter().enumerate() {
        let series = chart
            .draw_series(LineSeries::new(run, CRUISE_COLOUR.mix(0.7).stroke_width(1)))
            .map_err(|error| anyhow!("{error}"))?;
        if run_index == 0 {
            series
                .label("driver's speed without advice")
                .legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], CRUISE_COLOUR.stroke_width(1))
                });
        }
    }
    for mode in [
        ProfileMode::Cruise,
        ProfileMode::Coast,
        ProfileMode::Regen,
        ProfileMode::Brake,
    ] {
        let colour = mode_colour(mode);
        let mut labelled = false;
        for pair in plan.profile.windows(2) {
            if pair[0].mode != mode || pair[1].offset_m <= pair[0].offset_m {
                continue;
            }
            let line = vec![
                (pair[0].offset_m / 1000.0, mps_to_kmh(pair[0].speed_mps)),
                (pair[1].offset_m / 1000.0, mps_to_kmh(pair[1].speed_mps)),
            ];
            let series = chart
                .draw_series(LineSeries::new(line, colour.stroke_width(3)))
                .map_err(|error| anyhow!("{error}"))?;
            if !labelled {
                series
                    .label(format!("profile: {}", mode.name()))
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(3))
                    });
                labelled = true;
            }
        }
    }
    chart
        .draw_series(plan.critical_points.iter().map(|point| {
            TriangleMarker::new(
                (point.offset_m / 1000.0, mps_to_kmh(point.speed_mps)),
                6,
                CRITICAL_COLOUR.filled(),
            )
        }))
        .map_err(|error| anyhow!("{error}"))?
        .label("critical point")
        .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, CRITICAL_COLOUR.filled()));
    chart
        .draw_series(plan.release_points.iter().map(|point| {
            Circle::new(
                (point.offset_m / 1000.0, mps_to_kmh(point.speed_mps)),
                6,
                RELEASE_COLOUR.filled(),
            )
        }))
        .map_err(|error| anyhow!("{error}"))?
        .label("release gas pedal")
        .legend(|(x, y)| Circle::new((x + 10, y), 6, RELEASE_COLOUR.filled()));
    chart
        .draw_series(plan.release_points.iter().map(|point| {
            Cross::new(
                (point.advice_offset_m / 1000.0, mps_to_kmh(point.speed_mps)),
                5,
                RELEASE_COLOUR.stroke_width(2),
            )
        }))
        .map_err(|error| anyhow!("{error}"))?
        .label("advice (reaction time earlier)")
        .legend(|(x, y)| Cross::new((x + 10, y), 5, RELEASE_COLOUR.stroke_width(2)));
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|error| anyhow!("{error}"))?;
    root.present().map_err(|error| anyhow!("{error}"))?;
    Ok(())
}

//! What `rtdas simulate` writes besides its report: the step-by-step CSV trace of each run
//! (`--trace`) and the figure (`--plot`): the speed of each run and the plan's profile
//! against distance, the cumulative fuel and, for a hybrid, the state of charge.

use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::Path;

use anyhow::{anyhow, Context, Result};
use plotters::prelude::{
    ChartBuilder, IntoDrawingArea, LineSeries, PathElement, SVGBackend, SeriesLabelPosition, BLACK,
    WHITE,
};
use plotters::style::{Color, RGBColor};
use rtdas_horizon::units::mps_to_kmh;
use rtdas_planner::profile::ProfilePoint;
use rtdas_simulator::{Trace, TraceSample};
use rtdas_vehicle::Vehicle;

/// Colour of the baseline run.
const BASELINE_COLOUR: RGBColor = RGBColor(200, 60, 40);
/// Colour of the RTDAS run.
const RTDAS_COLOUR: RGBColor = RGBColor(20, 130, 60);
/// Colour of the plan's profile.
const PROFILE_COLOUR: RGBColor = RGBColor(60, 110, 200);
/// Samples drawn per run at most (the trace is thinned by distance; the CSV has them all).
const PLOT_SAMPLES: usize = 4000;

/// Writes `runs` (name, trace) as CSV to `path`: one row per step, the hybrid's columns
/// when `hybrid`.
pub fn write_trace_csv(path: &Path, runs: &[(&str, Trace)], hybrid: bool) -> Result<()> {
    crate::load::ensure_parent_dir(path)?;
    let file = File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut out = BufWriter::new(file);
    write_trace(&mut out, runs, hybrid).with_context(|| format!("cannot write {}", path.display()))
}

fn write_trace(out: &mut impl Write, runs: &[(&str, Trace)], hybrid: bool) -> std::io::Result<()> {
    write!(
        out,
        "run,time_s,position_m,speed_mps,acceleration_mps2,accelerator,brake,gear,fuel_j,friction_brake_energy_j"
    )?;
    if hybrid {
        write!(
            out,
            ",state_of_charge,battery_power_w,regen_force_n,machine_torque_nm,engine_on"
        )?;
    }
    writeln!(out)?;
    for (run, trace) in runs {
        for sample in &trace.samples {
            write!(
                out,
                "{run},{:.3},{:.4},{:.5},{:.5},{:.5},{:.5},{},{:.3},{:.3}",
                sample.time_s,
                sample.position_m,
                sample.speed_mps,
                sample.acceleration_mps2,
                sample.accelerator,
                sample.brake,
                sample.gear + 1,
                sample.fuel_j,
                sample.friction_brake_energy_j
            )?;
            if hybrid {
                write!(
                    out,
                    ",{:.7},{:.2},{:.2},{:.3},{}",
                    sample.state_of_charge.unwrap_or(f64::NAN),
                    sample.battery_power_w,
                    sample.regen_force_n,
                    sample.machine_torque_nm,
                    u8::from(sample.engine_on)
                )?;
            }
            writeln!(out)?;
        }
    }
    out.flush()
}

/// Every sample at least 1/[`PLOT_SAMPLES`] of the trace's length after the last kept.
fn thinned(trace: &Trace) -> Vec<TraceSample> {
    let length_m = trace.samples.last().map_or(0.0, |last| last.position_m);
    let spacing_m = length_m / PLOT_SAMPLES as f64;
    let mut kept: Vec<TraceSample> = Vec::with_capacity(PLOT_SAMPLES + 2);
    for sample in &trace.samples {
        if kept.last().map_or(true, |last| {
            sample.position_m - last.position_m >= spacing_m
        }) {
            kept.push(*sample);
        }
    }
    if let (Some(last), Some(kept_last)) = (trace.samples.last(), kept.last()) {
        if last != kept_last {
            kept.push(*last);
        }
    }
    kept
}

fn colour_of(run: &str) -> RGBColor {
    if run == "rtdas" {
        RTDAS_COLOUR
    } else {
        BASELINE_COLOUR
    }
}

/// A labelled line of (km, value) points.
struct Line<'a> {
    label: &'a str,
    colour: RGBColor,
    points: Vec<(f64, f64)>,
}

/// One panel: `value` of each run's samples against distance (km), with an `extra` line
/// drawn first.
fn panel<DB: plotters::prelude::DrawingBackend>(
    area: &plotters::drawing::DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    y_desc: &str,
    length_km: f64,
    runs: &[(&str, Vec<TraceSample>)],
    value: impl Fn(&TraceSample) -> f64,
    extra: Option<Line<'_>>,
) -> Result<()> {
    let mut top = extra.as_ref().map_or(0.0_f64, |line| {
        line.points.iter().map(|p| p.1).fold(0.0, f64::max)
    });
    let mut bottom = f64::INFINITY;
    for (_, samples) in runs {
        for sample in samples {
            top = top.max(value(sample));
            bottom = bottom.min(value(sample));
        }
    }
    let bottom = if bottom.is_finite() {
        bottom.min(0.0)
    } else {
        0.0
    };
    let top = if top > bottom {
        top * 1.05
    } else {
        bottom + 1.0
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 18))
        .margin(10)
        .x_label_area_size(35)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..length_km.max(1e-3), bottom..top)
        .map_err(|error| anyhow!("{error}"))?;
    chart
        .configure_mesh()
        .x_desc("distance (km)")
        .y_desc(y_desc)
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|error| anyhow!("{error}"))?;
    if let Some(Line {
        label,
        colour,
        points,
    }) = extra
    {
        chart
            .draw_series(LineSeries::new(points, colour.stroke_width(2)))
            .map_err(|error| anyhow!("{error}"))?
            .label(label)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    for (run, samples) in runs {
        let colour = colour_of(run);
        chart
            .draw_series(LineSeries::new(
                samples
                    .iter()
                    .map(|sample| (sample.position_m / 1000.0, value(sample))),
                colour.stroke_width(1),
            ))
            .map_err(|error| anyhow!("{error}"))?
            .label(*run)
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()
        .map_err(|error| anyhow!("{error}"))?;
    Ok(())
}

/// Draws the figure of `runs` over `length_m` with the deceleration `profile` of the model
/// `model` to an SVG file.
pub fn draw(
    path: &Path,
    length_m: f64,
    profile: &[ProfilePoint],
    model: &str,
    runs: &[(&str, Trace)],
    vehicle: &Vehicle,
) -> Result<()> {
    crate::load::ensure_parent_dir(path)?;
    let hybrid = vehicle.electric_machine().is_some();
    let height = if hybrid { 1000 } else { 750 };
    let root = SVGBackend::new(path, (1200, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|error| anyhow!("{error}"))?;
    let areas = root.split_evenly((if hybrid { 3 } else { 2 }, 1));
    let length_km = length_m / 1000.0;
    let thin: Vec<(&str, Vec<TraceSample>)> = runs
        .iter()
        .map(|(run, trace)| (*run, thinned(trace)))
        .collect();
    let profile: Vec<(f64, f64)> = profile
        .iter()
        .map(|point| (point.offset_m / 1000.0, mps_to_kmh(point.speed_mps)))
        .collect();
    panel(
        &areas[0],
        &format!("rtdas simulate: {} ({model})", vehicle.name),
        "speed (km/h)",
        length_km,
        &thin,
        |sample| mps_to_kmh(sample.speed_mps),
        Some(Line {
            label: "deceleration profile",
            colour: PROFILE_COLOUR,
            points: profile,
        }),
    )?;
    let grams_per_j = 1000.0 / vehicle.engine.fuel.lower_heating_value_j_per_kg;
    panel(
        &areas[1],
        "cumulative fuel",
        "fuel (g)",
        length_km,
        &thin,
        |sample| sample.fuel_j * grams_per_j,
        None,
    )?;
    if hybrid {
        panel(
            &areas[2],
            "battery state of charge",
            "state of charge",
            length_km,
            &thin,
            |sample| sample.state_of_charge.unwrap_or(0.0),
            None,
        )?;
    }
    root.present().map_err(|error| anyhow!("{error}"))?;
    Ok(())
}

//! `rtdas plan`: critical points, profile and release points of a horizon.

use std::io::{self, Write};

use anyhow::{Context, Result};
use rtdas_horizon::units::mps_to_kmh;
use rtdas_horizon::Horizon;
use rtdas_planner::Plan;
use serde::Serialize;

use crate::cli::{PlanArgs, PlanFormat};
use crate::geojson;
use crate::horizon_source;
use crate::plot_profile;
use crate::table::Table;

/// The JSON document `plan --format json` prints.
#[derive(Serialize)]
struct PlanOutput<'a> {
    vehicle: &'a str,
    horizon_length_m: f64,
    #[serde(flatten)]
    plan: &'a Plan,
}

/// Runs `rtdas plan`.
pub fn run(args: &PlanArgs) -> Result<()> {
    let (horizon, routed) = horizon_source::horizon(args.horizon.as_deref(), &args.map)?;
    let (vehicle, planner) = args.planner.vehicle_and_planner(&args.vehicle)?;
    let plan = planner.plan(&horizon);
    if let Some(path) = &args.plot {
        plot_profile::draw(path, &horizon, &plan, &vehicle.name)
            .with_context(|| format!("cannot write plot {}", path.display()))?;
    }
    match (&args.geojson, &routed) {
        (Some(path), Some(routed)) => geojson::write(
            path,
            &routed.label,
            &routed.built,
            &plan.critical_points,
            &plan.release_points,
        )?,
        (Some(_), None) => {
            anyhow::bail!("--geojson needs a route (a horizon file has no geometry)")
        }
        _ => {}
    }
    if let Some(routed) = &routed {
        eprintln!("{}\nMap data {}", routed.label, rtdas_map::OSM_ATTRIBUTION);
    }
    let stdout = io::stdout();
    let mut out = stdout.lock();
    match args.format {
        PlanFormat::Json => {
            let document = PlanOutput {
                vehicle: &vehicle.name,
                horizon_length_m: horizon.length_m(),
                plan: &plan,
            };
            serde_json::to_writer_pretty(&mut out, &document)?;
            writeln!(out)?;
        }
        PlanFormat::Csv => write_csv(&mut out, &horizon, &plan)?,
        PlanFormat::Table => write!(out, "{}", render_tables(&horizon, &plan, &vehicle.name))?,
    }
    Ok(())
}

fn write_csv(out: &mut impl Write, horizon: &Horizon, plan: &Plan) -> Result<()> {
    writeln!(out, "offset_m,speed_mps,speed_kmh,cruise_speed_mps,mode")?;
    for point in &plan.profile {
        let segment = horizon.segment_index_at(point.offset_m);
        writeln!(
            out,
            "{},{},{:.3},{},{}",
            point.offset_m,
            point.speed_mps,
            mps_to_kmh(point.speed_mps),
            plan.cruise_speed_mps[segment],
            point.mode.name()
        )?;
    }
    Ok(())
}

fn kmh(speed_mps: f64) -> String {
    format!("{:.1}", mps_to_kmh(speed_mps))
}

fn render_tables(horizon: &Horizon, plan: &Plan, vehicle: &str) -> String {
    let mut text = format!(
        "{vehicle}: model {}, style {}, horizon {:.0} m, {} critical points, {} release points\n\n",
        plan.model.name(),
        plan.style,
        horizon.length_m(),
        plan.critical_points.len(),
        plan.release_points.len()
    );
    let mut critical = Table::new(&["offset_m", "km/h", "kind", "reason"]);
    for point in &plan.critical_points {
        critical.row(vec![
            format!("{:.0}", point.offset_m),
            kmh(point.speed_mps),
            point.kind.name().to_owned(),
            point.reason.clone(),
        ]);
    }
    text.push_str("Critical points\n");
    text.push_str(&critical.render());
    let mut release = Table::new(&[
        "release_m",
        "km/h",
        "advise_at_m",
        "mode",
        "for",
        "at_m",
        "target_km/h",
        "coast_m",
        "coast_s",
        "brake_m",
    ]);
    for point in &plan.release_points {
        release.row(vec![
            format!("{:.0}", point.offset_m),
            kmh(point.speed_mps),
            format!("{:.0}", point.advice_offset_m),
            point.mode.name().to_owned(),
            point
                .critical_kind
                .map_or("envelope", |kind| kind.name())
                .to_owned(),
            format!("{:.0}", point.critical_offset_m),
            kmh(point.critical_speed_mps),
            format!("{:.0}", point.coast_length_m),
            format!("{:.1}", point.coast_duration_s),
            format!("{:.0}", point.brake_length_m),
        ]);
    }
    text.push_str("\nRelease points\n");
    text.push_str(&release.render());
    text
}

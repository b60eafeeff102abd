//! `rtdas route`: a route over OpenStreetMap data, its horizon, GeoJSON and a summary.

use std::collections::BTreeMap;
use std::fs;
use std::io::{self, Write};

use anyhow::{Context, Result};
use rtdas_map::OSM_ATTRIBUTION;
use rtdas_planner::critical_points::find_critical_points;
use rtdas_planner::envelope::SpeedEnvelope;
use rtdas_planner::{CoastMode, RegenModel};
use rtdas_planner::{DecelerationModelKind, Planner};
use serde::Serialize;

use crate::cli::{RouteArgs, RouteFormat};
use crate::geojson;
use crate::load;

/// The summary `route --format json` prints.
#[derive(Debug, Serialize)]
struct RouteSummary<'a> {
    route: &'a str,
    length_m: f64,
    climb_m: f64,
    descent_m: f64,
    start_elevation_m: f64,
    end_elevation_m: f64,
    max_elevation_m: f64,
    segments: usize,
    references: &'a [String],
    critical_points_by_kind: BTreeMap<&'static str, usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    release_points: Option<usize>,
    attribution: &'static str,
}

/// Runs `rtdas route`.
pub fn run(args: &RouteArgs) -> Result<()> {
    let routed = args.map.build()?;
    let horizon = &routed.built.horizon;
    let style = load::style(&args.style)?;
    let (critical_points, release_points) = match &args.vehicle {
        Some(path) => {
            let vehicle = load::vehicle(path)?;
            let model = DecelerationModelKind::for_vehicle(
                &vehicle,
                CoastMode::default(),
                RegenModel::default(),
            );
            let plan = Planner::new(&vehicle, style, model)?.plan(horizon);
            (plan.critical_points, Some(plan.release_points))
        }
        None => {
            let envelope = SpeedEnvelope::build(horizon, &style);
            (find_critical_points(horizon, &style, &envelope), None)
        }
    };
    if let Some(path) = &args.out {
        load::ensure_parent_dir(path)?;
        fs::write(path, horizon.to_json_string())
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    if let Some(path) = &args.geojson {
        geojson::write(
            path,
            &routed.label,
            &routed.built,
            &critical_points,
            release_points.as_deref().unwrap_or(&[]),
        )?;
    }
    let mut by_kind = BTreeMap::new();
    for point in &critical_points {
        *by_kind.entry(point.kind.name()).or_insert(0) += 1;
    }
    let elevations = &routed.built.elevations_m;
    let summary = RouteSummary {
        route: &routed.label,
        length_m: horizon.length_m(),
        climb_m: routed.built.climb_m,
        descent_m: routed.built.descent_m,
        start_elevation_m: elevations[0],
        end_elevation_m: elevations[elevations.len() - 1],
        max_elevation_m: elevations.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        segments: horizon.segments().len(),
        references: &routed.references,
        critical_points_by_kind: by_kind,
        release_points: release_points.as_ref().map(Vec::len),
        attribution: OSM_ATTRIBUTION,
    };
    let stdout = io::stdout();
    let mut out = stdout.lock();
    match args.format {
        RouteFormat::Json => {
            serde_json::to_writer_pretty(&mut out, &summary)?;
            writeln!(out)?;
        }
        RouteFormat::Table => {
            writeln!(out, "{}", summary.route)?;
            writeln!(
                out,
                "{:.2} km, climb {:.0} m, descent {:.0} m, elevation {:.0} m to {:.0} m (highest {:.0} m), {} segments",
                summary.length_m / 1000.0,
                summary.climb_m,
                summary.descent_m,
                summary.start_elevation_m,
                summary.end_elevation_m,
                summary.max_elevation_m,
                summary.segments
            )?;
            writeln!(out, "roads: {}", summary.references.join(", "))?;
            let kinds: Vec<String> = summary
                .critical_points_by_kind
                .iter()
                .map(|(kind, count)| format!("{kind} {count}"))
                .collect();
            writeln!(
                out,
                "critical points ({} style): {}",
                args.style,
                kinds.join(", ")
            )?;
            if let Some(count) = summary.release_points {
                writeln!(out, "release points: {count}")?;
            }
            writeln!(out, "Map data {OSM_ATTRIBUTION}")?;
        }
    }
    Ok(())
}

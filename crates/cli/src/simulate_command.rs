//! `rtdas simulate`: the validation simulation (seed ch. 6) of a conventional car on a
//! horizon or route: the baseline human-like driver alone, and with `--compare` also in
//! RTDAS mode (releasing at the planner's release points), with fuel, time and per
//! release point the fuel saved and seconds lost.

use std::io::{self, Write};
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::{Args, ValueEnum};
use rtdas_planner::style::DriverStyle;
use rtdas_simulator::{
    compare, human_trace, ComparisonSettings, PidDriver, PidGains, Road, Simulation, StopSettings,
    TraceFollower,
};
use rtdas_vehicle::Vehicle;
use serde_json::{json, Value};

use crate::cli::CoastModeArg;
use crate::horizon_source::{self, MapArgs};
use crate::load;
use crate::table::Table;

/// Output formats of `simulate`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SimulateFormat {
    /// Tables.
    Table,
    /// One JSON object.
    Json,
}

/// The model options of a simulation: the driver style, how a conventional car coasts and
/// the time step.
#[derive(Debug, Args)]
pub struct SimulationArgs {
    /// Driver style: eco, normal, sporty, or a style TOML file.
    #[arg(long, value_name = "STYLE", default_value = "normal")]
    pub style: String,
    /// How the car coasts when released.
    #[arg(long, value_enum, default_value = "neutral")]
    pub coast_mode: CoastModeArg,
    /// Simulation time step, s.
    #[arg(long, value_name = "S", default_value_t = 0.1)]
    pub time_step_s: f64,
}

impl SimulationArgs {
    /// The comparison settings of `vehicle` with `style` (loaded from [`Self::style`]) and
    /// these options.
    pub fn settings(&self, vehicle: &Vehicle, style: DriverStyle) -> ComparisonSettings {
        let mut settings = ComparisonSettings::new(vehicle, style);
        settings.coast_mode = self.coast_mode.into();
        settings.simulation.time_step_s = self.time_step_s;
        settings
    }
}

/// Arguments of `simulate`.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Horizon file (JSON); or give a route instead.
    #[arg(long, value_name = "FILE")]
    pub horizon: Option<PathBuf>,
    /// A route instead of a horizon file.
    #[command(flatten)]
    pub map: MapArgs,
    /// Vehicle file (TOML); conventional cars only so far.
    #[arg(long, value_name = "FILE")]
    pub vehicle: PathBuf,
    /// Style, coasting and time step.
    #[command(flatten)]
    pub model: SimulationArgs,
    /// Also drive in RTDAS mode and compare.
    #[arg(long)]
    pub compare: bool,
    /// Output format on standard output.
    #[arg(long, value_enum, default_value = "table")]
    pub format: SimulateFormat,
}

/// Runs `rtdas simulate`.
pub fn run(args: &SimulateArgs) -> Result<()> {
    let (horizon, routed) = horizon_source::horizon(args.horizon.as_deref(), &args.map)?;
    let vehicle = load::vehicle(&args.vehicle)?;
    let settings = args
        .model
        .settings(&vehicle, load::style(&args.model.style)?);
    if let Some(routed) = &routed {
        eprintln!("{}\nMap data {}", routed.label, rtdas_map::OSM_ATTRIBUTION);
    }
    let cannot = || format!("cannot simulate {}", args.vehicle.display());
    let document = if args.compare {
        let comparison = compare(&vehicle, &horizon, &settings).with_context(cannot)?;
        let mut document = serde_json::to_value(&comparison)?;
        document["vehicle"] = json!(vehicle.name);
        document["horizon_length_m"] = json!(horizon.length_m());
        document
    } else {
        let trace = human_trace(&horizon, &settings.style, &settings.human)
            .context("cannot build the baseline driver's trace")?;
        let driver = PidDriver::new(
            TraceFollower::new(&trace, StopSettings::default()),
            PidGains::default(),
        );
        let mut simulation =
            Simulation::new(&vehicle, Road::new(&horizon), driver, settings.simulation)
                .with_context(cannot)?;
        let report = simulation.run(settings.max_time_s);
        if !simulation.finished() {
            anyhow::bail!(
                "the baseline run did not reach the end of the road within {} s",
                settings.max_time_s
            );
        }
        json!({
            "vehicle": vehicle.name,
            "horizon_length_m": horizon.length_m(),
            "baseline": report,
        })
    };
    let stdout = io::stdout();
    let mut out = stdout.lock();
    match args.format {
        SimulateFormat::Json => {
            serde_json::to_writer_pretty(&mut out, &document)?;
            writeln!(out)?;
        }
        SimulateFormat::Table => write_tables(&mut out, &document)?,
    }
    Ok(())
}

fn write_tables(out: &mut impl Write, document: &Value) -> Result<()> {
    let runs: Vec<&str> = ["baseline", "rtdas"]
        .into_iter()
        .filter(|run| document.get(*run).is_some())
        .collect();
    let mut header = vec!["figure"];
    header.extend(&runs);
    let mut table = Table::new(&header);
    let keys: Vec<String> = document["baseline"]
        .as_object()
        .map(|fields| fields.keys().cloned().collect())
        .unwrap_or_default();
    for key in keys {
        let mut row = vec![key.clone()];
        for run in &runs {
            row.push(
                document[*run][&key]
                    .as_f64()
                    .map_or_else(String::new, |v| format!("{v:.3}")),
            );
        }
        table.row(row);
    }
    write!(out, "{}", table.render())?;
    if let (Some(savings), Some(loss)) = (
        document["savings_percent"].as_f64(),
        document["time_loss_s"].as_f64(),
    ) {
        writeln!(out, "\nfuel saved {savings:.2} %, time lost {loss:.1} s")?;
        let mut events = Table::new(&[
            "release m",
            "critical m",
            "kind",
            "km/h",
            "arrival km/h",
            "fuel saved g",
            "time lost s",
        ]);
        for event in document["events"].as_array().into_iter().flatten() {
            let number = |key: &str, digits: usize| {
                event[key]
                    .as_f64()
                    .map_or_else(String::new, |v| format!("{v:.digits$}"))
            };
            events.row(vec![
                number("release_offset_m", 1),
                number("critical_offset_m", 1),
                event["kind"].as_str().unwrap_or("").to_owned(),
                number("critical_speed_kmh", 1),
                number("rtdas_arrival_speed_kmh", 1),
                number("fuel_saved_g", 2),
                number("time_lost_s", 1),
            ]);
        }
        write!(out, "\n{}", events.render())?;
    }
    Ok(())
}

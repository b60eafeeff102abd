//! `rtdas dashboard`: the driver display on a local web page, replaying a drive in real
//! time (or `--speedup` times faster).
//!
//! The replay comes from a file (`--replay`, JSON lines, docs/formats.md; bad lines are
//! reported on standard error and on the page, and skipped), or is built on the fly from a
//! route or horizon file: plan → advised drive → ADASIS v2 provider frames → the
//! reconstructor and the real-time advisor (`--save-replay` keeps it). The server binds
//! 127.0.0.1 unless `--bind` says otherwise, and prints its URL on standard error.

use std::fs;
use std::net::{IpAddr, Ipv4Addr, SocketAddr};
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use rtdas_advisor::{AdvisorSettings, Advisory};
use rtdas_dashboard::{
    build_replay, parse_replay, write_replay, BuildSettings, Dashboard, DashboardSettings,
    ParsedReplay, Replay, ReplaySource,
};

use crate::horizon_source::{self, MapArgs};
use crate::load;
use crate::planner_options::PlannerOptions;

/// Arguments of `dashboard`.
#[derive(Debug, Args)]
pub struct DashboardArgs {
    /// Play this replay file (JSON lines: a header, then samples; docs/formats.md).
    #[arg(long, value_name = "FILE", conflicts_with_all = ["horizon", "route", "osm", "from", "to", "save_replay"])]
    pub replay: Option<PathBuf>,
    /// Build the replay from this horizon file (JSON) instead of a route.
    #[arg(long, value_name = "FILE")]
    pub horizon: Option<PathBuf>,
    /// A route to build the replay from (e.g. --route andorra-la-vella--pas-de-la-casa).
    #[command(flatten)]
    pub map: MapArgs,
    /// Vehicle file (TOML) driving the route.
    #[arg(long, value_name = "FILE", default_value = "vehicles/ice-compact.toml")]
    pub vehicle: PathBuf,
    /// Driver style and deceleration model.
    #[command(flatten)]
    pub planner: PlannerOptions,
    /// The advisor announces a release point this many seconds of driving ahead.
    #[arg(long, value_name = "SECONDS", default_value_t = AdvisorSettings::default().preview_s)]
    pub preview_s: f64,
    /// Write the replay built from the route to this file (JSON lines).
    #[arg(long, value_name = "FILE")]
    pub save_replay: Option<PathBuf>,
    /// Do not serve the page (with --save-replay: only write the replay).
    #[arg(long)]
    pub no_serve: bool,
    /// Replay this many times faster than real time.
    #[arg(long, value_name = "N", default_value_t = 1.0)]
    pub speedup: f64,
    /// Address to listen on.
    #[arg(long, value_name = "ADDR", default_value_t = IpAddr::V4(Ipv4Addr::LOCALHOST))]
    pub bind: IpAddr,
    /// Port to listen on (0: any free port; the URL is printed on standard error).
    #[arg(long, value_name = "PORT", default_value_t = 8080)]
    pub port: u16,
}

/// Runs `rtdas dashboard`.
pub fn run(args: &DashboardArgs) -> Result<()> {
    let settings = DashboardSettings {
        speedup: args.speedup,
        ..DashboardSettings::default()
    };
    let (source, replay) = match &args.replay {
        Some(path) => {
            let text = fs::read_to_string(path)
                .with_context(|| format!("cannot read replay file {}", path.display()))?;
            let source = path.display().to_string();
            let parsed = parse_replay(&text);
            for problem in &parsed.problems {
                eprintln!("{source}: {problem}");
            }
            if !parsed.problems.is_empty() {
                eprintln!(
                    "{source}: {} bad line(s) skipped, {} sample(s) played{}",
                    parsed.problems.len(),
                    parsed.samples.len(),
                    if parsed.header.is_none() {
                        ", without the road ahead (no header)"
                    } else {
                        ""
                    }
                );
            }
            (source, parsed)
        }
        None => {
            let (source, replay) = built_replay(args)?;
            if let Some(path) = &args.save_replay {
                load::ensure_parent_dir(path)?;
                fs::write(path, write_replay(&replay))
                    .with_context(|| format!("cannot write replay file {}", path.display()))?;
                eprintln!("wrote {}", path.display());
            }
            (source, ParsedReplay::from(replay))
        }
    };
    if args.no_serve {
        return Ok(());
    }
    let dashboard = Dashboard::new(source, replay, settings).context("invalid --speedup")?;
    let address = SocketAddr::new(args.bind, args.port);
    rtdas_dashboard::server::run(address, dashboard, |bound| {
        eprintln!("rtdas dashboard: http://{bound}/ (Ctrl-C to stop)");
    })
    .with_context(|| format!("cannot serve the dashboard on {address}"))
}

/// The replay of the vehicle's advised drive along the route or horizon file.
fn built_replay(args: &DashboardArgs) -> Result<(String, Replay)> {
    let (horizon, routed) = horizon_source::horizon(args.horizon.as_deref(), &args.map)?;
    let (label, attribution) = match &routed {
        Some(routed) => {
            eprintln!("{}\nMap data {}", routed.label, rtdas_map::OSM_ATTRIBUTION);
            (routed.label.clone(), Some(rtdas_map::OSM_ATTRIBUTION))
        }
        None => {
            let path = args
                .horizon
                .as_deref()
                .map(|path| path.display().to_string());
            (path.unwrap_or_default(), None)
        }
    };
    let (vehicle, planner) = args.planner.vehicle_and_planner(&args.vehicle)?;
    let settings = BuildSettings {
        advisor: AdvisorSettings {
            preview_s: args.preview_s,
            ..AdvisorSettings::default()
        },
        ..BuildSettings::default()
    };
    let source = ReplaySource {
        label: &label,
        vehicle: &vehicle.name,
        attribution,
    };
    let replay =
        build_replay(&horizon, &planner, source, &settings).context("cannot build the replay")?;
    let cues = replay
        .samples
        .iter()
        .filter(
            |sample| matches!(sample.advisory, Advisory::ReleaseGas(ref release) if release.due),
        )
        .count();
    eprintln!(
        "replay: {} samples over {:.0} s and {:.0} m, release due in {cues} samples, through the ADASIS v2 chain",
        replay.samples.len(),
        replay.samples.last().map_or(0.0, |sample| sample.time_s),
        horizon.length_m(),
    );
    Ok((label, replay))
}

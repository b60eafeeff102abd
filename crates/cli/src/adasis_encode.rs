//! `rtdas adasis encode`: a drive along a horizon, as the CAN frames an ADASIS v2 provider
//! sends, written as a `candump -L` log.
//!
//! The drive is the plan's advised drive (`rtdas_planner::drive`: the profile's speed,
//! accelerating at a set rate after slow stretches, creeping through stops) for `--vehicle`,
//! or a constant `--speed-kmh`. Positions go to the provider at its POSITION rate; the
//! log's timestamps start at `--start-unix-s` (a fixed value by default, so a log is
//! reproducible; no clock is read).

use std::fs::{self, File};
use std::io::{BufWriter, Write};
use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use clap::{Args, ValueEnum};
use rtdas_adasis::candump::write_log_line_to;
use rtdas_adasis::provider::{CanIds, Provider, ProviderConfig, TimedFrame, VehicleState};
use rtdas_adasis::LoggedFrame;
use rtdas_horizon::units::kmh_to_mps;
use rtdas_planner::drive::{advised_drive, DriveSample, DriveSettings};

use crate::adasis_command::ByteOrderArg;
use crate::horizon_source::{self, MapArgs};
use crate::load;
use crate::planner_options::PlannerOptions;

/// CAN identifier schemes (clap mirror of the provider's [`CanIds`] presets).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum CanIdsArg {
    /// One 11-bit id per message type, as the Fisker Ocean head unit: 361 POSITION, 250
    /// SEGMENT, 251 STUB, 255 PROFILE SHORT, 252 PROFILE LONG, 362 META-DATA.
    PerType,
    /// Every message on the 29-bit id 18F0F69F (receivers dispatch on the in-band type).
    Single,
}

/// Arguments of `adasis encode`.
#[derive(Debug, Args)]
pub struct EncodeArgs {
    /// Horizon file (JSON); or give a route instead.
    #[arg(long, value_name = "FILE")]
    pub horizon: Option<PathBuf>,
    /// A route instead of a horizon file.
    #[command(flatten)]
    pub map: MapArgs,
    /// Drive the advised speed of this vehicle (TOML): the plan's profile.
    #[arg(long, value_name = "FILE", required_unless_present = "speed_kmh")]
    pub vehicle: Option<PathBuf>,
    /// Driver style and deceleration model.
    #[command(flatten)]
    pub planner: PlannerOptions,
    /// Drive at this constant speed instead of a vehicle's advised speed, km/h.
    #[arg(long, value_name = "KMH", conflicts_with = "vehicle")]
    pub speed_kmh: Option<f64>,
    /// Acceleration of the advised drive after slow stretches, m/s².
    #[arg(long, value_name = "MPS2", default_value_t = 1.0)]
    pub acceleration_mps2: f64,
    /// Provider settings (TOML; keys as rtdas_adasis::provider::ProviderConfig, see
    /// docs/adasis.md); command-line options below override it.
    #[arg(long, value_name = "FILE")]
    pub provider_config: Option<PathBuf>,
    /// Byte order of the bus.
    #[arg(long, value_enum)]
    pub byte_order: Option<ByteOrderArg>,
    /// CAN identifiers.
    #[arg(long, value_enum)]
    pub can_ids: Option<CanIdsArg>,
    /// Interface name written in the log.
    #[arg(long, value_name = "NAME", default_value = "can0")]
    pub interface: String,
    /// Timestamp of the drive's start in the log, seconds since the Unix epoch.
    #[arg(long, value_name = "SECONDS", default_value_t = 1_765_670_400.0)]
    pub start_unix_s: f64,
    /// The candump log to write.
    #[arg(long, value_name = "LOG")]
    pub out: PathBuf,
}

/// Runs `rtdas adasis encode`.
pub fn run(args: &EncodeArgs) -> Result<()> {
    let (horizon, routed) = horizon_source::horizon(args.horizon.as_deref(), &args.map)?;
    if let Some(routed) = &routed {
        eprintln!("{}\nMap data {}", routed.label, rtdas_map::OSM_ATTRIBUTION);
    }
    let drive = drive(args, &horizon)?;
    let config = provider_config(args)?;
    let mut provider = Provider::new(&horizon, config).context("cannot set up the provider")?;
    if !(args.start_unix_s.is_finite() && args.start_unix_s >= 0.0) {
        bail!(
            "--start-unix-s {} is not a time after 1970",
            args.start_unix_s
        );
    }
    load::ensure_parent_dir(&args.out)?;
    let file = File::create(&args.out)
        .with_context(|| format!("cannot write candump log {}", args.out.display()))?;
    let mut out = BufWriter::new(file);
    let mut frames: Vec<TimedFrame> = Vec::new();
    let mut line = String::new();
    for sample in &drive {
        frames.clear();
        provider
            .step(
                VehicleState {
                    time_s: sample.time_s,
                    offset_m: sample.offset_m,
                    speed_mps: sample.speed_mps,
                },
                &mut frames,
            )
            .context("the provider rejected the drive")?;
        for timed in &frames {
            let timestamp_us = ((args.start_unix_s + timed.time_s) * 1e6).round() as u64;
            let logged = LoggedFrame {
                timestamp_us: Some(timestamp_us),
                interface: args.interface.clone(),
                frame: timed.frame,
                len: 8,
            };
            line.clear();
            write_log_line_to(&logged, &mut line).expect("writing to a String");
            writeln!(out, "{line}")
                .with_context(|| format!("cannot write candump log {}", args.out.display()))?;
        }
    }
    out.flush()
        .with_context(|| format!("cannot write candump log {}", args.out.display()))?;
    let stats = provider.stats();
    let duration_s = drive.last().map_or(0.0, |sample| sample.time_s);
    eprintln!(
        "wrote {}: {} frames over {:.1} s ({:.0} frames/s; {} POSITION, {} META-DATA, {} data, {} retransmitted) for {:.0} m",
        args.out.display(),
        stats.frames,
        duration_s,
        stats.frames as f64 / duration_s.max(1e-9),
        stats.position,
        stats.meta_data,
        stats.data,
        stats.retransmitted,
        horizon.length_m(),
    );
    Ok(())
}

/// The drive: the advised drive of `--vehicle`, or a constant speed.
fn drive(args: &EncodeArgs, horizon: &rtdas_horizon::Horizon) -> Result<Vec<DriveSample>> {
    let period_s = 0.05; // twice the POSITION rate: the provider times its own cycles
    if let Some(speed_kmh) = args.speed_kmh {
        if !(speed_kmh.is_finite() && speed_kmh > 0.0) {
            bail!("--speed-kmh {speed_kmh} is not a positive speed");
        }
        let speed_mps = kmh_to_mps(speed_kmh);
        let steps = (horizon.length_m() / (speed_mps * period_s)).ceil() as u64;
        return Ok((0..=steps)
            .map(|step| {
                let time_s = step as f64 * period_s;
                DriveSample {
                    time_s,
                    offset_m: (speed_mps * time_s).min(horizon.length_m()),
                    speed_mps,
                }
            })
            .collect());
    }
    let Some(vehicle_path) = &args.vehicle else {
        bail!("give --vehicle FILE (drive its advised speed) or --speed-kmh KMH");
    };
    if !(args.acceleration_mps2.is_finite() && args.acceleration_mps2 > 0.0) {
        bail!(
            "--acceleration-mps2 {} is not a positive acceleration",
            args.acceleration_mps2
        );
    }
    let (_, planner) = args.planner.vehicle_and_planner(vehicle_path)?;
    let plan = planner.plan(horizon);
    Ok(advised_drive(
        &plan,
        DriveSettings {
            acceleration_mps2: args.acceleration_mps2,
            period_s,
            ..DriveSettings::default()
        },
    ))
}

/// The provider's settings: the file's, or the defaults, with the command line's overrides.
fn provider_config(args: &EncodeArgs) -> Result<ProviderConfig> {
    let mut config = match &args.provider_config {
        Some(path) => {
            let text = fs::read_to_string(path)
                .with_context(|| format!("cannot read provider settings {}", path.display()))?;
            toml::from_str::<ProviderConfig>(&text)
                .with_context(|| format!("invalid provider settings {}", path.display()))?
        }
        None => ProviderConfig::default(),
    };
    if let Some(order) = args.byte_order {
        config.byte_order = order.into();
    }
    match args.can_ids {
        Some(CanIdsArg::PerType) => config.can_ids = CanIds::FISKER,
        Some(CanIdsArg::Single) => config.can_ids = CanIds::SINGLE_EXTENDED,
        None => {}
    }
    Ok(config)
}

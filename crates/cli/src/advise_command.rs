//! `rtdas advise`: the real-time advisor on a CAN log, standard input or (with the
//! `socketcan` feature) a Linux CAN interface; advisories as JSON lines.
//!
//! The clock is the frames' reception time: candump's timestamps for a log or a pipe, the
//! system clock at reception for a CAN interface (this edge is the only place that reads
//! it; the advisor takes time as an input). Between frames the advisor is ticked every
//! 100 ms of that clock, and while no frame arrives at all (a live bus gone quiet) every
//! 100 ms of waiting, so a silent bus turns into `no_advice` (stale) after 2 s.
//!
//! With `--dbc FILE --speed-signal MESSAGE.SIGNAL` the frames of that message, on the same
//! log or interface, are the vehicle's own speed (`advise_frames.rs` sorts the frames,
//! `speed_watch.rs` reports on the signal).

use std::fs::{self, File};
use std::io::{self, BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::thread;
use std::time::{Duration, Instant};

use anyhow::{bail, Context, Result};
use clap::Args;
use rtdas_adasis::candump::parse_line;
use rtdas_adasis::reconstruct::{Reconstructor, ReconstructorConfig};
use rtdas_advisor::{Advisor, AdvisorSettings, Advisory, CanAdvisor, SpeedUnit};

use crate::adasis_command::{id_filter, ByteOrderArg};
use crate::advise_frames::{FrameRouter, Input, NamedSpeedSignal};
use crate::dbc_speed;
use crate::planner_options::PlannerOptions;
use crate::speed_watch::SpeedWatch;

/// Period of the advisor's ticks, s.
const TICK_S: f64 = 0.1;

/// Arguments of `advise`.
#[derive(Debug, Args)]
pub struct AdviseArgs {
    /// A candump log of ADASIS v2 frames with timestamps (`candump -L`), or `-` for standard
    /// input, read as it arrives (`candump -L can0 | rtdas advise --candump - ...`).
    #[arg(long, value_name = "LOG")]
    pub candump: Option<PathBuf>,
    /// Read frames from this Linux CAN interface directly (built with `--features
    /// socketcan`).
    #[arg(long, value_name = "IFACE")]
    pub can_interface: Option<String>,
    /// Vehicle file (TOML): its own deceleration profile.
    #[arg(long, value_name = "FILE")]
    pub vehicle: PathBuf,
    /// Driver style and deceleration model.
    #[command(flatten)]
    pub planner: PlannerOptions,
    /// Byte order of the ADASIS payloads on this bus.
    #[arg(long, value_enum)]
    pub byte_order: Option<ByteOrderArg>,
    /// Take only frames with these CAN ids (hex, comma-separated); by default all.
    #[arg(long, value_name = "IDS", value_delimiter = ',')]
    pub id: Vec<String>,
    /// The vehicle bus's database (Vector DBC) that defines --speed-signal.
    #[arg(long, value_name = "FILE", requires = "speed_signal")]
    pub dbc: Option<PathBuf>,
    /// Take the vehicle's own speed from this signal of the --dbc file, decoded from the
    /// frames of its message in the same log or on the same interface (whatever --id
    /// says), instead of POSITION's 0.2 m/s steps; its unit km/h, kph, m/s or mph (else give
    /// --speed-unit); raw values the DBC describes (VAL_) are codes, not speeds. Example:
    /// --dbc vehicle.dbc --speed-signal VehicleSpeed.Speed
    #[arg(long, value_name = "MESSAGE.SIGNAL", requires = "dbc")]
    pub speed_signal: Option<String>,
    /// The unit of --speed-signal where the DBC gives none (or none rtdas reads): km/h,
    /// kph, m/s or mph. Where the DBC gives one, it must agree.
    #[arg(long, value_name = "UNIT", requires = "speed_signal", value_parser = parse_speed_unit)]
    pub speed_unit: Option<SpeedUnit>,
    /// Reconstructor settings (TOML; keys as rtdas_adasis::reconstruct::ReconstructorConfig,
    /// docs/adasis.md).
    #[arg(long, value_name = "FILE")]
    pub reconstructor_config: Option<PathBuf>,
    /// Announce a release point this many seconds of driving ahead.
    #[arg(long, value_name = "SECONDS", default_value_t = AdvisorSettings::default().preview_s)]
    pub preview_s: f64,
    /// At the end, print the reconstructor's diagnostics (JSON) to standard error.
    #[arg(long)]
    pub diagnostics: bool,
}

/// Runs `rtdas advise`.
pub fn run(args: &AdviseArgs) -> Result<()> {
    let mut advisor = can_advisor(args)?;
    let speed = match (&args.dbc, &args.speed_signal) {
        (Some(dbc), Some(name)) => Some(NamedSpeedSignal {
            signal: dbc_speed::speed_signal(dbc, name, args.speed_unit)?,
            name: name.clone(),
        }),
        _ => None,
    };
    let quiet_after_s = advisor.advisor().settings().stale_after_s;
    let mut watch = speed
        .as_ref()
        .map(|speed| SpeedWatch::new(&speed.name, speed.signal.id(), quiet_after_s));
    let router = FrameRouter::new(id_filter(&args.id)?, speed)?;
    let input = match (&args.candump, &args.can_interface) {
        (Some(log), None) => read_log(log, router)?,
        (None, Some(interface)) => read_interface(interface, router)?,
        (Some(_), Some(_)) => bail!("give either --candump LOG or --can-interface IFACE, not both"),
        (None, None) => {
            bail!("give --candump LOG (or - for standard input) or --can-interface IFACE")
        }
    };
    let stdout = io::stdout();
    let mut out = stdout.lock();
    let mut clock: Option<(f64, Instant)> = None; // last frame time and when it came
    let mut next_tick_s: Option<f64> = None;
    let mut printed: Option<Advisory> = None;
    loop {
        let received = input.recv_timeout(Duration::from_secs_f64(TICK_S));
        let (time_s, input) = match received {
            Ok(Input::Failed(error)) => return Err(error),
            Ok(Input::SpeedNotUsed(why)) => {
                if let Some(warning) = watch.as_mut().and_then(|watch| watch.not_used(&why)) {
                    eprintln!("{warning}");
                }
                continue;
            }
            Ok(input @ Input::Frame { time_s, .. }) | Ok(input @ Input::Speed { time_s, .. }) => {
                (time_s, Some(input))
            }
            Err(RecvTimeoutError::Timeout) => match clock {
                // A quiet bus: the clock runs on from the last frame.
                Some((last_s, at)) => (last_s + at.elapsed().as_secs_f64(), None),
                None => continue,
            },
            Err(RecvTimeoutError::Disconnected) => break,
        };
        // Ticks due before this moment, on the frames' clock.
        while let Some(tick_s) = next_tick_s.filter(|&tick_s| tick_s <= time_s) {
            if let Some(advisory) = advisor.tick(tick_s) {
                print(&mut out, &advisory)?;
                printed = Some(advisory);
            }
            next_tick_s = Some(tick_s + TICK_S);
        }
        if next_tick_s.is_none() {
            next_tick_s = Some(time_s + TICK_S);
        }
        if let Some(warning) = watch.as_mut().and_then(|watch| watch.clock(time_s)) {
            eprintln!("{warning}");
        }
        let advisory = match input {
            Some(Input::Frame { frame, .. }) => advisor.frame(time_s, &frame),
            Some(Input::Speed { speed_mps, .. }) => {
                if let Some(note) = watch.as_mut().and_then(|watch| watch.used(time_s)) {
                    eprintln!("{note}");
                }
                // A countdown's updates come with POSITION and the ticks (10 Hz); a speed
                // sample (often 50-100 Hz) prints only what changes the advice.
                advisor
                    .vehicle_speed(time_s, speed_mps)
                    .filter(|advisory| changes_advice(printed.as_ref(), advisory))
            }
            _ => None,
        };
        if input.is_some() {
            clock = Some((time_s, Instant::now()));
        }
        if let Some(advisory) = advisory {
            print(&mut out, &advisory)?;
            printed = Some(advisory);
        }
    }
    if args.diagnostics {
        if let Some(watch) = &watch {
            eprintln!("{}", watch.summary());
        }
        eprintln!("{}", serde_json::to_string(advisor.diagnostics())?);
    }
    Ok(())
}

/// Whether `next` tells the driver something `previous` did not: another type or
/// `no_advice` reason, or a `release_gas` that became due (or stopped being), rather than
/// the same countdown or braking with new distances.
fn changes_advice(previous: Option<&Advisory>, next: &Advisory) -> bool {
    match (previous, next) {
        (Some(Advisory::ReleaseGas(before)), Advisory::ReleaseGas(now)) => before.due != now.due,
        (Some(Advisory::BrakeNeeded(_)), Advisory::BrakeNeeded(_)) => false,
        (Some(Advisory::NoAdvice(before)), Advisory::NoAdvice(now)) => before.reason != now.reason,
        (Some(Advisory::Clear(_)), Advisory::Clear(_)) => false,
        _ => true,
    }
}

fn print(out: &mut impl Write, advisory: &Advisory) -> Result<()> {
    let written = serde_json::to_writer(&mut *out, advisory)
        .map_err(io::Error::from)
        .and_then(|()| writeln!(out))
        .and_then(|()| out.flush());
    match written {
        Err(error) if error.kind() == io::ErrorKind::BrokenPipe => std::process::exit(0),
        other => other.context("cannot write to standard output"),
    }
}

/// The vehicle's planner, the advisor and the reconstructor, from the arguments.
fn can_advisor(args: &AdviseArgs) -> Result<CanAdvisor> {
    let (_, planner) = args.planner.vehicle_and_planner(&args.vehicle)?;
    let settings = AdvisorSettings {
        preview_s: args.preview_s,
        ..AdvisorSettings::default()
    };
    let advisor = Advisor::new(planner, settings).context("invalid advisor setting")?;
    let mut config = match &args.reconstructor_config {
        Some(path) => {
            let text = fs::read_to_string(path).with_context(|| {
                format!("cannot read reconstructor settings {}", path.display())
            })?;
            toml::from_str::<ReconstructorConfig>(&text)
                .with_context(|| format!("invalid reconstructor settings {}", path.display()))?
        }
        None => ReconstructorConfig::default(),
    };
    if let Some(order) = args.byte_order {
        config.byte_order = order.into();
    }
    Ok(CanAdvisor::new(Reconstructor::new(config), advisor))
}

/// Reads a candump log (or standard input) on a thread, frame by frame as lines arrive.
fn read_log(log: &Path, router: FrameRouter) -> Result<Receiver<Input>> {
    let (name, reader): (String, Box<dyn BufRead + Send>) = if log == Path::new("-") {
        (
            "standard input".to_owned(),
            Box::new(BufReader::new(io::stdin())),
        )
    } else {
        let file = File::open(log)
            .with_context(|| format!("cannot read candump log {}", log.display()))?;
        (log.display().to_string(), Box::new(BufReader::new(file)))
    };
    let (sender, receiver) = mpsc::sync_channel(1024);
    thread::spawn(move || {
        for (index, line) in reader.lines().enumerate() {
            let number = index + 1;
            let input = match line {
                Err(error) => Some(Input::Failed(
                    anyhow::Error::new(error).context(format!("cannot read line {number} of {name}")),
                )),
                Ok(line) if line.trim().is_empty() || line.trim_start().starts_with('#') => None,
                Ok(line) => Some(match parse_line(number, &line) {
                    Err(error) => Input::Failed(anyhow::Error::new(error).context(format!("in {name}"))),
                    Ok(logged) => match logged.timestamp_us {
                        None => Input::Failed(anyhow::anyhow!(
                            "in {name}: line {number} has no timestamp; the advisor needs reception times (candump -L, or candump -ta)"
                        )),
                        Some(us) => {
                            let place = || format!("line {number} of {name}");
                            match router.route(us as f64 * 1e-6, logged.frame.id, logged.data(), place) {
                                Some(input) => input,
                                None => continue,
                            }
                        }
                    },
                }),
            };
            let Some(input) = input else { continue };
            let failed = matches!(input, Input::Failed(_));
            if sender.send(input).is_err() || failed {
                return;
            }
        }
    });
    Ok(receiver)
}

/// Reads a Linux CAN interface on a thread, timing each frame by the system clock.
#[cfg(feature = "socketcan")]
fn read_interface(interface: &str, router: FrameRouter) -> Result<Receiver<Input>> {
    use rtdas_adasis::CanId;
    use socketcan::{CanSocket, EmbeddedFrame, Frame as _, Socket};
    use std::time::SystemTime;

    let socket = CanSocket::open(interface)
        .with_context(|| format!("cannot open CAN interface {interface}"))?;
    let (sender, receiver) = mpsc::sync_channel(1024);
    let interface = interface.to_owned();
    thread::spawn(move || loop {
        let input = match socket.read_frame() {
            Err(error) => Input::Failed(
                anyhow::Error::new(error).context(format!("cannot read CAN interface {interface}")),
            ),
            Ok(frame) => {
                let time_s = SystemTime::now()
                    .duration_since(SystemTime::UNIX_EPOCH)
                    .map_or(0.0, |since| since.as_secs_f64());
                let id = if frame.is_extended() {
                    CanId::extended(frame.raw_id())
                } else {
                    u16::try_from(frame.raw_id()).ok().and_then(CanId::standard)
                };
                let place = || format!("CAN interface {interface}");
                match id.filter(|_| !frame.is_remote_frame()) {
                    Some(id) => match router.route(time_s, id, frame.data(), place) {
                        Some(input) => input,
                        None => continue,
                    },
                    None => continue,
                }
            }
        };
        let failed = matches!(input, Input::Failed(_));
        if sender.send(input).is_err() || failed {
            return;
        }
    });
    Ok(receiver)
}

/// Without the `socketcan` feature there is no interface to read.
#[cfg(not(feature = "socketcan"))]
fn read_interface(interface: &str, _router: FrameRouter) -> Result<Receiver<Input>> {
    bail!("--can-interface {interface}: this rtdas was built without CAN interface support; rebuild with `cargo build --release --features socketcan`, or pipe `candump -L {interface}` into `rtdas advise --candump -`")
}

/// `--speed-unit`'s value.
fn parse_speed_unit(text: &str) -> Result<SpeedUnit, String> {
    SpeedUnit::parse(text).map_err(|error| error.to_string())
}

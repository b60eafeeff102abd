//! `rtdas advise`: the real-time advisor on a CAN log, standard input or (with the
//! `socketcan` feature) a Linux CAN interface; advisories as JSON lines.
//!
//! The clock is the frames' reception time: candump's timestamps for a log or a pipe, the
//! system clock at reception for a CAN interface (this edge is the only place that reads
//! it; the advisor takes time as an input). Between frames the advisor is ticked every
//! 100 ms of that clock, and while no frame arrives at all (a live bus gone quiet) every
//! 100 ms of waiting, so a silent bus turns into `no_advice` (stale) after 2 s.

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
use rtdas_adasis::Frame;
use rtdas_advisor::{Advisor, AdvisorSettings, Advisory, CanAdvisor};

use crate::adasis_command::{id_filter, ByteOrderArg};
use crate::planner_options::PlannerOptions;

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

/// What the reading thread hands over.
enum Input {
    Frame { time_s: f64, frame: Frame },
    Failed(anyhow::Error),
}

/// Runs `rtdas advise`.
pub fn run(args: &AdviseArgs) -> Result<()> {
    let mut advisor = can_advisor(args)?;
    let input = match (&args.candump, &args.can_interface) {
        (Some(log), None) => read_log(log, id_filter(&args.id)?)?,
        (None, Some(interface)) => read_interface(interface, id_filter(&args.id)?)?,
        (Some(_), Some(_)) => bail!("give either --candump LOG or --can-interface IFACE, not both"),
        (None, None) => {
            bail!("give --candump LOG (or - for standard input) or --can-interface IFACE")
        }
    };
    let stdout = io::stdout();
    let mut out = stdout.lock();
    let mut clock: Option<(f64, Instant)> = None; // last frame time and when it came
    let mut next_tick_s: Option<f64> = None;
    loop {
        let received = input.recv_timeout(Duration::from_secs_f64(TICK_S));
        let (time_s, frame) = match received {
            Ok(Input::Frame { time_s, frame }) => (time_s, Some(frame)),
            Ok(Input::Failed(error)) => return Err(error),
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
            }
            next_tick_s = Some(tick_s + TICK_S);
        }
        if next_tick_s.is_none() {
            next_tick_s = Some(time_s + TICK_S);
        }
        if let Some(frame) = frame {
            clock = Some((time_s, Instant::now()));
            if let Some(advisory) = advisor.frame(time_s, &frame) {
                print(&mut out, &advisory)?;
            }
        }
    }
    if args.diagnostics {
        eprintln!("{}", serde_json::to_string(advisor.diagnostics())?);
    }
    Ok(())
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
fn read_log(log: &Path, ids: std::collections::BTreeSet<u32>) -> Result<Receiver<Input>> {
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
                        Some(_) if !ids.is_empty() && !ids.contains(&logged.frame.id.raw()) => continue,
                        Some(_) if logged.len != 8 => continue,
                        Some(us) => Input::Frame { time_s: us as f64 * 1e-6, frame: logged.frame },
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
fn read_interface(
    interface: &str,
    ids: std::collections::BTreeSet<u32>,
) -> Result<Receiver<Input>> {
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
                let data = frame.data();
                match id {
                    Some(id)
                        if data.len() == 8
                            && !frame.is_remote_frame()
                            && (ids.is_empty() || ids.contains(&id.raw())) =>
                    {
                        let mut payload = [0u8; 8];
                        payload.copy_from_slice(data);
                        Input::Frame {
                            time_s,
                            frame: Frame { id, payload },
                        }
                    }
                    _ => continue,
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
fn read_interface(
    interface: &str,
    _ids: std::collections::BTreeSet<u32>,
) -> Result<Receiver<Input>> {
    bail!("--can-interface {interface}: this rtdas was built without CAN interface support; rebuild with `cargo build --release --features socketcan`, or pipe `candump -L {interface}` into `rtdas advise --candump -`")
}

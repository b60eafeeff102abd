//! `rtdas adasis ...`: ADASIS v2 CAN logs in and out.
//!
//! `decode` reads a candump log (a file, or standard input line by line so that
//! `candump -L can0 | rtdas adasis decode -` works live) and prints one JSON object per
//! frame: where it came from (`line`, `timestamp_s`, `interface`, `can_id`) and the decoded
//! message with the field names of the spec's tables in snake case. A malformed log line
//! stops the run with an error naming the line and column; a frame whose payload does not
//! decode is printed as an object with an `error` and counted, and the exit status is then
//! non-zero.

use std::collections::BTreeSet;
use std::fs::File;
use std::io::{self, BufRead, BufReader, Write};
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand, ValueEnum};
use rtdas_adasis::candump::parse_line;
use rtdas_adasis::{decode, ByteOrder, LoggedFrame, Message};
use serde::Serialize;

use crate::adasis_encode::EncodeArgs;

/// `adasis` subcommands.
#[derive(Debug, Subcommand)]
pub enum AdasisCommand {
    /// Decode a candump log of ADASIS v2 frames into one JSON object per frame.
    ///
    /// Reads `candump -L` lines (`(1765670400.000000) can0 3A0#2000083C0A0E8600`) or the
    /// classic `candump` output; `-` reads standard input as it arrives.
    ///
    /// Example: candump -L can0 | rtdas adasis decode - --byte-order intel
    Decode(DecodeArgs),
    /// Drive along a horizon and write what an ADASIS v2 provider sends as a candump log.
    ///
    /// The drive is the advised speed of --vehicle (or a constant --speed-kmh); the provider
    /// sends META-DATA, POSITION at 10 Hz, SEGMENT, STUB, PROFILE SHORT and LONG up to 8 km
    /// ahead, with retransmissions (docs/adasis.md).
    ///
    /// Example: rtdas adasis encode --route andorra-la-vella--pas-de-la-casa --vehicle vehicles/ice-compact.toml --out out/cg2.log
    Encode(Box<EncodeArgs>),
}

/// The byte order of the bus (clap mirror of [`ByteOrder`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ByteOrderArg {
    /// Motorola: the 64-bit word's most significant byte first (byte 0).
    Motorola,
    /// Intel: the 64-bit word's least significant byte first.
    Intel,
}

impl From<ByteOrderArg> for ByteOrder {
    fn from(value: ByteOrderArg) -> Self {
        match value {
            ByteOrderArg::Motorola => ByteOrder::Motorola,
            ByteOrderArg::Intel => ByteOrder::Intel,
        }
    }
}

/// Output formats of `adasis decode`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DecodeFormat {
    /// JSON lines: one object per frame.
    Json,
}

/// Arguments of `adasis decode`.
#[derive(Debug, Args)]
pub struct DecodeArgs {
    /// The candump log, or `-` for standard input.
    #[arg(value_name = "LOG")]
    pub log: PathBuf,
    /// Byte order of the ADASIS payloads on this bus.
    #[arg(long, value_enum, default_value = "motorola")]
    pub byte_order: ByteOrderArg,
    /// Decode only frames with these CAN ids (hex, as candump prints them, comma-separated,
    /// e.g. `3A0,3A1`); by default every frame is taken for an ADASIS message.
    #[arg(long, value_name = "IDS", value_delimiter = ',')]
    pub id: Vec<String>,
    /// Output format.
    #[arg(long, value_enum, default_value = "json")]
    pub format: DecodeFormat,
}

/// One output line.
#[derive(Serialize)]
struct DecodedLine<'a> {
    line: usize,
    #[serde(skip_serializing_if = "Option::is_none")]
    timestamp_s: Option<f64>,
    interface: &'a str,
    can_id: String,
    #[serde(flatten)]
    outcome: Outcome,
}

#[derive(Serialize)]
#[serde(untagged)]
enum Outcome {
    Message(Message),
    Error { error: String, data: String },
}

/// Parses `--id` values into raw identifiers.
pub(crate) fn id_filter(ids: &[String]) -> Result<BTreeSet<u32>> {
    ids.iter()
        .map(|text| {
            let trimmed = text.trim();
            u32::from_str_radix(trimmed.trim_start_matches("0x"), 16)
                .ok()
                .filter(|id| *id <= 0x1FFF_FFFF)
                .with_context(|| format!("--id {trimmed:?} is not a CAN id in hex (0 to 1FFFFFFF)"))
        })
        .collect()
}

/// Runs `rtdas adasis decode`.
pub fn decode_log(args: &DecodeArgs) -> Result<()> {
    let ids = id_filter(&args.id)?;
    let (name, reader): (String, Box<dyn BufRead>) = if args.log == Path::new("-") {
        ("standard input".to_owned(), Box::new(io::stdin().lock()))
    } else {
        let file = File::open(&args.log)
            .with_context(|| format!("cannot read candump log {}", args.log.display()))?;
        (
            args.log.display().to_string(),
            Box::new(BufReader::new(file)),
        )
    };
    let order = ByteOrder::from(args.byte_order);
    let stdout = io::stdout();
    let mut out = stdout.lock();
    let mut undecodable = 0usize;
    let mut decoded = 0usize;
    for (index, line) in reader.lines().enumerate() {
        let number = index + 1;
        let line = line.with_context(|| format!("cannot read line {number} of {name}"))?;
        if line.trim().is_empty() || line.trim_start().starts_with('#') {
            continue;
        }
        let frame = parse_line(number, &line).with_context(|| format!("in {name}"))?;
        if !ids.is_empty() && !ids.contains(&frame.frame.id.raw()) {
            continue;
        }
        let outcome = outcome_of(&frame, order);
        match outcome {
            Outcome::Message(_) => decoded += 1,
            Outcome::Error { .. } => undecodable += 1,
        }
        let record = DecodedLine {
            line: number,
            timestamp_s: frame.timestamp_us.map(|us| us as f64 * 1e-6),
            interface: &frame.interface,
            can_id: frame.frame.id.to_string(),
            outcome,
        };
        match write_record(&mut out, &record) {
            Err(error) if error.kind() == io::ErrorKind::BrokenPipe => return Ok(()),
            other => other.context("cannot write to standard output")?,
        }
    }
    if undecodable > 0 {
        bail!("{undecodable} of {} frames in {name} are not valid ADASIS v2 messages ({order:?} byte order); see the \"error\" lines", decoded + undecodable);
    }
    Ok(())
}

/// Writes one JSON line and flushes it (a live pipe shows each frame as it comes).
fn write_record(out: &mut impl Write, record: &DecodedLine<'_>) -> io::Result<()> {
    serde_json::to_writer(&mut *out, record)?;
    writeln!(out)?;
    out.flush()
}

fn outcome_of(frame: &LoggedFrame, order: ByteOrder) -> Outcome {
    let data: String = frame.data().iter().map(|b| format!("{b:02X}")).collect();
    if frame.len != 8 {
        return Outcome::Error {
            error: format!(
                "an ADASIS v2 frame carries 8 data bytes, this one {}",
                frame.len
            ),
            data,
        };
    }
    match decode(&frame.frame.payload, order) {
        Ok(message) => Outcome::Message(message),
        Err(error) => Outcome::Error {
            error: error.to_string(),
            data,
        },
    }
}

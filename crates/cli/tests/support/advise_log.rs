//! What the `rtdas advise --dbc` tests share (`#[path]`-included by
//! `tests/advise_speed.rs` and `tests/advise_speed_codes.rs`): running `advise` on a log
//! given on standard input, its JSON lines, and `candump -L` lines written at given times.

#![allow(dead_code, reason = "each test binary uses some of these")]

use std::process::Output;

use serde_json::Value;

use crate::support::{repo, rtdas_with_stdin as rtdas};

/// The vehicle every `advise --dbc` test plans for.
pub const VEHICLE: &str = "vehicles/ice-compact.toml";

/// `rtdas advise` of the log `log` on standard input, the speed from `signal` of the DBC
/// file `dbc`, with `extra` options.
pub fn advise_with(dbc: &str, signal: &str, extra: &[&str], log: &str) -> Output {
    let mut args = vec![
        "advise",
        "--candump",
        "-",
        "--vehicle",
        VEHICLE,
        "--dbc",
        dbc,
        "--speed-signal",
        signal,
    ];
    args.extend_from_slice(extra);
    rtdas(&args, log)
}

/// `output`, which must be of a run that succeeded.
pub fn succeeded(output: Output) -> Output {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    output
}

/// The JSON lines of `output`'s standard output.
pub fn json_lines(output: &Output) -> Vec<Value> {
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|line| serde_json::from_str(line).expect("each line is JSON"))
        .collect()
}

/// The timestamp of a `candump -L` line, in microseconds.
pub fn timestamp_us(line: &str) -> u64 {
    let inner = &line[1..line.find(')').expect("timestamp")];
    inner.replace('.', "").parse().expect("digits")
}

/// A `candump -L` line at `at_us` (microseconds since the epoch).
pub fn line_at(at_us: u64, frame: &str) -> String {
    let (seconds, micros) = (at_us / 1_000_000, at_us % 1_000_000);
    format!("({seconds}.{micros:06}) can0 {frame}\n")
}

/// The first ADASIS frames of the sample and then `extra` (lines after them).
pub fn sample_then(extra: &str) -> String {
    let sample = std::fs::read_to_string(repo().join("test-data/candump/adasis-sample.log"))
        .expect("the sample log");
    let mut text: String = sample
        .lines()
        .take(2)
        .map(|line| format!("{line}\n"))
        .collect();
    text.push_str(extra);
    text
}

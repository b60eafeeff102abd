//! Writing a replay as JSON lines: the header, then one sample per line (`docs/formats.md`).

use crate::replay::{Replay, ReplayHeader, Sample};

/// The header as one JSON line (no newline).
pub fn header_line(header: &ReplayHeader) -> String {
    serde_json::to_string(header).expect("a replay header serialises (finite numbers)")
}

/// A sample as one JSON line (no newline).
pub fn sample_line(sample: &Sample) -> String {
    serde_json::to_string(sample).expect("a sample serialises")
}

/// The whole replay as JSON lines, each ending in a newline; [`crate::parse_replay`] reads
/// it back exactly (floats round-trip).
pub fn write_replay(replay: &Replay) -> String {
    let mut text = header_line(&replay.header);
    text.push('\n');
    for sample in &replay.samples {
        text.push_str(&sample_line(sample));
        text.push('\n');
    }
    text
}

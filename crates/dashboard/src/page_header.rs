//! What the page is told once, when it connects: what is being played, the attribution,
//! and the replay file's bad lines.

use serde::Serialize;

use crate::parse::ParsedReplay;

/// At most this many bad lines are listed on the page (all of them go to standard error).
pub const PROBLEMS_SHOWN: usize = 20;

/// The `header` event.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PageHeader {
    /// Where the replay comes from (a file name, or the route built on the fly).
    pub source: String,
    /// What was driven (empty without a header).
    pub label: String,
    /// The vehicle (empty without a header).
    pub vehicle: String,
    /// The map data's attribution, if any.
    pub attribution: Option<String>,
    /// Length of the route, m (`null` without a header).
    pub length_m: Option<f64>,
    /// Drive time from the first sample to the last, s.
    pub duration_s: f64,
    /// Number of samples.
    pub sample_count: usize,
    /// Replay speed over real time.
    pub speedup: f64,
    /// The first [`PROBLEMS_SHOWN`] bad lines, as "SOURCE: line N: problem".
    pub problems: Vec<String>,
    /// How many bad lines there are in all.
    pub problem_count: usize,
}

/// The header event for `replay` from `source` played at `speedup`.
pub fn page_header(source: &str, replay: &ParsedReplay, speedup: f64) -> PageHeader {
    let header = replay.header.as_ref();
    let duration_s = match (replay.samples.first(), replay.samples.last()) {
        (Some(first), Some(last)) => last.time_s - first.time_s,
        _ => 0.0,
    };
    PageHeader {
        source: source.to_owned(),
        label: header.map(|h| h.label.clone()).unwrap_or_default(),
        vehicle: header.map(|h| h.vehicle.clone()).unwrap_or_default(),
        attribution: header.and_then(|h| h.attribution.clone()),
        length_m: header.map(|h| h.length_m),
        duration_s,
        sample_count: replay.samples.len(),
        speedup,
        problems: replay
            .problems
            .iter()
            .take(PROBLEMS_SHOWN)
            .map(|problem| format!("{source}: {problem}"))
            .collect(),
        problem_count: replay.problems.len(),
    }
}

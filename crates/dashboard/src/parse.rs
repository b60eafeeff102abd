//! Reading a replay file (JSON lines, `docs/formats.md`) leniently: every bad line is
//! reported with its number and the problem, and the good ones are kept, so a display can
//! play what is sound and show what is not.

use serde::de::DeserializeOwned;
use serde_json::Value;
use thiserror::Error;

use crate::replay::{Replay, ReplayHeader, Sample, ValueProblem, REPLAY_FORMAT, REPLAY_VERSION};

/// What is wrong with one line.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LineProblem {
    /// The line is not JSON.
    #[error("not JSON: {0}")]
    Syntax(String),
    /// The line is JSON but not an object.
    #[error("expected a JSON object, found {0}")]
    NotAnObject(&'static str),
    /// The first line is not a header.
    #[error("the first line must be the header ({{\"format\":\"{REPLAY_FORMAT}\",\"version\":{REPLAY_VERSION},...}}); this line is a sample, played without the road ahead")]
    MissingHeader,
    /// A header after the first line.
    #[error("a second header: the header is the first line only")]
    SecondHeader,
    /// The header names another format.
    #[error("format {found:?} is not {REPLAY_FORMAT:?}")]
    WrongFormat {
        /// What the line says.
        found: String,
    },
    /// The header's version is not one this reader knows.
    #[error("version {found} is not supported (this rtdas reads version {REPLAY_VERSION})")]
    UnsupportedVersion {
        /// What the line says.
        found: String,
    },
    /// A key is missing, unknown or of the wrong type (serde's message, with the key path).
    #[error("{path}: {message}")]
    Schema {
        /// Key path (`advisory.due`; `.` for the line itself).
        path: String,
        /// What serde found.
        message: String,
    },
    /// A number out of range.
    #[error(transparent)]
    Value(#[from] ValueProblem),
}

/// A bad line: its number (1-based) and the problem.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("line {line}: {problem}")]
pub struct LineError {
    /// Line number, from 1.
    pub line: usize,
    /// What is wrong.
    pub problem: LineProblem,
}

/// A replay as read: the header (if line 1 was a sound one), the sound samples and the
/// bad lines.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParsedReplay {
    /// The header, `None` if the first line was missing or bad.
    pub header: Option<ReplayHeader>,
    /// The samples that were sound, in file order (times ascending).
    pub samples: Vec<Sample>,
    /// Every bad line, in file order.
    pub problems: Vec<LineError>,
}

impl From<Replay> for ParsedReplay {
    fn from(replay: Replay) -> Self {
        ParsedReplay {
            header: Some(replay.header),
            samples: replay.samples,
            problems: Vec::new(),
        }
    }
}

impl ParsedReplay {
    /// The replay, if the file had no bad line.
    pub fn into_replay(self) -> Result<Replay, Vec<LineError>> {
        match (self.header, self.problems.is_empty()) {
            (Some(header), true) => Ok(Replay {
                header,
                samples: self.samples,
            }),
            (None, true) => Err(vec![LineError {
                line: 1,
                problem: LineProblem::Schema {
                    path: ".".into(),
                    message: "the file is empty: no header".into(),
                },
            }]),
            (_, false) => Err(self.problems),
        }
    }
}

/// Reads a replay file's text. Blank lines are skipped; every other line is a header (line
/// 1 only) or a sample. A bad sample is left out (its time does not count for the order of
/// the next ones); a bad header leaves the replay without one.
pub fn parse_replay(text: &str) -> ParsedReplay {
    let mut parsed = ParsedReplay::default();
    let mut previous_time_s = None;
    let mut first = true;
    for (index, line) in text.lines().enumerate() {
        let number = index + 1;
        if line.trim().is_empty() {
            continue;
        }
        let is_first = std::mem::replace(&mut first, false);
        let outcome = parse_line(line, is_first, parsed.header.as_ref(), previous_time_s);
        match outcome {
            Ok(Line::Header(header)) => parsed.header = Some(*header),
            Ok(Line::Sample(sample)) => {
                previous_time_s = Some(sample.time_s);
                parsed.samples.push(sample);
            }
            Err((problem, sample)) => {
                parsed.problems.push(LineError {
                    line: number,
                    problem,
                });
                // A sample before a missing header is still played.
                if let Some(sample) = sample {
                    previous_time_s = Some(sample.time_s);
                    parsed.samples.push(*sample);
                }
            }
        }
    }
    parsed
}

enum Line {
    Header(Box<ReplayHeader>),
    Sample(Sample),
}

/// One line: a header or a sample, or the problem (with the sample when the problem is
/// only that the header is missing).
fn parse_line(
    line: &str,
    is_first: bool,
    header: Option<&ReplayHeader>,
    previous_time_s: Option<f64>,
) -> Result<Line, (LineProblem, Option<Box<Sample>>)> {
    let value: Value = serde_json::from_str(line)
        .map_err(|error| (LineProblem::Syntax(error.to_string()), None))?;
    let Value::Object(object) = &value else {
        return Err((LineProblem::NotAnObject(kind_of(&value)), None));
    };
    if let Some(format) = object.get("format") {
        if !is_first {
            return Err((LineProblem::SecondHeader, None));
        }
        if format.as_str() != Some(REPLAY_FORMAT) {
            return Err((
                LineProblem::WrongFormat {
                    found: format
                        .as_str()
                        .map_or_else(|| format.to_string(), str::to_owned),
                },
                None,
            ));
        }
        let version = object.get("version");
        if version.and_then(Value::as_u64) != Some(u64::from(REPLAY_VERSION)) {
            return Err((
                LineProblem::UnsupportedVersion {
                    found: version.map_or_else(|| "(missing)".to_owned(), Value::to_string),
                },
                None,
            ));
        }
        let header: ReplayHeader = typed(value).map_err(|problem| (problem, None))?;
        header
            .validate()
            .map_err(|problem| (LineProblem::Value(problem), None))?;
        return Ok(Line::Header(Box::new(header)));
    }
    let sample: Sample = typed(value).map_err(|problem| (problem, None))?;
    sample
        .validate(header, previous_time_s)
        .map_err(|problem| (LineProblem::Value(problem), None))?;
    if is_first {
        return Err((LineProblem::MissingHeader, Some(Box::new(sample))));
    }
    Ok(Line::Sample(sample))
}

/// A JSON value as a typed record, errors naming the key path.
fn typed<T: DeserializeOwned>(value: Value) -> Result<T, LineProblem> {
    serde_path_to_error::deserialize(value).map_err(|error| {
        let path = error.path().to_string();
        LineProblem::Schema {
            path,
            message: error.into_inner().to_string(),
        }
    })
}

fn kind_of(value: &Value) -> &'static str {
    match value {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

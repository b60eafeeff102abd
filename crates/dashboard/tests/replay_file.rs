//! The replay file: exact round trips, and every kind of bad line named with its number
//! and problem while the sound lines are kept.

mod support;

use rtdas_dashboard::{
    header_line, parse_replay, sample_line, write_replay, LineProblem, ParsedReplay, Replay,
};

/// The mountain road's replay: its header line and its first sample lines.
fn lines(replay: &Replay, samples: usize) -> Vec<String> {
    let mut lines = vec![header_line(&replay.header)];
    lines.extend(replay.samples[..samples].iter().map(sample_line));
    lines
}

#[test]
fn a_written_replay_reads_back_exactly() {
    let replay = support::mountain_road_replay();
    let text = write_replay(&replay);
    assert_eq!(text.lines().count(), replay.samples.len() + 1);
    let parsed = parse_replay(&text);
    assert_eq!(parsed.problems, Vec::new());
    assert_eq!(parsed, ParsedReplay::from(replay.clone()));
    // And the read replay writes the same text again.
    let again = parsed.into_replay().expect("no bad line");
    assert_eq!(write_replay(&again), text);
    // Blank lines (a trailing newline, CRLF endings) change nothing.
    let spaced = text.replace('\n', "\r\n\r\n");
    assert_eq!(parse_replay(&spaced), ParsedReplay::from(replay));
}

/// One bad line `bad` put at line `at` (1-based) of a replay of five lines (header and
/// four samples): the problem must name that line and contain `expected`; the other lines
/// are kept (`samples_kept` samples).
fn check(name: &str, at: usize, bad: &str, expected: &str, samples_kept: usize, header_kept: bool) {
    let replay = support::mountain_road_replay();
    let mut text_lines = lines(&replay, 4);
    text_lines[at - 1] = bad.to_owned();
    let parsed = parse_replay(&text_lines.join("\n"));
    assert_eq!(parsed.problems.len(), 1, "{name}: {:?}", parsed.problems);
    let problem = &parsed.problems[0];
    let message = problem.to_string();
    assert_eq!(problem.line, at, "{name}: {message}");
    assert!(
        message.starts_with(&format!("line {at}: ")) && message.contains(expected),
        "{name}: {message:?} does not say {expected:?}"
    );
    assert_eq!(parsed.samples.len(), samples_kept, "{name}: samples kept");
    assert_eq!(parsed.header.is_some(), header_kept, "{name}: header kept");
}

#[test]
fn every_kind_of_bad_line_is_named_with_its_number() {
    let replay = support::mountain_road_replay();
    let header = serde_json::to_value(&replay.header).expect("header");
    let sample = serde_json::to_value(&replay.samples[2]).expect("sample");
    let edited = |value: &serde_json::Value, pointer: &str, new: serde_json::Value| {
        let mut value = value.clone();
        *value
            .pointer_mut(pointer)
            .unwrap_or_else(|| panic!("{pointer}")) = new;
        value.to_string()
    };
    let removed = |value: &serde_json::Value, key: &str| {
        let mut value = value.clone();
        value.as_object_mut().expect("object").remove(key);
        value.to_string()
    };
    use serde_json::json;
    // A release cue, timed as the sample it replaces (line 3).
    let release_sample = replay
        .samples
        .iter()
        .find(|s| matches!(s.advisory, rtdas_advisor::Advisory::ReleaseGas(_)))
        .expect("a release cue on the mountain road");
    let release = edited(
        &serde_json::to_value(release_sample).expect("sample"),
        "/time_s",
        json!(replay.samples[1].time_s),
    );
    let release: serde_json::Value = serde_json::from_str(&release).expect("json");
    let advisory_without_due = {
        let mut value = release.clone();
        value["advisory"]
            .as_object_mut()
            .expect("advisory")
            .remove("due");
        value.to_string()
    };
    let cases: Vec<(&str, usize, String, &str, usize, bool)> = vec![
        (
            "truncated JSON",
            3,
            r#"{"time_s": 0.2, "offset"#.into(),
            "not JSON: EOF while parsing",
            3,
            true,
        ),
        (
            "garbage",
            4,
            "ZZZ".into(),
            "not JSON: expected value at line 1 column 1",
            3,
            true,
        ),
        (
            "an array",
            2,
            "[1, 2]".into(),
            "expected a JSON object, found an array",
            3,
            true,
        ),
        (
            "a sample first",
            1,
            serde_json::to_string(&replay.samples[0]).expect("sample"),
            "the first line must be the header",
            5,
            false,
        ),
        (
            "a second header",
            3,
            header.to_string(),
            "a second header",
            3,
            true,
        ),
        (
            "another format",
            1,
            edited(&header, "/format", json!("rtdas-horizon")),
            "format \"rtdas-horizon\" is not \"rtdas-replay\"",
            4,
            false,
        ),
        (
            "version 2",
            1,
            edited(&header, "/version", json!(2)),
            "version 2 is not supported",
            4,
            false,
        ),
        (
            "no version",
            1,
            removed(&header, "version"),
            "version (missing) is not supported",
            4,
            false,
        ),
        (
            "header without length",
            1,
            removed(&header, "length_m"),
            "missing field `length_m`",
            4,
            false,
        ),
        (
            "unknown header key",
            1,
            edited(&header, "/label", json!("x")).replacen('{', r#"{"colour":"red","#, 1),
            "unknown field `colour`",
            4,
            false,
        ),
        (
            "zero length",
            1,
            edited(&header, "/length_m", json!(0.0)),
            "length_m = 0: not a finite length above 0",
            4,
            false,
        ),
        (
            "profile backwards",
            1,
            edited(&header, "/profile/1/offset_m", json!(-5.0)),
            "profile[1].offset_m = -5: outside the route",
            4,
            false,
        ),
        (
            "critical kind unknown",
            1,
            edited(&header, "/critical_points/0/kind", json!("moose")),
            "critical_points[0].kind: unknown variant `moose`",
            4,
            false,
        ),
        (
            "sample without speed",
            3,
            removed(&sample, "speed_mps"),
            "missing field `speed_mps`",
            3,
            true,
        ),
        (
            "speed as text",
            3,
            edited(&sample, "/speed_mps", json!("fast")),
            "speed_mps: invalid type: string \"fast\", expected f64",
            3,
            true,
        ),
        (
            "negative speed",
            3,
            edited(&sample, "/speed_mps", json!(-1.0)),
            "speed_mps = -1: not a finite speed of at least 0",
            3,
            true,
        ),
        (
            "offset past the end",
            3,
            edited(&sample, "/offset_m", json!(99999.0)),
            "offset_m = 99999: outside the route (0 to length_m)",
            3,
            true,
        ),
        (
            "time backwards",
            4,
            edited(&sample, "/time_s", json!(0.0)),
            "time_s = 0: earlier than the previous sample's 0.1 s",
            3,
            true,
        ),
        (
            "advisory of no type",
            3,
            removed(
                &serde_json::from_str(&edited(&sample, "/advisory/type", json!(null)))
                    .expect("json"),
                "advisory",
            ),
            "missing field `advisory`",
            3,
            true,
        ),
        (
            "unknown advisory type",
            3,
            edited(&sample, "/advisory/type", json!("honk")),
            "advisory.type: unknown variant `honk`, expected one of `release_gas`",
            3,
            true,
        ),
        (
            "release without due",
            3,
            advisory_without_due,
            "missing field `due`",
            3,
            true,
        ),
        (
            "critical kind of a cue",
            3,
            edited(&release, "/advisory/critical_kind", json!("moose")),
            "unknown variant `moose`",
            3,
            true,
        ),
    ];
    for (name, at, bad, expected, samples_kept, header_kept) in &cases {
        check(name, *at, bad, expected, *samples_kept, *header_kept);
    }
    // The line numbers count blank lines too.
    let text = format!("{}\n\n\nnot json\n", lines(&replay, 1).join("\n"));
    let parsed = parse_replay(&text);
    assert_eq!(parsed.problems[0].line, 5, "{:?}", parsed.problems);
    assert!(matches!(parsed.problems[0].problem, LineProblem::Syntax(_)));
}

#[test]
fn a_file_of_bad_lines_only_is_all_problems_and_no_samples() {
    let parsed = parse_replay("one\ntwo\n{}\n");
    let lines: Vec<usize> = parsed.problems.iter().map(|problem| problem.line).collect();
    assert_eq!(lines, [1, 2, 3]);
    assert_eq!(
        parsed.problems[2].to_string(),
        "line 3: .: missing field `time_s`"
    );
    assert!(parsed.header.is_none() && parsed.samples.is_empty());
    assert!(parse_replay("").into_replay().is_err());
}

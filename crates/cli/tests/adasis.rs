//! `rtdas adasis decode` end to end: the spec's check vectors (§2.8) in both byte orders,
//! from a file and from standard input, and the errors a person sees.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

use serde_json::{json, Value};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Runs `rtdas` with `stdin` as standard input.
fn rtdas(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_rtdas"))
        .args(args)
        .current_dir(repo())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("run rtdas");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
        .expect("write stdin");
    child.wait_with_output().expect("rtdas output")
}

fn json_lines(output: &Output) -> Vec<Value> {
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .map(|line| serde_json::from_str(line).expect("each line is JSON"))
        .collect()
}

/// The POSITION check vector: offset 100, cyc 2, path 8, probability 30/30, age 30 (150 ms),
/// confidence 1, lane 2, speed raw 164 (20 m/s), heading 0.
fn position_vector() -> Value {
    json!({
        "message_type": "position", "offset_m": 100, "cyc_cnt": 2, "path_idx": {"path": 8},
        "position_index": 0, "position_probability_percent": 100.0, "position_age_ms": 150.0,
        "position_confidence": 1, "current_lane": "single_lane_road", "speed_mps": 20.0,
        "relative_heading_deg": 0.0,
    })
}

/// The PROFILE SHORT check vector: offset 1234, cyc 1, path 8, curvature, distance1 50,
/// value0 511, value1 650.
fn profile_vector() -> Value {
    json!({
        "message_type": "profile_short", "offset_m": 1234, "cyc_cnt": 1, "path_idx": 8,
        "profile_type": "curvature", "control_point": false, "retr": false, "update": false,
        "accuracy": 0, "distance1_m": 50, "value0": 511, "value1": 650,
    })
}

/// `record` without the frame's origin keys, and those keys apart.
fn message_of(record: &Value) -> (Value, Value) {
    let mut message = record.clone();
    let fields = message.as_object_mut().expect("object");
    let origin: serde_json::Map<String, Value> = ["line", "timestamp_s", "interface", "can_id"]
        .iter()
        .filter_map(|key| fields.remove(*key).map(|value| ((*key).to_owned(), value)))
        .collect();
    (message, Value::Object(origin))
}

struct Case {
    byte_order: &'static str,
    log: &'static str,
}

fn check(case: &Case) {
    let output = rtdas(
        &["adasis", "decode", "-", "--byte-order", case.byte_order],
        case.log,
    );
    assert!(
        output.status.success(),
        "{}: {}",
        case.byte_order,
        String::from_utf8_lossy(&output.stderr)
    );
    let records = json_lines(&output);
    assert_eq!(records.len(), 2, "{}", case.byte_order);
    let (position, origin) = message_of(&records[0]);
    assert_eq!(position, position_vector(), "{}", case.byte_order);
    assert_eq!(
        origin,
        json!({"line": 1, "timestamp_s": 1765670400.1, "interface": "can0", "can_id": "3A0"})
    );
    let (profile, origin) = message_of(&records[1]);
    assert_eq!(profile, profile_vector(), "{}", case.byte_order);
    assert_eq!(origin["line"], json!(3), "the comment line counts");
    assert_eq!(origin["can_id"], json!("18F0F69F"));
}

#[test]
fn the_check_vectors_decode_in_both_byte_orders() {
    let cases = [
        Case {
            byte_order: "motorola",
            log: "(1765670400.100000) can0 3A0#2064883C1E14A400\n# comment\n\
                  (1765670400.200000) can0 18F0F69F#84D248080327FE8A\n",
        },
        Case {
            byte_order: "intel",
            log: "(1765670400.100000) can0 3A0#00A4141E3C886420\n# comment\n\
                  (1765670400.200000) can0 18F0F69F#8AFE27030848D284\n",
        },
    ];
    for case in &cases {
        check(case);
    }
}

#[test]
fn the_bundled_sample_log_decodes_frame_by_frame() {
    let output = rtdas(
        &["adasis", "decode", "test-data/candump/adasis-sample.log"],
        "",
    );
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let records = json_lines(&output);
    let lines = std::fs::read_to_string(repo().join("test-data/candump/adasis-sample.log"))
        .expect("sample log")
        .lines()
        .count();
    assert_eq!(records.len(), lines);
    let types: Vec<&str> = records
        .iter()
        .map(|record| record["message_type"].as_str().expect("message_type"))
        .collect();
    assert!(
        types.contains(&"position") && types.contains(&"profile_short"),
        "{types:?}"
    );
}

#[test]
fn an_id_filter_keeps_only_the_named_ids() {
    let log = "(1.000000) can0 3A0#2064883C1E14A400\n(2.000000) can0 123#0102030405060708\n";
    let output = rtdas(&["adasis", "decode", "-", "--id", "3a0"], log);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert_eq!(json_lines(&output).len(), 1);
}

struct ErrorCase {
    args: &'static [&'static str],
    log: &'static str,
    /// Standard output lines expected before the failure.
    records: usize,
    stderr: &'static str,
}

#[test]
fn bad_input_is_named_by_line_column_and_value() {
    let cases = [
        ErrorCase {
            args: &["adasis", "decode", "-"],
            log: "(1.000000) can0 3A0#2064883C1E14A400\ncan0 3A0#20G0\n",
            records: 1,
            stderr: "error: in standard input: line 2, column 10: data \"20G0\" is not hexadecimal",
        },
        ErrorCase {
            args: &["adasis", "decode", "-"],
            log: "(1.000000) can0 3A0#2064883C1E14A4\n(2.000000) can0 3A0#E064883C1E14A400\n",
            records: 2,
            stderr: "error: 2 of 2 frames in standard input are not valid ADASIS v2 messages",
        },
        ErrorCase {
            args: &["adasis", "decode", "-", "--id", "3ZZ"],
            log: "",
            records: 0,
            stderr: "error: --id \"3ZZ\" is not a CAN id in hex (0 to 1FFFFFFF)",
        },
        ErrorCase {
            args: &["adasis", "decode", "no/such.log"],
            log: "",
            records: 0,
            stderr: "error: cannot read candump log no/such.log",
        },
    ];
    for case in &cases {
        let output = rtdas(case.args, case.log);
        assert!(!output.status.success(), "{:?} succeeded", case.args);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.starts_with(case.stderr), "{:?}: {stderr}", case.args);
        assert_eq!(json_lines(&output).len(), case.records, "{:?}", case.args);
    }
    let output = rtdas(
        &["adasis", "decode", "-"],
        "(1.000000) can0 3A0#2064883C1E14A4\n(2.000000) can0 3A0#E064883C1E14A400\n",
    );
    let records = json_lines(&output);
    assert_eq!(
        records[0]["error"],
        json!("an ADASIS v2 frame carries 8 data bytes, this one 7")
    );
    assert_eq!(
        records[1]["error"],
        json!("message_type = 7: reserved, not decoded")
    );
    assert_eq!(records[1]["data"], json!("E064883C1E14A400"));
}

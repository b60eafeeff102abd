//! `rtdas advise --dbc FILE --speed-signal MESSAGE.SIGNAL --speed-unit UNIT` on a DBC whose
//! speed signal has no unit string and lists value codes (`VAL_`,
//! `test-data/dbc/coded-speed.dbc`): the unit given on the command line, the coded raw
//! values kept out of the advice even where they would pass as speeds.

use serde_json::Value;

#[path = "support/advise_log.rs"]
mod advise_log;
mod support;

use advise_log::{advise_with, sample_then, succeeded};

const DBC: &str = "test-data/dbc/coded-speed.dbc";
const SIGNAL: &str = "BrakeModuleSpeed.Speed";

#[test]
fn a_signal_without_a_unit_needs_speed_unit() {
    let output = advise_with(DBC, SIGNAL, &[], "");
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.starts_with(
            "error: test-data/dbc/coded-speed.dbc: signal BrakeModuleSpeed.Speed (message id \
             322, 2 bytes): unit \"\" is not a speed unit rtdas converts (km/h, kph, m/s or mph, \
             any case); where the DBC lacks the signal's unit, give it with --speed-unit"
        ),
        "{stderr}"
    );
}

#[test]
fn value_codes_are_not_used_as_speeds() {
    // 50 km/h (200 = 0xC8), the two codes (1023 = 0x3FF, 1022 = 0x3FE; as speeds 255.75 and
    // 255.5 km/h, plausible), then 50 km/h again; little-endian bytes.
    let log = sample_then(
        "(1765670400.030000) can0 322#C800\n\
         (1765670400.040000) can0 322#FF03\n\
         (1765670400.050000) can0 322#FE03\n\
         (1765670400.060000) can0 322#C800\n",
    );
    let output = succeeded(advise_with(
        DBC,
        SIGNAL,
        &["--speed-unit", "km/h", "--diagnostics"],
        &log,
    ));
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    let mut lines = stderr.lines();
    for (line, frame, raw, description) in [
        (4, "322#FF03", 1023, "Not available"),
        (5, "322#FE03", 1022, "Error"),
    ] {
        assert_eq!(
            lines.next(),
            Some(
                format!(
                    "warning: line {line} of standard input: frame {frame}: {SIGNAL}: raw \
                     value {raw} is the DBC's code \"{description}\" (VAL_), not a speed; \
                     sample not used"
                )
                .as_str()
            ),
            "{stderr}"
        );
    }
    let speed: Value =
        serde_json::from_str(lines.next().expect("the speed diagnostics")).expect("JSON");
    assert_eq!(speed["speed_signal"], SIGNAL);
    assert_eq!(speed["can_id"], "322");
    assert_eq!(
        (
            speed["frames"].as_u64(),
            speed["used"].as_u64(),
            speed["not_used"].as_u64()
        ),
        (Some(4), Some(2), Some(2)),
        "{speed}"
    );
    // The unit in another spelling (any case, `kph`) reads the same.
    let as_kph = succeeded(advise_with(
        DBC,
        SIGNAL,
        &["--speed-unit", "KPH", "--diagnostics"],
        &log,
    ));
    assert_eq!(String::from_utf8_lossy(&as_kph.stderr), stderr);
}

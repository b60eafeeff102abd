//! `rtdas advise --dbc FILE --speed-signal MESSAGE.SIGNAL` end to end: the vehicle's own
//! speed from frames of its bus interleaved with the ADASIS frames (written here, from
//! `test-data/dbc/vehicle.dbc`'s layouts), the advice given at that speed rather than
//! POSITION's 0.2 m/s steps, and the errors and warnings a person sees.

use std::path::PathBuf;

use serde_json::Value;

#[path = "support/advise_log.rs"]
mod advise_log;
mod support;

use advise_log::{advise_with, json_lines, line_at, sample_then, succeeded, timestamp_us, VEHICLE};
use support::{repo, rtdas_with_stdin as rtdas};

const DBC: &str = "test-data/dbc/vehicle.dbc";
const HORIZON: &str = "test-data/horizons/mountain-road.json";
/// The wheel speed of the frames below: 5000 x 0.01 km/h = 50 km/h, in m/s.
const WHEEL_MPS: f64 = 50.0 / 3.6;

/// A file of this test in the temporary folder, removed when dropped.
struct TempFile(PathBuf);

impl TempFile {
    fn new(name: &str) -> Self {
        TempFile(std::env::temp_dir().join(format!("rtdas-{}-{name}", std::process::id())))
    }

    fn path(&self) -> &str {
        self.0.to_str().expect("utf-8 temp path")
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

/// `log` with a speed frame `frame` (`ID#DATA`) every `period_us` from its first frame's
/// time, each before the first ADASIS frame that is not earlier.
fn interleave(log: &str, frame: &str, period_us: u64) -> String {
    let mut out = String::new();
    let mut next_us: Option<u64> = None;
    for line in log.lines() {
        let at_us = timestamp_us(line);
        let mut speed_us = next_us.unwrap_or(at_us);
        while speed_us <= at_us {
            out.push_str(&line_at(speed_us, frame));
            speed_us += period_us;
        }
        next_us = Some(speed_us);
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// The speed frames of 50 km/h in each of the DBC's layouts that can carry it exactly.
/// (signal, frame)
const SPEED_FRAMES: [(&str, &str); 3] = [
    // 0|16@1+ (0.01,0) "km/h": 5000 = 0x1388, least significant byte first.
    ("VehicleSpeed.Speed", "1F0#8813000000000000"),
    // 7|16@0+ (0.01,0) "KPH": 0x1388, most significant byte first; the message's other
    // signals 0.
    ("WheelSpeedMotorola.SpeedKph", "2A0#1388000000000000"),
    // 29-bit 18FEF100, 8|16@1+ (1/256,0) "km/h": 50 x 256 = 12800 = 0x3200 in bytes 1-2.
    ("CCVS.WheelBasedVehicleSpeed", "18FEF100#FF0032FFFFFFFFFF"),
];

/// Where the plan's profile last drops below `speed_mps` before `before_m`, by linear
/// interpolation of the square of the speed (the advisor's rule), m.
fn profile_crossing(profile: &[(f64, f64)], speed_mps: f64, before_m: f64) -> Option<f64> {
    let mut found = None;
    for pair in profile.windows(2) {
        let ((x0, v0), (x1, v1)) = (pair[0], pair[1]);
        if x1 > before_m {
            break;
        }
        if v0 >= speed_mps && v1 < speed_mps {
            let (u0, u1) = (v0 * v0, v1 * v1);
            found = Some(x0 + (speed_mps * speed_mps - u0) / (u1 - u0) * (x1 - x0));
        }
    }
    found
}

/// The first release point announced per critical point: (critical m, release m).
fn first_releases(advisories: &[Value]) -> Vec<(f64, f64)> {
    let mut releases: Vec<(f64, f64)> = Vec::new();
    for advisory in advisories.iter().filter(|a| a["type"] == "release_gas") {
        let critical_m = advisory["critical_path_offset_m"]
            .as_f64()
            .expect("critical");
        if releases.iter().all(|&(known_m, _)| known_m != critical_m) {
            let release_m = advisory["release_path_offset_m"].as_f64().expect("release");
            releases.push((critical_m, release_m));
        }
    }
    releases
}

#[test]
fn advice_uses_the_wheel_speed_of_the_dbc_signal() {
    // A drive at a constant 50 km/h: POSITION carries it as 13.8 m/s (0.2 m/s steps), the
    // wheel speed frames as 13.888.. m/s.
    let encoded = TempFile::new("speed-drive.log");
    succeeded(rtdas(
        &[
            "adasis",
            "encode",
            "--horizon",
            HORIZON,
            "--speed-kmh",
            "50",
            "--out",
            encoded.path(),
        ],
        "",
    ));
    let log = std::fs::read_to_string(&encoded.0).expect("read the encoded log");
    let by_position = json_lines(&succeeded(rtdas(
        &["advise", "--candump", encoded.path(), "--vehicle", VEHICLE],
        "",
    )));
    let mut by_wheel: Vec<Vec<Value>> = Vec::new();
    for (signal, frame) in SPEED_FRAMES {
        // 50 Hz, as wheel speeds are commonly sent.
        let with_speed = TempFile::new(&format!("speed-{signal}.log"));
        std::fs::write(&with_speed.0, interleave(&log, frame, 20_000)).expect("write log");
        let args = [
            "advise",
            "--candump",
            with_speed.path(),
            "--vehicle",
            VEHICLE,
            "--dbc",
            DBC,
            "--speed-signal",
            signal,
            "--id",
            "361,362,250,251,255,252",
        ];
        by_wheel.push(json_lines(&succeeded(rtdas(&args, ""))));
    }
    // Intel, Motorola and the 29-bit J1939 message give the same advice.
    assert_eq!(by_wheel[0], by_wheel[1], "{}", SPEED_FRAMES[1].0);
    assert_eq!(by_wheel[0], by_wheel[2], "{}", SPEED_FRAMES[2].0);
    let by_wheel = &by_wheel[0];
    // Every advisory with a speed says the wheel's, none POSITION's.
    let speeds = |advisories: &[Value]| -> Vec<f64> {
        advisories
            .iter()
            .filter_map(|advisory| advisory["speed_mps"].as_f64())
            .collect()
    };
    let wheel_speeds = speeds(by_wheel);
    assert!(
        wheel_speeds.len() > 1000,
        "{} advisories",
        wheel_speeds.len()
    );
    assert!(
        wheel_speeds
            .iter()
            .all(|&speed| (speed - WHEEL_MPS).abs() < 1e-9),
        "{wheel_speeds:?}"
    );
    assert!(speeds(&by_position).iter().all(|&speed| speed == 13.8));
    // A countdown is still updated at the POSITION rate (10 Hz), not at each speed frame.
    assert!(
        by_wheel.len() <= by_position.len() * 11 / 10,
        "{} advisories with the wheel speed, {} without",
        by_wheel.len(),
        by_position.len()
    );
    // The faster wheel speed moves each release point back by what the plan's profile
    // implies for 13.8 -> 13.889 m/s: where the profile crosses both speeds on the way to
    // the critical point, the advice's release moved by the same distance to 0.1 m (the
    // reconstructed road's quantised curvature and slope shift both alike).
    let plan = succeeded(rtdas(
        &[
            "plan",
            "--horizon",
            HORIZON,
            "--vehicle",
            VEHICLE,
            "--format",
            "json",
        ],
        "",
    ));
    let plan: Value = serde_json::from_slice(&plan.stdout).expect("plan json");
    let profile: Vec<(f64, f64)> = plan["profile"]
        .as_array()
        .expect("profile")
        .iter()
        .map(|point| {
            let offset_m = point["offset_m"].as_f64().expect("offset");
            (offset_m, point["speed_mps"].as_f64().expect("speed"))
        })
        .collect();
    let wheel_releases = first_releases(by_wheel);
    let mut checked = 0;
    for (critical_m, position_release_m) in first_releases(&by_position) {
        let Some(&(_, wheel_release_m)) = wheel_releases.iter().find(|r| r.0 == critical_m) else {
            continue;
        };
        let (Some(plan_position_m), Some(plan_wheel_m)) = (
            profile_crossing(&profile, 13.8, critical_m),
            profile_crossing(&profile, WHEEL_MPS, critical_m),
        ) else {
            continue;
        };
        if (plan_position_m - position_release_m).abs() > 2.0 {
            continue; // not the same stretch of the profile
        }
        checked += 1;
        let moved_m = wheel_release_m - position_release_m;
        let implied_m = plan_wheel_m - plan_position_m;
        assert!(
            implied_m < -0.3 && (moved_m - implied_m).abs() <= 0.1,
            "critical point at {critical_m} m: the release moved {moved_m:.3} m, the profile \
             implies {implied_m:.3} m"
        );
    }
    assert!(checked >= 3, "{checked} release points checked");
}

/// `test-data/candump/adasis-sample.log` with a 2-byte `VehicleSpeed` frame (0x1388,
/// 50 km/h) 10 ms after each ADASIS frame.
fn sample_with_speed() -> String {
    let sample = std::fs::read_to_string(repo().join("test-data/candump/adasis-sample.log"))
        .expect("the sample log");
    sample
        .lines()
        .map(|line| {
            format!(
                "{line}\n{}",
                line_at(timestamp_us(line) + 10_000, "1F0#8813")
            )
        })
        .collect()
}

#[test]
fn speed_frames_are_not_fed_to_the_adasis_decoder_and_pass_the_id_filter() {
    let log = sample_with_speed();
    assert_eq!(log.lines().filter(|line| line.contains(" 1F0#")).count(), 7);
    for ids in [None, Some("3A0")] {
        let mut extra = vec!["--diagnostics"];
        extra.extend(ids.iter().flat_map(|ids| ["--id", ids]));
        let output = advise_with(DBC, "VehicleSpeed.Speed", &extra, &log);
        let stderr = String::from_utf8_lossy(&succeeded(output).stderr).into_owned();
        let lines: Vec<Value> = stderr
            .lines()
            .map(|line| serde_json::from_str(line).expect("diagnostics are JSON"))
            .collect();
        let [speed, reconstructor] = &lines[..] else {
            panic!("{ids:?}: {stderr}");
        };
        assert_eq!(speed["speed_signal"], "VehicleSpeed.Speed");
        assert_eq!(speed["can_id"], "1F0");
        assert_eq!(
            (speed["frames"].as_u64(), speed["used"].as_u64()),
            (Some(7), Some(7))
        );
        // The reconstructor saw the 7 ADASIS frames and nothing else.
        assert_eq!(reconstructor["frames"], 7, "{ids:?}");
        assert_eq!(reconstructor["decode_errors"]["unsupported_type"], 0);
        assert_eq!(reconstructor["decode_errors"]["invalid_code"], 0);
    }
}

#[test]
fn bad_speed_frames_name_the_line_the_frame_and_the_value() {
    let advise = |signal: &str, log: &str| advise_with(DBC, signal, &[], log);
    // A 1-byte frame of a 2-byte signal stops the run.
    let output = advise(
        "VehicleSpeed.Speed",
        &sample_then("(1765670400.030000) can0 1F0#88\n"),
    );
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.starts_with(
            "error: line 3 of standard input: frame 1F0#88: VehicleSpeed.Speed: the frame \
             carries 1 of the 2 data bytes the signal needs, so the DBC does not describe this bus"
        ),
        "{stderr}"
    );
    // A negative speed (signed Motorola m/s, 0xFC18 = -1000 x 0.001 = -1 m/s) is not used,
    // said on standard error, and the run goes on; 0xFFFF (-0.001 m/s) is standstill.
    let output = advise(
        "WheelSpeedMotorola.SpeedSigned",
        &sample_then(
            "(1765670400.030000) can0 2A0#0000FC1800000000\n\
             (1765670400.031000) can0 2A0#0000FFFF00000000\n",
        ),
    );
    let stderr = String::from_utf8_lossy(&succeeded(output).stderr).into_owned();
    assert_eq!(
        stderr,
        "warning: line 3 of standard input: frame 2A0#0000FC1800000000: \
         WheelSpeedMotorola.SpeedSigned: decoded speed -1 m/s (-1.000 m/s) is negative \
         (below -0.1 m/s); sample not used\n"
    );
    // Above any road speed (0xFFFF x 0.01 km/h = 655.35 km/h, a typical "not available").
    let output = advise(
        "VehicleSpeed.Speed",
        &sample_then("(1765670400.030000) can0 1F0#FFFF\n"),
    );
    let stderr = String::from_utf8_lossy(&succeeded(output).stderr).into_owned();
    assert!(
        stderr.starts_with(
            "warning: line 3 of standard input: frame 1F0#FFFF: VehicleSpeed.Speed: decoded \
             speed 655.35 km/h (182.042 m/s) is above 100 m/s"
        ),
        "{stderr}"
    );
}

#[test]
fn a_speed_signal_that_stops_is_reported_and_the_advice_goes_on() {
    // A POSITION every 100 ms for 4 s, a speed frame 30 ms after each of the first 5 and
    // of the last 10: the quiet spell is reported at the first frame after 0.43 + 2 s
    // (2.5 s, 2.07 s after the last sample) and ends at 3.03 s, 2.6 s after it.
    let start_us = 1_765_670_400_000_000;
    let mut log = String::new();
    for step in 0..40u64 {
        let at_us = start_us + step * 100_000;
        log.push_str(&line_at(at_us, "3A0#2000083C0A0E8600"));
        if !(5..30).contains(&step) {
            log.push_str(&line_at(at_us + 30_000, "1F0#8813"));
        }
    }
    let output = advise_with(DBC, "VehicleSpeed.Speed", &[], &log);
    let stderr = String::from_utf8_lossy(&succeeded(output).stderr).into_owned();
    assert_eq!(
        stderr,
        "warning: speed signal VehicleSpeed.Speed (message id 1F0): no usable sample for 2.1 s; \
         the advice uses POSITION's speed (0.2 m/s steps) until one comes\n\
         speed signal VehicleSpeed.Speed: samples again after 2.6 s\n"
    );
}

#[test]
fn dbc_and_signal_errors_say_what_to_change() {
    let unparsable = TempFile::new("broken.dbc");
    std::fs::write(
        &unparsable.0,
        "VERSION \"\"\n\nBO_ 496 VehicleSpeed 8 ESP\n",
    )
    .expect("write");
    let broken = format!("cannot parse DBC file {}:", unparsable.path());
    // (DBC file, signal, more options, the error)
    let cases: [(&str, &str, &[&str], &str); 10] = [
        (unparsable.path(), "VehicleSpeed.Speed", &[], &broken),
        (
            DBC,
            "VehicleSped.Speed",
            &[],
            "test-data/dbc/vehicle.dbc has no message \"VehicleSped\"; closest messages: \
             VehicleSpeed, ",
        ),
        (
            DBC,
            "VehicleSpeed.Sped",
            &[],
            "test-data/dbc/vehicle.dbc: message VehicleSpeed has no signal \"Sped\"; closest \
             signals: Speed, Counter, Checksum",
        ),
        (
            DBC,
            "Truncated.Speed",
            &[],
            "test-data/dbc/vehicle.dbc: signal Truncated.Speed (message id 320, 2 bytes): start \
             bit 8, 16 bits, Intel (little-endian, @1): the signal runs past the end of the \
             2-byte frame (it needs 3 bytes)",
        ),
        (
            DBC,
            "Odometer.Distance",
            &[],
            "test-data/dbc/vehicle.dbc: signal Odometer.Distance (message id 321, 4 bytes): unit \
             \"km\" is not a speed unit rtdas converts (km/h, kph, m/s or mph, any case); where \
             the DBC lacks the signal's unit, give it with --speed-unit",
        ),
        (
            DBC,
            "VehicleSpeed.Speed",
            &["--speed-unit", "mph"],
            "test-data/dbc/vehicle.dbc: signal VehicleSpeed.Speed (message id 1F0, 8 bytes): the \
             DBC gives its unit as \"km/h\", and --speed-unit says mph; leave --speed-unit out, \
             or correct the DBC",
        ),
        (
            DBC,
            "VehicleSpeed.Speed",
            &["--speed-unit", "furlongs"],
            "invalid value 'furlongs' for '--speed-unit <UNIT>': unit \"furlongs\" is not a \
             speed unit rtdas converts (km/h, kph, m/s or mph, any case)",
        ),
        (
            DBC,
            "Speed",
            &[],
            "--speed-signal \"Speed\" is not MESSAGE.SIGNAL (e.g. VehicleSpeed.Speed)",
        ),
        (
            "no/such.dbc",
            "VehicleSpeed.Speed",
            &[],
            "cannot read DBC file no/such.dbc",
        ),
        (
            DBC,
            "VehicleSpeed.Speed",
            &["--id", "3A0,1F0"],
            "--speed-signal VehicleSpeed.Speed: its message id 1F0 is also given with --id",
        ),
    ];
    for (dbc, signal, extra, expected) in cases {
        let output = advise_with(dbc, signal, extra, "");
        assert!(!output.status.success(), "{signal} {extra:?} succeeded");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(
            stderr.starts_with(&format!("error: {expected}")),
            "{signal} {extra:?}: {stderr}"
        );
        // The parse error carries can-dbc's position in the file.
        if dbc == unparsable.path() {
            assert!(stderr.contains("--> 3:"), "{stderr}");
        }
    }
    // --speed-signal needs --dbc (and the reverse).
    for extra in [["--speed-signal", "VehicleSpeed.Speed"], ["--dbc", DBC]] {
        let mut args = vec!["advise", "--candump", "-", "--vehicle", VEHICLE];
        args.extend(extra);
        let output = rtdas(&args, "");
        assert!(!output.status.success(), "{args:?} succeeded");
        assert!(
            String::from_utf8_lossy(&output.stderr)
                .contains("required arguments were not provided"),
            "{args:?}"
        );
    }
}

#[test]
fn a_windows_1252_dbc_file_is_read() {
    // Many DBC editors write Windows-1252: 0xB0 is the degree sign of this comment.
    let dbc = TempFile::new("cp1252.dbc");
    let mut text = std::fs::read(repo().join(DBC)).expect("the test DBC");
    text.extend_from_slice(b"CM_ SG_ 496 Counter \"Rolling counter, not \xB0C.\";\n");
    assert!(std::str::from_utf8(&text).is_err());
    std::fs::write(&dbc.0, &text).expect("write");
    let output = advise_with(
        dbc.path(),
        "VehicleSpeed.Speed",
        &["--diagnostics"],
        &sample_with_speed(),
    );
    let stderr = String::from_utf8_lossy(&succeeded(output).stderr).into_owned();
    assert!(stderr.contains("\"used\":7"), "{stderr}");
}

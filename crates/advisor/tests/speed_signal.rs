//! The vehicle speed signal: units from the DBC converted to m/s, and the samples that are
//! not used (value codes, negative beyond the tolerance, above any road speed, from a short
//! frame).

use rtdas_adasis::{ByteOrder, CanId};
use rtdas_advisor::{
    ShortFrame, SignalLayout, SignalSpec, SpeedFrameError, SpeedSignal, SpeedUnit, ValueCode,
    MAX_PLAUSIBLE_SPEED_MPS, NEGATIVE_TOLERANCE_MPS,
};

/// `0|16@1- (factor,0)` in `unit` on id 0x1F0.
fn signal(factor: f64, unit: SpeedUnit) -> SpeedSignal {
    let layout = SignalLayout::new(
        SignalSpec {
            start_bit: 0,
            length_bits: 16,
            byte_order: ByteOrder::Intel,
            signed: true,
            factor,
            offset: 0.0,
        },
        8,
    )
    .expect("layout");
    SpeedSignal::new(CanId::standard(0x1F0).expect("id"), layout, unit)
}

/// The two Intel bytes of a signed 16-bit raw value.
fn frame(raw: i16) -> [u8; 2] {
    raw.to_le_bytes()
}

#[test]
fn units_are_read_in_any_case_and_others_are_refused() {
    let cases = [
        ("km/h", Some(SpeedUnit::KilometresPerHour)),
        ("KM/H", Some(SpeedUnit::KilometresPerHour)),
        ("Km/h", Some(SpeedUnit::KilometresPerHour)),
        ("kph", Some(SpeedUnit::KilometresPerHour)),
        (" KPH ", Some(SpeedUnit::KilometresPerHour)),
        ("m/s", Some(SpeedUnit::MetresPerSecond)),
        ("M/S", Some(SpeedUnit::MetresPerSecond)),
        ("mph", Some(SpeedUnit::MilesPerHour)),
        ("MPH", Some(SpeedUnit::MilesPerHour)),
        ("", None),
        ("km", None),
        ("rpm", None),
        ("m/s2", None),
        ("kmh", None),
    ];
    for (text, expected) in cases {
        match (SpeedUnit::parse(text), expected) {
            (Ok(unit), Some(expected)) => assert_eq!(unit, expected, "{text:?}"),
            (Err(error), None) => {
                assert_eq!(error.unit, text);
                assert!(
                    error
                        .to_string()
                        .starts_with(&format!("unit \"{text}\" is not a speed unit")),
                    "{error}"
                );
            }
            (other, _) => panic!("{text:?}: {other:?}"),
        }
    }
}

#[test]
fn speeds_convert_to_metres_per_second() {
    // (factor, unit, raw, m/s): 36 km/h = 10 m/s; 0.01 km/h x 5000 = 50 km/h = 13.888.. m/s;
    // 1 mph = 1609.344 m / 3600 s = 0.44704 m/s exactly, so 100 mph = 44.704 m/s;
    // 0.1 m/s x 139 = 13.9 m/s.
    let cases = [
        (1.0, SpeedUnit::KilometresPerHour, 36, 10.0),
        (0.01, SpeedUnit::KilometresPerHour, 5000, 50.0 / 3.6),
        (1.0, SpeedUnit::MilesPerHour, 100, 44.704),
        (0.1, SpeedUnit::MetresPerSecond, 139, 13.9),
        (0.01, SpeedUnit::KilometresPerHour, 0, 0.0),
    ];
    for (factor, unit, raw, expected_mps) in cases {
        let speed_mps = signal(factor, unit)
            .speed_mps(&frame(raw))
            .expect("plausible");
        assert!(
            (speed_mps - expected_mps).abs() <= 1e-12,
            "{raw} x {factor} {unit}: {speed_mps} m/s, expected {expected_mps}"
        );
    }
}

#[test]
fn implausible_samples_are_refused_and_small_negatives_are_standstill() {
    let signal = signal(0.01, SpeedUnit::KilometresPerHour);
    // -0.30 km/h = -0.083 m/s: within the tolerance, standstill.
    assert_eq!(signal.speed_mps(&frame(-30)), Ok(0.0));
    // -0.40 km/h = -0.111 m/s: beyond it.
    let error = signal.speed_mps(&frame(-40)).expect_err("negative");
    let SpeedFrameError::Implausible {
        value, speed_mps, ..
    } = error
    else {
        panic!("{error:?}");
    };
    assert!((value + 0.4).abs() < 1e-12 && speed_mps < -NEGATIVE_TOLERANCE_MPS);
    assert!(
        error
            .to_string()
            .starts_with("decoded speed -0.4 km/h (-0.111"),
        "{error}"
    );
    assert!(
        error.to_string().ends_with("is negative (below -0.1 m/s)"),
        "{error}"
    );
    // 32767 x 0.01 km/h = 327.67 km/h = 91.0 m/s: fast, but a road speed.
    assert!(signal.speed_mps(&frame(i16::MAX)).is_ok());
    // 1 raw step of 4 m/s: 26 steps = 104 m/s is not.
    let coarse = self::signal(4.0, SpeedUnit::MetresPerSecond);
    assert_eq!(coarse.speed_mps(&frame(25)), Ok(MAX_PLAUSIBLE_SPEED_MPS));
    let error = coarse.speed_mps(&frame(26)).expect_err("too fast");
    assert!(
        error
            .to_string()
            .ends_with("above 100 m/s (360 km/h), not a road speed"),
        "{error}"
    );
    // A frame too short for the signal.
    assert_eq!(
        signal.speed_mps(&[0x10]),
        Err(SpeedFrameError::Short(ShortFrame {
            data_bytes: 1,
            bytes_needed: 2,
        }))
    );
}

#[test]
fn value_codes_are_not_speeds() {
    let code = |raw: i128, description: &str| ValueCode {
        raw,
        description: description.to_owned(),
    };
    // Signed raw values: -1 (all ones) and 0x7FFE, both inside the plausible range once
    // scaled (-0.01 km/h is standstill, 327.66 km/h a road speed) but listed as codes.
    let signal = signal(0.01, SpeedUnit::KilometresPerHour)
        .with_codes(vec![code(-1, "Not available"), code(0x7FFE, "Error")]);
    assert_eq!(signal.codes().len(), 2);
    for (raw, description) in [(-1_i16, "Not available"), (0x7FFE, "Error")] {
        let error = signal.speed_mps(&frame(raw)).expect_err("a code");
        assert_eq!(
            error,
            SpeedFrameError::Coded {
                raw: i128::from(raw),
                description: description.to_owned(),
            }
        );
        assert_eq!(
            error.to_string(),
            format!("raw value {raw} is the DBC's code \"{description}\" (VAL_), not a speed")
        );
    }
    // The values next to them are speeds, as without codes.
    let plain = self::signal(0.01, SpeedUnit::KilometresPerHour);
    for raw in [-2_i16, 0, 0x7FFD, i16::MAX] {
        assert_eq!(signal.speed_mps(&frame(raw)), plain.speed_mps(&frame(raw)));
    }
    // A short frame is reported as such, codes or not.
    assert!(matches!(
        signal.speed_mps(&[0xFF]),
        Err(SpeedFrameError::Short(_))
    ));
}

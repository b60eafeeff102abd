//! The provider's frame stream on a synthetic route: cycle timing, POSITION and META-DATA
//! contents, the 8 km edge, retransmissions, CAN ids, byte order, spot thinning and the
//! configuration checks.

use rtdas_adasis::provider::mapping::{wire_offset_m, TURN_ANGLE_STEP_DEG};
use rtdas_adasis::provider::{RetransmissionConfig, SideRoads, SlopeProfile};
use rtdas_adasis::{
    curvature, decode, ByteOrder, CanId, CanIds, Message, MessageType, PositionPath, Provider,
    ProviderConfig, ProviderError, TimedFrame, VehicleState,
};
use rtdas_horizon::{Horizon, PointFeature, PointKind, Segment};

/// 20 km: a straight level first half, then 5 m segments whose curvature steps through
/// codes (one code per 25 m) and a 2 % climb; a junction turn and a stop.
fn route() -> Horizon {
    let mut segments = vec![Segment::straight(5.0).with_speed_limit_mps(Some(50.0 / 3.6)); 2000];
    for index in 0..2000 {
        let step = (index / 5) as f64;
        segments.push(
            Segment::straight(5.0)
                .with_curvature_per_m(1e-5 * (step % 40.0))
                .with_slope_percent(2.0)
                .with_speed_limit_mps(Some(90.0 / 3.6)),
        );
    }
    let points = vec![
        PointFeature {
            offset_m: 4321.0,
            kind: PointKind::Stop,
        },
        PointFeature {
            offset_m: 12_000.0,
            kind: PointKind::JunctionTurn {
                turn_angle_deg: -87.0,
            },
        },
        PointFeature {
            offset_m: 20_000.0,
            kind: PointKind::EndOfRoute,
        },
    ];
    Horizon::new(segments, points).expect("valid")
}

/// Drives `seconds` at 20 m/s with states at 10 Hz.
fn run(config: ProviderConfig, seconds: f64) -> (Provider, Vec<TimedFrame>) {
    let mut provider = Provider::new(&route(), config).expect("provider");
    let mut frames = Vec::new();
    for step in 0..=(seconds * 10.0).round() as usize {
        let time_s = step as f64 * 0.1;
        let state = VehicleState {
            time_s,
            offset_m: time_s * 20.0,
            speed_mps: 20.0,
        };
        provider.step(state, &mut frames).expect("state");
    }
    (provider, frames)
}

fn decoded(frames: &[TimedFrame], order: ByteOrder) -> Vec<(f64, Message)> {
    frames
        .iter()
        .map(|timed| {
            (
                timed.time_s,
                decode(&timed.frame.payload, order).expect("decodes"),
            )
        })
        .collect()
}

#[test]
fn cycles_position_and_meta_data() {
    let (_, frames) = run(ProviderConfig::default(), 30.0);
    let messages = decoded(&frames, ByteOrder::Motorola);
    let positions: Vec<_> = messages
        .iter()
        .filter_map(|(time_s, message)| match message {
            Message::Position(position) => Some((*time_s, *position)),
            _ => None,
        })
        .collect();
    assert_eq!(positions.len(), 301, "10 Hz over 30 s");
    let metas = messages
        .iter()
        .filter(|(_, m)| m.message_type() == MessageType::MetaData)
        .count();
    assert_eq!(metas, 31, "1 Hz over 30 s");
    for (index, (time_s, position)) in positions.iter().enumerate() {
        let state_s = index as f64 * 0.1;
        // Sent 100 ms after the measurement, with that age; counters cycle.
        assert!((time_s - state_s - 0.1).abs() < 1e-9);
        assert_eq!(position.position_age_ms, Some(100.0));
        assert_eq!(position.cyc_cnt, (index % 4) as u8);
        assert_eq!(position.path_idx, PositionPath::Path(8));
        assert_eq!(
            position.offset_m,
            Some(wire_offset_m((state_s * 20.0).round() as i64))
        );
        assert_eq!(position.speed_mps, Some(20.0));
    }
    // Position 8191 m is wire 0: at 409.55 s... checked on the wire helper instead.
    assert_eq!(wire_offset_m(9000), 809);
    // Frames of a cycle go out in order, 0.25 ms apart, POSITION first.
    let first_cycle: Vec<_> = frames
        .iter()
        .take_while(|frame| frame.time_s < 0.2)
        .collect();
    assert!(first_cycle.len() > 100);
    for pair in first_cycle.windows(2) {
        assert!((pair[1].time_s - pair[0].time_s - 0.000_25).abs() < 1e-9);
    }
}

#[test]
fn data_goes_8_km_ahead_and_no_further() {
    let (_, frames) = run(ProviderConfig::default(), 60.0);
    let mut sent_until_m = 0i64;
    let mut wraps = 0i64;
    let mut last_wire = 0i64;
    for (time_s, message) in decoded(&frames, ByteOrder::Motorola) {
        let (offset, retr) = match message {
            Message::Segment(m) => (m.offset_m, m.retr),
            Message::Stub(m) => (m.offset_m, m.retr),
            Message::ProfileShort(m) => (m.offset_m, m.retr),
            Message::ProfileLong(m) => (m.offset_m, m.retr),
            _ => continue,
        };
        if retr {
            continue;
        }
        let wire = i64::from(offset.expect("offset"));
        if wire + 4000 < last_wire {
            wraps += 1;
        }
        last_wire = wire;
        let offset_m = wire + 8191 * wraps;
        let vehicle_m = ((time_s - 0.1) * 20.0).round() as i64;
        assert!(
            offset_m <= vehicle_m + 8000,
            "{offset_m} sent with the vehicle at {vehicle_m}"
        );
        sent_until_m = sent_until_m.max(offset_m);
    }
    // After 60 s at 20 m/s: 1200 + 8000 m, within the spot spacing.
    assert!((9200 - 80..=9200).contains(&sent_until_m), "{sent_until_m}");
}

#[test]
fn retransmissions_repeat_earlier_messages_with_the_retr_flag() {
    let (provider, frames) = run(ProviderConfig::default(), 20.0);
    let mut originals = std::collections::HashSet::new();
    let mut retransmitted = 0;
    for (_, message) in decoded(&frames, ByteOrder::Motorola) {
        let (key, retr) = match message {
            Message::Segment(mut m) => {
                let retr = m.retr;
                m.retr = false;
                m.cyc_cnt = 0;
                (format!("{m:?}"), retr)
            }
            Message::ProfileShort(mut m) => {
                let retr = m.retr;
                m.retr = false;
                m.cyc_cnt = 0;
                (format!("{m:?}"), retr)
            }
            Message::ProfileLong(mut m) => {
                let retr = m.retr;
                m.retr = false;
                m.cyc_cnt = 0;
                (format!("{m:?}"), retr)
            }
            Message::Stub(mut m) => {
                let retr = m.retr;
                m.retr = false;
                m.cyc_cnt = 0;
                (format!("{m:?}"), retr)
            }
            _ => continue,
        };
        if retr {
            assert!(
                originals.contains(&key),
                "a retransmission of something not sent: {key}"
            );
            retransmitted += 1;
        } else {
            originals.insert(key);
        }
    }
    let stats = provider.stats();
    assert_eq!(stats.retransmitted, retransmitted);
    assert_eq!(stats.retransmitted, 60 * 201, "60 per cycle");
    assert!(stats.retransmission_passes > 0);
    let (quiet, frames) = run(
        ProviderConfig {
            retransmission: RetransmissionConfig {
                enabled: false,
                frames_per_cycle: 60,
            },
            ..ProviderConfig::default()
        },
        20.0,
    );
    assert_eq!(quiet.stats().retransmitted, 0);
    assert_eq!(frames.len() as u64, quiet.stats().frames);
}

#[test]
fn can_ids_and_byte_order_are_configurable() {
    let (_, frames) = run(
        ProviderConfig {
            can_ids: CanIds::SINGLE_EXTENDED,
            byte_order: ByteOrder::Intel,
            ..ProviderConfig::default()
        },
        2.0,
    );
    assert!(frames
        .iter()
        .all(|frame| frame.frame.id == CanId::Extended(0x18F0_F69F)));
    let messages = decoded(&frames, ByteOrder::Intel);
    assert!(messages
        .iter()
        .any(|(_, m)| m.message_type() == MessageType::ProfileShort));
    let (_, frames) = run(ProviderConfig::default(), 2.0);
    for (timed, (_, message)) in frames.iter().zip(decoded(&frames, ByteOrder::Motorola)) {
        assert_eq!(timed.frame.id, CanIds::FISKER.id(message.message_type()));
    }
}

#[test]
fn spots_only_where_the_code_changes() {
    let config = ProviderConfig::default();
    let provider = Provider::new(&route(), config.clone()).expect("provider");
    let counts = provider.planned_counts();
    // Straight half: a spot per 80 m (repeat) = 125 spots; curvy half: a code change per
    // 25 m = 400 spots (2 per message where ≤ 40 m apart), plus the end.
    assert!(
        (125 + 400) / 2 <= counts.curvature && counts.curvature <= 125 + 400 + 2,
        "{counts:?}"
    );
    // Slope: 0 then 2 %, one change; repeats every 80 m.
    assert!(counts.slope <= 260, "{counts:?}");
    assert_eq!(counts.stub, 1);
    assert_eq!(counts.point, 2);
    // A deadband of 2 codes: a spot every third code (75 m) in the curvy half, 133 spots
    // instead of 400, one per message (more than 40 m apart): 125 + 133 messages.
    let thinned = Provider::new(
        &route(),
        ProviderConfig {
            curvature_deadband_codes: 2,
            ..config
        },
    )
    .expect("provider")
    .planned_counts();
    assert!(
        (250..=262).contains(&thinned.curvature),
        "{thinned:?} vs {counts:?}"
    );
    assert!(thinned.curvature < counts.curvature);
    // The junction turn's STUB carries the angle on the wire grid, clockwise.
    let (_, frames) = run(ProviderConfig::default(), 220.0);
    let stub = decoded(&frames, ByteOrder::Motorola)
        .into_iter()
        .find_map(|(_, message)| match message {
            Message::Stub(stub) => Some(stub),
            _ => None,
        })
        .expect("a stub");
    let wire = stub.turn_angle_deg.expect("angle");
    assert!(
        (wire - 87.0).abs() <= TURN_ANGLE_STEP_DEG / 2.0 + 1e-9,
        "{wire}"
    );
    assert_eq!(stub.offset_m, Some(wire_offset_m(12_000)));
    // The straight code is 511.
    assert_eq!(curvature::code_from_curvature_left_positive(0.0), Some(511));
}

#[test]
fn configurations_are_checked() {
    let too_long = Provider::new(
        &route(),
        ProviderConfig {
            horizon_length_m: 8100.0,
            ..ProviderConfig::default()
        },
    );
    assert!(matches!(
        too_long,
        Err(ProviderError::Config {
            key: "horizon_length_m",
            ..
        })
    ));
    let age = Provider::new(
        &route(),
        ProviderConfig {
            position_age_s: 3.0,
            ..ProviderConfig::default()
        },
    );
    assert!(matches!(
        age,
        Err(ProviderError::Config {
            key: "position_age_s",
            ..
        })
    ));
    let bad_id = Provider::new(
        &route(),
        ProviderConfig {
            can_ids: CanIds::Single(CanId::Standard(0x800)),
            ..ProviderConfig::default()
        },
    );
    assert!(matches!(
        bad_id,
        Err(ProviderError::Config { key: "can_ids", .. })
    ));
    let too_fast = Segment::straight(5.0).with_speed_limit_mps(Some(300.0));
    let horizon = Horizon::new(vec![too_fast], vec![]).expect("valid");
    let error = Provider::new(&horizon, ProviderConfig::default()).expect_err("300 m/s");
    assert!(
        error.to_string().contains("segments[0].speed_limit"),
        "{error}"
    );
    let mut provider = Provider::new(&route(), ProviderConfig::default()).expect("provider");
    let mut frames = Vec::new();
    let state = |time_s: f64| VehicleState {
        time_s,
        offset_m: 0.0,
        speed_mps: 0.0,
    };
    provider.step(state(1.0), &mut frames).expect("state");
    assert!(matches!(
        provider.step(state(0.5), &mut frames),
        Err(ProviderError::State {
            field: "time_s",
            ..
        })
    ));
    assert!(provider.step(state(f64::NAN), &mut frames).is_err());
    // Serde: defaults round trip, unknown keys are refused.
    let json = serde_json::to_string(&ProviderConfig::default()).expect("serialise");
    let back: ProviderConfig = serde_json::from_str(&json).expect("deserialise");
    assert_eq!(back, ProviderConfig::default());
    let partial: ProviderConfig =
        serde_json::from_str(r#"{"horizon_length_m": 5000.0, "slope_profile": "linear"}"#)
            .expect("partial");
    assert_eq!(partial.horizon_length_m, 5000.0);
    assert_eq!(partial.slope_profile, SlopeProfile::Linear);
    let unknown = serde_json::from_str::<ProviderConfig>(r#"{"horizon_lenght_m": 5000.0}"#);
    assert!(unknown
        .expect_err("typo")
        .to_string()
        .contains("horizon_lenght_m"));
}

#[test]
fn side_roads_are_a_provider_setting_in_toml() {
    let parse = |text: &str| toml::from_str::<ProviderConfig>(text);
    assert_eq!(
        parse("").expect("empty file").side_roads,
        SideRoads::Announce
    );
    assert_eq!(
        parse(r#"side_roads = "none""#).expect("none").side_roads,
        SideRoads::None
    );
    assert_eq!(
        parse(r#"side_roads = "announce""#)
            .expect("announce")
            .side_roads,
        SideRoads::Announce
    );
    let error = parse(r#"side_roads = "some""#).expect_err("unknown value");
    assert!(
        error
            .to_string()
            .contains("unknown variant `some`, expected `announce` or `none`"),
        "{error}"
    );
}

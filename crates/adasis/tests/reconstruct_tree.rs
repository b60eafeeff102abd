//! The reconstructor on hand-made frame sequences: retransmission idempotence, the Update
//! flag, the path tree (on-route child, pruning when the vehicle moves onto it), META
//! speed units, position status, extrapolation, the offset wrap, late joining.

use rtdas_adasis::provider::mapping::{traffic_sign_value, wire_turn_angle_deg, TrafficSignCodes};
use rtdas_adasis::{
    encode, ByteOrder, CanId, DrivingSide, EffectiveSpeedLimitType, FormOfWay, Frame,
    MapVersionQuarter, Message, MetaData, Position, PositionPath, ProfileLong, ProfileLongType,
    ProfileShort, ProfileShortType, Reconstructor, ReconstructorConfig, Segment, SpeedUnits, Stub,
    SubPath, TriState, Unavailable,
};
use rtdas_horizon::{PointKind, RoadForm};

/// Encodes messages with per-type cyclic counters, as a provider would.
#[derive(Default)]
struct Bus {
    counters: [u8; 6],
}

impl Bus {
    fn frame(&mut self, mut message: Message) -> Frame {
        let slot = usize::from(message.message_type().code() - 1);
        let counter = self.counters[slot];
        self.counters[slot] = (counter + 1) % 4;
        match &mut message {
            Message::Position(m) => m.cyc_cnt = counter,
            Message::Segment(m) => m.cyc_cnt = counter,
            Message::Stub(m) => m.cyc_cnt = counter,
            Message::ProfileShort(m) => m.cyc_cnt = counter,
            Message::ProfileLong(m) => m.cyc_cnt = counter,
            Message::MetaData(m) => m.cyc_cnt = counter,
        }
        Frame {
            id: CanId::Standard(0x100),
            payload: encode(&message, ByteOrder::Motorola).expect("valid message"),
        }
    }
}

fn position(path: u8, offset_m: u16, speed_mps: f64) -> Message {
    Message::Position(Position {
        offset_m: Some(offset_m),
        cyc_cnt: 0,
        path_idx: PositionPath::Path(path),
        position_index: 0,
        position_probability_percent: Some(100.0),
        position_age_ms: Some(100.0),
        position_confidence: Some(0),
        current_lane: None,
        speed_mps: Some(speed_mps),
        relative_heading_deg: Some(0.0),
    })
}

fn segment(path: u8, offset_m: u16, form: FormOfWay, retr: bool, update: bool) -> Message {
    Message::Segment(Segment {
        offset_m: Some(offset_m),
        cyc_cnt: 0,
        path_idx: path,
        tunnel: Some(TriState::No),
        bridge: Some(TriState::No),
        built_up_area: Some(TriState::Yes),
        retr,
        update,
        relative_probability_percent: Some(100.0),
        functional_road_class: Some(0),
        part_of_calculated_route: Some(TriState::Yes),
        complex_intersection: None,
        form_of_way: Some(form),
        effective_speed_limit: 0,
        effective_speed_limit_type: EffectiveSpeedLimitType::Unknown,
        divided_road: None,
        num_lanes_opposite_dir: 0,
        num_lanes_driving_dir: 0,
    })
}

/// A PROFILE SHORT with one spot of raw `value` (curvature or slope code).
fn profile(
    path: u8,
    offset_m: u16,
    profile_type: ProfileShortType,
    value: u16,
    retr: bool,
) -> Message {
    Message::ProfileShort(ProfileShort {
        offset_m: Some(offset_m),
        cyc_cnt: 0,
        path_idx: path,
        profile_type,
        control_point: false,
        retr,
        update: false,
        accuracy: Some(0),
        distance1_m: None,
        value0: Some(value),
        value1: None,
    })
}

fn sign(path: u8, offset_m: u16, sign_type: u8, value: u8, retr: bool) -> Message {
    Message::ProfileLong(ProfileLong {
        offset_m: Some(offset_m),
        cyc_cnt: 0,
        path_idx: path,
        profile_type: ProfileLongType::TrafficSign,
        control_point: false,
        retr,
        update: false,
        value: Some(traffic_sign_value(sign_type, value)),
    })
}

fn stub(
    path: u8,
    offset_m: u16,
    sub: SubPath,
    probability: f64,
    on_route: bool,
    turn_deg: f64,
) -> Message {
    Message::Stub(Stub {
        offset_m: Some(offset_m),
        cyc_cnt: 0,
        path_idx: path,
        sub_path_idx: sub,
        retr: false,
        update: false,
        relative_probability_percent: Some(probability),
        functional_road_class: Some(0),
        part_of_calculated_route: Some(if on_route {
            TriState::Yes
        } else {
            TriState::No
        }),
        complex_intersection: None,
        form_of_way: None,
        turn_angle_deg: Some(wire_turn_angle_deg(turn_deg)),
        last_stub_at_offset: false,
        right_of_way: 0,
        num_lanes_opposite_dir: 0,
        num_lanes_driving_dir: 0,
    })
}

fn meta(units: SpeedUnits) -> Message {
    Message::MetaData(MetaData {
        map_provider: None,
        country_code: 20,
        cyc_cnt: 0,
        protocol_version_major: 2,
        protocol_version_minor_sub: 0,
        hardware_version: 0,
        driving_side: DrivingSide::RightHandTraffic,
        region_code: 0,
        map_version_quarter: MapVersionQuarter::Q1,
        map_version_year: None,
        speed_units: units,
        protocol_version_minor: 0,
    })
}

/// Level, straight path `path` from `from_m` to `to_m`: a SEGMENT, a 50 km/h sign,
/// curvature and slope spots every 100 m (slope code `slope_code`).
fn road(path: u8, from_m: u16, to_m: u16, slope_code: u16) -> Vec<Message> {
    let codes = TrafficSignCodes::default();
    let mut messages = vec![
        segment(path, from_m, FormOfWay::SingleCarriageway, false, false),
        sign(path, from_m, codes.speed_limit, 50, false),
    ];
    let mut offset_m = from_m;
    while offset_m <= to_m {
        messages.push(profile(
            path,
            offset_m,
            ProfileShortType::Curvature,
            511,
            false,
        ));
        messages.push(profile(
            path,
            offset_m,
            ProfileShortType::SlopeStep,
            slope_code,
            false,
        ));
        offset_m += 100;
    }
    messages
}

fn push_all(reconstructor: &mut Reconstructor, bus: &mut Bus, time_s: f64, messages: Vec<Message>) {
    for message in messages {
        reconstructor.push(time_s, &bus.frame(message));
    }
}

/// A reconstructor that has heard the vehicle at 100 m on path 8 and the level, straight
/// path 8 from 0 to 1000 m, and the bus it heard them on.
fn on_a_level_road() -> (Reconstructor, Bus) {
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    let mut bus = Bus::default();
    push_all(
        &mut reconstructor,
        &mut bus,
        0.0,
        vec![position(8, 100, 10.0)],
    );
    push_all(&mut reconstructor, &mut bus, 0.0, road(8, 0, 1000, 511));
    (reconstructor, bus)
}

#[test]
fn retransmissions_of_held_content_change_nothing() {
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    let mut bus = Bus::default();
    push_all(
        &mut reconstructor,
        &mut bus,
        0.0,
        vec![position(8, 100, 10.0)],
    );
    let data = road(8, 0, 1000, 531);
    push_all(&mut reconstructor, &mut bus, 0.0, data.clone());
    let revision = reconstructor.revision();
    let before = reconstructor.path_horizon(0.1).expect("horizon");
    // The same content again, as retransmissions (new counters, Retr set).
    let retransmitted: Vec<Message> = data
        .into_iter()
        .map(|message| match message {
            Message::Segment(mut m) => {
                m.retr = true;
                Message::Segment(m)
            }
            Message::ProfileShort(mut m) => {
                m.retr = true;
                Message::ProfileShort(m)
            }
            Message::ProfileLong(mut m) => {
                m.retr = true;
                Message::ProfileLong(m)
            }
            other => other,
        })
        .collect();
    let count = retransmitted.len() as u64;
    push_all(&mut reconstructor, &mut bus, 0.05, retransmitted);
    assert_eq!(
        reconstructor.revision(),
        revision,
        "a retransmission of held data"
    );
    let after = reconstructor.path_horizon(0.1).expect("horizon");
    assert_eq!(after, before);
    let diagnostics = reconstructor.diagnostics();
    assert_eq!(diagnostics.retransmissions, count);
    assert_eq!(
        diagnostics.retransmissions_filled + diagnostics.retransmissions_corrected,
        0
    );
    // A retransmission that differs from what is held corrects it (and is new content).
    push_all(
        &mut reconstructor,
        &mut bus,
        0.06,
        vec![profile(8, 500, ProfileShortType::SlopeStep, 561, true)],
    );
    assert!(reconstructor.revision() > revision);
    assert_eq!(reconstructor.diagnostics().retransmissions_corrected, 1);
    let corrected = reconstructor.path_horizon(0.1).expect("horizon");
    let segments = corrected.horizon.segments();
    let at = |offset_m: f64| {
        segments[corrected
            .horizon
            .segment_index_at(offset_m - corrected.start_offset_m)]
    };
    assert!((at(550.0).slope_percent - 5.0).abs() < 1e-9);
    assert!((at(450.0).slope_percent - 2.0).abs() < 1e-9);
    assert_eq!(at(450.0).speed_limit_mps, Some(50.0 / 3.6));
}

#[test]
fn an_update_replaces_the_segment() {
    let (mut reconstructor, mut bus) = on_a_level_road();
    push_all(
        &mut reconstructor,
        &mut bus,
        0.0,
        vec![segment(8, 600, FormOfWay::SingleCarriageway, false, false)],
    );
    let revision = reconstructor.revision();
    push_all(
        &mut reconstructor,
        &mut bus,
        0.1,
        vec![segment(8, 600, FormOfWay::Roundabout, false, true)],
    );
    assert!(reconstructor.revision() > revision);
    assert_eq!(reconstructor.diagnostics().updates, 1);
    let path = reconstructor.path_horizon(0.1).expect("horizon");
    let form = |offset_m: f64| {
        path.horizon.segments()[path
            .horizon
            .segment_index_at(offset_m - path.start_offset_m)]
        .road_form
    };
    assert_eq!(form(650.0), RoadForm::Roundabout);
    assert_eq!(form(550.0), RoadForm::Normal);
}

#[test]
fn the_tree_follows_the_on_route_branch_and_prunes_what_is_passed() {
    let (mut reconstructor, mut bus) = on_a_level_road();
    // At 400 m: the route turns right 90 degrees onto path 9 (uphill 3 %); path 8 goes on
    // straight, off the route; path 10 is a branch that is not followed.
    push_all(
        &mut reconstructor,
        &mut bus,
        0.0,
        vec![
            stub(8, 400, SubPath::Path(9), 70.0, true, -90.0),
            stub(8, 400, SubPath::ParentContinuation, 20.0, false, 0.0),
            stub(8, 400, SubPath::Path(10), 10.0, false, 45.0),
        ],
    );
    push_all(&mut reconstructor, &mut bus, 0.0, road(9, 400, 1500, 541));
    push_all(&mut reconstructor, &mut bus, 0.0, road(10, 400, 900, 451));
    let path = reconstructor.path_horizon(0.1).expect("horizon");
    assert_eq!(path.path_id & 0xFF, 8);
    let slope = |offset_m: f64| {
        path.horizon.segments()[path
            .horizon
            .segment_index_at(offset_m - path.start_offset_m)]
        .slope_percent
    };
    assert!((slope(300.0) - 0.0).abs() < 1e-9);
    assert!((slope(1200.0) - 3.0).abs() < 1e-9, "follows path 9");
    assert_eq!(path.end_offset_m(), 1500.0);
    let turns: Vec<_> = path
        .horizon
        .points()
        .iter()
        .filter_map(|point| match point.kind {
            PointKind::JunctionTurn { turn_angle_deg } => {
                Some((point.offset_m + path.start_offset_m, turn_angle_deg))
            }
            _ => None,
        })
        .collect();
    assert_eq!(turns.len(), 1);
    assert_eq!(turns[0].0, 400.0);
    assert!((turns[0].1 + 90.0).abs() < 0.71, "{turns:?}");
    // The vehicle takes the branch: path 8 and its other branch become unreachable.
    let removed = reconstructor.diagnostics().paths_removed;
    push_all(
        &mut reconstructor,
        &mut bus,
        0.2,
        vec![position(9, 520, 10.0)],
    );
    assert_eq!(reconstructor.diagnostics().paths_removed, removed + 2);
    let path = reconstructor.path_horizon(0.3).expect("horizon on path 9");
    assert_eq!(path.path_id & 0xFF, 9);
    assert!(path.start_offset_m >= 400.0 && path.start_offset_m <= 520.0 - 40.0);
    assert_eq!(path.end_offset_m(), 1500.0);
    assert_eq!(
        reconstructor
            .vehicle_position(0.3)
            .expect("position")
            .path_id
            & 0xFF,
        9
    );
}

#[test]
fn meta_data_sets_the_speed_units() {
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    let mut bus = Bus::default();
    push_all(
        &mut reconstructor,
        &mut bus,
        0.0,
        vec![meta(SpeedUnits::Mph), position(8, 100, 10.0)],
    );
    push_all(&mut reconstructor, &mut bus, 0.0, road(8, 0, 1000, 511));
    let path = reconstructor.path_horizon(0.1).expect("horizon");
    let limit = path.horizon.segments()[0].speed_limit_mps.expect("limit");
    assert!((limit - 50.0 * 0.447_04).abs() < 1e-12);
    assert_eq!(reconstructor.speed_units(), SpeedUnits::Mph);
}

#[test]
fn no_horizon_without_a_usable_position() {
    let config = ReconstructorConfig::default();
    let mut reconstructor = Reconstructor::new(config.clone());
    let mut bus = Bus::default();
    assert_eq!(
        reconstructor.path_horizon(0.0),
        Err(Unavailable::NoPosition)
    );
    // Data before the first POSITION is kept and used once it comes.
    push_all(&mut reconstructor, &mut bus, 0.0, road(8, 0, 1000, 511));
    assert_eq!(
        reconstructor.path_horizon(0.0),
        Err(Unavailable::NoPosition)
    );
    push_all(
        &mut reconstructor,
        &mut bus,
        0.1,
        vec![position(8, 100, 10.0)],
    );
    assert!(reconstructor.path_horizon(0.2).is_ok());
    let mut off = match position(8, 120, 10.0) {
        Message::Position(position) => position,
        _ => unreachable!(),
    };
    off.path_idx = PositionPath::NotInDigitisedArea;
    push_all(
        &mut reconstructor,
        &mut bus,
        0.3,
        vec![Message::Position(off)],
    );
    assert_eq!(
        reconstructor.path_horizon(0.3),
        Err(Unavailable::OffPath {
            status: PositionPath::NotInDigitisedArea
        })
    );
    assert!(reconstructor.vehicle_position(0.3).is_none());
    assert_eq!(reconstructor.diagnostics().positions_off_path, 1);
    push_all(
        &mut reconstructor,
        &mut bus,
        0.4,
        vec![position(8, 121, 10.0)],
    );
    assert!(reconstructor.path_horizon(0.4).is_ok());
    assert!(matches!(
        reconstructor.path_horizon(2.5),
        Err(Unavailable::Stale { .. })
    ));
    // A vehicle beyond the known road: too short.
    push_all(
        &mut reconstructor,
        &mut bus,
        2.6,
        vec![position(8, 900, 10.0)],
    );
    assert!(matches!(
        reconstructor.path_horizon(2.6),
        Err(Unavailable::TooShort { .. })
    ));
}

#[test]
fn the_position_is_extrapolated_with_speed_and_age() {
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    let mut bus = Bus::default();
    push_all(
        &mut reconstructor,
        &mut bus,
        10.0,
        vec![position(8, 100, 20.0)],
    );
    let vehicle = reconstructor.vehicle_position(10.5).expect("position");
    // 100 m + 20 m/s × (0.1 s age + 0.5 s since reception).
    assert!((vehicle.offset_m - 112.0).abs() < 1e-9, "{vehicle:?}");
    assert_eq!(vehicle.received_s, 10.0);
    assert!((vehicle.age_s - 0.1).abs() < 1e-12);
}

#[test]
fn offsets_unwrap_across_the_13_bit_wrap() {
    let mut reconstructor = Reconstructor::new(ReconstructorConfig::default());
    let mut bus = Bus::default();
    // The vehicle drives from 7900 m to 8300 m; data from 7800 m to 9000 m.
    push_all(
        &mut reconstructor,
        &mut bus,
        0.0,
        vec![position(8, 7900, 20.0)],
    );
    let mut messages = vec![
        segment(8, 7800, FormOfWay::SingleCarriageway, false, false),
        sign(8, 7800, TrafficSignCodes::default().speed_limit, 90, false),
    ];
    for offset_m in (7800..=9000).step_by(100) {
        let wire = (offset_m % 8191) as u16;
        let code = if offset_m >= 8300 { 551 } else { 511 };
        messages.push(profile(8, wire, ProfileShortType::Curvature, 511, false));
        messages.push(profile(8, wire, ProfileShortType::SlopeStep, code, false));
    }
    messages.push(sign(
        8,
        (8500 % 8191) as u16,
        TrafficSignCodes::default().stop,
        0,
        false,
    ));
    push_all(&mut reconstructor, &mut bus, 0.0, messages);
    for (time_s, vehicle_m) in [(0.1, 7900), (5.0, 8000), (10.0, 8100), (20.0, 8300)] {
        push_all(
            &mut reconstructor,
            &mut bus,
            time_s,
            vec![position(8, (vehicle_m % 8191) as u16, 20.0)],
        );
        let path = reconstructor.path_horizon(time_s).expect("horizon");
        assert_eq!(path.end_offset_m(), 9000.0, "at {vehicle_m}");
        let slope = |offset_m: f64| {
            path.horizon.segments()[path
                .horizon
                .segment_index_at(offset_m - path.start_offset_m)]
            .slope_percent
        };
        assert!((slope(8350.0) - 4.0).abs() < 1e-9);
        assert!((slope(8290.0)).abs() < 1e-9);
        let stop = path
            .horizon
            .points()
            .iter()
            .find(|point| point.kind == PointKind::Stop)
            .expect("stop");
        assert_eq!(stop.offset_m + path.start_offset_m, 8500.0);
        let vehicle = reconstructor.vehicle_position(time_s).expect("position");
        assert!((vehicle.offset_m - (vehicle_m as f64 + 2.0)).abs() < 1e-9);
    }
}

/// A STUB with its route flag, class and form of way set.
fn described_stub(
    sub: SubPath,
    probability: f64,
    on_route: Option<TriState>,
    turn_deg: f64,
    class: u8,
    form: FormOfWay,
    last: bool,
) -> Message {
    let Message::Stub(mut stub) = stub(8, 400, sub, probability, false, turn_deg) else {
        unreachable!("stub() makes a STUB")
    };
    stub.part_of_calculated_route = on_route;
    stub.functional_road_class = Some(class);
    stub.form_of_way = Some(form);
    stub.last_stub_at_offset = last;
    Message::Stub(stub)
}

/// Path 8 level to 1000 m; at 400 m its continuation (20 %) and a side road, path 9 (80 %,
/// class 4 slip road 30 degrees left, 3 % uphill to 1500 m); the route flags as given.
fn junction_with_a_probable_side_road(continuation_on_route: Option<TriState>) -> Reconstructor {
    let (mut reconstructor, mut bus) = on_a_level_road();
    let side_on_route = continuation_on_route.map(|_| TriState::No);
    push_all(
        &mut reconstructor,
        &mut bus,
        0.0,
        vec![
            described_stub(
                SubPath::ParentContinuation,
                20.0,
                continuation_on_route,
                0.0,
                3,
                FormOfWay::SingleCarriageway,
                false,
            ),
            described_stub(
                SubPath::Path(9),
                80.0,
                side_on_route,
                30.0,
                4,
                FormOfWay::SlipRoad,
                true,
            ),
        ],
    );
    push_all(&mut reconstructor, &mut bus, 0.0, road(9, 400, 1500, 541));
    reconstructor
}

/// The horizon's junction turns and side roads by path offset.
fn node_features(path: &rtdas_horizon::PathHorizon) -> Vec<(f64, PointKind)> {
    path.horizon
        .points()
        .iter()
        .filter(|point| {
            matches!(
                point.kind,
                PointKind::JunctionTurn { .. } | PointKind::SideRoad { .. }
            )
        })
        .map(|point| (point.offset_m + path.start_offset_m, point.kind))
        .collect()
}

#[test]
fn the_route_flag_outranks_probability_and_without_it_the_most_probable_branch_wins() {
    // With a route: the continuation is on it, the side road (80 %) is not: the way ahead
    // stays on path 8 (on-route first, spec §5.10) and the side road is a side road.
    let reconstructor = junction_with_a_probable_side_road(Some(TriState::Yes));
    let path = reconstructor.path_horizon(0.1).expect("horizon");
    assert_eq!(path.end_offset_m(), 1000.0, "stays on path 8");
    // The continuation's own angle (0: straight on) and the side road.
    let features = node_features(&path);
    assert_eq!(features.len(), 2, "{features:?}");
    assert!(features.iter().all(|(offset_m, _)| *offset_m == 400.0));
    assert!(features.iter().any(|(_, kind)| matches!(kind,
        PointKind::JunctionTurn { turn_angle_deg } if turn_angle_deg.abs() < 1e-9)));
    assert!(features.iter().any(|(_, kind)| matches!(kind,
        PointKind::SideRoad { turn_angle_deg, functional_road_class: 4, road_form: RoadForm::SlipRoad }
            if (turn_angle_deg - 30.0).abs() < 0.71)));
    // Without route flags (a provider with no destination): the most probable path, spec
    // §5.10 "follow child paths via the highest-probability ... STUB": path 9, uphill, a
    // 30 degree left turn, and the main path's continuation is now the side road.
    let reconstructor = junction_with_a_probable_side_road(None);
    let path = reconstructor.path_horizon(0.1).expect("horizon");
    assert_eq!(path.end_offset_m(), 1500.0, "follows path 9");
    let slope = path.horizon.segments()
        [path.horizon.segment_index_at(1200.0 - path.start_offset_m)]
    .slope_percent;
    assert!((slope - 3.0).abs() < 1e-9);
    let features = node_features(&path);
    assert_eq!(features.len(), 2, "{features:?}");
    assert!(features.iter().all(|(offset_m, _)| *offset_m == 400.0));
    assert!(features.iter().any(|(_, kind)| matches!(kind,
        PointKind::JunctionTurn { turn_angle_deg } if (turn_angle_deg - 30.0).abs() < 0.71)));
    assert!(features.iter().any(|(_, kind)| matches!(kind,
        PointKind::SideRoad { turn_angle_deg, functional_road_class: 3, road_form: RoadForm::Normal }
            if turn_angle_deg.abs() < 1e-9)));
}

//! The side roads of the bundled routes as STUBs: per node one set (the continuation on
//! the route first, the side roads off it, LastStubAtOffset on the last, probabilities
//! summing to the whole node), sub-path indices 9..=63 never re-sent for an old node once
//! handed to a new one, and the counts (printed with `--nocapture`).

#[path = "reconstruct_support/mod.rs"]
mod support;

use std::collections::BTreeMap;

use rtdas_adasis::{
    decode, ByteOrder, Message, Provider, ProviderConfig, SideRoads, Stub, SubPath, TriState,
};
use rtdas_horizon::{Horizon, PointKind};

use support::{drive, route_horizons};

/// Every STUB frame of a drive at 20 m/s: (time s, STUB), new and retransmitted.
fn stub_frames(horizon: &Horizon, config: ProviderConfig) -> (Provider, Vec<(f64, Stub)>) {
    let mut provider = Provider::new(horizon, config).expect("provider");
    let frames = drive(&mut provider, horizon.length_m(), 20.0, 2.0);
    let stubs = frames
        .iter()
        .filter_map(
            |timed| match decode(&timed.frame.payload, ByteOrder::Motorola) {
                Ok(Message::Stub(stub)) => Some((timed.time_s, stub)),
                _ => None,
            },
        )
        .collect();
    (provider, stubs)
}

fn side_road_count(horizon: &Horizon) -> usize {
    horizon
        .points()
        .iter()
        .filter(|point| matches!(point.kind, PointKind::SideRoad { .. }))
        .count()
}

#[test]
fn side_roads_are_stub_sets_with_recycled_sub_paths() {
    for (name, horizon) in route_horizons() {
        let config = ProviderConfig::default();
        let reuse_after_m = config.horizon_length_m + 2.0 * config.max_spot_spacing_m;
        let (provider, stubs) = stub_frames(&horizon, config);
        let counts = provider.planned_counts();
        // The nodes as first sent (offset order), by unwrapped offset: the wire offset
        // wraps, so nodes are told apart by the order of their first frames.
        let mut nodes: Vec<(u16, Vec<Stub>)> = Vec::new();
        for (_, stub) in stubs.iter().filter(|(_, stub)| !stub.retr) {
            let offset = stub.offset_m.expect("offset");
            match nodes.last_mut() {
                Some((last, set))
                    if *last == offset && !set.last().expect("set").last_stub_at_offset =>
                {
                    set.push(*stub)
                }
                _ => nodes.push((offset, vec![*stub])),
            }
        }
        let mut side = 0;
        let mut with_path = 0;
        for (offset, set) in &nodes {
            assert_eq!(
                set[0].sub_path_idx,
                SubPath::ParentContinuation,
                "{name} at {offset}"
            );
            assert_eq!(set[0].part_of_calculated_route, Some(TriState::Yes));
            for (index, stub) in set.iter().enumerate() {
                assert_eq!(
                    stub.last_stub_at_offset,
                    index + 1 == set.len(),
                    "{name} at {offset}"
                );
                if index > 0 {
                    assert_eq!(stub.part_of_calculated_route, Some(TriState::No));
                    assert!(stub.turn_angle_deg.is_some() && stub.form_of_way.is_some());
                    assert!((1..=6).contains(&stub.functional_road_class.expect("class")));
                    assert!(
                        stub.relative_probability_percent < set[0].relative_probability_percent
                    );
                    side += 1;
                    match stub.sub_path_idx {
                        SubPath::Path(index) => {
                            assert!((9..=63).contains(&index), "{name}: sub-path {index}");
                            with_path += 1;
                        }
                        SubPath::Undescribed => {}
                        other => panic!("{name} at {offset}: side road as {other:?}"),
                    }
                }
            }
            let total: f64 = set
                .iter()
                .map(|stub| stub.relative_probability_percent.expect("probability"))
                .sum();
            assert!(
                (total - 100.0).abs() < 1e-9,
                "{name} at {offset}: {total} %"
            );
        }
        assert_eq!(side, side_road_count(&horizon), "{name}");
        assert_eq!(side, counts.side_road);
        assert_eq!(side - with_path, counts.side_road_without_path);
        // An index goes to a new node only `reuse_after_m` after its previous one, and no
        // STUB of the previous node goes out after the new node's first one.
        // New STUBs come in offset order: unwrap their 13-bit offsets along the way.
        let mut last_use: BTreeMap<u8, (u16, i64)> = BTreeMap::new();
        let (mut wire_before, mut unwrapped_m) = (0u16, 0i64);
        for (_, stub) in &stubs {
            let SubPath::Path(index) = stub.sub_path_idx else {
                continue;
            };
            let offset = stub.offset_m.expect("offset");
            if !stub.retr {
                unwrapped_m += (i64::from(offset) - i64::from(wire_before)).rem_euclid(8191);
                wire_before = offset;
            }
            match last_use.get(&index) {
                Some(&(previous, previous_m)) if previous != offset => {
                    assert!(
                        !stub.retr,
                        "{name}: sub-path {index} re-sent for an old node"
                    );
                    assert!(
                        (unwrapped_m - previous_m) as f64 >= reuse_after_m,
                        "{name}: sub-path {index} again after {} m",
                        unwrapped_m - previous_m
                    );
                    last_use.insert(index, (offset, unwrapped_m));
                }
                Some(_) => {}
                None => {
                    last_use.insert(index, (offset, unwrapped_m));
                }
            }
        }
        // The most side roads within one reuse distance: more than 55 cannot all have a
        // sub-path at once.
        let side_offsets_m: Vec<f64> = horizon
            .points()
            .iter()
            .filter(|point| matches!(point.kind, PointKind::SideRoad { .. }))
            .map(|point| point.offset_m)
            .collect();
        let densest = (0..side_offsets_m.len())
            .map(|first| {
                side_offsets_m[first..]
                    .iter()
                    .take_while(|&&offset_m| offset_m - side_offsets_m[first] < reuse_after_m)
                    .count()
            })
            .max()
            .unwrap_or(0);
        if densest <= 55 {
            assert_eq!(counts.side_road_without_path, 0, "{name}");
        }
        println!(
            "{name}: {:.1} km, {} nodes with STUBs, {side} side roads, {with_path} with a sub-path ({} indices), {} as SubPathIdx 5; most side roads within {reuse_after_m} m: {densest}",
            horizon.length_m() / 1000.0,
            nodes.len(),
            last_use.len(),
            side - with_path,
        );
        // A 4 km horizon needs fewer indices at once: every side road gets a sub-path.
        let (provider, _) = stub_frames(
            &horizon,
            ProviderConfig {
                horizon_length_m: 4000.0,
                ..ProviderConfig::default()
            },
        );
        assert_eq!(
            provider.planned_counts().side_road_without_path,
            0,
            "{name}"
        );
        // Without side roads, STUBs only where the route turns.
        let (provider, stubs) = stub_frames(
            &horizon,
            ProviderConfig {
                side_roads: SideRoads::None,
                ..ProviderConfig::default()
            },
        );
        let turns = horizon
            .points()
            .iter()
            .filter(|point| matches!(point.kind, PointKind::JunctionTurn { .. }))
            .count();
        assert_eq!(provider.planned_counts().side_road, 0);
        assert_eq!(provider.planned_counts().stub, turns, "{name}");
        assert!(stubs
            .iter()
            .all(|(_, stub)| stub.sub_path_idx == SubPath::ParentContinuation));
    }
}

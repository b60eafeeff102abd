//! The STUBs of the route's junctions: per node the continuation of the main path
//! (SubPathIdx 6) and, with [`SideRoads::Announce`], one STUB per side road with a sub-path
//! of its own, the node's probability shared by a fixed rule (`docs/adasis.md` §5).

use std::collections::{BTreeMap, VecDeque};

use rtdas_horizon::{Horizon, PointKind, RoadForm, MAX_FUNCTIONAL_ROAD_CLASS};

use crate::codes::TriState;
use crate::path_codes::SubPath;
use crate::provider::config::{ProviderConfig, SideRoads};
use crate::provider::mapping::{form_of_way, wire_offset_m, wire_turn_angle_deg, MAIN_PATH_IDX};
use crate::provider::plan::{metres, Kind, Planned};
use crate::stub::Stub;

/// RelativeProbability codes of a whole node (30 codes = 100 %, 100/30 % each).
pub(crate) const PROBABILITY_CODES: u8 = 30;

/// At most this many codes (50 %) go to the side roads of one node together.
pub(crate) const MAX_SIDE_CODES: u8 = 15;

/// The first sub-path index of side roads (8 is the main path).
pub(crate) const FIRST_SIDE_PATH_IDX: u8 = MAIN_PATH_IDX + 1;

/// The last path index (6 bits).
pub(crate) const LAST_PATH_IDX: u8 = 63;

/// One side road of a node.
#[derive(Debug, Clone, Copy, PartialEq)]
struct SideRoad {
    turn_angle_deg: f64,
    functional_road_class: u8,
    road_form: RoadForm,
}

/// A junction node of the route: the turn the route takes there (if a `JunctionTurn`) and
/// the side roads.
#[derive(Debug, Clone, Default)]
struct Node {
    turn_angle_deg: Option<f64>,
    side_roads: Vec<SideRoad>,
}

/// The nodes of a horizon by whole metre (features of one metre are one node).
fn nodes(horizon: &Horizon, side_roads: SideRoads) -> BTreeMap<i64, Node> {
    let mut nodes: BTreeMap<i64, Node> = BTreeMap::new();
    for point in horizon.points() {
        match point.kind {
            PointKind::JunctionTurn { turn_angle_deg } => {
                let node = nodes.entry(metres(point.offset_m)).or_default();
                // Two turns in one metre: the first one is the route's.
                node.turn_angle_deg.get_or_insert(turn_angle_deg);
            }
            PointKind::SideRoad {
                turn_angle_deg,
                functional_road_class,
                road_form,
            } if side_roads == SideRoads::Announce => {
                nodes
                    .entry(metres(point.offset_m))
                    .or_default()
                    .side_roads
                    .push(SideRoad {
                        turn_angle_deg,
                        functional_road_class,
                        road_form,
                    });
            }
            _ => {}
        }
    }
    nodes
}

/// The probability codes of a node's side roads and of its continuation: a side road of
/// functional road class `c` (1..=6) weighs `7 − c` codes (class 1 ≈ 20 %, class 6 ≈
/// 3.3 %); when they sum to more than [`MAX_SIDE_CODES`] (50 %) they are scaled down to it
/// (rounded down, at least 1 code: 0 would mean "not allowed"); the continuation keeps the
/// rest of the 30 codes (at least half of the node).
pub(crate) fn probability_codes(classes: &[u8]) -> (Vec<u8>, u8) {
    let weights: Vec<u32> = classes
        .iter()
        .map(|&class| u32::from(MAX_FUNCTIONAL_ROAD_CLASS + 1 - class.clamp(1, 6)))
        .collect();
    let total: u32 = weights.iter().sum();
    let max = u32::from(MAX_SIDE_CODES);
    let codes: Vec<u8> = weights
        .iter()
        .map(|&weight| {
            let scaled = if total > max {
                (weight * max / total).max(1)
            } else {
                weight
            };
            scaled as u8
        })
        .collect();
    let side: u32 = codes.iter().map(|&code| u32::from(code)).sum();
    let continuation = u32::from(PROBABILITY_CODES).saturating_sub(side).max(1) as u8;
    (codes, continuation)
}

/// Percent of a RelativeProbability code count.
fn percent(codes: u8) -> f64 {
    f64::from(codes) * 100.0 / f64::from(PROBABILITY_CODES)
}

/// Hands out side-road sub-path indices in offset order: an index is free again
/// `reuse_after_m` after the node it last went to (once no STUB of that node can still be
/// sent or retransmitted when the next node's STUB first goes out, see `docs/adasis.md` §5).
struct SubPathPool {
    /// (index, the first node offset it may go to), in the order they become free.
    free: VecDeque<(u8, i64)>,
    reuse_after_m: i64,
}

impl SubPathPool {
    fn new(reuse_after_m: i64) -> Self {
        SubPathPool {
            free: (FIRST_SIDE_PATH_IDX..=LAST_PATH_IDX)
                .map(|index| (index, i64::MIN))
                .collect(),
            reuse_after_m,
        }
    }

    /// An index for a node at `offset_m` (nodes asked for in offset order), or `None` if
    /// every index is still in use.
    fn take(&mut self, offset_m: i64) -> Option<u8> {
        match self.free.front() {
            Some(&(index, free_from_m)) if free_from_m <= offset_m => {
                self.free.pop_front();
                self.free
                    .push_back((index, offset_m.saturating_add(self.reuse_after_m)));
                Some(index)
            }
            _ => None,
        }
    }
}

/// A STUB on the main path at `offset_m` (Retr and counter clear).
fn stub(offset_m: i64, kind: Kind, fields: StubFields) -> Planned {
    Planned {
        offset_m,
        kind,
        message: crate::message::Message::Stub(Stub {
            offset_m: Some(wire_offset_m(offset_m)),
            cyc_cnt: 0,
            path_idx: MAIN_PATH_IDX,
            sub_path_idx: fields.sub_path,
            retr: false,
            update: false,
            relative_probability_percent: Some(percent(fields.probability_codes)),
            functional_road_class: Some(fields.functional_road_class),
            part_of_calculated_route: Some(fields.on_route),
            complex_intersection: Some(TriState::Unknown),
            form_of_way: fields.road_form.map(form_of_way),
            turn_angle_deg: fields.turn_angle_deg.map(wire_turn_angle_deg),
            last_stub_at_offset: fields.last,
            right_of_way: 0,
            num_lanes_opposite_dir: 0,
            num_lanes_driving_dir: 0,
        }),
    }
}

/// What differs between the STUBs of a node.
struct StubFields {
    sub_path: SubPath,
    probability_codes: u8,
    /// 0: unknown (the route's own class is not in the horizon).
    functional_road_class: u8,
    on_route: TriState,
    road_form: Option<RoadForm>,
    turn_angle_deg: Option<f64>,
    last: bool,
}

/// The junction STUBs of a route horizon, in offset order (per node the continuation
/// first, then the side roads in the horizon's order, the last with LastStubAtOffset).
/// Side roads beyond the free sub-path indices get SubPathIdx 5 (a branch without a path).
pub(crate) fn junction_stubs(horizon: &Horizon, config: &ProviderConfig) -> Vec<Planned> {
    // An index's node is out of the horizon's sending window and of the carousel
    // (which starts at most 1.5 × spacing behind the vehicle) before the next node's
    // STUB, `horizon_length_m` ahead, first goes out.
    let reuse_after_m = metres(config.horizon_length_m + 2.0 * config.max_spot_spacing_m);
    let mut pool = SubPathPool::new(reuse_after_m);
    let mut planned = Vec::new();
    for (offset_m, node) in nodes(horizon, config.side_roads) {
        if node.side_roads.is_empty() && node.turn_angle_deg.is_none() {
            continue;
        }
        let classes: Vec<u8> = node
            .side_roads
            .iter()
            .map(|side| side.functional_road_class)
            .collect();
        let (side_codes, continuation_codes) = probability_codes(&classes);
        planned.push(stub(
            offset_m,
            Kind::Stub,
            StubFields {
                sub_path: SubPath::ParentContinuation,
                probability_codes: continuation_codes,
                functional_road_class: 0,
                on_route: TriState::Yes,
                road_form: None,
                turn_angle_deg: node.turn_angle_deg,
                last: node.side_roads.is_empty(),
            },
        ));
        let count = node.side_roads.len();
        for (index, (side, codes)) in node.side_roads.iter().zip(side_codes).enumerate() {
            let sub_path = pool
                .take(offset_m)
                .map_or(SubPath::Undescribed, SubPath::Path);
            planned.push(stub(
                offset_m,
                Kind::SideRoad,
                StubFields {
                    sub_path,
                    probability_codes: codes,
                    functional_road_class: side.functional_road_class,
                    on_route: TriState::No,
                    road_form: Some(side.road_form),
                    turn_angle_deg: Some(side.turn_angle_deg),
                    last: index + 1 == count,
                },
            ));
        }
    }
    planned
}

#[cfg(test)]
mod tests {
    use super::{probability_codes, SubPathPool, FIRST_SIDE_PATH_IDX, LAST_PATH_IDX};

    #[test]
    fn probabilities_sum_to_the_whole_node() {
        // (classes, side codes, continuation codes)
        let cases: [(&[u8], &[u8], u8); 6] = [
            (&[], &[], 30),
            (&[6], &[1], 29),
            (&[3, 6], &[4, 1], 25),
            (&[1, 1], &[6, 6], 18),
            // 6 + 6 + 5 = 17 > 15: scaled by 15/17, rounded down.
            (&[1, 1, 2], &[5, 5, 4], 16),
            (&[6, 6, 6, 6, 6, 6], &[1, 1, 1, 1, 1, 1], 24),
        ];
        for (classes, side, continuation) in cases {
            let (got_side, got_continuation) = probability_codes(classes);
            assert_eq!(got_side, side, "classes {classes:?}");
            assert_eq!(got_continuation, continuation, "classes {classes:?}");
            let total: u32 =
                got_side.iter().map(|&c| u32::from(c)).sum::<u32>() + u32::from(got_continuation);
            assert_eq!(total, 30, "classes {classes:?}");
            assert!(got_side
                .iter()
                .all(|&code| code >= 1 && code < got_continuation));
        }
    }

    #[test]
    fn indices_come_back_after_the_reuse_distance() {
        let mut pool = SubPathPool::new(1000);
        let count = usize::from(LAST_PATH_IDX - FIRST_SIDE_PATH_IDX + 1);
        let first: Vec<Option<u8>> = (0..count).map(|i| pool.take(i as i64)).collect();
        assert_eq!(first[0], Some(FIRST_SIDE_PATH_IDX));
        assert_eq!(first[count - 1], Some(LAST_PATH_IDX));
        // All in use until 1000 m after the first node.
        assert_eq!(pool.take(999), None);
        assert_eq!(pool.take(1000), Some(FIRST_SIDE_PATH_IDX));
        assert_eq!(pool.take(1000), None);
        assert_eq!(pool.take(1001), Some(FIRST_SIDE_PATH_IDX + 1));
    }
}

//! Building the [`PathHorizon`] of the most probable path ahead from the path tree
//! (spec §5.10): follow the on-route or most probable branch at every node ahead, cut at
//! what is known and at the first possible hole, re-base to the horizon start. The
//! branches not taken at a node become the horizon's side roads.

use rtdas_horizon::{
    Horizon, PathHorizon, PointFeature, PointKind, Segment, MAX_FUNCTIONAL_ROAD_CLASS,
    MIN_FUNCTIONAL_ROAD_CLASS,
};

use crate::path_codes::SubPath;
use crate::provider::mapping::{speed_mps, SpeedLimitClass, TrafficSignCodes};
use crate::reconstruct::config::{Interpolation, SpeedLimitCarrier};
use crate::reconstruct::path_tree::{Branch, PathData, Spot, PATH_COUNT};
use crate::reconstruct::track::Track;
use crate::reconstruct::unavailable::Unavailable;
use crate::reconstruct::Reconstructor;

/// The point kind of a sign-type code (junction turns come from STUBs, not signs).
pub(crate) fn point_kind(code: u8, codes: &TrafficSignCodes) -> Option<PointKind> {
    let table = [
        (codes.stop, PointKind::Stop),
        (codes.give_way, PointKind::GiveWay),
        (codes.traffic_signals, PointKind::TrafficSignals),
        (codes.pedestrian_crossing, PointKind::PedestrianCrossing),
        (codes.speed_bump, PointKind::SpeedBump),
        (codes.end_of_route, PointKind::EndOfRoute),
    ];
    table
        .iter()
        .find(|(table_code, _)| *table_code == code)
        .map(|&(_, kind)| kind)
}

/// One stretch of the way ahead on one path: `[from_m, to_m]`.
#[derive(Debug, Clone, Copy)]
struct Piece {
    path_idx: u8,
    from_m: i64,
    to_m: i64,
}

/// The first entry offset of a track, if the track has none at or before `at_m`.
fn missing_at<V: PartialEq + Copy>(track: &Track<i64, V>, at_m: i64) -> Option<Option<i64>> {
    match track.last_at_or_before(at_m) {
        Some(_) => None,
        None => Some(track.entries().first().map(|entry| entry.0)),
    }
}

/// Where the horizon of `path` can start at the earliest, at or after `start_m`: where
/// every governing track has an entry in force; `Err(what)` if that lies beyond `vehicle_m`.
fn usable_start(
    path: &PathData,
    start_m: i64,
    vehicle_m: i64,
    with_signs: bool,
) -> Result<i64, &'static str> {
    let mut usable_m = start_m;
    let mut check = |what: &'static str, missing: Option<Option<i64>>| match missing {
        None => Ok(()),
        Some(Some(first_m)) if first_m <= vehicle_m => {
            usable_m = usable_m.max(first_m);
            Ok(())
        }
        Some(_) => Err(what),
    };
    check("segment", missing_at(&path.segments, start_m))?;
    check("curvature", missing_at(&path.curvature, start_m))?;
    check("slope", missing_at(&path.slope, start_m))?;
    if with_signs {
        check("speed limit", missing_at(&path.speed_signs, start_m))?;
    }
    Ok(usable_m)
}

/// The branches of the node at `offset_m` on `path` (entries `range`).
fn node_choice(
    reconstructor: &Reconstructor,
    branches: &[((i64, u16), Branch)],
) -> (Option<(u8, Branch)>, Option<Branch>) {
    let continuation = branches
        .iter()
        .find(|(_, branch)| branch.sub_path == SubPath::ParentContinuation)
        .map(|(_, branch)| *branch);
    let mut best: Option<(u8, Branch)> = None;
    let mut child_percent = 0.0;
    for (_, branch) in branches {
        let SubPath::Path(child) = branch.sub_path else {
            continue;
        };
        if reconstructor.tree.get(child).is_none() {
            continue;
        }
        child_percent += branch.probability_percent.unwrap_or(0.0);
        if best.is_none_or_less(branch) {
            best = Some((child, *branch));
        }
    }
    let continuation_preference = continuation.map_or(
        (false, ((100.0 - child_percent).max(0.0) * 1000.0) as i64),
        |branch| branch.preference(),
    );
    match best {
        Some((child, branch)) if branch.preference() > continuation_preference => {
            (Some((child, branch)), continuation)
        }
        _ => (None, continuation),
    }
}

/// `None`, or a branch less preferred than `branch`.
trait LessPreferred {
    fn is_none_or_less(&self, branch: &Branch) -> bool;
}

impl LessPreferred for Option<(u8, Branch)> {
    fn is_none_or_less(&self, branch: &Branch) -> bool {
        match self {
            None => true,
            Some((_, best)) => best.preference() < branch.preference(),
        }
    }
}

/// Appends the side roads of a node: every branch but the `taken` one that says where it
/// goes and how important it is (a turn angle and a functional road class 1..=6).
fn side_roads(
    node_m: i64,
    branches: &[((i64, u16), Branch)],
    taken: SubPath,
    out: &mut Vec<(i64, PointKind)>,
) {
    for (_, branch) in branches {
        if branch.sub_path == taken {
            continue;
        }
        let class = branch.functional_road_class.filter(|class| {
            (MIN_FUNCTIONAL_ROAD_CLASS..=MAX_FUNCTIONAL_ROAD_CLASS).contains(class)
        });
        if let (Some(turn_angle_deg), Some(functional_road_class)) = (branch.turn_angle_deg, class)
        {
            out.push((
                node_m,
                PointKind::SideRoad {
                    turn_angle_deg,
                    functional_road_class,
                    road_form: branch.road_form,
                },
            ));
        }
    }
}

/// Walks the most probable way from `path_idx` at `start_m` to where knowledge ends (or
/// `limit_m`); returns the pieces and the nodes' features (junction turns, side roads).
fn walk(
    reconstructor: &Reconstructor,
    path_idx: u8,
    start_m: i64,
    vehicle_m: i64,
    limit_m: i64,
) -> (Vec<Piece>, Vec<(i64, PointKind)>) {
    let mut pieces = Vec::new();
    let mut turns = Vec::new();
    let (mut current, mut from_m) = (path_idx, start_m);
    for _ in 0..PATH_COUNT {
        let Some(path) = reconstructor.tree.get(current) else {
            break;
        };
        let end_m = path.extent_m.unwrap_or(from_m).min(limit_m).max(from_m);
        let entries = path.branches.entries();
        let mut index = path.branches.first_at_or_after((from_m, 0));
        let mut switched = None;
        while index < entries.len() && entries[index].0 .0 <= end_m {
            let node_m = entries[index].0 .0;
            let node_end = index + entries[index..].partition_point(|entry| entry.0 .0 == node_m);
            let (child, continuation) =
                if node_m < vehicle_m || (node_m == from_m && !pieces.is_empty()) {
                    (
                        None,
                        entries[index..node_end]
                            .iter()
                            .find(|(_, b)| b.sub_path == SubPath::ParentContinuation)
                            .map(|(_, b)| *b),
                    )
                } else {
                    node_choice(reconstructor, &entries[index..node_end])
                };
            let node = &entries[index..node_end];
            match child {
                Some((child, branch)) => {
                    if let Some(turn_angle_deg) = branch.turn_angle_deg {
                        turns.push((node_m, PointKind::JunctionTurn { turn_angle_deg }));
                    }
                    side_roads(node_m, node, branch.sub_path, &mut turns);
                    switched = Some((child, node_m));
                    break;
                }
                None => {
                    if let Some(turn_angle_deg) =
                        continuation.and_then(|branch| branch.turn_angle_deg)
                    {
                        turns.push((node_m, PointKind::JunctionTurn { turn_angle_deg }));
                    }
                    side_roads(node_m, node, SubPath::ParentContinuation, &mut turns);
                }
            }
            index = node_end;
        }
        match switched {
            Some((child, node_m)) => {
                pieces.push(Piece {
                    path_idx: current,
                    from_m,
                    to_m: node_m,
                });
                current = child;
                from_m = node_m;
            }
            None => {
                pieces.push(Piece {
                    path_idx: current,
                    from_m,
                    to_m: end_m,
                });
                break;
            }
        }
    }
    (pieces, turns)
}

/// The value of a profile on `[from_m, to_m)`: the spot in force at `from_m`, or for a
/// linear spot the interpolation at the middle. `Err(())` where the profile is not
/// available.
fn profile_value(
    track: &Track<i64, Spot>,
    from_m: i64,
    to_m: i64,
    linear_curvature: bool,
) -> Result<f64, ()> {
    let entries = track.entries();
    let index = track.last_at_or_before(from_m).ok_or(())?;
    let (spot_m, spot) = entries[index];
    let value = spot.value.ok_or(())?;
    if !(spot.linear || linear_curvature) {
        return Ok(value);
    }
    match entries.get(index + 1) {
        Some(&(
            next_m,
            Spot {
                value: Some(next), ..
            },
        )) if next_m > spot_m => {
            let middle_m = (from_m + to_m) as f64 / 2.0;
            let fraction = (middle_m - spot_m as f64) / (next_m - spot_m) as f64;
            Ok(value + (next - value) * fraction.clamp(0.0, 1.0))
        }
        _ => Ok(value),
    }
}

/// Appends the segments of `piece` to `segments`; returns where they end (earlier than
/// `piece.to_m` where a profile stops being available or a value is missing).
fn piece_segments(
    reconstructor: &Reconstructor,
    path: &PathData,
    piece: Piece,
    segments: &mut Vec<Segment>,
) -> i64 {
    let config = &reconstructor.config;
    let mut cuts: Vec<i64> = Vec::new();
    /// Appends the offsets of `entries` strictly inside the piece.
    fn inside<V>(entries: &[(i64, V)], piece: Piece, cuts: &mut Vec<i64>) {
        let first = entries.partition_point(|entry| entry.0 <= piece.from_m);
        cuts.extend(
            entries[first..]
                .iter()
                .map(|entry| entry.0)
                .take_while(|&offset_m| offset_m < piece.to_m),
        );
    }
    inside(path.segments.entries(), piece, &mut cuts);
    inside(path.curvature.entries(), piece, &mut cuts);
    inside(path.slope.entries(), piece, &mut cuts);
    if config.speed_limit_carrier == SpeedLimitCarrier::TrafficSign {
        inside(path.speed_signs.entries(), piece, &mut cuts);
    }
    cuts.push(piece.to_m);
    cuts.sort_unstable();
    cuts.dedup();
    let linear_curvature = config.curvature_interpolation == Interpolation::Linear;
    let mut from_m = piece.from_m;
    for to_m in cuts {
        if to_m <= from_m {
            continue;
        }
        let Some(attributes) = path
            .segments
            .last_at_or_before(from_m)
            .map(|index| path.segments.entries()[index].1)
        else {
            return from_m;
        };
        let (Ok(curvature_per_m), Ok(slope_percent)) = (
            profile_value(&path.curvature, from_m, to_m, linear_curvature),
            profile_value(&path.slope, from_m, to_m, false),
        ) else {
            return from_m;
        };
        let speed_limit_mps = match config.speed_limit_carrier {
            SpeedLimitCarrier::TrafficSign => {
                let Some(index) = path.speed_signs.last_at_or_before(from_m) else {
                    return from_m;
                };
                path.speed_signs.entries()[index]
                    .1
                    .map(|value| speed_mps(f64::from(value), reconstructor.speed_units))
            }
            SpeedLimitCarrier::SegmentClass => {
                match config
                    .speed_limit_classes
                    .class(attributes.speed_limit_class)
                {
                    SpeedLimitClass::Limit(value) => {
                        Some(speed_mps(value, reconstructor.speed_units))
                    }
                    SpeedLimitClass::NoLimit | SpeedLimitClass::Unknown => None,
                }
            }
        };
        segments.push(Segment {
            length_m: (to_m - from_m) as f64,
            slope_percent,
            curvature_per_m,
            speed_limit_mps,
            road_form: attributes.road_form,
            flags: attributes.flags,
        });
        from_m = to_m;
    }
    from_m
}

/// The path horizon of the vehicle on `path_idx` at `vehicle_m`.
pub(crate) fn build(
    reconstructor: &Reconstructor,
    path_idx: u8,
    vehicle_m: i64,
) -> Result<PathHorizon, Unavailable> {
    let config = &reconstructor.config;
    let Some(path) = reconstructor.tree.get(path_idx) else {
        return Err(Unavailable::UnknownPath { path_idx });
    };
    let with_signs = config.speed_limit_carrier == SpeedLimitCarrier::TrafficSign;
    let start_m = usable_start(
        path,
        reconstructor.start_m.min(vehicle_m),
        vehicle_m,
        with_signs,
    )
    .map_err(|what| Unavailable::Incomplete {
        path_idx,
        what,
        vehicle_offset_m: vehicle_m,
    })?;
    let limit_m = reconstructor.loss.limit_m().unwrap_or(i64::MAX);
    if limit_m <= vehicle_m {
        return Err(Unavailable::DataLost {
            hole_offset_m: limit_m,
            vehicle_offset_m: vehicle_m,
        });
    }
    let (pieces, turns) = walk(reconstructor, path_idx, start_m, vehicle_m, limit_m);
    let mut segments = Vec::new();
    let mut end_m = start_m;
    let mut points = Vec::new();
    for (index, piece) in pieces.iter().enumerate() {
        let Some(piece_path) = reconstructor.tree.get(piece.path_idx) else {
            break;
        };
        if index > 0
            && usable_start(piece_path, piece.from_m, piece.from_m, with_signs) != Ok(piece.from_m)
        {
            break;
        }
        end_m = piece_segments(reconstructor, piece_path, *piece, &mut segments);
        let last = index + 1 == pieces.len() || end_m < piece.to_m;
        let entries = piece_path.points.entries();
        for &((offset_m, code), ()) in
            &entries[piece_path.points.first_at_or_after((piece.from_m, 0))..]
        {
            if offset_m > end_m || (offset_m == end_m && !last) {
                break;
            }
            if let Some(kind) = point_kind(code, &config.traffic_signs) {
                points.push(PointFeature {
                    offset_m: (offset_m - start_m) as f64,
                    kind,
                });
            }
        }
        if last {
            break;
        }
    }
    for &(offset_m, kind) in &turns {
        if offset_m >= start_m && offset_m <= end_m {
            points.push(PointFeature {
                offset_m: (offset_m - start_m) as f64,
                kind,
            });
        }
    }
    let ends_route = points
        .iter()
        .any(|point| point.kind == PointKind::EndOfRoute);
    let ahead_m = (end_m - vehicle_m) as f64;
    if segments.is_empty() || (ahead_m < config.min_ahead_m && !ends_route) {
        return Err(Unavailable::TooShort {
            ahead_m,
            required_m: config.min_ahead_m,
        });
    }
    let horizon = Horizon::new(segments, points).map_err(|error| Unavailable::Inconsistent {
        problem: error.to_string(),
    })?;
    Ok(PathHorizon {
        path_id: reconstructor.path_id(path_idx),
        start_offset_m: start_m as f64,
        horizon,
        revision: reconstructor.revision,
    })
}

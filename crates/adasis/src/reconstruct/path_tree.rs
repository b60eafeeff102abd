//! The path tree (spec §3, §5.4–5.5): per path its data tracks, keyed by unwrapped offset;
//! sub-paths hang off STUBs; pruning keeps what the vehicle can still reach.

use rtdas_horizon::{RoadForm, SegmentFlags};

use crate::codes::TriState;
use crate::path_codes::SubPath;
use crate::provider::mapping::TURN_ANGLE_STEP_DEG;
use crate::reconstruct::below_bound::BelowBound;
use crate::reconstruct::track::Track;

/// Number of path indices (6 bits).
pub(crate) const PATH_COUNT: usize = 64;

/// SEGMENT attributes rtdas uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SegmentAttributes {
    /// Form of way, mapped.
    pub(crate) road_form: RoadForm,
    /// Tunnel, bridge, built-up area.
    pub(crate) flags: SegmentFlags,
    /// EffectiveSpeedLimit class code.
    pub(crate) speed_limit_class: u8,
}

/// A profile spot: the value (`None`: not available from here on) and whether the profile
/// is linear between spots.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Spot {
    /// Curvature in 1/m (left positive) or slope in percent.
    pub(crate) value: Option<f64>,
    /// Interpolate linearly towards the next spot.
    pub(crate) linear: bool,
}

/// What a STUB says about one branch at a node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Branch {
    /// The branch: a sub-path, the parent's continuation (6) or an undescribed branch (5).
    pub(crate) sub_path: SubPath,
    /// Probability of taking it, percent.
    pub(crate) probability_percent: Option<f64>,
    /// On the calculated route.
    pub(crate) on_route: Option<TriState>,
    /// Turn angle, degrees, rtdas's sense (left positive, (-180, 180]).
    pub(crate) turn_angle_deg: Option<f64>,
    /// Functional road class of the branch (0 unknown, 1..=6).
    pub(crate) functional_road_class: Option<u8>,
    /// Form of way of the branch, mapped.
    pub(crate) road_form: RoadForm,
}

impl Branch {
    /// How strongly the branch is the way ahead: on-route first, then probability.
    pub(crate) fn preference(&self) -> (bool, i64) {
        (
            self.on_route == Some(TriState::Yes),
            self.probability_percent.map_or(-1, |p| (p * 1000.0) as i64),
        )
    }
}

/// The key of a branch at its node: the SubPathIdx code, except for undescribed branches
/// (SubPathIdx 5), of which a node may have several: 256 + their TurnAngle code (512
/// without one), so that each keeps its entry and a retransmission finds it again.
pub(crate) fn branch_key(sub_path: SubPath, wire_turn_angle_deg: Option<f64>) -> u16 {
    match sub_path {
        SubPath::Undescribed => wire_turn_angle_deg.map_or(512, |angle_deg| {
            256 + (angle_deg / TURN_ANGLE_STEP_DEG).round().clamp(0.0, 255.0) as u16
        }),
        other => other.code() as u16,
    }
}

/// The data of one path.
#[derive(Debug, Clone, Default)]
pub(crate) struct PathData {
    /// The parent path and the offset of the branch point on it.
    pub(crate) parent: Option<(u8, i64)>,
    /// SEGMENT attributes by offset.
    pub(crate) segments: Track<i64, SegmentAttributes>,
    /// Curvature spots by offset.
    pub(crate) curvature: Track<i64, Spot>,
    /// Slope spots by offset.
    pub(crate) slope: Track<i64, Spot>,
    /// Speed-limit signs by offset: the value byte, `None` for no limit.
    pub(crate) speed_signs: Track<i64, Option<u8>>,
    /// Point-feature signs by (offset, sign-type code).
    pub(crate) points: Track<(i64, u8), ()>,
    /// Branches by (offset, [`branch_key`]).
    pub(crate) branches: Track<(i64, u16), Branch>,
    /// The largest offset of any data message received on the path (what is known ends
    /// there), m.
    pub(crate) extent_m: Option<i64>,
}

impl PathData {
    /// Prunes entries behind `start_m`, keeping those in force there. Returns how many
    /// entries went.
    pub(crate) fn prune_before(&mut self, start_m: i64) -> usize {
        self.segments.prune_before(start_m, true)
            + self.curvature.prune_before(start_m, true)
            + self.slope.prune_before(start_m, true)
            + self.speed_signs.prune_before(start_m, true)
            + self.points.prune_before((start_m, 0), false)
            + self.branches.prune_before((start_m, 0), false)
    }

    /// Records that data at `offset_m` was received.
    #[inline]
    pub(crate) fn extend_to(&mut self, offset_m: i64) {
        if self.extent_m.is_none_or_below(offset_m) {
            self.extent_m = Some(offset_m);
        }
    }
}

/// Every path, by index.
#[derive(Debug, Clone)]
pub(crate) struct PathTree {
    paths: Vec<Option<PathData>>,
}

impl Default for PathTree {
    fn default() -> Self {
        PathTree {
            paths: vec![None; PATH_COUNT],
        }
    }
}

impl PathTree {
    /// The data of path `index`, if any.
    pub(crate) fn get(&self, index: u8) -> Option<&PathData> {
        self.paths.get(usize::from(index)).and_then(Option::as_ref)
    }

    /// The data of path `index`, created empty if absent (`None` for an index above 63).
    #[inline]
    pub(crate) fn get_or_create(&mut self, index: u8) -> Option<(&mut PathData, bool)> {
        let slot = self.paths.get_mut(usize::from(index))?;
        let created = slot.is_none();
        Some((slot.get_or_insert_with(PathData::default), created))
    }

    /// Links `child` to `parent` at `branch_m`. A child already hanging elsewhere is a
    /// reused index: it and its descendants are dropped first (spec §5.5 a). Returns the
    /// number of paths dropped.
    pub(crate) fn link(&mut self, parent: u8, branch_m: i64, child: u8) -> usize {
        if parent == child || usize::from(child) >= PATH_COUNT {
            return 0;
        }
        // A link that would make a cycle is refused.
        if self.is_ancestor(child, parent) {
            return 0;
        }
        let mut dropped = 0;
        if let Some(existing) = self.get(child) {
            match existing.parent {
                Some(link) if link == (parent, branch_m) => return 0,
                // Data that came before its STUB: adopt it.
                None => {}
                Some(_) => dropped = self.remove_subtree(child),
            }
        }
        if let Some((data, _)) = self.get_or_create(child) {
            data.parent = Some((parent, branch_m));
        }
        dropped
    }

    /// Whether `ancestor` is `path` or above it.
    pub(crate) fn is_ancestor(&self, ancestor: u8, path: u8) -> bool {
        let mut current = Some(path);
        for _ in 0..PATH_COUNT {
            match current {
                Some(index) if index == ancestor => return true,
                Some(index) => current = self.get(index).and_then(|data| data.parent).map(|p| p.0),
                None => return false,
            }
        }
        false
    }

    /// Removes `path` and every path below it; returns how many went.
    pub(crate) fn remove_subtree(&mut self, path: u8) -> usize {
        let doomed: Vec<u8> = (0..PATH_COUNT as u8)
            .filter(|&index| self.get(index).is_some() && self.is_ancestor(path, index))
            .collect();
        for &index in &doomed {
            self.paths[usize::from(index)] = None;
        }
        doomed.len()
    }

    /// Keeps `root` (made a root) and the paths below it that branch at or after
    /// `start_m`; prunes the kept paths' entries behind `start_m`. Returns (paths removed,
    /// entries removed).
    pub(crate) fn prune(&mut self, root: u8, start_m: i64) -> (usize, usize) {
        let mut paths_removed = 0;
        for index in 0..PATH_COUNT as u8 {
            let Some(data) = self.get(index) else {
                continue;
            };
            let keep = index == root
                || (self.is_ancestor(root, index)
                    && self.branch_chain_ahead(index, root, start_m)
                    && data.parent.is_some());
            if !keep {
                self.paths[usize::from(index)] = None;
                paths_removed += 1;
            }
        }
        let mut entries_removed = 0;
        if let Some(data) = self.paths[usize::from(root)].as_mut() {
            data.parent = None;
            entries_removed += data.prune_before(start_m);
        }
        (paths_removed, entries_removed)
    }

    /// Whether every branch point between `root` and `path` lies at or after `start_m`.
    fn branch_chain_ahead(&self, path: u8, root: u8, start_m: i64) -> bool {
        let mut current = path;
        for _ in 0..PATH_COUNT {
            if current == root {
                return true;
            }
            match self.get(current).and_then(|data| data.parent) {
                Some((parent, branch_m)) if branch_m >= start_m => current = parent,
                _ => return false,
            }
        }
        false
    }

    /// Number of paths held.
    pub(crate) fn len(&self) -> usize {
        self.paths.iter().filter(|path| path.is_some()).count()
    }
}

#[cfg(test)]
mod tests {
    use super::PathTree;

    /// 8 ← 9 at 100 ← 11 at 300; 8 ← 10 at 500.
    fn tree() -> PathTree {
        let mut tree = PathTree::default();
        tree.get_or_create(8);
        assert_eq!(tree.link(8, 100, 9), 0);
        assert_eq!(tree.link(9, 300, 11), 0);
        assert_eq!(tree.link(8, 500, 10), 0);
        tree
    }

    #[test]
    fn pruning_keeps_what_the_vehicle_can_reach() {
        // (root, start, paths left, paths removed)
        let cases: [(u8, i64, &[u8], usize); 4] = [
            (8, 0, &[8, 9, 10, 11], 0),
            (8, 200, &[8, 10], 2),
            (9, 150, &[9, 11], 2),
            (11, 400, &[11], 3),
        ];
        for (root, start_m, left, removed) in cases {
            let mut tree = tree();
            let (paths_removed, _) = tree.prune(root, start_m);
            let kept: Vec<u8> = (0..64).filter(|&index| tree.get(index).is_some()).collect();
            assert_eq!(kept, left, "root {root} start {start_m}");
            assert_eq!(paths_removed, removed, "root {root} start {start_m}");
            assert!(tree.get(root).expect("root kept").parent.is_none());
        }
    }

    #[test]
    fn a_reused_index_drops_the_old_subtree() {
        let mut tree = tree();
        // 9 announced again under 10: 9 and 11 go, 9 is linked anew.
        assert_eq!(tree.link(10, 700, 9), 2);
        assert_eq!(tree.get(9).expect("relinked").parent, Some((10, 700)));
        assert!(tree.get(11).is_none());
        assert_eq!(tree.len(), 3);
        // The same link again changes nothing; a cycle is refused.
        assert_eq!(tree.link(10, 700, 9), 0);
        tree.link(9, 800, 8);
        assert!(tree.get(8).expect("root").parent.is_none());
    }
}

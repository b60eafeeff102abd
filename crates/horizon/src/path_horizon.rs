//! The road ahead as a receiver knows it at one moment, anchored on a path.
//!
//! An electronic-horizon receiver (the ADASIS v2 reconstructor) learns the road a few
//! kilometres at a time and forgets what the vehicle has passed, so its offsets are measured
//! along the path from a fixed origin (for ADASIS, the unwrapped 13-bit offset), not from
//! the vehicle. A [`PathHorizon`] is one snapshot of that knowledge: a validated
//! [`Horizon`] whose offset 0 lies [`PathHorizon::start_offset_m`] metres along the path.
//! Consumers (the advisor) keep their plan until [`PathHorizon::revision`] changes.

use crate::horizon::Horizon;

/// The known road ahead on one path: a [`Horizon`] placed at an offset along the path.
///
/// Offsets inside [`PathHorizon::horizon`] are metres from `start_offset_m`; a path offset
/// `x` is horizon offset `x - start_offset_m`. The horizon ends where knowledge ends; only
/// a [`crate::PointKind::EndOfRoute`] point says that the road itself ends there.
#[derive(Debug, Clone, PartialEq)]
pub struct PathHorizon {
    /// Identity of the path the offsets are measured along. A consumer that sees it change
    /// must drop what it derived from the previous path (a reroute, a new path tree).
    pub path_id: u64,
    /// Where the horizon's offset 0 lies on the path, m from the path's origin.
    pub start_offset_m: f64,
    /// The road from `start_offset_m` on, as far as it is known.
    pub horizon: Horizon,
    /// Changes whenever the content changes (same value, same content).
    pub revision: u64,
}

impl PathHorizon {
    /// Path offset of the end of what is known, m from the path's origin.
    pub fn end_offset_m(&self) -> f64 {
        self.start_offset_m + self.horizon.length_m()
    }

    /// The horizon offset of a path offset, m (negative before the horizon starts).
    pub fn horizon_offset_m(&self, path_offset_m: f64) -> f64 {
        path_offset_m - self.start_offset_m
    }
}

#[cfg(test)]
mod tests {
    use super::PathHorizon;
    use crate::{Horizon, Segment};

    #[test]
    fn offsets_convert_between_path_and_horizon() {
        let horizon = Horizon::new(
            vec![Segment::straight(300.0), Segment::straight(200.0)],
            vec![],
        )
        .expect("valid horizon");
        let path = PathHorizon {
            path_id: 8,
            start_offset_m: 7_900.0,
            horizon,
            revision: 1,
        };
        assert_eq!(path.end_offset_m(), 8_400.0);
        assert_eq!(path.horizon_offset_m(8_000.0), 100.0);
        assert_eq!(path.horizon_offset_m(7_800.0), -100.0);
    }
}

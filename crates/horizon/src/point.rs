//! Point features on the horizon: things at one offset that may demand a lower speed, and
//! the side roads met at junctions (which do not).

use crate::segment::RoadForm;

/// Lowest (most important) functional road class of a side road (motorways).
pub const MIN_FUNCTIONAL_ROAD_CLASS: u8 = 1;
/// Highest (least important) functional road class of a side road (local and minor roads).
pub const MAX_FUNCTIONAL_ROAD_CLASS: u8 = 6;

/// What a point feature is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PointKind {
    /// A stop sign or stop line: the vehicle must stop.
    Stop,
    /// A give-way (yield) line.
    GiveWay,
    /// Traffic signals; the planner's signal policy decides whether they are a stop.
    TrafficSignals,
    /// A pedestrian crossing (zebra or signalled).
    PedestrianCrossing,
    /// A speed bump, hump or other vertical traffic calming.
    SpeedBump,
    /// A turn at a junction: the route leaves the straight-on direction.
    JunctionTurn {
        /// Signed turn angle, degrees: positive to the left, negative to the right, in
        /// (-180, 180]; 0 is straight on.
        turn_angle_deg: f64,
    },
    /// The end of the route (destination): the vehicle stops there.
    EndOfRoute,
    /// A road leaving the junction here that the route does not take (an electronic
    /// horizon's side branch). It demands no speed of its own: the planner ignores it; an
    /// ADASIS v2 provider announces it as a STUB with a sub-path.
    SideRoad {
        /// Signed angle from the incoming direction into the side road, degrees: positive
        /// to the left, negative to the right, in (-180, 180] (as for `JunctionTurn`).
        turn_angle_deg: f64,
        /// Functional road class, [`MIN_FUNCTIONAL_ROAD_CLASS`] (most important, motorways)
        /// ..= [`MAX_FUNCTIONAL_ROAD_CLASS`] (local roads), as ADASIS v2's
        /// FunctionalRoadClass without its unknown and not-available codes.
        functional_road_class: u8,
        /// Form of way of the side road.
        road_form: RoadForm,
    },
}

impl PointKind {
    /// The snake_case name used in files and output (`stop`, `junction_turn`, ...).
    pub fn name(&self) -> &'static str {
        match self {
            PointKind::Stop => "stop",
            PointKind::GiveWay => "give_way",
            PointKind::TrafficSignals => "traffic_signals",
            PointKind::PedestrianCrossing => "pedestrian_crossing",
            PointKind::SpeedBump => "speed_bump",
            PointKind::JunctionTurn { .. } => "junction_turn",
            PointKind::EndOfRoute => "end_of_route",
            PointKind::SideRoad { .. } => "side_road",
        }
    }
}

/// A point feature at an offset along the horizon.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointFeature {
    /// Distance from the start of the horizon, m.
    pub offset_m: f64,
    /// What is there.
    pub kind: PointKind,
}

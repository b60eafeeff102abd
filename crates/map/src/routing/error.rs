//! Errors of snapping and routing.

use crate::osm::BoundingBox;

/// A WGS84 position, in degrees.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LatLon {
    /// Latitude, in degrees (north positive).
    pub lat_deg: f64,
    /// Longitude, in degrees (east positive).
    pub lon_deg: f64,
}

impl LatLon {
    /// A position from latitude and longitude, in degrees.
    pub fn new(lat_deg: f64, lon_deg: f64) -> Self {
        Self { lat_deg, lon_deg }
    }
}

impl From<(f64, f64)> for LatLon {
    /// A position from `(latitude, longitude)` in degrees, as route files store them.
    fn from((lat_deg, lon_deg): (f64, f64)) -> Self {
        LatLon::new(lat_deg, lon_deg)
    }
}

impl std::fmt::Display for LatLon {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "({:.6}, {:.6})", self.lat_deg, self.lon_deg)
    }
}

/// Why no route could be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RoutingError {
    /// A latitude outside ±90°, a longitude outside ±180°, or a non-finite value.
    #[error(
        "({lat_deg}, {lon_deg}) is not a WGS84 position (latitude -90..90, longitude -180..180)"
    )]
    InvalidCoordinate {
        /// The latitude given, in degrees.
        lat_deg: f64,
        /// The longitude given, in degrees.
        lon_deg: f64,
    },
    /// The point lies outside the extract's bounding box.
    #[error("({lat_deg:.6}, {lon_deg:.6}) is outside the map extract ({bbox})")]
    OutsideExtract {
        /// The latitude given, in degrees.
        lat_deg: f64,
        /// The longitude given, in degrees.
        lon_deg: f64,
        /// The extract's bounding box.
        bbox: BoundingBox,
    },
    /// The nearest drivable road is farther than [`super::MAX_SNAP_DISTANCE_M`].
    #[error(
        "({lat_deg:.6}, {lon_deg:.6}) is {distance_m:.0} m from the nearest drivable road \
         (at most {max_m:.0} m allowed)",
        max_m = super::MAX_SNAP_DISTANCE_M
    )]
    TooFarFromRoad {
        /// The latitude given, in degrees.
        lat_deg: f64,
        /// The longitude given, in degrees.
        lon_deg: f64,
        /// Geodesic distance to the nearest drivable road, in m.
        distance_m: f64,
    },
    /// The network has no drivable road at all to snap to.
    #[error("the road network is empty")]
    EmptyNetwork,
    /// No legal route joins the two points (oneway and disconnected roads).
    #[error("no route from {from} to {to}: the roads they snap to are not connected in the direction of travel")]
    NoRoute {
        /// The leg's start.
        from: LatLon,
        /// The leg's end.
        to: LatLon,
    },
}

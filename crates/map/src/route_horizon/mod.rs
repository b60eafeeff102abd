//! The electronic horizon of a route: the planner's distance-indexed road, built from the
//! route's OSM geometry and attributes and an elevation model.
//!
//! The route is resampled every [`RouteHorizonConfig::sample_spacing_m`] along its
//! geodesic length; each interval becomes a horizon segment with
//! * curvature from the route edges' headings, interpolated between edge middles and
//!   differentiated over a distance window (robust to OSM's uneven node spacing and to
//!   where the samples fall; exact for circles drawn as regular polygons), positive to the
//!   left;
//! * slope from the DEM at the samples, interpolated straight across bridges and tunnels
//!   (the DEM is ground level there), smoothed by a moving average;
//! * the speed limit, form of way and flags of the OSM way under the interval's middle.
//!
//! Point features are the nodes' stop, give-way, signal, crossing and traffic-calming tags
//! that apply to the direction of travel, junction turns where the route leaves one road for
//! another at an angle, the side roads of every junction (the roads the route does not take,
//! with their angle, functional road class and form) and the end of the route.

mod elevation_profile;
mod geometry;
mod points;

use rtdas_horizon::{Horizon, HorizonError, RoadForm, Segment, SegmentFlags};
use thiserror::Error;

use crate::dem::{DemError, ElevationModel};
use crate::route::{HighwayClass, MaxspeedSource, Route, WayAttributes};

pub use self::geometry::{geodesic_distance_m, Sample};

/// Settings of the route-to-horizon conversion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RouteHorizonConfig {
    /// Distance between samples (segment length), m.
    pub sample_spacing_m: f64,
    /// Window over which the heading is differentiated for the curvature, m.
    pub curvature_window_m: f64,
    /// Window of the moving average over elevations, m.
    pub elevation_smoothing_m: f64,
    /// Smaller direction changes at a junction are not junction turns, degrees.
    pub junction_turn_min_deg: f64,
    /// Distance before and after a junction over which the turn angle is measured, m.
    pub junction_turn_window_m: f64,
    /// Slopes are clamped to this magnitude, percent (DEM artefacts on steep valley sides).
    pub max_slope_percent: f64,
    /// Curvatures are clamped to this magnitude, 1/m (a 5 m radius).
    pub max_curvature_per_m: f64,
    /// A stretch shorter than this whose ways have no explicit limit, between two stretches
    /// with the same explicit limit, takes that limit, m (an untagged bridge or short way
    /// in a signed 60 zone is in the zone: the class default would be a spike).
    pub limit_gap_max_m: f64,
}

impl Default for RouteHorizonConfig {
    fn default() -> Self {
        RouteHorizonConfig {
            sample_spacing_m: 5.0,
            curvature_window_m: 5.0,
            elevation_smoothing_m: 90.0,
            junction_turn_min_deg: 30.0,
            junction_turn_window_m: 15.0,
            max_slope_percent: 25.0,
            max_curvature_per_m: 0.2,
            limit_gap_max_m: 300.0,
        }
    }
}

/// A route's horizon with what was measured to build it.
#[derive(Debug, Clone, PartialEq)]
pub struct RouteHorizon {
    /// The horizon, from the snapped origin to the snapped destination.
    pub horizon: Horizon,
    /// Position of every segment boundary, degrees (latitude, longitude).
    pub positions_deg: Vec<(f64, f64)>,
    /// Elevation of every segment boundary after bridge/tunnel interpolation and smoothing, m.
    pub elevations_m: Vec<f64>,
    /// Sum of the rises between boundaries, m.
    pub climb_m: f64,
    /// Sum of the falls between boundaries (positive), m.
    pub descent_m: f64,
}

/// Why a route's horizon could not be built.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum RouteHorizonError {
    /// The elevation model does not cover the route.
    #[error("elevation along the route: {0}")]
    Elevation(#[from] DemError),
    /// The route is too short to make a horizon.
    #[error(
        "the route is {length_m:.1} m long between origin and destination: too short for a horizon"
    )]
    TooShort {
        /// Its length, m.
        length_m: f64,
    },
    /// The result failed horizon validation (a bug if it happens: report it).
    #[error("the route's horizon is invalid: {0}")]
    Invalid(#[from] HorizonError),
}

/// Builds the horizon of `route` between its snapped origin and destination.
pub fn build_route_horizon(
    route: &Route,
    elevation: &ElevationModel,
    config: &RouteHorizonConfig,
) -> Result<RouteHorizon, RouteHorizonError> {
    let samples = geometry::resample(route, config.sample_spacing_m);
    if samples.len() < 2 {
        return Err(RouteHorizonError::TooShort {
            length_m: (route.end_offset_m - route.start_offset_m).max(0.0),
        });
    }
    let curvatures = geometry::curvatures_per_m(
        route,
        &samples,
        config.curvature_window_m,
        config.max_curvature_per_m,
    );
    let elevations_m =
        elevation_profile::elevations_m(route, &samples, elevation, config.elevation_smoothing_m)?;
    let mut segments = Vec::with_capacity(samples.len() - 1);
    let (mut climb_m, mut descent_m) = (0.0, 0.0);
    for index in 0..samples.len() - 1 {
        let length_m = samples[index + 1].offset_m - samples[index].offset_m;
        let rise_m = elevations_m[index + 1] - elevations_m[index];
        if rise_m > 0.0 {
            climb_m += rise_m;
        } else {
            descent_m -= rise_m;
        }
        let slope_percent =
            (100.0 * rise_m / length_m).clamp(-config.max_slope_percent, config.max_slope_percent);
        let way = route.points[samples[index].edge_index].way.as_ref();
        segments.push(segment_of(length_m, slope_percent, curvatures[index], way));
    }
    let explicit: Vec<bool> = samples[..samples.len() - 1]
        .iter()
        .map(|sample| {
            route.points[sample.edge_index]
                .way
                .as_ref()
                .is_some_and(|way| way.maxspeed_source == MaxspeedSource::Explicit)
        })
        .collect();
    bridge_limit_gaps(&mut segments, &explicit, config.limit_gap_max_m);
    let points = points::point_features(route, &samples, config);
    let horizon = Horizon::new(segments, points)?;
    let positions_deg = samples
        .iter()
        .map(|sample| (sample.lat_deg, sample.lon_deg))
        .collect();
    Ok(RouteHorizon {
        horizon,
        positions_deg,
        elevations_m,
        climb_m,
        descent_m,
    })
}

/// The horizon segment of one sample interval on `way`.
fn segment_of(
    length_m: f64,
    slope_percent: f64,
    curvature_per_m: f64,
    way: Option<&WayAttributes>,
) -> Segment {
    let Some(way) = way else {
        return Segment::straight(length_m)
            .with_slope_percent(slope_percent)
            .with_curvature_per_m(curvature_per_m);
    };
    let road_form = road_form_of(way);
    Segment::straight(length_m)
        .with_slope_percent(slope_percent)
        .with_curvature_per_m(curvature_per_m)
        .with_speed_limit_mps(way.maxspeed_kmh.map(|kmh| kmh / 3.6))
        .with_road_form(road_form)
        .with_flags(SegmentFlags {
            tunnel: way.tunnel,
            bridge: way.bridge,
            built_up_area: way.built_up_area,
        })
}

/// The form of way of an OSM way: roundabout, slip road (`*_link`), motorway, dual
/// carriageway (a oneway trunk: one carriageway of a divided road), service, else normal.
pub(super) fn road_form_of(way: &WayAttributes) -> RoadForm {
    if way.roundabout {
        RoadForm::Roundabout
    } else if way.highway.is_link() {
        RoadForm::SlipRoad
    } else {
        match way.highway {
            HighwayClass::Motorway => RoadForm::Motorway,
            HighwayClass::Trunk if way.oneway => RoadForm::DualCarriageway,
            HighwayClass::Service => RoadForm::Service,
            _ => RoadForm::Normal,
        }
    }
}

/// Gives short runs of segments without an explicit limit the explicit limit that holds on
/// both sides of them (see [`RouteHorizonConfig::limit_gap_max_m`]).
fn bridge_limit_gaps(segments: &mut [Segment], explicit: &[bool], max_gap_m: f64) {
    let mut index = 0;
    while index < segments.len() {
        if explicit[index] {
            index += 1;
            continue;
        }
        let start = index;
        while index < segments.len() && !explicit[index] {
            index += 1;
        }
        let gap_m: f64 = segments[start..index]
            .iter()
            .map(|segment| segment.length_m)
            .sum();
        if start == 0 || index == segments.len() || gap_m >= max_gap_m {
            continue;
        }
        let (before, after) = (
            segments[start - 1].speed_limit_mps,
            segments[index].speed_limit_mps,
        );
        if before.is_some() && before == after {
            for segment in &mut segments[start..index] {
                segment.speed_limit_mps = before;
            }
        }
    }
}

//! A local equirectangular projection for drawing a route: east and north distances from
//! an origin on a sphere of the Earth's mean radius. Over a route of tens of kilometres its
//! distances are within a few tenths of a percent of the WGS84 geodesic ones, and north is
//! up everywhere on the map.

/// The Earth's mean radius (IUGG, `R1 = (2a + b) / 3` of WGS84), m.
pub const EARTH_MEAN_RADIUS_M: f64 = 6_371_008.8;

/// A point on the map plane, m from the projection's origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanePoint {
    /// Distance east of the origin, m.
    pub east_m: f64,
    /// Distance north of the origin, m.
    pub north_m: f64,
}

/// The equirectangular projection about an origin: `east = R cos(lat0) (lon - lon0)`,
/// `north = R (lat - lat0)`, angles in radians.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LocalProjection {
    origin_lat_deg: f64,
    origin_lon_deg: f64,
    cos_origin_lat: f64,
}

impl LocalProjection {
    /// The projection about (`origin_lat_deg`, `origin_lon_deg`), degrees.
    pub fn new(origin_lat_deg: f64, origin_lon_deg: f64) -> Self {
        LocalProjection {
            origin_lat_deg,
            origin_lon_deg,
            cos_origin_lat: origin_lat_deg.to_radians().cos(),
        }
    }

    /// The projection about the middle of the bounding box of `positions_deg` (latitude,
    /// longitude), or `None` for no positions.
    pub fn centred_on(positions_deg: &[(f64, f64)]) -> Option<Self> {
        let first = positions_deg.first()?;
        let (mut south, mut north, mut west, mut east) = (first.0, first.0, first.1, first.1);
        for &(lat, lon) in positions_deg {
            south = south.min(lat);
            north = north.max(lat);
            west = west.min(lon);
            east = east.max(lon);
        }
        Some(LocalProjection::new(
            (south + north) / 2.0,
            (west + east) / 2.0,
        ))
    }

    /// The plane point of a position, degrees.
    pub fn project(&self, lat_deg: f64, lon_deg: f64) -> PlanePoint {
        PlanePoint {
            east_m: EARTH_MEAN_RADIUS_M
                * self.cos_origin_lat
                * (lon_deg - self.origin_lon_deg).to_radians(),
            north_m: EARTH_MEAN_RADIUS_M * (lat_deg - self.origin_lat_deg).to_radians(),
        }
    }

    /// The position of a plane point, degrees (latitude, longitude).
    pub fn unproject(&self, point: PlanePoint) -> (f64, f64) {
        (
            self.origin_lat_deg + (point.north_m / EARTH_MEAN_RADIUS_M).to_degrees(),
            self.origin_lon_deg
                + (point.east_m / (EARTH_MEAN_RADIUS_M * self.cos_origin_lat)).to_degrees(),
        )
    }
}

/// The straight-line distance between two plane points, m.
pub fn plane_distance_m(a: PlanePoint, b: PlanePoint) -> f64 {
    (a.east_m - b.east_m).hypot(a.north_m - b.north_m)
}

#[cfg(test)]
mod tests {
    use rtdas_map::route_horizon::geodesic_distance_m;

    use super::{plane_distance_m, LocalProjection, PlanePoint};

    /// A small deterministic generator (SplitMix64) for positions around Andorra.
    fn positions(seed: u64, count: usize) -> Vec<(f64, f64)> {
        let mut state = seed;
        let mut next = || {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..count)
            .map(|_| (42.40 + 0.25 * next(), 1.40 + 0.40 * next()))
            .collect()
    }

    #[test]
    fn one_degree_of_latitude_is_111_2_km() {
        let projection = LocalProjection::new(42.5, 1.6);
        let north = projection.project(43.0, 1.6).north_m - projection.project(42.0, 1.6).north_m;
        assert!((north - 111_195.0).abs() < 1.0, "{north} m");
        // The WGS84 meridian degree there is 111.09 km: the sphere is 0.1 % off.
        let geodesic = geodesic_distance_m(42.0, 1.6, 43.0, 1.6);
        assert!(
            (north / geodesic - 1.0).abs() < 2e-3,
            "{north} / {geodesic}"
        );
    }

    #[test]
    fn a_degree_of_longitude_shrinks_with_the_cosine_of_latitude() {
        for lat in [0.0_f64, 42.5, 60.0] {
            let projection = LocalProjection::new(lat, 0.0);
            let east = projection.project(lat, 1.0).east_m;
            assert!(
                (east - 111_195.0 * lat.to_radians().cos()).abs() < 1.0,
                "{lat}: {east}"
            );
        }
    }

    #[test]
    fn project_and_unproject_round_trip() {
        let all = positions(7, 200);
        let projection = LocalProjection::centred_on(&all).expect("positions");
        for &(lat, lon) in &all {
            let (back_lat, back_lon) = projection.unproject(projection.project(lat, lon));
            assert!((back_lat - lat).abs() < 1e-12 && (back_lon - lon).abs() < 1e-12);
        }
        let point = PlanePoint {
            east_m: 1234.5,
            north_m: -987.6,
        };
        let (lat, lon) = projection.unproject(point);
        let again = projection.project(lat, lon);
        assert!((again.east_m - point.east_m).abs() < 1e-6);
        assert!((again.north_m - point.north_m).abs() < 1e-6);
    }

    #[test]
    fn distances_across_andorra_are_within_half_a_percent_of_the_geodesic() {
        let all = positions(11, 200);
        let projection = LocalProjection::centred_on(&all).expect("positions");
        for pair in all.windows(2) {
            let ((lat0, lon0), (lat1, lon1)) = (pair[0], pair[1]);
            let geodesic_m = geodesic_distance_m(lat0, lon0, lat1, lon1);
            if geodesic_m < 1000.0 {
                continue;
            }
            let plane_m = plane_distance_m(
                projection.project(lat0, lon0),
                projection.project(lat1, lon1),
            );
            assert!(
                (plane_m / geodesic_m - 1.0).abs() < 5e-3,
                "{pair:?}: {plane_m} m on the map, {geodesic_m} m geodesic"
            );
        }
    }

    #[test]
    fn the_centre_of_the_bounding_box_is_the_origin() {
        let projection =
            LocalProjection::centred_on(&[(42.4, 1.4), (42.6, 1.8), (42.5, 1.5)]).expect("some");
        let centre = projection.project(42.5, 1.6);
        assert!(centre.east_m.abs() < 1e-9 && centre.north_m.abs() < 1e-9);
        assert!(LocalProjection::centred_on(&[]).is_none());
    }
}

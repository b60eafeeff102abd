//! The bundled Andorra data for the map's own tests (the map cannot use
//! `rtdas-test-support`, which depends on it): the road network and the elevation model.

use rtdas_map::dem::{ElevationModel, SrtmTile};
use rtdas_map::osm::{import_pbf, RoadNetwork};

/// The OpenStreetMap extract (© OpenStreetMap contributors, ODbL 1.0).
pub const OSM: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../data/osm/andorra-latest.osm.pbf"
);
/// The SRTM tile covering it.
pub const DEM: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../data/dem/N42E001.hgt.zip"
);

/// The road network of the extract.
pub fn network() -> RoadNetwork {
    import_pbf(&std::fs::read(OSM).expect("extract")).expect("import")
}

/// The elevation model of the tile.
pub fn elevation() -> ElevationModel {
    let mut elevation = ElevationModel::new();
    elevation.add(
        SrtmTile::from_file_bytes("N42E001.hgt.zip", &std::fs::read(DEM).expect("tile"))
            .expect("tile"),
    );
    elevation
}

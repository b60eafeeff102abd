//! What the provider's stream costs on the bundled routes: messages per km by kind, and
//! that spots are sent where the wire code changes (not at every 5 m segment).

#[path = "reconstruct_support/mod.rs"]
mod support;

use rtdas_adasis::{curvature, slope, Provider, ProviderConfig};
use rtdas_horizon::Horizon;

/// Segments whose code differs from the previous segment's, plus the first.
fn code_changes(horizon: &Horizon, code: impl Fn(usize) -> u16) -> usize {
    1 + (1..horizon.segments().len())
        .filter(|&index| code(index) != code(index - 1))
        .count()
}

#[test]
fn messages_per_km_on_the_bundled_routes() {
    for (name, horizon) in support::route_horizons() {
        let km = horizon.length_m() / 1000.0;
        let segments = horizon.segments();
        let curvature_changes = code_changes(&horizon, |index| {
            curvature::code_from_curvature_left_positive(segments[index].curvature_per_m)
                .expect("finite")
        });
        let slope_changes = code_changes(&horizon, |index| {
            slope::code_from_slope_percent(segments[index].slope_percent).expect("finite")
        });
        // Repeats: at most one per 80 m, plus the end.
        let repeats = (horizon.length_m() / 80.0).ceil() as usize + 1;
        for deadband in [0u16, 1, 2] {
            let config = ProviderConfig {
                curvature_deadband_codes: deadband,
                ..ProviderConfig::default()
            };
            let counts = Provider::new(&horizon, config)
                .expect(&name)
                .planned_counts();
            // Every side road of the horizon is a STUB, each with a sub-path of its own.
            let side_roads = horizon
                .points()
                .iter()
                .filter(|point| point.kind.name() == "side_road")
                .count();
            assert_eq!(counts.side_road, side_roads, "{name}");

            if deadband == 0 {
                // One or two spots per message; a spot at each change and at the repeats.
                assert!(
                    counts.curvature * 2 >= curvature_changes,
                    "{name}: {counts:?}"
                );
                assert!(
                    counts.curvature <= curvature_changes + repeats,
                    "{name}: {counts:?}"
                );
                assert!(
                    counts.slope * 2 >= slope_changes && counts.slope <= slope_changes + repeats
                );
                assert!(
                    curvature_changes < segments.len(),
                    "{name}: not every segment"
                );
            }
            println!(
                "{name} ({km:.1} km, {} segments; curvature code changes {:.0}/km, slope {:.0}/km), deadband {deadband}: per km {:.1} messages: SEGMENT {:.1}, speed sign {:.1}, curvature {:.1}, slope {:.1}, STUB {:.2} (continuation) + {:.2} (side roads: {} in all, {} without a sub-path), point {:.1}",
                segments.len(),
                curvature_changes as f64 / km,
                slope_changes as f64 / km,
                counts.total() as f64 / km,
                counts.segment as f64 / km,
                counts.speed_sign as f64 / km,
                counts.curvature as f64 / km,
                counts.slope as f64 / km,
                counts.stub as f64 / km,
                counts.side_road as f64 / km,
                counts.side_road,
                counts.side_road_without_path,
                counts.point as f64 / km,
            );
        }
    }
}

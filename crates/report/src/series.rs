//! The lines the plots draw, as (distance km, value) points: per-segment values as steps,
//! the route's altitude, the planner's profile, and the speed and cumulative fuel of a run.

use rtdas_horizon::units::mps_to_kmh;
use rtdas_horizon::Horizon;
use rtdas_map::route_horizon::RouteHorizon;
use rtdas_planner::Plan;
use rtdas_simulator::Trace;

/// Per-segment values as step lines of (km, value): one line per run of segments that have
/// a value, broken where `value(index)` is `None`.
pub fn segment_steps(
    horizon: &Horizon,
    value: impl Fn(usize) -> Option<f64>,
) -> Vec<Vec<(f64, f64)>> {
    let mut runs: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for index in 0..horizon.segments().len() {
        let (start_km, end_km) = (
            horizon.boundaries_m()[index] / 1000.0,
            horizon.boundaries_m()[index + 1] / 1000.0,
        );
        match value(index) {
            Some(value) => {
                if let Some(run) = runs.last_mut() {
                    run.push((start_km, value));
                    run.push((end_km, value));
                }
            }
            None => runs.push(Vec::new()),
        }
    }
    runs.retain(|run| !run.is_empty());
    runs
}

/// The legal speed limit, km/h, as steps (broken where the map gives none).
pub fn speed_limit_kmh(horizon: &Horizon) -> Vec<Vec<(f64, f64)>> {
    segment_steps(horizon, |index| {
        horizon.segments()[index].speed_limit_mps.map(mps_to_kmh)
    })
}

/// The altitude at every segment boundary, (km, m).
pub fn altitude_m(route: &RouteHorizon) -> Vec<(f64, f64)> {
    route
        .horizon
        .boundaries_m()
        .iter()
        .zip(&route.elevations_m)
        .map(|(&offset_m, &elevation_m)| (offset_m / 1000.0, elevation_m))
        .collect()
}

/// The planner's profile, (km, km/h).
pub fn profile_kmh(plan: &Plan) -> Vec<(f64, f64)> {
    plan.profile
        .iter()
        .map(|point| (point.offset_m / 1000.0, mps_to_kmh(point.speed_mps)))
        .collect()
}

/// A run's speed against its position, (km, km/h).
pub fn trace_speed_kmh(trace: &Trace) -> Vec<(f64, f64)> {
    trace
        .samples
        .iter()
        .map(|sample| (sample.position_m / 1000.0, mps_to_kmh(sample.speed_mps)))
        .collect()
}

/// A run's fuel burnt since the start against its position, (km, g), for a fuel of
/// `lower_heating_value_j_per_kg`.
pub fn trace_fuel_g(trace: &Trace, lower_heating_value_j_per_kg: f64) -> Vec<(f64, f64)> {
    trace
        .samples
        .iter()
        .map(|sample| {
            (
                sample.position_m / 1000.0,
                sample.fuel_j / lower_heating_value_j_per_kg * 1000.0,
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use rtdas_horizon::{Horizon, Segment};

    use super::{segment_steps, speed_limit_kmh};

    #[test]
    fn steps_hold_each_segments_value_over_its_length_and_break_where_there_is_none() {
        let horizon = Horizon::new(
            vec![
                Segment::straight(500.0).with_speed_limit_mps(Some(50.0 / 3.6)),
                Segment::straight(250.0).with_speed_limit_mps(Some(30.0 / 3.6)),
                Segment::straight(250.0),
                Segment::straight(1000.0).with_speed_limit_mps(Some(90.0 / 3.6)),
            ],
            Vec::new(),
        )
        .expect("horizon");
        let limits = speed_limit_kmh(&horizon);
        assert_eq!(limits.len(), 2);
        let close =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-12 && (a.1 - b.1).abs() < 1e-9;
        let expected_first = [(0.0, 50.0), (0.5, 50.0), (0.5, 30.0), (0.75, 30.0)];
        assert!(
            limits[0]
                .iter()
                .zip(expected_first)
                .all(|(&a, b)| close(a, b)),
            "{limits:?}"
        );
        assert!(close(limits[1][0], (1.0, 90.0)) && close(limits[1][1], (2.0, 90.0)));
        assert!(segment_steps(&horizon, |_| None).is_empty());
    }
}

//! Drive cycles with and without the advice (`compare_cycle`): UDDS and HWFET replayed as
//! distance-based traces for the conventional car (coasting in neutral and in gear) and the
//! parallel hybrid: the same distance as the cycle in both runs, arrivals at the cycle's
//! slow-downs within 1 km/h, decelerations within the limit; the conventional car saves
//! fuel, the hybrid (whose baseline already regenerates the cycle's braking) next to none.

mod support;

use rtdas_planner::style::DriverStyle;
use rtdas_planner::CoastMode;
use rtdas_simulator::{ComparisonSettings, StopSettings};

use support::{cycle, vehicle};

#[test]
fn udds_and_hwfet_with_and_without_the_advice_as_distance_traces() {
    let golf = vehicle("ice-compact");
    let hybrid = vehicle("hybrid-thesis");
    for cycle_name in ["udds", "hwfet"] {
        let cycle = cycle(cycle_name);
        for (vehicle, coast_mode) in [
            (&golf, CoastMode::Neutral),
            (&golf, CoastMode::InGear),
            (&hybrid, CoastMode::Neutral),
        ] {
            let mut settings = ComparisonSettings::new(vehicle, DriverStyle::normal());
            settings.coast_mode = coast_mode;
            let comparison =
                rtdas_simulator::compare_cycle(vehicle, &cycle, &settings).expect("comparison");
            let (baseline, rtdas) = (&comparison.baseline, &comparison.rtdas);
            let advised: Vec<_> = comparison.events.iter().filter(|e| e.advised).collect();
            // Below the creep speed of the baseline's stop approach (2 m/s) the cycle's
            // slow-downs are crawling to a stop, which the stop approach drives: their
            // arrival is not the advice's.
            let creep_kmh = StopSettings::default().creep_speed_mps * 3.6;
            let worst_kmh = advised
                .iter()
                .filter(|e| e.critical_speed_kmh >= creep_kmh)
                .map(|e| (e.rtdas_arrival_speed_kmh - e.critical_speed_kmh).abs())
                .fold(0.0, f64::max);
            println!(
                "{cycle_name} {} {coast_mode:?}: {:.1} m / {:.1} m, {:.1} s / {:.1} s, {:.3} / {:.3} L/100 km (corrected {:.3} / {:.3}), saved {:.2} % (raw {:.2} %), lost {:.1} s, {} of {} advised, worst arrival {worst_kmh:.2} km/h, advised max deceleration {:.2} m/s^2, holding {:.1} s, friction brake {:.0} / {:.0} kJ, regenerative braking {:.0} / {:.0} kJ",
                vehicle.name,
                baseline.distance_m,
                rtdas.distance_m,
                baseline.time_s,
                rtdas.time_s,
                baseline.fuel.fuel_l_per_100km,
                rtdas.fuel.fuel_l_per_100km,
                baseline.soc_corrected_fuel_l_per_100km,
                rtdas.soc_corrected_fuel_l_per_100km,
                comparison.savings_percent,
                comparison.raw_savings_percent,
                comparison.time_loss_s,
                advised.len(),
                comparison.events.len(),
                comparison.advised_max_deceleration_mps2,
                comparison.holding_time_s,
                baseline.friction_brake_energy_j / 1e3,
                rtdas.friction_brake_energy_j / 1e3,
                baseline.regenerative_braking_energy_j / 1e3,
                rtdas.regenerative_braking_energy_j / 1e3,
            );
            assert!((baseline.distance_m - rtdas.distance_m).abs() < 1.0);
            assert!((baseline.distance_m - cycle.distance_m()).abs() < 2.0);
            assert!(
                comparison.advised_max_deceleration_mps2
                    <= settings.rtdas.max_deceleration_mps2 + 0.2
            );
            assert!(worst_kmh <= 1.0, "{cycle_name}: {worst_kmh} km/h");
            if vehicle.electric_machine().is_none() {
                assert!(comparison.savings_percent > 0.0);
            } else {
                // The cycles brake within what the machine regenerates (UDDS peaks at
                // 1.5 m/s^2): the baseline hybrid already recovers nearly all of it, and
                // the advice has next to nothing left to save.
                assert!(
                    baseline.friction_brake_energy_j
                        < 0.05 * baseline.regenerative_braking_energy_j
                );
                assert!(comparison.savings_percent.abs() < 2.0);
            }
        }
    }
}

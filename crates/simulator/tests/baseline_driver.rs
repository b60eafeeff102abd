//! The baseline human-like driver on the corpus horizons: its trace keeps the envelope,
//! the critical speeds and its acceleration and braking rates; driven in closed loop by
//! the PID driver, the car passes each critical point near its critical speed, stops at
//! every stop and never brakes harder than the human rate allows.

mod support;

use rtdas_planner::critical_points::find_critical_points;
use rtdas_planner::envelope::SpeedEnvelope;
use rtdas_planner::style::DriverStyle;
use rtdas_simulator::{human_trace, HumanDriverSettings, StopSettings};

use support::{default_simulation, horizon, trace_driver, vehicle};

const HORIZONS: [&str; 2] = ["mountain-road", "town-and-motorway"];

#[test]
fn the_trace_keeps_envelope_critical_speeds_and_rates() {
    let settings = HumanDriverSettings::default();
    let style = DriverStyle::normal();
    for name in HORIZONS {
        let horizon = horizon(name);
        let trace = human_trace(&horizon, &style, &settings).expect("trace");
        let envelope = SpeedEnvelope::build(&horizon, &style);
        let critical = find_critical_points(&horizon, &style, &envelope);
        let mut hint = 0;
        for point in &critical {
            let speed_mps = trace.speed_at_mps(point.offset_m, &mut hint);
            assert!(
                speed_mps <= point.speed_mps + 1e-9,
                "{name}: {} at {} m: {speed_mps}",
                point.reason,
                point.offset_m
            );
        }
        let (offsets, speeds) = (trace.offset_m(), trace.speed_mps());
        for i in 1..offsets.len() {
            let dx = offsets[i] - offsets[i - 1];
            let dv2 = speeds[i] * speeds[i] - speeds[i - 1] * speeds[i - 1];
            assert!(
                dv2 <= 2.0 * settings.acceleration_mps2 * dx * (1.0 + 1e-9) + 1e-9,
                "{name}: accelerates too hard at {} m",
                offsets[i]
            );
            assert!(
                dv2 >= -2.0 * settings.braking_mps2 * dx * (1.0 + 1e-9) - 1e-9,
                "{name}: brakes too hard at {} m",
                offsets[i]
            );
            assert!(
                speeds[i] <= envelope.speed_at_mps(&horizon, offsets[i]) + 1e-9,
                "{name}: above the envelope at {} m",
                offsets[i]
            );
        }
        assert!((trace.length_m() - horizon.length_m()).abs() < 1e-6);
    }
}

#[test]
fn closed_loop_the_human_driver_meets_the_critical_points() {
    let settings = HumanDriverSettings::default();
    let style = DriverStyle::normal();
    let golf = vehicle("ice-compact");
    for name in HORIZONS {
        let horizon = horizon(name);
        let trace = human_trace(&horizon, &style, &settings).expect("trace");
        let envelope = SpeedEnvelope::build(&horizon, &style);
        let critical = find_critical_points(&horizon, &style, &envelope);
        let mut simulation = default_simulation(&golf, &horizon, trace_driver(&trace));
        let mut next = 0;
        let mut worst_excess_mps = f64::NEG_INFINITY;
        while !simulation.finished() && simulation.state().time_s < 3600.0 {
            let record = simulation.step();
            while next < critical.len() && record.end.position_m >= critical[next].offset_m {
                // Speed where the car crosses the point, linear within the step.
                let point = &critical[next];
                let fraction = (point.offset_m - record.start.position_m)
                    / (record.end.position_m - record.start.position_m).max(1e-12);
                let speed_mps = record.start.speed_mps
                    + fraction.clamp(0.0, 1.0) * (record.end.speed_mps - record.start.speed_mps);
                worst_excess_mps = worst_excess_mps.max(speed_mps - point.speed_mps);
                next += 1;
            }
        }
        let report = simulation.report();
        let follower = &simulation.driver().target;
        println!(
            "{name}: {:.0} m in {:.1} s, {} critical points, worst excess {:.2} km/h, stops {} missed {}, max deceleration {:.2} m/s^2, rms error {:.3} m/s, fuel {:.2} L/100 km",
            report.distance_m,
            report.time_s,
            critical.len(),
            worst_excess_mps * 3.6,
            follower.stops_done(),
            follower.missed_stops(),
            report.max_deceleration_mps2,
            report.rms_speed_error_mps,
            report.fuel.fuel_l_per_100km
        );
        assert!(simulation.finished(), "{name}: the drive ends");
        // Every critical point is passed, the last (the end of the route, where the drive
        // ends standing within the stop tolerance) reached.
        let tolerance_m = StopSettings::default().tolerance_m;
        let reached = critical
            .iter()
            .filter(|point| point.offset_m <= simulation.state().position_m + tolerance_m)
            .count();
        assert_eq!(
            reached,
            critical.len(),
            "{name}: every critical point reached"
        );
        assert_eq!(follower.missed_stops(), 0, "{name}");
        assert!(
            worst_excess_mps * 3.6 < 2.0,
            "{name}: {worst_excess_mps} m/s over a critical speed"
        );
        assert!(
            report.max_deceleration_mps2 < settings.braking_mps2 + 1.0,
            "{name}: {}",
            report.max_deceleration_mps2
        );
    }
}

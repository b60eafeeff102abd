//! The forward simulation driving recorded cycles: time-based replay and the distance-based
//! trace of the same cycle, cross-checked against the FASTSim-conventions figures of the
//! same vehicle and cycle (an independent, backward-facing computation).

mod support;

use rtdas_simulator::{
    cycle_horizon, CycleReplay, DistanceTrace, FastSimVehicle, PidDriver, PidGains, StopSettings,
};

use support::{cycle, default_simulation, trace_driver, vehicle};

/// `check` helper: `measured` within `tolerance` (relative) of `expected`.
fn check(what: &str, measured: f64, expected: f64, tolerance: f64) {
    let relative = (measured - expected).abs() / expected.abs();
    assert!(
        relative <= tolerance,
        "{what}: {measured} vs {expected} ({:.3} %)",
        relative * 100.0
    );
}

#[test]
fn time_replay_keeps_the_cycle_and_agrees_with_fastsim_road_loads() {
    // FASTSim leaves out the engine's inertia, which in first gear adds 450 kg to the
    // Fusion's 1644 (0.2 kg m^2 x (4.584 x 3.39 / 0.326 m)^2): compare without it.
    let mut fusion = vehicle("fastsim-2012-ford-fusion");
    fusion.engine.inertia_kg_m2 = 0.0;
    let fastsim = FastSimVehicle::new(&fusion).expect("power fraction");
    // FASTSim computes with rho = 1.1728477 and g = 9.8; the vehicle file has 1.2 and
    // rtdas uses standard gravity: scale FASTSim's drag and rolling to the same constants.
    let drag_scale = fusion.air_density_kg_m3 / rtdas_simulator::fastsim::FASTSIM_AIR_DENSITY_KG_M3;
    let rolling_scale = rtdas_horizon::units::STANDARD_GRAVITY_MPS2
        / rtdas_simulator::fastsim::FASTSIM_GRAVITY_MPS2;
    for name in ["udds", "hwfet", "wltc_3b"] {
        let cycle = cycle(name);
        let reference = fastsim.run(&cycle);
        let horizon = cycle_horizon(&cycle, 1000.0).expect("cycle road");
        let driver = PidDriver::new(CycleReplay::new(&cycle), PidGains::default());
        let mut simulation = default_simulation(&fusion, &horizon, driver);
        let report = simulation.run(cycle.duration_s());
        println!(
            "{name}: distance {:.1} m (cycle {:.1}), rms error {:.3} m/s, max {:.3} m/s, drag {:.4} MJ, rolling {:.4} MJ, positive wheel {:.4} MJ (FASTSim {:.4}), fuel {:.3} L/100 km (FASTSim {:.3})",
            report.distance_m,
            cycle.distance_m(),
            report.rms_speed_error_mps,
            report.max_speed_error_mps,
            report.drag_energy_j / 1e6,
            report.rolling_energy_j / 1e6,
            report.positive_wheel_energy_j / 1e6,
            reference.positive_wheel_energy_j / 1e6,
            report.fuel.fuel_l_per_100km,
            reference.fuel.fuel_l_per_100km,
        );
        check(
            &format!("{name} distance"),
            report.distance_m,
            cycle.distance_m(),
            2e-3,
        );
        assert!(
            report.rms_speed_error_mps < 0.1,
            "{name}: rms {}",
            report.rms_speed_error_mps
        );
        check(
            &format!("{name} drag"),
            report.drag_energy_j,
            reference.drag_energy_j * drag_scale,
            5e-3,
        );
        check(
            &format!("{name} rolling"),
            report.rolling_energy_j,
            reference.rolling_energy_j * rolling_scale,
            3e-3,
        );
        // The wheel work differs by the drag constants and by what the PID driver's small
        // speed corrections add (positive and negative).
        check(
            &format!("{name} positive wheel energy"),
            report.positive_wheel_energy_j,
            reference.positive_wheel_energy_j,
            2e-2,
        );
        check(
            &format!("{name} negative wheel energy"),
            report.negative_wheel_energy_j,
            reference.negative_wheel_energy_j,
            5e-2,
        );
    }
}

#[test]
fn distance_trace_of_udds_is_followed_with_every_stop() {
    let golf = vehicle("ice-compact");
    let cycle = cycle("udds");
    let trace = DistanceTrace::from_time_cycle(&cycle).expect("trace");
    let horizon = cycle_horizon(&cycle, 1000.0).expect("cycle road");
    let mut simulation = default_simulation(&golf, &horizon, trace_driver(&trace));
    let report = simulation.run(3.0 * cycle.duration_s());
    let follower = &simulation.driver().target;
    println!(
        "udds by distance: {:.1} m in {:.1} s (cycle {:.1} s), stops {} missed {}, rms error {:.3} m/s, fuel {:.3} L/100 km, idle {:.1} s, fuel cut {:.1} s",
        report.distance_m,
        report.time_s,
        cycle.duration_s(),
        follower.stops_done(),
        follower.missed_stops(),
        report.rms_speed_error_mps,
        report.fuel.fuel_l_per_100km,
        report.idle_time_s,
        report.fuel_cut_time_s,
    );
    assert!(simulation.finished(), "the trace is driven to its end");
    assert_eq!(follower.stops_done(), trace.stops().len());
    assert_eq!(follower.missed_stops(), 0);
    assert!(
        (report.distance_m - trace.length_m()).abs() < StopSettings::default().tolerance_m + 0.5,
        "{}",
        report.distance_m
    );
    // Same trace, same dwells: the time differs only by the lag of the PID and the final
    // approaches to the stops.
    check(
        "udds by distance time",
        report.time_s,
        cycle.duration_s(),
        5e-2,
    );
}

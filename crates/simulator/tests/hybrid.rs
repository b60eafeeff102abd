//! The parallel hybrid (issue 5): the battery's energy balance, regeneration against the
//! energy the car releases, the state-of-charge window, a regenerative stop against
//! `sqrt(2 a s)`, the energy management's settings, and RTDAS mode in closed loop on the
//! corpus horizons (the bundled routes: `crates/cli/tests/simulate.rs`).

mod support;

use rtdas_horizon::units::STANDARD_GRAVITY_MPS2;
use rtdas_horizon::{Horizon, PointFeature, PointKind, Segment};
use rtdas_planner::style::DriverStyle;
use rtdas_planner::{CoastMode, DecelerationModelKind, Planner, RegenModel};
use rtdas_simulator::{
    compare, cycle_horizon, ComparisonSettings, CycleReplay, Driver, EnergyManagement, PidDriver,
    PidGains, PlanAdvisor, Road, RtdasDriver, RtdasSettings, SettingsError, Simulation,
    SimulationSettings, StepRecord,
};
use rtdas_vehicle::seed_regen::SeedRegenConstants;
use rtdas_vehicle::{Battery, Powertrain, Vehicle};

use support::{cycle, horizon, trace_driver, vehicle};

fn hybrid() -> Vehicle {
    vehicle("hybrid-thesis")
}

fn battery(vehicle: &Vehicle) -> Battery {
    match &vehicle.powertrain {
        Powertrain::ParallelHybrid { battery, .. } => battery.clone(),
        Powertrain::Conventional => panic!("not a hybrid"),
    }
}

fn with_initial_state_of_charge(mut vehicle: Vehicle, state_of_charge: f64) -> Vehicle {
    if let Powertrain::ParallelHybrid { battery, .. } = &mut vehicle.powertrain {
        battery.initial_state_of_charge = state_of_charge;
    }
    vehicle
}

/// Runs `driver` to the end (or `max_time_s`), keeping every step.
fn run<'r, D: Driver>(
    vehicle: &Vehicle,
    horizon: &'r Horizon,
    driver: D,
    settings: SimulationSettings,
    max_time_s: f64,
) -> (Vec<StepRecord>, Simulation<'r, D>) {
    let mut simulation =
        Simulation::new(vehicle, Road::new(horizon), driver, settings).expect("settings");
    let mut records = Vec::new();
    while !simulation.finished() && simulation.state().time_s < max_time_s - 1e-9 {
        records.push(simulation.step());
    }
    (records, simulation)
}

/// The battery's books over `records`: the chemical energy recomputed from the terminal
/// energy with the efficiency each way, and the terminal energy from the machine's shaft
/// work with the machine's efficiency each way plus the auxiliaries, against the state of
/// charge.
fn check_energy_balance(what: &str, vehicle: &Vehicle, records: &[StepRecord], dt: f64) {
    let battery = battery(vehicle);
    let machine = vehicle.electric_machine().expect("machine");
    let mut chemical_j = 0.0;
    let mut magnitude_j = 0.0;
    for record in records {
        let electrical = record.electrical;
        let shaft_j = electrical.machine_shaft_j;
        let machine_j = if shaft_j >= 0.0 {
            shaft_j / machine.efficiency
        } else {
            shaft_j * machine.efficiency
        };
        let terminal_j = machine_j + vehicle.auxiliary_power_w * dt;
        assert!(
            (terminal_j - electrical.terminal_j).abs() <= 1e-9 * terminal_j.abs().max(1.0),
            "{what}: terminal energy {terminal_j} vs {}",
            electrical.terminal_j
        );
        let step_chemical_j = if terminal_j >= 0.0 {
            terminal_j / battery.efficiency
        } else {
            terminal_j * battery.efficiency
        };
        chemical_j += step_chemical_j;
        magnitude_j += step_chemical_j.abs();
    }
    let final_soc = records.last().and_then(|r| r.state_of_charge).expect("soc");
    let from_soc_j = (battery.initial_state_of_charge - final_soc) * battery.capacity_j;
    println!(
        "{what}: chemical energy {:.1} kJ from the terminals, {:.1} kJ from the state of charge ({:.4} -> {final_soc:.4}), throughput {:.1} kJ",
        chemical_j / 1e3,
        from_soc_j / 1e3,
        battery.initial_state_of_charge,
        magnitude_j / 1e3
    );
    assert!(
        (chemical_j - from_soc_j).abs() <= 1e-9 * magnitude_j,
        "{what}: {chemical_j} J vs {from_soc_j} J"
    );
}

/// Regenerated energy never exceeds the kinetic and potential energy the car released in
/// the same steps; and the state of charge stays within the window.
fn check_regeneration_and_window(
    what: &str,
    vehicle: &Vehicle,
    horizon: &Horizon,
    records: &[StepRecord],
) {
    let battery = battery(vehicle);
    let mut regenerated_j = 0.0;
    let mut released_j = 0.0;
    let mut hint = 0;
    let road = Road::new(horizon);
    for record in records {
        let soc = record.state_of_charge.expect("soc");
        assert!(
            soc >= battery.min_state_of_charge - 1e-12
                && soc <= battery.max_state_of_charge + 1e-12,
            "{what}: state of charge {soc} at {} s",
            record.end.time_s
        );
        if record.electrical.regenerated_j > 0.0 {
            let (v0, v1) = (record.start.speed_mps, record.end.speed_mps);
            let kinetic_j = 0.5 * record.powertrain.effective_mass_kg * (v0 * v0 - v1 * v1);
            let point = road.at(record.start.position_m, &mut hint);
            let potential_j = -vehicle.body.mass_kg
                * STANDARD_GRAVITY_MPS2
                * point.sin_alpha
                * (record.end.position_m - record.start.position_m);
            let step_released_j = kinetic_j + potential_j;
            assert!(
                record.electrical.regenerated_j <= step_released_j * (1.0 + 1e-9) + 1e-9,
                "{what}: {} J regenerated of {step_released_j} J released at {} s",
                record.electrical.regenerated_j,
                record.start.time_s
            );
            regenerated_j += record.electrical.regenerated_j;
            released_j += step_released_j;
        }
    }
    println!(
        "{what}: regenerated {:.1} kJ of {:.1} kJ released while regenerating ({:.1} %)",
        regenerated_j / 1e3,
        released_j / 1e3,
        100.0 * regenerated_j / released_j.max(1e-9)
    );
}

#[test]
fn udds_replayed_in_time_closes_the_battery_books() {
    let cycle = cycle("udds");
    let horizon = cycle_horizon(&cycle, 1000.0).expect("road");
    let settings = SimulationSettings::default();
    let hybrid = hybrid();
    let golf = vehicle("ice-compact");
    let driver = || PidDriver::new(CycleReplay::new(&cycle), PidGains::default());
    let (records, simulation) = run(&hybrid, &horizon, driver(), settings, 1e9);
    check_energy_balance("UDDS", &hybrid, &records, settings.time_step_s);
    check_regeneration_and_window("UDDS", &hybrid, &horizon, &records);
    let report = simulation.report();
    let (_, golf_run) = run(&golf, &horizon, driver(), settings, 1e9);
    let golf_report = golf_run.report();
    println!(
        "UDDS hybrid {:.3} L/100 km ({:.3} corrected, SOC {:.3} -> {:.3}, engine off {:.0} s, regenerated {:.0} kJ, friction {:.0} kJ), Golf {:.3} L/100 km; RMS speed error {:.3} m/s",
        report.fuel.fuel_l_per_100km,
        report.soc_corrected_fuel_l_per_100km,
        report.initial_state_of_charge.unwrap_or(f64::NAN),
        report.final_state_of_charge.unwrap_or(f64::NAN),
        report.engine_off_time_s,
        report.regenerated_energy_j / 1e3,
        report.friction_brake_energy_j / 1e3,
        golf_report.fuel.fuel_l_per_100km,
        report.rms_speed_error_mps,
    );
    // The cycle is driven as closely as with the conventical car's engine alone.
    assert!(
        report.rms_speed_error_mps < 0.1,
        "{}",
        report.rms_speed_error_mps
    );
    assert!((report.distance_m - golf_report.distance_m).abs() < 5.0);
    // Engine stop-start and regeneration: less fuel than the same car without the machine,
    // also after the state-of-charge correction; most braking energy regenerated.
    assert!(report.soc_corrected_fuel_j < 0.9 * golf_report.fuel.fuel_j);
    assert!(report.regenerative_braking_energy_j > report.friction_brake_energy_j);
    assert!(report.engine_off_time_s > 0.0);
    // The report's books are the steps' books.
    let regenerated_j: f64 = records.iter().map(|r| r.electrical.regenerated_j).sum();
    assert!((report.regenerated_energy_j - regenerated_j).abs() <= 1e-6 * regenerated_j);
}

/// A level straight road of `length_m` with `limit_kmh` and a stop at its end.
fn level_road_to_a_stop(length_m: f64, limit_kmh: f64) -> Horizon {
    Horizon::new(
        vec![Segment::straight(length_m).with_speed_limit_mps(Some(limit_kmh / 3.6))],
        vec![PointFeature {
            offset_m: length_m,
            kind: PointKind::EndOfRoute,
        }],
    )
    .expect("horizon")
}

#[test]
fn a_regenerative_stop_from_90_kmh_follows_the_seeds_constant_deceleration() {
    let vehicle = hybrid();
    let length_m = 1500.0;
    let horizon = level_road_to_a_stop(length_m, 90.0);
    let style = DriverStyle::normal();
    let model = DecelerationModelKind::for_vehicle(&vehicle, CoastMode::Neutral, RegenModel::Seed);
    let plan = Planner::new(&vehicle, style.clone(), model)
        .expect("planner")
        .plan(&horizon);
    let seed = SeedRegenConstants::for_vehicle(&vehicle).expect("seed constants");
    let deceleration_mps2 = -seed.acceleration_mps2(0.0, 1.0);
    let settings = SimulationSettings {
        initial_speed_mps: 25.0,
        ..SimulationSettings::default()
    };
    let trace = rtdas_simulator::human_trace(
        &horizon,
        &style,
        &rtdas_simulator::HumanDriverSettings::default(),
    )
    .expect("trace");
    let baseline = trace_driver(&trace);
    let driver = RtdasDriver::new(
        baseline,
        PlanAdvisor::new(&plan, 0.0),
        RtdasSettings {
            regen_max_deceleration_mps2: vehicle.max_deceleration_mps2,
            max_deceleration_mps2: 2.0,
            ..RtdasSettings::default()
        },
    );
    // The car starts at 90 km/h (the baseline's trace accelerates from a standstill, so
    // its PID driver brakes towards it at first), the seed's release point is v^2 / (2 a)
    // before the stop.
    let release_m = length_m - 25.0 * 25.0 / (2.0 * deceleration_mps2);
    let (records, simulation) = run(&vehicle, &horizon, driver, settings, 600.0);
    let mut worst_mps = 0.0_f64;
    let mut friction_j = 0.0;
    for record in &records {
        let x = record.end.position_m;
        if x > release_m + 20.0 && x < length_m - 5.0 {
            let exact_mps = (2.0 * deceleration_mps2 * (length_m - x)).sqrt();
            worst_mps = worst_mps.max((record.end.speed_mps - exact_mps).abs());
            friction_j += record.brake_force_n * (x - record.start.position_m);
        }
    }
    println!(
        "seed deceleration {deceleration_mps2:.4} m/s^2, release at {release_m:.1} m (plan: {:.1} m); worst |v - sqrt(2 a s)| {:.3} km/h, friction {friction_j:.1} J; stopped at {:.2} m",
        plan.release_points[0].offset_m,
        worst_mps * 3.6,
        simulation.state().position_m
    );
    assert!((plan.release_points[0].offset_m - release_m).abs() < 1.0);
    assert!(worst_mps * 3.6 < 0.5, "{} km/h", worst_mps * 3.6);
    // Regeneration alone (the friction brakes' share is the rounding of demand minus
    // regeneration).
    assert!(friction_j < 1e-6, "{friction_j} J of friction braking");
    check_energy_balance(
        "stop from 90 km/h",
        &vehicle,
        &records,
        settings.time_step_s,
    );
}

#[test]
fn the_state_of_charge_stays_in_its_window_on_long_climbs_and_descents() {
    let settings = SimulationSettings::default();
    for (slope_percent, soc) in [(-7.0, 0.79), (7.0, 0.42)] {
        let vehicle = with_initial_state_of_charge(hybrid(), soc);
        let horizon = Horizon::new(
            vec![Segment::straight(6000.0)
                .with_slope_percent(slope_percent)
                .with_speed_limit_mps(Some(70.0 / 3.6))],
            Vec::new(),
        )
        .expect("horizon");
        let trace = rtdas_simulator::human_trace(
            &horizon,
            &DriverStyle::normal(),
            &rtdas_simulator::HumanDriverSettings::default(),
        )
        .expect("trace");
        let driver = trace_driver(&trace);
        let what = format!("{slope_percent} % from SOC {soc}");
        let (records, simulation) = run(&vehicle, &horizon, driver, settings, 3600.0);
        check_energy_balance(&what, &vehicle, &records, settings.time_step_s);
        check_regeneration_and_window(&what, &vehicle, &horizon, &records);
        let report = simulation.report();
        println!(
            "{what}: SOC -> {:.4}, friction {:.0} kJ, regenerated {:.0} kJ, fuel {:.1} g",
            report.final_state_of_charge.unwrap_or(f64::NAN),
            report.friction_brake_energy_j / 1e3,
            report.regenerated_energy_j / 1e3,
            report.fuel.fuel_g
        );
        if slope_percent < 0.0 {
            // A full battery takes no more: the friction brakes hold the speed (blended).
            assert!(report.friction_brake_energy_j > 1e6);
        } else {
            // An empty battery gets charged by load-point shifting.
            assert!(report.final_state_of_charge.expect("soc") > soc);
        }
    }
}

#[test]
fn energy_management_settings_are_checked_with_key_and_value() {
    let vehicle = hybrid();
    let horizon = level_road_to_a_stop(100.0, 50.0);
    let trace = rtdas_simulator::human_trace(
        &horizon,
        &DriverStyle::normal(),
        &rtdas_simulator::HumanDriverSettings::default(),
    )
    .expect("trace");
    let cases = [
        (
            EnergyManagement {
                electric_only_max_power_w: -1.0,
                ..EnergyManagement::default()
            },
            "energy_management.electric_only_max_power_w = -1",
        ),
        (
            EnergyManagement {
                engine_stop_fraction: 1.5,
                ..EnergyManagement::default()
            },
            "energy_management.engine_stop_fraction = 1.5",
        ),
        (
            EnergyManagement {
                charge_target_state_of_charge: Some(0.9),
                ..EnergyManagement::default()
            },
            "energy_management.charge_target_state_of_charge = 0.9: must be within the battery's state-of-charge window",
        ),
        (
            EnergyManagement {
                max_load_point_shift_w: f64::NAN,
                ..EnergyManagement::default()
            },
            "energy_management.max_load_point_shift_w = NaN",
        ),
    ];
    for (energy_management, message) in cases {
        let settings = SimulationSettings {
            energy_management,
            ..SimulationSettings::default()
        };
        let driver = trace_driver(&trace);
        let error =
            Simulation::new(&vehicle, Road::new(&horizon), driver, settings).expect_err("refused");
        assert!(matches!(error, SettingsError::OutOfRange { .. }));
        assert!(error.to_string().starts_with(message), "{error}");
    }
}

#[test]
fn rtdas_mode_on_the_corpus_horizons_meets_the_critical_speeds_within_the_limits() {
    let vehicle = hybrid();
    for name in ["mountain-road", "town-and-motorway"] {
        let horizon = horizon(name);
        for regen_model in [RegenModel::Exact, RegenModel::Seed] {
            let mut settings = ComparisonSettings::new(&vehicle, DriverStyle::normal());
            settings.regen_model = regen_model;
            let comparison = compare(&vehicle, &horizon, &settings).expect("comparison");
            let advised: Vec<_> = comparison.events.iter().filter(|e| e.advised).collect();
            let worst_kmh = advised
                .iter()
                .map(|e| (e.rtdas_arrival_speed_kmh - e.critical_speed_kmh).abs())
                .fold(0.0, f64::max);
            let (baseline, rtdas) = (&comparison.baseline, &comparison.rtdas);
            println!(
                "{name} {regen_model:?}: saved {:.2} % (raw {:.2} %), lost {:.1} s, {} advices, worst arrival {worst_kmh:.2} km/h, advised max deceleration {:.3} m/s^2, SOC {:.3}/{:.3} -> {:.3}/{:.3}, friction {:.0}/{:.0} kJ, regenerated {:.0}/{:.0} kJ",
                comparison.savings_percent,
                comparison.raw_savings_percent,
                comparison.time_loss_s,
                comparison.advices,
                comparison.advised_max_deceleration_mps2,
                baseline.initial_state_of_charge.unwrap_or(f64::NAN),
                rtdas.initial_state_of_charge.unwrap_or(f64::NAN),
                baseline.final_state_of_charge.unwrap_or(f64::NAN),
                rtdas.final_state_of_charge.unwrap_or(f64::NAN),
                baseline.friction_brake_energy_j / 1e3,
                rtdas.friction_brake_energy_j / 1e3,
                baseline.regenerated_energy_j / 1e3,
                rtdas.regenerated_energy_j / 1e3,
            );
            assert!(!advised.is_empty(), "{name}: advice followed");
            assert!(worst_kmh <= 1.0, "{name} {regen_model:?}: {worst_kmh} km/h");
            assert!((baseline.distance_m - rtdas.distance_m).abs() < 1.0);
            // The controller asks for at most the braking limit (the larger of the cap and
            // the style's comfortable braking, plus 0.5 to correct towards the profile).
            assert!(
                comparison.advised_max_deceleration_mps2
                    <= settings.rtdas.max_deceleration_mps2 + 0.05,
                "{name}: {}",
                comparison.advised_max_deceleration_mps2
            );
            assert!(comparison.savings_percent > 0.0);
            assert!(rtdas.friction_brake_energy_j < baseline.friction_brake_energy_j);
            // The trace carries the battery: its last state of charge is the report's, its
            // terminal power over the steps adds up to the report's electrical energy.
            let samples = &comparison.rtdas_trace.samples;
            let last = samples.last().expect("samples");
            assert_eq!(last.state_of_charge, rtdas.final_state_of_charge);
            let electrical_j: f64 = samples
                .windows(2)
                .map(|pair| pair[1].battery_power_w * (pair[1].time_s - pair[0].time_s))
                .sum();
            assert!(
                (electrical_j - rtdas.electrical_energy_j).abs()
                    <= 1e-6 * (rtdas.electrical_energy_j.abs() + rtdas.battery_charged_j),
                "{electrical_j} J vs {} J",
                rtdas.electrical_energy_j
            );
        }
    }
}

#[test]
fn charge_balanced_runs_end_where_they_start_and_agree_with_the_correction() {
    let vehicle = hybrid();
    let horizon = horizon("town-and-motorway");
    let mut settings = ComparisonSettings::new(&vehicle, DriverStyle::normal());
    settings.charge_balance = rtdas_simulator::ChargeBalance::Off;
    let corrected = compare(&vehicle, &horizon, &settings).expect("comparison");
    settings.charge_balance = rtdas_simulator::ChargeBalance::balanced();
    let balanced = compare(&vehicle, &horizon, &settings).expect("comparison");
    for (run, report) in [("baseline", &balanced.baseline), ("rtdas", &balanced.rtdas)] {
        let (start, end) = (
            report.initial_state_of_charge.expect("soc"),
            report.final_state_of_charge.expect("soc"),
        );
        println!(
            "{run}: balanced at SOC {start:.4} -> {end:.4}, {:.1} g ({:.1} g corrected)",
            report.fuel.fuel_g,
            report.soc_corrected_fuel_j / report.fuel.fuel_j * report.fuel.fuel_g
        );
        assert!((end - start).abs() <= 1e-3, "{run}: {start} -> {end}");
    }
    println!(
        "saved {:.2} % balanced (raw {:.2} %) against {:.2} % corrected, {:.2} % raw from SOC 0.6",
        balanced.savings_percent,
        balanced.raw_savings_percent,
        corrected.savings_percent,
        corrected.raw_savings_percent
    );
    assert!(balanced.savings_percent > 0.0);
    // Balanced runs need next to no correction.
    assert!((balanced.savings_percent - balanced.raw_savings_percent).abs() < 1.0);
}

//! RTDAS mode in closed loop: a conventional car (and the parallel hybrid, regenerating
//! along the profile) whose driver honours the planner's release points arrives at each
//! critical speed within 1 km/h, decelerates within the
//! plan's limits while advised, and burns less fuel than the same driver without advice
//! over the same distance; the conventional car also with a coasting window in the style.

mod support;

use rtdas_horizon::Horizon;
use rtdas_planner::style::DriverStyle;
use rtdas_planner::{CoastMode, DecelerationModelKind, Planner, RegenModel};
use rtdas_simulator::{
    human_trace, Advice, Advisor, HumanDriverSettings, PlanAdvisor, Road, RtdasDriver,
    RtdasSettings, Simulation, SimulationReport, SimulationSettings, StopSettings,
};
use rtdas_vehicle::Vehicle;

use support::{horizon, trace_driver, vehicle};

/// The advisor triggers this far ahead, s (see `PlanAdvisor`).
const ADVISOR_LEAD_S: f64 = 0.0;

/// Room above the plan's deceleration for the driver to correct towards the profile, m/s^2.
const CORRECTION_MPS2: f64 = 0.5;

const HORIZONS: [&str; 2] = ["mountain-road", "town-and-motorway"];

struct Outcome {
    report: SimulationReport,
    /// Per followed release point: (critical offset m, critical speed m/s, arrival m/s).
    arrivals: Vec<(f64, f64, f64)>,
    /// Largest deceleration while advised, m/s^2.
    advised_max_deceleration_mps2: f64,
    advices: usize,
    holding_time_s: f64,
}

/// The styles the closed loop is checked with: normal, and normal with a 25 km/h coasting
/// window (`styles/example-coasting-window.toml`).
fn styles() -> [DriverStyle; 2] {
    let windowed = DriverStyle {
        name: "normal with a 25 km/h coasting window".to_string(),
        min_coasting_speed_mps: 25.0 / 3.6,
        ..DriverStyle::normal()
    };
    [DriverStyle::normal(), windowed]
}

fn drive(
    vehicle: &Vehicle,
    horizon: &Horizon,
    style: &DriverStyle,
    coast_mode: Option<CoastMode>,
) -> Outcome {
    let style = style.clone();
    let trace = human_trace(horizon, &style, &HumanDriverSettings::default()).expect("trace");
    let baseline = trace_driver(&trace);
    let settings = SimulationSettings::default();
    let Some(coast_mode) = coast_mode else {
        let mut simulation =
            Simulation::new(vehicle, Road::new(horizon), baseline, settings).expect("settings");
        let report = simulation.run(3600.0);
        assert!(simulation.finished());
        return Outcome {
            report,
            arrivals: Vec::new(),
            advised_max_deceleration_mps2: 0.0,
            advices: 0,
            holding_time_s: 0.0,
        };
    };
    let model = DecelerationModelKind::for_vehicle(vehicle, coast_mode, RegenModel::Exact);
    let style_braking_mps2 = style.comfortable_braking_mps2;
    let planner = Planner::new(vehicle, style, model).expect("planner");
    let plan = planner.plan(horizon);
    let advisor = PlanAdvisor::new(&plan, ADVISOR_LEAD_S);
    let rtdas = RtdasSettings {
        coast_mode,
        max_deceleration_mps2: vehicle.max_deceleration_mps2.max(style_braking_mps2)
            + CORRECTION_MPS2,
        ..RtdasSettings::default()
    };
    let driver = RtdasDriver::new(baseline, advisor, rtdas);
    let mut simulation =
        Simulation::new(vehicle, Road::new(horizon), driver, settings).expect("settings");
    let mut arrivals = Vec::new();
    let mut advised_max_deceleration_mps2 = 0.0_f64;
    let mut open: Option<(f64, f64)> = None;
    while !simulation.finished() && simulation.state().time_s < 3600.0 {
        let before = simulation.state();
        // Peek at the advice as the driver will get it (a clone of the advisor's state).
        let mut probe = simulation.driver().advisor.clone();
        let advice = probe.advise(
            before.time_s,
            before.position_m,
            before.speed_mps,
            settings.time_step_s,
        );
        let record = simulation.step();
        if let Advice::Release {
            critical_offset_m,
            critical_speed_mps,
            ..
        } = advice
        {
            if -record.acceleration_mps2 > advised_max_deceleration_mps2 {
                advised_max_deceleration_mps2 = -record.acceleration_mps2;
            }
            open = Some((critical_offset_m, critical_speed_mps));
        }
        if let Some((offset_m, speed_mps)) = open {
            let crossed = record.end.position_m >= offset_m;
            let stood = speed_mps == 0.0 && record.end.speed_mps == 0.0;
            if crossed || stood {
                let fraction = ((offset_m - record.start.position_m)
                    / (record.end.position_m - record.start.position_m).max(1e-12))
                .clamp(0.0, 1.0);
                let arrival_mps = if stood {
                    0.0
                } else {
                    record.start.speed_mps
                        + fraction * (record.end.speed_mps - record.start.speed_mps)
                };
                arrivals.push((offset_m, speed_mps, arrival_mps));
                open = None;
            }
        }
    }
    assert!(simulation.finished(), "the drive ends");
    // The drive ends standing at the last stop (the end of the route) within the stop
    // tolerance, perhaps before the advice there closed.
    if let Some((offset_m, speed_mps)) = open {
        let state = simulation.state();
        assert!(offset_m - state.position_m <= StopSettings::default().tolerance_m);
        arrivals.push((offset_m, speed_mps, state.speed_mps));
    }
    let advices = simulation.driver().advices_followed();
    let holding_time_s = simulation.driver().holding_time_s();
    Outcome {
        report: simulation.report(),
        arrivals,
        advised_max_deceleration_mps2,
        advices,
        holding_time_s,
    }
}

#[test]
fn honouring_the_release_points_meets_the_critical_speeds() {
    let golf = vehicle("ice-compact");
    for name in HORIZONS {
        let horizon = horizon(name);
        let without = drive(&golf, &horizon, &DriverStyle::normal(), None);
        for coast_mode in [CoastMode::Neutral, CoastMode::InGear] {
            // Time lost per style, s.
            let mut time_lost_s = Vec::new();
            for style in &styles() {
                let with = drive(&golf, &horizon, style, Some(coast_mode));
                let name = format!("{name} ({})", style.name);
                let worst_kmh = with
                    .arrivals
                    .iter()
                    .map(|&(_, v, arrival)| (arrival - v).abs() * 3.6)
                    .fold(0.0, f64::max);
                let saving = 1.0 - with.report.fuel.fuel_j / without.report.fuel.fuel_j;
                println!(
                    "{name} {coast_mode:?}: {} advices, {} arrivals, holding {:.1} s, worst |arrival - critical| {worst_kmh:.2} km/h, advised max deceleration {:.2} m/s^2; fuel {:.1} g vs {:.1} g ({:+.1} %), time {:.1} s vs {:.1} s ({:+.1} s), distance {:.1} vs {:.1} m, friction brake {:.0} kJ vs {:.0} kJ",
                    with.advices,
                    with.arrivals.len(),
                    with.holding_time_s,
                    with.advised_max_deceleration_mps2,
                    with.report.fuel.fuel_g,
                    without.report.fuel.fuel_g,
                    -saving * 100.0,
                    with.report.time_s,
                    without.report.time_s,
                    with.report.time_s - without.report.time_s,
                    with.report.distance_m,
                    without.report.distance_m,
                    with.report.friction_brake_energy_j / 1e3,
                    without.report.friction_brake_energy_j / 1e3,
                );
                for &(offset_m, speed_mps, arrival_mps) in &with.arrivals {
                    println!(
                        "  critical point at {offset_m:.1} m: {:.2} km/h, arrived at {:.2} km/h",
                        speed_mps * 3.6,
                        arrival_mps * 3.6
                    );
                }
                assert!(with.advices > 0, "{name}: advice was given");
                let limit_mps2 = golf
                    .max_deceleration_mps2
                    .max(DriverStyle::normal().comfortable_braking_mps2)
                    + CORRECTION_MPS2;
                assert!(
                    with.advised_max_deceleration_mps2 <= limit_mps2 + 1e-3,
                    "{name} {coast_mode:?}: {} m/s^2 while advised",
                    with.advised_max_deceleration_mps2
                );
                assert_eq!(
                    with.arrivals.len(),
                    with.advices,
                    "{name}: every advice ends at its critical point"
                );
                assert!(worst_kmh <= 1.0, "{name} {coast_mode:?}: {worst_kmh} km/h");
                assert!(
                    (with.report.distance_m - without.report.distance_m).abs() < 1.0,
                    "{name}: same distance"
                );
                assert!(saving > 0.0, "{name} {coast_mode:?}: saving {saving}");
                assert!(
                    with.report.friction_brake_energy_j < without.report.friction_brake_energy_j
                );
                time_lost_s.push(with.report.time_s - without.report.time_s);
            }
            // On the town horizon the window brakes the last metres to the stops instead
            // of rolling up to them (docs/validation.md: 152.4 s lost against 79.3 in
            // neutral, 103.9 against 58.5 in gear).
            if name == "town-and-motorway" {
                assert!(
                    time_lost_s[1] < 0.7 * time_lost_s[0],
                    "{name} {coast_mode:?}: time lost {time_lost_s:?} s without and with the window"
                );
            }
        }
    }
}

#[test]
fn compliance_zero_drives_exactly_the_baseline_and_half_follows_every_second_advice() {
    let golf = vehicle("ice-compact");
    let horizon = horizon("mountain-road");
    let run = |compliance: f64| {
        let mut settings = rtdas_simulator::ComparisonSettings::new(&golf, DriverStyle::normal());
        settings.rtdas.compliance = compliance;
        rtdas_simulator::compare(&golf, &horizon, &settings).expect("comparison")
    };
    let none = run(0.0);
    assert_eq!(none.advices, 0);
    assert_eq!(
        none.rtdas, none.baseline,
        "an ignored advice changes nothing"
    );
    let all = run(1.0);
    let half = run(0.5);
    assert_eq!(
        half.advices,
        all.advices / 2,
        "every second advice of {}",
        all.advices
    );
    assert!(
        half.rtdas.fuel.fuel_j > all.rtdas.fuel.fuel_j
            && half.rtdas.fuel.fuel_j < none.rtdas.fuel.fuel_j
    );
}

#[test]
fn the_advisor_reads_the_profile_at_its_points() {
    let golf = vehicle("ice-compact");
    let horizon = horizon("town-and-motorway");
    let model = DecelerationModelKind::for_vehicle(&golf, CoastMode::Neutral, RegenModel::Exact);
    let plan = Planner::new(&golf, DriverStyle::normal(), model)
        .expect("planner")
        .plan(&horizon);
    let mut advisor = PlanAdvisor::new(&plan, 0.0);
    for (index, point) in plan.profile.iter().enumerate() {
        // Where points share an offset (a step up) the profile there is the lowest of them,
        // the mode the last one's.
        if plan
            .profile
            .get(index + 1)
            .is_some_and(|next| next.offset_m == point.offset_m)
        {
            continue;
        }
        let lowest_mps = plan
            .profile
            .iter()
            .filter(|other| other.offset_m == point.offset_m)
            .map(|other| other.speed_mps)
            .fold(f64::INFINITY, f64::min);
        let (speed_mps, mode) = advisor.profile_at(point.offset_m);
        assert!(
            (speed_mps - lowest_mps).abs() < 1e-9,
            "at {} m: {speed_mps} vs {lowest_mps}",
            point.offset_m
        );
        assert_eq!(mode, point.mode, "at {} m", point.offset_m);
    }
}

#[test]
fn a_hybrid_honouring_the_release_points_meets_the_critical_speeds() {
    let hybrid = vehicle("hybrid-thesis");
    for name in HORIZONS {
        let horizon = horizon(name);
        let normal = DriverStyle::normal();
        let without = drive(&hybrid, &horizon, &normal, None);
        // The coasting mode does not apply: a hybrid plans with regeneration.
        let with = drive(&hybrid, &horizon, &normal, Some(CoastMode::Neutral));
        let worst_kmh = with
            .arrivals
            .iter()
            .map(|&(_, v, arrival)| (arrival - v).abs() * 3.6)
            .fold(0.0, f64::max);
        println!(
            "{name} hybrid: {} advices, worst |arrival - critical| {worst_kmh:.2} km/h, advised max deceleration {:.2} m/s^2, fuel corrected {:.1} g vs {:.1} g, SOC {:.3} vs {:.3}, friction brake {:.0} kJ vs {:.0} kJ",
            with.advices,
            with.advised_max_deceleration_mps2,
            with.report.soc_corrected_fuel_j / with.report.fuel.fuel_j * with.report.fuel.fuel_g,
            without.report.soc_corrected_fuel_j / without.report.fuel.fuel_j
                * without.report.fuel.fuel_g,
            with.report.final_state_of_charge.unwrap_or(f64::NAN),
            without.report.final_state_of_charge.unwrap_or(f64::NAN),
            with.report.friction_brake_energy_j / 1e3,
            without.report.friction_brake_energy_j / 1e3,
        );
        assert!(with.advices > 0);
        assert_eq!(with.arrivals.len(), with.advices);
        assert!(worst_kmh <= 1.0, "{name}: {worst_kmh} km/h");
        let limit_mps2 = hybrid
            .max_deceleration_mps2
            .max(DriverStyle::normal().comfortable_braking_mps2)
            + CORRECTION_MPS2;
        assert!(with.advised_max_deceleration_mps2 <= limit_mps2 + 1e-3);
        assert!((with.report.distance_m - without.report.distance_m).abs() < 1.0);
        assert!(with.report.soc_corrected_fuel_j < without.report.soc_corrected_fuel_j);
        assert!(with.report.friction_brake_energy_j < without.report.friction_brake_energy_j);
    }
}

//! The backward integration against an independent reference over a seeded sweep of start
//! speeds, slopes and stretch lengths, for every shipped vehicle: neutral coasting (the
//! closed form) and the models with speed-dependent forces (the Taylor-stepped pieces),
//! through brake-to-coast switches, gear changes and the low-gear, low-speed corner where
//! the force curves most.
//!
//! Reference: backward RK4 in V with 0.25 mm steps of `dV/dx = d_net(V) / V`, the net
//! deceleration taken from the vehicle's physics directly (`Vehicle::engine_braking`,
//! `Vehicle::regenerative_braking`), with the pass's regimes: braking at the comfortable
//! rate where coasting decelerates less than the style's minimum, coasting capped at the
//! vehicle's maximum; its steps are cut where the regime or the gear changes (`d_net` jumps
//! there, and a step across a jump would be only first-order accurate).

use rtdas_horizon::units::STANDARD_GRAVITY_MPS2;
use rtdas_planner::deceleration::DecelerationModelKind;
use rtdas_planner::integrate::{integrate_backward, Thresholds};
use rtdas_planner::style::DriverStyle;
use rtdas_planner::synthetic::XorShift;
use rtdas_vehicle::Vehicle;

/// Largest accepted difference from the reference, km/h: a tenth of the standard the
/// neutral-coasting oracle is held to (0.01 km/h), and about ten times the reference's own
/// error (with 0.2 mm steps it moves by up to 1.2e-4 km/h on these cases).
const TOLERANCE_KMH: f64 = 1e-3;

/// The vehicle's pedal-released force and effective mass at `speed_mps` under `model`,
/// from the vehicle's physics (not the planner's pieces), and the gear it acts through.
fn force_and_mass(
    vehicle: &Vehicle,
    model: DecelerationModelKind,
    speed_mps: f64,
) -> (f64, f64, Option<usize>) {
    let drag_n = vehicle.air_drag_constant() * speed_mps * speed_mps;
    match model {
        DecelerationModelKind::InGearCoasting => match vehicle.engine_braking(speed_mps) {
            Some(braking) => (
                braking.force_n + drag_n,
                braking.effective_mass_kg,
                Some(braking.gear.index),
            ),
            None => (drag_n, vehicle.effective_mass_kg(), None),
        },
        DecelerationModelKind::NeutralCoasting => (drag_n, vehicle.effective_mass_kg(), None),
        DecelerationModelKind::ExactRegen => {
            let braking = vehicle
                .regenerative_braking(speed_mps)
                .expect("the exact regeneration model is only built for hybrids");
            (
                braking.max_force_n + drag_n,
                braking.effective_mass_kg,
                Some(braking.gear.index),
            )
        }
        other => unreachable!("no reference for {other:?} here"),
    }
}

/// The regime the pass applies to a net coasting deceleration.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Regime {
    Brake,
    Free,
    Capped,
}

/// Backward RK4 from `start_mps` over `length_m` with the pass's regimes, in 1 mm steps.
/// Where the regime or the gear changes inside a step (the net deceleration jumps there),
/// the step is cut at the change, located by bisection to 1e-12 m, so that no step
/// straddles a jump.
fn reference_speed_mps(
    vehicle: &Vehicle,
    model: DecelerationModelKind,
    thresholds: &Thresholds,
    road_n: f64,
    start_mps: f64,
    length_m: f64,
) -> f64 {
    let branch = |v: f64| {
        let (force_n, mass_kg, gear) = force_and_mass(vehicle, model, v);
        let coasting = (road_n + force_n) / mass_kg;
        let regime = if coasting < thresholds.min_coasting_deceleration_mps2 {
            Regime::Brake
        } else if coasting > thresholds.max_deceleration_mps2 {
            Regime::Capped
        } else {
            Regime::Free
        };
        let net = match regime {
            Regime::Brake => thresholds.braking_deceleration_mps2,
            Regime::Capped => thresholds.max_deceleration_mps2,
            Regime::Free => coasting,
        };
        (net, (regime, gear))
    };
    let slope = |v: f64| branch(v).0 / v;
    let rk4 = |v: f64, h: f64| {
        let k1 = slope(v);
        let k2 = slope(v + 0.5 * h * k1);
        let k3 = slope(v + 0.5 * h * k2);
        let k4 = slope(v + h * k3);
        v + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    };
    let mut v = start_mps;
    let mut travelled_m = 0.0;
    while travelled_m < length_m {
        let h = (length_m - travelled_m).min(0.001);
        let here = branch(v).1;
        let next = rk4(v, h);
        if branch(next).1 == here {
            v = next;
            travelled_m += h;
            continue;
        }
        // The change is inside: the longest sub-step that stays on this branch, then a
        // sliver past the change.
        let (mut inside_m, mut outside_m) = (0.0, h);
        while outside_m - inside_m > 1e-12 {
            let middle_m = 0.5 * (inside_m + outside_m);
            if branch(rk4(v, middle_m)).1 == here {
                inside_m = middle_m;
            } else {
                outside_m = middle_m;
            }
        }
        v = rk4(rk4(v, inside_m), outside_m - inside_m);
        travelled_m += outside_m;
    }
    v
}

/// One case: the integration's end speed against the reference; returns the difference,
/// km/h.
fn check(
    vehicle: &Vehicle,
    model: DecelerationModelKind,
    start_mps: f64,
    slope_percent: f64,
    length_m: f64,
) -> f64 {
    let retardation = model.retardation(vehicle).expect("model for the vehicle");
    let style = DriverStyle::normal();
    let thresholds = Thresholds {
        min_coasting_deceleration_mps2: style.min_coasting_deceleration_mps2,
        braking_deceleration_mps2: style.comfortable_braking_mps2,
        max_deceleration_mps2: vehicle.max_deceleration_mps2,
    };
    let angle = (slope_percent / 100.0_f64).atan();
    let road_n = retardation.road_force_n(angle.sin(), angle.cos());
    assert_eq!(
        road_n,
        vehicle.body.mass_kg
            * STANDARD_GRAVITY_MPS2
            * (vehicle.body.rolling_resistance_coefficient * angle.cos() + angle.sin()),
        "the road force is the vehicle's"
    );
    let mut hint = 0;
    // A cap no case reaches: the comparison is of the integration alone.
    let cap_mps = 80.0;
    let end = integrate_backward(
        &retardation,
        &thresholds,
        road_n,
        start_mps * start_mps,
        length_m,
        cap_mps * cap_mps,
        &mut hint,
        &mut |_, _, _| {},
    );
    let got_mps = end.speed_sq.sqrt();
    let expected_mps =
        reference_speed_mps(vehicle, model, &thresholds, road_n, start_mps, length_m);
    let error_kmh = (got_mps - expected_mps).abs() * 3.6;
    assert!(
        error_kmh < TOLERANCE_KMH,
        "{} {model:?} from {start_mps} m/s on {slope_percent} % over {length_m} m: \
         {got_mps} m/s, reference {expected_mps} m/s ({error_kmh:.2e} km/h)",
        vehicle.name
    );
    error_kmh
}

/// The three shipped vehicles.
fn shipped_vehicles() -> Vec<Vehicle> {
    [
        (
            "ice-compact.toml",
            include_str!("../../../vehicles/ice-compact.toml"),
        ),
        (
            "hybrid-thesis.toml",
            include_str!("../../../vehicles/hybrid-thesis.toml"),
        ),
        (
            "fastsim-2012-ford-fusion.toml",
            include_str!("../../../vehicles/fastsim-2012-ford-fusion.toml"),
        ),
    ]
    .into_iter()
    .map(|(file, text)| {
        Vehicle::from_toml_str(text).unwrap_or_else(|error| panic!("vehicles/{file}: {error}"))
    })
    .collect()
}

/// `count` seeded cases per vehicle and model: start speeds of 0.5-35 m/s (a third of them
/// under 8 m/s, where first and second gear curve the force most), slopes of -12 to +8 %,
/// stretches of 0.5-40 m.
fn sweep(model: DecelerationModelKind, count: usize, seed: u64) {
    let mut random = XorShift::new(seed);
    for vehicle in shipped_vehicles() {
        if model == DecelerationModelKind::ExactRegen && vehicle.electric_machine().is_none() {
            continue;
        }
        let mut worst_kmh = 0.0_f64;
        for case in 0..count {
            let start_mps = if case % 3 == 0 {
                random.uniform(0.5, 8.0)
            } else {
                random.uniform(0.5, 35.0)
            };
            let slope_percent = random.uniform(-12.0, 8.0);
            let length_m = random.uniform(0.5, 40.0);
            worst_kmh = worst_kmh.max(check(&vehicle, model, start_mps, slope_percent, length_m));
        }
        eprintln!(
            "{} {model:?}: largest difference from RK4 {worst_kmh:.2e} km/h over {count} cases",
            vehicle.name
        );
    }
}

#[test]
fn in_gear_coasting_follows_the_reference_across_gears_and_regimes() {
    sweep(DecelerationModelKind::InGearCoasting, 40, 0x001a_6ea5);
}

#[test]
fn neutral_coasting_follows_the_reference_across_regimes() {
    sweep(DecelerationModelKind::NeutralCoasting, 40, 0x0e07_4a1c);
}

#[test]
fn exact_regeneration_follows_the_reference_across_gears_and_regimes() {
    sweep(DecelerationModelKind::ExactRegen, 40, 0x005e_6e4e);
}

/// Low-speed descents in first gear: braking (coasting too weak) until the engine's drag,
/// rising with speed, passes the style's minimum, then coasting; some go on into second
/// gear, where the drag falls and braking resumes. The switch used to be located to first
/// order in u: with the force curving as much as it does there, the profile came out
/// 0.02-0.7 km/h fast (the Fusion from 2.8 m/s on -8 % over 4 m: 0.66 km/h).
#[test]
fn first_gear_brake_to_coast_switches_are_located_exactly() {
    let vehicles = shipped_vehicles();
    let model = DecelerationModelKind::InGearCoasting;
    for vehicle in &vehicles {
        let mut worst_kmh = 0.0_f64;
        for start_mps in [2.7, 2.8, 3.0, 4.0, 6.0] {
            for slope_percent in [-5.0, -6.5, -7.5, -8.0, -10.0] {
                for length_m in [4.0, 30.0] {
                    worst_kmh =
                        worst_kmh.max(check(vehicle, model, start_mps, slope_percent, length_m));
                }
            }
        }
        eprintln!(
            "{}: first-gear descents, largest difference from RK4 {worst_kmh:.2e} km/h",
            vehicle.name
        );
    }
}

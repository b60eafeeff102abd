//! The Taylor step against references: RK4 across a regime switch, and [`super::quick_step`]
//! against [`super::taylor_step`] wherever the former decides a segment.

use rtdas_horizon::units::STANDARD_GRAVITY_MPS2;
use rtdas_vehicle::Vehicle;

use super::{Reached, MAX_STEP_M};
use crate::deceleration::{DecelerationModelKind, PreparedPiece};
use crate::integrate::{integrate_backward, Thresholds};
use crate::mode::ProfileMode;
use crate::synthetic::XorShift;

/// Backward RK4 in V with 1 mm steps of `dV/dx = d_net(V) / V` from the vehicle's
/// physics directly: braking at `braking` where coasting in gear decelerates less than
/// `min`, else coasting capped at `max`.
fn rk4_speed(
    vehicle: &Vehicle,
    road_n: f64,
    thresholds: &Thresholds,
    start_mps: f64,
    length_m: f64,
) -> f64 {
    let drag = vehicle.air_drag_constant();
    let net = |v: f64| {
        let (force_n, mass_kg) = match vehicle.engine_braking(v) {
            Some(braking) => (braking.force_n + drag * v * v, braking.effective_mass_kg),
            None => (drag * v * v, vehicle.effective_mass_kg()),
        };
        let coasting = (road_n + force_n) / mass_kg;
        if coasting < thresholds.min_coasting_deceleration_mps2 {
            thresholds.braking_deceleration_mps2
        } else {
            coasting.min(thresholds.max_deceleration_mps2)
        }
    };
    let slope = |v: f64| net(v) / v;
    let steps = (length_m / 0.001).round() as usize;
    let h = length_m / steps as f64;
    let mut v = start_mps;
    for _ in 0..steps {
        let k1 = slope(v);
        let k2 = slope(v + 0.5 * h * k1);
        let k3 = slope(v + 0.5 * h * k2);
        let k4 = slope(v + h * k3);
        v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
    v
}

/// A 3.5 % descent in gear: braking at 15 m/s (coasting too weak), coasting once drag and
/// engine friction, rising with speed, pass the brake threshold. The Taylor steps end at
/// the threshold, so the profile follows RK4 across the switch.
#[test]
fn in_gear_descent_switches_from_brake_to_coast_where_rk4_does() {
    let vehicle = Vehicle::from_toml_str(include_str!("../../../../../vehicles/ice-compact.toml"))
        .expect("vehicles/ice-compact.toml");
    let retardation = DecelerationModelKind::InGearCoasting
        .retardation(&vehicle)
        .expect("in-gear model");
    let thresholds = Thresholds {
        min_coasting_deceleration_mps2: 0.05,
        braking_deceleration_mps2: 1.2,
        max_deceleration_mps2: 1.5,
    };
    let angle = (-0.035_f64).atan();
    let road_n = vehicle.body.mass_kg
        * STANDARD_GRAVITY_MPS2
        * (vehicle.body.rolling_resistance_coefficient * angle.cos() + angle.sin());
    assert_eq!(road_n, retardation.road_force_n(angle.sin(), angle.cos()));
    let start_mps = 15.0;
    let mut worst_kmh = 0.0_f64;
    let mut modes = Vec::new();
    for length_m in [20.0, 60.0, 100.0, 140.0, 180.0, 220.0, 300.0, 400.0] {
        let mut hint = 0;
        let mut transitions = Vec::new();
        let end = integrate_backward(
            &retardation,
            &thresholds,
            road_n,
            start_mps * start_mps,
            length_m,
            60.0 * 60.0,
            &mut hint,
            &mut |distance_m: f64, _speed_sq: f64, mode: ProfileMode| {
                transitions.push((distance_m, mode))
            },
        );
        let got_mps = end.speed_sq.sqrt();
        let expected_mps = rk4_speed(&vehicle, road_n, &thresholds, start_mps, length_m);
        let error_kmh = (got_mps - expected_mps).abs() * 3.6;
        assert!(
            error_kmh < 1e-3,
            "after {length_m} m: {got_mps} m/s vs RK4 {expected_mps} m/s"
        );
        worst_kmh = worst_kmh.max(error_kmh);
        modes.push((end.mode, transitions));
    }
    eprintln!("in-gear brake-to-coast switch: largest difference from RK4 {worst_kmh:.2e} km/h");
    // The test's point: the first stretch brakes, the longest ones end coasting, with
    // the switch inside them.
    assert_eq!(modes[0].0, ProfileMode::Brake);
    let (last_mode, last_transitions) = &modes[modes.len() - 1];
    assert_eq!(*last_mode, ProfileMode::Coast);
    assert!(last_transitions
        .iter()
        .any(|&(_, downstream)| downstream == ProfileMode::Brake));
}

/// What [`super::quick_step`] and [`super::taylor_step`] give for one segment, when the
/// former decides it: they must agree to the bit (the fast paths rely on it).
fn check<const FOURTH_ORDER: bool>(
    piece: &PreparedPiece,
    thresholds: &Thresholds,
    road_force_n: f64,
    u: f64,
    bound_sq: f64,
    length_m: f64,
) -> bool {
    let speed_mps = u.sqrt();
    let Some((quick_sq, quick_mode)) = super::quick_step::<FOURTH_ORDER>(
        piece,
        thresholds,
        road_force_n,
        u,
        speed_mps,
        bound_sq,
        length_m,
    ) else {
        return false;
    };
    let step = super::taylor_step::<FOURTH_ORDER>(
        piece,
        thresholds,
        road_force_n,
        u,
        speed_mps,
        bound_sq,
        length_m,
    );
    let case = format!(
        "u {u} m^2/s^2, road {road_force_n} N, {length_m} m, bound {bound_sq}, fourth order \
         {FOURTH_ORDER}"
    );
    assert_eq!(step.reached, Reached::End, "{case}");
    assert_eq!(step.distance_m, length_m, "{case}");
    assert_eq!(step.speed_sq.to_bits(), quick_sq.to_bits(), "{case}");
    assert_eq!(step.mode, quick_mode, "{case}");
    true
}

/// Seeded random segments on every Taylor-stepped piece of the shipped vehicles' in-gear and
/// exact-regeneration models, at both orders: slopes of -15 to +15 % put the step in all
/// three regimes, road forces that put f within a few times its change over the step of a
/// threshold test the crossing tests, caps just above the start speed put the bound inside
/// some steps. Wherever `quick_step` decides a segment it gives `taylor_step`'s
/// result; it decides most of them, and leaves some (thresholds, bounds) to `taylor_step`.
#[test]
fn quick_step_decides_as_taylor_step_does() {
    let thresholds = Thresholds {
        min_coasting_deceleration_mps2: 0.05,
        braking_deceleration_mps2: 1.2,
        max_deceleration_mps2: 1.5,
    };
    let vehicles = [
        include_str!("../../../../../vehicles/ice-compact.toml"),
        include_str!("../../../../../vehicles/hybrid-thesis.toml"),
        include_str!("../../../../../vehicles/fastsim-2012-ford-fusion.toml"),
    ];
    let mut random = XorShift::new(0x7a11_0a5e);
    // Decided and left segments, with a random slope and near a threshold.
    let (mut decided, mut left, mut regimes) = ([0; 2], [0; 2], [0; 3]);
    for text in vehicles {
        let vehicle = Vehicle::from_toml_str(text).expect("shipped vehicle");
        for model in [
            DecelerationModelKind::InGearCoasting,
            DecelerationModelKind::ExactRegen,
        ] {
            let Ok(retardation) = model.retardation(&vehicle) else {
                continue;
            };
            for piece in retardation.prepared().iter().filter(|p| !p.closed_form) {
                let lower_mps = piece.lower_speed_sq.max(0.0).sqrt();
                let upper_mps = piece.upper_speed_sq.sqrt().min(70.0);
                for _ in 0..500 {
                    let speed_mps = random.uniform(lower_mps, upper_mps);
                    let u = speed_mps * speed_mps;
                    if !(u >= piece.lower_speed_sq && u < piece.upper_speed_sq) {
                        continue;
                    }
                    let length_m = MAX_STEP_M * (1.0 - random.next_unit());
                    let near_threshold = random.next_unit() < 0.5;
                    let road_force_n = if !near_threshold {
                        let angle = (random.uniform(-0.15, 0.15)).atan();
                        retardation.road_force_n(angle.sin(), angle.cos())
                    } else {
                        // f at the start within a few times its change over the step of a
                        // threshold, where the crossing tests decide.
                        let (f_without_road, f1) = super::FreeLaw::of(piece, 0.0).slope(u);
                        let threshold = if random.next_unit() < 0.5 {
                            2.0 * thresholds.min_coasting_deceleration_mps2
                        } else {
                            2.0 * thresholds.max_deceleration_mps2
                        };
                        let change = f1.abs() * length_m * 2.0 * threshold;
                        let target = threshold + random.uniform(-3.0, 3.0) * change;
                        (target - f_without_road) / piece.taylor.two_inverse_mass
                    };
                    let cap_mps = speed_mps + random.uniform(0.0, 3.0);
                    let bound_sq = piece.upper_speed_sq.min(cap_mps * cap_mps);
                    for took in [
                        check::<false>(piece, &thresholds, road_force_n, u, bound_sq, length_m),
                        check::<true>(piece, &thresholds, road_force_n, u, bound_sq, length_m),
                    ] {
                        let kind = usize::from(near_threshold);
                        if took {
                            decided[kind] += 1;
                            let f = super::FreeLaw::of(piece, road_force_n).slope(u).0;
                            let regime = if f < 2.0 * thresholds.min_coasting_deceleration_mps2 {
                                0
                            } else if f > 2.0 * thresholds.max_deceleration_mps2 {
                                2
                            } else {
                                1
                            };
                            regimes[regime] += 1;
                        } else {
                            left[kind] += 1;
                        }
                    }
                }
            }
        }
    }
    eprintln!(
        "quick_step decided {decided:?} segments (random slope, near a threshold; brake, free, \
         capped: {regimes:?}), left {left:?}"
    );
    assert!(
        decided[0] > 4 * left[0],
        "decided {decided:?}, left {left:?}"
    );
    assert!(
        left[0] > 0 && left[1] > 0 && decided[1] > 0,
        "decided {decided:?}, left {left:?}"
    );
    assert!(regimes.iter().all(|&count| count > 100), "{regimes:?}");
}

//! ICE in-gear coasting with fuel cut-off: the engine's motoring torque brakes the car
//! through the gear held.

use rtdas_horizon::units::{rad_per_s_to_rpm, rpm_to_rad_per_s};
use rtdas_vehicle::Vehicle;

use super::neutral_coasting::NeutralCoasting;
use super::{pieces_between, ForcePiece, Retardation, TaylorOrder};
use crate::mode::ProfileMode;

/// In-gear coasting: the gear is the highest one whose engine speed stays at or above the
/// downshift speed ([`rtdas_vehicle::Transmission::coasting_gear`]); the engine's drag
/// torque (linear between the points of its curve) and the auxiliary load it drives
/// (`P_aux / omega`) act through it with the transmission losses; engine (and, for a hybrid, machine) inertia add to the effective mass. Below the
/// speed at which first gear falls under the downshift speed the clutch opens and the car
/// coasts in neutral.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct InGearCoasting;

impl InGearCoasting {
    /// The retarding characteristic.
    pub fn retardation(self, vehicle: &Vehicle) -> Retardation {
        let radius_m = vehicle.body.wheel_radius_m;
        let transmission = &vehicle.transmission;
        let mut breakpoints_mps = transmission.coasting_shift_speeds_mps(radius_m);
        for index in 0..transmission.gear_ratios.len() {
            let total_ratio = transmission.total_ratio(index);
            for &knot_rpm in vehicle.engine.drag_torque_nm.x() {
                breakpoints_mps.push(rpm_to_rad_per_s(knot_rpm) * radius_m / total_ratio);
            }
        }
        let pieces = pieces_between(breakpoints_mps, |inside_mps, upper_speed_mps| match vehicle
            .engine_braking(inside_mps)
        {
            None => ForcePiece {
                upper_speed_mps,
                ..NeutralCoasting::piece(vehicle)
            },
            Some(braking) => {
                let total_ratio = braking.gear.total_ratio;
                let rpm_per_mps = rad_per_s_to_rpm(total_ratio / radius_m);
                let wheel_force_per_nm = total_ratio / (radius_m * transmission.efficiency);
                let (torque_at_zero_nm, torque_per_rpm) = linear_segment(
                    vehicle.engine.drag_torque_nm.x(),
                    vehicle.engine.drag_torque_nm.y(),
                    inside_mps * rpm_per_mps,
                );
                ForcePiece {
                    upper_speed_mps,
                    effective_mass_kg: braking.effective_mass_kg,
                    constant_force_n: torque_at_zero_nm * wheel_force_per_nm,
                    quadratic_n_s2_per_m2: vehicle.air_drag_constant(),
                    // The auxiliary load on the engine, P_aux / omega at the engine, is
                    // P_aux / (V eta) at the wheels whatever the gear.
                    power_w: vehicle.engine_auxiliary_power_w() / transmission.efficiency,
                    linear_n_s_per_m: torque_per_rpm * rpm_per_mps * wheel_force_per_nm,
                    mode: ProfileMode::Coast,
                }
            }
        });
        Retardation::new(vehicle, vehicle.body.mass_kg, pieces, TaylorOrder::Third)
    }
}

/// The straight line `y = intercept + slope x` of the piecewise-linear, end-clamped curve
/// through (`xs`, `ys`) around `x`.
fn linear_segment(xs: &[f64], ys: &[f64], x: f64) -> (f64, f64) {
    let last = xs.len() - 1;
    if x <= xs[0] {
        return (ys[0], 0.0);
    }
    if x >= xs[last] {
        return (ys[last], 0.0);
    }
    let upper = xs.partition_point(|&knot| knot <= x);
    let slope = (ys[upper] - ys[upper - 1]) / (xs[upper] - xs[upper - 1]);
    (ys[upper - 1] - slope * xs[upper - 1], slope)
}

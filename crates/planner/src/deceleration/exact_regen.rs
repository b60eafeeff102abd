//! Hybrid regenerative coasting with the electric machine's real characteristic.

use rtdas_horizon::units::rpm_to_rad_per_s;
use rtdas_vehicle::{GearInUse, Vehicle};

use super::{pieces_between, ForcePiece, Retardation, TaylorOrder};
use crate::mode::ProfileMode;

/// Regenerative coasting at the machine's full braking capability: the largest force the
/// machine can give at each speed in the gear that gives the most
/// ([`Vehicle::regenerative_braking`]: torque-limited below the machine's corner speed in
/// first gear, power-limited above it; transmission losses count),
/// plus air drag and the road, with the engine declutched. The integration caps the net
/// deceleration at the vehicle's maximum (1.5 m/s^2 by default): a real controller then
/// asks for less than the full regeneration, as the seed's regenerative braking demand
/// (eq. 5.20) does.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ExactRegen;

impl ExactRegen {
    /// The retarding characteristic, `None` for a conventional vehicle.
    pub fn retardation(self, vehicle: &Vehicle) -> Option<Retardation> {
        let machine = vehicle.electric_machine()?;
        let radius_m = vehicle.body.wheel_radius_m;
        let transmission = &vehicle.transmission;
        let mut breakpoints_mps = Vec::with_capacity(2 * transmission.gear_ratios.len());
        for index in 0..transmission.gear_ratios.len() {
            let total_ratio = transmission.total_ratio(index);
            breakpoints_mps.push(machine.corner_speed_rad_per_s() * radius_m / total_ratio);
            breakpoints_mps.push(rpm_to_rad_per_s(machine.max_speed_rpm) * radius_m / total_ratio);
        }
        let pieces = pieces_between(breakpoints_mps, |inside_mps, upper_speed_mps| {
            // `regenerative_braking` is Some for every speed of a hybrid.
            let braking = vehicle.regenerative_braking(inside_mps);
            let (gear, effective_mass_kg) = braking.map_or(
                (
                    GearInUse {
                        index: 0,
                        total_ratio: transmission.total_ratio(0),
                    },
                    vehicle.effective_mass_kg(),
                ),
                |braking| (braking.gear, braking.effective_mass_kg),
            );
            let machine_speed_rad_per_s = inside_mps / radius_m * gear.total_ratio;
            let (constant_force_n, power_w) = if !machine
                .within_speed_range(machine_speed_rad_per_s)
            {
                (0.0, 0.0)
            } else if machine_speed_rad_per_s < machine.corner_speed_rad_per_s() {
                (
                    machine.max_torque_nm * gear.total_ratio / (radius_m * transmission.efficiency),
                    0.0,
                )
            } else {
                (0.0, machine.max_power_w / transmission.efficiency)
            };
            ForcePiece {
                upper_speed_mps,
                effective_mass_kg,
                constant_force_n,
                quadratic_n_s2_per_m2: vehicle.air_drag_constant(),
                power_w,
                linear_n_s_per_m: 0.0,
                mode: ProfileMode::Regen,
            }
        });
        Some(Retardation::new(
            vehicle,
            vehicle.body.mass_kg,
            pieces,
            TaylorOrder::Fourth,
        ))
    }
}

//! FASTSim-conventions mode: a time-based cycle driven exactly (backward-facing), with the
//! road loads and the conventional powertrain of FASTSim 3.1 (NREL), for cross-checking
//! rtdas's physics against a peer (`shared/reference/fastsim-parity.md`).
//!
//! Per step `i` of duration `dt` (FASTSim's conventions, re-derived independently):
//!
//! * mean speed `vbar = (v_i + v_{i-1}) / 2`;
//! * `P_drag = 0.5 rho Cd A vbar^3` with `rho` = [`FASTSIM_AIR_DENSITY_KG_M3`];
//! * `P_roll = m g Crr cos(atan(grade_i)) vbar` with `g` = [`FASTSIM_GRAVITY_MPS2`];
//! * `P_accel = m (v_i^2 - v_{i-1}^2) / (2 dt)`;
//! * `P_wheel_inertia = 0.5 J n (v_i^2 - v_{i-1}^2) / (r^2 dt)`;
//! * `P_ascent = g grade_i m vbar` (small angle);
//! * `P_tractive` is their sum; the positive and negative wheel energies are its positive
//!   and negative parts times `dt`;
//! * engine output `P_out = max(P_tractive, 0) / eta_trans + P_aux` (no fuel cut-off, no
//!   stop-start: at zero demand the engine still supplies `P_aux`);
//! * fuel power `P_out / eta(P_out / P_max)`, `eta` linear in the vehicle's
//!   power-fraction efficiency curve.
//!
//! Only the file's physical figures are used (mass, Cd, A, Crr, wheels, engine power,
//! transmission efficiency, auxiliary load, the efficiency curve); its air density is
//! replaced by FASTSim's. Gears, engine speeds and drag torque play no part.

use rtdas_vehicle::{Curve, FuelModel, Vehicle};
use serde::Serialize;
use thiserror::Error;

use crate::cycle::TimeCycle;
use crate::fuel_figures::FuelFigures;

/// The air density FASTSim 3.1 computes with, kg/m^3 (it reports 1.2).
pub const FASTSIM_AIR_DENSITY_KG_M3: f64 = 1.1728477;
/// FASTSim's gravitational acceleration, m/s^2.
pub const FASTSIM_GRAVITY_MPS2: f64 = 9.8;

/// Why a vehicle cannot be run with FASTSim's conventions.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum FastSimError {
    /// The engine's fuel model is not FASTSim's efficiency over power fraction.
    #[error(
        "vehicle {vehicle:?}: FASTSim conventions need engine.fuel_model.model = \"power_fraction\" (efficiency over the fraction of maximum power); this vehicle has {model:?}"
    )]
    FuelModel {
        /// Vehicle name.
        vehicle: String,
        /// The model it has.
        model: &'static str,
    },
}

/// What a FASTSim-conventions run reports (energies in J, over the whole cycle).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct FastSimReport {
    /// Distance, m (the sum of `vbar dt`).
    pub distance_m: f64,
    /// Cycle duration, s.
    pub time_s: f64,
    /// Fuel, in several units (`fuel_j` is FASTSim's fuel energy).
    #[serde(flatten)]
    pub fuel: FuelFigures,
    /// Positive part of the tractive energy at the wheels, J.
    pub positive_wheel_energy_j: f64,
    /// Negative part of the tractive energy at the wheels, J (negative or zero).
    pub negative_wheel_energy_j: f64,
    /// Energy lost to air drag, J.
    pub drag_energy_j: f64,
    /// Energy lost to rolling resistance, J.
    pub rolling_energy_j: f64,
    /// Net energy into climbing (negative downhill), J.
    pub ascent_energy_j: f64,
    /// Net kinetic energy of the vehicle mass plus wheel inertia gained (0 when the cycle
    /// ends at its start speed), J.
    pub kinetic_energy_change_j: f64,
    /// Engine output energy including auxiliaries, J.
    pub engine_output_energy_j: f64,
    /// Energy drawn by the auxiliary load, J.
    pub auxiliary_energy_j: f64,
    /// Steps whose engine output exceeds the engine's maximum power (FASTSim would miss the
    /// trace there; this mode still drives it and clamps the efficiency to its last point).
    pub power_limited_steps: usize,
}

/// The per-step quantities of the FASTSim conventions, precomputed for one vehicle.
#[derive(Debug, Clone, PartialEq)]
pub struct FastSimVehicle {
    mass_kg: f64,
    drag_constant: f64,
    rolling_coefficient: f64,
    wheel_inertia_factor: f64,
    transmission_efficiency: f64,
    auxiliary_power_w: f64,
    max_power_w: f64,
    efficiency: Curve,
    fuel: rtdas_vehicle::Fuel,
}

impl FastSimVehicle {
    /// FASTSim's view of `vehicle`.
    pub fn new(vehicle: &Vehicle) -> Result<Self, FastSimError> {
        let FuelModel::PowerFraction { efficiency } = &vehicle.engine.fuel_model else {
            return Err(FastSimError::FuelModel {
                vehicle: vehicle.name.clone(),
                model: "willans",
            });
        };
        let body = &vehicle.body;
        Ok(FastSimVehicle {
            mass_kg: body.mass_kg,
            drag_constant: 0.5
                * FASTSIM_AIR_DENSITY_KG_M3
                * body.drag_coefficient
                * body.frontal_area_m2,
            rolling_coefficient: body.rolling_resistance_coefficient,
            wheel_inertia_factor: 0.5 * body.wheel_inertia_kg_m2 * f64::from(body.wheel_count)
                / (body.wheel_radius_m * body.wheel_radius_m),
            transmission_efficiency: vehicle.transmission.efficiency,
            auxiliary_power_w: vehicle.auxiliary_power_w,
            max_power_w: vehicle.engine.max_power_w,
            efficiency: efficiency.clone(),
            fuel: vehicle.engine.fuel.clone(),
        })
    }

    /// Drives `cycle` with FASTSim's conventions.
    pub fn run(&self, cycle: &TimeCycle) -> FastSimReport {
        let (time_s, speed_mps, grade) = (cycle.time_s(), cycle.speed_mps(), cycle.grade());
        let g = FASTSIM_GRAVITY_MPS2;
        let m = self.mass_kg;
        let mut report = FastSimReport {
            time_s: cycle.duration_s(),
            ..FastSimReport::default()
        };
        let mut fuel_j = 0.0;
        for i in 1..cycle.len() {
            let dt = time_s[i] - time_s[i - 1];
            let (v0, v1) = (speed_mps[i - 1], speed_mps[i]);
            let vbar = 0.5 * (v0 + v1);
            let dv2 = v1 * v1 - v0 * v0;
            let drag_w = self.drag_constant * vbar * vbar * vbar;
            let rolling_w = m * g * self.rolling_coefficient * grade[i].atan().cos() * vbar;
            let accel_w = m * dv2 / (2.0 * dt);
            let inertia_w = self.wheel_inertia_factor * dv2 / dt;
            let ascent_w = g * grade[i] * m * vbar;
            let tractive_w = drag_w + rolling_w + accel_w + inertia_w + ascent_w;
            let output_w =
                tractive_w.max(0.0) / self.transmission_efficiency + self.auxiliary_power_w;
            if output_w > self.max_power_w {
                report.power_limited_steps += 1;
            }
            let efficiency = self.efficiency.eval(output_w / self.max_power_w);
            fuel_j += output_w / efficiency * dt;
            report.distance_m += vbar * dt;
            report.drag_energy_j += drag_w * dt;
            report.rolling_energy_j += rolling_w * dt;
            report.ascent_energy_j += ascent_w * dt;
            report.kinetic_energy_change_j += (accel_w + inertia_w) * dt;
            if tractive_w > 0.0 {
                report.positive_wheel_energy_j += tractive_w * dt;
            } else {
                report.negative_wheel_energy_j += tractive_w * dt;
            }
            report.engine_output_energy_j += output_w * dt;
            report.auxiliary_energy_j += self.auxiliary_power_w * dt;
        }
        report.fuel = FuelFigures::new(fuel_j, &self.fuel, report.distance_m);
        report
    }
}

//! What a simulation adds up over a run, and the report made from it.

use rtdas_vehicle::Fuel;
use serde::Serialize;

use crate::fuel_figures::FuelFigures;

/// Running sums over the steps of a simulation (energies in J, times in s).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Totals {
    /// Simulated time, s.
    pub time_s: f64,
    /// Distance driven, m.
    pub distance_m: f64,
    /// Fuel energy, J.
    pub fuel_j: f64,
    /// Positive part of the work of the wheels on the car (powertrain force less friction
    /// brakes, times distance), J.
    pub positive_wheel_energy_j: f64,
    /// Negative part of it, J (negative or zero).
    pub negative_wheel_energy_j: f64,
    /// Energy lost to air drag, J.
    pub drag_energy_j: f64,
    /// Energy lost to rolling resistance, J.
    pub rolling_energy_j: f64,
    /// Net energy into climbing, J.
    pub ascent_energy_j: f64,
    /// Energy dissipated in the friction brakes, J.
    pub friction_brake_energy_j: f64,
    /// Energy lost in gearbox and clutch, J.
    pub driveline_loss_j: f64,
    /// Time with the clutch open and the engine idling, s.
    pub idle_time_s: f64,
    /// Time in gear with fuel cut off, s.
    pub fuel_cut_time_s: f64,
    /// Time with the friction brakes applied while moving, s.
    pub braking_time_s: f64,
    /// Gear changes.
    pub gear_shifts: usize,
    /// Largest deceleration over a step, m/s^2 (positive).
    pub max_deceleration_mps2: f64,
    /// Sum of squared differences between the driver's target and the speed reached, for
    /// the RMS tracking error, (m/s)^2.
    pub speed_error_sq_sum: f64,
    /// Largest difference between target and reached speed, m/s.
    pub max_speed_error_mps: f64,
    /// Steps with a target speed.
    pub tracked_steps: usize,
    /// Steps simulated.
    pub steps: usize,
}

/// A simulation's results (energies J, times s, distances m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SimulationReport {
    /// Distance driven, m.
    pub distance_m: f64,
    /// Trip time, s.
    pub time_s: f64,
    /// Fuel, in several units.
    #[serde(flatten)]
    pub fuel: FuelFigures,
    /// See [`Totals::positive_wheel_energy_j`].
    pub positive_wheel_energy_j: f64,
    /// See [`Totals::negative_wheel_energy_j`].
    pub negative_wheel_energy_j: f64,
    /// Air drag, J.
    pub drag_energy_j: f64,
    /// Rolling resistance, J.
    pub rolling_energy_j: f64,
    /// Climbing, J.
    pub ascent_energy_j: f64,
    /// Friction brakes, J.
    pub friction_brake_energy_j: f64,
    /// Gearbox and clutch losses, J.
    pub driveline_loss_j: f64,
    /// Engine idling with the clutch open, s.
    pub idle_time_s: f64,
    /// In gear with fuel cut off, s.
    pub fuel_cut_time_s: f64,
    /// Braking while moving, s.
    pub braking_time_s: f64,
    /// Gear changes.
    pub gear_shifts: usize,
    /// Largest deceleration, m/s^2.
    pub max_deceleration_mps2: f64,
    /// RMS of target minus reached speed, m/s.
    pub rms_speed_error_mps: f64,
    /// Largest |target - reached speed|, m/s.
    pub max_speed_error_mps: f64,
    /// Steps simulated.
    pub steps: usize,
}

impl Totals {
    /// The report of these totals for a vehicle burning `fuel`.
    pub fn report(&self, fuel: &Fuel) -> SimulationReport {
        SimulationReport {
            distance_m: self.distance_m,
            time_s: self.time_s,
            fuel: FuelFigures::new(self.fuel_j, fuel, self.distance_m),
            positive_wheel_energy_j: self.positive_wheel_energy_j,
            negative_wheel_energy_j: self.negative_wheel_energy_j,
            drag_energy_j: self.drag_energy_j,
            rolling_energy_j: self.rolling_energy_j,
            ascent_energy_j: self.ascent_energy_j,
            friction_brake_energy_j: self.friction_brake_energy_j,
            driveline_loss_j: self.driveline_loss_j,
            idle_time_s: self.idle_time_s,
            fuel_cut_time_s: self.fuel_cut_time_s,
            braking_time_s: self.braking_time_s,
            gear_shifts: self.gear_shifts,
            max_deceleration_mps2: self.max_deceleration_mps2,
            rms_speed_error_mps: if self.tracked_steps > 0 {
                (self.speed_error_sq_sum / self.tracked_steps as f64).sqrt()
            } else {
                0.0
            },
            max_speed_error_mps: self.max_speed_error_mps,
            steps: self.steps,
        }
    }
}

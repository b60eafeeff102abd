//! What a simulation adds up over a run, and the report made from it.

use rtdas_vehicle::Fuel;
use serde::Serialize;

use crate::fuel_figures::FuelFigures;
use crate::hybrid::ElectricalStep;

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
    /// Time with the engine stopped (a hybrid's engine stop-start), s.
    pub engine_off_time_s: f64,
    /// Energy out of the battery terminals, J (at or above 0).
    pub battery_discharged_j: f64,
    /// Energy into the battery terminals, J (at or above 0).
    pub battery_charged_j: f64,
    /// Net chemical energy taken out of the battery, J (negative: stored).
    pub chemical_energy_j: f64,
    /// Electrical energy the machine delivered while braking, J.
    pub regenerated_energy_j: f64,
    /// Shaft work of the machine motoring, J (at or above 0).
    pub machine_motoring_j: f64,
    /// Shaft work of the machine generating, J (at or above 0).
    pub machine_generating_j: f64,
    /// Braking force of regeneration times distance, J: the wheels' share of braking the
    /// machine took from the friction brakes.
    pub regenerative_braking_energy_j: f64,
    /// State of charge at the start (`None`: conventional car).
    pub initial_state_of_charge: Option<f64>,
    /// State of charge after the last step.
    pub final_state_of_charge: Option<f64>,
}

impl Totals {
    /// Adds a step's electrical side `electrical` and the state of charge after it
    /// (nothing for a conventional car, whose state of charge is `None`).
    #[inline]
    pub fn add_electrical(&mut self, electrical: &ElectricalStep, state_of_charge: Option<f64>) {
        if state_of_charge.is_none() {
            return;
        }
        self.final_state_of_charge = state_of_charge;
        if electrical.terminal_j >= 0.0 {
            self.battery_discharged_j += electrical.terminal_j;
        } else {
            self.battery_charged_j -= electrical.terminal_j;
        }
        self.chemical_energy_j += electrical.chemical_j;
        self.regenerated_energy_j += electrical.regenerated_j;
        if electrical.machine_shaft_j >= 0.0 {
            self.machine_motoring_j += electrical.machine_shaft_j;
        } else {
            self.machine_generating_j -= electrical.machine_shaft_j;
        }
    }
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
    /// Engine stopped (a hybrid), s.
    pub engine_off_time_s: f64,
    /// Energy out of the battery terminals less energy into them, J (machine and
    /// auxiliaries; 0 for a conventional car).
    pub electrical_energy_j: f64,
    /// Energy into the battery terminals, J.
    pub battery_charged_j: f64,
    /// Electrical energy the machine delivered while braking (regenerative braking), J.
    pub regenerated_energy_j: f64,
    /// Braking the machine took from the friction brakes, at the wheels, J.
    pub regenerative_braking_energy_j: f64,
    /// Net chemical energy taken out of the battery, J: `(SOC_0 - SOC_1) C`.
    pub battery_chemical_energy_j: f64,
    /// State of charge at the start (`null` for a conventional car).
    pub initial_state_of_charge: Option<f64>,
    /// State of charge at the end.
    pub final_state_of_charge: Option<f64>,
    /// Fuel corrected for the change in state of charge, J: the fuel plus the chemical
    /// energy the battery lost times the fuel that recharging it would cost (see
    /// `docs/validation.md`); equal to the fuel for a conventional car.
    pub soc_corrected_fuel_j: f64,
    /// The same per distance, L/100 km.
    pub soc_corrected_fuel_l_per_100km: f64,
}

impl SimulationReport {
    /// Sets the state-of-charge correction: `chemical_energy_j` taken out of the battery,
    /// `fuel_per_chemical_j` of fuel per joule of it.
    pub fn correct_for_state_of_charge(
        &mut self,
        chemical_energy_j: f64,
        fuel_per_chemical_j: f64,
        fuel: &Fuel,
    ) {
        self.soc_corrected_fuel_j = self.fuel.fuel_j + chemical_energy_j * fuel_per_chemical_j;
        self.soc_corrected_fuel_l_per_100km =
            FuelFigures::new(self.soc_corrected_fuel_j, fuel, self.distance_m).fuel_l_per_100km;
    }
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
            engine_off_time_s: self.engine_off_time_s,
            electrical_energy_j: self.battery_discharged_j - self.battery_charged_j,
            battery_charged_j: self.battery_charged_j,
            regenerated_energy_j: self.regenerated_energy_j,
            regenerative_braking_energy_j: self.regenerative_braking_energy_j,
            battery_chemical_energy_j: self.chemical_energy_j,
            initial_state_of_charge: self.initial_state_of_charge,
            final_state_of_charge: self.final_state_of_charge,
            soc_corrected_fuel_j: self.fuel_j,
            soc_corrected_fuel_l_per_100km: FuelFigures::new(self.fuel_j, fuel, self.distance_m)
                .fuel_l_per_100km,
        }
    }
}

//! The time series of a run, one sample per step, for plots, CSV traces and the per-event
//! comparison of two runs.

use serde::Serialize;

use crate::simulation::StepRecord;
use crate::totals::Totals;

/// The state at the end of one step, with the running totals that plots accumulate.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TraceSample {
    /// Time since the start, s.
    pub time_s: f64,
    /// Position along the road, m.
    pub position_m: f64,
    /// Speed, m/s.
    pub speed_mps: f64,
    /// Mean acceleration over the step that ended here, m/s^2.
    pub acceleration_mps2: f64,
    /// Accelerator pedal over the step, [0, 1].
    pub accelerator: f64,
    /// Brake pedal over the step, [0, 1].
    pub brake: f64,
    /// Gear index over the step (0 = first).
    pub gear: usize,
    /// Fuel burnt since the start, J.
    pub fuel_j: f64,
    /// Friction brake energy since the start, J.
    pub friction_brake_energy_j: f64,
    /// A hybrid's battery state of charge at the end of the step (`None`: conventional).
    pub state_of_charge: Option<f64>,
    /// Mean power at the battery terminals over the step, W (positive: discharging; 0 for
    /// a conventional car).
    pub battery_power_w: f64,
    /// Regenerative braking force at the wheels over the step, N (0 for a conventional
    /// car).
    pub regen_force_n: f64,
    /// Machine torque at the gearbox input, Nm (negative: generating).
    pub machine_torque_nm: f64,
    /// Whether the engine ran over the step.
    pub engine_on: bool,
}

impl TraceSample {
    /// The sample at the start of a run: standing (or at `speed_mps`) at 0 m, nothing used.
    pub fn start(speed_mps: f64) -> Self {
        TraceSample {
            time_s: 0.0,
            position_m: 0.0,
            speed_mps,
            acceleration_mps2: 0.0,
            accelerator: 0.0,
            brake: 0.0,
            gear: 0,
            fuel_j: 0.0,
            friction_brake_energy_j: 0.0,
            state_of_charge: None,
            battery_power_w: 0.0,
            regen_force_n: 0.0,
            machine_torque_nm: 0.0,
            engine_on: false,
        }
    }

    /// The sample after `record`, with the totals the simulation holds after it.
    pub fn after(record: &StepRecord, totals: &Totals) -> Self {
        TraceSample {
            time_s: record.end.time_s,
            position_m: record.end.position_m,
            speed_mps: record.end.speed_mps,
            acceleration_mps2: record.acceleration_mps2,
            accelerator: record.pedals.accelerator,
            brake: record.pedals.brake,
            gear: record.powertrain.gear,
            fuel_j: totals.fuel_j,
            friction_brake_energy_j: totals.summed.friction_brake_energy_j,
            state_of_charge: record.state_of_charge,
            battery_power_w: record.electrical.terminal_j
                / (record.end.time_s - record.start.time_s),
            regen_force_n: record.powertrain.regen_force_n,
            machine_torque_nm: record.powertrain.machine_torque_nm,
            engine_on: record.powertrain.engine_on,
        }
    }
}

/// One run's samples in time order (positions never decrease).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Trace {
    /// The samples, the start first.
    pub samples: Vec<TraceSample>,
}

impl Trace {
    /// Time and fuel when the car first reaches `offset_m` (linear within the step).
    pub fn time_and_fuel_at(&self, offset_m: f64) -> (f64, f64) {
        let samples = &self.samples;
        let Some(first) = samples.first() else {
            return (0.0, 0.0);
        };
        let index = samples.partition_point(|sample| sample.position_m < offset_m);
        if index == 0 {
            return (first.time_s, first.fuel_j);
        }
        let Some(after) = samples.get(index) else {
            let last = samples[samples.len() - 1];
            return (last.time_s, last.fuel_j);
        };
        let before = samples[index - 1];
        let fraction = if after.position_m > before.position_m {
            (offset_m - before.position_m) / (after.position_m - before.position_m)
        } else {
            1.0
        };
        (
            before.time_s + fraction * (after.time_s - before.time_s),
            before.fuel_j + fraction * (after.fuel_j - before.fuel_j),
        )
    }

    /// Speed at a critical point, m/s: the lowest mean step speed from `tolerance_m` before
    /// it up to the step that crosses it (0 for a car that stood there).
    pub fn arrival_speed_mps(&self, offset_m: f64, tolerance_m: f64) -> f64 {
        let samples = &self.samples;
        let from_m = offset_m - tolerance_m;
        let first = samples
            .partition_point(|sample| sample.position_m < from_m)
            .max(1);
        let mut lowest = f64::INFINITY;
        for index in first..samples.len() {
            let (before, after) = (samples[index - 1], samples[index]);
            if after.time_s > before.time_s {
                lowest = lowest
                    .min((after.position_m - before.position_m) / (after.time_s - before.time_s));
            }
            if after.position_m >= offset_m {
                break;
            }
        }
        if lowest.is_finite() {
            lowest
        } else {
            0.0
        }
    }
}

//! The whole vehicle and the longitudinal forces the planner and simulator need.

use rtdas_horizon::units::rpm_to_rad_per_s;

use crate::body::Body;
use crate::electric_machine::{Battery, ElectricMachine};
use crate::engine::Engine;
use crate::transmission::{GearInUse, Transmission};

/// Default cap on the net deceleration of any advised manoeuvre, m/s^2 (the seed's 1.5).
pub const DEFAULT_MAX_DECELERATION_MPS2: f64 = 1.5;
/// Default ambient air density, kg/m^3.
pub const DEFAULT_AIR_DENSITY_KG_M3: f64 = 1.2;

/// The powertrain architecture.
#[derive(Debug, Clone, PartialEq)]
pub enum Powertrain {
    /// Combustion engine only (ICE).
    Conventional,
    /// Parallel hybrid: an electric machine on the gearbox input, between clutch and
    /// gearbox, that drives and regenerates through the selected gear.
    ParallelHybrid {
        /// The motor/generator.
        electric_machine: ElectricMachine,
        /// The traction battery.
        battery: Battery,
    },
}

/// A validated vehicle. Built by the file loader ([`crate::Vehicle::from_toml_str`]) or in
/// code; every quantity is SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    /// Human-readable name.
    pub name: String,
    /// Mass, aerodynamics, tyres.
    pub body: Body,
    /// Gearbox and final drive.
    pub transmission: Transmission,
    /// Combustion engine.
    pub engine: Engine,
    /// Conventional or parallel hybrid.
    pub powertrain: Powertrain,
    /// Electrical auxiliary load (lights, controllers, climate), W.
    pub auxiliary_power_w: f64,
    /// Cap on the net deceleration of advised manoeuvres, m/s^2 (default 1.5).
    pub max_deceleration_mps2: f64,
    /// Ambient air density, kg/m^3 (default 1.2).
    pub air_density_kg_m3: f64,
}

/// Engine braking while coasting in gear with fuel cut off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EngineBraking {
    /// The gear held.
    pub gear: GearInUse,
    /// Braking force at the wheels, N (positive, opposing motion).
    pub force_n: f64,
    /// Effective mass in that gear (vehicle, wheels, engine and, for a hybrid, the
    /// electric machine reflected through the gear), kg.
    pub effective_mass_kg: f64,
}

/// The largest regenerative braking force available at a speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RegenerativeBraking {
    /// The gear the electric machine brakes through.
    pub gear: GearInUse,
    /// Largest braking force at the wheels, N (torque or power limited, through the gear).
    pub max_force_n: f64,
    /// Effective mass with the engine declutched (vehicle, wheels, electric machine), kg.
    pub effective_mass_kg: f64,
}

impl Vehicle {
    /// Air drag constant `C_AD = 0.5 rho Cd A`, N s^2/m^2 (seed eq. 5.22).
    pub fn air_drag_constant(&self) -> f64 {
        0.5 * self.air_density_kg_m3 * self.body.drag_coefficient * self.body.frontal_area_m2
    }

    /// Effective mass with the clutch open (neutral coasting), kg: vehicle mass plus the
    /// wheels' inertia. For a parallel hybrid the machine sits behind the clutch but is
    /// disengaged with the gearbox in neutral, so it does not count either.
    pub fn effective_mass_kg(&self) -> f64 {
        self.body.mass_kg + self.body.wheel_inertia_mass_kg()
    }

    /// The auxiliary load the engine drives, W: all of it in a conventional car (the
    /// alternator turns with the engine), none in a hybrid (its traction battery feeds the
    /// auxiliaries through a DC/DC converter).
    pub fn engine_auxiliary_power_w(&self) -> f64 {
        match self.powertrain {
            Powertrain::Conventional => self.auxiliary_power_w,
            Powertrain::ParallelHybrid { .. } => 0.0,
        }
    }

    /// The electric machine, if this is a hybrid.
    pub fn electric_machine(&self) -> Option<&ElectricMachine> {
        match &self.powertrain {
            Powertrain::Conventional => None,
            Powertrain::ParallelHybrid {
                electric_machine, ..
            } => Some(electric_machine),
        }
    }

    fn machine_reflected_mass_kg(&self, gear: GearInUse) -> f64 {
        self.electric_machine().map_or(0.0, |machine| {
            self.body
                .reflected_mass_kg(machine.inertia_kg_m2, gear.total_ratio)
        })
    }

    /// Engine braking when coasting in gear with fuel cut off at `speed_mps`: the engine's
    /// motoring torque at the coasting gear's engine speed plus the auxiliary load it still
    /// drives ([`Vehicle::engine_auxiliary_power_w`] / omega: the alternator turns with the
    /// engine whether it burns fuel or not), through the gear, with the transmission losses added (the wheels drive the
    /// engine). `None` below the speed at which first gear reaches the downshift speed: the
    /// clutch opens there.
    pub fn engine_braking(&self, speed_mps: f64) -> Option<EngineBraking> {
        let radius_m = self.body.wheel_radius_m;
        let gear = self.transmission.coasting_gear(speed_mps, radius_m)?;
        let engine_speed_rpm = self
            .transmission
            .input_speed_rpm(gear.index, speed_mps, radius_m);
        let torque_nm = self.engine.drag_torque_at_nm(engine_speed_rpm)
            + self.engine_auxiliary_power_w() / rpm_to_rad_per_s(engine_speed_rpm);
        let force_n = torque_nm * gear.total_ratio / (radius_m * self.transmission.efficiency);
        let effective_mass_kg = self.effective_mass_kg()
            + self
                .body
                .reflected_mass_kg(self.engine.inertia_kg_m2, gear.total_ratio)
            + self.machine_reflected_mass_kg(gear);
        Some(EngineBraking {
            gear,
            force_n,
            effective_mass_kg,
        })
    }

    /// The largest regenerative braking force at `speed_mps` for a hybrid, `None` for a
    /// conventional vehicle.
    ///
    /// The engine is declutched and the transmission selects the gear in which the machine
    /// brakes hardest without exceeding its maximum speed: below the machine's corner speed
    /// the lowest gear (torque-limited, seed eq. 5.14), above it the power limit
    /// `P_max / V` (eq. 5.15) in whichever gear keeps the machine above its corner speed,
    /// the highest such gear on ties (least reflected inertia). Unlike the seed's eq. 5.14
    /// the transmission losses count: the wheels must supply them, so the braking force at
    /// the wheels is the machine's divided by the efficiency. Zero when even top gear would
    /// over-speed the machine.
    pub fn regenerative_braking(&self, speed_mps: f64) -> Option<RegenerativeBraking> {
        let machine = self.electric_machine()?;
        let radius_m = self.body.wheel_radius_m;
        let efficiency = self.transmission.efficiency;
        let top = self.transmission.gear_ratios.len() - 1;
        let mut best = (
            GearInUse {
                index: top,
                total_ratio: self.transmission.total_ratio(top),
            },
            0.0_f64,
        );
        for index in (0..=top).rev() {
            let total_ratio = self.transmission.total_ratio(index);
            let machine_speed_rad_per_s = speed_mps / radius_m * total_ratio;
            if !machine.within_speed_range(machine_speed_rad_per_s) {
                continue;
            }
            let force_n = machine.max_torque_at_nm(machine_speed_rad_per_s) * total_ratio
                / (radius_m * efficiency);
            // Strictly more force (beyond rounding) is needed to prefer a lower gear.
            if force_n > best.1 * (1.0 + 1e-9) {
                best = (GearInUse { index, total_ratio }, force_n);
            }
        }
        let (gear, max_force_n) = best;
        let effective_mass_kg = self.effective_mass_kg() + self.machine_reflected_mass_kg(gear);
        Some(RegenerativeBraking {
            gear,
            max_force_n,
            effective_mass_kg,
        })
    }
}

//! The planner's options shared by `plan`, `advise`, `dashboard` and `adasis encode`: driver
//! style and deceleration model choices, and the vehicle + planner they build.

use std::path::Path;

use anyhow::{Context, Result};
use clap::Args;
use rtdas_planner::{DecelerationModelKind, Planner};
use rtdas_vehicle::Vehicle;

use crate::cli::{CoastModeArg, RegenModelArg};
use crate::load;

/// Driver style and deceleration model of a plan (flattened into the commands that plan).
///
/// The vehicle file stays each command's own argument: it is required by some, has a
/// default or an alternative in others.
#[derive(Debug, Args)]
pub struct PlannerOptions {
    /// Driver style: eco, normal, sporty, or a style TOML file (comfort thresholds, and the
    /// reaction time by which advice leads each release point).
    #[arg(long, value_name = "STYLE", default_value = "normal")]
    pub style: String,
    /// Hybrids: regenerative deceleration model.
    #[arg(long, value_enum, default_value = "exact")]
    pub regen_model: RegenModelArg,
    /// Conventional cars: how the car coasts with the pedal released.
    #[arg(long, value_enum, default_value = "neutral")]
    pub coast_mode: CoastModeArg,
}

impl PlannerOptions {
    /// The vehicle of `vehicle_path` and its planner with these options: the style (a
    /// built-in name or a file), the coasting mode for a conventional car, the regeneration
    /// model for a hybrid.
    pub fn vehicle_and_planner(&self, vehicle_path: &Path) -> Result<(Vehicle, Planner)> {
        let vehicle = load::vehicle(vehicle_path)?;
        let style = load::style(&self.style)?;
        let model = DecelerationModelKind::for_vehicle(
            &vehicle,
            self.coast_mode.into(),
            self.regen_model.into(),
        );
        let planner = Planner::new(&vehicle, style, model)
            .context("cannot plan with this vehicle and style")?;
        Ok((vehicle, planner))
    }
}

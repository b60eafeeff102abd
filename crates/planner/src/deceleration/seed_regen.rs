//! The seed's hybrid model: a constant force `F_const` on the plain mass (eqs. 5.21-5.29).

use rtdas_vehicle::seed_regen::SeedRegenConstants;
use rtdas_vehicle::Vehicle;

use super::{ForcePiece, Retardation, TaylorOrder};
use crate::mode::ProfileMode;

/// The seed's model exactly: air drag and regeneration merged into `F_const` (the minimum
/// of `C_AD V^2 + C_P / V` over 0-180 km/h), rolling and slope on the plain mass, so the
/// deceleration is constant per segment (eq. 5.29) and the backward step is eq. 5.30.
/// The 1.5 m/s^2 cap is applied by the integration like for every model.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SeedRegen;

impl SeedRegen {
    /// The retarding characteristic, `None` for a conventional vehicle.
    pub fn retardation(self, vehicle: &Vehicle) -> Option<Retardation> {
        let constants = SeedRegenConstants::for_vehicle(vehicle)?;
        let piece = ForcePiece {
            upper_speed_mps: f64::INFINITY,
            effective_mass_kg: constants.mass_kg,
            constant_force_n: constants.const_force_n,
            quadratic_n_s2_per_m2: 0.0,
            power_w: 0.0,
            linear_n_s_per_m: 0.0,
            mode: ProfileMode::Regen,
        };
        Some(Retardation::new(
            vehicle,
            constants.mass_kg,
            vec![piece],
            // (Closed form throughout: no Taylor step.)
            TaylorOrder::Fourth,
        ))
    }
}

//! ICE neutral coasting: clutch open, the engine idles, only road loads slow the car.

use rtdas_vehicle::Vehicle;

use super::{ForcePiece, Retardation, TaylorOrder};
use crate::mode::ProfileMode;

/// Neutral coasting: `m_eff V dV/ds = -(f m g cos a + m g sin a) - C_AD V^2`, with the
/// wheels' inertia in `m_eff`. With `u = V^2` this is linear in `u` and solved exactly
/// per constant-slope stretch.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NeutralCoasting;

impl NeutralCoasting {
    /// The single piece of neutral coasting for `vehicle`.
    pub fn piece(vehicle: &Vehicle) -> ForcePiece {
        ForcePiece {
            upper_speed_mps: f64::INFINITY,
            effective_mass_kg: vehicle.effective_mass_kg(),
            constant_force_n: 0.0,
            quadratic_n_s2_per_m2: vehicle.air_drag_constant(),
            power_w: 0.0,
            linear_n_s_per_m: 0.0,
            mode: ProfileMode::Coast,
        }
    }

    /// The retarding characteristic.
    pub fn retardation(self, vehicle: &Vehicle) -> Retardation {
        Retardation::new(
            vehicle,
            vehicle.body.mass_kg,
            vec![Self::piece(vehicle)],
            // (Closed form throughout: no Taylor step.)
            TaylorOrder::Fourth,
        )
    }
}

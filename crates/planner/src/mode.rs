//! The label of each profile stretch.

use serde::{Deserialize, Serialize};

/// What the car does on a stretch of the profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProfileMode {
    /// Driving at the speed the driver would drive anyway (the envelope).
    Cruise,
    /// Gas pedal released, no brakes: neutral coasting or in-gear coasting with fuel
    /// cut-off.
    Coast,
    /// Gas pedal released, the hybrid's electric machine regenerates.
    Regen,
    /// Friction brakes at the comfortable rate: coasting alone cannot slow the car enough.
    Brake,
}

impl ProfileMode {
    /// The snake_case name used in output.
    pub fn name(self) -> &'static str {
        match self {
            ProfileMode::Cruise => "cruise",
            ProfileMode::Coast => "coast",
            ProfileMode::Regen => "regen",
            ProfileMode::Brake => "brake",
        }
    }
}

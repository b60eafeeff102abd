//! Fuel in the units people compare: grams, litres, L/100 km, CO2, and FASTSim's miles per
//! gallon of gasoline equivalent.

use rtdas_vehicle::Fuel;
use serde::Serialize;

/// FASTSim's energy content of a US gallon of gasoline equivalent, J (33.7 kWh).
pub const GALLON_GASOLINE_EQUIVALENT_J: f64 = 33.7 * 3.6e6;
/// Metres in a statute mile.
pub const METRES_PER_MILE: f64 = 1609.344;

/// Fuel burnt over a trip, in several units.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct FuelFigures {
    /// Fuel energy (lower heating value), J.
    pub fuel_j: f64,
    /// Fuel mass, g.
    pub fuel_g: f64,
    /// Fuel volume, L.
    pub fuel_l: f64,
    /// Fuel volume per distance, L/100 km (0 when the trip has no distance).
    pub fuel_l_per_100km: f64,
    /// CO2 emitted, g.
    pub co2_g: f64,
    /// Miles per US gallon of gasoline equivalent (33.7 kWh), FASTSim's unit (0 when no
    /// fuel was burnt).
    pub mpgge: f64,
}

impl FuelFigures {
    /// The figures of `fuel_j` of `fuel` burnt over `distance_m`.
    pub fn new(fuel_j: f64, fuel: &Fuel, distance_m: f64) -> Self {
        let fuel_kg = fuel_j / fuel.lower_heating_value_j_per_kg;
        let fuel_l = fuel_kg / fuel.density_kg_per_l;
        FuelFigures {
            fuel_j,
            fuel_g: fuel_kg * 1000.0,
            fuel_l,
            fuel_l_per_100km: if distance_m > 0.0 {
                fuel_l / (distance_m / 100_000.0)
            } else {
                0.0
            },
            co2_g: fuel_kg * fuel.co2_kg_per_kg * 1000.0,
            mpgge: if fuel_j > 0.0 {
                (distance_m / METRES_PER_MILE) / (fuel_j / GALLON_GASOLINE_EQUIVALENT_J)
            } else {
                0.0
            },
        }
    }
}

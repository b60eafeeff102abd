//! One row per route x vehicle: the figures the report's summary table, the terminal table
//! and `rtdas demo --format json` show, or why there are none.

use std::collections::BTreeMap;

use rtdas_simulator::{Comparison, SimulationReport};
use serde::Serialize;
use serde_json::Value;

use crate::input::Report;

/// Words that mark a run report's figure as one of the electrical side of a hybrid
/// (electric machine, battery, regeneration); the summary shows every such figure the
/// simulator reports.
pub const ELECTRICAL_FIGURE_WORDS: [&str; 4] = ["electric", "regen", "battery", "motor"];

/// A figure of both runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BothRuns {
    /// Without advice.
    pub baseline: f64,
    /// With advice.
    pub rtdas: f64,
}

/// The figures of one comparison.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SummaryFigures {
    /// Fuel per distance, L/100 km.
    pub fuel_l_per_100km: BothRuns,
    /// Fuel mass, g.
    pub fuel_g: BothRuns,
    /// Fuel saved, percent of the baseline's.
    pub savings_percent: f64,
    /// Extra trip time with advice, s.
    pub time_loss_s: f64,
    /// Release points given as advice and followed.
    pub advices: usize,
    /// Energy dissipated in the friction brakes, J.
    pub friction_brake_energy_j: BothRuns,
    /// Largest deceleration of the RTDAS run, m/s^2.
    pub rtdas_max_deceleration_mps2: f64,
    /// Largest deceleration while following advice, m/s^2.
    pub advised_max_deceleration_mps2: f64,
    /// The electrical figures of the run reports (names with one of
    /// [`ELECTRICAL_FIGURE_WORDS`]), by name; empty for a conventional car.
    pub electrical: BTreeMap<String, BothRuns>,
}

/// One route x vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SummaryRow {
    /// The route's name.
    pub route: String,
    /// The vehicle's name.
    pub vehicle: String,
    /// The vehicle file.
    pub vehicle_file: String,
    /// The figures, when both runs were made.
    pub figures: Option<SummaryFigures>,
    /// Why there are none, otherwise.
    pub error: Option<String>,
}

impl SummaryRow {
    /// The short name of the vehicle for tables: its file's stem (`ice-compact`), or its
    /// name when the file has none.
    pub fn vehicle_label(&self) -> &str {
        let file_name = self
            .vehicle_file
            .rsplit(['/', '\\'])
            .next()
            .unwrap_or_default();
        match file_name.strip_suffix(".toml").unwrap_or(file_name) {
            "" => &self.vehicle,
            stem => stem,
        }
    }
}

/// The electrical figures of both run reports (see [`ELECTRICAL_FIGURE_WORDS`]).
fn electrical_figures(
    baseline: &SimulationReport,
    rtdas: &SimulationReport,
) -> BTreeMap<String, BothRuns> {
    match (serde_json::to_value(baseline), serde_json::to_value(rtdas)) {
        (Ok(baseline), Ok(rtdas)) => electrical_fields(&baseline, &rtdas),
        _ => BTreeMap::new(),
    }
}

/// The numeric fields of two serialised run reports whose names have one of
/// [`ELECTRICAL_FIGURE_WORDS`], by name.
fn electrical_fields(baseline: &Value, rtdas: &Value) -> BTreeMap<String, BothRuns> {
    let Some(fields) = baseline.as_object() else {
        return BTreeMap::new();
    };
    fields
        .iter()
        .filter(|(name, _)| {
            ELECTRICAL_FIGURE_WORDS
                .iter()
                .any(|word| name.contains(word))
        })
        .filter_map(|(name, value)| {
            Some((
                name.clone(),
                BothRuns {
                    baseline: value.as_f64()?,
                    rtdas: rtdas.get(name)?.as_f64()?,
                },
            ))
        })
        .collect()
}

impl SummaryFigures {
    /// The figures of a comparison.
    pub fn of(comparison: &Comparison) -> Self {
        let (baseline, rtdas) = (&comparison.baseline, &comparison.rtdas);
        let both = |figure: fn(&SimulationReport) -> f64| BothRuns {
            baseline: figure(baseline),
            rtdas: figure(rtdas),
        };
        SummaryFigures {
            fuel_l_per_100km: both(|report| report.fuel.fuel_l_per_100km),
            fuel_g: both(|report| report.fuel.fuel_g),
            savings_percent: comparison.savings_percent,
            time_loss_s: comparison.time_loss_s,
            advices: comparison.advices,
            friction_brake_energy_j: both(|report| report.friction_brake_energy_j),
            rtdas_max_deceleration_mps2: rtdas.max_deceleration_mps2,
            advised_max_deceleration_mps2: comparison.advised_max_deceleration_mps2,
            electrical: electrical_figures(baseline, rtdas),
        }
    }
}

/// The rows of a report, route by route, vehicle by vehicle.
pub fn summary_rows(report: &Report) -> Vec<SummaryRow> {
    report
        .routes
        .iter()
        .flat_map(|route| {
            route.runs.iter().map(|run| {
                let (figures, error) = match &run.comparison {
                    Ok(comparison) => (Some(SummaryFigures::of(comparison)), None),
                    Err(error) => (None, Some(error.clone())),
                };
                SummaryRow {
                    route: route.name.clone(),
                    vehicle: run.vehicle_name.clone(),
                    vehicle_file: run.vehicle_file.clone(),
                    figures,
                    error,
                }
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use serde_json::json;

    use super::{electrical_fields, BothRuns};

    #[test]
    fn a_conventional_report_has_no_electrical_figures() {
        let report = json!({"fuel_j": 1.0e8, "fuel_g": 2300.0, "friction_brake_energy_j": 1.2e7, "gear_shifts": 40});
        assert!(electrical_fields(&report, &report).is_empty());
    }

    #[test]
    fn a_hybrids_electrical_figures_are_picked_by_name() {
        let baseline = json!({"fuel_j": 1.0e8, "regenerated_energy_j": 2.0e6,
                              "electric_machine_energy_j": 3.0e6, "battery_final_soc": 0.55,
                              "motor_mode": "blended"});
        let rtdas = json!({"fuel_j": 0.9e8, "regenerated_energy_j": 2.5e6,
                           "electric_machine_energy_j": 3.5e6, "battery_final_soc": 0.57});
        let fields = electrical_fields(&baseline, &rtdas);
        let names: Vec<&str> = fields.keys().map(String::as_str).collect();
        // Text values are not figures; names in order.
        assert_eq!(
            names,
            [
                "battery_final_soc",
                "electric_machine_energy_j",
                "regenerated_energy_j"
            ]
        );
        assert_eq!(
            fields["regenerated_energy_j"],
            BothRuns {
                baseline: 2.0e6,
                rtdas: 2.5e6
            }
        );
    }
}

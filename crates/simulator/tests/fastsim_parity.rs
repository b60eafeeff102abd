//! FASTSim 3.1 parity: the 2012 Ford Fusion on UDDS and HWFET with FASTSim's conventions
//! matches every figure of `shared/reference/fastsim-parity.md` within 0.1 %.

mod support;

use rtdas_simulator::{CycleLayout, FastSimError, FastSimReport, FastSimVehicle, TimeCycle};
use rtdas_vehicle::Vehicle;

use support::{repo_file, vehicle};

fn fusion() -> Vehicle {
    vehicle("fastsim-2012-ford-fusion")
}

fn cycle(name: &str) -> TimeCycle {
    let (cycle, layout) = TimeCycle::from_csv_str(&repo_file(&format!("data/cycles/{name}.csv")))
        .expect("shipped cycle");
    assert_eq!(layout, CycleLayout::FastSim);
    cycle
}

/// One column of the parity table, as measured with the PyPI package fastsim 3.1.0.
struct Row {
    cycle: &'static str,
    distance_m: f64,
    drag_mj: f64,
    rolling_mj: f64,
    positive_mj: f64,
    negative_mj: f64,
    fuel_mj: f64,
    mpgge: f64,
    l_per_100km: f64,
}

const TABLE: [Row; 2] = [
    Row {
        cycle: "udds",
        distance_m: 11990.433,
        drag_mj: 1.28394,
        rolling_mj: 1.35249,
        positive_mj: 5.2831,
        negative_mj: -2.6466,
        fuel_mj: 26.29193,
        mpgge: 34.38,
        l_per_100km: 6.842,
    },
    Row {
        cycle: "hwfet",
        distance_m: 16506.817,
        drag_mj: 4.17243,
        rolling_mj: 1.86192,
        positive_mj: 6.8232,
        negative_mj: -0.7888,
        fuel_mj: 26.48765,
        mpgge: 46.98,
        l_per_100km: 5.007,
    },
];

fn check(name: &str, figure: &str, measured: f64, expected: f64) {
    let relative = (measured - expected).abs() / expected.abs();
    assert!(
        relative <= 1e-3,
        "{name} {figure}: rtdas {measured}, FASTSim {expected}, off by {:.4} %",
        relative * 100.0
    );
}

#[test]
fn fusion_matches_fastsim_on_udds_and_hwfet() {
    let vehicle = FastSimVehicle::new(&fusion()).expect("power-fraction fuel model");
    for row in TABLE {
        let name = row.cycle;
        let report: FastSimReport = vehicle.run(&cycle(name));
        check(name, "distance", report.distance_m, row.distance_m);
        check(name, "drag energy", report.drag_energy_j / 1e6, row.drag_mj);
        check(
            name,
            "rolling energy",
            report.rolling_energy_j / 1e6,
            row.rolling_mj,
        );
        check(
            name,
            "positive wheel energy",
            report.positive_wheel_energy_j / 1e6,
            row.positive_mj,
        );
        check(
            name,
            "negative wheel energy",
            report.negative_wheel_energy_j / 1e6,
            row.negative_mj,
        );
        check(name, "fuel energy", report.fuel.fuel_j / 1e6, row.fuel_mj);
        check(name, "mpgge", report.fuel.mpgge, row.mpgge);
        check(
            name,
            "L/100 km",
            report.fuel.fuel_l_per_100km,
            row.l_per_100km,
        );
        assert_eq!(
            report.power_limited_steps, 0,
            "{name}: the Fusion never runs out of power"
        );
        // The energy balance closes: wheel work = kinetic change + drag + rolling + ascent.
        let balance_j = report.positive_wheel_energy_j + report.negative_wheel_energy_j
            - (report.kinetic_energy_change_j
                + report.drag_energy_j
                + report.rolling_energy_j
                + report.ascent_energy_j);
        assert!(
            balance_j.abs() < 1e-6 * report.positive_wheel_energy_j,
            "{name}: balance {balance_j} J"
        );
    }
}

#[test]
fn fastsim_mode_needs_a_power_fraction_engine() {
    let golf = vehicle("ice-compact");
    let error = FastSimVehicle::new(&golf).expect_err("Willans engine");
    assert!(matches!(error, FastSimError::FuelModel { .. }));
    assert!(error.to_string().contains("power_fraction"), "{error}");
}

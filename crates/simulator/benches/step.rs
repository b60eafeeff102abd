//! Simulated steps per second: the ICE model and the parallel hybrid (engine, machine,
//! battery, energy management) driven over UDDS by the PID driver (time-based replay), at
//! 0.1 s and 1 s steps, and the FASTSim-conventions pass for comparison.
//!
//! `cargo bench -p rtdas-simulator --bench step`; criterion reports elements (steps) per
//! second.

#![allow(missing_docs)] // criterion's macros generate undocumented items

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rtdas_horizon::Horizon;
use rtdas_simulator::{
    cycle_horizon, CycleReplay, FastSimVehicle, PidDriver, PidGains, Road, Simulation,
    SimulationSettings, TimeCycle,
};

#[path = "../tests/support/mod.rs"]
mod support;

use support::{cycle, vehicle};

fn bench_group(
    c: &mut Criterion,
    group_name: &str,
    cases: &[(&str, f64)],
    cycle: &TimeCycle,
    horizon: &Horizon,
) {
    let mut group = c.benchmark_group(group_name);
    for &(vehicle_name, dt) in cases {
        let vehicle = vehicle(vehicle_name);
        let settings = SimulationSettings {
            time_step_s: dt,
            ..SimulationSettings::default()
        };
        let steps = (cycle.duration_s() / dt).round() as u64;
        group.throughput(Throughput::Elements(steps));
        group.bench_function(format!("{vehicle_name}/dt_{dt}_s"), |b| {
            b.iter(|| {
                let driver = PidDriver::new(CycleReplay::new(cycle), PidGains::default());
                let mut simulation =
                    Simulation::new(&vehicle, Road::new(horizon), driver, settings)
                        .expect("settings");
                for _ in 0..steps {
                    black_box(simulation.step());
                }
                black_box(simulation.report())
            })
        });
    }
    group.finish();
}

fn bench_steps(c: &mut Criterion) {
    let cycle = cycle("udds");
    let horizon = cycle_horizon(&cycle, 1000.0).expect("road");
    for (group_name, cases) in [
        (
            "ice_udds_replay",
            &[
                ("ice-compact", 0.1),
                ("ice-compact", 1.0),
                ("fastsim-2012-ford-fusion", 1.0),
            ][..],
        ),
        (
            "hybrid_udds_replay",
            &[("hybrid-thesis", 0.1), ("hybrid-thesis", 1.0)][..],
        ),
    ] {
        bench_group(c, group_name, cases, &cycle, &horizon);
    }
    let fusion = vehicle("fastsim-2012-ford-fusion");
    let fastsim = FastSimVehicle::new(&fusion).expect("power fraction");
    let mut group = c.benchmark_group("fastsim_conventions");
    group.throughput(Throughput::Elements(cycle.len() as u64 - 1));
    group.bench_function("fusion/udds", |b| {
        b.iter(|| black_box(fastsim.run(black_box(&cycle))))
    });
    group.finish();
}

criterion_group!(benches, bench_steps);
criterion_main!(benches);

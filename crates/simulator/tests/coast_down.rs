//! Oracle: a coast-down in neutral from 120 km/h on a flat road against the closed-form
//! solution of `m_eff dv/dt = -(c + q v^2)` (`c = f m g`, `q = 0.5 rho Cd A`):
//! `v(t) = sqrt(c/q) tan(theta0 - k t)`, `k = sqrt(c q) / m_eff`,
//! `theta0 = atan(v0 sqrt(q/c))`, `x(t) = (m_eff / q) ln(cos(theta0 - k t) / cos(theta0))`,
//! standstill at `t = theta0 / k`.

use std::path::PathBuf;

use rtdas_horizon::units::STANDARD_GRAVITY_MPS2;
use rtdas_horizon::{Horizon, Segment};
use rtdas_simulator::{CoastDown, Road, Simulation, SimulationSettings};
use rtdas_vehicle::Vehicle;

fn vehicle(name: &str) -> Vehicle {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../vehicles")
        .join(name);
    Vehicle::from_toml_str(&std::fs::read_to_string(&path).expect("shipped vehicle"))
        .expect("valid")
}

struct Analytic {
    c_n: f64,
    q: f64,
    mass_kg: f64,
    theta0: f64,
    k_per_s: f64,
}

impl Analytic {
    fn new(vehicle: &Vehicle, v0_mps: f64) -> Self {
        let c_n = vehicle.body.rolling_resistance_coefficient
            * vehicle.body.mass_kg
            * STANDARD_GRAVITY_MPS2;
        let q = vehicle.air_drag_constant();
        let mass_kg = vehicle.effective_mass_kg();
        Analytic {
            c_n,
            q,
            mass_kg,
            theta0: (v0_mps * (q / c_n).sqrt()).atan(),
            k_per_s: (c_n * q).sqrt() / mass_kg,
        }
    }
    fn stop_time_s(&self) -> f64 {
        self.theta0 / self.k_per_s
    }
    fn speed_mps(&self, t: f64) -> f64 {
        (self.c_n / self.q).sqrt() * (self.theta0 - self.k_per_s * t).max(0.0).tan()
    }
    fn distance_m(&self, t: f64) -> f64 {
        let angle = (self.theta0 - self.k_per_s * t.min(self.stop_time_s())).cos();
        self.mass_kg / self.q * (angle / self.theta0.cos()).ln()
    }
}

/// Largest speed and distance errors of a coast to standstill at time step `dt`, and the
/// simulated and analytic stopping times.
fn coast(vehicle: &Vehicle, dt: f64) -> (f64, f64, f64, f64) {
    let v0_mps = 120.0 / 3.6;
    let horizon = Horizon::new(vec![Segment::straight(20_000.0)], vec![]).expect("flat road");
    let settings = SimulationSettings {
        time_step_s: dt,
        initial_speed_mps: v0_mps,
        ..SimulationSettings::default()
    };
    let mut simulation = Simulation::new(
        vehicle,
        Road::new(&horizon),
        CoastDown { end_speed_mps: 0.0 },
        settings,
    )
    .expect("settings");
    let analytic = Analytic::new(vehicle, v0_mps);
    let (mut speed_error, mut distance_error) = (0.0_f64, 0.0_f64);
    while !simulation.finished() {
        let record = simulation.step();
        let t = record.end.time_s;
        speed_error = speed_error.max((record.end.speed_mps - analytic.speed_mps(t)).abs());
        distance_error = distance_error.max((record.end.position_m - analytic.distance_m(t)).abs());
        assert_eq!(
            record.powertrain.wheel_force_n, 0.0,
            "neutral: no engine force"
        );
    }
    (
        speed_error,
        distance_error,
        simulation.state().time_s,
        analytic.stop_time_s(),
    )
}

#[test]
fn neutral_coast_down_from_120_kmh_matches_the_closed_form() {
    for name in ["ice-compact.toml", "fastsim-2012-ford-fusion.toml"] {
        let vehicle = vehicle(name);
        let (speed_error, distance_error, stop_s, analytic_stop_s) = coast(&vehicle, 0.1);
        println!("{name}: dt 0.1 s, max |v - v_exact| {speed_error:.3e} m/s, max |x - x_exact| {distance_error:.3e} m, stop {stop_s:.1} s (exact {analytic_stop_s:.3} s)");
        // Tolerances (measured 1.9e-6 m/s and 0.5 mm for the Golf): speed 0.02 mm/s, distance
        // 5 mm over a coast of about 2.8 km,
        // and the standstill within one step of the exact time.
        assert!(speed_error < 2e-5, "{name}: {speed_error}");
        assert!(distance_error < 5e-3, "{name}: {distance_error}");
        assert!(
            (stop_s - analytic_stop_s).abs() <= 0.1 + 1e-9,
            "{name}: {stop_s} vs {analytic_stop_s}"
        );
    }
}

#[test]
fn the_integration_is_second_order() {
    // Heun's method: ten times the step, about a hundred times the error.
    let vehicle = vehicle("ice-compact.toml");
    let (fine, _, _, _) = coast(&vehicle, 0.1);
    let (coarse, _, _, _) = coast(&vehicle, 1.0);
    let ratio = coarse / fine;
    println!("speed error dt 1.0 s {coarse:.3e}, dt 0.1 s {fine:.3e}, ratio {ratio:.1}");
    assert!((30.0..300.0).contains(&ratio), "ratio {ratio}");
}

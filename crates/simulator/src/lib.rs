//! The rtdas validation simulator (seed chapter 6): drive cycles, a FASTSim-conventions
//! cross-check, and a forward longitudinal simulation of a vehicle with its powertrain and
//! a driver model on a distance-indexed road.
//!
//! Sans-IO: cycles are parsed from text the caller has read; time is the simulation's own
//! state, advanced by a fixed step.
//!
//! * [`TimeCycle`] ([`cycle`], [`cycle_csv`]): time-based cycles (UDDS, HWFET, WLTC, a
//!   recorded GPS speed log split into trips: [`CycleFile`], [`cycle_trips`],
//!   [`wall_clock`]) and their conversion to a [`DistanceTrace`].
//! * [`fastsim`]: FASTSim 3.1's conventions, to reproduce its figures.
//! * [`Simulation`] ([`simulation`]): the forward simulation, with an ICE powertrain
//!   ([`ice`], [`engine_model`], [`gearbox`]) on a [`Road`] ([`road`]), driven by a
//!   [`Driver`] ([`driver`]): the seed's [`PidDriver`] following a [`SpeedTarget`]
//!   ([`speed_target`]: time-based replay, distance-based trace); the baseline human-like
//!   driver from the horizon ([`baseline`]); RTDAS mode ([`rtdas_driver`]) with advice
//!   behind the [`Advisor`] trait ([`advisor`]; for now from a planner plan); both runs
//!   compared with [`compare`] ([`comparison`]).

pub mod advisor;
pub mod baseline;
pub mod battery;
pub mod charge_balance;
pub mod coast_down;
pub mod comparison;
pub mod cycle;
pub mod cycle_comparison;
pub mod cycle_csv;
pub mod cycle_error;
pub mod cycle_trips;
pub mod distance_trace;
pub mod driver;
pub mod electric_drive;
pub mod energy_management;
pub mod engine_model;
pub mod fastsim;
pub mod fuel_figures;
pub mod gearbox;
pub mod hybrid;
pub mod ice;
pub mod powertrain;
pub mod road;
pub mod rtdas_driver;
pub mod simulation;
pub mod slow_downs;
pub mod speed_target;
pub mod totals;
pub mod trace;
pub mod wall_clock;

pub use crate::advisor::{Advice, Advisor, PlanAdvisor};
pub use crate::baseline::{human_trace, HumanDriverSettings};
pub use crate::battery::BatteryState;
pub use crate::charge_balance::ChargeBalance;
pub use crate::coast_down::CoastDown;
pub use crate::comparison::{
    baseline_run, compare, compare_on, planner, Comparison, ComparisonError, ComparisonEvent,
    ComparisonSettings,
};
pub use crate::cycle::{CycleSample, TimeCycle};
pub use crate::cycle_comparison::{compare_cycle, CycleRoad, DEFAULT_MIN_SLOW_DOWN_MPS};
pub use crate::cycle_csv::{CycleLayout, MPS_PER_MPH};
pub use crate::cycle_error::{CycleError, CycleLocation, CycleProblem};
pub use crate::cycle_trips::{
    CycleFile, CycleTrip, TripChoice, TripSummary, DEFAULT_TRIP_GAP_S, TRIP_JOIN_S,
};
pub use crate::distance_trace::{DistanceTrace, TraceError, TraceStop};
pub use crate::driver::{Driver, DriverView, Pedals, PidDriver, PidGains, SpeedTarget, Target};
pub use crate::electric_drive::ElectricDrive;
pub use crate::energy_management::{EnergyManagement, SplitLimits, TorqueSplit};
pub use crate::fastsim::{FastSimError, FastSimReport, FastSimVehicle};
pub use crate::fuel_figures::FuelFigures;
pub use crate::hybrid::{ElectricalStep, HybridPowertrain};
pub use crate::powertrain::PowertrainModel;
pub use crate::road::{cycle_horizon, Road, RoadLoads, RoadPoint};
pub use crate::rtdas_driver::{RtdasDriver, RtdasSettings};
pub use crate::simulation::{
    MotionState, SettingsError, Simulation, SimulationSettings, StepRecord,
};
pub use crate::speed_target::{CycleReplay, StopSettings, TraceFollower};
pub use crate::totals::{SimulationReport, Totals};
pub use crate::trace::{Trace, TraceSample};
pub use crate::wall_clock::WallClock;

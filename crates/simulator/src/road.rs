//! The road as the simulation sees it: slope along distance, from a horizon, and the road
//! loads on the vehicle (seed eqs. 5.17-5.19).

use rtdas_horizon::units::STANDARD_GRAVITY_MPS2;
use rtdas_horizon::{Horizon, HorizonError, Segment};
use rtdas_vehicle::Vehicle;

use crate::cycle::TimeCycle;

/// Slope of the road at a position.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadPoint {
    /// Sine of the road angle (uphill positive).
    pub sin_alpha: f64,
    /// Cosine of the road angle.
    pub cos_alpha: f64,
}

/// A distance-indexed road: a horizon's segments, looked up with a forward-moving cursor.
#[derive(Debug, Clone, Copy)]
pub struct Road<'h> {
    horizon: &'h Horizon,
}

impl<'h> Road<'h> {
    /// The road of `horizon`.
    pub fn new(horizon: &'h Horizon) -> Self {
        Road { horizon }
    }

    /// The horizon.
    pub fn horizon(&self) -> &'h Horizon {
        self.horizon
    }

    /// Length, m.
    pub fn length_m(&self) -> f64 {
        self.horizon.length_m()
    }

    /// The slope at `offset_m` (clamped to the road). `hint` is the segment found last
    /// (start with 0); moving forwards it is found in constant time.
    pub fn at(&self, offset_m: f64, hint: &mut usize) -> RoadPoint {
        let boundaries = self.horizon.boundaries_m();
        let last = self.horizon.segments().len() - 1;
        let mut index = (*hint).min(last);
        if boundaries[index] > offset_m {
            index = self.horizon.segment_index_at(offset_m);
        }
        while index < last && boundaries[index + 1] <= offset_m {
            index += 1;
        }
        *hint = index;
        let [sin_alpha, cos_alpha] = self.horizon.slope_sin_cos()[index];
        RoadPoint {
            sin_alpha,
            cos_alpha,
        }
    }
}

/// The road a time-based cycle describes: one segment per sample step that moves the car,
/// with the step's grade (FASTSim's convention: step `i` has grade `i`), merged where the
/// grade does not change, plus `run_out_m` of level road beyond the end (so that a
/// simulated car that overshoots the cycle's distance stays on the road).
pub fn cycle_horizon(cycle: &TimeCycle, run_out_m: f64) -> Result<Horizon, HorizonError> {
    let (time_s, speed_mps, grade) = (cycle.time_s(), cycle.speed_mps(), cycle.grade());
    let mut segments: Vec<Segment> = Vec::new();
    for i in 1..cycle.len() {
        let length_m = 0.5 * (speed_mps[i] + speed_mps[i - 1]) * (time_s[i] - time_s[i - 1]);
        if length_m <= 0.0 {
            continue;
        }
        let slope_percent = grade[i] * 100.0;
        match segments.last_mut() {
            Some(last) if last.slope_percent == slope_percent => last.length_m += length_m,
            _ => segments.push(Segment::straight(length_m).with_slope_percent(slope_percent)),
        }
    }
    if run_out_m > 0.0 {
        match segments.last_mut() {
            Some(last) if last.slope_percent == 0.0 => last.length_m += run_out_m,
            _ => segments.push(Segment::straight(run_out_m)),
        }
    }
    Horizon::new(segments, Vec::new())
}

/// Road loads on a vehicle: air drag `C_AD v^2` (eq. 5.19), rolling resistance
/// `f m g cos(alpha)` (eq. 5.17) and slope `m g sin(alpha)` (eq. 5.18), with standard
/// gravity and the vehicle's air density.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoadLoads {
    /// `0.5 rho Cd A`, N s^2/m^2.
    pub drag_constant: f64,
    /// `f m g`, N.
    pub rolling_force_n: f64,
    /// `m g`, N.
    pub weight_n: f64,
}

impl RoadLoads {
    /// The road loads of `vehicle`.
    pub fn of(vehicle: &Vehicle) -> Self {
        let weight_n = vehicle.body.mass_kg * STANDARD_GRAVITY_MPS2;
        RoadLoads {
            drag_constant: vehicle.air_drag_constant(),
            rolling_force_n: vehicle.body.rolling_resistance_coefficient * weight_n,
            weight_n,
        }
    }

    /// Air drag at `speed_mps`, N.
    pub fn drag_n(&self, speed_mps: f64) -> f64 {
        self.drag_constant * speed_mps * speed_mps
    }

    /// Rolling resistance on `road`, N (while moving).
    pub fn rolling_n(&self, road: RoadPoint) -> f64 {
        self.rolling_force_n * road.cos_alpha
    }

    /// Slope force on `road`, N (positive uphill).
    pub fn grade_n(&self, road: RoadPoint) -> f64 {
        self.weight_n * road.sin_alpha
    }

    /// All road loads at `speed_mps` on `road`, N.
    pub fn total_n(&self, speed_mps: f64, road: RoadPoint) -> f64 {
        self.drag_n(speed_mps) + self.rolling_n(road) + self.grade_n(road)
    }
}

//! The driver: what they perceive each step, the pedals they work, and the seed's PID
//! driver that follows a desired speed ("the PID controller of the Driver Model uses speed
//! from recorded drive cycle, defined for the current vehicle position, and current
//! vehicle speed to control acceleration and deceleration", seed ch. 6).

/// What the driver perceives at the start of a step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriverView {
    /// Simulation time, s.
    pub time_s: f64,
    /// Position along the road, m.
    pub position_m: f64,
    /// Vehicle speed, m/s.
    pub speed_mps: f64,
    /// Length of the step, s.
    pub time_step_s: f64,
    /// Wheel force with the accelerator released in the gear engaged, N (negative:
    /// engine braking; 0 with the clutch open).
    pub released_force_n: f64,
    /// Wheel force at full accelerator, N.
    pub full_force_n: f64,
    /// Friction brake force at full brake pedal, N.
    pub max_brake_force_n: f64,
    /// Road loads (drag, rolling, slope) at the current speed and position, N.
    pub road_load_n: f64,
    /// Effective mass of the vehicle in the gear engaged, kg.
    pub mass_kg: f64,
    /// Effective mass with the clutch open (neutral), kg.
    pub neutral_mass_kg: f64,
    /// Whether the brake pedal regenerates first (a hybrid: the pedal is a deceleration
    /// demand, the machine serves what it can, the friction brakes the rest).
    pub regenerates: bool,
}

/// The driver's controls for one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pedals {
    /// Accelerator, 0 (released) to 1 (floor).
    pub accelerator: f64,
    /// Friction brake, 0 to 1 (full brake force).
    pub brake: f64,
    /// Gearbox in neutral (clutch open, engine idling).
    pub neutral: bool,
    /// The speed the driver aims at this step, m/s (for records; `None` if none).
    pub target_speed_mps: Option<f64>,
}

/// A driver: pedals from what is perceived.
pub trait Driver {
    /// The pedals for this step.
    fn pedals(&mut self, view: &DriverView) -> Pedals;
    /// Whether the drive is over (the trace or cycle is done).
    fn finished(&self, view: &DriverView) -> bool;
    /// Told after [`Driver::pedals`] when another controller (RTDAS mode) worked the pedals
    /// instead this step: a controller resets its integral so that it does not wind up
    /// on errors it could not act on.
    fn overridden(&mut self) {}
}

/// A desired speed and its rate of change, as a [`SpeedTarget`] gives it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// Speed to hold now, m/s (0 with `hold`: stand still).
    pub speed_mps: f64,
    /// Its rate of change along the vehicle's motion, m/s^2 (the feed-forward term).
    pub acceleration_mps2: f64,
    /// Stand still with the brake held (waiting at a stop).
    pub hold: bool,
}

/// Where the desired speed comes from: a distance-based trace, a time-based cycle, ...
pub trait SpeedTarget {
    /// The target for this step.
    fn target(&mut self, view: &DriverView) -> Target;
    /// Whether the target is exhausted (end of trace or cycle reached).
    fn finished(&self, view: &DriverView) -> bool;
}

/// Gains of the PID driver, on the speed error `e = v_target - v`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PidGains {
    /// Acceleration per unit speed error, 1/s.
    pub proportional_per_s: f64,
    /// Acceleration per unit integrated speed error, 1/s^2.
    pub integral_per_s2: f64,
    /// Acceleration per unit rate of speed error, dimensionless.
    pub derivative: f64,
}

impl Default for PidGains {
    /// A driver that closes a speed error with a time constant of about 1 s and no
    /// overshoot on the cycles tested: 1.0 1/s, 0.1 1/s^2, no derivative term.
    fn default() -> Self {
        PidGains {
            proportional_per_s: 1.0,
            integral_per_s2: 0.1,
            derivative: 0.0,
        }
    }
}

/// The seed's PID driver: commands the acceleration `a_ff + Kp e + Ki int(e) + Kd de/dt`
/// towards its [`SpeedTarget`], turns it into a wheel force with the road loads it feels
/// (`m a + F_road`), and works the pedals for that force: the accelerator between the
/// released and the full-load force, the brake below the released force. It never presses
/// the accelerator while the target is zero, and the integral does not wind up while a
/// pedal is at its stop.
#[derive(Debug, Clone, PartialEq)]
pub struct PidDriver<T> {
    /// Where the desired speed comes from.
    pub target: T,
    /// Controller gains.
    pub gains: PidGains,
    integral_m: f64,
    previous_error_mps: Option<f64>,
}

impl<T: SpeedTarget> PidDriver<T> {
    /// A driver following `target` with `gains`.
    pub fn new(target: T, gains: PidGains) -> Self {
        PidDriver {
            target,
            gains,
            integral_m: 0.0,
            previous_error_mps: None,
        }
    }
}

impl<T: SpeedTarget> Driver for PidDriver<T> {
    fn pedals(&mut self, view: &DriverView) -> Pedals {
        let target = self.target.target(view);
        if target.hold {
            self.integral_m = 0.0;
            self.previous_error_mps = None;
            return Pedals {
                accelerator: 0.0,
                brake: 1.0,
                neutral: false,
                target_speed_mps: Some(0.0),
            };
        }
        let dt = view.time_step_s;
        let error_mps = target.speed_mps - view.speed_mps;
        let derivative_mps2 = self
            .previous_error_mps
            .map_or(0.0, |previous| (error_mps - previous) / dt);
        self.previous_error_mps = Some(error_mps);
        let gains = self.gains;
        let acceleration_mps2 = target.acceleration_mps2
            + gains.proportional_per_s * error_mps
            + gains.integral_per_s2 * self.integral_m
            + gains.derivative * derivative_mps2;
        let force_n = view.mass_kg * acceleration_mps2 + view.road_load_n;
        let stopping = target.speed_mps <= 0.0;
        let (accelerator, brake) = if force_n >= view.released_force_n && !stopping {
            let span_n = view.full_force_n - view.released_force_n;
            let accelerator = if span_n > 0.0 {
                ((force_n - view.released_force_n) / span_n).min(1.0)
            } else {
                1.0
            };
            (accelerator, 0.0)
        } else {
            let brake =
                ((view.released_force_n - force_n) / view.max_brake_force_n).clamp(0.0, 1.0);
            (0.0, brake)
        };
        if accelerator < 1.0 && brake < 1.0 {
            self.integral_m += error_mps * dt;
        }
        Pedals {
            accelerator,
            brake,
            neutral: false,
            target_speed_mps: Some(target.speed_mps),
        }
    }

    fn finished(&self, view: &DriverView) -> bool {
        self.target.finished(view)
    }

    fn overridden(&mut self) {
        self.integral_m = 0.0;
        self.previous_error_mps = None;
    }
}

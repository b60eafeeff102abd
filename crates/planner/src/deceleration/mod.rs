//! Deceleration models: how fast the vehicle slows with the gas pedal released.
//!
//! Each model is a type that turns a [`Vehicle`] into a [`Retardation`]: the retarding
//! force as a function of speed, in pieces on which it has the form
//!
//! ```text
//! F(V) = constant_force_n + quadratic_n_s2_per_m2 V^2 + power_w / V + linear_n_s_per_m V
//! ```
//!
//! acting on an effective mass, plus the rolling and slope force of the road. The
//! backward integration ([`crate::integrate`]) solves the motion equation exactly on pieces
//! without the `1/V` and `V` terms (neutral coasting, the seed's constant force, torque-
//! limited regeneration) and with Taylor steps on the others, of the order the model
//! declares (`TaylorOrder`, crate-internal).
//!
//! | model | type | pieces |
//! |---|---|---|
//! | ICE, clutch open | [`NeutralCoasting`] | one: air drag on the wheels' effective mass |
//! | ICE, in gear, fuel cut off | [`InGearCoasting`] | per gear and drag-torque interval; neutral below first gear |
//! | hybrid, seed eqs. 5.14-5.29 | [`SeedRegen`] | one: `F_const` on the plain mass |
//! | hybrid, machine characteristic | [`ExactRegen`] | per gear: torque-limited, power-limited, over-speed |

mod exact_regen;
mod in_gear_coasting;
mod neutral_coasting;
mod seed_regen;

use rtdas_horizon::units::STANDARD_GRAVITY_MPS2;
use rtdas_vehicle::Vehicle;
use serde::{Deserialize, Serialize};
use thiserror::Error;

pub use self::exact_regen::ExactRegen;
pub use self::in_gear_coasting::InGearCoasting;
pub use self::neutral_coasting::NeutralCoasting;
pub use self::seed_regen::SeedRegen;
use crate::mode::ProfileMode;

/// One speed interval of a retarding-force characteristic, valid for speeds below
/// `upper_speed_mps` (and at or above the previous piece's upper speed).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForcePiece {
    /// Upper end of the interval, m/s (exclusive; `f64::INFINITY` for the last piece).
    pub upper_speed_mps: f64,
    /// Mass to accelerate, including rotating parts coupled on this piece, kg.
    pub effective_mass_kg: f64,
    /// Speed-independent retarding force, N.
    pub constant_force_n: f64,
    /// Coefficient of V^2 (air drag), N s^2/m^2.
    pub quadratic_n_s2_per_m2: f64,
    /// Power-limited force `power_w / V`, W.
    pub power_w: f64,
    /// Coefficient of V (engine friction rising with speed), N s/m.
    pub linear_n_s_per_m: f64,
    /// Label of stretches on this piece.
    pub mode: ProfileMode,
}

impl ForcePiece {
    /// Retarding force of the vehicle (not the road) at `speed_mps`, N.
    pub fn force_n(&self, speed_mps: f64) -> f64 {
        let power_term = if self.power_w == 0.0 {
            0.0
        } else {
            self.power_w / speed_mps
        };
        self.constant_force_n
            + self.quadratic_n_s2_per_m2 * speed_mps * speed_mps
            + power_term
            + self.linear_n_s_per_m * speed_mps
    }

    /// Whether `other` has the same force law and mass (its speed interval aside).
    fn same_law(&self, other: &ForcePiece) -> bool {
        self.effective_mass_kg == other.effective_mass_kg
            && self.constant_force_n == other.constant_force_n
            && self.quadratic_n_s2_per_m2 == other.quadratic_n_s2_per_m2
            && self.power_w == other.power_w
            && self.linear_n_s_per_m == other.linear_n_s_per_m
            && self.mode == other.mode
    }

    /// Whether the piece has only constant and V^2 terms (exact closed-form solution).
    pub fn is_closed_form(&self) -> bool {
        self.power_w == 0.0 && self.linear_n_s_per_m == 0.0
    }
}

/// A [`ForcePiece`] prepared for the integration's inner loop: squared bound, inverse mass.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct PreparedPiece {
    /// The previous piece's `upper_speed_sq` (minus infinity for the first), m^2/s^2.
    pub lower_speed_sq: f64,
    /// `upper_speed_mps^2`, m^2/s^2.
    pub upper_speed_sq: f64,
    /// `1 / effective_mass_kg`, 1/kg.
    pub inverse_mass_per_kg: f64,
    /// As in [`ForcePiece`].
    pub constant_force_n: f64,
    /// As in [`ForcePiece`].
    pub quadratic_n_s2_per_m2: f64,
    /// `beta = quadratic / mass`, the coefficient of `u` in `d(u)`, 1/m.
    pub beta_per_m: f64,
    /// `1 / beta` (infinite when `beta` is 0), m.
    pub inverse_beta_m: f64,
    /// As in [`ForcePiece`].
    pub power_w: f64,
    /// As in [`ForcePiece`].
    pub linear_n_s_per_m: f64,
    /// Only constant and V^2 terms.
    pub closed_form: bool,
    /// Order of the Taylor steps on this piece (pieces without closed form).
    pub order: TaylorOrder,
    /// The Taylor step's coefficients (pieces with `p / V` or `k V` terms).
    pub taylor: TaylorCoefficients,
    /// Bound on `|f''|` (`f = du/dx`, derivatives in `u`) over the piece, m^-3 s^2: the
    /// terms' magnitudes at the piece's lower speed, where each is largest (infinite for a
    /// piece with `p` or `k` that starts at 0 m/s, 0 on closed-form pieces).
    pub second_derivative_bound: f64,
    /// As in [`ForcePiece`].
    pub mode: ProfileMode,
    /// The piece lies below the style's coasting window
    /// ([`crate::style::DriverStyle::min_coasting_speed_mps`]): the integration uses
    /// [`crate::integrate::Thresholds::for_piece`]'s window rates on it.
    pub below_coasting_window: bool,
}

/// `f(u) = du/dx = 2 d(u)` and its first three derivatives in `u = V^2` for a piece
/// `d(u) = m^-1 (F_road + c + q u + p w + k u w)` with `w = 1/V`, each written as
/// `constant + V * polynomial(1/u)` (as `w = V / u`), so that once `1/u` (a division) and
/// `V` (a square root, both from `u` and independent of each other) are known, every
/// derivative is one multiplication (and addition) away from `V`:
///
/// ```text
/// f    = 2/m (F_road + c + q u) + V  2/m (p + k u) / u
/// f'   = 2q/m                   + V  (k/m - p/m / u) / u
/// f''  =                          V  (-k/(2m) + 3p/(2m) / u) / u^2
/// f''' =                          V  (3k/(4m) - 15p/(4m) / u) / u^3
/// ```
///
/// The Taylor step needs `f''/6` and `f'''/24`: those two are stored divided.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct TaylorCoefficients {
    /// `2/m`, 1/kg.
    pub two_inverse_mass: f64,
    /// `2 q / m`, 1/m.
    pub f1_constant: f64,
    /// `k / m` and `-p / m`.
    pub f1_polynomial: [f64; 2],
    /// `-k/(12m)` and `3p/(12m)`: `f''/6`.
    pub f2_sixth_polynomial: [f64; 2],
    /// `3k/(96m)` and `-15p/(96m)`: `f'''/24`.
    pub f3_twenty_fourth_polynomial: [f64; 2],
}

impl TaylorCoefficients {
    fn of(piece: &ForcePiece) -> Self {
        let inverse_mass = 1.0 / piece.effective_mass_kg;
        let k = piece.linear_n_s_per_m * inverse_mass;
        let p = piece.power_w * inverse_mass;
        TaylorCoefficients {
            two_inverse_mass: 2.0 * inverse_mass,
            f1_constant: 2.0 * piece.quadratic_n_s2_per_m2 * inverse_mass,
            f1_polynomial: [k, -p],
            f2_sixth_polynomial: [-0.5 * k / 6.0, 1.5 * p / 6.0],
            f3_twenty_fourth_polynomial: [0.75 * k / 24.0, -3.75 * p / 24.0],
        }
    }
}

/// `pieces` with adjacent pieces of the same law merged: the breakpoints of every gear cut
/// the speed range, most of them inside another gear's interval, and every piece bound
/// sends a step through the integration's general loop.
fn merged_laws(pieces: &[ForcePiece]) -> Vec<ForcePiece> {
    let mut merged: Vec<ForcePiece> = Vec::with_capacity(pieces.len());
    for piece in pieces {
        match merged.last_mut() {
            Some(last) if last.same_law(piece) => last.upper_speed_mps = piece.upper_speed_mps,
            _ => merged.push(*piece),
        }
    }
    merged
}

/// `merged` prepared for the integration, the piece holding `window_mps` (if above 0)
/// split there and the pieces below it marked as below the coasting window.
fn prepare(merged: &[ForcePiece], window_mps: f64, order: TaylorOrder) -> Vec<PreparedPiece> {
    let mut pieces: Vec<ForcePiece> = Vec::with_capacity(merged.len() + 1);
    let mut lower_mps = 0.0;
    for piece in merged {
        if window_mps > lower_mps && window_mps < piece.upper_speed_mps {
            pieces.push(ForcePiece {
                upper_speed_mps: window_mps,
                ..*piece
            });
        }
        pieces.push(*piece);
        lower_mps = piece.upper_speed_mps;
    }
    pieces
        .iter()
        .enumerate()
        .map(|(index, piece)| {
            let lower_speed_sq = match index {
                0 => f64::NEG_INFINITY,
                _ => pieces[index - 1].upper_speed_mps * pieces[index - 1].upper_speed_mps,
            };
            PreparedPiece {
                lower_speed_sq,
                upper_speed_sq: piece.upper_speed_mps * piece.upper_speed_mps,
                inverse_mass_per_kg: 1.0 / piece.effective_mass_kg,
                constant_force_n: piece.constant_force_n,
                quadratic_n_s2_per_m2: piece.quadratic_n_s2_per_m2,
                beta_per_m: piece.quadratic_n_s2_per_m2 / piece.effective_mass_kg,
                inverse_beta_m: piece.effective_mass_kg / piece.quadratic_n_s2_per_m2,
                power_w: piece.power_w,
                linear_n_s_per_m: piece.linear_n_s_per_m,
                closed_form: piece.is_closed_form(),
                order,
                taylor: TaylorCoefficients::of(piece),
                second_derivative_bound: second_derivative_bound(piece, lower_speed_sq),
                mode: piece.mode,
                below_coasting_window: piece.upper_speed_mps <= window_mps,
            }
        })
        .collect()
}

/// `max |f''|` over `piece` from `lower_speed_sq` up: with `f'' = 2/m (3p/4 u^-5/2 -
/// k/4 u^-3/2)`, each term's magnitude at the lower bound.
fn second_derivative_bound(piece: &ForcePiece, lower_speed_sq: f64) -> f64 {
    if piece.is_closed_form() {
        return 0.0;
    }
    let u = lower_speed_sq.max(0.0);
    let speed_mps = u.sqrt();
    (2.0 / piece.effective_mass_kg)
        * (0.75 * piece.power_w.abs() / (u * u * speed_mps)
            + 0.25 * piece.linear_n_s_per_m.abs() / (u * speed_mps))
}

/// Order of the Taylor steps on pieces without closed form ([`crate::integrate`]): a
/// property of the model, whose speed-dependent terms set the size of the truncated terms.
///
/// The truncation error of one step of `h` metres is about the first term left out,
/// `h^(n+1) u^(n+1) / (n+1)!`. Against RK4 over the seeded sweeps and first-gear descents
/// of `tests/integration_sweep.rs` (tolerance 1e-3 km/h), the largest differences over the
/// shipped vehicles were (`docs/benchmarks.md`, eleventh session):
///
/// | model | third order | fourth order |
/// |---|---|---|
/// | in-gear coasting | 2.95e-4 km/h (Ford Fusion, first gear) | 8.6e-5 km/h |
/// | exact regeneration | 9.5e-4 km/h | 1.24e-4 km/h |
///
/// Third order takes the in-gear pass about 7 % faster; for exact regeneration it would
/// leave no margin to the tolerance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum TaylorOrder {
    /// `h f (1 + a/2 + a^2/6 + h^2 f''/6 f)`: in-gear coasting, whose `k V` (engine friction
    /// rising with speed) and `p / V` (the auxiliary load, a few hundred watts) are small
    /// corrections to drag and the engine's constant friction.
    Third,
    /// Third order plus `h^4/24 (f''' f^3 + 4 f'' f' f^2 + f'^3 f)`: exact regeneration,
    /// whose `p / V` is the machine's whole power-limited force (tens of kilowatts), with
    /// derivatives 10-100 times those of in-gear coasting at the same speed.
    Fourth,
}

/// A vehicle's retarding-force characteristic with the pedal released: pieces ordered by
/// speed, plus what the road's slope and rolling resistance act on.
#[derive(Debug, Clone, PartialEq)]
pub struct Retardation {
    pieces: Vec<ForcePiece>,
    prepared: Vec<PreparedPiece>,
    /// Order of the Taylor steps on the pieces without closed form.
    order: TaylorOrder,
    /// Mass on which gravity (slope and rolling) acts, kg.
    gravity_mass_kg: f64,
    /// Rolling-resistance coefficient.
    rolling_resistance_coefficient: f64,
}

impl Retardation {
    /// A characteristic from pieces. `pieces` must be non-empty with strictly increasing
    /// upper speeds, the last one infinite; the model constructors guarantee it.
    fn new(
        vehicle: &Vehicle,
        gravity_mass_kg: f64,
        mut pieces: Vec<ForcePiece>,
        order: TaylorOrder,
    ) -> Self {
        pieces.retain(|piece| piece.upper_speed_mps > 0.0);
        pieces.dedup_by(|later, earlier| later.upper_speed_mps <= earlier.upper_speed_mps);
        if let Some(last) = pieces.last_mut() {
            last.upper_speed_mps = f64::INFINITY;
        }
        let prepared = prepare(&merged_laws(&pieces), 0.0, order);
        Retardation {
            pieces,
            prepared,
            order,
            gravity_mass_kg,
            rolling_resistance_coefficient: vehicle.body.rolling_resistance_coefficient,
        }
    }

    /// The same characteristic with a coasting window below `min_coasting_speed_mps`
    /// (none at 0): the piece that holds that speed is split there, and the pieces below
    /// it are marked as below the window, where the integration does not coast at less
    /// than the braking rate.
    pub fn with_coasting_window(mut self, min_coasting_speed_mps: f64) -> Self {
        self.prepared = prepare(
            &merged_laws(&self.pieces),
            min_coasting_speed_mps,
            self.order,
        );
        self
    }

    /// The pieces prepared for integration.
    pub(crate) fn prepared(&self) -> &[PreparedPiece] {
        &self.prepared
    }

    /// The pieces, by increasing speed.
    pub fn pieces(&self) -> &[ForcePiece] {
        &self.pieces
    }

    /// Index of the piece that holds `speed_mps`.
    pub fn piece_index(&self, speed_mps: f64) -> usize {
        self.pieces
            .partition_point(|piece| piece.upper_speed_mps <= speed_mps)
            .min(self.pieces.len() - 1)
    }

    /// Rolling plus slope force of the road, N, for the slope's sine and cosine.
    pub fn road_force_n(&self, sin_alpha: f64, cos_alpha: f64) -> f64 {
        self.gravity_mass_kg
            * STANDARD_GRAVITY_MPS2
            * (self.rolling_resistance_coefficient * cos_alpha + sin_alpha)
    }
}

/// How a conventional car coasts when the driver releases the gas pedal.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CoastMode {
    /// Clutch open, engine idling (the seed's RTDAS mode).
    #[default]
    Neutral,
    /// In gear with fuel cut-off: the engine's drag brakes the car.
    InGear,
}

/// Which regenerative deceleration model a hybrid uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RegenModel {
    /// The seed's constant-force model (eqs. 5.21-5.29).
    Seed,
    /// The machine's real torque and power limits in the gear used (the default).
    #[default]
    Exact,
}

/// The deceleration model chosen for a plan.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum DecelerationModelKind {
    /// [`NeutralCoasting`].
    NeutralCoasting,
    /// [`InGearCoasting`].
    InGearCoasting,
    /// [`SeedRegen`].
    SeedRegen,
    /// [`ExactRegen`].
    ExactRegen,
}

/// A model that needs a hybrid was asked of a conventional vehicle.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[error("the {model} deceleration model needs a parallel hybrid, and vehicle \"{vehicle}\" is conventional")]
pub struct ModelError {
    /// The model asked for.
    pub model: &'static str,
    /// The vehicle's name.
    pub vehicle: String,
}

impl DecelerationModelKind {
    /// The model for a vehicle: a hybrid regenerates per `regen`, a conventional car coasts
    /// per `coast`.
    pub fn for_vehicle(vehicle: &Vehicle, coast: CoastMode, regen: RegenModel) -> Self {
        match (vehicle.electric_machine().is_some(), coast, regen) {
            (true, _, RegenModel::Seed) => DecelerationModelKind::SeedRegen,
            (true, _, RegenModel::Exact) => DecelerationModelKind::ExactRegen,
            (false, CoastMode::Neutral, _) => DecelerationModelKind::NeutralCoasting,
            (false, CoastMode::InGear, _) => DecelerationModelKind::InGearCoasting,
        }
    }

    /// The snake_case name used in output.
    pub fn name(self) -> &'static str {
        match self {
            DecelerationModelKind::NeutralCoasting => "neutral_coasting",
            DecelerationModelKind::InGearCoasting => "in_gear_coasting",
            DecelerationModelKind::SeedRegen => "seed_regen",
            DecelerationModelKind::ExactRegen => "exact_regen",
        }
    }

    /// The vehicle's retarding characteristic under this model.
    pub fn retardation(self, vehicle: &Vehicle) -> Result<Retardation, ModelError> {
        let needs_hybrid = || ModelError {
            model: self.name(),
            vehicle: vehicle.name.clone(),
        };
        match self {
            DecelerationModelKind::NeutralCoasting => Ok(NeutralCoasting.retardation(vehicle)),
            DecelerationModelKind::InGearCoasting => Ok(InGearCoasting.retardation(vehicle)),
            DecelerationModelKind::SeedRegen => {
                SeedRegen.retardation(vehicle).ok_or_else(needs_hybrid)
            }
            DecelerationModelKind::ExactRegen => {
                ExactRegen.retardation(vehicle).ok_or_else(needs_hybrid)
            }
        }
    }
}

/// Builds pieces over the speed intervals cut by `breakpoints_mps` (any order; values at
/// or below 0 and duplicates ignored): `make(representative_speed_mps, upper_speed_mps)`
/// gives the piece of each interval from a speed strictly inside it.
fn pieces_between(
    mut breakpoints_mps: Vec<f64>,
    make: impl Fn(f64, f64) -> ForcePiece,
) -> Vec<ForcePiece> {
    breakpoints_mps.retain(|speed| speed.is_finite() && *speed > 0.0);
    breakpoints_mps.sort_by(f64::total_cmp);
    breakpoints_mps.dedup();
    let mut pieces = Vec::with_capacity(breakpoints_mps.len() + 1);
    let mut lower_mps = 0.0;
    for upper_mps in breakpoints_mps
        .into_iter()
        .chain(std::iter::once(f64::INFINITY))
    {
        let inside_mps = if upper_mps.is_finite() {
            0.5 * (lower_mps + upper_mps)
        } else {
            lower_mps + 1.0
        };
        pieces.push(make(inside_mps, upper_mps));
        lower_mps = upper_mps;
    }
    pieces
}

//! Backward integration of the pedal-released motion over a stretch of constant slope.
//!
//! The state is `u = V^2`. With the net deceleration `d(u)` (positive when slowing), the
//! motion equation `V dV/ds = -d` reads `du/ds = -2 d(u)`; integrating backwards (from the
//! downstream end, distance `x` growing upstream) gives `du/dx = 2 d(u)`, and every regime
//! has `d > 0`, so `u` grows monotonically upstream until it reaches the cap (the speed the
//! driver would drive anyway, where the profile merges into cruise).
//!
//! Regimes, decided at each speed:
//! * **brake**: coasting decelerates less than `min_coasting_deceleration_mps2` (a steep
//!   descent); friction brakes give the comfortable net rate `braking_deceleration_mps2`;
//! * **capped**: coasting would exceed `max_deceleration_mps2`; the net rate is the cap
//!   (a hybrid regenerates less, a conventional car keeps a little throttle);
//! * **free**: `d(u)` itself. On closed-form pieces (`d = alpha + beta u`) the solution
//!   `u(x) = u0 + d(u0) expm1(2 beta x) / beta` is exact, and so are the distances to the
//!   regime bounds (`ln_1p`). On pieces with `p / V` or `k V` terms the step is the
//!   Taylor expansion of `u(x)` with analytic derivatives of `d`, to the order the model
//!   declares (fourth, as RK4, for exact regeneration; third for in-gear coasting; one
//!   square root and one division per step), in steps of at most
//!   [`MAX_STEP_M`]; the regime is decided at the start of each step, and a step that
//!   leaves it (`d` crossing `min_coasting` or `max`) ends at the crossing, located to
//!   rounding by Newton's method on `d` itself wherever `d`'s linear estimate, widened by a
//!   bound on its curvature over the piece, reaches the threshold; the distance to a bound
//!   inside a step is the expansion's inverse to third order (module `taylor`).

mod taylor;

use self::taylor::{quick_step, taylor_step};
use crate::deceleration::{PreparedPiece, Retardation, TaylorOrder};
use crate::mode::ProfileMode;

/// Longest step on pieces without a closed-form solution, m.
pub const MAX_STEP_M: f64 = 2.0;

/// The deceleration limits the integration applies, m/s^2 (all positive, validated by the
/// planner: `min_coasting < max`, `braking > 0`). On pieces below the coasting window the
/// integration uses `Thresholds::for_piece`'s limits instead.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Thresholds {
    /// Coasting slower than this is replaced by braking, m/s^2.
    pub min_coasting_deceleration_mps2: f64,
    /// Net deceleration of brake stretches, m/s^2.
    pub braking_deceleration_mps2: f64,
    /// Cap on the net deceleration of coast and regen stretches, m/s^2.
    pub max_deceleration_mps2: f64,
}

impl Thresholds {
    /// The limits on `piece`: these, or below the coasting window
    /// ([`PreparedPiece::below_coasting_window`]) the window's: neither coasting nor braking
    /// slower than the comfortable braking rate or the cap, whichever is lower. There the
    /// free regime's range is that rate to the cap, a single value when the two are equal
    /// (where brake and capped stretches then have the same rate).
    #[inline(always)]
    pub(crate) fn for_piece(&self, piece: &PreparedPiece) -> Thresholds {
        if !piece.below_coasting_window {
            return *self;
        }
        let rate = smaller(self.braking_deceleration_mps2, self.max_deceleration_mps2);
        Thresholds {
            min_coasting_deceleration_mps2: rate,
            braking_deceleration_mps2: rate,
            max_deceleration_mps2: self.max_deceleration_mps2,
        }
    }
}

/// Where a backward stretch integration ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StretchEnd {
    /// `V^2` at the upstream end of the stretch, m^2/s^2.
    pub speed_sq: f64,
    /// Mode of the most upstream part of the stretch (cruise if it reached the cap; the
    /// merge point was reported through `on_transition`).
    pub mode: ProfileMode,
}

/// Integrates backwards over `length_m` of road exerting `road_force_n` (rolling plus
/// slope), from `speed_sq` at the downstream end, never above `cap_speed_sq`.
///
/// `piece_hint` is the index of the piece used last (any valid index will do; passing the
/// previous call's keeps the lookup constant-time along a profile).
/// `on_transition(distance_from_end_m, speed_sq, downstream_mode)` is called at every
/// point inside the stretch where the mode changes (including the merge into cruise),
/// with the mode of the part downstream of that point.
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn integrate_backward(
    retardation: &Retardation,
    thresholds: &Thresholds,
    road_force_n: f64,
    speed_sq: f64,
    length_m: f64,
    cap_speed_sq: f64,
    piece_hint: &mut usize,
    on_transition: &mut impl FnMut(f64, f64, ProfileMode),
) -> StretchEnd {
    if speed_sq >= cap_speed_sq {
        return StretchEnd {
            speed_sq: cap_speed_sq,
            mode: ProfileMode::Cruise,
        };
    }
    if let Some(end) = single_step(
        retardation,
        thresholds,
        road_force_n,
        speed_sq,
        length_m,
        cap_speed_sq,
        piece_hint,
    ) {
        return end;
    }
    let pieces = retardation.prepared();
    let mut u = larger(speed_sq, 0.0);
    let mut travelled_m = 0.0;
    let mut piece_index = locate(pieces, u, *piece_hint);
    // On closed-form pieces the regimes come in the order brake, free, capped as u grows;
    // after reaching a regime's upper bound the next one is forced, which keeps rounding
    // at the bound from selecting the same regime again.
    let mut regime_floor = Regime::Brake;
    let mut current: Option<ProfileMode> = None;
    loop {
        let piece = &pieces[piece_index];
        let thresholds = &thresholds.for_piece(piece);
        let bound_sq = smaller(piece.upper_speed_sq, cap_speed_sq);
        let remaining_m = length_m - travelled_m;
        let step = if piece.closed_form {
            closed_form_step(
                piece,
                thresholds,
                road_force_n,
                u,
                bound_sq,
                remaining_m,
                regime_floor,
            )
        } else if piece.order == TaylorOrder::Fourth {
            taylor_step::<true>(
                piece,
                thresholds,
                road_force_n,
                u,
                u.sqrt(),
                bound_sq,
                remaining_m,
            )
        } else {
            taylor_step::<false>(
                piece,
                thresholds,
                road_force_n,
                u,
                u.sqrt(),
                bound_sq,
                remaining_m,
            )
        };
        if let Some(previous) = current {
            if previous != step.mode {
                on_transition(travelled_m, u, previous);
            }
        }
        current = Some(step.mode);
        travelled_m += step.distance_m;
        u = step.speed_sq;
        match step.reached {
            Reached::End => {
                *piece_hint = piece_index;
                return StretchEnd {
                    speed_sq: u,
                    mode: step.mode,
                };
            }
            Reached::Bound if u >= cap_speed_sq => {
                *piece_hint = piece_index;
                on_transition(travelled_m, cap_speed_sq, step.mode);
                return StretchEnd {
                    speed_sq: cap_speed_sq,
                    mode: ProfileMode::Cruise,
                };
            }
            Reached::Bound if u >= piece.upper_speed_sq && piece_index + 1 < pieces.len() => {
                piece_index += 1;
                regime_floor = Regime::Brake;
            }
            Reached::Bound => regime_floor = step.regime.next(),
            Reached::Step => {}
        }
        if travelled_m >= length_m {
            *piece_hint = piece_index;
            return StretchEnd {
                speed_sq: u,
                mode: step.mode,
            };
        }
    }
}

/// The common case on short segments, in one step: the whole stretch on one piece, in one
/// regime (closed form) or one Taylor step (other pieces, stretches up to [`MAX_STEP_M`]),
/// below the piece's and the cap's bounds. `None` when the stretch needs the general loop
/// of [`integrate_backward`] (which tries this first, so both give the same result).
#[inline(always)]
pub(crate) fn single_step(
    retardation: &Retardation,
    thresholds: &Thresholds,
    road_force_n: f64,
    speed_sq: f64,
    length_m: f64,
    cap_speed_sq: f64,
    piece_hint: &mut usize,
) -> Option<StretchEnd> {
    let pieces = retardation.prepared();
    let u = larger(speed_sq, 0.0);
    let piece_index = locate(pieces, u, *piece_hint);
    let piece = &pieces[piece_index];
    // (Below the coasting window the general loop's, as in the fast runs: a copy of the
    // step with the window's limits here costs the hot paths instructions.)
    if u >= cap_speed_sq || piece.below_coasting_window {
        return None;
    }
    let end = if piece.closed_form {
        step_on_piece::<true, true>(
            piece,
            thresholds,
            road_force_n,
            u,
            0.0,
            length_m,
            cap_speed_sq,
        )
    } else if piece.order == TaylorOrder::Fourth {
        step_on_piece::<false, true>(
            piece,
            thresholds,
            road_force_n,
            u,
            u.sqrt(),
            length_m,
            cap_speed_sq,
        )
    } else {
        step_on_piece::<false, false>(
            piece,
            thresholds,
            road_force_n,
            u,
            u.sqrt(),
            length_m,
            cap_speed_sq,
        )
    }?;
    *piece_hint = piece_index;
    Some(end)
}

/// [`single_step`] on `piece`, which holds `u` (at or above 0, below `cap_speed_sq`);
/// `speed_mps` is `sqrt(u)` where the piece is not closed-form (unused otherwise).
/// `CLOSED_FORM` is `piece.closed_form` and `FOURTH_ORDER` whether `piece.order` is
/// [`TaylorOrder::Fourth`] (constants, so that a caller looping on one piece compiles the
/// one branch it takes; `FOURTH_ORDER` is unused on closed-form pieces).
#[inline(always)]
pub(crate) fn step_on_piece<const CLOSED_FORM: bool, const FOURTH_ORDER: bool>(
    piece: &PreparedPiece,
    thresholds: &Thresholds,
    road_force_n: f64,
    u: f64,
    speed_mps: f64,
    length_m: f64,
    cap_speed_sq: f64,
) -> Option<StretchEnd> {
    if !CLOSED_FORM && length_m > MAX_STEP_M {
        return None;
    }
    let bound_sq = smaller(piece.upper_speed_sq, cap_speed_sq);
    if CLOSED_FORM {
        // The common cases spelt out, each with `closed_form_step`'s arithmetic for its
        // regime (so that the result is the same to the bit): free coasting all the way;
        // braking all the way (a descent); capped all the way (a climb). Free coasting's
        // upper bound is checked as `d(u_end) <= d_max` (d grows with u), which needs no
        // division; where that check and the general one could round differently,
        // `closed_form_step` below decides.
        let alpha = (road_force_n + piece.constant_force_n) * piece.inverse_mass_per_kg;
        let beta = piece.beta_per_m;
        let deceleration = alpha + beta * u;
        if deceleration < thresholds.min_coasting_deceleration_mps2 {
            let regime_upper_sq = if beta > 0.0 {
                (thresholds.min_coasting_deceleration_mps2 - alpha) * piece.inverse_beta_m
            } else {
                f64::INFINITY
            };
            let upper_sq = smaller(larger(regime_upper_sq, u), bound_sq);
            let full_sq = u + 2.0 * thresholds.braking_deceleration_mps2 * length_m;
            return (full_sq <= upper_sq).then_some(StretchEnd {
                speed_sq: full_sq,
                mode: ProfileMode::Brake,
            });
        }
        if deceleration > thresholds.max_deceleration_mps2 {
            let full_sq = u + 2.0 * thresholds.max_deceleration_mps2 * length_m;
            return (full_sq <= bound_sq).then_some(StretchEnd {
                speed_sq: full_sq,
                mode: piece.mode,
            });
        }
        let end_sq = if beta > 0.0 {
            u + deceleration * expm1(2.0 * beta * length_m) * piece.inverse_beta_m
        } else {
            u + 2.0 * deceleration * length_m
        };
        if end_sq <= bound_sq && alpha + beta * end_sq <= thresholds.max_deceleration_mps2 {
            return Some(StretchEnd {
                speed_sq: end_sq,
                mode: piece.mode,
            });
        }
    }
    if CLOSED_FORM {
        let step = closed_form_step(
            piece,
            thresholds,
            road_force_n,
            u,
            bound_sq,
            length_m,
            Regime::Brake,
        );
        return (step.reached == Reached::End).then_some(StretchEnd {
            speed_sq: step.speed_sq,
            mode: step.mode,
        });
    }
    // The usual Taylor-stepped segment, decided inline; the rest (a regime threshold or a
    // bound near or inside the step) out of line, with the same result where both decide.
    if let Some((speed_sq, mode)) = quick_step::<FOURTH_ORDER>(
        piece,
        thresholds,
        road_force_n,
        u,
        speed_mps,
        bound_sq,
        length_m,
    ) {
        return Some(StretchEnd { speed_sq, mode });
    }
    taylor_segment::<FOURTH_ORDER>(
        piece,
        thresholds,
        road_force_n,
        u,
        speed_mps,
        bound_sq,
        length_m,
    )
}

/// [`step_on_piece`] on a piece without closed form, from its general Taylor step: one
/// step, or two where the first ends at a regime threshold inside the segment.
#[cold]
#[inline(never)]
fn taylor_segment<const FOURTH_ORDER: bool>(
    piece: &PreparedPiece,
    thresholds: &Thresholds,
    road_force_n: f64,
    u: f64,
    speed_mps: f64,
    bound_sq: f64,
    length_m: f64,
) -> Option<StretchEnd> {
    let first = taylor_step::<FOURTH_ORDER>(
        piece,
        thresholds,
        road_force_n,
        u,
        speed_mps,
        bound_sq,
        length_m,
    );
    let step = if first.reached == Reached::Bound
        && first.speed_sq < bound_sq
        && first.mode == piece.mode
        && first.distance_m < length_m
    {
        // The step ended at a regime threshold inside the segment: what the general loop
        // does next, the rest of the stretch from there, which needs no point of its own
        // if the mode stays the same (across the cap, free and capped regimes alike).
        let rest = taylor_step::<FOURTH_ORDER>(
            piece,
            thresholds,
            road_force_n,
            first.speed_sq,
            first.speed_sq.sqrt(),
            bound_sq,
            length_m - first.distance_m,
        );
        if rest.mode != first.mode {
            return None;
        }
        rest
    } else {
        first
    };
    if step.reached != Reached::End {
        return None;
    }
    Some(StretchEnd {
        speed_sq: step.speed_sq,
        mode: step.mode,
    })
}

/// Index of the piece holding `u`, searched from `hint`.
#[inline(always)]
pub(crate) fn locate(pieces: &[PreparedPiece], u: f64, hint: usize) -> usize {
    // The usual case along a profile: still on the hinted piece.
    if let Some(piece) = pieces.get(hint) {
        if u >= piece.lower_speed_sq && u < piece.upper_speed_sq {
            return hint;
        }
    }
    locate_from(pieces, u, hint)
}

/// [`locate`]'s search.
#[inline(never)]
fn locate_from(pieces: &[PreparedPiece], u: f64, hint: usize) -> usize {
    let mut index = hint.min(pieces.len() - 1);
    while index + 1 < pieces.len() && u >= pieces[index].upper_speed_sq {
        index += 1;
    }
    while index > 0 && u < pieces[index - 1].upper_speed_sq {
        index -= 1;
    }
    index
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Regime {
    Brake,
    Free,
    Capped,
}

impl Regime {
    fn next(self) -> Regime {
        match self {
            Regime::Brake => Regime::Free,
            Regime::Free | Regime::Capped => Regime::Capped,
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Reached {
    /// The stretch's remaining length was used up.
    End,
    /// `u` reached the regime's, the piece's or the cap's bound.
    Bound,
    /// One Taylor step was taken.
    Step,
}

#[derive(Debug, Clone, Copy)]
struct Step {
    distance_m: f64,
    speed_sq: f64,
    mode: ProfileMode,
    regime: Regime,
    reached: Reached,
}

/// The smaller of two numbers neither of which is NaN (cheaper than `f64::min`, which
/// must handle NaN).
#[inline(always)]
fn smaller(a: f64, b: f64) -> f64 {
    if a < b {
        a
    } else {
        b
    }
}

/// The larger of two numbers neither of which is NaN.
#[inline(always)]
pub(crate) fn larger(a: f64, b: f64) -> f64 {
    if a > b {
        a
    } else {
        b
    }
}

/// `expm1(x)`, by its series where `|x|` is small enough for five terms to be exact to the
/// last bit (the usual case: `2 beta x` is about 5e-4 per metre for a car).
fn expm1(x: f64) -> f64 {
    if x.abs() < 1e-3 {
        x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x * (1.0 / 24.0 + x * (1.0 / 120.0)))))
    } else {
        x.exp_m1()
    }
}

#[inline(always)]
fn closed_form_step(
    piece: &PreparedPiece,
    thresholds: &Thresholds,
    road_force_n: f64,
    u: f64,
    bound_sq: f64,
    remaining_m: f64,
    regime_floor: Regime,
) -> Step {
    let alpha = (road_force_n + piece.constant_force_n) * piece.inverse_mass_per_kg;
    let beta = piece.beta_per_m;
    let inverse_beta = piece.inverse_beta_m;
    let deceleration = alpha + beta * u;
    let regime = if deceleration < thresholds.min_coasting_deceleration_mps2 {
        Regime::Brake
    } else if deceleration > thresholds.max_deceleration_mps2 {
        Regime::Capped
    } else {
        Regime::Free
    }
    .max(regime_floor);
    // u at which d(u) crosses `threshold` (infinite when d does not depend on u).
    let crossing = |threshold: f64| {
        if beta > 0.0 {
            (threshold - alpha) * inverse_beta
        } else {
            f64::INFINITY
        }
    };
    let (rate, regime_upper_sq, mode) = match regime {
        Regime::Brake => (
            Some(thresholds.braking_deceleration_mps2),
            crossing(thresholds.min_coasting_deceleration_mps2),
            ProfileMode::Brake,
        ),
        Regime::Capped => (
            Some(thresholds.max_deceleration_mps2),
            f64::INFINITY,
            piece.mode,
        ),
        Regime::Free if beta == 0.0 => (Some(deceleration), f64::INFINITY, piece.mode),
        Regime::Free => (None, crossing(thresholds.max_deceleration_mps2), piece.mode),
    };
    let upper_sq = smaller(larger(regime_upper_sq, u), bound_sq);
    // A forced regime may start a hair below its threshold; the free law uses d >= d_min.
    let free_deceleration = larger(deceleration, thresholds.min_coasting_deceleration_mps2);
    let full_sq = match rate {
        Some(rate) => u + 2.0 * rate * remaining_m,
        None => u + free_deceleration * expm1(2.0 * beta * remaining_m) * inverse_beta,
    };
    if full_sq <= upper_sq {
        return Step {
            distance_m: remaining_m,
            speed_sq: full_sq,
            mode,
            regime,
            reached: Reached::End,
        };
    }
    let distance_m = match rate {
        Some(rate) => (upper_sq - u) / (2.0 * rate),
        None => ((beta * (upper_sq - u)) / free_deceleration).ln_1p() * 0.5 * inverse_beta,
    };
    Step {
        distance_m: distance_m.clamp(0.0, remaining_m),
        speed_sq: upper_sq,
        mode,
        regime,
        reached: Reached::Bound,
    }
}

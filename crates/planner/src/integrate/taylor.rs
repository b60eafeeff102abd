//! The Taylor step on pieces whose force has `p / V` or `k V` terms (no closed form):
//! power-limited regeneration, engine drag rising with speed; third or fourth order, as the
//! model declares ([`crate::deceleration::TaylorOrder`]).
//!
//! One step from `u = V^2` over at most [`MAX_STEP_M`], in the regime decided at its start
//! (brake, free, capped), ending early where it reaches the piece's or the cap's bound or
//! leaves its regime ([`taylor_step`]); [`quick_step`] is the same step over a whole segment
//! where no crossing needs locating, the fast paths' common case. Truncation error per step:
//! the expansion's next term, `h^(n+1) u^(n+1) / (n+1)!`; measured against RK4 with 1 mm
//! steps in `tests/profile_oracles.rs` (under 1e-5 km/h after 1.3 km), and against an RK4
//! that cuts its steps at regime and gear changes in `tests/integration_sweep.rs` (seeded
//! sweeps and first-gear descents, within 1e-3 km/h; the RK4's own error there is about
//! 1e-4 km/h).

use super::{smaller, Reached, Regime, Step, Thresholds, MAX_STEP_M};
use crate::deceleration::{PreparedPiece, TaylorCoefficients};
use crate::mode::ProfileMode;

/// The step from `u` (with `speed_mps = sqrt(u)`) over at most `remaining_m`, never past
/// `bound_sq`.
#[inline(always)]
pub(super) fn taylor_step<const FOURTH_ORDER: bool>(
    piece: &PreparedPiece,
    thresholds: &Thresholds,
    road_force_n: f64,
    u: f64,
    speed_mps: f64,
    bound_sq: f64,
    remaining_m: f64,
) -> Step {
    // d(u) = m^-1 (F_road + c + q u + p w + k u w), w = u^-1/2; pieces with p or k start
    // above 0 m/s. `speed_mps` is sqrt(u), from the caller (the pass has it from the point
    // it wrote). The loop-carried chain is u -> sqrt u (1/u beside it) -> one multiply-add
    // per derivative (`TaylorCoefficients`) -> the step, summed as a tree rather than by
    // Horner's rule: everything that needs only u, 1/u and h runs beside the square root.
    let t = &piece.taylor;
    let inverse_u = 1.0 / u;
    let y = inverse_u;
    let h = smaller(remaining_m, MAX_STEP_M);
    let two_min = 2.0 * thresholds.min_coasting_deceleration_mps2;
    let brake_sq = u + 2.0 * thresholds.braking_deceleration_mps2 * h;
    // f = du/dx = 2 d(u), and f' = df/du.
    let (f, f1_per_speed, f1) = FreeLaw::of(piece, road_force_n).terms(u, speed_mps, inverse_u);
    let two_max = 2.0 * thresholds.max_deceleration_mps2;
    let capped_sq = u + two_max * h;
    let mut regime = if f < two_min {
        Regime::Brake
    } else if f > two_max {
        Regime::Capped
    } else {
        Regime::Free
    };
    // A step that leaves its regime (f crossing 2 d_min or 2 d_max) ends where it does. A
    // crossing is possible only where f's linear estimate at the step's end, widened by the
    // bound on f'' over the piece (`margin`), reaches the threshold; then f there is
    // evaluated exactly and the crossing, if any, located to rounding ([`crossing_sq`]).
    // A crossing within 1e-9 of the step from its start switches the regime for the whole
    // step instead, which bounds the steps at one threshold to a few. The brake threshold
    // matters most: the net deceleration jumps there, and a crossing located to first order
    // only (as before) put the switch up to 0.7 km/h off in first gear, where f curves most.
    let margin = |delta_sq: f64| 0.5 * piece.second_derivative_bound * (delta_sq * delta_sq);
    let mut threshold_sq = f64::INFINITY;
    match regime {
        Regime::Brake => {
            let delta_sq = brake_sq - u;
            if f + f1 * delta_sq + margin(delta_sq) >= two_min {
                (regime, threshold_sq) = leave_regime(
                    FreeLaw::of(piece, road_force_n),
                    Crossing::upwards(two_min),
                    u,
                    f,
                    brake_sq,
                    [Regime::Brake, Regime::Free],
                );
            }
        }
        Regime::Capped => {
            let delta_sq = capped_sq - u;
            if f + f1 * delta_sq - margin(delta_sq) <= two_max {
                (regime, threshold_sq) = leave_regime(
                    FreeLaw::of(piece, road_force_n),
                    Crossing::downwards(two_max),
                    u,
                    f,
                    capped_sq,
                    [Regime::Capped, Regime::Free],
                );
            }
        }
        Regime::Free => {}
    }
    let expansion = Expansion::at(t, h, speed_mps, y, f, f1_per_speed);
    let mut next_sq = match regime {
        Regime::Brake => brake_sq,
        Regime::Capped => capped_sq,
        Regime::Free => expansion.free_step_sq::<FOURTH_ORDER>(t, u, h, speed_mps, y, f),
    };
    if regime == Regime::Free {
        // (A step switched to the free law above starts beyond its threshold: f there is
        // outside the free range, so no crossing is searched back.) Over the step f stays
        // within `margin_f` of its linear course from f to `end_f`: the margin for the
        // longest free step (`MAX_STEP_M` at up to twice the capped rate, as f grows within
        // a step), the same for every step of the piece. A crossing of a threshold needs
        // f (where f' does not point towards it) or `end_f` (where it does) within the
        // margin of it; written as short-circuit tests in that order (the usual step, f'
        // pointing away from the brake threshold and f far from both, decides in three
        // comparisons; one `end_f < low || end_f > high` measured 15-25 % slower). Where
        // both tests hold (margins over half the gap between the thresholds, 0.52 at most on
        // the shipped pieces against 1.45), the brake threshold is searched.
        let end_f = f + f1 * (next_sq - u);
        let margin_f = margin(2.0 * MAX_STEP_M * two_max);
        let (low, high) = (two_min + margin_f, two_max - margin_f);
        let below = f < low || (f1 < 0.0 && end_f < low);
        if below || f > high || (f1 > 0.0 && end_f > high) {
            let (crossing, other) = if below {
                (Crossing::downwards(two_min), Regime::Brake)
            } else {
                (Crossing::upwards(two_max), Regime::Capped)
            };
            (regime, threshold_sq) = leave_regime(
                FreeLaw::of(piece, road_force_n),
                crossing,
                u,
                f,
                next_sq,
                [Regime::Free, other],
            );
            next_sq = match regime {
                Regime::Brake => brake_sq,
                Regime::Capped => capped_sq,
                Regime::Free => next_sq,
            };
        }
    }
    let mode = match regime {
        Regime::Brake => ProfileMode::Brake,
        Regime::Free | Regime::Capped => piece.mode,
    };
    let stop_sq = smaller(bound_sq, threshold_sq);
    if next_sq >= stop_sq {
        // Reaching the bound inside the step, at the fraction r of the step: exact for the
        // constant rates; for the free law the expansion's inverse to third order, from
        // u(x) - u = f x + f' f x^2/2 + (f'' f + f'^2) f x^3/6 with rho = (bound - u) / (h f):
        //   r = rho (1 - a rho / 2 + (a^2 / 3 - h^2 f''/6 f) rho^2).
        let fraction = match regime {
            Regime::Free => {
                let Expansion { a, h2_f2_sixth, hf } = expansion;
                let rho = (stop_sq - u) / hf;
                rho * (1.0 - 0.5 * a * rho + (a * a * (1.0 / 3.0) - h2_f2_sixth * f) * (rho * rho))
            }
            Regime::Brake | Regime::Capped => (stop_sq - u) / (next_sq - u),
        }
        .clamp(0.0, 1.0);
        Step {
            distance_m: h * fraction,
            speed_sq: stop_sq,
            mode,
            regime,
            reached: Reached::Bound,
        }
    } else {
        let reached = if h >= remaining_m {
            Reached::End
        } else {
            Reached::Step
        };
        Step {
            distance_m: h,
            speed_sq: next_sq,
            mode,
            regime,
            reached,
        }
    }
}

/// [`taylor_step`] over a whole segment of `length_m` (at most [`MAX_STEP_M`]) where it is
/// decided without locating a crossing: the step stays in one regime by the same tests
/// (free: f and its linear estimate at the step's end inside the thresholds narrowed by
/// the curvature margin; brake or capped: the estimate widened by it on the far side) and
/// ends below `bound_sq`. Then the result is `taylor_step`'s to the bit, from the same
/// expressions; `None` leaves the segment to it.
#[inline(always)]
pub(super) fn quick_step<const FOURTH_ORDER: bool>(
    piece: &PreparedPiece,
    thresholds: &Thresholds,
    road_force_n: f64,
    u: f64,
    speed_mps: f64,
    bound_sq: f64,
    length_m: f64,
) -> Option<(f64, ProfileMode)> {
    let t = &piece.taylor;
    let y = 1.0 / u;
    let h = length_m;
    let (f, f1_per_speed, f1) = FreeLaw::of(piece, road_force_n).terms(u, speed_mps, y);
    let two_min = 2.0 * thresholds.min_coasting_deceleration_mps2;
    let two_max = 2.0 * thresholds.max_deceleration_mps2;
    let margin = |delta_sq: f64| 0.5 * piece.second_derivative_bound * (delta_sq * delta_sq);
    let margin_f = margin(2.0 * MAX_STEP_M * two_max);
    let (low, high) = (two_min + margin_f, two_max - margin_f);
    // (Each test is written so that a NaN fails it: the segment is then `taylor_step`'s.)
    let (next_sq, mode) = if f >= low && f <= high {
        let next_sq = Expansion::at(t, h, speed_mps, y, f, f1_per_speed)
            .free_step_sq::<FOURTH_ORDER>(t, u, h, speed_mps, y, f);
        let end_f = f + f1 * (next_sq - u);
        let stays_free = end_f >= low && end_f <= high;
        stays_free.then_some((next_sq, piece.mode))
    } else if f < two_min {
        let brake_sq = u + 2.0 * thresholds.braking_deceleration_mps2 * h;
        let delta_sq = brake_sq - u;
        let stays_braking = f + f1 * delta_sq + margin(delta_sq) < two_min;
        stays_braking.then_some((brake_sq, ProfileMode::Brake))
    } else if f > two_max {
        let capped_sq = u + two_max * h;
        let delta_sq = capped_sq - u;
        let stays_capped = f + f1 * delta_sq - margin(delta_sq) > two_max;
        stays_capped.then_some((capped_sq, piece.mode))
    } else {
        None
    }?;
    (next_sq < bound_sq).then_some((next_sq, mode))
}

/// The free law's Taylor terms at a step's start that do not depend on the order:
/// `a = h f'`, `h^2 f''/6` and `h f`.
#[derive(Debug, Clone, Copy)]
struct Expansion {
    a: f64,
    h2_f2_sixth: f64,
    hf: f64,
}

impl Expansion {
    #[inline(always)]
    fn at(
        t: &TaylorCoefficients,
        h: f64,
        speed_mps: f64,
        y: f64,
        f: f64,
        f1_per_speed: f64,
    ) -> Self {
        Expansion {
            a: h * t.f1_constant + speed_mps * (h * f1_per_speed),
            h2_f2_sixth: speed_mps
                * ((h * h) * (y * y) * (t.f2_sixth_polynomial[0] + t.f2_sixth_polynomial[1] * y)),
            hf: h * f,
        }
    }

    /// `u(x + h)` under the free law from `u` (where f is `f`, `y = 1/u`): the Taylor
    /// expansion (derivatives of f in u marked ') to fourth order,
    /// `h f + h^2/2 f' f + h^3/6 (f'' f^2 + f'^2 f) + h^4/24 (f''' f^3 + 4 f'' f' f^2 + f'^3 f)`,
    /// summed with `a = h f'` as
    /// `h f (1 + a/2 + a^2 (1/6 + a/24) + h^2 f''/6 f (1 + a) + h^3 f'''/24 f^2)`;
    /// or to third order (`FOURTH_ORDER` false), `h f (1 + a/2 + a^2/6 + h^2 f''/6 f)`.
    /// Summed as a tree rather than by Horner's rule: everything that needs only u, 1/u and
    /// h runs beside the square root.
    #[inline(always)]
    fn free_step_sq<const FOURTH_ORDER: bool>(
        self,
        t: &TaylorCoefficients,
        u: f64,
        h: f64,
        speed_mps: f64,
        y: f64,
        f: f64,
    ) -> f64 {
        let Expansion { a, h2_f2_sixth, hf } = self;
        // Multiplications by the constants' reciprocals: a division by 6 or 24 would stay
        // a division (not exact in binary) on the loop-carried chain.
        const SIXTH: f64 = 1.0 / 6.0;
        const TWENTY_FOURTH: f64 = 1.0 / 24.0;
        let first = hf * (0.5 * a);
        if FOURTH_ORDER {
            let h3_f3_twenty_fourth = speed_mps
                * ((h * h)
                    * h
                    * (y * y * y)
                    * (t.f3_twenty_fourth_polynomial[0] + t.f3_twenty_fourth_polynomial[1] * y));
            let in_a = (hf * (SIXTH + TWENTY_FOURTH * a)) * (a * a);
            let in_f2 = (hf * (h2_f2_sixth * f)) * (1.0 + a);
            let in_f3 = hf * (h3_f3_twenty_fourth * (f * f));
            (u + hf) + (first + (in_a + (in_f2 + in_f3)))
        } else {
            let in_a = (hf * SIXTH) * (a * a);
            let in_f2 = hf * (h2_f2_sixth * f);
            (u + hf) + (first + (in_a + in_f2))
        }
    }
}

/// `piece`'s free law on a road exerting `road_force_n`: what the step's start and the
/// regime changes evaluate, passed by value to the latter (so that the hot loop's copy of
/// the piece stays in registers).
#[derive(Debug, Clone, Copy)]
struct FreeLaw {
    two_inverse_mass: f64,
    constant_force_n: f64,
    quadratic_n_s2_per_m2: f64,
    power_w: f64,
    linear_n_s_per_m: f64,
    f1_constant: f64,
    f1_polynomial: [f64; 2],
}

impl FreeLaw {
    #[inline(always)]
    fn of(piece: &PreparedPiece, road_force_n: f64) -> Self {
        FreeLaw {
            two_inverse_mass: piece.taylor.two_inverse_mass,
            constant_force_n: road_force_n + piece.constant_force_n,
            quadratic_n_s2_per_m2: piece.quadratic_n_s2_per_m2,
            power_w: piece.power_w,
            linear_n_s_per_m: piece.linear_n_s_per_m,
            f1_constant: piece.taylor.f1_constant,
            f1_polynomial: piece.taylor.f1_polynomial,
        }
    }

    /// `f = du/dx`, `f' / V` and `f'` (derivatives in u) at `u`, with `speed_mps = sqrt(u)`
    /// and `inverse_u = 1/u` given (the step has both already).
    #[inline(always)]
    fn terms(&self, u: f64, speed_mps: f64, inverse_u: f64) -> (f64, f64, f64) {
        let f_constant =
            self.two_inverse_mass * (self.constant_force_n + self.quadratic_n_s2_per_m2 * u);
        let f_per_speed =
            self.two_inverse_mass * (self.power_w + self.linear_n_s_per_m * u) * inverse_u;
        let f = f_constant + speed_mps * f_per_speed;
        let f1_per_speed = inverse_u * (self.f1_polynomial[0] + self.f1_polynomial[1] * inverse_u);
        let f1 = self.f1_constant + speed_mps * f1_per_speed;
        (f, f1_per_speed, f1)
    }

    /// `f` and `f'` at `u` (above 0).
    fn slope(&self, u: f64) -> (f64, f64) {
        let (f, _, f1) = self.terms(u, u.sqrt(), 1.0 / u);
        (f, f1)
    }
}

/// A threshold of f and the direction in which a step would cross it.
#[derive(Debug, Clone, Copy)]
struct Crossing {
    threshold: f64,
    rising: bool,
}

impl Crossing {
    fn upwards(threshold: f64) -> Self {
        Crossing {
            threshold,
            rising: true,
        }
    }

    fn downwards(threshold: f64) -> Self {
        Crossing {
            threshold,
            rising: false,
        }
    }
}

/// A step from `u` (where f is `f`) towards `end_sq` in regime `[current, other]`'s first,
/// whose f may `crossing` into the second's range: the regime to take the step in and
/// where it must end (infinite if it need not). A crossing within 1e-9 of the step from
/// its start switches the regime for the whole step instead, which bounds the steps at one
/// threshold to a few. (Off the hot path: most steps stay in their regime.)
#[cold]
#[inline(never)]
fn leave_regime(
    law: FreeLaw,
    crossing: Crossing,
    u: f64,
    f: f64,
    end_sq: f64,
    [current, other]: [Regime; 2],
) -> (Regime, f64) {
    match crossing_sq(&law, crossing, u, f, end_sq) {
        Some(at_sq) if at_sq - u > 1e-9 * (end_sq - u) => (current, at_sq),
        Some(_) => (other, f64::INFINITY),
        None => (current, f64::INFINITY),
    }
}

/// Where the free law's `f` crosses the threshold (upwards if rising, else downwards)
/// between `from_sq`, where it is `f_from` (at or before the threshold), and `to_sq`, if it
/// is past the threshold there: the root, to rounding, by Newton's method kept inside the
/// bracket (bisection where Newton would leave it). `from_sq` itself when `f_from` is the
/// threshold.
fn crossing_sq(
    law: &FreeLaw,
    Crossing { threshold, rising }: Crossing,
    from_sq: f64,
    f_from: f64,
    to_sq: f64,
) -> Option<f64> {
    let sign = if rising { 1.0 } else { -1.0 };
    // The gap to the threshold, negative before it and positive past it.
    let gap = |f: f64| sign * (f - threshold);
    let (f_to, _) = law.slope(to_sq);
    let (gap_from, gap_to) = (gap(f_from), gap(f_to));
    // (Written so that a NaN finds no crossing.)
    let past_at_end = gap_to >= 0.0;
    if !past_at_end || gap_from > 0.0 {
        return None;
    }
    if gap_from == 0.0 {
        return Some(from_sq);
    }
    if gap_to == 0.0 {
        return Some(to_sq);
    }
    let (mut low_sq, mut high_sq) = (from_sq, to_sq);
    // Start from the secant through the bracket's ends.
    let mut x_sq = low_sq + (high_sq - low_sq) * gap_from / (gap_from - gap_to);
    for _ in 0..100 {
        let (f_x, f1_x) = law.slope(x_sq);
        let gap_x = gap(f_x);
        if gap_x == 0.0 {
            return Some(x_sq);
        }
        if gap_x < 0.0 {
            low_sq = x_sq;
        } else {
            high_sq = x_sq;
        }
        let newton_sq = x_sq - (f_x - threshold) / f1_x;
        let next_sq = if newton_sq > low_sq && newton_sq < high_sq {
            newton_sq
        } else {
            0.5 * (low_sq + high_sq)
        };
        let converged = (next_sq - x_sq).abs() <= 4.0 * f64::EPSILON * x_sq
            || high_sq - low_sq <= 4.0 * f64::EPSILON * high_sq;
        if converged {
            return Some(next_sq);
        }
        x_sq = next_sq;
    }
    Some(x_sq)
}

#[cfg(test)]
mod tests;

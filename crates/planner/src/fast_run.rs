//! The backward pass's fast path: runs of consecutive segments upstream, each integrated
//! in one step ([`crate::integrate::single_step`]'s arithmetic, on the piece found once per
//! run instead of once per segment), with the pass's running totals in registers.
//!
//! Along a long horizon of short segments nearly every segment is such a step; a run stops
//! at the first segment that holds a critical point, reaches the envelope, or needs the
//! general integration (a piece below the style's coasting window, a regime or piece bound
//! inside it, a step longer than [`crate::integrate::MAX_STEP_M`] on a piece without closed
//! form, or a segment longer than [`crate::profile::PROFILE_POINT_SPACING_M`], which gets
//! points inside it). The points written and the totals are exactly those of the general
//! path.

use crate::deceleration::{PreparedPiece, Retardation, TaylorOrder};
use crate::integrate::{larger, locate, step_on_piece, Thresholds};
use crate::mode::ProfileMode;
use crate::profile::{ProfilePoint, PROFILE_POINT_SPACING_M};
use crate::profile_buffer::ProfileBuffer;

/// What a run reads.
pub(crate) struct RunInput<'a> {
    /// Segment boundaries, m (one more than segments).
    pub boundaries_m: &'a [f64],
    /// Envelope per segment, m/s.
    pub cruise_speed_mps: &'a [f64],
    /// Slope sine and cosine per segment.
    pub slope_sin_cos: &'a [[f64; 2]],
    /// Offset of the next critical point upstream (minus infinity if none), m: the run
    /// stops at the segment that holds it.
    pub critical_floor_m: f64,
    /// The vehicle's retarding characteristic.
    pub retardation: &'a Retardation,
    /// Deceleration limits.
    pub thresholds: &'a Thresholds,
}

/// The pass's state at a boundary, carried through a run.
#[derive(Debug, Clone, Copy)]
pub(crate) struct RunState {
    /// Boundary reached: the segments from this index on are done.
    pub index: usize,
    /// Speed^2 at that boundary, m^2/s^2.
    pub speed_sq: f64,
    /// Offset and speed of the last point written, m and m/s.
    pub last_offset_m: f64,
    /// See `last_offset_m`.
    pub last_speed_mps: f64,
    /// Time to drive the profile from here to the end, s.
    pub elapsed_s: f64,
    /// Length of brake stretches from here to the end, m.
    pub braking_m: f64,
    /// Retardation piece used last.
    pub piece_hint: usize,
    /// Mode of the stretch just downstream.
    pub mode_downstream: ProfileMode,
}

/// Advances `state` upstream over as many segments as the fast path covers, writing one
/// point per segment (in reverse order) into `points`.
#[inline(always)]
pub(crate) fn run(input: &RunInput<'_>, points: &mut ProfileBuffer, state: &mut RunState) {
    let pieces = input.retardation.prepared();
    let mut s = *state;
    while s.index > 0 {
        let u = larger(s.speed_sq, 0.0);
        let piece_index = locate(pieces, u, s.piece_hint);
        let piece = pieces[piece_index];
        if !(u >= piece.lower_speed_sq && u < piece.upper_speed_sq) {
            // Not reached (`locate` finds the piece holding u); leaves it to the general path.
            break;
        }
        if piece.below_coasting_window {
            // Below the coasting window, the general path's (`Thresholds::for_piece`): a
            // third and fourth instance of the loop, inlined or not, cost the two hot ones
            // 3-16 % more instructions per segment on the benchmark, which has no such piece
            // (docs/benchmarks.md, tenth session).
            break;
        }
        let on_piece = match (piece.closed_form, piece.order) {
            (true, _) => run_on_piece::<true, true>(input, points, &mut s, &piece, piece_index),
            (false, TaylorOrder::Fourth) => {
                run_on_piece::<false, true>(input, points, &mut s, &piece, piece_index)
            }
            (false, TaylorOrder::Third) => {
                run_on_piece::<false, false>(input, points, &mut s, &piece, piece_index)
            }
        };
        if !on_piece {
            break;
        }
    }
    *state = s;
}

/// Advances `state` (cruising, at a boundary below the horizon's end) upstream while the
/// envelope does not rise and no critical point is inside: what the general path does
/// there, the profile at the envelope (a step where it rises downstream), no totals.
///
/// Between steps the envelope is constant, and so is the profile: those segments are
/// written through zipped reversed iterators, as in [`run_on_piece`].
#[inline(always)]
pub(crate) fn cruise(input: &RunInput<'_>, points: &mut ProfileBuffer, state: &mut RunState) {
    let mut s = *state;
    loop {
        let index = s.index;
        let speed_mps = larger(s.speed_sq, 0.0).sqrt();
        let slots = points.free_front(index);
        let mut written = 0;
        for ((&start_m, &cap_mps), slot) in input.boundaries_m[..index]
            .iter()
            .zip(&input.cruise_speed_mps[..index])
            .zip(slots)
            .rev()
        {
            // (`!=` is true for a NaN speed: it stops the run too.)
            if input.critical_floor_m >= start_m || cap_mps * cap_mps != s.speed_sq {
                break;
            }
            *slot = ProfilePoint {
                offset_m: start_m,
                speed_mps,
                mode: ProfileMode::Cruise,
            };
            written += 1;
        }
        points.commit_front(written);
        s.index = index - written;
        if written > 0 {
            s.last_offset_m = input.boundaries_m[s.index];
            s.last_speed_mps = speed_mps;
        }
        if s.index == 0 {
            break;
        }
        // The segment that ended the constant stretch: a step up to its envelope (which
        // rises going forwards) continues the run; anything else is the general path's.
        let segment = s.index - 1;
        let start_m = input.boundaries_m[segment];
        let cap_mps = input.cruise_speed_mps[segment];
        let cap_sq = cap_mps * cap_mps;
        // (Named, not `!(a > b)` inline: a NaN must stop the run too.)
        let steps_up = s.speed_sq > cap_sq;
        if input.critical_floor_m >= start_m || !steps_up {
            break;
        }
        let end_m = input.boundaries_m[s.index];
        push_cruise(points, &mut s, end_m, cap_sq);
        s.speed_sq = cap_sq;
        push_cruise(points, &mut s, start_m, cap_sq);
        s.index = segment;
    }
    *state = s;
}

/// `Pass::push` of a cruise point (no totals), with the last point in registers.
#[inline(always)]
fn push_cruise(points: &mut ProfileBuffer, s: &mut RunState, offset_m: f64, speed_sq: f64) {
    let speed_mps = larger(speed_sq, 0.0).sqrt();
    if s.last_offset_m == offset_m && s.last_speed_mps == speed_mps {
        return;
    }
    points.push_front(ProfilePoint {
        offset_m,
        speed_mps,
        mode: ProfileMode::Cruise,
    });
    s.last_offset_m = offset_m;
    s.last_speed_mps = speed_mps;
}

/// The run's segments on `piece` (`CLOSED_FORM` is `piece.closed_form`, `FOURTH_ORDER`
/// whether `piece.order` is [`TaylorOrder::Fourth`]): true if it stopped
/// because u left the piece, false if the segment needs the general path.
///
/// The segments, their envelope and slope are read through reversed iterators zipped with
/// the output's free slots (room for one point per segment is made first), so that the
/// loop has no bounds or capacity checks; the point at a segment's start never repeats the
/// last one (its offset is lower), so neither is that checked.
#[inline(always)]
fn run_on_piece<const CLOSED_FORM: bool, const FOURTH_ORDER: bool>(
    input: &RunInput<'_>,
    points: &mut ProfileBuffer,
    state: &mut RunState,
    piece: &PreparedPiece,
    piece_index: usize,
) -> bool {
    let mut s = *state;
    let index = s.index;
    let starts_m = &input.boundaries_m[..index];
    let caps_mps = &input.cruise_speed_mps[..index];
    let slopes = &input.slope_sin_cos[..index];
    let slots = points.free_front(index);
    // sqrt(u) of the current boundary: computed once, then the point's speed.
    let mut speed_mps = larger(s.speed_sq, 0.0).sqrt();
    let mut end_m = input.boundaries_m[index];
    let mut written = 0;
    let mut left_piece = false;
    // On pieces without closed form u > 0 (checked here once: every step only raises u),
    // so u is speed_sq itself, one operation less on the loop-carried chain. (Not
    // `u <= 0`: a NaN must stop the run too.) The last point written is the boundary's
    // own (its offset and speed are `end_m` and `speed_mps`, then each segment's start):
    // the loop keeps one copy of each; anything else is the general path's.
    let positive = s.speed_sq > 0.0;
    if (!CLOSED_FORM && !positive) || s.last_offset_m != end_m || s.last_speed_mps != speed_mps {
        return false;
    }
    let (mut elapsed_s, mut braking_m) = (s.elapsed_s, s.braking_m);
    // (Zipped forwards, then reversed: one index for all four, the slices being of one
    // length.)
    for (((&start_m, &cap_mps), &[sin_alpha, cos_alpha]), slot) in
        starts_m.iter().zip(caps_mps).zip(slopes).zip(slots).rev()
    {
        let cap_sq = cap_mps * cap_mps;
        let u = if CLOSED_FORM {
            larger(s.speed_sq, 0.0)
        } else {
            s.speed_sq
        };
        // (u >= speed_sq: reaching the envelope is one comparison.)
        if input.critical_floor_m >= start_m || u >= cap_sq {
            break;
        }
        let length_m = end_m - start_m;
        // (A longer segment gets points inside it: the general path's.)
        if CLOSED_FORM && length_m > PROFILE_POINT_SPACING_M {
            break;
        }
        // (`run` found u on the piece, and u only grows: only the upper bound can be left.)
        let below_upper = u < piece.upper_speed_sq;
        if !below_upper {
            left_piece = true;
            break;
        }
        let road_force_n = input.retardation.road_force_n(sin_alpha, cos_alpha);
        let Some(end) = step_on_piece::<CLOSED_FORM, FOURTH_ORDER>(
            piece,
            input.thresholds,
            road_force_n,
            u,
            speed_mps,
            length_m,
            cap_sq,
        ) else {
            break;
        };
        s.speed_sq = end.speed_sq;
        s.mode_downstream = end.mode;
        // `Pass::push`, with the last point and the totals in registers; the step's mode
        // is never cruise, so the totals always count.
        let start_speed_mps = if CLOSED_FORM {
            larger(end.speed_sq, 0.0)
        } else {
            end.speed_sq
        }
        .sqrt();
        let mean_speed_mps = 0.5 * (start_speed_mps + speed_mps);
        // (`Pass::push` adds nothing for a zero mean speed; off closed form the speeds are
        // positive.)
        if !CLOSED_FORM || mean_speed_mps > 0.0 {
            elapsed_s += length_m / mean_speed_mps;
        }
        if end.mode == ProfileMode::Brake {
            braking_m += length_m;
        }
        *slot = ProfilePoint {
            offset_m: start_m,
            speed_mps: start_speed_mps,
            mode: end.mode,
        };
        written += 1;
        speed_mps = start_speed_mps;
        end_m = start_m;
    }
    points.commit_front(written);
    if written > 0 {
        s.piece_hint = piece_index;
    }
    s.index = index - written;
    s.last_offset_m = end_m;
    s.last_speed_mps = speed_mps;
    s.elapsed_s = elapsed_s;
    s.braking_m = braking_m;
    *state = s;
    left_piece
}

#[cfg(test)]
mod tests;

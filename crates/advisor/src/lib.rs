//! The rtdas real-time advisor (issue 4, point 5): a sans-IO state machine that turns
//! snapshots of the road ahead and vehicle positions into "release the gas pedal" advice.
//!
//! # Data flow
//!
//! ```text
//! Event::Horizon(PathHorizon) ──► PathProfile::update ──► profile in path offsets
//!                                  (incremental backward pass, certainty pass)
//! Event::Position / VehicleSpeed / Tick ──► checks (fresh, consistent) ──► lookup ──► Advisory
//! ```
//!
//! The advisor ([`Advisor`]) knows nothing of CAN: the ADASIS reconstructor turns frames
//! into [`rtdas_horizon::PathHorizon`] snapshots and positions, and [`CanAdvisor`] joins
//! the two; [`SpeedSignal`] decodes the vehicle's own speed from a frame of its bus (a DBC
//! signal, [`SignalLayout`]) for [`CanAdvisor::vehicle_speed`]; the CLI prints the
//! advisories as JSON lines. Time is an input (`now_s` on every
//! [`Event`]); nothing here reads a clock.
//!
//! # Planning ([`PathProfile`])
//!
//! A snapshot is planned with the planner's public API (envelope, critical points,
//! `backward_pass_into`), kept in path offsets so that positions need no conversion.
//! When a snapshot continues the previous one (same path, the old road kept up to some
//! boundary, new road at the far end, old road possibly forgotten at the start), only a
//! tail is re-passed, and the old profile is kept where the new pass merges into it; the
//! result equals `Planner::plan` on the snapshot. The envelope and the critical points
//! are kept likewise between two segments driven at their legal speed that bound the
//! changes (a bend run never spans such a segment). A second pass with a stop at the end
//! finds how far the profile is *certain*: the horizon's end is where knowledge ends,
//! not a stop, and no road after it can change the profile before
//! [`PathProfile::certain_end_m`].
//!
//! # Advice ([`Advisory`])
//!
//! On each position update (a lookup with a forward-moving cursor, no replanning):
//!
//! * `release_gas`: the release point for the *current* speed (where the profile drops
//!   below it; at cruise speed the planner's release point) lies within the preview
//!   (`preview_s` of driving, a setting); `due` when it is one reaction time ahead or less:
//!   the seed's trigger, vehicle speed at or above the profile speed, with the driver's
//!   reaction time as the lead. It carries the distance and time to the release, the
//!   critical point's kind, distance and speed, and the arrival speed there.
//! * `brake_needed`: on a coast or regen stretch the vehicle is faster than the profile by
//!   more than `brake_margin_mps` (its coasting curve stays above the profile to the
//!   target), or on a brake stretch it is at or above the profile. Once raised it holds
//!   until the vehicle is `brake_hysteresis_mps` below those thresholds, so a driver braking
//!   along the profile sees one message, not a flicker with a due `release_gas` (on the
//!   Andorra la Vella - Pas de la Casa replay of the ICE car: 158 episodes shorter than 1 s
//!   between two `brake_needed` without it, 6 with it, each a short cruise between two
//!   brake stretches).
//! * `clear`: nothing within the preview.
//! * `no_advice` with a reason ([`NoAdviceReason`]): no data (or no speed) yet, the source has no
//!   horizon, the position is stale (older than `stale_after_s` on the events' clock),
//!   the advice needs the profile beyond its certain end, the position is on another path
//!   or outside the horizon, time went backwards, an input was not finite, or the
//!   position's speed and the vehicle's own speed disagree (beyond `speed_mismatch_mps`
//!   plus `speed_mismatch_fraction` of the larger). Stale or inconsistent data never
//!   produce advice; a clean position restores it at once.
//!
//! Between profile points the square of the speed is interpolated linearly (exact under
//! constant deceleration, seed eq. 5.30). The position is dead-reckoned from the last
//! POSITION with the freshest speed (a newer `VehicleSpeed` wins; one of the last
//! `stale_after_s` stands in for a POSITION without a speed). [`Advisor::handle`]
//! returns an advisory when it changes (type or `no_advice` reason) and at every update
//! of a running `release_gas` countdown or `brake_needed`.

mod advisor;
mod advisory;
mod can;
mod event;
mod lookup;
mod path_profile;
mod road_inputs;
mod settings;
mod signal_layout;
mod snapshot_match;
mod speed_signal;
mod tail_pass;

pub use crate::advisor::Advisor;
pub use crate::advisory::{Advisory, BrakeNeeded, Clear, NoAdvice, NoAdviceReason, ReleaseGas};
pub use crate::can::CanAdvisor;
pub use crate::event::Event;
pub use crate::path_profile::{PathCritical, PathPoint, PathProfile, ReplanReport};
pub use crate::settings::{AdvisorSettings, SettingsError};
pub use crate::signal_layout::{LayoutError, ShortFrame, SignalLayout, SignalSpec};
pub use crate::speed_signal::{
    SpeedFrameError, SpeedSignal, SpeedUnit, UnitError, ValueCode, MAX_PLAUSIBLE_SPEED_MPS,
    NEGATIVE_TOLERANCE_MPS,
};

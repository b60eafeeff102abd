//! The rtdas driver display (issue 6, point 2): a drive replayed in real time (or faster)
//! on a local web page, the cue as a driver would see it, the road ahead, and the speed
//! against the profile.
//!
//! # Data flow
//!
//! ```text
//! Horizon + Planner ──► build_replay (plan → advised drive → ADASIS provider frames
//!                        → CanAdvisor) ──► Replay ──► write_replay (JSON lines)
//! replay file text ──► parse_replay ──► ParsedReplay (sound samples + bad lines)
//! ParsedReplay ──► Dashboard (axum, IO edge) ──► /events: Playback → display_frame → SSE
//! ```
//!
//! Everything but [`server`]'s functions is sans-IO: the replay model, its file format
//! (`docs/formats.md`), the cue and strip the page shows ([`display_frame`]) and the
//! playback schedule ([`Playback`], wall time an input) are plain functions. The page
//! (`assets/`) is embedded in the binary; it loads nothing from the network.

mod build;
mod labels;
mod page_header;
mod parse;
mod playback;
mod replay;
pub mod server;
mod view;
mod write;

pub use crate::build::{build_replay, header, BuildError, BuildSettings, ReplaySource};
pub use crate::labels::{kind_label, no_advice_title};
pub use crate::page_header::{page_header, PageHeader, PROBLEMS_SHOWN};
pub use crate::parse::{parse_replay, LineError, LineProblem, ParsedReplay};
pub use crate::playback::{Playback, SpeedupError};
pub use crate::replay::{
    CriticalMark, CruiseStep, ProfileMark, ReleaseMark, Replay, ReplayHeader, Sample, ValueProblem,
    REPLAY_FORMAT, REPLAY_VERSION,
};
pub use crate::server::{Dashboard, DashboardSettings};
pub use crate::view::{
    ahead, cue, display_frame, profile_speed_mps, Ahead, AheadCritical, AheadPoint, AheadStep, Cue,
    DisplayFrame, ViewSettings,
};
pub use crate::write::{header_line, sample_line, write_replay};

//! When each sample goes to the page, sans-IO: the caller says how much wall time has
//! passed since the playback started; the playback says which samples are due.
//!
//! Replay time runs `speedup` times faster than wall time. Of the samples that fell due
//! since the last call only those that change the cue (its state, `due`, or the no-advice
//! reason) and the newest one are sent, so a fast replay sends a bounded number of frames
//! per call and never skips a cue.

use rtdas_advisor::{Advisory, NoAdviceReason};
use thiserror::Error;

use crate::replay::Sample;

/// What makes a cue look different on the page.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum CueKey {
    Release { due: bool },
    Brake,
    Clear,
    NoAdvice(NoAdviceReason),
}

impl CueKey {
    fn of(advisory: &Advisory) -> Self {
        match advisory {
            Advisory::ReleaseGas(release) => CueKey::Release { due: release.due },
            Advisory::BrakeNeeded(_) => CueKey::Brake,
            Advisory::Clear(_) => CueKey::Clear,
            Advisory::NoAdvice(no_advice) => CueKey::NoAdvice(no_advice.reason),
        }
    }
}

/// The speedup is not a positive, finite number.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
#[error("speedup {0}: must be a finite number above 0")]
pub struct SpeedupError(pub f64);

/// The schedule of one playback (one page connection).
#[derive(Debug, Clone)]
pub struct Playback {
    times_s: Vec<f64>,
    keys: Vec<CueKey>,
    speedup: f64,
    next: usize,
    last_key: Option<CueKey>,
}

impl Playback {
    /// A playback of `samples` (in time order) from the first, `speedup` times real time.
    pub fn new(samples: &[Sample], speedup: f64) -> Result<Self, SpeedupError> {
        if !(speedup.is_finite() && speedup > 0.0) {
            return Err(SpeedupError(speedup));
        }
        Ok(Playback {
            times_s: samples.iter().map(|sample| sample.time_s).collect(),
            keys: samples
                .iter()
                .map(|sample| CueKey::of(&sample.advisory))
                .collect(),
            speedup,
            next: 0,
            last_key: None,
        })
    }

    /// Replay time at `elapsed_s` of wall time since the start, s (the first sample's time
    /// at 0).
    pub fn replay_time_s(&self, elapsed_s: f64) -> f64 {
        self.times_s.first().copied().unwrap_or(0.0) + elapsed_s * self.speedup
    }

    /// The indices of the samples to send at `elapsed_s` (wall time since the start, s):
    /// of those due and not sent yet, each that changes the cue, and the newest.
    pub fn due(&mut self, elapsed_s: f64) -> Vec<usize> {
        let now_s = self.replay_time_s(elapsed_s);
        let end = self.next + self.times_s[self.next..].partition_point(|&time_s| time_s <= now_s);
        let mut send = Vec::new();
        for index in self.next..end {
            let key = self.keys[index];
            if self.last_key != Some(key) || index + 1 == end {
                send.push(index);
                self.last_key = Some(key);
            }
        }
        self.next = end;
        send
    }

    /// Wall time from `elapsed_s` until the next sample falls due, s (0 if one is due
    /// already); `None` when every sample has been sent.
    pub fn wait_s(&self, elapsed_s: f64) -> Option<f64> {
        let next_s = *self.times_s.get(self.next)?;
        Some(((next_s - self.replay_time_s(elapsed_s)) / self.speedup).max(0.0))
    }

    /// Whether every sample has been sent.
    pub fn is_finished(&self) -> bool {
        self.next == self.times_s.len()
    }
}

//! Which frames `rtdas advise` reads as what: the speed message's (`--speed-signal`) to the
//! speed signal, whatever its length and whatever `--id` says; the others, 8 bytes long
//! and of `--id` (all ids without it), to the ADASIS reconstructor.

use std::collections::BTreeSet;

use anyhow::{anyhow, bail, Result};
use rtdas_adasis::candump::frame_text;
use rtdas_adasis::{CanId, Frame};
use rtdas_advisor::{SpeedFrameError, SpeedSignal};

/// What a reading thread hands over.
pub enum Input {
    /// An ADASIS frame received at `time_s` (s).
    Frame {
        /// Reception time, s.
        time_s: f64,
        /// The frame.
        frame: Frame,
    },
    /// A vehicle speed sample received at `time_s` (s).
    Speed {
        /// Reception time, s.
        time_s: f64,
        /// The decoded speed, m/s.
        speed_mps: f64,
    },
    /// A frame of the speed message whose sample is not used, and why (for standard error).
    SpeedNotUsed(String),
    /// Reading stopped.
    Failed(anyhow::Error),
}

/// The vehicle speed signal and the name it was given (`MESSAGE.SIGNAL`).
pub struct NamedSpeedSignal {
    /// The signal.
    pub signal: SpeedSignal,
    /// `MESSAGE.SIGNAL` as on the command line.
    pub name: String,
}

/// Sends each frame to the ADASIS reconstructor or the speed signal (see the module).
pub struct FrameRouter {
    adasis_ids: BTreeSet<u32>,
    speed: Option<NamedSpeedSignal>,
}

impl FrameRouter {
    /// ADASIS frames of `adasis_ids` (all if empty), the speed message's to `speed`.
    /// Refuses a speed message whose id is also one of `adasis_ids`.
    pub fn new(adasis_ids: BTreeSet<u32>, speed: Option<NamedSpeedSignal>) -> Result<Self> {
        if let Some(speed) = &speed {
            let id = speed.signal.id();
            if adasis_ids.contains(&id.raw()) {
                bail!(
                    "--speed-signal {}: its message id {id} is also given with --id; the speed \
                     message and the ADASIS frames need different ids",
                    speed.name
                );
            }
        }
        Ok(FrameRouter { adasis_ids, speed })
    }

    /// What the frame `id` with `data` received at `time_s` is, or `None` to skip it.
    /// `place` says where it was read for messages (`line 12 of drive.log`).
    pub fn route(
        &self,
        time_s: f64,
        id: CanId,
        data: &[u8],
        place: impl Fn() -> String,
    ) -> Option<Input> {
        if let Some(speed) = self.speed.as_ref().filter(|speed| speed.signal.id() == id) {
            return Some(match speed.signal.speed_mps(data) {
                Ok(speed_mps) => Input::Speed { time_s, speed_mps },
                Err(
                    error @ (SpeedFrameError::Implausible { .. } | SpeedFrameError::Coded { .. }),
                ) => Input::SpeedNotUsed(format!(
                    "{}: frame {}: {}: {error}; sample not used",
                    place(),
                    frame_text(id, data),
                    speed.name
                )),
                Err(error @ SpeedFrameError::Short(_)) => Input::Failed(anyhow!(
                    "{}: frame {}: {}: {error}, so the DBC does not describe this bus",
                    place(),
                    frame_text(id, data),
                    speed.name
                )),
            });
        }
        if !self.adasis_ids.is_empty() && !self.adasis_ids.contains(&id.raw()) {
            return None;
        }
        let payload: [u8; 8] = data.try_into().ok()?;
        Some(Input::Frame {
            time_s,
            frame: Frame { id, payload },
        })
    }
}

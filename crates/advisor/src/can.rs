//! The advisor on a CAN bus: ADASIS v2 frames through the reconstructor into the
//! [`Advisor`] (the one place of this crate that knows CAN; the advisor itself does not).
//!
//! Per frame, the [`Reconstructor`] takes it (cheap, O(1) amortised). When a new POSITION
//! has come in, and on every [`CanAdvisor::tick`], the advisor hears about the road ahead
//! (a new [`rtdas_horizon::PathHorizon`] snapshot only when the reconstructor's revision
//! changed, or why there is none) and then about the vehicle's position. So the advisor
//! replans at most once per POSITION (10 Hz), and a stale or broken horizon reaches it as
//! `HorizonUnavailable` with the reconstructor's reason.

use rtdas_adasis::reconstruct::{Diagnostics, Reconstructor};
use rtdas_adasis::Frame;

use crate::advisor::Advisor;
use crate::advisory::Advisory;
use crate::event::Event;

/// What the advisor was last told about the road ahead.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Told {
    Nothing,
    Horizon { revision: u64 },
    Unavailable,
}

/// An [`Advisor`] fed by an ADASIS v2 [`Reconstructor`].
#[derive(Debug)]
pub struct CanAdvisor {
    reconstructor: Reconstructor,
    advisor: Advisor,
    told: Told,
    /// Reception time of the last POSITION passed on, s.
    last_position_s: Option<f64>,
}

impl CanAdvisor {
    /// Joins a reconstructor (with its byte order and limits) and an advisor.
    pub fn new(reconstructor: Reconstructor, advisor: Advisor) -> Self {
        CanAdvisor {
            reconstructor,
            advisor,
            told: Told::Nothing,
            last_position_s: None,
        }
    }

    /// The reconstructor.
    pub fn reconstructor(&self) -> &Reconstructor {
        &self.reconstructor
    }

    /// The advisor.
    pub fn advisor(&self) -> &Advisor {
        &self.advisor
    }

    /// The reconstructor's diagnostics counters.
    pub fn diagnostics(&self) -> &Diagnostics {
        self.reconstructor.diagnostics()
    }

    /// Takes one frame received at `now_s` (s, the caller's clock); returns the advisory if
    /// it changed.
    pub fn frame(&mut self, now_s: f64, frame: &Frame) -> Option<Advisory> {
        self.reconstructor.push(now_s, frame);
        let received_s = self
            .reconstructor
            .vehicle_position(now_s)
            .map(|position| position.received_s);
        if received_s.is_some() && received_s != self.last_position_s {
            self.last_position_s = received_s;
            return self.update(now_s, true);
        }
        None
    }

    /// The vehicle's own speed (wheel speed from the vehicle bus, m/s), fresher and finer
    /// than POSITION's 0.2 m/s steps; the advisor uses the newest speed it has.
    pub fn vehicle_speed(&mut self, now_s: f64, speed_mps: f64) -> Option<Advisory> {
        self.advisor
            .handle(&Event::VehicleSpeed { now_s, speed_mps })
    }

    /// Time passes (call it regularly, e.g. every 100 ms, also when no frame comes):
    /// staleness is re-evaluated and the advisor dead-reckons the position.
    pub fn tick(&mut self, now_s: f64) -> Option<Advisory> {
        self.update(now_s, false)
    }

    /// Tells the advisor about the road ahead (if that changed), then about the new
    /// position or the time.
    fn update(&mut self, now_s: f64, new_position: bool) -> Option<Advisory> {
        let revision = self.reconstructor.revision();
        let told_current =
            matches!(self.told, Told::Horizon { revision: told } if told == revision);
        let silent = self
            .last_position_s
            .is_some_and(|last_s| now_s - last_s > self.reconstructor.config().stale_after_s);
        let mut latest = None;
        if !told_current || silent {
            latest = match self.reconstructor.path_horizon(now_s) {
                Ok(path) => {
                    self.told = Told::Horizon { revision };
                    self.advisor.handle(&Event::Horizon { now_s, path: &path })
                }
                Err(why) => {
                    self.told = Told::Unavailable;
                    let reason = why.to_string();
                    self.advisor.handle(&Event::HorizonUnavailable {
                        now_s,
                        reason: &reason,
                    })
                }
            };
        }
        let position = self
            .reconstructor
            .vehicle_position(now_s)
            .filter(|_| new_position);
        let event = match position {
            Some(position) => Event::Position {
                now_s,
                path_id: position.path_id,
                path_offset_m: position.offset_m,
                speed_mps: position.speed_mps,
            },
            None => Event::Tick { now_s },
        };
        self.advisor.handle(&event).or(latest)
    }
}

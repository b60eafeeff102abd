//! The map side of ADASIS v2 for rigs and simulation, sans-IO: a route [`Horizon`] and a
//! stream of vehicle states in, timestamped CAN frames out, as a production provider sends
//! them.
//!
//! Per POSITION cycle ([`ProviderConfig::position_period_s`], 10 Hz) the provider sends, in
//! this order and [`ProviderConfig::frame_spacing_s`] apart: POSITION (age
//! [`ProviderConfig::position_age_s`]); META-DATA when due (every
//! [`ProviderConfig::meta_data_period_s`]); the next new data messages in offset order up
//! to [`ProviderConfig::horizon_length_m`] ahead of the vehicle (at most
//! [`ProviderConfig::max_data_frames_per_cycle`]); then retransmissions
//! ([`RetransmissionConfig`]). What is sent and how is in `docs/adasis.md` and
//! [`mapping`].

mod config;
mod error;
mod junctions;
pub mod mapping;
mod plan;

use rtdas_horizon::Horizon;
use serde::Serialize;

use crate::codes::{DrivingSide, MapProvider, MapVersionQuarter};
use crate::frame::{CanId, Frame};
use crate::layout::Layout;
use crate::layout_a::LAYOUT_A;
use crate::message::Message;
use crate::message_type::MessageType;
use crate::meta_data::MetaData;
use crate::path_codes::{PositionPath, SubPath};
use crate::position::Position;

pub use self::config::{CanIds, ProviderConfig, RetransmissionConfig, SideRoads, SlopeProfile};
pub use self::error::ProviderError;
use self::mapping::{wire_offset_m, MAIN_PATH_IDX};
use self::plan::{Kind, Planned};

/// Where the vehicle is at one moment, as the provider's positioning sees it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VehicleState {
    /// Time of the measurement, s (any origin; frames are timed from it).
    pub time_s: f64,
    /// Distance along the route from its start, m.
    pub offset_m: f64,
    /// Speed along the route, m/s.
    pub speed_mps: f64,
}

/// A frame with the time it goes on the bus.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimedFrame {
    /// Transmission time, s (same origin as [`VehicleState::time_s`]).
    pub time_s: f64,
    /// The frame.
    pub frame: Frame,
}

/// Counts of what a provider has sent.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct ProviderStats {
    /// Every frame.
    pub frames: u64,
    /// POSITION frames.
    pub position: u64,
    /// META-DATA frames.
    pub meta_data: u64,
    /// New data frames (SEGMENT, STUB, PROFILE SHORT, PROFILE LONG).
    pub data: u64,
    /// Retransmitted data frames (Retr set).
    pub retransmitted: u64,
    /// Completed retransmission passes.
    pub retransmission_passes: u64,
}

/// How many messages of each kind a route takes (without retransmissions).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
pub struct PlannedCounts {
    /// SEGMENT messages.
    pub segment: usize,
    /// PROFILE LONG speed-limit signs.
    pub speed_sign: usize,
    /// PROFILE SHORT curvature messages (one or two spots each).
    pub curvature: usize,
    /// PROFILE SHORT slope messages (one or two spots each).
    pub slope: usize,
    /// STUB messages of the main path's continuation at junctions (SubPathIdx 6).
    pub stub: usize,
    /// STUB messages of side roads (sub-paths).
    pub side_road: usize,
    /// Of those, side roads sent without a sub-path (SubPathIdx 5): every index 9..=63 was
    /// still in use (0 on the bundled routes).
    pub side_road_without_path: usize,
    /// PROFILE LONG point features.
    pub point: usize,
}

impl PlannedCounts {
    /// All messages.
    pub fn total(&self) -> usize {
        self.segment
            + self.speed_sign
            + self.curvature
            + self.slope
            + self.stub
            + self.side_road
            + self.point
    }
}

/// A planned message with its word precomputed (counter 0, Retr clear).
#[derive(Debug, Clone, Copy)]
struct Prepared {
    planned: Planned,
    word: u64,
}

/// The ADASIS v2 provider of one route. See the [module](self) documentation.
#[derive(Debug, Clone)]
pub struct Provider {
    config: ProviderConfig,
    layout: &'static Layout,
    plan: Vec<Prepared>,
    route_length_m: f64,
    /// Per governing kind, the plan indices of its messages, and how many of them lie at
    /// or behind the vehicle.
    governing: [(Vec<usize>, usize); 4],
    /// Next plan index to send as new data.
    next_new: usize,
    /// Next plan index the carousel re-sends; `None` before the first pass.
    carousel: Option<usize>,
    /// Per message type (code − 1), the next cyclic counter.
    counters: [u8; 6],
    next_position_s: Option<f64>,
    next_meta_s: f64,
    last_time_s: f64,
    stats: ProviderStats,
}

impl Provider {
    /// A provider of `route` (offsets are metres from its start).
    pub fn new(route: &Horizon, config: ProviderConfig) -> Result<Self, ProviderError> {
        let positive = |key: &'static str, value: f64| {
            if value.is_finite() && value > 0.0 {
                Ok(())
            } else {
                Err(ProviderError::Config {
                    key,
                    value: value.to_string(),
                    problem: "must be a finite number above 0",
                })
            }
        };
        positive("horizon_length_m", config.horizon_length_m)?;
        positive("position_period_s", config.position_period_s)?;
        positive("meta_data_period_s", config.meta_data_period_s)?;
        positive("max_spot_spacing_m", config.max_spot_spacing_m)?;
        if config.horizon_length_m + 2.0 * config.max_spot_spacing_m
            > mapping::OFFSET_PERIOD_M as f64
        {
            return Err(ProviderError::Config {
                key: "horizon_length_m",
                value: config.horizon_length_m.to_string(),
                problem: "horizon_length_m + 2 * max_spot_spacing_m must not exceed the 8191 m offset period",
            });
        }
        if !(0.0..=2.55).contains(&config.position_age_s) {
            return Err(ProviderError::Config {
                key: "position_age_s",
                value: config.position_age_s.to_string(),
                problem: "must be within 0..=2.55 s",
            });
        }
        for message in MessageType::ALL {
            let id = config.can_ids.id(message);
            let valid = match id {
                CanId::Standard(raw) => CanId::standard(raw).is_some(),
                CanId::Extended(raw) => CanId::extended(raw).is_some(),
            };
            if !valid {
                return Err(ProviderError::Config {
                    key: "can_ids",
                    value: format!("{id:?}"),
                    problem: "standard ids are 0..=0x7FF, extended ids 0..=0x1FFFFFFF",
                });
            }
        }
        let layout = &LAYOUT_A;
        let plan = plan::plan(route, &config)?
            .into_iter()
            .map(|planned| {
                layout
                    .encode_word(&planned.message)
                    .map(|word| Prepared { planned, word })
                    .map_err(|source| ProviderError::Encode {
                        offset_m: planned.offset_m,
                        source,
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let governing = Kind::GOVERNING.map(|kind| {
            let indices = plan
                .iter()
                .enumerate()
                .filter(|(_, prepared)| prepared.planned.kind == kind)
                .map(|(index, _)| index)
                .collect();
            (indices, 0)
        });
        Ok(Provider {
            config,
            layout,
            plan,
            route_length_m: route.length_m(),
            governing,
            next_new: 0,
            carousel: None,
            counters: [0; 6],
            next_position_s: None,
            next_meta_s: f64::NEG_INFINITY,
            last_time_s: f64::NEG_INFINITY,
            stats: ProviderStats::default(),
        })
    }

    /// The configuration.
    pub fn config(&self) -> &ProviderConfig {
        &self.config
    }

    /// How many data messages the whole route takes (without retransmissions).
    pub fn planned_messages(&self) -> usize {
        self.plan.len()
    }

    /// How many messages of each kind the route takes.
    pub fn planned_counts(&self) -> PlannedCounts {
        let mut counts = PlannedCounts::default();
        for prepared in &self.plan {
            let slot = match prepared.planned.kind {
                Kind::Segment => &mut counts.segment,
                Kind::SpeedSign => &mut counts.speed_sign,
                Kind::Curvature => &mut counts.curvature,
                Kind::Slope => &mut counts.slope,
                Kind::Stub => &mut counts.stub,
                Kind::SideRoad => &mut counts.side_road,
                Kind::Point => &mut counts.point,
            };
            *slot += 1;
            if let Message::Stub(stub) = prepared.planned.message {
                if stub.sub_path_idx == SubPath::Undescribed {
                    counts.side_road_without_path += 1;
                }
            }
        }
        counts
    }

    /// The route's length, m.
    pub fn route_length_m(&self) -> f64 {
        self.route_length_m
    }

    /// What has been sent so far.
    pub fn stats(&self) -> ProviderStats {
        self.stats
    }

    /// Advances to the vehicle state `state`; when a POSITION cycle is due, appends the
    /// cycle's frames to `out` (in transmission order, timed from `state.time_s`). Call it
    /// at least at the POSITION rate; states may come faster.
    pub fn step(
        &mut self,
        state: VehicleState,
        out: &mut Vec<TimedFrame>,
    ) -> Result<(), ProviderError> {
        for (field, value) in [
            ("time_s", state.time_s),
            ("offset_m", state.offset_m),
            ("speed_mps", state.speed_mps),
        ] {
            if !value.is_finite() {
                return Err(ProviderError::State {
                    field,
                    value,
                    problem: "not a finite number",
                });
            }
        }
        if state.time_s < self.last_time_s {
            return Err(ProviderError::State {
                field: "time_s",
                value: state.time_s,
                problem: "earlier than the previous state",
            });
        }
        self.last_time_s = state.time_s;
        let due = self.next_position_s.is_none_or_before(state.time_s + 1e-9);
        if !due {
            return Ok(());
        }
        let period_s = self.config.position_period_s;
        // Next cycle one period on; a late caller resynchronises instead of bursting.
        let next = self.next_position_s.map_or(state.time_s, |next| next) + period_s;
        self.next_position_s = Some(if next <= state.time_s {
            state.time_s + period_s
        } else {
            next
        });
        self.cycle(state, out);
        Ok(())
    }

    /// One POSITION cycle.
    fn cycle(&mut self, state: VehicleState, out: &mut Vec<TimedFrame>) {
        let vehicle_m = state.offset_m.clamp(0.0, self.route_length_m);
        let mut time_s = state.time_s + self.config.position_age_s;
        let spacing_s = self.config.frame_spacing_s;
        let mut send = |provider: &mut Provider,
                        word: u64,
                        message: MessageType,
                        out: &mut Vec<TimedFrame>| {
            let word = provider.with_counter(word, message);
            out.push(TimedFrame {
                time_s,
                frame: Frame {
                    id: provider.config.can_ids.id(message),
                    payload: provider.config.byte_order.payload(word),
                },
            });
            time_s += spacing_s;
            provider.stats.frames += 1;
        };
        let position = self.position_word(vehicle_m, state.speed_mps);
        send(self, position, MessageType::Position, out);
        self.stats.position += 1;
        if state.time_s + 1e-9 >= self.next_meta_s {
            self.next_meta_s = state.time_s + self.config.meta_data_period_s;
            let meta = self.meta_word();
            send(self, meta, MessageType::MetaData, out);
            self.stats.meta_data += 1;
        }
        let edge_m = (vehicle_m + self.config.horizon_length_m).round() as i64;
        let mut budget = self.config.max_data_frames_per_cycle;
        while budget > 0
            && self.next_new < self.plan.len()
            && self.plan[self.next_new].planned.offset_m <= edge_m
        {
            let prepared = self.plan[self.next_new];
            send(
                self,
                prepared.word,
                prepared.planned.message.message_type(),
                out,
            );
            self.next_new += 1;
            self.stats.data += 1;
            budget -= 1;
        }
        self.advance_governing(vehicle_m.round() as i64);
        if self.config.retransmission.enabled {
            let mut budget = self.config.retransmission.frames_per_cycle;
            let mut passes_started = 0;
            while budget > 0 {
                let start = self.pass_start();
                let cursor = match self.carousel {
                    Some(cursor) if cursor < self.next_new => cursor.max(start),
                    _ => {
                        if self.carousel.is_some() {
                            self.stats.retransmission_passes += 1;
                        }
                        passes_started += 1;
                        start
                    }
                };
                if passes_started > 1 || cursor >= self.next_new {
                    self.carousel = None;
                    break;
                }
                let prepared = self.plan[cursor];
                let message = prepared.planned.message.message_type();
                let word = self.with_retr(prepared.word, message);
                send(self, word, message, out);
                self.stats.retransmitted += 1;
                self.carousel = Some(cursor + 1);
                budget -= 1;
            }
        }
    }

    /// Moves the governing pointers to the vehicle.
    fn advance_governing(&mut self, vehicle_m: i64) {
        for (indices, behind) in &mut self.governing {
            while *behind < indices.len()
                && self.plan[indices[*behind]].planned.offset_m <= vehicle_m
            {
                *behind += 1;
            }
        }
    }

    /// Where a retransmission pass starts: the earliest message in force at the vehicle.
    fn pass_start(&self) -> usize {
        self.governing
            .iter()
            .filter_map(|(indices, behind)| behind.checked_sub(1).map(|last| indices[last]))
            .min()
            .unwrap_or(0)
    }

    /// `word` with the next counter of `message` set (and the counter advanced).
    fn with_counter(&mut self, word: u64, message: MessageType) -> u64 {
        let slot = usize::from(message.code() - 1);
        let counter = self.counters[slot];
        self.counters[slot] = (counter + 1) % 4;
        let spec = match message {
            MessageType::Position => &self.layout.position.cyc_cnt,
            MessageType::Segment => &self.layout.segment.cyc_cnt,
            MessageType::Stub => &self.layout.stub.cyc_cnt,
            MessageType::ProfileShort => &self.layout.profile_short.header.cyc_cnt,
            MessageType::ProfileLong => &self.layout.profile_long.header.cyc_cnt,
            MessageType::MetaData => &self.layout.meta_data.cyc_cnt,
        };
        spec.insert(word, u64::from(counter)).unwrap_or(word)
    }

    /// `word` with the Retr flag set.
    fn with_retr(&self, word: u64, message: MessageType) -> u64 {
        let spec = match message {
            MessageType::Segment => &self.layout.segment.retr,
            MessageType::Stub => &self.layout.stub.retr,
            MessageType::ProfileShort => &self.layout.profile_short.header.retr,
            MessageType::ProfileLong => &self.layout.profile_long.header.retr,
            MessageType::Position | MessageType::MetaData => return word,
        };
        spec.insert(word, 1).unwrap_or(word)
    }

    /// The POSITION word (counter 0).
    fn position_word(&self, vehicle_m: f64, speed_mps: f64) -> u64 {
        let position = Position {
            offset_m: Some(wire_offset_m(vehicle_m.round() as i64)),
            cyc_cnt: 0,
            path_idx: PositionPath::Path(MAIN_PATH_IDX),
            position_index: 0,
            position_probability_percent: Some(100.0),
            position_age_ms: Some(self.config.position_age_s * 1000.0),
            position_confidence: Some(0),
            current_lane: None,
            speed_mps: Some(speed_mps.clamp(-12.8, 89.2)),
            relative_heading_deg: Some(0.0),
        };
        // Every field is in range by construction; a failure would be a bug: send N/A.
        self.layout
            .encode_word(&Message::Position(position))
            .unwrap_or_default()
    }

    /// The META-DATA word (counter 0).
    fn meta_word(&self) -> u64 {
        let meta = MetaData {
            map_provider: Some(MapProvider::Other),
            country_code: self.config.country_code.min(1023),
            cyc_cnt: 0,
            protocol_version_major: 2,
            protocol_version_minor_sub: 0,
            hardware_version: 0,
            driving_side: DrivingSide::RightHandTraffic,
            region_code: 0,
            map_version_quarter: MapVersionQuarter::Q1,
            map_version_year: None,
            speed_units: self.config.speed_units,
            protocol_version_minor: 0,
        };
        self.layout
            .encode_word(&Message::MetaData(meta))
            .unwrap_or_default()
    }
}

/// `None` or a time at or before a bound.
trait DueBy {
    fn is_none_or_before(&self, bound_s: f64) -> bool;
}

impl DueBy for Option<f64> {
    fn is_none_or_before(&self, bound_s: f64) -> bool {
        match *self {
            None => true,
            Some(time_s) => time_s <= bound_s,
        }
    }
}

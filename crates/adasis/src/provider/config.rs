//! The provider's settings: a plain struct with defaults (serde, unknown keys rejected).

use serde::{Deserialize, Serialize};

use crate::byte_order::ByteOrder;
use crate::codes::SpeedUnits;
use crate::frame::CanId;
use crate::message_type::MessageType;
use crate::provider::mapping::{SpeedLimitClasses, TrafficSignCodes};

/// Which CAN identifiers the provider sends on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum CanIds {
    /// One identifier for every message type (receivers dispatch on the in-band type).
    Single(CanId),
    /// One identifier per message type.
    PerType {
        /// POSITION.
        position: CanId,
        /// SEGMENT.
        segment: CanId,
        /// STUB.
        stub: CanId,
        /// PROFILE SHORT.
        profile_short: CanId,
        /// PROFILE LONG.
        profile_long: CanId,
        /// META-DATA.
        meta_data: CanId,
    },
}

impl CanIds {
    /// The Fisker Ocean head unit's 11-bit identifiers (spec §6): 0x361 POSITION, 0x250
    /// SEGMENT, 0x251 STUB, 0x255 PROFILE SHORT, 0x252 PROFILE LONG, 0x362 META-DATA.
    pub const FISKER: CanIds = CanIds::PerType {
        position: CanId::Standard(0x361),
        segment: CanId::Standard(0x250),
        stub: CanId::Standard(0x251),
        profile_short: CanId::Standard(0x255),
        profile_long: CanId::Standard(0x252),
        meta_data: CanId::Standard(0x362),
    };

    /// The Hirain "emaps" style: everything on the 29-bit 0x18F0F69F (spec §6).
    pub const SINGLE_EXTENDED: CanIds = CanIds::Single(CanId::Extended(0x18F0_F69F));

    /// The identifier of a message type.
    pub const fn id(&self, message: MessageType) -> CanId {
        match *self {
            CanIds::Single(id) => id,
            CanIds::PerType {
                position,
                segment,
                stub,
                profile_short,
                profile_long,
                meta_data,
            } => match message {
                MessageType::Position => position,
                MessageType::Segment => segment,
                MessageType::Stub => stub,
                MessageType::ProfileShort => profile_short,
                MessageType::ProfileLong => profile_long,
                MessageType::MetaData => meta_data,
            },
        }
    }
}

/// Which slope profile the provider sends.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SlopeProfile {
    /// Type 3: each spot holds until the next, like rtdas's constant-slope segments.
    Step,
    /// Type 4: linear between spots (the provider sends each segment's slope at its start,
    /// so a linear reading blends neighbouring segments).
    Linear,
}

/// Whether the provider announces the side roads of junctions (the horizon's
/// [`rtdas_horizon::PointKind::SideRoad`] points). In a TOML file:
/// `side_roads = "announce"` (the default) or `side_roads = "none"`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SideRoads {
    /// Each side road is a STUB with a sub-path of its own (SubPathIdx 9..=63, recycled
    /// once the vehicle has passed the node), off the calculated route, with its share of
    /// the node's probability, turn angle, functional road class and form of way; the node's
    /// continuation STUB (SubPathIdx 6) and its side STUBs form one set, the last with
    /// LastStubAtOffset (`docs/adasis.md` §5).
    #[default]
    Announce,
    /// Side roads are not sent: a STUB only where the route turns (SubPathIdx 6).
    None,
}

/// Retransmission: a carousel that re-sends, with the Retr flag, every message the vehicle
/// has not passed yet (starting with the messages in force at the vehicle), a few per cycle,
/// over and over, so that a receiver that lost frames or joined late recovers.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RetransmissionConfig {
    /// Retransmit at all.
    pub enabled: bool,
    /// Retransmitted frames per POSITION cycle.
    pub frames_per_cycle: usize,
}

impl Default for RetransmissionConfig {
    fn default() -> Self {
        RetransmissionConfig {
            enabled: true,
            frames_per_cycle: 60,
        }
    }
}

/// Everything a [`crate::provider::Provider`] can be told.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ProviderConfig {
    /// How far ahead of the vehicle data is sent, m.
    pub horizon_length_m: f64,
    /// POSITION period, s (10 Hz).
    pub position_period_s: f64,
    /// META-DATA period, s.
    pub meta_data_period_s: f64,
    /// Age of every POSITION when sent (the frames of a cycle go out this long after the
    /// vehicle state was measured), s; 0..=2.55.
    pub position_age_s: f64,
    /// Time between consecutive frames of one cycle on the bus, s.
    pub frame_spacing_s: f64,
    /// New data frames per POSITION cycle at most (bus load while the horizon fills).
    pub max_data_frames_per_cycle: usize,
    /// Retransmission carousel.
    pub retransmission: RetransmissionConfig,
    /// CAN identifiers.
    pub can_ids: CanIds,
    /// Byte order of the bus.
    pub byte_order: ByteOrder,
    /// Slope profile type.
    pub slope_profile: SlopeProfile,
    /// A curvature spot is sent where the code of a segment's curvature differs from the
    /// code last sent by more than this many codes (0: at every code change).
    pub curvature_deadband_codes: u16,
    /// A slope spot likewise, in slope codes (0.1 %).
    pub slope_deadband_codes: u16,
    /// SEGMENTs, speed signs, curvature and slope spots are repeated at least this often
    /// even without change, m: bounds how far behind the provider's edge a receiver's
    /// knowledge ends, and how far behind the vehicle the messages in force lie (the
    /// carousel re-sends them; a receiver must unwrap them, see
    /// `ReconstructorConfig::unwrap_behind_m`). Two spots share a PROFILE SHORT only when
    /// at most half this apart, so a message in force starts at most 1.5 × this behind the
    /// vehicle. `horizon_length_m + 2 × max_spot_spacing_m` must not exceed the offset
    /// period (8191 m).
    pub max_spot_spacing_m: f64,
    /// Unit of speed values (META-DATA SpeedUnits).
    pub speed_units: SpeedUnits,
    /// ISO 3166-1 numeric country code in META-DATA (20: Andorra).
    pub country_code: u16,
    /// PROFILE LONG traffic-sign codes of rtdas.
    pub traffic_signs: TrafficSignCodes,
    /// SEGMENT EffectiveSpeedLimit code table.
    pub speed_limit_classes: SpeedLimitClasses,
    /// Side roads of junctions: announced as sub-paths, or not sent.
    pub side_roads: SideRoads,
}

impl Default for ProviderConfig {
    fn default() -> Self {
        ProviderConfig {
            horizon_length_m: 8000.0,
            position_period_s: 0.1,
            meta_data_period_s: 1.0,
            position_age_s: 0.1,
            frame_spacing_s: 0.000_25,
            max_data_frames_per_cycle: 200,
            retransmission: RetransmissionConfig::default(),
            can_ids: CanIds::FISKER,
            byte_order: ByteOrder::Motorola,
            slope_profile: SlopeProfile::Step,
            curvature_deadband_codes: 0,
            slope_deadband_codes: 0,
            max_spot_spacing_m: 80.0,
            speed_units: SpeedUnits::Kmh,
            country_code: 20,
            traffic_signs: TrafficSignCodes::default(),
            speed_limit_classes: SpeedLimitClasses::default(),
            side_roads: SideRoads::default(),
        }
    }
}

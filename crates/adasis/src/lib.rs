//! ADASIS v2 over CAN for rtdas: the message codec.
//!
//! Every ADASIS v2 message is one 64-bit word `W` in one 8-byte CAN payload, sent
//! Motorola (big-endian) or Intel (little-endian) depending on the bus ([`ByteOrder`]). The
//! bit map is data: a [`Layout`] holds one table of [`FieldSpec`]s per message type, and
//! [`LAYOUT_A`] is the deployed layout of `../shared/specs/adasis-v2.md` §2. A vehicle whose
//! DBC differs is another `Layout` value.
//!
//! [`decode`] turns a payload into a typed [`Message`] (fields in units, not-available
//! codes as `None`, coded fields as enums) and [`encode`] turns it back; neither panics, and
//! errors name the message type, the field and the value.
//!
//! Curvature and slope profile values have their own codes: [`curvature`] (note its sign
//! convention: the wire's positive is right, rtdas's is left) and [`slope`].
//!
//! [`candump`] reads and writes can-utils candump logs of frames, from and to text.
//!
//! [`provider`] turns a route [`rtdas_horizon::Horizon`] and vehicle states into the
//! timestamped frames of a horizon provider; [`reconstruct`] turns received frames back
//! into the most probable path ahead, a [`rtdas_horizon::PathHorizon`]. How rtdas maps its
//! horizon onto ADASIS v2 and back is in `docs/adasis.md`.
//!
//! No IO: payloads in, payloads out.

mod byte_order;
pub mod candump;
mod codec;
mod codes;
pub mod curvature;
mod error;
mod field;
mod frame;
mod layout;
mod layout_a;
mod link_fields;
mod message;
mod message_type;
mod meta_data;
mod path_codes;
mod position;
mod profile_header;
mod profile_long;
mod profile_short;
mod profile_type;
pub mod provider;
pub mod reconstruct;
mod segment;
mod shared_fields;
pub mod slope;
mod stub;

pub use crate::byte_order::ByteOrder;
pub use crate::candump::{LogError, LoggedFrame};
pub use crate::codes::{
    CurrentLane, DrivingSide, EffectiveSpeedLimitType, FormOfWay, MapProvider, MapVersionQuarter,
    SpeedUnits, TriState,
};
pub use crate::error::{DecodeError, EncodeError};
pub use crate::field::{Coding, FieldSpec, InvalidCodes};
pub use crate::frame::{CanId, Frame};
pub use crate::layout::{
    LaneCountsLayout, Layout, LinkAttributesLayout, MetaDataLayout, PositionLayout,
    ProfileHeaderLayout, ProfileLongLayout, ProfileShortLayout, SegmentLayout, StubLayout,
};
pub use crate::layout_a::LAYOUT_A;
pub use crate::message::{decode, encode, Message};
pub use crate::message_type::MessageType;
pub use crate::meta_data::MetaData;
pub use crate::path_codes::{PositionPath, SubPath};
pub use crate::position::Position;
pub use crate::profile_long::ProfileLong;
pub use crate::profile_short::ProfileShort;
pub use crate::profile_type::{ProfileLongType, ProfileShortType};
pub use crate::provider::{
    CanIds, PlannedCounts, Provider, ProviderConfig, ProviderError, ProviderStats, SideRoads,
    TimedFrame, VehicleState,
};
pub use crate::reconstruct::{
    Diagnostics, Reconstructor, ReconstructorConfig, Unavailable, VehiclePosition,
};
pub use crate::segment::Segment;
pub use crate::stub::Stub;

//! How rtdas's horizon maps onto ADASIS v2 fields and back: the choices shared by the
//! [`crate::provider`] and the [`crate::reconstruct`]or (documented in `docs/adasis.md`).
//!
//! * Offsets: 13-bit, cyclic with period [`OFFSET_PERIOD_M`] (wire values 0..=8190; 8191 is
//!   not available). A sub-path's offsets continue from its parent's at the branch point.
//! * Road form ↔ FormOfWay, flags ↔ tri-states.
//! * Junction turns: a STUB with SubPathIdx 6 (the parent's continuation) whose TurnAngle
//!   is the turn, clockwise on the wire, left-positive in rtdas.
//! * Point features and exact speed limits: PROFILE LONG type 8 (traffic sign) with
//!   rtdas's sign-type codes ([`TrafficSignCodes`], configurable: the real table is
//!   unverified) and the value byte in META-DATA speed units.
//! * SEGMENT EffectiveSpeedLimit: a 5-bit class through [`SpeedLimitClasses`] (spec §4.1,
//!   \[L\]); informative only unless configured as the carrier.

use serde::{Deserialize, Serialize};

use rtdas_horizon::RoadForm;

use crate::codes::{FormOfWay, SpeedUnits, TriState};

/// The cycle of the 13-bit offset, m: wire offsets run 0..=8190 and the next metre is 0
/// again (8191 is the not-available code, so the period is 8191, not 8192).
pub const OFFSET_PERIOD_M: i64 = 8191;

/// The path index of the main (most probable) path rtdas's provider sends.
pub const MAIN_PATH_IDX: u8 = 8;

/// Degrees per TurnAngle / RelativeHeading code step.
pub const TURN_ANGLE_STEP_DEG: f64 = 360.0 / 254.0;

/// The wire offset of an unwrapped offset, m (0..=8190).
pub fn wire_offset_m(offset_m: i64) -> u16 {
    offset_m.rem_euclid(OFFSET_PERIOD_M) as u16
}

/// The unwrapped offset of a wire offset that lies in `[window_start_m, window_start_m +
/// OFFSET_PERIOD_M)`, m.
pub fn unwrap_offset_m(wire_m: u16, window_start_m: i64) -> i64 {
    window_start_m + (i64::from(wire_m) - window_start_m).rem_euclid(OFFSET_PERIOD_M)
}

/// The unwrapped offset of a wire offset nearest to `reference_m` (ties forward), m.
pub fn unwrap_nearest_m(wire_m: u16, reference_m: i64) -> i64 {
    unwrap_offset_m(wire_m, reference_m - OFFSET_PERIOD_M / 2)
}

/// The FormOfWay rtdas sends for a road form.
pub fn form_of_way(road_form: RoadForm) -> FormOfWay {
    match road_form {
        RoadForm::Normal => FormOfWay::SingleCarriageway,
        RoadForm::Motorway => FormOfWay::ControlledAccess,
        RoadForm::DualCarriageway => FormOfWay::MultipleCarriageway,
        RoadForm::Roundabout => FormOfWay::Roundabout,
        RoadForm::SlipRoad => FormOfWay::SlipRoad,
        RoadForm::Service => FormOfWay::ServiceRoad,
    }
}

/// The road form of a FormOfWay (`None`, unknown and forms without an rtdas counterpart
/// are `Normal`).
pub fn road_form(form_of_way: Option<FormOfWay>) -> RoadForm {
    match form_of_way {
        Some(FormOfWay::ControlledAccess) => RoadForm::Motorway,
        Some(FormOfWay::MultipleCarriageway) => RoadForm::DualCarriageway,
        Some(FormOfWay::Roundabout) => RoadForm::Roundabout,
        Some(FormOfWay::SlipRoadOfFreeway | FormOfWay::SlipRoad) => RoadForm::SlipRoad,
        Some(
            FormOfWay::ServiceRoad
            | FormOfWay::CarParkEntrance
            | FormOfWay::ServiceAreaEntrance
            | FormOfWay::PedestrianZone,
        ) => RoadForm::Service,
        _ => RoadForm::Normal,
    }
}

/// The tri-state of a flag.
pub fn tri_state(flag: bool) -> TriState {
    if flag {
        TriState::Yes
    } else {
        TriState::No
    }
}

/// A flag from a tri-state: only `Yes` holds.
pub fn flag(tri_state: Option<TriState>) -> bool {
    tri_state == Some(TriState::Yes)
}

/// The wire TurnAngle of an rtdas turn angle, degrees: rtdas's left-positive (-180, 180]
/// becomes clockwise [0, 360) on the code grid of [`TURN_ANGLE_STEP_DEG`].
pub fn wire_turn_angle_deg(turn_angle_left_deg: f64) -> f64 {
    let clockwise_deg = (-turn_angle_left_deg).rem_euclid(360.0);
    let code = (clockwise_deg / TURN_ANGLE_STEP_DEG).round() as u32 % 254;
    f64::from(code) * TURN_ANGLE_STEP_DEG
}

/// rtdas's left-positive turn angle in (-180, 180] of a wire (clockwise) TurnAngle, degrees.
pub fn turn_angle_left_deg(wire_clockwise_deg: f64) -> f64 {
    let clockwise_deg = wire_clockwise_deg.rem_euclid(360.0);
    // Clockwise in [0, 360) is a right turn of `clockwise` or a left turn of 360 - it.
    let left_deg = if clockwise_deg > 180.0 {
        360.0 - clockwise_deg
    } else {
        -clockwise_deg
    };
    if left_deg <= -180.0 {
        180.0
    } else {
        left_deg
    }
}

/// The speed in m/s of a value in META-DATA speed units.
pub fn speed_mps(value: f64, units: SpeedUnits) -> f64 {
    match units {
        SpeedUnits::Kmh => value / 3.6,
        SpeedUnits::Mph => value * 0.447_04,
    }
}

/// A speed in m/s as a value in META-DATA speed units.
pub fn speed_in_units(speed_mps: f64, units: SpeedUnits) -> f64 {
    match units {
        SpeedUnits::Kmh => speed_mps * 3.6,
        SpeedUnits::Mph => speed_mps / 0.447_04,
    }
}

/// rtdas's sign-type codes of PROFILE LONG type 8 (traffic sign), bits 31..24 of the value;
/// bits 23..16 carry the sign's value (a speed limit in META-DATA units). The real code
/// table of the spec is unverified, so these are rtdas's own and configurable: provider and
/// reconstructor must use the same table.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrafficSignCodes {
    /// A speed limit from here on; value = the limit in META-DATA units (1..=254).
    pub speed_limit: u8,
    /// No speed limit from here on (end of all limits).
    pub no_speed_limit: u8,
    /// A stop sign or line.
    pub stop: u8,
    /// A give-way line.
    pub give_way: u8,
    /// Traffic signals.
    pub traffic_signals: u8,
    /// A pedestrian crossing.
    pub pedestrian_crossing: u8,
    /// A speed bump or other vertical traffic calming.
    pub speed_bump: u8,
    /// The end of the route.
    pub end_of_route: u8,
}

impl Default for TrafficSignCodes {
    fn default() -> Self {
        TrafficSignCodes {
            speed_limit: 1,
            no_speed_limit: 2,
            stop: 3,
            give_way: 4,
            traffic_signals: 5,
            pedestrian_crossing: 6,
            speed_bump: 7,
            end_of_route: 8,
        }
    }
}

/// The 32-bit PROFILE LONG traffic-sign value of a sign type and its value byte.
pub const fn traffic_sign_value(sign_type: u8, value: u8) -> u32 {
    (sign_type as u32) << 24 | (value as u32) << 16
}

/// The sign type and value byte of a PROFILE LONG traffic-sign value.
pub const fn traffic_sign_fields(value: u32) -> (u8, u8) {
    ((value >> 24) as u8, (value >> 16) as u8)
}

/// What one code of the SEGMENT EffectiveSpeedLimit class means.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpeedLimitClass {
    /// No information.
    Unknown,
    /// A limit, in META-DATA speed units.
    Limit(f64),
    /// No limit applies.
    NoLimit,
}

/// The SEGMENT EffectiveSpeedLimit code table (spec §4.1, \[L\]: recollection of the spec,
/// unverified): code → class. Configurable until checked against the spec or a DBC.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpeedLimitClasses {
    /// The meaning of codes 0..=31, in code order.
    pub classes: Vec<SpeedLimitClass>,
}

impl Default for SpeedLimitClasses {
    /// 0 unknown, 1 "< 5" (taken as 5), 2 = 7, 3 = 10, 4 = 15, 5..=25 = 20..=120 in steps
    /// of 5, 26..=29 = 130..=160 in steps of 10, 30 no limit, 31 not available (unknown).
    fn default() -> Self {
        let mut classes = vec![SpeedLimitClass::Unknown];
        classes.extend([5.0, 7.0, 10.0, 15.0].map(SpeedLimitClass::Limit));
        classes.extend((0..21).map(|step| SpeedLimitClass::Limit(20.0 + 5.0 * f64::from(step))));
        classes.extend([130.0, 140.0, 150.0, 160.0].map(SpeedLimitClass::Limit));
        classes.push(SpeedLimitClass::NoLimit);
        classes.push(SpeedLimitClass::Unknown);
        SpeedLimitClasses { classes }
    }
}

impl SpeedLimitClasses {
    /// The class of a code (`Unknown` for a code the table lacks).
    pub fn class(&self, code: u8) -> SpeedLimitClass {
        self.classes
            .get(usize::from(code))
            .copied()
            .unwrap_or(SpeedLimitClass::Unknown)
    }

    /// The code whose limit is nearest to `limit` (META-DATA units; `None`: no limit), or
    /// 0 (unknown) if the table has none.
    pub fn code_of(&self, limit: Option<f64>) -> u8 {
        let mut best: Option<(u8, f64)> = None;
        for (code, class) in self.classes.iter().enumerate().take(32) {
            let distance = match (class, limit) {
                (SpeedLimitClass::Limit(value), Some(limit)) => (value - limit).abs(),
                (SpeedLimitClass::NoLimit, None) => 0.0,
                _ => continue,
            };
            let better = match best {
                None => true,
                Some((_, smallest)) => distance < smallest,
            };
            if better {
                best = Some((code as u8, distance));
            }
        }
        best.map_or(0, |(code, _)| code)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn offsets_wrap_and_unwrap() {
        let cases = [
            (0, 0),
            (8190, 8190),
            (8191, 0),
            (8192, 1),
            (33_000, (33_000 % 8191) as u16),
        ];
        for (offset_m, wire) in cases {
            assert_eq!(wire_offset_m(offset_m), wire, "{offset_m}");
            assert_eq!(unwrap_nearest_m(wire, offset_m + 3000), offset_m);
            assert_eq!(unwrap_nearest_m(wire, offset_m - 3000), offset_m);
            assert_eq!(unwrap_offset_m(wire, offset_m - 100), offset_m);
            assert_eq!(unwrap_offset_m(wire, offset_m), offset_m);
            assert_eq!(
                unwrap_offset_m(wire, offset_m + 1),
                offset_m + OFFSET_PERIOD_M
            );
        }
    }

    #[test]
    fn turn_angles_round_trip_within_a_step() {
        for tenth in -1799..=1800 {
            let angle_deg = f64::from(tenth) / 10.0;
            let back = turn_angle_left_deg(wire_turn_angle_deg(angle_deg));
            let error = (back - angle_deg + 540.0).rem_euclid(360.0) - 180.0;
            assert!(
                error.abs() <= TURN_ANGLE_STEP_DEG / 2.0 + 1e-9,
                "{angle_deg} -> {back}"
            );
            assert!(back > -180.0 && back <= 180.0);
        }
        // Wire sense: clockwise, so a right turn of 90 degrees is +90 on the wire.
        assert!((wire_turn_angle_deg(-90.0) - 64.0 * TURN_ANGLE_STEP_DEG).abs() < 1e-9);
    }

    #[test]
    fn road_forms_round_trip() {
        for form in [
            RoadForm::Normal,
            RoadForm::Motorway,
            RoadForm::DualCarriageway,
            RoadForm::Roundabout,
            RoadForm::SlipRoad,
            RoadForm::Service,
        ] {
            assert_eq!(road_form(Some(form_of_way(form))), form);
        }
    }

    #[test]
    fn speed_limit_classes() {
        let table = SpeedLimitClasses::default();
        assert_eq!(table.classes.len(), 32);
        let cases = [
            (Some(50.0), 11, SpeedLimitClass::Limit(50.0)),
            (Some(120.0), 25, SpeedLimitClass::Limit(120.0)),
            (Some(130.0), 26, SpeedLimitClass::Limit(130.0)),
            (Some(7.0), 2, SpeedLimitClass::Limit(7.0)),
            (None, 30, SpeedLimitClass::NoLimit),
        ];
        for (limit, code, class) in cases {
            assert_eq!(table.code_of(limit), code, "{limit:?}");
            assert_eq!(table.class(code), class);
        }
        assert_eq!(table.class(31), SpeedLimitClass::Unknown);
    }

    #[test]
    fn traffic_sign_fields_round_trip() {
        assert_eq!(traffic_sign_fields(traffic_sign_value(1, 90)), (1, 90));
        assert_eq!(traffic_sign_value(0xFF, 0xFF), 0xFFFF_0000);
    }
}

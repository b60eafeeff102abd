//! Enumerations of coded fields with a fixed code table (spec §2), and the macro that
//! defines them with their codes.

use serde::{Deserialize, Serialize};

/// Defines a field enumeration with `code()` and `from_code()` from a `Variant = code` list.
macro_rules! code_enum {
    (
        $(#[$meta:meta])*
        $name:ident { $( $(#[$variant_meta:meta])* $variant:ident = $code:literal, )+ }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
        #[serde(rename_all = "snake_case")]
        pub enum $name {
            $( $(#[$variant_meta])* $variant, )+
        }

        impl $name {
            /// The raw code of this value.
            pub const fn code(self) -> u64 {
                match self {
                    $( $name::$variant => $code, )+
                }
            }

            /// The value of a raw code, `None` for a code without one.
            pub const fn from_code(code: u64) -> Option<Self> {
                match code {
                    $( $code => Some($name::$variant), )+
                    _ => None,
                }
            }
        }
    };
}

code_enum! {
    /// A 2-bit yes/no attribute (Tunnel, Bridge, BuiltUpArea, PartOfCalculatedRoute,
    /// ComplexIntersection, DividedRoad). Codes 0 no, 1 yes, 2 unknown; 3 is not available
    /// (`None`). Spec confidence \[L\] for the code values (FSK's data uses 1 = yes).
    TriState {
        /// 0: the attribute does not hold.
        No = 0,
        /// 1: the attribute holds.
        Yes = 1,
        /// 2: the provider does not know.
        Unknown = 2,
    }
}

code_enum! {
    /// POSITION CurrentLane (3 bits; 6 reserved, 7 not available). Spec \[H\].
    CurrentLane {
        /// 0: unknown.
        Unknown = 0,
        /// 1: the emergency lane.
        EmergencyLane = 1,
        /// 2: a single-lane road.
        SingleLaneRoad = 2,
        /// 3: the left-most lane.
        LeftMost = 3,
        /// 4: the right-most lane.
        RightMost = 4,
        /// 5: a middle lane.
        Middle = 5,
    }
}

code_enum! {
    /// SEGMENT and STUB FormOfWay (4 bits; 6 and 7 reserved, 15 not available).
    /// Spec \[H\] position, \[M\] code table (KSH).
    FormOfWay {
        /// 0: unknown.
        Unknown = 0,
        /// 1: controlled access (motorway).
        ControlledAccess = 1,
        /// 2: multiple carriageway.
        MultipleCarriageway = 2,
        /// 3: single carriageway.
        SingleCarriageway = 3,
        /// 4: roundabout.
        Roundabout = 4,
        /// 5: traffic square.
        TrafficSquare = 5,
        /// 8: parallel road.
        ParallelRoad = 8,
        /// 9: slip road of a freeway.
        SlipRoadOfFreeway = 9,
        /// 10: slip road.
        SlipRoad = 10,
        /// 11: service road.
        ServiceRoad = 11,
        /// 12: car park entrance or exit.
        CarParkEntrance = 12,
        /// 13: service-area entrance or exit.
        ServiceAreaEntrance = 13,
        /// 14: pedestrian zone.
        PedestrianZone = 14,
    }
}

code_enum! {
    /// SEGMENT EffectiveSpeedLimitType (3 bits, every code defined). Spec \[M\] (KSH).
    EffectiveSpeedLimitType {
        /// 0: implicit (from the road class or area).
        Implicit = 0,
        /// 1: explicit, signed.
        Explicit = 1,
        /// 2: explicit, at night.
        ExplicitNight = 2,
        /// 3: explicit, by day.
        ExplicitDay = 3,
        /// 4: explicit, at a time of day.
        ExplicitTimeOfDay = 4,
        /// 5: explicit, in rain.
        ExplicitRain = 5,
        /// 6: explicit, in snow.
        ExplicitSnow = 6,
        /// 7: unknown.
        Unknown = 7,
    }
}

code_enum! {
    /// META-DATA MapProvider (3 bits; 7 not available). Spec \[M\] code table (KSH).
    MapProvider {
        /// 0: unknown.
        Unknown = 0,
        /// 1: HERE (Navteq).
        Here = 1,
        /// 2: TomTom.
        TomTom = 2,
        /// 3: Zenrin.
        Zenrin = 3,
        /// 4: IPC.
        Ipc = 4,
        /// 5: NavInfo.
        NavInfo = 5,
        /// 6: another provider.
        Other = 6,
    }
}

code_enum! {
    /// META-DATA DrivingSide (1 bit). Spec \[M\] for the sense (KSH).
    DrivingSide {
        /// 0: left-hand traffic (UK, Japan).
        LeftHandTraffic = 0,
        /// 1: right-hand traffic.
        RightHandTraffic = 1,
    }
}

code_enum! {
    /// META-DATA SpeedUnits (1 bit): the unit of SEGMENT speed-limit codes. Spec \[H\].
    SpeedUnits {
        /// 0: km/h.
        Kmh = 0,
        /// 1: mph.
        Mph = 1,
    }
}

code_enum! {
    /// META-DATA MapVersionQuarter (2 bits). Spec \[H\].
    MapVersionQuarter {
        /// 0: first quarter.
        Q1 = 0,
        /// 1: second quarter.
        Q2 = 1,
        /// 2: third quarter.
        Q3 = 2,
        /// 3: fourth quarter.
        Q4 = 3,
    }
}

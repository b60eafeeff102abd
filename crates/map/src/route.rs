//! A route over the road network: every OSM node along it, in driving order, with the
//! attributes of the way between consecutive nodes and the features that apply to the
//! direction of travel. This is what the horizon builder consumes.

/// A route: every OSM node along it, in driving order.
///
/// The route covers whole OSM segments: its first point is the start (in the direction of
/// travel) of the segment the origin was snapped to and its last point the end of the segment
/// the destination was snapped to. [`Route::start_offset_m`] and [`Route::end_offset_m`] say
/// where along the route the snapped origin and destination lie, so a consumer may trim the
/// route to them.
#[derive(Debug, Clone, PartialEq)]
pub struct Route {
    /// The points, in driving order (at least two).
    pub points: Vec<RoutePoint>,
    /// Geodesic distance along the route from the first point to the snapped origin, in m.
    pub start_offset_m: f64,
    /// Geodesic distance along the route from the first point to the snapped destination, in m.
    pub end_offset_m: f64,
    /// Geodesic (WGS84) length of the route from its first to its last point, in m.
    pub length_m: f64,
    /// Travel time of the route at the routing speeds from the snapped origin to the snapped
    /// destination, in s.
    pub duration_s: f64,
}

impl Route {
    /// Iterates over the distinct `ref=*` values of the ways the route uses, in order of first
    /// use (e.g. `"CG-2"`). A way's `ref` with several values (`"CG-2;E-9"`) yields each.
    pub fn references(&self) -> Vec<&str> {
        let mut seen: Vec<&str> = Vec::new();
        for way in self.points.iter().filter_map(|point| point.way.as_ref()) {
            for reference in way.reference.iter().flat_map(|r| r.split(';')) {
                let reference = reference.trim();
                if !seen.contains(&reference) {
                    seen.push(reference);
                }
            }
        }
        seen
    }

    /// Length of the route's segments whose way has the given `ref=*` value (one of its
    /// `;`-separated values), in m.
    pub fn length_on_reference_m(&self, reference: &str) -> f64 {
        self.points
            .iter()
            .filter(|point| {
                point.way.as_ref().is_some_and(|way| {
                    way.reference
                        .as_deref()
                        .is_some_and(|r| r.split(';').any(|part| part.trim() == reference))
                })
            })
            .map(|point| point.segment_length_m)
            .sum()
    }
}

/// One OSM node of a route.
#[derive(Debug, Clone, PartialEq)]
pub struct RoutePoint {
    /// The OSM node id.
    pub node_id: i64,
    /// WGS84 latitude, in degrees.
    pub lat_deg: f64,
    /// WGS84 longitude, in degrees.
    pub lon_deg: f64,
    /// Attributes of the way from this point to the next one (None for the last point).
    pub way: Option<WayAttributes>,
    /// Geodesic (WGS84) length of the segment from this point to the next one, in m (0 for
    /// the last point).
    pub segment_length_m: f64,
    /// A feature at this node that applies to the direction of travel: stop and give way only
    /// if their `direction` tag, if any, matches the travel direction, or, without one, if the
    /// node sits on the approach to a junction ahead (nearer the junction ahead than the one
    /// behind) or is itself a junction entered from a way of lower class than another way
    /// there (or all ways of equal class); traffic signals unless their
    /// `traffic_signals:direction` / `direction` says the other direction; crossings and
    /// traffic calming always.
    pub feature: Option<NodeFeature>,
    /// Number of drivable way ends meeting at this node (2 = a plain through node; 3+ = a
    /// junction; 1 = a dead end). Counts the undirected segments of car-drivable ways at the
    /// node, whatever their oneway.
    pub junction_degree: u32,
    /// At a junction (`junction_degree` >= 3), the roads one may drive away on other than
    /// the route's next segment and the way back: every segment of a drivable way leaving
    /// this node in a direction its oneway allows (a oneway into the junction is none) to a
    /// node other than the route's previous and next ones (overlapping ways are one road).
    /// Empty elsewhere and at the route's first and last points.
    pub side_roads: Vec<SideRoadEdge>,
}

/// A road leaving a route node that the route does not take: the first segment of it.
#[derive(Debug, Clone, PartialEq)]
pub struct SideRoadEdge {
    /// The OSM id of the segment's far node.
    pub toward_node_id: i64,
    /// WGS84 latitude of the far node, in degrees.
    pub toward_lat_deg: f64,
    /// WGS84 longitude of the far node, in degrees.
    pub toward_lon_deg: f64,
    /// Attributes of its way, seen leaving the junction.
    pub way: WayAttributes,
}

/// A point feature of an OSM node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NodeFeature {
    /// `highway=stop`.
    Stop,
    /// `highway=give_way`.
    GiveWay,
    /// `highway=traffic_signals`.
    TrafficSignals,
    /// `highway=crossing` or `crossing=*` (other than `no`): a pedestrian or cycle crossing.
    Crossing,
    /// `traffic_calming=*` (other than `no`): a bump, hump, table, cushion, choker, ...
    TrafficCalming,
}

/// The `highway=*` class of a drivable way.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum HighwayClass {
    /// `highway=motorway`.
    Motorway,
    /// `highway=motorway_link`.
    MotorwayLink,
    /// `highway=trunk`.
    Trunk,
    /// `highway=trunk_link`.
    TrunkLink,
    /// `highway=primary`.
    Primary,
    /// `highway=primary_link`.
    PrimaryLink,
    /// `highway=secondary`.
    Secondary,
    /// `highway=secondary_link`.
    SecondaryLink,
    /// `highway=tertiary`.
    Tertiary,
    /// `highway=tertiary_link`.
    TertiaryLink,
    /// `highway=unclassified`.
    Unclassified,
    /// `highway=residential`.
    Residential,
    /// `highway=living_street`.
    LivingStreet,
    /// `highway=service`.
    Service,
    /// `highway=road` (unknown classification).
    Road,
}

impl HighwayClass {
    /// Every class, from the most to the least important.
    pub const ALL: [HighwayClass; 15] = [
        HighwayClass::Motorway,
        HighwayClass::MotorwayLink,
        HighwayClass::Trunk,
        HighwayClass::TrunkLink,
        HighwayClass::Primary,
        HighwayClass::PrimaryLink,
        HighwayClass::Secondary,
        HighwayClass::SecondaryLink,
        HighwayClass::Tertiary,
        HighwayClass::TertiaryLink,
        HighwayClass::Unclassified,
        HighwayClass::Residential,
        HighwayClass::LivingStreet,
        HighwayClass::Service,
        HighwayClass::Road,
    ];

    /// The class of a `highway=*` value, if it is drivable by car.
    pub fn from_tag(value: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|class| class.tag() == value)
    }

    /// The `highway=*` value of this class.
    pub fn tag(self) -> &'static str {
        match self {
            HighwayClass::Motorway => "motorway",
            HighwayClass::MotorwayLink => "motorway_link",
            HighwayClass::Trunk => "trunk",
            HighwayClass::TrunkLink => "trunk_link",
            HighwayClass::Primary => "primary",
            HighwayClass::PrimaryLink => "primary_link",
            HighwayClass::Secondary => "secondary",
            HighwayClass::SecondaryLink => "secondary_link",
            HighwayClass::Tertiary => "tertiary",
            HighwayClass::TertiaryLink => "tertiary_link",
            HighwayClass::Unclassified => "unclassified",
            HighwayClass::Residential => "residential",
            HighwayClass::LivingStreet => "living_street",
            HighwayClass::Service => "service",
            HighwayClass::Road => "road",
        }
    }

    /// Whether this is a `*_link` class (a slip road).
    pub fn is_link(self) -> bool {
        self.tag().ends_with("_link")
    }

    /// Importance rank for junction priority: 0 for motorways, larger for lesser roads; a
    /// link ranks with its road.
    pub fn rank(self) -> u8 {
        match self {
            HighwayClass::Motorway | HighwayClass::MotorwayLink => 0,
            HighwayClass::Trunk | HighwayClass::TrunkLink => 1,
            HighwayClass::Primary | HighwayClass::PrimaryLink => 2,
            HighwayClass::Secondary | HighwayClass::SecondaryLink => 3,
            HighwayClass::Tertiary | HighwayClass::TertiaryLink => 4,
            HighwayClass::Unclassified | HighwayClass::Road => 5,
            HighwayClass::Residential => 6,
            HighwayClass::LivingStreet => 7,
            HighwayClass::Service => 8,
        }
    }

    /// Functional road class, 1 (motorways) ..= 6, as ADASIS v2's FunctionalRoadClass (1 =
    /// most important): the [`HighwayClass::rank`] plus one, with everything below
    /// tertiary (unclassified, residential, living street, service, road) in class 6.
    pub fn functional_road_class(self) -> u8 {
        (self.rank() + 1).min(rtdas_horizon::MAX_FUNCTIONAL_ROAD_CLASS)
    }
}

/// Where a speed limit comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum MaxspeedSource {
    /// A signed value in `maxspeed`, `maxspeed:forward` or `maxspeed:backward` (a number, a
    /// number with a unit, `none` or `walk`).
    Explicit,
    /// An implicit limit: a country/zone code (`AD:urban` from `maxspeed`,
    /// `zone:maxspeed`, `source:maxspeed` or `maxspeed:type`) resolved through the country
    /// table, or the class default (`zone` then names the default's zone, e.g. `AD:rural`).
    Implicit {
        /// The zone code, e.g. `"AD:urban"`, `"DE:zone30"`.
        zone: String,
    },
    /// No limit could be found (an unknown zone code, or an unparsable value).
    Unknown,
}

/// Attributes of one OSM way, seen in the direction of travel.
#[derive(Debug, Clone, PartialEq)]
pub struct WayAttributes {
    /// The OSM way id.
    pub way_id: i64,
    /// The `highway=*` class.
    pub highway: HighwayClass,
    /// The legal limit in the direction of travel, explicit or from the implicit table, in
    /// km/h; None if unknown or if there is no limit (`maxspeed=none`).
    pub maxspeed_kmh: Option<f64>,
    /// Where [`WayAttributes::maxspeed_kmh`] comes from.
    pub maxspeed_source: MaxspeedSource,
    /// `junction=roundabout` or `junction=circular`.
    pub roundabout: bool,
    /// The way is one-way (explicitly, or implied by motorway or roundabout).
    pub oneway: bool,
    /// `bridge=*` other than `no`.
    pub bridge: bool,
    /// `tunnel=*` other than `no` (including `building_passage`).
    pub tunnel: bool,
    /// The way lies in a built-up area: its limit (in the direction of travel) comes from an
    /// urban, zone, or living-street code (`XX:urban`, `XX:zone*`, `XX:living_street`,
    /// `GB:nsl_restricted`) in `maxspeed`, `zone:maxspeed`, `source:maxspeed`,
    /// `maxspeed:type` or `zone:traffic`, or the way is `highway=living_street` or
    /// `highway=residential`, or its class default is urban.
    pub built_up_area: bool,
    /// `name=*`.
    pub name: Option<String>,
    /// `ref=*`, e.g. `"CG-2"`.
    pub reference: Option<String>,
}

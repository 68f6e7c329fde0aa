//! The FMI `Enumeration` types of `TypeDefinitions`: the Integer codes of
//! the crate's Rust enums, each with the name it has in scenario files.

use crate::params::Range;

/// An FMI `Enumeration` type of `TypeDefinitions`: the Integer codes of a
/// Rust enum, each with the name it has in scenario files.
#[derive(Debug)]
pub struct EnumerationType {
    /// The `SimpleType` name (the `declaredType` of its variables).
    pub name: &'static str,
    /// What it chooses.
    pub description: &'static str,
    /// `(name, value, description)`, values consecutive from the first.
    pub items: &'static [(&'static str, i32, &'static str)],
}

impl EnumerationType {
    /// The codes as a range, first to last item.
    pub fn range(&'static self) -> Range {
        let (first, last) = (self.items[0].1, self.items[self.items.len() - 1].1);
        Range::closed(f64::from(first), f64::from(last))
    }
}

/// `vehicle.model`.
pub static VEHICLE_MODEL: EnumerationType = EnumerationType {
    name: "VehicleModel",
    description: "load model running over the track",
    items: &[
        ("moving_force", 0, "a constant moving force P (no wheel)"),
        ("half_car", 1, "the paper's 5-DOF half car with two wheels (body bounce, bogie bounce and pitch)"),
        ("full_car", 2, "the 10-DOF full car with four wheels (body bounce and pitch, two bogies)"),
        ("train", 3, "vehicle.cars full cars of four wheels each, coupled only through the track"),
        ("wheelsets", 4, "vehicle.wheelsets bare wheelsets at wheel[i].offset, pushed down by an outside vehicle through the inputs wheel[i].suspension_force"),
    ],
};

/// `track.kind`.
pub static TRACK_KIND: EnumerationType = EnumerationType {
    name: "TrackKind",
    description: "track the vehicle runs on",
    items: &[
        ("finite", 0, "the paper's pinned rail of track.sleepers sleepers, which every wheel must stay on"),
        ("moving", 1, "a window of the same track that follows the vehicle (runs of any length)"),
    ],
};

/// `track.rail_beam`.
pub static RAIL_BEAM: EnumerationType = EnumerationType {
    name: "RailBeam",
    description: "beam theory of the rail",
    items: &[
        ("euler_bernoulli", 0, "Euler-Bernoulli (bending only; the paper's rail)"),
        ("timoshenko", 1, "Timoshenko (shear deformation and rotary inertia)"),
    ],
};

/// `track.window_per`.
pub static WINDOW_PER: EnumerationType = EnumerationType {
    name: "WindowPer",
    description: "what one window of the moving track follows",
    items: &[
        ("wheel_group", 0, "one window per group of bogies closer than track.window_margin to the next (a bogie, or the two at a car joint)"),
        ("vehicle", 1, "one window for all wheels"),
    ],
};

/// `contact.model`.
pub static CONTACT_MODEL: EnumerationType = EnumerationType {
    name: "ContactModel",
    description: "wheel-rail contact law",
    items: &[("hertz", 0, "Hertz point contact"), ("winkler", 1, "Winkler bedding (the paper's non-Hertzian model)")],
};

/// `solver.method`.
pub static INTEGRATION_METHOD: EnumerationType = EnumerationType {
    name: "IntegrationMethod",
    description: "time integrator",
    items: &[
        ("rk4", 0, "classical RK4 (the paper's method, the reference)"),
        ("exponential_rk4", 1, "exponential RK4 (ETDRK4: the rail modes integrated exactly)"),
        ("exact_linear", 2, "exact linear (the moving force on the finite track only: the whole track propagated exactly per step)"),
        ("auto", 3, "exact_linear for the moving force on the finite track where track.modes and solver.step allow it, otherwise exponential_rk4 (the moving force on the moving track, the half car, the full car, the train and the wheelsets)"),
    ],
};

/// `wheel[i].flat[k].type`.
pub static FLAT_TYPE: EnumerationType = EnumerationType {
    name: "FlatType",
    description: "stage of a wheel flat (0: the slot is unused)",
    items: &[
        ("none", 0, "no flat (slot unused)"),
        ("new", 1, "new flat NFF, sharp edged"),
        ("partially_rounded", 2, "partially rounded flat PRF"),
        ("completely_rounded", 3, "completely rounded flat CRF"),
    ],
};

/// `wheel[i].flat[k].shape`.
pub static FLAT_SHAPE: EnumerationType = EnumerationType {
    name: "FlatShape",
    description: "profile of a flat's radius deficit",
    items: &[
        ("paper", 0, "d*cos(u*pi/Phi), the paper's eq. 22"),
        ("chord", 1, "the exact circle chord"),
        ("raised_cosine", 2, "(d/2)(1 + cos(2*pi*u/Phi))"),
    ],
};

/// `track.irregularity.spectrum`.
pub static RAIL_SPECTRUM: EnumerationType = EnumerationType {
    name: "RailSpectrum",
    description: "published spectrum a rail irregularity is generated from (0: none)",
    items: &[
        ("none", 0, "no generated rail (track.irregularity_file may give one)"),
        ("fra", 1, "FRA track class 1-6 (track.irregularity.class), vertical profile; long waves"),
        ("german_low", 2, "German track spectrum, low disturbance; long waves"),
        ("german_high", 3, "German track spectrum, high disturbance; long waves"),
        ("iso3095", 4, "ISO 3095:2013 limit rail roughness; short waves (bands 3.15 mm to 40 cm)"),
    ],
};

/// Every enumeration type, in `TypeDefinitions` order.
pub static ENUMERATIONS: [&EnumerationType; 9] =
    [&TRACK_KIND, &WINDOW_PER, &VEHICLE_MODEL, &CONTACT_MODEL, &INTEGRATION_METHOD, &FLAT_TYPE, &FLAT_SHAPE, &RAIL_SPECTRUM, &RAIL_BEAM];

//! The variable table's vocabulary: FMI base types, causality and
//! variability, values, the fields a variable reads and writes, the blocks
//! of value references, the units of `UnitDefinitions`, and how a value is
//! written in `modelDescription.xml`.


/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer`.
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String` (file names of measured profiles).
    String,
}

impl VarType {
    /// The XML element name.
    pub fn name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// A fixed model parameter, settable before the end of initialization.
    Parameter,
    /// A co-simulation input, settable at any communication point.
    Input,
    /// A computed output.
    Output,
}

impl Causality {
    /// The XML attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::Input => "input",
            Causality::Output => "output",
        }
    }
}

/// FMI variability.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    /// Fixed after initialization.
    Fixed,
    /// Changes only at communication points (Boolean outputs).
    Discrete,
    /// Changes continuously in time.
    Continuous,
}

impl Variability {
    /// The XML attribute value.
    pub fn name(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// A value of one of the three base types.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// Real.
    Real(f64),
    /// Integer.
    Integer(i32),
    /// Boolean.
    Boolean(bool),
    /// A String's start value (the running values are read and written by
    /// [`Config::text`](super::Config::text) and [`Config::set_text`](super::Config::set_text)).
    Text(&'static str),
}

/// Fields of a harmonic slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HarmonicField {
    /// Half amplitude `A`, m.
    Amplitude,
    /// Order `f`.
    Order,
    /// Phase `χ`, rad.
    Phase,
}

/// Fields of a flat slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlatField {
    /// Type code 0..=3.
    Type,
    /// Depth `d`, m.
    Depth,
    /// Length `l_F`, m (0 = from the depth).
    Length,
    /// Centre angle `χ_F`, rad.
    Position,
    /// Shape code 0..=2.
    Shape,
}

/// The String parameters: files of measured profiles (docs/model.md §4.1, §5.1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TextField {
    /// `wheel[i].profile_file` (0-based wheel).
    WheelProfile(usize),
    /// `track.irregularity_file`.
    RailProfile,
    /// `track.sections`: `[[track.sections]]` as a TOML inline array (model.md §2.4).
    Sections,
    /// `track.voids`: `[[track.voids]]` as a TOML inline array.
    Voids,
}

/// The co-simulation inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputField {
    /// `speed`, m/s.
    Speed,
    /// `wheel[i].rail_irregularity`, m (0-based wheel).
    RailIrregularity(usize),
    /// `body.external_force`, N.
    ExternalForce,
    /// `wheel[i].suspension_force`, N (0-based wheel).
    SuspensionForce(usize),
}

/// Which statistic of a wheel's impacts an output gives ([`ImpactStatistics`](crate::impacts::ImpactStatistics)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ImpactField {
    /// `wheel[i].impact_count`.
    Count,
    /// `wheel[i].impact_min`.
    Min,
    /// `wheel[i].impact_mean`.
    Mean,
    /// `wheel[i].impact_max`.
    Max,
}

/// First value reference of the parameters.
pub const FIRST_PARAMETER_VR: u32 = 1;

/// First value reference of the inputs.
pub const FIRST_INPUT_VR: u32 = 10001;

/// First value reference of the outputs.
pub const FIRST_OUTPUT_VR: u32 = 20001;

/// First value reference of the impact statistics outputs `wheel[i].impact_*`
/// ([`impact_outputs`](super::impact_outputs)): a block of their own, after the other outputs.
pub const FIRST_IMPACT_OUTPUT_VR: u32 = 30001;

/// A unit of `UnitDefinitions`: name and SI base-unit exponents
/// `[kg, m, s, A, K, mol, cd, rad]`; `None` when the exponents are not
/// integers (FMI 2.0 cannot express them).
pub const UNITS: &[(&str, Option<[i32; 8]>)] = &[
    ("1", Some([0, 0, 0, 0, 0, 0, 0, 0])),
    ("m", Some([0, 1, 0, 0, 0, 0, 0, 0])),
    ("m2", Some([0, 2, 0, 0, 0, 0, 0, 0])),
    ("m4", Some([0, 4, 0, 0, 0, 0, 0, 0])),
    ("kg", Some([1, 0, 0, 0, 0, 0, 0, 0])),
    ("kg/m3", Some([1, -3, 0, 0, 0, 0, 0, 0])),
    ("kg.m2", Some([1, 2, 0, 0, 0, 0, 0, 0])),
    ("s", Some([0, 0, 1, 0, 0, 0, 0, 0])),
    ("m/s", Some([0, 1, -1, 0, 0, 0, 0, 0])),
    ("m/s2", Some([0, 1, -2, 0, 0, 0, 0, 0])),
    ("N", Some([1, 1, -2, 0, 0, 0, 0, 0])),
    ("N/m", Some([1, 0, -2, 0, 0, 0, 0, 0])),
    ("N.s/m", Some([1, 0, -1, 0, 0, 0, 0, 0])),
    ("N/m2", Some([1, -1, -2, 0, 0, 0, 0, 0])),
    ("rad", Some([0, 0, 0, 0, 0, 0, 0, 1])),
    ("m/N^(2/3)", None),
];

pub(super) fn unit(name: &str) -> Option<&'static str> {
    if name.is_empty() {
        return None;
    }
    let found = UNITS.iter().find(|(u, _)| *u == name).map(|(u, _)| *u);
    assert!(found.is_some(), "unit {name} has no UnitDefinitions entry");
    found
}

/// Formats a Real so that it reads back to the same `f64` (shortest round trip).
pub fn format_real(x: f64) -> String {
    if x == 0.0 || (1e-4..1e15).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// The text a start value has in `modelDescription.xml`.
pub fn format_value(value: Value) -> String {
    match value {
        Value::Real(x) => format_real(x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::Text(t) => t.to_string(),
    }
}

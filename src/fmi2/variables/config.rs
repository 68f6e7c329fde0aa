//! What an importer can set: [`Config`], the crate's `Params` in FMI form
//! (fixed slots for the wheel defects and the sensors, the String
//! parameters naming profile files) and the input values; how each
//! [`Variable`] reads and writes it ([`Access`]); the slots each wheel has;
//! and loading the profile files a configuration names.

use super::enumerations::EnumerationType;
use super::kinds::{format_real, Causality, FlatField, HarmonicField, ImpactField, InputField, TextField, Value, VarType, Variability};
use crate::outputs::{OutputVariable, MAX_SENSORS, MAX_WHEELS};
use crate::params::{Flat, FlatShape, FlatType, Harmonic, Params, Range, SensorParams, Speed, MAX_FLATS, MAX_HARMONICS};
use crate::rail::{IrregularitySpec, RailSpectrum};
use crate::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// How a variable is read and written.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Real parameter of the configuration.
    Real(fn(&Config) -> f64, fn(&mut Config, f64)),
    /// An Integer parameter; the setter rejects values it cannot represent.
    Integer(fn(&Config) -> i32, fn(&mut Config, i32) -> Result<(), String>),
    /// A field of harmonic `slot` (0-based) of wheel `wheel` (0-based).
    Harmonic(usize, usize, HarmonicField),
    /// A field of flat `slot` (0-based) of wheel `wheel` (0-based).
    Flat(usize, usize, FlatField),
    /// The position of sensor slot `k` (0-based).
    SensorPosition(usize),
    /// A String parameter: the file of a measured profile.
    Text(TextField),
    /// `wheel[i].profile_max_order` of wheel `i` (0-based).
    ProfileMaxOrder(usize),
    /// The initial rotation angle of wheel `w` (0-based).
    InitialAngle(usize),
    /// `wheel[i].offset` of wheelset `w` (0-based).
    WheelOffset(usize),
    /// An input.
    Input(InputField),
    /// An output of [`crate::outputs::all_output_variables`].
    Output(&'static OutputVariable),
    /// An impact statistic of wheel `w` (0-based), [`impact_outputs`](super::impact_outputs).
    Impacts(usize, ImpactField),
}

impl std::fmt::Debug for Access {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Access::Real(..) => write!(f, "Real"),
            Access::Integer(..) => write!(f, "Integer"),
            Access::Harmonic(w, s, x) => write!(f, "Harmonic({w}, {s}, {x:?})"),
            Access::Flat(w, s, x) => write!(f, "Flat({w}, {s}, {x:?})"),
            Access::SensorPosition(k) => write!(f, "SensorPosition({k})"),
            Access::Text(t) => write!(f, "Text({t:?})"),
            Access::ProfileMaxOrder(w) => write!(f, "ProfileMaxOrder({w})"),
            Access::InitialAngle(w) => write!(f, "InitialAngle({w})"),
            Access::WheelOffset(w) => write!(f, "WheelOffset({w})"),
            Access::Input(i) => write!(f, "Input({i:?})"),
            Access::Output(o) => write!(f, "Output({})", o.name),
            Access::Impacts(w, x) => write!(f, "Impacts({w}, {x:?})"),
        }
    }
}

/// One FMI variable.
#[derive(Debug, Clone)]
pub struct Variable {
    /// Structured name, e.g. `wheel[1].flat[2].depth`.
    pub name: String,
    /// Value reference (unique over all types).
    pub value_reference: u32,
    /// Base type.
    pub kind: VarType,
    /// Causality.
    pub causality: Causality,
    /// Variability.
    pub variability: Variability,
    /// Start value (parameters and inputs), from the default scenario.
    pub start: Option<Value>,
    /// SI unit name (a `UnitDefinitions` entry), if any.
    pub unit: Option<&'static str>,
    /// What it is, with its allowed range or integer codes.
    pub description: String,
    /// The fixed range the FMU checks the value against (at
    /// initialization for parameters, at `fmi2SetReal` for inputs): the
    /// XML's `min`/`max`. Bounds that depend on other parameters (e.g.
    /// `(0, R)`) give only their fixed end; they are in the description.
    pub range: Option<Range>,
    /// The enumeration type of an Integer code, declared in `TypeDefinitions`.
    pub enumeration: Option<&'static EnumerationType>,
    /// How to read and write it.
    pub access: Access,
}

impl Variable {
    /// The XML element of its type: `Enumeration` for an enumeration code
    /// (read and written with `fmi2GetInteger`/`fmi2SetInteger`), else the base type.
    pub fn type_name(&self) -> &'static str {
        if self.enumeration.is_some() {
            "Enumeration"
        } else {
            self.kind.name()
        }
    }

    /// The type as the documentation shows it: `Enumeration (FlatType)` for a code.
    pub fn type_label(&self) -> String {
        match self.enumeration {
            Some(t) => format!("Enumeration ({})", t.name),
            None => self.kind.name().to_string(),
        }
    }

    /// The checked range as an interval, open ends round, e.g. `(0, …)` or
    /// `[1e-7, 0.001]`; empty without one.
    pub fn range_text(&self) -> String {
        let Some(r) = self.range else { return String::new() };
        let end = |x: Option<f64>| match x {
            Some(x) if self.kind == VarType::Real => format_real(x),
            Some(x) => format!("{}", x as i64),
            None => "…".to_string(),
        };
        let open = if r.min_open || r.min.is_none() { '(' } else { '[' };
        let close = if r.max_open || r.max.is_none() { ')' } else { ']' };
        format!("{open}{}, {}{close}", end(r.min), end(r.max))
    }

    /// `initial="exact"` for parameters; no `initial` attribute otherwise.
    pub fn initial(&self) -> Option<&'static str> {
        (self.causality == Causality::Parameter).then_some("exact")
    }
}

/// The defect slots per wheel as the FMU has them, in words.
pub fn defect_slots() -> String {
    format!(
        "wheels 1 and 2 have {} harmonic and {} flat slots each, wheels 3 to {MAX_WHEELS} {} and {}; a measured profile file per wheel adds to them",
        harmonic_slots(0),
        flat_slots(0),
        harmonic_slots(2),
        flat_slots(2)
    )
}

/// Harmonic slots of wheels 3 to 32 in the FMU (wheels 1 and 2, the half
/// car's, have [`MAX_HARMONICS`]): every wheel's full 20 harmonics and 6
/// flats would be 2 880 parameters, and fmpy's `validate_fmu` checks each
/// variable name against the structured-name grammar (about 18 ms a name on
/// a loaded 2-core machine: 72 s for 3 478 variables).
pub const FMU_HARMONICS_PER_EXTRA_WHEEL: usize = 4;

/// Flat slots of wheels 3 to 32 in the FMU (wheels 1 and 2: [`MAX_FLATS`]).
pub const FMU_FLATS_PER_EXTRA_WHEEL: usize = 3;

/// The harmonic slots wheel `w` (0-based) has in the FMU.
pub fn harmonic_slots(w: usize) -> usize {
    if w < 2 { MAX_HARMONICS } else { FMU_HARMONICS_PER_EXTRA_WHEEL }
}

/// The flat slots wheel `w` (0-based) has in the FMU.
pub fn flat_slots(w: usize) -> usize {
    if w < 2 { MAX_FLATS } else { FMU_FLATS_PER_EXTRA_WHEEL }
}

/// A harmonic slot of the configuration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HarmonicSlot {
    /// Half amplitude `A`, m; 0 = unused.
    pub amplitude: f64,
    /// Order `f`.
    pub order: i32,
    /// Phase `χ`, rad.
    pub phase: f64,
}

/// A flat slot of the configuration.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FlatSlot {
    /// 0 none, 1 NFF, 2 PRF, 3 CRF.
    pub kind: i32,
    /// Depth `d`, m.
    pub depth: f64,
    /// Length `l_F`, m; 0 = from the depth (eqs. 17–19).
    pub length: f64,
    /// Centre angle `χ_F`, rad.
    pub position: f64,
    /// 0 paper, 1 chord, 2 raised cosine.
    pub shape: i32,
}

/// Values of the inputs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct InputValues {
    /// Speed, m/s.
    pub speed: f64,
    /// Rail irregularity under each wheel, m.
    pub rail_irregularity: [f64; MAX_WHEELS],
    /// External force on the body, N.
    pub external_force: f64,
    /// Force of the vehicle above on each bare wheelset, N.
    #[serde(default)]
    pub suspension_force: [f64; MAX_WHEELS],
}

/// Everything an importer can set: parameters in FMI form and input values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Config {
    /// The scalar parameters (its `wheels`, `speed` and
    /// `vehicle.external_force` are ignored: slots and inputs hold them).
    pub params: Params,
    /// Harmonic slots per wheel.
    pub harmonics: [[HarmonicSlot; MAX_HARMONICS]; MAX_WHEELS],
    /// Flat slots per wheel.
    pub flats: [[FlatSlot; MAX_FLATS]; MAX_WHEELS],
    /// How many wayside sensor slots are active (`sensors.count`).
    pub sensor_count: i32,
    /// Position of each sensor slot, m (`sensor[k].position`).
    pub sensor_positions: [f64; MAX_SENSORS],
    /// The inputs.
    pub inputs: InputValues,
    /// `wheel[i].profile_file`: a measured wheel profile per wheel, "" none.
    pub profile_files: [String; MAX_WHEELS],
    /// `track.irregularity_file`: a rail profile file, "" none.
    pub rail_file: String,
    /// `track.sections`: the sections as a TOML inline array, "" none (model.md §2.4).
    pub sections_text: String,
    /// `track.voids`: the hanging sleepers as a TOML inline array, "" none.
    pub voids_text: String,
    /// `wheel[i].profile_max_order`: highest order kept of a wheel profile, 0 all.
    pub profile_max_order: [i32; MAX_WHEELS],
}

/// Integer code of a flat type (0 is "none").
pub fn flat_type_code(kind: FlatType) -> i32 {
    match kind {
        FlatType::New => 1,
        FlatType::PartiallyRounded => 2,
        FlatType::CompletelyRounded => 3,
    }
}

/// Integer code of a flat shape.
pub fn flat_shape_code(shape: FlatShape) -> i32 {
    match shape {
        FlatShape::Paper => 0,
        FlatShape::Chord => 1,
        FlatShape::RaisedCosine => 2,
    }
}

fn flat_type_from(code: i32) -> Option<FlatType> {
    match code {
        1 => Some(FlatType::New),
        2 => Some(FlatType::PartiallyRounded),
        3 => Some(FlatType::CompletelyRounded),
        _ => None,
    }
}

fn flat_shape_from(code: i32) -> Option<FlatShape> {
    match code {
        0 => Some(FlatShape::Paper),
        1 => Some(FlatShape::Chord),
        2 => Some(FlatShape::RaisedCosine),
        _ => None,
    }
}

/// Where each wheel's compact defect lists came from: `harmonics[w][k]` is
/// the slot (0-based) of the `k`-th harmonic handed to `Params`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SlotMap {
    harmonics: [Vec<usize>; MAX_WHEELS],
    flats: [Vec<usize>; MAX_WHEELS],
}

impl SlotMap {
    /// Rewrites a parameter name of `Params::validate` (compact indices,
    /// e.g. `wheel[1].flat[1].depth`) into the FMI variable name (slot indices).
    pub fn variable_name(&self, name: &str) -> String {
        if let Some(rest) = name.strip_prefix("sensors[") {
            return format!("sensor[{rest}");
        }
        if name == "sensors" {
            return "sensors.count".to_string();
        }
        for (w, (harmonics, flats)) in self.harmonics.iter().zip(&self.flats).enumerate() {
            for (list, word) in [(harmonics, "harmonic"), (flats, "flat")] {
                let prefix = format!("wheel[{}].{word}[", w + 1);
                if let Some(rest) = name.strip_prefix(&prefix) {
                    if let Some((index, tail)) = rest.split_once(']') {
                        if let Some(slot) = index.parse::<usize>().ok().and_then(|k| list.get(k.wrapping_sub(1))) {
                            return format!("{prefix}{}]{tail}", slot + 1);
                        }
                    }
                }
            }
        }
        name.to_string()
    }
}

impl Config {
    /// The configuration of `params`: its defects spread over the slots.
    pub fn from_params(params: &Params) -> Self {
        let mut harmonics = [[HarmonicSlot { amplitude: 0.0, order: 1, phase: 0.0 }; MAX_HARMONICS]; MAX_WHEELS];
        let mut flats = [[FlatSlot { kind: 0, depth: 0.0, length: 0.0, position: 0.0, shape: 0 }; MAX_FLATS]; MAX_WHEELS];
        for (w, defects) in params.wheels.iter().enumerate() {
            for (j, slot) in harmonics[w].iter_mut().enumerate() {
                slot.order = j as i32 + 1;
            }
            for (slot, h) in harmonics[w].iter_mut().zip(&defects.harmonics) {
                *slot = HarmonicSlot { amplitude: h.amplitude, order: h.order as i32, phase: h.phase };
            }
            for (slot, f) in flats[w].iter_mut().zip(&defects.flats) {
                *slot = FlatSlot {
                    kind: flat_type_code(f.kind),
                    depth: f.depth,
                    length: f.length.unwrap_or(0.0),
                    position: f.position,
                    shape: flat_shape_code(f.shape),
                };
            }
        }
        let mut sensor_positions = [0.0; MAX_SENSORS];
        for (slot, sensor) in sensor_positions.iter_mut().zip(&params.sensors) {
            *slot = sensor.position;
        }
        Config {
            params: params.clone(),
            harmonics,
            flats,
            sensor_count: i32::try_from(params.sensors.len()).unwrap_or(i32::MAX),
            sensor_positions,
            inputs: InputValues {
                speed: params.speed.0,
                rail_irregularity: [0.0; MAX_WHEELS],
                external_force: params.vehicle.external_force,
                suspension_force: params.vehicle.suspension_force,
            },
            profile_files: std::array::from_fn(|_| String::new()),
            rail_file: String::new(),
            sections_text: super::track_sections::sections_text(&params.track.sections),
            voids_text: super::track_sections::voids_text(&params.track.voids),
            profile_max_order: [0; MAX_WHEELS],
        }
    }

    /// The value of String parameter `field`.
    pub fn text(&self, field: TextField) -> &str {
        match field {
            TextField::WheelProfile(w) => &self.profile_files[w],
            TextField::RailProfile => &self.rail_file,
            TextField::Sections => &self.sections_text,
            TextField::Voids => &self.voids_text,
        }
    }

    /// Sets String parameter `field`.
    pub fn set_text(&mut self, field: TextField, value: String) {
        match field {
            TextField::WheelProfile(w) => self.profile_files[w] = value,
            TextField::RailProfile => self.rail_file = value,
            TextField::Sections => self.sections_text = value,
            TextField::Voids => self.voids_text = value,
        }
    }

    /// Reads the profile files into `params` (relative paths against
    /// `resources`, the FMU's resources folder): the error names the file,
    /// the line and the reason.
    pub fn load_profiles(&self, params: &mut Params, resources: Option<&std::path::Path>) -> Result<(), String> {
        let resolve = |name: &str| {
            let path = std::path::Path::new(name);
            match resources {
                Some(r) if path.is_relative() => r.join(path),
                _ => path.to_path_buf(),
            }
        };
        for (w, file) in self.profile_files.iter().enumerate() {
            if !file.is_empty() {
                let max_order = u32::try_from(self.profile_max_order[w]).ok().filter(|&m| m > 0);
                let options = crate::profile::ProfileOptions { max_order, ..Default::default() };
                let profile = crate::profile::WheelProfile::read(&resolve(file), &options)
                    .map_err(|e| format!("wheel[{}].profile_file = {file:?}: {e}", w + 1))?;
                params.wheels[w].profile = Some(profile);
            }
        }
        params.track.irregularity = generated_rail(self.params.track.irregularity.as_ref(), &self.rail_file)?;
        if !self.rail_file.is_empty() {
            let profile = crate::rail::RailProfile::read(&resolve(&self.rail_file))
                .map_err(|e| format!("track.irregularity_file = {:?}: {e}", self.rail_file))?;
            params.track.irregularity = Some(crate::rail::IrregularitySpec {
                file: Some(self.rail_file.clone()),
                profile: Some(std::sync::Arc::new(profile)),
                ..Default::default()
            });
        }
        Ok(())
    }

    /// The start configuration: the shipped default scenario.
    pub fn default_scenario() -> Self {
        Config::from_params(&Scenario::default_scenario().params)
    }

    /// The `Params` this configuration describes (not yet validated), and
    /// the slot map that names validation errors by FMI variable.
    pub fn to_params(&self) -> Result<(Params, SlotMap), String> {
        let mut params = self.params.clone();
        let mut map = SlotMap::default();
        params.track.sections = super::track_sections::parse_sections(&self.sections_text)?;
        params.track.voids = super::track_sections::parse_voids(&self.voids_text)?;
        for w in 0..MAX_WHEELS {
            let defects = &mut params.wheels[w];
            defects.harmonics.clear();
            defects.flats.clear();
            for (j, h) in self.harmonics[w].iter().enumerate() {
                if h.amplitude != 0.0 {
                    let order = u32::try_from(h.order).map_err(|_| {
                        format!("invalid parameter wheel[{}].harmonic[{}].order = {}: allowed an integer in 1..=100", w + 1, j + 1, h.order)
                    })?;
                    defects.harmonics.push(Harmonic { amplitude: h.amplitude, order, phase: h.phase });
                    map.harmonics[w].push(j);
                }
            }
            for (k, f) in self.flats[w].iter().enumerate() {
                if f.kind == 0 {
                    continue;
                }
                let p = format!("wheel[{}].flat[{}]", w + 1, k + 1);
                let kind = flat_type_from(f.kind)
                    .ok_or_else(|| format!("invalid parameter {p}.type = {}: allowed 0 none, 1 NFF, 2 PRF, 3 CRF", f.kind))?;
                let shape = flat_shape_from(f.shape)
                    .ok_or_else(|| format!("invalid parameter {p}.shape = {}: allowed 0 paper, 1 chord, 2 raised cosine", f.shape))?;
                defects.flats.push(Flat {
                    kind,
                    depth: f.depth,
                    length: (f.length != 0.0).then_some(f.length),
                    position: f.position,
                    shape,
                });
                map.flats[w].push(k);
            }
        }
        let count = usize::try_from(self.sensor_count).unwrap_or(0);
        if count > MAX_SENSORS {
            return Err(invalid("sensors.count", count, &format!("an integer in 0..={MAX_SENSORS} (there are {MAX_SENSORS} sensor slots)")));
        }
        params.sensors = self.sensor_positions[..count].iter().map(|&position| SensorParams { position }).collect();
        params.speed = Speed(self.inputs.speed);
        params.vehicle.external_force = self.inputs.external_force;
        params.vehicle.suspension_force = self.inputs.suspension_force;
        Ok((params, map))
    }

    /// Reads variable `v` (not an output).
    pub fn get(&self, access: &Access) -> Option<Value> {
        Some(match *access {
            Access::Real(get, _) => Value::Real(get(self)),
            Access::Integer(get, _) => Value::Integer(get(self)),
            Access::Harmonic(w, s, field) => {
                let h = &self.harmonics[w][s];
                match field {
                    HarmonicField::Amplitude => Value::Real(h.amplitude),
                    HarmonicField::Order => Value::Integer(h.order),
                    HarmonicField::Phase => Value::Real(h.phase),
                }
            }
            Access::Flat(w, s, field) => {
                let f = &self.flats[w][s];
                match field {
                    FlatField::Type => Value::Integer(f.kind),
                    FlatField::Depth => Value::Real(f.depth),
                    FlatField::Length => Value::Real(f.length),
                    FlatField::Position => Value::Real(f.position),
                    FlatField::Shape => Value::Integer(f.shape),
                }
            }
            Access::SensorPosition(k) => Value::Real(self.sensor_positions[k]),
            Access::ProfileMaxOrder(w) => Value::Integer(self.profile_max_order[w]),
            Access::InitialAngle(w) => Value::Real(self.params.vehicle.initial_angle[w]),
            Access::WheelOffset(w) => Value::Real(self.params.vehicle.wheel_offset[w]),
            Access::Input(input) => Value::Real(match input {
                InputField::Speed => self.inputs.speed,
                InputField::RailIrregularity(w) => self.inputs.rail_irregularity[w],
                InputField::ExternalForce => self.inputs.external_force,
                InputField::SuspensionForce(w) => self.inputs.suspension_force[w],
            }),
            Access::Output(_) | Access::Impacts(..) | Access::Text(_) => return None,
        })
    }

    /// Writes variable `v` (not an output); `value` has the variable's type.
    pub fn set(&mut self, v: &Variable, value: Value) -> Result<(), String> {
        let name = &v.name;
        match (v.access, value) {
            (Access::Real(_, set), Value::Real(x)) => set(self, x),
            (Access::Integer(_, set), Value::Integer(i)) => set(self, i).map_err(|allowed| invalid(name, i, &allowed))?,
            (Access::Harmonic(w, s, field), value) => {
                let h = &mut self.harmonics[w][s];
                match (field, value) {
                    (HarmonicField::Amplitude, Value::Real(x)) => h.amplitude = x,
                    (HarmonicField::Order, Value::Integer(i)) => {
                        if i < 0 {
                            return Err(invalid(name, i, "an integer in 1..=100"));
                        }
                        h.order = i;
                    }
                    (HarmonicField::Phase, Value::Real(x)) => h.phase = x,
                    _ => return Err(format!("{name} has another type")),
                }
            }
            (Access::Flat(w, s, field), value) => {
                let f = &mut self.flats[w][s];
                match (field, value) {
                    (FlatField::Type, Value::Integer(i)) => {
                        if flat_type_from(i).is_none() && i != 0 {
                            return Err(invalid(name, i, "0 none, 1 NFF, 2 PRF or 3 CRF"));
                        }
                        f.kind = i;
                    }
                    (FlatField::Depth, Value::Real(x)) => f.depth = x,
                    (FlatField::Length, Value::Real(x)) => f.length = x,
                    (FlatField::Position, Value::Real(x)) => f.position = x,
                    (FlatField::Shape, Value::Integer(i)) => {
                        if flat_shape_from(i).is_none() {
                            return Err(invalid(name, i, "0 paper, 1 chord or 2 raised cosine"));
                        }
                        f.shape = i;
                    }
                    _ => return Err(format!("{name} has another type")),
                }
            }
            (Access::SensorPosition(k), Value::Real(x)) => self.sensor_positions[k] = x,
            (Access::ProfileMaxOrder(w), Value::Integer(i)) => {
                count_setter(i).map_err(|allowed| invalid(name, i, &allowed))?;
                self.profile_max_order[w] = i;
            }
            (Access::InitialAngle(w), Value::Real(x)) => self.params.vehicle.initial_angle[w] = x,
            (Access::WheelOffset(w), Value::Real(x)) => self.params.vehicle.wheel_offset[w] = x,
            (Access::Input(input), Value::Real(x)) => match input {
                InputField::Speed => self.inputs.speed = x,
                InputField::RailIrregularity(w) => self.inputs.rail_irregularity[w] = x,
                InputField::ExternalForce => self.inputs.external_force = x,
                InputField::SuspensionForce(w) => self.inputs.suspension_force[w] = x,
            },
            (Access::Output(_) | Access::Impacts(..), _) => return Err(format!("{name} is an output and cannot be set")),
            (Access::Text(field), Value::Text(t)) => self.set_text(field, t.to_string()),
            (Access::Text(_), _) => return Err(format!("{name} is a String: set it with fmi2SetString")),
            _ => return Err(format!("{name} has another type")),
        }
        Ok(())
    }
}

pub(super) fn invalid(name: &str, value: impl std::fmt::Display, allowed: &str) -> String {
    format!("invalid parameter {name} = {value}: allowed {allowed}")
}

pub(super) fn count_setter(value: i32) -> Result<usize, String> {
    usize::try_from(value).map_err(|_| "a non-negative integer".to_string())
}

/// The generated rail of `spec` (the `track.irregularity.*` parameters),
/// or none when they all hold their start values: an error names a
/// generation parameter set without a spectrum, or a spectrum together with
/// `track.irregularity_file`.
pub(super) fn generated_rail(spec: Option<&IrregularitySpec>, rail_file: &str) -> Result<Option<IrregularitySpec>, String> {
    let Some(spec) = spec else { return Ok(None) };
    if spec.spectrum.is_none() && spec.file.is_some() {
        // A file spec of `Config::from_params` (its profile loaded): kept as it came.
        return Ok(Some(spec.clone()));
    }
    if spec.spectrum.is_none() {
        let set = [
            ("class", spec.class.map(f64::from)),
            ("seed", spec.seed.map(|s| s as f64)),
            ("min_wavelength", spec.min_wavelength),
            ("max_wavelength", spec.max_wavelength),
            ("start", spec.start),
            ("length", spec.length),
            ("spacing", spec.spacing),
        ];
        return match set.iter().find_map(|(key, v)| v.map(|v| (key, v))) {
            Some((key, v)) => Err(invalid(
                &format!("track.irregularity.{key}"),
                v,
                "its start value while track.irregularity.spectrum = 0 (none): set a spectrum 1..=4 to generate a rail",
            )),
            None => Ok(None),
        };
    }
    if !rail_file.is_empty() {
        return Err(invalid(
            "track.irregularity.spectrum",
            format!("{} with track.irregularity_file = {rail_file:?}", spec.spectrum.map_or("none", RailSpectrum::name)),
            "0 (none) when a rail file is given: either a file or a spectrum",
        ));
    }
    let mut spec = IrregularitySpec { profile: None, ..spec.clone() };
    spec.load(None).map_err(|e| e.to_string())?;
    Ok(Some(spec))
}

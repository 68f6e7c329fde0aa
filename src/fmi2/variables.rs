//! The one FMI variable table. Every variable of the FMU is declared here,
//! once: name, value reference, type, causality, variability, start, unit,
//! description, and how it is read from or written to the instance. From
//! this table come the getters and setters, `modelDescription.xml`, the
//! value-reference constants of `include/wheeltrack.h`
//! (`value_references.rs`, checked by a test), the ModelStructure, the GUID
//! and the variable list of the FMU documentation.
//!
//! Parameters live in a [`Config`]: the crate's [`Params`](crate::Params) plus fixed slots
//! for the wheel defects (up to [`MAX_HARMONICS`](crate::params::MAX_HARMONICS) harmonics and
//! [`MAX_FLATS`](crate::params::MAX_FLATS) flats on wheels 1 and 2, [`FMU_HARMONICS_PER_EXTRA_WHEEL`]
//! and [`FMU_FLATS_PER_EXTRA_WHEEL`] on each further wheel) and the input values. Start values are
//! read from the default scenario
//! ([`crate::scenario::Scenario::default_scenario`]) through the same
//! accessors, so they cannot drift from it.
//!
//! Encodings of values that `Params` keeps as `Option` (documented in each
//! description): `0` means "the default" for `track.modes` (3 per span),
//! `track.window_sleepers` (the fewest that keep `track.window_margin`),
//! `vehicle.initial_position`,
//! `contact.hertz_constant`, `contact.bedding_modulus` and
//! `wheel[i].flat[k].length` (length from the depth by the paper's eqs. 17–19).
//! A harmonic slot with amplitude 0 and a flat slot of type 0 are unused.
//!
//! The table is this file; its parts are rooms of their own: the vocabulary
//! (`kinds`), the enumeration types (`enumerations`), the configuration and
//! how each variable reads and writes it (`config`), the parameters
//! (`parameters`, built with `proto`; the rail spectrum's in
//! `rail_spectrum`) and the inputs and outputs (`io`). Every public name is
//! re-exported here, so `fmi2::variables::X` is where it always was.

mod config;
mod enumerations;
mod io;
mod kinds;
mod parameters;
mod proto;
mod rail_spectrum;
mod track_sections;

pub use config::*;
pub use enumerations::*;
pub use io::*;
pub use kinds::*;
pub use parameters::*;

use config::invalid;
use kinds::unit;
use parameters::parameters;

use crate::outputs::fmu_output_variables;
use crate::scenario::Scenario;
use std::sync::OnceLock;

/// What the model is, built from the enumerations and the slot counts so
/// that it names every option the FMU has: the `description` of
/// `modelDescription.xml` (the FMU documentation lists the same items).
pub fn model_summary() -> String {
    let items = |t: &EnumerationType| t.items.iter().map(|(n, v, d)| format!("{v} {n} = {d}")).collect::<Vec<_>>().join("; ");
    format!(
        "Vertical dynamics of a railway wheel-rail-track system with out-of-round wheels on a modal rail over discrete supports. Vehicle (vehicle.model): {}. Track (track.kind): {}. Contact (contact.model): {}. Integrator (solver.method): {}. Wheel defects: {}. Every Enumeration parameter also has an Integer twin <name>_code holding the same value, for masters without Enumeration variables",
        items(&VEHICLE_MODEL),
        items(&TRACK_KIND),
        items(&CONTACT_MODEL),
        items(&INTEGRATION_METHOD),
        defect_slots()
    )
}

fn build() -> Vec<Variable> {
    let start = Config::default_scenario();
    let mut table = Vec::new();
    let parameters = parameters();
    assert!(parameters.len() < (FIRST_INPUT_VR - FIRST_PARAMETER_VR) as usize, "parameter value references run into the inputs'");
    assert!(inputs().len() < (FIRST_OUTPUT_VR - FIRST_INPUT_VR) as usize, "input value references run into the outputs'");
    for (i, proto) in parameters.into_iter().enumerate() {
        let variable = Variable {
            value_reference: FIRST_PARAMETER_VR + i as u32,
            start: match proto.access {
                Access::Text(field) => {
                    assert!(start.text(field).is_empty(), "a String starts empty");
                    Some(Value::Text(""))
                }
                access => start.get(&access),
            },
            name: proto.name,
            kind: proto.kind,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            unit: unit(proto.unit),
            description: proto.description,
            range: proto.range,
            enumeration: proto.enumeration,
            access: proto.access,
        };
        table.push(variable);
    }
    for (i, (name, u, description, field, range)) in inputs().into_iter().enumerate() {
        let access = Access::Input(field);
        table.push(Variable {
            name,
            value_reference: FIRST_INPUT_VR + i as u32,
            kind: VarType::Real,
            causality: Causality::Input,
            variability: Variability::Continuous,
            start: start.get(&access),
            unit: unit(u),
            description,
            range: Some(range),
            enumeration: None,
            access,
        });
    }
    // The accelerations came later: after the sensors', so that no earlier
    // output's value reference changed; the velocities later still.
    for (i, output) in fmu_output_variables().enumerate() {
        table.push(Variable {
            name: output.name.to_string(),
            value_reference: FIRST_OUTPUT_VR + i as u32,
            kind: if output.boolean { VarType::Boolean } else { VarType::Real },
            causality: Causality::Output,
            variability: if output.boolean { Variability::Discrete } else { Variability::Continuous },
            start: None,
            unit: if output.boolean { None } else { unit(output.unit) },
            description: output.description.to_string(),
            range: None,
            enumeration: None,
            access: Access::Output(output),
        });
    }
    let last_output = table.last().map_or(FIRST_OUTPUT_VR, |v| v.value_reference);
    assert!(last_output < FIRST_IMPACT_OUTPUT_VR, "output value references run into the impact outputs'");
    table.extend(impact_outputs());
    table
}

/// Every variable, parameters first, then inputs, then outputs, sorted by value reference.
pub fn variables() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(build)
}

/// The variable with value reference `vr`.
pub fn by_value_reference(vr: u32) -> Option<&'static Variable> {
    let table = variables();
    table.binary_search_by_key(&vr, |v| v.value_reference).ok().map(|i| &table[i])
}

/// The variable named `name`.
pub fn by_name(name: &str) -> Option<&'static Variable> {
    variables().iter().find(|v| v.name == name)
}

impl Config {
    /// Every parameter, used or not (a harmonic slot of amplitude 0, a flat
    /// slot of type 0), inside the `min`/`max` that `modelDescription.xml`
    /// declares for it (inclusive, as FMI 2.0 bounds are), so that no value
    /// the XML forbids is run or carried through an FMU state. An open
    /// end's limit itself (a used flat's depth 0) is the validation's.
    pub fn check_declared_ranges(&self) -> Result<(), String> {
        for v in variables().iter().filter(|v| v.causality == Causality::Parameter) {
            let Some(range) = v.range else { continue };
            let x = match self.get(&v.access) {
                Some(Value::Real(x)) => x,
                Some(Value::Integer(i)) => f64::from(i),
                _ => continue,
            };
            let inside = range.min.is_none_or(|lo| x >= lo) && range.max.is_none_or(|hi| x <= hi);
            if x.is_nan() || !inside {
                let bound = |b: Option<f64>| b.map_or_else(|| "none".to_string(), crate::error::compact_number);
                return Err(format!(
                    "{}, its declared min = {} and max = {} (every slot, used or not)",
                    invalid(&v.name, crate::error::compact_number(x), &range.describe(v.unit.unwrap_or(""))),
                    bound(range.min),
                    bound(range.max)
                ));
            }
        }
        Ok(())
    }
}

/// The name of the C constant of a value reference: `WT_VR_` and the
/// variable name in capitals with `.` as `_` and brackets dropped,
/// e.g. `wheel[1].flat[2].depth` -> `WT_VR_WHEEL1_FLAT2_DEPTH`.
pub fn constant_name(name: &str) -> String {
    let mut s = String::from("WT_VR_");
    for ch in name.chars() {
        match ch {
            '.' => s.push('_'),
            '[' | ']' => {}
            c => s.push(c.to_ascii_uppercase()),
        }
    }
    s
}

/// The GUID: a UUID v5 (SHA-1, name based) of everything the table says
/// and the crate version, so any change to the variables gives a new GUID.
pub fn guid() -> &'static str {
    static GUID: OnceLock<String> = OnceLock::new();
    GUID.get_or_init(|| {
        let mut text = format!("wheeltrack {}\n", env!("CARGO_PKG_VERSION"));
        for v in variables() {
            text.push_str(&format!(
                "{}|{}|{}|{}|{}|{}|{}|{}|{:?}|{:?}\n",
                v.name,
                v.value_reference,
                v.kind.name(),
                v.causality.name(),
                v.variability.name(),
                v.start.map(format_value).unwrap_or_default(),
                v.unit.unwrap_or(""),
                v.description,
                v.range,
                v.enumeration
            ));
        }
        let namespace = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_URL, b"urn:wheeltrack:fmi2");
        format!("{{{}}}", uuid::Uuid::new_v5(&namespace, text.as_bytes()))
    })
}

/// The source text of `src/fmi2/value_references.rs`, generated from the table.
pub fn value_references_source() -> String {
    let mut s = String::from(
        "// Generated from the variable table (src/fmi2/variables.rs); do not edit.\n\
         // Regenerate: WHEELTRACK_BLESS=1 cargo test --release --test header_up_to_date\n\
         //! Value references of every FMI variable, as C constants for `include/wheeltrack.h`.\n\n\
         use super::types::fmi2ValueReference;\n\n",
    );
    for v in variables() {
        let unit = v.unit.map(|u| format!(", {u}")).unwrap_or_default();
        s.push_str(&format!(
            "/// `{}` ({} {}{unit}): {}\n",
            v.name,
            v.causality.name(),
            v.kind.name(),
            v.description.replace('*', "·")
        ));
        s.push_str(&format!("pub const {}: fmi2ValueReference = {};\n", constant_name(&v.name), v.value_reference));
    }
    s.push_str(&format!(
        "/// Number of FMI variables.\npub const WT_VARIABLE_COUNT: usize = {};\n",
        variables().len()
    ));
    let scenario = Scenario::default_scenario();
    s.push_str(&format!(
        "/// Stop time of the default experiment (the default scenario's duration), s.\npub const WT_DEFAULT_STOP_TIME: f64 = {};\n",
        format_real_rust(scenario.duration)
    ));
    s.push_str(&format!(
        "/// Communication step of the default experiment (the default scenario's output step), s.\npub const WT_DEFAULT_STEP_SIZE: f64 = {};\n",
        format_real_rust(scenario.output_step)
    ));
    s
}

/// A Real as a Rust literal that reads back exactly.
fn format_real_rust(x: f64) -> String {
    let text = format_real(x);
    if text.contains(['.', 'e']) {
        text
    } else {
        format!("{text}.0")
    }
}

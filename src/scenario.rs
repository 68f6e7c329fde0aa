//! Scenarios: a named set of parameters plus how long to run and how often
//! to record. (Minimal first version: the default scenario in code; the TOML
//! scenario files extend this.)

use crate::params::{Flat, FlatShape, FlatType, Params, Speed};

/// A simulation study: parameters, duration and output interval.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Short name, used for output file names.
    pub name: String,
    /// One-line description.
    pub title: String,
    /// The model parameters.
    pub params: Params,
    /// Simulated duration, s.
    pub duration: f64,
    /// Output (communication) interval, s.
    pub output_step: f64,
}

impl Scenario {
    /// The shipped default: the paper's case 3, sequence 1 (NFF, PRF, CRF,
    /// 3 mm deep, 105/135/165 mm long at 90°, 210°, 330° on the front wheel), 120 km/h.
    pub fn default_scenario() -> Self {
        let mut params = Params { speed: Speed(120.0 / 3.6), ..Params::default() };
        let flat = |kind, length: f64, deg: f64| Flat {
            kind,
            depth: 3e-3,
            length: Some(length),
            position: deg.to_radians(),
            shape: FlatShape::Paper,
        };
        params.wheels[0].flats = vec![
            flat(FlatType::New, 0.105, 90.0),
            flat(FlatType::PartiallyRounded, 0.135, 210.0),
            flat(FlatType::CompletelyRounded, 0.165, 330.0),
        ];
        Scenario {
            name: "default".into(),
            title: "Paper case 3, sequence 1: 3 mm NFF, PRF, CRF at 90°, 210°, 330°; 120 km/h".into(),
            params,
            duration: 0.15,
            output_step: 1e-4,
        }
    }
}

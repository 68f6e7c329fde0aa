//! The FMU's `track.sections` and `track.voids` (issue 32, model.md §2.4):
//! String parameters holding the scenario file's tables as one TOML
//! inline array each, the same keys as `[[track.sections]]` and
//! `[[track.voids]]`:
//!
//! ```text
//! track.sections = [{from = 30.0, to = 50.0, ballast_stiffness = 9.6e8}]
//! track.voids    = [{sleeper = 7, gap = 1e-3}, {at = 4.8, gap = 2e-3}]
//! ```
//!
//! An empty string is none. A number of sections that FMI 2.0 cannot hold
//! in fixed slots without a cap (and a value each) is why they are text:
//! one variable per table, whatever its length.

use crate::params::{TrackSection, TrackVoid};
use serde::Deserialize;

/// One TOML inline array of tables, read as the value of a key.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Tables<T> {
    tables: Vec<T>,
}

/// The tables of the String parameter `name` (`track.sections` or
/// `track.voids`: a TOML inline array with the keys of `[[name]]`; empty:
/// none); the error names the parameter.
fn parse_tables<T: serde::de::DeserializeOwned>(name: &str, text: &str) -> Result<Vec<T>, String> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    toml::from_str::<Tables<T>>(&format!("tables = {text}"))
        .map(|t| t.tables)
        .map_err(|e| format!("invalid parameter {name} = {text:?}: allowed a TOML inline array of tables with the keys of [[{name}]] ({})", e.message()))
}

/// The sections of the String parameter `track.sections` (empty: none).
pub(super) fn parse_sections(text: &str) -> Result<Vec<TrackSection>, String> {
    parse_tables("track.sections", text)
}

/// The voids of the String parameter `track.voids` (empty: none).
pub(super) fn parse_voids(text: &str) -> Result<Vec<TrackVoid>, String> {
    parse_tables("track.voids", text)
}

/// A TOML float that reads back to the same `f64`.
fn number(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf".into() } else { "-inf".into() }
    } else {
        format!("{x:?}")
    }
}

/// `sections` as the String parameter's text ("" for none).
pub(super) fn sections_text(sections: &[TrackSection]) -> String {
    if sections.is_empty() {
        return String::new();
    }
    let tables: Vec<String> = sections
        .iter()
        .map(|s| {
            let mut keys = vec![format!("from = {}", number(s.from)), format!("to = {}", number(s.to))];
            let optional = [
                ("railpad_stiffness", s.railpad_stiffness),
                ("railpad_damping", s.railpad_damping),
                ("sleeper_mass", s.sleeper_mass),
                ("ballast_stiffness", s.ballast_stiffness),
                ("ballast_damping", s.ballast_damping),
                ("ballast_mass", s.ballast_mass),
                ("subgrade_stiffness", s.subgrade_stiffness),
                ("subgrade_damping", s.subgrade_damping),
                ("shear_stiffness", s.shear_stiffness),
                ("shear_damping", s.shear_damping),
            ];
            keys.extend(optional.iter().filter_map(|(k, v)| v.map(|v| format!("{k} = {}", number(v)))));
            format!("{{{}}}", keys.join(", "))
        })
        .collect();
    format!("[{}]", tables.join(", "))
}

/// `voids` as the String parameter's text ("" for none).
pub(super) fn voids_text(voids: &[TrackVoid]) -> String {
    if voids.is_empty() {
        return String::new();
    }
    let tables: Vec<String> = voids
        .iter()
        .map(|v| {
            let place = match (v.sleeper, v.at) {
                (Some(j), Some(at)) => format!("sleeper = {j}, at = {}", number(at)),
                (Some(j), None) => format!("sleeper = {j}"),
                (None, Some(at)) => format!("at = {}", number(at)),
                (None, None) => String::new(),
            };
            let sep = if place.is_empty() { "" } else { ", " };
            format!("{{{place}{sep}gap = {}}}", number(v.gap))
        })
        .collect();
    format!("[{}]", tables.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_text_reads_back_to_the_same_tables() {
        let sections = vec![
            TrackSection { from: 1.2, to: 3.0, ballast_stiffness: Some(9.6e8), railpad_damping: Some(0.1 + 0.2), ..Default::default() },
            TrackSection { from: 3.0, to: 4.0, shear_stiffness: Some(0.0), ..Default::default() },
        ];
        assert_eq!(parse_sections(&sections_text(&sections)).unwrap(), sections);
        let voids = vec![TrackVoid { sleeper: Some(7), at: None, gap: 1e-3 }, TrackVoid { sleeper: None, at: Some(4.8), gap: 0.0 }];
        assert_eq!(parse_voids(&voids_text(&voids)).unwrap(), voids);
        assert!(parse_sections("").unwrap().is_empty());
        let e = parse_sections("[{from = 1.0, to = 2.0, ballast = 3.0}]").unwrap_err();
        assert!(e.contains("track.sections") && e.contains("ballast"), "{e}");
        assert!(parse_voids("{sleeper = 3}").unwrap_err().contains("track.voids"));
    }
}

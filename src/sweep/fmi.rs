//! A sweep's points as FMU start values, for the Dask driver
//! (`python -m wheeltrack_sweep`): `wheeltrack sweep FILE --print-points`
//! prints one JSON document with, per point, the table cells of its axis
//! values, its stop time and output step, and every FMI parameter and input
//! whose start value differs from the FMU's default (the shipped default
//! scenario), by its structured FMI name (`wheel[1].flat[1].depth`,
//! `speed`, …).
//!
//! Why the CLI resolves the points rather than the Python side: a sweep
//! axis names a scenario key (`wheel1.flats[1].position_deg`, `speed_kmh`,
//! `contact.model = "hertz"`), which becomes FMI values only through the
//! scenario loader (degrees to radians, km/h to m/s, names of enumerations
//! to codes, defaults derived from other parameters); random points come from
//! this crate's generator. Going through the same code
//! ([`crate::fmi2::variables::Config::from_params`]) gives both sides the
//! same points, bit for bit, and nothing to keep in step by hand when the
//! variable table grows.

use super::{value_text, Sweep};
use crate::error::Result;
use crate::fmi2::variables::{variables, Causality, Config, Value};
use crate::report::csv::write_number;
use std::fmt::Write as _;

/// A JSON string literal.
fn json_string(s: &str) -> String {
    let mut out = String::with_capacity(s.len() + 2);
    out.push('"');
    for c in s.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

fn json_value(v: Value) -> String {
    match v {
        Value::Real(x) => {
            let mut s = String::new();
            write_number(&mut s, x);
            // JSON has no `inf`/`NaN`; start values are finite once validated.
            if !x.is_finite() {
                s = "null".into();
            }
            s
        }
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::Text(t) => json_string(t),
    }
}

/// Measured wheel profiles and rail files do not reach the FMU from here
/// (its String parameters take a path the workers must read, and it has
/// only `profile_max_order` of a profile's options): a point that has one
/// is an error, not a run on a round wheel and a smooth rail.
fn refuse_profile_files(sweep: &Sweep, point: usize, params: &crate::Params) -> Result<()> {
    let wheel = params.wheels.iter().position(|w| w.profile.is_some());
    let rail = params.track.irregularity.as_ref().is_some_and(|i| i.file.is_some());
    let what = match (wheel, rail) {
        (Some(w), _) => format!("wheel{}.profile.file", w + 1),
        (None, true) => "track.irregularity.file".to_string(),
        (None, false) => return Ok(()),
    };
    Err(crate::Error::Scenario {
        file: sweep.source.clone(),
        message: format!(
            "point {point}: {what}: profile files do not reach the FMU through --print-points (the Dask driver would run a round wheel on a smooth rail); \
             run this sweep with `wheeltrack sweep`, or generate the rail from a spectrum (track.irregularity.spectrum, seed)"
        ),
    })
}

/// The JSON document of every point of `sweep` (see the module docs).
pub fn points_json(sweep: &Sweep) -> Result<String> {
    let defaults = Config::default_scenario();
    let settable: Vec<_> = variables().iter().filter(|v| v.causality != Causality::Output).collect();
    let mut out = String::new();
    let _ = write!(
        out,
        "{{\"name\":{},\"title\":{},\"threshold\":{},\"wheels\":{},\"axes\":[{}],\"header\":{},\"points\":[",
        json_string(&sweep.name),
        json_string(&sweep.title),
        json_value(Value::Real(sweep.threshold)),
        sweep.wheels,
        sweep.axes.iter().map(|a| json_string(&a.name)).collect::<Vec<_>>().join(","),
        json_string(&super::run::header(sweep)),
    );
    for i in 0..sweep.len() {
        let scenario = sweep.scenario(i)?;
        let run = &scenario.runs()[0];
        refuse_profile_files(sweep, i, &run.params)?;
        let config = Config::from_params(&run.params);
        let axes: Vec<String> = sweep.values(i).iter().map(|v| json_string(&value_text(v))).collect();
        let start: Vec<String> = settable
            .iter()
            .filter_map(|v| {
                let value = config.get(&v.access)?;
                (Some(value) != defaults.get(&v.access)).then(|| format!("{}:{}", json_string(&v.name), json_value(value)))
            })
            .collect();
        let _ = write!(
            out,
            "{}{{\"point\":{i},\"axes\":[{}],\"wheels\":{},\"stop_time\":{},\"output_step\":{},\"outputs\":{},\"start\":{{{}}}}}",
            if i == 0 { "" } else { "," },
            axes.join(","),
            run.params.vehicle.wheel_count(),
            json_value(Value::Real(run.duration)),
            json_value(Value::Real(scenario.output_step)),
            scenario.output_count(run.duration),
            start.join(","),
        );
        out.push('\n');
    }
    out.push_str("]}\n");
    Ok(out)
}

//! Wayside sensors the modelled track never covers: such a sensor is
//! accepted (any finite position is valid, [`crate::params::SensorParams`])
//! but reads 0 for the whole run, which looks like a quiet rail rather than
//! a mistake. [`warnings`] names each one and the track's extent; the CLI
//! prints them on stderr and the FMU logs them at
//! `fmi2ExitInitializationMode` (returning `fmi2Warning`), so both say the
//! same from one place.
//!
//! What is checked (a sure "never covered", not a guess about the run):
//! the finite track covers `(0, L)`; the moving track covers a sensor while
//! the vehicle passes it, and the vehicle only moves forward (speed ≥ 0), so
//! a sensor behind the last wheel's start is never passed. A moving-track
//! sensor ahead of the vehicle that a short run does not reach is not
//! flagged (the FMU does not know the run's end when it starts).

use crate::params::{Params, TrackKind};

/// How the scenario file names sensor `k` (from 1): `sensors[k].position`.
pub fn scenario_name(k: usize) -> String {
    format!("sensors[{k}].position")
}

/// How the FMU names sensor `k` (from 1): `sensor[k].position`.
pub fn fmi_name(k: usize) -> String {
    format!("sensor[{k}].position")
}

/// One warning per sensor the track never covers, naming sensor `k` (from
/// 1) as `name(k)` ([`scenario_name`], [`fmi_name`]).
pub fn warnings(params: &Params, name: fn(usize) -> String) -> Vec<String> {
    let mut found = Vec::new();
    match params.track.kind {
        TrackKind::Finite => {
            let length = params.track.rail_length();
            for (k, s) in params.sensors.iter().enumerate() {
                if !(s.position > 0.0 && s.position < length) {
                    found.push(format!(
                        "{} = {} m is off the finite track (0, L = {length} m): it reads 0 for the whole run",
                        name(k + 1),
                        s.position
                    ));
                }
            }
        }
        TrackKind::Moving => {
            let v = &params.vehicle;
            let last = v.wheel_count().max(1) - 1;
            let rear = v.start_position(&params.track) - v.wheel_offset(last);
            for (k, s) in params.sensors.iter().enumerate() {
                if s.position < rear {
                    found.push(format!(
                        "{} = {} m is behind the vehicle's last wheel at the start (x = {rear} m) on the moving track: \
                         the vehicle moves forward and never passes it, so it reads 0 (covered false) once the window has left it",
                        name(k + 1),
                        s.position
                    ));
                }
            }
        }
    }
    found
}

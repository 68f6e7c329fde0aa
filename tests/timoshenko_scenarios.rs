//! Every shipped scenario runs with the Timoshenko rail (issue 31: "track.rail_beam
//! = timoshenko runs every shipped scenario"): each run of each
//! `scenarios/*.toml`, its duration cut to [`DURATION`], with
//! `track.rail_beam = timoshenko` beside the same run as shipped
//! (Euler–Bernoulli), and what the beam may and may not change:
//!
//! - the static wheel loads at t = 0 are the vehicle's statics, not the
//!   track's: the same for both beams (relative 1e-9; measured 9.4e-15 at 12 wavenumbers per span);
//! - the rail under each wheel sinks further in the static equilibrium:
//!   the shear deformation adds compliance to the rail in series with its
//!   bending (measured: +4.06 to +7.44 % over the 33 runs of 16 files), so more than 1 %
//!   and less than 15 % further;
//! - every output is finite at every output time, and each wheel's peak
//!   contact force over the run is 0.7 to 1.15 times the Euler–Bernoulli
//!   run's (measured: 0.791-1.022; the softer rail lowers the impacts: the
//!   study cases' full runs in docs/validation.md, 6-11 % lower peaks).

use std::path::Path;
use wheeltrack::outputs::Outputs;
use wheeltrack::params::RailBeam;
use wheeltrack::scenario::Scenario;
use wheeltrack::{Driver, Params, Simulation};

/// Simulated time of each run, s: the first impacts of the study cases'
/// flats at 90° (0.72 m of travel, 0.022 s at 120 km/h) are inside it.
const DURATION: f64 = 0.03;

/// The outputs at every `output_step` up to `duration`, t = 0 first.
fn run(params: Params, duration: f64, output_step: f64, what: &str) -> Vec<Outputs> {
    let mut sim = Simulation::new(params).unwrap_or_else(|e| panic!("{what}: {e}"));
    let mut outputs = vec![sim.outputs()];
    let n = (duration / output_step).round() as usize;
    for k in 1..=n {
        sim.step_to(k as f64 * output_step).unwrap_or_else(|e| panic!("{what} at {} s: {e}", k as f64 * output_step));
        outputs.push(sim.outputs());
    }
    outputs
}

fn peak_contact_force(outputs: &[Outputs], wheel: usize) -> f64 {
    outputs.last().unwrap().wheels[wheel].peak_contact_force
}

#[test]
fn every_shipped_scenario_runs_with_the_timoshenko_rail() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut files: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().path()).filter(|p| p.extension().is_some_and(|e| e == "toml")).collect();
    files.sort();
    assert!(files.len() >= 14, "{files:?}");
    let mut runs = 0;
    let mut load_difference = 0.0f64;
    let mut sinks: Vec<(f64, String)> = Vec::new();
    let mut peaks: Vec<(f64, String)> = Vec::new();
    for file in &files {
        let sc = Scenario::load(file).unwrap_or_else(|e| panic!("{}: {e}", file.display()));
        for r in sc.runs() {
            let what = format!("{} / {}", sc.name, r.display_label());
            assert_eq!(r.params.track.rail_beam, RailBeam::EulerBernoulli, "{what}: shipped with the paper's rail");
            let duration = r.duration.min(DURATION);
            let euler = run(r.params.clone(), duration, sc.output_step, &what);
            let mut timoshenko_params = r.params.clone();
            timoshenko_params.track.rail_beam = RailBeam::Timoshenko;
            let timoshenko = run(timoshenko_params, duration, sc.output_step, &format!("{what} (Timoshenko)"));
            assert_eq!(euler.len(), timoshenko.len(), "{what}");
            for o in &timoshenko {
                assert_eq!(o.non_finite(), None, "{what} (Timoshenko) at {} s", o.time);
            }
            let (e0, t0) = (&euler[0], &timoshenko[0]);
            assert_eq!(e0.wheel_count, t0.wheel_count, "{what}");
            for w in 0..e0.wheel_count {
                let (load_e, load_t) = (e0.wheels[w].contact_force, t0.wheels[w].contact_force);
                load_difference = load_difference.max(((load_t - load_e) / load_e).abs());
                assert!(load_e > 0.0 && ((load_t - load_e) / load_e).abs() <= 1e-9, "{what}, wheel {}: static load {load_t} N, Euler–Bernoulli {load_e} N", w + 1);
                let (z_e, z_t) = (e0.wheels[w].rail_displacement, t0.wheels[w].rail_displacement);
                let sink = z_t / z_e - 1.0;
                sinks.push((sink, format!("{what}, wheel {}", w + 1)));
                assert!(
                    z_e > 0.0 && (0.01..0.15).contains(&sink),
                    "{what}, wheel {}: static rail displacement {z_t:e} m, Euler–Bernoulli {z_e:e} m ({:+.2} %)",
                    w + 1,
                    100.0 * sink
                );
                let (peak_e, peak_t) = (peak_contact_force(&euler, w), peak_contact_force(&timoshenko, w));
                let ratio = peak_t / peak_e;
                peaks.push((ratio, format!("{what}, wheel {}", w + 1)));
                assert!(peak_e > 0.0 && (0.7..1.15).contains(&ratio), "{what}, wheel {}: peak contact force {peak_t} N, Euler–Bernoulli {peak_e} N", w + 1);
            }
            runs += 1;
        }
    }
    let extremes = |v: &mut Vec<(f64, String)>| {
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        (v[0].clone(), v[v.len() - 1].clone())
    };
    let ((sink_min, sink_min_at), (sink_max, sink_max_at)) = extremes(&mut sinks);
    let ((peak_min, peak_min_at), (peak_max, peak_max_at)) = extremes(&mut peaks);
    eprintln!(
        "{runs} runs of {} files, {DURATION} s each: static wheel loads within {load_difference:.1e} of Euler–Bernoulli's (bound 1e-9); static rail displacement under the wheels +{:.2} % ({sink_min_at}) to +{:.2} % ({sink_max_at}), bounds 1-15 %; \
         peak contact force Timoshenko / Euler–Bernoulli {peak_min:.4} ({peak_min_at}) to {peak_max:.4} ({peak_max_at}), bounds 0.7-1.15",
        files.len(),
        100.0 * sink_min,
        100.0 * sink_max,
    );
}

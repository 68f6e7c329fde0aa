//! Peaks users can trust (issue 9, items 1 and 2): the peak contact force is
//! the maximum of the integrated solution, located inside the steps, not of
//! the output samples; and a step too long for accuracy is split by the
//! accuracy control instead of running silently.
//!
//! The reference for every shipped scenario is classical RK4 at 2.5e-6 s
//! with the same peak search; halving that step changes its peaks by at
//! most 3.4e-5 relative (case 6's ω and u flats: 4.71547 → 4.71563).
//! `cargo test --release --test peak_accuracy -- --nocapture` prints the
//! figures.

mod common;

use wheeltrack::params::{IntegrationMethod, Params, TrackKind};

/// How much of a long run (moving track) is compared with the reference, s.
const LONG_RUN_PREFIX: f64 = 0.3;

/// How much of a train's run (more than four wheels) is compared, s.
const TRAIN_PREFIX: f64 = 0.1;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};
use wheeltrack::scenario::Scenario;
use wheeltrack::{Driver, Simulation};

/// Peak force ratio of each wheel after `duration` with communication
/// steps `output_step`, and the finished simulation.
fn run(params: &Params, duration: f64, output_step: f64) -> (Vec<f64>, Simulation) {
    let mut sim = Simulation::new(params.clone()).unwrap();
    let n = (duration / output_step).round() as usize;
    for k in 1..=n {
        sim.step_to(k as f64 * output_step).unwrap();
    }
    let o = sim.outputs();
    let peaks = (0..o.wheel_count).map(|c| o.wheels[c].peak_force_ratio).collect();
    (peaks, sim)
}

fn reference(params: &Params) -> Params {
    let mut p = params.clone();
    p.solver.method = IntegrationMethod::Rk4;
    p.solver.step = 2.5e-6;
    p
}

/// The peaks of [`run`] of [`reference`]`(params)`, computed once per
/// process for each run (issue 34: the default scenario's converged run,
/// 48 000 RK4 steps, was computed by four tests here, and each flat
/// scenario's by two; concurrent tests wait for the one computing it).
fn converged(params: &Params, duration: f64, output_step: f64) -> Vec<f64> {
    type Cache = Mutex<HashMap<String, Arc<OnceLock<Vec<f64>>>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let key = format!("{params:?} {duration:?} {output_step:?}");
    let cell = CACHE.get_or_init(Default::default).lock().unwrap().entry(key).or_default().clone();
    cell.get_or_init(|| run(&reference(params), duration, output_step).0).clone()
}

fn shipped_runs() -> Vec<(String, Params, f64, f64)> {
    let mut runs = Vec::new();
    for f in common::shipped_scenarios() {
        let sc = Scenario::load(&f).unwrap();
        for r in sc.runs() {
            let label = format!("{} / {}", sc.name, r.display_label());
            // A long run on the moving track: its first 0.3 s (three flat
            // impacts at 120 km/h), which the converged reference can afford.
            // A train (16 wheels, a window of 564 modes) its first 0.1 s,
            // in which both its flats strike once: 0.3 s of the converged
            // RK4 would cost the suite a minute.
            let duration = match r.params.track.kind {
                TrackKind::Moving if r.params.vehicle.wheel_count() > 4 => r.duration.min(TRAIN_PREFIX),
                TrackKind::Moving => r.duration.min(LONG_RUN_PREFIX),
                TrackKind::Finite => r.duration,
            };
            runs.push((label, r.params.clone(), duration, sc.output_step));
        }
    }
    runs
}

#[test]
fn every_shipped_scenario_peaks_within_0_2_percent_of_the_converged_peak() {
    let mut worst = (0.0f64, String::new());
    // The runs on both cores (issue 34).
    let results = common::in_parallel(shipped_runs(), 2, |(label, params, duration, output_step)| {
        let (peaks, sim) = run(&params, duration, output_step);
        (label, peaks, sim.step_statistics(), converged(&params, duration, output_step))
    });
    for (label, peaks, statistics, converged) in results {
        for (c, (p, r)) in peaks.iter().zip(&converged).enumerate() {
            let error = p / r - 1.0;
            eprintln!(
                "{label:<62} wheel {}: {p:.5} vs converged {r:.5} ({:+.3} %); {:?}",
                c + 1,
                100.0 * error,
                statistics
            );
            if error.abs() > worst.0 {
                worst = (error.abs(), format!("{label}, wheel {}", c + 1));
            }
            assert!(error.abs() < 2e-3, "{label}, wheel {}: peak {p} vs converged {r}", c + 1);
        }
    }
    eprintln!("largest difference {:.3} % ({})", 100.0 * worst.0, worst.1);
}

/// Before: the default scenario's peak was the largest output sample,
/// 6.1374 against 6.1697 converged (−0.52 %), and changed with the output step.
#[test]
fn the_peak_does_not_depend_on_the_output_step() {
    let sc = Scenario::default_scenario();
    let (every_step, _) = run(&sc.params, sc.duration, 1e-4);
    let (every_ten, _) = run(&sc.params, sc.duration, 1e-3);
    let converged = converged(&sc.params, sc.duration, 1e-4);
    eprintln!("default scenario peak: output every 1e-4 s {:.5}, every 1e-3 s {:.5}, converged {:.5}", every_step[0], every_ten[0], converged[0]);
    for c in 0..2 {
        assert!((every_step[c] - every_ten[c]).abs() <= 1e-12 * every_step[c], "wheel {}: {every_step:?} vs {every_ten:?}", c + 1);
    }
    assert!((every_step[0] / converged[0] - 1.0).abs() < 2e-3, "{every_step:?} vs {converged:?}");
}

/// Before: `solver.step = output_step = 5e-4` ran the default scenario
/// silently with flat peaks tens of percent off. Now the steps across the
/// impacts are split (the statistics say how often) and the peaks stay
/// within 0.5 % of the converged ones for every flat scenario.
#[test]
fn a_step_too_long_for_accuracy_is_split_where_it_must_be() {
    for (label, params, duration, _) in shipped_runs().into_iter().filter(|r| r.0.contains("flat") || r.0.starts_with("default")) {
        let mut long = params.clone();
        long.solver.step = 5e-4;
        let (peaks, sim) = run(&long, duration, 5e-4);
        let converged = converged(&params, duration, 1e-4);
        let statistics = sim.step_statistics();
        let error = peaks[0] / converged[0] - 1.0;
        eprintln!("{label:<62} h = 5e-4 s: {:.5} vs converged {:.5} ({:+.3} %); {statistics:?}", peaks[0], converged[0], 100.0 * error);
        assert!(statistics.rejected > 0, "{label}: nothing was split");
        assert_eq!(statistics.unresolved, 0, "{label}");
        assert!(error.abs() < 5e-3, "{label}: {} vs {}", peaks[0], converged[0]);
    }
}

/// With the loosest tolerance (1: a step is split only where its estimate
/// exceeds the static wheel load) the same long step is far off (+14 %):
/// what the default tolerance buys, and proof that the test above would
/// fail without it.
#[test]
fn with_the_loosest_tolerance_the_long_step_is_wrong() {
    let sc = Scenario::default_scenario();
    let mut long = sc.params.clone();
    long.solver.step = 5e-4;
    long.solver.tolerance = 1.0;
    let (uncontrolled, sim) = run(&long, sc.duration, 5e-4);
    let converged = converged(&sc.params, sc.duration, 1e-4);
    let error = uncontrolled[0] / converged[0] - 1.0;
    eprintln!("default scenario, h = 5e-4 s, tolerance 1: {:.4} vs converged {:.4} ({:+.1} %)", uncontrolled[0], converged[0], 100.0 * error);
    eprintln!("{:?}", sim.step_statistics());
    assert!(error.abs() > 0.02, "{uncontrolled:?} vs {converged:?}");
}

/// A tolerance the finest split cannot meet is reported, not hidden.
#[test]
fn an_unmeetable_tolerance_is_counted() {
    let sc = Scenario::default_scenario();
    let mut strict = sc.params.clone();
    strict.solver.tolerance = 1e-8;
    let (_, sim) = run(&strict, 0.1, 1e-4);
    let statistics = sim.step_statistics();
    eprintln!("tolerance 1e-8: {statistics:?}");
    assert!(statistics.unresolved > 0 && statistics.worst_unresolved > 1e-8, "{statistics:?}");
}

/// A run restored from a snapshot continues exactly as the original: the
/// snapshot carries the accuracy control's last samples. Before, they were
/// forgotten, and a peak straddling the restore point stayed a sample: the
/// default scenario restored at 0.0813 s (its impact peaks at 0.08124 s, the
/// samples around it at 0.0812 and 0.0813 s) peaked at 6.1640 instead of 6.1698.
#[test]
fn a_restored_run_continues_exactly() {
    let sc = Scenario::default_scenario();
    let (straight, original) = run(&sc.params, sc.duration, 1e-4);
    let mut first = Simulation::new(sc.params.clone()).unwrap();
    for k in 1..=813 {
        first.step_to(k as f64 * 1e-4).unwrap();
    }
    let snapshot = first.snapshot();
    assert_eq!(snapshot.history.samples.len(), 2, "{:?}", snapshot.history.samples.iter().map(|s| s.time).collect::<Vec<_>>());
    let mut restored = Simulation::new(sc.params.clone()).unwrap();
    restored.restore(&snapshot).unwrap();
    for k in 814..=1200 {
        restored.step_to(k as f64 * 1e-4).unwrap();
    }
    let o = restored.outputs();
    eprintln!("peak straight {:.5}, restored at 0.0813 s {:.5}", straight[0], o.wheels[0].peak_force_ratio);
    assert_eq!(o.wheels[0].peak_force_ratio, straight[0]);
    assert_eq!(restored.state(), original.state());
    // A history that does not fit is refused by name.
    let mut bad = snapshot.clone();
    bad.history.samples[1].time = snapshot.time + 1.0;
    let err = restored.restore(&bad).unwrap_err().to_string();
    assert!(err.contains("snapshot.history.samples[1].time"), "{err}");
}

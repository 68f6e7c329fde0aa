//! The fast paths against the straightforward ones: the patch evaluation
//! (Taylor expansion of the rail under the bedding, only candidate springs
//! evaluated) against mode shapes at every spring, and the rail pad coupling
//! folded onto the sleeper harmonics against the dense `Δ`: the same
//! physics, so the same outputs.

use wheeltrack::scenario::Scenario;
use wheeltrack::system::PatchEvaluation;
use wheeltrack::{output_variables, Driver, Params, Simulation};

mod common;

fn history(params: Params, evaluation: PatchEvaluation, duration: f64, sample: f64) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(params).unwrap();
    sim.set_patch_evaluation(evaluation);
    common::history(sim, duration, sample)
}

#[test]
fn default_scenario_outputs_and_peaks_match_the_direct_evaluation() {
    let sc = Scenario::default_scenario();
    let fast = history(sc.params.clone(), PatchEvaluation::Expanded, sc.duration, 1e-3);
    let direct = history(sc.params, PatchEvaluation::Direct, sc.duration, 1e-3);
    let names: Vec<_> = output_variables().map(|v| v.name).collect();
    let mut worst = (0.0f64, "");
    for (col, name) in names.iter().enumerate() {
        let scale = direct.iter().fold(0.0f64, |m, row| m.max(row[col].abs())).max(1e-30);
        for (f, d) in fast.iter().zip(&direct) {
            let e = (f[col] - d[col]).abs() / scale;
            if e > worst.0 {
                worst = (e, name);
            }
        }
    }
    eprintln!("largest difference {:.3e} of the column's peak, in {}", worst.0, worst.1);
    // Measured 2.8e-13 of the column's peak (railpad.observed_force); bound 1e-12.
    // (Issue 34: the bound was 1e-3, 4e9 times the measured figure.)
    assert!(worst.0 < 1e-12, "{} differs by {:.3e} of its peak", worst.1, worst.0);
    // The peak force ratios, as the study tables print them.
    let ratio = names.iter().position(|n| *n == "wheel[1].peak_contact_force").unwrap();
    let (pf, pd) = (fast.last().unwrap()[ratio], direct.last().unwrap()[ratio]);
    // Measured 5.2e-14 relative; bound 2e-13.
    assert!((pf - pd).abs() / pd < 2e-13, "peak {pf} vs {pd}");
    assert!(pd > 3.0 * 66e3, "the flats must actually hit: peak {pd} N");
}

#[test]
fn hertz_contact_is_evaluated_the_same_either_way() {
    let mut p = Params::default();
    p.contact.model = wheeltrack::params::ContactModel::Hertz;
    p.wheels[0].harmonics = vec![wheeltrack::params::Harmonic { amplitude: 0.5e-3, order: 8, phase: 0.3 }];
    let fast = history(p.clone(), PatchEvaluation::Expanded, 0.05, 1e-3);
    let direct = history(p, PatchEvaluation::Direct, 0.05, 1e-3);
    for (f, d) in fast.iter().zip(&direct) {
        for (a, b) in f.iter().zip(d) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-6), "{a} vs {b}");
        }
    }
}

/// The rail pad coupling folded onto the sleeper harmonics (`Δ_jk = σ_k
/// S_{j r_k}`, the supports in those harmonics) against the dense `Δ` at
/// the sleepers: the
/// right-hand side at a busy state agrees to 1e-12 of each block's scale,
/// for several track sizes, including mode counts that are not a multiple
/// of m + 1 and a multiple of 2(m + 1).
#[test]
fn folded_pad_coupling_matches_the_dense_delta() {
    use wheeltrack::solver::OdeSystem;
    use wheeltrack::system::System;
    use wheeltrack::track::modal::PadCoupling;
    for (sleepers, modes) in [(14, 45), (14, 60), (14, 7), (29, 90), (5, 37), (119, 360), (1, 3)] {
        let mut p = Params::default();
        p.track.sleepers = sleepers;
        p.track.modes = Some(modes);
        let mut system = System::new(&p);
        let lay = system.layout();
        // A deterministic, irregular state: every mode, sleeper and ballast
        // block displaced and moving.
        let y: Vec<f64> = (0..lay.len())
            .map(|i| 1e-4 * ((i as f64 * 0.7311).sin() + 0.3 * (i as f64 * 2.131).cos()))
            .collect();
        let mut ws = system.workspace();
        let mut folded = vec![0.0; lay.len()];
        let mut dense = vec![0.0; lay.len()];
        system.track.pad_coupling = PadCoupling::Folded;
        system.rhs(&y, &mut folded, &mut ws);
        system.track.pad_coupling = PadCoupling::Dense;
        system.rhs(&y, &mut dense, &mut ws);
        let np = lay.positions();
        let blocks = [("modes", np, np + lay.modes), ("sleepers", np + lay.sleeper_start(), np + lay.ballast_start()), ("ballast", np + lay.ballast_start(), np + lay.vehicle_start())];
        for (name, lo, hi) in blocks {
            let scale = dense[lo..hi].iter().fold(0.0f64, |m, a| m.max(a.abs()));
            assert!(scale > 0.0);
            let worst = folded[lo..hi].iter().zip(&dense[lo..hi]).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
            assert!(worst <= 1e-12 * scale, "m = {sleepers}, n = {modes}, {name}: {worst:e} of {scale:e}");
        }
    }
}

/// The default scenario with the folded pad coupling against the dense one:
/// outputs within 1e-9 of each column's peak.
#[test]
fn default_scenario_outputs_match_with_the_dense_pad_coupling() {
    use wheeltrack::track::modal::PadCoupling;
    let sc = Scenario::default_scenario();
    let run = |coupling: PadCoupling| {
        let mut sim = Simulation::new(sc.params.clone()).unwrap();
        sim.set_pad_coupling(coupling);
        let n = (sc.duration / 1e-3).round() as usize;
        (1..=n)
            .map(|k| {
                sim.step_to(k as f64 * 1e-3).unwrap();
                let o = sim.outputs();
                output_variables().map(|v| (v.read)(&o)).collect::<Vec<f64>>()
            })
            .collect::<Vec<_>>()
    };
    let (folded, dense) = (run(PadCoupling::Folded), run(PadCoupling::Dense));
    for col in 0..folded[0].len() {
        let scale = dense.iter().fold(0.0f64, |m, r| m.max(r[col].abs())).max(1e-30);
        for (a, b) in folded.iter().zip(&dense) {
            assert!((a[col] - b[col]).abs() <= 1e-9 * scale, "column {col}: {} vs {}", a[col], b[col]);
        }
    }
}

/// The tread deficits over the patch by angle addition (one `sin_cos` per
/// flat and harmonic, tabulated offsets) against the tread evaluated point
/// by point, for every flat shape, overlapping flats and a harmonic, at
/// wheel angles sweeping every flat across the patch: equal to 1e-15 m.
#[test]
fn patch_tread_deficits_match_the_pointwise_tread() {
    use wheeltrack::contact::ContactPatch;
    use wheeltrack::params::{Flat, FlatShape, FlatType, Harmonic, WheelDefects};
    use wheeltrack::wheel::{PatchTread, WheelTread};
    let p = Params::default();
    let radius = p.vehicle.wheel_radius;
    let patch = ContactPatch::new(&p.contact, radius);
    let flat = |shape, depth: f64, length, position| Flat { kind: FlatType::CompletelyRounded, depth, length, position, shape };
    let defects = WheelDefects {
        harmonics: vec![Harmonic { amplitude: 0.1e-3, order: 4, phase: 0.2 }],
        flats: vec![
            flat(FlatShape::Paper, 3e-3, Some(0.105), 1.0),
            flat(FlatShape::RaisedCosine, 1e-3, Some(0.095), 1.1),
            flat(FlatShape::Chord, 2e-3, None, 3.0),
            flat(FlatShape::Paper, 0.5e-3, Some(0.067), -3.1), // across the ±π seam
        ],
        profile: None,
    };
    let tread = WheelTread::new(&defects, radius);
    let patch_tread = PatchTread::new(&tread, &patch.offsets, radius);
    let mut out = vec![0.0; patch.len()];
    let mut worst = 0.0f64;
    let mut nonzero = 0;
    for step in 0..20_000 {
        let theta = -7.0 + step as f64 * 7e-4;
        patch_tread.deficits(theta, &mut out);
        for (o, xi) in out.iter().zip(&patch.offsets) {
            let exact = tread.deficit(theta + xi / radius);
            worst = worst.max((o - exact).abs());
            nonzero += usize::from(exact.abs() > 0.2e-3);
        }
    }
    assert!(nonzero > 100_000, "the flats pass under the patch: {nonzero}");
    assert!(worst < 1e-15, "largest difference {worst:e} m");
}

/// Issue 12: the fast bedding evaluation (Taylor expansion, candidate
/// springs only, AVX2 kernels where the CPU has them) against the direct
/// reference (mode shapes at every spring) on every run of every shipped
/// scenario (a long moving-track run: its first 0.3 s): each wheel's peak
/// force ratio within 1e-3 relative, and the whole contact force history
/// (every output step) within 2e-3 of its peak.
/// `cargo test --release --test fast_path_equivalence -- --nocapture` prints the figures.
#[test]
fn every_shipped_scenario_matches_the_direct_bedding_evaluation() {
    use wheeltrack::params::TrackKind;
    const LONG_RUN_PREFIX: f64 = 0.3;
    let run = |params: &Params, evaluation: PatchEvaluation, duration: f64, step: f64| {
        let mut sim = Simulation::new(params.clone()).unwrap();
        sim.set_patch_evaluation(evaluation);
        let n = (duration / step).round() as usize;
        let mut forces = Vec::with_capacity(n);
        for k in 1..=n {
            sim.step_to(k as f64 * step).unwrap();
            let o = sim.outputs();
            forces.push((0..o.wheel_count).map(|c| o.wheels[c].contact_force).collect::<Vec<f64>>());
        }
        let o = sim.outputs();
        ((0..o.wheel_count).map(|c| o.wheels[c].peak_force_ratio).collect::<Vec<f64>>(), forces)
    };
    let mut runs = Vec::new();
    for file in common::shipped_scenarios() {
        let sc = Scenario::load(&file).unwrap();
        for r in sc.runs() {
            let duration = match r.params.track.kind {
                TrackKind::Moving => r.duration.min(LONG_RUN_PREFIX),
                TrackKind::Finite => r.duration,
            };
            runs.push((sc.name.clone(), r.display_label().to_string(), r.params.clone(), duration, sc.output_step));
        }
    }
    // The runs on both cores (issue 34: this test was the file's 15 s, one
    // core's), each fast run beside its direct one.
    let results = common::in_parallel(runs, 2, |(name, label, params, duration, output_step)| {
        let fast = run(&params, PatchEvaluation::Expanded, duration, output_step);
        let direct = run(&params, PatchEvaluation::Direct, duration, output_step);
        (name, label, fast, direct)
    });
    let (mut worst_peak, mut worst_history) = (0.0f64, 0.0f64);
    let mut count = 0;
    for (name, label, (fast_peaks, fast), (direct_peaks, direct)) in results {
        for c in 0..direct_peaks.len() {
            let peak_error = (fast_peaks[c] / direct_peaks[c] - 1.0).abs();
            let scale = direct.iter().fold(0.0f64, |m, row| m.max(row[c].abs()));
            let history_error = fast.iter().zip(&direct).fold(0.0f64, |m, (a, b)| m.max((a[c] - b[c]).abs())) / scale;
            eprintln!(
                "{:<20} {:<28} wheel {}: peak ratio {:.6} vs direct {:.6} ({:.2e} relative); force history within {:.2e} of its peak",
                name,
                label,
                c + 1,
                fast_peaks[c],
                direct_peaks[c],
                peak_error,
                history_error
            );
            // Measured over the 33 runs: peaks within 5.2e-14 relative, force
            // histories within 5.2e-13 of their peaks; bounds 2e-13 and 2e-12
            // (issue 34: they were 1e-3 and 2e-3).
            assert!(peak_error < 2e-13, "{name} / {label}, wheel {}: peak {} vs {}", c + 1, fast_peaks[c], direct_peaks[c]);
            assert!(history_error < 2e-12, "{name} / {label}, wheel {}: history {history_error:e}", c + 1);
            worst_peak = worst_peak.max(peak_error);
            worst_history = worst_history.max(history_error);
        }
        count += 1;
    }
    assert!(count >= 10, "every shipped scenario's runs: {count}");
    eprintln!("{count} runs: largest peak ratio difference {worst_peak:.2e} relative, largest force history difference {worst_history:.2e} of the peak");
}

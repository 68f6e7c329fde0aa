//! The fast patch evaluation (Taylor expansion of the rail under the bedding,
//! only candidate springs evaluated) against the straightforward one (mode
//! shapes at every spring): the same physics, so the same outputs.

use wheeltrack::scenario::Scenario;
use wheeltrack::system::PatchEvaluation;
use wheeltrack::{output_variables, Driver, Params, Simulation};

fn history(params: Params, evaluation: PatchEvaluation, duration: f64, sample: f64) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(params).unwrap();
    sim.set_patch_evaluation(evaluation);
    let n = (duration / sample).round() as usize;
    (1..=n)
        .map(|k| {
            sim.step_to(k as f64 * sample).unwrap();
            let o = sim.outputs();
            output_variables().map(|v| (v.read)(&o)).collect()
        })
        .collect()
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
    assert!(worst.0 < 1e-3, "{} differs by {:.3e} of its peak", worst.1, worst.0);
    // The peak force ratios, as the study tables print them.
    let ratio = names.iter().position(|n| *n == "wheel[1].peak_contact_force").unwrap();
    let (pf, pd) = (fast.last().unwrap()[ratio], direct.last().unwrap()[ratio]);
    assert!((pf - pd).abs() / pd < 1e-3, "peak {pf} vs {pd}");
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

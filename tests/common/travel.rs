//! Runs over a distance and their comparison, for the moving track's tests.

use wheeltrack::outputs::Outputs;
use wheeltrack::{Driver, Params, Simulation};

/// Outputs at every `solver.step` while the vehicle travels `travel` metres.
pub fn outputs_over(p: Params, travel: f64) -> Vec<Outputs> {
    let h = p.solver.step;
    let n = (travel / p.speed.0 / h).round() as usize;
    let mut sim = Simulation::new(p).unwrap();
    (1..=n)
        .map(|k| {
            sim.step_to(k as f64 * h).unwrap();
            sim.outputs()
        })
        .collect()
}

/// Largest difference of a signal between two runs, over its peak in the first.
pub fn relative_difference(a: &[Outputs], b: &[Outputs], read: impl Fn(&Outputs) -> f64) -> f64 {
    let peak = a.iter().map(|o| read(o).abs()).fold(0.0, f64::max);
    let worst = a.iter().zip(b).map(|(x, y)| (read(x) - read(y)).abs()).fold(0.0, f64::max);
    worst / peak
}

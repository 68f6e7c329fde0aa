//! Helpers shared by the integration tests.

use wheeltrack::{output_variables, Driver, Simulation};

/// Every output column (in `output_variables()` order) at every `sample`
/// seconds up to `duration`.
pub fn history(mut sim: Simulation, duration: f64, sample: f64) -> Vec<Vec<f64>> {
    let n = (duration / sample).round() as usize;
    (1..=n)
        .map(|k| {
            sim.step_to(k as f64 * sample).unwrap();
            let o = sim.outputs();
            output_variables().map(|v| (v.read)(&o)).collect()
        })
        .collect()
}

//! The `wheeltrack` command-line tool.
use wheeltrack::{Driver, Params, Simulation};

fn main() {
    let mut p = Params::moving_force();
    p.speed = wheeltrack::params::Speed(30.0 / 3.6);
    let mut sim = Simulation::new(p).expect("valid");
    let t_end = 8.9 / (30.0 / 3.6);
    let mut peak: f64 = 0.0;
    let mut t = 0.0;
    while t < t_end {
        t += 1e-3;
        sim.step_to(t).expect("runs");
        peak = peak.max(sim.outputs().wheels[0].rail_displacement);
    }
    println!("peak rail displacement under the moving force: {:.4} mm", peak * 1e3);
}

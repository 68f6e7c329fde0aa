use wheeltrack::{Driver, Simulation, scenario::Scenario};
fn main() {
    let mut sc = Scenario::default_scenario();
    if let Some(m) = std::env::args().nth(1).and_then(|a| a.parse::<usize>().ok()) {
        sc.params.track.sleepers = m;
        sc.params.track.modes = 3 * (m + 1);
    }
    let t0 = std::time::Instant::now();
    let mut sim = Simulation::new(sc.params.clone()).unwrap();
    println!("init {:?} out {:?}", t0.elapsed(), sim.outputs().wheels[0]);
    let mut t = 0.0; let mut peak: f64 = 0.0; let mut losses = 0; let mut was = true;
    let n = (sc.duration / sc.output_step).round() as usize;
    for k in 1..=n {
        t = k as f64 * sc.output_step;
        if let Err(e) = sim.step_to(t) { println!("error {e}"); break; }
        let o = sim.outputs();
        peak = peak.max(o.wheels[0].force_ratio);
        if was && !o.wheels[0].in_contact { losses += 1; }
        was = o.wheels[0].in_contact;
    }
    println!("t {t} peak ratio {peak} losses {losses} wall {:?} rhs {}", t0.elapsed(), sim.rhs_evaluations());
}

//! Runs the default scenario and prints its peak force ratio, losses of
//! contact, wall time and right-hand-side evaluations.
//!
//! `cargo run --release --example probe -- [sleepers] [method] [step] [case]`
//! with `method` `rk4` or `exponential_rk4` and `case` `default`, `hertz`
//! (round wheels, Hertz contact), `flat1mm` (the V6 1 mm CRF) or `moving`
//! (the moving force at 30 km/h).
use wheeltrack::params::{ContactModel, Flat, FlatShape, FlatType, IntegrationMethod, Params, Speed};
use wheeltrack::{scenario::Scenario, Driver, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let mut sc = Scenario::default_scenario();
    match args.get(4).map(String::as_str) {
        Some("hertz") => {
            sc.params.contact.model = ContactModel::Hertz;
            sc.params.wheels = Default::default();
        }
        Some("flat1mm") => {
            sc.params = Params::default();
            sc.params.wheels[0].flats = vec![Flat {
                kind: FlatType::CompletelyRounded,
                depth: 1e-3,
                length: Some(0.095),
                position: 0.6,
                shape: FlatShape::Paper,
            }];
            sc.duration = (0.6 * 0.46 + 0.3) / sc.params.speed.0;
        }
        Some("moving") => {
            sc.params = Params { speed: Speed(30.0 / 3.6), ..Params::moving_force() };
            sc.duration = 0.5;
        }
        _ => {}
    }
    if let Some(m) = args.get(1).and_then(|a| a.parse::<usize>().ok()) {
        sc.params.track.sleepers = m;
        sc.params.track.modes = None; // three per span
    }
    match args.get(2).map(String::as_str) {
        Some("rk4") => sc.params.solver.method = IntegrationMethod::Rk4,
        Some("exponential_rk4") => sc.params.solver.method = IntegrationMethod::ExponentialRk4,
        _ => {}
    }
    if let Some(h) = args.get(3).and_then(|a| a.parse::<f64>().ok()) {
        sc.params.solver.step = h;
    }
    if let Some(dt) = args.get(5).and_then(|a| a.parse::<f64>().ok()) {
        sc.output_step = dt;
    }
    eprintln!("largest stable step {:.3e} s", sc.params.largest_stable_step());
    let t0 = std::time::Instant::now();
    let mut sim = match Simulation::new(sc.params.clone()) {
        Ok(s) => s,
        Err(e) => {
            println!("error {e}");
            return;
        }
    };
    let init = t0.elapsed();
    let t1 = std::time::Instant::now();
    let mut t = 0.0;
    let mut peak: f64 = 0.0;
    let mut losses = 0;
    let mut was = true;
    let n = (sc.duration / sc.output_step).round() as usize;
    for k in 1..=n {
        t = k as f64 * sc.output_step;
        if let Err(e) = sim.step_to(t) {
            println!("error {e}");
            break;
        }
        let o = sim.outputs();
        peak = peak.max(o.wheels[0].force_ratio);
        if was && !o.wheels[0].in_contact {
            losses += 1;
        }
        was = o.wheels[0].in_contact;
    }
    let o = sim.outputs();
    println!(
        "h {:.3e} t {t:.4} peak ratio {peak:.6} peak force {:.2} losses {losses} rail {:.6e} init {init:.2?} run {:.2?} rhs {}",
        sc.params.solver.step,
        o.wheels[0].peak_contact_force,
        o.rail_observed_displacement,
        t1.elapsed(),
        sim.rhs_evaluations()
    );
}

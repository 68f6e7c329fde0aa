use wheeltrack::params::IntegrationMethod;
use wheeltrack::{scenario::Scenario, Driver, Simulation};
fn run(p: &wheeltrack::params::Params, dur: f64, out: f64) -> Vec<f64> {
    let out = if p.solver.step > 2e-4 { p.solver.step } else { out };
    let mut sim = Simulation::new(p.clone()).unwrap();
    let n = (dur / out).round() as usize;
    let t0 = std::time::Instant::now();
    for k in 1..=n { sim.step_to(k as f64 * out).unwrap(); }
    if std::env::var("STATS").is_ok() { eprintln!("  {:?} {:?} rhs {}", t0.elapsed(), sim.step_statistics(), sim.rhs_evaluations()); }
    let o = sim.outputs();
    (0..o.wheel_count).map(|c| o.wheels[c].peak_contact_force / sim.system().static_wheel_load()).collect()
}
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let href: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(2.5e-6);
    let h: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(1e-4);
    for f in std::fs::read_dir("scenarios").unwrap() {
        let path = f.unwrap().path(); if path.extension().is_none_or(|e| e != "toml") { continue; }
        let sc = Scenario::load(&path).unwrap();
        for r in sc.runs() {
            let mut p = r.params.clone(); if let Ok(t) = std::env::var("TOL") { p.solver.tolerance = t.parse().unwrap(); }
            let d = run(&p, r.duration, sc.output_step);
            p.solver.step = h;
            let dh = run(&p, r.duration, sc.output_step);
            p.solver.method = IntegrationMethod::Rk4; p.solver.step = href;
            let rf = run(&p, r.duration, sc.output_step);
            println!("{:30} {:30} default {:.5} h {:.5} ref {:.5} err {:+.3}% {:+.3}%", path.file_name().unwrap().to_string_lossy(), r.display_label(), d[0], dh[0], rf[0], 100.0*(d[0]/rf[0]-1.0), 100.0*(dh[0]/rf[0]-1.0));
        }
    }
}

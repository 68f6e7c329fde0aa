//! Ad-hoc parameter studies: `study nc db h depth_mm length_mm speed_kmh [model]`.
use wheeltrack::{params::*, Driver, Simulation};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let f = |i: usize, d: f64| a.get(i).and_then(|s| s.parse().ok()).unwrap_or(d);
    let (nc, db, h, depth, len, v) = (f(1, 81.0) as usize, f(2, 0.04), f(3, 1e-5), f(4, 1.0) * 1e-3, f(5, 95.0) * 1e-3, f(6, 120.0));
    let mut p = Params::default();
    p.contact.springs = nc;
    p.contact.bedding_half_length = db;
    if a.get(7).map(|s| s == "hertz").unwrap_or(false) { p.contact.model = ContactModel::Hertz; }
    p.solver.step = h;
    p.speed = Speed(v / 3.6);
    if depth > 0.0 {
        p.wheels[0].flats = vec![Flat { kind: FlatType::CompletelyRounded, depth, length: Some(len), position: 0.6, shape: FlatShape::Paper }];
    }
    let t_end = (0.6 * 0.46 + 0.8) / p.speed.0;
    let mut sim = Simulation::new(p).unwrap();
    let (mut peak, mut t, mut losses, mut was) = (0.0f64, 0.0, 0, true);
    let dt = 1e-5f64.max(h);
    let t0 = std::time::Instant::now();
    while t < t_end {
        t += dt;
        sim.step_to(t).unwrap();
        let o = sim.outputs().wheels[0];
        peak = peak.max(o.force_ratio);
        if was && !o.in_contact { losses += 1; }
        was = o.in_contact;
    }
    println!("nc {nc} db {db} h {h} d {depth} l {len} v {v}: peak {peak:.5} peakF {:.1} kN losses {losses} wall {:?}", sim.outputs().wheels[0].peak_contact_force/1e3, t0.elapsed());
}

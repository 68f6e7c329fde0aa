use std::time::Instant;
use wheeltrack::params::Params;
#[test]
fn profile() {
    let mut p = Params::default();
    p.track.sleepers = 2000; p.track.modes = 5000;
    if std::env::var("MF").is_ok() { p.vehicle = Params::moving_force().vehicle; p.vehicle.initial_position = Some(600.1); }
    let t = Instant::now();
    let r = wheeltrack::Simulation::new(p.clone()).unwrap();
    eprintln!("new in {:.3} s", t.elapsed().as_secs_f64());
    std::hint::black_box(r);
}

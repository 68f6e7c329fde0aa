//! Runs a scenario file's base case for `duration` seconds of simulated
//! time with no output written, for profilers:
//! `valgrind --tool=callgrind target/release/examples/profile_scenario scenarios/full_car.toml 0.3`
//! (subtract a shorter run to leave out the start-up). Prints to standard
//! error the wall-clock and CPU time after the start-up.
use std::path::Path;
use wheeltrack::{scenario::Scenario, Driver, Simulation};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let path = args.get(1).map(String::as_str).unwrap_or("scenarios/default.toml");
    let sc = Scenario::load(Path::new(path)).expect("the scenario loads");
    let duration: f64 = args.get(2).and_then(|a| a.parse().ok()).unwrap_or(sc.duration);
    let mut sim = Simulation::new(sc.params.clone()).expect("the scenario builds");
    let clock = std::time::Instant::now();
    let cpu_start = cpu_seconds();
    let steps = (duration / sc.output_step).round() as u64;
    let mut peak = 0.0f64;
    for k in 1..=steps {
        sim.step_to(k as f64 * sc.output_step).expect("the scenario runs");
        peak = peak.max(std::hint::black_box(sim.outputs()).wheels[0].peak_force_ratio);
    }
    let wall = clock.elapsed().as_secs_f64();
    let cpu = cpu_seconds() - cpu_start;
    println!("{peak}");
    eprintln!("{duration} s simulated in {wall:.4} s wall, {cpu:.4} s CPU after the start-up: real-time factor {:.2} (wall), {:.2} (CPU)", duration / wall, duration / cpu);
}

/// CPU time of this process so far, s (not the time the host gave to others).
#[allow(unsafe_code)]
fn cpu_seconds() -> f64 {
    let mut t = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `t` is a valid timespec for the call to write.
    unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut t) };
    t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9
}

//! Instances share nothing: two interleaved instances in one thread and
//! eight instances on eight threads give exactly the results each gives alone.

mod fmi_support;

use fmi_support::Fmu;
use wheeltrack::fmi2::types::fmi2Status::fmi2OK;

const H: f64 = 1e-4;
const STEPS: usize = 120;

/// A run at `speed` (m/s), alone.
fn run_at(name: &str, speed: f64) -> Vec<Vec<f64>> {
    let fmu = Fmu::new(name);
    assert_eq!(fmu.set("speed", speed), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    (0..STEPS)
        .map(|k| {
            assert_eq!(fmu.do_step(k as f64 * H, H), fmi2OK);
            fmu.outputs()
        })
        .collect()
}

#[test]
fn two_interleaved_instances_in_one_process_are_independent() {
    let alone_a = run_at("a", 30.0);
    let alone_b = run_at("b", 12.0);
    assert_ne!(alone_a, alone_b);
    let a = Fmu::new("a");
    let b = Fmu::new("b");
    for (fmu, speed) in [(&a, 30.0), (&b, 12.0)] {
        assert_eq!(fmu.set("speed", speed), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
    }
    // Initialize b while a is still in initialization mode.
    assert_eq!(b.exit_init(), fmi2OK);
    assert_eq!(a.exit_init(), fmi2OK);
    let mut got_a = Vec::new();
    let mut got_b = Vec::new();
    for k in 0..STEPS {
        assert_eq!(b.do_step(k as f64 * H, H), fmi2OK);
        assert_eq!(a.do_step(k as f64 * H, H), fmi2OK);
        got_b.push(b.outputs());
        got_a.push(a.outputs());
    }
    assert_eq!(got_a, alone_a);
    assert_eq!(got_b, alone_b);
    // Messages go to each instance's own logger with its own name.
    assert_eq!(a.do_step(0.5, H), wheeltrack::fmi2::types::fmi2Status::fmi2Error);
    assert!(a.log.messages().iter().all(|m| m.instance == "a"));
    assert!(b.log.messages().is_empty());
}

#[test]
fn eight_instances_on_eight_threads_match_their_single_thread_runs() {
    let speeds: Vec<f64> = (0..8).map(|i| 15.0 + 2.5 * i as f64).collect();
    let sequential: Vec<_> = speeds.iter().map(|&v| run_at("seq", v)).collect();
    let threads: Vec<_> = speeds
        .iter()
        .enumerate()
        .map(|(i, &v)| std::thread::spawn(move || run_at(&format!("thread-{i}"), v)))
        .collect();
    let parallel: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    for (i, (p, s)) in parallel.iter().zip(&sequential).enumerate() {
        assert_eq!(p, s, "thread {i}");
    }
    // And eight identical instances give identical results.
    let same: Vec<_> = (0..8).map(|i| std::thread::spawn(move || run_at(&format!("same-{i}"), 33.0))).collect();
    let same: Vec<_> = same.into_iter().map(|t| t.join().unwrap()).collect();
    assert!(same.windows(2).all(|w| w[0] == w[1]));
}

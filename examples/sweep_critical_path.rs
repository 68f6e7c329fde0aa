//! The critical path of `wheeltrack sweep FILE --jobs N` in CPU time, for a
//! machine shared with other work, where wall times measure the others'
//! load more than the sweep: each thread's own run time (Linux
//! `/proc/thread-self/schedstat`, ns on the CPU, not counting the time it
//! waited for one) of the load and check of the sweep (the busiest thread),
//! of the points (the busiest worker, read as it finishes each point) and of
//! the main thread's writing of the table and the figure. Their sum is what
//! the wall time would be with the sweep alone on the machine (short of
//! process start, exit and the table's fsync). Prints the fastest of R
//! repetitions and the run time of all workers together.
//!
//! ```sh
//! cargo build --release --example sweep_critical_path
//! target/release/examples/sweep_critical_path sweeps/speed_depth.toml 1 7
//! target/release/examples/sweep_critical_path sweeps/speed_depth.toml 2 7
//! ```

use std::cell::Cell;
use std::path::Path;
use std::sync::Mutex;

/// This thread's time on the CPU so far, s.
fn runtime() -> f64 {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").expect("Linux /proc/thread-self/schedstat");
    let ns: f64 = text.split_whitespace().next().and_then(|f| f.parse().ok()).expect("schedstat: run time in ns");
    ns * 1e-9
}

thread_local! {
    /// This worker's slot in the list of last readings.
    static SLOT: Cell<Option<usize>> = const { Cell::new(None) };
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        eprintln!("usage: sweep_critical_path FILE JOBS [REPEATS]");
        std::process::exit(2);
    }
    let file = Path::new(&args[1]);
    let jobs: usize = args[2].parse().expect("JOBS: a number of threads");
    let repeats: usize = args.get(3).map_or(5, |r| r.parse().expect("REPEATS: a number"));
    let out = std::env::temp_dir().join(format!("sweep-critical-path-{}", std::process::id()));
    let mut best: Option<(f64, f64, f64, f64, f64)> = None;
    for _ in 0..repeats {
        // The load on a pool of `jobs` threads, as Sweep::load_with_jobs runs it.
        let pool = rayon::ThreadPoolBuilder::new().num_threads(jobs).build().expect("threads");
        let before = pool.broadcast(|_| runtime());
        let sweep = pool.install(|| wheeltrack::sweep::Sweep::load(file)).expect("a valid sweep");
        let after = pool.broadcast(|_| runtime());
        let load = before.iter().zip(&after).map(|(b, a)| a - b).fold(0.0, f64::max);
        drop(pool);
        let last = Mutex::new(Vec::<f64>::new());
        let progress = |_done: usize| {
            let now = runtime();
            SLOT.with(|slot| {
                let mut last = last.lock().expect("not poisoned");
                let k = slot.get().unwrap_or_else(|| {
                    last.push(0.0);
                    slot.set(Some(last.len() - 1));
                    last.len() - 1
                });
                last[k] = now;
            });
        };
        let main_before = runtime();
        let options = wheeltrack::sweep::run::Options { jobs, keep_histories: false };
        wheeltrack::sweep::run::run(&sweep, &out, &options, &progress, &|| Ok(())).expect("the sweep runs");
        let main = runtime() - main_before;
        let workers = last.into_inner().expect("not poisoned");
        let busiest = workers.iter().copied().fold(0.0, f64::max);
        let all: f64 = workers.iter().sum();
        let critical = load + main + busiest;
        if best.is_none_or(|b| critical < b.0) {
            best = Some((critical, load, main, busiest, all));
        }
    }
    let _ = std::fs::remove_dir_all(&out);
    let (critical, load, main, busiest, all) = best.expect("at least one repetition");
    println!(
        "--jobs {jobs}: critical path {critical:.4} s = load {load:.4} + busiest worker {busiest:.4} (all workers {all:.4}) + main thread {main:.4}; fastest of {repeats}"
    );
}

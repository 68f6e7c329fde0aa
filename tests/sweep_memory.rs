//! `wheeltrack sweep` keeps its memory flat in the number of points: no
//! history is held, rows go to the table chunk by chunk. Two random sweeps of
//! short runs (1 ms of the half car with a CRF, 11 output rows each) differ
//! only in their number of points, 1 000 and 10 000; the table of the large
//! one has 10 000 rows, and its peak resident set size (`ru_maxrss` of the
//! child from `wait4`) is within 10 % + 3 MiB of the small one's. What does
//! grow is a few numbers per point: the drawn axis values, one peak per point
//! for the figure and the figure's CDF line (measured, on 2 cores: 6.8 and
//! 8.1 MiB). Under `--nocapture` it prints both.
//!
//! In a debug build the sweeps are 10 times smaller.

#[path = "common/child.rs"]
mod child;

use std::path::{Path, PathBuf};
const RELATIVE_SLACK: f64 = 0.10;
const ABSOLUTE_SLACK_KIB: i64 = 3072;
const POINTS: [usize; 2] = if cfg!(debug_assertions) { [100, 1000] } else { [1000, 10_000] };

fn sweep(name: &str, samples: usize) -> String {
    format!(
        r#"name = "{name}"
samples = {samples}
seed = 3
[base]
duration = 0.001
output_step = 1e-4
[[base.wheel1.flats]]
type = "completely_rounded"
depth = 1e-3
position_deg = 180
[[axes]]
name = "wheel1.flats[1].depth"
distribution = {{ law = "uniform", low = 1e-4, high = 2e-3 }}
[[axes]]
name = "speed_kmh"
distribution = {{ law = "uniform", low = 40, high = 160 }}
"#
    )
}

/// Runs `wheeltrack sweep FILE --out OUT`; (success, peak RSS in KiB, wall s).
fn run_measured(dir: &Path, file: &Path, out: &Path) -> (bool, i64, f64) {
    let run = child::run_measured(dir, &["sweep".as_ref(), file.as_os_str(), "--out".as_ref(), out.as_os_str()]);
    (run.success, run.max_rss_kib, run.wall.as_secs_f64())
}

#[test]
fn peak_memory_does_not_grow_with_the_number_of_points() {
    let dir: PathBuf = Path::new(env!("CARGO_TARGET_TMPDIR")).join("sweep-memory");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut peaks = Vec::new();
    for (name, points) in ["few", "many"].into_iter().zip(POINTS) {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, sweep(name, points)).unwrap();
        let out = dir.join(name);
        let (success, rss, wall) = run_measured(&dir, &file, &out);
        let stderr = std::fs::read_to_string(dir.join("stderr.txt")).unwrap();
        assert!(success, "{name}: {stderr}");
        let table = std::fs::read_to_string(out.join(format!("{name}.csv"))).unwrap();
        assert_eq!(table.lines().count(), points + 1, "{name}: the header and one row per point");
        assert!(table.lines().skip(1).all(|l| l.split(',').nth(3) == Some("ok")), "{name}: every point ran");
        println!("{name}: {points} points: peak resident memory {rss} KiB ({:.2} MiB), {wall:.2} s", rss as f64 / 1024.0);
        peaks.push(rss);
    }
    let (few, many) = (peaks[0], peaks[1]);
    let allowed = (few as f64 * (1.0 + RELATIVE_SLACK)) as i64 + ABSOLUTE_SLACK_KIB;
    assert!(many <= allowed, "{} points took {many} KiB, more than {allowed} KiB ({} points: {few} KiB)", POINTS[1], POINTS[0]);
    let _ = std::fs::remove_dir_all(&dir);
}

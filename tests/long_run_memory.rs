//! `wheeltrack simulate` streams: its peak memory does not grow with the
//! run's length. Two runs of the half car standing on the track
//! (`speed_kmh = 0`, so the run is not bounded by the rail's length), every
//! output kept at `output_step = 1e-4`, differ only in their duration: 2 s
//! (20 001 CSV rows) and 30 s (300 001 rows, as 1 km at 120 km/h). Both are
//! longer than the figure draws point by point (2000 samples), so both
//! decimate. The peak resident set size of each child (`ru_maxrss` from
//! `wait4`, per child rather than the maximum over all children) of the long
//! run must be within 10 % + 2 MiB of the short one's (measured: about
//! 5.6 MiB each; before the figure's lines were decimated online the two
//! were 6.0 and 14.5 MiB, and with every sample kept by the decimator 9.2 and
//! 68 MiB, which this test fails). Under `--nocapture` it prints both.
//!
//! In a debug build the runs are 10 times shorter (2001 and 30 001 rows; the
//! short one's figure then keeps every sample).

#[path = "common/child.rs"]
mod child;

use std::path::{Path, PathBuf};

/// Allowed growth of the long run's peak memory over the short one's:
/// relative, and an absolute slack in KiB.
const RELATIVE_SLACK: f64 = 0.10;
const ABSOLUTE_SLACK_KIB: i64 = 2048;

/// Durations of the short and the long run, s.
const DURATIONS: [f64; 2] = if cfg!(debug_assertions) { [0.2, 3.0] } else { [2.0, 30.0] };

const OUTPUT_STEP: f64 = 1e-4;

fn scenario(name: &str, duration: f64) -> String {
    format!("name = \"{name}\"\nduration = {duration}\noutput_step = {OUTPUT_STEP}\nspeed_kmh = 0\n")
}

/// Runs `wheeltrack simulate SCENARIO --out OUT` ([`child::run_measured`]).
fn run_measured(dir: &Path, scenario: &Path, out: &Path) -> child::Finished {
    child::run_measured(dir, &["simulate".as_ref(), scenario.as_os_str(), "--out".as_ref(), out.as_os_str()])
}

/// Lines of a file, counted without holding it in memory.
fn line_count(path: &Path) -> usize {
    use std::io::Read;
    let mut file = std::fs::File::open(path).unwrap();
    let mut buffer = vec![0u8; 1 << 16];
    let mut lines = 0;
    loop {
        let n = file.read(&mut buffer).unwrap();
        if n == 0 {
            return lines;
        }
        lines += buffer[..n].iter().filter(|&&b| b == b'\n').count();
    }
}

#[test]
fn peak_memory_does_not_grow_with_the_run_length() {
    let dir: PathBuf = Path::new(env!("CARGO_TARGET_TMPDIR")).join("long-run-memory");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut peaks = Vec::new();
    for (name, duration) in ["short", "long"].into_iter().zip(DURATIONS) {
        let file = dir.join(format!("{name}.toml"));
        std::fs::write(&file, scenario(name, duration)).unwrap();
        let out = dir.join(name);
        let run = run_measured(&dir, &file, &out);
        let stderr = std::fs::read_to_string(dir.join("stderr.txt")).unwrap();
        assert!(run.success, "{name}: {stderr}");
        let rows = (duration / OUTPUT_STEP).round() as usize + 1;
        assert_eq!(line_count(&out.join(format!("{name}.csv"))), rows + 1, "{name}: the header and every row");
        assert!(out.join(format!("{name}.svg")).is_file(), "{name}: the figure");
        println!(
            "{name}: {duration} s, {rows} rows: peak resident memory {} KiB ({:.2} MiB), {:.2} s",
            run.max_rss_kib,
            run.max_rss_kib as f64 / 1024.0,
            run.wall.as_secs_f64()
        );
        peaks.push(run.max_rss_kib);
        // The long CSV is about 140 MB: do not leave it behind.
        std::fs::remove_dir_all(&out).unwrap();
    }
    let (short, long) = (peaks[0], peaks[1]);
    let allowed = (short as f64 * (1.0 + RELATIVE_SLACK)) as i64 + ABSOLUTE_SLACK_KIB;
    println!("allowed for the long run: {allowed} KiB (short + 10 % + {ABSOLUTE_SLACK_KIB} KiB)");
    assert!(
        long <= allowed,
        "the long run's peak memory {long} KiB exceeds the short one's {short} KiB by more than 10 % + {ABSOLUTE_SLACK_KIB} KiB"
    );
}

/// The shipped `scenarios/long_run.toml` (1 km on the moving track, 30 s,
/// 30 001 rows, 346 impacts) against its first 2 s: the peak memory of the
/// whole run within 10 % + 2 MiB of the short one's (the least of two runs
/// each). The window holds no history;
/// rows and impacts are streamed to their files; the figure draws at most
/// 2000 points a line (the 2 s run 1334, the 30 s run 1936); the summary and
/// the figure keep the impacts, 28 KiB a km. (With 4000 points a line the
/// 30 s run's figure was twice the 2 s run's: 7400–7672 against 6840–7064
/// KiB, up to +12 % with the run-to-run variation; the simulation alone,
/// `examples/profile_scenario.rs`, 5284 against 5512 KiB.)
#[test]
fn the_long_run_on_the_moving_track_needs_no_more_memory_than_its_first_two_seconds() {
    let dir: PathBuf = Path::new(env!("CARGO_TARGET_TMPDIR")).join("long-run-moving-memory");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let shipped = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/long_run.toml")).unwrap();
    assert!(shipped.contains("\nduration = 30.0\n"));
    let mut peaks = Vec::new();
    let durations = if cfg!(debug_assertions) { [0.2, 3.0] } else { [2.0, 30.0] };
    for (name, duration) in ["first", "whole"].into_iter().zip(durations) {
        let file = dir.join(format!("{name}.toml"));
        let text = shipped.replace("name = \"long_run\"", &format!("name = \"{name}\"")).replace("\nduration = 30.0\n", &format!("\nduration = {duration:?}\n"));
        std::fs::write(&file, text).unwrap();
        // The least of two runs: a process's peak resident memory varies
        // upward by a few hundred KiB from run to run (the allocator, the
        // kernel's pages), which is 4-5 % of these 7 MiB.
        let mut least = i64::MAX;
        for _ in 0..2 {
            let out = dir.join(name);
            let run = run_measured(&dir, &file, &out);
            let stderr = std::fs::read_to_string(dir.join("stderr.txt")).unwrap();
            assert!(run.success, "{name}: {stderr}");
            let rows = (duration / 1e-3_f64).round() as usize + 1;
            assert_eq!(line_count(&out.join(format!("{name}.csv"))), rows + 1, "{name}: the header and every row");
            println!("{name}: {duration} s on the moving track, {rows} rows: peak resident memory {} KiB, {:.2} s", run.max_rss_kib, run.wall.as_secs_f64());
            least = least.min(run.max_rss_kib);
            std::fs::remove_dir_all(&out).unwrap();
        }
        peaks.push(least);
    }
    let (first, whole) = (peaks[0], peaks[1]);
    // The same bound as the standing run's: 10 % plus an absolute slack, so
    // that the run-to-run spread (a few hundred KiB, 4-5 % of a run) cannot
    // fail it, while growth with the run's length (a history kept: tens of
    // MiB) still does. Measured (release, 2 cores under load): first 2 s
    // 10 888 and 10 688 KiB, whole 30 s 10 680 and 10 732 KiB; allowed
    // 13 804 KiB.
    let allowed = (first as f64 * (1.0 + RELATIVE_SLACK)) as i64 + ABSOLUTE_SLACK_KIB;
    println!("allowed for the whole run: {allowed} KiB (first 2 s + 10 % + {ABSOLUTE_SLACK_KIB} KiB)");
    assert!(
        whole <= allowed,
        "the 30 s run's peak memory {whole} KiB exceeds its first 2 s's {first} KiB by more than 10 % + {ABSOLUTE_SLACK_KIB} KiB"
    );
}

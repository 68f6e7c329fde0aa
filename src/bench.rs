//! The benchmark of issue 5: reference cases R1–R4, R6 (long runs, issue
//! 10) and R7 (whole vehicles, issue 11) run side by side in one
//! process (and the varying track of issue 32: R1 with sections and with
//! hanging sleepers, R4 m=119 with sections), each reporting its real-time factor (simulated seconds per wall
//! second), right-hand-side evaluations per second and peak memory. Every
//! case runs [`REPEATS`] times and reports its fastest run; set-up (static
//! equilibrium, FE factorisation) is not timed.
//! R5 (the FMU driven by fmpy) runs from `scripts/bench_fmu.py`. The
//! start-up cases S1–S4 time `Simulation::new` (validation, build, static
//! equilibrium) on the default and the largest tracks.

use crate::error::{Error, Result};
use crate::params::{ContactModel, Params, Speed};
use crate::scenario::Scenario;
use crate::simulation::{Driver, Simulation};
use crate::system::StaticStats;
use crate::track::fe::FeSimulation;
use std::time::Instant;

/// Figures of one benchmark case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// Case label, e.g. `R1`.
    pub case: String,
    /// What it runs.
    pub description: String,
    /// Simulated time, s.
    pub simulated: f64,
    /// Wall time, s.
    pub wall: f64,
    /// Right-hand-side evaluations (0 where not applicable).
    pub rhs_evaluations: u64,
    /// Steps of the exact propagator (`exact_linear`; 0 otherwise).
    pub exact_steps: u64,
    /// Peak resident memory during the case, bytes (0 where unknown): of
    /// the whole process, so it includes what earlier cases left allocated.
    pub peak_memory: u64,
}

impl CaseResult {
    /// Simulated seconds per wall second.
    pub fn real_time_factor(&self) -> f64 {
        self.simulated / self.wall
    }

    /// Wall seconds per simulated second.
    pub fn cost_per_simulated_second(&self) -> f64 {
        self.wall / self.simulated
    }
}

/// Resets the kernel's peak-RSS mark for this process (Linux), so the next
/// reading covers only what follows.
fn reset_peak_memory() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// Peak resident set size since the last reset, bytes (0 if unknown).
fn peak_memory() -> u64 {
    process_status("VmHWM:")
}

/// A `kB` field of /proc/self/status, bytes (0 if unknown).
fn process_status(field: &str) -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with(field))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|kb| kb.parse::<u64>().ok())
        })
        .map_or(0, |kb| kb * 1024)
}

/// Steps `driver` over output steps `from + 1 ..= from + count` of
/// `output_step`, reading its outputs at each, as an importer would.
fn step_over(driver: &mut dyn Driver, output_step: f64, from: u64, count: u64) -> Result<()> {
    for k in 1..=count {
        driver.step_to((from + k) as f64 * output_step)?;
        std::hint::black_box(driver.outputs());
    }
    Ok(())
}

fn time_driver(case: &str, description: String, driver: &mut dyn Driver, duration: f64, output_step: f64, rhs: impl Fn(&dyn Driver) -> u64) -> Result<CaseResult> {
    let start = Instant::now();
    step_over(driver, output_step, 0, (duration / output_step).round() as u64)?;
    let wall = start.elapsed().as_secs_f64();
    Ok(CaseResult {
        case: case.into(),
        description,
        simulated: duration,
        wall,
        rhs_evaluations: rhs(driver),
        exact_steps: 0,
        peak_memory: peak_memory(),
    })
}

/// Each case runs this many times from a fresh start; the fastest run is
/// reported (the machine may be shared: the fastest is the least disturbed).
pub const REPEATS: usize = 3;

/// The fastest of [`REPEATS`] runs of `run`.
fn fastest(mut run: impl FnMut() -> Result<CaseResult>) -> Result<CaseResult> {
    let mut best = run()?;
    for _ in 1..REPEATS {
        let r = run()?;
        if r.wall < best.wall {
            best = r;
        }
    }
    Ok(best)
}

fn run_modal(case: &str, description: String, params: Params, duration: f64, output_step: f64) -> Result<CaseResult> {
    fastest(|| {
        reset_peak_memory();
        let mut sim = Simulation::new(params.clone())?;
        let (start_evals, start_steps) = (sim.rhs_evaluations(), sim.exact_steps());
        let mut r = time_driver(case, description.clone(), &mut sim, duration, output_step, |_| 0)?;
        r.rhs_evaluations = sim.rhs_evaluations() - start_evals;
        r.exact_steps = sim.exact_steps() - start_steps;
        Ok(r)
    })
}

/// R1: the default scenario. R2: R1 with Hertz contact and round wheels.
fn r1_r2(scale: f64) -> Result<Vec<CaseResult>> {
    let sc = Scenario::default_scenario();
    let duration = sc.duration * scale;
    let r1 = run_modal("R1", "default scenario: half car, Winkler, three 3 mm flats, 120 km/h".into(), sc.params.clone(), duration, sc.output_step)?;
    let mut hertz = sc.params.clone();
    hertz.contact.model = ContactModel::Hertz;
    hertz.wheels = Default::default();
    let r2 = run_modal("R2", "R1 with Hertz contact and round wheels".into(), hertz, duration, sc.output_step)?;
    Ok(vec![r1, r2])
}

/// R3: V2 (250 kN at 30 km/h), modal n = 45 against FE n_elt = 8.
fn r3(scale: f64) -> Result<Vec<CaseResult>> {
    let params = Params { speed: Speed(30.0 / 3.6), ..Params::moving_force() };
    let duration = 0.5 * scale;
    let modal = run_modal("R3 modal", "V2 moving force, modal n = 45".into(), params.clone(), duration, 1e-3)?;
    let fe = fastest(|| {
        reset_peak_memory();
        let mut fe = FeSimulation::new(&params, 8, params.solver.step)?;
        time_driver("R3 FE", "V2 moving force, FE n_elt = 8, Newmark, same step".into(), &mut fe, duration, 1e-3, |_| 0)
    })?;
    Ok(vec![modal, fe])
}

/// R4: R1 on tracks of m = 14, 29, 59, 119 sleepers with n = 3(m+1) modes.
fn r4(scale: f64) -> Result<Vec<CaseResult>> {
    let sc = Scenario::default_scenario();
    [14usize, 29, 59, 119]
        .iter()
        .map(|&m| {
            let mut p = sc.params.clone();
            p.track.sleepers = m;
            p.track.modes = None; // three per span
            run_modal(&format!("R4 m={m}"), format!("R1 on {m} sleepers, n = {} modes", 3 * (m + 1)), p, sc.duration * scale, sc.output_step)
        })
        .collect()
}

/// `scenarios/long_run.toml`, embedded so that the benchmark needs no files.
const LONG_RUN_TOML: &str = include_str!("../scenarios/long_run.toml");

/// R6: the long run (moving track, 1 mm CRF, 120 km/h) over its first 2 s,
/// and the same run's seconds 28–30 (the first 28 s untimed), so that the
/// cost per simulated second can be compared near the start and 930 m on.
fn r6(scale: f64) -> Result<Vec<CaseResult>> {
    let sc = Scenario::from_toml_str(LONG_RUN_TOML, "long_run.toml")?;
    let window = 2.0 * scale;
    let late_start = 28.0 * scale;
    let first = run_modal("R6", "long run: R1's car and contact, 1 mm CRF, moving track, first 2 s".into(), sc.params.clone(), window, sc.output_step)?;
    let late = run_after("R6 late", "the same run, seconds 28-30 (930 m on)", &sc, late_start, window)?;
    let passage = run_after(
        "R6 passage",
        "the same run, seconds 8-10, on the stretch of the sensor passage at 310 m (model.md 2.1)",
        &sc,
        PASSAGE_FROM * scale,
        window,
    )?;
    // After the 30 s run, whose peak memory is compared with the 2 s run's:
    // the wider window leaves more resident.
    let wide = wide_window(&sc.params);
    let wide_description = format!("R6 with track.window_margin = {WIDE_MARGIN} m ({} sleepers: the 1 mm CRF's sensor signals within 1 % of a 144 m track's)", wide.window_sleepers().unwrap_or(0));
    let wide = run_modal("R6 wide", wide_description, wide, window, sc.output_step)?;
    Ok(vec![first, late, passage, wide])
}

/// `sc` run untimed for `untimed` seconds, then timed over `window`
/// seconds (best of [`fastest`]'s runs).
fn run_after(case: &str, description: &str, sc: &Scenario, untimed: f64, window: f64) -> Result<CaseResult> {
    fastest(|| {
        reset_peak_memory();
        let mut sim = Simulation::new(sc.params.clone())?;
        let steps = (untimed / sc.output_step).round() as u64;
        step_over(&mut sim, sc.output_step, 0, steps)?;
        let before = sim.rhs_evaluations();
        let start = Instant::now();
        step_over(&mut sim, sc.output_step, steps, (window / sc.output_step).round() as u64)?;
        Ok(CaseResult {
            case: case.into(),
            description: description.into(),
            simulated: window,
            wall: start.elapsed().as_secs_f64(),
            rhs_evaluations: sim.rhs_evaluations() - before,
            exact_steps: 0,
            peak_memory: peak_memory(),
        })
    })
}

/// Where the "R6 passage" row starts, s: the long run's car rides the
/// stretch of the passage of its first sensor (310 m) from 7.9 s to 10.2 s.
const PASSAGE_FROM: f64 = 8.0;

/// The window margin of the "R6 wide" row, m: the first with the 1 mm CRF's
/// sensor signals, the rail acceleration too, within 1 % of their peaks on a
/// 239-sleeper track (tests/moving_track.rs, model.md §2.1).
const WIDE_MARGIN: f64 = 16.0;

/// `params` with the window margin of the "R6 wide" row.
fn wide_window(params: &Params) -> Params {
    let mut wide = params.clone();
    wide.track.window_margin = WIDE_MARGIN;
    wide
}

/// Rounds of [`r1_r6_alternating`].
pub const ALTERNATING_ROUNDS: usize = 9;

/// R1 runs back to back in each round of [`r1_r6_alternating`]: about as
/// much wall time as one R6 run, so that both see the same host.
const R1_RUNS_PER_ROUND: usize = 20;

/// R1, R6 and "R6 wide" timed in alternation: per round, [`R1_RUNS_PER_ROUND`]
/// R1 runs back to back (their stepping only, summed), then one R6 run (its
/// first 2 s) and one of R6 with the [`WIDE_MARGIN`]. Returns each round's
/// real-time factors `(R1, R6, R6 wide)`. The host's
/// speed swings by up to 2× within minutes; the rows of [`run_all`], measured
/// minutes apart and R1's from runs of 6 ms, carry that into their ratios,
/// while a round's three figures are taken within a second.
pub fn r1_r6_alternating(scale: f64) -> Result<Vec<(f64, f64, f64)>> {
    let r1 = Scenario::default_scenario();
    let r6 = Scenario::from_toml_str(LONG_RUN_TOML, "long_run.toml")?;
    let wide = wide_window(&r6.params);
    let stepping_wall = |params: &Params, duration: f64, output_step: f64| -> Result<f64> {
        let mut sim = Simulation::new(params.clone())?;
        Ok(time_driver("", String::new(), &mut sim, duration, output_step, |_| 0)?.wall)
    };
    (0..ALTERNATING_ROUNDS)
        .map(|_| {
            let mut r1_wall = 0.0;
            for _ in 0..R1_RUNS_PER_ROUND {
                r1_wall += stepping_wall(&r1.params, r1.duration * scale, r1.output_step)?;
            }
            let r6_duration = 2.0 * scale;
            let r6_wall = stepping_wall(&r6.params, r6_duration, r6.output_step)?;
            let wide_wall = stepping_wall(&wide, r6_duration, r6.output_step)?;
            Ok((R1_RUNS_PER_ROUND as f64 * r1.duration * scale / r1_wall, r6_duration / r6_wall, r6_duration / wide_wall))
        })
        .collect()
}

/// The median of `v` (NaN when empty).
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => (v[n / 2 - 1] + v[n / 2]) / 2.0,
    }
}

/// The least and the largest of `v`.
fn range(v: &[f64]) -> (f64, f64) {
    v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &r| (lo.min(r), hi.max(r)))
}

/// The long run's seconds 0–2 and 28–30 timed in alternation: its state at
/// 28 s is computed once (untimed) and kept as a snapshot; per round, a
/// fresh run's first 2 s, then a run restored from the snapshot over
/// seconds 28–30 (building and restoring untimed). Returns each round's
/// cost per simulated second `(0–2 s, 28–30 s)`. As in
/// [`r1_r6_alternating`], a round's two figures are taken within a fraction
/// of a second, so the host's swings largely cancel in their ratio.
pub fn r6_late_alternating(scale: f64) -> Result<Vec<(f64, f64)>> {
    let sc = Scenario::from_toml_str(LONG_RUN_TOML, "long_run.toml")?;
    let (window, late_start) = (2.0 * scale, 28.0 * scale);
    let late_from = (late_start / sc.output_step).round() as u64;
    let mut to_late = Simulation::new(sc.params.clone())?;
    step_over(&mut to_late, sc.output_step, 0, late_from)?;
    let at_late = to_late.snapshot();
    let steps = (window / sc.output_step).round() as u64;
    let timed = |sim: &mut Simulation, from: u64| -> Result<f64> {
        let start = Instant::now();
        step_over(sim, sc.output_step, from, steps)?;
        Ok(start.elapsed().as_secs_f64() / window)
    };
    (0..ALTERNATING_ROUNDS)
        .map(|_| {
            let first = timed(&mut Simulation::new(sc.params.clone())?, 0)?;
            let mut late = Simulation::new(sc.params.clone())?;
            late.restore(&at_late)?;
            Ok((first, timed(&mut late, late_from)?))
        })
        .collect()
}

/// The line of [`r6_late_alternating`]'s rounds (run at `scale`).
pub fn late_report(rounds: &[(f64, f64)], scale: f64) -> String {
    let ratios: Vec<f64> = rounds.iter().map(|(first, late)| late / first).collect();
    let (lowest, highest) = range(&ratios);
    let (n, window, from, to) = (rounds.len(), 2.0 * scale, 28.0 * scale, 30.0 * scale);
    format!(
        "R6 late against R6 in alternation ({n} rounds; each: the first {window} s from the start, then seconds {from}-{to} from a snapshot at {from} s): \
         cost per simulated second at {from}-{to} s / 0-{window} s median {:.3}, range {lowest:.3}-{highest:.3}\n",
        median(ratios),
    )
}

/// What a child process of [`run_child`] reports.
#[derive(Debug, Clone, Copy)]
pub struct ChildRun {
    /// Whether it exited with status 0.
    pub success: bool,
    /// Its own peak resident set size, KiB.
    pub max_rss_kib: i64,
    /// Wall time from spawn to exit.
    pub wall: std::time::Duration,
}

/// Runs `program ARGS…` with stdin closed and stdout / stderr to the given
/// files, and reaps it with `wait4` for its own resource usage (`ru_maxrss`
/// of this child, not the maximum over all children, which `getrusage`
/// would give).
#[allow(unsafe_code)]
pub fn run_child(program: &std::path::Path, args: &[&std::ffi::OsStr], stdout: std::fs::File, stderr: std::fs::File) -> std::io::Result<ChildRun> {
    let start = Instant::now();
    let child = std::process::Command::new(program).args(args).stdin(std::process::Stdio::null()).stdout(stdout).stderr(stderr).spawn()?;
    let pid = child.id() as libc::pid_t;
    let mut status: libc::c_int = 0;
    // SAFETY: `usage` is zero-initialised plain data that wait4 fills in;
    // `pid` is our own child, not yet reaped (the `Child` is never waited on).
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let reaped = unsafe { libc::wait4(pid, &mut status, 0, &mut usage) };
    let wall = start.elapsed();
    if reaped != pid {
        return Err(std::io::Error::last_os_error());
    }
    drop(child);
    // Linux reports ru_maxrss in KiB.
    Ok(ChildRun { success: libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0, max_rss_kib: usage.ru_maxrss, wall })
}

/// Runs of each duration in [`long_run_memory`]; the least peak is kept (a
/// process's peak varies upward by a few hundred KiB from run to run).
const MEMORY_RUNS: usize = 2;

/// Peak resident memory, KiB, of `wheeltrack simulate` (the executable
/// `wheeltrack`) on `scenarios/long_run.toml` for its first 2 s and for its
/// 30 s (times `scale`), each in a process of its own, writing its CSV,
/// impacts and figure to a temporary directory that is removed afterwards.
pub fn long_run_memory(wheeltrack: &std::path::Path, scale: f64) -> Result<[i64; 2]> {
    let dir = std::env::temp_dir().join(format!("wheeltrack-bench-memory-{}", std::process::id()));
    let failed = |what: &str, e: &dyn std::fmt::Display| Error::Io(format!("{}: {what}: {e}", dir.display()));
    std::fs::create_dir_all(&dir).map_err(|e| failed("creating the directory", &e))?;
    let result = (|| {
        let mut peaks = [0i64; 2];
        for (peak, duration) in peaks.iter_mut().zip([2.0 * scale, 30.0 * scale]) {
            let file = dir.join("long_run.toml");
            std::fs::write(&file, LONG_RUN_TOML.replace("\nduration = 30.0\n", &format!("\nduration = {duration:?}\n"))).map_err(|e| failed("writing the scenario", &e))?;
            let out = dir.join("out");
            *peak = i64::MAX;
            for _ in 0..MEMORY_RUNS {
                let log = |name: &str| std::fs::File::create(dir.join(name)).map_err(|e| failed("creating a log", &e));
                let args = ["simulate".as_ref(), file.as_os_str(), "--out".as_ref(), out.as_os_str()];
                let run = run_child(wheeltrack, &args, log("stdout.txt")?, log("stderr.txt")?).map_err(|e| failed("running wheeltrack simulate", &e))?;
                if !run.success {
                    let stderr = std::fs::read_to_string(dir.join("stderr.txt")).unwrap_or_default();
                    return Err(failed("wheeltrack simulate failed", &stderr.trim()));
                }
                *peak = (*peak).min(run.max_rss_kib);
                let _ = std::fs::remove_dir_all(&out);
            }
        }
        Ok(peaks)
    })();
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// The line of [`long_run_memory`]'s figures (run at `scale`).
pub fn memory_report(peaks: [i64; 2], scale: f64) -> String {
    let [first, whole] = peaks;
    format!(
        "R6 memory: peak resident memory of `wheeltrack simulate scenarios/long_run.toml` over {} s / over its first {} s, \
         each in a process of its own (least of {MEMORY_RUNS} runs) = {:.3} ({whole} KiB / {first} KiB)\n",
        30.0 * scale,
        2.0 * scale,
        whole as f64 / first.max(1) as f64,
    )
}

/// The lines of [`r1_r6_alternating`]'s rounds (run at `scale`): the ratios
/// R1 / R6 and R6 / R6 wide of their real-time factors, median and range
/// over the rounds.
pub fn alternating_report(rounds: &[(f64, f64, f64)], scale: f64) -> String {
    let ratios: Vec<f64> = rounds.iter().map(|(r1, r6, _)| r1 / r6).collect();
    let wide: Vec<f64> = rounds.iter().map(|(_, r6, w)| r6 / w).collect();
    let ((lowest, highest), (wide_lowest, wide_highest)) = (range(&ratios), range(&wide));
    format!(
        "R6 against R1 in alternation ({} rounds; each: {R1_RUNS_PER_ROUND} R1 runs back to back, then R6's first {} s, then R6 wide's): \
         real-time factor R1 / R6 median {:.2}, range {:.2}-{:.2} (R1 median {:.2}, R6 median {:.2}); \
         cost of R6 wide / R6 median {:.2}, range {:.2}-{:.2}\n",
        rounds.len(),
        2.0 * scale,
        median(ratios),
        lowest,
        highest,
        median(rounds.iter().map(|r| r.0).collect()),
        median(rounds.iter().map(|r| r.1).collect()),
        median(wide),
        wide_lowest,
        wide_highest,
    )
}

/// Runs every in-process case; `scale` shortens the simulated durations (1 = full).
pub fn run_all(scale: f64) -> Result<Vec<CaseResult>> {
    // Warm up (page faults, clock ramp) so that R1, the first case, is not
    // measured cold; the warm-up's figures are discarded.
    r1_r2(0.5 * scale)?;
    let mut all = r1_r2(scale)?;
    all.extend(r3(scale)?);
    all.extend(r4(scale)?);
    all.extend(r6(scale)?);
    all.extend(r7(scale)?);
    all.extend(varying_track(scale)?);
    all.extend(timoshenko(scale)?);
    Ok(all)
}

/// Ten sections over `track` (model.md §2.4): each tenth of the rail with
/// its own ballast stiffness, from 0.6 to 1.5 times the track's.
fn ten_sections(track: &crate::params::TrackParams) -> Vec<crate::params::TrackSection> {
    let length = track.rail_length();
    (0..10)
        .map(|i| crate::params::TrackSection {
            from: length * i as f64 / 10.0,
            to: length * (i + 1) as f64 / 10.0,
            ballast_stiffness: Some(track.ballast_stiffness * (0.6 + 0.1 * i as f64)),
            ..Default::default()
        })
        .collect()
}

/// The varying track (issue 32, model.md §2.4): R1 with ten sections and
/// with three hanging sleepers (the per-sleeper path: nine products with
/// the sleepers' DST-I per right-hand side, `O(m²)`, and `exponential_rk4`
/// where `exact_linear` does not apply), and R4's 119 sleepers with ten
/// sections, where that `O(m²)` weighs; and R6's first 2 s over a section
/// boundary and three hanging sleepers on the moving track, whose windows
/// refill their sleepers' supports at every move.
fn varying_track(scale: f64) -> Result<Vec<CaseResult>> {
    let sc = Scenario::default_scenario();
    let mut sections = sc.params.clone();
    sections.track.sections = ten_sections(&sections.track);
    let mut voids = sc.params.clone();
    voids.track.voids = (6..=8).map(|j| crate::params::TrackVoid { sleeper: Some(j), at: None, gap: 0.5e-3 }).collect();
    let mut long = sc.params.clone();
    long.track.sleepers = 119;
    long.track.modes = None;
    long.track.sections = ten_sections(&long.track);
    Ok(vec![
        run_modal("R1 sections", "R1 with ten sections of ballast stiffness 0.6-1.5 times the track's".into(), sections, sc.duration * scale, sc.output_step)?,
        run_modal("R1 voids", "R1 with three hanging sleepers (6-8, gaps of 0.5 mm)".into(), voids, sc.duration * scale, sc.output_step)?,
        run_modal("R4 m=119 sections", "R4 m=119 with ten sections of ballast stiffness 0.6-1.5 times the track's".into(), long, sc.duration * scale, sc.output_step)?,
        r6_over_a_section_boundary(scale)?,
    ])
}

/// R6's first 2 s (the car from 10 m to 77 m) with the track's ballast 4
/// times and its pads 2.5 times as stiff from 40 m on, and three sleepers
/// hanging over 0.5 mm gaps at 60 m: the window crosses the boundary at
/// about 0.8 s.
fn r6_over_a_section_boundary(scale: f64) -> Result<CaseResult> {
    let sc = Scenario::from_toml_str(LONG_RUN_TOML, "long_run.toml")?;
    let mut p = sc.params.clone();
    let t = &p.track;
    p.track.sections = vec![crate::params::TrackSection {
        from: 40.0,
        to: 1500.0,
        ballast_stiffness: Some(4.0 * t.ballast_stiffness),
        railpad_stiffness: Some(2.5 * t.railpad_stiffness),
        ..Default::default()
    }];
    p.track.voids = (99..=101).map(|j| crate::params::TrackVoid { sleeper: Some(j), at: None, gap: 0.5e-3 }).collect();
    let description = "R6 over a section boundary at 40 m (ballast x4, pads x2.5 beyond) and three hanging sleepers at 60 m (gaps of 0.5 mm), first 2 s";
    run_modal("R6 sections", description.into(), p, 2.0 * scale, sc.output_step)
}

/// R7: `scenarios/full_car.toml` (the full car, one 1 mm CRF on wheel 3,
/// Winkler, 120 km/h on the moving track) for 2 s, the same with one window
/// for the whole car (`track.window_per = vehicle`), and trains of 1, 2, 4
/// and 8 cars (round wheels) for 0.5 s, whose cost per simulated second
/// shows how the cost grows with the number of wheels.
fn r7(scale: f64) -> Result<Vec<CaseResult>> {
    let sc = Scenario::from_toml_str(crate::scenario::FULL_CAR_SCENARIO_TOML, "full_car.toml")?;
    let mut all = vec![run_modal(
        "R7",
        "full car, one 1 mm CRF on wheel 3, Winkler, 120 km/h, moving track".into(),
        sc.params.clone(),
        2.0 * scale,
        sc.output_step,
    )?];
    let mut one = sc.params.clone();
    one.track.window_per = crate::params::WindowPer::Vehicle;
    all.push(run_modal(
        "R7 one window",
        format!("R7 with one window of {} sleepers for the whole car (track.window_per = vehicle)", one.window_sleepers().unwrap_or(0)),
        one,
        2.0 * scale,
        sc.output_step,
    )?);
    for cars in [1usize, 2, 4, 8] {
        let mut p = sc.params.clone();
        p.wheels = Default::default();
        p.sensors.clear();
        p.vehicle.model = crate::params::VehicleModel::Train;
        p.vehicle.cars = cars;
        let windows = p.window_groups().len();
        all.push(run_modal(
            &format!("R7 train {cars}"),
            format!("train of {cars} full car(s), {} wheels, round, {windows} windows of {} sleepers", 4 * cars, p.window_sleepers().unwrap_or(0)),
            p,
            0.5 * scale,
            sc.output_step,
        )?);
    }
    Ok(all)
}

/// Start-up figures of one track size.
#[derive(Debug, Clone, PartialEq)]
pub struct StartResult {
    /// Case label, e.g. `S2`.
    pub case: String,
    /// The track.
    pub description: String,
    /// Wall time of `Simulation::new`, s (fastest of [`REPEATS`]).
    pub wall: f64,
    /// What its static equilibrium cost.
    pub stats: StaticStats,
}

/// S1–S4: `Simulation::new` of the default scenario's half car on the
/// default track, 500 sleepers with 1503 modes, 2000 sleepers with 6003 modes, 5000 modes.
pub fn start_up() -> Result<Vec<StartResult>> {
    let sc = Scenario::default_scenario();
    [("S1", 14usize, 45usize), ("S2", 500, 1503), ("S3", 2000, 6003), ("S4", 14, 5000)]
        .iter()
        .map(|&(case, sleepers, modes)| {
            let mut p = sc.params.clone();
            p.track.sleepers = sleepers;
            p.track.modes = Some(modes);
            let mut wall = f64::INFINITY;
            let mut stats = StaticStats::default();
            for _ in 0..REPEATS {
                let start = Instant::now();
                let sim = Simulation::new(p.clone())?;
                wall = wall.min(start.elapsed().as_secs_f64());
                stats = sim.system().static_equilibrium_with_stats(0.0)?.1;
            }
            Ok(StartResult { case: case.into(), description: format!("half car on {sleepers} sleepers, n = {modes} modes"), wall, stats })
        })
        .collect()
}

/// The start-up results as a Markdown table.
pub fn start_up_report(results: &[StartResult]) -> String {
    let mut s = String::from(
        "| case | what | Simulation::new s | static: track solves | RHS evaluations | CG iterations |\n|---|---|---:|---:|---:|---:|\n",
    );
    for r in results {
        s += &format!(
            "| {} | {} | {:.4} | {} | {} | {} |\n",
            r.case, r.description, r.wall, r.stats.track_solves, r.stats.rhs_evaluations, r.stats.conjugate_gradient_iterations
        );
    }
    s
}

/// The results as a Markdown table, with the derived ratios the issue asks for.
pub fn report(results: &[CaseResult]) -> String {
    let mut s = String::from(
        "| case | what | simulated s | wall s | real-time factor | RHS evaluations/s | peak memory MiB |\n|---|---|---:|---:|---:|---:|---:|\n",
    );
    for r in results {
        let evals = match (r.rhs_evaluations, r.exact_steps) {
            (0, 0) => "–".into(),
            (0, steps) => format!("– (exact: {:.3e} steps/s)", steps as f64 / r.wall),
            (evaluations, _) => format!("{:.3e}", evaluations as f64 / r.wall),
        };
        s += &format!(
            "| {} | {} | {:.3} | {:.3} | {:.2} | {} | {:.1} |\n",
            r.case,
            r.description,
            r.simulated,
            r.wall,
            r.real_time_factor(),
            evals,
            r.peak_memory as f64 / (1024.0 * 1024.0)
        );
    }
    let solver = crate::params::SolverParams::default();
    s += &format!(
        "\nSolver (defaults, every case): solver.method = {} (the half car runs exponential_rk4, the moving force exact_linear), h = {:e} s; FE: Newmark, same h.\n",
        solver.method.name(),
        solver.step
    );
    let find = |c: &str| results.iter().find(|r| r.case == c);
    if let (Some(m), Some(f)) = (find("R3 modal"), find("R3 FE")) {
        s += &format!("R3: FE / modal wall-time ratio = {:.1}\n", f.cost_per_simulated_second() / m.cost_per_simulated_second());
    }
    if let (Some(r7), Some(one)) = (find("R7"), find("R7 one window")) {
        s += &format!("R7: one window per bogie group / one window for the car: cost {:.2}\n", r7.cost_per_simulated_second() / one.cost_per_simulated_second());
    }
    let trains: Vec<&CaseResult> = [1, 2, 4, 8].iter().filter_map(|cars| find(&format!("R7 train {cars}"))).collect();
    if let [one, two, four, eight] = trains[..] {
        let cost = |r: &CaseResult| r.cost_per_simulated_second();
        s += &format!(
            "R7 trains: wall s per simulated s, 1 / 2 / 4 / 8 cars = {:.3} / {:.3} / {:.3} / {:.3}; each car after the first adds {:.3} (2 cars), {:.3} (4), {:.3} (8): \
             linear in the wheels (the first car's ends have no neighbours to share a window with)\n",
            cost(one),
            cost(two),
            cost(four),
            cost(eight),
            cost(two) - cost(one),
            (cost(four) - cost(two)) / 2.0,
            (cost(eight) - cost(four)) / 4.0
        );
    }
    if let (Some(a), Some(b)) = (find("R4 m=14"), find("R4 m=119")) {
        s += &format!(
            "R4: cost per simulated second at m = 119 / m = 14 = {:.1}\n",
            b.cost_per_simulated_second() / a.cost_per_simulated_second()
        );
    }
    if let (Some(r1), Some(r6), Some(late)) = (find("R1"), find("R6"), find("R6 late")) {
        s += &format!(
            "R6 (rows above, measured minutes apart; the alternating rounds below are the figures to go by): \
             real-time factor R1 / R6 = {:.2}; cost per simulated second at 28-30 s / 0-2 s = {:.3}\n",
            r1.real_time_factor() / r6.real_time_factor(),
            late.cost_per_simulated_second() / r6.cost_per_simulated_second(),
        );
    }
    if let (Some(r6), Some(passage)) = (find("R6"), find("R6 passage")) {
        s += &format!(
            "R6 passage: cost per simulated second on a sensor passage's stretch / off it (R6) = {:.2}\n",
            passage.cost_per_simulated_second() / r6.cost_per_simulated_second()
        );
    }
    if let (Some(r1), Some(sections), Some(voids), Some(r4), Some(r4_sections), Some(r6), Some(r6_sections)) =
        (find("R1"), find("R1 sections"), find("R1 voids"), find("R4 m=119"), find("R4 m=119 sections"), find("R6"), find("R6 sections"))
    {
        let over = |a: &CaseResult, b: &CaseResult| a.cost_per_simulated_second() / b.cost_per_simulated_second();
        s += &format!(
            "Varying track (per-sleeper supports, model.md 2.4): cost per simulated second / the uniform row's: R1 sections {:.2}, R1 voids {:.2}, R4 m=119 sections {:.2}, R6 sections {:.2}\n",
            over(sections, r1),
            over(voids, r1),
            over(r4_sections, r4),
            over(r6_sections, r6)
        );
    }
    if let (Some(r1), Some(r1_t), Some(r6), Some(r6_t)) = (find("R1"), find("R1 timoshenko"), find("R6"), find("R6 timoshenko")) {
        s += &format!(
            "Timoshenko rail: cost per simulated second / the Euler–Bernoulli row's: R1 {:.2}, R6 {:.2}\n",
            r1_t.cost_per_simulated_second() / r1.cost_per_simulated_second(),
            r6_t.cost_per_simulated_second() / r6.cost_per_simulated_second()
        );
    }
    s
}

/// R1 and R6 (its first 2 s) with the Timoshenko rail (issue 31):
/// `track.rail_beam = timoshenko` at its default
/// [`DEFAULT_TIMOSHENKO_MODES_PER_SPAN`](crate::params::DEFAULT_TIMOSHENKO_MODES_PER_SPAN)
/// (twelve) wavenumbers per span, two rail modes (branches) per wavenumber:
/// 24 modes per span against the Euler–Bernoulli rail's three
/// (`solver.method = auto` runs `exponential_rk4` for both beams).
fn timoshenko(scale: f64) -> Result<Vec<CaseResult>> {
    let timoshenko = |mut p: Params| {
        p.track.rail_beam = crate::params::RailBeam::Timoshenko;
        p
    };
    let r1 = Scenario::default_scenario();
    let r6 = Scenario::from_toml_str(LONG_RUN_TOML, "long_run.toml")?;
    let per_span = crate::params::DEFAULT_TIMOSHENKO_MODES_PER_SPAN;
    Ok(vec![
        run_modal("R1 timoshenko", format!("R1 with track.rail_beam = timoshenko ({per_span} wavenumbers per span)"), timoshenko(r1.params.clone()), r1.duration * scale, r1.output_step)?,
        run_modal("R6 timoshenko", format!("R6 with track.rail_beam = timoshenko ({per_span} wavenumbers per span)"), timoshenko(r6.params.clone()), 2.0 * scale, r6.output_step)?,
    ])
}

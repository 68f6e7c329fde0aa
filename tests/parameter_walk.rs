//! No value a user can type takes the host down (issue 26): every Real and
//! Integer parameter of the FMU walked to its declared min and max, just
//! past each, 0, ±1e300 and NaN (Integers: ±1 past, 0, i32::MIN, i32::MAX),
//! each in a fresh instance set up in initialization mode; after
//! fmi2ExitInitializationMode either refuses it (fmi2Error with a message
//! naming a parameter) or it runs a communication step. The walk runs in a
//! child process of its own, whose peak resident memory must stay under
//! 1 GiB and which must exit normally (an abort of the host would end it by
//! a signal). The CLI gets the same for `wheel.radius = 1e7`.

mod fmi_support;

use fmi_support::Fmu;
use std::path::Path;
use wheeltrack::fmi2::types::fmi2Status::{self, fmi2Discard, fmi2Error, fmi2OK, fmi2Warning};
use wheeltrack::fmi2::variables::{variables, Causality, VarType, Variable};

/// The memory a walk (or a CLI run) may reach: 1 GiB.
const MEMORY_LIMIT_KIB: i64 = 1 << 20;

/// The values one parameter is walked through.
fn values(v: &Variable) -> Vec<f64> {
    let range = v.range.expect("every Real and Integer parameter declares its range");
    let (lo, hi) = (range.min.expect("a min"), range.max.expect("a max"));
    match v.kind {
        VarType::Real => vec![lo, hi, fmi_support::next_float(lo, false), fmi_support::next_float(hi, true), 0.0, 1e300, -1e300, f64::NAN],
        _ => vec![lo, hi, lo - 1.0, hi + 1.0, 0.0, f64::from(i32::MIN), f64::from(i32::MAX)],
    }
}

/// One value of one parameter: refused with a message, or run. Returns
/// whether it ran.
fn try_one(v: &Variable, x: f64) -> bool {
    let fmu = Fmu::initializing("walk", None);
    let set = match v.kind {
        VarType::Real => fmu.set_real(&[v.value_reference], &[x]),
        _ => fmu.set_integer(&[v.value_reference], &[x as i32]),
    };
    let status = if set == fmi2OK { fmu.exit_init() } else { set };
    // fmi2Warning: initialized, with a warning (e.g. a sensor off the track).
    if !matches!(status, fmi2OK | fmi2Warning) {
        assert_eq!(status, fmi2Error, "{} = {x}", v.name);
        let text = fmu.log.text();
        assert!(text.contains("invalid parameter") || text.contains(&v.name) || text.contains("must be finite"), "{} = {x}: the refusal names it:\n{text}", v.name);
        assert!(text.lines().all(|l| l.len() < 1000), "{} = {x}: a readable message:\n{text}", v.name);
        return false;
    }
    let step: fmi2Status = fmu.do_step(0.0, 1e-3);
    assert!(matches!(step, fmi2OK | fmi2Warning | fmi2Discard | fmi2Error), "{} = {x}: {step:?}", v.name);
    if matches!(step, fmi2OK | fmi2Warning) {
        assert!(fmu.outputs().iter().all(|y| y.is_finite()), "{} = {x}: finite outputs", v.name);
    }
    true
}

/// The walk itself, run by [`every_parameter_at_its_extremes_is_refused_or_runs_in_bounded_memory`]
/// in a child process (ignored when run alone: it has no memory bound then).
#[test]
#[ignore = "the child of every_parameter_at_its_extremes_is_refused_or_runs_in_bounded_memory"]
fn walk_every_parameter() {
    let (mut tried, mut ran) = (0, 0);
    for v in variables().iter().filter(|v| v.causality == Causality::Parameter && matches!(v.kind, VarType::Real | VarType::Integer)) {
        for x in values(v) {
            // The last line on stderr names what a crash happened on.
            eprintln!("{} = {x}", v.name);
            tried += 1;
            ran += usize::from(try_one(v, x));
        }
    }
    println!("walked {tried} values, {ran} ran");
    assert!(tried > 1000 && ran > 100, "{tried} values tried, {ran} ran");
}

fn tail(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(15)..].join("\n")
}

#[test]
fn every_parameter_at_its_extremes_is_refused_or_runs_in_bounded_memory() {
    let dir = std::env::temp_dir().join(format!("wheeltrack-walk-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let me = std::env::current_exe().unwrap();
    let args = ["--ignored", "--exact", "walk_every_parameter", "--nocapture", "--test-threads", "1"].map(std::ffi::OsStr::new);
    let log = |name: &str| std::fs::File::create(dir.join(name)).unwrap();
    let run = wheeltrack::bench::run_child(&me, &args, log("stdout.txt"), log("stderr.txt")).unwrap();
    let (stdout, stderr) = (tail(&dir.join("stdout.txt")), tail(&dir.join("stderr.txt")));
    std::fs::remove_dir_all(&dir).ok();
    println!("walk: peak {} KiB, {:.1} s; {}", run.max_rss_kib, run.wall.as_secs_f64(), stdout.lines().find(|l| l.contains("walked")).unwrap_or(""));
    assert!(run.success, "the walk ended abnormally; its last lines:\n{stdout}\n{stderr}");
    assert!(stdout.contains("walked"), "the walk ran:\n{stdout}");
    assert!(run.max_rss_kib < MEMORY_LIMIT_KIB, "peak {} KiB >= 1 GiB; last lines:\n{stderr}", run.max_rss_kib);
}

/// `wheel_radius = 1e7` in the default scenario aborted the CLI allocating
/// 28.7 GB; now a one-line error names the parameter and its range.
#[test]
fn the_cli_refuses_a_huge_wheel_radius_in_one_line_and_bounded_memory() {
    let dir = std::env::temp_dir().join(format!("wheeltrack-walk-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let default = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/default.toml")).unwrap();
    for radius in ["1e7", "1e5", "1e3", "2.0", "0.01", "-0.46"] {
        let scenario = dir.join("radius.toml");
        std::fs::write(&scenario, default.replacen("[vehicle]\n", &format!("[vehicle]\nwheel_radius = {radius}\n"), 1)).unwrap();
        let out = dir.join("out");
        let args = ["simulate".as_ref(), scenario.as_os_str(), "--out".as_ref(), out.as_os_str()];
        let log = |name: &str| std::fs::File::create(dir.join(name)).unwrap();
        let run = wheeltrack::bench::run_child(Path::new(env!("CARGO_BIN_EXE_wheeltrack")), &args, log("stdout.txt"), log("stderr.txt")).unwrap();
        let stderr = std::fs::read_to_string(dir.join("stderr.txt")).unwrap();
        assert!(!run.success, "R = {radius}: refused");
        assert!(run.max_rss_kib < MEMORY_LIMIT_KIB, "R = {radius}: peak {} KiB", run.max_rss_kib);
        let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
        assert_eq!(lines.len(), 1, "R = {radius}: one line:\n{stderr}");
        assert!(lines[0].contains("invalid parameter wheel.radius") && lines[0].contains("allowed in [0.05, 1.5] m"), "R = {radius}: {stderr}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// One communication step of 1000 s at speed 0 was 1e7 substeps (32.5 s
/// of computing, not cancellable); its estimated work is now refused before
/// any work, naming the largest communication step this model allows.
#[test]
fn a_do_step_of_1000_s_at_speed_0_is_refused_before_any_work() {
    let fmu = Fmu::initializing("long-step", None);
    assert_eq!(fmu.set("speed", 0.0), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(fmu.do_step(0.0, 1000.0), fmi2Error);
    let text = fmu.log.text();
    assert!(text.contains("communicationStepSize = 1000.0 s is more than one fmi2DoStep takes"), "{text}");
    assert!(text.contains("nothing was done"), "{text}");
    // The largest step it names: 1e9 / (work per substep) substeps of 1e-4 s.
    let sim = wheeltrack::Simulation::new(wheeltrack::scenario::Scenario::default_scenario().params).unwrap();
    let largest = (wheeltrack::simulation::MAX_STEP_WORK / sim.work_per_substep()).floor() * 1e-4;
    assert!(text.contains(&format!("at most {} s", wheeltrack::error::compact_number(largest))), "names {largest} s: {text}");
    assert!(largest > 1.0 && largest < 100.0, "the default half car may step {largest} s at a time");
    assert!(sim.check_work(largest).is_ok() && sim.check_work(largest + 1e-4).is_err());
    assert_eq!(fmu.real("wheel[1].position"), 3.7, "nothing moved");
}

/// A sweep of the allowed maximum of 1e7 points of the default scenario
/// wrote nothing for minutes (every point was checked first): its expected
/// work, 1.4e14 multiply-adds, is now refused at once, and one tenth of it
/// is accepted.
#[test]
fn a_sweep_whose_expected_work_is_out_of_reach_is_refused_at_once() {
    use wheeltrack::sweep::run::{check_expected_work, expected_work, MAX_SWEEP_WORK};
    let scenario = wheeltrack::scenario::Scenario::default_scenario();
    let per_point = expected_work(&scenario, 1).unwrap();
    // 1200 substeps of about 1.1e4 multiply-adds, and the check of the point.
    assert!((1.0e7..2.0e7).contains(&per_point), "{per_point:e} per point");
    assert!(check_expected_work(&scenario, 1_000_000).is_ok());
    let refused = check_expected_work(&scenario, 10_000_000).unwrap_err().to_string();
    assert!(refused.contains("invalid parameter sweep = 10000000 points") && refused.contains(&format!("at most {MAX_SWEEP_WORK:e}")), "{refused}");
    // Through the CLI: one line, exit status 1, nothing written.
    let dir = std::env::temp_dir().join(format!("wheeltrack-walk-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("huge.toml");
    let base = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/default.toml");
    std::fs::write(
        &file,
        format!("scenario = {base:?}\n[[axes]]\nname = \"speed_kmh\"\nrange = {{ start = 40, stop = 200, count = 10000 }}\n[[axes]]\nname = \"impacts.threshold\"\nrange = {{ start = 1.5, stop = 3, count = 1000 }}\n"),
    )
    .unwrap();
    let out = dir.join("out");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack")).arg("sweep").arg(&file).arg("--out").arg(&out).output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert!(stderr.lines().count() == 1 && stderr.contains("10000000 points") && stderr.contains("expected work"), "{stderr}");
    assert!(!out.exists(), "nothing written");
    std::fs::remove_dir_all(&dir).ok();
}

/// `fmi2SetReal(wheel.radius, 1e7)` then `fmi2ExitInitializationMode`
/// aborted the importer (a 28.7 GB bedding); now one logged line names the
/// parameter and its range, and the instance can be reset and run.
#[test]
fn the_fmu_refuses_a_huge_wheel_radius_in_one_line() {
    for radius in [1e7, 1e5, 1e3] {
        let fmu = Fmu::initializing("radius", None);
        assert_eq!(fmu.set("wheel.radius", radius), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2Error);
        let text = fmu.log.text();
        let lines: Vec<&str> = text.lines().filter(|l| l.contains("fmi2ExitInitializationMode")).collect();
        assert_eq!(lines.len(), 1, "{text}");
        let expected = format!("invalid parameter wheel.radius = {}: allowed in [0.05, 1.5] m", wheeltrack::error::compact_number(radius));
        assert!(lines[0].contains(&expected) && lines[0].len() < 300, "{text}");
        assert_eq!(fmu.reset(), fmi2OK);
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2OK);
        assert_eq!(fmu.do_step(0.0, 1e-4), fmi2OK);
    }
}

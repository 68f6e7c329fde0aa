//! `wheeltrack sweep`: sweep files (grids, ranges, random laws), their
//! errors before anything runs, a table that does not depend on `--jobs`,
//! failing points as rows with the sweep going on, and the points the Dask
//! driver reads (`--print-points`).

use std::path::{Path, PathBuf};
use std::process::Command;
use wheeltrack::sweep::{Design, Sweep};

const BIN: &str = env!("CARGO_BIN_EXE_wheeltrack");

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wheeltrack-sweep-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A short half-car base: 0.02 s at 120 km/h, one 1 mm CRF at 10° (it meets
/// the rail after 0.08 m, within the run).
const BASE: &str = r#"
[base]
duration = 0.02
output_step = 1e-4
speed_kmh = 120
[[base.wheel1.flats]]
type = "completely_rounded"
depth = 1e-3
position_deg = 10
"#;

fn parse(text: &str) -> wheeltrack::Result<Sweep> {
    Sweep::parse(text, "test.toml", "test", Path::new("."))
}

fn error(text: &str) -> String {
    parse(text).expect_err("the sweep is refused").to_string()
}

#[test]
fn a_grid_is_the_cartesian_product_with_the_last_axis_fastest() {
    let s = parse(&format!(
        "{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [60, 120]\n[[axes]]\nname = \"wheel1.flats[1].depth\"\nrange = {{ start = 1e-4, stop = 1e-3, count = 3 }}\n"
    ))
    .unwrap();
    assert_eq!(s.design, Design::Grid);
    assert_eq!(s.len(), 6);
    assert_eq!(s.describe(&s.values(0)), "speed_kmh = 60, wheel1.flats[1].depth = 1e-4");
    assert_eq!(s.describe(&s.values(1)), "speed_kmh = 60, wheel1.flats[1].depth = 5.5e-4");
    assert_eq!(s.describe(&s.values(5)), "speed_kmh = 120, wheel1.flats[1].depth = 1e-3");
    let p = s.scenario(4).unwrap().params;
    assert_eq!(p.speed.0, 120.0 / 3.6);
    assert_eq!(p.wheels[0].flats[0].depth, 5.5e-4);
    assert_eq!(s.wheels, 2);
}

#[test]
fn any_scenario_parameter_is_an_axis_strings_and_integers_included() {
    let s = parse(&format!(
        "{BASE}\n[[axes]]\nname = \"contact.model\"\nvalues = [\"hertz\", \"winkler\"]\n[[axes]]\nname = \"track.railpad_stiffness\"\nrange = {{ start = 1e8, stop = 1e9, count = 3, scale = \"log\" }}\n[[axes]]\nname = \"contact.springs\"\nvalues = [81, 161]\n"
    ))
    .unwrap();
    assert_eq!(s.len(), 12);
    let p = s.scenario(0).unwrap().params;
    assert_eq!(p.contact.model, wheeltrack::params::ContactModel::Hertz);
    assert_eq!(p.contact.springs, 81);
    let p = s.scenario(11).unwrap().params;
    assert_eq!(p.contact.model, wheeltrack::params::ContactModel::Winkler);
    assert_eq!(p.track.railpad_stiffness, 1e9);
    assert_eq!(s.describe(&s.values(2)), "contact.model = hertz, track.railpad_stiffness = 316227766.017, contact.springs = 81");
}

#[test]
fn bad_axes_are_one_error_naming_the_axis() {
    let axis = |body: &str| format!("{BASE}\n[[axes]]\n{body}\n");
    let e = error(&axis("name = \"track.railpad_stiff\"\nvalues = [1e8]"));
    assert!(e.contains("axis track.railpad_stiff") && e.contains("unknown field `railpad_stiff`"), "{e}");
    let e = error(&axis("name = \"speed_kmh\"\nvalues = []"));
    assert!(e.contains("axis 1 (speed_kmh)") && e.contains("at least one value"), "{e}");
    let e = error(&axis("name = \"wheel1.flats[1].depth\"\nvalues = [1e-3, 0.5]"));
    assert!(e.contains("axis wheel1.flats[1].depth = 0.5") && e.contains("wheel[1].flat[1].depth"), "{e}");
    let e = error(&axis("name = \"wheel1.flats[2].depth\"\nvalues = [1e-3]"));
    assert!(e.contains("axis wheel1.flats[2].depth") && e.contains("has 1 entry"), "{e}");
    let e = error(&axis("name = \"speed_kmh\"\nvalues = [100, 900]"));
    assert!(e.contains("axis speed_kmh = 900") && e.contains("[0, 540]"), "{e}");
    let e = error(&axis("name = \"speed_kmh\"\ndistribution = { law = \"uniform\", low = 40, high = 80 }"));
    assert!(e.contains("axis 1 (speed_kmh)") && e.contains("random sweep"), "{e}");
    let e = error(&axis("name = \"speed_kmh\"\nvalues = [40]\nrange = { start = 1, stop = 2, count = 2 }"));
    assert!(e.contains("exactly one of"), "{e}");
    let e = error(&axis("name = \"speed kmh\"\nvalues = [40]"));
    assert!(e.contains("not a dotted scenario key"), "{e}");
    let e = error(BASE);
    assert!(e.contains("no axes"), "{e}");
    let e = error("[[axes]]\nname = \"speed_kmh\"\nvalues = [40]\n");
    assert!(e.contains("no base scenario"), "{e}");
    // A combination out of range is named by its point and all its values.
    let e = error(&format!(
        "{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [120, 500]\n[[axes]]\nname = \"duration\"\nvalues = [0.02, 0.1]\n"
    ));
    assert!(e.contains("point 3 (speed_kmh = 500, duration = 0.1)") && e.contains("duration"), "{e}");
    // A random axis with a law that has no spread.
    let e = error(&format!("samples = 10\n{BASE}\n[[axes]]\nname = \"speed_kmh\"\ndistribution = {{ law = \"normal\", mean = 100, std = 0 }}\n"));
    assert!(e.contains("axis 1 (speed_kmh)") && e.contains("std = 0 > 0"), "{e}");
    // Values drawn out of range: a normal law reaching negative depths.
    let e = error(&format!(
        "samples = 200\n{BASE}\n[[axes]]\nname = \"wheel1.flats[1].depth\"\ndistribution = {{ law = \"normal\", mean = 1e-3, std = 1e-3 }}\n"
    ));
    assert!(e.contains("wheel1.flats[1].depth = -") && e.contains("wheel[1].flat[1].depth"), "{e}");
    // Sizes and spans the numbers cannot hold: refused before anything is built
    // (a count of 2^62 panicked allocating its values).
    let e = error(&axis("name = \"speed_kmh\"\nrange = { start = 40, stop = 200, count = 4611686018427387904 }"));
    assert!(e.contains("axis 1 (speed_kmh)") && e.contains("at most 10000000 values"), "{e}");
    let e = error(&axis("name = \"speed_kmh\"\nrange = { start = 40, stop = 200, count = 1 }"));
    assert!(e.contains("range.count = 1") && e.contains("differ"), "{e}");
    let e = error(&axis("name = \"track.railpad_stiffness\"\nrange = { start = -1e308, stop = 1e308, count = 3 }"));
    assert!(e.contains("too far apart"), "{e}");
    let e = error(&axis("name = \"track.railpad_stiffness\"\nrange = { start = 1e-308, stop = 1e308, count = 3, scale = \"log\" }"));
    assert!(e.contains("too far apart"), "{e}");
    for law in ["{ law = \"uniform\", low = -1e308, high = 1e308 }", "{ law = \"normal\", mean = 1e308, std = 1e307 }", "{ law = \"log_normal\", median = 1e300, sigma = 10 }"] {
        let e = error(&format!("samples = 10\n{BASE}\n[[axes]]\nname = \"speed_kmh\"\ndistribution = {law}\n"));
        assert!(e.contains("axis 1 (speed_kmh)") && e.contains("finite"), "{law}: {e}");
    }
}

#[test]
fn random_sweeps_are_seeded_latin_hypercubes() {
    let text = |seed: u64| {
        format!(
            "samples = 40\nseed = {seed}\n{BASE}\n[[axes]]\nname = \"wheel1.flats[1].depth\"\ndistribution = {{ law = \"log_normal\", median = 1e-3, sigma = 0.5 }}\n[[axes]]\nname = \"wheel1.flats[1].position_deg\"\ndistribution = {{ law = \"uniform\", low = 0, high = 360 }}\n"
        )
    };
    let a = parse(&text(5)).unwrap();
    let b = parse(&text(5)).unwrap();
    let c = parse(&text(6)).unwrap();
    assert_eq!(a.len(), 40);
    let all = |s: &Sweep| (0..s.len()).map(|i| s.describe(&s.values(i))).collect::<Vec<_>>();
    assert_eq!(all(&a), all(&b));
    assert_ne!(all(&a), all(&c));
    // Latin hypercube: one position in each 9° stratum.
    let mut strata: Vec<usize> = (0..40)
        .map(|i| match a.values(i)[1] {
            toml::Value::Float(x) => (x / 9.0) as usize,
            _ => unreachable!(),
        })
        .collect();
    strata.sort_unstable();
    assert_eq!(strata, (0..40).collect::<Vec<_>>());
}

fn sweep_file(dir: &Path, name: &str, text: &str) -> PathBuf {
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, text).unwrap();
    path
}

fn run(args: &[&str]) -> std::process::Output {
    Command::new(BIN).args(args).output().unwrap()
}

#[test]
fn the_table_does_not_depend_on_jobs_bit_for_bit() {
    let dir = temp_dir("jobs");
    let file = sweep_file(
        &dir,
        "jobs",
        &format!("name = \"jobs\"\n{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [80, 100, 120]\n[[axes]]\nname = \"wheel1.flats[1].depth\"\nvalues = [5e-4, 1e-3, 2e-3]\n"),
    );
    let mut tables = Vec::new();
    for jobs in ["1", "2", "3"] {
        let out = dir.join(format!("out{jobs}"));
        let o = run(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", jobs]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        tables.push(std::fs::read_to_string(out.join("jobs.csv")).unwrap());
        assert!(out.join("jobs.svg").is_file());
    }
    assert_eq!(tables[0], tables[1]);
    assert_eq!(tables[0], tables[2]);
    let lines: Vec<&str> = tables[0].lines().collect();
    assert_eq!(lines.len(), 10);
    assert!(lines[0].starts_with("point,speed_kmh,wheel1.flats[1].depth,status,wheel[1].peak_force_ratio,"), "{}", lines[0]);
    assert!(lines[0].ends_with("wheel[2].impact_max,wheel[2].peak_acceleration,error"), "{}", lines[0]);
    assert!(lines[1].starts_with("0,80,5e-4,ok,"), "{}", lines[1]);
    // Each point's metrics are those of the same scenario run by `wheeltrack simulate`.
    let sweep = Sweep::load(&file).unwrap();
    let scenario = sweep.scenario(4).unwrap();
    let m = wheeltrack::sweep::run::run_point(&scenario, None).unwrap();
    let report = wheeltrack::report::simulate(&scenario, "point", &dir.join("simulate"), &mut |_| Ok(())).unwrap();
    assert_eq!(m[0].summary, report.runs[0].wheels[0]);
    // The impact statistics are those of the run's list of impacts (open passages at the end included), bit for bit.
    for (c, metrics) in m.iter().enumerate() {
        let listed = report.runs[0].impacts.iter().filter(|i| i.wheel == c + 1).map(|i| i.peak_force_ratio);
        assert_eq!(metrics.impacts, wheeltrack::impacts::ImpactStatistics::of(listed), "wheel {}", c + 1);
    }
    assert!(m[0].impacts.count >= 1, "the 1 mm CRF at 100 km/h makes impacts");
    let cells: Vec<&str> = lines[5].split(',').collect();
    assert_eq!(cells[4].parse::<f64>().unwrap(), m[0].summary.peak_force_ratio);
    // The peak axle-box acceleration, last of the wheel's columns: the largest
    // |wheel[1].acceleration| of the output samples.
    let column = lines[0].split(',').position(|c| c == "wheel[1].peak_acceleration").unwrap();
    assert_eq!(column, 4 + wheeltrack::sweep::run::WHEEL_COLUMNS.len() - 1);
    assert_eq!(cells[column].parse::<f64>().unwrap(), m[0].summary.peak_acceleration);
    assert!(m[0].summary.peak_acceleration > 10.0, "the impacts shake the axle box: {}", m[0].summary.peak_acceleration);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_failing_point_is_a_row_with_its_error_and_the_sweep_goes_on() {
    let dir = temp_dir("failing");
    // A 3 mm CRF at 40 km/h overruns an explicit 0.04 m bedding: that point fails at run time.
    let file = sweep_file(
        &dir,
        "failing",
        r#"
name = "failing"
[base]
duration = 0.03
speed_kmh = 40
[base.contact]
bedding_half_length = 0.04
[[base.wheel1.flats]]
type = "completely_rounded"
depth = 1e-3
position_deg = 10
[[axes]]
name = "wheel1.flats[1].depth"
values = [1e-3, 3e-3, 5e-4]
"#,
    );
    let out = dir.join("out");
    let o = run(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "2"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(101), "{stderr}");
    assert!(stderr.contains("1 of 3 points failed") && stderr.contains("point 1 (wheel1.flats[1].depth = 3e-3)"), "{stderr}");
    let table = std::fs::read_to_string(out.join("failing.csv")).unwrap();
    let rows: Vec<&str> = table.lines().collect();
    assert_eq!(rows.len(), 4);
    assert!(rows[1].starts_with("0,1e-3,ok,"));
    assert!(rows[2].starts_with("1,3e-3,failed,"), "{}", rows[2]);
    assert!(rows[2].contains("bedding_half_length"), "{}", rows[2]);
    assert!(rows[3].starts_with("2,5e-4,ok,"));
    // With the histories: the failed point leaves none, the others whole.
    let kept = dir.join("kept");
    let o = run(&["sweep", file.to_str().unwrap(), "--out", kept.to_str().unwrap(), "--jobs", "2", "--keep-histories"]);
    assert_eq!(o.status.code(), Some(101));
    let histories = kept.join("failing-histories");
    assert!(!histories.join("point-1.csv").exists(), "the failed point's partial history is removed");
    for i in [0, 2] {
        assert_eq!(std::fs::read_to_string(histories.join(format!("point-{i}.csv"))).unwrap().lines().count(), 1 + 301, "point {i}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_sweep_runs_nothing_and_writes_nothing() {
    let dir = temp_dir("bad");
    let file = sweep_file(&dir, "bad", &format!("{BASE}\n[[axes]]\nname = \"track.no_such_key\"\nvalues = [1]\n"));
    let out = dir.join("out");
    let o = run(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.starts_with("error: ") && stderr.contains("axis track.no_such_key"), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn print_points_gives_fmi_start_values() {
    let dir = temp_dir("points");
    let file = sweep_file(
        &dir,
        "points",
        &format!("{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [90]\n[[axes]]\nname = \"contact.model\"\nvalues = [\"hertz\"]\n[[axes]]\nname = \"impacts.threshold\"\nvalues = [2.5]\n"),
    );
    let o = run(&["sweep", file.to_str().unwrap(), "--print-points"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json = String::from_utf8(o.stdout).unwrap();
    assert!(json.contains("\"axes\":[\"90\",\"hertz\",\"2.5\"]"), "{json}");
    // The impact columns' threshold reaches the FMU too.
    assert!(json.contains("\"impacts.threshold\":2.5"), "{json}");
    assert!(json.contains("\"speed\":25}"), "{json}");
    assert!(json.contains("\"contact.model\":0"), "{json}");
    assert!(json.contains("\"wheel[1].flat[1].type\":3"), "{json}");
    assert!(json.contains(&format!("\"wheel[1].flat[1].position\":{}", 10f64.to_radians())), "{json}");
    assert!(json.contains("\"stop_time\":0.02,\"output_step\":1e-4,\"outputs\":200"), "{json}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_shipped_sweeps_load() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweeps");
    let s = Sweep::load(&root.join("speed_depth.toml")).unwrap();
    assert_eq!((s.axes[0].len(), s.axes[1].len(), s.len()), (17, 9, 153));
    let d = Sweep::load(&root.join("detector_threshold.toml")).unwrap();
    assert_eq!(d.len(), 1000);
    assert_eq!(d.threshold, 3.0);
}

#[test]
fn the_figure_fits_the_design() {
    let dir = temp_dir("figures");
    // A random sweep: histogram and CDF with the exceedance share.
    let random = sweep_file(
        &dir,
        "random",
        &format!("name = \"random\"\nsamples = 12\n{BASE}\n[[axes]]\nname = \"wheel1.flats[1].depth\"\ndistribution = {{ law = \"uniform\", low = 1e-4, high = 2e-3 }}\n"),
    );
    // One axis: lines.
    let line = sweep_file(&dir, "line", &format!("name = \"line\"\n{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [60, 120]\n"));
    // Two numeric axes: a heat map with contours.
    let heat = sweep_file(
        &dir,
        "heat",
        &format!("name = \"heat\"\n{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [60, 120]\n[[axes]]\nname = \"wheel1.flats[1].depth\"\nvalues = [5e-4, 2e-3]\n"),
    );
    let out = dir.join("out");
    for (file, name, text) in [(&random, "random", "empirical CDF; share above 3 P_w"), (&line, "line", "largest peak"), (&heat, "heat", "contours labelled")] {
        let o = run(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap()]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let svg = std::fs::read_to_string(out.join(format!("{name}.svg"))).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains(text), "{name}: no {text:?}");
    }
    let stdout = String::from_utf8(run(&["sweep", random.to_str().unwrap(), "--out", out.to_str().unwrap()]).stdout).unwrap();
    assert!(stdout.contains("largest peak F/P_w above 3: ") && stdout.contains(" of 12 points ("), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// SIGINT while the points run: exit 130 and no table (not even the
/// hidden temporary one), so no partial table passes for a complete one.
#[cfg(unix)]
#[test]
fn an_interrupted_sweep_leaves_no_table() {
    let dir = temp_dir("interrupted");
    let file = sweep_file(
        &dir,
        "long",
        &format!("name = \"long\"\nsamples = 100000\n{BASE}\n[[axes]]\nname = \"wheel1.flats[1].depth\"\ndistribution = {{ law = \"uniform\", low = 1e-4, high = 2e-3 }}\n"),
    );
    let out = dir.join("out");
    let child = Command::new(BIN)
        .args(["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "2"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    // Wait for the points to be running: the temporary table exists.
    while !std::fs::read_dir(&out).is_ok_and(|mut d| d.any(|e| e.is_ok_and(|e| e.file_name().to_string_lossy().starts_with(".long.csv.tmp")))) {
        assert!(started.elapsed().as_secs() < 120, "the sweep did not start");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let pid = libc::pid_t::try_from(child.id()).unwrap();
    // SAFETY: kill(2) with the pid of our own child, still running (not yet waited for).
    assert_eq!(unsafe { libc::kill(pid, libc::SIGINT) }, 0);
    let o = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("interrupted by SIGINT"), "{stderr}");
    let left: Vec<String> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    assert!(left.is_empty(), "left {left:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_points_are_checked_in_parallel_and_the_error_is_the_first_failing_point_s() {
    let dir = temp_dir("first-failure");
    // 40 speeds x 2 durations: every point of 0.1 s from 190 km/h on runs off the 9 m rail (31 points fail).
    let speeds: Vec<String> = (0..40).map(|k| (100 + 10 * k).to_string()).collect();
    let file = dir.join("many.toml");
    std::fs::write(
        &file,
        format!("{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [{}]\n[[axes]]\nname = \"duration\"\nvalues = [0.02, 0.1]\n", speeds.join(", ")),
    )
    .unwrap();
    let serial = Sweep::load_with_jobs(&file, 1).expect_err("refused").to_string();
    eprintln!("{serial}");
    assert!(serial.contains("point ") && serial.contains("duration = 0.1"), "{serial}");
    for _ in 0..10 {
        assert_eq!(Sweep::load_with_jobs(&file, 2).expect_err("refused").to_string(), serial);
        assert_eq!(Sweep::load_with_jobs(&file, 3).expect_err("refused").to_string(), serial);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Profile files an axis or the base names are relative to the sweep file
/// (or the base scenario), wherever the sweep runs from; the points the Dask
/// driver reads refuse them by name rather than run a smooth rail.
#[test]
fn profile_files_are_relative_to_the_sweep_and_refused_by_print_points() {
    let dir = temp_dir("files");
    for (name, dip) in [("flat.csv", 0.0), ("wavy.csv", 2e-4)] {
        let mut text = String::from("position_m,dip_m\n");
        for j in 0..=400 {
            let x = j as f64 * 0.02;
            text.push_str(&format!("{x},{}\n", dip * (2.0 * std::f64::consts::PI * x / 0.5).sin()));
        }
        std::fs::write(dir.join(name), text).unwrap();
    }
    let file = sweep_file(
        &dir,
        "files",
        &format!("name = \"files\"\n{BASE}\n[[axes]]\nname = \"track.irregularity.file\"\nvalues = [\"flat.csv\", \"wavy.csv\"]\n"),
    );
    // Run from another directory: the names still resolve against the sweep file.
    let out = dir.join("out");
    let o = Command::new(BIN).current_dir(std::env::temp_dir()).args(["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap()]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let table = std::fs::read_to_string(out.join("files.csv")).unwrap();
    let rows: Vec<Vec<&str>> = table.lines().skip(1).map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 2);
    // The table keeps the names as written.
    assert_eq!((rows[0][1], rows[0][2], rows[1][1], rows[1][2]), ("flat.csv", "ok", "wavy.csv", "ok"), "{table}");
    let ratio = |row: usize| rows[row - 1][3].parse::<f64>().unwrap();
    assert!((ratio(1) - ratio(2)).abs() > 1e-3, "the two rails give different peaks: {table}");
    let o = Command::new(BIN).current_dir(std::env::temp_dir()).args(["sweep", file.to_str().unwrap(), "--print-points"]).output().unwrap();
    assert!(!o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("track.irregularity.file") && e.contains("wheeltrack sweep"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A range of whole numbers runs over an integer parameter (the rail's seed).
#[test]
fn a_range_of_whole_numbers_sweeps_an_integer_parameter() {
    let sweep = parse(&format!(
        "{BASE}\n[base.track.irregularity]\nspectrum = \"iso3095\"\nlength = 20\n[[axes]]\nname = \"track.irregularity.seed\"\nrange = {{start = 1, stop = 4, count = 4}}\n"
    ))
    .unwrap();
    let seeds: Vec<Option<u64>> = (0..4).map(|i| sweep.scenario(i).unwrap().params.track.irregularity.unwrap().seed).collect();
    assert_eq!(seeds, [Some(1), Some(2), Some(3), Some(4)]);
    // A fractional step stays real: an integer parameter refuses it by name.
    let e = error(&format!("{BASE}\n[[axes]]\nname = \"vehicle.cars\"\nrange = {{start = 1, stop = 2, count = 3}}\n"));
    assert!(e.contains("vehicle.cars"), "{e}");
}

/// A sweep file that is not valid TOML: one line naming the file and the
/// line (as `simulate` reports a scenario's), not toml's multi-line
/// excerpt with its caret art.
#[test]
fn a_toml_error_is_one_line_with_its_line_number() {
    let dir = temp_dir("toml-error");
    let file = sweep_file(&dir, "broken", "name = \"broken\"\n[base]\nduration = 0.01\n[[axes]]\nname = \"speed_kmh\"\nvalues = [1, \n");
    let o = run(&["sweep", file.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&o.stderr);
    let lines: Vec<&str> = stderr.lines().collect();
    assert_eq!(lines.len(), 1, "{stderr}");
    assert!(lines[0].starts_with("error: ") && lines[0].contains("broken.toml: line 7, column 1 (in [[axes]])"), "{stderr}");
    assert!(!lines[0].contains('^') && !lines[0].contains(" | "), "no caret art: {stderr}");
    assert!(!dir.join("out").exists());
}

/// List entries in axis names count from 1, as the scenario loader's
/// messages (`wheel1.flats[1]`) and the FMU's names (`wheel[1].flat[1]`):
/// `[1]` is the base's first `[[wheel1.flats]]`, `[0]` is refused.
#[test]
fn axis_list_indices_count_from_1_like_every_message() {
    let two = format!("{BASE}[[base.wheel1.flats]]\ntype = \"new\"\ndepth = 2e-4\nposition_deg = 200\n");
    let s = parse(&format!("{two}\n[[axes]]\nname = \"wheel1.flats[2].depth\"\nvalues = [3e-4]\n")).unwrap();
    let p = s.scenario(0).unwrap().params;
    assert_eq!((p.wheels[0].flats[0].depth, p.wheels[0].flats[1].depth), (1e-3, 3e-4), "[2] is the second flat");
    let e = error(&format!("{two}\n[[axes]]\nname = \"wheel1.flats[0].depth\"\nvalues = [3e-4]\n"));
    assert!(e.contains("axis wheel1.flats[0].depth") && e.contains("count from 1") && e.contains("no wheel1.flats[0]"), "{e}");
    let e = error(&format!("{two}\n[[axes]]\nname = \"wheel1.flats[3].depth\"\nvalues = [3e-4]\n"));
    assert!(e.contains("has 2 entries (counted from 1), so there is no wheel1.flats[3]"), "{e}");
    // The axis's entry and the loader's name for it are the same flat.
    let e = error(&format!("{two}\n[[axes]]\nname = \"wheel1.flats[2].depth\"\nvalues = [-1e-3]\n"));
    assert!(e.contains("axis wheel1.flats[2].depth = -1e-3") && e.contains("wheel[1].flat[2].depth"), "{e}");
}

/// The heat map's axes and colour bar say what and in which unit
/// (`wheel1.flats[1].depth (m)`, `speed_kmh (km/h)`, `peak F/P_w (-)`),
/// with ticks of 3 significant digits, not every digit of a range step.
#[test]
fn the_figure_labels_its_axes_with_names_and_units() {
    let dir = temp_dir("labels");
    let file = sweep_file(
        &dir,
        "labels",
        &format!("name = \"labels\"\n{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [100, 120]\n[[axes]]\nname = \"wheel1.flats[1].depth\"\nrange = {{ start = 1e-4, stop = 3e-3, count = 9 }}\n"),
    );
    let o = run(&["sweep", file.to_str().unwrap(), "--out", dir.join("out").to_str().unwrap()]);
    assert!(o.status.code() != Some(1), "{}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.join("out/labels.svg")).unwrap();
    for text in ["speed_kmh (km/h)", "wheel1.flats[1].depth (m)", "peak F/P_w (-)"] {
        assert!(svg.contains(text), "no {text:?} in the figure");
    }
    // The SVG writes each text on a line of its own: 4.625e-4 as 4.63e-4.
    for tick in ["1e-4", "4.63e-4", "3e-3"] {
        assert!(svg.lines().any(|l| l.trim() == tick), "no tick {tick}");
    }
    for long in ["0.0026375", "2.6375e-3", "4.625e-4"] {
        assert!(!svg.contains(long), "tick {long} not rounded");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A sweep whose `count` points all fail at 3 ms (a 3 mm CRF overrunning
/// an explicit 0.04 m bedding).
fn all_failing(count: usize) -> String {
    format!(
        r#"
name = "allfail"
[base]
duration = 0.01
speed_kmh = 40
[base.contact]
bedding_half_length = 0.04
[[base.wheel1.flats]]
type = "completely_rounded"
depth = 3e-3
position_deg = 1
[[axes]]
name = "wheel1.flats[1].position_deg"
range = {{ start = 1, stop = 3, count = {count} }}
"#
    )
}

/// Issue 34: the exit status is 100 + the failed points, capped at 200
/// (docs/sweeps.md), at the cap's both sides; a sweep whose every point failed still writes its whole
/// table (every row failed) and its figure, and lists the first failures.
#[test]
fn the_exit_status_counts_failed_points_up_to_200_and_all_failed_still_writes_the_table() {
    let dir = temp_dir("allfail");
    for (count, status) in [(3usize, 103), (99, 199), (100, 200), (101, 200), (205, 200)] {
        let file = sweep_file(&dir, &format!("allfail{count}"), &all_failing(count));
        let out = dir.join(format!("out{count}"));
        let o = run(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "2"]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(status), "{count} failed points: {stderr}");
        assert!(stderr.contains(&format!("{count} of {count} points failed")), "{stderr}");
        assert!(stderr.contains("point 0 (wheel1.flats[1].position_deg = 1)") && stderr.contains("bedding_half_length"), "{stderr}");
        if count > 5 {
            assert!(stderr.contains(&format!("… and {} more", count - 5)), "{stderr}");
        }
        let table = std::fs::read_to_string(out.join("allfail.csv")).unwrap();
        let rows: Vec<&str> = table.lines().skip(1).collect();
        assert_eq!(rows.len(), count);
        assert!(rows.iter().enumerate().all(|(i, r)| r.starts_with(&format!("{i},")) && r.contains(",failed,")), "{table}");
        assert!(out.join("allfail.svg").is_file());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--jobs 0` is refused before anything runs, naming the option (exit 1).
#[test]
fn jobs_0_is_refused_and_nothing_is_written() {
    let dir = temp_dir("jobs0");
    let file = sweep_file(&dir, "jobs0", &format!("name = \"jobs0\"\n{BASE}\n[[axes]]\nname = \"speed_kmh\"\nvalues = [80, 100]\n"));
    let out = dir.join("out");
    let o = run(&["sweep", file.to_str().unwrap(), "--out", out.to_str().unwrap(), "--jobs", "0"]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{stderr}");
    assert_eq!(stderr.trim(), "error: invalid parameter --jobs = 0: allowed at least 1 thread");
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// The rail's beam as a sweep axis (issue 31): each point's parameters carry
/// the beam, the Timoshenko points run and their peaks are the native
/// simulation's; a beam that does not exist is refused naming the axis.
#[test]
fn the_rail_beam_is_an_axis() {
    let s = parse(&format!("{BASE}\n[[axes]]\nname = \"track.rail_beam\"\nvalues = [\"euler_bernoulli\", \"timoshenko\"]\n")).unwrap();
    let beams: Vec<_> = (0..2).map(|i| s.scenario(i).unwrap().params.track.rail_beam).collect();
    assert_eq!(beams, [wheeltrack::params::RailBeam::EulerBernoulli, wheeltrack::params::RailBeam::Timoshenko]);
    let scenario = s.scenario(1).unwrap();
    let m = wheeltrack::sweep::run::run_point(&scenario, None).unwrap();
    let mut sim = wheeltrack::Simulation::new(scenario.params.clone()).unwrap();
    wheeltrack::Driver::step_to(&mut sim, scenario.duration).unwrap();
    assert_eq!(m[0].summary.peak_force_ratio, wheeltrack::Driver::outputs(&sim).wheels[0].peak_force_ratio, "the point is the native run");
    let e = error(&format!("{BASE}\n[[axes]]\nname = \"track.rail_beam\"\nvalues = [\"bernoulli\"]\n"));
    assert!(e.contains("track.rail_beam"), "{e}");
}

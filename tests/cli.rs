//! The `wheeltrack simulate` command, run as the built binary: the files it
//! writes (CSV columns, rows, time column; SVG), the summary it prints, and
//! that every bad input ends with one message, a non-zero exit code and no
//! files left in the output directory.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use wheeltrack::output_variables;
use wheeltrack::outputs::{acceleration_output_variables, all_output_variables, velocity_output_variables};

const BIN: &str = env!("CARGO_BIN_EXE_wheeltrack");

/// The header of an impacts file.
const IMPACT_HEADER: &str = "wheel,time,distance,position,bay_fraction,peak_force,peak_force_ratio,loss_duration";

/// A fresh, empty directory for one test.
fn fresh_dir(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli-tests").join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn simulate(scenario: &Path, out: &Path) -> Output {
    Command::new(BIN).arg("simulate").arg(scenario).arg("--out").arg(out).output().unwrap()
}

fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect();
    v.sort();
    v
}

/// Two short runs at 120 km/h: a round front wheel and one with a 1 mm CRF
/// that reaches the rail after 0.12 m and has passed it after 0.17 m.
const SHORT: &str = r#"
name = "short"
title = "Short test: round wheel and a 1 mm CRF"
duration = 0.006
output_step = 1e-4
speed_kmh = 120

[[variants]]
label = "round"

[[variants]]
label = "1 mm flat"
[[variants.wheel1.flats]]
type = "completely_rounded"
depth = 1e-3
length = 0.095
position_deg = 15
"#;

struct Csv {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

fn read_csv(path: &Path) -> Csv {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap_or_else(|e| panic!("{v}: {e}"))).collect::<Vec<f64>>())
        .collect();
    Csv { header, rows }
}

impl Csv {
    fn column(&self, name: &str) -> Vec<f64> {
        let i = self.header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name}"));
        self.rows.iter().map(|r| r[i]).collect()
    }
}

/// The peak force ratio the summary prints for `label`, wheel `wheel`.
fn printed_peak(stdout: &str, label: &str, wheel: usize) -> f64 {
    let line = stdout
        .lines()
        .find(|l| l.starts_with(label) && l[label.len()..].split_whitespace().next() == Some(&wheel.to_string()))
        .unwrap_or_else(|| panic!("no summary row for {label}, wheel {wheel} in\n{stdout}"));
    line[label.len()..].split_whitespace().nth(1).unwrap().parse().unwrap()
}

#[test]
fn simulate_writes_csv_svg_and_summary() {
    let dir = fresh_dir("short");
    let scenario = dir.join("short.toml");
    std::fs::write(&scenario, SHORT).unwrap();
    let out = dir.join("results");
    let o = simulate(&scenario, &out);
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "stdout:\n{stdout}\nstderr:\n{stderr}");
    assert!(stderr.is_empty(), "no progress bar or messages when not on a terminal: {stderr}");
    assert_eq!(
        entries(&out),
        ["short-1-mm-flat-impacts.csv", "short-1-mm-flat.csv", "short-round-impacts.csv", "short-round.csv", "short.svg"],
        "no temporary files left"
    );

    let expected_header: Vec<String> =
        std::iter::once("time".to_string()).chain(all_output_variables(2, 0).map(|v| v.name.to_string())).collect();
    let mut peaks = Vec::new();
    for file in ["short-round.csv", "short-1-mm-flat.csv"] {
        let csv = read_csv(&out.join(file));
        assert_eq!(csv.header, expected_header, "{file}");
        assert_eq!(csv.rows.len(), 61, "{file}: t = 0, 1e-4, …, 6e-3");
        for (k, r) in csv.rows.iter().enumerate() {
            assert_eq!(r.len(), expected_header.len());
            assert_eq!(r[0], k as f64 * 1e-4, "{file}: time column exactly k·output_step");
            assert!(r.iter().all(|v| v.is_finite()));
        }
        for flag in ["wheel[1].in_contact", "wheel[2].in_contact"] {
            assert!(csv.column(flag).iter().all(|&v| v == 0.0 || v == 1.0));
        }
        // Distance travelled at 120 km/h: x_c = 3.7 m + v·t.
        let x = csv.column("wheel[1].position");
        for (k, x) in x.iter().enumerate() {
            assert!((x - (3.7 + 120.0 / 3.6 * k as f64 * 1e-4)).abs() < 1e-9);
        }
        // At rest at t = 0: both wheels carry their static load.
        assert!((csv.column("wheel[1].force_ratio")[0] - 1.0).abs() < 1e-6);
        assert!((csv.column("wheel[2].force_ratio")[0] - 1.0).abs() < 1e-6);
        let ratio = csv.column("wheel[1].force_ratio");
        let sampled = ratio.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        // The printed peak is the model's (located inside the steps): the
        // last value of the CSV's running peak, never below a sample.
        let peak = *csv.column("wheel[1].peak_force_ratio").last().unwrap();
        let label = if file.contains("round") { "round" } else { "1 mm flat" };
        assert!((printed_peak(&stdout, label, 1) - peak).abs() < 1e-4, "{label}: {peak}\n{stdout}");
        assert!(peak >= sampled, "{label}: peak {peak} below the largest sample {sampled}");
        peaks.push((peak, csv.column("wheel[1].in_contact")));
    }
    // A round wheel stays near its static load; the flat's impact is far above it,
    // after a loss of contact.
    assert!((peaks[0].0 - 1.0).abs() < 0.05, "round wheel peak {}", peaks[0].0);
    assert!(peaks[0].1.iter().all(|&c| c == 1.0));
    assert!(peaks[1].0 > 2.0, "flat impact {}", peaks[1].0);
    assert!(peaks[1].1.contains(&0.0));
    assert!(stdout.contains("peak F/Pw") && stdout.contains("losses") && stdout.contains("max z_r (mm)"), "{stdout}");

    let svg = std::fs::read_to_string(out.join("short.svg")).unwrap();
    assert!(svg.trim_start().starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "an SVG document");
    assert!(svg.matches("<polyline").count() >= 6, "two runs in three panels");
    for text in ["round", "1 mm flat", "distance travelled s (m)", "F_c / P_w (-)", "z_r (mm)", "Short test"] {
        assert!(svg.contains(text), "the SVG shows {text:?}");
    }
}

#[test]
fn the_moving_force_has_no_wheel_2_columns() {
    let dir = fresh_dir("moving-force");
    let scenario = dir.join("force.toml");
    std::fs::write(&scenario, "duration = 0.002\nspeed = 10\n[vehicle]\nmodel = \"moving_force\"\n").unwrap();
    let o = simulate(&scenario, &dir.join("out"));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(entries(&dir.join("out")), ["force-impacts.csv", "force.csv", "force.svg"]);
    // The moving force has no wheel and so no impacts: the header alone.
    let impacts = std::fs::read_to_string(dir.join("out/force-impacts.csv")).unwrap();
    assert_eq!(impacts, format!("{IMPACT_HEADER}\n"));
    let csv = read_csv(&dir.join("out/force.csv"));
    let expected: Vec<String> = std::iter::once("time".to_string())
        .chain(all_output_variables(1, 0).map(|v| v.name.to_string()))
        .collect();
    assert_eq!(csv.header, expected);
    assert_eq!(csv.rows.len(), 21);
    // The moving force is the static 250 kN load at every instant.
    assert!(csv.column("wheel[1].contact_force").iter().all(|&f| f == 250e3));
    let svg = std::fs::read_to_string(dir.join("out/force.svg")).unwrap();
    assert!(!svg.contains("wheel 2"), "no wheel 2 panel for the moving force");
}

/// Runs a bad scenario into an existing empty directory and into a missing
/// one; both times: exit code ≠ 0, one line on stderr naming the file and
/// containing every `needle`, and nothing left behind.
fn fails_cleanly(name: &str, text: &str, needles: &[&str]) {
    let dir = fresh_dir(name);
    let scenario = dir.join(format!("{name}.toml"));
    std::fs::write(&scenario, text).unwrap();
    let existing = dir.join("existing");
    std::fs::create_dir(&existing).unwrap();
    let missing = dir.join("missing");
    for out in [&existing, &missing] {
        let o = simulate(&scenario, out);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success(), "{name}: must fail");
        assert_ne!(o.status.code(), Some(0));
        let lines: Vec<&str> = stderr.lines().collect();
        assert_eq!(lines.len(), 1, "{name}: one message, got:\n{stderr}");
        assert!(lines[0].starts_with("error: ") && lines[0].contains(&format!("{name}.toml")), "{name}: {stderr}");
        for n in needles {
            assert!(lines[0].contains(n), "{name}: {n:?} not in {stderr}");
        }
        assert!(!lines[0].contains("panicked"), "{stderr}");
    }
    assert!(entries(&existing).is_empty(), "{name}: files left: {:?}", entries(&existing));
    assert!(!missing.exists(), "{name}: created output directory left behind");
}

#[test]
fn an_unknown_key_fails_cleanly() {
    fails_cleanly(
        "unknown-key",
        "duration = 0.005\n[contact]\nmodel = \"winkler\"\nbedding_halflength = 0.04\n",
        &["`bedding_halflength`", "line 4", "[contact]"],
    );
}

#[test]
fn a_negative_flat_depth_fails_cleanly() {
    fails_cleanly(
        "negative-depth",
        "duration = 0.005\n[[wheel1.flats]]\ntype = \"new\"\ndepth = -1e-3\nposition_deg = 90\n",
        &["line 4: invalid parameter wheel[1].flat[1].depth = -0.001", "(0, R/4"],
    );
}

#[test]
fn a_flat_longer_than_the_wheel_fails_cleanly() {
    fails_cleanly(
        "long-flat",
        "duration = 0.005\n[[wheel1.flats]]\ntype = \"completely_rounded\"\ndepth = 1e-3\nlength = 3.0\nposition_deg = 90\n",
        &["wheel[1].flat[1].length = 3", "circumference"],
    );
}

#[test]
fn a_negative_speed_fails_cleanly() {
    fails_cleanly("negative-speed", "duration = 0.005\nspeed = -5\n", &["speed = -5", "[0, 150] m/s"]);
}

#[test]
fn running_off_the_rail_fails_cleanly() {
    fails_cleanly("off-the-rail", "duration = 0.2\nspeed_kmh = 120\n", &["duration = 0.2", "speed = 33.3333 m/s"]);
}

#[test]
fn a_bedding_too_short_at_rest_fails_cleanly() {
    fails_cleanly(
        "short-bedding",
        "duration = 0.005\n[contact]\nbedding_half_length = 0.003\n",
        &["contact.bedding_half_length = 0.003 m is too short", "wheel[1]"],
    );
}

#[test]
fn a_failure_in_a_later_run_leaves_nothing_behind() {
    // A ±9.5 mm bedding holds the round wheel at rest (contact zone about
    // ±9 mm) but not the flat's impact: the second variant fails mid-run,
    // after the first one has been written.
    let text = SHORT.replace("speed_kmh = 120\n", "speed_kmh = 120\n[contact]\nbedding_half_length = 0.0095\n");
    fails_cleanly("late-failure", &text, &["variant \"1 mm flat\"", "bedding_half_length = 0.0095 m is too short", "t = 0.00"]);
}

#[test]
fn a_missing_scenario_file_fails_cleanly() {
    let dir = fresh_dir("missing-file");
    let o = simulate(&dir.join("nowhere.toml"), &dir.join("out"));
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("nowhere.toml") && stderr.contains("cannot read"), "{stderr}");
    assert!(!dir.join("out").exists());
}

#[test]
fn describe_lists_every_output() {
    let o = Command::new(BIN).arg("describe").output().unwrap();
    assert!(o.status.success());
    let stdout = String::from_utf8_lossy(&o.stdout);
    for v in output_variables().chain(acceleration_output_variables()).chain(velocity_output_variables()) {
        assert!(stdout.contains(v.name) && stdout.contains(v.description), "{}", v.name);
    }
    assert!(stdout.contains("[track]") && stdout.contains("railpad_stiffness = 120000000.0"));
}

/// Issue 9, item 8: an output beyond the stated size (2e8 values, rows ×
/// columns) is refused before anything runs, naming output_step and
/// duration. Before, 10 million rows per run were allowed: this one
/// (0.1 s every 1e-8 s: 1e7 rows × 29 columns, about 5.5 GB) ran.
#[test]
fn an_output_too_large_is_refused_before_running() {
    fails_cleanly(
        "huge-output",
        "duration = 0.1\noutput_step = 1e-8\n",
        &["output_step = 1e-8", "duration = 0.1 s", "10000001 rows", "360000036 values", "limit of 2e8 values"],
    );
}

/// Issue 9, item 8: SIGTERM or SIGINT during a long run (15 s at 1 km/h,
/// 150 001 rows) removes the hidden temporary CSV once it is being written,
/// and the process exits with 128 + the signal.
#[cfg(unix)]
#[test]
fn an_interrupted_run_leaves_no_temporary_files() {
    for (signal, code, name) in [(libc::SIGTERM, 143, "SIGTERM"), (libc::SIGINT, 130, "SIGINT")] {
        let dir = fresh_dir(&format!("interrupted-{code}"));
        let scenario = dir.join("long.toml");
        std::fs::write(&scenario, "name = \"long\"\nduration = 15\nspeed_kmh = 1\n").unwrap();
        let out = dir.join("out");
        std::fs::create_dir(&out).unwrap();
        let child = Command::new(BIN)
            .arg("simulate")
            .arg(&scenario)
            .arg("--out")
            .arg(&out)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .unwrap();
        let started = std::time::Instant::now();
        let writing = loop {
            let tmp: Vec<String> = entries(&out).into_iter().filter(|f| f.starts_with(".long.csv.tmp")).collect();
            if let Some(f) = tmp.first() {
                if std::fs::metadata(out.join(f)).is_ok_and(|m| m.len() > 100_000) {
                    break f.clone();
                }
            }
            assert!(started.elapsed().as_secs() < 120, "no temporary file appeared: {:?}", entries(&out));
            std::thread::sleep(std::time::Duration::from_millis(20));
        };
        let pid = libc::pid_t::try_from(child.id()).unwrap();
        // SAFETY: kill(2) with the pid of our own child, still running (not yet waited for).
        assert_eq!(unsafe { libc::kill(pid, signal) }, 0);
        let o = child.wait_with_output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(code), "{name}: {stderr}");
        assert!(stderr.contains(&format!("interrupted by {name}")), "{stderr}");
        assert!(entries(&out).is_empty(), "{name}: left {:?} (was writing {writing})", entries(&out));
    }
}

/// `[output] variables` (globs: `*`, `?`; brackets literal) choose the CSV
/// columns, in the table's order and each once; `[[plot.panels]]` choose
/// the SVG's panels, their captions, axis labels and scale.
const CHOSEN: &str = r#"
name = "chosen"
duration = 0.003
speed_kmh = 120

[output]
variables = ["body[1].displacement", "wheel[*].contact_force", "rail.*", "wheel[1].contact_force", "wheel[?].in_contact"]

[[plot.panels]]
variables = ["wheel[*].contact_force"]
label = "contact forces of both wheels"
y_label = "F_c (N)"

[[plot.panels]]
variables = ["rail.observed_displacement"]
scale = 1e3
y_label = "z_obs (mm)"
"#;

#[test]
fn output_variables_choose_the_csv_columns_and_plot_panels_the_figure() {
    let dir = fresh_dir("chosen");
    let scenario = dir.join("chosen.toml");
    std::fs::write(&scenario, CHOSEN).unwrap();
    let out = dir.join("out");
    let o = simulate(&scenario, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = read_csv(&out.join("chosen.csv"));
    assert_eq!(
        csv.header,
        [
            "time",
            "wheel[1].contact_force",
            "wheel[1].in_contact",
            "wheel[2].contact_force",
            "wheel[2].in_contact",
            "rail.observed_displacement",
            "body[1].displacement"
        ]
    );
    assert_eq!(csv.rows.len(), 31);
    assert!(csv.rows.iter().all(|r| r.len() == 7 && r.iter().all(|v| v.is_finite())));
    let svg = std::fs::read_to_string(out.join("chosen.svg")).unwrap();
    for text in ["contact forces of both wheels", "F_c (N)", "wheel[1].contact_force", "wheel[2].contact_force", "z_obs (mm)"] {
        assert!(svg.contains(text), "the SVG shows {text:?}");
    }
    for text in ["F_c / P_w (-)", "z_r (mm)", "contact force ratio"] {
        assert!(!svg.contains(text), "the default panels are replaced: {text:?}");
    }
}

#[test]
fn an_output_pattern_matching_nothing_fails_cleanly() {
    fails_cleanly(
        "no-such-output",
        "duration = 0.005\n[output]\nvariables = [\"wheel[*].force_ratio\", \"wheel[3].*\"]\n",
        &["output.variables", "line 3", "\"wheel[3].*\" matches no output", "wheel[2].force_ratio"],
    );
    fails_cleanly(
        "moving-force-wheel-2",
        "duration = 0.002\nspeed = 10\n[vehicle]\nmodel = \"moving_force\"\n[output]\nvariables = [\"wheel[2].contact_force\"]\n",
        &["output.variables", "\"wheel[2].contact_force\" matches no output"],
    );
    fails_cleanly(
        "no-such-panel-output",
        "duration = 0.005\n[[plot.panels]]\nvariables = [\"bogie.roll\"]\n",
        &["plot.panels[1].variables", "\"bogie.roll\" matches no output"],
    );
    fails_cleanly("empty-output", "duration = 0.005\n[output]\nvariables = []\n", &["output.variables = []"]);
    fails_cleanly("unknown-panel-key", "duration = 0.005\n[[plot.panels]]\nvariables = [\"*\"]\ncolour = \"red\"\n", &["`colour`"]);
}

/// Every CSV number is the shortest text that reads back to the same value:
/// Rust's positional `{}` unless `{:e}` is shorter, so `3.7`, `0`,
/// `66842.8875` rather than `3.7e0`, `0e0`, `6.68428875e4`.
#[test]
fn csv_numbers_are_shortest_round_trip_and_read_back_exactly() {
    let dir = fresh_dir("numbers");
    let scenario = dir.join("numbers.toml");
    std::fs::write(&scenario, "duration = 0.002\nspeed_kmh = 120\n").unwrap();
    let out = dir.join("out");
    let o = simulate(&scenario, &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(out.join("numbers.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let at = |row: usize, name: &str| rows[row][header.iter().position(|h| *h == name).unwrap()];
    assert_eq!(at(0, "time"), "0");
    assert_eq!(at(1, "time"), "1e-4");
    assert_eq!(at(0, "wheel[1].position"), "3.7", "the default start 2·l_t + 2·l");
    assert_eq!(at(0, "wheel[1].in_contact"), "1");
    let static_load = at(0, "wheel[1].contact_force");
    assert!(!static_load.contains('e') && static_load.starts_with("668"), "{static_load}");
    for row in &rows {
        for token in row {
            let v: f64 = token.parse().unwrap_or_else(|e| panic!("{token}: {e}"));
            let (positional, scientific) = (format!("{v}"), format!("{v:e}"));
            let shortest = if scientific.len() < positional.len() { scientific } else { positional };
            assert_eq!(*token, shortest, "shortest round-trip text of {v:e}");
            assert_eq!(shortest.parse::<f64>().unwrap().to_bits(), v.to_bits());
        }
    }
}

#[test]
fn sensors_add_their_columns_and_only_theirs() {
    let dir = fresh_dir("sensors");
    let scenario = dir.join("sensors.toml");
    std::fs::write(&scenario, "duration = 0.002\n[[sensors]]\nposition = 4.2\n[[sensors]]\nposition = 40.0\n").unwrap();
    let o = simulate(&scenario, &dir.join("out"));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = read_csv(&dir.join("out/sensors.csv"));
    let expected: Vec<String> = std::iter::once("time".to_string())
        .chain(output_variables().filter(|v| v.wheel <= 2).map(|v| v.name.to_string()))
        .chain((1..=2).flat_map(|k| {
            ["rail_displacement", "rail_acceleration", "railpad_force", "covered"].map(|f| format!("sensor[{k}].{f}"))
        }))
        .chain(["wheel[1]", "wheel[2]", "bogie[1]", "body[1]"].map(|p| format!("{p}.acceleration")))
        .chain(["wheel[1]", "wheel[2]"].map(|p| format!("{p}.velocity")))
        .chain((1..=2).map(|k| format!("sensor[{k}].gap_closed")))
        .collect();
    assert_eq!(csv.header, expected);
    // No voids: the sleeper under a covered sensor bears on its ballast.
    assert!(csv.column("sensor[1].gap_closed").iter().all(|&c| c == 1.0));
    // Sensor 1 stands on the rail (0, 9 m), sensor 2 beyond it: 0 and not covered.
    assert!(csv.column("sensor[1].covered").iter().all(|&c| c == 1.0));
    assert!(csv.column("sensor[1].railpad_force").iter().all(|&f| f > 10e3));
    for name in ["sensor[2].covered", "sensor[2].rail_displacement", "sensor[2].rail_acceleration", "sensor[2].railpad_force", "sensor[2].gap_closed"] {
        assert!(csv.column(name).iter().all(|&v| v == 0.0), "{name}");
    }
    // Without sensors: the columns of output_variables(), as before, then the accelerations and the velocities.
    let plain = dir.join("plain.toml");
    std::fs::write(&plain, "duration = 0.001\n").unwrap();
    assert!(simulate(&plain, &dir.join("plain")).status.success());
    let csv = read_csv(&dir.join("plain/plain.csv"));
    assert_eq!(
        csv.header[1..],
        all_output_variables(2, 0).map(|v| v.name.to_string()).collect::<Vec<_>>()[..]
    );
}

#[test]
fn seventeen_sensors_or_a_nan_position_fail_cleanly() {
    let many: String = (0..17).map(|k| format!("[[sensors]]\nposition = {k}.0\n")).collect();
    fails_cleanly("many-sensors", &format!("duration = 0.001\n{many}"), &["line 34", "invalid parameter sensors = 17 sensors", "at most 16"]);
    fails_cleanly("nan-sensor", "duration = 0.001\n[[sensors]]\nposition = nan\n", &["line 3", "invalid parameter sensors[1].position = NaN", "in [-10000000, 10000000] m"]);
}

#[test]
fn out_writes_the_impacts_csv_one_row_per_impact() {
    // The default scenario: four impacts of the front wheel's flats, one of
    // the round rear wheel (the bogie passes it the largest, 1.59 P_w).
    let dir = fresh_dir("impacts");
    let scenario = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios/default.toml");
    let out = dir.join("out");
    let o = simulate(&scenario, &out);
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(entries(&out), ["default-impacts.csv", "default.csv", "default.svg"]);
    let text = std::fs::read_to_string(out.join("default-impacts.csv")).unwrap();
    assert_eq!(text.lines().next(), Some(IMPACT_HEADER));
    let csv = read_csv(&out.join("default-impacts.csv"));
    // The same impacts as the library finds, bit for bit.
    let sc = wheeltrack::scenario::Scenario::load(&scenario).unwrap();
    let mut sim = wheeltrack::Simulation::new(sc.params.clone()).unwrap();
    let mut expected = Vec::new();
    for k in 1..=sc.output_count(sc.duration) {
        wheeltrack::Driver::step_to(&mut sim, k as f64 * sc.output_step).unwrap();
        expected.extend(sim.take_impacts());
    }
    expected.extend(sim.open_impacts());
    eprintln!("{text}");
    assert_eq!(csv.rows.len(), expected.len());
    assert_eq!(expected.len(), 5);
    assert!(stdout.contains(&format!("impacts ({}) -> ", expected.len())), "{stdout}");
    for (row, i) in csv.rows.iter().zip(&expected) {
        let want = [i.wheel as f64, i.time, i.distance, i.position, i.bay_fraction, i.peak_force, i.peak_force_ratio, i.loss_duration];
        assert_eq!(row.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), want.iter().map(|v| v.to_bits()).collect::<Vec<_>>());
    }
    // The summary lists them after the peak table, with their statistics.
    let heading = stdout.find("impacts: the peak of each passage").expect("an impacts section");
    assert!(heading > stdout.find("max z_r (mm)").unwrap());
    assert!(stdout[heading..].contains("base      1        4    4.2580     5.2087    6.1698"), "{stdout}");
    let svg = std::fs::read_to_string(out.join("default.svg")).unwrap();
    assert!(svg.contains("impact peak against distance travelled"));
    assert!(svg.matches("<circle").count() >= 5, "a marker per impact");
    // Round wheels: no impacts, no impacts panel.
    let round = dir.join("round.toml");
    std::fs::write(&round, "duration = 0.01\n").unwrap();
    let o = simulate(&round, &dir.join("round"));
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read_to_string(dir.join("round/round-impacts.csv")).unwrap(), format!("{IMPACT_HEADER}\n"));
    assert!(!std::fs::read_to_string(dir.join("round/round.svg")).unwrap().contains("impact peak"));
}

#[test]
fn a_variant_named_like_another_variants_impacts_file_fails_cleanly() {
    let text = "duration = 0.002\n[[variants]]\nlabel = \"a\"\n[[variants]]\nlabel = \"a impacts\"\n";
    fails_cleanly("impacts-collision", text, &["variants.label", "a-impacts", "impacts file"]);
}

/// The write end of a pipe whose read end is already closed: every write
/// to it fails with EPIPE.
fn pipe_without_reader() -> std::process::Stdio {
    use std::os::fd::{FromRawFd, OwnedFd};
    let mut fds = [0; 2];
    // SAFETY: `fds` has room for the two descriptors pipe(2) writes.
    assert_eq!(unsafe { libc::pipe(fds.as_mut_ptr()) }, 0);
    // SAFETY: both descriptors were just created by pipe(2) and are owned here only.
    let (reader, writer) = unsafe { (OwnedFd::from_raw_fd(fds[0]), OwnedFd::from_raw_fd(fds[1])) };
    drop(reader);
    writer.into()
}

/// `wheeltrack profile FILE | head -3`: a reader that goes away is no panic
/// (print! panics on EPIPE): the command stops quietly with 141 (128 +
/// SIGPIPE) and writes nothing to standard error; the figure is whole.
#[test]
fn profile_into_a_closed_pipe_exits_quietly() {
    use std::process::Stdio;
    let dir = fresh_dir("profile-pipe");
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("profiles/worn_wheel.csv");
    for args in [&[][..], &["--harmonics", "40"][..]] {
        let svg = dir.join("worn.svg");
        let _ = std::fs::remove_file(&svg);
        // Standard output a pipe whose read end is closed before the command starts.
        let o = Command::new(BIN)
            .arg("profile")
            .arg(&file)
            .args(args)
            .arg("--svg")
            .arg(&svg)
            .stdout(pipe_without_reader())
            .stderr(Stdio::piped())
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        println!("{args:?}: status {:?}, stderr {stderr:?}", o.status.code());
        assert_eq!(o.status.code(), Some(141), "{stderr}");
        assert!(stderr.is_empty(), "{stderr}");
        if args.is_empty() {
            assert!(std::fs::read_to_string(&svg).unwrap().trim_end().ends_with("</svg>"));
        }
    }
    // Through a shell and head: three lines, nothing on standard error, and
    // the status is 0 (all written before head left) or 141, never a panic's 101.
    let o = Command::new("sh")
        .arg("-c")
        .arg(format!("'{BIN}' profile '{}' --svg '{}' | head -3; exit 0", file.display(), dir.join("head.svg").display()))
        .output()
        .unwrap();
    assert_eq!(String::from_utf8_lossy(&o.stdout).lines().count(), 3);
    assert!(o.stderr.is_empty(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// Every command that prints, into a reader that has gone before it
/// starts: the same quiet 141 as `profile` (each of these panicked on EPIPE
/// before). `simulate` and `sweep` print their title first and so stop
/// before they run: no files at all rather than a run nobody reads; a
/// reader that goes later (`| head -1`) stops them after their files are
/// whole.
#[test]
fn every_command_into_a_closed_pipe_exits_quietly() {
    use std::process::Stdio;
    let dir = fresh_dir("commands-pipe");
    let scenario = dir.join("short.toml");
    std::fs::write(&scenario, "name = \"short\"\nduration = 0.002\n").unwrap();
    let sweep = dir.join("tiny.toml");
    std::fs::write(&sweep, "name = \"tiny\"\n[base]\nduration = 0.002\n[[axes]]\nname = \"speed_kmh\"\nvalues = [60, 120]\n").unwrap();
    let (run, points) = (dir.join("run"), dir.join("points"));
    let (scenario, sweep) = (scenario.to_str().unwrap(), sweep.to_str().unwrap());
    let commands: [&[&str]; 6] = [
        &["describe"],
        &["describe", "--fmi-variables"],
        &["bench", "--scale", "0.01"],
        &["simulate", scenario, "--out", run.to_str().unwrap()],
        &["sweep", sweep, "--out", points.to_str().unwrap(), "--jobs", "1"],
        &["sweep", sweep, "--print-points"],
    ];
    for args in commands {
        let o = Command::new(BIN).args(args).stdout(pipe_without_reader()).stderr(Stdio::piped()).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        println!("{args:?}: status {:?}", o.status.code());
        assert_eq!(o.status.code(), Some(141), "{args:?}: {stderr}");
        assert!(stderr.is_empty(), "{args:?}: {stderr}");
    }
    assert!(!run.join("short.csv").exists() && !points.join("tiny.csv").exists(), "stopped before running");
    // A reader that leaves after the first line: the run completes, its files whole.
    let o = Command::new("sh")
        .arg("-c")
        .arg(format!("'{BIN}' simulate '{scenario}' --out '{}' | head -1; exit 0", run.display()))
        .output()
        .unwrap();
    assert_eq!(String::from_utf8_lossy(&o.stdout).lines().count(), 1);
    assert!(o.stderr.is_empty(), "{}", String::from_utf8_lossy(&o.stderr));
    let csv = std::fs::read_to_string(run.join("short.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 21, "header and the rows at 0, 0.1, …, 2 ms");
    assert!(std::fs::read_to_string(run.join("short.svg")).unwrap().trim_end().ends_with("</svg>"));
}

/// How long [`run_bounded`] waits: a hang guard, not a speed bound (the
/// refusals it runs take milliseconds).
const BOUNDED_RUN_LIMIT: std::time::Duration = std::time::Duration::from_secs(60);

/// `wheeltrack ARGS…` as a child, killed if it has not exited within
/// [`BOUNDED_RUN_LIMIT`] (a FIFO blocked at open, /dev/zero read for ever):
/// its exit status, `None` when it had to be killed, and its stderr.
fn run_bounded(dir: &Path, args: &[&std::ffi::OsStr]) -> (Option<std::process::ExitStatus>, String) {
    let stderr_path = dir.join("stderr.txt");
    let mut child = Command::new(BIN)
        .args(args)
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .stderr(std::fs::File::create(&stderr_path).unwrap())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break Some(status);
        }
        if started.elapsed() > BOUNDED_RUN_LIMIT {
            child.kill().unwrap();
            child.wait().unwrap();
            break None;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    };
    (status, std::fs::read_to_string(&stderr_path).unwrap())
}

/// Issue 26: `wheeltrack simulate /dev/zero` grew to 4.2 GB in 3 s, and a
/// FIFO as the scenario blocked for ever; a profile `file = "/dev/zero"`
/// too. Each is refused at once, with one line saying why.
#[test]
fn inputs_that_are_not_regular_files_are_refused_at_once() {
    let dir = fresh_dir("not-regular");
    let fifo = dir.join("scenario.toml");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success(), "mkfifo");
    let profile = dir.join("profile.toml");
    std::fs::write(&profile, "duration = 0.01\n[wheel1.profile]\nfile = \"/dev/zero\"\n").unwrap();
    let out = dir.join("out");
    for (input, needle) in [
        (Path::new("/dev/zero"), "/dev/zero: cannot read: not a regular file but a character device"),
        (fifo.as_path(), "scenario.toml: cannot read: not a regular file but a FIFO (named pipe)"),
        (profile.as_path(), "wheel1.profile: /dev/zero: cannot read: not a regular file but a character device"),
    ] {
        let (status, stderr) = run_bounded(&dir, &["simulate".as_ref(), input.as_os_str(), "--out".as_ref(), out.as_os_str()]);
        let status = status.unwrap_or_else(|| panic!("{}: still running after {BOUNDED_RUN_LIMIT:?}", input.display()));
        assert!(!status.success(), "{}: {status}", input.display());
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(stderr.starts_with("error: ") && stderr.trim_end().ends_with(needle), "{stderr}");
    }
    // Also a sweep file, and a sweep whose base scenario is a FIFO.
    let sweep = dir.join("sweep.toml");
    std::fs::write(&sweep, "scenario = \"scenario.toml\"\n[[axes]]\nname = \"speed_kmh\"\nvalues = [80]\n").unwrap();
    for (input, needle) in [(Path::new("/dev/zero"), "not a regular file but a character device"), (sweep.as_path(), "not a regular file but a FIFO (named pipe)")] {
        let (status, stderr) = run_bounded(&dir, &["sweep".as_ref(), input.as_os_str(), "--out".as_ref(), out.as_os_str()]);
        let status = status.unwrap_or_else(|| panic!("sweep {}: still running after {BOUNDED_RUN_LIMIT:?}", input.display()));
        assert!(!status.success() && stderr.contains(needle), "{status}: {stderr}");
    }
    assert!(!out.exists() || entries(&out).is_empty(), "nothing written");
}

/// `profile FILE` writes its figure to the working directory, not beside
/// FILE (a profile in the source tree gets no generated file next to it).
#[test]
fn profile_writes_its_figure_to_the_working_directory() {
    let dir = fresh_dir("profile-cwd");
    let source = dir.join("tree");
    let work = dir.join("work");
    std::fs::create_dir_all(&source).unwrap();
    std::fs::create_dir_all(&work).unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::copy(root.join("profiles/worn_wheel.csv"), source.join("worn_wheel.csv")).unwrap();
    let o = Command::new(BIN).arg("profile").arg(source.join("worn_wheel.csv")).current_dir(&work).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(entries(&source), ["worn_wheel.csv"], "nothing written beside the profile");
    assert!(std::fs::read_to_string(work.join("worn_wheel.svg")).unwrap().contains("<svg"));
    assert!(String::from_utf8_lossy(&o.stdout).contains("wrote worn_wheel.svg"));
    let help = Command::new(BIN).args(["profile", "--help"]).output().unwrap();
    assert!(String::from_utf8_lossy(&help.stdout).contains("in the current directory"));
}

/// A failed re-run leaves none of the earlier run's files of that scenario
/// (they would pass for its results), and no other file is touched.
#[test]
fn a_failed_rerun_removes_the_earlier_results() {
    let dir = fresh_dir("failed-rerun");
    let out = dir.join("out");
    std::fs::write(dir.join("short.toml"), SHORT).unwrap();
    assert!(simulate(&dir.join("short.toml"), &out).status.success());
    let written = ["short-1-mm-flat-impacts.csv", "short-1-mm-flat.csv", "short-round-impacts.csv", "short-round.csv", "short.svg"];
    assert_eq!(entries(&out), written);
    std::fs::write(out.join("other.csv"), "kept").unwrap();
    // The same scenario, failing in its second run (as a_failure_in_a_later_run_leaves_nothing_behind).
    let failing = SHORT.replace("speed_kmh = 120\n", "speed_kmh = 120\n[contact]\nbedding_half_length = 0.0095\n");
    std::fs::write(dir.join("short.toml"), failing).unwrap();
    let o = simulate(&dir.join("short.toml"), &out);
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("too short"));
    assert_eq!(entries(&out), ["other.csv"]);
    let help = Command::new(BIN).args(["simulate", "--help"]).output().unwrap();
    assert!(String::from_utf8_lossy(&help.stdout).contains("of an earlier run are removed first"));
}

/// Off a terminal (stdout piped) `simulate` prints progress lines on
/// stderr, every WHEELTRACK_PROGRESS_INTERVAL seconds (0.2 here, so the
/// ~3–6 s long run prints many), and none with --quiet; a bad interval is an
/// error naming the variable.
#[test]
fn progress_lines_off_a_terminal_and_none_with_quiet() {
    let dir = fresh_dir("progress-lines");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let run = |quiet: bool, interval: &str| {
        let mut c = Command::new(BIN);
        c.arg("simulate").arg(root.join("scenarios/long_run.toml")).arg("--out").arg(dir.join("out"));
        if quiet {
            c.arg("--quiet");
        }
        // .output() pipes stdout: not a terminal.
        c.env("WHEELTRACK_PROGRESS_INTERVAL", interval).output().unwrap()
    };
    let started = std::time::Instant::now();
    let o = run(false, "0.2");
    let seconds = started.elapsed().as_secs_f64();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stderr = String::from_utf8_lossy(&o.stderr);
    let lines: Vec<&str> = stderr.lines().filter(|l| l.starts_with("progress: ")).collect();
    println!("{} progress lines in {seconds:.1} s", lines.len());
    assert!(lines.len() >= 2, "{seconds:.1} s, stderr:\n{stderr}");
    assert!(lines.iter().all(|l| l.contains(" of 30001 rows (") && l.contains(" m")), "{stderr}");
    let o = run(true, "0.2");
    assert!(o.status.success());
    assert!(!String::from_utf8_lossy(&o.stderr).contains("progress:"), "{}", String::from_utf8_lossy(&o.stderr));
    let o = run(false, "fast");
    assert!(!o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(stderr.contains("WHEELTRACK_PROGRESS_INTERVAL = \"fast\"") && stderr.contains("[0, 86400]"), "{stderr}");
}

/// Errors found while the file is resolved or by checks across keys give
/// the line of the key to change, like every other parameter error.
#[test]
fn resolve_and_cross_key_errors_give_their_line() {
    fails_cleanly("negative-kmh", "duration = 0.005\nspeed_kmh = -5\n", &["line 2: invalid parameter speed_kmh = -5", "[0, 540] km/h"]);
    fails_cleanly(
        "variant-kmh",
        "duration = 0.005\n[[variants]]\nlabel = \"a\"\n[[variants]]\nlabel = \"b\"\nspeed_kmh = -3\n",
        &["line 6: variants[2] (\"b\"): invalid parameter speed_kmh = -3"],
    );
    fails_cleanly("two-speeds", "duration = 0.005\n\nspeed = 5\nspeed_kmh = 18\n", &["line 3: give either speed (m/s) or speed_kmh"]);
    fails_cleanly(
        "full-car-finite",
        "duration = 0.005\n\n[vehicle]\nmodel = \"full_car\"\n",
        &["line 4: invalid parameter track.sleepers = 14", "longer than the 9 m rail", "track.kind = moving"],
    );
    let mut seven = String::from("duration = 0.005\n");
    for k in 0..7 {
        seven.push_str(&format!("[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-4\nposition_deg = {}\n", 10 + 50 * k));
    }
    // The seventh [[wheel1.flats]] header, on line 2 + 6·4.
    fails_cleanly("seven-flats", &seven, &["line 26: invalid parameter wheel[1].flats = 7 flats", "at most 6"]);
    fails_cleanly(
        "two-positions",
        "duration = 0.005\n[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-4\nposition_deg = 10\n[[wheel1.flats]]\ntype = \"new\"\ndepth = 1e-4\nposition = 1\nposition_deg = 90\n",
        &["line 9: wheel1.flats[2]: give either position (rad) or position_deg, not both"],
    );
}

/// `simulate --units` adds a second header row of each column's unit (the
/// output table's, as `describe` lists them) to every CSV; without it the
/// files are as before (one header row, then numbers).
#[test]
fn units_add_a_second_header_row_of_units() {
    let dir = fresh_dir("units");
    std::fs::write(dir.join("short.toml"), SHORT).unwrap();
    let plain = dir.join("plain");
    let with = dir.join("with");
    assert!(simulate(&dir.join("short.toml"), &plain).status.success());
    let o = Command::new(BIN).arg("simulate").arg(dir.join("short.toml")).arg("--out").arg(&with).arg("--units").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(with.join("short-round.csv")).unwrap();
    let mut lines = text.lines();
    let names: Vec<&str> = lines.next().unwrap().split(',').collect();
    let units: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(names.len(), units.len());
    assert_eq!((names[0], units[0]), ("time", "s"));
    for (name, unit) in names.iter().zip(&units).skip(1) {
        let v = wheeltrack::outputs::output_variable(name).unwrap_or_else(|| panic!("{name} is an output"));
        assert_eq!(*unit, wheeltrack::report::csv::unit_text(v), "{name}");
    }
    let unit_of = |name: &str| units[names.iter().position(|n| *n == name).unwrap()];
    assert_eq!(unit_of("wheel[1].contact_force"), "N");
    assert_eq!(unit_of("wheel[1].force_ratio"), "-");
    assert_eq!(unit_of("wheel[1].in_contact"), "0/1");
    // The rest is the plain file's, row for row.
    let plain_text = std::fs::read_to_string(plain.join("short-round.csv")).unwrap();
    let mut plain_lines = plain_text.lines();
    assert_eq!(plain_lines.next(), text.lines().next());
    assert!(plain_lines.eq(text.lines().skip(2)));
    let impacts = std::fs::read_to_string(with.join("short-1-mm-flat-impacts.csv")).unwrap();
    assert!(impacts.starts_with(&format!("{IMPACT_HEADER}\n-,s,m,m,-,N,-,s\n")), "{impacts}");
    let help = Command::new(BIN).args(["simulate", "--help"]).output().unwrap();
    assert!(String::from_utf8_lossy(&help.stdout).contains("header=[0, 1]"));
}

/// Issue 29: bare wheelsets from a scenario file. Three wheelsets with
/// constant suspension forces (a moving mass under a constant load each);
/// the one without a force warned about, and each wheelset's static
/// contact force its own `m_w·g + F_s`.
#[test]
fn wheelsets_run_from_a_scenario_and_an_unloaded_one_is_named() {
    let dir = fresh_dir("wheelsets");
    let scenario = dir.join("wheelsets.toml");
    let text = "duration = 0.002\n[vehicle]\nmodel = \"wheelsets\"\nwheelsets = 3\nwheel_offset = [0, 1.8, 4.0]\nsuspension_force = [5e4, 0, 7e4]\n";
    std::fs::write(&scenario, text).unwrap();
    let o = simulate(&scenario, &dir.join("out"));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("warning:") && stderr.contains("wheel[2].suspension_force = 0 at initialization") && !stderr.contains("wheel[1].suspension_force ="), "{stderr}");
    let csv = read_csv(&dir.join("out/wheelsets.csv"));
    let weight = 950.0 * 9.81;
    for (w, f) in [(1, 5e4), (2, 0.0), (3, 7e4)] {
        let force = csv.column(&format!("wheel[{w}].contact_force"))[0];
        assert!((force - (weight + f)).abs() < 1e-6 * (weight + f), "wheel[{w}]: {force} N at t = 0");
        assert_eq!(csv.column(&format!("wheel[{w}].velocity"))[0], 0.0);
    }
    assert!(csv.header.iter().all(|h| !h.starts_with("wheel[4].")), "three wheelsets' columns only");
    // Offsets that do not increase: one message naming the key's element.
    std::fs::write(&scenario, "duration = 0.002\n[vehicle]\nmodel = \"wheelsets\"\nwheel_offset = [0, 0]\n").unwrap();
    let o = simulate(&scenario, &dir.join("bad"));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && stderr.contains("wheel[2].offset = 0") && !stderr.contains("panicked"), "{stderr}");
}

/// Issue 31, item 2: `wheeltrack receptance --out DIR` writes the CSV and
/// the SVG and prints the resonances; bad options are refused naming them.
#[test]
fn receptance_writes_its_csv_and_figure_and_prints_the_resonances() {
    let dir = fresh_dir("receptance");
    let o = Command::new(BIN).args(["receptance", "--sleepers", "29", "--points", "40", "--out"]).arg(&dir).output().unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout.contains("pinned-pinned") && stdout.contains("closed form: Euler-Bernoulli 1435.4 Hz, Timoshenko 1078.8 Hz"), "{stdout}");
    // Both beams' pinned–pinned resonances of the default track, printed
    // (issue 31): the Timoshenko rail's in the measured 0.9–1.2 kHz.
    let printed = |label: &str| -> f64 {
        let line = stdout.lines().find(|l| l.contains(label)).unwrap_or_else(|| panic!("no {label} line: {stdout}"));
        line.split_whitespace().find_map(|w| w.parse::<f64>().ok().filter(|&f| f > 300.0)).unwrap()
    };
    let (own, other) = (printed("pinned-pinned   "), printed("pinned-pinned with the timoshenko rail instead:"));
    assert!((own - 1435.4).abs() < 0.2 && (900.0..=1200.0).contains(&other) && (other - 1078.8).abs() < 0.2, "{own} Hz, {other} Hz");
    let csv = read_csv(&dir.join("receptance.csv"));
    let columns = ["frequency_hz", "sleeper_magnitude_m_per_n", "sleeper_phase_deg", "midspan_magnitude_m_per_n", "midspan_phase_deg"];
    assert_eq!(csv.header[..5], columns);
    assert_eq!(csv.header.len(), 7);
    let f = csv.column("frequency_hz");
    assert_eq!((f.len(), f[0], f[f.len() - 1]), (40, 10.0, 5000.0));
    assert!(csv.column("sleeper_magnitude_m_per_n").iter().all(|&h| h > 1e-12 && h < 1e-6));
    let svg = std::fs::read_to_string(dir.join("receptance.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("pinned-pinned"));
    for (args, name) in [
        (&["--to", "30000"][..], "--to"),
        (&["--points", "1"][..], "--points"),
        (&["--sleepers", "3"][..], "receptance.sleepers"),
        (&["--distance=-1"][..], "receptance.distance"),
    ] {
        let o = Command::new(BIN).arg("receptance").args(args).arg("--out").arg(dir.join("bad")).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && stderr.starts_with("error: ") && stderr.contains(name) && !stderr.contains("panicked"), "{args:?}: {stderr}");
    }
}

/// Issue 34: `bench --scale` out of [0.001, 10] (or not a number) is
/// refused at once: one line on stderr, nothing on stdout, nothing run.
/// Before, a scale below 5e-4 ran every case, printed absurd figures and
/// failed at the end on the long-run memory case.
#[test]
fn bench_refuses_a_scale_it_cannot_run() {
    for scale in ["0", "-1", "10.5", "NaN", "inf", "1e-300", "0.0009"] {
        let o = Command::new(BIN).args(["bench", &format!("--scale={scale}")]).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "--scale {scale}: {stderr}");
        assert!(o.stdout.is_empty(), "--scale {scale}: ran: {}", String::from_utf8_lossy(&o.stdout));
        assert!(stderr.starts_with("error: invalid parameter --scale = ") && stderr.contains("allowed in [0.001, 10]"), "{stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
    }
    let o = Command::new(BIN).args(["bench", "--scale", "abc"]).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "a malformed number is a usage error");
    assert!(String::from_utf8_lossy(&o.stderr).contains("invalid value 'abc' for '--scale <SCALE>'"));
}

/// Issue 34: `fmu` refuses a missing or non-ELF library, a missing or
/// directory resource and an --out that is a directory, with one line
/// naming the path, exit status 1, and writes nothing (no FMU, no temporary).
#[test]
fn fmu_errors_name_the_path_and_write_nothing() {
    let dir = fresh_dir("fmu-errors");
    let not_a_library = dir.join("notalib.so");
    std::fs::write(&not_a_library, "not an ELF file\n").unwrap();
    let out = dir.join("WheelTrack.fmu");
    let (out_s, dir_s, bad_s) = (out.to_str().unwrap(), dir.to_str().unwrap(), not_a_library.to_str().unwrap());
    let cases: [(&[&str], &str); 5] = [
        (&["--out", out_s, "--library", "/nonexistent/libwheeltrack.so"], "cannot read the shared library /nonexistent/libwheeltrack.so"),
        (&["--out", out_s, "--library", bad_s], "is not an ELF shared library"),
        (&["--out", out_s, "--resource", "/nonexistent/profile.csv"], "cannot read the resource /nonexistent/profile.csv"),
        (&["--out", out_s, "--resource", dir_s], "cannot read the resource"),
        (&["--out", dir_s], "Is a directory"),
    ];
    for (args, says) in cases {
        let o = Command::new(BIN).arg("fmu").args(args).output().unwrap();
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(stderr.starts_with("error: ") && stderr.contains(says), "{args:?}: {stderr}");
        assert_eq!(stderr.lines().count(), 1, "{stderr}");
        assert!(!out.exists(), "{args:?} wrote {}", out.display());
        let left: Vec<_> = std::fs::read_dir(&dir).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(left, [std::ffi::OsString::from("notalib.so")], "{args:?} left files");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

//! Profile files as FMU String parameters (issue 14, item 4): a relative
//! path resolves against the resources folder of `fmi2Instantiate`; the
//! profile changes the run as in the Rust API; a bad file makes
//! `fmi2ExitInitializationMode` return fmi2Error with the file, line and
//! reason logged; fmi2GetString returns what fmi2SetString set.

mod fmi_support;

use fmi_support::{vr, Args, Fmu};
use std::ffi::{CStr, CString};
use std::ptr;
use wheeltrack::fmi2::exports::*;
use wheeltrack::fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use wheeltrack::fmi2::types::*;

fn get_string(fmu: &Fmu, name: &str) -> String {
    let mut out: fmi2String = ptr::null();
    // SAFETY: arrays of length 1.
    let status = unsafe { fmi2GetString(fmu.c, &vr(name), 1, &mut out) };
    assert_eq!(status, fmi2OK, "{}", fmu.log.text());
    // SAFETY: a string the instance keeps until its next fmi2GetString.
    unsafe { CStr::from_ptr(out) }.to_str().unwrap().to_string()
}

/// A resources folder with a 360-point wheel profile (order 3, 0.1 mm) and a bad one.
fn resources(test: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("wheeltrack-fmi-profiles-{}-{test}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let mut text = String::from("angle_deg,deficit_m\n");
    for j in 0..360 {
        text.push_str(&format!("{j},{}\n", 1e-4 * (3.0 * (j as f64).to_radians()).sin()));
    }
    std::fs::write(dir.join("wheel.csv"), text).unwrap();
    std::fs::write(dir.join("bad.csv"), "angle_deg,deficit_m\n0,0\n45,0\n90,0\n90,0\n180,0\n225,0\n270,0\n315,0\n").unwrap();
    dir
}

fn instance(dir: &std::path::Path, name: &str) -> Fmu {
    let uri = CString::new(format!("file://{}", dir.display())).unwrap();
    let fmu = Fmu::with(Args { name: Some(&CString::new(name).unwrap()), resources: Some(&uri), ..Args::default() });
    assert!(!fmu.c.is_null());
    // The shipped start is the default scenario's flats; drop them so the profile alone acts.
    for k in 1..=3 {
        assert_eq!(fmu.set_integer(&[vr(&format!("wheel[1].flat[{k}].type"))], &[0]), fmi2OK);
    }
    fmu
}

fn peak_after(fmu: &Fmu, duration: f64) -> f64 {
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    let h = 1e-3;
    for k in 0..(duration / h).round() as usize {
        assert_eq!(fmu.do_step(k as f64 * h, h), fmi2OK, "{}", fmu.log.text());
    }
    fmu.real("wheel[1].peak_contact_force")
}

#[test]
fn a_profile_file_in_the_resources_folder_drives_the_run() {
    let dir = resources("drives");
    let round = instance(&dir, "round");
    let round_peak = peak_after(&round, 0.03);
    assert_eq!(get_string(&round, "wheel[1].profile_file"), "");
    let worn = instance(&dir, "worn");
    assert_eq!(worn.set_string("wheel[1].profile_file", "wheel.csv"), fmi2OK);
    let worn_peak = peak_after(&worn, 0.03);
    assert_eq!(get_string(&worn, "wheel[1].profile_file"), "wheel.csv");
    // The same wheel through the Rust API.
    let mut params = wheeltrack::Params::default();
    params.wheels[0].harmonics = vec![wheeltrack::params::Harmonic { amplitude: 1e-4, order: 3, phase: 0.0 }];
    let mut sim = wheeltrack::Simulation::new(params).unwrap();
    use wheeltrack::Driver;
    for k in 1..=30 {
        sim.step_to(k as f64 * 1e-3).unwrap();
    }
    let api_peak = sim.outputs().wheels[0].peak_contact_force;
    println!("peak contact force over 0.03 s: round {round_peak:.2} N, profile file {worn_peak:.2} N, the same harmonic by the API {api_peak:.2} N");
    assert!(worn_peak > round_peak + 100.0);
    assert!((worn_peak - api_peak).abs() <= 1e-6 * api_peak, "{worn_peak} vs {api_peak}");
    // wheel[1].profile_max_order = 2 low-passes the order-3 wheel away: round again.
    let low = instance(&dir, "lowpass");
    assert_eq!(low.set_string("wheel[1].profile_file", "wheel.csv"), fmi2OK);
    assert_eq!(low.set_integer(&[vr("wheel[1].profile_max_order")], &[2]), fmi2OK);
    let low_peak = peak_after(&low, 0.03);
    assert!((low_peak - round_peak).abs() <= 1e-9 * round_peak, "{low_peak} vs {round_peak}");
    assert_eq!(low.get_integer(&[vr("wheel[1].profile_max_order")]).1, vec![2]);
    // A parameter: fixed after initialization.
    assert_eq!(worn.set_string("wheel[1].profile_file", "x.csv"), fmi2Error);
}

#[test]
fn a_bad_profile_file_fails_exit_initialization_with_file_line_and_reason() {
    let dir = resources("bad");
    let fmu = instance(&dir, "bad");
    assert_eq!(fmu.set_string("wheel[1].profile_file", "bad.csv"), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    let log = fmu.log.text();
    println!("{log}");
    let file = dir.join("bad.csv").display().to_string();
    assert!(log.contains("wheel[1].profile_file") && log.contains(&file) && log.contains("line 5: duplicate angle 90°"), "{log}");
    // A missing rail file: the file and the reason.
    let fmu = instance(&dir, "missing");
    assert_eq!(fmu.set_string("track.irregularity_file", "nowhere.csv"), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    let log = fmu.log.text();
    assert!(log.contains("track.irregularity_file") && log.contains("nowhere.csv: cannot read"), "{log}");
}

#[test]
fn set_string_refuses_null_values_and_other_types() {
    let dir = resources("null");
    let fmu = instance(&dir, "null");
    let null: fmi2String = ptr::null();
    // SAFETY: arrays of length 1; the NULL element is refused.
    let status = unsafe { fmi2SetString(fmu.c, &vr("wheel[1].profile_file"), 1, &null) };
    assert_eq!(status, fmi2Error);
    assert!(fmu.log.text().contains("value[0] is NULL"), "{}", fmu.log.text());
    let fmu = instance(&dir, "type");
    assert_eq!(fmu.set_string("speed", "1"), fmi2Error);
    assert!(fmu.log.text().contains("is the Real variable speed, not a String"));
}

/// A serialized FMU state carries the profile files and comes back with them.
#[test]
fn a_serialized_state_keeps_the_profile_files() {
    let dir = resources("state");
    let fmu = instance(&dir, "state");
    assert_eq!(fmu.set_string("wheel[1].profile_file", "wheel.csv"), fmi2OK);
    peak_after(&fmu, 0.005);
    let mut state: fmi2FMUstate = ptr::null_mut();
    // SAFETY: a live instance and a writable state slot.
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, fmi2OK);
    let mut size = 0usize;
    // SAFETY: as above.
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) }, fmi2OK);
    let mut bytes = vec![0 as fmi2Byte; size];
    // SAFETY: a buffer of `size` bytes.
    assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, state, bytes.as_mut_ptr(), size) }, fmi2OK);
    let other = instance(&dir, "restored");
    peak_after(&other, 0.001);
    let mut restored: fmi2FMUstate = ptr::null_mut();
    // SAFETY: the bytes written above.
    assert_eq!(unsafe { fmi2DeSerializeFMUstate(other.c, bytes.as_ptr(), size, &mut restored) }, fmi2OK, "{}", other.log.text());
    // SAFETY: a state of this library.
    assert_eq!(unsafe { fmi2SetFMUstate(other.c, restored) }, fmi2OK, "{}", other.log.text());
    assert_eq!(get_string(&other, "wheel[1].profile_file"), "wheel.csv");
    assert_eq!(other.real("wheel[1].contact_force"), fmu.real("wheel[1].contact_force"));
    // SAFETY: states of these instances, freed once.
    unsafe {
        fmi2FreeFMUstate(fmu.c, &mut state);
        fmi2FreeFMUstate(other.c, &mut restored);
    }
}

/// A `[track.irregularity]` text and the same keys as FMU Integer and Real parameters.
type GenerationCase = (&'static str, &'static [(&'static str, i32)], &'static [(&'static str, f64)]);

/// The `[track.irregularity]` generation keys as FMU parameters
/// (`track.irregularity.spectrum` … `.spacing`): the FMU with them runs the
/// CLI's scenario with the same keys bit for bit (every CSV row of
/// `wheeltrack simulate` against fmi2GetReal after each step of the output
/// step), for a short-wave and a long-wave spectrum.
#[test]
fn a_generated_rail_in_the_fmu_is_the_scenarios_bit_for_bit() {
    let dir = resources("generated");
    let default_toml = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/default.toml")).unwrap();
    assert!(default_toml.contains("\nduration = 0.12\n"));
    let cases: [GenerationCase; 2] = [
        ("spectrum = \"iso3095\"\nseed = 42\nmin_wavelength = 0.02\nmax_wavelength = 0.4\nlength = 30\n", &[("spectrum", 4), ("seed", 42)], &[("min_wavelength", 0.02), ("max_wavelength", 0.4), ("length", 30.0)]),
        // Seed 3: a dip under both wheels at t = 0 (a rail raised under a wheel
        // there finds no static equilibrium today, in the CLI as in the FMU).
        ("spectrum = \"fra\"\nclass = 6\nseed = 3\nstart = -5\nspacing = 0.05\n", &[("spectrum", 1), ("class", 6), ("seed", 3)], &[("start", -5.0), ("spacing", 0.05)]),
    ];
    for (k, (keys, integers, reals)) in cases.iter().enumerate() {
        let scenario = dir.join(format!("generated{k}.toml"));
        let text = default_toml.replace("\nduration = 0.12\n", "\nduration = 0.03\n") + "\n[track.irregularity]\n" + keys;
        std::fs::write(&scenario, text).unwrap();
        let out = dir.join(format!("out{k}"));
        let _ = std::fs::remove_dir_all(&out);
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack")).arg("simulate").arg(&scenario).arg("--out").arg(&out).output().unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let csv = std::fs::read_to_string(out.join("default.csv")).unwrap();
        let mut lines = csv.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|v| v.parse().unwrap()).collect()).collect();
        let fmu = Fmu::with(Args { name: Some(&CString::new("generated").unwrap()), resources: None, ..Args::default() });
        for (name, value) in *integers {
            assert_eq!(fmu.set_integer(&[vr(&format!("track.irregularity.{name}"))], &[*value]), fmi2OK, "{name}: {}", fmu.log.text());
        }
        for (name, value) in *reals {
            assert_eq!(fmu.set_real(&[vr(&format!("track.irregularity.{name}"))], &[*value]), fmi2OK, "{name}: {}", fmu.log.text());
        }
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
        // The same FMU on the smooth rail: the generated rail must change the run.
        let smooth = Fmu::with(Args { name: Some(&CString::new("smooth").unwrap()), resources: None, ..Args::default() });
        assert_eq!(smooth.setup(0.0, None), fmi2OK);
        assert_eq!(smooth.enter_init(), fmi2OK);
        assert_eq!(smooth.exit_init(), fmi2OK, "{}", smooth.log.text());
        let columns = ["wheel[1].contact_force", "wheel[2].contact_force", "wheel[1].displacement", "rail.observed_displacement"];
        let (h, mut compared, mut change) = (1e-4, 0, 0.0f64);
        for (j, row) in rows.iter().enumerate() {
            if j > 0 {
                assert_eq!(fmu.do_step((j - 1) as f64 * h, h), fmi2OK, "{}", fmu.log.text());
                assert_eq!(smooth.do_step((j - 1) as f64 * h, h), fmi2OK, "{}", smooth.log.text());
            }
            change = change.max((fmu.real("wheel[2].contact_force") - smooth.real("wheel[2].contact_force")).abs());
            for name in columns {
                let want = row[header.iter().position(|c| *c == name).unwrap_or_else(|| panic!("no column {name}"))];
                let got = fmu.real(name);
                assert_eq!(got.to_bits(), want.to_bits(), "{keys}: {name} at row {j}: FMU {got:e}, CLI {want:e}");
                compared += 1;
            }
        }
        println!(
            "{}: {} rows, {compared} values equal bit for bit; the rear wheel's contact force differs from the smooth rail's by up to {change:.1} N",
            keys.lines().next().unwrap(),
            rows.len()
        );
        assert!(rows.len() > 250, "{} rows", rows.len());
        assert!(change > 10.0, "the generated rail changes the run: {change} N");
    }
}

/// Each generation parameter set without a spectrum, a spectrum with a rail
/// file, and a band outside the spectrum's range: fmi2ExitInitializationMode
/// fails and the log names the parameter and what is allowed; a code outside
/// the enumeration is refused by fmi2SetInteger.
#[test]
fn bad_rail_generation_parameters_are_named() {
    let dir = resources("generation-errors");
    let fail_at_init = |label: &str, set: &dyn Fn(&Fmu), needles: &[&str]| {
        let fmu = instance(&dir, label);
        set(&fmu);
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2Error, "{label}");
        let log = fmu.log.text();
        println!("{label}: {log}");
        for needle in needles {
            assert!(log.contains(needle), "{label}: {needle:?} in {log}");
        }
    };
    let int = |name: &'static str, v: i32| move |fmu: &Fmu| assert_eq!(fmu.set_integer(&[vr(name)], &[v]), fmi2OK);
    let real = |name: &'static str, v: f64| move |fmu: &Fmu| assert_eq!(fmu.set_real(&[vr(name)], &[v]), fmi2OK);
    fail_at_init("seed-alone", &int("track.irregularity.seed", 5), &["track.irregularity.seed = 5", "track.irregularity.spectrum = 0 (none)"]);
    fail_at_init("length-alone", &real("track.irregularity.length", 50.0), &["track.irregularity.length = 50"]);
    fail_at_init(
        "both",
        &|fmu: &Fmu| {
            int("track.irregularity.spectrum", 4)(fmu);
            assert_eq!(fmu.set_string("track.irregularity_file", "rail.csv"), fmi2OK);
        },
        &["track.irregularity.spectrum = iso3095 with track.irregularity_file = \"rail.csv\"", "either a file or a spectrum"],
    );
    fail_at_init(
        "too-long",
        &|fmu: &Fmu| {
            int("track.irregularity.spectrum", 4)(fmu);
            real("track.irregularity.max_wavelength", 0.5)(fmu);
        },
        &["track.irregularity.max_wavelength = 0.5", "for iso3095"],
    );
    fail_at_init(
        "short-record",
        &|fmu: &Fmu| {
            int("track.irregularity.spectrum", 2)(fmu);
            real("track.irregularity.length", 10.0)(fmu);
        },
        &["track.irregularity.length = 10", "in [max_wavelength, 100 km]"],
    );
    // Issue 26: a negative spacing was taken for the default (0 = min_wavelength/10);
    // fmi2SetReal itself refuses -inf.
    for spacing in [-5.0, -f64::MAX] {
        fail_at_init(
            "bad-spacing",
            &|fmu: &Fmu| {
                int("track.irregularity.spectrum", 1)(fmu);
                real("track.irregularity.spacing", spacing)(fmu);
            },
            &["track.irregularity.spacing = ", "or 0 for min_wavelength/10"],
        );
    }
    // Setting a parameter back to its start value is no "set": the run is the smooth rail's.
    let fmu = instance(&dir, "start-values");
    int("track.irregularity.seed", 7)(&fmu);
    int("track.irregularity.seed", 1)(&fmu);
    real("track.irregularity.length", 200.0)(&fmu);
    int("track.irregularity.spectrum", 0)(&fmu);
    assert!(peak_after(&fmu, 0.002).is_finite(), "{}", fmu.log.text());
    // Codes outside the enumeration or the class range: refused at once, naming the variable.
    for (name, v, allowed) in [
        ("track.irregularity.spectrum", 5, "4 (iso3095)"),
        ("track.irregularity.class", 7, "1..=6"),
        ("track.irregularity.seed", -1, "0..=2147483647"),
    ] {
        let fmu = instance(&dir, "codes");
        assert_eq!(fmu.set_integer(&[vr(name)], &[v]), fmi2Error, "{name} = {v}");
        let log = fmu.log.text();
        assert!(log.contains(&format!("{name} = {v}")) && log.contains(allowed), "{log}");
    }
    // The enumeration's item names are the scenario's spectrum names.
    let items = wheeltrack::fmi2::variables::RAIL_SPECTRUM.items;
    let names: Vec<&str> = wheeltrack::rail::RailSpectrum::ALL.iter().map(|s| s.name()).collect();
    assert_eq!(items.iter().skip(1).map(|i| i.0).collect::<Vec<_>>(), names);
    assert_eq!(items.iter().map(|i| i.1).collect::<Vec<_>>(), [0, 1, 2, 3, 4]);
}

/// Issue 32: `track.sections` and `track.voids` are String parameters
/// holding the scenario tables as TOML inline arrays; the run is the Rust
/// API's bit for bit, and bad text or a bad section is refused at
/// fmi2ExitInitializationMode naming the parameter.
#[test]
fn sections_and_voids_as_string_parameters_drive_the_run() {
    let dir = resources("sections");
    let sections = "[{from = 3.0, to = 6.0, ballast_stiffness = 6e7, railpad_stiffness = 3e7}]";
    let voids = "[{sleeper = 9, gap = 0.5e-3}]";
    let fmu = instance(&dir, "sections");
    assert_eq!(fmu.set_string("track.sections", sections), fmi2OK);
    assert_eq!(fmu.set_string("track.voids", voids), fmi2OK);
    let peak = peak_after(&fmu, 0.02);
    assert_eq!(get_string(&fmu, "track.sections"), sections);
    let mut params = wheeltrack::Params::default();
    params.wheels[0].flats.clear();
    params.track.sections = vec![wheeltrack::params::TrackSection { from: 3.0, to: 6.0, ballast_stiffness: Some(6e7), railpad_stiffness: Some(3e7), ..Default::default() }];
    params.track.voids = vec![wheeltrack::params::TrackVoid { sleeper: Some(9), at: None, gap: 0.5e-3 }];
    let mut sim = wheeltrack::Simulation::new(params).unwrap();
    for k in 1..=20 {
        wheeltrack::Driver::step_to(&mut sim, k as f64 * 1e-3).unwrap();
    }
    assert_eq!(peak, wheeltrack::Driver::outputs(&sim).wheels[0].peak_contact_force);
    let plain = instance(&dir, "plain");
    assert_ne!(peak_after(&plain, 0.02), peak, "the sections change the run");
    for (name, text, expected) in [
        ("track.sections", "[{from = 3.0, to = 2.0}]", "track.sections[1].to"),
        ("track.sections", "not toml", "track.sections"),
        ("track.voids", "[{sleeper = 40, gap = 1e-3}]", "track.voids[1].sleeper"),
    ] {
        let bad = instance(&dir, "bad");
        assert_eq!(bad.set_string(name, text), fmi2OK);
        assert_eq!(bad.setup(0.0, None), fmi2OK);
        assert_eq!(bad.enter_init(), fmi2OK);
        assert_eq!(bad.exit_init(), fmi2Error, "{name} = {text}");
        assert!(bad.log.text().contains(expected), "{name} = {text}: {}", bad.log.text());
    }
}

//! Measured wheels and rails (issue 14, docs/model.md §4.1, §5.1): a
//! profile file sampled from a harmonic wheel reproduces the harmonic run,
//! the spectrum recovers the harmonics, generated rail irregularities follow
//! their spectra, every wheel meets the same rail, bad files are refused.
//! Figures print under `--nocapture`.

mod common;

use std::f64::consts::PI;
use std::path::{Path, PathBuf};
use wheeltrack::params::{Harmonic, WheelDefects};
use wheeltrack::profile::{ProfileOptions, Table, WheelSamples};
use wheeltrack::rail::{band_levels, Generation, RailSpectrum};
use wheeltrack::scenario::Scenario;
use wheeltrack::wheel::WheelTread;
use wheeltrack::{Driver, Simulation};

const R: f64 = 0.46;

/// A known harmonic wheel: eq. 16 with distinct orders.
fn known_harmonics() -> Vec<Harmonic> {
    [(0.125e-3, 1, 3.0 * PI / 8.0), (0.05e-3, 3, -PI / 8.0), (0.025e-3, 4, 0.0), (0.005e-3, 12, 1.0), (0.01e-3, 20, 2.5)]
        .into_iter()
        .map(|(amplitude, order, phase)| Harmonic { amplitude, order, phase })
        .collect()
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("wheeltrack-profiles-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The known wheel sampled at `n` equal angles, as a `angle_deg,deficit_m` file.
fn sampled_wheel_file(dir: &Path, n: usize) -> PathBuf {
    let tread = WheelTread::new(&WheelDefects { harmonics: known_harmonics(), ..Default::default() }, R);
    let mut text = String::from("# sampled from known_harmonics()\nangle_deg,deficit_m\n");
    for j in 0..n {
        let deg = 360.0 * j as f64 / n as f64;
        text.push_str(&format!("{deg},{}\n", tread.deficit(deg.to_radians())));
    }
    let path = dir.join("wheel.csv");
    std::fs::write(&path, text).unwrap();
    path
}

fn wrap(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

#[test]
fn the_spectrum_recovers_each_harmonic() {
    let dir = temp_dir("spectrum");
    let samples = WheelSamples::read(&sampled_wheel_file(&dir, 360)).unwrap();
    let spectrum = samples.spectrum();
    assert_eq!(spectrum.orders.len(), 180);
    let (mut worst_amplitude, mut worst_phase) = (0.0f64, 0.0f64);
    for h in known_harmonics() {
        let got = &spectrum.orders[h.order as usize - 1];
        assert_eq!(got.order, h.order);
        worst_amplitude = worst_amplitude.max((got.amplitude - h.amplitude).abs() / h.amplitude);
        worst_phase = worst_phase.max(wrap(got.phase - h.phase).abs());
    }
    let others = spectrum.orders.iter().filter(|o| !known_harmonics().iter().any(|h| h.order == o.order));
    let leak = others.fold(0.0f64, |m, o| m.max(o.amplitude));
    println!("360 samples: worst amplitude error {worst_amplitude:.2e} relative, worst phase error {worst_phase:.2e} rad, largest other order {leak:.2e} m, mean {:.2e} m", spectrum.mean);
    assert!(worst_amplitude <= 1e-9, "{worst_amplitude}");
    assert!(worst_phase <= 1e-9, "{worst_phase}");
    assert!(leak < 1e-17);
}

fn harmonic_toml(list: &[Harmonic]) -> String {
    list.iter().map(|h| format!("[[wheel1.harmonics]]\namplitude = {}\norder = {}\nphase = {}\n", h.amplitude, h.order, h.phase)).collect()
}

fn force_history(scenario: &Scenario, duration: f64) -> Vec<[f64; 2]> {
    let mut sim = Simulation::new(scenario.params.clone()).unwrap();
    let step = 1e-4;
    let mut out = Vec::new();
    for k in 0..=(duration / step).round() as usize {
        sim.step_to(k as f64 * step).unwrap();
        let o = sim.outputs();
        out.push([o.wheels[0].contact_force, o.wheels[1].contact_force]);
    }
    out
}

#[test]
fn a_sampled_profile_reproduces_the_harmonic_run() {
    let dir = temp_dir("roundtrip");
    sampled_wheel_file(&dir, 360);
    let base = "duration = 0.03\nspeed_kmh = 120\n";
    let harmonic = Scenario::from_toml_str(&format!("{base}{}", harmonic_toml(&known_harmonics())), "harmonic.toml").unwrap();
    let file = dir.join("profile.toml");
    std::fs::write(&file, format!("{base}[wheel1.profile]\nfile = \"wheel.csv\"\n")).unwrap();
    let profiled = Scenario::load(&file).unwrap();
    let (a, b) = (force_history(&harmonic, 0.03), force_history(&profiled, 0.03));
    let peak = a.iter().fold(0.0f64, |m, f| m.max(f[0]));
    let worst = a.iter().zip(&b).fold(0.0f64, |m, (x, y)| m.max((x[0] - y[0]).abs()).max((x[1] - y[1]).abs()));
    let swing = a.iter().fold(0.0f64, |m, f| m.max((f[0] - a[0][0]).abs()));
    println!("harmonic run: peak {peak:.3} N (swing {swing:.3} N); profile run differs by at most {worst:.3e} N = {:.2e} of the peak", worst / peak);
    assert!(swing > 100.0, "the wheel must load the track dynamically: {swing}");
    assert!(worst <= 1e-6 * peak, "{worst}");
}

#[test]
fn options_low_pass_and_remove_orders() {
    let dir = temp_dir("options");
    let samples = WheelSamples::read(&sampled_wheel_file(&dir, 360)).unwrap();
    let spectrum = samples.spectrum();
    let all = spectrum.harmonics(&ProfileOptions::default());
    assert_eq!(all.iter().map(|h| h.order).collect::<Vec<_>>(), vec![1, 3, 4, 12, 20]);
    let low = spectrum.harmonics(&ProfileOptions { max_order: Some(10), remove_eccentricity: true, ..Default::default() });
    assert_eq!(low.iter().map(|h| h.order).collect::<Vec<_>>(), vec![3, 4]);
    // A mean kept is order 0: a constant deficit.
    let shifted = Table::parse("deficit_mm\n0.1\n0.1\n0.1\n0.1\n0.1\n0.1\n0.1\n0.1\n", "const.csv").unwrap();
    let s = WheelSamples::from_table(&shifted).unwrap().spectrum();
    assert!((s.mean - 1e-4).abs() < 1e-18);
    let kept = s.harmonics(&ProfileOptions { remove_mean: false, ..Default::default() });
    let tread = WheelTread::new(&WheelDefects { profile: Some(wheeltrack::profile::WheelProfile { file: "c".into(), harmonics: kept }), ..Default::default() }, R);
    assert!((tread.deficit(1.234) - 1e-4).abs() < 1e-18);
    // deviation_mm is r − R: the deficit is its negative.
    let dev = Table::parse("angle_deg deviation_mm\n0 0.1\n45 0\n90 0\n135 0\n180 0\n225 0\n270 0\n315 0\n", "dev.csv").unwrap();
    let s = WheelSamples::from_table(&dev).unwrap();
    assert!((s.deficits[0] + 1e-4).abs() < 1e-18 && s.equally_spaced);
    // Irregular angles go through the periodic spline, exact at the samples.
    let uneven = "angle_deg,deficit_m\n0,0\n40,1e-4\n90,2e-4\n130,1e-4\n180,0\n220,-1e-4\n270,-2e-4\n320,-1e-4\n";
    let s = WheelSamples::from_table(&Table::parse(uneven, "uneven.csv").unwrap()).unwrap();
    assert!(!s.equally_spaced);
    let h = s.spectrum().harmonics(&ProfileOptions { remove_mean: false, ..Default::default() });
    let tread = WheelTread::new(&WheelDefects { profile: Some(wheeltrack::profile::WheelProfile { file: "u".into(), harmonics: h }), ..Default::default() }, R);
    let worst = s.angles.iter().zip(&s.deficits).fold(0.0f64, |m, (a, e)| m.max((tread.deficit(*a) - e).abs()));
    println!("irregular angles: largest miss at the samples {worst:.2e} m (amplitude 2e-4 m)");
    assert!(worst < 1e-9 * 2e-4, "{worst}");
}

/// Each class of bad file: one error naming the file, the line and the reason.
#[test]
fn bad_wheel_files_name_file_line_and_reason() {
    let dir = temp_dir("bad");
    let eight = |rows: &str| format!("angle_deg,deficit_m\n{rows}");
    let good: Vec<String> = (0..8).map(|j| format!("{},0", 45 * j)).collect();
    let with = |k: usize, row: &str| {
        let mut r = good.clone();
        r[k] = row.to_string();
        eight(&(r.join("\n") + "\n"))
    };
    let cases: Vec<(&str, String, Option<usize>, &str)> = vec![
        ("unsorted", with(3, "80,0"), Some(5), "not increasing"),
        ("duplicate", with(3, "90,0"), Some(5), "duplicate angle"),
        ("nonfinite", with(2, "90,nan"), Some(4), "non-finite"),
        ("infinite", with(2, "90,inf"), Some(4), "non-finite"),
        ("gap", eight("0,0\n1,0\n2,0\n3,0\n4,0\n5,0\n6,0\n300,0\n"), Some(9), "gap of"),
        ("wrapgap", eight("0,0\n20,0\n40,0\n60,0\n80,0\n100,0\n120,0\n140,0\n"), Some(9), "over 360°"),
        ("few", eight("0,0\n90,0\n180,0\n"), None, "at least 8"),
        ("noheader", "0,0\n1,0\n".into(), Some(1), "header"),
        ("column", "angle_deg,radius_m\n0,0\n".into(), Some(1), "unknown column"),
        ("text", with(1, "45,abc"), Some(3), "not a number"),
        ("ragged", with(1, "45"), Some(3), "header names 2 columns"),
        ("range", with(7, "360,0"), Some(9), "[0, 360)"),
        // An angle a hair above its neighbour: the spline divided by ~0 and
        // every order came out NaN (the profile was silently dropped).
        ("nearduplicate", with(1, "1e-320,1e-5"), Some(3), "duplicate angle"),
        ("deep", with(2, "90,0.06"), Some(4), "|deficit| < 0.05 m"),
        ("huge", with(2, "90,1e308"), Some(4), "|deficit| < 0.05 m"),
        ("many", eight(&(0..20_001).map(|j| format!("{},0\n", j as f64 * 360.0 / 20_001.0)).collect::<String>()), None, "at most 20000"),
    ];
    for (name, text, line, reason) in cases {
        let path = dir.join(format!("{name}.csv"));
        std::fs::write(&path, &text).unwrap();
        let err = WheelSamples::read(&path).unwrap_err().to_string();
        println!("{name}: {err}");
        assert!(err.contains(&path.display().to_string()), "{name}: {err}");
        if let Some(line) = line {
            assert!(err.contains(&format!("line {line}:")), "{name}: {err}");
        }
        assert!(err.contains(reason), "{name}: {err}");
        // Through a scenario: the scenario, the key and the same message.
        let scenario = dir.join(format!("{name}.toml"));
        std::fs::write(&scenario, format!("duration = 0.01\n[wheel1.profile]\nfile = \"{name}.csv\"\n")).unwrap();
        let err2 = Scenario::load(&scenario).unwrap_err().to_string();
        assert!(err2.contains("wheel1.profile") && err2.contains(&err), "{err2}");
    }
    // Rail files: the same classes.
    let rail = |rows: &str| format!("position_m,height_mm\n{rows}");
    let rows: Vec<String> = (0..8).map(|j| format!("{},0", j as f64 * 0.1)).collect();
    let mut unsorted = rows.clone();
    unsorted.swap(3, 4);
    let mut duplicate = rows.clone();
    duplicate[4] = duplicate[3].clone();
    let mut gap = rows.clone();
    gap[7] = "5.0,0".into();
    for (name, text, reason) in [
        ("r-unsorted", rail(&(unsorted.join("\n") + "\n")), "not increasing"),
        ("r-duplicate", rail(&(duplicate.join("\n") + "\n")), "duplicate position"),
        ("r-gap", rail(&(gap.join("\n") + "\n")), "gap of"),
        ("r-nan", rail("0,0\n0.1,NaN\n"), "non-finite"),
        ("r-few", rail("0,0\n0.1,0\n"), "at least 8"),
        ("r-far", rail(&(0..8).map(|j| format!("{},0\n", -1e308 + j as f64 * 2.5e307)).collect::<String>()), "|position| <= 10000000 m"),
        ("r-deep", rail(&(0..8).map(|j| format!("{},{}\n", j as f64 * 0.1, if j == 3 { 60.0 } else { 0.0 })).collect::<String>()), "allowed in (-0.05, 0.05) m"),
        ("r-nearduplicate", rail("0,0\n0.1,0\n0.2,0\n0.3,0\n0.3000000000000001,0\n0.5,0\n0.6,0\n0.7,0\n"), "duplicate position"),
    ] {
        let path = dir.join(format!("{name}.csv"));
        std::fs::write(&path, &text).unwrap();
        let err = wheeltrack::rail::RailProfile::read(&path).unwrap_err().to_string();
        println!("{name}: {err}");
        assert!(err.contains(&path.display().to_string()) && err.contains(reason), "{name}: {err}");
    }
}

/// The spectra's constants against their published values, typed here
/// from the sources rather than taken from the code (issue 34: the band
/// test below compares the generator with the code's own `psd`).
///
/// - ISO 3095:2013 limit rail roughness: the 1/3-octave levels of CNOSSOS-EU
///   Table G-1, second table, class E "EN ISO 3095:2013 (well maintained and
///   very smooth)" (Directive (EU) 2015/996 Appendix G as replaced by
///   Delegated Directive (EU) 2021/1226, Annex point (20)(a)), the 400 mm to
///   3.15 mm bands (ISO 3095:2013 Figure 2's range). Each band's level is
///   recomputed from the code's PSD by integrating it over the band's
///   wavenumbers (midpoint rule), not from its own band formula: measured
///   within 4e-13 dB of the table, bound 1e-9 dB (a one-digit change of the
///   table's 0.1 dB fails it by 1e8 times).
/// - FRA classes 1–6, vertical profile (Hamid & Yang 1981, as tabulated in
///   Garg & Dukkipati 1984, "Dynamics of Railway Vehicle Systems", §4): S =
///   k A_v Ω_c² / (Ω² (Ω² + Ω_c²)), k = 0.25, Ω_c = 0.8245 rad/m, A_v =
///   1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339 cm²·rad/m.
/// - German low / high disturbance (Zhai 2020, "Vehicle–Track Coupled
///   Dynamics", §2.5): S = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²)), Ω_c = 0.8246,
///   Ω_r = 0.0206 rad/m, A_v = 4.032e-7 and 1.080e-6 m·rad.
///
/// FRA and German: the PSD at 200 wavenumbers over 0.5–300 m within 1e-12
/// relative of the published formula with these constants (measured: 0, the
/// same arithmetic; a changed constant's last digit moves it by >= 1e-5); and the ordering the literature states (class 6 the
/// smoothest FRA class, class 1 the roughest; high disturbance rougher than low).
#[test]
fn the_rail_spectra_are_the_published_ones() {
    // CNOSSOS-EU Table G-1 (second table), class E = EN ISO 3095:2013: (wavelength mm, dB re 1 µm).
    const ISO_3095_PUBLISHED: [(f64, f64); 22] = [
        (400.0, 17.1), (315.0, 15.0), (250.0, 13.0), (200.0, 11.0), (160.0, 9.0), (125.0, 7.0),
        (100.0, 4.9), (80.0, 2.9), (63.0, 0.9), (50.0, -1.1), (40.0, -3.2), (31.5, -5.0),
        (25.0, -5.6), (20.0, -6.2), (16.0, -6.8), (12.5, -7.4), (10.0, -8.0), (8.0, -8.6),
        (6.3, -9.2), (5.0, -9.8), (4.0, -10.4), (3.15, -11.0),
    ];
    let mut worst_db = 0.0f64;
    for (lambda_mm, published) in ISO_3095_PUBLISHED {
        // The 1/3-octave band of nominal centre lambda: exact centre 10^(n/10) m, edges 10^(±0.05).
        let n = (10.0 * (lambda_mm * 1e-3f64).log10()).round() as i32;
        let centre = 10f64.powf(n as f64 / 10.0);
        assert!((centre / (lambda_mm * 1e-3) - 1.0).abs() < 0.02, "{lambda_mm} mm is band {n}");
        let (lo, hi) = (centre * 10f64.powf(-0.05), centre * 10f64.powf(0.05));
        let (k_lo, k_hi) = (2.0 * PI / hi, 2.0 * PI / lo);
        let points = 4000;
        let dk = (k_hi - k_lo) / points as f64;
        let mean_square: f64 = (0..points).map(|j| RailSpectrum::Iso3095.psd(k_lo + (j as f64 + 0.5) * dk, 0) * dk).sum();
        let level = 10.0 * (mean_square / 1e-12).log10();
        worst_db = worst_db.max((level - published).abs());
        assert!((level - published).abs() <= 1e-9, "ISO 3095 band {lambda_mm} mm: {level:.4} dB, published {published} dB");
    }
    // Outside Figure 2's range the code generates nothing.
    for lambda in [0.6, 2.5e-3] {
        assert_eq!(RailSpectrum::Iso3095.psd(2.0 * PI / lambda, 0), 0.0, "{lambda} m");
    }
    println!("ISO 3095 limit: every band within {worst_db:.1e} dB of CNOSSOS-EU Table G-1 class E");

    const FRA_AV_CM2: [f64; 6] = [1.2107, 1.0181, 0.6816, 0.5376, 0.2095, 0.0339];
    let fra = |omega: f64, class: usize| {
        let (k, wc, av) = (0.25, 0.8245, FRA_AV_CM2[class - 1] * 1e-4);
        k * av * wc * wc / (omega * omega * (omega * omega + wc * wc))
    };
    let german = |omega: f64, av: f64| {
        let (wc, wr) = (0.8246, 0.0206);
        av * wc * wc / ((omega * omega + wr * wr) * (omega * omega + wc * wc))
    };
    let mut worst = 0.0f64;
    for j in 0..200 {
        // Wavelengths 0.5 m to 300 m, log-spaced.
        let lambda = 0.5 * (600f64).powf(j as f64 / 199.0);
        let omega = 2.0 * PI / lambda;
        for class in 1..=6 {
            let (code, published) = (RailSpectrum::Fra.psd(omega, class as u32), fra(omega, class));
            worst = worst.max((code / published - 1.0).abs());
        }
        for (spectrum, av) in [(RailSpectrum::GermanLow, 4.032e-7), (RailSpectrum::GermanHigh, 1.080e-6)] {
            worst = worst.max((spectrum.psd(omega, 0) / german(omega, av) - 1.0).abs());
        }
        let by_class: Vec<f64> = (1..=6).map(|c| RailSpectrum::Fra.psd(omega, c)).collect();
        assert!(by_class.windows(2).all(|w| w[0] > w[1]), "FRA class 1 roughest to class 6 smoothest at {lambda} m");
        assert!(RailSpectrum::GermanHigh.psd(omega, 0) > RailSpectrum::GermanLow.psd(omega, 0));
    }
    println!("FRA classes 1-6 and German low/high: the published formulas within {worst:.1e} relative");
    assert!(worst <= 1e-12, "{worst}");
}

/// The PSD of 100 realisations within ±1 dB of the target in every band inside the stated range.
#[test]
fn generated_rail_irregularities_follow_their_spectra() {
    let cases = [
        Generation { spectrum: RailSpectrum::Fra, class: 4, min_wavelength: 1.0, max_wavelength: 30.0, start: 0.0, length: 3000.0, seed: 0, spacing: 0.0 },
        Generation { spectrum: RailSpectrum::GermanHigh, class: 0, min_wavelength: 2.0, max_wavelength: 50.0, start: 0.0, length: 5000.0, seed: 0, spacing: 0.0 },
        // The whole ISO 3095:2013 range: the 3.15 mm band's lower edge to the 40 cm band's upper edge.
        Generation { spectrum: RailSpectrum::Iso3095, class: 0, min_wavelength: RailSpectrum::Iso3095.wavelength_range().0, max_wavelength: RailSpectrum::Iso3095.wavelength_range().1, start: 0.0, length: 60.0, seed: 0, spacing: 0.0 },
    ];
    for case in cases {
        case.validate("test").unwrap();
        let realisations = 100;
        let mut sums: Vec<(f64, f64)> = Vec::new();
        // The realisations on two threads (issue 34: this test was the
        // file's 10 s, one core's), summed in the order of their seeds.
        let levels = common::in_parallel((0..realisations).collect(), 2, |seed| {
            let profile = Generation { seed, ..case }.generate();
            band_levels(&profile.values, profile.spacing)
        });
        for bands in levels {
            for b in bands {
                match sums.iter_mut().find(|(c, _)| (*c - b.centre).abs() < 1e-9 * c.abs()) {
                    Some((_, s)) => *s += b.mean_square,
                    None => sums.push((b.centre, b.mean_square)),
                }
            }
        }
        let mut worst = 0.0f64;
        let mut checked = 0;
        println!("{:?} {}–{} m: band centre, estimated, target (dB re 1 µm)", case.spectrum, case.min_wavelength, case.max_wavelength);
        for (centre, sum) in sums {
            let n = wheeltrack::profile::band_index(centre);
            let (lo, _, hi) = wheeltrack::profile::band(n);
            if lo < case.min_wavelength || hi > case.max_wavelength {
                continue;
            }
            let estimate = 10.0 * (sum / realisations as f64 / 1e-12).log10();
            let target = 10.0 * (case.band_mean_square(n) / 1e-12).log10();
            println!("  {centre:8.4} m  {estimate:7.2}  {target:7.2}  {:+.3}", estimate - target);
            worst = worst.max((estimate - target).abs());
            checked += 1;
        }
        assert!(checked >= 10, "{checked} bands");
        assert!(worst <= 1.0, "{:?}: {worst} dB", case.spectrum);
        // docs/validation.md §5 states 0.12 dB (measured 0.116 FRA, 0.103
        // German high, 0.056 ISO 3095; the seeds fixed); bound 0.4 dB (issue 34).
        assert!(worst <= 0.4, "{:?}: {worst} dB", case.spectrum);
    }
}

fn irregular_half_car() -> wheeltrack::Params {
    let text = "duration = 0.01\n[track.irregularity]\nspectrum = \"iso3095\"\nlength = 20\nseed = 7\n";
    Scenario::from_toml_str(text, "rail.toml").unwrap().params
}

/// The rear wheel meets what the front wheel met, `2·l_t / v` later.
#[test]
fn the_rear_wheel_meets_the_front_wheels_rail_later() {
    let params = irregular_half_car();
    let lt = params.vehicle.half_wheelbase;
    let mut sim = Simulation::new(params.clone()).unwrap();
    let v = params.speed.0;
    let delay = 2.0 * lt / v;
    let mut worst = 0.0f64;
    let mut largest = 0.0f64;
    let system = sim.system().clone();
    for k in 0..2000 {
        let t = k as f64 * 1e-5;
        let front = system.rail_irregularity(0, v * t);
        let rear = system.rail_irregularity(1, v * (t + delay));
        worst = worst.max((front - rear).abs());
        largest = largest.max(front.abs());
    }
    println!("rail under the front wheel at t vs the rear at t + 2·l_t/v = {delay:.5} s: largest difference {worst:.2e} m (r up to {largest:.2e} m)");
    assert!(largest > 1e-6);
    assert!(worst <= 1e-12 * largest.max(1e-9), "{worst}");
    // The FMI input adds to the profile.
    sim.set_rail_irregularity(1, 1e-5).unwrap();
    let s = 0.3;
    assert!((sim.system().rail_irregularity(1, s) - system.rail_irregularity(1, s) - 1e-5).abs() < 1e-18);
    // And the run feels it: a rough rail changes the contact force.
    sim.set_rail_irregularity(1, 0.0).unwrap();
    sim.step_to(0.01).unwrap();
    let mut smooth = params.clone();
    smooth.track.irregularity = None;
    let mut plain = Simulation::new(smooth).unwrap();
    plain.step_to(0.01).unwrap();
    let (a, b) = (sim.outputs().wheels[0].contact_force, plain.outputs().wheels[0].contact_force);
    println!("contact force at 0.01 s: rough rail {a:.1} N, smooth {b:.1} N");
    assert!((a - b).abs() > 1.0);
}

#[test]
fn rail_files_are_read_with_their_units_and_sign() {
    let dir = temp_dir("railfile");
    let mut text = String::from("position_m,height_mm\n");
    for j in 0..100 {
        let x = j as f64 * 0.05;
        text.push_str(&format!("{x},{}\n", (2.0 * PI * x / 0.5).sin() * 0.01));
    }
    std::fs::write(dir.join("rail.csv"), text).unwrap();
    std::fs::write(dir.join("s.toml"), "duration = 0.01\n[track.irregularity]\nfile = \"rail.csv\"\n").unwrap();
    let s = Scenario::load(&dir.join("s.toml")).unwrap();
    let p = s.params.track.irregularity.as_ref().unwrap().profile.as_ref().unwrap();
    // height +0.01 mm is r = −1e-5 m (a dip is positive).
    assert!((p.value(0.15) + 1e-5 * (0.6 * PI).sin()).abs() < 1e-15, "{}", p.value(0.15));
    assert!((p.value(0.125) + 1e-5).abs() < 1e-7, "{}", p.value(0.125));
    assert_eq!(p.value(-0.1), 0.0);
    assert_eq!(p.spacing, 0.05);
}

fn cli(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack")).args(args).output().unwrap()
}

/// `profile --harmonics K` prints tables the scenario format reads back to
/// the same wheel (eq. 16's phase convention), and the report and figure.
#[test]
fn the_profile_command_round_trips_through_harmonic_tables() {
    let dir = temp_dir("cli");
    let file = sampled_wheel_file(&dir, 360);
    let out = cli(&["profile", file.to_str().unwrap(), "--harmonics", "20"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let tables = String::from_utf8(out.stdout).unwrap();
    let scenario = Scenario::from_toml_str(&format!("duration = 0.01\n{tables}"), "h.toml").unwrap();
    let read = &scenario.params.wheels[0].harmonics;
    assert_eq!(read.len(), 20);
    let (original, back) = (
        WheelTread::new(&WheelDefects { harmonics: known_harmonics(), ..Default::default() }, R),
        WheelTread::new(&WheelDefects { harmonics: read.clone(), ..Default::default() }, R),
    );
    let worst = (0..3600).map(|j| j as f64 * 2.0 * PI / 3600.0).fold(0.0f64, |m, a| m.max((original.deficit(a) - back.deficit(a)).abs()));
    println!("--harmonics 20 read back: largest deficit difference {worst:.2e} m over 3600 angles");
    assert!(worst < 1e-15);
    for h in known_harmonics() {
        let got = &read[h.order as usize - 1];
        assert!((got.amplitude - h.amplitude).abs() <= 1e-9 * h.amplitude && wrap(got.phase - h.phase).abs() <= 1e-9);
    }
    // The report and the figure.
    let svg = dir.join("w.svg");
    let out = cli(&["profile", file.to_str().unwrap(), "--svg", svg.to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("1/3-octave band") && text.contains("phase chi (deg)"), "{text}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    // A rail profile.
    let rail = Generation { spectrum: RailSpectrum::Iso3095, class: 0, min_wavelength: 0.01, max_wavelength: 0.25, start: 0.0, length: 10.0, seed: 3, spacing: 0.0 }.generate();
    let mut csv = String::from("position_m,dip_m\n");
    for (j, v) in rail.values.iter().enumerate() {
        csv.push_str(&format!("{},{v}\n", j as f64 * rail.spacing));
    }
    let rail_file = dir.join("rail.csv");
    std::fs::write(&rail_file, csv).unwrap();
    // Run in `dir`: the figure goes to the working directory by default.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack")).arg("profile").arg(&rail_file).current_dir(&dir).output().unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8(out.stdout).unwrap().contains("rail profile"));
    assert!(dir.join("rail.svg").exists());
    // A bad file: one error naming file, line and reason, and no output at all.
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "angle_deg,deficit_m\n0,0\n90,0\n45,0\n135,0\n180,0\n225,0\n270,0\n315,0\n").unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack")).arg("profile").arg(&bad).current_dir(&dir).output().unwrap();
    assert!(!out.status.success() && out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("bad.csv: line 4: angles not increasing"), "{err}");
    assert!(!dir.join("bad.svg").exists());
}

/// On the moving track the rail profile stays fixed to the track while the
/// window follows the vehicle: the run matches the finite track's.
#[test]
fn the_moving_track_meets_the_same_rail() {
    let mut finite = irregular_half_car();
    finite.track.sleepers = 40;
    let mut moving = finite.clone();
    moving.track.kind = wheeltrack::params::TrackKind::Moving;
    let (mut a, mut b) = (Simulation::new(finite).unwrap(), Simulation::new(moving).unwrap());
    let (mut worst, mut swing, mut base) = (0.0f64, 0.0f64, f64::NAN);
    for k in 1..=300 {
        let t = k as f64 * 1e-4;
        a.step_to(t).unwrap();
        b.step_to(t).unwrap();
        let (fa, fb) = (a.outputs().wheels[0].contact_force, b.outputs().wheels[0].contact_force);
        if base.is_nan() {
            base = fa;
        }
        swing = swing.max((fa - base).abs());
        worst = worst.max((fa - fb).abs());
    }
    println!("rough rail, finite vs moving track over 0.03 s: force swing {swing:.1} N, largest difference {worst:.2} N");
    assert!(swing > 1000.0, "{swing}");
    assert!(worst < 0.02 * swing, "{worst} vs {swing}");
}

/// A rail raised or lowered by the same amount everywhere moves the wheels
/// with it and changes no force: the contact forces of a wheel with a 1 mm
/// CRF on a rail raised (and on one lowered) by 1 mm equal those on the
/// plain rail to rounding, and the static loads are the wheel loads. (A
/// raised rail once dropped the bedding's springs: the scan for loaded
/// springs took the tread's lowest deficit as that of tread and rail, so a
/// rail raised more than the static penetration carried no wheel at all.)
#[test]
fn a_uniformly_raised_or_lowered_rail_changes_no_force() {
    let dir = temp_dir("uniform");
    let crf = "[[wheel1.flats]]\ntype = \"completely_rounded\"\ndepth = 1e-3\nlength = 0.095\nposition_deg = 30\n";
    let plain = Scenario::from_toml_str(&format!("duration = 0.06\n[contact]\nmodel = \"winkler\"\n{crf}"), "plain.toml").unwrap();
    let reference = force_history(&plain, 0.06);
    let peak = reference.iter().map(|f| f[0]).fold(0.0, f64::max);
    for offset in [-1e-3, -1e-4, 1e-3] {
        let mut text = String::from("position_m,dip_m\n");
        for j in 0..=200 {
            text.push_str(&format!("{},{offset}\n", j as f64 * 0.1 - 5.0));
        }
        std::fs::write(dir.join("rail.csv"), text).unwrap();
        std::fs::write(dir.join("s.toml"), format!("duration = 0.06\n[contact]\nmodel = \"winkler\"\n[track.irregularity]\nfile = \"rail.csv\"\n{crf}")).unwrap();
        let shifted = Scenario::load(&dir.join("s.toml")).unwrap();
        let history = force_history(&shifted, 0.06);
        let worst = reference.iter().zip(&history).map(|(a, b)| (a[0] - b[0]).abs().max((a[1] - b[1]).abs())).fold(0.0, f64::max);
        println!("rail moved by {:+.1e} m (dip): contact forces within {:.2e} of the peak {:.1} N", offset, worst / peak, peak);
        assert!(worst <= 1e-9 * peak, "offset {offset}: forces differ by {worst} N");
    }
}

/// `--radius` beyond any wheel (1e308 m printed an infinite wavelength).
#[test]
fn the_profile_command_refuses_a_radius_beyond_any_wheel() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("profiles/worn_wheel.csv");
    for radius in ["1e308", "0", "11"] {
        let o = cli(&["profile", file.to_str().unwrap(), "--radius", radius, "--svg", "/dev/null"]);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{radius}: {stderr}");
        assert!(stderr.contains("--radius") && stderr.contains("in (0, 10] m"), "{radius}: {stderr}");
    }
}

/// Issue 26: a profile saved with a UTF-8 byte-order mark (a spreadsheet's
/// "CSV UTF-8") reads the same as without; its first column was named
/// "\u{feff}angle_deg" and unknown. A 10 MB header field or value is
/// echoed clipped, in an error line under 300 bytes; `file = "/dev/zero"`
/// and a file over 64 MiB are refused before they are read.
#[test]
fn profile_files_with_a_bom_huge_fields_or_no_end() {
    let dir = temp_dir("input");
    let plain = sampled_wheel_file(&dir, 64);
    let bom = dir.join("bom.csv");
    std::fs::write(&bom, [b"\xEF\xBB\xBF".as_slice(), &std::fs::read(&plain).unwrap()].concat()).unwrap();
    assert_eq!(WheelSamples::read(&bom).unwrap(), WheelSamples::read(&plain).unwrap());
    let rail = dir.join("rail.csv");
    let rows: String = (0..16).map(|j| format!("{},{}\n", j as f64 * 0.1, 1e-4 * j as f64)).collect();
    std::fs::write(&rail, format!("\u{feff}position_m,dip_m\n{rows}")).unwrap();
    assert_eq!(wheeltrack::rail::RailProfile::read(&rail).unwrap().values.len(), 16);

    let huge = "x".repeat(10_000_000);
    for (name, text, reason) in [
        ("header", format!("angle_deg,{huge}\n0,0\n"), "unknown column"),
        ("value", format!("angle_deg,deficit_m\n0,{huge}\n"), "is not a number"),
        ("digits", format!("angle_deg,deficit_m\n0,1{}\n", "0".repeat(10_000_000)), "non-finite"),
    ] {
        let path = dir.join(format!("{name}.csv"));
        std::fs::write(&path, text).unwrap();
        let e = WheelSamples::read(&path).unwrap_err().to_string();
        assert!(e.contains(reason) && e.len() < 300, "{name}: {} bytes: {}", e.len(), e.chars().take(300).collect::<String>());
        assert!(e.contains(&format!("{}…", &huge[..80])) || name == "digits", "{name}: {e}");
    }

    let refused = |file: &str| {
        let scenario = dir.join("wheel.toml");
        std::fs::write(&scenario, format!("duration = 0.01\n[wheel1.profile]\nfile = \"{file}\"\n")).unwrap();
        Scenario::load(&scenario).unwrap_err().to_string()
    };
    let e = refused("/dev/zero");
    assert!(e.ends_with("wheel1.profile: /dev/zero: cannot read: not a regular file but a character device"), "{e}");
    let sparse = dir.join("sparse.csv");
    std::fs::File::create(&sparse).unwrap().set_len(64 * 1024 * 1024 + 1).unwrap();
    let e = refused("sparse.csv");
    assert!(e.ends_with("cannot read: 67108865 bytes, larger than the 64 MiB (67108864 bytes) an input file may have"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

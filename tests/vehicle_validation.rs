//! Validation cases V4–V8 of model.md §10 (half vehicle, contact, defects)
//! and the convergence studies that set the defaults of `n_c`, `δ_b` and `h`.
//! Run in release mode: `cargo test --release --test vehicle_validation`.

use wheeltrack::contact::ContactPatch;
use wheeltrack::params::{ContactModel, ContactParams, Flat, FlatShape, FlatType, Harmonic, Params, Speed};
use wheeltrack::{Driver, Simulation};

/// Angle at which the test defects sit: they reach the rail after `R·0.6 ≈ 0.28 m`.
const DEFECT_ANGLE: f64 = 0.6;

fn kmh(v: f64) -> Speed {
    Speed(v / 3.6)
}

/// A paper-shape CRF of the given depth and length on the front wheel.
fn with_crf(mut p: Params, depth: f64, length: f64) -> Params {
    p.wheels[0].flats = vec![Flat {
        kind: FlatType::CompletelyRounded,
        depth,
        length: Some(length),
        position: DEFECT_ANGLE,
        shape: FlatShape::Paper,
    }];
    p
}

/// What a run records at every sample of `sample` seconds.
struct History {
    contact_force: Vec<f64>,
    rail_displacement: Vec<f64>,
    in_contact: Vec<bool>,
    peak_contact_force: f64,
    static_load: f64,
}

fn run(p: Params, duration: f64, sample: f64) -> History {
    let static_load = p.vehicle.static_wheel_load(0);
    let mut sim = Simulation::new(p).expect("valid parameters");
    let n = (duration / sample).round() as usize;
    let mut h = History {
        contact_force: Vec::with_capacity(n),
        rail_displacement: Vec::with_capacity(n),
        in_contact: Vec::with_capacity(n),
        peak_contact_force: 0.0,
        static_load,
    };
    for k in 1..=n {
        sim.step_to(k as f64 * sample).expect("simulation runs");
        let w = sim.outputs().wheels[0];
        h.contact_force.push(w.contact_force);
        h.rail_displacement.push(w.rail_displacement);
        h.in_contact.push(w.in_contact);
    }
    h.peak_contact_force = sim.outputs().wheels[0].peak_contact_force;
    h
}

/// Duration that carries a defect at `DEFECT_ANGLE` over the rail and 0.3 m beyond.
fn flat_passage(p: &Params) -> f64 {
    (DEFECT_ANGLE * p.vehicle.wheel_radius + 0.3) / p.speed.0
}

fn peak_force_of_flat(p: Params) -> f64 {
    let d = flat_passage(&p);
    run(p, d, 1e-4).peak_contact_force
}

fn relative_change(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn v4_bedding_matches_hertz_for_a_round_wheel_at_30_kmh() {
    let base = Params { speed: kmh(30.0), ..Params::default() };
    let mut hertz = base.clone();
    hertz.contact.model = ContactModel::Hertz;
    let duration = 0.4; // 3.3 m: the front wheel crosses five and a half spans
    let w = run(base, duration, 1e-3);
    let h = run(hertz, duration, 1e-3);
    let peak_rail = h.rail_displacement.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let mut worst_force: f64 = 0.0;
    let mut worst_rail: f64 = 0.0;
    for i in 0..h.contact_force.len() {
        worst_force = worst_force.max(relative_change(w.contact_force[i], h.contact_force[i]));
        worst_rail = worst_rail.max((w.rail_displacement[i] - h.rail_displacement[i]).abs() / peak_rail);
    }
    eprintln!("V4 30 km/h: force differs at most {:.4} %, rail displacement {:.4} % of peak", worst_force * 100.0, worst_rail * 100.0);
    assert!(worst_force < 0.01, "contact force differs by {:.3} %", worst_force * 100.0);
    assert!(worst_rail < 0.01, "rail displacement differs by {:.3} % of its peak", worst_rail * 100.0);
    // The stated 0.0007 % and 0.003 % (measured 0.0007 %, 0.0026 %); bounds
    // 0.003 % and 0.01 % (issue 34; model.md §10 asks 1 %).
    assert!(worst_force < 3e-5 && worst_rail < 1e-4, "{worst_force:e}, {worst_rail:e}");
    // The sleeper passing must actually modulate the force, or the comparison says nothing.
    let (lo, hi) = h.contact_force.iter().fold((f64::MAX, f64::MIN), |(a, b), &f| (a.min(f), b.max(f)));
    assert!(hi - lo > 1e-4 * h.static_load, "no dynamic variation: {lo} .. {hi}");
}

#[test]
fn v4_static_bedding_curve_matches_hertz_from_0_2_to_8_static_loads() {
    let p = Params::default();
    let radius = p.vehicle.wheel_radius;
    let patch = ContactPatch::new(&p.contact, radius);
    let g = p.contact.hertz_constant_for(radius);
    let static_load = p.vehicle.static_wheel_load(0);
    let mut worst: f64 = 0.0;
    for i in 0..=200 {
        let ratio = 0.2 * 40f64.powf(i as f64 / 200.0);
        let force = ratio * static_load;
        let approach = g * force.powf(2.0 / 3.0); // Hertz: F = (δ/G)^(3/2)
        worst = worst.max(relative_change(patch.rigid_rail_force(approach), force));
    }
    eprintln!("V4 static curve: worst deviation {:.3} %", worst * 100.0);
    assert!(worst < 0.01, "bedding deviates from Hertz by {:.3} %", worst * 100.0);
}

/// The default Hertz constant is the published one and the default bedding
/// modulus reproduces it, checked without the code's formulas (issue 34):
/// G = 4.57e-8 R^-0.149 m/N^(2/3) (Jenkins et al. 1974, for a new conical
/// tread, as in the paper and Zhai 2020), at R = 0.46 m G = 5.13057e-8
/// (evaluated by hand here); and a Winkler bedding of modulus K_W, F =
/// ∫ K_W max(δ − x²/2R, 0) dx summed here over 20 001 springs, gives the
/// Hertz force (δ/G)^(3/2) at every approach: measured within 2.5e-9 of it
/// (the sum's own error), bound 1e-8.
#[test]
fn v4_bedding_modulus_default_is_the_hertz_calibration() {
    let c = ContactParams::default();
    let r: f64 = 0.46;
    let published = 5.13057e-8;
    assert!(relative_change(c.hertz_constant_for(r), published) < 2e-6, "G = {:e}", c.hertz_constant_for(r));
    let k_w = c.bedding_modulus_for(r);
    let g = c.hertz_constant_for(r);
    let mut worst = 0.0f64;
    for delta in [2e-5, 5e-5, 1e-4, 2e-4] {
        let half = (2.0 * r * delta).sqrt();
        let springs = 20_001;
        let dx = 2.0 * half / (springs - 1) as f64;
        // Trapezoid over the contact length: the ends carry nothing.
        let bedding: f64 = (0..springs).map(|i| -half + i as f64 * dx).map(|x| k_w * (delta - x * x / (2.0 * r)).max(0.0) * dx).sum();
        worst = worst.max(relative_change(bedding, (delta / g).powf(1.5)));
    }
    eprintln!("V4 Winkler bedding against Hertz: {worst:.1e}");
    assert!(worst < 1e-8, "{worst:e}");
}

#[test]
fn v5_round_wheel_at_rest_stays_in_static_equilibrium() {
    let mut worst = 0.0f64;
    for model in [ContactModel::Winkler, ContactModel::Hertz] {
        let mut p = Params { speed: Speed(0.0), ..Params::default() };
        p.contact.model = model;
        let static_load = p.vehicle.static_wheel_load(0);
        let mut sim = Simulation::new(p).unwrap();
        let start = sim.outputs();
        for k in 1..=100 {
            sim.step_to(k as f64 * 2e-3).unwrap();
            let o = sim.outputs();
            for w in &o.wheels[..o.wheel_count] {
                worst = worst.max(relative_change(w.contact_force, static_load));
                assert!(
                    relative_change(w.contact_force, static_load) < 1e-6,
                    "{model:?}: wheel force {} N vs static {static_load} N at t = {}",
                    w.contact_force,
                    o.time
                );
            }
            assert!((o.bodies[0].displacement - start.bodies[0].displacement).abs() < 1e-9);
            assert!((o.rail_observed_displacement - start.rail_observed_displacement).abs() < 1e-12);
        }
    }
    eprintln!("V5: largest |F_c/P_w - 1| at rest over 0.2 s, Winkler and Hertz: {worst:.2e}");
    // model.md §10 asks 1e-6 (above); measured 1.85e-12, bound 1e-11 (issue 34).
    assert!(worst < 1e-11, "{worst:e}");
}

#[test]
fn v6_halving_the_default_step_changes_the_1mm_flat_peak_force_below_half_a_percent() {
    let p = with_crf(Params::default(), 1e-3, 0.095);
    let mut half = p.clone();
    half.solver.step = p.solver.step / 2.0;
    let coarse = peak_force_of_flat(p);
    let fine = peak_force_of_flat(half);
    eprintln!("V6: peak {coarse:.1} N at h, {fine:.1} N at h/2: {:.4} %", relative_change(coarse, fine) * 100.0);
    assert!(
        relative_change(coarse, fine) < 0.005,
        "peak force {coarse:.1} N at h vs {fine:.1} N at h/2"
    );
    // The stated 0.004 % (measured 0.0040 %); bound 0.015 % (issue 34;
    // model.md §10 asks 0.5 %).
    assert!(relative_change(coarse, fine) < 1.5e-4, "peak force {coarse:.1} N at h vs {fine:.1} N at h/2");
}

#[test]
fn v7_deep_flat_loses_contact_shallow_flat_does_not() {
    let deep = with_crf(Params::default(), 1e-3, 0.095);
    let d = flat_passage(&deep);
    let deep = run(deep, d, 1e-5);
    assert!(deep.in_contact.iter().any(|c| !c), "1 mm flat should lose contact");
    let shallow = with_crf(Params::default(), 0.1e-3, 0.030);
    let shallow = run(shallow, d, 1e-5);
    assert!(shallow.in_contact.iter().all(|&c| c), "0.1 mm flat should stay in contact");
    // The shallow flat still excites the wheel: its peak is above the static load.
    assert!(shallow.peak_contact_force > 1.05 * shallow.static_load);
}

#[test]
fn v7_peak_force_grows_with_flat_depth() {
    let peaks: Vec<f64> = [(0.1e-3, 0.030), (0.5e-3, 0.067), (1e-3, 0.095)]
        .iter()
        .map(|&(d, l)| peak_force_of_flat(with_crf(Params::default(), d, l)))
        .collect();
    eprintln!("V7 depth 0.1/0.5/1 mm: peak forces {peaks:?} N");
    assert!(peaks[0] < peaks[1] && peaks[1] < peaks[2], "peaks {peaks:?}");
    // The figures docs/validation.md states (issue 34): 99.0 / 186.4 / 251.3 kN,
    // to their last digit (measured 98.95 / 186.42 / 251.28 kN).
    assert_stated(&peaks, &[99.0e3, 186.4e3, 251.3e3]);
}

#[test]
fn v7_peak_force_of_1mm_flat_grows_with_speed() {
    let peaks: Vec<f64> = [80.0, 120.0, 160.0]
        .iter()
        .map(|&v| peak_force_of_flat(with_crf(Params { speed: kmh(v), ..Params::default() }, 1e-3, 0.095)))
        .collect();
    eprintln!("V7 speed 80/120/160 km/h: peak forces {peaks:?} N");
    assert!(peaks[0] < peaks[1] && peaks[1] < peaks[2], "peaks {peaks:?}");
    // docs/validation.md: 210.1 / 251.3 / 268.6 kN (measured 210.10 / 251.28 / 268.58 kN).
    assert_stated(&peaks, &[210.1e3, 251.3e3, 268.6e3]);
}

/// Each of `measured` rounds to the figure stated (0.1 kN): within half a
/// unit of its last digit, so a change of the code that moves a stated
/// figure fails here, and the figure in the docs must follow.
fn assert_stated(measured: &[f64], stated: &[f64]) {
    for (m, s) in measured.iter().zip(stated) {
        assert!((m - s).abs() <= 50.0, "{m:.1} N is not the stated {:.1} kN", s / 1e3);
    }
}

#[test]
fn v8_runout_peak_force_ratio_grows_with_amplitude() {
    let mut ratios = Vec::new();
    for amplitude in [0.05e-3, 0.1e-3, 0.5e-3, 1e-3, 2e-3] {
        let mut p = Params::default();
        p.wheels[0].harmonics = vec![Harmonic { amplitude, order: 1, phase: 0.0 }];
        // One full revolution of the wheel.
        let duration = 2.0 * std::f64::consts::PI * p.vehicle.wheel_radius / p.speed.0;
        let h = run(p, duration, 1e-4);
        ratios.push(h.peak_contact_force / h.static_load);
    }
    eprintln!("V8 runout 0.05/0.1/0.5/1/2 mm: peak force ratios {ratios:?}");
    assert!(ratios.windows(2).all(|w| w[0] < w[1]), "peak force ratios {ratios:?}");
    // 2 mm runout at 120 km/h: unsprung inertia m_w·A·(v/R)² ≈ 10 kN on 67 kN.
    assert!(ratios[4] > 1.08 && ratios[4] < 1.4, "2 mm runout ratio {}", ratios[4]);
    // docs/validation.md's V8 row to its stated digits (± half a unit of
    // the last; measured 1.01503 / 1.02205 / 1.08174 / 1.15744 / 1.30978).
    for (ratio, stated) in ratios.iter().zip([1.015, 1.022, 1.082, 1.157, 1.310]) {
        assert!((ratio - stated).abs() <= 5e-4, "{ratio} is not the stated {stated}");
    }
}

#[test]
fn convergence_doubling_springs_changes_1mm_flat_peak_below_half_a_percent() {
    let p = with_crf(Params::default(), 1e-3, 0.095);
    let p_springs = p.contact.springs;
    let mut doubled = p.clone();
    doubled.contact.springs = 2 * p.contact.springs - 1; // same end points, half the spacing
    let a = peak_force_of_flat(p);
    let b = peak_force_of_flat(doubled);
    eprintln!("n_c {} -> {}: peak {a:.1} N -> {b:.1} N ({:.4} %)", p_springs, 2 * p_springs - 1, relative_change(a, b) * 100.0);
    assert!(relative_change(a, b) < 0.005, "peak {a:.1} N vs {b:.1} N with twice the springs");
    // The figures docs/validation.md states (issue 34), to their digits:
    // 161 -> 321 springs 0.094 % (251.3 -> 251.5 kN); 81 -> 161 0.21 % (it said 0.19 %).
    assert_eq!(p_springs, 161);
    let mut halved = with_crf(Params::default(), 1e-3, 0.095);
    halved.contact.springs = (p_springs - 1) / 2 + 1;
    let c = peak_force_of_flat(halved);
    eprintln!("n_c 81 -> 161: peak {c:.1} N -> {a:.1} N ({:.4} %)", relative_change(c, a) * 100.0);
    assert!((100.0 * relative_change(a, b) - 0.094).abs() <= 0.0005, "161 -> 321: {:.4} %", 100.0 * relative_change(a, b));
    assert!((100.0 * relative_change(c, a) - 0.21).abs() <= 0.005, "81 -> 161: {:.4} %", 100.0 * relative_change(c, a));
    assert_stated(&[a, b], &[251.3e3, 251.5e3]);
}

#[test]
fn convergence_longer_bedding_does_not_change_1mm_flat_peak() {
    let p = with_crf(Params::default(), 1e-3, 0.095);
    let mut longer = p.clone();
    // 1.5 times the half-length at the same spring spacing.
    longer.contact.bedding_half_length = Some(1.5 * p.contact.initial_half_length(p.vehicle.wheel_radius));
    longer.contact.springs = (p.contact.springs - 1) * 3 / 2 + 1;
    let a = peak_force_of_flat(p);
    let b = peak_force_of_flat(longer);
    eprintln!("delta_b x1.5: peak {a:.1} N -> {b:.1} N ({:.4} %)", relative_change(a, b) * 100.0);
    assert!(relative_change(a, b) < 0.005, "peak {a:.1} N vs {b:.1} N with a longer bedding");
}

#[test]
fn too_short_bedding_is_an_error_naming_the_parameter() {
    let mut p = Params::default();
    p.contact.bedding_half_length = Some(0.003); // the static contact zone is about ±8.9 mm
    let err = Simulation::new(p).unwrap_err();
    assert!(matches!(err, wheeltrack::Error::BeddingTooShort { wheel: 1, .. }), "{err:?}");
    assert!(err.to_string().contains("contact.bedding_half_length"), "{err}");
}

#[test]
fn too_large_step_for_the_mode_count_is_rejected_before_running() {
    let mut p = Params::default();
    p.track.modes = Some(90);
    p.solver.method = wheeltrack::params::IntegrationMethod::Rk4; // bound by the highest rail mode
    let err = Simulation::new(p).unwrap_err();
    match err {
        wheeltrack::Error::InvalidParameter { name, allowed, .. } => {
            assert_eq!(name, "solver.step");
            assert!(allowed.contains("track.modes = 90"), "{allowed}");
        }
        other => panic!("unexpected {other:?}"),
    }
}

/// The static wheel load the docs quote (docs/scenarios.md, model.md §3.1:
/// `P_w = ((m_c + m_t)/2 + m_w)·g = 66.8 kN`; the CSV writes 66842.8875 N)
/// and the half car's static share of a wheelset's suspension force
/// (`P_w − m_w g`, docs/validation.md §3.4: 57 523.39 N), from the default
/// masses (10 140, 1 587.5 and 950 kg) and g = 9.81 m/s² (issue 34).
#[test]
fn the_static_wheel_load_is_the_stated_66_8_kn() {
    let v = Params::default().vehicle;
    assert_eq!((v.body_mass, v.bogie_mass, v.wheel_mass), (10_140.0, 1_587.5, 950.0));
    let load = v.static_wheel_load(0);
    assert!((load - 66_842.887_5).abs() < 1e-6, "P_w = {load} N");
    assert!((load / 1e3 - 66.8).abs() <= 0.05, "P_w = {load} N, stated 66.8 kN");
    let share = load - v.wheel_mass * 9.81;
    assert!((share - 57_523.39).abs() <= 0.005, "static share {share} N, stated 57 523.39 N");
}

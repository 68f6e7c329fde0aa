//! Issue 12, "the bedding is never too short": an automatic Winkler bedding
//! (`contact.bedding_half_length` not given) starts at the default ±40 mm
//! and grows at run time, at the same spring spacing and stiffness, where a
//! contact zone reaches its outermost spring (model.md §5). An explicit
//! half-length is kept, and too short is the `BeddingTooShort` error.
//! Run in release mode: `cargo test --release --test bedding_growth -- --nocapture`.

mod common;
mod fmi_support;

use wheeltrack::params::{ContactParams, Flat, FlatShape, FlatType, Params, Speed, TrackKind, DEFAULT_BEDDING_HALF_LENGTH};
use wheeltrack::scenario::Scenario;
use fmi_support::Fmu;
use wheeltrack::fmi2::types::fmi2Status::{fmi2Error, fmi2OK};
use wheeltrack::outputs::{sensor_output_variables, MAX_SENSORS};
use wheeltrack::{output_variables, Driver, Error, Simulation};

/// Angle at which the test flats sit: they reach the rail after `R·0.3 ≈ 0.14 m`.
const FLAT_ANGLE: f64 = 0.3;

fn kmh(v: f64) -> Speed {
    Speed(v / 3.6)
}

fn with_flat(kind: FlatType, depth: f64, speed_kmh: f64) -> Params {
    let mut p = Params { speed: kmh(speed_kmh), ..Params::default() };
    p.wheels[0].flats = vec![Flat { kind, depth, length: None, position: FLAT_ANGLE, shape: FlatShape::Paper }];
    p
}

/// The automatic bedding's springs over an explicit half-length of
/// `springs` springs: the same spacing and, through the bedding modulus,
/// the same stiffness per spring as the default 161 over ±40 mm.
fn explicit_like_automatic(p: &Params, springs: usize) -> Params {
    let mut q = p.clone();
    let base = ContactParams::default();
    let radius = p.vehicle.wheel_radius;
    let spacing = 2.0 * DEFAULT_BEDDING_HALF_LENGTH / (base.springs as f64 - 1.0);
    let half = 0.5 * spacing * (springs as f64 - 1.0);
    let stiffness = 2.0 * DEFAULT_BEDDING_HALF_LENGTH * base.bedding_modulus_for(radius) / base.springs as f64;
    q.contact.springs = springs;
    q.contact.bedding_half_length = Some(half);
    q.contact.bedding_modulus = Some(stiffness * springs as f64 / (2.0 * half));
    q
}

/// Runs over the flat and 0.3 m beyond: the peak force ratio of wheel 1 and
/// the bedding half-length at the end.
fn peak_and_bedding(p: Params) -> Result<(f64, f64), Error> {
    let duration = (FLAT_ANGLE * p.vehicle.wheel_radius + 0.3) / p.speed.0;
    let mut sim = Simulation::new(p)?;
    let n = (duration / 1e-3).ceil() as usize;
    for k in 1..=n {
        sim.step_to(k as f64 * 1e-3)?;
    }
    Ok((sim.outputs().wheels[0].peak_force_ratio, sim.system().bedding_half_length()))
}

/// Springs of a bedding of half-length `half` at the default spacing (rounded up to whole springs).
fn springs_for(half: f64) -> usize {
    let spacing = 2.0 * DEFAULT_BEDDING_HALF_LENGTH / 160.0;
    2 * (half / spacing).ceil() as usize + 1
}

#[test]
fn a_3mm_flat_at_low_speed_runs_to_the_end_with_defaults_and_its_peak_converges() {
    let mut grew = 0;
    for kind in [FlatType::New, FlatType::PartiallyRounded, FlatType::CompletelyRounded] {
        for speed in [20.0, 40.0, 60.0] {
            let p = with_flat(kind, 3e-3, speed);
            // Today's default length is too short there: explicitly, it is the error.
            let mut explicit = p.clone();
            explicit.contact.bedding_half_length = Some(DEFAULT_BEDDING_HALF_LENGTH);
            let short = peak_and_bedding(explicit);
            let (peak, grown) = peak_and_bedding(p.clone()).expect("the automatic bedding runs to the end");
            // Twice the grown half-length, explicitly, at the same spacing and stiffness.
            let (reference, _) = peak_and_bedding(explicit_like_automatic(&p, springs_for(2.0 * grown))).expect("the longer bedding runs");
            let change = (peak / reference - 1.0).abs();
            eprintln!(
                "{kind:?} 3 mm at {speed} km/h: explicit 0.04 m {}; automatic grew to {grown:.4} m, peak ratio {peak:.5}; ±{:.4} m explicit {reference:.5} ({change:.1e})",
                if short.is_err() { "fails" } else { "runs" },
                2.0 * grown
            );
            // It grows exactly where the default length is too short.
            assert_eq!(grown > DEFAULT_BEDDING_HALF_LENGTH, short.is_err(), "{kind:?} at {speed} km/h: {short:?}");
            if let Err(e) = short {
                assert!(matches!(e, Error::BeddingTooShort { automatic: false, .. }), "{kind:?} at {speed} km/h: {e:?}");
                grew += 1;
            }
            // Measured at most 2.7e-5 (new flat at 20 km/h); bound 1e-4 (issue 34: it was 1e-3).
            assert!(change < 1e-4, "{kind:?} at {speed} km/h: peak {peak} against {reference} with the longer bedding");
        }
    }
    assert!(grew >= 3, "only {grew} of the nine runs needed a longer bedding");
}

#[test]
fn an_explicit_short_bedding_is_still_the_error_naming_the_parameter() {
    let mut p = with_flat(FlatType::PartiallyRounded, 3e-3, 40.0);
    p.contact.bedding_half_length = Some(DEFAULT_BEDDING_HALF_LENGTH);
    let err = peak_and_bedding(p).unwrap_err();
    assert!(matches!(err, Error::BeddingTooShort { wheel: 1, automatic: false, half_length, .. } if half_length == 0.04), "{err:?}");
    let message = err.to_string();
    assert!(message.contains("contact.bedding_half_length = 0.04 m is too short") && message.contains("wheel[1]"), "{message}");
    // At rest: ±3 mm is shorter than the static contact zone (about ±8.9 mm).
    let mut p = Params::default();
    p.contact.bedding_half_length = Some(0.003);
    assert!(matches!(Simulation::new(p), Err(Error::BeddingTooShort { wheel: 1, automatic: false, t, .. }) if t == 0.0));
}

#[test]
fn a_flat_resting_under_the_wheel_grows_the_bedding_before_the_run() {
    // A 3 mm new flat centred under the wheel at t = 0: the wheel rests on
    // its edges at about ±52 mm, beyond the default ±40 mm.
    let mut p = with_flat(FlatType::New, 3e-3, 20.0);
    p.wheels[0].flats[0].position = 0.0;
    let sim = Simulation::new(p.clone()).expect("the automatic bedding grows at rest");
    assert!(sim.system().bedding_half_length() > 0.052, "{}", sim.system().bedding_half_length());
    let load = sim.outputs().wheels[0].contact_force / p.vehicle.static_wheel_load(0);
    assert!((load - 1.0).abs() < 1e-9, "static force ratio {load}");
    p.contact.bedding_half_length = Some(DEFAULT_BEDDING_HALF_LENGTH);
    assert!(matches!(Simulation::new(p), Err(Error::BeddingTooShort { t, .. }) if t == 0.0));
}

#[test]
fn the_default_bedding_is_todays_and_no_shipped_scenario_grows_it() {
    let p = Params::default();
    assert_eq!(p.contact.bedding_half_length, None, "automatic by default");
    let sim = Simulation::new(p).unwrap();
    assert_eq!(sim.system().patch.len(), 161);
    assert_eq!(sim.system().bedding_half_length(), 80.0 * (2.0 * 0.04 / 160.0));
    for file in common::shipped_scenarios() {
        let sc = Scenario::load(&file).unwrap();
        for r in sc.runs() {
            let duration = match r.params.track.kind {
                TrackKind::Moving => r.duration.min(0.3),
                TrackKind::Finite => r.duration,
            };
            let start = Simulation::new(r.params.clone()).unwrap().system().bedding_half_length();
            let mut sim = Simulation::new(r.params.clone()).unwrap();
            let n = (duration / sc.output_step).round() as usize;
            for k in 1..=n {
                sim.step_to(k as f64 * sc.output_step).unwrap();
                assert_eq!(sim.system().bedding_half_length(), start, "{} / {}: grew at t = {}", sc.name, r.display_label(), sim.time());
            }
            let initial = r.params.contact.initial_half_length(r.params.vehicle.wheel_radius);
            assert!(start == 0.0 || (start - initial).abs() < 1e-15, "{} starts at {start}", sc.name);
        }
    }
}

/// The grid of the brief: flats 0.1–3 mm of the three kinds at 20–200 km/h
/// run to the end with the automatic bedding, and where it grew, the peak
/// is that of a bedding twice as long within 1e-4 (measured 2.8e-5).
#[test]
fn a_grid_of_flats_and_speeds_runs_with_the_automatic_bedding() {
    let (mut grown_count, mut worst) = (0, 0.0f64);
    for kind in [FlatType::New, FlatType::PartiallyRounded, FlatType::CompletelyRounded] {
        for depth in [0.1e-3, 0.5e-3, 1e-3, 2e-3, 3e-3] {
            for speed in [20.0, 40.0, 60.0, 80.0, 120.0, 200.0] {
                let p = with_flat(kind, depth, speed);
                let (peak, grown) = peak_and_bedding(p.clone()).unwrap_or_else(|e| panic!("{kind:?} {depth} m at {speed} km/h: {e}"));
                if grown > DEFAULT_BEDDING_HALF_LENGTH {
                    grown_count += 1;
                    let (reference, _) = peak_and_bedding(explicit_like_automatic(&p, springs_for(2.0 * grown))).unwrap();
                    let change = (peak / reference - 1.0).abs();
                    worst = worst.max(change);
                    eprintln!("{kind:?} {:.1} mm at {speed} km/h: grew to {grown:.4} m, peak {peak:.5} vs {reference:.5} ({change:.1e})", depth * 1e3);
                    // Measured at most 2.8e-5 (new 2 mm at 20 km/h); bound 1e-4 (issue 34: it was 1e-3).
                    assert!(change < 1e-4, "{kind:?} {depth} m at {speed} km/h: {peak} vs {reference}");
                }
            }
        }
    }
    eprintln!("{grown_count} of 90 grew; worst peak change against twice the length {worst:.1e}");
    // docs/validation.md §5 states 6 of the 90 (measured 6; issue 34: it
    // was printed, and only some growth asserted).
    assert_eq!(grown_count, 6, "runs whose bedding grew");
}

/// The chord and raised-cosine shapes: a chord falls away from the circle
/// at its ends (slope `R·tan(Φ/2)`), so springs beyond ±40 mm could carry
/// load while the outermost one carries none: there the automatic bedding
/// starts past that slope (model.md §5.2: 44 mm for a 2 mm chord, 53.5 mm
/// for 3 mm), and its peaks are those of a bedding twice as long. (Over this
/// grid an explicit ±40 mm either fails or agrees too: the unseen load is a
/// bound, not an error observed here.)
#[test]
fn steep_flat_shapes_start_the_automatic_bedding_longer() {
    let mut worst = 0.0f64;
    for shape in [FlatShape::Chord, FlatShape::RaisedCosine] {
        for depth in [1e-3, 2e-3, 3e-3] {
            for speed in [20.0, 40.0, 80.0, 120.0, 200.0] {
                let mut p = with_flat(FlatType::New, depth, speed);
                p.wheels[0].flats[0].shape = shape;
                let start = Simulation::new(p.clone()).unwrap().system().bedding_half_length();
                let (peak, grown) = peak_and_bedding(p.clone()).unwrap_or_else(|e| panic!("{shape:?} {depth} m at {speed} km/h: {e}"));
                let (reference, _) = peak_and_bedding(explicit_like_automatic(&p, springs_for(2.0 * grown.max(0.06)))).unwrap();
                let mut explicit = p.clone();
                explicit.contact.bedding_half_length = Some(DEFAULT_BEDDING_HALF_LENGTH);
                let short = peak_and_bedding(explicit).map(|(peak, _)| format!("{:.1e}", (peak / reference - 1.0).abs()));
                let change = (peak / reference - 1.0).abs();
                worst = worst.max(change);
                eprintln!(
                    "{shape:?} {:.0} mm at {speed} km/h: starts at {start:.4} m, ends at {grown:.4} m, peak {peak:.5} vs {reference:.5} ({change:.1e}); explicit 0.04 m: {short:?}",
                    depth * 1e3
                );
                // Measured at most 3.1e-13 (these start long enough and do not grow); bound 1e-12.
                assert!(change < 1e-12, "{shape:?} {depth} m at {speed} km/h: {peak} vs {reference}");
            }
        }
    }
    // A 3 mm chord: its ends at ±52 mm.
    let mut p = with_flat(FlatType::New, 3e-3, 120.0);
    p.wheels[0].flats[0].shape = FlatShape::Chord;
    assert!(Simulation::new(p).unwrap().system().bedding_half_length() > 0.0525);
    // model.md §5.2's starts to their stated digits (issue 34; measured
    // 44.0 and 53.5 mm): a 2 mm chord at 44 mm, a 3 mm one at 53.5 mm, and
    // the default scenario's 3 mm new flat (paper shape) at 40 mm.
    for (depth, shape, stated_mm) in [(2e-3, FlatShape::Chord, 44.0), (3e-3, FlatShape::Chord, 53.5), (3e-3, FlatShape::Paper, 40.0)] {
        let mut p = with_flat(FlatType::New, depth, 120.0);
        p.wheels[0].flats[0].shape = shape;
        let start = 1e3 * Simulation::new(p).unwrap().system().bedding_half_length();
        assert!((start - stated_mm).abs() <= 0.05, "{shape:?} {depth} m: starts at {start} mm, stated {stated_mm} mm");
    }
    let default = Simulation::new(Scenario::default_scenario().params).unwrap();
    assert_eq!(default.system().bedding_half_length(), DEFAULT_BEDDING_HALF_LENGTH, "the default scenario starts at 40 mm");
    eprintln!("worst peak change {worst:.1e}");
}

/// The shipped harmonic and measured wheels (case 2's run-out up to 2 mm,
/// case 5, case 7 and the measured worn wheel) at 20 and 40 km/h.
#[test]
fn the_shipped_harmonic_and_measured_wheels_run_at_low_speed() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios/");
    let (mut runs, mut grown_runs) = (0, Vec::new());
    for name in ["case2_runout_amplitudes", "case5_harmonic_wheel", "case7_harmonic_plus_flats", "measured_worn_wheel"] {
        let sc = Scenario::load(std::path::Path::new(&format!("{dir}{name}.toml"))).unwrap();
        for r in sc.runs() {
            for speed in [20.0, 40.0] {
                let mut p = r.params.clone();
                p.speed = kmh(speed);
                let (peak, grown) = peak_and_bedding(p.clone()).unwrap_or_else(|e| panic!("{name} / {} at {speed} km/h: {e}", r.display_label()));
                runs += 1;
                if grown > DEFAULT_BEDDING_HALF_LENGTH {
                    let (reference, _) = peak_and_bedding(explicit_like_automatic(&p, springs_for(2.0 * grown))).unwrap();
                    eprintln!("{name} / {} at {speed} km/h: grew to {grown:.4} m, peak {peak:.5} vs {reference:.5}", r.display_label());
                    // Were one to grow, the grid's bound.
                    assert!((peak / reference - 1.0).abs() < 1e-4, "{name} / {}: {peak} vs {reference}", r.display_label());
                    grown_runs.push(format!("{name} / {} at {speed} km/h", r.display_label()));
                }
            }
        }
    }
    eprintln!("{runs} runs, {} grew", grown_runs.len());
    // docs/validation.md §5 states that these wheels never grow the bedding
    // (issue 34: it was printed, not asserted).
    assert_eq!(runs, 26, "the shipped runs at two speeds");
    assert!(grown_runs.is_empty(), "the bedding grew in {grown_runs:?}");
}

/// Through the FMU: the default scenario's three 3 mm flats at 40 km/h (the
/// speed an input) run with `contact.bedding_half_length` = 0 (automatic,
/// the start value) to the same outputs as the crate, and fail with 0.04.
#[test]
fn the_fmu_bedding_is_automatic_at_0_and_explicit_otherwise() {
    let (h, steps, speed) = (1e-3, 200, 40.0 / 3.6);
    let fmu = Fmu::new("automatic");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.real("contact.bedding_half_length"), 0.0, "automatic is the start value");
    assert_eq!(fmu.set("speed", speed), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    let mut p = Scenario::default_scenario().params;
    p.speed = Speed(speed);
    let mut sim = Simulation::new(p).unwrap();
    for k in 0..steps {
        assert_eq!(fmu.do_step(k as f64 * h, h), fmi2OK, "{}", fmu.log.text());
        sim.step_to((k + 1) as f64 * h).unwrap();
    }
    assert!(sim.system().bedding_half_length() > DEFAULT_BEDDING_HALF_LENGTH, "the flats at 40 km/h need a longer bedding");
    let o = sim.outputs();
    let native: Vec<f64> = output_variables().chain(sensor_output_variables(MAX_SENSORS)).map(|v| (v.read)(&o)).collect();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<u64>>();
    // The FMU's outputs in table order: the crate's outputs and the sensors', then the impact statistics (tests/fmi_cosim.rs).
    assert_eq!(bits(&fmu.outputs()[..native.len()]), bits(&native), "the FMU's outputs are the crate's, to the bit");

    let fmu = Fmu::new("explicit");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set("speed", speed), fmi2OK);
    assert_eq!(fmu.set("contact.bedding_half_length", 0.04), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    let status = (0..steps).map(|k| fmu.do_step(k as f64 * h, h)).find(|s| *s != fmi2OK);
    assert_eq!(status, Some(fmi2Error));
    assert!(fmu.log.text().contains("contact.bedding_half_length = 0.04 m is too short"), "{}", fmu.log.text());
    // Negative is refused, naming the parameter.
    let fmu = Fmu::new("negative");
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set("contact.bedding_half_length", -0.01), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert!(fmu.log.text().contains("invalid parameter contact.bedding_half_length = -0.01: allowed in (0, R = 0.46 m)"), "{}", fmu.log.text());
}

/// A state saved before the bedding grew restores the shorter bedding, so
/// the run from it repeats the original bit for bit (FMU rollback); a
/// snapshot with more springs than fit inside the wheel is refused by name.
#[test]
fn a_restored_state_brings_its_bedding_back() {
    let p = with_flat(FlatType::PartiallyRounded, 3e-3, 40.0);
    let duration = (FLAT_ANGLE * p.vehicle.wheel_radius + 0.3) / p.speed.0;
    let mut sim = Simulation::new(p).unwrap();
    let start = sim.system().bedding_half_length();
    let snap = sim.snapshot();
    let steps = (duration / 1e-3).ceil() as usize;
    let run = |sim: &mut Simulation| -> Vec<u64> {
        (1..=steps)
            .map(|k| {
                sim.step_to(k as f64 * 1e-3).unwrap();
                sim.outputs().wheels[0].contact_force.to_bits()
            })
            .collect()
    };
    let first = run(&mut sim);
    let grown = sim.system().bedding_half_length();
    assert!(grown > start, "the 3 mm PRF at 40 km/h grows the bedding ({start} m)");
    let end = sim.snapshot();
    sim.restore(&snap).unwrap();
    assert_eq!(sim.system().bedding_half_length(), start, "the restored state's bedding");
    assert_eq!(run(&mut sim), first, "the run from the restored state repeats the original");
    sim.restore(&end).unwrap();
    assert_eq!(sim.system().bedding_half_length(), grown);
    let mut wrong = end.clone();
    wrong.bedding_extension = 10_000;
    let e = sim.restore(&wrong).unwrap_err().to_string();
    assert!(e.contains("snapshot.bedding_extension"), "{e}");
    assert_eq!(sim.system().bedding_half_length(), grown, "a refused snapshot changes nothing");
}

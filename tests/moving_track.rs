//! The moving track (`track.kind = "moving"`, model.md §2.1) against finite
//! tracks long enough that their ends do not matter, the vehicle in their
//! middle: the same contact force history within 0.5 % of the peak, for a
//! round wheel and a 1 mm CRF at 80, 120 and 160 km/h over more than three
//! revolutions, and the same wayside sensor signals within 1 % of their
//! peaks, read on the stretch of the sensors' passage (model.md §2.1).
//! A passage entered on the way is held against 959 sleepers with the rail
//! damped by a tenth of a percent, where every signal is within 1 %. On the
//! paper's undamped rail the rail acceleration a third of a bay on is the
//! one signal that is not (the CRF's up to 1.37 % off, with where the flat
//! strikes: `where_the_flat_strikes`): its pinned-pinned waves never decay,
//! so a finite track's figure depends on its length and on where its run
//! started, for the CRF by up to 5.6 % as the wake of its earlier impacts
//! reaches the sensors after the car
//! (`the_undamped_rail_remembers_where_a_run_started`, a study of the
//! reference, ignored). A run that starts on a passage is held against 239
//! sleepers.
//!
//! Issue 34 made the file cheaper without loosening a bound: every finite
//! reference and every comparison with the 239-sleeper layout is computed
//! once per process, the passage tests run their six cases on two threads,
//! and the study of the reference's memory of its start is ignored
//! (CPU time 178 s → about 100 s).

use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};
use wheeltrack::outputs::Outputs;
use wheeltrack::params::{ContactModel, Flat, FlatShape, FlatType, SensorParams, TrackKind, TrackSection, TrackVoid, VehicleModel};
use wheeltrack::{Driver, Params, Simulation};

mod common;
use common::travel::{outputs_over, relative_difference};

/// Front wheel start, m: 31.5 m on the 72 m rail of [`LAYOUT`] sleepers,
/// so that the car (2.5 m long) rides between 29 and 40.5 m.
const START: f64 = 31.5;

/// Sensors over sleeper 60 and a third of a bay after it.
const SENSORS: [f64; 2] = [36.0, 36.2];

/// Travel: just over three revolutions of the 0.46 m wheel, m.
const TRAVEL: f64 = 9.0;

/// The track [`START`] and [`SENSORS`] are given on, sleepers; longer
/// tracks move them on to keep the car in the middle.
const LAYOUT: usize = 119;

/// The finite track of the comparisons, sleepers.
const REFERENCE: usize = 239;

fn params(kind: TrackKind, speed_kmh: f64, flat: bool) -> Params {
    params_on(kind, speed_kmh, flat, REFERENCE)
}

/// Track positions of the comparison on a finite track of `sleepers`
/// (odd, at least [`LAYOUT`]): moved on by whole spacings so that the car
/// is in its middle and meets the sleepers as on the 119.
fn shift(sleepers: usize) -> f64 {
    assert!(sleepers >= LAYOUT && (sleepers - LAYOUT) % 2 == 0, "{sleepers} sleepers: odd, at least {LAYOUT}");
    (sleepers - LAYOUT) as f64 / 2.0 * Params::default().track.sleeper_spacing
}

/// [`params`] for the comparison with a finite track of `sleepers`: the
/// moving track's run starts at the same position as the finite one's.
fn params_on(kind: TrackKind, speed_kmh: f64, flat: bool, sleepers: usize) -> Params {
    let mut p = Params::default();
    let offset = shift(sleepers);
    p.vehicle.model = VehicleModel::HalfCar;
    p.contact.model = ContactModel::Winkler;
    p.vehicle.initial_position = Some(START + offset);
    p.speed.0 = speed_kmh / 3.6;
    p.sensors = SENSORS.iter().map(|&position| SensorParams { position: position + offset }).collect();
    p.observation_point = 36.0 + offset;
    if flat {
        p.wheels[0].flats.push(Flat {
            kind: FlatType::CompletelyRounded,
            depth: 1e-3,
            length: Some(0.095),
            position: 30f64.to_radians(),
            shape: FlatShape::default(),
        });
    }
    match kind {
        TrackKind::Finite => p.track.sleepers = sleepers,
        TrackKind::Moving => p.track.kind = TrackKind::Moving,
    }
    p
}


/// The finite track's run of [`params_on`] (`p`), computed once per process
/// for each speed, wheel and length (issue 34: several tests compare with
/// the same references; concurrent tests wait for the one computing it).
fn finite_reference(speed_kmh: f64, flat: bool, sleepers: usize, p: Params) -> Arc<Vec<Outputs>> {
    type Cache = Mutex<HashMap<(u64, bool, usize), Arc<OnceLock<Arc<Vec<Outputs>>>>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let cell = CACHE.get_or_init(Default::default).lock().unwrap().entry((speed_kmh.to_bits(), flat, sleepers)).or_default().clone();
    cell.get_or_init(|| Arc::new(outputs_over(p, TRAVEL))).clone()
}

/// The largest differences, each over its own peak in the finite track's run.
#[derive(Clone, Copy)]
struct Comparison {
    /// Contact force of either wheel.
    force: f64,
    /// Rail displacement and pad force of either sensor.
    sensor: f64,
    /// Rail acceleration of either sensor, over its peak, and in m/s².
    acceleration: f64,
    acceleration_absolute: f64,
    /// Rail acceleration over the sleeper (the first sensor), over its peak.
    acceleration_over_sleeper: f64,
}

/// The run of `other` (the moving track, or a shorter finite track)
/// against the finite track of `reference` sleepers; `other` meets the same
/// sleepers at the same distances travelled.
///
/// Computed once per process for each comparison (issue 34: the default
/// margin's figures and the references' table share the moving track's
/// runs against the 239 sleepers; concurrent tests wait for the one
/// computing it).
fn compare(speed_kmh: f64, flat: bool, reference: usize, other: Params) -> Comparison {
    type Cache = Mutex<HashMap<String, Arc<OnceLock<Comparison>>>>;
    static CACHE: OnceLock<Cache> = OnceLock::new();
    let key = format!("{speed_kmh:?} {flat} {reference} {other:?}");
    let cell = CACHE.get_or_init(Default::default).lock().unwrap().entry(key).or_default().clone();
    *cell.get_or_init(|| compare_once(speed_kmh, flat, reference, other))
}

/// [`compare`], computed.
fn compare_once(speed_kmh: f64, flat: bool, reference: usize, other: Params) -> Comparison {
    let reference_params = params_on(TrackKind::Finite, speed_kmh, flat, reference);
    // The other run's track positions are the reference's less this.
    let offset = reference_params.vehicle.initial_position.unwrap() - other.vehicle.initial_position.unwrap();
    let what = match other.track.kind {
        TrackKind::Moving => match other.passage_sleepers() {
            Some(stretch) => format!("moving, passage stretch {stretch} sleepers, against finite {reference}"),
            None => format!("window {} sleepers against finite {reference}", other.window_sleepers().unwrap()),
        },
        TrackKind::Finite => format!("finite {} against {reference}", other.track.sleepers),
    };
    let finite = finite_reference(speed_kmh, flat, reference, reference_params);
    // A finite track of the comparisons' own layout is one of the
    // references (the references' table compares 119 with 239 and 359, and
    // 239 with 359): computed once.
    let moving = match other.track.kind {
        TrackKind::Finite if other == params_on(TrackKind::Finite, speed_kmh, flat, other.track.sleepers) => {
            finite_reference(speed_kmh, flat, other.track.sleepers, other)
        }
        _ => Arc::new(outputs_over(other, TRAVEL)),
    };
    let force = (0..2).map(|c| relative_difference(&finite, &moving, |o| o.wheels[c].contact_force)).fold(0.0, f64::max);
    let (mut sensor, mut acceleration, mut acceleration_absolute, mut acceleration_over_sleeper) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for (k, &position) in SENSORS.iter().enumerate() {
        assert!(finite.iter().all(|o| o.sensors[k].covered), "the finite track covers sensor {}", k + 1);
        let position = position + shift(reference) - offset;
        let passing = |o: &Outputs| o.wheels[..2].iter().any(|w| (w.position - position).abs() < 1.0);
        assert!(moving.iter().filter(|o| passing(o)).all(|o| o.sensors[k].covered), "the window covers sensor {} while the car passes", k + 1);
        // Compared where the window covers the sensor (elsewhere it reports 0).
        let pairs: Vec<(&Outputs, &Outputs)> = finite.iter().zip(moving.iter()).filter(|(_, m)| m.sensors[k].covered).collect();
        let worst = |read: &dyn Fn(&Outputs) -> f64| {
            let peak = finite.iter().map(|o| read(o).abs()).fold(0.0, f64::max);
            let worst = pairs.iter().map(|(x, y)| (read(x) - read(y)).abs()).fold(0.0, f64::max);
            (worst / peak, worst)
        };
        sensor = sensor.max(worst(&|o| o.sensors[k].rail_displacement).0);
        sensor = sensor.max(worst(&|o| o.sensors[k].railpad_force).0);
        let (relative, absolute) = worst(&|o| o.sensors[k].rail_acceleration);
        if k == 0 {
            acceleration_over_sleeper = relative;
        }
        acceleration = acceleration.max(relative);
        acceleration_absolute = acceleration_absolute.max(absolute);
    }
    let peak = finite.iter().map(|o| o.wheels[0].peak_force_ratio).fold(0.0, f64::max);
    println!(
        "{speed_kmh:>5} km/h, {:<10} {what}: peak {peak:.4} P_w; contact force {force:.2e} of the peak; \
         sensor displacement and pad force {sensor:.2e}; rail acceleration {acceleration:.2e} ({acceleration_absolute:.2} m/s^2), \
         over the sleeper {acceleration_over_sleeper:.2e}",
        if flat { "1 mm CRF," } else { "round," },
    );
    Comparison { force, sensor, acceleration, acceleration_absolute, acceleration_over_sleeper }
}

/// A run that starts on a sensor passage, 4.5 m before the sensors, beside
/// the same run on the 239-sleeper track: contact force within 0.1 % of its
/// peak, the sensors' rail displacement and pad force and the rail
/// acceleration of the CRF, and of the round wheel over the sleeper, within
/// 1 % of their peaks. A third of a bay on, the round wheel's (peak 2–3.5
/// m/s²) is held in m/s²: there the start from rest sets the stretch's
/// pinned-pinned modes ringing, one per band edge (no pad damps them), with
/// an amplitude that falls like one over the track's length. A finite track
/// of the stretch's 159 sleepers rings the same (model.md §2.1), and finite
/// tracks of every length ring undamped on.
#[test]
fn a_run_started_on_a_sensor_passage_reproduces_a_long_finite_track() {
    for speed in [80.0, 120.0, 160.0] {
        for flat in [false, true] {
            let c = compare(speed, flat, REFERENCE, params(TrackKind::Moving, speed, flat));
            assert!(c.force < 1e-3, "contact force differs by {:.3e} of the peak", c.force);
            assert!(c.sensor < 1e-2, "sensor displacement or pad force differs by {:.3e} of its peak", c.sensor);
            // docs/validation.md states 0.015 % and 0.01 % (measured 1.52e-4
            // and 9.9e-5, the CRF at 120 km/h); bounds 5e-4 and 4e-4 (issue 34).
            assert!(c.force < 5e-4 && c.sensor < 4e-4, "{speed} km/h, flat {flat}: contact force {:.3e}, sensor displacement or pad force {:.3e}", c.force, c.sensor);
            match flat {
                true => assert!(c.acceleration < 1e-2, "rail acceleration differs by {:.3e} of its peak", c.acceleration),
                false => {
                    assert!(c.acceleration_over_sleeper < 1e-2, "rail acceleration over the sleeper differs by {:.3e} of its peak", c.acceleration_over_sleeper);
                    assert!(c.acceleration_absolute < 0.4, "rail acceleration differs by {:.2} m/s^2", c.acceleration_absolute);
                }
            }
        }
    }
}

/// The window alone (no sensor passages): with `track.window_margin = 16`
/// (58 sleepers, at about 1.8× the cost) the 1 mm CRF's sensor signals, the
/// rail acceleration too, are within 1 % of their peaks on the 239-sleeper
/// track (model.md §2.1).
#[test]
fn a_16_m_margin_keeps_every_sensor_signal_within_1_percent() {
    for speed in [80.0, 120.0, 160.0] {
        let mut moving = without_passages(params(TrackKind::Moving, speed, true));
        moving.track.window_margin = 16.0;
        let c = compare(speed, true, REFERENCE, moving);
        assert!(c.force < 2e-3 && c.sensor < 2e-3, "contact force {:.2e}, sensor displacement or pad force {:.2e}", c.force, c.sensor);
        assert!(c.acceleration < 1e-2, "rail acceleration differs by {:.3e} of its peak", c.acceleration);
    }
}

/// The default margin's row of docs/validation.md §2.1 (model.md §2.1
/// quotes it), the window alone against the 239-sleeper track at 80, 120,
/// 160 km/h, round and 1 mm CRF: contact force within 0.29 % of its peak,
/// the sensors' rail displacement and pad force within 0.60 %, the CRF's
/// sensor rail acceleration 1.30–1.52 %, the round wheel's 3.75 / 3.49 /
/// 5.08 m/s²; asserted to the stated digits (±
/// half a unit of the last), so a change that moves them fails here until
/// the docs follow. (Issue 34: before, an ignored test printed them, at a
/// 6 m margin by default.)
#[test]
fn the_window_error_at_the_default_margin_is_the_stated_one() {
    assert_eq!(Params::default().track.window_margin, 8.0);
    let (mut force, mut sensor, mut crf_acceleration, mut round_acceleration) = (0.0f64, 0.0f64, Vec::new(), Vec::new());
    for speed in [80.0, 120.0, 160.0] {
        for flat in [false, true] {
            let c = compare(speed, flat, REFERENCE, without_passages(params(TrackKind::Moving, speed, flat)));
            force = force.max(c.force);
            sensor = sensor.max(c.sensor);
            if flat {
                crf_acceleration.push(c.acceleration);
            } else {
                round_acceleration.push(c.acceleration_absolute);
            }
        }
    }
    // docs/validation.md §2.1: the round wheel's sensor rail acceleration is
    // off by 3.75 / 3.49 / 5.08 m/s² at 80 / 120 / 160 km/h, to the stated
    // digits (issue 34: stated as 3.5 / 3.5 / 5.1, and asserted nowhere).
    for (measured, stated) in round_acceleration.iter().zip([3.75, 3.49, 5.08]) {
        assert!((measured - stated).abs() <= 0.005, "round wheel: {measured:.3} m/s^2, stated {stated}");
    }
    let (low, high) = crf_acceleration.iter().fold((f64::INFINITY, 0.0f64), |(l, h), &a| (l.min(a), h.max(a)));
    println!("default margin: contact force {force:.3e}, sensor displacement and pad force {sensor:.3e}, CRF rail acceleration {low:.3e}..{high:.3e}");
    // Measured 2.90e-3, 5.98e-3, 1.30e-2..1.52e-2.
    let stated = |x: f64, percent: f64| (100.0 * x - percent).abs() <= 0.005;
    assert!(stated(force, 0.29) && stated(sensor, 0.60) && stated(low, 1.30) && stated(high, 1.52), "{force:e} {sensor:e} {low:e}..{high:e}");
}

/// The window error at another margin, a study (`MARGIN=9 cargo test
/// --release --test moving_track -- --ignored --nocapture window_error`
/// prints the rows of docs/validation.md §2.1's margin table).
#[test]
#[ignore = "a study: MARGIN=<m> prints a row of docs/validation.md §2.1"]
fn window_error_against_margin() {
    let margin: f64 = std::env::var("MARGIN").ok().and_then(|m| m.parse().ok()).unwrap_or(Params::default().track.window_margin);
    for speed in [80.0, 120.0, 160.0] {
        for flat in [false, true] {
            let mut moving = without_passages(params(TrackKind::Moving, speed, flat));
            moving.track.window_margin = margin;
            compare(speed, flat, REFERENCE, moving);
        }
    }
}

/// How good the references are (docs/validation.md §2.1, "The reference
/// itself"): the 119- and 239-sleeper tracks and the moving track against
/// finite tracks of 239 and 359 sleepers, the car in their middle, the 1 mm
/// CRF; the largest differences of the sensor rail acceleration, of its
/// peak, are the table's to its stated digits, and the contact force's its
/// note's (finite 119 within 3.3e-4 of either longer track, the moving
/// track within 2.9e-3). (Issue 34: an ignored test printed them.)
#[test]
fn the_references_against_longer_ones_are_the_stated_figures() {
    // (reference, compared: Some(finite sleepers) or None for the moving track, % at 80 / 120 / 160 km/h)
    let table: [(usize, Option<usize>, [f64; 3]); 5] = [
        (239, Some(LAYOUT), [0.80, 0.93, 0.29]),
        (359, Some(LAYOUT), [0.97, 1.20, 0.39]),
        (359, Some(239), [0.21, 0.29, 0.10]), // measured 0.2147: the table said 0.22
        (239, None, [1.46, 1.52, 1.30]),
        (359, None, [1.49, 1.33, 1.30]),
    ];
    let (mut force_119, mut force_moving) = (0.0f64, 0.0f64);
    for (reference, compared, percent) in table {
        for (speed, stated) in [80.0, 120.0, 160.0].into_iter().zip(percent) {
            let other = match compared {
                Some(sleepers) => params_on(TrackKind::Finite, speed, true, sleepers),
                None => without_passages(params_on(TrackKind::Moving, speed, true, reference)),
            };
            let c = compare(speed, true, reference, other);
            match compared {
                Some(LAYOUT) => force_119 = force_119.max(c.force),
                None => force_moving = force_moving.max(c.force),
                _ => {}
            }
            assert!((100.0 * c.acceleration - stated).abs() <= 0.005, "{compared:?} against {reference} at {speed} km/h: {:.4} %, stated {stated} %", 100.0 * c.acceleration);
        }
    }
    // Measured 3.28e-4 and 2.94e-3.
    assert!((force_119 - 3.3e-4).abs() <= 0.05e-4 && (force_moving - 2.9e-3).abs() <= 0.05e-3, "{force_119:e}, {force_moving:e}");
}

/// Before: the peak search integrated from a sample taken before the window
/// moved with the window after it, and a round rear wheel "hit" 6.1 P_w at
/// one move in 25 (43 impacts in the 1 km of scenarios/long_run.toml). Now
/// the samples move with the window.
#[test]
fn the_peak_search_follows_the_window() {
    let mut p = params(TrackKind::Moving, 120.0, true);
    p.sensors.clear();
    let mut sim = Simulation::new(p).unwrap();
    for k in 1..=200 {
        sim.step_to(k as f64 * 0.01).unwrap();
    }
    let o = sim.outputs();
    let moves = sim.system().window_origin();
    let impacts: Vec<_> = sim.take_impacts().into_iter().chain(sim.open_impacts()).collect();
    let front: Vec<f64> = impacts.iter().filter(|i| i.wheel == 1).map(|i| i.peak_force_ratio).collect();
    let rear = impacts.iter().filter(|i| i.wheel == 2).count();
    println!(
        "2 s at 120 km/h: window origin at sleeper {moves}; front impacts {} ({:.4}..{:.4} P_w), rear peak {:.4} P_w",
        front.len(),
        front.iter().copied().fold(f64::INFINITY, f64::min),
        front.iter().copied().fold(0.0, f64::max),
        o.wheels[1].peak_force_ratio
    );
    assert!(moves > 100, "the window moved on by more than 100 spacings");
    assert_eq!(rear, 0, "the round rear wheel has no impacts");
    assert!(o.wheels[1].peak_force_ratio < 1.5, "rear wheel peak {}", o.wheels[1].peak_force_ratio);
    // One impact per revolution (2.89 m): 66.7 m of travel.
    assert!((22..=24).contains(&front.len()), "{} front impacts", front.len());
    assert!(front.iter().all(|&f| (3.0..5.0).contains(&f)), "front impacts {front:?}");
}

/// The parameter an error names, for an invalid parameter.
fn named(e: wheeltrack::Error) -> String {
    match e {
        wheeltrack::Error::InvalidParameter { name, value, allowed } => {
            println!("  {name} = {value}: allowed {allowed}");
            name
        }
        other => panic!("not an invalid parameter: {other}"),
    }
}

#[test]
fn bad_moving_track_input_is_refused_naming_the_parameter() {
    let moving = || params(TrackKind::Moving, 120.0, false);
    let mut short = moving();
    short.track.window_sleepers = Some(10);
    assert_eq!(named(Simulation::new(short).unwrap_err()), "track.window_sleepers");
    let mut margin = moving();
    margin.track.window_margin = 0.1;
    assert_eq!(named(Simulation::new(margin).unwrap_err()), "track.window_margin");
    let mut too_long = moving();
    too_long.track.window_sleepers = Some(401);
    assert_eq!(named(Simulation::new(too_long).unwrap_err()), "track.window_sleepers");
    for stretch in [39, 401] {
        let mut passage = moving();
        passage.track.passage_sleepers = stretch;
        assert_eq!(named(Simulation::new(passage).unwrap_err()), "track.passage_sleepers");
    }
    let mut many = moving();
    many.sensors = (0..17).map(|k| SensorParams { position: k as f64 }).collect();
    assert_eq!(named(Simulation::new(many).unwrap_err()), "sensors");
    let mut nan = moving();
    nan.sensors[1].position = f64::NAN;
    assert_eq!(named(Simulation::new(nan).unwrap_err()), "sensors[2].position");
    let mut fe = moving();
    fe.vehicle.model = VehicleModel::MovingForce;
    fe.wheels = Default::default();
    assert_eq!(named(wheeltrack::track::FeSimulation::new(&fe, 8, 1e-4).unwrap_err()), "track.kind");
}

/// A scenario with a window too short for the car: one error naming the
/// parameter, and no output directory.
#[test]
fn a_window_too_short_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("wheeltrack-short-window-{}", std::process::id()));
    let scenario = dir.with_extension("toml");
    std::fs::write(
        &scenario,
        "duration = 1.0\nspeed_kmh = 120\n[track]\nkind = \"moving\"\nwindow_sleepers = 12\n[vehicle]\nmodel = \"half_car\"\n",
    )
    .unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack")).arg("simulate").arg(&scenario).arg("--out").arg(&dir).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("{stderr}");
    assert!(!out.status.success());
    assert!(stderr.contains("track.window_sleepers") && stderr.contains("at least"), "{stderr}");
    assert!(!dir.exists(), "nothing written");
    std::fs::remove_file(&scenario).unwrap();
}

/// Where the rail acceleration error lies (model.md §2.1): the 1 mm CRF
/// against the 359-sleeper track, each sensor on its own (over sleeper 60,
/// and a third of a bay after it), with the rail undamped (the default) and
/// with `track.rail_damping_ratio` = 0.01 in both runs, and over the sleeper
/// the largest difference by the time since the window last moved (`cargo
/// test --release --test moving_track -- --ignored --nocapture where_the`).
#[test]
#[ignore]
fn where_the_acceleration_error_lies() {
    const LONG: usize = 359;
    for speed in [80.0, 120.0, 160.0] {
        for damping in [0.0, 0.01] {
            let runs = [TrackKind::Finite, TrackKind::Moving].map(|kind| {
                let mut p = without_passages(params_on(kind, speed, true, LONG));
                p.track.rail_damping_ratio = damping;
                p
            });
            let length = (runs[1].window_sleepers().unwrap() + 1) as f64 * runs[1].track.sleeper_spacing;
            let [finite, moving] = runs.map(|p| outputs_over(p, TRAVEL));
            let mut by_sensor = [0.0f64; 2];
            // Milliseconds since the window last moved: it moves when the car's
            // centre passes L_w/2 + l/2 beyond a sleeper.
            let mut since_move = [0.0f64; 3];
            for (k, worst) in by_sensor.iter_mut().enumerate() {
                let read = |o: &Outputs| o.sensors[k].rail_acceleration;
                let peak = finite.iter().map(|o| read(o).abs()).fold(0.0, f64::max);
                for (f, m) in finite.iter().zip(&moving).filter(|(_, m)| m.sensors[k].covered) {
                    let difference = (read(f) - read(m)).abs() / peak;
                    *worst = worst.max(difference);
                    let centre = (f.wheels[0].position + f.wheels[1].position) / 2.0;
                    let ms = (centre - length / 2.0 - 0.3).rem_euclid(0.6) / (speed / 3.6) * 1e3;
                    if k == 0 {
                        let bin = &mut since_move[if ms < 1.0 { 0 } else if ms < 2.0 { 1 } else { 2 }];
                        *bin = bin.max(difference);
                    }
                }
            }
            println!(
                "{speed:>5} km/h, rail damping ratio {damping}: over the sleeper {:.2} % ({:.2} % within 1 ms of a move, {:.2} % 1-2 ms, {:.2} % later), a third of a bay on {:.2} %",
                100.0 * by_sensor[0],
                100.0 * since_move[0],
                100.0 * since_move[1],
                100.0 * since_move[2],
                100.0 * by_sensor[1]
            );
        }
    }
}

/// A window move due at a communication point is made at the start of the
/// next step (model.md §2.1): a snapshot taken with one due is accepted and
/// restores to the same continuation, bit for bit, as the run that never
/// stopped, and as a run whose communication steps stepped over that point.
/// At 80 km/h a step (2.2 mm) does not divide the spacing, so the vehicle
/// stands past the move point when it falls due.
#[test]
fn a_snapshot_with_a_move_pending_continues_the_same() {
    let h = 1e-4;
    let p = without_passages(params(TrackKind::Moving, 80.0, true));
    let mut sim = Simulation::new(p.clone()).unwrap();
    let ahead = |sim: &Simulation| sim.system().distance_to_next_move(sim.state()[sim.system().layout().distance()]);
    let mut k = 0;
    while ahead(&sim) > 0.0 {
        k += 1;
        assert!(k < 10_000, "no move fell due in 1 s");
        sim.step_to(k as f64 * h).unwrap();
    }
    assert!(ahead(&sim) < 0.0, "the vehicle stands past the move point");
    let origin = sim.system().window_origin();
    let snap = sim.snapshot();
    let steps = 200;
    let mut continuous = Vec::new();
    for j in 1..=steps {
        sim.step_to((k + j) as f64 * h).unwrap();
        continuous.push(sim.outputs());
    }
    assert!(sim.system().window_origin() > origin, "the window moved on");
    let mut restored = Simulation::new(p.clone()).unwrap();
    restored.restore(&snap).unwrap();
    for (j, expected) in (1..=steps).zip(&continuous) {
        restored.step_to((k + j) as f64 * h).unwrap();
        let o = restored.outputs();
        assert_eq!(o.wheels[0].contact_force.to_bits(), expected.wheels[0].contact_force.to_bits(), "step {j}");
        assert_eq!(o.sensors[0].rail_acceleration.to_bits(), expected.sensors[0].rail_acceleration.to_bits(), "step {j}");
    }
    // Communication steps of 3 solver steps from k − 1 on: the move is made
    // inside one of them.
    let mut coarse = Simulation::new(p).unwrap();
    coarse.step_to((k - 1) as f64 * h).unwrap();
    let mut j = 0;
    while j + 3 <= steps + 1 {
        j += 3;
        coarse.step_to((k - 1 + j) as f64 * h).unwrap();
    }
    let expected = &continuous[j - 2];
    assert_eq!(coarse.outputs().wheels[0].contact_force.to_bits(), expected.wheels[0].contact_force.to_bits(), "coarse steps");
    assert_eq!(coarse.state(), restored_state_at(&snap, k - 1 + j, h).as_slice(), "coarse steps, the whole state");
}

/// The window alone reads the sensors (it moves while the car passes them).
fn without_passages(mut p: Params) -> Params {
    p.track.passage_sleepers = 0;
    p
}

/// The state of a run restored from `snap` and stepped to `k·h` one solver
/// step at a time.
fn restored_state_at(snap: &wheeltrack::Snapshot, k: usize, h: f64) -> Vec<f64> {
    let mut sim = Simulation::new(without_passages(params(TrackKind::Moving, 80.0, true))).unwrap();
    sim.restore(snap).unwrap();
    let from = (snap.time / h).round() as usize;
    for i in from + 1..=k {
        sim.step_to(i as f64 * h).unwrap();
    }
    sim.state().to_vec()
}

/// The finite track of the passage comparisons, sleepers: 959 (576 m), the
/// car in its middle, the sensors at its middle (over sleeper 480) and a
/// third of a bay on.
const PASSAGE_REFERENCE: usize = 959;

/// The car's front wheel starts this far before the sensors, on the window
/// that follows it; the run ends this far past them, back on the window
/// (their passage ends 38 m past), m.
const APPROACH: f64 = 50.0;
const DEPARTURE: f64 = 45.0;

/// Where a run past the sensors starts, before them, m, and where the
/// front wheel's flat is on its tread at the start, degrees: together they
/// set where along the track the flat strikes.
#[derive(Clone, Copy)]
struct Start {
    approach: f64,
    flat_angle_deg: f64,
}

/// The start of the passage comparisons: [`APPROACH`], the flat at 30°.
const USUAL_START: Start = Start { approach: APPROACH, flat_angle_deg: 30.0 };

/// A rail damping ratio of a tenth of a percent: with it, finite tracks of
/// 959 and 1919 sleepers agree on every sensor signal within 0.05 % of its
/// peak while the moving track covers it, while undamped they differ by up
/// to 1.6 % a third of a bay on (`the_passage_reference_against_a_longer_one`;
/// model.md §2.1), and forget where the run started.
const LIGHTLY_DAMPED_RAIL: f64 = 0.001;

/// The half car on the Winkler contact, a round front wheel or the 1 mm
/// CRF, past two sensors at the middle of a finite track of `sleepers` and
/// 0.2 m on (the moving track: at the same places), from `start`.
fn passage_params(kind: TrackKind, speed_kmh: f64, flat: bool, rail_damping: f64, sleepers: usize, start: Start) -> Params {
    let middle = (sleepers + 1) as f64 * Params::default().track.sleeper_spacing / 2.0;
    let mut p = past_sensors(VehicleModel::HalfCar, middle - start.approach, middle);
    p.speed.0 = speed_kmh / 3.6;
    if flat {
        p.wheels[0].flats[0].position = start.flat_angle_deg.to_radians();
    } else {
        p.wheels[0].flats.clear();
    }
    p.track.rail_damping_ratio = rail_damping;
    p.observation_point = middle;
    match kind {
        TrackKind::Finite => p.track.sleepers = sleepers,
        TrackKind::Moving => p.track.kind = TrackKind::Moving,
    }
    p
}

/// The moving track's run past the sensors (or a finite track's of
/// `other` sleepers) beside the finite track's of `reference` sleepers,
/// printed; the sensors compared from the car's centre `from` before them
/// on; `covered` from the first sensor.
fn passage_comparison(speed_kmh: f64, flat: bool, rail_damping: f64, reference: usize, other: Option<usize>, from: f64) -> SideBySide {
    passage_comparison_from(USUAL_START, speed_kmh, flat, rail_damping, reference, other, from)
}

/// [`passage_comparison`] from `start`.
fn passage_comparison_from(start: Start, speed_kmh: f64, flat: bool, rail_damping: f64, reference: usize, other: Option<usize>, from: f64) -> SideBySide {
    let build = |kind: TrackKind, sleepers: usize| Simulation::new(passage_params(kind, speed_kmh, flat, rail_damping, sleepers, start)).unwrap();
    let (compared, what) = match other {
        Some(sleepers) => (build(TrackKind::Finite, sleepers), format!("finite {sleepers}")),
        None => (build(TrackKind::Moving, reference), "moving".to_string()),
    };
    let sensor = compared.params().sensors[0].position;
    let mut run = side_by_side(build(TrackKind::Finite, reference), compared, start.approach + DEPARTURE, 2, sensor - from);
    run.covered = (run.covered.0 - sensor, run.covered.1 - sensor);
    let [over, mid] = run.sensors;
    println!(
        "{speed_kmh:>5} km/h, {:<9} rail damping {rail_damping}, from {:.0} m (flat at {:.0}°), {what} against finite {reference}: contact force {:.2e}; \
         sensor over the sleeper / a third of a bay on: rail displacement {:.2e} / {:.2e}, pad force {:.2e} / {:.2e}, \
         rail acceleration {:.2e} / {:.2e} of their peaks ({:.3} / {:.3} m/s^2); covered with the car's centre {:.1}..{:.1} m from the sensors",
        if flat { "1 mm CRF," } else { "round," },
        start.approach,
        start.flat_angle_deg,
        run.force, over[0], mid[0], over[1], mid[1], over[2], mid[2], run.acceleration[0], run.acceleration[1],
        run.covered.0, run.covered.1,
    );
    run
}

/// A sensor passage entered and left on the way (model.md §2.1): the car
/// starts on the window 50 m before two sensors, rides onto the passage's
/// stretch 38 m before them and past its end 38 m after them back onto the
/// window (over 30 revolutions), beside the same run in the middle of a finite track of 959
/// sleepers, for a round wheel and the 1 mm CRF at 80, 120 and 160 km/h.
/// With the rail lightly damped (ζ_r = 0.001), so that the finite track's
/// ends do not matter, the contact force is within 0.5 % of its peak all the
/// way and every sensor signal, the rail acceleration too, within 1 % of its
/// peak while covered.
#[test]
fn a_sensor_passage_reproduces_a_long_finite_track() {
    for_each_speed_and_wheel(|speed, flat| {
        let run = passage_comparison(speed, flat, LIGHTLY_DAMPED_RAIL, PASSAGE_REFERENCE, None, f64::INFINITY);
        assert!(run.force < 5e-3, "{speed} km/h, flat {flat}: contact force differs by {:.2e} of the peak", run.force);
        run.assert_sensors_within(1e-2);
        // docs/validation.md's table: ≤ 0.012 % lightly damped (measured
        // 1.15e-4, the CRF at 160 km/h a third of a bay on).
        run.assert_displacement_and_pad_force_within(4e-4);
        assert!(run.covered.0 < -30.0 && run.covered.1 > 30.0, "{speed} km/h, flat {flat}: covered from {:?}", run.covered);
    });
}

/// `case(speed, flat)` at 80, 120 and 160 km/h, for the round wheel and
/// the 1 mm CRF, on two threads (issue 34: the six 959-sleeper runs of a
/// passage test are independent; a failure is raised again here with its
/// message; two, not six, to hold the memory of the 959-sleeper tracks at
/// once to four while the two passage tests run side by side).
fn for_each_speed_and_wheel(case: impl Fn(f64, bool) + Sync) {
    let cases: Vec<(f64, bool)> = [80.0, 120.0, 160.0].into_iter().flat_map(|speed| [(speed, false), (speed, true)]).collect();
    common::in_parallel(cases, 2, |(speed, flat)| case(speed, flat));
}

/// The same on the paper's undamped rail. The contact force, every sensor's
/// rail displacement and pad force and the rail acceleration over the
/// sleeper are within the same bounds; a third of a bay on, the rail
/// acceleration is not (0.76–1.04 % of the CRF's peak, 0.27–1.37 % over
/// other starts and flat angles, `where_the_flat_strikes`; 1.6–2.2 % of
/// the round wheel's). The long tracks do not settle it: 959 and 1919
/// sleepers differ there by up to 1.6 % of the round wheel's peak, and a
/// start further back moves the finite track's figure by 5.7 % (round
/// wheel, 20 m) and 5.6 % (CRF, 40 m)
/// (`the_undamped_rail_remembers_where_a_run_started`). The undamped rail's
/// pinned-pinned waves, which no pad damps, never decay: a long track
/// carries those the wheels and the start sent ahead and left behind, which
/// the moving track drops with the track beyond what it models (model.md
/// §2.1). Held within 2 % here for the CRF, 3 % for the round wheel.
#[test]
fn a_sensor_passage_on_the_undamped_rail() {
    for_each_speed_and_wheel(|speed, flat| {
        let run = passage_comparison(speed, flat, 0.0, PASSAGE_REFERENCE, None, f64::INFINITY);
        run.assert_within(if flat { 2e-2 } else { 3e-2 });
        // model.md §2.1 and docs/validation.md's table: ≤ 0.032 % undamped
        // (measured 3.23e-4, the CRF at 160 km/h a third of a bay on).
        run.assert_displacement_and_pad_force_within(1e-3);
    });
}

/// Where the flat strikes: the comparisons of the two tests above for the
/// CRF from four starts (50, 60, 70 and 90 m before the sensors) and three
/// flat angles (30°, 150°, 270°), so that the impacts fall at other places
/// along the track and relative to the sensors; 36 runs on each rail
/// (`cargo test --release --test moving_track -- --ignored --nocapture
/// where_the_flat_strikes`, the speeds in parallel). Lightly damped, every
/// signal is within 1 % of its peak; undamped, every one but the rail
/// acceleration a third of a bay on, which reaches 1.37 % of the CRF's
/// peak (160 km/h from 60 m, the flat at 150°): the waves of impacts made
/// on the window before the passage, which the undamped rail carries to the
/// sensors and the moving track dropped (model.md §2.1); how large they are
/// depends on the whole run (`the_undamped_rail_remembers_where_a_run_started`).
/// Held within 2 % there.
#[test]
#[ignore]
fn where_the_flat_strikes() {
    for rail_damping in [LIGHTLY_DAMPED_RAIL, 0.0] {
        let worst: Vec<[f64; 2]> = std::thread::scope(|scope| {
            let runs: Vec<_> = [80.0, 120.0, 160.0]
                .map(|speed| {
                    scope.spawn(move || {
                        let mut worst = [0.0f64; 2];
                        for approach in [50.0, 60.0, 70.0, 90.0] {
                            for flat_angle_deg in [30.0, 150.0, 270.0] {
                                let start = Start { approach, flat_angle_deg };
                                let run = passage_comparison_from(start, speed, true, rail_damping, PASSAGE_REFERENCE, None, f64::INFINITY);
                                assert!(run.covered.0 < -30.0 && run.covered.1 > 30.0, "covered from {:?}", run.covered);
                                run.assert_within(if rail_damping > 0.0 { 1e-2 } else { 2e-2 });
                                let [over, mid] = run.sensors;
                                worst = [worst[0].max(over[2]), worst[1].max(mid[2])];
                            }
                        }
                        worst
                    })
                })
                .into_iter()
                .collect();
            runs.into_iter().map(|run| run.join().unwrap()).collect()
        });
        let over = worst.iter().map(|w| w[0]).fold(0.0, f64::max);
        let mid = worst.iter().map(|w| w[1]).fold(0.0, f64::max);
        println!("rail damping {rail_damping}: over 36 starts and speeds the rail acceleration differs by at most {over:.2e} of its peak over the sleeper, {mid:.2e} a third of a bay on");
    }
}

/// How good the passage reference is (`cargo test --release --test
/// moving_track -- --ignored --nocapture the_passage_reference`): the
/// 959-sleeper track and the moving track against 1919 sleepers, with the
/// rail undamped and lightly damped; the 959 over the moving track's
/// passage and over the whole run, from its start.
#[test]
#[ignore]
fn the_passage_reference_against_a_longer_one() {
    for rail_damping in [0.0, LIGHTLY_DAMPED_RAIL] {
        for speed in [80.0, 120.0, 160.0] {
            for flat in [false, true] {
                // Over the moving track's passage, and over the whole run.
                let moving = passage_comparison(speed, flat, rail_damping, 1919, None, f64::INFINITY);
                passage_comparison(speed, flat, rail_damping, 1919, Some(PASSAGE_REFERENCE), -moving.covered.0);
                passage_comparison(speed, flat, rail_damping, 1919, Some(PASSAGE_REFERENCE), f64::INFINITY);
            }
        }
    }
}

/// Why the equivalence is held on a lightly damped rail: on the paper's
/// undamped rail a finite track remembers where its run started. Pairs of
/// runs at 80 km/h on the 959-sleeper reference, one started further
/// before the sensors than the other (the flat turned back by the extra
/// distance, so that it strikes at the same places), compared where the
/// car is at the same place (its centre from 38 m before the sensors to
/// 38 m past, where a passage reads them). Undamped, the rail acceleration
/// a third of a bay on differs: the round wheel's, started 70 m and 90 m
/// before, by more than 3 % of its peak (5.7 % measured; 7.3 % on 1919
/// sleepers), the waves the start sent into the pinned-pinned band edges;
/// the CRF's, started 120 m and 160 m before, by more than 2 % (measured
/// 5.6 %; on 1919 sleepers about 3 %), from 10 m past the sensors on, where the
/// waves of all its earlier impacts that travel just slower than the car
/// reach the sensors after it: a wake that nothing damps and that grows
/// with the run (behind the car 35 to 90 m/s² from 10 to 60 m past). So on
/// that rail no reference pins this signal down to 1 %, for either wheel:
/// not its length, nor where the run starts. With ζ_r = 0.001 every sensor
/// signal of each pair agrees within 0.01 % (measured 0.000 %).
///
/// A study of the reference, not of the moving track (issue 34: at 53 s
/// of 959-sleeper runs, eight of them 108–198 m long, it was half the CPU
/// time of this file and the last test to finish): `cargo test --release
/// --test moving_track -- --ignored --nocapture the_undamped_rail_remembers`,
/// its four pairs in parallel, asserts the same bounds.
#[test]
#[ignore = "a study of the finite reference (docs/validation.md, sensor passages)"]
fn the_undamped_rail_remembers_where_a_run_started() {
    let round = (false, 70.0, 20.0);
    let crf = (true, 120.0, 40.0);
    std::thread::scope(|scope| {
        let pairs: Vec<_> = [(round, 0.0), (round, LIGHTLY_DAMPED_RAIL), (crf, 0.0), (crf, LIGHTLY_DAMPED_RAIL)]
            .into_iter()
            .map(|(case, rail_damping)| scope.spawn(move || a_finite_track_remembers_its_start(case, rail_damping)))
            .collect();
        for pair in pairs {
            pair.join().unwrap_or_else(|panic| std::panic::resume_unwind(panic));
        }
    });
}

/// One pair of [`the_undamped_rail_remembers_where_a_run_started`]: the
/// wheel (`flat`), the later start and how much earlier the other starts, m.
fn a_finite_track_remembers_its_start((flat, later_start, earlier): (bool, f64, f64), rail_damping: f64) {
    let speed: f64 = 80.0;
    let h: f64 = 1e-4;
    let lead = (earlier / (speed / 3.6) / h).round() as usize;
    let run_from = |approach: f64| {
        let mut p = passage_params(TrackKind::Finite, speed, flat, rail_damping, PASSAGE_REFERENCE, USUAL_START);
        p.vehicle.initial_position = Some(p.sensors[0].position - approach);
        // Turned back by the extra distance, so that the flat strikes at the same places.
        let radius = p.vehicle.wheel_radius;
        p.vehicle.initial_angle.iter_mut().for_each(|angle| *angle -= (approach - later_start) / radius);
        Simulation::new(p).unwrap()
    };
    let (mut later, mut sooner) = (run_from(later_start), run_from(later_start + earlier));
    for k in 1..=lead {
        sooner.step_to(k as f64 * h).unwrap();
    }
    let sensor = later.params().sensors[0].position;
    let steps = ((later_start + 38.0) / (speed / 3.6) / h).round() as usize;
    let mut worst = [[0.0f64; 3]; 2];
    let mut peak = [[0.0f64; 3]; 2];
    for k in 1..=steps {
        later.step_to(k as f64 * h).unwrap();
        sooner.step_to((k + lead) as f64 * h).unwrap();
        let (a, b) = (later.outputs(), sooner.outputs());
        assert!((a.wheels[0].position - b.wheels[0].position).abs() < 1e-9, "the two runs at the same place");
        let centre = (a.wheels[0].position + a.wheels[1].position) / 2.0 - sensor;
        for s in 0..2 {
            let read = |o: &Outputs| [o.sensors[s].rail_displacement, o.sensors[s].railpad_force, o.sensors[s].rail_acceleration];
            let (x, y) = (read(&a), read(&b));
            for i in 0..3 {
                peak[s][i] = peak[s][i].max(x[i].abs());
                if centre >= -38.0 {
                    worst[s][i] = worst[s][i].max((x[i] - y[i]).abs());
                }
            }
        }
    }
    let relative: [[f64; 3]; 2] = std::array::from_fn(|s| std::array::from_fn(|i| worst[s][i] / peak[s][i]));
    println!(
        "{}, rail damping {rail_damping}: runs started {later_start} and {} m before the sensors differ, of each peak, over the sleeper / \
         a third of a bay on, by: rail displacement {:.2e} / {:.2e}, pad force {:.2e} / {:.2e}, rail acceleration {:.2e} / {:.2e}",
        if flat { "1 mm CRF" } else { "round" },
        later_start + earlier,
        relative[0][0], relative[1][0], relative[0][1], relative[1][1], relative[0][2], relative[1][2],
    );
    if rail_damping == 0.0 {
        let bound = if flat { 2e-2 } else { 3e-2 };
        assert!(relative[1][2] > bound, "undamped, the start shows a third of a bay on: {:.2e} of the peak", relative[1][2]);
    } else {
        assert!(relative.iter().flatten().all(|&r| r < 1e-4), "lightly damped, the start is forgotten: {relative:?}");
    }
}

/// `model` at 120 km/h on the Winkler contact, its front wheel at `front`
/// with a 1 mm CRF, past two sensors at `sensor` and 0.2 m on.
fn past_sensors(model: VehicleModel, front: f64, sensor: f64) -> Params {
    let mut p = Params::default();
    p.vehicle.model = model;
    p.contact.model = ContactModel::Winkler;
    p.vehicle.initial_position = Some(front);
    p.speed.0 = 120.0 / 3.6;
    p.sensors = [sensor, sensor + 0.2].iter().map(|&position| SensorParams { position }).collect();
    p.wheels[0].flats.push(Flat { kind: FlatType::CompletelyRounded, depth: 1e-3, length: Some(0.095), position: 30f64.to_radians(), shape: FlatShape::default() });
    p
}

/// Two runs of the same vehicle past the same two sensors, stepped side by
/// side at 1e-4 s.
struct SideBySide {
    /// Largest contact force difference of any wheel, over the largest force of the reference.
    force: f64,
    /// Per sensor, largest differences while the second run covers it, over
    /// the reference's peaks: rail displacement, pad force, rail acceleration.
    sensors: [[f64; 3]; 2],
    /// Per sensor, the largest rail acceleration difference while covered, m/s².
    acceleration: [f64; 2],
    /// The car's centre where the second run first and last covered a sensor, m.
    covered: (f64, f64),
}

impl SideBySide {
    /// The contact force within 0.5 % of its peak, every sensor signal within
    /// 1 % of its peak but the rail acceleration a third of a bay on (the
    /// second sensor), which is held within `mid_bay_acceleration`.
    fn assert_within(&self, mid_bay_acceleration: f64) {
        let [over, mid] = self.sensors;
        assert!(self.force < 5e-3, "contact force differs by {:.2e} of the peak", self.force);
        assert!(over.iter().chain(&mid[..2]).all(|&r| r < 1e-2), "over the sleeper {over:?}, a third of a bay on {mid:?}");
        assert!(mid[2] < mid_bay_acceleration, "rail acceleration a third of a bay on differs by {:.2e} of its peak", mid[2]);
    }

    /// Every sensor's rail displacement and pad force within `bound` of
    /// their peaks (issue 34: the passage tests held them at 1 %, 30 times
    /// the 0.032 % stated).
    fn assert_displacement_and_pad_force_within(&self, bound: f64) {
        for (s, relative) in self.sensors.iter().enumerate() {
            assert!(relative[..2].iter().all(|&r| r < bound), "sensor {}: rail displacement and pad force {:?} of their peaks", s + 1, &relative[..2]);
        }
    }

    fn assert_sensors_within(&self, bound: f64) {
        for (s, relative) in self.sensors.iter().enumerate() {
            println!("  sensor {}: rail displacement {:.2e}, pad force {:.2e}, rail acceleration {:.2e} of their peaks", s + 1, relative[0], relative[1], relative[2]);
            assert!(relative.iter().all(|&r| r < bound), "sensor {}: {relative:?}", s + 1);
        }
    }
}

/// `reference` and `other` over `travel` metres at the reference's speed,
/// with `wheels` wheels; the sensors compared once the car's centre is past
/// `from` (m, `other`'s track position).
fn side_by_side(reference: Simulation, other: Simulation, travel: f64, wheels: usize, from: f64) -> SideBySide {
    side_by_side_observed(reference, other, travel, wheels, from, &mut |_, _| {})
}

/// [`side_by_side`], showing `observe` both runs' outputs at every sample.
fn side_by_side_observed(mut reference: Simulation, mut other: Simulation, travel: f64, wheels: usize, from: f64, observe: &mut dyn FnMut(&Outputs, &Outputs)) -> SideBySide {
    let h: f64 = 1e-4;
    let steps = (travel / reference.params().speed.0 / h).round() as usize;
    let (mut force, mut force_peak) = (0.0f64, 0.0f64);
    let mut worst = [[0.0f64; 3]; 2];
    let mut peak = [[0.0f64; 3]; 2];
    let mut covered = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 1..=steps {
        let t = k as f64 * h;
        reference.step_to(t).unwrap();
        other.step_to(t).unwrap();
        let (a, b) = (reference.outputs(), other.outputs());
        observe(&a, &b);
        for (x, y) in a.wheels[..wheels].iter().zip(&b.wheels[..wheels]) {
            force = force.max((x.contact_force - y.contact_force).abs());
            force_peak = force_peak.max(x.contact_force);
        }
        for s in 0..2 {
            let read = |o: &Outputs| [o.sensors[s].rail_displacement, o.sensors[s].railpad_force, o.sensors[s].rail_acceleration];
            let (x, y) = (read(&a), read(&b));
            let centre = (b.wheels[0].position + b.wheels[wheels - 1].position) / 2.0;
            let compared = b.sensors[s].covered && centre >= from;
            for i in 0..3 {
                peak[s][i] = peak[s][i].max(x[i].abs());
                if compared {
                    worst[s][i] = worst[s][i].max((x[i] - y[i]).abs());
                }
            }
            if compared {
                covered = (covered.0.min(centre), covered.1.max(centre));
            }
        }
    }
    let sensors = std::array::from_fn(|s| std::array::from_fn(|i| worst[s][i] / peak[s][i]));
    SideBySide { force: force / force_peak, sensors, acceleration: [worst[0][2], worst[1][2]], covered }
}

/// Snapshots around a sensor passage (model.md §2.1): taken on the stretch,
/// and taken with the switch onto it or off it due at the next step, each
/// restores, into a simulation on the other track, to the same
/// continuation, bit for bit, as the run that never stopped.
#[test]
fn snapshots_around_a_sensor_passage_continue_the_same() {
    let h = 1e-4;
    let mut p = params(TrackKind::Moving, 120.0, true);
    // The passage of the sensors at 36 m and 36.2 m (plus the 239-sleeper
    // layout's shift) begins when the car has travelled some 20 m less.
    p.vehicle.initial_position = Some(p.sensors[0].position - 60.0);
    let mut sim = Simulation::new(p.clone()).unwrap();
    assert_eq!(sim.passage(), None, "the run starts before the passage");
    let mut k = 0;
    let mut snaps = Vec::new();
    // Before entering (the last step off the stretch), on it, and before leaving.
    let mut was = sim.passage();
    while snaps.len() < 3 {
        k += 1;
        assert!(k < 60_000, "the passage did not begin and end in 6 s");
        let before = sim.snapshot();
        sim.step_to(k as f64 * h).unwrap();
        let now = sim.passage();
        if now != was {
            snaps.push((k - 1, before));
            if now.is_some() {
                // A snapshot on the stretch, 0.2 s on.
                for _ in 0..2000 {
                    k += 1;
                    sim.step_to(k as f64 * h).unwrap();
                }
                snaps.push((k, sim.snapshot()));
            }
        }
        was = now;
    }
    assert_eq!(snaps[1].1.passage, Some(0), "the middle snapshot is on the passage's stretch");
    assert_eq!((snaps[0].1.passage, snaps[2].1.passage), (None, Some(0)));
    for (from, snap) in &snaps {
        // The run that never stopped.
        let mut reference = run_to(&p, *from, h);
        let mut restored = Simulation::new(p.clone()).unwrap();
        // Onto a simulation that stands elsewhere first: off the stretch
        // for the one on it, and the other way round.
        if snap.passage.is_none() {
            restored.restore(&snaps[1].1).unwrap();
        }
        restored.restore(snap).unwrap();
        for j in 1..=300 {
            let t = (*from + j) as f64 * h;
            reference.step_to(t).unwrap();
            restored.step_to(t).unwrap();
            let (a, b) = (reference.outputs(), restored.outputs());
            assert_eq!(a.wheels[0].contact_force.to_bits(), b.wheels[0].contact_force.to_bits(), "from step {from}, step {j}");
            assert_eq!(a.sensors[1].rail_acceleration.to_bits(), b.sensors[1].rail_acceleration.to_bits(), "from step {from}, step {j}");
        }
        assert_eq!(reference.state(), restored.state(), "from step {from}: the whole state");
    }
    // A passage this simulation does not have is refused, naming the field.
    let mut bad = snaps[1].1.clone();
    bad.passage = Some(1);
    let e = Simulation::new(p).unwrap().restore(&bad).unwrap_err().to_string();
    assert!(e.contains("snapshot.passage"), "{e}");
}

/// A run stepped from the start to step `k`, one solver step at a time.
fn run_to(p: &Params, k: usize, h: f64) -> Simulation {
    let mut sim = Simulation::new(p.clone()).unwrap();
    for i in 1..=k {
        sim.step_to(i as f64 * h).unwrap();
    }
    sim
}

/// Two sensors 25 m apart get a passage each; their stretches overlap, and
/// the car goes from the first straight onto the second midway between
/// them (model.md §2.1): each sensor is covered while the car passes it
/// (the second from two spacings after the handover),
/// and a snapshot taken on the first stretch restores, after the car has
/// moved on to the second, to the run that never stopped.
#[test]
fn close_sensor_passages_hand_over_midway() {
    let h = 1e-4;
    let mut p = params(TrackKind::Moving, 120.0, true);
    p.vehicle.initial_position = Some(250.0);
    p.sensors = [300.0, 325.0].iter().map(|&position| SensorParams { position }).collect();
    let mut sim = Simulation::new(p.clone()).unwrap();
    let mut covered = [(f64::INFINITY, f64::NEG_INFINITY); 2];
    let mut snap = None;
    let steps = (125.0 / (120.0 / 3.6) / h) as usize;
    for k in 1..=steps {
        sim.step_to(k as f64 * h).unwrap();
        let o = sim.outputs();
        let centre = (o.wheels[0].position + o.wheels[1].position) / 2.0;
        for (s, (from, to)) in covered.iter_mut().enumerate() {
            if o.sensors[s].covered {
                *from = from.min(centre);
                *to = to.max(centre);
            }
            assert!(!(o.sensors[0].covered && o.sensors[1].covered), "one passage at a time, at {centre} m");
        }
        if k == 10_000 {
            snap = Some((k, sim.snapshot()));
        }
    }
    println!("sensor 1 covered with the car's centre at {:.2}..{:.2} m, sensor 2 at {:.2}..{:.2} m", covered[0].0, covered[0].1, covered[1].0, covered[1].1);
    assert!(covered[0].0 < 300.0 - 30.0 && covered[1].1 > 325.0 + 30.0, "{covered:?}");
    // Handed over midway; the second read from two spacings on.
    assert!((covered[0].1 - 312.5).abs() < 1.0 && (covered[1].0 - covered[0].1 - 1.2).abs() < 0.01, "{covered:?}");
    let (k, snap) = snap.unwrap();
    assert_eq!(snap.passage, Some(0));
    // Restored after the run (off the stretches) and from the second stretch.
    let mut on_second = run_to(&p, 20_000, h);
    assert_eq!(on_second.snapshot().passage, Some(1));
    for restored in [&mut sim, &mut on_second] {
        let mut reference = run_to(&p, k, h);
        restored.restore(&snap).unwrap();
        for j in 1..=3000 {
            let t = (k + j) as f64 * h;
            reference.step_to(t).unwrap();
            restored.step_to(t).unwrap();
            assert_eq!(reference.outputs().sensors[0].rail_acceleration.to_bits(), restored.outputs().sensors[0].rail_acceleration.to_bits(), "step {j}");
        }
        assert_eq!(reference.state(), restored.state(), "the whole state");
    }
}

/// Handed over from one passage's stretch straight onto the next's (two
/// sensors 25.4 m apart, the second a third of a bay past a sleeper), a
/// round wheel at 120 km/h beside the same run on 959 sleepers with the
/// rail lightly damped: each sensor's signals within 1 % of their peaks
/// while covered. (Read at once after the handover, the second sensor's
/// rail acceleration was 0.89 m/s² off, 26 % of its peak: the handover's
/// ripple.)
#[test]
fn handed_over_sensor_passages_reproduce_a_long_finite_track() {
    let build = |kind: TrackKind| {
        let mut p = passage_params(kind, 120.0, false, LIGHTLY_DAMPED_RAIL, PASSAGE_REFERENCE, USUAL_START);
        let first = p.sensors[0].position;
        p.sensors[1].position = first + 25.4;
        Simulation::new(p).unwrap()
    };
    let moving = build(TrackKind::Moving);
    let run = side_by_side(build(TrackKind::Finite), moving, APPROACH + 25.4 + DEPARTURE, 2, f64::NEG_INFINITY);
    println!("handed over at 120 km/h, round wheel: contact force {:.2e} of the peak, rail acceleration {:.3} / {:.3} m/s^2", run.force, run.acceleration[0], run.acceleration[1]);
    run.assert_sensors_within(1e-2);
    assert!(run.force < 5e-3, "contact force differs by {:.2e} of the peak", run.force);
}

/// The reference of a vehicle on bogie windows past sensors: the same
/// vehicle on one window of `sleepers` for the whole of it, without passages.
fn on_one_window(mut p: Params, sleepers: usize) -> Params {
    p.track.window_per = wheeltrack::params::WindowPer::Vehicle;
    p.track.window_sleepers = Some(sleepers);
    p.track.passage_sleepers = 0;
    p
}

/// `vehicle` (120 km/h, 1 mm CRF on wheel 1) beside `reference` over
/// `travel` metres: every wheel's contact force within 0.5 % of the peak,
/// the sensor signals within 1 % of theirs while covered. Returns where the
/// vehicle's centre was when the sensors were first and last covered, m.
fn passes_as_on_one_window(what: &str, reference: Simulation, vehicle: Simulation, travel: f64) -> (f64, f64) {
    let wheels = vehicle.params().vehicle.wheel_count();
    let run = side_by_side(reference, vehicle, travel, wheels, f64::NEG_INFINITY);
    let (from, to) = run.covered;
    println!("{what}, 120 km/h, 1 mm CRF on wheel 1: contact force {:.2e} of the peak; sensors covered with the centre at {from:.2}..{to:.2} m", run.force);
    run.assert_sensors_within(1e-2);
    assert!(run.force < 5e-3, "contact force differs by {:.2e} of the peak", run.force);
    run.covered
}

/// A full car on one window per bogie (model.md §2.2) passes two sensors
/// (0.2 m apart)
/// on their passage's stretch, one window for the whole car (model.md
/// §2.1): carried from the two windows onto it (their rails added) and back
/// (each its share). Against the same car on one window of 359 sleepers
/// (216 m) for 80 m from 40 m before the sensors: the contact forces within
/// 0.5 % of their peak all the way, the sensor signals within 1 % of
/// theirs while covered.
#[test]
fn a_full_car_on_bogie_windows_passes_sensors_on_one_stretch() {
    let build = |reference: bool| {
        // The car's centre (10.25 m behind the front wheel) 40 m before the sensors.
        let mut p = past_sensors(VehicleModel::FullCar, 100.0 - 40.0 + 10.25, 100.0);
        p.track.kind = TrackKind::Moving;
        Simulation::new(if reference { on_one_window(p, 359) } else { p }).unwrap()
    };
    let car = build(false);
    assert_eq!(car.system().windows().len(), 2, "one window per bogie off the passage");
    let (from, to) = passes_as_on_one_window("full car", build(true), car, 80.0);
    // From 29.4 m before the sensors (read from two spacings on) to 29.4 m
    // past (the stretch's 98 spacings of travel).
    assert!((from - (100.1 - 29.4 + 1.2)).abs() < 0.3 && (to - (100.1 + 29.4)).abs() < 0.7, "covered with the car's centre at {from}..{to} m");
}

/// A train of two full cars (8 wheels, three windows off the passage)
/// passes two sensors on one stretch of twice its whole window
/// (`track.passage_sleepers` = 226, model.md §2.1), against the same train on one window of 399
/// sleepers without passages, 90 m at 120 km/h from 45 m before the
/// sensors: the contact forces within 0.5 % of their peak all the way, the
/// sensor signals within 1 % of theirs while covered.
#[test]
fn a_train_passes_sensors_on_one_stretch() {
    let build = |reference: bool| {
        let mut p = past_sensors(VehicleModel::Train, 0.0, 300.0);
        p.vehicle.cars = 2;
        p.track.kind = TrackKind::Moving;
        // Twice the train's whole window (113 sleepers): trains ride
        // passages only on a stretch that long.
        p.track.passage_sleepers = 226;
        // The train's centre 45 m before the sensors.
        let half = p.vehicle.wheel_offset(p.vehicle.wheel_count() - 1) / 2.0;
        p.vehicle.initial_position = Some(300.0 - 45.0 + half);
        Simulation::new(if reference { on_one_window(p, 399) } else { p }).unwrap()
    };
    let train = build(false);
    assert_eq!(train.params().passage_sleepers(), Some(226));
    assert_eq!(train.system().windows().len(), 3, "one window per group of bogies off the passage");
    let (from, to) = passes_as_on_one_window("train of 2 cars", build(true), train, 90.0);
    assert!(from < 300.0 - 30.0 && to > 300.2 + 30.0, "covered with the train's centre at {from}..{to} m");
}

/// The passages go by one window for the whole vehicle: a given
/// `track.window_sleepers` is that window for a vehicle on one window,
/// whatever `track.window_per` says, and one longer than half the stretch
/// has no passages.
#[test]
fn the_passages_go_by_the_window_the_vehicle_rides() {
    let mut p = params(TrackKind::Moving, 120.0, true);
    p.track.window_sleepers = Some(80);
    assert_eq!(p.vehicle_window_sleepers(), Some(80));
    let mut whole = p.clone();
    whole.track.window_per = wheeltrack::params::WindowPer::Vehicle;
    assert_eq!((p.passage_sleepers(), whole.passage_sleepers()), (None, None), "159 < 2 × 80");
    p.track.passage_sleepers = 160;
    assert_eq!(p.passage_sleepers(), Some(160));
    p.track.window_sleepers = Some(200);
    p.track.passage_sleepers = 400;
    assert_eq!(p.passage_sleepers(), Some(400));
    p.track.passage_sleepers = 399;
    assert_eq!(p.passage_sleepers(), None);
    // The full car: its bogies' windows of 61 sleepers, 18 m apart, need one of 91 for the car.
    let mut car = past_sensors(VehicleModel::FullCar, 50.0, 100.0);
    car.track.kind = TrackKind::Moving;
    assert_eq!(car.vehicle_window_sleepers(), Some(61));
    car.track.window_sleepers = Some(61);
    assert_eq!(car.vehicle_window_sleepers(), Some(91));
    assert_eq!(car.passage_sleepers(), None, "159 < 2 × 91");
}

/// A stretch entered from the window reads its sensors from two spacings
/// (1.2 m) on (model.md §2.1), and so does a run that starts there: at its
/// start as after a snapshot of that start is restored.
#[test]
fn a_passage_reads_its_sensors_two_spacings_on() {
    let mut p = past_sensors(VehicleModel::HalfCar, 100.0 - 45.0, 100.0);
    p.track.kind = TrackKind::Moving;
    let h = 1e-4;
    let centre = |sim: &Simulation| (sim.outputs().wheels[0].position + sim.outputs().wheels[1].position) / 2.0;
    let mut sim = Simulation::new(p.clone()).unwrap();
    let (mut entered, mut read) = (None, None);
    let mut k = 0;
    while read.is_none() {
        k += 1;
        assert!(k < 5000, "the sensors were not read within 0.5 s");
        sim.step_to(k as f64 * h).unwrap();
        if entered.is_none() && sim.passage().is_some() {
            entered = Some(centre(&sim));
            assert!(!sim.outputs().sensors[0].covered, "not read as the passage begins");
        }
        if sim.outputs().sensors[0].covered {
            read = Some(centre(&sim));
        }
    }
    let (entered, read) = (entered.unwrap(), read.unwrap());
    println!("passage entered with the car's centre at {entered:.4} m, sensors read from {read:.4} m");
    // The passage begins at the start of the step after its window origin
    // is reached, the reading at the step that reaches its own: the two
    // within two steps (6.7 mm) of 1.2 m apart (one spacing less would be 0.6 m).
    assert!((read - entered - 1.2).abs() < 0.01, "read {:.4} m after the passage began", read - entered);
    // A run that starts where the passage begins waits the same.
    p.vehicle.initial_position = Some(entered + 1.25 + 0.01);
    let started = Simulation::new(p.clone()).unwrap();
    assert_eq!(started.passage(), Some(0));
    assert!(!started.outputs().sensors[0].covered, "not read at the start");
    let mut restored = Simulation::new(p).unwrap();
    restored.restore(&started.snapshot()).unwrap();
    assert_eq!(restored.outputs(), started.outputs(), "the restored start reads the same");
}

/// A passage begins where the vehicle reaches it, not where a window moves
/// next: a full car whose bogie windows move on at other places than the
/// whole car's window (bogie centres 17.6 m apart, not a whole number of
/// spacings) is on the passage a few steps after its start in one call
/// as in steps of 1e-4 s.
#[test]
fn a_passage_begins_where_the_vehicle_reaches_it() {
    let mut p = past_sensors(VehicleModel::FullCar, 100.0 - 30.0 + 9.8, 100.0);
    p.track.kind = TrackKind::Moving;
    p.vehicle.half_bogie_distance = 8.8;
    let h = 1e-4;
    let mut stepped = Simulation::new(p.clone()).unwrap();
    let mut k = 0;
    while stepped.passage().is_none() {
        k += 1;
        assert!(k < 1000, "no passage within 0.1 s");
        stepped.step_to(k as f64 * h).unwrap();
    }
    for _ in 0..3 {
        k += 1;
        stepped.step_to(k as f64 * h).unwrap();
    }
    let mut whole = Simulation::new(p).unwrap();
    whole.step_to(k as f64 * h).unwrap();
    assert_eq!(whole.passage(), Some(0), "one call to step {k} is on the passage");
    let worst = whole.state().iter().zip(stepped.state()).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-12, "one call and single steps differ by up to {worst:e}");
}

/// A track that varies along its length (model.md §2.4) under
/// [`params_on`]'s positions on the 239-sleeper layout: a soft spot
/// (ballast and subgrade at 40 %) the car leaves early in its run, a
/// hanging sleeper under the first sensor with a 0.1 mm gap that closes
/// under each wheel, and from two sleepers past it a stiffer section
/// (ballast × 4, pads × 2.5 as stiff and 1.6 times as damped) that the car rides onto: each window carries
/// the sleepers it stands on as it moves.
fn on_varying_track(mut p: Params) -> Params {
    let offset = shift(REFERENCE);
    p.track.sections = vec![
        TrackSection { from: 30.0 + offset, to: 33.6 + offset, ballast_stiffness: Some(9.6e7), subgrade_stiffness: Some(2.6e7), ..Default::default() },
        TrackSection { from: 37.2 + offset, to: 80.0 + offset, ballast_stiffness: Some(9.6e8), railpad_stiffness: Some(3.0e8), railpad_damping: Some(2.0e5), ..Default::default() },
    ];
    p.track.voids = vec![TrackVoid { sleeper: None, at: Some(SENSORS[0] + offset), gap: 1e-4 }];
    p
}

/// The moving track over a section boundary and a hanging sleeper
/// (model.md §2.4) against the finite track of 239 sleepers with the same
/// supports, within the moving track's own bounds (model.md §2.1): the
/// window alone (it moves 15 times over the run, across the soft spot's
/// end, the void and the stiffer section's start) and a run started on the
/// sensors' passage, the 1 mm CRF at 120 km/h. Contact force within
/// 0.5 % of its peak, the sensors' rail displacement and pad force
/// within 1 % (the uniform track's figures: 0.29 % and 0.60 % for the
/// window, 0.015 % and 0.01 % on the passage), and the hanging sleeper's gap
/// closed and open at the same samples as on the finite track.
#[test]
fn the_moving_track_carries_sections_and_voids_as_a_long_finite_track() {
    let speed = 120.0;
    for passages in [false, true] {
        let reference = Simulation::new(on_varying_track(params_on(TrackKind::Finite, speed, true, REFERENCE))).unwrap();
        let mut moving = on_varying_track(params(TrackKind::Moving, speed, true));
        if !passages {
            moving = without_passages(moving);
        }
        let moving = Simulation::new(moving).unwrap();
        assert!(reference.system().track.has_varying_supports() && !moving.system().track.has_varying_supports(), "the finite track's supports vary, the moving track's windows carry theirs");
        let (run, gap) = side_by_side_with_gap(reference, moving, TRAVEL);
        let [over, mid] = run.sensors;
        println!(
            "varying track, {speed} km/h, 1 mm CRF, {}: contact force {:.2e}; sensor over the void / a third of a bay on: rail displacement {:.2e} / {:.2e}, \
             pad force {:.2e} / {:.2e}, rail acceleration {:.2e} / {:.2e} of their peaks; gap closed at {} of {} samples, {} disagree",
            if passages { "started on the passage" } else { "the window alone" },
            run.force, over[0], mid[0], over[1], mid[1], over[2], mid[2], gap.closed, gap.samples, gap.disagree,
        );
        // The moving track's own bounds (model.md §2.1), and closer to the
        // measured figures (docs/validation.md §2.4): the window alone
        // 8.4e-4 and 3.2e-3, on the passage 6.5e-5 and 2.0e-4.
        assert!(run.force < 5e-3, "contact force differs by {:.2e} of its peak", run.force);
        run.assert_displacement_and_pad_force_within(1e-2);
        let (force, sensor) = if passages { (2e-4, 4e-4) } else { (1.5e-3, 6e-3) };
        assert!(run.force < force, "contact force differs by {:.2e} of its peak (measured 8.4e-4 / 6.5e-5)", run.force);
        run.assert_displacement_and_pad_force_within(sensor);
        assert!(gap.closed > gap.samples / 10 && gap.closed < gap.samples, "the gap closes and opens: closed at {} of {}", gap.closed, gap.samples);
        assert_eq!(gap.disagree, 0, "the gap's state disagrees with the finite track's at {} samples", gap.disagree);
    }
}

/// How the first sensor's `gap_closed` went in [`side_by_side_with_gap`].
struct GapAgreement {
    samples: usize,
    /// Samples where the finite track's gap was closed while covered.
    closed: usize,
    /// Samples where the two runs' gaps disagree while covered.
    disagree: usize,
}

/// [`side_by_side`] of two runs with [`params_on`]'s two wheels from the
/// start, and the first sensor's gap state compared at every sample.
fn side_by_side_with_gap(reference: Simulation, other: Simulation, travel: f64) -> (SideBySide, GapAgreement) {
    let mut gap = GapAgreement { samples: 0, closed: 0, disagree: 0 };
    let mut record = |a: &Outputs, b: &Outputs| {
        if b.sensors[0].covered {
            gap.samples += 1;
            gap.closed += usize::from(a.sensors[0].gap_closed);
            gap.disagree += usize::from(a.sensors[0].gap_closed != b.sensors[0].gap_closed);
        }
    };
    let run = side_by_side_observed(reference, other, travel, 2, f64::NEG_INFINITY, &mut record);
    (run, gap)
}

/// A full car on one window per bogie (model.md §2.2) over a track that
/// varies (model.md §2.4) — a soft spot, a hanging sleeper under each
/// bogie at the start (so the static solve freezes the gaps of both
/// windows), a third under the sensors and a stiffer section past them —
/// through the sensors' passage and on, against the same car on one
/// window of 359 sleepers: the contact forces within 0.5 % of their peak,
/// the sensor signals within 1 % of theirs while covered.
#[test]
fn a_full_car_on_bogie_windows_carries_sections_and_voids() {
    let build = |reference: bool| {
        // The car's centre 40 m before the sensors at 100 m, its bogies' at 51 and 69 m.
        let mut p = past_sensors(VehicleModel::FullCar, 100.0 - 40.0 + 10.25, 100.0);
        p.track.kind = TrackKind::Moving;
        p.track.sections = vec![
            TrackSection { from: 60.0, to: 90.0, ballast_stiffness: Some(9.6e7), subgrade_stiffness: Some(2.6e7), ..Default::default() },
            TrackSection { from: 101.4, to: 200.0, ballast_stiffness: Some(9.6e8), railpad_stiffness: Some(3.0e8), ..Default::default() },
        ];
        p.track.voids = [51.0, 69.0, 100.2].iter().map(|&at| TrackVoid { sleeper: None, at: Some(at), gap: 1e-4 }).collect();
        Simulation::new(if reference { on_one_window(p, 359) } else { p }).unwrap()
    };
    let car = build(false);
    assert_eq!(car.system().windows().len(), 2, "one window per bogie off the passage");
    let hanging = |sim: &Simulation, b: usize| {
        let window = &sim.system().windows()[b];
        (1..=sim.system().track.sleepers as i64).filter(|i| [85, 115].contains(&(window.origin() + i))).count()
    };
    assert_eq!((hanging(&car, 0), hanging(&car, 1)), (1, 1), "each bogie's window holds one hanging sleeper at the start");
    passes_as_on_one_window("full car on a varying track", build(true), car, 60.0);
}

//! A track that varies along its length (model.md §2.4, issue 32):
//! `[[track.sections]]` and `[[track.voids]]` against the finite element
//! reference rail with the same supports (model.md §9), the fast path kept
//! bit for bit where sections repeat the track, and bad input refused.
//!
//! `cargo test --release --test track_sections -- --nocapture` prints the figures.

use wheeltrack::params::{IntegrationMethod, Params, Speed, TrackSection, TrackVoid};
use wheeltrack::track::modal::TrackState;
use wheeltrack::track::{FeSimulation, FeTrack};
use wheeltrack::{Driver, Simulation};

/// The moving force (250 kN) standing at `x` on the default 14-sleeper track.
fn standing_force(x: f64) -> Params {
    let mut p = Params::moving_force();
    p.vehicle.initial_position = Some(x);
    p.speed = Speed(0.0);
    p
}

/// A soft spot: ballast and pads at a quarter of the track's over `[3.0, 6.0)` m (sleepers 5–9).
fn soft_spot() -> TrackSection {
    TrackSection { from: 3.0, to: 6.0, ballast_stiffness: Some(6e7), railpad_stiffness: Some(3e7), subgrade_stiffness: Some(2e7), ..Default::default() }
}

/// Positions and velocities of the track of a finite run's state.
fn track_states<'a>(sim: &'a Simulation) -> (TrackState<'a>, TrackState<'a>) {
    let (y, lay) = (sim.state(), sim.system().layout());
    let np = lay.positions();
    let view = |offset: usize| TrackState {
        modal: &y[offset + lay.modal_range(0).start..offset + lay.modal_range(0).end],
        sleepers: &y[offset + lay.sleeper_range(0).start..offset + lay.sleeper_range(0).end],
        ballast: &y[offset + lay.ballast_range(0).start..offset + lay.ballast_range(0).end],
    };
    (view(0), view(np))
}

/// The modal run's pad force at every sleeper, N.
fn modal_pad_forces(sim: &Simulation) -> Vec<f64> {
    let (pos, vel) = track_states(sim);
    let track = &sim.system().track;
    (0..track.sleepers).map(|j| track.railpad_force(pos, vel, j)).collect()
}

/// Sections that repeat the track's own values change nothing, bit for
/// bit: the half car over a 1 mm flat, every output of every sample.
#[test]
fn uniform_sections_equal_no_sections_bit_for_bit() {
    let mut plain = Params::default();
    plain.wheels[0].flats.truncate(1);
    let mut same = plain.clone();
    let t = &plain.track;
    same.track.sections = vec![
        TrackSection { from: 0.0, to: 4.0, ballast_stiffness: Some(t.ballast_stiffness), railpad_stiffness: Some(t.railpad_stiffness), ..Default::default() },
        TrackSection {
            from: 4.0,
            to: 9.0,
            sleeper_mass: Some(t.sleeper_mass),
            shear_stiffness: Some(t.shear_stiffness),
            shear_damping: Some(t.shear_damping),
            subgrade_damping: Some(t.subgrade_damping),
            ..Default::default()
        },
    ];
    let mut a = Simulation::new(plain).unwrap();
    let mut b = Simulation::new(same).unwrap();
    assert!(!b.system().track.has_varying_supports(), "sections equal to the track's values must keep the fast path");
    assert_eq!(a.state(), b.state());
    for k in 1..=150 {
        let t = k as f64 * 2e-4;
        a.step_to(t).unwrap();
        b.step_to(t).unwrap();
        assert_eq!(format!("{:?}", a.outputs()), format!("{:?}", b.outputs()), "t = {t}");
    }
    assert_eq!(a.state(), b.state());
}

/// The per-sleeper path with every sleeper at the track's own values is
/// the fast path to rounding: a half-car run, 30 ms.
#[test]
fn the_per_sleeper_path_with_identical_sleepers_is_the_fast_path() {
    let worst = per_sleeper_path_against_the_fast_path(wheeltrack::params::RailBeam::EulerBernoulli);
    eprintln!("per-sleeper path against the fast path: largest force difference {worst:.3e} N");
    // Measured 3.9e-10 N (of about 1e5 N): rounding.
    assert!(worst < 1e-11 * 66.8e3 * 3.0, "{worst:e} N");
}

/// The largest difference of the contact and the observed pad force, N,
/// between the default scenario's first flat on the per-sleeper path (a
/// section of one sleeper whose shear damping differs by an ulp makes the
/// supports non-uniform without changing any figure) and on the fast path,
/// 30 ms, with the rail `beam`.
fn per_sleeper_path_against_the_fast_path(beam: wheeltrack::params::RailBeam) -> f64 {
    let mut p = Params::default();
    p.track.rail_beam = beam;
    p.wheels[0].flats.truncate(1);
    p.track.sections = vec![TrackSection { from: 4.0, to: 4.5, shear_damping: Some(p.track.shear_damping * (1.0 + f64::EPSILON)), ..Default::default() }];
    let mut varying = Simulation::new(p.clone()).unwrap();
    assert!(varying.system().track.has_varying_supports());
    p.track.sections.clear();
    let mut fast = Simulation::new(p).unwrap();
    let mut worst: f64 = 0.0;
    for k in 1..=150 {
        let t = k as f64 * 2e-4;
        fast.step_to(t).unwrap();
        varying.step_to(t).unwrap();
        let (a, b) = (fast.outputs(), varying.outputs());
        worst = worst.max((a.wheels[0].contact_force - b.wheels[0].contact_force).abs()).max((a.railpad_observed_force - b.railpad_observed_force).abs());
    }
    worst
}

/// The standing force's static rail deflection under it, modal and FE
/// (`elements` per span, the same supports), their relative difference,
/// and the largest pad-force difference relative to the largest FE pad force.
struct StaticAgainstFe {
    modal: f64,
    reference: f64,
    error: f64,
    pad_error: f64,
    largest: f64,
}

fn static_against_fe(p: &Params, x: f64, elements: usize) -> StaticAgainstFe {
    let sim = Simulation::new(p.clone()).unwrap();
    let modal = sim.outputs().wheels[0].rail_displacement;
    let fe = FeTrack::new(&p.track, elements).unwrap();
    let u = fe.static_solution(x, p.vehicle.moving_force).unwrap();
    let reference = fe.rail_displacement(&u, x);
    let pads = modal_pad_forces(&sim);
    let zero = vec![0.0; fe.dofs()];
    let fe_pads: Vec<f64> = (0..pads.len()).map(|j| fe.railpad_force(&u, &zero, j)).collect();
    let largest = fe_pads.iter().fold(0.0f64, |a, f| a.max(f.abs()));
    let pad_error = pads.iter().zip(&fe_pads).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / largest;
    StaticAgainstFe { modal, reference, error: (modal / reference - 1.0).abs(), pad_error, largest }
}

/// The static rail deflection over a soft spot against the FE rail with
/// the same supports: under the load on, beside and off the soft spot,
/// within 1 % (and the pad forces within 1 % of the largest).
#[test]
fn static_deflection_over_a_soft_section_matches_fe() {
    for x in [4.7, 3.1, 2.0, 6.3] {
        let mut p = standing_force(x);
        p.track.sections = vec![soft_spot()];
        let StaticAgainstFe { modal, reference, error, pad_error, largest } = static_against_fe(&p, x, 16);
        let mut uniform = standing_force(x);
        uniform.track.sections.clear();
        let stiff = Simulation::new(uniform).unwrap().outputs().wheels[0].rail_displacement;
        eprintln!(
            "soft spot, load at {x} m: modal {:.6} mm, FE {:.6} mm ({:.3} %), uniform track {:.6} mm; pad forces within {:.3} % of {:.1} kN",
            modal * 1e3,
            reference * 1e3,
            100.0 * error,
            stiff * 1e3,
            100.0 * pad_error,
            largest / 1e3
        );
        // Measured 0.028–0.062 %, pads within 0.006–0.025 %.
        assert!(error < 0.01, "load at {x} m: {:.3} %", 100.0 * error);
        assert!(pad_error < 0.01, "load at {x} m: pads {:.3} %", 100.0 * pad_error);
        if x == 4.7 {
            assert!(modal > 1.5 * stiff, "the soft spot deflects more: {modal} against {stiff}");
        }
    }
}

/// A hanging sleeper under the standing load, against the FE rail with the
/// same unilateral support: gaps that close (the sleeper hangs from the
/// rail, so it closes a gap up to about the rail's deflection, 2.4 mm) and
/// one that stays open; the rail deflection under the load and the pad forces of
/// the hanging sleeper and its neighbours within 2 %.
#[test]
fn a_hanging_sleeper_statically_matches_fe() {
    let x = 4.2; // over sleeper 7
    for (gap, closes) in [(0.1e-3, true), (1e-3, true), (2e-3, true), (4e-3, false), (0.0, true)] {
        let mut p = standing_force(x);
        p.track.voids = vec![TrackVoid { sleeper: Some(7), at: None, gap }];
        let sim = Simulation::new(p.clone()).unwrap();
        let modal = sim.outputs().wheels[0].rail_displacement;
        let (pos, _) = track_states(&sim);
        assert_eq!(sim.system().track.gap_closed(pos, 6), closes, "gap {gap}");
        let fe = FeTrack::new(&p.track, 16).unwrap();
        let u = fe.static_solution(x, p.vehicle.moving_force).unwrap();
        assert_eq!(fe.gap_closed(&u, 6), closes, "FE, gap {gap}");
        let reference = fe.rail_displacement(&u, x);
        let pads = modal_pad_forces(&sim);
        let zero = vec![0.0; fe.dofs()];
        let error = (modal / reference - 1.0).abs();
        eprint!("hanging sleeper 7, gap {:.1} mm ({}): rail {:.5} mm against FE {:.5} mm ({:.3} %); pads", gap * 1e3, if closes { "closed" } else { "open" }, modal * 1e3, reference * 1e3, 100.0 * error);
        // Measured 0.025–0.048 %; pads 0.009–0.18 % (the 2 mm gap's own, 30.6 kN).
        assert!(error < 0.02, "gap {gap}: {:.3} %", 100.0 * error);
        for j in [5, 6, 7] {
            let f = fe.railpad_force(&u, &zero, j);
            // Of the neighbours' force where the hanging sleeper's own is 0.
            let e = (pads[j] - f).abs() / f.abs().max(fe.railpad_force(&u, &zero, 5).abs());
            eprint!(" {}: {:.2} kN against {:.2} kN ({:.3} %)", j + 1, pads[j] / 1e3, f / 1e3, 100.0 * e);
            assert!(e < 0.02, "gap {gap}, sleeper {}: {:.3} %", j + 1, 100.0 * e);
        }
        eprintln!();
        if !closes {
            // The hanging sleeper's pad only carries the sleeper itself (no weight: 0).
            assert!(pads[6].abs() < 1e-6 * pads[5], "an open gap carries nothing: {}", pads[6]);
        }
    }
}

/// The peak pad forces of a hanging sleeper's neighbours under the moving
/// force passing at 100 km/h, against the FE rail (Newmark, 1e-5 s) with
/// the same unilateral support: within 3 %, with the modal track's
/// exponential RK4 at 1e-5 s and at the default 1e-4 s.
#[test]
fn the_peak_pad_force_beside_a_hanging_sleeper_matches_fe() {
    for step in [1e-5, 1e-4] {
        let worst = passing_force_over_a_hanging_sleeper(step);
        // Measured 0.038 % at 1e-5 s, 0.028 % at 1e-4 s (issue 32 asks 3 %).
        assert!(worst < 2e-3, "step {step:e}: {:.3} %", 100.0 * worst);
    }
}

/// The largest relative difference of the three peak pad forces, modal
/// (at `step`) against FE.
fn passing_force_over_a_hanging_sleeper(step: f64) -> f64 {
    let mut p = Params::moving_force();
    p.speed = Speed(100.0 / 3.6);
    p.vehicle.initial_position = Some(1.2);
    p.track.voids = vec![TrackVoid { sleeper: Some(7), at: None, gap: 0.3e-3 }];
    p.solver.step = step;
    // Sensors over the hanging sleeper and a neighbour: their gap states.
    p.sensors = vec![wheeltrack::params::SensorParams { position: 4.2 }, wheeltrack::params::SensorParams { position: 3.6 }];
    let mut modal = Simulation::new(p.clone()).unwrap();
    assert_eq!(modal.integration_method(), IntegrationMethod::ExponentialRk4, "auto does not run exact_linear on varying supports");
    let mut fe = FeSimulation::new(&p, 8, 1e-5).unwrap();
    let sleepers = [5usize, 6, 7];
    let (mut peak_modal, mut peak_fe) = ([0.0f64; 3], [0.0f64; 3]);
    let mut closed_fe = false;
    // The sensor's gap state: its changes, and the samples where it differs from the FE rail's.
    let mut gap_states = vec![modal.outputs().sensors[0].gap_closed];
    let mut disagreements = 0;
    let end = (7.2 - 1.2) / p.speed.0;
    let mut k = 0;
    while (k as f64) * 1e-4 < end {
        k += 1;
        let t = k as f64 * 1e-4;
        modal.step_to(t).unwrap();
        fe.step_to(t).unwrap();
        let pads = modal_pad_forces(&modal);
        for (i, &j) in sleepers.iter().enumerate() {
            peak_modal[i] = peak_modal[i].max(pads[j]);
            peak_fe[i] = peak_fe[i].max(fe.track().railpad_force(fe.displacement(), fe.velocity(), j));
        }
        closed_fe |= fe.track().gap_closed(fe.displacement(), 6);
        let o = modal.outputs();
        assert!(o.sensors[1].gap_closed && o.sensors[1].covered, "a sleeper without a gap bears on its ballast");
        if *gap_states.last().unwrap() != o.sensors[0].gap_closed {
            gap_states.push(o.sensors[0].gap_closed);
        }
        disagreements += usize::from(o.sensors[0].gap_closed != fe.track().gap_closed(fe.displacement(), 6));
    }
    assert!(closed_fe, "the gap closes under the passing force");
    // Open before the force comes, closed while it passes, open again behind it.
    assert_eq!(gap_states, [false, true, false], "sensor[1].gap_closed");
    eprintln!("sensor over the hanging sleeper: gap states {gap_states:?}, {disagreements} samples of 1e-4 s differ from the FE rail's");
    // Measured 0: the two agree at every sample.
    assert!(disagreements <= 2, "{disagreements} samples differ");
    let mut worst: f64 = 0.0;
    for (i, &j) in sleepers.iter().enumerate() {
        let e = (peak_modal[i] / peak_fe[i] - 1.0).abs();
        worst = worst.max(e);
        eprintln!("passing force, hanging sleeper 7 (gap 0.3 mm), modal step {step:e} s: peak pad force at sleeper {}: modal {:.3} kN, FE {:.3} kN ({:.3} %)", j + 1, peak_modal[i] / 1e3, peak_fe[i] / 1e3, 100.0 * e);
        // Measured 0.029 %, 0.038 %, 0.029 % at 1e-5 s; 0.022 %, 0.028 %, 0.020 % at 1e-4 s.
        assert!(e < 0.03, "sleeper {}: {:.3} %", j + 1, 100.0 * e);
    }
    worst
}

/// `exact_linear` is refused where the supports vary, naming the method.
#[test]
fn exact_linear_is_refused_on_varying_supports() {
    let mut p = Params::moving_force();
    p.track.sections = vec![soft_spot()];
    assert_eq!(p.integration_method(), IntegrationMethod::ExponentialRk4);
    p.solver.method = IntegrationMethod::ExactLinear;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("solver.method") && e.contains("track.sections"), "{e}");
}

/// Bad sections and voids in a scenario file are refused naming the key.
#[test]
fn bad_sections_and_voids_in_a_scenario_are_refused_naming_the_key() {
    let cases = [
        ("[[track.sections]]\nfrom = 2.0\nto = 1.0\n", "track.sections[1].to"),
        ("[[track.sections]]\nfrom = 1.0\nto = 20.0\n", "track.sections[1].to"),
        ("[[track.sections]]\nfrom = 1.0\nto = 3.0\n[[track.sections]]\nfrom = 2.0\nto = 4.0\nballast_stiffness = 1e9\n", "track.sections[2].from"),
        ("[[track.sections]]\nfrom = 1.0\nto = 3.0\nballast_stiffness = -1.0\n", "track.sections[1].ballast_stiffness"),
        ("[[track.voids]]\nsleeper = 3\ngap = -1e-3\n", "track.voids[1].gap"),
        ("[[track.voids]]\nsleeper = 30\ngap = 1e-3\n", "track.voids[1].sleeper"),
        ("[[track.voids]]\nsleeper = 3\nat = 1.8\ngap = 1e-3\n", "track.voids[1].at"),
        // The moving track's sleepers go on past `track.sleepers`, to 1000 km.
        ("[track]\nkind = \"moving\"\n[[track.voids]]\nsleeper = 2000000\ngap = 1e-3\n", "track.voids[1].sleeper"),
        ("[track]\nkind = \"moving\"\n[[track.sections]]\nfrom = 100.0\nto = 2e6\n", "track.sections[1].to"),
        ("[track]\nkind = \"moving\"\n[[track.sections]]\nfrom = 100.25\nto = 100.5\n", "track.sections[1].to"),
    ];
    for (track, key) in cases {
        let text = format!("duration = 0.01\n{track}");
        let result = wheeltrack::scenario::Scenario::from_toml_str(&text, "test.toml").and_then(|s| s.params.validate().map(|_| ()));
        let e = result.expect_err(track).to_string();
        assert!(e.contains(key), "{track}: {e}");
    }
    // On the moving track a section and a void past the finite track's 14 sleepers are taken.
    let text = "duration = 0.01\n[track]\nkind = \"moving\"\n[[track.sections]]\nfrom = 100.0\nto = 200.0\nballast_stiffness = 1e9\n[[track.voids]]\nsleeper = 400\ngap = 1e-3\n";
    wheeltrack::scenario::Scenario::from_toml_str(text, "test.toml").and_then(|s| s.params.validate()).unwrap();
}

/// A section's value is a sweep axis by its dotted key, checked as in a
/// scenario file.
#[test]
fn a_sections_value_is_a_sweep_axis() {
    let sweep = |values: &str| {
        let text = format!(
            "name = \"soft\"\n[base]\nduration = 0.01\n[[base.track.sections]]\nfrom = 3.0\nto = 6.0\nballast_stiffness = 6e7\n\
             [[axes]]\nname = \"track.sections[1].ballast_stiffness\"\nvalues = {values}\n"
        );
        wheeltrack::sweep::Sweep::parse(&text, "soft.toml", "soft", std::path::Path::new("."))
    };
    let s = sweep("[3e7, 1.2e8, 4.8e8]").unwrap();
    assert_eq!(s.len(), 3);
    let stiffness: Vec<f64> = (0..3).map(|i| s.scenario(i).unwrap().params.track.sections[0].ballast_stiffness.unwrap()).collect();
    assert_eq!(stiffness, [3e7, 1.2e8, 4.8e8]);
    let e = sweep("[1e8, -1.0]").unwrap_err().to_string();
    assert!(e.contains("track.sections[1].ballast_stiffness"), "{e}");
}

/// V5 on a varying track: the half car at rest over a soft section whose
/// sleepers and ballast are heavier, beside two hanging sleepers (one gap
/// that closes under the front wheel, one too wide to close), starts in
/// static equilibrium (model.md §6 with §2.4) and stays there: every
/// contact force the static wheel load within 1e-6, the rail still.
#[test]
fn the_half_car_at_rest_on_a_varying_track_stays_in_static_equilibrium() {
    let mut p = Params { speed: Speed(0.0), ..Params::default() };
    p.wheels = Default::default();
    p.track.sections = vec![TrackSection { from: 3.0, to: 6.0, ballast_stiffness: Some(6e7), sleeper_mass: Some(400.0), ballast_mass: Some(1200.0), railpad_damping: Some(2e5), ..Default::default() }];
    // The front wheel stands over sleeper 8 (4.8 m), the rear one at 2.3 m; sleeper 10 at 6.0 m.
    p.vehicle.initial_position = Some(4.8);
    p.track.voids = vec![TrackVoid { sleeper: Some(8), at: None, gap: 0.2e-3 }, TrackVoid { sleeper: Some(10), at: None, gap: 3e-3 }];
    p.observation_point = 4.8;
    let static_load = p.vehicle.static_wheel_load(0);
    let mut sim = Simulation::new(p).unwrap();
    let (pos, _) = track_states(&sim);
    let track = &sim.system().track;
    assert!(track.gap_closed(pos, 7) && !track.gap_closed(pos, 9), "the 0.2 mm gap closes under the wheel, the 3 mm one does not");
    let start = sim.outputs();
    let mut worst: f64 = 0.0;
    for k in 1..=50 {
        sim.step_to(k as f64 * 2e-3).unwrap();
        let o = sim.outputs();
        for w in &o.wheels[..o.wheel_count] {
            worst = worst.max((w.contact_force / static_load - 1.0).abs());
        }
        assert!((o.rail_observed_displacement - start.rail_observed_displacement).abs() < 1e-12, "t = {}", o.time);
    }
    eprintln!("half car at rest on a varying track: contact forces within {worst:.2e} of the static wheel load");
    // Measured 2.3e-12.
    assert!(worst < 1e-6, "{worst:e}");
}

/// The varying track under the Timoshenko rail (model.md §2.3 with §2.4):
/// the per-sleeper path with identical sleepers is the fast path to
/// rounding, and the static rail over a soft spot with a hanging sleeper
/// in it matches the Timoshenko FE rail (32 elements per span) with the
/// same supports within 1 % under the load, its pad forces within 1 % of
/// the largest.
#[test]
fn the_timoshenko_rail_on_a_varying_track() {
    let timoshenko = wheeltrack::params::RailBeam::Timoshenko;
    let worst = per_sleeper_path_against_the_fast_path(timoshenko);
    eprintln!("Timoshenko: per-sleeper path against the fast path: largest force difference {worst:.3e} N");
    // Measured 2.6e-10 N: rounding.
    assert!(worst < 1e-11 * 66.8e3 * 3.0, "{worst:e} N");
    for x in [4.7, 3.1] {
        let mut p = standing_force(x);
        p.track.rail_beam = timoshenko;
        p.track.sections = vec![soft_spot()];
        p.track.voids = vec![TrackVoid { sleeper: Some(7), at: None, gap: 0.5e-3 }];
        let StaticAgainstFe { modal, reference, error, pad_error, largest } = static_against_fe(&p, x, 32);
        eprintln!("Timoshenko, soft spot with sleeper 7 hanging 0.5 mm, load at {x} m: modal {:.6} mm, FE {:.6} mm ({:.3} %); pads within {:.3} % of {:.1} kN", modal * 1e3, reference * 1e3, 100.0 * error, 100.0 * pad_error, largest / 1e3);
        // Measured 0.034 % and 0.046 %, pads 0.022 % and 0.040 % (issue 32 asks 1 %).
        assert!(error < 3e-3, "load at {x} m: {:.3} %", 100.0 * error);
        assert!(pad_error < 3e-3, "load at {x} m: pads {:.3} %", 100.0 * pad_error);
    }
}

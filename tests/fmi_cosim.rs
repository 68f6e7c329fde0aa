//! Co-simulation through the exported C functions: the FMU reproduces the
//! native Simulation bit for bit, inputs act as they should, FMU states roll
//! back exactly (in memory and serialized into a fresh instance), time never
//! drifts, and Reset starts over.

mod fmi_support;

use fmi_support::{run, vr, Fmu};
use std::ptr;
use wheeltrack::fmi2::exports::*;
use wheeltrack::fmi2::types::fmi2Status::fmi2OK;
use wheeltrack::fmi2::types::*;
use wheeltrack::params::GRAVITY;
use wheeltrack::scenario::Scenario;
use wheeltrack::outputs::{fmu_output_variables, sensor_output_variables, MAX_SENSORS};
use wheeltrack::{output_variables, Driver, Params, Simulation};

const H: f64 = 1e-4;

fn native_outputs(sim: &Simulation) -> Vec<f64> {
    let o = sim.outputs();
    // The FMU's outputs: the crate's, then all 16 sensor slots (unused: 0),
    // then the accelerations and the velocities of every slot, then each wheel slot's impact
    // statistics (count, min, mean, max; 0 without impacts).
    let mut out: Vec<f64> =
        fmu_output_variables().map(|v| (v.read)(&o)).collect();
    for s in sim.impact_statistics() {
        out.extend([s.count as f64, s.min().unwrap_or(0.0), s.mean().unwrap_or(0.0), s.max().unwrap_or(0.0)]);
    }
    out
}

fn default_params() -> Params {
    Scenario::default_scenario().params
}

fn index(name: &str) -> usize {
    output_variables().position(|v| v.name == name).unwrap()
}

fn get_state(fmu: &Fmu) -> fmi2FMUstate {
    let mut state: fmi2FMUstate = ptr::null_mut();
    // SAFETY: a live instance and a valid out-pointer.
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut state) }, fmi2OK);
    state
}

fn free_state(fmu: &Fmu, mut state: fmi2FMUstate) {
    // SAFETY: a state from fmi2GetFMUstate / fmi2DeSerializeFMUstate, freed once.
    assert_eq!(unsafe { fmi2FreeFMUstate(fmu.c, &mut state) }, fmi2OK);
    assert!(state.is_null());
}

/// `state` of `fmu` serialized.
fn serialize_state(fmu: &Fmu, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    // SAFETY: a live state of this FMU and a valid out-pointer.
    assert_eq!(unsafe { fmi2SerializedFMUstateSize(fmu.c, state, &mut size) }, fmi2OK);
    let mut blob = vec![0u8; size];
    // SAFETY: a buffer of `size` bytes.
    assert_eq!(unsafe { fmi2SerializeFMUstate(fmu.c, state, blob.as_mut_ptr().cast(), size) }, fmi2OK);
    blob
}

/// Deserializes `blob` into `fmu` and sets it as its state.
fn set_serialized_state(fmu: &Fmu, blob: &[u8]) {
    let mut restored: fmi2FMUstate = ptr::null_mut();
    // SAFETY: a valid blob of `blob.len()` bytes and a valid out-pointer.
    unsafe {
        assert_eq!(fmi2DeSerializeFMUstate(fmu.c, blob.as_ptr().cast(), blob.len(), &mut restored), fmi2OK);
        assert_eq!(fmi2SetFMUstate(fmu.c, restored), fmi2OK, "{}", fmu.log.text());
    }
    free_state(fmu, restored);
}

#[test]
fn the_fmu_reproduces_the_native_simulation_bit_for_bit() {
    let fmu = Fmu::initialized("native", Some(0.15));
    let mut sim = Simulation::new(default_params()).unwrap();
    assert_eq!(fmu.outputs(), native_outputs(&sim), "at t = 0 (static equilibrium)");
    for (k, fmu_out) in run(&fmu, 300, H).into_iter().enumerate() {
        sim.step_to((k + 1) as f64 * H).unwrap();
        assert_eq!(fmu_out, native_outputs(&sim), "after step {}", k + 1);
    }
    // The first flat struck within these 30 ms: the comparison covers an impact.
    let peak = sim.outputs().wheels[0].peak_contact_force / sim.system().static_wheel_load(0);
    assert!(peak > 1.5, "peak force ratio {peak}");
}

#[test]
fn variable_communication_steps_match_native_step_to() {
    let fmu = Fmu::initialized("variable", None);
    let mut sim = Simulation::new(default_params()).unwrap();
    let steps = [1e-4, 2.5e-4, 0.5e-4, 0.5e-4, 1e-3, 3e-5, 1e-4];
    let mut t = 0.0;
    for h in steps {
        assert_eq!(fmu.do_step(t, h), fmi2OK, "{}", fmu.log.text());
        t += h;
        sim.step_to(t).unwrap();
        let (f, n) = (fmu.outputs(), native_outputs(&sim));
        for (a, b) in f.iter().zip(&n) {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-300), "{a} vs {b} at t = {t}");
        }
    }
}

#[test]
fn time_is_counted_not_summed_so_it_never_drifts() {
    let fmu = Fmu::initialized("clock", None);
    // An importer that sums its steps: 0.1 ms added 500 times drifts from k·H by ulps,
    // which the FMU tolerates while keeping its own time as k·H.
    let mut summed = 0.0;
    for _ in 0..500 {
        assert_eq!(fmu.do_step(summed, H), fmi2OK, "{}", fmu.log.text());
        summed += H;
    }
    let mut last = 0.0;
    // SAFETY: valid out-pointer.
    assert_eq!(unsafe { fmi2GetRealStatus(fmu.c, fmi2LastSuccessfulTime, &mut last) }, fmi2OK);
    assert_eq!(last, 500.0 * H);
    assert_ne!(summed, 500.0 * H, "the importer's sum drifted (else this test shows nothing)");
}

#[test]
fn speed_changes_mid_run_act_on_the_next_step() {
    let fmu = Fmu::initialized("speed", None);
    let mut sim = Simulation::new(default_params()).unwrap();
    run(&fmu, 50, H);
    for k in 1..=50 {
        sim.step_to(k as f64 * H).unwrap();
    }
    let x0 = fmu.real("wheel[1].position");
    assert_eq!(fmu.set("speed", 20.0), fmi2OK);
    sim.set_speed(20.0).unwrap();
    for k in 50..100 {
        assert_eq!(fmu.do_step(k as f64 * H, H), fmi2OK);
        sim.step_to((k + 1) as f64 * H).unwrap();
    }
    let x1 = fmu.real("wheel[1].position");
    assert!((x1 - x0 - 20.0 * 50.0 * H).abs() < 1e-12, "travelled {} m", x1 - x0);
    assert_eq!(fmu.outputs(), native_outputs(&sim));
    assert_eq!(fmu.real("speed"), 20.0);
}

#[test]
fn a_rail_dip_under_a_wheel_unloads_it_momentarily_and_a_hump_loads_it() {
    let force = index("wheel[2].contact_force");
    let reference = Fmu::initialized("reference", None);
    let dip = Fmu::initialized("dip", None);
    let hump = Fmu::initialized("hump", None);
    run(&reference, 20, H);
    run(&dip, 20, H);
    run(&hump, 20, H);
    let load = reference.outputs()[force];
    assert_eq!(dip.set("wheel[2].rail_irregularity", 2e-5), fmi2OK);
    assert_eq!(hump.set("wheel[2].rail_irregularity", -2e-5), fmi2OK);
    let mut dip_min = f64::MAX;
    let mut hump_max = f64::MIN;
    for k in 20..30 {
        let t = k as f64 * H;
        for f in [&reference, &dip, &hump] {
            assert_eq!(f.do_step(t, H), fmi2OK);
        }
        let r = reference.outputs()[force];
        assert!((r / load - 1.0).abs() < 0.01, "the reference rear wheel rolls steadily: {}", r / load);
        dip_min = dip_min.min(dip.outputs()[force] / r);
        if k == 25 {
            let back = dip.outputs()[force] / r;
            assert!((back - 1.0).abs() < 0.05, "0.5 ms later the wheel rests on the lowered rail again: {back}");
        }
        hump_max = hump_max.max(hump.outputs()[force] / r);
    }
    // 20 µm against a contact stiffness of about 1.5e9 N/m: a change of the order of 30 kN.
    assert!(dip_min < 0.8, "dip: contact force down to {dip_min} of the reference");
    assert!(hump_max > 1.2, "hump: contact force up to {hump_max} of the reference");
    // The front wheel, 2.5 m ahead, feels only the fast bending waves within
    // 1 ms: 1.95 % with a converged step (RK4 at 5e-6 s), against more than
    // 20 % at the rear wheel.
    let front = index("wheel[1].contact_force");
    let front_change = dip.outputs()[front] / reference.outputs()[front] - 1.0;
    assert!(front_change.abs() < 0.03, "front wheel changed by {front_change}");
}

#[test]
fn the_external_force_at_initialization_enters_the_static_equilibrium() {
    let fmu = Fmu::new("preload");
    assert_eq!(fmu.set("body.external_force", 2e4), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    // Initial unknowns can be read in initialization mode.
    let p = default_params().vehicle;
    let expected = ((p.body_mass + p.bogie_mass) / 2.0 + p.wheel_mass) * GRAVITY + 1e4;
    let f = fmu.real("wheel[1].contact_force");
    assert!((f / expected - 1.0).abs() < 1e-6, "{f} vs {expected}");
    // A parameter changed in initialization mode changes them.
    assert_eq!(fmu.set("vehicle.wheel_mass", 1200.0), fmi2OK);
    let f2 = fmu.real("wheel[1].contact_force");
    assert!((f2 - f - 250.0 * GRAVITY).abs() < 1e-6 * f2, "{f2} - {f}");
    // So does the external force, an input, until initialization ends.
    assert_eq!(fmu.set("body.external_force", 4e4), fmi2OK);
    let f3 = fmu.real("wheel[1].contact_force");
    assert!((f3 - f2 - 1e4).abs() < 1e-6 * f3, "{f3} - {f2}");
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert!((fmu.real("wheel[1].force_ratio") - 1.0).abs() < 1e-6);
}

#[test]
fn get_and_set_fmu_state_rolls_back_exactly() {
    let fmu = Fmu::initialized("rollback", None);
    run(&fmu, 150, H);
    let at_t1 = fmu.outputs();
    let state = get_state(&fmu);
    let first: Vec<_> = (150..300).map(|k| {
        assert_eq!(fmu.do_step(k as f64 * H, H), fmi2OK);
        fmu.outputs()
    }).collect();
    // SAFETY: a live state of this FMU.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2OK);
    assert_eq!(fmu.outputs(), at_t1);
    let second: Vec<_> = (150..300).map(|k| {
        assert_eq!(fmu.do_step(k as f64 * H, H), fmi2OK);
        fmu.outputs()
    }).collect();
    assert_eq!(first, second);
    // The same state can be reused (overwritten in place) and set again.
    let mut reused = state;
    // SAFETY: a live state, overwritten in place.
    assert_eq!(unsafe { fmi2GetFMUstate(fmu.c, &mut reused) }, fmi2OK);
    assert_eq!(reused, state);
    free_state(&fmu, reused);
}

#[test]
fn a_serialized_state_continues_in_a_fresh_instance_with_its_parameters() {
    let a = Fmu::new("a");
    assert_eq!(a.set("track.railpad_stiffness", 1.5e8), fmi2OK);
    assert_eq!(a.set_integer(&[vr("wheel[2].flat[1].type")], &[3]), fmi2OK);
    assert_eq!(a.set("wheel[2].flat[1].depth", 1e-3), fmi2OK);
    assert_eq!(a.setup(0.0, Some(0.1)), fmi2OK);
    assert_eq!(a.enter_init(), fmi2OK);
    assert_eq!(a.exit_init(), fmi2OK, "{}", a.log.text());
    run(&a, 120, H);
    let state = get_state(&a);
    let blob = serialize_state(&a, state);
    free_state(&a, state);
    let tail_a: Vec<_> = (120..240).map(|k| {
        assert_eq!(a.do_step(k as f64 * H, H), fmi2OK);
        a.outputs()
    }).collect();

    let b = Fmu::new("b");
    set_serialized_state(&b, &blob);
    assert_eq!(b.real("track.railpad_stiffness"), 1.5e8, "parameters travel with the state");
    let tail_b: Vec<_> = (120..240).map(|k| {
        assert_eq!(b.do_step(k as f64 * H, H), fmi2OK, "{}", b.log.text());
        b.outputs()
    }).collect();
    assert_eq!(tail_a, tail_b);
    // The stop time travelled too.
    assert_eq!(b.do_step(240.0 * H, 0.1), wheeltrack::fmi2::types::fmi2Status::fmi2Error);
}

#[test]
fn reset_starts_over_with_the_start_values() {
    let fmu = Fmu::initialized("reset", None);
    let first = run(&fmu, 60, H);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.set("speed", 10.0), fmi2OK);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.real("speed"), 120.0 / 3.6, "Reset restores the start values");
    assert_eq!(fmu.exit_init(), fmi2OK);
    assert_eq!(run(&fmu, 60, H), first);
}

#[test]
fn a_later_start_time_shifts_time_only() {
    let shifted = Fmu::new("shifted");
    assert_eq!(shifted.setup(2.0, Some(2.01)), fmi2OK);
    assert_eq!(shifted.enter_init(), fmi2OK);
    assert_eq!(shifted.exit_init(), fmi2OK);
    let plain = Fmu::initialized("plain", None);
    for k in 0..50 {
        assert_eq!(shifted.do_step(2.0 + k as f64 * H, H), fmi2OK, "{}", shifted.log.text());
        assert_eq!(plain.do_step(k as f64 * H, H), fmi2OK);
    }
    for (a, b) in shifted.outputs().iter().zip(plain.outputs()) {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-12), "{a} vs {b}");
    }
}

#[test]
fn fmu_sensors_report_what_the_native_sensors_report() {
    let fmu = Fmu::initializing("sensors", None);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[2]), fmi2OK);
    assert_eq!(fmu.set("sensor[1].position", 4.2), fmi2OK);
    assert_eq!(fmu.set("sensor[2].position", -3.0), fmi2OK);
    // Sensor 2 is off the rail: accepted, with a warning (issue 27.7).
    assert_eq!(fmu.exit_init(), fmi2Status::fmi2Warning, "{}", fmu.log.text());
    let warnings: Vec<_> = fmu.log.messages().into_iter().filter(|m| m.status == fmi2Status::fmi2Warning as i32).collect();
    assert_eq!(warnings.len(), 1, "{}", fmu.log.text());
    assert_eq!(warnings[0].category, "logStatusWarning");
    assert!(warnings[0].text.starts_with("fmi2ExitInitializationMode: sensor[2].position = -3 m is off the finite track (0, L = 9 m)"), "{}", warnings[0].text);
    let mut p = default_params();
    p.sensors = [4.2, -3.0].map(|position| wheeltrack::params::SensorParams { position }).to_vec();
    let mut sim = Simulation::new(p).unwrap();
    let mut peak = 0.0f64;
    for (k, fmu_out) in run(&fmu, 300, H).into_iter().enumerate() {
        sim.step_to((k + 1) as f64 * H).unwrap();
        assert_eq!(fmu_out, native_outputs(&sim), "after step {}", k + 1);
        let column = |name: &str| output_variables().chain(sensor_output_variables(MAX_SENSORS)).position(|v| v.name == name).unwrap();
        peak = peak.max(fmu_out[column("sensor[1].railpad_force")]);
        assert_eq!(fmu_out[column("sensor[1].covered")], 1.0);
        assert_eq!(fmu_out[column("sensor[2].railpad_force")], 0.0);
        assert_eq!(fmu_out[column("sensor[2].covered")], 0.0);
    }
    assert_eq!(fmu.real("sensor[1].railpad_force"), sim.outputs().sensors[0].railpad_force);
    assert!(peak > 30e3, "{peak}");
}

#[test]
fn fmu_state_with_other_sensors_rebuilds_the_simulation() {
    let fmu = Fmu::initializing("sensor-state", None);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[2]), fmi2OK);
    assert_eq!(fmu.set("sensor[1].position", 4.2), fmi2OK);
    // On the rail (its start value 0 is the pinned end: off the track, a warning).
    assert_eq!(fmu.set("sensor[2].position", 6.0), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    run(&fmu, 50, H);
    let (status, mut state) = fmu.get_state();
    assert_eq!(status, fmi2OK);
    let saved = fmu.outputs();
    assert_eq!(fmu.get_boolean(&[vr("sensor[1].covered")]).1, [1]);
    // The same model but for the sensors: no sensor runs.
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter_init(), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[0]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    run(&fmu, 10, H);
    assert_eq!(fmu.get_boolean(&[vr("sensor[1].covered")]).1, [0]);
    assert_eq!(fmu.set_state(state), fmi2OK, "{}", fmu.log.text());
    assert_eq!(fmu.get_integer(&[vr("sensors.count")]).1, [2]);
    assert_eq!(fmu.get_boolean(&[vr("sensor[1].covered")]).1, [1], "the state's sensors run again");
    assert_eq!(fmu.outputs(), saved);
    assert_eq!(fmu.free_state(&mut state), fmi2OK);
}

/// Each wheel's `impact_count`, `impact_min`, `impact_mean` and `impact_max` of the half car.
fn impact_outputs(fmu: &Fmu) -> Vec<f64> {
    let mut out = Vec::new();
    for w in 1..=2 {
        let (status, count) = fmu.get_integer(&[vr(&format!("wheel[{w}].impact_count"))]);
        assert_eq!(status, fmi2OK, "{}", fmu.log.text());
        out.push(f64::from(count[0]));
        for field in ["impact_min", "impact_mean", "impact_max"] {
            out.push(fmu.real(&format!("wheel[{w}].{field}")));
        }
    }
    out
}

#[test]
fn impact_statistics_are_the_native_figures_and_travel_with_the_fmu_state() {
    let scenario = Scenario::default_scenario();
    let steps = (scenario.duration / H).round() as usize;
    let fmu = Fmu::initialized("impacts", Some(scenario.duration));
    let mut sim = Simulation::new(scenario.params.clone()).unwrap();
    assert_eq!(impact_outputs(&fmu), vec![0.0; 8], "no impacts at t = 0: count 0 and the ratios 0 (FMI outputs cannot be NaN)");
    let mut listed = Vec::new();
    let mut saved = None;
    for k in 0..steps {
        assert_eq!(fmu.do_step(k as f64 * H, H), fmi2OK, "{}", fmu.log.text());
        sim.step_to((k + 1) as f64 * H).unwrap();
        listed.extend(sim.take_impacts());
        assert_eq!(fmu.outputs(), native_outputs(&sim), "after step {}", k + 1);
        let now = impact_outputs(&fmu);
        if saved.is_none() && now[0] >= 1.0 {
            saved = Some((k + 1, get_state(&fmu), now));
        }
    }
    let end = impact_outputs(&fmu);
    // At the end: the figures of the run's list of impacts (open passages included), bit for bit.
    listed.extend(sim.open_impacts());
    for w in 0..2 {
        let s = wheeltrack::impacts::ImpactStatistics::of(listed.iter().filter(|i| i.wheel == w + 1).map(|i| i.peak_force_ratio));
        assert_eq!(&end[4 * w..4 * w + 4], [s.count as f64, s.min().unwrap_or(0.0), s.mean().unwrap_or(0.0), s.max().unwrap_or(0.0)]);
    }
    let (k, state, at_state) = saved.expect("wheel 1 strikes within the default run");
    println!("impact outputs (wheels 1, 2: count, min, mean, max) after step {k}: {at_state:?}; at the end: {end:?}");
    assert!(end[0] > at_state[0] || end[4] > at_state[4], "impacts after the saved state (else the rollback shows nothing): {at_state:?} -> {end:?}");
    // SAFETY: a live state of this FMU.
    assert_eq!(unsafe { fmi2SetFMUstate(fmu.c, state) }, fmi2OK);
    assert_eq!(impact_outputs(&fmu), at_state, "rolled back");
    let blob = serialize_state(&fmu, state);
    free_state(&fmu, state);
    for j in k..steps {
        assert_eq!(fmu.do_step(j as f64 * H, H), fmi2OK);
    }
    assert_eq!(impact_outputs(&fmu), end, "the same impacts again after the rollback");
    let fresh = Fmu::new("impacts-fresh");
    set_serialized_state(&fresh, &blob);
    assert_eq!(impact_outputs(&fresh), at_state, "serialized with the state");
    for j in k..steps {
        assert_eq!(fresh.do_step(j as f64 * H, H), fmi2OK);
    }
    assert_eq!(impact_outputs(&fresh), end, "the same impacts in a fresh instance");
}

#[test]
fn the_impact_threshold_is_a_parameter_the_impact_outputs_count_with() {
    let scenario = Scenario::default_scenario();
    let steps = (scenario.duration / H).round() as usize;
    let mut ends = Vec::new();
    for threshold in [1.5, 4.5] {
        let fmu = Fmu::new("threshold");
        assert_eq!(fmu.set("impacts.threshold", threshold), fmi2OK);
        assert_eq!(fmu.setup(0.0, Some(scenario.duration)), fmi2OK);
        assert_eq!(fmu.enter_init(), fmi2OK);
        assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
        let mut params = scenario.params.clone();
        params.impacts.threshold = threshold;
        let mut sim = Simulation::new(params).unwrap();
        run(&fmu, steps, H);
        sim.step_to(steps as f64 * H).unwrap();
        assert_eq!(fmu.outputs(), native_outputs(&sim), "threshold {threshold}");
        ends.push(impact_outputs(&fmu));
    }
    println!("impact outputs at thresholds 1.5 and 4.5: {ends:?}");
    assert!(ends[1][0] >= 1.0 && ends[1][0] < ends[0][0], "a higher threshold counts fewer impacts: {ends:?}");
    // Checked with the other parameters when the initialization ends.
    let bad = Fmu::new("bad-threshold");
    assert_eq!(bad.set("impacts.threshold", 0.0), fmi2OK);
    assert_eq!(bad.setup(0.0, None), fmi2OK);
    assert_eq!(bad.enter_init(), fmi2OK);
    assert_ne!(bad.exit_init(), fmi2OK);
    let log = bad.log.text();
    assert!(log.contains("impacts.threshold") && log.contains("> 0"), "{log}");
}

/// On the moving track, a state taken after every step, a move due at it
/// or not, is accepted and rolls back to the same run: at 80 km/h a step
/// (2.2 mm) does not divide the spacing, so moves fall due between the
/// communication points (model.md §2.1: they are made at the start of the
/// next step). Before, such states were refused.
#[test]
fn moving_track_states_with_a_move_due_are_accepted() {
    let fmu = Fmu::initializing("moving-state", None);
    assert_eq!(fmu.set_integer(&[vr("track.kind")], &[1]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK);
    let reference = Fmu::initializing("moving-reference", None);
    assert_eq!(reference.set_integer(&[vr("track.kind")], &[1]), fmi2OK);
    assert_eq!(reference.exit_init(), fmi2OK);
    let speed = 80.0 / 3.6;
    for f in [&fmu, &reference] {
        assert_eq!(f.set("speed", speed), fmi2OK);
    }
    // 0.1 s: 2.2 m, three moves.
    for k in 0..1000 {
        let t = k as f64 * H;
        assert_eq!(fmu.do_step(t, H), fmi2OK, "{}", fmu.log.text());
        let (status, mut state) = fmu.get_state();
        assert_eq!(status, fmi2OK);
        assert_eq!(fmu.set_state(state), fmi2OK, "after step {}: {}", k + 1, fmu.log.text());
        assert_eq!(fmu.free_state(&mut state), fmi2OK);
        assert_eq!(reference.do_step(t, H), fmi2OK);
        assert_eq!(fmu.outputs(), reference.outputs(), "after step {}", k + 1);
    }
}

/// The moving track of [`moving_track_state_serialized_after_window_moves_continues_bit_identically`]:
/// a 3 m margin (a window of few sleepers), one sensor at 25 m read on a
/// passage stretch of 40 sleepers (24.6 m), so that the half car rides the
/// window, enters the stretch, passes the sensor and leaves it within 0.9 s.
const MOVING_SENSOR: f64 = 25.0;

/// The varying track of the moving-track state test (model.md §2.4, as
/// `track.sections` and `track.voids` take them): a stiffer stretch the
/// window moves over before the sensor, a hanging sleeper beside it that
/// closes under the wheels, and softer pads past it.
const MOVING_SECTIONS: &str = "[{from = 10.0, to = 20.0, ballast_stiffness = 9.6e8}, {from = 27.0, to = 40.0, railpad_stiffness = 4e7}]";
const MOVING_VOIDS: &str = "[{sleeper = 40, gap = 1e-4}]";

fn moving_fmu(name: &str, varying: bool) -> Fmu {
    let fmu = Fmu::initializing(name, None);
    assert_eq!(fmu.set_integer(&[vr("track.kind")], &[1]), fmi2OK);
    if varying {
        assert_eq!(fmu.set_string("track.sections", MOVING_SECTIONS), fmi2OK);
        assert_eq!(fmu.set_string("track.voids", MOVING_VOIDS), fmi2OK);
    }
    assert_eq!(fmu.set("track.window_margin", 3.0), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("track.passage_sleepers")], &[40]), fmi2OK);
    assert_eq!(fmu.set_integer(&[vr("sensors.count")], &[1]), fmi2OK);
    assert_eq!(fmu.set("sensor[1].position", MOVING_SENSOR), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    fmu
}

fn moving_native(varying: bool) -> Simulation {
    let mut p = default_params();
    if varying {
        p.track.sections = vec![
            wheeltrack::params::TrackSection { from: 10.0, to: 20.0, ballast_stiffness: Some(9.6e8), ..Default::default() },
            wheeltrack::params::TrackSection { from: 27.0, to: 40.0, railpad_stiffness: Some(4e7), ..Default::default() },
        ];
        p.track.voids = vec![wheeltrack::params::TrackVoid { sleeper: Some(40), at: None, gap: 1e-4 }];
    }
    p.track.kind = wheeltrack::params::TrackKind::Moving;
    p.track.window_margin = 3.0;
    p.track.passage_sleepers = 40;
    p.sensors = vec![wheeltrack::params::SensorParams { position: MOVING_SENSOR }];
    Simulation::new(p).unwrap()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// On the moving track, an FMU state serialized after many window moves
/// (on the window, and again on the sensor's passage stretch) and
/// deserialized into a fresh instance continues bit for bit: across the
/// window moves, the entry onto the passage stretch, the sensor passage
/// (pad force peak about 83 kN) and the return to the window; and the
/// first instance, rolled back to either state after it ran past both,
/// runs the same again. The instances also match the native Simulation
/// bit for bit at every communication point (which shows the moves and the
/// passage happened: `window_origins`, `passage`).
#[test]
fn moving_track_state_serialized_after_window_moves_continues_bit_identically() {
    let (on_passage_steps, peak_pad) = moving_state_continues_bit_identically(false);
    assert!(on_passage_steps > 500, "{on_passage_steps} steps on the passage");
    assert!(peak_pad > 5e4, "sensor pad force peak {peak_pad} N (measured 83 kN)");
}

/// The same on a track that varies along its length (model.md §2.4): the
/// window carries its sleepers' own supports through every move, the
/// passage's stretch its own, and a restored state (a fresh instance's, or
/// the first instance's rolled back) takes the supports of the track under
/// its windows, bit for bit.
#[test]
fn moving_track_state_over_sections_and_voids_continues_bit_identically() {
    let (on_passage_steps, peak_pad) = moving_state_continues_bit_identically(true);
    assert!(on_passage_steps > 500, "{on_passage_steps} steps on the passage");
    assert!(peak_pad > 5e4, "sensor pad force peak {peak_pad} N");
}

/// [`moving_track_state_serialized_after_window_moves_continues_bit_identically`], on the varying track or not:
/// the steps on the passage and the sensor's peak pad force, N.
fn moving_state_continues_bit_identically(varying: bool) -> (usize, f64) {
    const H_MOVING: f64 = 5e-4;
    const STEPS: usize = 2000;
    // Snapshots: at 0.2 s on the window (11 moves from origin -4 to 7), at
    // 0.55 s on the stretch (entered at 0.44 s; the sensor read from 0.48 s).
    const ON_WINDOW: usize = 400;
    const ON_PASSAGE: usize = 1100;
    let a = moving_fmu("moving-a", varying);
    let mut sim = moving_native(varying);
    let first_origin = sim.system().window_origin();
    let mut reference = Vec::with_capacity(STEPS);
    let mut blobs = Vec::new();
    let mut held = Vec::new();
    let mut peak_pad = 0.0f64;
    let mut on_passage_steps = 0;
    for k in 0..STEPS {
        assert_eq!(a.do_step(k as f64 * H_MOVING, H_MOVING), fmi2OK, "{}", a.log.text());
        sim.step_to((k + 1) as f64 * H_MOVING).unwrap();
        let out = bits(&a.outputs());
        assert_eq!(out, bits(&native_outputs(&sim)), "FMU against native after step {}", k + 1);
        reference.push(out);
        peak_pad = peak_pad.max(a.real("sensor[1].railpad_force"));
        on_passage_steps += usize::from(sim.passage().is_some());
        if k + 1 == ON_WINDOW || k + 1 == ON_PASSAGE {
            let covered = a.get_boolean(&[vr("sensor[1].covered")]).1[0];
            if k + 1 == ON_WINDOW {
                assert_eq!((sim.passage(), covered), (None, fmi2False), "on the window at the first snapshot");
                assert!(sim.system().window_origin() - first_origin >= 10, "moves before it: {}", sim.system().window_origin() - first_origin);
            } else {
                assert_eq!((sim.passage(), covered), (Some(0), fmi2True), "on the passage, the sensor read, at the second");
            }
            let state = get_state(&a);
            blobs.push((k + 1, serialize_state(&a, state)));
            held.push((k + 1, state));
        }
    }
    // The run went through the passage and back onto the window, far on.
    assert!(sim.passage().is_none() && sim.system().window_origin() - first_origin >= 50, "origin {}", sim.system().window_origin());
    for (from, blob) in &blobs {
        let fresh = Fmu::new("moving-fresh");
        set_serialized_state(&fresh, blob);
        for (k, expected) in reference.iter().enumerate().skip(*from) {
            assert_eq!(fresh.do_step(k as f64 * H_MOVING, H_MOVING), fmi2OK, "{}", fresh.log.text());
            assert!(bits(&fresh.outputs()) == *expected, "fresh instance from step {from}: differs after step {}", k + 1);
        }
    }
    // Rolled back in the first instance, from past the passage, in memory and serialized.
    for ((from, state), (_, blob)) in held.into_iter().zip(&blobs) {
        for serialized in [false, true] {
            match serialized {
                false => assert_eq!(a.set_state(state), fmi2OK, "{}", a.log.text()),
                true => set_serialized_state(&a, blob),
            }
            assert!(bits(&a.outputs()) == reference[from - 1], "outputs at the restored step {from}");
            for (k, expected) in reference.iter().enumerate().skip(from) {
                assert_eq!(a.do_step(k as f64 * H_MOVING, H_MOVING), fmi2OK, "{}", a.log.text());
                assert!(bits(&a.outputs()) == *expected, "rolled back to step {from} (serialized: {serialized}): differs after step {}", k + 1);
            }
        }
        free_state(&a, state);
    }
    (on_passage_steps, peak_pad)
}

/// The Timoshenko rail through the FMU (issue 31): set by the Integer twin
/// `track.rail_beam_code` (what libcosim sees), with its shear modulus, it
/// runs bit for bit as the native simulation, on the finite and on the
/// moving track, and a serialized state continues in a fresh instance.
#[test]
fn the_timoshenko_rail_through_the_fmu_is_the_native_one() {
    for moving in [false, true] {
        let name = if moving { "timoshenko_moving" } else { "timoshenko" };
        let fmu = Fmu::initializing(name, None);
        assert_eq!(fmu.set_integer(&[vr("track.rail_beam_code")], &[1]), fmi2OK);
        assert_eq!(fmu.set("track.shear_modulus", 70e9), fmi2OK);
        if moving {
            assert_eq!(fmu.set_integer(&[vr("track.kind")], &[1]), fmi2OK);
        }
        assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
        assert_eq!(fmu.get_integer(&[vr("track.rail_beam")]).1, [1], "one value under both names");
        let mut p = default_params();
        p.track.rail_beam = wheeltrack::params::RailBeam::Timoshenko;
        p.track.shear_modulus = 70e9;
        if moving {
            p.track.kind = wheeltrack::params::TrackKind::Moving;
        }
        let mut sim = Simulation::new(p).unwrap();
        let eb = Simulation::new(default_params()).unwrap();
        assert_ne!(native_outputs(&sim), native_outputs(&eb), "the Timoshenko rail is another rail");
        let steps = 400;
        for (k, fmu_out) in run(&fmu, steps, H).into_iter().enumerate() {
            sim.step_to((k + 1) as f64 * H).unwrap();
            assert_eq!(bits(&fmu_out), bits(&native_outputs(&sim)), "{name}: after step {}", k + 1);
        }
        let state = get_state(&fmu);
        let blob = serialize_state(&fmu, state);
        free_state(&fmu, state);
        // A fresh instance at the defaults (the Euler–Bernoulli rail): the
        // state brings the Timoshenko rail with it.
        let fresh = Fmu::initialized(name, None);
        set_serialized_state(&fresh, &blob);
        let mut t = steps as f64 * H;
        for _ in 0..100 {
            assert_eq!(fmu.do_step(t, H), fmi2OK, "{}", fmu.log.text());
            assert_eq!(fresh.do_step(t, H), fmi2OK, "{}", fresh.log.text());
            t += H;
        }
        let again = fresh.outputs();
        assert_eq!(bits(&again), bits(&fmu.outputs()), "{name}: the serialized state continues bit for bit");
    }
}

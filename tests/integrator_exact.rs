//! The exact propagation of the track under the moving force
//! (`solver.method = "exact_linear"`, what `auto` runs for the moving force)
//! against classical RK4 at a small step (the reference of model.md §7),
//! its independence of the step, rest under a standing load, speed changes,
//! remainder steps, and the parameters it refuses.
//! Run in release mode: `cargo test --release --test integrator_exact`.

use wheeltrack::params::{IntegrationMethod, Params, SolverParams, Speed};
use wheeltrack::track::exact::{fused_multiply_add_available, ExactLinear, MAX_BLOCK_MODES};
use wheeltrack::{Driver, Simulation};

mod common;
use common::{column, worst_difference};

/// V2's moving force (250 kN at 30 km/h, from x = 0).
fn moving_force() -> Params {
    Params { speed: Speed(30.0 / 3.6), ..Params::moving_force() }
}

fn with_method(mut p: Params, method: IntegrationMethod, step: f64) -> Params {
    p.solver = SolverParams { step, method, ..SolverParams::default() };
    p
}

fn history(params: Params, duration: f64, sample: f64) -> Vec<Vec<f64>> {
    common::history(Simulation::new(params).unwrap(), duration, sample)
}

/// RK4 at 2.5e-6 s (a twelfth of its stability bound for 45 modes) over 0.3 s
/// of V2, sampled every millisecond: the reference.
fn reference(params: &Params) -> Vec<Vec<f64>> {
    history(with_method(params.clone(), IntegrationMethod::Rk4, 2.5e-6), 0.3, 1e-3)
}

/// `auto` runs the exact propagator for the moving force, and at the
/// default step every output (rail under the load, at the observation point,
/// sleeper, rail pad) is within 1e-4 of its peak from RK4 at 2.5e-6 s (the
/// interpolated end forces, second order: 2.7e-5 measured), the rail under
/// the load within 1e-5; halving RK4's step changes them by 6e-8.
#[test]
fn exact_linear_matches_rk4_at_a_small_step() {
    let p = moving_force();
    assert_eq!(p.solver.method, IntegrationMethod::Auto);
    assert_eq!(p.integration_method(), IntegrationMethod::ExactLinear);
    let rk4 = reference(&p);
    let exact = history(p.clone(), 0.3, 1e-3);
    let (worst, name) = worst_difference(&exact, &rk4);
    let finer = history(with_method(p, IntegrationMethod::Rk4, 1.25e-6), 0.3, 1e-3);
    let (rk4_change, _) = worst_difference(&finer, &rk4);
    let under = column("wheel[1].rail_displacement");
    let peak = rk4.iter().map(|r| r[under]).fold(0.0, f64::max);
    let under_load = exact.iter().zip(&rk4).map(|(a, b)| (a[under] - b[under]).abs()).fold(0.0, f64::max) / peak;
    eprintln!(
        "exact at 1e-4 s vs RK4 at 2.5e-6 s: {worst:.3e} of the peak in {name}, {under_load:.3e} under the load; RK4 halved: {rk4_change:.3e}; peak {peak:.5e} m"
    );
    assert!(peak > 2e-3, "the load deflects the rail: {peak}");
    assert!(worst < 1e-4, "{name} differs by {worst:.3e} of its peak");
    // Measured 2.698e-7 (docs/validation.md: 2.7e-7); bound 1e-6 (issue 34: it was 1e-5).
    assert!(under_load < 1e-6, "under the load: {under_load:.3e}");
    assert!(rk4_change < 1e-6, "the reference is converged: {rk4_change:.3e}");
}

/// Without the ballast shear (`k_b = c_b = 0`) nothing is interpolated and
/// the result does not depend on the step: 1e-3 s, 1e-4 s and 1e-5 s agree
/// to 1e-10 of the peak. With it, the end forces are second order: halving
/// the step from 5e-4 s quarters the difference to the reference.
#[test]
fn exact_linear_is_exact_but_for_the_ballast_shear_ends() {
    let mut p = moving_force();
    p.track.shear_stiffness = 0.0;
    p.track.shear_damping = 0.0;
    let run = |h: f64| history(with_method(p.clone(), IntegrationMethod::ExactLinear, h), 0.3, 1e-3);
    let fine = run(1e-5);
    for h in [1e-4, 1e-3] {
        let (worst, name) = worst_difference(&run(h), &fine);
        eprintln!("no shear: h = {h:e} vs 1e-5: {worst:.3e} of the peak in {name}");
        // Measured 1.76e-12 and 1.74e-12 (docs/validation.md: 2e-12); bound
        // 1e-11 (issue 34: it was 1e-10).
        assert!(worst < 1e-11, "h = {h}: {name} differs by {worst:.3e}");
    }
    let p = moving_force();
    let rk4 = reference(&p);
    let error = |h: f64| worst_difference(&history(with_method(p.clone(), IntegrationMethod::ExactLinear, h), 0.3, 1e-3), &rk4).0;
    let (coarse, half) = (error(5e-4), error(2.5e-4));
    eprintln!("with shear: 5e-4 s {coarse:.3e}, 2.5e-4 s {half:.3e} of the peak (ratio {:.2})", coarse / half);
    assert!((3.0..5.0).contains(&(coarse / half)), "second order: {coarse:.3e} / {half:.3e}");
    // docs/validation.md states 6.7e-4 of the peak at 5e-4 s (measured 6.717e-4); bound 2e-3 (issue 34).
    assert!(coarse < 2e-3, "at 5e-4 s: {coarse:.3e} of the peak");
}

/// A standing load (v = 0) from its static equilibrium stays at rest to
/// rounding (1e-11 of the deflection over 1000 steps): the propagation is
/// exact for a constant force, at any step.
#[test]
fn standing_load_stays_at_rest() {
    let mut p = with_method(moving_force(), IntegrationMethod::ExactLinear, 1e-3);
    p.speed = Speed(0.0);
    p.vehicle.initial_position = Some(4.5);
    let mut sim = Simulation::new(p).unwrap();
    let start = sim.state().to_vec();
    sim.step_to(1.0).unwrap();
    let scale = start.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let drift = sim.state().iter().zip(&start).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    eprintln!("1000 steps of 1e-3 s at rest: largest drift {drift:.3e} of {scale:.3e}");
    assert!(scale > 1e-3 && drift < 1e-11 * scale, "drift {drift:.3e}");
}

/// A speed change between communication steps (new load responses) and
/// communication steps that are not a whole number of steps (one
/// exponential RK4 remainder each) follow the RK4 reference to 1e-5 of the peak.
#[test]
fn speed_changes_and_remainder_steps_follow_the_reference() {
    let p = moving_force();
    let drive = |mut sim: Simulation, step: f64| -> Vec<Vec<f64>> {
        let mut rows = Vec::new();
        let mut t = 0.0;
        let mut next_sample = 1e-3;
        while next_sample <= 0.3 + 1e-12 {
            if t >= 0.15 && sim.params().speed.0 != 0.0 && (sim.time() - 0.15).abs() < 0.5 * step {
                sim.set_speed(20.0).unwrap();
            }
            t = (t + step).min(next_sample);
            sim.step_to(t).unwrap();
            if (t - next_sample).abs() < 1e-12 {
                let o = sim.outputs();
                rows.push(wheeltrack::output_variables().map(|v| (v.read)(&o)).collect());
                next_sample += 1e-3;
            }
        }
        rows
    };
    let rk4 = drive(Simulation::new(with_method(p.clone(), IntegrationMethod::Rk4, 2.5e-6)).unwrap(), 1e-3);
    for step in [1e-3, 3.5e-4] {
        let sim = Simulation::new(p.clone()).unwrap();
        let exact = drive(sim, step);
        let (worst, name) = worst_difference(&exact, &rk4);
        eprintln!("speed 8.33 -> 20 m/s at 0.15 s, communication step {step:e}: {worst:.3e} of the peak in {name}");
        assert!(worst < 1e-5, "step {step}: {name} differs by {worst:.3e}");
    }
}

/// The portable and the fused (AVX2 + FMA) kernels agree to rounding.
#[test]
fn portable_and_fused_kernels_agree() {
    let p = moving_force();
    let sim = Simulation::new(p.clone()).unwrap();
    let track = sim.system().track.clone();
    let run = |fused: bool| {
        let mut exact = ExactLinear::new(&track, p.vehicle.moving_force).unwrap();
        exact.use_fused_kernel(fused);
        // Issue 34: use_fused_kernel(true) falls back to the portable kernel
        // without AVX2 + FMA; the flag says which one runs.
        assert_eq!(exact.fused_kernel(), fused && fused_multiply_add_available());
        exact.prepare(1e-4, p.speed.0).unwrap();
        let mut y = sim.state().to_vec();
        exact.load_state(&y);
        for i in 0..2000 {
            exact.step(i as f64 * 1e-4 * p.speed.0);
        }
        exact.store_state(&mut y);
        y
    };
    let (portable, fused) = (run(false), run(true));
    let scale = portable.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = portable.iter().zip(&fused).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    eprintln!("fused kernel available: {}; largest difference {worst:.3e} of {scale:.3e}", fused_multiply_add_available());
    if !fused_multiply_add_available() {
        eprintln!("no AVX2 + FMA on this CPU: only the portable kernel ran, nothing compared");
        return;
    }
    // Two kernels ran: fused multiply-adds round differently, so the states
    // differ in their last bits: measured 4.6e-16 of 9.2e-3 (5e-14 of the
    // largest state) after 2000 steps; bound 4 times that.
    assert!(worst > 0.0, "the fused kernel gave the portable kernel's bits: did it run?");
    assert!(scale > 1e-4 && worst <= 2e-13 * scale, "{worst:.3e}");
}

/// `exact_linear` is refused for the half car and for more than
/// `MAX_BLOCK_MODES` modes per sleeper harmonic, naming `solver.method`;
/// `auto` then runs the exponential RK4.
#[test]
fn exact_linear_is_refused_where_it_does_not_apply() {
    let half_car = with_method(Params::default(), IntegrationMethod::ExactLinear, 1e-4);
    let message = Simulation::new(half_car).unwrap_err().to_string();
    assert!(message.contains("solver.method") && message.contains("half_car"), "{message}");
    let mut dense = moving_force();
    dense.track.modes = Some((MAX_BLOCK_MODES + 1) * (dense.track.sleepers + 1));
    assert_eq!(ExactLinear::block_modes(dense.track.mode_count(), dense.track.sleepers), MAX_BLOCK_MODES + 1);
    assert_eq!(dense.integration_method(), IntegrationMethod::ExponentialRk4);
    dense.solver.method = IntegrationMethod::ExactLinear;
    let message = Simulation::new(dense).unwrap_err().to_string();
    assert!(message.contains("solver.method") && message.contains(&format!("at most {MAX_BLOCK_MODES} modes")), "{message}");
    assert_eq!(Params::default().integration_method(), IntegrationMethod::ExponentialRk4);
}

/// Tracks whose harmonics carry unequal numbers of modes or none, and a
/// single sleeper: the blocks still add up to the modal track (RK4 at a
/// small step, 0.1 s, every output within 1e-4 of its peak; 1e-6 for the
/// single sleeper, which has no shear and so nothing interpolated).
#[test]
fn uneven_and_tiny_tracks_match_rk4() {
    for (sleepers, modes) in [(1, 6), (14, 5), (14, 50), (6, 30)] {
        let mut p = moving_force();
        p.track.sleepers = sleepers;
        p.track.modes = Some(modes);
        p.track.allow_under_resolved_modes = true; // (14, 5): a harmonic without modes
        p.vehicle.initial_position = Some(0.25 * p.track.rail_length());
        p.observation_point = 0.5 * p.track.rail_length();
        let rk4_step = 0.1 * rk4_bound(&p);
        let rk4 = history(with_method(p.clone(), IntegrationMethod::Rk4, rk4_step), 0.1, 1e-3);
        let exact = history(with_method(p, IntegrationMethod::ExactLinear, 1e-4), 0.1, 1e-3);
        let (worst, name) = worst_difference(&exact, &rk4);
        eprintln!("m = {sleepers}, n = {modes}: exact vs RK4 at {rk4_step:.2e} s: {worst:.3e} of the peak in {name}");
        let tolerance = if sleepers == 1 { 1e-6 } else { 1e-4 };
        assert!(worst < tolerance, "m = {sleepers}, n = {modes}: {name} differs by {worst:.3e}");
    }
}

/// RK4's largest stable step for `p`, at most 1e-4 s.
fn rk4_bound(p: &Params) -> f64 {
    with_method(p.clone(), IntegrationMethod::Rk4, p.solver.step).largest_stable_step().min(1e-4)
}

/// A step the moving load's Taylor series cannot cover in `MAX_ORDER` terms
/// at 150 m/s (ten modes per span at 1e-3 s) is refused for `exact_linear`,
/// naming `solver.step` and the largest allowed step; `auto` then runs the
/// exponential RK4, and at that largest step `exact_linear` is accepted.
#[test]
fn a_step_beyond_the_load_series_is_refused() {
    let mut p = with_method(moving_force(), IntegrationMethod::ExactLinear, 1e-3);
    p.track.modes = Some(150);
    let message = match Simulation::new(p.clone()).unwrap_err() {
        wheeltrack::Error::InvalidParameter { name, allowed, .. } => {
            assert_eq!(name, "solver.step");
            allowed
        }
        other => panic!("unexpected {other:?}"),
    };
    assert!(message.contains("exact_linear") && message.contains("track.modes = 150"), "{message}");
    let h_max: f64 = message.trim_start_matches("<= ").split(' ').next().unwrap().parse().unwrap();
    assert!(h_max > 1e-4 && h_max < 1e-3, "{h_max}");
    p.solver.method = IntegrationMethod::Auto;
    assert_eq!(p.integration_method(), IntegrationMethod::ExponentialRk4);
    p.solver = SolverParams { step: 0.999 * h_max, method: IntegrationMethod::Auto, ..SolverParams::default() };
    assert_eq!(p.integration_method(), IntegrationMethod::ExactLinear);
    Simulation::new(p).unwrap();
}

/// Communication steps that leave a remainder longer than the exponential
/// RK4's stability bound (light sleepers, h = 1e-3 s, 1.5 ms communication
/// steps) stay bounded: the remainder runs in pieces within that bound, and
/// the run matches the one with whole communication steps.
#[test]
fn long_remainders_stay_within_the_exponential_rk4_bound() {
    let mut p = with_method(moving_force(), IntegrationMethod::Auto, 1e-3);
    p.track.sleeper_mass = 20.0;
    let mut etd = p.clone();
    etd.solver.method = IntegrationMethod::ExponentialRk4;
    assert!(etd.largest_stable_step() < 0.5 * p.solver.step, "the remainder would be unstable in one piece");
    assert_eq!(p.integration_method(), IntegrationMethod::ExactLinear);
    let rail = column("wheel[1].rail_displacement");
    let sample = |step: f64| -> Vec<f64> {
        let mut sim = Simulation::new(p.clone()).unwrap();
        let mut out = Vec::new();
        for k in 1..=300 {
            sim.step_to(k as f64 * step).unwrap();
            if k % (3e-3 / step).round() as usize == 0 {
                let o = sim.outputs();
                out.push(wheeltrack::output_variables().nth(rail).map(|v| (v.read)(&o)).unwrap());
            }
        }
        out
    };
    let (odd, whole) = (sample(1.5e-3), sample(1e-3));
    let n = odd.len().min(whole.len());
    let peak = whole.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = odd[..n].iter().zip(&whole[..n]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / peak;
    eprintln!("1.5 ms vs 1 ms communication steps over {n} samples: {worst:.3e} of the {peak:.4e} m peak");
    assert!(peak > 1e-3 && worst < 1e-2, "{worst:.3e}");
}

/// A force that leaves the rail in the middle of a communication step is an
/// error at the first step that would start outside; time, state and
/// outputs stay together at the last completed step (the force at most one
/// step past the end).
#[test]
fn leaving_the_rail_mid_step_keeps_time_and_state_together() {
    let mut p = moving_force();
    p.speed = Speed(10.0);
    p.vehicle.initial_position = Some(8.95);
    let mut sim = Simulation::new(p).unwrap();
    let err = sim.step_to(0.01).unwrap_err();
    assert!(matches!(err, wheeltrack::Error::LeftTrack { .. }), "{err}");
    let (t, x) = (sim.time(), sim.outputs().wheels[0].position);
    eprintln!("left the rail: time {t:.6} s, position {x:.6} m");
    assert!(t > 0.004 && t < 0.0052, "time {t}");
    assert!((x - (8.95 + 10.0 * t)).abs() < 1e-9, "position {x} at {t}");
    assert!(x > 9.0 && x - 9.0 <= 10.0 * 1e-4 + 1e-12, "one step past the end: {x}");
}

/// A remainder shorter than solver.step runs exponential RK4 in pieces of
/// 2.5/support_rate: a support rate so high that one remainder needs more
/// than MAX_SUBSTEPS pieces is refused up front (it ran 1e13 pieces: a hang).
#[test]
fn a_support_rate_too_high_for_the_remainder_is_refused_naming_solver_step() {
    for method in [IntegrationMethod::Auto, IntegrationMethod::ExactLinear] {
        let mut p = with_method(moving_force(), method, SolverParams::default().step);
        // Within the declared ranges (damping <= 1e9 N·s/m): a light ballast.
        p.track.ballast_damping = 1e9;
        p.track.ballast_mass = 1e-3;
        let Err(error) = Simulation::new(p) else { panic!("{method:?}: accepted") };
        let error = error.to_string();
        assert!(error.contains("solver.step") && error.contains("exact_linear") && error.contains("ballast"), "{method:?}: {error}");
    }
    // The default track: a remainder runs.
    let mut sim = Simulation::new(with_method(moving_force(), IntegrationMethod::ExactLinear, 1e-4)).unwrap();
    sim.step_to(2.5e-4).unwrap();
    assert!((sim.time() - 2.5e-4).abs() < 1e-15, "{}", sim.time());
}

//! Track-core validation (model.md §10, V1–V3) and closed-form checks of the
//! modal rail: the unsupported rail's frequencies and Frýba's series solution
//! for a moving force on a simply supported beam.
//!
//! Run in release mode: `cargo test --release --test track_validation -- --nocapture`
//! prints the figures behind each assertion.

use std::f64::consts::PI;
use wheeltrack::params::{Params, Speed, VehicleModel};
use wheeltrack::solver::Rk4;
use wheeltrack::system::System;
use wheeltrack::track::{static_deflection_under_load, FeSimulation, ModalTrack};
use wheeltrack::{Driver, Simulation};

/// Output (sampling) interval of the time histories compared here, s.
const SAMPLE: f64 = 1e-4;
/// Speed of the paper's track-only cases (its Figs. 2–3), m/s.
const SPEED_30_KMH: f64 = 30.0 / 3.6;

/// The moving force (250 kN by default) with `modes` modes at speed `v`.
fn moving_force(modes: usize, v: f64) -> Params {
    let mut p = Params::moving_force();
    assert_eq!(p.vehicle.model, VehicleModel::MovingForce);
    p.track.modes = Some(modes);
    // V3 runs n = 15 (one mode per span) to show what two or more per span buy.
    p.track.allow_under_resolved_modes = true;
    p.speed = Speed(v);
    p
}

/// RK4 step for `modes` modes: `h·ω_max ≤ 1.5` with `ω_max` the highest
/// unsupported mode `(nπ/L)²·sqrt(EI/ρS)` (RK4's stability limit on the
/// imaginary axis is 2.83), at most 1e-5 s, and dividing [`SAMPLE`] evenly.
fn rk4_step_for(p: &Params) -> f64 {
    let t = &p.track;
    let w_max = (t.mode_count() as f64 * PI / t.rail_length()).powi(2) * (t.bending_stiffness() / t.rail_mass_per_length()).sqrt();
    let per_sample = (SAMPLE * w_max / 1.5).ceil().max(SAMPLE / 1e-5);
    SAMPLE / per_sample
}

/// Rail displacement under a force starting at x = 0 with speed `v`,
/// sampled every [`SAMPLE`] while the force lies in `[0, x_end)`:
/// (position, displacement) pairs.
fn history(sim: &mut dyn Driver, v: f64, x_end: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut k = 0u64;
    while v * k as f64 * SAMPLE < x_end {
        let t = k as f64 * SAMPLE;
        sim.step_to(t).unwrap();
        let o = sim.outputs();
        out.push((o.wheels[0].position, o.wheels[0].rail_displacement));
        k += 1;
    }
    out
}

/// Static rail deflection under the force at `x` from the modal model: the
/// static equilibrium `Simulation::new` solves (model.md §6), at speed 0.
fn modal_static_deflection(modes: usize, x: f64) -> f64 {
    let mut p = moving_force(modes, 0.0);
    p.vehicle.initial_position = Some(x);
    p.solver.step = rk4_step_for(&p); // never used for a static state, but validated

    let sim = Simulation::new(p).unwrap();
    let o = sim.outputs();
    assert!((o.wheels[0].position - x).abs() < 1e-12);
    o.wheels[0].rail_displacement
}

/// V1: a static 250 kN load at mid-track (x = L/2, mid-span between
/// sleepers 7 and 8): modal n = 45 vs FE n_elt = 16 within 2 %, and the modal
/// model converges (n = 45 vs n = 135 within 1 %).
#[test]
fn v1_static_load_at_mid_track() {
    let p = Params::moving_force();
    let x = p.track.rail_length() / 2.0;
    let load = p.vehicle.moving_force;
    assert_eq!(load, 250e3);
    let modal_45 = modal_static_deflection(45, x);
    let modal_135 = modal_static_deflection(135, x);
    let fe_16 = static_deflection_under_load(&p, x, load, 16).unwrap();
    let fe_vs_modal = (modal_45 - fe_16).abs() / fe_16;
    let modes_45_vs_135 = (modal_45 - modal_135).abs() / modal_135;
    eprintln!(
        "V1: w(L/2) modal n=45 {:.6} mm, n=135 {:.6} mm, FE n_elt=16 {:.6} mm; modal45/FE diff {:.3} %, 45/135 diff {:.3} %",
        modal_45 * 1e3,
        modal_135 * 1e3,
        fe_16 * 1e3,
        100.0 * fe_vs_modal,
        100.0 * modes_45_vs_135
    );
    // A 250 kN load on this track deflects the rail by about a millimetre or two, downward.
    assert!(fe_16 > 0.5e-3 && fe_16 < 5e-3, "FE deflection {fe_16} m");
    assert!(fe_vs_modal < 0.02, "modal (n = 45) vs FE (n_elt = 16): {:.3} %", 100.0 * fe_vs_modal);
    assert!(modes_45_vs_135 < 0.01, "modal n = 45 vs n = 135: {:.3} %", 100.0 * modes_45_vs_135);
    // At the strength docs/validation.md states (issue 34): measured 0.034 %
    // and 0.031 %; bound 0.1 % (model.md §10 asks 2 % and 1 %, above).
    assert!(fe_vs_modal < 1e-3 && modes_45_vs_135 < 1e-3, "{fe_vs_modal:e}, {modes_45_vs_135:e}");
}

/// The figures of the refusal of too few modes (`track.modes`, docs/
/// scenarios.md; src/params/track.rs): under a static load at mid-span the
/// modal rail's deflection falls short of the FE rail's (16 elements per
/// span) by 1.8 % with one mode per span, 0.3 % with two, 0.04 % with
/// three, "on 14 and on 100 sleepers alike". Issue 34: stated, and no test
/// measured them. Measured, the load at mid-track: 14 sleepers 1.649 %,
/// 0.321 %, 0.034 %; 100 sleepers (mid-span of the middle bay) 1.844 %,
/// 0.322 %, 0.036 %. Held: one per span between 1.5 % and 2 %, two within
/// 0.3 ± 0.05 %, three below 0.05 %.
#[test]
fn fewer_modes_per_span_under_resolve_the_static_rail_as_the_refusal_says() {
    for sleepers in [14, 100] {
        let mut p = Params::moving_force();
        p.track.sleepers = sleepers;
        p.track.allow_under_resolved_modes = true;
        // Mid-span of the middle bay (for 14 sleepers: mid-track).
        let spacing = p.track.sleeper_spacing;
        let x = p.track.rail_length() / 2.0 + if sleepers % 2 == 1 { spacing / 2.0 } else { 0.0 };
        let fe_16 = static_deflection_under_load(&p, x, p.vehicle.moving_force, 16).unwrap();
        let mut lows = Vec::new();
        for per_span in 1..=3 {
            p.track.modes = Some(per_span * (sleepers + 1));
            p.vehicle.initial_position = Some(x);
            p.solver.step = rk4_step_for(&p);
            let modal = Simulation::new(p.clone()).unwrap().outputs().wheels[0].rail_displacement;
            let low = 100.0 * (fe_16 - modal) / fe_16;
            eprintln!("{sleepers} sleepers, {per_span} mode(s) per span: static deflection {:.6} mm against FE {:.6} mm, {low:.3} % low", modal * 1e3, fe_16 * 1e3);
            lows.push(low);
        }
        assert!((1.5..2.0).contains(&lows[0]) && (lows[1] - 0.3).abs() <= 0.05 && (0.0..0.05).contains(&lows[2]), "{sleepers} sleepers: {lows:?} % low");
    }
}

#[test]
fn v2_moving_load_modal_vs_fe() {
    let p = moving_force(45, SPEED_30_KMH);
    let l = p.track.sleeper_spacing;
    let (lo, hi) = (5.0 * l, 10.0 * l);
    let started = std::time::Instant::now();
    let mut modal = Simulation::new(p.clone()).unwrap();
    let modal_history = history(&mut modal, SPEED_30_KMH, hi + 1e-3);
    let modal_wall = started.elapsed();
    let started = std::time::Instant::now();
    let mut fe = FeSimulation::new(&p, 8, 1e-5).unwrap();
    let fe_history = history(&mut fe, SPEED_30_KMH, hi + 1e-3);
    let fe_wall = started.elapsed();
    assert_eq!(modal_history.len(), fe_history.len());
    let mut peak: f64 = 0.0;
    let mut largest_difference: f64 = 0.0;
    let mut compared = 0;
    for (&(x, w_modal), &(x_fe, w_fe)) in modal_history.iter().zip(&fe_history) {
        assert!((x - x_fe).abs() < 1e-9, "same load position at the same time");
        if (lo..=hi).contains(&x) {
            peak = peak.max(w_modal.abs()).max(w_fe.abs());
            largest_difference = largest_difference.max((w_modal - w_fe).abs());
            compared += 1;
        }
    }
    let relative = largest_difference / peak;
    eprintln!(
        "V2: {compared} samples over x in [{lo}, {hi}] m: peak {:.6} mm, max |modal - FE| {:.6} mm = {:.3} % of peak (wall: modal {:.2?}, FE {:.2?})",
        peak * 1e3,
        largest_difference * 1e3,
        100.0 * relative,
        modal_wall,
        fe_wall
    );
    assert!(compared > 3000, "the central five spans are sampled densely");
    assert!(peak > 0.5e-3, "peak {peak} m");
    assert!(relative < 0.02, "modal vs FE: {:.3} % of the peak", 100.0 * relative);
    // The stated 0.084 %; bound 0.3 % (issue 34; model.md §10 asks 2 %).
    assert!(relative < 3e-3, "modal vs FE: {:.3} % of the peak", 100.0 * relative);
}

/// V3: peak rail displacement under the 250 kN load at 30 km/h over the whole
/// passage (x from 0 to L, sampled every 1e-4 s) for n = 15, 30, 45, 60, 90
/// modes; the change from 45 to 90 is below 1 %. (The whole-passage peak lies
/// in the second and third spans from either end, where the shear-coupled
/// ballast is softer; the peak over the central five spans is checked too.) The RK4 step shrinks with n
/// so that h·ω_max ≤ 1.5 (1e-5 s up to n = 60, 1e-4/22 s for n = 90).
#[test]
fn v3_mode_convergence() {
    let mut peaks = Vec::new();
    for modes in [15, 30, 45, 60, 90] {
        let mut p = moving_force(modes, SPEED_30_KMH);
        p.solver.step = rk4_step_for(&p);
        let length = p.track.rail_length();
        let started = std::time::Instant::now();
        let mut sim = Simulation::new(p.clone()).unwrap();
        let h = history(&mut sim, SPEED_30_KMH, length);
        let peak = h.iter().map(|&(_, w)| w.abs()).fold(0.0, f64::max);
        let l = p.track.sleeper_spacing;
        let central = h
            .iter()
            .filter(|(x, _)| (5.0 * l..=10.0 * l).contains(x))
            .map(|&(_, w)| w.abs())
            .fold(0.0, f64::max);
        eprintln!(
            "V3: n = {modes:3}, h = {:.3e} s: peak {:.6} mm whole passage, {:.6} mm central five spans ({} samples, wall {:.2?})",
            p.solver.step,
            peak * 1e3,
            central * 1e3,
            h.len(),
            started.elapsed()
        );
        peaks.push((modes, peak, central));
    }
    let find = |n: usize| *peaks.iter().find(|(m, _, _)| *m == n).unwrap();
    let (_, whole_45, central_45) = find(45);
    let (_, whole_90, central_90) = find(90);
    let change = (whole_90 - whole_45).abs() / whole_90;
    let change_central = (central_90 - central_45).abs() / central_90;
    eprintln!(
        "V3: change 45 -> 90: {:.4} % (whole passage), {:.4} % (central five spans)",
        100.0 * change,
        100.0 * change_central
    );
    assert!(change < 0.01, "peak changes by {:.3} % from n = 45 to n = 90", 100.0 * change);
    assert!(change_central < 0.01, "central peak changes by {:.3} % from n = 45 to n = 90", 100.0 * change_central);
    // The stated 0.025 % (central spans; whole passage 0.042 %); bound 0.1 %
    // (issue 34; model.md §10 asks 1 %).
    assert!(change_central < 1e-3 && change < 1.5e-3, "{change_central:e}, {change:e}");
    assert!(peaks.iter().all(|&(_, w, c)| w > 0.5e-3 && w.is_finite() && c > 0.5e-3 && c <= w));
}

/// The unsupported pinned rail's modal frequencies are `(kπ/L)²·sqrt(EI/ρS)`
/// for k = 1..45, to 1e-12 relative.
#[test]
fn unsupported_rail_frequencies() {
    let p = Params::default();
    let t = &p.track;
    let track = ModalTrack::new(t);
    let frequencies = track.unsupported_frequencies();
    assert_eq!(frequencies.len(), 45);
    let l = t.rail_length();
    let wave_speed = (t.youngs_modulus * t.second_moment / (t.density * t.area)).sqrt();
    for (i, &w) in frequencies.iter().enumerate() {
        let k = (i + 1) as f64;
        let exact = (k * PI / l).powi(2) * wave_speed;
        assert!((w / exact - 1.0).abs() < 1e-12, "mode {k}: {w} vs {exact} rad/s");
    }
    // Mode 1 of the 9 m UIC60 rail: about 40 rad/s.
    assert!((frequencies[0] - 40.1).abs() < 0.1, "ω_1 = {}", frequencies[0]);
}

/// Frýba's series for a constant force `P` moving at `v` over a simply
/// supported beam (no foundation, no damping), starting undeflected at rest
/// with the force at x = 0:
///
/// `q̈_k + ω_k² q_k = (2P/(μL)) sin(kωt)`, `ω = πv/L`, `ω_k = k²ω_1`, so
///
/// `w(x,t) = (2PL³/(π⁴EI)) Σ_k sin(kπx/L)/(k²(k²−α²)) [sin(kωt) − (α/k) sin(ω_k t)]`,
/// `α = ω/ω_1` (the speed parameter), `ω_1 = (π/L)²·sqrt(EI/μ)`.
fn fryba_deflection(p: &Params, x: f64, t: f64, terms: usize) -> f64 {
    let tr = &p.track;
    let l = tr.rail_length();
    let ei = tr.bending_stiffness();
    let mu = tr.rail_mass_per_length();
    let force = p.vehicle.moving_force;
    let omega = PI * p.speed.0 / l;
    let omega_1 = (PI / l).powi(2) * (ei / mu).sqrt();
    let alpha = omega / omega_1;
    let scale = 2.0 * force * l.powi(3) / (PI.powi(4) * ei);
    (1..=terms)
        .map(|k| {
            let k = k as f64;
            let omega_k = k * k * omega_1;
            (k * PI * x / l).sin() / (k * k * (k * k - alpha * alpha))
                * ((k * omega * t).sin() - alpha / k * (omega_k * t).sin())
        })
        .sum::<f64>()
        * scale
}

/// The modal model (n = 45) with no supports against Frýba's series (400
/// terms) for a 250 kN force at 30 km/h (α = 0.073) and 60 m/s (α = 0.52):
/// the rail displacement under the force agrees within 0.5 % of its peak over
/// the whole passage.
///
/// The unsupported rail cannot be built through `Simulation::new` (validation
/// demands a positive rail pad stiffness), so the system is built directly
/// with `k_t = c_t = 0`: the rail then carries no support force, and the
/// sleeper and ballast masses stay at rest. The state starts at zero, which is
/// the undeflected rail at rest with the force at x = 0 (where every mode
/// shape vanishes), and is integrated by the crate's RK4 with h = 1e-5 s.
#[test]
fn fryba_moving_force_on_simply_supported_beam() {
    for v in [SPEED_30_KMH, 60.0] {
        let mut p = moving_force(45, v);
        p.track.railpad_stiffness = 0.0;
        p.track.railpad_damping = 0.0;
        let system = System::new(&p);
        let layout = system.layout();
        let mut y = vec![0.0; layout.len()];
        let mut ws = system.workspace();
        let mut rk4 = Rk4::new(y.len());
        let h = 1e-5;
        let length = p.track.rail_length();
        let passage = length / v;
        let steps = (passage / h).floor() as u64 - 1;
        let mut peak: f64 = 0.0;
        let mut largest_difference: f64 = 0.0;
        let mut samples = 0;
        for step in 1..=steps {
            rk4.step(&system, &mut y, h, &mut ws, |_| {});
            if step % 10 != 0 {
                continue;
            }
            let t = step as f64 * h;
            let x = system.wheel_position(0, y[layout.distance()]);
            assert!((x - v * t).abs() < 1e-9 * length);
            let modal = system.track.displacement_at(&y[..layout.modes], x);
            let exact = fryba_deflection(&p, x, t, 400);
            peak = peak.max(exact.abs());
            largest_difference = largest_difference.max((modal - exact).abs());
            samples += 1;
        }
        // The sleepers stay at rest: nothing couples them to the rail.
        assert!(y[layout.sleeper_start()..layout.vehicle_start()].iter().all(|&z| z == 0.0));
        let relative = largest_difference / peak;
        eprintln!(
            "Fryba: v = {v:.3} m/s: {samples} samples, peak {:.4} mm, max |modal - series| {:.3e} mm = {:.4} % of peak",
            peak * 1e3,
            largest_difference * 1e3,
            100.0 * relative
        );
        // Linear theory: the scale is the static central deflection
        // PL³/(48EI) (0.59 m for 250 kN on the bare 9 m rail), amplified by
        // the speed.
        let static_central = p.vehicle.moving_force * length.powi(3) / (48.0 * p.track.bending_stiffness());
        assert!(peak > 0.9 * static_central && peak < 2.0 * static_central, "peak {peak} m");
        // Measured 2.8e-6 of the peak (0.0003 %) at 8.33 m/s, 1.9e-6 at 60 m/s
        // (the series truncated at 400 terms, the step); bound 1e-5 (issue 34: it was 0.5 %).
        assert!(relative < 1e-5, "v = {v} m/s: {:.5} % of the peak", 100.0 * relative);
    }
}

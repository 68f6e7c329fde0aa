//! Issue 31, item 2: the track's receptance (`wheeltrack receptance`,
//! `wheeltrack::receptance`) is the same model's response:
//!
//! - against the time domain: the rail's response to a unit force switched
//!   on at t = 0 at a sleeper, integrated from rest by a plain RK4 of the
//!   model's own right-hand side, Fourier transformed
//!   (`H(ω) = z_s + iω ∫ (z − z_s) e^{−iωt} dt`), agrees with the
//!   frequency-domain solve within 1 % of the peak magnitude below 3 kHz;
//! - the pinned–pinned resonance it finds is the free pinned–pinned span's
//!   closed form `(π/l)²·sqrt(EI/ρA)/2π` (1435.4 Hz with the defaults): the
//!   pads and sleepers sit at the mode's nodes;
//! - the static end: the receptance at 10 Hz is the static compliance of the
//!   track under the force to a few per cent (the supports' dynamics).
//!
//! Figures print under `--nocapture`.

use wheeltrack::params::{Params, RailBeam, Speed, VehicleModel};
use wheeltrack::receptance::{pinned_pinned_euler_bernoulli, receptance, ReceptanceSpec};
use wheeltrack::simulation::Simulation;
use wheeltrack::solver::OdeSystem;
use wheeltrack::system::System;
use wheeltrack::Driver;

/// The default track with a little rail damping (ζ_r = 0.01), so that the
/// pinned–pinned mode, undamped by pads at its nodes, decays within the
/// time-domain run; a shorter track than the command's default keeps the
/// run cheap.
fn damped_track(beam: RailBeam) -> Params {
    let mut p = Params::default();
    p.track.rail_damping_ratio = 0.01;
    p.track.rail_beam = beam;
    p
}

const SLEEPERS: usize = 39;

#[test]
fn the_receptance_is_the_fourier_transform_of_the_time_domain_response() {
    let worst = fourier_check(RailBeam::EulerBernoulli, 3.05e-4);
    // Measured 3.05e-4 of the peak (at 43 Hz).
    assert!(worst < 1e-3, "{worst:e}");
}

/// The same for the Timoshenko rail (model.md §2.3): its two branches per
/// wavenumber in the time and the frequency domain alike.
#[test]
fn the_timoshenko_receptance_is_the_fourier_transform_of_the_time_domain_response() {
    let worst = fourier_check(RailBeam::Timoshenko, 3.06e-4);
    // Measured 3.06e-4 of the peak (at 43 Hz).
    assert!(worst < 1e-3, "{worst:e}");
}

/// The receptance above a sleeper against the Fourier transform of the
/// response to a unit force switched on there, over 10 Hz–3 kHz: within 1 %
/// of the peak |H|; `measured` is what this machine gave when the bound was
/// set. Returns the largest difference, relative to the peak.
fn fourier_check(beam: RailBeam, measured: f64) -> f64 {
    let params = damped_track(beam);
    let spacing = params.track.sleeper_spacing;
    let frequencies = ReceptanceSpec::log_grid(10.0, 3000.0, 60);
    let spec = ReceptanceSpec { sleepers: SLEEPERS, distance: 3.0 * spacing, frequencies: frequencies.clone() };
    let r = receptance(&params, &spec).expect("the receptance");
    let x = r.positions[0];

    // The same track under a unit force at x, from rest (no static equilibrium).
    let mut p = params.clone();
    p.track.sleepers = SLEEPERS;
    p.track.modes = Some(wheeltrack::receptance::RECEPTANCE_MODES_PER_SPAN * (SLEEPERS + 1)); // the receptance's rail
    p.vehicle.model = VehicleModel::MovingForce;
    p.vehicle.moving_force = 1.0;
    p.vehicle.initial_position = Some(x);
    p.speed = Speed(0.0);
    p.validate().unwrap();
    let static_deflection = Simulation::new(p.clone()).unwrap().outputs().wheels[0].rail_displacement;
    let system = System::new(&p);
    let lay = system.layout();
    let mut ws = system.workspace();
    let mut y = vec![0.0; lay.len()];
    let n = y.len();
    let (dt, steps) = (1e-5, 40_000);
    let rail = |y: &[f64]| system.track.displacement_at(&y[..lay.modes], x);
    let mut z = Vec::with_capacity(steps + 1);
    z.push(rail(&y));
    let (mut k1, mut k2, mut k3, mut k4, mut t) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for _ in 0..steps {
        system.rhs(&y, &mut k1, &mut ws);
        (0..n).for_each(|i| t[i] = y[i] + 0.5 * dt * k1[i]);
        system.rhs(&t, &mut k2, &mut ws);
        (0..n).for_each(|i| t[i] = y[i] + 0.5 * dt * k2[i]);
        system.rhs(&t, &mut k3, &mut ws);
        (0..n).for_each(|i| t[i] = y[i] + dt * k3[i]);
        system.rhs(&t, &mut k4, &mut ws);
        (0..n).for_each(|i| y[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
        z.push(rail(&y));
    }
    let settled = (z[steps] - static_deflection).abs() / static_deflection;
    // Measured 1.4e-4 after 0.4 s.
    assert!(settled < 1e-3, "the response has settled by the end: {settled:.2e} of the static deflection off");

    let peak = r.sleeper.iter().map(|h| h.norm()).fold(0.0, f64::max);
    let mut worst: (f64, f64) = (0.0, 0.0);
    for (i, &f) in frequencies.iter().enumerate() {
        let w = 2.0 * std::f64::consts::PI * f;
        // Simpson's rule over the samples (steps even).
        let sample = |k: usize| {
            let weight = if k == 0 || k == steps { 1.0 } else if k % 2 == 1 { 4.0 } else { 2.0 };
            let phase = -w * k as f64 * dt;
            nalgebra::Complex::new(phase.cos(), phase.sin()) * (weight * (z[k] - static_deflection))
        };
        let integral: nalgebra::Complex<f64> = (0..=steps).map(sample).sum::<nalgebra::Complex<f64>>() * (dt / 3.0);
        let h = nalgebra::Complex::new(static_deflection, 0.0) + nalgebra::Complex::new(0.0, w) * integral;
        let error = (h - r.sleeper[i]).norm() / peak;
        if error > worst.1 {
            worst = (f, error);
        }
    }
    println!("{beam:?}: largest difference {:.3e} of the peak |H| = {peak:.3e} m/N, at {:.0} Hz (measured {measured:e})", worst.1, worst.0);
    assert!(worst.1 < 0.01, "time and frequency domain differ by {:.3} % of the peak at {:.0} Hz", 100.0 * worst.1, worst.0);
    // docs/validation.md §8.2 states 3.1e-4 (measured 3.052e-4); bound 1e-3 (issue 34).
    assert!(worst.1 < 1e-3, "time and frequency domain differ by {:.2e} of the peak at {:.0} Hz", worst.1, worst.0);
    // The static end: the compliance at 10 Hz near the static one.
    let low = r.sleeper[0].norm();
    println!("|H(10 Hz)| = {low:.4e} m/N, static compliance {static_deflection:.4e} m/N");
    assert!((low - static_deflection).abs() < 0.05 * static_deflection);
    worst.1
}

#[test]
fn the_pinned_pinned_resonance_is_the_free_spans() {
    let params = Params::default();
    let spec = ReceptanceSpec { sleepers: SLEEPERS, distance: 1.8, frequencies: ReceptanceSpec::log_grid(300.0, 3000.0, 80) };
    let r = receptance(&params, &spec).unwrap();
    let pinned = r.resonances.iter().find(|x| x.kind == "pinned-pinned").expect("a pinned-pinned resonance");
    let closed = pinned_pinned_euler_bernoulli(&params);
    println!("pinned-pinned: receptance {:.2} Hz, closed form {closed:.2} Hz; energy in the rail {:.4}", pinned.frequency, pinned.energy[0]);
    // Measured 0.002 %: the supports sit at the nodes of the mode.
    assert!((pinned.frequency - closed).abs() < 1e-3 * closed);
    assert!(pinned.energy[0] > 0.99, "the rail alone moves: {:?}", pinned.energy);
    // Between the sleepers the rail is free: the mid-span receptance there
    // far above the one over a sleeper.
    let i = r.frequencies.iter().position(|&f| f > pinned.frequency).unwrap();
    assert!(r.midspan[i].norm() > 3.0 * r.sleeper[i].norm());
}

/// The Timoshenko rail's pinned–pinned resonance (issue 31): in the 0.9–1.2
/// kHz that measured receptances of concrete-sleeper track with 0.6 m
/// spacing show (Knothe & Grassie 1993, Thompson 2009), at the free span's
/// closed form (its bending branch at k = π/l), where the Euler–Bernoulli
/// rail's lies near 1.44 kHz.
#[test]
fn the_timoshenko_pinned_pinned_resonance_is_in_the_measured_range() {
    let mut params = Params::default();
    params.track.rail_beam = RailBeam::Timoshenko;
    let spec = ReceptanceSpec { sleepers: SLEEPERS, distance: 1.8, frequencies: ReceptanceSpec::log_grid(300.0, 3000.0, 80) };
    let r = receptance(&params, &spec).unwrap();
    let pinned = r.resonances.iter().find(|x| x.kind == "pinned-pinned").expect("a pinned-pinned resonance");
    let closed = wheeltrack::track::timoshenko::span_pinned_pinned_frequency(&params.track);
    let euler_bernoulli = pinned_pinned_euler_bernoulli(&params);
    println!(
        "Timoshenko pinned-pinned: receptance {:.2} Hz, free span closed form {closed:.2} Hz; Euler-Bernoulli closed form {euler_bernoulli:.2} Hz",
        pinned.frequency
    );
    assert!((900.0..=1200.0).contains(&pinned.frequency), "{} Hz", pinned.frequency);
    // Measured 0.003 %: the supports sit at the nodes of the mode.
    assert!((pinned.frequency - closed).abs() < 1e-3 * closed, "{} Hz against {closed} Hz", pinned.frequency);
    assert!(euler_bernoulli > 1.3 * pinned.frequency);
    assert!(pinned.energy[0] > 0.99, "the rail alone moves: {:?}", pinned.energy);
}

#[test]
fn bad_receptance_requests_are_refused_naming_the_option() {
    let params = Params::default();
    let grid = ReceptanceSpec::log_grid(10.0, 100.0, 5);
    for (spec, name) in [
        (ReceptanceSpec { sleepers: 5, distance: 1.8, frequencies: grid.clone() }, "receptance.sleepers"),
        (ReceptanceSpec { sleepers: 59, distance: 40.0, frequencies: grid.clone() }, "receptance.distance"),
        (ReceptanceSpec { sleepers: 59, distance: 1.8, frequencies: vec![100.0, 10.0] }, "receptance.frequencies"),
        (ReceptanceSpec { sleepers: 59, distance: f64::NAN, frequencies: grid.clone() }, "receptance.distance"),
    ] {
        let message = receptance(&params, &spec).map(|_| ()).unwrap_err().to_string();
        assert!(message.contains(name), "{name}: {message}");
    }
}

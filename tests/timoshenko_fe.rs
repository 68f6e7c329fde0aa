//! The Timoshenko FE reference rail and the wheel on the FE rail (model.md
//! §9; issue 31):
//!
//! - the closed forms of the pinned–pinned Timoshenko beam
//!   (`track::timoshenko`): one span's free frequency with the defaults;
//! - the bare Timoshenko FE rail's free frequencies converge to the closed
//!   form on both branches;
//! - its static central deflection is `PL³/(48EI) + PL/(4κGA)` to rounding;
//! - with a very stiff shear (`G` = 1e13) it approaches the Euler–Bernoulli
//!   FE rail under the moving force;
//! - one wheel on the FE rail: at rest it stays at rest under `P_w`; on a
//!   1 mm CRF at 120 km/h the Euler–Bernoulli FE rail with the wheel agrees
//!   with the modal `Simulation` (`vehicle.model = wheelsets`, one wheelset)
//!   on the peak contact force, and its peak converges in the step.
//!
//! `cargo test --release --test timoshenko_fe -- --nocapture` prints the figures.

use nalgebra::{DMatrix, SymmetricEigen};
use std::f64::consts::PI;
use wheeltrack::params::{ContactModel, Params, RailBeam, Speed, TrackParams, VehicleModel};
use wheeltrack::track::timoshenko::{
    central_static_deflection, pinned_pinned_frequencies, shear_cutoff_frequency, span_euler_bernoulli_frequency, span_pinned_pinned_frequency,
};
use wheeltrack::track::{FeSimulation, FeTrack};
use wheeltrack::{Driver, Error, Simulation};

mod common;

/// The rail alone: pads off (`k_t = c_t = 0`) leave the rail's DOFs uncoupled
/// from the sleepers (built directly: the ranges do not allow pads off).
fn bare_rail(beam: RailBeam) -> TrackParams {
    TrackParams { rail_beam: beam, railpad_stiffness: 0.0, railpad_damping: 0.0, ..TrackParams::default() }
}

/// The closed form with the defaults: one span pinned–pinned at about
/// 1.08 kHz for Timoshenko (κ = 0.4) against 1435.4 Hz for Euler–Bernoulli.
#[test]
fn span_pinned_pinned_frequency_of_the_defaults() {
    let track = TrackParams::default();
    let (t, e) = (span_pinned_pinned_frequency(&track), span_euler_bernoulli_frequency(&track));
    let (_, shear) = pinned_pinned_frequencies(&track, PI / track.sleeper_spacing);
    eprintln!(
        "closed form, one span l = {} m: Timoshenko {t:.1} Hz (shear branch {:.1} Hz, cut-off {:.1} Hz), Euler–Bernoulli {e:.1} Hz",
        track.sleeper_spacing,
        shear / (2.0 * PI),
        shear_cutoff_frequency(&track) / (2.0 * PI)
    );
    assert!((1070.0..1090.0).contains(&t), "Timoshenko span: {t} Hz");
    assert!((e - 1435.4).abs() < 0.05, "Euler–Bernoulli span: {e} Hz");
}

/// Free modes of the bare FE rail: `(ω, j, shear branch?)` for each
/// generalized eigenpair of its rail block up to `highest_frequency`
/// (rad/s), the wavenumber `jπ/L` and the
/// branch read from the mode shape (`w ≈ q sin kx`, `ψ ≈ r cos kx`, the
/// bending branch with `r/q > 0`, the shear branch with `r/q < 0`).
fn fe_free_modes(track: &TrackParams, elements_per_span: usize, highest_frequency: f64) -> Vec<(f64, usize, bool)> {
    let fe = FeTrack::new(track, elements_per_span).unwrap();
    // The rail's DOFs, and where each sits: (dof, node, is deflection).
    let mut rail = Vec::new();
    for node in 0..fe.nodes() {
        let (w, psi) = fe.node_dofs(node);
        if let Some(w) = w {
            rail.push((w, node, true));
        }
        rail.push((psi, node, false));
    }
    let n = rail.len();
    let m = DMatrix::from_fn(n, n, |a, b| fe.mass().get(rail[a].0, rail[b].0));
    let k = DMatrix::from_fn(n, n, |a, b| fe.stiffness().get(rail[a].0, rail[b].0));
    let l = m.cholesky().expect("M is positive definite").l();
    let l_inv = l.clone().try_inverse().unwrap();
    let a = &l_inv * k * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eigen = SymmetricEigen::new(a);
    let (length, le) = (fe.length(), fe.element_length());
    let (elements, last) = (fe.elements(), fe.nodes() - 1);
    // Discrete sine and cosine transforms of the nodal deflections and
    // rotations (the cosine's end nodes at half weight): orthogonal over
    // the uniform nodes, so one wavenumber stands out for each mode.
    (0..n)
        .filter(|&i| eigen.eigenvalues[i].max(0.0).sqrt() <= highest_frequency)
        .map(|i| {
            let phi = l_inv.transpose() * eigen.eigenvectors.column(i);
            let projection = |j: usize| {
                let kj = j as f64 * PI / length;
                let (mut q, mut r) = (0.0, 0.0);
                for (c, &(_, node, deflection)) in rail.iter().enumerate() {
                    let x = node as f64 * le;
                    if deflection {
                        q += phi[c] * (kj * x).sin();
                    } else {
                        let weight = if node == 0 || node == last { 0.5 } else { 1.0 };
                        r += weight * phi[c] * (kj * x).cos();
                    }
                }
                (q, r)
            };
            let (spectra, norms) = (0..elements).map(projection).fold((Vec::new(), (0.0, 0.0)), |(mut v, (a, b)), (q, r)| {
                v.push((q, r));
                (v, (a + q * q, b + r * r))
            });
            let score = |&(q, r): &(f64, f64)| q.abs() / norms.0.sqrt() + r.abs() / norms.1.sqrt();
            let best = (0..spectra.len()).max_by(|&a, &b| score(&spectra[a]).total_cmp(&score(&spectra[b]))).unwrap();
            let (q, r) = spectra[best];
            (eigen.eigenvalues[i].max(0.0).sqrt(), best, best == 0 || q * r < 0.0)
        })
        .collect()
}

/// The largest relative error of the FE rail's modes `j = 1..=highest` on
/// each branch against the closed form: `(bending, shear)`.
fn frequency_errors(track: &TrackParams, elements_per_span: usize, highest: usize) -> (f64, f64) {
    let length = track.rail_length();
    let top = pinned_pinned_frequencies(track, highest as f64 * PI / length).1;
    let modes = fe_free_modes(track, elements_per_span, 1.2 * top);
    // The pinned–pinned Timoshenko beam has a shear mode at j = 0 too: w = 0,
    // a uniform rotation, at the cut-off √(κGA/ρI).
    let uniform: Vec<f64> = modes.iter().filter(|m| m.1 == 0).map(|m| m.0).collect();
    assert_eq!(uniform.len(), 1, "the uniform rotation found {} times", uniform.len());
    let mut worst = (0.0f64, (uniform[0] / shear_cutoff_frequency(track) - 1.0).abs());
    for j in 1..=highest {
        let (bending, shear) = pinned_pinned_frequencies(track, j as f64 * PI / length);
        for (branch, exact) in [(false, bending), (true, shear)] {
            let found: Vec<f64> = modes.iter().filter(|m| m.1 == j && m.2 == branch).map(|m| m.0).collect();
            assert_eq!(found.len(), 1, "mode j = {j} of the {} branch found {} times", if branch { "shear" } else { "bending" }, found.len());
            let error = (found[0] / exact - 1.0).abs();
            if branch {
                worst.1 = worst.1.max(error);
            } else {
                worst.0 = worst.0.max(error);
            }
        }
    }
    worst
}

/// The bare Timoshenko FE rail's free frequencies on both branches, `j` = 1
/// to 15 (and the shear branch's `j = 0`, the cut-off) (up to one span's pinned–pinned wavenumber `π/l`), against the
/// closed form: each mode found once with its branch; the error shrinks
/// with the mesh as `l_e²`.
#[test]
fn free_frequencies_converge_to_the_closed_form() {
    let track = bare_rail(RailBeam::Timoshenko);
    let highest = track.sleepers + 1;
    let coarse = frequency_errors(&track, 8, highest);
    let fine = frequency_errors(&track, 16, highest);
    eprintln!(
        "Timoshenko FE free frequencies, j = 1..={highest}: largest error bending {:.3e} (8/span), {:.3e} (16/span); shear {:.3e} (8/span), {:.3e} (16/span)",
        coarse.0, fine.0, coarse.1, fine.1
    );
    // Measured: bending 2.48e-3 and 6.2e-4 (at j = 15, 1.08 kHz), shear
    // 1.93e-2 and 4.9e-3: order l_e², as the element's shear strain
    // `w' − ψ` is constant along it (the error grows with the mode's share
    // of shear energy: 9e-8 at j = 1).
    assert!(coarse.0 < 5e-3 && coarse.1 < 4e-2, "8 elements per span: {coarse:?}");
    assert!(fine.0 < coarse.0 / 3.5 && fine.1 < coarse.1 / 3.5, "no convergence: {coarse:?} then {fine:?}");
}

/// A simply supported Timoshenko rail (no pads) under a central load
/// deflects `PL³/(48EI) + PL/(4κGA)`: the interdependent interpolation
/// element is exact at the nodes for a static beam.
#[test]
fn static_central_deflection_is_exact() {
    let track = bare_rail(RailBeam::Timoshenko);
    let length = track.rail_length();
    let load = 1e4;
    let exact = central_static_deflection(&track, length, load);
    for elements_per_span in [2, 4, 8] {
        let fe = FeTrack::new(&track, elements_per_span).unwrap();
        let u = fe.static_solution(length / 2.0, load).unwrap();
        let w = fe.rail_displacement(&u, length / 2.0);
        eprintln!("Timoshenko FE static: {elements_per_span}/span: {w:.9e} m, closed form {exact:.9e} m ({:+.2e})", w / exact - 1.0);
        assert!((w / exact - 1.0).abs() < 1e-10, "{w} vs {exact}");
    }
    // The shear term is there: the Euler–Bernoulli rail deflects less.
    let eb = FeTrack::new(&bare_rail(RailBeam::EulerBernoulli), 4).unwrap();
    let w_eb = eb.rail_displacement(&eb.static_solution(length / 2.0, load).unwrap(), length / 2.0);
    assert!((w_eb / (load * length.powi(3) / (48.0 * track.bending_stiffness())) - 1.0).abs() < 1e-10);
}

/// Rail displacement under the moving force at every step.
fn moving_force_history(p: &Params, duration: f64) -> Vec<f64> {
    let h = 1e-5;
    let mut sim = FeSimulation::new(p, 8, h).unwrap();
    let n = (duration / h).round() as u64;
    (1..=n)
        .map(|k| {
            sim.step_to(k as f64 * h).unwrap();
            sim.outputs().wheels[0].rail_displacement
        })
        .collect()
}

/// With `G` = 1e13 (the range's top; `κGA` 123 times the default) the
/// Timoshenko FE rail under 250 kN at 30 km/h is the Euler–Bernoulli FE
/// rail's within a bound measured here; with the default `G` it deflects
/// more (shear).
#[test]
fn stiff_shear_approaches_euler_bernoulli() {
    let mut p = Params::moving_force();
    p.speed = Speed(30.0 / 3.6);
    let duration = 0.5 * p.track.rail_length() / p.speed.0;
    let eb = moving_force_history(&p, duration);
    let mut stiff = p.clone();
    stiff.track.rail_beam = RailBeam::Timoshenko;
    stiff.track.shear_modulus = 1e13;
    let t_stiff = moving_force_history(&stiff, duration);
    let mut soft = stiff.clone();
    soft.track.shear_modulus = TrackParams::default().shear_modulus;
    let t_default = moving_force_history(&soft, duration);
    let peak = eb.iter().fold(0.0f64, |m, w| m.max(w.abs()));
    let difference = |t: &[f64]| eb.iter().zip(t).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max) / peak;
    let (d_stiff, d_default) = (difference(&t_stiff), difference(&t_default));
    eprintln!(
        "moving force 30 km/h, rail under the force: peak {:.6} mm (EB); max |Timoshenko − EB| {:.3e} of it with G = 1e13, {:.3e} with G = 81 GPa",
        peak * 1e3,
        d_stiff,
        d_default
    );
    // Measured: 6.5e-4 with G = 1e13, 7.6e-2 with the default: the
    // difference falls as 1/G (the shear deflection), ρI's share is unseen.
    assert!(d_stiff < 1e-3, "G = 1e13: {d_stiff:e}");
    assert!(d_default > 50.0 * d_stiff, "the difference falls with G: {d_default:e} then {d_stiff:e}");
}

/// [`common::wheelset_on_crf`].
fn wheel_on_crf(beam: RailBeam) -> Params {
    common::wheelset_on_crf(beam)
}

/// Run time of [`wheel_on_crf`]: to x = 5 m, past the impact at 4.5 m.
const CRF_RUN: f64 = 0.06;

/// The FE run's largest contact force over its steps, N, and the most
/// Newton iterations a step took.
fn fe_peak(p: &Params, elements_per_span: usize, h: f64) -> (f64, f64, usize) {
    let mut sim = FeSimulation::new(p, elements_per_span, h).unwrap();
    let n = (CRF_RUN / h).round() as u64;
    let mut lowest = f64::INFINITY;
    for k in 1..=n {
        sim.step_to(k as f64 * h).unwrap();
        lowest = lowest.min(sim.contact_force());
    }
    (sim.outputs().wheels[0].peak_contact_force, lowest, sim.most_contact_iterations())
}

/// At speed 0 the wheel on the FE rail stays in its static equilibrium,
/// carrying `P_w = m_w g + F_s` (both beams).
#[test]
fn wheel_at_rest_carries_its_static_load() {
    for beam in [RailBeam::EulerBernoulli, RailBeam::Timoshenko] {
        let mut p = wheel_on_crf(beam);
        p.wheels[0].flats.clear();
        p.speed = Speed(0.0);
        let load = p.vehicle.static_wheel_load(0);
        let mut sim = FeSimulation::new(&p, 8, 1e-5).unwrap();
        let start = sim.outputs().wheels[0];
        sim.step_to(0.01).unwrap();
        let end = sim.outputs().wheels[0];
        assert!((start.contact_force / load - 1.0).abs() < 1e-12);
        assert!((end.contact_force / load - 1.0).abs() < 1e-9, "{beam:?}: {} N of {load} N", end.contact_force);
        assert!((end.displacement - start.displacement).abs() < 1e-9 * start.displacement.abs());
        assert!(end.displacement > end.rail_displacement && end.in_contact);
    }
}

/// The Euler–Bernoulli FE rail with one wheel against the modal
/// `Simulation` with one bare wheelset under the same constant suspension
/// force (45 modes, the default solver), on a 1 mm CRF at 120 km/h: the
/// peak contact force within 2 %; the FE peak converges in the step (the
/// contact force is implicit in the step: Newton to rounding); the wheel
/// leaves the rail (the flat's unloading); the contact force histories
/// agree within 1 % of the peak (measured 0.20 %).
#[test]
fn wheel_on_crf_fe_against_modal() {
    let p = wheel_on_crf(RailBeam::EulerBernoulli);
    let load = p.vehicle.static_wheel_load(0);
    // Both sampled every 1e-4 s: the contact force histories side by side.
    let samples = (CRF_RUN / 1e-4).round() as usize;
    let mut modal = Simulation::new(p.clone()).unwrap();
    let mut fe = FeSimulation::new(&p, 8, 5e-6).unwrap();
    let mut history_difference: f64 = 0.0;
    for k in 1..=samples {
        let t = k as f64 * 1e-4;
        modal.step_to(t).unwrap();
        fe.step_to(t).unwrap();
        history_difference = history_difference.max((modal.outputs().wheels[0].contact_force - fe.contact_force()).abs());
    }
    let modal_peak = modal.outputs().wheels[0].peak_contact_force;
    let history_difference = history_difference / modal_peak;
    let started = std::time::Instant::now();
    let (fe_peak_1e5, lowest, iterations) = fe_peak(&p, 8, 1e-5);
    let fe_wall = started.elapsed();
    let fe_peak_half = fe.outputs().wheels[0].peak_contact_force;
    let (fe_peak_16, _, _) = fe_peak(&p, 16, 5e-6);
    let step_change = (fe_peak_1e5 / fe_peak_half - 1.0).abs();
    let mesh_change = (fe_peak_16 / fe_peak_half - 1.0).abs();
    let against_modal = (fe_peak_half / modal_peak - 1.0).abs();
    eprintln!(
        "1 mm CRF, 120 km/h, one wheel, P_w = {load:.1} N: modal peak {modal_peak:.1} N ({:.4} P_w); FE 8/span h = 1e-5: {fe_peak_1e5:.1} N ({fe_wall:.2?}), \
         h = 5e-6: {fe_peak_half:.1} N, 16/span h = 5e-6: {fe_peak_16:.1} N; step change {:.3} %, mesh change {:.3} %, FE vs modal {:+.3} %; \
         lowest FE force {lowest:.1} N; at most {iterations} Newton iterations a step; largest |modal − FE (5e-6)| of the contact force sampled every 1e-4 s: {:.3} % of the peak",
        modal_peak / load,
        100.0 * step_change,
        100.0 * mesh_change,
        100.0 * (fe_peak_half / modal_peak - 1.0),
        100.0 * history_difference
    );
    assert!(history_difference < 0.01, "histories apart by {:.3} % of the peak", 100.0 * history_difference);
    assert!(modal_peak > 1.5 * load, "an impact: {modal_peak} N");
    assert!(lowest == 0.0, "the wheel leaves the rail on the 1 mm CRF");
    assert!(iterations <= 10, "{iterations} Newton iterations");
    assert!(step_change < 0.005, "halving the FE step changes the peak by {:.3} %", 100.0 * step_change);
    assert!(against_modal < 0.02, "FE vs modal: {:.3} %", 100.0 * against_modal);
}

/// The Timoshenko FE rail with the wheel on the same CRF: what the modal
/// Timoshenko rail is to be checked against (printed), and its peak
/// converges in the step as the Euler–Bernoulli one does.
#[test]
fn wheel_on_crf_timoshenko_fe() {
    let p = wheel_on_crf(RailBeam::Timoshenko);
    let load = p.vehicle.static_wheel_load(0);
    let (peak, _, _) = fe_peak(&p, 8, 5e-6);
    let (peak_half, _, _) = fe_peak(&p, 8, 2.5e-6);
    let (peak_16, _, _) = fe_peak(&p, 16, 5e-6);
    let (eb, _, _) = fe_peak(&wheel_on_crf(RailBeam::EulerBernoulli), 8, 5e-6);
    eprintln!(
        "1 mm CRF, 120 km/h, Timoshenko FE 8/span: peak {peak:.1} N (h = 5e-6), {peak_half:.1} N = {:.4} P_w (h = 2.5e-6; change {:.3} %); \
         16/span h = 5e-6: {peak_16:.1} N (mesh change {:.3} %); Euler–Bernoulli FE {eb:.1} N (h = 5e-6; Timoshenko {:+.2} %)",
        peak_half / load,
        100.0 * (peak / peak_half - 1.0).abs(),
        100.0 * (peak_16 / peak - 1.0).abs(),
        100.0 * (peak_half / eb - 1.0)
    );
    assert!((peak / peak_half - 1.0).abs() < 0.005, "step");
    assert!((peak_16 / peak - 1.0).abs() < 0.005, "mesh");
    assert!(peak_half > 1.5 * load);
}

/// What the FE rail does not carry is refused, naming the parameter.
#[test]
fn unsupported_wheels_are_refused() {
    let named = |e: Error| match e {
        Error::InvalidParameter { name, .. } => name,
        other => panic!("unexpected {other:?}"),
    };
    let base = wheel_on_crf(RailBeam::EulerBernoulli);
    let mut winkler = base.clone();
    winkler.contact.model = ContactModel::Winkler;
    assert_eq!(named(FeSimulation::new(&winkler, 8, 1e-5).unwrap_err()), "contact.model");
    let mut two = base.clone();
    two.vehicle.wheelsets = 2;
    assert_eq!(named(FeSimulation::new(&two, 8, 1e-5).unwrap_err()), "vehicle.wheelsets");
    let mut car = base;
    car.vehicle.model = VehicleModel::HalfCar;
    car.vehicle.suspension_force[0] = 0.0;
    assert_eq!(named(FeSimulation::new(&car, 8, 1e-5).unwrap_err()), "vehicle.model");
}

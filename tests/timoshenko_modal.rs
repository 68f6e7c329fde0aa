//! The Timoshenko modal rail (`track.rail_beam = "timoshenko"`, model.md
//! §2.3, issue 31) against what it must agree with: the closed-form
//! pinned–pinned Timoshenko beam, the Timoshenko FE rail (model.md §9) on
//! the moving force and on a 1 mm CRF, its own straightforward evaluations
//! (dense pad coupling, direct patch, classical RK4) and, on the moving
//! track, a long finite track.

use wheeltrack::params::{Flat, FlatShape, FlatType, Params, RailBeam, Speed, TrackKind, TrackParams};
use wheeltrack::system::PatchEvaluation;
use wheeltrack::track::modal::{ModalTrack, PadCoupling};
use wheeltrack::track::timoshenko::pinned_pinned_frequencies;
use wheeltrack::track::FeSimulation;
use wheeltrack::{Driver, Simulation};

mod common;

fn timoshenko(mut p: Params) -> Params {
    p.track.rail_beam = RailBeam::Timoshenko;
    p
}

/// The unsupported modal rail's free frequencies are the closed-form
/// pinned–pinned Timoshenko beam's (the textbook frequency equation,
/// `track::timoshenko`, written apart from the modal rail's 2×2 blocks),
/// both branches, every wavenumber.
#[test]
fn the_free_frequencies_are_the_closed_form_beams_both_branches() {
    for (sleepers, shear_modulus) in [(14, 81e9), (59, 81e9), (14, 20e9)] {
        let p = TrackParams { sleepers, shear_modulus, rail_beam: RailBeam::Timoshenko, ..Default::default() };
        let track = ModalTrack::new(&p);
        let n = track.wavenumbers;
        assert_eq!(track.modes, 2 * n);
        let omega = track.unsupported_frequencies();
        let mut worst: f64 = 0.0;
        for k in 0..n {
            let beta = (k + 1) as f64 * std::f64::consts::PI / track.length;
            let (bending, shear) = pinned_pinned_frequencies(&p, beta);
            worst = worst.max((omega[k] / bending - 1.0).abs()).max((omega[n + k] / shear - 1.0).abs());
        }
        println!("m = {sleepers}, G = {shear_modulus:e}: largest relative difference {worst:.2e} over {n} wavenumbers, both branches");
        // Measured below 1e-14: two ways of solving the same quadratic.
        assert!(worst < 1e-3, "m = {sleepers}: {worst:e}");
        assert!(worst < 1e-12, "m = {sleepers}: {worst:e} (rounding only)");
    }
}

/// The largest |a − b| over two histories, relative to the largest |b|.
fn history_difference(a: &[f64], b: &[f64]) -> f64 {
    let peak = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max) / peak
}

/// Under a moving 250 kN force at 120 km/h the modal Timoshenko rail's
/// deflection under the force is the Timoshenko FE rail's (32 elements per
/// span, Newmark at 1e-5 s): peak within 2 %, the history within 2 % of it.
#[test]
fn the_moving_force_deflection_is_the_fe_rails() {
    let mut p = timoshenko(Params::moving_force());
    p.speed = Speed(120.0 / 3.6);
    let (h, duration): (f64, f64) = (1e-5, 0.1);
    let steps = (duration / h).round() as u64;
    let mut modal = Simulation::new(p.clone()).unwrap();
    let mut fe = FeSimulation::new(&p, 32, h).unwrap();
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for k in (10..=steps).step_by(10) {
        let t = k as f64 * h;
        modal.step_to(t).unwrap();
        fe.step_to(t).unwrap();
        a.push(modal.outputs().wheels[0].rail_displacement);
        b.push(fe.outputs().wheels[0].rail_displacement);
    }
    let peak = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (pa, pb) = (peak(&a), peak(&b));
    let history = history_difference(&a, &b);
    println!("moving force 120 km/h: peak rail deflection modal {:.6} mm, FE {:.6} mm ({:+.3} %); histories within {:.3} % of the peak", pa * 1e3, pb * 1e3, 100.0 * (pa / pb - 1.0), 100.0 * history);
    // Measured: peaks 0.15 % apart, histories 0.52 % (FE 32 elements per span).
    assert!((pa / pb - 1.0).abs() < 0.02, "peaks {pa} and {pb}");
    assert!(history < 0.02, "histories {history}");
}

/// One wheelset under half the paper's car on a 1 mm CRF at 120 km/h, Hertz
/// contact (the FE rail's wheel, model.md §9): the modal Timoshenko rail at
/// its defaults (12 wavenumbers per span, exponential RK4 at 1e-4 s) within
/// 2 % of the Timoshenko FE rail's peak contact force. The FE rail needs 32
/// elements per span here (8: +1.3 %, 16: +1.1 % against 32; its shear strain
/// is constant per element), at 5e-6 s.
#[test]
fn the_crf_impact_is_the_fe_rails() {
    let (modal_peak, fe_peak, load) = crf_peaks(None, 1e-4, 32);
    println!("1 mm CRF, 120 km/h, Timoshenko: modal peak {:.1} N ({:.4} P_w), FE (32/span) {:.1} N ({:+.3} %)", modal_peak, modal_peak / load, fe_peak, 100.0 * (modal_peak / fe_peak - 1.0));
    assert!(modal_peak > 3.0 * load, "an impact: {modal_peak} N");
    // Measured +0.23 %.
    assert!((modal_peak / fe_peak - 1.0).abs() < 0.02, "modal {modal_peak} N, FE {fe_peak} N");
}

/// Study (ignored; `cargo test --release --test timoshenko_modal -- --ignored --nocapture`):
/// the CRF peak's convergence in the modes per span and the step, beside
/// the FE rail's in its elements per span (docs/validation.md §2.3).
#[test]
#[ignore]
fn study_crf_modes_per_span() {
    for (per_span, step) in [(3usize, 1e-4), (6, 1e-4), (12, 1e-4), (12, 1e-5), (24, 1e-5)] {
        let (modal_peak, _, load) = crf_peaks(Some(per_span * 15), step, 0);
        println!("modal {per_span}/span, step {step:e}: peak {modal_peak:.1} N ({:.4} P_w)", modal_peak / load);
    }
    for elements in [8, 16, 32] {
        let (_, fe_peak, _) = crf_peaks(None, 1e-4, elements);
        println!("FE {elements}/span, step 5e-6: peak {fe_peak:.1} N");
    }
}

/// The peak contact force of the modal Timoshenko rail (`modes`, `step`)
/// and of the FE one (`elements` per span, 5e-6 s; 0: not run) on the 1 mm
/// CRF, and the static wheel load, N.
fn crf_peaks(modes: Option<usize>, step: f64, elements: usize) -> (f64, f64, f64) {
    let mut p = common::wheelset_on_crf(RailBeam::Timoshenko);
    p.track.modes = modes;
    p.solver.step = step;
    let duration = 0.06;
    let mut modal = Simulation::new(p.clone()).unwrap();
    modal.step_to(duration).unwrap();
    let modal_peak = modal.outputs().wheels[0].peak_contact_force;
    let fe_peak = if elements == 0 {
        f64::NAN
    } else {
        let h = 5e-6;
        let mut fe = FeSimulation::new(&p, elements, h).unwrap();
        fe.step_to((duration / h).round() * h).unwrap();
        fe.outputs().wheels[0].peak_contact_force
    };
    (modal_peak, fe_peak, p.vehicle.static_wheel_load(0))
}

/// The fast paths of the Timoshenko rail against the straightforward ones,
/// on the default scenario (the half car on three 3 mm flats): the pads
/// folded onto the sleeper harmonics against the dense `Δ`, the patch
/// expansion against mode shapes at every spring (both to rounding), and
/// the exponential RK4 against classical RK4 at a tenth of the step
/// (the integrators' own error).
#[test]
fn the_fast_paths_are_the_straightforward_ones() {
    let sc = wheeltrack::scenario::Scenario::default_scenario();
    let p = timoshenko(sc.params.clone());
    let run = |p: Params, coupling: PadCoupling, evaluation: PatchEvaluation| {
        let mut sim = Simulation::new(p).unwrap();
        sim.set_pad_coupling(coupling);
        sim.set_patch_evaluation(evaluation);
        common::history(sim, sc.duration, 1e-3)
    };
    let contact = |rows: &[Vec<f64>]| -> Vec<f64> {
        let column = wheeltrack::output_variables().position(|v| v.name == "wheel[1].contact_force").unwrap();
        rows.iter().map(|r| r[column]).collect()
    };
    let fast = contact(&run(p.clone(), PadCoupling::Folded, PatchEvaluation::Expanded));
    let dense = contact(&run(p.clone(), PadCoupling::Dense, PatchEvaluation::Expanded));
    let direct = contact(&run(p.clone(), PadCoupling::Folded, PatchEvaluation::Direct));
    let mut rk4 = p.clone();
    rk4.solver.method = wheeltrack::params::IntegrationMethod::Rk4;
    rk4.solver.step = 5e-6; // RK4's bound with 12 wavenumbers per span: 7.1e-6 s
    let classical = contact(&run(rk4, PadCoupling::Folded, PatchEvaluation::Expanded));
    let (d_dense, d_direct, d_rk4) = (history_difference(&fast, &dense), history_difference(&fast, &direct), history_difference(&fast, &classical));
    println!("Timoshenko, default scenario, wheel 1's contact force: folded vs dense {d_dense:.2e}, expanded vs direct {d_direct:.2e}, exponential RK4 (1e-4 s) vs RK4 (5e-6 s) {d_rk4:.2e} of the peak");
    // Measured 1.2e-15, 9.7e-15 and 1.7e-3.
    assert!(d_dense < 1e-13 && d_direct < 1e-13, "dense {d_dense:e}, direct {d_direct:e}");
    assert!(d_rk4 < 5e-3, "integrators {d_rk4:e}");
    assert!(fast.iter().cloned().fold(0.0, f64::max) > 3.0 * sc.params.vehicle.static_wheel_load(0), "the flats hit");
}

/// On the moving track (model.md §2.1, the default 8 m margin) the
/// Timoshenko rail's contact force follows a long finite track's within the
/// moving track's own bounds, through several window moves: the rotation is
/// moved (cosine projection) and absorbed with the deflection.
#[test]
fn the_moving_track_is_the_long_finite_tracks() {
    let mut p = timoshenko(Params::default());
    p.wheels[0].flats = vec![Flat { kind: FlatType::CompletelyRounded, depth: 1e-3, length: Some(0.095), position: 1.0, shape: FlatShape::Paper }];
    p.wheels[1].flats = Vec::new();
    let duration = 0.3; // 10 m at 120 km/h: 16 window moves
    let mut finite = p.clone();
    finite.track.sleepers = 79;
    finite.vehicle.initial_position = Some(20.0);
    let mut moving = finite.clone();
    moving.track.kind = TrackKind::Moving;
    let contact = |p: Params| -> Vec<f64> {
        let sim = Simulation::new(p).unwrap();
        let column = wheeltrack::output_variables().position(|v| v.name == "wheel[1].contact_force").unwrap();
        common::history(sim, duration, 5e-4).iter().map(|r| r[column]).collect()
    };
    let (on_finite, on_moving) = (contact(finite), contact(moving));
    let d = history_difference(&on_moving, &on_finite);
    println!("Timoshenko, half car with a 1 mm CRF, 0.3 s: moving track (8 m margin) vs 79 sleepers finite, contact force within {:.3} % of the peak", 100.0 * d);
    // Euler–Bernoulli: 0.29 % at this margin (model.md §2.1). Measured 0.13 %.
    assert!(d < 0.01, "{:.3} %", 100.0 * d);
}

/// Study (ignored; `cargo test --release --test timoshenko_modal -- --ignored --nocapture study_modes_per_span`):
/// the static deflection under 250 kN at mid-span and over a sleeper, modal
/// against FE (32 elements per span), for both beams and 3–48 wavenumbers
/// per span: Euler–Bernoulli converges as `1/n³`, Timoshenko as `1/n`
/// (`DEFAULT_TIMOSHENKO_MODES_PER_SPAN`).
#[test]
#[ignore]
fn study_modes_per_span() {
    for beam in [RailBeam::EulerBernoulli, RailBeam::Timoshenko] {
        for per_span in [3usize, 6, 12, 24, 48] {
            let mut p = Params::moving_force();
            p.track.rail_beam = beam;
            p.track.modes = Some(per_span * (p.track.sleepers + 1));
            p.speed = Speed(0.0);
            for x in [p.track.rail_length() / 2.0, 4.8] {
                p.vehicle.initial_position = Some(x);
                let a = Simulation::new(p.clone()).unwrap().outputs().wheels[0].rail_displacement;
                let b = wheeltrack::track::static_deflection_under_load(&p, x, p.vehicle.moving_force, 32).unwrap();
                println!("{beam:?} {per_span}/span x = {x}: static under the force modal {:.6} mm FE {:.6} mm ({:+.3} %)", a * 1e3, b * 1e3, 100.0 * (a / b - 1.0));
            }
        }
    }
}

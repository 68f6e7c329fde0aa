//! The exponential RK4 (ETDRK4 on the rail modes, `solver.method =
//! "exponential_rk4"`, the default) against classical RK4 (the reference of
//! model.md §7), against closed forms, and its stability bound.
//! Run in release mode: `cargo test --release --test integrator_exponential`.

use wheeltrack::params::{IntegrationMethod, Params, SolverParams};
use wheeltrack::scenario::Scenario;
use wheeltrack::solver::{ExponentialRk4, OdeSystem, OscillatorFunctions, Oscillators, SplitOdeSystem};
use wheeltrack::system::System;
use wheeltrack::{Driver, Simulation};

mod common;
use common::{column, worst_difference};

/// Every output column at every `sample` seconds.
fn history(params: Params, duration: f64, sample: f64) -> Vec<Vec<f64>> {
    common::history(Simulation::new(params).unwrap(), duration, sample)
}

fn with_method(mut p: Params, method: IntegrationMethod, step: f64) -> Params {
    p.solver = SolverParams { step, method, ..SolverParams::default() };
    p
}

/// The default scenario (three 3 mm flats, 120 km/h, 0.15 s with seven
/// losses of contact) at h = 1e-5 s with both methods: every output within
/// 1e-3 of its peak, and the peak force ratio within 1e-3 relative.
#[test]
fn exponential_rk4_agrees_with_rk4_at_small_step_on_the_default_scenario() {
    let sc = Scenario::default_scenario();
    let rk4 = history(with_method(sc.params.clone(), IntegrationMethod::Rk4, 1e-5), sc.duration, 1e-4);
    let etd = history(with_method(sc.params.clone(), IntegrationMethod::ExponentialRk4, 1e-5), sc.duration, 1e-4);
    let (worst, name) = worst_difference(&etd, &rk4);
    let peak = column("wheel[1].peak_contact_force");
    let ratio = column("wheel[1].force_ratio");
    let max_ratio = |h: &[Vec<f64>]| h.iter().map(|r| r[ratio]).fold(0.0, f64::max);
    let (pe, pr) = (etd.last().unwrap()[peak], rk4.last().unwrap()[peak]);
    let (re, rr) = (max_ratio(&etd), max_ratio(&rk4));
    eprintln!(
        "h = 1e-5: largest difference {worst:.3e} of the peak in {name}; peak force {pe:.1} vs {pr:.1} N; peak ratio {re:.5} vs {rr:.5}"
    );
    assert!(worst < 1e-3, "{name} differs by {worst:.3e} of its peak");
    assert!((pe - pr).abs() / pr < 1e-3, "peak force {pe} vs {pr}");
    assert!((re - rr).abs() / rr < 1e-3, "peak force ratio {re} vs {rr}");
    assert!(rr > 4.0, "the flats hit hard: ratio {rr}");
}

/// The default step (1e-4 s, five times RK4's 2e-5 s) against RK4 at 1e-5 s
/// on the default scenario: the peak force ratio sampled every 1e-4 s
/// within 0.5 %, and every output within 2 % of its peak.
#[test]
fn default_step_is_accurate_on_the_default_scenario() {
    let sc = Scenario::default_scenario();
    assert_eq!(sc.params.integration_method(), IntegrationMethod::ExponentialRk4);
    assert_eq!(sc.params.solver.step, 1e-4);
    let reference = history(with_method(sc.params.clone(), IntegrationMethod::Rk4, 1e-5), sc.duration, 1e-4);
    let default = history(sc.params.clone(), sc.duration, 1e-4);
    let ratio = column("wheel[1].force_ratio");
    let max_ratio = |h: &[Vec<f64>]| h.iter().map(|r| r[ratio]).fold(0.0, f64::max);
    let (rd, rr) = (max_ratio(&default), max_ratio(&reference));
    let (worst, name) = worst_difference(&default, &reference);
    let flag = column("wheel[1].in_contact");
    let flips = default.iter().zip(&reference).filter(|(a, b)| a[flag] != b[flag]).count();
    let losses = reference.iter().filter(|r| r[flag] == 0.0).count();
    eprintln!("in_contact differs in {flips} of {} samples ({losses} samples out of contact)", reference.len());
    assert!(flips * 20 < losses, "contact flags differ in {flips} samples of {losses} out of contact");
    eprintln!("default step: peak ratio {rd:.5} vs RK4 1e-5 {rr:.5} ({:.3} %); largest difference {worst:.3e} of the peak in {name}", 100.0 * (rd - rr).abs() / rr);
    assert!((rd - rr).abs() / rr < 5e-3, "peak ratio {rd} vs {rr}");
    assert!(worst < 2e-2, "{name} differs by {worst:.3e} of its peak");
}

/// A round wheel at rest stays at rest to rounding even at h·ω_n ≫ 1
/// (ETDRK4 is exact for a constant forcing), with either contact law.
#[test]
fn static_equilibrium_is_kept_at_large_h_omega() {
    for model in [wheeltrack::params::ContactModel::Winkler, wheeltrack::params::ContactModel::Hertz] {
        let mut p = Params { speed: wheeltrack::params::Speed(0.0), ..Params::default() };
        p.contact.model = model;
        assert!(p.solver.step * p.highest_rail_frequency() > 8.0);
        let load = p.vehicle.static_wheel_load(0);
        let mut sim = Simulation::new(p).unwrap();
        sim.step_to(0.2).unwrap();
        let out = sim.outputs();
        for w in &out.wheels[..out.wheel_count] {
            assert!((w.contact_force - load).abs() < 1e-9 * load, "{model:?}: {} vs {load}", w.contact_force);
        }
    }
}

/// `exp(τL)` and `φ_j(τL)e_v` of an undamped oscillator against closed forms,
/// from `ωτ = 1e-4` (series territory) to `ωτ = 300`.
#[test]
fn oscillator_functions_match_closed_forms() {
    let omega: f64 = 8.1e4;
    for tau in [1e-9, 1e-6, 5e-5, 1e-4, 3.7e-3] {
        let z = omega * tau;
        let f = OscillatorFunctions::new(omega * omega, 0.0, tau);
        let (s, c) = z.sin_cos();
        let close = |a: f64, b: f64, what: &str| {
            assert!((a - b).abs() <= 1e-12 * b.abs().max(1e-300) + 1e-14 * tau.max(1.0 / omega), "ωτ = {z}: {what} {a} vs {b}");
        };
        close(f.exponential[0], c, "e11");
        close(f.exponential[1], s / omega, "e12");
        close(f.exponential[2], -omega * s, "e21");
        close(f.exponential[3], c, "e22");
        // φ1(τL)e_v = (1/τ)∫₀^τ e^{(τ−s)L} e_v ds = ((1 − cos z)/(ω z), sin z / z)
        let series = |terms: &[f64]| terms.iter().sum::<f64>();
        let one_minus_cos = if z < 1e-2 { series(&[z * z / 2.0, -z.powi(4) / 24.0, z.powi(6) / 720.0]) } else { 1.0 - c };
        close(f.phi[0][0], one_minus_cos / (omega * z), "φ1 x");
        close(f.phi[0][1], if z < 1e-2 { 1.0 - z * z / 6.0 + z.powi(4) / 120.0 } else { s / z }, "φ1 v");
        // φ2(τL)e_v = (1/τ²)∫₀^τ e^{(τ−s)L} s e_v ds: v = (1 − cos z)/z², x = (z − sin z)/(ω z²)
        if z > 1e-2 {
            close(f.phi[1][1], (1.0 - c) / (z * z), "φ2 v");
            close(f.phi[1][0], (z - s) / (omega * z * z), "φ2 x");
            // φ3 v = (z − sin z)/z³
            close(f.phi[2][1], (z - s) / z.powi(3), "φ3 v");
        } else {
            close(f.phi[1][1], 0.5 - z * z / 24.0, "φ2 v");
            close(f.phi[2][1], 1.0 / 6.0 - z * z / 120.0, "φ3 v");
        }
    }
}

/// One damped oscillator with a constant force, `ẍ + cẋ + ω²x = g`,
/// integrated over steps of `hω = 7`: the free and forced response are
/// exact (the closed form to 1e-12 of the amplitude).
struct Forced {
    oscillators: Oscillators,
    force: f64,
}

impl OdeSystem for Forced {
    type Workspace = ();
    fn rhs(&self, y: &[f64], dy: &mut [f64], _: &mut ()) {
        dy[0] = y[1];
        dy[1] = self.force - self.oscillators.stiffness[0] * y[0] - self.oscillators.damping[0] * y[1];
    }
}

impl SplitOdeSystem for Forced {
    fn oscillators(&self) -> &Oscillators {
        &self.oscillators
    }
    fn nonlinear_rhs(&self, _: &[f64], dy: &mut [f64], _: &mut ()) {
        dy[0] = 0.0;
        dy[1] = self.force;
    }
}

#[test]
fn damped_oscillator_under_constant_force_is_integrated_exactly() {
    let (omega, zeta, g) = (7.0e4_f64, 0.05, 3.0e5);
    let c = 2.0 * zeta * omega;
    let system = Forced {
        oscillators: Oscillators { positions: 0, velocities: 1, stiffness: vec![omega * omega], damping: vec![c] },
        force: g,
    };
    let h = 1e-4;
    let mut y = [0.0, 0.0];
    let mut etd = ExponentialRk4::new(2, system.oscillators());
    let x_static = g / (omega * omega);
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    for step in 1..=50 {
        etd.step(&system, &mut y, h, &mut (), |_| {});
        let t = step as f64 * h;
        // x(t) = x_s [1 − e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t)] from rest
        let decay = (-zeta * omega * t).exp();
        let exact = x_static * (1.0 - decay * ((wd * t).cos() + zeta * omega / wd * (wd * t).sin()));
        assert!((y[0] - exact).abs() < 1e-12 * x_static, "step {step}: {} vs {exact}", y[0]);
    }
}

/// The stability bound is real: the moving force at 30 km/h (a linear
/// system whose explicit part is the sleepers and ballast) stays bounded
/// over 0.8 s at `Params::largest_stable_step` (2.0e-3 s, above the 1e-3 s
/// that `solver.step` allows at all) and blows up at 1.3 times it, with 3 and
/// with 6 modes per span: the bound does not depend on the rail modes.
#[test]
fn largest_stable_step_is_the_real_limit_for_the_moving_force() {
    for modes in [45, 90] {
        let mut p = Params { speed: wheeltrack::params::Speed(30.0 / 3.6), ..Params::moving_force() };
        p.vehicle.initial_position = Some(1.0);
        p.track.modes = Some(modes);
        p.solver.method = IntegrationMethod::ExponentialRk4; // auto runs exact_linear here: no bound
        let bound = p.largest_stable_step();
        let run = |h: f64| {
            let system = System::new(&p);
            let mut y = system.static_equilibrium(0.0).unwrap();
            let mut ws = system.workspace();
            let mut etd = ExponentialRk4::new(y.len(), system.oscillators());
            let steps = (0.8 / h) as usize; // 6.7 m: from x = 1 m to 7.7 m
            for _ in 0..steps {
                etd.step(&system, &mut y, h, &mut ws, |_| {});
            }
            y[..system.layout().modes].iter().fold(0.0f64, |m, q| m.max(q.abs()))
        };
        let at_bound = run(bound);
        let beyond = run(1.3 * bound);
        eprintln!("n = {modes}: bound {bound:.3e} s: largest modal coordinate {at_bound:.3e} m at the bound, {beyond:.3e} m at 1.3 times it");
        assert!(at_bound.is_finite() && at_bound < 1e-2, "n = {modes}: stable at the bound: {at_bound}");
        assert!(beyond.is_nan() || beyond > 1.0, "n = {modes}: unstable beyond it: {beyond}");
    }
    assert!(Params::default().largest_stable_step() > 10.0 * Params::default().solver.step);
}

/// `solver.step` above the method's bound is rejected before running, with
/// the parameter, the bound, the mode count and the method in the message;
/// the method parses from scenario files by its snake-case name.
#[test]
fn step_above_the_bound_is_rejected_naming_solver_step_and_the_method() {
    let mut p = Params::default();
    p.track.railpad_stiffness = 3e11; // sleeper on pads: sqrt(k_t/m_s) = 3.6e4 rad/s
    let bound = p.largest_stable_step();
    assert!(bound < p.solver.step);
    match Simulation::new(p).unwrap_err() {
        wheeltrack::Error::InvalidParameter { name, allowed, .. } => {
            assert_eq!(name, "solver.step");
            assert!(allowed.contains("track.modes = 45"), "{allowed}");
            assert!(allowed.contains("exponential_rk4"), "{allowed}");
            assert!(allowed.contains(&format!("{bound:.3e}")), "{allowed}");
        }
        other => panic!("unexpected {other:?}"),
    }
    // RK4 at the exponential method's default step is rejected too.
    let p = Params { solver: SolverParams { method: IntegrationMethod::Rk4, ..SolverParams::default() }, ..Params::default() };
    let err = Simulation::new(p).unwrap_err().to_string();
    assert!(err.contains("solver.step") && err.contains("rk4"), "{err}");
    let parsed: SolverParams = toml::from_str("method = \"rk4\"\nstep = 2e-5").unwrap();
    assert_eq!(parsed, SolverParams { step: 2e-5, method: IntegrationMethod::Rk4, ..SolverParams::default() });
    let parsed: SolverParams = toml::from_str("step = 5e-5").unwrap();
    assert_eq!(parsed.method, IntegrationMethod::Auto);
    let parsed: SolverParams = toml::from_str("method = \"exact_linear\"").unwrap();
    assert_eq!(parsed.method, IntegrationMethod::ExactLinear);
    assert!(toml::from_str::<SolverParams>("method = \"euler\"").is_err());
}

/// `Simulation` starts each step from the right-hand side it evaluated for
/// the outputs at the same state (one evaluation saved per step): the state
/// equals that of the bare integrator to rounding, with 3 evaluations per
/// step, and a change of input between steps is honoured (no stale stage).
#[test]
fn simulation_reuses_the_output_evaluation_without_changing_the_result() {
    let mut params = Scenario::default_scenario().params;
    params.vehicle.initial_angle[0] = std::f64::consts::FRAC_PI_2 - 0.2 / params.vehicle.wheel_radius;
    // Whole steps only (no split by the accuracy control), as below.
    params.solver.tolerance = 1.0;
    let h = params.solver.step;
    let steps = 150; // 0.5 m: through the 3 mm flat impact
    let mut sim = Simulation::new(params.clone()).unwrap();
    let system = System::new(&params);
    let mut y = system.static_equilibrium(0.0).unwrap();
    let mut ws = system.workspace();
    let mut etd = ExponentialRk4::new(y.len(), system.oscillators());
    for k in 1..=steps {
        if k == 100 {
            // A new speed input: both runs must use it from this step on.
            sim.set_speed(30.0).unwrap();
        }
        sim.step_to(k as f64 * h).unwrap();
        let mut sys = system.clone();
        if k >= 100 {
            sys.inputs.speed = 30.0;
        }
        etd.step(&sys, &mut y, h, &mut ws, |_| {});
    }
    let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = sim.state().iter().zip(&y).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    eprintln!("largest state difference {worst:.3e} of {scale:.3e}; evaluations {} for {steps} steps", sim.rhs_evaluations());
    assert!(worst <= 1e-9 * scale, "state differs by {worst:e} (scale {scale:e})");
    assert!(sim.outputs().wheels[0].peak_contact_force > 3.0 * params.vehicle.static_wheel_load(0), "the flat hits");
    // Primed steps: 3 evaluations; the first step (whose outputs
    // `Simulation::new` computed before the integrator existed) and the step
    // after the speed change: 4; besides, what the peak search used.
    let statistics = sim.step_statistics();
    assert_eq!((statistics.accepted, statistics.rejected), (steps as u64, 0));
    assert_eq!(sim.rhs_evaluations(), 3 * steps as u64 + 2 + statistics.search_evaluations);
}

/// The spectral radius of the exponential RK4's one-step map of the linear
/// track under a standing force (the map is affine; its linear part from
/// unit perturbations), with the DOF block its least stable eigenvector
/// lives in most.
fn one_step_spectral_radius(p: &Params, h: f64) -> (f64, f64, String) {
    let system = System::new(p);
    let y0 = system.static_equilibrium(0.0).unwrap();
    let mut ws = system.workspace();
    let len = y0.len();
    let mut etd = ExponentialRk4::new(len, system.oscillators());
    let mut base = y0.clone();
    etd.step(&system, &mut base, h, &mut ws, |_| {});
    let n = len - 1; // the distance travelled stays
    let mut g = nalgebra::DMatrix::<f64>::zeros(n, n);
    let scale = 1e-6;
    for i in 0..n {
        let mut y = y0.clone();
        y[i] += scale;
        let mut etd = ExponentialRk4::new(len, system.oscillators());
        etd.step(&system, &mut y, h, &mut ws, |_| {});
        for k in 0..n {
            g[(k, i)] = (y[k] - base[k]) / scale;
        }
    }
    let eigen = g.clone().complex_eigenvalues();
    let (mut radius, mut at) = (0.0f64, 0);
    for (k, e) in eigen.iter().enumerate() {
        if e.norm() > radius {
            radius = e.norm();
            at = k;
        }
    }
    let lay = system.layout();
    let lambda = eigen[at];
    (radius, lambda.arg().abs(), format!("eigenvalue {lambda:.6} (|.| {radius:.8}, arg {:.4} rad); modes {} sleepers {} vehicle {}", lambda.arg(), lay.modes, lay.sleepers, lay.vehicle))
}

/// A study of the exponential RK4's stability on the pads' damping.
#[test]
#[ignore = "a study"]
fn study_pad_damping_stability() {
    let sleepers: usize = std::env::var("SLEEPERS").ok().and_then(|s| s.parse().ok()).unwrap_or(59);
    let per_span: usize = std::env::var("PER_SPAN").ok().and_then(|s| s.parse().ok()).unwrap_or(3);
    let dampings: Vec<f64> = std::env::var("DAMPINGS").ok().map(|s| s.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or(vec![1.24e5, 2e5, 2.5e5, 3e5, 4e5, 6e5]);
    let steps: Vec<f64> = std::env::var("STEPS").ok().map(|s| s.split(',').map(|x| x.parse().unwrap()).collect()).unwrap_or(vec![1e-4, 5e-5]);
    for &c in &dampings {
        for &h in &steps {
            let mut p = Params::moving_force();
            p.track.modes = Some(per_span * (sleepers + 1));
            p.speed = wheeltrack::params::Speed(0.0);
            p.track.sleepers = sleepers;
            p.track.railpad_damping = c;
            p.vehicle.initial_position = Some((sleepers + 1) as f64 * 0.3);
            p.solver.method = IntegrationMethod::ExponentialRk4;
            let (r, _, what) = one_step_spectral_radius(&p, h);
            println!("m {sleepers} c_t {c:.3e} h {h:.0e}: c_t h/(rho A l) {:.3}: radius {r:.8} {what}", c * h / (p.track.density * p.track.area * 0.6));
        }
    }
}

/// The limit of docs/validation.md ("A limit of the exponential RK4 found in
/// session 15"): on the passage stretch's 159 sleepers (the longest track
/// the moving track runs on by default) the default pad damping is stable
/// at the default step (the one-step map's spectral radius 1 to 1e-9: the
/// undamped pinned–pinned modes), and 2e5 N·s/m grows at the pinned–pinned
/// band edge (radius 1.00031, `h·ω` = 0.90). A split that removes the limit
/// turns the second half of this test, and the docs' table, over.
#[test]
fn the_pad_damping_limit_of_the_exponential_rk4_is_the_documented_one() {
    let stretch = |c_t: f64| {
        let mut p = Params::moving_force();
        p.speed = wheeltrack::params::Speed(0.0);
        p.track.sleepers = 159;
        p.track.railpad_damping = c_t;
        p.vehicle.initial_position = Some(48.0);
        p.solver.method = IntegrationMethod::ExponentialRk4;
        one_step_spectral_radius(&p, 1e-4)
    };
    let (default, _, what) = stretch(Params::default().track.railpad_damping);
    assert!(default <= 1.0 + 1e-9, "default pad damping: {what}");
    let (stiff, arg, what) = stretch(2e5);
    assert!((stiff - 1.00031).abs() < 2e-5 && (arg - 0.90).abs() < 0.01, "2e5 N·s/m: {what}");
}

//! Bad parameters give `Error::InvalidParameter` naming the parameter by its
//! dotted name, with the offending value and the allowed range in the
//! message — never a panic or a NaN. One group per parameter class: track,
//! vehicle, contact, wheel defects (harmonics and flats), solver, speed,
//! observation point, the FE reference rail, and the inputs of a running
//! simulation.

#[path = "common/hang_guard.rs"]
mod hang_guard;

use wheeltrack::params::{Flat, FlatShape, FlatType, Harmonic, Params, VehicleModel};
use wheeltrack::track::{static_deflection_under_load, FeSimulation};
use wheeltrack::{Driver, Error, Result, Simulation};

/// Asserts that `result` is an `InvalidParameter` for `name` with value
/// `value` whose allowed range contains `allowed`, and that the message shows
/// all three.
#[track_caller]
fn assert_invalid<T>(result: Result<T>, name: &str, value: &str, allowed: &str) {
    let err = match result {
        Ok(_) => panic!("{name} = {value} was accepted"),
        Err(e) => e,
    };
    let message = err.to_string();
    match &err {
        Error::InvalidParameter { name: n, value: v, allowed: a } => {
            assert_eq!(n, name, "wrong parameter named: {message}");
            assert_eq!(v, value, "wrong value shown: {message}");
            assert!(a.contains(allowed), "allowed range {a:?} should mention {allowed:?}");
        }
        other => panic!("expected InvalidParameter for {name}, got {other:?}"),
    }
    for part in [name, value, allowed] {
        assert!(message.contains(part), "message {message:?} should show {part:?}");
    }
}

/// `Simulation::new` on the default half car changed by `change`.
fn half_car(change: impl FnOnce(&mut Params)) -> Result<Simulation> {
    let mut p = Params::default();
    change(&mut p);
    Simulation::new(p)
}

/// `Simulation::new` on the default moving force changed by `change`.
fn moving_force(change: impl FnOnce(&mut Params)) -> Result<Simulation> {
    let mut p = Params::moving_force();
    change(&mut p);
    Simulation::new(p)
}

#[test]
fn defaults_are_valid() {
    Params::default().validate().unwrap();
    Params::moving_force().validate().unwrap();
    FeSimulation::new(&Params::moving_force(), 8, 1e-5).unwrap();
}

#[test]
fn track_parameters() {
    assert_invalid(half_car(|p| p.track.sleepers = 0), "track.sleepers", "0", "an integer in 1..=2000");
    assert_invalid(half_car(|p| p.track.modes = Some(0)), "track.modes", "0", "an integer in 1..=6003");
    assert_invalid(half_car(|p| p.track.modes = Some(100_000)), "track.modes", "100000", "1..=6003");
    assert_invalid(half_car(|p| p.track.railpad_damping = -1.0), "track.railpad_damping", "-1", "in [0, 1000000000] N·s/m");
    assert_invalid(half_car(|p| p.track.ballast_damping = -5.88e4), "track.ballast_damping", "-58800", "in [0, 1000000000] N·s/m");
    assert_invalid(half_car(|p| p.track.subgrade_damping = -1.0), "track.subgrade_damping", "-1", "in [0, 1000000000] N·s/m");
    assert_invalid(half_car(|p| p.track.shear_damping = -8e4), "track.shear_damping", "-80000", "in [0, 1000000000] N·s/m");
    assert_invalid(half_car(|p| p.track.shear_stiffness = -1.0), "track.shear_stiffness", "-1", "in [0, 1000000000000] N/m");
    assert_invalid(half_car(|p| p.track.sleeper_mass = 0.0), "track.sleeper_mass", "0", "> 0");
    assert_invalid(half_car(|p| p.track.ballast_mass = -683.0), "track.ballast_mass", "-683", "> 0");
    assert_invalid(half_car(|p| p.track.railpad_stiffness = 0.0), "track.railpad_stiffness", "0", "> 0");
    assert_invalid(half_car(|p| p.track.ballast_stiffness = -2.4e8), "track.ballast_stiffness", "-240000000", "> 0");
    assert_invalid(half_car(|p| p.track.subgrade_stiffness = 0.0), "track.subgrade_stiffness", "0", "> 0");
    assert_invalid(half_car(|p| p.track.youngs_modulus = 0.0), "track.youngs_modulus", "0", "> 0");
    assert_invalid(half_car(|p| p.track.second_moment = f64::INFINITY), "track.second_moment", "inf", "> 0 and <= 0.01 m⁴");
    assert_invalid(half_car(|p| p.track.area = -0.007686), "track.area", "-0.007686", "> 0");
    assert_invalid(half_car(|p| p.track.density = f64::NAN), "track.density", "NaN", "> 0");
    assert_invalid(half_car(|p| p.track.sleeper_spacing = 0.0), "track.sleeper_spacing", "0", "in [0.05, 10] m");
    assert_invalid(half_car(|p| p.track.sleeper_spacing = -0.6), "track.sleeper_spacing", "-0.6", "in [0.05, 10] m");
    assert_invalid(half_car(|p| p.track.poisson_ratio = 0.5), "track.poisson_ratio", "0.5", "(-1, 0.5)");
    assert_invalid(half_car(|p| p.track.rail_damping_ratio = 1.0), "track.rail_damping_ratio", "1", "[0, 1)");
    assert_invalid(half_car(|p| p.track.rail_damping_ratio = -0.01), "track.rail_damping_ratio", "-0.01", "[0, 1)");
}

#[test]
fn vehicle_parameters() {
    assert_invalid(half_car(|p| p.vehicle.body_mass = 0.0), "vehicle.body_mass", "0", "> 0");
    assert_invalid(half_car(|p| p.vehicle.bogie_mass = -1.0), "vehicle.bogie_mass", "-1", "> 0");
    assert_invalid(half_car(|p| p.vehicle.bogie_inertia = f64::NAN), "vehicle.bogie_inertia", "NaN", "> 0");
    assert_invalid(half_car(|p| p.vehicle.wheel_mass = 0.0), "vehicle.wheel_mass", "0", "> 0");
    assert_invalid(half_car(|p| p.vehicle.primary_stiffness = 0.0), "vehicle.primary_stiffness", "0", "> 0");
    assert_invalid(half_car(|p| p.vehicle.primary_damping = -2e4), "vehicle.primary_damping", "-20000", "in [0, 1000000000] N·s/m");
    assert_invalid(half_car(|p| p.vehicle.secondary_stiffness = -1.0), "vehicle.secondary_stiffness", "-1", "> 0");
    assert_invalid(half_car(|p| p.vehicle.secondary_damping = -1.0), "vehicle.secondary_damping", "-1", "in [0, 1000000000] N·s/m");
    assert_invalid(half_car(|p| p.vehicle.half_wheelbase = 0.0), "vehicle.half_wheelbase", "0", "> 0");
    assert_invalid(half_car(|p| p.vehicle.wheel_radius = -0.46), "wheel.radius", "-0.46", "in [0.05, 1.5] m");
    assert_invalid(moving_force(|p| p.vehicle.moving_force = f64::NAN), "vehicle.moving_force", "NaN", "in (0, 1e7] N");
    // P = 0 made every peak_force_ratio NaN; 1e308 N a rail displaced by 3.5e297 m.
    assert_invalid(moving_force(|p| p.vehicle.moving_force = 0.0), "vehicle.moving_force", "0", "in (0, 1e7] N");
    assert_invalid(moving_force(|p| p.vehicle.moving_force = 1e308), "vehicle.moving_force", "1e308", "in (0, 1e7] N");
    assert_invalid(moving_force(|p| p.vehicle.moving_force = -1e5), "vehicle.moving_force", "-100000", "a downward load");
    assert_invalid(half_car(|p| p.vehicle.initial_position = Some(f64::NAN)), "vehicle.initial_position", "NaN", "in [-10000000, 10000000] m");
    // The half car must start with every wheel and bedding point on the rail (0, 9 m).
    assert_invalid(half_car(|p| p.vehicle.initial_position = Some(2.0)), "vehicle.initial_position", "2", "inside the rail (0, 9 m)");
    assert_invalid(moving_force(|p| p.vehicle.initial_position = Some(-0.1)), "vehicle.initial_position", "-0.1", "inside the rail");
    assert_invalid(half_car(|p| p.vehicle.initial_angle[1] = f64::INFINITY), "wheel[2].initial_angle", "inf", "in [-1000, 1000] rad");
    assert_invalid(half_car(|p| p.vehicle.external_force = -2e5), "body.external_force", "-200000", "greater than");
}

#[test]
fn contact_parameters() {
    assert_invalid(half_car(|p| p.contact.springs = 0), "contact.springs", "0", "an integer in 3..=10000");
    assert_invalid(half_car(|p| p.contact.springs = 2), "contact.springs", "2", "3..=10000");
    assert_invalid(half_car(|p| p.contact.bedding_half_length = Some(0.0)), "contact.bedding_half_length", "0", "(0, R = 0.46 m)");
    assert_invalid(half_car(|p| p.contact.bedding_half_length = Some(0.5)), "contact.bedding_half_length", "0.5", "(0, R = 0.46 m)");
    assert_invalid(half_car(|p| p.contact.bedding_half_length = Some(f64::NAN)), "contact.bedding_half_length", "NaN", "(0, R");
    assert_invalid(half_car(|p| p.contact.hertz_constant = Some(-1e-8)), "contact.hertz_constant", "-1e-8", "> 0");
    assert_invalid(half_car(|p| p.contact.bedding_modulus = Some(0.0)), "contact.bedding_modulus", "0", "> 0");
}

fn flat(depth: f64, length: Option<f64>, position: f64) -> Flat {
    Flat { kind: FlatType::CompletelyRounded, depth, length, position, shape: FlatShape::Paper }
}

fn harmonic(amplitude: f64, order: u32, phase: f64) -> Harmonic {
    Harmonic { amplitude, order, phase }
}

#[test]
fn wheel_defect_parameters() {
    // Harmonics.
    assert_invalid(
        half_car(|p| p.wheels[0].harmonics = vec![harmonic(0.05, 1, 0.0)]),
        "wheel[1].harmonic[1].amplitude",
        "0.05",
        "|A| < 0.1·R",
    );
    assert_invalid(
        half_car(|p| p.wheels[1].harmonics = vec![harmonic(1e-4, 0, 0.0)]),
        "wheel[2].harmonic[1].order",
        "0",
        "an integer in 1..=100",
    );
    assert_invalid(
        half_car(|p| p.wheels[0].harmonics = vec![harmonic(1e-4, 1, 0.0), harmonic(1e-4, 101, 0.0)]),
        "wheel[1].harmonic[2].order",
        "101",
        "1..=100",
    );
    assert_invalid(
        half_car(|p| p.wheels[0].harmonics = vec![harmonic(f64::NAN, 2, 0.0)]),
        "wheel[1].harmonic[1].amplitude",
        "NaN",
        "|A| < 0.1·R",
    );
    assert_invalid(
        half_car(|p| p.wheels[0].harmonics = vec![harmonic(1e-4, 2, f64::NAN)]),
        "wheel[1].harmonic[1].phase",
        "NaN",
        "in [-1000, 1000] rad",
    );
    assert_invalid(
        half_car(|p| p.wheels[0].harmonics = vec![harmonic(1e-5, 1, 0.0); 21]),
        "wheel[1].harmonics",
        "21 terms",
        "at most 20 terms",
    );
    // Flats.
    assert_invalid(half_car(|p| p.wheels[0].flats = vec![flat(0.0, None, 0.0)]), "wheel[1].flat[1].depth", "0", "(0, R/4");
    assert_invalid(half_car(|p| p.wheels[1].flats = vec![flat(-1e-3, None, 0.0)]), "wheel[2].flat[1].depth", "-0.001", "(0, R/4");
    assert_invalid(half_car(|p| p.wheels[0].flats = vec![flat(0.2, None, 0.0)]), "wheel[1].flat[1].depth", "0.2", "R/4 = 0.115 m");
    assert_invalid(
        half_car(|p| p.wheels[0].flats = vec![flat(1e-3, Some(0.095), 1.0), flat(1e-3, Some(-0.1), 2.0)]),
        "wheel[1].flat[2].length",
        "-0.1",
        "wheel circumference",
    );
    assert_invalid(
        half_car(|p| p.wheels[1].flats = vec![flat(1e-3, Some(3.0), 1.0)]),
        "wheel[2].flat[1].length",
        "3",
        "(0, wheel circumference 2πR = 2.8903 m)",
    );
    assert_invalid(
        half_car(|p| p.wheels[0].flats = vec![flat(1e-3, None, f64::INFINITY)]),
        "wheel[1].flat[1].position",
        "inf",
        "in [-1000, 1000] rad",
    );
    assert_invalid(
        half_car(|p| p.wheels[0].flats = vec![flat(1e-3, None, 0.0); 7]),
        "wheel[1].flats",
        "7 flats",
        "at most 6 flats",
    );
}

#[test]
fn solver_parameters() {
    assert_invalid(half_car(|p| p.solver.step = 0.0), "solver.step", "0", "[1e-7, 1e-3] s");
    assert_invalid(half_car(|p| p.solver.step = -1e-5), "solver.step", "-0.00001", "[1e-7, 1e-3] s");
    assert_invalid(half_car(|p| p.solver.step = f64::NAN), "solver.step", "NaN", "[1e-7, 1e-3] s");
    assert_invalid(half_car(|p| p.solver.step = 0.01), "solver.step", "0.01", "[1e-7, 1e-3] s");
}

/// Issue 9, item 4: `solver.step = 1e-300` hung the CLI and fmi2DoStep,
/// 1e-9 made the default 0.12 s run take about 50 minutes. Below 1e-7 s is
/// now refused by name; 1e-7 itself is accepted.
#[test]
fn a_solver_step_below_1e_7_is_refused_instead_of_running_for_hours() {
    for (tiny, shown) in [(1e-300, "1e-300"), (1e-9, "1e-9"), (9.99e-8, "9.99e-8"), (f64::MIN_POSITIVE, "2.22507e-308")] {
        assert_invalid(half_car(|p| p.solver.step = tiny), "solver.step", shown, "[1e-7, 1e-3] s");
    }
    assert!(half_car(|p| p.solver.step = 1e-7).is_ok());
}

/// Issue 9, item 5 in the Rust API (and so the CLI): an interval of more
/// than 1e7 substeps, or one whose dt/h overflows, is refused before any
/// work, naming the interval, solver.step and the cap; the simulation is
/// untouched (no right-hand-side evaluation, the same snapshot) and goes on.
/// (Work is counted, not time; [`hang_guard`] aborts the run if a call has
/// not returned after a minute.)
#[test]
fn an_advance_of_more_than_1e7_substeps_is_refused_before_any_work() {
    use wheeltrack::simulation::MAX_SUBSTEPS;
    let mut sim = half_car(|p| p.speed = wheeltrack::params::Speed(0.0)).unwrap();
    let before = sim.snapshot();
    let evaluations = sim.rhs_evaluations();
    for dt in [1e6, f64::MAX, 1e-4 * (MAX_SUBSTEPS as f64 + 1.0)] {
        let err = hang_guard::returns(format!("advance(dt = {dt})"), || sim.advance(dt)).unwrap_err().to_string();
        assert_eq!(sim.rhs_evaluations(), evaluations, "dt = {dt}: right-hand-side evaluations before the refusal");
        for part in ["interval dt", "10000000 substeps", "solver.step = 0.0001 s", "dt <= 1000 s"] {
            assert!(err.contains(part), "{err:?} lacks {part:?}");
        }
        assert_eq!(sim.snapshot(), before, "nothing was done");
    }
    let err = sim.step_to(1e9).unwrap_err().to_string();
    assert!(err.contains("at most 10000000 substeps"), "{err}");
    assert_eq!(sim.time(), 0.0);
    sim.advance(1e-3).unwrap();
    assert!((sim.time() - 1e-3).abs() < 1e-15);
}

#[test]
fn speed() {
    assert_invalid(half_car(|p| p.speed.0 = -1.0), "speed", "-1", "[0, 150] m/s");
    assert_invalid(half_car(|p| p.speed.0 = 200.0), "speed", "200", "[0, 150] m/s");
    assert_invalid(moving_force(|p| p.speed.0 = f64::NAN), "speed", "NaN", "[0, 150] m/s");
}

#[test]
fn observation_point() {
    assert_invalid(half_car(|p| p.observation_point = 0.0), "observation_point", "0", "inside the rail (0, L = 9 m)");
    assert_invalid(half_car(|p| p.observation_point = 9.0), "observation_point", "9", "(0, L = 9 m)");
    assert_invalid(moving_force(|p| p.observation_point = f64::NAN), "observation_point", "NaN", "(0, L = 9 m)");
}

#[test]
fn fe_reference_rail_parameters() {
    let p = Params::moving_force();
    assert_invalid(FeSimulation::new(&p, 0, 1e-5), "fe.elements_per_span", "0", "an integer in 1..=64");
    assert_invalid(FeSimulation::new(&p, 65, 1e-5), "fe.elements_per_span", "65", "1..=64");
    assert_invalid(FeSimulation::new(&p, usize::MAX, 1e-5), "fe.elements_per_span", &usize::MAX.to_string(), "1..=64");
    assert_invalid(static_deflection_under_load(&p, 4.5, 250e3, 0), "fe.elements_per_span", "0", "1..=64");
    // A long track: 2000 sleepers with 64 elements per span would be 128 064 elements.
    let mut long = p.clone();
    long.track.sleepers = 2000;
    assert_invalid(FeSimulation::new(&long, 64, 1e-5), "fe.elements_per_span", "64", "at most 20000 elements");
    assert_invalid(FeSimulation::new(&p, 8, 0.0), "fe.step", "0", "[1e-7, 1e-3] s");
    assert_invalid(FeSimulation::new(&p, 8, f64::NAN), "fe.step", "NaN", "[1e-7, 1e-3] s");
    // The FE rail carries the moving force only, and has no rail damping.
    assert_invalid(FeSimulation::new(&Params::default(), 8, 1e-5), "vehicle.model", "half_car", "moving_force");
    let mut damped = p.clone();
    damped.track.rail_damping_ratio = 0.02;
    assert_invalid(FeSimulation::new(&damped, 8, 1e-5), "track.rail_damping_ratio", "0.02", "no rail damping");
    // The FE rail validates the shared parameters as the modal one does.
    let mut no_sleepers = p.clone();
    no_sleepers.track.sleepers = 0;
    assert_invalid(FeSimulation::new(&no_sleepers, 8, 1e-5), "track.sleepers", "0", "1..=2000");
    let mut bad_pad = p.clone();
    bad_pad.track.railpad_stiffness = f64::NAN;
    assert_invalid(static_deflection_under_load(&bad_pad, 4.5, 250e3, 8), "track.railpad_stiffness", "NaN", "> 0");
    assert_invalid(static_deflection_under_load(&p, 9.5, 250e3, 8), "fe.load_position", "9.5", "[0, L = 9 m]");
    assert_invalid(static_deflection_under_load(&p, 4.5, f64::NAN, 8), "fe.load", "NaN", "finite");
    // Its time grid is fixed by the step the Newmark matrix was factored for.
    let mut sim = FeSimulation::new(&p, 8, 1e-5).unwrap();
    assert_invalid(sim.step_to(1.5e-5), "time", "0.000015", "a whole number of FE steps h = 0.00001 s");
    sim.step_to(1e-4).unwrap();
    assert!(matches!(sim.step_to(5e-5), Err(Error::TimeBackwards { .. })));
    assert!(matches!(sim.step_to(f64::NAN), Err(Error::TimeBackwards { .. })));
}

#[test]
fn simulation_inputs() {
    let mut sim = Simulation::new(Params::default()).unwrap();
    assert_invalid(sim.set_speed(-3.0), "speed", "-3", "[0, 150] m/s");
    assert_invalid(sim.set_speed(f64::NAN), "speed", "NaN", "[0, 150] m/s");
    assert_invalid(sim.set_rail_irregularity(0, 0.1), "wheel[1].rail_irregularity", "0.1", "|r| < 0.05 m");
    assert_invalid(sim.set_rail_irregularity(5, 1e-3), "wheel[6].rail_irregularity", "0.001", "the vehicle has 2 wheels");
    assert_invalid(sim.set_rail_irregularity(32, 0.0), "wheel[33].rail_irregularity", "33", "a wheel in 1..=32");
    assert_invalid(sim.set_external_force(f64::INFINITY), "body.external_force", "inf", "|F| < 1e7 N");
    // A rejected input leaves the simulation running.
    sim.step_to(1e-4).unwrap();
    assert!(sim.outputs().wheels[0].contact_force > 0.0);
    assert_eq!(Params::default().vehicle.model, VehicleModel::HalfCar);
}

/// Issue 9, item 3: `track.modes` follows `track.sleepers` unless given (three
/// per span), so a long track is not under-resolved without a word. Before,
/// 100 sleepers kept 45 modes and the static rail deflection under the load
/// at mid-span was 11.7 % below the FE rail's; with the default now 303 modes
/// it is within 0.1 %. An explicit count is kept; fewer than two per span are
/// refused, the reason stated.
#[test]
fn modes_follow_the_sleepers_unless_given() {
    let mut p = Params::moving_force();
    p.track.sleepers = 100;
    p.speed.0 = 0.0;
    assert_eq!(p.track.mode_count(), 303, "three per span by default");
    let x = 50.0 * p.track.sleeper_spacing + 0.3; // mid-span at mid-track
    p.vehicle.initial_position = Some(x);
    let fe = static_deflection_under_load(&p, x, p.vehicle.moving_force, 16).unwrap();
    let modal = Simulation::new(p.clone()).unwrap().outputs().wheels[0].rail_displacement;
    let error = (modal - fe).abs() / fe;
    eprintln!("100 sleepers, default modes: w = {:.5} mm, FE {:.5} mm, {:.3} % apart", modal * 1e3, fe * 1e3, 100.0 * error);
    assert!(error < 1e-3, "default modes on 100 sleepers: {:.3} % off the FE rail", 100.0 * error);

    // An explicit count is kept, also when the sleepers change.
    let mut given = p.clone();
    given.track.modes = Some(250);
    assert_eq!(given.track.mode_count(), 250);
    let sim = Simulation::new(given).unwrap();
    assert_eq!(sim.system().layout().modes, 250);

    // Fewer than two per span: refused with the reason.
    for (modes, shown) in [(45, "45"), (201, "201")] {
        let mut coarse = p.clone();
        coarse.track.modes = Some(modes);
        let e = Simulation::new(coarse).unwrap_err();
        assert_invalid(Err::<(), _>(e.clone()), "track.modes", shown, "at least 2 per span, 2·(track.sleepers + 1) = 202");
        let message = e.to_string();
        assert!(message.contains("under-resolve") && message.contains("1.6–1.8 % low"), "{message}");
    }
    let mut two = p.clone();
    two.track.modes = Some(202);
    Simulation::new(two).unwrap();
    // The Rust API may opt in, for convergence studies (V3 runs n = 15 on 14 sleepers).
    let mut study = p.clone();
    study.track.modes = Some(101);
    study.track.allow_under_resolved_modes = true;
    Simulation::new(study).unwrap();
    // The longest track keeps its default: 3·2001 modes are allowed.
    let mut longest = Params::moving_force();
    longest.track.sleepers = 2000;
    longest.track.validate().unwrap();
}

/// Issue 9, item 3: flats or harmonics on a moving-force run were ignored
/// without a word; they are refused, named as the FMU names them.
#[test]
fn the_moving_force_refuses_wheel_defects() {
    let flat = Flat { kind: FlatType::CompletelyRounded, depth: 1e-3, length: None, position: 0.0, shape: FlatShape::Paper };
    let e = moving_force(|p| p.wheels[0].flats.push(flat.clone()));
    assert_invalid(e, "wheel[1].flat[1].type", "completely_rounded", "the moving force has no wheel");
    let e = moving_force(|p| p.wheels[1].harmonics.push(Harmonic { amplitude: 1e-4, order: 3, phase: 0.0 }));
    assert_invalid(e, "wheel[2].harmonic[1].amplitude", "0.0001", "so they would be ignored");
    // The half car keeps them.
    half_car(|p| p.wheels[0].flats.push(flat)).unwrap();
}

/// Found by tests/fmi_fuzz.rs: every track parameter in its range, yet the
/// rail modes' rates overflow (track.youngs_modulus = 1.7e308 is finite and
/// positive, so is a density of 1e-300); the exponential integrator's
/// scaling-and-squaring then never ended and the first step hung. Refused
/// at construction, naming the mode and the parameters involved.
#[test]
fn rail_parameters_whose_mode_rates_overflow_are_refused_instead_of_hanging() {
    let changes: [fn(&mut Params); 4] = [
        |p| p.track.youngs_modulus = 1.7e308,
        |p| p.track.density = 1e-300,
        |p| p.track.area = 1e-306,
        |p| p.track.second_moment = f64::MAX,
    ];
    for (i, change) in changes.iter().enumerate() {
        for base in [Params::default(), Params::moving_force()] {
            let mut p = base;
            change(&mut p);
            // A hang is the failure looked for: guarded, not timed.
            let err = hang_guard::returns(format!("case {i}"), || match Simulation::new(p) {
                Ok(mut sim) => sim.step_to(2e-4).expect_err("an overflowing track ran"),
                Err(e) => e,
            });
            let message = err.to_string();
            if matches!(i, 0 | 3) {
                // Now outside their physical ranges (issue 26): refused by name.
                assert!(message.contains("allowed > 0 and <= "), "case {i}: {message}");
                continue;
            }
            assert!(message.contains("track (rail mode") && message.contains("track.youngs_modulus, track.second_moment, track.density"), "case {i}: {message}");
        }
    }
}

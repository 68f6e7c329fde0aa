//! The hot path allocates nothing (style.md, model.md §7): a counting global
//! allocator (this test binary only) wraps the system allocator, and 1000
//! `Rk4::step` calls, 1000 `ExponentialRk4::step` calls (including the
//! steps that set up its step-dependent coefficients), 1000 steps of a whole
//! `Simulation`, and 1000 FE Newmark steps must make no heap allocation at all.
//!
//! Only allocations made on the measuring thread while it measures are
//! counted, in a per-thread counter, so neither the test harness's own
//! threads nor other tests measuring at the same time disturb the count.

use std::alloc::{GlobalAlloc, Layout, System as SystemAllocator};
use std::cell::Cell;

use wheeltrack::params::{ContactModel, IntegrationMethod, Params, VehicleModel};
use wheeltrack::scenario::Scenario;
use wheeltrack::solver::{ExponentialRk4, Rk4, SplitOdeSystem};
use wheeltrack::system::System;
use wheeltrack::track::FeSimulation;

struct CountingAllocator;

thread_local! {
    static MEASURING: Cell<bool> = const { Cell::new(false) };
    /// Allocations made on this thread while it measured: per thread, so
    /// that tests measuring at the same time on other threads (the
    /// harness runs them in parallel) cannot add to each other's counts.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn note_allocation() {
    if MEASURING.with(|m| m.get()) {
        ALLOCATIONS.with(|a| a.set(a.get() + 1));
    }
}

// SAFETY: every call is forwarded unchanged to the system allocator; the
// counter only observes.
#[allow(unsafe_code)]
unsafe impl GlobalAlloc for CountingAllocator {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        // SAFETY: same contract as the caller's.
        unsafe { SystemAllocator.alloc(layout) }
    }

    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note_allocation();
        // SAFETY: same contract as the caller's.
        unsafe { SystemAllocator.alloc_zeroed(layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note_allocation();
        // SAFETY: same contract as the caller's.
        unsafe { SystemAllocator.realloc(ptr, layout, new_size) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { SystemAllocator.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// Heap allocations `f` makes on this thread.
fn allocations_in(f: impl FnOnce()) -> usize {
    let before = ALLOCATIONS.with(|a| a.get());
    MEASURING.with(|m| m.set(true));
    f();
    MEASURING.with(|m| m.set(false));
    ALLOCATIONS.with(|a| a.get()) - before
}

/// Builds the system in static equilibrium and counts the allocations of
/// `steps` steps of `params.solver.method`; returns (allocations, distance
/// travelled, smallest contact force of wheel 1 seen).
///
/// Classical RK4 runs at 2e-5 s (its stable step for 45 modes is 3.1e-5 s),
/// the exponential RK4 at the default step, alternating every 100 steps with
/// a shorter one so that its coefficient set-up is measured too.
fn step_allocations(params: &Params, steps: usize) -> (usize, f64, f64) {
    let mut params = params.clone();
    if params.solver.method == IntegrationMethod::Rk4 {
        params.solver.step = 2e-5;
    }
    params.validate().unwrap();
    let system = System::new(&params);
    let mut y = system.static_equilibrium(0.0).unwrap();
    let mut ws = system.workspace();
    let h = params.solver.step;
    let mut peak = 0.0_f64;
    let mut least = f64::INFINITY;
    let mut travelled = 0.0;
    let mut record = |ws: &wheeltrack::system::Workspace| {
        peak = peak.max(ws.contact[0].force);
        least = least.min(ws.contact[0].force);
    };
    let (allocations, evaluations) = match params.solver.method {
        IntegrationMethod::Rk4 => {
            let mut rk4 = Rk4::new(y.len());
            let allocations = allocations_in(|| {
                for _ in 0..steps {
                    rk4.step(&system, &mut y, h, &mut ws, &mut record);
                    travelled += h;
                }
            });
            (allocations, rk4.evaluations)
        }
        // The exponential RK4 (the exact propagator has its own test below).
        _ => {
            let mut etd = ExponentialRk4::new(y.len(), system.oscillators());
            let allocations = allocations_in(|| {
                for i in 0..steps {
                    let step = if i % 100 == 99 { 0.37 * h } else { h };
                    etd.step(&system, &mut y, step, &mut ws, &mut record);
                    travelled += step;
                }
            });
            (allocations, etd.evaluations)
        }
    };
    assert!(y.iter().all(|v| v.is_finite()));
    assert!(peak > 0.0, "the wheel carries load");
    assert_eq!(evaluations, 4 * steps as u64);
    let distance = y[system.layout().distance()];
    assert!((distance - travelled * params.speed.0).abs() < 1e-9, "distance {distance} m");
    (allocations, distance, least)
}

/// The counter works: a `Vec` allocation is seen.
#[test]
fn counter_sees_allocations() {
    let n = allocations_in(|| {
        let v: Vec<f64> = std::hint::black_box(vec![1.0; 100]);
        drop(v);
    });
    assert_eq!(n, 1);
}

/// The default scenario (half car, Winkler bedding, three 3 mm flats on the
/// front wheel, 120 km/h) with the front wheel turned so that its 3 mm new
/// flat (at 90°) reaches the rail 0.2 m after the start: 1000 RK4 steps of
/// 2e-5 s (0.67 m) cover the impact and the loss of contact.
fn half_car_meeting_a_flat(method: IntegrationMethod) -> Params {
    let mut params = Scenario::default_scenario().params;
    params.vehicle.initial_angle[0] = std::f64::consts::FRAC_PI_2 - 0.2 / params.vehicle.wheel_radius;
    params.solver.method = method;
    params
}

/// Heap allocations of 1000 `method` steps of the half car through a flat
/// impact (checking that the wheel passes the flat and loses contact).
fn half_car_with_flats_allocations(method: IntegrationMethod) -> usize {
    let params = half_car_meeting_a_flat(method);
    assert_eq!(params.vehicle.model, VehicleModel::HalfCar);
    assert_eq!(params.contact.model, ContactModel::Winkler);
    assert_eq!(params.wheels[0].flats.len(), 3);
    let (allocations, distance, least) = step_allocations(&params, 1000);
    assert!(distance > 0.5, "the wheel travels past the flat: {distance} m");
    assert_eq!(least, 0.0, "the flat makes the wheel lose contact within the measured steps");
    allocations
}

/// Half car with Winkler contact and three flats: 1000 RK4 steps through a
/// flat impact, no allocation.
#[test]
fn rk4_step_of_half_car_with_flats_does_not_allocate() {
    let allocations = half_car_with_flats_allocations(IntegrationMethod::Rk4);
    assert_eq!(allocations, 0, "1000 RK4 steps of the half car allocated {allocations} times");
}

/// The same through the exponential RK4 (default step 1e-4 s, 3.3 m).
#[test]
fn exponential_rk4_step_of_half_car_with_flats_does_not_allocate() {
    let allocations = half_car_with_flats_allocations(IntegrationMethod::ExponentialRk4);
    assert_eq!(allocations, 0, "1000 exponential RK4 steps of the half car allocated {allocations} times");
}

/// Hertz contact, same vehicle and flats: no allocation either.
#[test]
fn rk4_and_exponential_rk4_steps_with_hertz_contact_do_not_allocate() {
    for method in [IntegrationMethod::Rk4, IntegrationMethod::ExponentialRk4] {
        let mut params = half_car_meeting_a_flat(method);
        params.contact.model = ContactModel::Hertz;
        let (allocations, _, _) = step_allocations(&params, 1000);
        assert_eq!(allocations, 0, "1000 {method:?} steps with Hertz contact allocated {allocations} times");
    }
}

/// The moving force: 1000 steps of either method, no allocation.
#[test]
fn rk4_and_exponential_rk4_steps_of_moving_force_do_not_allocate() {
    for method in [IntegrationMethod::Rk4, IntegrationMethod::ExponentialRk4] {
        let mut params = Params::moving_force();
        params.vehicle.initial_position = Some(1.0);
        params.solver.method = method;
        let (allocations, _, _) = step_allocations(&params, 1000);
        assert_eq!(allocations, 0, "1000 {method:?} steps of the moving force allocated {allocations} times");
    }
}

/// The exact propagator of the moving force (`auto` runs `exact_linear`):
/// after the first call, 200 communication steps of 1 ms (10 exact steps
/// each), a speed change (new load responses) and steps of 0.35 ms (three
/// exact steps and one exponential RK4 remainder each) allocate nothing.
#[test]
fn exact_linear_steps_of_moving_force_do_not_allocate() {
    use wheeltrack::{Driver, Simulation};
    let mut params = Params::moving_force();
    params.vehicle.initial_position = Some(1.0);
    params.speed = wheeltrack::params::Speed(30.0 / 3.6);
    // Sensors (their outputs evaluate the right-hand side) allocate nothing either.
    params.sensors = [1.5, 2.4, -1.0].map(|position| wheeltrack::params::SensorParams { position }).to_vec();
    assert_eq!(params.integration_method(), IntegrationMethod::ExactLinear);
    let mut sim = Simulation::new(params).unwrap();
    sim.step_to(1e-3).unwrap();
    let mut failed = 0;
    let allocations = allocations_in(|| {
        for k in 2..=200 {
            failed += usize::from(sim.step_to(k as f64 * 1e-3).is_err());
        }
        failed += usize::from(sim.set_speed(20.0).is_err());
        for k in 1..=100 {
            failed += usize::from(sim.step_to(0.2 + k as f64 * 3.5e-4).is_err());
        }
    });
    assert_eq!(failed, 0);
    assert_eq!(sim.exact_steps(), 200 * 10 + 300);
    assert_eq!(allocations, 0, "exact steps allocated {allocations} times");
}

/// A whole `Simulation` (default parameters: exponential RK4, Winkler):
/// after the first call, 1000 `step_to` calls of one step each — each also
/// refreshing the outputs, with 16 wayside sensors — allocate nothing.
#[test]
fn simulation_steps_do_not_allocate() {
    use wheeltrack::{Driver, Simulation};
    let mut params = half_car_meeting_a_flat(IntegrationMethod::ExponentialRk4);
    params.sensors = (0..16).map(|k| wheeltrack::params::SensorParams { position: 0.6 * k as f64 }).collect();
    let h = params.solver.step;
    let mut sim = Simulation::new(params).unwrap();
    sim.step_to(h).unwrap();
    let mut failed = 0;
    let allocations = allocations_in(|| {
        for k in 2..=1001 {
            failed += usize::from(sim.step_to(k as f64 * h).is_err());
        }
    });
    assert_eq!(failed, 0);
    assert!(sim.outputs().wheels[0].peak_contact_force > 2.0 * sim.system().static_wheel_load(0), "the flat hits");
    assert_eq!(allocations, 0, "1000 Simulation steps allocated {allocations} times");
}

/// Heap allocations of `steps` Newmark steps of `fe` (every step must succeed).
fn fe_step_allocations(fe: &mut FeSimulation, steps: usize) -> usize {
    let mut failed_steps = 0;
    let allocations = allocations_in(|| {
        for _ in 0..steps {
            failed_steps += usize::from(fe.newmark_step().is_err());
        }
    });
    assert_eq!(failed_steps, 0);
    allocations
}

/// The Timoshenko rail (its deflection gathered from two branches per
/// wavenumber, model.md §2.3) and a track with a soft section and a hanging
/// sleeper (each sleeper's own supports, §2.4): 1000 exponential RK4 steps
/// each through the flat impact, no allocation.
#[test]
fn timoshenko_and_varying_track_steps_do_not_allocate() {
    let mut timoshenko = half_car_meeting_a_flat(IntegrationMethod::ExponentialRk4);
    timoshenko.track.rail_beam = wheeltrack::params::RailBeam::Timoshenko;
    let mut varying = half_car_meeting_a_flat(IntegrationMethod::ExponentialRk4);
    varying.track.sections = vec![wheeltrack::params::TrackSection { from: 4.0, to: 6.0, ballast_stiffness: Some(6e7), ..Default::default() }];
    varying.track.voids = vec![wheeltrack::params::TrackVoid { sleeper: Some(8), at: None, gap: 0.5e-3 }];
    for (name, params) in [("timoshenko", timoshenko), ("varying track", varying)] {
        let (allocations, distance, least) = step_allocations(&params, 1000);
        assert!(distance > 0.5, "{name}: the wheel travels past the flat: {distance} m");
        assert_eq!(least, 0.0, "{name}: the flat makes the wheel lose contact");
        assert_eq!(allocations, 0, "{name}: 1000 steps allocated {allocations} times");
    }
}

/// The FE reference rail: 1000 Newmark steps (the matrix was factored once,
/// in `new`), no allocation.
#[test]
fn fe_newmark_step_does_not_allocate() {
    let params = Params::moving_force();
    let mut fe = FeSimulation::new(&params, 8, 1e-5).unwrap();
    let allocations = fe_step_allocations(&mut fe, 1000);
    assert_eq!(fe.steps(), 1000);
    assert!(fe.displacement().iter().any(|&u| u > 0.0), "the rail deflects under the force");
    assert_eq!(allocations, 0, "1000 Newmark steps allocated {allocations} times");
}

/// The FE reference rail with one wheel on a flat (the contact force solved
/// in every step): 1000 Newmark steps, no allocation.
#[test]
fn fe_newmark_step_with_a_wheel_does_not_allocate() {
    let mut params = Params::default();
    params.vehicle.model = VehicleModel::Wheelsets;
    params.vehicle.wheelsets = 1;
    params.vehicle.suspension_force[0] = 5e4;
    params.contact.model = ContactModel::Hertz;
    params.wheels[0].flats = vec![wheeltrack::params::Flat {
        kind: wheeltrack::params::FlatType::CompletelyRounded,
        depth: 1e-3,
        length: Some(0.095),
        position: 0.2,
        shape: Default::default(),
    }];
    let mut fe = FeSimulation::new(&params, 8, 1e-5).unwrap();
    let allocations = fe_step_allocations(&mut fe, 1000);
    assert!(wheeltrack::Driver::outputs(&fe).wheels[0].peak_contact_force > 2.0 * params.vehicle.static_wheel_load(0), "the flat hits");
    assert_eq!(allocations, 0, "1000 Newmark steps with a wheel allocated {allocations} times");
}

/// The moving track's window carries its sleepers' own supports as it
/// moves (model.md §2.4): a whole `Simulation` of the half car at 120
/// km/h on the window alone over a soft section and a hanging sleeper,
/// 1000 steps of 0.1 ms (3.3 m: five moves, each refilling the window's
/// supports), allocates nothing after the first step.
#[test]
fn moving_track_steps_over_a_varying_track_do_not_allocate() {
    use wheeltrack::{Driver, Simulation};
    let mut params = Params::default();
    params.track.kind = wheeltrack::params::TrackKind::Moving;
    params.track.passage_sleepers = 0;
    params.speed.0 = 120.0 / 3.6;
    params.vehicle.initial_position = Some(30.0);
    params.track.sections = vec![wheeltrack::params::TrackSection { from: 31.0, to: 60.0, ballast_stiffness: Some(9.6e8), ..Default::default() }];
    params.track.voids = vec![wheeltrack::params::TrackVoid { sleeper: Some(55), at: None, gap: 1e-4 }];
    params.sensors = vec![wheeltrack::params::SensorParams { position: 33.0 }];
    let h = params.solver.step;
    let mut sim = Simulation::new(params).unwrap();
    sim.step_to(h).unwrap();
    let origin = sim.system().window_origin();
    let mut failed = 0;
    let allocations = allocations_in(|| {
        for k in 2..=1001 {
            failed += usize::from(sim.step_to(k as f64 * h).is_err());
        }
    });
    assert_eq!(failed, 0);
    assert!(sim.system().window_origin() >= origin + 5, "the window moved on from {origin} to {}", sim.system().window_origin());
    assert_eq!(allocations, 0, "1000 steps on the moving track allocated {allocations} times");
}

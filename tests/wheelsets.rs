//! Issue 29: `vehicle.model = wheelsets`, bare wheelsets under a vehicle
//! outside the model (docs/model.md §3.4).
//!
//! - The split half car: the wheelsets of this crate and a half car body and
//!   bogie integrated here, in the test (its own RK4, not the crate's
//!   vehicle), exchanging the primary suspension forces and the wheels'
//!   displacements and velocities every communication step `h` with the
//!   inputs held in between, reproduce the monolithic half car of the
//!   default scenario: every wheel's peak contact force within 0.5 % and the
//!   contact force history within 1 % of its peak at `h` = 1e-4 s, and the
//!   error grows with `h` (a zero-order hold: first order).
//! - The static equilibrium: each wheelset's contact carries `m_w·g + F_s`.
//! - Bad coupling refused, naming the variable.
//!
//! Figures print under `--nocapture`.

mod fmi_support;

use fmi_support::{vr, Fmu};
use wheeltrack::fmi2::types::fmi2Status::{fmi2Error, fmi2OK, fmi2Warning};
use wheeltrack::params::{Params, VehicleModel, GRAVITY};
use wheeltrack::scenario::Scenario;
use wheeltrack::simulation::Simulation;
use wheeltrack::Driver;

/// The paper's half car above the wheels (one rail's share), written out
/// here as an outside vehicle model would be: body bounce `z_c`, bogie
/// bounce `z_t` and pitch `β`, positive down (front end down).
#[derive(Debug, Clone, Copy)]
struct OutsideHalfCar {
    body_mass: f64,
    bogie_mass: f64,
    bogie_inertia: f64,
    k1: f64,
    c1: f64,
    k2: f64,
    c2: f64,
    lt: f64,
}

impl OutsideHalfCar {
    fn paper() -> Self {
        OutsideHalfCar { body_mass: 10_140.0, bogie_mass: 1_587.5, bogie_inertia: 1_355.0, k1: 0.805e6, c1: 2.0e4, k2: 0.309e6, c2: 4.0e4, lt: 1.25 }
    }

    /// The static share of the sprung weight on each wheel, N.
    fn static_share(&self) -> f64 {
        (self.body_mass + self.bogie_mass) * GRAVITY / 2.0
    }

    /// `[z_c, z_t, β, v_c, v_t, β̇]` in static equilibrium on the wheels at `wheel`.
    fn at_rest(&self, wheel: [f64; 2]) -> [f64; 6] {
        let secondary = self.body_mass * GRAVITY;
        let primary = self.static_share();
        let (front, rear) = (wheel[0] + primary / self.k1, wheel[1] + primary / self.k1);
        let bogie = 0.5 * (front + rear);
        [bogie + secondary / self.k2, bogie, (front - rear) / (2.0 * self.lt), 0.0, 0.0, 0.0]
    }

    /// The primary suspension force on each wheel, N, down.
    fn primary(&self, y: &[f64; 6], wheel_z: [f64; 2], wheel_v: [f64; 2]) -> [f64; 2] {
        let end = |sign: f64, w: usize| {
            self.k1 * (y[1] + sign * self.lt * y[2] - wheel_z[w]) + self.c1 * (y[4] + sign * self.lt * y[5] - wheel_v[w])
        };
        [end(1.0, 0), end(-1.0, 1)]
    }

    fn derivative(&self, y: &[f64; 6], wheel_z: [f64; 2], wheel_v: [f64; 2]) -> [f64; 6] {
        let secondary = self.k2 * (y[0] - y[1]) + self.c2 * (y[3] - y[4]);
        let [front, rear] = self.primary(y, wheel_z, wheel_v);
        [
            y[3],
            y[4],
            y[5],
            GRAVITY - secondary / self.body_mass,
            GRAVITY + (secondary - front - rear) / self.bogie_mass,
            self.lt * (rear - front) / self.bogie_inertia,
        ]
    }

    /// One classical RK4 step of `h` with the wheels held where they were.
    fn step(&self, y: &mut [f64; 6], h: f64, wheel_z: [f64; 2], wheel_v: [f64; 2]) {
        let add = |a: &[f64; 6], k: &[f64; 6], s: f64| std::array::from_fn::<f64, 6, _>(|i| a[i] + s * k[i]);
        let k1 = self.derivative(y, wheel_z, wheel_v);
        let k2 = self.derivative(&add(y, &k1, h / 2.0), wheel_z, wheel_v);
        let k3 = self.derivative(&add(y, &k2, h / 2.0), wheel_z, wheel_v);
        let k4 = self.derivative(&add(y, &k3, h), wheel_z, wheel_v);
        for i in 0..6 {
            y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
}

const DURATION: f64 = 0.12;

/// Each wheel's contact force at every multiple of `sample` and its peak
/// (located inside the steps) at the end.
struct Run {
    forces: [Vec<f64>; 2],
    peaks: [f64; 2],
}

fn monolithic(sample: f64) -> Run {
    let params = Scenario::default_scenario().params;
    assert_eq!(params.vehicle.model, VehicleModel::HalfCar);
    let mut sim = Simulation::new(params).expect("the default half car");
    let steps = (DURATION / sample).round() as usize;
    let mut forces = [Vec::new(), Vec::new()];
    for _ in 0..steps {
        sim.advance(sample).expect("the half car steps");
        record(&mut forces, &sim);
    }
    let o = sim.outputs();
    Run { forces, peaks: [o.wheels[0].peak_contact_force, o.wheels[1].peak_contact_force] }
}

/// Appends each wheel's contact force now.
fn record(forces: &mut [Vec<f64>; 2], sim: &Simulation) {
    let o = sim.outputs();
    for (w, f) in forces.iter_mut().enumerate() {
        f.push(o.wheels[w].contact_force);
    }
}

/// The default scenario's wheels as two bare wheelsets 2·l_t apart.
fn wheelsets_params(vehicle: &OutsideHalfCar) -> Params {
    let mut params = Scenario::default_scenario().params;
    params.vehicle.model = VehicleModel::Wheelsets;
    params.vehicle.wheelsets = 2;
    params.vehicle.wheel_offset[1] = 2.0 * vehicle.lt;
    params.vehicle.suspension_force[..2].fill(vehicle.static_share());
    params
}

/// The split half car at communication step `h`, sampled every `sample`
/// (a multiple of `h`).
fn split(h: f64, sample: f64) -> Run {
    let vehicle = OutsideHalfCar::paper();
    let mut sim = Simulation::new(wheelsets_params(&vehicle)).expect("two wheelsets");
    let wheels = |sim: &Simulation| {
        let o = sim.outputs();
        ([o.wheels[0].displacement, o.wheels[1].displacement], [o.wheels[0].velocity, o.wheels[1].velocity])
    };
    let (z0, _) = wheels(&sim);
    let mut y = vehicle.at_rest(z0);
    let per_sample = (sample / h).round() as usize;
    let steps = (DURATION / h).round() as usize;
    let mut forces = [Vec::new(), Vec::new()];
    for k in 0..steps {
        let (z, v) = wheels(&sim);
        let force = vehicle.primary(&y, z, v);
        for (w, &f) in force.iter().enumerate() {
            sim.set_suspension_force(w, f).expect("a finite suspension force");
        }
        sim.advance(h).expect("the wheelsets step");
        vehicle.step(&mut y, h, z, v);
        if (k + 1) % per_sample == 0 {
            record(&mut forces, &sim);
        }
    }
    let o = sim.outputs();
    Run { forces, peaks: [o.wheels[0].peak_contact_force, o.wheels[1].peak_contact_force] }
}

/// Largest relative peak error and largest history error over the peak, of both wheels.
fn errors(split: &Run, reference: &Run) -> (f64, f64) {
    let mut worst = (0.0f64, 0.0f64);
    for w in 0..2 {
        let peak = reference.peaks[w];
        let history = split.forces[w].iter().zip(&reference.forces[w]).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert_eq!(split.forces[w].len(), reference.forces[w].len());
        worst.0 = worst.0.max((split.peaks[w] - peak).abs() / peak);
        worst.1 = worst.1.max(history / peak);
    }
    worst
}

#[test]
fn the_split_half_car_reproduces_the_monolithic_one() {
    let sample = 1e-3;
    let reference = monolithic(sample);
    println!("monolithic half car: peaks {:.1} N, {:.1} N", reference.peaks[0], reference.peaks[1]);
    let mut previous = (0.0, 0.0);
    // docs/validation.md §3.4's table, peak and history errors in %, each to
    // its stated digits (± half a unit of the last; issue 34: only the
    // bounds at 1e-4 s were asserted). Measured 0.0253 / 0.1293,
    // 0.1289 / 0.6443, 0.2619 / 1.2694.
    let stated = [(1e-4, 0.025, 0.13), (5e-4, 0.13, 0.64), (1e-3, 0.26, 1.27)];
    for (h, stated_peak, stated_history) in stated {
        let run = split(h, sample);
        let (peak, history) = errors(&run, &reference);
        println!(
            "h = {h:.0e} s: peaks {:.1} N, {:.1} N; largest peak error {:.4} %, history error {:.4} % of the peak",
            run.peaks[0],
            run.peaks[1],
            100.0 * peak,
            100.0 * history
        );
        if h == 1e-4 {
            assert!(peak < 0.005, "peak error {:.4} % at h = 1e-4 s (bound 0.5 %)", 100.0 * peak);
            assert!(history < 0.01, "history error {:.4} % of the peak at h = 1e-4 s (bound 1 %)", 100.0 * history);
            // At the strength README and docs/validation.md §3.4 state
            // (0.03 %, 0.13 %; measured 0.0253 %, 0.1293 %): 0.1 % and 0.4 %
            // (issue 34).
            assert!(peak < 1e-3 && history < 4e-3, "peak error {:.4} %, history error {:.4} % at h = 1e-4 s", 100.0 * peak, 100.0 * history);
        }
        let half_unit = |x: f64| if x < 0.1 { 0.0005 } else { 0.005 };
        assert!(
            (100.0 * peak - stated_peak).abs() <= half_unit(stated_peak) && (100.0 * history - stated_history).abs() <= half_unit(stated_history),
            "h = {h:e} s: peak error {:.4} %, history error {:.4} %; stated {stated_peak} %, {stated_history} %",
            100.0 * peak,
            100.0 * history
        );
        // A zero-order hold: the history error grows with the step.
        assert!(history > previous.1, "history error {history:.3e} at h = {h} s not above {:.3e} at the shorter step", previous.1);
        previous = (peak, history);
    }
}

#[test]
fn each_wheelset_rests_on_its_own_weight_and_its_suspension_force() {
    let mut params = Scenario::default_scenario().params;
    params.vehicle.model = VehicleModel::Wheelsets;
    params.vehicle.wheelsets = 3;
    params.vehicle.wheel_offset[..3].copy_from_slice(&[0.0, 1.8, 4.1]);
    params.vehicle.suspension_force[..3].copy_from_slice(&[40e3, 0.0, 90e3]);
    params.wheels.iter_mut().for_each(|w| *w = Default::default());
    let weight = params.vehicle.wheel_mass * GRAVITY;
    let sim = Simulation::new(params.clone()).expect("three wheelsets");
    let o = sim.outputs();
    for (w, &f) in params.vehicle.suspension_force[..3].iter().enumerate() {
        let load = weight + f;
        let force = o.wheels[w].contact_force;
        assert!((force - load).abs() <= 1e-9 * load, "wheel[{}]: contact force {force} N, static load {load} N", w + 1);
        assert!((o.wheels[w].force_ratio - 1.0).abs() <= 1e-9, "wheel[{}].force_ratio = {}", w + 1, o.wheels[w].force_ratio);
        assert_eq!(o.wheels[w].velocity, 0.0, "wheel[{}] at rest", w + 1);
    }
    assert_eq!(o.wheel_count, 3);
    assert!(params.vehicle.unloaded_wheelsets_warning().is_some_and(|m| m.contains("wheel[2].suspension_force") && !m.contains("wheel[1]")));
}

/// The message of `result`'s error (it must fail).
fn refusal<T>(result: wheeltrack::error::Result<T>) -> String {
    match result {
        Ok(_) => panic!("accepted"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_coupling_is_refused_naming_the_variable() {
    let vehicle = OutsideHalfCar::paper();
    let base = wheelsets_params(&vehicle);
    let with = |edit: &dyn Fn(&mut Params)| {
        let mut p = base.clone();
        edit(&mut p);
        refusal(Simulation::new(p))
    };
    type Edit<'a> = &'a dyn Fn(&mut Params);
    let cases: [(Edit, &str); 8] = [
        (&|p| p.vehicle.wheelsets = 0, "vehicle.wheelsets"),
        (&|p| p.vehicle.wheelsets = 33, "vehicle.wheelsets"),
        (&|p| p.vehicle.wheel_offset[1] = 0.0, "wheel[2].offset"),
        (&|p| p.vehicle.wheel_offset[0] = 0.5, "wheel[1].offset"),
        (&|p| p.vehicle.wheel_offset[1] = f64::NAN, "wheel[2].offset"),
        (&|p| p.vehicle.suspension_force[0] = 2e7, "wheel[1].suspension_force"),
        (&|p| p.vehicle.suspension_force[1] = -1e4, "wheel[2].suspension_force"),
        (&|p| p.vehicle.external_force = 1e3, "body.external_force"),
    ];
    for (edit, name) in cases {
        let message = with(edit);
        assert!(message.contains(name), "{name}: {message}");
    }
    // The half car takes no suspension force: its own suspension acts.
    let mut half_car = Scenario::default_scenario().params;
    half_car.vehicle.suspension_force[0] = 1e3;
    assert!(refusal(Simulation::new(half_car)).contains("wheel[1].suspension_force"));

    let mut sim = Simulation::new(base).expect("two wheelsets");
    for (w, f) in [(0, f64::NAN), (1, f64::INFINITY), (0, -1.5e7), (5, 1e3)] {
        let message = refusal(sim.set_suspension_force(w, f));
        assert!(message.contains(&format!("wheel[{}].suspension_force", w + 1)), "{message}");
    }
    assert!(refusal(sim.set_external_force(1e3)).contains("body.external_force"));
    // A force that lifts a wheelset off is a state of the run, not an error.
    sim.set_suspension_force(0, -5e4).expect("lifting allowed while running");
    sim.advance(1e-3).expect("the lifted wheelset steps");
}

#[test]
fn a_snapshot_carries_the_suspension_forces() {
    let vehicle = OutsideHalfCar::paper();
    let params = wheelsets_params(&vehicle);
    let mut sim = Simulation::new(params.clone()).expect("two wheelsets");
    sim.set_suspension_force(0, 7e4).expect("a force");
    sim.advance(0.01).expect("steps");
    let snap = sim.snapshot();
    assert_eq!(snap.suspension_force[0], 7e4);
    assert_eq!(snap.initial_suspension_force[0], vehicle.static_share());
    let mut continued = Simulation::new(params).expect("two wheelsets");
    continued.restore(&snap).expect("the snapshot restores");
    sim.advance(0.01).expect("steps");
    continued.advance(0.01).expect("steps");
    assert_eq!(sim.outputs(), continued.outputs(), "the restored run continues bit for bit");
}

/// The FMU in wheelsets mode: `vehicle.model_code = 4`, the suspension
/// forces set in initialization mode.
fn wheelsets_fmu(name: &str, forces: [f64; 2]) -> Fmu {
    let fmu = Fmu::initializing(name, Some(0.12));
    assert_eq!(fmu.set_integer(&[vr("vehicle.model_code")], &[4]), fmi2OK);
    for (w, f) in forces.iter().enumerate() {
        assert_eq!(fmu.set(&format!("wheel[{}].suspension_force", w + 1), *f), fmi2OK);
    }
    fmu
}

#[test]
fn the_fmu_couples_an_outside_car_through_its_variables_alone() {
    // The split half car again, the wheelsets in the FMU this time, stepped
    // through fmi2DoStep and read through fmi2GetReal: the FMU is the Rust
    // API's simulation, so the figures are the Rust API's to the bit.
    let vehicle = OutsideHalfCar::paper();
    let p = vehicle.static_share();
    let fmu = wheelsets_fmu("split", [p, p]);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    let mut native = Simulation::new(wheelsets_params(&vehicle)).expect("two wheelsets");
    let read = |fmu: &Fmu| {
        let r = |w: usize, what: &str| fmu.real(&format!("wheel[{w}].{what}"));
        ([r(1, "displacement"), r(2, "displacement")], [r(1, "velocity"), r(2, "velocity")])
    };
    let (z0, v0) = read(&fmu);
    assert_eq!(v0, [0.0, 0.0], "at rest");
    let mut y = vehicle.at_rest(z0);
    let h = 1e-4;
    for k in 0..1200 {
        let (z, v) = read(&fmu);
        let force = vehicle.primary(&y, z, v);
        for (w, f) in force.iter().enumerate() {
            assert_eq!(fmu.set(&format!("wheel[{}].suspension_force", w + 1), *f), fmi2OK);
            native.set_suspension_force(w, *f).unwrap();
        }
        assert_eq!(fmu.do_step(k as f64 * h, h), fmi2OK, "step {k}: {}", fmu.log.text());
        native.step_to((k + 1) as f64 * h).unwrap();
        vehicle.step(&mut y, h, z, v);
    }
    let o = native.outputs();
    for w in 0..2 {
        let name = format!("wheel[{}].peak_contact_force", w + 1);
        assert_eq!(fmu.real(&name), o.wheels[w].peak_contact_force, "{name}");
    }
    let reference = monolithic(1e-3);
    for w in 0..2 {
        let error = (o.wheels[w].peak_contact_force - reference.peaks[w]).abs() / reference.peaks[w];
        // Measured 0.025 % (wheel 1), 0.006 % (wheel 2).
        assert!(error < 0.005, "wheel[{}]: peak error {:.4} %", w + 1, 100.0 * error);
    }
}

#[test]
fn the_fmu_says_what_an_unloaded_wheelset_carries_and_refuses_bad_coupling() {
    // No suspension force at initialization: a warning naming the inputs;
    // each wheelset carries its own weight.
    let fmu = wheelsets_fmu("unloaded", [0.0, 3e4]);
    assert_eq!(fmu.exit_init(), fmi2Warning, "{}", fmu.log.text());
    let log = fmu.log.text();
    assert!(log.contains("wheel[1].suspension_force = 0 at initialization") && !log.contains("wheel[2].suspension_force ="), "{log}");
    let weight = 950.0 * GRAVITY;
    assert!((fmu.real("wheel[1].contact_force") - weight).abs() < 1e-9 * weight);
    assert!((fmu.real("wheel[2].contact_force") - (weight + 3e4)).abs() < 1e-9 * (weight + 3e4));
    assert_eq!(fmu.do_step(0.0, 1e-3), fmi2OK, "{}", fmu.log.text());
    // While stepping: a NaN, an infinite or a too large force is refused,
    // naming the input, and so is one beyond the wheelsets in use (an error
    // ends the instance's run: a fresh one each).
    for (wheel, bad) in [(2, f64::NAN), (2, f64::INFINITY), (1, 1.5e7), (3, 1e3)] {
        let fmu = wheelsets_fmu("bad-force", [1e4, 1e4]);
        assert_eq!(fmu.exit_init(), fmi2OK);
        assert_eq!(fmu.set(&format!("wheel[{wheel}].suspension_force"), bad), fmi2Error, "{bad}");
        let error = fmu.last_error();
        assert!(error.contains(&format!("wheel[{wheel}].suspension_force")), "{error}");
        assert!(wheel != 3 || error.contains("2 wheelsets"), "{error}");
    }

    // Offsets that do not increase, and a wheelset count out of range, at initialization.
    let fmu = wheelsets_fmu("offsets", [1e4, 1e4]);
    assert_eq!(fmu.set("wheel[2].offset", 0.0), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert!(fmu.last_error().contains("invalid parameter wheel[2].offset = 0"), "{}", fmu.last_error());
    let fmu = wheelsets_fmu("count", [1e4, 1e4]);
    assert_eq!(fmu.set_integer(&[vr("vehicle.wheelsets")], &[33]), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert!(fmu.last_error().contains("vehicle.wheelsets"), "{}", fmu.last_error());

    // The half car takes none: refused at the end of initialization and while stepping.
    let fmu = Fmu::initializing("half-car", Some(0.12));
    assert_eq!(fmu.set("wheel[1].suspension_force", 1e3), fmi2OK);
    assert_eq!(fmu.exit_init(), fmi2Error);
    assert!(fmu.last_error().contains("wheel[1].suspension_force"), "{}", fmu.last_error());
    let fmu = Fmu::initialized("half-car-running", Some(0.12));
    assert_eq!(fmu.set("wheel[2].suspension_force", 1e3), fmi2Error);
    assert!(fmu.last_error().contains("vehicle.model = wheelsets"), "{}", fmu.last_error());
    let fmu = Fmu::initialized("half-car-zero", Some(0.12));
    assert_eq!(fmu.set("wheel[2].suspension_force", 0.0), fmi2OK, "0 is every other model's value");
}

#[test]
fn a_serialized_wheelsets_state_continues_in_a_fresh_instance() {
    let p = OutsideHalfCar::paper().static_share();
    let fmu = wheelsets_fmu("saved", [p, p]);
    assert_eq!(fmu.exit_init(), fmi2OK, "{}", fmu.log.text());
    let h = 1e-4;
    let set = |fmu: &Fmu, k: usize| {
        // A suspension force that varies, as an outside car's does.
        let f = p * (1.0 + 0.05 * (k as f64 * 0.3).sin());
        assert_eq!(fmu.set("wheel[1].suspension_force", f), fmi2OK);
        assert_eq!(fmu.set("wheel[2].suspension_force", f * 0.9), fmi2OK);
    };
    for k in 0..300 {
        set(&fmu, k);
        assert_eq!(fmu.do_step(k as f64 * h, h), fmi2OK);
    }
    let (status, state) = fmu.get_state();
    assert_eq!(status, fmi2OK);
    let (status, blob) = fmu.serialize(state);
    assert_eq!(status, fmi2OK);
    // A fresh instance, initialized with other suspension forces: the state
    // brings its own (and the P_w they define), the inputs are set as the
    // master had them.
    let fresh = wheelsets_fmu("restored", [p * 0.5, p * 0.5]);
    assert_eq!(fresh.exit_init(), fmi2OK, "{}", fresh.log.text());
    set(&fresh, 299);
    let (status, restored) = fresh.deserialize(&blob);
    assert_eq!(status, fmi2OK, "{}", fresh.log.text());
    assert_eq!(fresh.set_state(restored), fmi2OK, "{}", fresh.log.text());
    for k in 300..600 {
        set(&fmu, k);
        set(&fresh, k);
        assert_eq!(fmu.do_step(k as f64 * h, h), fmi2OK);
        assert_eq!(fresh.do_step(k as f64 * h, h), fmi2OK, "{}", fresh.log.text());
        assert_eq!(fmu.outputs(), fresh.outputs(), "step {k}");
    }
}

//! The full car and the train (model.md §3.2, §3.3; issue "Whole vehicles
//! and trains"): static loads, rest, the half car as the special case
//! `J_c = M_c·l_c²`, a flat on either bogie, a train passing a wayside
//! sensor, the full car on a long finite track against the moving track,
//! and the errors for input that does not fit. Figures print under
//! `--nocapture`.

use wheeltrack::outputs::Outputs;
use wheeltrack::params::{ContactModel, Flat, FlatShape, FlatType, SensorParams, TrackKind, VehicleModel};
use wheeltrack::{Driver, Params, Simulation};

/// The default full car on the moving track, Winkler contact, round wheels.
fn full_car() -> Params {
    let mut p = Params::default();
    p.track.kind = TrackKind::Moving;
    p.vehicle.model = VehicleModel::FullCar;
    p.contact.model = ContactModel::Winkler;
    p
}

/// The default scenario's three 3 mm flats (NFF, PRF, CRF at 90°, 210°, 330°).
fn default_flats() -> Vec<Flat> {
    [(FlatType::New, 0.105, 90.0), (FlatType::PartiallyRounded, 0.135, 210.0), (FlatType::CompletelyRounded, 0.165, 330.0)]
        .into_iter()
        .map(|(kind, length, deg)| Flat { kind, depth: 3e-3, length: Some(length), position: f64::to_radians(deg), shape: FlatShape::default() })
        .collect()
}

fn crf() -> Flat {
    Flat { kind: FlatType::CompletelyRounded, depth: 1e-3, length: Some(0.095), position: 30f64.to_radians(), shape: FlatShape::default() }
}

/// Outputs at every `solver.step` up to `duration`.
fn run(p: Params, duration: f64) -> Vec<Outputs> {
    let h = p.solver.step;
    let n = (duration / h).round() as usize;
    let mut sim = Simulation::new(p).unwrap();
    let mut out = vec![sim.outputs()];
    for k in 1..=n {
        sim.step_to(k as f64 * h).unwrap();
        out.push(sim.outputs());
    }
    out
}

#[test]
fn every_wheel_carries_its_share_and_a_car_at_rest_stays_at_rest() {
    for (label, mut p) in [("full car", full_car()), ("train of 3", {
        let mut p = full_car();
        p.vehicle.model = VehicleModel::Train;
        p.vehicle.cars = 3;
        p
    })] {
        let load = p.vehicle.static_wheel_load(0);
        p.speed.0 = 0.0;
        let out = run(p.clone(), 0.05);
        let start = &out[0];
        let wheels = p.vehicle.wheel_count();
        let worst_load = (0..wheels).map(|c| (start.wheels[c].contact_force / load - 1.0).abs()).fold(0.0, f64::max);
        let deflection = start.wheels[0].rail_displacement;
        let mut worst_rest: f64 = 0.0;
        for o in &out {
            for c in 0..wheels {
                worst_rest = worst_rest.max((o.wheels[c].displacement - start.wheels[c].displacement).abs());
            }
            for b in 0..wheels / 2 {
                worst_rest = worst_rest.max((o.bogies[b].displacement - start.bogies[b].displacement).abs());
            }
            for c in 0..wheels / 4 {
                worst_rest = worst_rest.max((o.bodies[c].displacement - start.bodies[c].displacement).abs());
                worst_rest = worst_rest.max(9.0 * (o.bodies[c].pitch - start.bodies[c].pitch).abs());
            }
        }
        println!(
            "{label}: P_w = {load:.3} N, largest |F_c/P_w - 1| over {wheels} wheels at t = 0: {worst_load:.2e}; \
             static rail deflection {:.4} mm, largest drift at rest over 0.05 s: {:.2e} of it",
            deflection * 1e3,
            worst_rest / deflection
        );
        assert!(worst_load <= 1e-9, "{label}: static loads off by {worst_load:.3e}");
        assert!(worst_rest <= 1e-6 * deflection, "{label}: drift {worst_rest:.3e} m");
    }
}

#[test]
fn with_a_point_mass_body_the_front_bogie_is_todays_half_car() {
    let mut half = Params::default();
    half.track.kind = TrackKind::Moving;
    half.contact.model = ContactModel::Winkler;
    half.wheels[0].flats = default_flats();
    let mut full = full_car();
    full.wheels[0].flats = default_flats();
    full.vehicle.initial_position = Some(half.vehicle.start_position(&half.track) + 30.0);
    half.vehicle.initial_position = full.vehicle.initial_position;
    // J_c = M_c l_c² with M_c = 2 m_c: two point masses m_c over the bogies.
    full.vehicle.body_inertia = 2.0 * full.vehicle.body_mass * full.vehicle.half_bogie_distance.powi(2);
    let duration = 0.12;
    let (a, b) = (run(half, duration), run(full, duration));
    // Issue 34: the whole histories, not the peaks only: each signal's largest
    // difference over the run, over that signal's largest magnitude.
    let worst = |of_half: &dyn Fn(&Outputs) -> f64, of_full: &dyn Fn(&Outputs) -> f64| {
        let top = a.iter().map(|o| of_half(o).abs()).fold(0.0, f64::max);
        assert!(top > 0.0);
        a.iter().zip(&b).map(|(x, y)| (of_half(x) - of_full(y)).abs()).fold(0.0, f64::max) / top
    };
    let l_c = Params::default().vehicle.half_bogie_distance;
    let signals: [(&str, f64); 9] = [
        ("wheel 1 contact force", worst(&|o| o.wheels[0].contact_force, &|o| o.wheels[0].contact_force)),
        ("wheel 2 contact force", worst(&|o| o.wheels[1].contact_force, &|o| o.wheels[1].contact_force)),
        ("wheel 1 peak force", worst(&|o| o.wheels[0].peak_contact_force, &|o| o.wheels[0].peak_contact_force)),
        ("wheel 1 displacement", worst(&|o| o.wheels[0].displacement, &|o| o.wheels[0].displacement)),
        ("wheel 2 displacement", worst(&|o| o.wheels[1].displacement, &|o| o.wheels[1].displacement)),
        ("wheel 1 rail displacement", worst(&|o| o.wheels[0].rail_displacement, &|o| o.wheels[0].rail_displacement)),
        ("front bogie bounce", worst(&|o| o.bogies[0].displacement, &|o| o.bogies[0].displacement)),
        ("front bogie pitch", worst(&|o| o.bogies[0].pitch, &|o| o.bogies[0].pitch)),
        // The half car's body against the full car's body over the front bogie, u_1 = z_c + l_c beta_c.
        ("body over the front bogie", worst(&|o| o.bodies[0].displacement, &|o| o.bodies[0].displacement + l_c * o.bodies[0].pitch)),
    ];
    for (name, w) in signals {
        println!("{name}: half car against the full car with J_c = M_c l_c^2: {w:.2e} of its largest value");
    }
    // Measured: every signal within 6e-15 of its largest value (rounding: the
    // two integrate the same equations in another order); bound 3e-14.
    for (name, w) in signals {
        assert!(w <= 3e-14, "{name}: {w:.3e}");
    }
}

#[test]
fn a_flat_on_the_rear_bogie_strikes_as_on_the_front_one() {
    let duration = 0.3;
    let mut front = full_car();
    front.wheels[0].flats = vec![crf()];
    let mut rear = full_car();
    rear.wheels[2].flats = vec![crf()];
    let (a, b) = (run(front, duration), run(rear, duration));
    let end = |o: &[Outputs]| *o.last().unwrap();
    let (ea, eb) = (end(&a), end(&b));
    let load = full_car().vehicle.static_wheel_load(0);
    let (p1, p3) = (ea.wheels[0].peak_contact_force, eb.wheels[2].peak_contact_force);
    println!(
        "1 mm CRF on wheel 1: peak {:.4} P_w; on wheel 3: {:.4} P_w ({:+.3} %)",
        p1 / load,
        p3 / load,
        100.0 * (p3 / p1 - 1.0)
    );
    println!(
        "the other wheel of the same bogie: wheel 2 peaks at {:.4} P_w, wheel 4 at {:.4} P_w; the other bogie's wheels: {:.4}, {:.4} P_w",
        ea.wheels[1].peak_contact_force / load,
        eb.wheels[3].peak_contact_force / load,
        ea.wheels[2].peak_contact_force.max(ea.wheels[3].peak_contact_force) / load,
        eb.wheels[0].peak_contact_force.max(eb.wheels[1].peak_contact_force) / load
    );
    assert!((p3 / p1 - 1.0).abs() < 0.02, "{p1} against {p3}");
}

/// Peaks of a sampled signal: local maxima above `floor`, at least `gap` samples apart.
fn peaks(signal: &[f64], floor: f64, gap: usize) -> Vec<(usize, f64)> {
    let mut found: Vec<(usize, f64)> = Vec::new();
    for i in 1..signal.len() - 1 {
        let x = signal[i];
        if x > floor && x >= signal[i - 1] && x > signal[i + 1] {
            match found.last_mut() {
                Some(last) if i - last.0 < gap => {
                    if x > last.1 {
                        *last = (i, x);
                    }
                }
                _ => found.push((i, x)),
            }
        }
    }
    found
}

#[test]
fn a_sensor_sees_every_axle_of_a_train_pass() {
    let mut p = full_car();
    p.vehicle.model = VehicleModel::Train;
    p.vehicle.cars = 4;
    p.contact.model = ContactModel::Hertz;
    p.speed.0 = 200.0 / 3.6;
    let start = p.vehicle.start_position(&p.track);
    let sensor = start + 3.0;
    p.sensors = vec![SensorParams { position: sensor }];
    let last = p.wheel_offset(15);
    let duration = (last + 6.0) / p.speed.0;
    let h = p.solver.step;
    let n = (duration / h).round() as usize;
    let mut sim = Simulation::new(p.clone()).unwrap();
    let mut pad = Vec::with_capacity(n);
    let wall = std::time::Instant::now();
    for k in 1..=n {
        sim.step_to(k as f64 * h).unwrap();
        pad.push(sim.outputs().sensors[0].railpad_force);
    }
    let wall = wall.elapsed().as_secs_f64();
    let top = pad.iter().copied().fold(0.0, f64::max);
    // Axles 2.5 m apart pass 45 ms apart at 200 km/h: 0.4 of that between peaks.
    let gap = (0.4 * 2.5 / p.speed.0 / h) as usize;
    let found = peaks(&pad, 0.5 * top, gap);
    let values: Vec<f64> = found.iter().map(|x| x.1).collect();
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    let spread = values.iter().map(|v| (v / mean - 1.0).abs()).fold(0.0, f64::max);
    println!("train of 4 cars at 200 km/h past a sensor: {} pad force peaks over {duration:.3} s ({wall:.1} s wall)", found.len());
    for (k, (i, v)) in found.iter().enumerate() {
        println!("  axle {:2}: t = {:.4} s, pad force {:.1} N ({:+.2} % of the mean)", k + 1, (*i + 1) as f64 * h, v, 100.0 * (v / mean - 1.0));
    }
    println!(
        "mean {mean:.1} N, largest deviation {:.2} %. Each peak is the axle over the sensor plus the share of its neighbours' \
         deflection basins: the other axle of its bogie 2.5 m away, and for the end axles of a car the next car's 4 m away \
         (24.5 m spacing - 20.5 m wheel span); the 15.5 m between a car's bogies is beyond the basin. Statically the two axles \
         of a bogie share alike; at speed the damped basin lags behind the load, so the trailing axle of each bogie, arriving \
         on rail its leading axle still deflects, peaks higher than the leading one (+0.3 to +0.5 % against -0.3 to -0.5 %), \
         and the train's first axle, with nothing ahead of it, lowest",
        100.0 * spread
    );
    assert_eq!(found.len(), 16);
    assert!(spread < 0.05, "spread {spread}");
}

/// The error of building a simulation of `p`, as text.
fn error_of(p: Params) -> String {
    match Simulation::new(p) {
        Ok(_) => panic!("an error expected"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn input_that_does_not_fit_the_vehicle_is_refused_by_name() {
    let mut p = full_car();
    p.vehicle.model = VehicleModel::Train;
    p.vehicle.cars = 9;
    let e = error_of(p);
    assert!(e.contains("vehicle.cars") && e.contains("1..=8"), "{e}");

    let mut p = full_car();
    p.vehicle.model = VehicleModel::Train;
    p.vehicle.car_spacing = 20.0;
    let e = error_of(p);
    assert!(e.contains("vehicle.car_spacing") && e.contains("20.5"), "{e}");

    let mut p = full_car();
    p.wheels[4].flats = vec![crf()];
    let e = error_of(p);
    assert!(e.contains("wheel[5].flat[1].type") && e.contains("4 wheels"), "{e}");

    // The default finite rail (9 m) is shorter than the car (20.5 m): no
    // start fits, and the error says what would.
    let mut p = full_car();
    p.track.kind = TrackKind::Finite;
    let e = error_of(p);
    assert!(e.contains("track.sleepers") && e.contains("20.5") && e.contains("track.kind = moving"), "{e}");
    // A rail long enough takes it, and a train, each started with its last
    // wheel two spans in (issue 27); a start that leaves a wheel off it is refused.
    let mut p = full_car();
    p.track.kind = TrackKind::Finite;
    p.track.sleepers = 239;
    assert!(p.validate().is_ok(), "{:?}", p.validate());
    p.vehicle.model = VehicleModel::Train;
    p.vehicle.cars = 2;
    assert!(p.validate().is_ok(), "{:?}", p.validate());
    p.vehicle.initial_position = Some(30.0);
    let e = error_of(p);
    assert!(e.contains("vehicle.initial_position") && e.contains("inside the rail"), "{e}");

    let mut p = full_car();
    p.vehicle.half_bogie_distance = 1.0;
    let e = error_of(p);
    assert!(e.contains("vehicle.half_bogie_distance"), "{e}");

    let mut sim = Simulation::new(full_car()).unwrap();
    let e = sim.set_rail_irregularity(4, 1e-4).unwrap_err().to_string();
    assert!(e.contains("wheel[5].rail_irregularity") && e.contains("4 wheels"), "{e}");
    println!("errors name the parameter, e.g.: {e}");
}

/// Issue 27: the full car on a finite track of 239 sleepers (144 m), the
/// window-free reference, runs, and the moving track (`track.window_margin
/// = 16`) gives its contact forces: a 1 mm CRF on wheel 1, 120 km/h for
/// 0.3 s (10 m, three and a half revolutions), the car started in the
/// rail's middle (front wheel at 82.5 m) so that every wheel stays over 50 m
/// from its ends; both runs meet the same sleepers at the same times.
/// Largest difference of any wheel's contact force, sampled at every
/// `solver.step`, over the run's peak (4.25 P_w): measured 2.0e-4, wheel 1
/// (bound 5e-3; each wheel over its own peak at most 4.2e-4).
#[test]
fn a_full_car_on_a_long_finite_track_agrees_with_the_moving_track() {
    let mut moving = full_car();
    moving.track.window_margin = 16.0;
    moving.wheels[0].flats = vec![crf()];
    moving.vehicle.initial_position = Some(82.5);
    let mut finite = moving.clone();
    finite.track.kind = TrackKind::Finite;
    finite.track.sleepers = 239;
    finite.observation_point = 72.0;
    let rail = finite.track.rail_length();
    let duration = 0.3;
    let travel = moving.speed.0 * duration;
    let rear = 82.5 - finite.wheel_offset(3);
    println!("finite rail {rail} m; the car from {rear:.2} to {:.2} m at the start, {:.2} to {:.2} m at the end", 82.5, rear + travel, 82.5 + travel);
    assert!(rear > 3.0 && 82.5 + travel < rail - 3.0, "the car keeps off the rail's ends");
    let (a, b) = (run(finite, duration), run(moving, duration));
    let peak = a.iter().flat_map(|o| o.wheels[..4].iter().map(|w| w.contact_force)).fold(0.0, f64::max);
    let load = full_car().vehicle.static_wheel_load(0);
    let mut worst: f64 = 0.0;
    for c in 0..4 {
        let own = a.iter().map(|o| o.wheels[c].contact_force).fold(0.0, f64::max);
        let difference = a.iter().zip(&b).map(|(x, y)| (x.wheels[c].contact_force - y.wheels[c].contact_force).abs()).fold(0.0, f64::max);
        println!(
            "wheel {}: peak {:.4} P_w on the finite track, {:.4} P_w on the moving one; largest difference {:.3e} of the run's peak ({:.3e} of its own)",
            c + 1,
            a.last().unwrap().wheels[c].peak_contact_force / load,
            b.last().unwrap().wheels[c].peak_contact_force / load,
            difference / peak,
            difference / own
        );
        worst = worst.max(difference / peak);
    }
    println!("full car, finite 239 sleepers against the moving track (margin 16 m): contact forces within {worst:.3e} of the peak {:.4} P_w", peak / load);
    assert!(peak > 2.0 * load, "the flat strikes: peak {:.3} P_w", peak / load);
    assert!(worst < 5e-3, "contact forces {worst:.3e} of the peak apart");
    // docs/validation.md §3.2 states 0.020 % (measured 2.002e-4); bound
    // 0.06 % (issue 34).
    assert!(worst < 6e-4, "contact forces {worst:.3e} of the peak apart");
}

#[test]
fn a_scenario_names_a_wheel_the_vehicle_does_not_have() {
    let base = "duration = 0.01\n[track]\nkind = \"moving\"\n[vehicle]\nmodel = \"full_car\"\n";
    let flat = "type = \"completely_rounded\"\ndepth = 1e-3\nposition = 0.5\n";
    let ok = wheeltrack::scenario::Scenario::from_toml_str(&format!("{base}[[wheel4.flats]]\n{flat}"), "four.toml");
    assert!(ok.is_ok(), "{:?}", ok.err());
    let e = wheeltrack::scenario::Scenario::from_toml_str(&format!("{base}[[wheel5.flats]]\n{flat}"), "five.toml").unwrap_err().to_string();
    println!("{e}");
    assert!(e.contains("five.toml") && e.contains("wheel[5].flat[1].type") && e.contains("4 wheels"), "{e}");
    let e = wheeltrack::scenario::Scenario::from_toml_str(&format!("{base}[[wheel33.flats]]\n{flat}"), "many.toml").unwrap_err().to_string();
    println!("{e}");
    assert!(e.contains("wheel33"), "{e}");
}

/// Issue 34: the full car's body frequencies against closed forms, with the
/// real pitch inertia `J_c = 0.70·M_c·l_c²` (the defaults). Undamped
/// suspensions (`c_1 = c_2 = 0`), at rest on the moving track; the body
/// displaced in bounce and pitch from equilibrium (its state entries found
/// by which outputs they move). With the wheels held (the track is ~100
/// times stiffer than the primary suspension) the symmetric motion is the
/// 2-DOF system (z_c, z_t1 = z_t2) and the antisymmetric one (β_c,
/// z_t1 = −z_t2), whose lower eigenfrequencies are the body's bounce and
/// pitch: f = sqrt(λ)/2π of [[2k₂/M_c, −2k₂/M_c], [−k₂/m_t, (k₂+2k₁)/m_t]] and
/// [[2k₂l_c²/J_c, −2k₂l_c/J_c], [−k₂l_c/m_t, (k₂+2k₁)/m_t]] (per unit of
/// the second coordinate). The frequencies from the zero crossings over 3 s:
/// bounce 0.8028 Hz against 0.8031 Hz (−0.04 %), pitch 0.9568 Hz against
/// 0.9569 Hz (−0.01 %; the track's compliance lowers them); bound 0.2 %.
/// Their ratio 1.1919 is sqrt(M_c l_c²/J_c) = 1.1926 within 0.06 % (bound
/// 0.3 %): a body of two point masses (J_c = M_c l_c²) would give 1.
#[test]
fn the_full_car_body_bounces_and_pitches_at_the_closed_form_frequencies() {
    let mut p = full_car();
    p.speed.0 = 0.0;
    p.vehicle.primary_damping = 0.0;
    p.vehicle.secondary_damping = 0.0;
    let v = p.vehicle.clone();
    let (m_c2, j_c, m_t, k_1, k_2, l_c) = (2.0 * v.body_mass, v.body_inertia, v.bogie_mass, v.primary_stiffness, v.secondary_stiffness, v.half_bogie_distance);
    assert!(j_c < 0.75 * m_c2 * l_c * l_c, "the real car: J_c = {j_c:e} < M_c l_c^2 = {:e}", m_c2 * l_c * l_c);
    // Lower eigenvalue of [[a, b], [c, d]].
    let lower = |a: f64, b: f64, c: f64, d: f64| ((a + d) - ((a - d).powi(2) + 4.0 * b * c).sqrt()) / 2.0;
    let hz = |lambda: f64| lambda.sqrt() / (2.0 * std::f64::consts::PI);
    let bounce = hz(lower(2.0 * k_2 / m_c2, -2.0 * k_2 / m_c2, -k_2 / m_t, (k_2 + 2.0 * k_1) / m_t));
    let pitch = hz(lower(2.0 * k_2 * l_c * l_c / j_c, -2.0 * k_2 * l_c / j_c, -k_2 * l_c / m_t, (k_2 + 2.0 * k_1) / m_t));
    let mut sim = Simulation::new(p).unwrap();
    let rest = sim.outputs();
    let snap = sim.snapshot();
    // The state entries of z_c and β_c: the ones that move the body's outputs.
    let entry = |read: &dyn Fn(&Outputs) -> f64| {
        (0..snap.state.len())
            .find(|&i| {
                let mut s = snap.clone();
                s.state[i] += 1e-3;
                let mut probe = Simulation::new(full_car_at_rest()).unwrap();
                probe.restore(&s).is_ok() && (read(&probe.outputs()) - read(&rest) - 1e-3).abs() < 1e-9
            })
            .expect("a state entry for it")
    };
    let (z_c, beta_c) = (entry(&|o| o.bodies[0].displacement), entry(&|o| o.bodies[0].pitch));
    let mut kicked = snap.clone();
    kicked.state[z_c] += 2e-3;
    kicked.state[beta_c] += 2e-4;
    sim.restore(&kicked).unwrap();
    let h = 1e-3;
    let (mut zs, mut betas) = (Vec::new(), Vec::new());
    for k in 1..=3000 {
        sim.step_to(k as f64 * h).unwrap();
        let o = sim.outputs();
        zs.push(o.bodies[0].displacement - rest.bodies[0].displacement);
        betas.push(o.bodies[0].pitch - rest.bodies[0].pitch);
    }
    // Frequency from the first and last upward zero crossings (linear interpolation).
    let frequency = |x: &[f64]| {
        let crossings: Vec<f64> = x.windows(2).enumerate().filter(|(_, w)| w[0] < 0.0 && w[1] >= 0.0).map(|(i, w)| (i as f64 + w[0] / (w[0] - w[1])) * h).collect();
        assert!(crossings.len() >= 2, "{} crossings", crossings.len());
        (crossings.len() - 1) as f64 / (crossings[crossings.len() - 1] - crossings[0])
    };
    let (f_bounce, f_pitch) = (frequency(&zs), frequency(&betas));
    println!(
        "body bounce {f_bounce:.4} Hz (closed form {bounce:.4} Hz, {:+.2} %), pitch {f_pitch:.4} Hz (closed form {pitch:.4} Hz, {:+.2} %); \
         ratio {:.4} against sqrt(M_c l_c^2/J_c) = {:.4}",
        100.0 * (f_bounce / bounce - 1.0),
        100.0 * (f_pitch / pitch - 1.0),
        f_pitch / f_bounce,
        (m_c2 * l_c * l_c / j_c).sqrt()
    );
    assert!((f_bounce / bounce - 1.0).abs() < 2e-3 && (f_pitch / pitch - 1.0).abs() < 2e-3);
    assert!((f_pitch / f_bounce / (m_c2 * l_c * l_c / j_c).sqrt() - 1.0).abs() < 3e-3);
}

fn full_car_at_rest() -> Params {
    let mut p = full_car();
    p.speed.0 = 0.0;
    p.vehicle.primary_damping = 0.0;
    p.vehicle.secondary_damping = 0.0;
    p
}

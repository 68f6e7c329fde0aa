//! One moving track window per group of bogies closer than the margin
//! (`track.window_per = "wheel_group"`, the default; model.md §2.2) against
//! one window for the whole vehicle (`"vehicle"`): the track is linear, so
//! the rail is the sum of the rails each group's loads deflect, and no
//! wheel stands within another group's margin. The two agree to the
//! window's own error, over three wheel revolutions, for the full car with
//! a flat and for a two-car train past a wayside sensor; snapshots of
//! several windows restore exactly; a snapshot with the wrong windows is
//! refused by name. Figures print under `--nocapture`.

use wheeltrack::outputs::Outputs;
use wheeltrack::params::{ContactModel, Flat, FlatShape, FlatType, SensorParams, TrackKind, VehicleModel, WindowPer};
use wheeltrack::{Driver, Params, Simulation};

mod common;
use common::travel::{outputs_over, relative_difference};

fn full_car(per: WindowPer) -> Params {
    let mut p = Params::default();
    p.track.kind = TrackKind::Moving;
    p.track.window_per = per;
    p.vehicle.model = VehicleModel::FullCar;
    p.contact.model = ContactModel::Winkler;
    p.speed.0 = 120.0 / 3.6;
    p
}

fn crf() -> Flat {
    Flat { kind: FlatType::CompletelyRounded, depth: 1e-3, length: Some(0.095), position: 30f64.to_radians(), shape: FlatShape::default() }
}


#[test]
fn windows_per_group_give_the_full_cars_contact_forces() {
    let mut bogie = full_car(WindowPer::WheelGroup);
    bogie.wheels[2].flats.push(crf());
    let mut vehicle = bogie.clone();
    vehicle.track.window_per = WindowPer::Vehicle;
    let (windows, sleepers) = (bogie.window_groups().len(), bogie.window_sleepers().unwrap());
    let (one, one_sleepers) = (vehicle.window_groups().len(), vehicle.window_sleepers().unwrap());
    assert_eq!((windows, one), (2, 1));
    // Three revolutions of the 0.46 m wheel.
    let (a, b) = (outputs_over(vehicle, 9.0), outputs_over(bogie, 9.0));
    let peak = a.iter().map(|o| o.wheels[2].contact_force).fold(0.0, f64::max);
    let load = a[0].wheels[0].contact_force;
    let mut worst: f64 = 0.0;
    for c in 0..4 {
        let d = relative_difference(&a, &b, |o| o.wheels[c].contact_force) * a.iter().map(|o| o.wheels[c].contact_force).fold(0.0, f64::max) / peak;
        println!("wheel {}: largest contact force difference {:.3e} of the flat's peak ({:.4} P_w)", c + 1, d, peak / load);
        worst = worst.max(d);
    }
    println!(
        "full car, 1 mm CRF on wheel 3, 120 km/h: {windows} windows of {sleepers} sleepers against {one} of {one_sleepers}: \
         contact forces within {:.3} % of the peak",
        100.0 * worst
    );
    // The window's own error against a long finite track is 0.30 % (model.md §2.1).
    assert!(worst < 5e-3, "per-bogie windows differ by {:.3e} of the peak", worst);
}

#[test]
fn windows_per_group_give_a_trains_sensor_signals() {
    let sensor = 60.0;
    let mut bogie = full_car(WindowPer::WheelGroup);
    bogie.vehicle.model = VehicleModel::Train;
    bogie.vehicle.cars = 2;
    bogie.sensors = vec![SensorParams { position: sensor }];
    bogie.wheels[5].flats.push(crf());
    let mut vehicle = bogie.clone();
    vehicle.track.window_per = WindowPer::Vehicle;
    // The front bogie, the two bogies at the joint (4.5 m apart), the rear bogie.
    assert_eq!(bogie.window_groups(), vec![0..2, 2..6, 6..8]);
    // From the start (the last wheel two spans in, the front one 46.2 m
    // on) until the last wheel is 1 m past the sensor.
    let last = bogie.wheel_offset(7);
    let start = bogie.vehicle.start_position(&bogie.track);
    let travel = sensor + 1.0 + last - start;
    let (a, b) = (outputs_over(vehicle, travel), outputs_over(bogie, travel));
    let covered: Vec<(&Outputs, &Outputs)> = a.iter().zip(&b).filter(|(x, y)| x.sensors[0].covered && y.sensors[0].covered).collect();
    let passing = |o: &Outputs| (0..8).any(|c| (o.wheels[c].position - sensor).abs() < 1.0);
    assert!(b.iter().filter(|o| passing(o)).all(|o| o.sensors[0].covered), "the windows cover the sensor while the wheels pass");
    let (ca, cb): (Vec<Outputs>, Vec<Outputs>) = covered.iter().map(|(x, y)| (**x, **y)).unzip();
    let pad = relative_difference(&ca, &cb, |o| o.sensors[0].railpad_force);
    let rail = relative_difference(&ca, &cb, |o| o.sensors[0].rail_displacement);
    let acceleration = relative_difference(&ca, &cb, |o| o.sensors[0].rail_acceleration);
    // Against the flat's impact peak: the groups leave out what reaches a
    // wheel from beyond the margin (the rear bogie, 15.5 m behind the flat,
    // misses the impact's wave through the rail).
    let peak = a.iter().map(|o| o.wheels[5].contact_force).fold(0.0, f64::max);
    let force = (0..8)
        .map(|c| a.iter().zip(&b).map(|(x, y)| (x.wheels[c].contact_force - y.wheels[c].contact_force).abs()).fold(0.0, f64::max) / peak)
        .fold(0.0, f64::max);
    println!(
        "train of 2 cars, 1 mm CRF on wheel 6 (peak {:.3} P_w), past a sensor at {sensor} m: 3 windows against 1; contact forces within {:.3} % of the peak, \
         sensor pad force {:.3} %, rail displacement {:.3} %, rail acceleration {:.3} % of their peaks",
        peak / a[0].wheels[0].contact_force,
        100.0 * force,
        100.0 * pad,
        100.0 * rail,
        100.0 * acceleration
    );
    assert!(force < 5e-3, "contact forces differ by {force:.3e} of the peak");
    assert!(pad < 1e-2 && rail < 1e-2, "sensor signals differ by {pad:.3e} (pad), {rail:.3e} (rail)");
    // As for one window against a long finite track (tests/moving_track.rs).
    assert!(acceleration < 3e-2, "sensor rail acceleration differs by {acceleration:.3e}");
}

#[test]
fn several_windows_restore_exactly_and_a_wrong_snapshot_is_refused() {
    let mut p = full_car(WindowPer::WheelGroup);
    p.wheels[0].flats.push(crf());
    let mut sim = Simulation::new(p).unwrap();
    sim.step_to(0.1).unwrap();
    let snap = sim.snapshot();
    assert_eq!(snap.window_origins.len(), 2);
    assert!(snap.window_origins[0] > snap.window_origins[1], "the front bogie's window is ahead: {:?}", snap.window_origins);
    sim.step_to(0.3).unwrap();
    let first = sim.outputs();
    sim.restore(&snap).unwrap();
    sim.step_to(0.3).unwrap();
    let again = sim.outputs();
    for c in 0..4 {
        assert_eq!(first.wheels[c].contact_force.to_bits(), again.wheels[c].contact_force.to_bits(), "wheel {}", c + 1);
    }
    let mut wrong = snap.clone();
    wrong.window_origins.pop();
    let e = sim.restore(&wrong).unwrap_err().to_string();
    assert!(e.contains("snapshot.window_origins") && e.contains("one per window"), "{e}");
    let mut moved = snap.clone();
    moved.window_origins[1] += 1;
    let e = sim.restore(&moved).unwrap_err().to_string();
    assert!(e.contains("snapshot.window_origins[2]"), "{e}");
    assert_eq!(sim.outputs().wheels[0].contact_force.to_bits(), again.wheels[0].contact_force.to_bits(), "a refused snapshot changes nothing");
}

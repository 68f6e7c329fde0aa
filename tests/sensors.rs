//! Wayside sensors (`[[sensors]]`, `sensor[k].*`): a sensor at the
//! observation point agrees with the observation outputs, its rail
//! acceleration is the second derivative of its rail displacement (the
//! full modal acceleration, also under the exponential integrator and the
//! exact linear stepper), a sensor off the rail reports 0 and not covered,
//! and bad sensor input is refused naming the parameter.

use wheeltrack::outputs::{sensor_output_variables, Outputs};
use wheeltrack::params::{IntegrationMethod, SensorParams};
use wheeltrack::scenario::Scenario;
use wheeltrack::{Driver, Error, Params, Simulation};

fn sensors(positions: &[f64]) -> Vec<SensorParams> {
    positions.iter().map(|&position| SensorParams { position }).collect()
}

fn default_params() -> Params {
    Scenario::default_scenario().params
}

/// Outputs every `sample` seconds from `sample` to `duration`.
fn run(params: Params, duration: f64, sample: f64) -> Vec<Outputs> {
    let mut sim = Simulation::new(params).unwrap();
    let n = (duration / sample).round() as usize;
    (1..=n)
        .map(|k| {
            sim.step_to(k as f64 * sample).unwrap();
            sim.outputs()
        })
        .collect()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}

#[test]
fn a_sensor_at_the_observation_point_reports_the_observed_outputs() {
    let mut p = default_params();
    let x_obs = p.observation_point;
    assert_eq!(x_obs, 4.8);
    p.sensors = sensors(&[x_obs]);
    let duration = Scenario::default_scenario().duration;
    let history = run(p, duration, 1e-4);
    assert_eq!(history.len(), 1200);
    let mut peak_force = 0.0f64;
    for o in &history {
        let s = o.sensors[0];
        assert!(s.covered);
        assert!(close(s.rail_displacement, o.rail_observed_displacement, 1e-12), "t = {}: {} vs {}", o.time, s.rail_displacement, o.rail_observed_displacement);
        assert!(close(s.railpad_force, o.railpad_observed_force, 1e-12), "t = {}: {} vs {}", o.time, s.railpad_force, o.railpad_observed_force);
        assert!(s.rail_acceleration.is_finite());
        assert_eq!(o.sensor_count, 1);
        assert_eq!(o.sensors[1], Default::default());
        peak_force = peak_force.max(s.railpad_force);
    }
    eprintln!("peak sensor pad force {peak_force:.0} N");
    // The wheels pass the sensor: its pad carries a good share of a wheel load.
    assert!(peak_force > 30e3, "{peak_force}");
}

/// The largest deviation of the sensors' rail acceleration from the central
/// second difference of their rail displacement sampled every 1e-5 s, over
/// each sensor's acceleration peak, for samples in `window` (s; after the
/// start's high-frequency transient, which the second difference cannot resolve).
fn acceleration_mismatch(mut p: Params, positions: &[f64], duration: f64, window: (f64, f64)) -> f64 {
    // The second difference's own error, h²/12·z'''', dominates: measured
    // 3.3e-2, 8.3e-3, 2.1e-3 (moving force) and 2.3e-2, 6.2e-3, 1.6e-3 (half
    // car) at h = 2e-5, 1e-5, 5e-6 s, a factor 4 per halving: the sensor's
    // acceleration is the exact one to the resolution of the difference.
    const H: f64 = 1e-5;
    p.sensors = sensors(positions);
    let history = run(p, duration, H);
    let (mut worst, mut at) = (0.0f64, 0.0);
    for (k, x) in positions.iter().enumerate() {
        let peak = history.iter().fold(0.0f64, |m, o| m.max(o.sensors[k].rail_acceleration.abs()));
        eprintln!("sensor at {x} m: acceleration peak {peak:.3} m/s2");
        assert!(peak > 0.0);
        for w in history.windows(3) {
            if w[1].time < window.0 || w[1].time > window.1 {
                continue;
            }
            let z = |i: usize| w[i].sensors[k].rail_displacement;
            let fd = (z(2) - 2.0 * z(1) + z(0)) / (H * H);
            let e = (fd - w[1].sensors[k].rail_acceleration).abs() / peak;
            if e > worst {
                worst = e;
                at = w[1].time;
            }
        }
    }
    eprintln!("largest mismatch at t = {at} s");
    worst
}

#[test]
fn the_rail_acceleration_is_the_second_derivative_of_the_displacement_half_car() {
    // Round wheels, exponential RK4 (the half car's auto method): the first
    // stage lacks the modes' own stiffness and damping, which the sensor adds back.
    let mut p = default_params();
    p.wheels = Default::default();
    assert_eq!(p.integration_method(), IntegrationMethod::ExponentialRk4);
    let worst = acceleration_mismatch(p.clone(), &[4.8, 5.1], 0.05, (0.005, 0.049));
    eprintln!("largest |finite difference - rail_acceleration| / peak: {worst:.2e}");
    // Without the added stiffness and damping the mismatch is 1.0 (checked).
    assert!(worst < 0.01, "{worst}");
    // Classical RK4 (its first stage is the full right-hand side), at 1e-5 s.
    p.solver.method = IntegrationMethod::Rk4;
    p.solver.step = 1e-5;
    let worst = acceleration_mismatch(p, &[4.8, 5.1], 0.05, (0.005, 0.049));
    eprintln!("classical RK4: largest |finite difference - rail_acceleration| / peak: {worst:.2e}");
    assert!(worst < 0.01, "{worst}");
}

#[test]
fn the_rail_acceleration_is_the_second_derivative_of_the_displacement_moving_force() {
    let mut p = Params::moving_force();
    p.vehicle.initial_position = Some(3.0);
    assert_eq!(p.integration_method(), IntegrationMethod::ExactLinear);
    let worst = acceleration_mismatch(p, &[4.8, 5.1], 0.05, (0.005, 0.049));
    eprintln!("largest |finite difference - rail_acceleration| / peak: {worst:.2e}");
    assert!(worst < 0.01, "{worst}");
}

#[test]
fn a_sensor_off_the_rail_reports_zero_and_not_covered() {
    let mut p = default_params();
    let length = p.track.rail_length();
    p.sensors = sensors(&[-1.0, 0.0, length, 40.0, 4.8]);
    for o in run(p, 0.01, 1e-3) {
        assert_eq!(o.sensor_count, 5);
        for s in &o.sensors[..4] {
            assert_eq!(*s, Default::default());
            assert!(!s.covered);
        }
        assert!(o.sensors[4].covered && o.sensors[4].railpad_force > 0.0);
    }
}

fn refused(p: Params, name: &str, value: &str) {
    match Simulation::new(p) {
        Err(Error::InvalidParameter { name: n, value: v, .. }) => assert_eq!((n.as_str(), v.as_str()), (name, value)),
        other => panic!("{other:?}"),
    }
}

#[test]
fn seventeen_sensors_or_a_position_that_is_not_finite_are_refused() {
    let mut p = default_params();
    p.sensors = sensors(&[4.8; 17]);
    refused(p, "sensors", "17 sensors");
    let mut p = default_params();
    p.sensors = sensors(&[4.8; 16]);
    assert!(Simulation::new(p).is_ok());
    for x in [f64::NAN, f64::INFINITY] {
        let mut p = default_params();
        p.sensors = sensors(&[4.8, x]);
        refused(p, "sensors[2].position", &x.to_string());
    }
    let mut p = Params::moving_force();
    p.sensors = sensors(&[f64::NEG_INFINITY]);
    refused(p, "sensors[1].position", "-inf");
}

#[test]
fn scenario_files_refuse_bad_sensors_with_the_line() {
    let many: String = (0..17).map(|k| format!("[[sensors]]\nposition = {}\n", k as f64)).collect();
    let text = format!("duration = 0.01\n{many}");
    let m = Scenario::from_toml_str(&text, "study.toml").unwrap_err().to_string();
    // The 17th `[[sensors]]` header is on line 2 + 2·16.
    assert!(m.contains("line 34: invalid parameter sensors = 17 sensors") && m.contains("at most 16"), "{m}");
    let text = "duration = 0.01\n[[sensors]]\nposition = 4.8\n[[sensors]]\nposition = nan\n";
    let m = Scenario::from_toml_str(text, "study.toml").unwrap_err().to_string();
    assert!(m.contains("line 5: invalid parameter sensors[2].position = NaN") && m.contains("in [-10000000, 10000000] m"), "{m}");
    let s = Scenario::from_toml_str("duration = 0.01\n[[sensors]]\nposition = 4.8\n[[sensors]]\nposition = 40\n", "study.toml").unwrap();
    assert_eq!(s.params.sensors, sensors(&[4.8, 40.0]));
}

#[test]
fn csv_columns_exist_only_for_the_defined_sensors() {
    let plain = Scenario::from_toml_str("duration = 0.01\n", "a.toml").unwrap();
    let wheels = plain.params.vehicle.wheel_count();
    let before = plain.csv_columns(wheels).unwrap();
    assert!(before.iter().all(|c| !c.name.starts_with("sensor")));
    assert_eq!(before.len(), wheeltrack::report::csv::columns(wheels).len());
    let two = Scenario::from_toml_str("duration = 0.01\n[[sensors]]\nposition = 4.8\n[[sensors]]\nposition = 6\n", "b.toml").unwrap();
    let names: Vec<&str> = two.csv_columns(wheels).unwrap().iter().map(|c| c.name).collect();
    // The sensors' columns come after the vehicle's and the track's, before
    // the accelerations and the wheels' velocities (added later), and
    // their gap states after those (added last, issue 32).
    let accelerations = before.iter().filter(|c| c.name.ends_with(".acceleration")).count();
    assert_eq!(accelerations, 4, "the half car's wheels, bogie and body");
    let velocities = before.iter().filter(|c| c.name.ends_with(".velocity")).count();
    assert_eq!(velocities, 2, "the half car's wheels");
    let (vehicle, last) = before.split_at(before.len() - accelerations - velocities);
    let expected: Vec<&str> =
        vehicle.iter().map(|c| c.name).chain(sensor_output_variables(2).map(|v| v.name)).chain(last.iter().map(|c| c.name)).chain(["sensor[1].gap_closed", "sensor[2].gap_closed"]).collect();
    assert_eq!(names, expected);
    assert_eq!(
        &names[names.len() - last.len() - 10..names.len() - last.len() - 2],
        [
            "sensor[1].rail_displacement",
            "sensor[1].rail_acceleration",
            "sensor[1].railpad_force",
            "sensor[1].covered",
            "sensor[2].rail_displacement",
            "sensor[2].rail_acceleration",
            "sensor[2].railpad_force",
            "sensor[2].covered",
        ]
    );
    // `[output] variables` can pick them, but only for defined sensors.
    let picked = Scenario::from_toml_str(
        "duration = 0.01\n[[sensors]]\nposition = 4.8\n[output]\nvariables = [\"sensor[*].railpad_force\"]\n",
        "c.toml",
    )
    .unwrap();
    let names: Vec<&str> = picked.csv_columns(wheels).unwrap().iter().map(|c| c.name).collect();
    assert_eq!(names, ["sensor[1].railpad_force"]);
    let e = Scenario::from_toml_str("duration = 0.01\n[output]\nvariables = [\"sensor[1].*\"]\n", "d.toml").unwrap_err().to_string();
    assert!(e.contains("sensor[1].*"), "{e}");
}

/// Issue 27.7: a sensor the track never covers is accepted but warned about,
/// from one place (`sensor_coverage::warnings`) for the CLI and the FMU:
/// the finite track covers (0, L); on the moving track a sensor behind the
/// vehicle's last wheel at the start is never passed.
#[test]
fn sensors_the_track_never_covers_are_warned_about() {
    use wheeltrack::sensor_coverage::{fmi_name, scenario_name, warnings};
    let mut p = default_params();
    let length = p.track.rail_length();
    assert_eq!(length, 9.0);
    p.sensors = sensors(&[-1.0, 0.0, 4.8, 8.99, 9.0, 12.0]);
    let w = warnings(&p, scenario_name);
    assert_eq!(w.len(), 4, "{w:#?}");
    for (line, (k, x)) in w.iter().zip([(1, "-1"), (2, "0"), (5, "9"), (6, "12")]) {
        assert_eq!(line, &format!("sensors[{k}].position = {x} m is off the finite track (0, L = 9 m): it reads 0 for the whole run"));
    }
    assert!(warnings(&p, fmi_name)[3].starts_with("sensor[6].position = 12 m"));
    // What the warning says: it reads 0 and is not covered all run.
    p.sensors = sensors(&[12.0]);
    assert!(run(p, 0.01, 1e-3).iter().all(|o| !o.sensors[0].covered && o.sensors[0].rail_displacement == 0.0));
    // The moving track: the half car's rear wheel starts 2 l_t behind the front one.
    let mut p = default_params();
    p.track.kind = wheeltrack::params::TrackKind::Moving;
    p.vehicle.initial_position = Some(50.0);
    let rear = 50.0 - p.vehicle.wheel_offset(1);
    p.sensors = sensors(&[rear - 0.5, rear + 0.5, 400.0]);
    let w = warnings(&p, scenario_name);
    assert_eq!(w.len(), 1, "{w:#?}");
    assert!(w[0].starts_with(&format!("sensors[1].position = {} m is behind the vehicle's last wheel at the start (x = {rear} m)", rear - 0.5)), "{}", w[0]);
    // Ahead of it (even far ahead) no warning: the run may reach it.
    p.sensors = sensors(&[rear + 0.5, 400.0]);
    assert!(warnings(&p, scenario_name).is_empty());
}

/// The CLI prints the warning on stderr and runs.
#[test]
fn simulate_warns_of_a_sensor_off_the_track_and_runs() {
    let dir = std::env::temp_dir().join(format!("wheeltrack-sensor-warning-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("off.toml"), "duration = 0.002\n[[sensors]]\nposition = 4.8\n[[sensors]]\nposition = 10.5\n").unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_wheeltrack"))
        .arg("simulate")
        .arg(dir.join("off.toml"))
        .arg("--out")
        .arg(dir.join("out"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let stderr = String::from_utf8_lossy(&o.stderr);
    let warnings: Vec<&str> = stderr.lines().filter(|l| l.starts_with("warning: ")).collect();
    assert_eq!(warnings.len(), 1, "{stderr}");
    assert!(warnings[0].contains("off.toml: sensors[2].position = 10.5 m is off the finite track (0, L = 9 m)"), "{stderr}");
    assert!(dir.join("out/off.csv").exists());
}

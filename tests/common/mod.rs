//! Helpers shared by the integration tests (each test uses some of them).
#![allow(dead_code)]

pub mod travel;

use wheeltrack::{output_variables, Driver, Simulation};

/// Every output column (in `output_variables()` order) at every `sample`
/// seconds up to `duration`.
pub fn history(mut sim: Simulation, duration: f64, sample: f64) -> Vec<Vec<f64>> {
    let n = (duration / sample).round() as usize;
    (1..=n)
        .map(|k| {
            sim.step_to(k as f64 * sample).unwrap();
            let o = sim.outputs();
            output_variables().map(|v| (v.read)(&o)).collect()
        })
        .collect()
}

/// Largest difference over all samples, relative to the column's peak, and
/// its column (flags are left out).
pub fn worst_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> (f64, &'static str) {
    let names: Vec<_> = output_variables().map(|v| (v.name, v.boolean)).collect();
    let mut worst = (0.0f64, "");
    for (col, &(name, boolean)) in names.iter().enumerate() {
        if boolean {
            continue;
        }
        let scale = b.iter().fold(0.0f64, |m, row| m.max(row[col].abs())).max(1e-30);
        for (x, y) in a.iter().zip(b) {
            let e = (x[col] - y[col]).abs() / scale;
            if e > worst.0 {
                worst = (e, name);
            }
        }
    }
    worst
}

/// Index of output `name` in a [`history`] row.
pub fn column(name: &str) -> usize {
    output_variables().position(|v| v.name == name).unwrap()
}

/// The shipped scenario files (`scenarios/*.toml`), sorted.
pub fn shipped_scenarios() -> Vec<std::path::PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/scenarios"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// `f` of every item, in their order, computed on `threads` threads that
/// take the next item as they finish one (issue 34: independent runs of a
/// slow test on the 2 cores of CI). A panic in `f` is raised again here,
/// with its message, once every thread has stopped.
pub fn in_parallel<T: Send, R: Send>(items: Vec<T>, threads: usize, f: impl Fn(T) -> R + Sync) -> Vec<R> {
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::Mutex;
    let count = items.len();
    let items: Vec<Mutex<Option<T>>> = items.into_iter().map(|t| Mutex::new(Some(t))).collect();
    let results: Vec<Mutex<Option<R>>> = (0..count).map(|_| Mutex::new(None)).collect();
    let next = AtomicUsize::new(0);
    std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads.clamp(1, count.max(1)))
            .map(|_| {
                scope.spawn(|| loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    if i >= count {
                        break;
                    }
                    let item = items[i].lock().unwrap().take().unwrap();
                    let result = f(item);
                    *results[i].lock().unwrap() = Some(result);
                })
            })
            .collect();
        let panics: Vec<_> = workers.into_iter().filter_map(|w| w.join().err()).collect();
        if let Some(panic) = panics.into_iter().next() {
            std::panic::resume_unwind(panic);
        }
    });
    results.into_iter().map(|r| r.into_inner().unwrap().unwrap()).collect()
}

/// One bare wheelset with the half car's static share of the sprung mass
/// above it as a constant suspension force, Hertz contact, 120 km/h,
/// starting at 3 m with the paper's 1 mm deep, 95 mm long CRF (case 6),
/// which reaches the rail at mid-span x = 4.5 m (7.5 spans) after 1.5 m,
/// once in the run: the configuration the FE rail's wheel takes (model.md §9).
pub fn wheelset_on_crf(beam: wheeltrack::params::RailBeam) -> wheeltrack::Params {
    use wheeltrack::params::{ContactModel, Flat, FlatShape, FlatType, Speed, VehicleModel, GRAVITY};
    let mut p = wheeltrack::Params::default();
    p.track.rail_beam = beam;
    p.vehicle.model = VehicleModel::Wheelsets;
    p.vehicle.wheelsets = 1;
    p.vehicle.suspension_force[0] = 0.5 * (p.vehicle.body_mass + p.vehicle.bogie_mass) * GRAVITY;
    p.vehicle.initial_position = Some(3.0);
    p.contact.model = ContactModel::Hertz;
    p.speed = Speed(120.0 / 3.6);
    let impact_after = 1.5;
    p.wheels[0].flats = vec![Flat { kind: FlatType::CompletelyRounded, depth: 1e-3, length: Some(0.095), position: impact_after / p.vehicle.wheel_radius, shape: FlatShape::Paper }];
    p
}

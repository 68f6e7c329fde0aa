//! Per-run, per-wheel summary of a time history: peak force ratio and where
//! it occurred, contact losses (count and total duration) and the peak rail
//! displacement under the wheel.
//!
//! The peak is the model's own (`wheel[i].peak_*`: the maximum of the
//! integrated solution, located inside the steps, [`crate::step_control`]);
//! the rest is taken from the output samples (every `output_step`): the
//! start and end of a contact loss are placed by linear interpolation of the
//! penetration between the samples around its sign change; the peak axle-box
//! acceleration is the largest `|wheel[i].acceleration|` of the samples.
//!
//! The impacts of a run ([`crate::impacts`], found by the model inside the
//! steps) follow as a second table ([`impact_table`]): per run and wheel
//! their number and the smallest, mean and largest peak, then the list
//! itself, indented, up to [`IMPACTS_LISTED`] rows per run and wheel.

use crate::impacts::{Impact, ImpactStatistics};
use crate::outputs::Outputs;
use std::fmt::Write as _;

/// Summary of one wheel over one run.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelSummary {
    /// Wheel number, 1-based.
    pub wheel: usize,
    /// Largest force ratio `F_c / P_w` of the integrated solution.
    pub peak_force_ratio: f64,
    /// Time of the peak, s.
    pub peak_time: f64,
    /// Distance travelled at the peak, m.
    pub peak_distance: f64,
    /// Position of the wheel on the rail at the peak, m.
    pub peak_position: f64,
    /// Number of contact losses.
    pub contact_losses: usize,
    /// Total time out of contact, s.
    pub loss_duration: f64,
    /// Largest rail displacement under the wheel (downward positive), m.
    pub peak_rail_displacement: f64,
    /// Largest magnitude of the wheel's (axle box) acceleration
    /// `wheel[i].acceleration` over the output samples, m/s².
    pub peak_acceleration: f64,
    /// Contact force of the first sample (at t = 0: the static load the
    /// static equilibrium found), N.
    pub static_load: f64,
}

/// Accumulates a [`WheelSummary`] sample by sample.
#[derive(Debug, Clone)]
pub struct WheelTracker {
    summary: WheelSummary,
    previous: Option<(f64, f64, bool)>,
    loss_start: Option<f64>,
}

impl WheelTracker {
    /// A tracker of wheel `wheel` (1-based).
    pub fn new(wheel: usize) -> Self {
        WheelTracker {
            summary: WheelSummary {
                wheel,
                peak_force_ratio: f64::NEG_INFINITY,
                peak_time: 0.0,
                peak_distance: 0.0,
                peak_position: 0.0,
                contact_losses: 0,
                loss_duration: 0.0,
                peak_rail_displacement: f64::NEG_INFINITY,
                peak_acceleration: 0.0,
                static_load: f64::NAN,
            },
            previous: None,
            loss_start: None,
        }
    }

    /// Takes the sample `o` at time `t`.
    pub fn sample(&mut self, t: f64, o: &Outputs) {
        let w = &o.wheels[self.summary.wheel - 1];
        let s = &mut self.summary;
        if self.previous.is_none() {
            s.static_load = w.contact_force;
        }
        if w.peak_force_ratio > s.peak_force_ratio {
            s.peak_force_ratio = w.peak_force_ratio;
            s.peak_time = w.peak_time;
            s.peak_distance = o.distance - (w.position - w.peak_position);
            s.peak_position = w.peak_position;
        }
        s.peak_rail_displacement = s.peak_rail_displacement.max(w.rail_displacement);
        s.peak_acceleration = s.peak_acceleration.max(w.acceleration.abs());
        match self.previous {
            None if !w.in_contact => {
                s.contact_losses += 1;
                self.loss_start = Some(t);
            }
            Some((t0, p0, was)) if was != w.in_contact => {
                let crossing = zero_crossing(t0, p0, t, w.penetration);
                if was {
                    s.contact_losses += 1;
                    self.loss_start = Some(crossing);
                } else if let Some(start) = self.loss_start.take() {
                    s.loss_duration += crossing - start;
                }
            }
            _ => {}
        }
        self.previous = Some((t, w.penetration, w.in_contact));
    }

    /// The summary; a loss still open at the end counts up to the last sample.
    pub fn finish(mut self) -> WheelSummary {
        if let (Some(start), Some((t, _, _))) = (self.loss_start.take(), self.previous) {
            self.summary.loss_duration += t - start;
        }
        self.summary
    }
}

/// Where the penetration crosses zero between `(t0, p0)` and `(t1, p1)`.
fn zero_crossing(t0: f64, p0: f64, t1: f64, p1: f64) -> f64 {
    let denominator = p0 - p1;
    let fraction = if denominator != 0.0 && denominator.is_finite() { (p0 / denominator).clamp(0.0, 1.0) } else { 0.5 };
    t0 + fraction * (t1 - t0)
}

/// A plain-text table of the summaries of several runs, one row per run and wheel.
pub fn table(rows: &[(String, Vec<WheelSummary>)]) -> String {
    let label_width = rows.iter().map(|(l, _)| l.chars().count()).max().unwrap_or(0).max(3);
    let mut out = String::new();
    for (label, wheels) in rows {
        if wheels.len() > 2 {
            // Whole vehicles: every wheel's static load, which the static
            // equilibrium gives each wheel (model.md §6).
            let loads: Vec<String> = wheels.iter().map(|w| format!("{:.4}", w.static_load * 1e-3)).collect();
            let _ = writeln!(out, "{label}: static wheel loads at t = 0 (kN), wheel 1 first: {}", loads.join(" "));
        }
    }
    let _ = writeln!(
        out,
        "{:<label_width$}  {:>5}  {:>9}  {:>8}  {:>8}  {:>8}  {:>6}  {:>9}  {:>12}",
        "run", "wheel", "peak F/Pw", "at t (s)", "at s (m)", "at x (m)", "losses", "lost (ms)", "max z_r (mm)"
    );
    for (label, wheels) in rows {
        for w in wheels {
            let pad = label_width - label.chars().count();
            let _ = writeln!(
                out,
                "{label}{:pad$}  {:>5}  {:>9.4}  {:>8.5}  {:>8.4}  {:>8.4}  {:>6}  {:>9.3}  {:>12.4}",
                "",
                w.wheel,
                w.peak_force_ratio,
                w.peak_time,
                w.peak_distance,
                w.peak_position,
                w.contact_losses,
                w.loss_duration * 1e3,
                w.peak_rail_displacement * 1e3,
            );
        }
    }
    out
}

/// Impacts listed one by one per run and wheel in the summary; the rest
/// are counted (all of them are in the impacts file).
pub const IMPACTS_LISTED: usize = 20;

/// The impacts of one run for [`impact_table`].
#[derive(Debug, Clone)]
pub struct RunImpacts<'a> {
    /// The run's label.
    pub label: &'a str,
    /// Its wheels.
    pub wheels: usize,
    /// Its impacts, in the order found.
    pub impacts: &'a [Impact],
    /// The impacts file's name.
    pub file: String,
}

/// The impacts of several runs: a heading naming the threshold (and
/// nothing else when there are none), one row per run and wheel (count, smallest, mean and largest peak `F/P_w`), then
/// each run and wheel's impacts by time, indented, at most `listed` of them
/// (saying how many more the file holds).
pub fn impact_table(runs: &[RunImpacts], threshold: f64, listed: usize) -> String {
    let label_width = runs.iter().map(|r| r.label.chars().count()).max().unwrap_or(0).max(3);
    let mut out = String::new();
    if runs.iter().all(|r| r.impacts.is_empty()) {
        let _ = writeln!(out, "impacts: no passage of a defect reaches {threshold} P_w (model.md §8.1)");
        return out;
    }
    let _ = writeln!(out, "impacts: the peak of each passage of a defect reaching {threshold} P_w (model.md §8.1)");
    let _ = writeln!(out, "{:<label_width$}  {:>5}  {:>7}  {:>8}  {:>9}  {:>8}", "run", "wheel", "impacts", "min F/Pw", "mean F/Pw", "max F/Pw");
    for r in runs {
        for wheel in 1..=r.wheels {
            let pad = label_width - r.label.chars().count();
            // The same statistics as the sweep table's and the FMU's `wheel[i].impact_*`.
            let stats = ImpactStatistics::of(r.impacts.iter().filter(|i| i.wheel == wheel).map(|i| i.peak_force_ratio));
            match (stats.min(), stats.mean(), stats.max()) {
                (Some(min), Some(mean), Some(max)) => {
                    let count = stats.count;
                    let _ = writeln!(out, "{}{:pad$}  {wheel:>5}  {count:>7}  {min:>8.4}  {mean:>9.4}  {max:>8.4}", r.label, "");
                }
                _ => {
                    let _ = writeln!(out, "{}{:pad$}  {wheel:>5}  {:>7}  {:>8}  {:>9}  {:>8}", r.label, "", 0, "-", "-", "-");
                }
            }
        }
    }
    let mut header = false;
    for r in runs {
        for wheel in 1..=r.wheels {
            let mut list: Vec<&Impact> = r.impacts.iter().filter(|i| i.wheel == wheel).collect();
            if list.is_empty() {
                continue;
            }
            list.sort_by(|a, b| a.time.total_cmp(&b.time));
            if !header {
                let _ = writeln!(
                    out,
                    "  {:<label_width$}  {:>5}  {:>8}  {:>8}  {:>8}  {:>5}  {:>8}  {:>9}",
                    "run", "wheel", "t (s)", "s (m)", "x (m)", "bay", "F/Pw", "lost (ms)"
                );
                header = true;
            }
            let pad = label_width - r.label.chars().count();
            for i in list.iter().take(listed) {
                let _ = writeln!(
                    out,
                    "  {}{:pad$}  {wheel:>5}  {:>8.5}  {:>8.4}  {:>8.4}  {:>5.3}  {:>8.4}  {:>9.3}",
                    r.label,
                    "",
                    i.time,
                    i.distance,
                    i.position,
                    i.bay_fraction,
                    i.peak_force_ratio,
                    i.loss_duration * 1e3
                );
            }
            if list.len() > listed {
                let _ = writeln!(out, "  {}{:pad$}  {wheel:>5}  … and {} more in {}", r.label, "", list.len() - listed, r.file);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::outputs::{WheelOutputs, MAX_WHEELS};

    fn sample(t: f64, ratio: f64, penetration: f64) -> Outputs {
        let w = WheelOutputs {
            force_ratio: ratio,
            peak_force_ratio: ratio,
            peak_time: t,
            peak_position: 3.7 + 10.0 * t,
            penetration,
            in_contact: penetration > 0.0,
            position: 3.7 + 10.0 * t,
            rail_displacement: 1e-3 * ratio,
            ..WheelOutputs::default()
        };
        Outputs {
            time: t,
            distance: 10.0 * t,
            wheel_count: 1,
            wheels: [w; MAX_WHEELS],
            rail_observed_displacement: 0.0,
            sleeper_observed_displacement: 0.0,
            railpad_observed_force: 0.0,
            bogies: Default::default(),
            bodies: Default::default(),
            sensor_count: 0,
            sensors: Default::default(),
        }
    }

    #[test]
    fn losses_are_counted_and_timed_by_interpolation() {
        // Penetration 1, -1, -1, 1, 1, -3, 1 at t = 0..6: losses start at 0.5 and
        // 4.25 and end at 2.5 and 5.75, so two losses lasting 2 + 1.5 = 3.5.
        let pens = [1.0, -1.0, -1.0, 1.0, 1.0, -3.0, 1.0];
        let ratios = [1.0, 0.0, 0.0, 2.5, 1.2, 0.0, 0.8];
        let mut tr = WheelTracker::new(1);
        for (k, (&p, &r)) in pens.iter().zip(&ratios).enumerate() {
            tr.sample(k as f64, &sample(k as f64, r, p));
        }
        let s = tr.finish();
        assert_eq!(s.contact_losses, 2);
        assert!((s.loss_duration - 3.5).abs() < 1e-12, "{}", s.loss_duration);
        assert_eq!(s.peak_force_ratio, 2.5);
        assert_eq!(s.peak_time, 3.0);
        assert_eq!(s.peak_distance, 30.0);
        assert_eq!(s.peak_position, 33.7);
        assert!((s.peak_rail_displacement - 2.5e-3).abs() < 1e-15);
    }

    #[test]
    fn the_impact_table_counts_and_cuts_long_lists() {
        let impact = |k: usize, wheel: usize| Impact {
            number: k as u64,
            wheel,
            time: 0.01 * k as f64,
            distance: 0.3 * k as f64,
            position: 3.7 + 0.3 * k as f64,
            bay_fraction: 0.25,
            peak_force: 1e5,
            peak_force_ratio: 2.0 + k as f64,
            loss_duration: 1e-3,
        };
        let impacts: Vec<Impact> = (0..5).map(|k| impact(k, 1)).collect();
        let runs = [RunImpacts { label: "base", wheels: 2, impacts: &impacts, file: "x-impacts.csv".into() }];
        let text = impact_table(&runs, 1.5, 3);
        eprintln!("{text}");
        let lines: Vec<&str> = text.lines().collect();
        assert!(lines[0].contains("1.5 P_w"));
        assert_eq!(lines[2], "base      1        5    2.0000     4.0000    6.0000");
        assert_eq!(lines[3], "base      2        0         -          -         -");
        assert_eq!(lines.len(), 4 + 1 + 3 + 1);
        assert!(lines[8].ends_with("… and 2 more in x-impacts.csv"), "{}", lines[8]);
        let none = [RunImpacts { label: "base", wheels: 2, impacts: &[], file: String::new() }];
        assert_eq!(impact_table(&none, 1.5, 3), "impacts: no passage of a defect reaches 1.5 P_w (model.md §8.1)\n");
    }

    #[test]
    fn a_loss_open_at_the_end_counts_to_the_last_sample() {
        let mut tr = WheelTracker::new(1);
        for (k, p) in [-1.0, -1.0, 1.0, 1.0, -1.0, -1.0].into_iter().enumerate() {
            tr.sample(k as f64, &sample(k as f64, 1.0, p));
        }
        let s = tr.finish();
        // From the start to 1.5, and from 3.5 to the end at 5.
        assert_eq!(s.contact_losses, 2);
        assert!((s.loss_duration - 3.0).abs() < 1e-12);
    }
}

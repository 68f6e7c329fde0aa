//! The track's receptance (issue 31): the rail's displacement per unit
//! harmonic force, `H(f) = z(f)/F(f)`, m/N, in the frequency domain from
//! the linear track alone (no vehicle) — what a hammer test on a track
//! measures.
//!
//! The track is the model's own: its right-hand side, evaluated at unit
//! states, gives the linear equations `q̈ = A_K q + A_C q̇ + b F` of every
//! rail, sleeper and ballast coordinate (exactly: the track is linear), so
//! whatever rail beam and supports the time integration runs, the
//! receptance is of the same model. At each frequency `ω` the complex
//! system `(−ω² I − iω A_C − A_K) Q = b` is solved and the rail's
//! displacement read at the response point.
//!
//! Three receptances: the point receptance above a sleeper (force and
//! response at the middle sleeper), at mid-span (both half a spacing on)
//! and the transfer receptance from the sleeper to a point `distance`
//! further along the rail. The track is a finite one of `sleepers` sleepers
//! with the scenario's properties, long enough that the waves reflected at
//! its pinned ends have decayed at the middle above the lowest frequencies
//! (model.md §2).

use crate::error::{Error, Result};
use crate::params::{Params, Speed, TrackKind, VehicleModel};
use crate::solver::OdeSystem;
use crate::system::System;
use nalgebra::{Complex, DMatrix, DVector};

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct ReceptanceSpec {
    /// Sleepers of the finite track the receptance is computed on.
    pub sleepers: usize,
    /// Distance from the middle sleeper to the transfer point, m.
    pub distance: f64,
    /// Frequencies, Hz, increasing.
    pub frequencies: Vec<f64>,
}

/// Default sleepers: 59 (36 m at 0.6 m), the rail's waves above 50 Hz
/// decay over less than half of it.
pub const DEFAULT_SLEEPERS: usize = 59;

/// Most sleepers the receptance takes: each frequency solves a dense system
/// of the track's size.
pub const MAX_SLEEPERS: usize = 200;

impl ReceptanceSpec {
    /// `points` frequencies from `from` to `to` Hz on a logarithmic grid.
    pub fn log_grid(from: f64, to: f64, points: usize) -> Vec<f64> {
        let ratio = (to / from).ln();
        let last = points.max(2) - 1;
        // Both ends exactly as given.
        (0..points).map(|i| if i == last { to } else { from * (ratio * i as f64 / last as f64).exp() }).collect()
    }

    /// The default: 59 sleepers, the transfer point 3 spacings on
    /// (`spacing`), 10 Hz to 5 kHz on 200 points.
    pub fn default_for(spacing: f64) -> Self {
        ReceptanceSpec { sleepers: DEFAULT_SLEEPERS, distance: 3.0 * spacing, frequencies: Self::log_grid(10.0, 5000.0, 200) }
    }

    fn check(&self, spacing: f64) -> Result<()> {
        if !(10..=MAX_SLEEPERS).contains(&self.sleepers) {
            return Err(Error::invalid("receptance.sleepers", self.sleepers, &format!("an integer in 10..={MAX_SLEEPERS}")));
        }
        // From the middle sleeper to the last span: the rail ends at (m + 1)·l.
        let room = (self.sleepers / 2) as f64 * spacing;
        if !(self.distance.is_finite() && self.distance > 0.0 && self.distance <= room) {
            return Err(Error::invalid(
                "receptance.distance",
                self.distance,
                &format!("in (0, {room}] m: from the middle sleeper to at most one span before the rail's end"),
            ));
        }
        let increasing = self.frequencies.windows(2).all(|w| w[0] < w[1]);
        if self.frequencies.is_empty() || !increasing || !self.frequencies.iter().all(|f| f.is_finite() && *f > 0.0 && *f <= 20e3) {
            return Err(Error::invalid("receptance.frequencies", format!("{} values", self.frequencies.len()), "increasing, each in (0, 20000] Hz"));
        }
        Ok(())
    }
}

/// The three receptances at each frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Receptance {
    /// Frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// Above the middle sleeper, m/N.
    pub sleeper: Vec<Complex<f64>>,
    /// At mid-span, half a spacing on, m/N.
    pub midspan: Vec<Complex<f64>>,
    /// From the sleeper to `distance` on, m/N.
    pub transfer: Vec<Complex<f64>>,
    /// Where: the sleeper, the mid-span and the transfer point, m along the rail.
    pub positions: [f64; 3],
    /// The resonances found, lowest first.
    pub resonances: Vec<Resonance>,
}

/// The linear track: `q̈ = A_K q + A_C q̇ + b(x) F` for a force `F` at `x`.
struct LinearTrack {
    /// Each coordinate's mass (rail modes, sleepers, ballast), kg.
    masses: Vec<f64>,
    /// Rail modes and sleepers of the track.
    modes: usize,
    sleepers: usize,
    stiffness: DMatrix<f64>,
    damping: DMatrix<f64>,
    /// The rail's displacement at each of the three points per unit coordinate.
    response: [DVector<f64>; 3],
    /// `b` for a force above the sleeper and at mid-span.
    load: [DVector<f64>; 2],
}

/// Wavenumbers per span of the receptance's rail, for either beam: the
/// paper's three. The dense solve costs `(n + 2m)³` per frequency, so the
/// Timoshenko rail's twelve per span of time-domain runs
/// (`DEFAULT_TIMOSHENKO_MODES_PER_SPAN`) would cost 35 times as much; at
/// three its static compliance under a point force is 0.9 % low (its
/// series converges as `1/n`, model.md §2.3) and its resonances are where
/// they are with more (the pinned–pinned one at the closed form, 0.003 %).
pub const RECEPTANCE_MODES_PER_SPAN: usize = 3;

/// The finite track of `params`' properties under a unit moving force that
/// stands at `x`.
fn track_params(params: &Params, sleepers: usize, x: f64, force: f64) -> Params {
    let mut p = params.clone();
    p.track.kind = TrackKind::Finite;
    p.track.sleepers = sleepers;
    p.track.modes = Some(RECEPTANCE_MODES_PER_SPAN * (sleepers + 1));
    p.track.irregularity = None;
    p.track.window_sleepers = None;
    p.sensors.clear();
    p.wheels.iter_mut().for_each(|w| *w = Default::default());
    p.vehicle.model = VehicleModel::MovingForce;
    p.vehicle.moving_force = force;
    p.vehicle.initial_position = Some(x);
    p.speed = Speed(0.0);
    p
}

impl LinearTrack {
    fn new(params: &Params, spec: &ReceptanceSpec, positions: [f64; 3]) -> Result<Self> {
        let build = |x: f64, force: f64| -> Result<System> {
            let p = track_params(params, spec.sleepers, x, force);
            p.validate()?;
            Ok(System::new(&p))
        };
        let system = build(positions[0], 1.0)?;
        let lay = system.layout();
        let (np, len) = (lay.positions(), lay.len());
        let mut ws = system.workspace();
        let rhs = |system: &System, y: &[f64], ws: &mut crate::system::Workspace| {
            let mut dy = vec![0.0; len];
            system.rhs(y, &mut dy, ws);
            dy
        };
        let zero = vec![0.0; len];
        let base = rhs(&system, &zero, &mut ws);
        let mut stiffness = DMatrix::zeros(np, np);
        let mut damping = DMatrix::zeros(np, np);
        let mut y = zero.clone();
        for j in 0..np {
            for (matrix, at) in [(&mut stiffness, j), (&mut damping, np + j)] {
                y[at] = 1.0;
                let dy = rhs(&system, &y, &mut ws);
                y[at] = 0.0;
                for i in 0..np {
                    matrix[(i, j)] = dy[np + i] - base[np + i];
                }
            }
        }
        // The load of a unit force at each point: the difference of two forces
        // (whatever the right-hand side adds that does not depend on it cancels).
        // Each with its own workspace: a workspace keeps the moving force's
        // load for the position it was evaluated at.
        let load = |x: f64| -> Result<DVector<f64>> {
            let (one, two) = (build(x, 1.0)?, build(x, 2.0)?);
            let (a, b) = (rhs(&one, &zero, &mut one.workspace()), rhs(&two, &zero, &mut two.workspace()));
            Ok(DVector::from_iterator(np, (0..np).map(|i| b[np + i] - a[np + i])))
        };
        let load = [load(positions[0])?, load(positions[1])?];
        let modes = lay.modes;
        let response = positions.map(|x| {
            let mut unit = vec![0.0; modes];
            DVector::from_iterator(
                np,
                (0..np).map(|k| {
                    if k >= modes {
                        return 0.0;
                    }
                    unit[k] = 1.0;
                    let z = system.track.displacement_at(&unit, x);
                    unit[k] = 0.0;
                    z
                }),
            )
        });
        let masses: Vec<f64> = system.track.masses().collect();
        Ok(LinearTrack { masses, modes, sleepers: system.track.sleepers, stiffness, damping, response, load })
    }

    /// The coordinates' complex amplitudes at `frequency` Hz under a unit
    /// force above the sleeper (column 0) and at mid-span (column 1).
    fn solve(&self, frequency: f64) -> Result<DMatrix<Complex<f64>>> {
        let w = 2.0 * std::f64::consts::PI * frequency;
        let n = self.stiffness.nrows();
        let matrix = DMatrix::from_fn(n, n, |i, j| {
            let diagonal = if i == j { -w * w } else { 0.0 };
            Complex::new(diagonal - self.stiffness[(i, j)], -w * self.damping[(i, j)])
        });
        let loads = DMatrix::from_fn(n, 2, |i, c| Complex::new(self.load[c][i], 0.0));
        matrix
            .lu()
            .solve(&loads)
            .ok_or_else(|| Error::invalid("receptance frequency", frequency, "a frequency at which the track's dynamic stiffness is regular"))
    }

    /// `H` at `frequency` Hz: above the sleeper, at mid-span, the transfer.
    fn at(&self, frequency: f64) -> Result<[Complex<f64>; 3]> {
        let solution = self.solve(frequency)?;
        let read = |point: usize, column: usize| solution.column(column).iter().zip(self.response[point].iter()).map(|(x, r)| x * *r).sum();
        Ok([read(0, 0), read(1, 1), read(2, 0)])
    }

    /// Shares of the kinetic energy in the rail, the sleepers and the
    /// ballast at `frequency` Hz under the force above the sleeper.
    fn energy_shares(&self, frequency: f64) -> Result<[f64; 3]> {
        let solution = self.solve(frequency)?;
        let energy = |range: std::ops::Range<usize>| range.map(|i| self.masses[i] * solution[(i, 0)].norm_sqr()).sum::<f64>();
        let (n, m) = (self.modes, self.sleepers);
        let parts = [energy(0..n), energy(n..n + m), energy(n + m..n + 2 * m)];
        let total: f64 = parts.iter().sum();
        Ok(parts.map(|e| e / total))
    }
}

/// A resonance of the track read off its receptances.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Resonance {
    /// What resonates: `"pinned-pinned"` (the rail between sleepers), or for
    /// a peak of the point receptance below it the layer that holds most of
    /// the kinetic energy there: `"rail on pads"` (the rail, more than half),
    /// `"track on ballast"` (the sleepers, or rail and sleepers together
    /// over the ballast) or `"ballast on subgrade"` (the ballast).
    pub kind: &'static str,
    /// Frequency, Hz, located between the grid's points.
    pub frequency: f64,
    /// `|H|` of the receptance it is a peak of, m/N: the sleeper's at the
    /// located peak, the mid-span's at the nearest grid point for the
    /// pinned–pinned resonance.
    pub magnitude: f64,
    /// Shares of the kinetic energy in rail, sleepers and ballast.
    pub energy: [f64; 3],
}

/// The largest of `objective` on `[from, to]` Hz by golden-section search in log frequency.
fn maximise(from: f64, to: f64, objective: &dyn Fn(f64) -> Result<f64>) -> Result<(f64, f64)> {
    let golden = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (from.ln(), to.ln());
    let mut c = b - golden * (b - a);
    let mut d = a + golden * (b - a);
    let (mut fc, mut fd) = (objective(c.exp())?, objective(d.exp())?);
    // 1e-5 of the bracket's log width: far below the grid spacing.
    for _ in 0..30 {
        if fc > fd {
            b = d;
            (d, fd) = (c, fc);
            c = b - golden * (b - a);
            fc = objective(c.exp())?;
        } else {
            a = c;
            (c, fc) = (d, fd);
            d = a + golden * (b - a);
            fd = objective(d.exp())?;
        }
    }
    let x = 0.5 * (a + b);
    Ok((x.exp(), objective(x.exp())?))
}

/// The resonances of `track` on the grid of `r`: the pinned–pinned one where
/// the mid-span receptance most exceeds the sleeper's (above 300 Hz), then
/// every local maximum of the sleeper's receptance below two thirds of it.
fn resonances(track: &LinearTrack, r: &Receptance) -> Result<Vec<Resonance>> {
    let f = &r.frequencies;
    let local_maximum = |values: &[f64], i: usize| i > 0 && i + 1 < values.len() && values[i] > values[i - 1] && values[i] >= values[i + 1];
    let ratio: Vec<f64> = r.midspan.iter().zip(&r.sleeper).map(|(m, s)| m.norm() / s.norm()).collect();
    let mut found = Vec::new();
    let pinned = (0..f.len()).filter(|&i| f[i] > 300.0 && local_maximum(&ratio, i)).max_by(|&a, &b| ratio[a].total_cmp(&ratio[b]));
    let below = match pinned {
        Some(i) => {
            // Located between the grid's points; its magnitude is the grid's:
            // with the rail undamped (`track.rail_damping_ratio = 0`) nothing
            // damps a mode with nodes at the sleepers, and the located peak
            // is as high as the search goes.
            let (frequency, _) = maximise(f[i - 1], f[i + 1], &|x| Ok(track.at(x)?[1].norm()))?;
            let magnitude = r.midspan[i].norm();
            found.push(Resonance { kind: "pinned-pinned", frequency, magnitude, energy: track.energy_shares(frequency)? });
            frequency / 1.5
        }
        None => f64::INFINITY,
    };
    let sleeper: Vec<f64> = r.sleeper.iter().map(|h| h.norm()).collect();
    for i in (0..f.len()).filter(|&i| f[i] < below && local_maximum(&sleeper, i)) {
        let (frequency, magnitude) = maximise(f[i - 1], f[i + 1], &|x| Ok(track.at(x)?[0].norm()))?;
        let energy = track.energy_shares(frequency)?;
        let kind = match energy {
            [rail, ..] if rail > 0.5 => "rail on pads",
            [_, _, ballast] if ballast >= energy[0] + energy[1] => "ballast on subgrade",
            _ => "track on ballast",
        };
        found.push(Resonance { kind, frequency, magnitude, energy });
    }
    found.sort_by(|a, b| a.frequency.total_cmp(&b.frequency));
    Ok(found)
}

/// The receptances of `params`' track (its properties; the track is the
/// finite one of `spec.sleepers` sleepers) at `spec.frequencies`.
pub fn receptance(params: &Params, spec: &ReceptanceSpec) -> Result<Receptance> {
    let spacing = params.track.sleeper_spacing;
    spec.check(spacing)?;
    let middle = spec.sleepers.div_ceil(2) as f64 * spacing;
    let positions = [middle, middle + 0.5 * spacing, middle + spec.distance];
    let track = LinearTrack::new(params, spec, positions)?;
    let mut out = Receptance {
        frequencies: spec.frequencies.clone(),
        sleeper: Vec::new(),
        midspan: Vec::new(),
        transfer: Vec::new(),
        positions,
        resonances: Vec::new(),
    };
    for &f in &spec.frequencies {
        let [s, m, t] = track.at(f)?;
        out.sleeper.push(s);
        out.midspan.push(m);
        out.transfer.push(t);
    }
    out.resonances = resonances(&track, &out)?;
    Ok(out)
}

/// The free pinned–pinned frequency of one span of the Euler–Bernoulli rail
/// between rigid supports, Hz: `(π/l)²·sqrt(EI/(ρA))/(2π)`.
pub fn pinned_pinned_euler_bernoulli(params: &Params) -> f64 {
    let t = &params.track;
    let k = std::f64::consts::PI / t.sleeper_spacing;
    k * k * (t.youngs_modulus * t.second_moment / (t.density * t.area)).sqrt() / (2.0 * std::f64::consts::PI)
}

/// The free pinned–pinned frequency of one span between rigid supports for
/// the Timoshenko rail (the bending branch at `k = π/l`, model.md §2.3,
/// whatever `track.rail_beam` says), Hz.
pub fn pinned_pinned_timoshenko(params: &Params) -> f64 {
    let k = std::f64::consts::PI / params.track.sleeper_spacing;
    crate::track::modal::branch_modes(&params.track, k)[0].0.sqrt() / (2.0 * std::f64::consts::PI)
}

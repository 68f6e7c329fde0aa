//! The static equilibrium (model.md §6): zero velocities and the
//! positions at which the very right-hand side of time integration has no
//! acceleration, by Newton's method on the track with the wheels settled
//! (conjugate gradients preconditioned with the track's own stiffness), and
//! its dense reference. It reads the composed [`System`]; nothing in the
//! system depends on it.

use super::workspace::Workspace;
use super::System;
use crate::error::{Error, Result};
use crate::solver::OdeSystem;
use crate::track::modal::{PatchScratch, TrackWorkspace};
use crate::track::statics::TrackStatics;
use nalgebra::{DMatrix, DVector};

/// Largest number of Newton iterations in [`System::static_equilibrium`].
const MAX_STATIC_ITERATIONS: usize = 60;

/// Largest number of Newton steps for one wheel's position in the static solve.
const MAX_WHEEL_ITERATIONS: usize = 100;

/// Corrections of a wheel's position against the right-hand side's own contact force.
const WHEEL_POLISH: usize = 4;

/// Largest number of conjugate-gradient iterations of one Newton step.
const MAX_NEWTON_ITERATIONS: usize = 200;

/// Relative residual at which a Newton step's conjugate gradients stop.
const NEWTON_TOLERANCE: f64 = 1e-10;

/// Scratch memory of the static solve.
struct StaticScratch {
    /// Masses of the position DOFs.
    masses: Vec<f64>,
    /// A state derivative.
    derivative: Vec<f64>,
    /// Residual forces of the positions, N.
    residual: Vec<f64>,
    /// Wheel position at which each spring touches, m.
    touch: Vec<f64>,
    /// Each wheel's spring stiffnesses at its settled position, N/m.
    stiffness: Vec<Vec<f64>>,
    /// Rail under the patch points, m.
    rail: Vec<f64>,
    /// Spring force changes, N.
    forces: Vec<f64>,
    shapes: Vec<f64>,
    patch: Option<PatchScratch>,
    track: TrackWorkspace,
    /// Each block's hanging sleepers' gaps frozen closed or open at the
    /// last residual, for the Jacobian (`None`: no sleeper of it hangs).
    frozen_gaps: Vec<Option<Vec<bool>>>,
    /// Zero track velocities and load.
    zero: Vec<f64>,
    /// Track accelerations.
    acceleration: Vec<f64>,
}

impl StaticScratch {
    fn new(system: &System) -> Self {
        let lay = system.layout;
        let points = system.patch.len();
        let track = lay.vehicle_start();
        StaticScratch {
            masses: system.masses(),
            derivative: vec![0.0; lay.len()],
            residual: vec![0.0; lay.positions()],
            touch: vec![0.0; points],
            stiffness: vec![vec![0.0; points]; system.wheel_count],
            rail: vec![0.0; points],
            forces: vec![0.0; points],
            shapes: vec![0.0; lay.modes],
            patch: system.contact.expansion_scratch(),
            track: system.track.workspace(),
            frozen_gaps: vec![None; lay.blocks],
            zero: vec![0.0; track.max(lay.modes)],
            acceleration: vec![0.0; track],
        }
    }
}

/// Euclidean norm.
fn track_norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// What one static solve cost ([`System::static_equilibrium_with_stats`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StaticStats {
    /// Newton iterations.
    pub iterations: usize,
    /// Products with the Jacobian `K + Φ K_c Φᵀ`: the conjugate-gradient
    /// iterations of all Newton steps.
    pub jacobian_products: usize,
    /// Evaluations of the whole right-hand side (one per iteration, more in a line search, and a first one).
    pub rhs_evaluations: usize,
    /// Solves of the linear track stiffness `K` (the preconditioner).
    pub track_solves: usize,
    /// Conjugate-gradient iterations inside all track solves.
    pub conjugate_gradient_iterations: usize,
    /// Evaluations of one wheel's contact alone (placing the wheels).
    pub contact_evaluations: usize,
}

impl System {
    /// Masses of the position DOFs, for weighing static residuals.
    fn masses(&self) -> Vec<f64> {
        // Each block's modal masses, then every block's sleepers, then ballast.
        let (n, blocks) = (self.track.modes, self.layout.blocks);
        let one: Vec<f64> = self.track.masses().collect();
        let mut m: Vec<f64> = Vec::with_capacity(self.layout.positions());
        for part in [&one[..n], &one[n..n + self.track.sleepers], &one[n + self.track.sleepers..]] {
            for _ in 0..blocks {
                m.extend_from_slice(part);
            }
        }
        if let Some(vehicle) = &self.vehicle {
            vehicle.extend_masses(&mut m);
        }
        m
    }

    /// The static equilibrium state at distance `s` (model.md §6): zero
    /// velocities, positions with `acceleration(y) = 0` for the very
    /// right-hand side used in time integration (every mass-weighted
    /// acceleration below `1e-10·P_w`).
    ///
    /// The vehicle's statics fix each contact force at the static wheel load
    /// `P_w` and the suspension positions given the wheels; the track is
    /// linear. So the wheels are eliminated: for given track displacements
    /// `u`, each wheel sits where its contact carries `P_w` on that rail (a
    /// monotone scalar equation solved by Newton's method from above). What remains is
    /// Newton's method on `u` alone for the track's residual forces
    /// `r(u) = Φ F(u) − K u`, whose Jacobian is `K + Φ K_c Φᵀ`: the track
    /// stiffness plus the contact rows (`K_c = diag(k_i) − k kᵀ/Σk` per
    /// wheel, the springs' stiffnesses with the wheel settled; zero for a
    /// single Hertz spring and the moving force). That symmetric positive
    /// definite system is solved by conjugate gradients preconditioned with
    /// `K⁻¹` ([`TrackStatics`]: the track's structure, nothing of size `n²`
    /// or `m²` stored), which converges in a few iterations because the
    /// contact term has low rank and is small against `K` under a short
    /// patch. The total potential energy is convex, so a halving line
    /// search on the residual keeps the iteration safe where contact opens
    /// or closes.
    pub fn static_equilibrium(&self, s: f64) -> Result<Vec<f64>> {
        self.static_equilibrium_with_stats(s).map(|(y, _)| y)
    }

    /// [`Self::static_equilibrium`] and what it cost.
    pub fn static_equilibrium_with_stats(&self, s: f64) -> Result<(Vec<f64>, StaticStats)> {
        // Residuals are weighed by one mass per layer (the supports' state
        // is their harmonics); the equilibrium does not depend on the masses.
        if let Some(track) = self.track.with_uniform_support_masses() {
            let mut twin = self.clone();
            twin.track = track;
            return twin.static_equilibrium_with_stats(s);
        }
        let layers = self.track.layers();
        if let Some(windows) = self.windows.with_support_masses(layers.sleeper_mass, layers.ballast_mass) {
            let mut twin = self.clone();
            twin.windows = windows;
            return twin.static_equilibrium_with_stats(s);
        }
        let lay = self.layout;
        let track_len = lay.vehicle_start();
        let mut y = vec![0.0; lay.len()];
        y[lay.distance()] = s;
        let mut stats = StaticStats::default();
        if let Some(c) = (0..self.wheel_count).find(|&c| !(self.current_static_load(c) > 0.0 && self.current_static_load(c).is_finite())) {
            if self.vehicle.is_some() {
                let load = self.current_static_load(c);
                return Err(Error::NoEquilibrium {
                    reason: format!("the static load {load:.6e} N of wheel[{}] does not press it on the rail", c + 1),
                });
            }
        }
        let scale = self.largest_current_static_load().abs().max(1.0);
        let statics = TrackStatics::new(&self.track);
        let mut st = StaticScratch::new(self);
        let mut ws = self.workspace();
        let mut largest = self.static_residual(&mut y, &mut st, &mut ws, &mut stats);
        let mut norm = track_norm(&st.residual[..track_len]);
        let mut previous = f64::INFINITY;
        let mut iteration = 0;
        loop {
            if !largest.is_finite() {
                return Err(Error::NoEquilibrium { reason: "the static iteration diverged".into() });
            }
            // Iterate to the rounding floor, well below the acceptance of
            // 1e-10·P_w, and stop when the residual no longer halves there.
            let converged = largest <= 1e-13 * scale || (largest <= 1e-10 * scale && largest > 0.5 * previous);
            if converged || iteration == MAX_STATIC_ITERATIONS {
                break;
            }
            previous = largest;
            iteration += 1;
            let step = self.newton_step(&statics, s, &mut st, &mut stats);
            // Halving line search on the track residual.
            let start = y.clone();
            let mut lambda = 1.0;
            loop {
                for ((yi, &y0), &d) in y[..track_len].iter_mut().zip(&start[..track_len]).zip(&step) {
                    *yi = y0 + lambda * d;
                }
                let trial = self.static_residual(&mut y, &mut st, &mut ws, &mut stats);
                let trial_norm = track_norm(&st.residual[..track_len]);
                if trial_norm < norm || trial <= 1e-10 * scale || lambda < 1.0 / 64.0 {
                    largest = trial;
                    norm = trial_norm;
                    break;
                }
                lambda *= 0.5;
            }
        }
        stats.iterations = iteration;
        // As with the dense Newton: 1e-10·P_w, or 1e-7·P_w when the iteration
        // ran out of steps.
        if largest <= 1e-10 * scale || (iteration == MAX_STATIC_ITERATIONS && largest <= 1e-7 * scale) {
            return Ok((y, stats));
        }
        Err(Error::NoEquilibrium {
            reason: format!("the static iteration did not converge (largest residual force {largest:.3e} N)"),
        })
    }

    /// Settles the wheels and the suspension of `y` on its track (half car)
    /// and writes the residual forces, mass-weighted accelerations of the
    /// right-hand side, to `st.residual`; returns the largest.
    fn static_residual(&self, y: &mut [f64], st: &mut StaticScratch, ws: &mut Workspace, stats: &mut StaticStats) -> f64 {
        let lay = self.layout;
        let np = lay.positions();
        if let Some(vehicle) = &self.vehicle {
            let w = lay.vehicle_start();
            for c in 0..self.wheel_count {
                self.settle_wheel(c, y, self.current_static_load(c), st, ws, stats);
            }
            vehicle.static_suspension(&mut y[w..w + lay.vehicle], self.inputs.loads.body);
        }
        self.rhs(y, &mut st.derivative, ws);
        stats.rhs_evaluations += 1;
        // Hanging sleepers (model.md §2.4): the Jacobian takes each gap
        // closed or open as it is at `y`.
        for b in 0..lay.blocks {
            st.frozen_gaps[b] = self.track.gaps_closed_on(self.block_supports(b), lay.block_state(y, 0, b));
        }
        for ((r, a), mass) in st.residual.iter_mut().zip(&st.derivative[np..2 * np]).zip(&st.masses) {
            *r = a * mass;
        }
        self.largest_residual(&st.residual)
    }

    /// The largest of the mass-weighted accelerations `residual` (positions
    /// order), N, the supports' at the sleepers (the state holds their
    /// harmonics, model.md §2, whose largest can be smaller); NaN if any is.
    fn largest_residual(&self, residual: &[f64]) -> f64 {
        let lay = self.layout;
        let largest = |a: f64, r: &f64| if r.is_nan() || a.is_nan() { f64::NAN } else { a.max(r.abs()) };
        let mut at_sleepers = vec![0.0; lay.block_sleepers()];
        let mut result = residual[..lay.sleeper_start()].iter().chain(&residual[lay.vehicle_start()..]).fold(0.0, largest);
        for b in 0..lay.blocks {
            for range in [lay.sleeper_range(b), lay.ballast_range(b)] {
                self.track.support_transform(&residual[range], &mut at_sleepers);
                result = at_sleepers.iter().fold(result, largest);
            }
        }
        result
    }

    /// Puts wheel `c` of `y` where its contact carries `load` on the rail
    /// of `y`: `Σ_i F(z_w − a_i) = load` with `a_i` the wheel position at
    /// which spring `i` touches (rail, irregularity, circle and tread
    /// deficit at the wheel's angle). The sum is convex and increasing in
    /// `z_w`, so Newton's method started above the root (where the first
    /// spring to touch carries the load alone) descends onto it; a last
    /// correction or two against the right-hand side's own contact
    /// evaluation makes the force that of time integration to rounding.
    /// Leaves the springs' stiffnesses in `st.stiffness[c]`.
    fn settle_wheel(&self, c: usize, y: &mut [f64], load: f64, st: &mut StaticScratch, ws: &mut Workspace, stats: &mut StaticStats) {
        let lay = self.layout;
        let s = y[lay.distance()];
        let x_c = self.rail_position(c, s);
        self.contact.patch_rail(&self.patch, &self.track, x_c, &y[lay.modal_range(self.windows.block_of(c))], &mut st.patch, &mut st.shapes, &mut st.rail);
        let angle = self.wheel_angle(c, s);
        self.refresh_deficits(c, s, angle, ws);
        let irregularity = self.inputs.rail_irregularity[c];
        let touch = &mut st.touch;
        for (((a, circle), deficit), rail) in touch.iter_mut().zip(&self.patch.circle).zip(&ws.deficits[c]).zip(&st.rail) {
            *a = irregularity + circle + deficit + rail;
        }
        let law = self.patch.law;
        let force_and_stiffness =
            |z: f64| touch.iter().fold((0.0, 0.0), |(f, k), &a| (f + law.force(z - a), k + law.stiffness(z - a)));
        let first = touch.iter().copied().fold(f64::INFINITY, f64::min);
        let mut z = first + law.penetration(load);
        for _ in 0..MAX_WHEEL_ITERATIONS {
            let (force, stiffness) = force_and_stiffness(z);
            let excess = force - load;
            if excess <= 1e-15 * load || stiffness <= 0.0 {
                break;
            }
            z -= excess / stiffness;
        }
        let index = self.wheel_index(c);
        for _ in 0..WHEEL_POLISH {
            y[index] = z;
            ws.modal_load.fill(0.0);
            self.wheel_contact(c, y, ws);
            stats.contact_evaluations += 1;
            let excess = ws.contact[c].force - load;
            let (_, stiffness) = force_and_stiffness(z);
            if excess.abs() <= 1e-14 * load || stiffness <= 0.0 {
                break;
            }
            z -= excess / stiffness;
        }
        y[index] = z;
        for (k, &a) in st.stiffness[c].iter_mut().zip(touch.iter()) {
            *k = law.stiffness(z - a);
        }
    }

    /// `out = (K + Φ K_c Φᵀ) u` for track displacements `u` (length
    /// `n + 2m`): the Jacobian of the track's static residual with the
    /// wheels settled.
    fn static_jacobian_product(&self, s: f64, u: &[f64], out: &mut [f64], st: &mut StaticScratch) {
        let lay = self.layout;
        // K u = −(masses × accelerations) without load and velocities, block by block.
        let zero = &st.zero;
        for b in 0..lay.blocks {
            // Each block's gaps as frozen at the residual ([`Self::static_residual`]).
            std::mem::swap(st.track.frozen_gaps(), &mut st.frozen_gaps[b]);
            self.track.accelerations_on(
                self.block_supports(b),
                self.layout.block_state(u, 0, b),
                self.layout.block_state(zero, 0, b),
                &zero[..self.track.modes],
                &mut st.track,
                self.layout.block_accelerations(&mut st.acceleration, b),
                true,
            );
            std::mem::swap(st.track.frozen_gaps(), &mut st.frozen_gaps[b]);
        }
        for ((o, a), mass) in out.iter_mut().zip(&st.acceleration).zip(&st.masses) {
            *o = -a * mass;
        }
        if self.vehicle.is_none() {
            return;
        }
        // Φ K_c Φᵀ u: the rail under the patch, each spring's force change
        // with the wheel settled (total unchanged), back onto the modes.
        for c in 0..self.wheel_count {
            let total: f64 = st.stiffness[c].iter().sum();
            if total <= 0.0 {
                continue;
            }
            let x_c = self.rail_position(c, s);
            let own = lay.modal_range(self.windows.block_of(c));
            self.contact.patch_rail(&self.patch, &self.track, x_c, &u[own.clone()], &mut st.patch, &mut st.shapes, &mut st.rail);
            let mean = st.stiffness[c].iter().zip(&st.rail).map(|(k, z)| k * z).sum::<f64>() / total;
            for (f, (k, z)) in st.forces.iter_mut().zip(st.stiffness[c].iter().zip(&st.rail)) {
                *f = k * (z - mean);
            }
            self.contact.add_spring_loads(&self.patch, &self.track, x_c, &st.forces, &mut st.patch, &mut st.shapes, &mut out[own.clone()]);
        }
    }

    /// The Newton step `δu` for the track: `(K + Φ K_c Φᵀ) δu = r` with the
    /// residual `r` in `st.residual`, by conjugate gradients preconditioned
    /// with `K⁻¹`.
    fn newton_step(&self, statics: &TrackStatics, s: f64, st: &mut StaticScratch, stats: &mut StaticStats) -> Vec<f64> {
        let lay = self.layout;
        let len = lay.vehicle_start();
        let b = st.residual[..len].to_vec();
        let mut x = vec![0.0; len];
        let norm_b = track_norm(&b);
        if norm_b == 0.0 {
            return x;
        }
        let mut solved = vec![0.0; self.track.modes + 2 * self.track.sleepers];
        let mut precondition = |r: &[f64], z: &mut [f64], stats: &mut StaticStats| {
            // K⁻¹ block by block: the blocks share no stiffness.
            for block in 0..lay.blocks {
                stats.conjugate_gradient_iterations += statics.solve(&self.track, self.layout.block_state(r, 0, block), &mut solved);
                stats.track_solves += 1;
                let (q, rest) = solved.split_at(self.track.modes);
                let (z_s, z_b) = rest.split_at(self.track.sleepers);
                z[lay.modal_range(block)].copy_from_slice(q);
                z[lay.sleeper_range(block)].copy_from_slice(z_s);
                z[lay.ballast_range(block)].copy_from_slice(z_b);
            }
        };
        let mut r = b;
        let (mut z, mut ap) = (vec![0.0; len], vec![0.0; len]);
        precondition(&r, &mut z, stats);
        let mut p = z.clone();
        let mut rz = dot(&r, &z);
        for _ in 0..MAX_NEWTON_ITERATIONS {
            stats.jacobian_products += 1;
            self.static_jacobian_product(s, &p, &mut ap, st);
            let curvature = dot(&p, &ap);
            if curvature.is_nan() || curvature <= 0.0 {
                break;
            }
            let alpha = rz / curvature;
            for ((xi, ri), (pi, api)) in x.iter_mut().zip(r.iter_mut()).zip(p.iter().zip(&ap)) {
                *xi += alpha * pi;
                *ri -= alpha * api;
            }
            if track_norm(&r) <= NEWTON_TOLERANCE * norm_b {
                break;
            }
            precondition(&r, &mut z, stats);
            let rz_next = dot(&r, &z);
            if rz_next <= 0.0 {
                break;
            }
            let beta = rz_next / rz;
            rz = rz_next;
            for (pi, zi) in p.iter_mut().zip(&z) {
                *pi = zi + beta * *pi;
            }
        }
        x
    }

    /// The static equilibrium by Newton's method with a dense
    /// finite-difference Jacobian of all `n_p` positions: the
    /// straightforward reference for [`Self::static_equilibrium`] (what it
    /// computed before), `O(n_p³)`; for tests of small tracks only.
    #[doc(hidden)]
    pub fn static_equilibrium_dense(&self, s: f64) -> Result<Vec<f64>> {
        let lay = self.layout;
        let np = lay.positions();
        let mut y = vec![0.0; lay.len()];
        y[lay.distance()] = s;
        let masses = self.masses();
        let mut ws = self.workspace();
        let mut dy = vec![0.0; lay.len()];
        if let Some(vehicle) = &self.vehicle {
            // Start from the approach of a round wheel on an undeflected rail.
            let approach = |load: f64| match self.patch.law {
                crate::contact::SpringLaw::Hertz { constant } => constant * load.powf(2.0 / 3.0),
                crate::contact::SpringLaw::Linear { .. } => invert_monotone(|d| self.patch.rigid_rail_force(d), load),
            };
            let w = lay.vehicle_start();
            for c in 0..self.wheel_count {
                let e = self.contact.tread(c).deficit(self.wheel_angle(c, s));
                y[self.wheel_index(c)] = approach(self.current_static_load(c)) + e + self.rail_irregularity(c, s);
            }
            vehicle.static_suspension(&mut y[w..w + lay.vehicle], self.inputs.loads.body);
        }
        let residual = |y: &[f64], ws: &mut Workspace, dy: &mut [f64]| -> DVector<f64> {
            self.rhs(y, dy, ws);
            DVector::from_iterator(np, (0..np).map(|i| dy[np + i] * masses[i]))
        };
        let scale = self.largest_current_static_load().abs().max(1.0);
        let mut r = residual(&y, &mut ws, &mut dy);
        for _iteration in 0..60 {
            if self.largest_residual(r.as_slice()) <= 1e-10 * scale {
                return Ok(y);
            }
            let mut jac = DMatrix::zeros(np, np);
            let mut yp = y.clone();
            for j in 0..np {
                let eps = 1e-9 * (1.0 + y[j].abs());
                yp[j] = y[j] + eps;
                let rp = residual(&yp, &mut ws, &mut dy);
                yp[j] = y[j] - eps;
                let rm = residual(&yp, &mut ws, &mut dy);
                yp[j] = y[j];
                jac.set_column(j, &((rp - rm) / (2.0 * eps)));
            }
            let step = jac
                .lu()
                .solve(&(-&r))
                .ok_or_else(|| Error::NoEquilibrium { reason: "singular stiffness matrix".into() })?;
            // Backtracking: contact can open or close within a full Newton step.
            let mut lambda = 1.0;
            loop {
                let trial: Vec<f64> = y
                    .iter()
                    .enumerate()
                    .map(|(i, &v)| if i < np { v + lambda * step[i] } else { v })
                    .collect();
                let rt = residual(&trial, &mut ws, &mut dy);
                if rt.norm() < r.norm() || lambda < 1e-6 {
                    y = trial;
                    r = rt;
                    break;
                }
                lambda *= 0.5;
            }
        }
        let largest = self.largest_residual(r.as_slice());
        if largest <= 1e-7 * scale {
            return Ok(y);
        }
        Err(Error::NoEquilibrium {
            reason: format!("Newton iteration did not converge (largest residual force {largest:.3e} N)"),
        })
    }
}

/// Solves `f(x) = target` for a continuous, non-decreasing `f` with `f(0) = 0` by bisection.
fn invert_monotone(f: impl Fn(f64) -> f64, target: f64) -> f64 {
    let mut hi = 1e-6;
    while f(hi) < target && hi < 1.0 {
        hi *= 2.0;
    }
    let mut lo = 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

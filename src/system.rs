//! The coupled wheel–rail–track system: state layout, right-hand side of the
//! first-order ODE, static equilibrium (model.md §6) and outputs (§8).
//!
//! State vector `y` (length `2·n_p + 1`):
//! positions `[q (n) | Z_s (m) | Z_b (m) | vehicle (0 or 5)]`, then the
//! velocities in the same order, then the distance travelled `s`.

use crate::contact::ContactPatch;
use crate::error::{Error, Result};
use crate::outputs::{Outputs, WheelOutputs};
use crate::params::{Params, VehicleModel};
use crate::solver::OdeSystem;
use crate::track::modal::{sin_cos_series, ModalTrack, PatchModeTable, TrackAccelerations, TrackState, TrackWorkspace};
use crate::vehicle::{dof, HalfCar};
use crate::wheel::WheelTread;
use nalgebra::{DMatrix, DVector};

pub use crate::outputs::MAX_WHEELS;

/// Where each block lives in the state vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Modes `n`.
    pub modes: usize,
    /// Sleepers `m`.
    pub sleepers: usize,
    /// Vehicle DOFs (0 for the moving force, 5 for the half car).
    pub vehicle: usize,
}

impl Layout {
    /// Number of position DOFs `n_p`.
    pub fn positions(&self) -> usize {
        self.modes + 2 * self.sleepers + self.vehicle
    }
    /// Length of the state vector.
    pub fn len(&self) -> usize {
        2 * self.positions() + 1
    }
    /// Never empty.
    pub fn is_empty(&self) -> bool {
        false
    }
    /// Index of the distance travelled `s`.
    pub fn distance(&self) -> usize {
        2 * self.positions()
    }
    /// Start of the sleeper block.
    pub fn sleeper_start(&self) -> usize {
        self.modes
    }
    /// Start of the ballast block.
    pub fn ballast_start(&self) -> usize {
        self.modes + self.sleepers
    }
    /// Start of the vehicle block.
    pub fn vehicle_start(&self) -> usize {
        self.modes + 2 * self.sleepers
    }
}

/// Time-varying inputs (co-simulation inputs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Vehicle speed `v`, m/s.
    pub speed: f64,
    /// Rail surface irregularity under each wheel `r`, m (positive = dip).
    pub rail_irregularity: [f64; MAX_WHEELS],
    /// External vertical force on the car body `F_ext`, N.
    pub external_force: f64,
}

/// What the last right-hand-side evaluation found at one wheel.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct WheelContact {
    /// Total contact force `F_c`, N.
    pub force: f64,
    /// Largest penetration over the patch, m (negative when separated).
    pub penetration: f64,
    /// Whether an outermost bedding spring carries load (the bedding is too short).
    pub edge_loaded: bool,
}

/// Scratch memory of the right-hand side, allocated once.
#[derive(Debug, Clone)]
pub struct Workspace {
    track: TrackWorkspace,
    shapes: Vec<f64>,
    modal_load: Vec<f64>,
    separable: SeparableWorkspace,
    /// Contact results of the last evaluation.
    pub contact: [WheelContact; MAX_WHEELS],
}

/// Per-mode scratch of the separable patch evaluation.
#[derive(Debug, Clone)]
struct SeparableWorkspace {
    centre_sin: Vec<f64>,
    centre_cos: Vec<f64>,
    q_sin: Vec<f64>,
    q_cos: Vec<f64>,
    load_cos: Vec<f64>,
    load_sin: Vec<f64>,
}

impl SeparableWorkspace {
    /// Mode factors at the patch centre `x_c`: `S_k = sin(kπx_c/L)`, `C_k = cos(kπx_c/L)`,
    /// and the products `q_k S_k`, `q_k C_k`; clears the force sums.
    fn prepare(&mut self, x_c: f64, length: f64, modal: &[f64]) {
        sin_cos_series(x_c, length, &mut self.centre_sin, &mut self.centre_cos);
        for (((qs, qc), &q), (&s, &c)) in self
            .q_sin
            .iter_mut()
            .zip(self.q_cos.iter_mut())
            .zip(modal)
            .zip(self.centre_sin.iter().zip(&self.centre_cos))
        {
            *qs = q * s;
            *qc = q * c;
        }
        self.load_cos.fill(0.0);
        self.load_sin.fill(0.0);
    }

    /// `z_r(x_c + ξ_i) = Σ_k (q_k S_k) cos(kπξ_i/L) + (q_k C_k) sin(kπξ_i/L)`.
    #[inline]
    fn rail_displacement(&self, (cos_row, sin_row): (&[f64], &[f64])) -> f64 {
        dot(&self.q_sin, cos_row) + dot(&self.q_cos, sin_row)
    }

    /// Adds a spring force `f` acting at offset row `(cos_row, sin_row)`.
    #[inline]
    fn add_force(&mut self, (cos_row, sin_row): (&[f64], &[f64]), f: f64) {
        axpy(f, cos_row, &mut self.load_cos);
        axpy(f, sin_row, &mut self.load_sin);
    }

    /// Adds the generalised load `Σ_i F_i φ_k(x_c + ξ_i)` of the recorded forces.
    fn add_modal_load(&self, modal_load: &mut [f64]) {
        for (l, ((&s, &c), (&fc, &fs))) in modal_load.iter_mut().zip(
            self.centre_sin.iter().zip(&self.centre_cos).zip(self.load_cos.iter().zip(&self.load_sin)),
        ) {
            *l += s * fc + c * fs;
        }
    }
}

/// How the rail under a contact patch is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PatchEvaluation {
    /// Mode shapes at every patch point: the straightforward reference.
    Direct,
    /// Angle addition with tabulated offset factors (default; same result to rounding).
    Separable,
}

/// Dot product with four independent partial sums, so it pipelines and vectorises.
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ca.remainder().iter().zip(cb.remainder()).map(|(x, y)| x * y).sum();
    let mut acc = [0.0f64; 4];
    for (x, y) in ca.zip(cb) {
        for ((s, xi), yi) in acc.iter_mut().zip(x).zip(y) {
            *s += xi * yi;
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

#[inline]
fn axpy(a: f64, x: &[f64], y: &mut [f64]) {
    for (yi, xi) in y.iter_mut().zip(x) {
        *yi += a * xi;
    }
}

/// The coupled system built from validated parameters.
#[derive(Debug, Clone)]
pub struct System {
    /// The modal rail and its supports.
    pub track: ModalTrack,
    /// The half car, or `None` for the moving force.
    pub vehicle: Option<HalfCar>,
    /// The contact points of each wheel.
    pub patch: ContactPatch,
    patch_table: PatchModeTable,
    evaluation: PatchEvaluation,
    treads: [WheelTread; MAX_WHEELS],
    wheel_count: usize,
    radius: f64,
    start_position: f64,
    wheel_offsets: [f64; MAX_WHEELS],
    initial_angle: [f64; MAX_WHEELS],
    moving_force: f64,
    /// Current inputs.
    pub inputs: Inputs,
    layout: Layout,
}

impl System {
    /// Builds the system; `params` must have been validated.
    pub fn new(params: &Params) -> Self {
        let track = ModalTrack::new(&params.track);
        let v = &params.vehicle;
        let half_car = v.model == VehicleModel::HalfCar;
        let radius = v.wheel_radius;
        let patch = if half_car { ContactPatch::new(&params.contact, radius) } else { ContactPatch::point() };
        System {
            patch_table: PatchModeTable::new(&track, &patch.offsets),
            evaluation: PatchEvaluation::Separable,
            patch,
            layout: Layout {
                modes: track.modes,
                sleepers: track.sleepers,
                vehicle: if half_car { dof::COUNT } else { 0 },
            },
            track,
            vehicle: half_car.then(|| HalfCar::new(v)),
            treads: [
                WheelTread::new(&params.wheels[0], radius),
                WheelTread::new(&params.wheels[1], radius),
            ],
            wheel_count: v.wheel_count(),
            radius,
            start_position: v.start_position(&params.track),
            wheel_offsets: [params.wheel_offset(0), params.wheel_offset(1)],
            initial_angle: v.initial_angle,
            moving_force: v.moving_force,
            inputs: Inputs {
                speed: params.speed.0,
                rail_irregularity: [0.0; MAX_WHEELS],
                external_force: v.external_force,
            },
        }
    }

    /// Chooses how the rail under the contact patches is evaluated.
    pub fn set_patch_evaluation(&mut self, evaluation: PatchEvaluation) {
        self.evaluation = evaluation;
    }

    /// The state layout.
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Number of wheels (1 for the moving force).
    pub fn wheel_count(&self) -> usize {
        self.wheel_count
    }

    /// The tread of wheel `c` (0-based).
    pub fn tread(&self, c: usize) -> &WheelTread {
        &self.treads[c]
    }

    /// A workspace sized for this system.
    pub fn workspace(&self) -> Workspace {
        Workspace {
            track: self.track.workspace(),
            shapes: vec![0.0; self.track.modes],
            modal_load: vec![0.0; self.track.modes],
            separable: SeparableWorkspace {
                centre_sin: vec![0.0; self.track.modes],
                centre_cos: vec![0.0; self.track.modes],
                q_sin: vec![0.0; self.track.modes],
                q_cos: vec![0.0; self.track.modes],
                load_cos: vec![0.0; self.track.modes],
                load_sin: vec![0.0; self.track.modes],
            },
            contact: [WheelContact::default(); MAX_WHEELS],
        }
    }

    /// Contact point of wheel `c` after travelling `s`, m.
    pub fn wheel_position(&self, c: usize, s: f64) -> f64 {
        self.start_position - self.wheel_offsets[c] + s
    }

    /// Rotation angle of wheel `c` after travelling `s`, rad.
    pub fn wheel_angle(&self, c: usize, s: f64) -> f64 {
        self.initial_angle[c] + s / self.radius
    }

    /// Static load of one wheel with the current external force, N.
    pub fn static_wheel_load(&self) -> f64 {
        match &self.vehicle {
            None => self.moving_force,
            Some(car) => {
                let [mc, mt, _, mw, _] = car.masses();
                ((mc + mt) / 2.0 + mw) * crate::params::GRAVITY + self.inputs.external_force / 2.0
            }
        }
    }

    /// Checks that every wheel and bedding point lies inside the rail at `s`.
    pub fn check_on_track(&self, s: f64, t: f64) -> Result<()> {
        let half = self.patch.offsets.last().copied().unwrap_or(0.0);
        for c in 0..self.wheel_count {
            let x = self.wheel_position(c, s);
            let inside = if self.vehicle.is_some() {
                x - half > 0.0 && x + half < self.track.length
            } else {
                (0.0..=self.track.length).contains(&x)
            };
            if !inside {
                let what = if self.vehicle.is_some() { format!("wheel[{}]", c + 1) } else { "the moving force".into() };
                return Err(Error::LeftTrack { what, position: x, rail_length: self.track.length, t });
            }
        }
        Ok(())
    }

    /// Contact of wheel `c` at state `y`: adds its load to `ws.modal_load`
    /// and records the result in `ws.contact[c]`.
    fn wheel_contact(&self, c: usize, y: &[f64], ws: &mut Workspace) {
        let lay = self.layout;
        let s = y[lay.distance()];
        let modal = &y[..lay.modes];
        let x_c = self.wheel_position(c, s);
        let Some(_) = self.vehicle else {
            // Moving force: a prescribed load at one point.
            self.track.mode_shapes(x_c, &mut ws.shapes);
            for (l, phi) in ws.modal_load.iter_mut().zip(&ws.shapes) {
                *l += self.moving_force * phi;
            }
            ws.contact[c] = WheelContact { force: self.moving_force, penetration: 0.0, edge_loaded: false };
            return;
        };
        let z_w = y[lay.vehicle_start() + dof::WHEEL + c];
        let theta = self.wheel_angle(c, s);
        let tread = &self.treads[c];
        let irregularity = self.inputs.rail_irregularity[c];
        // Geometry of the wheel at patch point i, everything but the rail.
        let gap = |i: usize| {
            let xi = self.patch.offsets[i];
            z_w - irregularity - self.patch.circle[i] - tread.deficit(theta + xi / self.radius)
        };
        let mut total = 0.0;
        let mut deepest = f64::NEG_INFINITY;
        let last = self.patch.len() - 1;
        let mut edge_loaded = false;
        let mut record = |i: usize, delta: f64, f: f64| {
            deepest = deepest.max(delta);
            if f > 0.0 {
                total += f;
                edge_loaded |= last > 0 && (i == 0 || i == last);
            }
        };
        match self.evaluation {
            PatchEvaluation::Direct => {
                for (i, &xi) in self.patch.offsets.iter().enumerate() {
                    self.track.mode_shapes(x_c + xi, &mut ws.shapes);
                    let delta = gap(i) - ModalTrack::displacement_from_shapes(&ws.shapes, modal);
                    let f = self.patch.law.force(delta);
                    record(i, delta, f);
                    if f > 0.0 {
                        for (l, phi) in ws.modal_load.iter_mut().zip(&ws.shapes) {
                            *l += f * phi;
                        }
                    }
                }
            }
            PatchEvaluation::Separable => {
                let sep = &mut ws.separable;
                sep.prepare(x_c, self.track.length, modal);
                for i in 0..self.patch.len() {
                    let row = self.patch_table.row(i);
                    let delta = gap(i) - sep.rail_displacement(row);
                    let f = self.patch.law.force(delta);
                    record(i, delta, f);
                    if f > 0.0 {
                        sep.add_force(row, f);
                    }
                }
                sep.add_modal_load(&mut ws.modal_load);
            }
        }
        ws.contact[c] = WheelContact { force: total, penetration: deepest, edge_loaded };
    }

    /// Masses of the position DOFs, for weighing static residuals.
    fn masses(&self) -> Vec<f64> {
        let mut m: Vec<f64> = self.track.masses().collect();
        if let Some(car) = &self.vehicle {
            m.extend(car.masses());
        }
        m
    }

    /// The static equilibrium state at distance `s` (model.md §6): zero
    /// velocities, positions solving `acceleration(y) = 0` by Newton's method
    /// on the very right-hand side used in time integration.
    pub fn static_equilibrium(&self, s: f64) -> Result<Vec<f64>> {
        let lay = self.layout;
        let np = lay.positions();
        let mut y = vec![0.0; lay.len()];
        y[lay.distance()] = s;
        let masses = self.masses();
        let mut ws = self.workspace();
        let mut dy = vec![0.0; lay.len()];
        if let Some(car) = &self.vehicle {
            // Start from the approach of a round wheel on an undeflected rail.
            let load = self.static_wheel_load();
            let approach = match self.patch.law {
                crate::contact::SpringLaw::Hertz { constant } => constant * load.powf(2.0 / 3.0),
                crate::contact::SpringLaw::Linear { .. } => {
                    invert_monotone(|d| self.patch.rigid_rail_force(d), load)
                }
            };
            let w = lay.vehicle_start();
            for c in 0..MAX_WHEELS {
                let e = self.treads[c].deficit(self.wheel_angle(c, s));
                y[w + dof::WHEEL + c] = approach + e + self.inputs.rail_irregularity[c];
            }
            let [zc, zt, beta] = car.static_suspension([y[w + dof::WHEEL], y[w + dof::WHEEL + 1]], self.inputs.external_force);
            y[w + dof::BODY] = zc;
            y[w + dof::BOGIE] = zt;
            y[w + dof::PITCH] = beta;
        }
        let residual = |y: &[f64], ws: &mut Workspace, dy: &mut [f64]| -> DVector<f64> {
            self.rhs(y, dy, ws);
            DVector::from_iterator(np, (0..np).map(|i| dy[np + i] * masses[i]))
        };
        let scale = self.static_wheel_load().abs().max(1.0);
        let mut r = residual(&y, &mut ws, &mut dy);
        for _iteration in 0..60 {
            if r.amax() <= 1e-10 * scale {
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
        if r.amax() <= 1e-7 * scale {
            return Ok(y);
        }
        Err(Error::NoEquilibrium {
            reason: format!("Newton iteration did not converge (largest residual force {:.3e} N)", r.amax()),
        })
    }

    /// Outputs at state `y` (model.md §8); `peak` is the peak contact force so far.
    pub fn outputs(&self, t: f64, y: &[f64], ws: &mut Workspace, observation_point: f64, peak: [f64; MAX_WHEELS]) -> Outputs {
        let mut dy = vec![0.0; y.len()];
        self.rhs(y, &mut dy, ws);
        let lay = self.layout;
        let np = lay.positions();
        let s = y[lay.distance()];
        let modal = &y[..lay.modes];
        let pos = self.track_state(y, 0);
        let vel = self.track_state(y, np);
        let j = self.track.nearest_sleeper(observation_point);
        let load = self.static_wheel_load();
        let mut wheels = [WheelOutputs::default(); MAX_WHEELS];
        for (c, w) in wheels.iter_mut().enumerate().take(self.wheel_count) {
            let x = self.wheel_position(c, s);
            let rail = self.track.displacement_at(modal, x);
            let contact = ws.contact[c];
            *w = WheelOutputs {
                contact_force: contact.force,
                force_ratio: contact.force / load,
                penetration: contact.penetration,
                in_contact: contact.force > 0.0,
                displacement: match self.vehicle {
                    Some(_) => y[lay.vehicle_start() + dof::WHEEL + c],
                    None => rail,
                },
                position: x,
                rail_displacement: rail,
                peak_contact_force: peak[c].max(contact.force),
            };
        }
        let vehicle = |d: usize| if self.vehicle.is_some() { y[lay.vehicle_start() + d] } else { 0.0 };
        Outputs {
            time: t,
            distance: s,
            wheel_count: self.wheel_count,
            wheels,
            rail_observed_displacement: self.track.displacement_at(modal, observation_point),
            sleeper_observed_displacement: pos.sleepers[j],
            railpad_observed_force: self.track.railpad_force(pos, vel, j),
            bogie_displacement: vehicle(dof::BOGIE),
            bogie_pitch: vehicle(dof::PITCH),
            body_displacement: vehicle(dof::BODY),
        }
    }

    fn track_state<'a>(&self, y: &'a [f64], offset: usize) -> TrackState<'a> {
        let lay = self.layout;
        TrackState {
            modal: &y[offset..offset + lay.modes],
            sleepers: &y[offset + lay.sleeper_start()..offset + lay.ballast_start()],
            ballast: &y[offset + lay.ballast_start()..offset + lay.vehicle_start()],
        }
    }
}

impl OdeSystem for System {
    type Workspace = Workspace;

    fn rhs(&self, y: &[f64], dy: &mut [f64], ws: &mut Workspace) {
        let lay = self.layout;
        let np = lay.positions();
        dy[..np].copy_from_slice(&y[np..2 * np]);
        ws.modal_load.fill(0.0);
        for c in 0..self.wheel_count {
            self.wheel_contact(c, y, ws);
        }
        let (_, acc) = dy.split_at_mut(np);
        let (acc_modal, rest) = acc.split_at_mut(lay.modes);
        let (acc_sleepers, rest) = rest.split_at_mut(lay.sleepers);
        let (acc_ballast, rest) = rest.split_at_mut(lay.sleepers);
        self.track.accelerations(
            self.track_state(y, 0),
            self.track_state(y, np),
            &ws.modal_load,
            &mut ws.track,
            TrackAccelerations { modal: acc_modal, sleepers: acc_sleepers, ballast: acc_ballast },
        );
        if let Some(car) = &self.vehicle {
            let v0 = lay.vehicle_start();
            car.accelerations(
                &y[v0..v0 + dof::COUNT],
                &y[np + v0..np + v0 + dof::COUNT],
                [ws.contact[0].force, ws.contact[1].force],
                self.inputs.external_force,
                &mut rest[..dof::COUNT],
            );
        }
        dy[lay.distance()] = self.inputs.speed;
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


//! The FE reference rail in time (model.md §9): the moving force or one
//! wheel ([`super::wheel`]) over [`FeTrack`], integrated by Newmark's
//! average acceleration method (`γ = 1/2`, `β = 1/4`) with the effective
//! matrix `M + γh C + βh² K` factored once (banded Cholesky); one step
//! allocates nothing.
//!
//! The FE rail has no rail damping: the modal damping ratio `ζ_r`
//! (`track.rail_damping_ratio`) is an extension of the modal model only, and
//! [`FeSimulation::new`] rejects a non-zero value. Like the modal
//! [`crate::Simulation`], a simulation starts in static equilibrium under the
//! load at its start position (model.md §6).

use super::band::BandCholesky;
use super::wheel::FeWheel;
use super::FeTrack;
use crate::error::{Error, Result};
use crate::outputs::{Outputs, WheelOutputs, MAX_WHEELS};
use crate::params::Params;
use crate::simulation::Driver;

/// Newmark's `γ` of the average acceleration method.
pub const NEWMARK_GAMMA: f64 = 0.5;
/// Newmark's `β` of the average acceleration method.
pub const NEWMARK_BETA: f64 = 0.25;

/// The wheel's state and its contact, beside the track's DOFs.
#[derive(Debug, Clone)]
struct WheelState {
    wheel: FeWheel,
    /// `z_w`, `ż_w`, `z̈_w` (down positive).
    displacement: f64,
    velocity: f64,
    acceleration: f64,
    force: f64,
    penetration: f64,
    peak_force: f64,
    peak_time: f64,
    peak_position: f64,
    /// Most Newton iterations one step's contact took so far.
    most_iterations: usize,
    /// Scratch: `(M + γhC + βh²K)⁻¹ Nᵀ(x)`, the accelerations under a unit contact force.
    unit_response: Vec<f64>,
}

/// A moving force or one wheel over the FE rail, integrated by Newmark's
/// average acceleration method: the reference for the modal [`crate::Simulation`].
#[derive(Debug, Clone)]
pub struct FeSimulation {
    params: Params,
    track: FeTrack,
    /// Factor of `M + γh C + βh² K`.
    effective: BandCholesky,
    step: f64,
    steps: u64,
    time: f64,
    distance: f64,
    start_position: f64,
    speed: f64,
    force: f64,
    wheel: Option<WheelState>,
    displacement: Vec<f64>,
    velocity: Vec<f64>,
    acceleration: Vec<f64>,
    /// Scratch: the right-hand side of the acceleration solve.
    rhs: Vec<f64>,
    /// Scratch: a matrix–vector product.
    product: Vec<f64>,
    /// Scratch of the hanging sleepers' iteration (model.md §2.4).
    gap_trial: [Vec<f64>; 2],
}

impl FeSimulation {
    /// Validates `params`, builds the FE rail of `track.rail_beam` with
    /// `elements_per_span` elements per span, factors the Newmark matrix for
    /// the fixed step `step` (s) and puts the rail (and the wheel) in static
    /// equilibrium under the load at its start position.
    ///
    /// The load is the moving force (`vehicle.model = moving_force`), or one
    /// wheel (`vehicle.model = wheelsets`, `vehicle.wheelsets = 1`,
    /// `contact.model = hertz`): the mass `vehicle.wheel_mass` under the
    /// constant `wheel[1].suspension_force`, with wheel 1's defects.
    ///
    /// Errors: any invalid parameter; another vehicle, more wheelsets, the
    /// Winkler contact or a rail irregularity with the wheel; a non-zero
    /// `track.rail_damping_ratio` (the FE rail has no rail damping);
    /// `fe.elements_per_span` outside its range; `fe.step` outside
    /// `[1e-7, 1e-3]` s.
    pub fn new(params: &Params, elements_per_span: usize, step: f64) -> Result<Self> {
        params.validate()?;
        let wheel = FeWheel::from_params(params)?;
        if params.track.kind != crate::params::TrackKind::Finite {
            return Err(Error::invalid(
                "track.kind",
                "moving",
                "finite: the finite element reference rail is the finite pinned track of track.sleepers (compare the moving track against a long finite modal track instead)",
            ));
        }
        if params.track.rail_damping_ratio != 0.0 {
            return Err(Error::invalid(
                "track.rail_damping_ratio",
                params.track.rail_damping_ratio,
                "0: the finite element reference rail has no rail damping",
            ));
        }
        let track = FeTrack::new(&params.track, elements_per_span)?;
        if wheel.is_some() && track.has_gaps() {
            return Err(Error::invalid(
                "track.voids",
                "given",
                "none with the FE rail's wheel (the hanging sleepers' iteration runs under the moving force only)",
            ));
        }
        if !(step.is_finite()
            && (crate::params::MIN_STEP..=crate::params::MAX_STEP).contains(&step))
        {
            return Err(Error::invalid("fe.step", step, "in [1e-7, 1e-3] s"));
        }
        let effective = track
            .mass()
            .combination(
                1.0,
                track.damping(),
                NEWMARK_GAMMA * step,
                track.stiffness(),
                NEWMARK_BETA * step * step,
            )
            .cholesky()
            .ok_or_else(|| Error::NoEquilibrium {
                reason: "the FE Newmark matrix M + γhC + βh²K is not positive definite".into(),
            })?;
        let start_position = params.vehicle.start_position(&params.track);
        let force = wheel
            .as_ref()
            .map_or(params.vehicle.moving_force, |w| w.static_load);
        let displacement = track.static_solution(start_position, force)?;
        let n = track.dofs();
        let wheel = wheel.map(|wheel| {
            // At rest on the rail: the static load's penetration below the rail and the tread.
            let rail = track.rail_displacement(&displacement, start_position);
            let penetration = wheel.static_penetration();
            WheelState {
                displacement: rail + wheel.deficit(0.0) + penetration,
                velocity: 0.0,
                acceleration: 0.0,
                force,
                penetration,
                peak_force: force,
                peak_time: 0.0,
                peak_position: start_position,
                most_iterations: 0,
                unit_response: vec![0.0; n],
                wheel,
            }
        });
        Ok(FeSimulation {
            params: params.clone(),
            effective,
            step,
            steps: 0,
            time: 0.0,
            distance: 0.0,
            start_position,
            speed: params.speed.0,
            force,
            wheel,
            displacement,
            velocity: vec![0.0; n],
            // In static equilibrium K u = f and u̇ = 0, so M ü = 0.
            acceleration: vec![0.0; n],
            rhs: vec![0.0; n],
            product: vec![0.0; n],
            gap_trial: [vec![0.0; n], vec![0.0; n]],
            track,
        })
    }

    /// The parameters this simulation was built from.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// The FE rail.
    pub fn track(&self) -> &FeTrack {
        &self.track
    }

    /// The fixed Newmark step `h`, s.
    pub fn step_size(&self) -> f64 {
        self.step
    }

    /// Newmark steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// DOF displacements `u` (layout in [`FeTrack`]).
    pub fn displacement(&self) -> &[f64] {
        &self.displacement
    }

    /// DOF velocities `u̇`.
    pub fn velocity(&self) -> &[f64] {
        &self.velocity
    }

    /// Position of the moving force (or the wheel's contact), m.
    pub fn load_position(&self) -> f64 {
        self.start_position + self.distance
    }

    /// The contact force on the rail now, N: the moving force, or the wheel's Hertz force.
    pub fn contact_force(&self) -> f64 {
        self.wheel.as_ref().map_or(self.force, |w| w.force)
    }

    /// The most Newton iterations one step's contact equation took so far
    /// (0 for the moving force).
    pub fn most_contact_iterations(&self) -> usize {
        self.wheel.as_ref().map_or(0, |w| w.most_iterations)
    }

    fn check_on_track(&self, x: f64, t: f64) -> Result<()> {
        if (0.0..=self.track.length()).contains(&x) {
            Ok(())
        } else {
            let what = if self.wheel.is_some() {
                "wheel[1]"
            } else {
                "the moving force"
            };
            Err(Error::LeftTrack {
                what: what.into(),
                position: x,
                reach: 0.0,
                rail_length: self.track.length(),
                t,
            })
        }
    }

    /// `rhs −= C ṽ + K ũ` at the predicted state.
    fn subtract_internal_forces(&mut self) {
        self.track
            .damping()
            .mul_vec(&self.velocity, &mut self.product);
        for (r, p) in self.rhs.iter_mut().zip(&self.product) {
            *r -= p;
        }
        self.track
            .stiffness()
            .mul_vec(&self.displacement, &mut self.product);
        for (r, p) in self.rhs.iter_mut().zip(&self.product) {
            *r -= p;
        }
    }

    /// One Newmark step of size `h` (predictor, acceleration solve,
    /// corrector); allocates nothing. With a wheel, the step's contact
    /// force is solved with it (implicit, [`super::wheel`]).
    pub fn newmark_step(&mut self) -> Result<()> {
        let h = self.step;
        let next_distance = self.distance + self.speed * h;
        let x = self.start_position + next_distance;
        self.check_on_track(x, (self.steps + 1) as f64 * h)?;
        // Predictor: ũ = u + h u̇ + (1/2 − β) h² ü, ṽ = u̇ + (1 − γ) h ü.
        let du = (0.5 - NEWMARK_BETA) * h * h;
        let dv = (1.0 - NEWMARK_GAMMA) * h;
        for ((u, v), a) in self
            .displacement
            .iter_mut()
            .zip(&mut self.velocity)
            .zip(&self.acceleration)
        {
            *u += h * *v + du * a;
            *v += dv * a;
        }
        // (M + γhC + βh²K) ü = f − C ṽ − K ũ
        self.rhs.fill(0.0);
        if self.wheel.is_none() {
            self.track.add_point_load(x, self.force, &mut self.rhs);
            self.subtract_internal_forces();
            if self.track.has_gaps() {
                self.track.gap_step(&self.effective, h, (&self.displacement, &self.velocity), &self.rhs, &mut self.acceleration, &mut self.gap_trial)?;
                self.rhs.copy_from_slice(&self.acceleration);
            } else {
                self.effective.solve_in_place(&mut self.rhs);
            }
        } else {
            // ü = ü₀ + F·g with ü₀ the accelerations without contact and
            // g the response to a unit force at x: the rail under the
            // wheel and the wheel end the step affine in F.
            self.subtract_internal_forces();
            self.effective.solve_in_place(&mut self.rhs);
            let cu = NEWMARK_BETA * h * h;
            let w = self.wheel.as_mut().expect("the wheel is there");
            w.displacement += h * w.velocity + du * w.acceleration;
            w.velocity += dv * w.acceleration;
            w.unit_response.fill(0.0);
            self.track.add_point_load(x, 1.0, &mut w.unit_response);
            self.effective.solve_in_place(&mut w.unit_response);
            let rail_free = self.track.rail_displacement(&self.displacement, x)
                + cu * self.track.rail_displacement(&self.rhs, x);
            let rail_per_force = cu * self.track.rail_displacement(&w.unit_response, x);
            let wheel_free = w.displacement + cu * w.wheel.acceleration(0.0);
            let free = wheel_free - rail_free - w.wheel.deficit(next_distance);
            let compliance = rail_per_force + cu / w.wheel.mass;
            let (penetration, iterations) = w.wheel.solve_contact(free, compliance);
            w.force = w.wheel.contact_force(penetration);
            w.penetration = penetration;
            w.most_iterations = w.most_iterations.max(iterations);
            w.acceleration = w.wheel.acceleration(w.force);
            w.displacement += cu * w.acceleration;
            w.velocity += NEWMARK_GAMMA * h * w.acceleration;
            if w.force > w.peak_force {
                (w.peak_force, w.peak_time, w.peak_position) =
                    (w.force, (self.steps + 1) as f64 * h, x);
            }
            for (a, g) in self.rhs.iter_mut().zip(&w.unit_response) {
                *a += w.force * g;
            }
        }
        self.acceleration.copy_from_slice(&self.rhs);
        // Corrector: u = ũ + βh² ü, u̇ = ṽ + γh ü.
        let cu = NEWMARK_BETA * h * h;
        let cv = NEWMARK_GAMMA * h;
        for ((u, v), a) in self
            .displacement
            .iter_mut()
            .zip(&mut self.velocity)
            .zip(&self.acceleration)
        {
            *u += cu * a;
            *v += cv * a;
        }
        self.steps += 1;
        self.distance = next_distance;
        Ok(())
    }

    fn wheel_outputs(&self) -> WheelOutputs {
        let x = self.load_position();
        let rail = self.track.rail_displacement(&self.displacement, x);
        match &self.wheel {
            None => WheelOutputs {
                contact_force: self.force,
                force_ratio: 1.0,
                penetration: 0.0,
                in_contact: true,
                displacement: rail,
                velocity: self.track.rail_displacement(&self.velocity, x),
                position: x,
                rail_displacement: rail,
                // A constant force: its peak is where it started.
                peak_contact_force: self.force,
                peak_force_ratio: 1.0,
                peak_time: 0.0,
                peak_position: x - self.distance,
                // The rail's acceleration at the force, as the modal track's.
                acceleration: self.track.rail_displacement(&self.acceleration, x),
            },
            Some(w) => {
                let load = w.wheel.static_load;
                WheelOutputs {
                    contact_force: w.force,
                    force_ratio: w.force / load,
                    penetration: w.penetration,
                    in_contact: w.force > 0.0,
                    displacement: w.displacement,
                    velocity: w.velocity,
                    position: x,
                    rail_displacement: rail,
                    // The largest of the steps' forces (not refined inside the steps).
                    peak_contact_force: w.peak_force,
                    peak_force_ratio: w.peak_force / load,
                    peak_time: w.peak_time,
                    peak_position: w.peak_position,
                    acceleration: w.acceleration,
                }
            }
        }
    }
}

impl Driver for FeSimulation {
    fn time(&self) -> f64 {
        self.time
    }

    /// Advances to `t`, which must be a whole number of steps `h` from
    /// `t = 0` (the Newmark matrix is factored once, for `h`).
    fn step_to(&mut self, t: f64) -> Result<()> {
        let grid = t / self.step;
        let target = grid.round();
        if !(t.is_finite() && target >= self.steps as f64) || t < self.time {
            return Err(Error::TimeBackwards {
                requested: t,
                current: self.time,
            });
        }
        if (grid - target).abs() > 1e-6 * target.max(1.0) {
            return Err(Error::invalid(
                "time",
                t,
                &format!(
                    "a whole number of FE steps h = {} s (the Newmark matrix is factored for h)",
                    self.step
                ),
            ));
        }
        let cap = crate::simulation::MAX_SUBSTEPS;
        if target - self.steps as f64 > cap as f64 {
            return Err(Error::invalid(
                "time",
                t,
                &format!(
                    "at most {cap} FE steps of h = {} s beyond the current time {} s in one call",
                    self.step, self.time
                ),
            ));
        }
        let target = target as u64;
        while self.steps < target {
            self.newmark_step()?;
        }
        let wheel_finite = self
            .wheel
            .as_ref()
            .is_none_or(|w| w.displacement.is_finite() && w.velocity.is_finite());
        if !(wheel_finite
            && self
                .displacement
                .iter()
                .chain(&self.velocity)
                .all(|v| v.is_finite()))
        {
            return Err(Error::NonFinite { t });
        }
        self.time = t;
        Ok(())
    }

    fn outputs(&self) -> Outputs {
        let x_obs = self.params.observation_point;
        let j = self.track.nearest_sleeper(x_obs);
        let mut wheels = [WheelOutputs::default(); MAX_WHEELS];
        wheels[0] = self.wheel_outputs();
        Outputs {
            time: self.time,
            distance: self.distance,
            wheel_count: 1,
            wheels,
            rail_observed_displacement: self.track.rail_displacement(&self.displacement, x_obs),
            sleeper_observed_displacement: self.displacement[self.track.sleeper_dofs(j).sleeper],
            railpad_observed_force: self
                .track
                .railpad_force(&self.displacement, &self.velocity, j),
            bogies: Default::default(),
            bodies: Default::default(),
            sensor_count: 0,
            sensors: Default::default(),
        }
    }
}

//! The outputs (model.md §8): each wheel's contact, its rail and its peak,
//! the bogies and bodies, the observation point and the wayside sensors,
//! read from a state of the composed [`System`] and the contact its
//! right-hand side found. Nothing in the system depends on it.

use super::sensors::TrackPoint;
use super::workspace::{WheelContact, Workspace};
use super::System;
use crate::limits::MAX_WHEELS;
use crate::outputs::{BodyOutputs, BogieOutputs, Outputs, Peak, SensorOutputs, WheelOutputs, MAX_SENSORS};

impl System {
    /// Outputs at state `y` (model.md §8); `peak` is each wheel's peak contact force so far.
    pub fn outputs(&self, t: f64, y: &[f64], ws: &mut Workspace, observation_point: f64, peak: &[Peak; MAX_WHEELS]) -> Outputs {
        let mut out = Outputs::default();
        self.outputs_into(t, y, ws, observation_point, peak, &mut out);
        out
    }

    /// [`Self::outputs`] written into `out` (in place: the outputs of 32
    /// wheels and 16 sensors are some 5 KB, and copies of them cost the
    /// Hertz contact's run about 4 %). The slots beyond this system's wheels,
    /// bogies, bodies and sensors are left as they are: 0 in a default
    /// `out` or one this system wrote.
    pub fn outputs_into(&self, t: f64, y: &[f64], ws: &mut Workspace, observation_point: f64, peak: &[Peak; MAX_WHEELS], out: &mut Outputs) {
        if self.vehicle.is_none() {
            // The moving force's contact is the force itself: no evaluation needed.
            // Sensors need the rail's accelerations: one right-hand side.
            // The sensors and the force's `wheel[1].acceleration` need the
            // rail's accelerations: one right-hand side.
            let mut dy = std::mem::take(&mut ws.derivative);
            self.evaluate(y, &mut dy, ws, true);
            ws.contact[0] = WheelContact { force: self.moving_force, penetration: 0.0, edge_loaded: false, rail_displacement: f64::NAN };
            self.outputs_of_contact(t, y, ws, observation_point, peak, Some((&dy[..], true)), out);
            ws.derivative = dy;
            return;
        }
        let mut dy = std::mem::take(&mut ws.derivative);
        self.outputs_and_derivative(t, y, ws, observation_point, peak, &mut dy, true, out);
        ws.derivative = dy;
    }

    /// [`Self::outputs_into`], also writing the right-hand side at `y` into `dy`:
    /// `f(y)` with `rail_bending`, else the exponential method's `N(y)`, so
    /// that an integrator can start its next step from it.
    #[allow(clippy::too_many_arguments)]
    pub fn outputs_and_derivative(
        &self,
        t: f64,
        y: &[f64],
        ws: &mut Workspace,
        observation_point: f64,
        peak: &[Peak; MAX_WHEELS],
        dy: &mut [f64],
        rail_bending: bool,
        out: &mut Outputs,
    ) {
        ws.exhaustive = true;
        self.evaluate(y, dy, ws, rail_bending);
        ws.exhaustive = false;
        self.outputs_of_contact(t, y, ws, observation_point, peak, Some((&*dy, rail_bending)), out);
    }

    /// The rail's vertical acceleration `Σ φ_k q̈_k` at track point `x` of
    /// block `b` ([`Self::modal_rail_acceleration`]); `shapes` is scratch
    /// for the mode shapes.
    fn rail_acceleration_at(&self, y: &[f64], derivative: (&[f64], bool), b: usize, x: f64, shapes: &mut [f64]) -> f64 {
        self.track.mode_shapes(x, shapes);
        self.modal_rail_acceleration(shapes, y, derivative, b)
    }

    /// `Σ φ_k q̈_k` over block `b`'s modes with the mode shapes `shapes` at
    /// a point, from the right-hand side `dy` at `y`: with the rail's
    /// bending when `full`, else the modes' own stiffness and damping are
    /// added back (the moving force's force and the sensors alike).
    fn modal_rail_acceleration(&self, shapes: &[f64], y: &[f64], (dy, full): (&[f64], bool), b: usize) -> f64 {
        let np = self.layout.positions();
        let modal = self.layout.modal_range(b);
        let (q, qd, qdd) = (&y[modal.clone()], &y[np + modal.start..np + modal.end], &dy[np + modal.start..np + modal.end]);
        let (stiffness, damping) = (&self.oscillators.stiffness[modal.clone()], &self.oscillators.damping[modal]);
        shapes
            .iter()
            .enumerate()
            .map(|(k, phi)| phi * if full { qdd[k] } else { qdd[k] - stiffness[k] * q[k] - damping[k] * qd[k] })
            .sum()
    }

    /// The outputs at state `y` given the contact results in `ws.contact`;
    /// `derivative` is the right-hand side at `y` (with `rail_bending`, or
    /// without: then the modes' own stiffness and damping are added back for
    /// the sensors' rail accelerations), `None` when no output needs it
    /// (then the accelerations are 0). The vehicle's accelerations are its
    /// velocity rates in `derivative`: its equations of motion at `y`.
    /// Written into `out`; the slots beyond this system's wheels, bogies,
    /// bodies and sensors are 0.
    #[allow(clippy::too_many_arguments)]
    fn outputs_of_contact(
        &self,
        t: f64,
        y: &[f64],
        ws: &mut Workspace,
        observation_point: f64,
        peak: &[Peak; MAX_WHEELS],
        derivative: Option<(&[f64], bool)>,
        out: &mut Outputs,
    ) {
        let lay = self.layout;
        let s = y[lay.distance()];
        if out.wheel_count != self.wheel_count || out.sensor_count != self.sensors.count() {
            // Outputs of another system: every slot from 0.
            *out = Outputs::default();
        }
        for (c, w) in out.wheels.iter_mut().enumerate().take(self.wheel_count) {
            let x = self.wheel_position(c, s);
            let contact = ws.contact[c];
            let rail = match contact.rail_displacement.is_nan() {
                true => self.track.displacement_at(&y[lay.modal_range(self.windows.block_of(c))], self.rail_position(c, s)),
                false => contact.rail_displacement,
            };
            let load = self.static_wheel_load(c);
            let np = lay.positions();
            *w = WheelOutputs {
                contact_force: contact.force,
                force_ratio: contact.force / load,
                penetration: contact.penetration,
                in_contact: contact.force > 0.0,
                displacement: match self.vehicle {
                    Some(_) => y[self.wheel_index(c)],
                    None => rail,
                },
                velocity: match self.vehicle {
                    Some(_) => y[np + self.wheel_index(c)],
                    None => {
                        let modes = lay.modal_range(self.windows.block_of(c));
                        self.track.displacement_at(&y[np + modes.start..np + modes.end], self.rail_position(c, s))
                    }
                },
                position: x,
                rail_displacement: rail,
                peak_contact_force: peak[c].force,
                peak_force_ratio: peak[c].force / load,
                peak_time: peak[c].time,
                peak_position: self.wheel_position(c, peak[c].distance),
                acceleration: match (derivative, self.vehicle.is_some()) {
                    (None, _) => 0.0,
                    (Some((dy, _)), true) => dy[lay.positions() + self.wheel_index(c)],
                    (Some(d), false) => self.rail_acceleration_at(y, d, self.windows.block_of(c), self.rail_position(c, s), &mut ws.shapes),
                },
            };
            if contact.force > peak[c].force {
                // The current state is a sample the stepping has not seen yet.
                w.peak_contact_force = contact.force;
                w.peak_force_ratio = contact.force / load;
                w.peak_time = t;
                w.peak_position = x;
            }
        }
        if let Some(vehicle) = &self.vehicle {
            let v0 = lay.vehicle_start();
            // Accelerations: the velocity part of the right-hand side.
            let a0 = lay.positions() + v0;
            let acceleration = |i: usize| derivative.map_or(0.0, |(dy, _)| dy[a0 + i]);
            for (b, bogie) in out.bogies.iter_mut().enumerate().take(vehicle.bogies()) {
                let (z, beta) = vehicle.bogie_dofs(b);
                *bogie = BogieOutputs { displacement: y[v0 + z], pitch: y[v0 + beta], acceleration: acceleration(z) };
            }
            for (c, body) in out.bodies.iter_mut().enumerate().take(vehicle.bodies()) {
                let (z, beta) = vehicle.body_dofs(c);
                *body = BodyOutputs { displacement: y[v0 + z], pitch: beta.map_or(0.0, |b| y[v0 + b]), acceleration: acceleration(z) };
            }
        }
        // The observation point: 0 where the track does not cover it (as a sensor).
        let (rail_observed, sleeper_observed, railpad_observed) = match self.covers(observation_point) {
            true => self.observe(y, observation_point, ws),
            false => (0.0, 0.0, 0.0),
        };
        out.time = t;
        out.distance = s;
        out.wheel_count = self.wheel_count;
        out.rail_observed_displacement = rail_observed;
        out.sleeper_observed_displacement = sleeper_observed;
        out.railpad_observed_force = railpad_observed;
        out.sensor_count = self.sensors.count();
        self.sensor_outputs(y, derivative, &mut out.sensors);
    }

    /// Each sensor's rail displacement `Σ φ_k(x_s) q_k`, rail acceleration
    /// `Σ φ_k(x_s) q̈_k` (the full modal accelerations) and nearest pad force.
    fn sensor_outputs(&self, y: &[f64], derivative: Option<(&[f64], bool)>, out: &mut [SensorOutputs; MAX_SENSORS]) {
        let lay = self.layout;
        let np = lay.positions();
        for (o, places) in out.iter_mut().zip(self.sensors.places()) {
            *o = SensorOutputs::default(); // a sensor the track does not cover
            // Every block whose rail holds the sensor adds its share (model.md §2.2).
            for (i, TrackPoint { block, shapes, sleeper }) in places.iter().enumerate() {
                let modal = lay.modal_range(*block);
                let q = &y[modal];
                let (pos, vel) = (self.layout.block_state(y, 0, *block), self.layout.block_state(y, np, *block));
                let acceleration = derivative.map_or(0.0, |d| self.modal_rail_acceleration(shapes, y, d, *block));
                let share = SensorOutputs {
                    rail_displacement: crate::track::modal::dot(shapes, q),
                    rail_acceleration: acceleration,
                    railpad_force: self.track.railpad_force_on(self.block_supports(*block), pos, vel, *sleeper),
                    covered: true,
                    gap_closed: self.track.gap_closed_on(self.block_supports(*block), pos, *sleeper),
                };
                if i == 0 {
                    *o = share;
                } else {
                    o.rail_displacement += share.rail_displacement;
                    o.rail_acceleration += share.rail_acceleration;
                    o.railpad_force += share.railpad_force;
                    o.gap_closed &= share.gap_closed;
                }
            }
        }
    }

    /// The rail displacement, the nearest sleeper's displacement and its pad
    /// force at the track point `x` (covered by the track): the sums over
    /// every block whose rail holds it (model.md §2.2).
    fn observe(&self, y: &[f64], x: f64, ws: &mut Workspace) -> (f64, f64, f64) {
        let np = self.layout.positions();
        let mut sums: Option<(f64, f64, f64)> = None;
        for b in (0..self.layout.blocks).filter(|&b| self.block_holds(b, x, 0.0)) {
            let (pos, vel) = (self.layout.block_state(y, 0, b), self.layout.block_state(y, np, b));
            let (u, j) = (x - self.block_origin(b), self.nearest_sleeper(b, x));
            let rail = match sums {
                None => {
                    // The blocks are the same track: shapes at `u` serve any of them.
                    if ws.observation_point != u {
                        self.track.mode_shapes(u, &mut ws.observation_shapes);
                        ws.observation_point = u;
                    }
                    crate::track::modal::dot(&ws.observation_shapes, pos.modal)
                }
                Some(_) => self.track.displacement_at(pos.modal, u),
            };
            let share = (rail, self.track.sleeper_displacement(pos, j), self.track.railpad_force_on(self.block_supports(b), pos, vel, j));
            sums = Some(match sums {
                None => share,
                Some((r, z, f)) => (r + share.0, z + share.1, f + share.2),
            });
        }
        sums.unwrap_or((0.0, 0.0, 0.0))
    }
}

//! The 5-DOF half vehicle (model.md §3): car body bounce `z_c`, bogie bounce
//! `z_t` and pitch `β_t` (positive when the front end goes down) and two
//! wheels `z_w1`, `z_w2`, all positive downward, gravity in +z.

use crate::params::{VehicleParams, GRAVITY};

/// Index of each vehicle DOF inside the vehicle block of the state.
pub mod dof {
    /// Car body bounce `z_c`.
    pub const BODY: usize = 0;
    /// Bogie bounce `z_t`.
    pub const BOGIE: usize = 1;
    /// Bogie pitch `β_t`.
    pub const PITCH: usize = 2;
    /// Front wheel `z_w1`; the rear wheel follows.
    pub const WHEEL: usize = 3;
    /// Number of vehicle DOFs.
    pub const COUNT: usize = 5;
}

/// Half car masses and suspensions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HalfCar {
    body_mass: f64,
    bogie_mass: f64,
    bogie_inertia: f64,
    wheel_mass: f64,
    primary_stiffness: f64,
    primary_damping: f64,
    secondary_stiffness: f64,
    secondary_damping: f64,
    half_wheelbase: f64,
}

impl HalfCar {
    /// The half car of validated vehicle parameters.
    pub fn new(p: &VehicleParams) -> Self {
        HalfCar {
            body_mass: p.body_mass,
            bogie_mass: p.bogie_mass,
            bogie_inertia: p.bogie_inertia,
            wheel_mass: p.wheel_mass,
            primary_stiffness: p.primary_stiffness,
            primary_damping: p.primary_damping,
            secondary_stiffness: p.secondary_stiffness,
            secondary_damping: p.secondary_damping,
            half_wheelbase: p.half_wheelbase,
        }
    }

    /// Masses (inertia for the pitch) in DOF order.
    pub fn masses(&self) -> [f64; dof::COUNT] {
        [self.body_mass, self.bogie_mass, self.bogie_inertia, self.wheel_mass, self.wheel_mass]
    }

    /// Accelerations of the five DOFs given positions `z`, velocities `v`,
    /// the total contact force of each wheel and the external body force.
    pub fn accelerations(
        &self,
        z: &[f64],
        v: &[f64],
        contact_force: [f64; 2],
        external_force: f64,
        acc: &mut [f64],
    ) {
        use dof::*;
        let lt = self.half_wheelbase;
        let secondary = self.secondary_stiffness * (z[BODY] - z[BOGIE])
            + self.secondary_damping * (v[BODY] - v[BOGIE]);
        let primary = |sign: f64, w: usize| {
            self.primary_stiffness * (z[BOGIE] + sign * lt * z[PITCH] - z[w])
                + self.primary_damping * (v[BOGIE] + sign * lt * v[PITCH] - v[w])
        };
        let front = primary(1.0, WHEEL);
        let rear = primary(-1.0, WHEEL + 1);
        acc[BODY] = GRAVITY + (external_force - secondary) / self.body_mass;
        acc[BOGIE] = GRAVITY + (secondary - front - rear) / self.bogie_mass;
        acc[PITCH] = lt * (rear - front) / self.bogie_inertia;
        acc[WHEEL] = GRAVITY + (front - contact_force[0]) / self.wheel_mass;
        acc[WHEEL + 1] = GRAVITY + (rear - contact_force[1]) / self.wheel_mass;
    }

    /// Suspension positions in static equilibrium for given wheel positions:
    /// `[z_c, z_t, β_t]` from the known suspension forces.
    pub fn static_suspension(&self, wheel: [f64; 2], external_force: f64) -> [f64; 3] {
        let secondary = self.body_mass * GRAVITY + external_force;
        let primary = 0.5 * (self.bogie_mass * GRAVITY + secondary);
        let front_end = wheel[0] + primary / self.primary_stiffness;
        let rear_end = wheel[1] + primary / self.primary_stiffness;
        let bogie = 0.5 * (front_end + rear_end);
        let pitch = (front_end - rear_end) / (2.0 * self.half_wheelbase);
        [bogie + secondary / self.secondary_stiffness, bogie, pitch]
    }
}

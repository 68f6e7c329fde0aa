//! One wheel on the FE reference rail (model.md §9): an unsprung mass `m_w`
//! under a constant suspension force `F_s` (a single bare wheelset,
//! model.md §3.4), in Hertz contact with the rail (§5), its tread out of
//! round as [`crate::wheel::WheelTread`] describes it (§4).
//!
//! The contact force is implicit in the Newmark step: the step's rail
//! deflection under the wheel and the wheel's displacement are both affine
//! in the step's contact force `F` (the track is linear), so the
//! penetration is `δ(F) = δ₀ − c·F` and `F = (δ/G)^{3/2}` is one scalar
//! equation, solved by Newton's method in `δ` to rounding.

use crate::contact::SpringLaw;
use crate::error::{Error, Result};
use crate::params::{ContactModel, Params, VehicleModel, GRAVITY};
use crate::wheel::WheelTread;

/// Most Newton iterations of the step's contact equation (it converges
/// monotonically, quadratically near the root: a handful suffice).
pub const MAX_CONTACT_ITERATIONS: usize = 60;

/// One wheel and its contact with the FE rail.
#[derive(Debug, Clone)]
pub struct FeWheel {
    /// Wheel mass `m_w`, kg.
    pub mass: f64,
    /// Constant force of the vehicle above `F_s`, N, down.
    pub suspension_force: f64,
    /// Static wheel load `P_w = m_w g + F_s`, N.
    pub static_load: f64,
    /// Wheel radius `R`, m.
    pub radius: f64,
    /// The wheel's rotation angle at the start, rad.
    pub initial_angle: f64,
    law: SpringLaw,
    tread: WheelTread,
}

impl FeWheel {
    /// The wheel of validated `params` when the vehicle is one bare
    /// wheelset (`vehicle.model = wheelsets`, `vehicle.wheelsets = 1`);
    /// `None` for the moving force. Errors name what the FE rail does not
    /// support: other vehicles, more wheelsets, the Winkler bedding, a rail
    /// irregularity.
    pub fn from_params(params: &Params) -> Result<Option<Self>> {
        let v = &params.vehicle;
        match v.model {
            VehicleModel::MovingForce => return Ok(None),
            VehicleModel::Wheelsets => {}
            other => {
                let name = match other {
                    VehicleModel::HalfCar => "half_car",
                    VehicleModel::FullCar => "full_car",
                    _ => "train",
                };
                return Err(Error::invalid(
                    "vehicle.model",
                    name,
                    "moving_force, or wheelsets with vehicle.wheelsets = 1: the finite element reference rail carries the moving force or one wheel",
                ));
            }
        }
        if v.wheelsets != 1 {
            return Err(Error::invalid(
                "vehicle.wheelsets",
                v.wheelsets,
                "1: the finite element reference rail carries one wheel",
            ));
        }
        if params.contact.model != ContactModel::Hertz {
            return Err(Error::invalid(
                "contact.model",
                "winkler",
                "hertz: the wheel on the finite element reference rail has a Hertz contact",
            ));
        }
        if params.track.irregularity.is_some() {
            return Err(Error::invalid(
                "track.irregularity",
                "given",
                "none: the finite element reference rail has a smooth rail",
            ));
        }
        let radius = v.wheel_radius;
        Ok(Some(FeWheel {
            mass: v.wheel_mass,
            suspension_force: v.suspension_force[0],
            static_load: v.static_wheel_load(0),
            radius,
            initial_angle: v.initial_angle[0],
            law: SpringLaw::Hertz {
                constant: params.contact.hertz_constant_for(radius),
            },
            tread: WheelTread::new(&params.wheels[0], radius),
        }))
    }

    /// The tread's radius deficit under the contact after travelling `s`, m
    /// (the wheel rolls without slip: `θ = θ₀ + s/R`, as the modal system's).
    pub fn deficit(&self, s: f64) -> f64 {
        self.tread.deficit(self.initial_angle + s / self.radius)
    }

    /// The wheel's acceleration `z̈_w = g + (F_s − F)/m_w` under contact force `force`, m/s².
    pub fn acceleration(&self, force: f64) -> f64 {
        GRAVITY + (self.suspension_force - force) / self.mass
    }

    /// Hertz force at penetration `delta`, N (0 when separated).
    pub fn contact_force(&self, delta: f64) -> f64 {
        self.law.force(delta)
    }

    /// The penetration that carries the static load, `G·P_w^{2/3}`, m.
    pub fn static_penetration(&self) -> f64 {
        self.law.penetration(self.static_load)
    }

    /// Solves `δ = δ₀ − c·F(δ)` with the Hertz `F(δ)` (`compliance = c > 0`):
    /// the penetration and the number of Newton iterations. Newton's method
    /// on the convex increasing `δ + c F(δ) − δ₀` from `δ₀` approaches the
    /// root from above without overshoot.
    pub fn solve_contact(&self, free_penetration: f64, compliance: f64) -> (f64, usize) {
        if free_penetration <= 0.0 {
            return (free_penetration, 0);
        }
        let mut delta = free_penetration;
        for iteration in 1..=MAX_CONTACT_ITERATIONS {
            let residual = delta + compliance * self.law.force(delta) - free_penetration;
            let step = residual / (1.0 + compliance * self.law.stiffness(delta));
            delta -= step;
            if step.abs() <= 1e-15 * free_penetration || delta <= 0.0 {
                return (delta.max(0.0), iteration);
            }
        }
        (delta, MAX_CONTACT_ITERATIONS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The step's contact equation is solved to rounding.
    #[test]
    fn contact_equation_is_solved() {
        let mut p = Params::default();
        p.vehicle.model = VehicleModel::Wheelsets;
        p.vehicle.wheelsets = 1;
        p.contact.model = ContactModel::Hertz;
        let wheel = FeWheel::from_params(&p).unwrap().unwrap();
        for (free, c) in [(1e-4, 1e-9), (5e-5, 1e-8), (2e-3, 1e-10)] {
            let (delta, iterations) = wheel.solve_contact(free, c);
            assert!(iterations < 20, "{iterations} iterations");
            let residual = delta + c * wheel.contact_force(delta) - free;
            assert!(
                residual.abs() <= 1e-14 * free,
                "residual {residual:e} of {free:e}"
            );
        }
        assert_eq!(wheel.solve_contact(-1e-5, 1e-9).0, -1e-5);
    }
}

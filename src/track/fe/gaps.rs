//! Hanging sleepers on the FE reference rail (model.md §2.4, §9): the
//! ballast spring and damper of a sleeper with a gap `g` are left out of
//! the matrices and act as a force of their own,
//! `G = max(0, k_s (δ − g) + c_s δ̇)` while `δ = Z_s − Z_b > g`, else 0,
//! as on the modal track. The static solution finds which gaps close by
//! an active set (each closed gap a spring with its offset, refactored
//! until no gap changes); a Newmark step solves for the gaps' forces by a
//! fixed-point iteration at the end of the step (the forces change with
//! the state by `βh² k_s/m ≈ 3e-3` per iteration at the default step, so
//! a few iterations reach rounding).

use super::{BandCholesky, FeTrack, NEWMARK_BETA, NEWMARK_GAMMA};
use crate::error::{Error, Result};

/// Most active-set rounds of the static solution.
const MAX_STATIC_ROUNDS: usize = 100;

/// Most fixed-point iterations of one Newmark step's gap forces.
const MAX_STEP_ITERATIONS: usize = 200;

impl FeTrack {
    /// Whether any sleeper hangs over a gap.
    pub fn has_gaps(&self) -> bool {
        self.sleeper_supports.iter().any(|s| s.gap.is_some())
    }

    /// The gap under sleeper `j` (0-based), m, if it hangs.
    pub fn gap(&self, j: usize) -> Option<f64> {
        self.sleeper_supports[j].gap
    }

    /// Whether the gap under sleeper `j` is closed in `u` (always without a gap).
    pub fn gap_closed(&self, u: &[f64], j: usize) -> bool {
        let s = self.supports[j];
        self.gap(j).is_none_or(|g| u[s.sleeper] - u[s.ballast] > g)
    }

    /// The ballast force under sleeper `j`, N, compression positive.
    pub fn ballast_force(&self, u: &[f64], v: &[f64], j: usize) -> f64 {
        let (s, t) = (self.supports[j], &self.sleeper_supports[j]);
        let (d, dv) = (u[s.sleeper] - u[s.ballast], v[s.sleeper] - v[s.ballast]);
        let linear = t.ballast_stiffness * d + t.ballast_damping * dv;
        match t.gap {
            None => linear,
            Some(g) if d > g => (linear - t.ballast_stiffness * g).max(0.0),
            Some(_) => 0.0,
        }
    }

    /// `f += ` the hanging sleepers' ballast forces `G` of `(u, v)`: `−G` on
    /// the sleeper, `+G` on the ballast.
    fn add_gap_forces(&self, u: &[f64], v: &[f64], f: &mut [f64]) {
        for (j, s) in self.supports.iter().enumerate() {
            if self.sleeper_supports[j].gap.is_some() {
                let g = self.ballast_force(u, v, j);
                f[s.sleeper] -= g;
                f[s.ballast] += g;
            }
        }
    }

    /// The static solution under a point force with hanging sleepers: every
    /// gap taken closed (a spring with its offset) or open until none
    /// changes.
    pub(super) fn static_solution_with_gaps(&self, x: f64, force: f64) -> Result<Vec<f64>> {
        let m = self.sleepers;
        let mut closed = vec![false; m];
        for _ in 0..MAX_STATIC_ROUNDS {
            let mut k = self.stiffness.clone();
            let mut u = vec![0.0; self.dofs()];
            self.add_point_load(x, force, &mut u);
            for (j, s) in self.supports.iter().enumerate() {
                let t = &self.sleeper_supports[j];
                if let (Some(g), true) = (t.gap, closed[j]) {
                    k.add(s.sleeper, s.sleeper, t.ballast_stiffness);
                    k.add(s.ballast, s.ballast, t.ballast_stiffness);
                    k.add(s.sleeper, s.ballast, -t.ballast_stiffness);
                    // k_s (Z_s − Z_b − g): the offset as a load.
                    u[s.sleeper] += t.ballast_stiffness * g;
                    u[s.ballast] -= t.ballast_stiffness * g;
                }
            }
            let factor = k.cholesky().ok_or_else(|| Error::NoEquilibrium { reason: "the FE stiffness matrix is not positive definite".into() })?;
            factor.solve_in_place(&mut u);
            let now: Vec<bool> = (0..m).map(|j| self.gap(j).is_some() && self.gap_closed(&u, j)).collect();
            if now == closed {
                return Ok(u);
            }
            closed = now;
        }
        Err(Error::NoEquilibrium { reason: "the FE hanging sleepers' active set did not settle".into() })
    }

    /// The accelerations of a Newmark step with hanging sleepers: `base` is
    /// `f − C ũ̇ − K ũ` at the predicted `(ũ, ũ̇)`; the gaps' forces are
    /// iterated to those of the corrected state. Writes `acceleration`;
    /// `trial` (two vectors of the DOFs) is scratch.
    pub(super) fn gap_step(&self, effective: &BandCholesky, h: f64, predicted: (&[f64], &[f64]), base: &[f64], acceleration: &mut [f64], trial: &mut [Vec<f64>; 2]) -> Result<()> {
        let (u0, v0) = predicted;
        let [u, v] = trial;
        u.copy_from_slice(u0);
        v.copy_from_slice(v0);
        let mut previous = f64::NAN;
        for _ in 0..MAX_STEP_ITERATIONS {
            acceleration.copy_from_slice(base);
            self.add_gap_forces(u, v, acceleration);
            effective.solve_in_place(acceleration);
            let (cu, cv) = (NEWMARK_BETA * h * h, NEWMARK_GAMMA * h);
            let mut change: f64 = 0.0;
            for ((((ui, vi), a), &p), &q) in u.iter_mut().zip(v.iter_mut()).zip(acceleration.iter()).zip(u0).zip(v0) {
                let next = p + cu * a;
                change = change.max((next - *ui).abs());
                *ui = next;
                *vi = q + cv * a;
            }
            // Converged to rounding of the displacements (or stalled there).
            let scale = u.iter().fold(0.0f64, |s, x| s.max(x.abs())).max(1e-12);
            if change <= 1e-14 * scale || change == previous {
                return Ok(());
            }
            previous = change;
        }
        Err(Error::NoEquilibrium { reason: "the FE hanging sleepers' forces did not converge within a Newmark step".into() })
    }
}

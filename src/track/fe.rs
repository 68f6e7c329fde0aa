//! The finite element reference rail (model.md §9, paper §2.1).
//!
//! The same rail as the modal model of [`crate::track::modal`] (model.md §2),
//! discretised instead by beam elements ([`element`]): cubic Hermite
//! Euler–Bernoulli elements, or with `track.rail_beam = timoshenko` the
//! Timoshenko "interdependent interpolation element" with the rotary inertia
//! `ρI` in its consistent mass:
//!
//! - `n_elt` elements per sleeper span (default 8), two DOF per node:
//!   deflection `w` (downward positive) and rotation (`θ = dw/dx` for
//!   Euler–Bernoulli, the cross-section's rotation `ψ` for Timoshenko);
//! - Euler–Bernoulli: consistent element mass `m_r l_e/420·[156, 22l_e, 54, −13l_e; …]`
//!   and bending stiffness `EI/l_e³·[12, 6l_e, −12, 6l_e; …]`;
//! - deflection fixed at both rail ends, rotations free (pinned, as the sine
//!   modes of the modal rail);
//! - at every sleeper node the support layers of model.md §2: rail pad
//!   (`k_t`, `c_t`) to the half sleeper `m_s`, ballast (`k_s`, `c_s`) to the
//!   ballast mass `m_b`, subgrade (`k_g`, `c_g`) and the shear coupling
//!   (`k_b`, `c_b`) between neighbouring ballast masses with the tridiagonal
//!   `K` of paper eq. 8, exactly as in the modal model;
//! - a point force enters through the element's deflection shape functions,
//!   `f = P·[N₁, N₂, N₃, N₄](ξ)` on the element under it, and the deflection
//!   at a point is interpolated with the same functions.
//!
//! The moving force, or one wheel in Hertz contact, runs over it in
//! [`FeSimulation`] (`simulation`, [`wheel`]).

mod band;
pub mod element;
mod simulation;
pub mod wheel;

pub use band::{BandCholesky, SymmetricBand};
pub use element::{hermite_shape_functions, RailElement};
pub use simulation::{FeSimulation, NEWMARK_BETA, NEWMARK_GAMMA};

use crate::error::{Error, Result};
use crate::params::{shear_between, Params, RailBeam, SleeperSupport, TrackParams};

mod gaps;

/// Default number of elements per sleeper span (model.md §9).
pub const DEFAULT_ELEMENTS_PER_SPAN: usize = 8;
/// Most elements per sleeper span accepted.
pub const MAX_ELEMENTS_PER_SPAN: usize = 64;
/// Most rail elements in total accepted (`(m+1)·n_elt`).
pub const MAX_ELEMENTS: usize = 20_000;

/// Where the DOFs of one sleeper's support stack live.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SleeperDofs {
    /// Rail node under the sleeper.
    pub node: usize,
    /// Index of the sleeper displacement `Z_s,j`.
    pub sleeper: usize,
    /// Index of the ballast displacement `Z_b,j`.
    pub ballast: usize,
}

/// The FE rail and its support layers: DOF numbering and the global mass,
/// damping and stiffness matrices (model.md §9).
///
/// DOFs are numbered node by node along the rail: `w` (absent at the two
/// pinned ends), `θ` (Euler–Bernoulli: `dw/dx`; Timoshenko: the section's
/// rotation `ψ`), then at a sleeper node the sleeper and ballast
/// displacements, which keeps the matrices banded.
#[derive(Debug, Clone)]
pub struct FeTrack {
    elements_per_span: usize,
    sleepers: usize,
    length: f64,
    spacing: f64,
    element_length: f64,
    element: RailElement,
    /// Per node: index of the deflection (None at the pinned ends) and of the rotation.
    nodes: Vec<(Option<usize>, usize)>,
    supports: Vec<SleeperDofs>,
    /// Each sleeper's support values (model.md §2.4); a hanging sleeper's
    /// ballast spring is not in the matrices but a force of its own
    /// ([`Self::ballast_force`]).
    sleeper_supports: Vec<SleeperSupport>,
    mass: SymmetricBand,
    damping: SymmetricBand,
    stiffness: SymmetricBand,
}

impl FeTrack {
    /// Builds the FE rail from track parameters with `elements_per_span`
    /// elements per sleeper span, of the beam `track.rail_beam`.
    ///
    /// Checks the element count (`fe.elements_per_span`) only; the track
    /// parameters must be valid already (see [`TrackParams::validate`]) —
    /// the validation tests build an unsupported rail (`k_t = c_t = 0`) this way.
    pub fn new(track: &TrackParams, elements_per_span: usize) -> Result<Self> {
        let spans = track.sleepers + 1;
        if !(1..=MAX_ELEMENTS_PER_SPAN).contains(&elements_per_span)
            || spans.saturating_mul(elements_per_span) > MAX_ELEMENTS
        {
            return Err(Error::invalid(
                "fe.elements_per_span",
                elements_per_span,
                &format!(
                    "an integer in 1..={MAX_ELEMENTS_PER_SPAN} with at most {MAX_ELEMENTS} elements on the rail ({spans} spans)"
                ),
            ));
        }
        let elements = spans * elements_per_span;
        let length = track.rail_length();
        let element_length = length / elements as f64;

        // DOF numbering, node by node.
        let mut nodes = Vec::with_capacity(elements + 1);
        let mut supports = Vec::with_capacity(track.sleepers);
        let mut next = 0;
        for node in 0..=elements {
            let deflection = if node == 0 || node == elements {
                None
            } else {
                next += 1;
                Some(next - 1)
            };
            nodes.push((deflection, next));
            next += 1;
            if node % elements_per_span == 0 && node > 0 && node < elements {
                supports.push(SleeperDofs { node, sleeper: next, ballast: next + 1 });
                next += 2;
            }
        }
        let size = next;

        // Half-bandwidth: rail elements couple neighbouring nodes, the shear
        // layer couples neighbouring ballast masses.
        let element_dofs = |e: usize| -> [Option<usize>; 4] {
            [nodes[e].0, Some(nodes[e].1), nodes[e + 1].0, Some(nodes[e + 1].1)]
        };
        let mut half_bandwidth = 0;
        for e in 0..elements {
            let d: Vec<usize> = element_dofs(e).iter().flatten().copied().collect();
            let (lo, hi) = (d.iter().min().unwrap(), d.iter().max().unwrap());
            half_bandwidth = half_bandwidth.max(hi - lo);
        }
        for (j, s) in supports.iter().enumerate() {
            let w = nodes[s.node].0.expect("sleeper nodes are interior");
            half_bandwidth = half_bandwidth.max(s.ballast - w);
            if let Some(next_support) = supports.get(j + 1) {
                half_bandwidth = half_bandwidth.max(next_support.ballast - s.ballast);
            }
        }

        let mut mass = SymmetricBand::zeros(size, half_bandwidth);
        let mut damping = SymmetricBand::zeros(size, half_bandwidth);
        let mut stiffness = SymmetricBand::zeros(size, half_bandwidth);

        // Rail: consistent mass and stiffness of each element (all alike).
        let element = RailElement::new(track, element_length);
        let (me, ke) = (element.mass_matrix(), element.stiffness_matrix());
        for e in 0..elements {
            let dofs = element_dofs(e);
            for a in 0..4 {
                for b in 0..=a {
                    if let (Some(i), Some(j)) = (dofs[a], dofs[b]) {
                        mass.add(i, j, me[a][b]);
                        stiffness.add(i, j, ke[a][b]);
                    }
                }
            }
        }

        // Support layers at the sleeper nodes (model.md §2).
        let spring = |m: &mut SymmetricBand, i: usize, j: usize, k: f64| {
            m.add(i, i, k);
            m.add(j, j, k);
            m.add(i, j, -k);
        };
        // Each sleeper's own values: the track's, or its section's (model.md §2.4).
        let sleeper_supports = track.sleeper_supports().unwrap_or_else(|| vec![track.own_support(); track.sleepers]);
        for (j, s) in supports.iter().enumerate() {
            let w = nodes[s.node].0.expect("sleeper nodes are interior");
            let t = &sleeper_supports[j];
            mass.add(s.sleeper, s.sleeper, t.sleeper_mass);
            mass.add(s.ballast, s.ballast, t.ballast_mass);
            spring(&mut stiffness, w, s.sleeper, t.railpad_stiffness);
            spring(&mut damping, w, s.sleeper, t.railpad_damping);
            if t.gap.is_none() {
                spring(&mut stiffness, s.sleeper, s.ballast, t.ballast_stiffness);
                spring(&mut damping, s.sleeper, s.ballast, t.ballast_damping);
            }
            stiffness.add(s.ballast, s.ballast, t.subgrade_stiffness);
            damping.add(s.ballast, s.ballast, t.subgrade_damping);
            // Shear coupling: one spring per neighbouring pair gives K of eq. 8.
            if let Some(next_support) = supports.get(j + 1) {
                let u = &sleeper_supports[j + 1];
                spring(&mut stiffness, s.ballast, next_support.ballast, shear_between(t.shear_stiffness, u.shear_stiffness));
                spring(&mut damping, s.ballast, next_support.ballast, shear_between(t.shear_damping, u.shear_damping));
            }
        }

        Ok(FeTrack {
            elements_per_span,
            sleepers: track.sleepers,
            length,
            spacing: track.sleeper_spacing,
            element_length,
            element,
            nodes,
            supports,
            sleeper_supports,
            mass,
            damping,
            stiffness,
        })
    }

    /// Number of DOFs (rail, sleepers, ballast).
    pub fn dofs(&self) -> usize {
        self.mass.size()
    }

    /// Elements per sleeper span `n_elt`.
    pub fn elements_per_span(&self) -> usize {
        self.elements_per_span
    }

    /// Number of rail elements.
    pub fn elements(&self) -> usize {
        self.nodes.len() - 1
    }

    /// The rail's beam theory (`track.rail_beam`).
    pub fn rail_beam(&self) -> RailBeam {
        self.element.beam
    }

    /// The rail element (all elements are alike).
    pub fn element(&self) -> &RailElement {
        &self.element
    }

    /// Rail nodes (`elements + 1`, from `x = 0` every `l_e`).
    pub fn nodes(&self) -> usize {
        self.nodes.len()
    }

    /// DOF indices of rail node `node`: the deflection (`None` at the two
    /// pinned ends) and the rotation.
    pub fn node_dofs(&self, node: usize) -> (Option<usize>, usize) {
        self.nodes[node]
    }

    /// Element length `l_e = l / n_elt`, m.
    pub fn element_length(&self) -> f64 {
        self.element_length
    }

    /// Rail length `L`, m.
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Number of sleepers `m`.
    pub fn sleepers(&self) -> usize {
        self.sleepers
    }

    /// DOF indices of sleeper `j` (0-based).
    pub fn sleeper_dofs(&self, j: usize) -> SleeperDofs {
        self.supports[j]
    }

    /// Global mass matrix `M`.
    pub fn mass(&self) -> &SymmetricBand {
        &self.mass
    }

    /// Global damping matrix `C`.
    pub fn damping(&self) -> &SymmetricBand {
        &self.damping
    }

    /// Global stiffness matrix `K`.
    pub fn stiffness(&self) -> &SymmetricBand {
        &self.stiffness
    }

    /// The element under rail position `x` and the local coordinate
    /// `ξ ∈ [0, 1]` of `x` in it (`x` is clamped to `[0, L]`).
    pub fn element_at(&self, x: f64) -> (usize, f64) {
        let elements = self.elements();
        let r = (x / self.element_length).clamp(0.0, elements as f64);
        let e = (r.floor() as usize).min(elements - 1);
        (e, (r - e as f64).clamp(0.0, 1.0))
    }

    fn element_dofs(&self, e: usize) -> [Option<usize>; 4] {
        let (a, b) = (self.nodes[e], self.nodes[e + 1]);
        [a.0, Some(a.1), b.0, Some(b.1)]
    }

    /// Adds a downward point force `force` at rail position `x` to the load
    /// vector `f`, distributed by the shape functions (consistent nodal loads).
    pub fn add_point_load(&self, x: f64, force: f64, f: &mut [f64]) {
        let (e, xi) = self.element_at(x);
        let shapes = self.element.deflection_shapes(xi);
        for (dof, n) in self.element_dofs(e).iter().zip(shapes) {
            if let Some(i) = dof {
                f[*i] += force * n;
            }
        }
    }

    /// Rail deflection at `x` from the DOF vector `u` (or its velocity from `u̇`), m.
    pub fn rail_displacement(&self, u: &[f64], x: f64) -> f64 {
        let (e, xi) = self.element_at(x);
        let shapes = self.element.deflection_shapes(xi);
        self.element_dofs(e)
            .iter()
            .zip(shapes)
            .map(|(dof, n)| dof.map_or(0.0, |i| n * u[i]))
            .sum()
    }

    /// Rail deflection over sleeper `j` (0-based), m.
    pub fn rail_displacement_at_sleeper(&self, u: &[f64], j: usize) -> f64 {
        u[self.nodes[self.supports[j].node].0.expect("sleeper nodes are interior")]
    }

    /// Rail pad force at sleeper `j` (0-based), N, compression positive.
    pub fn railpad_force(&self, u: &[f64], v: &[f64], j: usize) -> f64 {
        let (s, t) = (self.supports[j], &self.sleeper_supports[j]);
        t.railpad_stiffness * (self.rail_displacement_at_sleeper(u, j) - u[s.sleeper])
            + t.railpad_damping * (self.rail_displacement_at_sleeper(v, j) - v[s.sleeper])
    }

    /// Index of the sleeper (0-based) nearest to `x`.
    pub fn nearest_sleeper(&self, x: f64) -> usize {
        let j = (x / self.spacing).round() as i64;
        (j.clamp(1, self.sleepers as i64) - 1) as usize
    }

    /// Static DOF vector `u = K⁻¹ f` under a point force `force` at `x`
    /// (with hanging sleepers: [`Self::static_solution_with_gaps`]).
    pub fn static_solution(&self, x: f64, force: f64) -> Result<Vec<f64>> {
        if self.has_gaps() {
            return self.static_solution_with_gaps(x, force);
        }
        let factor = self.stiffness.cholesky().ok_or_else(|| Error::NoEquilibrium {
            reason: "the FE stiffness matrix is not positive definite".into(),
        })?;
        let mut u = vec![0.0; self.dofs()];
        self.add_point_load(x, force, &mut u);
        factor.solve_in_place(&mut u);
        Ok(u)
    }

}

/// Static rail deflection under a point force `load` (N, downward) at `x`
/// (m) on the FE rail with `elements_per_span` elements per span, m
/// (validation case V1 of model.md §10).
pub fn static_deflection_under_load(params: &Params, x: f64, load: f64, elements_per_span: usize) -> Result<f64> {
    params.track.validate()?;
    let length = params.track.rail_length();
    if !(x.is_finite() && (0.0..=length).contains(&x)) {
        return Err(Error::invalid("fe.load_position", x, &format!("on the rail [0, L = {length} m]")));
    }
    if !load.is_finite() {
        return Err(Error::invalid("fe.load", load, "a finite number"));
    }
    let track = FeTrack::new(&params.track, elements_per_span)?;
    let u = track.static_solution(x, load)?;
    Ok(track.rail_displacement(&u, x))
}


#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::DMatrix;

    /// The banded Cholesky solve agrees with nalgebra's dense one on the
    /// assembled Newmark matrix of a small track.
    #[test]
    fn banded_solve_matches_dense() {
        let track = TrackParams { sleepers: 3, ..TrackParams::default() };
        let fe = FeTrack::new(&track, 3).unwrap();
        let h = 1e-5;
        let s = fe.mass().combination(1.0, fe.damping(), 0.5 * h, fe.stiffness(), 0.25 * h * h);
        let n = s.size();
        let dense = DMatrix::from_fn(n, n, |i, j| s.get(i, j));
        let r: Vec<f64> = (0..n).map(|i| ((i * 7 % 11) as f64 - 5.0) * 1e3).collect();
        let expected = dense.cholesky().unwrap().solve(&nalgebra::DVector::from_column_slice(&r));
        let mut x = r.clone();
        s.cholesky().unwrap().solve_in_place(&mut x);
        for i in 0..n {
            assert!((x[i] - expected[i]).abs() <= 1e-10 * expected.amax(), "dof {i}: {} vs {}", x[i], expected[i]);
        }
        let mut y = vec![0.0; n];
        s.mul_vec(&x, &mut y);
        for i in 0..n {
            assert!((y[i] - r[i]).abs() <= 1e-8 * 5e3, "residual at {i}");
        }
    }

    /// A pinned rail without supports deflects `PL³/(48EI)` under a central
    /// force (Hermite elements are exact at the nodes).
    #[test]
    fn unsupported_beam_central_deflection() {
        let track = TrackParams { railpad_stiffness: 0.0, railpad_damping: 0.0, ..TrackParams::default() };
        let fe = FeTrack::new(&track, 4).unwrap();
        let l = track.rail_length();
        let p = 1e4;
        let u = fe.static_solution(l / 2.0, p).unwrap();
        let exact = p * l.powi(3) / (48.0 * track.bending_stiffness());
        let w = fe.rail_displacement(&u, l / 2.0);
        assert!((w / exact - 1.0).abs() < 1e-10, "{w} vs {exact}");
    }
}

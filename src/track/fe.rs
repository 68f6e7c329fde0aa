//! The finite element reference rail (model.md §9, paper §2.1).
//!
//! The same rail as the modal model of [`crate::track::modal`] (model.md §2),
//! discretised instead by cubic Hermite Euler–Bernoulli beam elements:
//!
//! - `n_elt` elements per sleeper span (default 8), two DOF per node:
//!   deflection `w` (downward positive) and rotation `θ = dw/dx`;
//! - consistent element mass `m_r l_e/420·[156, 22l_e, 54, −13l_e; …]` and
//!   bending stiffness `EI/l_e³·[12, 6l_e, −12, 6l_e; …]`;
//! - deflection fixed at both rail ends, rotations free (pinned, as the sine
//!   modes of the modal rail);
//! - at every sleeper node the support layers of model.md §2: rail pad
//!   (`k_t`, `c_t`) to the half sleeper `m_s`, ballast (`k_s`, `c_s`) to the
//!   ballast mass `m_b`, subgrade (`k_g`, `c_g`) and the shear coupling
//!   (`k_b`, `c_b`) between neighbouring ballast masses with the tridiagonal
//!   `K` of paper eq. 8, exactly as in the modal model;
//! - the moving force `P` enters through the element shape functions,
//!   `f = P·[N₁, N₂, N₃, N₄](ξ)` on the element under the load;
//! - Newmark's average acceleration method (`γ = 1/2`, `β = 1/4`) with the
//!   effective matrix `M + γh C + βh² K` factored once (banded Cholesky);
//!   one step allocates nothing.
//!
//! The FE rail has no rail damping: the modal damping ratio `ζ_r`
//! (`track.rail_damping_ratio`) is an extension of the modal model only, and
//! [`FeSimulation::new`] rejects a non-zero value. Only the moving force is
//! supported (no vehicle, no contact law). Like the modal
//! [`crate::Simulation`], a simulation starts in static equilibrium under the
//! load at its start position (model.md §6).

use crate::error::{Error, Result};
use crate::outputs::{Outputs, WheelOutputs, MAX_WHEELS};
use crate::params::{shear_between, Params, SleeperSupport, TrackParams, VehicleModel};
use crate::simulation::Driver;

mod gaps;

/// Default number of elements per sleeper span (model.md §9).
pub const DEFAULT_ELEMENTS_PER_SPAN: usize = 8;
/// Most elements per sleeper span accepted.
pub const MAX_ELEMENTS_PER_SPAN: usize = 64;
/// Most rail elements in total accepted (`(m+1)·n_elt`).
pub const MAX_ELEMENTS: usize = 20_000;

/// Newmark's `γ` of the average acceleration method.
pub const NEWMARK_GAMMA: f64 = 0.5;
/// Newmark's `β` of the average acceleration method.
pub const NEWMARK_BETA: f64 = 0.25;

/// A symmetric banded matrix, lower band stored row by row:
/// entry `(i, j)`, `i − b ≤ j ≤ i`, at `lower[i·(b+1) + (i − j)]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricBand {
    size: usize,
    half_bandwidth: usize,
    lower: Vec<f64>,
}

impl SymmetricBand {
    /// A zero `size × size` matrix with half-bandwidth `half_bandwidth`.
    pub fn zeros(size: usize, half_bandwidth: usize) -> Self {
        SymmetricBand { size, half_bandwidth, lower: vec![0.0; size * (half_bandwidth + 1)] }
    }

    /// Number of rows (and columns).
    pub fn size(&self) -> usize {
        self.size
    }

    /// Half-bandwidth `b`: `A_ij = 0` for `|i − j| > b`.
    pub fn half_bandwidth(&self) -> usize {
        self.half_bandwidth
    }

    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(i - j <= self.half_bandwidth);
        i * (self.half_bandwidth + 1) + (i - j)
    }

    /// Entry `(i, j)` (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if i.abs_diff(j) > self.half_bandwidth {
            0.0
        } else {
            self.lower[self.index(i, j)]
        }
    }

    /// Adds `value` to entries `(i, j)` and `(j, i)` (once when `i == j`).
    ///
    /// # Panics
    /// If `(i, j)` lies outside the band (a bug in the assembly).
    pub fn add(&mut self, i: usize, j: usize, value: f64) {
        assert!(i.abs_diff(j) <= self.half_bandwidth, "entry ({i}, {j}) outside the band");
        let k = self.index(i, j);
        self.lower[k] += value;
    }

    /// `a·self + b·other + c·third`, all of the same size and band.
    pub fn combination(&self, a: f64, other: &SymmetricBand, b: f64, third: &SymmetricBand, c: f64) -> Self {
        assert!(self.size == other.size && self.size == third.size);
        assert!(self.half_bandwidth == other.half_bandwidth && self.half_bandwidth == third.half_bandwidth);
        let lower = self
            .lower
            .iter()
            .zip(&other.lower)
            .zip(&third.lower)
            .map(|((x, y), z)| a * x + b * y + c * z)
            .collect();
        SymmetricBand { size: self.size, half_bandwidth: self.half_bandwidth, lower }
    }

    /// `y = A·x` (allocates nothing).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let b = self.half_bandwidth;
        y[..self.size].fill(0.0);
        for i in 0..self.size {
            let row = &self.lower[i * (b + 1)..(i + 1) * (b + 1)];
            let mut acc = row[0] * x[i];
            let xi = x[i];
            for (d, &a) in row.iter().enumerate().skip(1).take(i.min(b)) {
                let j = i - d;
                acc += a * x[j];
                y[j] += a * xi;
            }
            y[i] += acc;
        }
    }

    /// The Cholesky factor `L` (`A = L·Lᵀ`, same band), or `None` when the
    /// matrix is not positive definite.
    pub fn cholesky(&self) -> Option<BandCholesky> {
        let n = self.size;
        let b = self.half_bandwidth;
        let w = b + 1;
        let mut l = self.lower.clone();
        for i in 0..n {
            let first = i.saturating_sub(b);
            for j in first..=i {
                let mut s = l[i * w + (i - j)];
                // Σ_k L_ik L_jk over the columns both rows have in the band.
                for k in first..j {
                    s -= l[i * w + (i - k)] * l[j * w + (j - k)];
                }
                if i == j {
                    if !(s > 0.0 && s.is_finite()) {
                        return None;
                    }
                    l[i * w] = s.sqrt();
                } else {
                    l[i * w + (i - j)] = s / l[j * w];
                }
            }
        }
        Some(BandCholesky { size: n, half_bandwidth: b, lower: l })
    }
}

/// The banded Cholesky factor of a [`SymmetricBand`].
#[derive(Debug, Clone, PartialEq)]
pub struct BandCholesky {
    size: usize,
    half_bandwidth: usize,
    lower: Vec<f64>,
}

impl BandCholesky {
    /// Solves `A·x = r` in place (`r` becomes `x`); allocates nothing.
    pub fn solve_in_place(&self, r: &mut [f64]) {
        let n = self.size;
        let b = self.half_bandwidth;
        let w = b + 1;
        let l = &self.lower;
        for i in 0..n {
            let mut s = r[i];
            for k in i.saturating_sub(b)..i {
                s -= l[i * w + (i - k)] * r[k];
            }
            r[i] = s / l[i * w];
        }
        for i in (0..n).rev() {
            let mut s = r[i];
            for k in i + 1..n.min(i + b + 1) {
                s -= l[k * w + (k - i)] * r[k];
            }
            r[i] = s / l[i * w];
        }
    }
}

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

/// Cubic Hermite shape functions at `ξ ∈ [0, 1]` of an element of length
/// `le`: `[N₁, N₂, N₃, N₄]` for `(w_i, θ_i, w_{i+1}, θ_{i+1})`.
#[inline]
pub fn hermite_shape_functions(xi: f64, le: f64) -> [f64; 4] {
    let xi2 = xi * xi;
    let xi3 = xi2 * xi;
    [
        1.0 - 3.0 * xi2 + 2.0 * xi3,
        le * (xi - 2.0 * xi2 + xi3),
        3.0 * xi2 - 2.0 * xi3,
        le * (xi3 - xi2),
    ]
}

/// The FE rail and its support layers: DOF numbering and the global mass,
/// damping and stiffness matrices (model.md §9).
///
/// DOFs are numbered node by node along the rail: `w` (absent at the two
/// pinned ends), `θ`, then at a sleeper node the sleeper and ballast
/// displacements, which keeps the matrices banded.
#[derive(Debug, Clone)]
pub struct FeTrack {
    elements_per_span: usize,
    sleepers: usize,
    length: f64,
    spacing: f64,
    element_length: f64,
    /// Per node: index of the deflection (None at the pinned ends) and of the rotation.
    nodes: Vec<(Option<usize>, usize)>,
    supports: Vec<SleeperDofs>,
    /// Each sleeper's support values (model.md §2.3); a hanging sleeper's
    /// ballast spring is not in the matrices but a force of its own
    /// ([`Self::ballast_force`]).
    sleeper_supports: Vec<SleeperSupport>,
    mass: SymmetricBand,
    damping: SymmetricBand,
    stiffness: SymmetricBand,
}

impl FeTrack {
    /// Builds the FE rail from track parameters with `elements_per_span`
    /// elements per sleeper span.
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

        // Rail: consistent mass and bending stiffness of each element.
        let le = element_length;
        let mr = track.rail_mass_per_length();
        let ei = track.bending_stiffness();
        let me = [
            [156.0, 22.0 * le, 54.0, -13.0 * le],
            [22.0 * le, 4.0 * le * le, 13.0 * le, -3.0 * le * le],
            [54.0, 13.0 * le, 156.0, -22.0 * le],
            [-13.0 * le, -3.0 * le * le, -22.0 * le, 4.0 * le * le],
        ];
        let ke = [
            [12.0, 6.0 * le, -12.0, 6.0 * le],
            [6.0 * le, 4.0 * le * le, -6.0 * le, 2.0 * le * le],
            [-12.0, -6.0 * le, 12.0, -6.0 * le],
            [6.0 * le, 2.0 * le * le, -6.0 * le, 4.0 * le * le],
        ];
        let mass_scale = mr * le / 420.0;
        let stiffness_scale = ei / le.powi(3);
        for e in 0..elements {
            let dofs = element_dofs(e);
            for a in 0..4 {
                for b in 0..=a {
                    if let (Some(i), Some(j)) = (dofs[a], dofs[b]) {
                        mass.add(i, j, mass_scale * me[a][b]);
                        stiffness.add(i, j, stiffness_scale * ke[a][b]);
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
        // Each sleeper's own values: the track's, or its section's (model.md §2.3).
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
        let shapes = hermite_shape_functions(xi, self.element_length);
        for (dof, n) in self.element_dofs(e).iter().zip(shapes) {
            if let Some(i) = dof {
                f[*i] += force * n;
            }
        }
    }

    /// Rail deflection at `x` from the DOF vector `u` (or its velocity from `u̇`), m.
    pub fn rail_displacement(&self, u: &[f64], x: f64) -> f64 {
        let (e, xi) = self.element_at(x);
        let shapes = hermite_shape_functions(xi, self.element_length);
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

/// A moving force over the FE rail, integrated by Newmark's average
/// acceleration method: the reference for the modal [`crate::Simulation`].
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
    displacement: Vec<f64>,
    velocity: Vec<f64>,
    acceleration: Vec<f64>,
    /// Scratch: the right-hand side of the acceleration solve.
    rhs: Vec<f64>,
    /// Scratch: a matrix–vector product.
    product: Vec<f64>,
    /// Scratch of the hanging sleepers' iteration (model.md §2.3).
    gap_trial: [Vec<f64>; 2],
}

impl FeSimulation {
    /// Validates `params`, builds the FE rail with `elements_per_span`
    /// elements per span, factors the Newmark matrix for the fixed step
    /// `step` (s) and puts the rail in static equilibrium under the force at
    /// its start position.
    ///
    /// Errors: any invalid parameter; `vehicle.model` other than the moving
    /// force; a non-zero `track.rail_damping_ratio` (the FE rail has no rail
    /// damping); `fe.elements_per_span` outside its range; `fe.step` outside
    /// `(0, 1e-3]` s.
    pub fn new(params: &Params, elements_per_span: usize, step: f64) -> Result<Self> {
        params.validate()?;
        if params.vehicle.model != VehicleModel::MovingForce {
            return Err(Error::invalid(
                "vehicle.model",
                "half_car",
                "moving_force: the finite element reference rail supports the moving force only",
            ));
        }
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
        if !(step.is_finite() && (crate::params::MIN_STEP..=crate::params::MAX_STEP).contains(&step)) {
            return Err(Error::invalid("fe.step", step, "in [1e-7, 1e-3] s"));
        }
        let effective = track
            .mass()
            .combination(1.0, track.damping(), NEWMARK_GAMMA * step, track.stiffness(), NEWMARK_BETA * step * step)
            .cholesky()
            .ok_or_else(|| Error::NoEquilibrium {
                reason: "the FE Newmark matrix M + γhC + βh²K is not positive definite".into(),
            })?;
        let start_position = params.vehicle.start_position(&params.track);
        let force = params.vehicle.moving_force;
        let displacement = track.static_solution(start_position, force)?;
        let n = track.dofs();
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

    /// Position of the moving force, m.
    pub fn load_position(&self) -> f64 {
        self.start_position + self.distance
    }

    fn check_on_track(&self, x: f64, t: f64) -> Result<()> {
        if (0.0..=self.track.length()).contains(&x) {
            Ok(())
        } else {
            Err(Error::LeftTrack { what: "the moving force".into(), position: x, reach: 0.0, rail_length: self.track.length(), t })
        }
    }

    /// One Newmark step of size `h` (predictor, acceleration solve,
    /// corrector); allocates nothing.
    pub fn newmark_step(&mut self) -> Result<()> {
        let h = self.step;
        let next_distance = self.distance + self.speed * h;
        let x = self.start_position + next_distance;
        self.check_on_track(x, (self.steps + 1) as f64 * h)?;
        // Predictor: ũ = u + h u̇ + (1/2 − β) h² ü, ṽ = u̇ + (1 − γ) h ü.
        let du = (0.5 - NEWMARK_BETA) * h * h;
        let dv = (1.0 - NEWMARK_GAMMA) * h;
        for ((u, v), a) in self.displacement.iter_mut().zip(&mut self.velocity).zip(&self.acceleration) {
            *u += h * *v + du * a;
            *v += dv * a;
        }
        // (M + γhC + βh²K) ü = f − C ṽ − K ũ
        self.rhs.fill(0.0);
        self.track.add_point_load(x, self.force, &mut self.rhs);
        self.track.damping().mul_vec(&self.velocity, &mut self.product);
        for (r, p) in self.rhs.iter_mut().zip(&self.product) {
            *r -= p;
        }
        self.track.stiffness().mul_vec(&self.displacement, &mut self.product);
        for (r, p) in self.rhs.iter_mut().zip(&self.product) {
            *r -= p;
        }
        if self.track.has_gaps() {
            self.track.gap_step(&self.effective, h, (&self.displacement, &self.velocity), &self.rhs, &mut self.acceleration, &mut self.gap_trial)?;
        } else {
            self.effective.solve_in_place(&mut self.rhs);
            self.acceleration.copy_from_slice(&self.rhs);
        }
        // Corrector: u = ũ + βh² ü, u̇ = ṽ + γh ü.
        let cu = NEWMARK_BETA * h * h;
        let cv = NEWMARK_GAMMA * h;
        for ((u, v), a) in self.displacement.iter_mut().zip(&mut self.velocity).zip(&self.acceleration) {
            *u += cu * a;
            *v += cv * a;
        }
        self.steps += 1;
        self.distance = next_distance;
        Ok(())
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
            return Err(Error::TimeBackwards { requested: t, current: self.time });
        }
        if (grid - target).abs() > 1e-6 * target.max(1.0) {
            return Err(Error::invalid(
                "time",
                t,
                &format!("a whole number of FE steps h = {} s (the Newmark matrix is factored for h)", self.step),
            ));
        }
        let cap = crate::simulation::MAX_SUBSTEPS;
        if target - self.steps as f64 > cap as f64 {
            return Err(Error::invalid(
                "time",
                t,
                &format!("at most {cap} FE steps of h = {} s beyond the current time {} s in one call", self.step, self.time),
            ));
        }
        let target = target as u64;
        while self.steps < target {
            self.newmark_step()?;
        }
        if !self.displacement.iter().chain(&self.velocity).all(|v| v.is_finite()) {
            return Err(Error::NonFinite { t });
        }
        self.time = t;
        Ok(())
    }

    fn outputs(&self) -> Outputs {
        let x = self.load_position();
        let rail = self.track.rail_displacement(&self.displacement, x);
        let x_obs = self.params.observation_point;
        let j = self.track.nearest_sleeper(x_obs);
        let mut wheels = [WheelOutputs::default(); MAX_WHEELS];
        wheels[0] = WheelOutputs {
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
        };
        Outputs {
            time: self.time,
            distance: self.distance,
            wheel_count: 1,
            wheels,
            rail_observed_displacement: self.track.rail_displacement(&self.displacement, x_obs),
            sleeper_observed_displacement: self.displacement[self.track.sleeper_dofs(j).sleeper],
            railpad_observed_force: self.track.railpad_force(&self.displacement, &self.velocity, j),
            bogies: Default::default(),
            bodies: Default::default(),
            sensor_count: 0,
            sensors: Default::default(),
        }
    }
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

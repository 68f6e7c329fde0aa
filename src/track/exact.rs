//! The linear track under the moving force, propagated exactly over each
//! step (`solver.method = "exact_linear"`, what the default `auto` runs for
//! the moving force).
//!
//! Under a prescribed load the modal track (model.md §2) is a linear,
//! time-invariant system, so no Runge–Kutta stages are needed: one step is
//! `z ← Φ z + (response to the load over the step)`, with `Φ = e^{Ah}`.
//! Two facts make that cheap:
//!
//! - **Sine harmonics decouple the track.** With the sleepers and ballast
//!   written in the DST-I basis of the supports, `Z = S u`,
//!   `S_jr = sin(jrπ/(m+1))`, rail mode `k` couples only to harmonic
//!   `r_k` (`Δ_jk = σ_k S_{j r_k}`, see [`ModalTrack`]) and the ballast shear
//!   matrix `K = K_D − e_1e_1ᵀ − e_me_mᵀ` is diagonal up to its two free
//!   ends (`K_D S = S diag(2 − 2cos(rπ/(m+1)))`). The track falls apart
//!   into `m` blocks (the modes of harmonic `r`, sleeper `u_r`, ballast
//!   `b_r`: 10 states each by default) plus the modes that vanish at every
//!   sleeper, each block propagated by its own small dense `Φ_r`.
//! - **The load is a sine in time per mode.** The force `P` at
//!   `x_P = x_n + v s` loads mode `k` with `P sin(β_k x_n + β_k v s)`; its
//!   response over the step is `sin(β_k x_n) Γ_sin,k + cos(β_k x_n) Γ_cos,k`,
//!   with `Γ` from the Taylor series of the sine in `s` through
//!   `h^{p+1} φ_{p+1}(hA) e_k`, summed to the order where the series
//!   remainder `(β_n v h)^{P+1}/(P+1)!` at 150 m/s is below 1e-16; the
//!   propagator applies where that takes at most [`ExactLinear::MAX_ORDER`]
//!   terms ([`ExactLinear::check`]: `h ≤ 1.8e-3 s` with 45 modes on 9 m).
//!
//! The free-end correction of the ballast shear couples the blocks through
//! two scalars, the end forces `g_e = k_b Z_b,e + c_b Ż_b,e` (`e = 1, m`);
//! they are taken linear in time over the step and solved for implicitly
//! (the exponential trapezoidal rule: second order in that small coupling,
//! A-stable; with one sleeper the shear vanishes and so does this). Everything
//! else is exact to rounding, at any step the series allows.

use crate::error::Result;
use crate::params::ExactLinearLimits;
use crate::track::modal::ModalTrack;
use nalgebra::DMatrix;

/// One decoupled set of degrees of freedom: the rail modes of one sleeper
/// harmonic with that harmonic's sleeper and ballast, or one rail mode that
/// vanishes at every sleeper. Positions are `[modes…, u_r, b_r]`.
#[derive(Debug, Clone)]
struct Block {
    /// Rail modes (0-based).
    modes: Vec<usize>,
    /// Sleeper harmonic `r` (1-based), or `None`.
    harmonic: Option<usize>,
    /// First-order matrix, balanced ([`balanced_system`]), and the position scaling.
    system: DMatrix<f64>,
    balance: Vec<f64>,
}

impl Block {
    fn dofs(&self) -> usize {
        self.modes.len() + if self.harmonic.is_some() { 2 } else { 0 }
    }
}

/// Blocks of one shape, stored interleaved so that one loop over the
/// members does the same arithmetic for all of them and vectorises.
///
/// Each block's state is extended by the load's `sin θ_k`, `cos θ_k` of its
/// modes and by the drive `c = S_{1r} g_1 + S_{mr} g_m` of the end forces at
/// the start of the step; its transition matrix by the matching responses
/// (`Γ_sin,k`, `Γ_cos,k` and `Φ G_1 + G_0 − G_1`, see [`ExactLinear::step`]):
/// one step is one product `next = [Φ Γ E] [z̃; sin; cos; c]`.
#[derive(Debug, Clone)]
struct Group {
    /// Positions per block; a block has twice as many states.
    dofs: usize,
    /// Rail modes per block.
    modes: usize,
    /// Whether the blocks carry a sleeper harmonic (and so the end forces).
    harmonic: bool,
    /// Indices into [`ExactLinear::blocks`] of the blocks in this group.
    members: Vec<usize>,
    /// Rail mode in slot `i` of each member ([`Group::mode_at`]).
    mode: Vec<usize>,
    /// `[Φ Γ E]` of every member ([`Group::transition_at`]).
    transition: Vec<f64>,
    /// `h α^p φ_{p+1}(hA) e_k`, `p = 0..=order`, of the mode in slot `i` of
    /// each member ([`Group::mode_at`]), for rebuilding `Γ` at a new speed.
    series: Vec<Vec<f64>>,
    /// `G_1 = h φ2(hA) U` of a unit end force without its weight `S_{e r}`
    /// (`U_e = S_{e r} U` in each block), in the layout of `z`.
    end_finish: Vec<f64>,
    /// `S_{e r}` of each member's harmonic, first (`e = 0`) and last sleeper.
    end_weight: [Vec<f64>; 2],
    /// Extended state ([`Group::state_at`]) and the next one. The states
    /// are `z̃ = z − c G_1`: the true state without the end forces' share
    /// that the next step adds through its last column.
    z: Vec<f64>,
    next: Vec<f64>,
}

/// Members processed together; groups are padded with inert members to a multiple.
const LANES: usize = 8;

pub use crate::params::MAX_BLOCK_MODES;
const MAX_DOFS: usize = MAX_BLOCK_MODES + 2;

impl Group {
    fn states(&self) -> usize {
        2 * self.dofs
    }

    /// Columns of `[Φ Γ E]`: the states, `sin θ_k`, `cos θ_k` of each mode, the end drive.
    fn columns(&self) -> usize {
        self.states() + 2 * self.modes + 1
    }

    /// The extended-state slot of the end drive `c`.
    fn drive_slot(&self) -> usize {
        self.columns() - 1
    }

    /// Members including the padding.
    fn stride(&self) -> usize {
        self.members.len().div_ceil(LANES) * LANES
    }

    // The layout: members in chunks of LANES; inside a chunk, everything one
    // member-chunk needs is contiguous, lanes innermost.

    /// Index of extended state `slot` of `member` in `z`, `next` and the end vectors.
    fn state_at(&self, slot: usize, member: usize) -> usize {
        ((member / LANES) * self.columns() + slot) * LANES + member % LANES
    }
    /// Index of `[Φ Γ E]_{row, column}` of `member`.
    fn transition_at(&self, row: usize, column: usize, member: usize) -> usize {
        (((member / LANES) * self.states() + row) * self.columns() + column) * LANES + member % LANES
    }
    /// Index of the mode in slot `i` of `member` in `mode` and `series`.
    fn mode_at(&self, i: usize, member: usize) -> usize {
        ((member / LANES) * self.modes + i) * LANES + member % LANES
    }

    /// `next = [Φ Γ E] [z̃; sin θ; cos θ; c]`, with fused multiply–adds on
    /// 4-wide vectors where the CPU has them.
    fn propagate(&mut self, sin: &[f64], cos: &[f64], fused: bool) {
        let (d, nb) = (self.states(), self.modes);
        for i in 0..nb {
            for b in 0..self.members.len() {
                let k = self.mode[self.mode_at(i, b)];
                let (s, c) = (self.state_at(d + 2 * i, b), self.state_at(d + 2 * i + 1, b));
                self.z[s] = sin[k];
                self.z[c] = cos[k];
            }
        }
        #[cfg(target_arch = "x86_64")]
        #[allow(unsafe_code)]
        if fused {
            // SAFETY: `fused` is set only where the CPU reports AVX2 and FMA
            // ([`fused_multiply_add_available`]).
            unsafe { self.propagate_fused() };
            return;
        }
        let _ = fused;
        self.propagate_with::<false>();
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[allow(unsafe_code)]
    unsafe fn propagate_fused(&mut self) {
        self.propagate_with::<true>();
    }

    /// [`Self::propagate`] after the gather, [`LANES`] members and two rows
    /// at a time with the sums in registers; `FUSED` uses `mul_add` (one
    /// rounding instead of two).
    #[inline(always)]
    fn propagate_with<const FUSED: bool>(&mut self) {
        let madd = |a: f64, b: f64, c: f64| if FUSED { a.mul_add(b, c) } else { a * b + c };
        let (d, columns) = (self.states(), self.columns());
        let chunk = columns * LANES;
        let states = self.z.chunks_exact(chunk).zip(self.next.chunks_exact_mut(chunk));
        for ((z, next), phi) in states.zip(self.transition.chunks_exact(d * chunk)) {
            // Rows in pairs (d = 2·dofs is even), columns in pairs and a last
            // odd one; two sums per row (even and odd columns) keep the
            // chains of dependent additions short.
            for (out, phi) in next[..d * LANES].chunks_exact_mut(2 * LANES).zip(phi.chunks_exact(2 * chunk)) {
                let zero = [0.0; LANES];
                let (mut a0, mut a1, mut b0, mut b1) = (zero, zero, zero, zero);
                let (phi_a, phi_b) = phi.split_at(chunk);
                let (pairs_a, pairs_b, pairs_z) = (phi_a.chunks_exact(2 * LANES), phi_b.chunks_exact(2 * LANES), z.chunks_exact(2 * LANES));
                let (last_a, last_b, last_z) = (pairs_a.remainder(), pairs_b.remainder(), pairs_z.remainder());
                for ((pa, pb), x) in pairs_a.zip(pairs_b).zip(pairs_z) {
                    let (pa0, pa1) = pa.split_at(LANES);
                    let (pb0, pb1) = pb.split_at(LANES);
                    let (x0, x1) = x.split_at(LANES);
                    for l in 0..LANES {
                        a0[l] = madd(pa0[l], x0[l], a0[l]);
                        b0[l] = madd(pb0[l], x0[l], b0[l]);
                        a1[l] = madd(pa1[l], x1[l], a1[l]);
                        b1[l] = madd(pb1[l], x1[l], b1[l]);
                    }
                }
                for ((pa, pb), x) in last_a.chunks_exact(LANES).zip(last_b.chunks_exact(LANES)).zip(last_z.chunks_exact(LANES)) {
                    for l in 0..LANES {
                        a1[l] = madd(pa[l], x[l], a1[l]);
                        b1[l] = madd(pb[l], x[l], b1[l]);
                    }
                }
                let (out_a, out_b) = out.split_at_mut(LANES);
                for l in 0..LANES {
                    out_a[l] = a0[l] + a1[l];
                    out_b[l] = b0[l] + b1[l];
                }
            }
        }
    }

    /// Writes the end drive `c = w_0 g_0 + w_1 g_1` of every member into `z`.
    fn set_drive(z: &mut [f64], weights: &[Vec<f64>; 2], g: [f64; 2], columns: usize, slot: usize) {
        let members = z.chunks_exact_mut(columns * LANES).zip(weights[0].chunks_exact(LANES).zip(weights[1].chunks_exact(LANES)));
        for (z, (w0, w1)) in members {
            let c = &mut z[slot * LANES..(slot + 1) * LANES];
            for l in 0..LANES {
                c[l] = w0[l] * g[0] + w1[l] * g[1];
            }
        }
    }

    /// `z += sign · c G_1` in place: between the true state and `z̃`.
    fn apply_end_share(&mut self, sign: f64) {
        let (d, chunk, slot) = (self.states(), self.columns() * LANES, self.drive_slot());
        for (z, g1) in self.z.chunks_exact_mut(chunk).zip(self.end_finish.chunks_exact(chunk)) {
            let mut c = [0.0; LANES];
            c.copy_from_slice(&z[slot * LANES..(slot + 1) * LANES]);
            for (zi, gi) in z[..d * LANES].chunks_exact_mut(LANES).zip(g1.chunks_exact(LANES)) {
                for l in 0..LANES {
                    zi[l] += sign * c[l] * gi[l];
                }
            }
        }
    }

    /// The true state `z̃ + c G_1` at `slot` of `member`.
    fn true_state(&self, slot: usize, member: usize) -> f64 {
        let (at, c) = (self.state_at(slot, member), self.state_at(self.drive_slot(), member));
        self.z[at] + self.z[c] * self.end_finish[at]
    }

    /// `v` with each member's states scaled by its end weight `S_{e r}`.
    fn weighted(&self, e: usize, v: &[f64]) -> Vec<f64> {
        let mut out = v.to_vec();
        for (chunk, w) in out.chunks_exact_mut(self.columns() * LANES).zip(self.end_weight[e].chunks_exact(LANES)) {
            for row in chunk.chunks_exact_mut(LANES) {
                for (x, w) in row.iter_mut().zip(w) {
                    *x *= w;
                }
            }
        }
        out
    }

    /// `Σ_b S_{e r_b} (k_b b_r + c_b ḃ_r)` of state `z` (in this group's layout).
    fn end_force(&self, e: usize, z: &[f64], shear: (f64, f64)) -> f64 {
        if !self.harmonic {
            return 0.0;
        }
        let d = self.states();
        let (ballast, velocity) = ((self.dofs - 1) * LANES, (d - 1) * LANES);
        let mut g = 0.0;
        for (z, w) in z.chunks_exact(self.columns() * LANES).zip(self.end_weight[e].chunks_exact(LANES)) {
            let (zb, vb) = (&z[ballast..ballast + LANES], &z[velocity..velocity + LANES]);
            for l in 0..LANES {
                g += w[l] * (shear.0 * zb[l] + shear.1 * vb[l]);
            }
        }
        g
    }
}

/// The exact propagator of the modal track under one moving force.
#[derive(Debug, Clone)]
pub struct ExactLinear {
    modes: usize,
    sleepers: usize,
    length: f64,
    /// `P / (m_r L/2)`: the moving force's acceleration of a mode at `φ_k = 1`.
    force_per_modal_mass: f64,
    blocks: Vec<Block>,
    groups: Vec<Group>,
    /// Where rail mode `k` lives: (group, slot, member).
    mode_place: Vec<(usize, usize, usize)>,
    /// Where sleeper harmonic `r` (index `r − 1`) lives: (group, member).
    harmonic_place: Vec<(usize, usize)>,
    /// Shear stiffness and damping `(k_b, c_b)`, and the ballast mass `m_b`.
    shear: (f64, f64),
    ballast_mass: f64,
    /// Step and speed the coefficients are for (NaN: none yet).
    step: f64,
    speed: f64,
    /// Order `P` of the load's Taylor series and `α = β_n · 150 m/s · h`.
    order: usize,
    series_scale: f64,
    /// `(I − Vᵀ G_1)⁻¹` for the implicit end forces.
    end_solve: [[f64; 2]; 2],
    sin: Vec<f64>,
    cos: Vec<f64>,
    /// Whether the CPU has AVX2 and FMA (the kernel's fused variant).
    fused: bool,
    /// The track state last written by [`Self::store_state`] (empty: none),
    /// so that [`Self::load_state`] of the same state keeps the harmonic one.
    stored: Vec<f64>,
    /// Steps taken so far.
    pub steps: u64,
}

/// Whether this CPU runs the fused (AVX2 + FMA) propagation kernel.
pub fn fused_multiply_add_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2") && std::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

impl ExactLinear {
    /// Largest Taylor order of the load over a step ([`ExactLinearLimits::MAX_ORDER`]).
    pub const MAX_ORDER: usize = ExactLinearLimits::MAX_ORDER;

    /// `α = β_n · 150 m/s · h`: the largest load phase advance over a step.
    fn series_scale_of(modes: usize, length: f64, h: f64) -> f64 {
        ExactLinearLimits::series_scale(modes, length, h)
    }

    /// Terms the load's series needs at phase advance `alpha` (beyond
    /// [`Self::MAX_ORDER`]: `MAX_ORDER + 1`).
    fn series_order(alpha: f64) -> usize {
        ExactLinearLimits::series_order(alpha)
    }

    /// Whether the propagator applies to `modes` modes on `sleepers`
    /// sleepers and a rail of `length` m at step `h`: at most
    /// [`MAX_BLOCK_MODES`] modes per sleeper harmonic, and the load's series
    /// within [`Self::MAX_ORDER`] terms; the error names the parameter
    /// (the parameters' rule, [`ExactLinearLimits::check`]).
    pub fn check(modes: usize, sleepers: usize, length: f64, h: f64) -> Result<()> {
        ExactLinearLimits::check(modes, sleepers, length, h)
    }

    /// Rail modes on the most populated sleeper harmonic of a track with
    /// `modes` modes on `sleepers` sleepers (at most [`MAX_BLOCK_MODES`] for
    /// [`Self::new`]; [`ExactLinearLimits::block_modes`]).
    pub fn block_modes(modes: usize, sleepers: usize) -> usize {
        ExactLinearLimits::block_modes(modes, sleepers)
    }

    /// The propagator of `track` under the moving force `force`, N; an
    /// error for more than [`MAX_BLOCK_MODES`] modes per sleeper harmonic
    /// ([`Self::check`]; parameter validation refuses those first).
    pub fn new(track: &ModalTrack, force: f64) -> Result<Self> {
        let (n, m) = (track.modes, track.sleepers);
        Self::check(n, m, track.length, 0.0)?;
        if track.has_varying_supports() {
            // Its blocks are the harmonics of identical sleepers (model.md §2.4).
            return Err(crate::error::Error::invalid("solver.method", "exact_linear", "rk4, exponential_rk4 or auto with track.sections or track.voids"));
        }
        let period = 2 * (m + 1);
        // Mode k (1-based) aliases onto harmonic r with sign σ, or vanishes
        // at every sleeper (k ≡ 0 mod m+1).
        let alias = |k: usize| -> Option<(usize, f64)> {
            match k % period {
                0 => None,
                r if r == m + 1 => None,
                r if r <= m => Some((r, 1.0)),
                r => Some((period - r, -1.0)),
            }
        };
        let mut members: Vec<Vec<(usize, f64)>> = vec![Vec::new(); m + 1];
        let mut free = Vec::new();
        for k in 1..=n {
            match alias(k) {
                Some((r, sign)) => members[r].push((k - 1, sign)),
                None => free.push(k - 1),
            }
        }
        let layers = track.layers();
        let (kt, ct) = (layers.railpad_stiffness, layers.railpad_damping);
        // ΔᵀS = (m+1)/2 on the harmonics: the pad force of harmonic r on its modes.
        let half = (m as f64 + 1.0) / 2.0;
        let mut blocks = Vec::new();
        for (r, modes) in members.iter().enumerate().skip(1) {
            let dofs = modes.len() + 2;
            let (u, b) = (dofs - 2, dofs - 1);
            let mut mass = vec![track.modal_mass; dofs];
            mass[u] = layers.sleeper_mass;
            mass[b] = layers.ballast_mass;
            let mut stiffness = DMatrix::zeros(dofs, dofs);
            let mut damping = DMatrix::zeros(dofs, dofs);
            for (i, &(k, si)) in modes.iter().enumerate() {
                stiffness[(i, i)] += track.modal_stiffness[k];
                damping[(i, i)] += track.modal_damping[k];
                // σ_k (m+1)/2 [k_t (W_r − u_r) + c_t (Ẇ_r − u̇_r)], W_r = Σ σ_j q_j.
                for (j, &(_, sj)) in modes.iter().enumerate() {
                    stiffness[(i, j)] += half * kt * si * sj;
                    damping[(i, j)] += half * ct * si * sj;
                }
                stiffness[(i, u)] -= half * kt * si;
                damping[(i, u)] -= half * ct * si;
                // The sleeper harmonic feels k_t (W_r − u_r) + c_t (Ẇ_r − u̇_r).
                stiffness[(u, i)] -= kt * si;
                damping[(u, i)] -= ct * si;
            }
            // K_D's eigenvalue for harmonic r (K = 0 for one sleeper); the free
            // ends enter through the end forces.
            let lambda = if m > 1 { 2.0 - 2.0 * (r as f64 * std::f64::consts::PI / (m as f64 + 1.0)).cos() } else { 0.0 };
            stiffness[(u, u)] += kt + layers.ballast_stiffness;
            damping[(u, u)] += ct + layers.ballast_damping;
            stiffness[(u, b)] -= layers.ballast_stiffness;
            damping[(u, b)] -= layers.ballast_damping;
            stiffness[(b, u)] -= layers.ballast_stiffness;
            damping[(b, u)] -= layers.ballast_damping;
            stiffness[(b, b)] += layers.ballast_stiffness + layers.subgrade_stiffness + layers.shear_stiffness * lambda;
            damping[(b, b)] += layers.ballast_damping + layers.subgrade_damping + layers.shear_damping * lambda;
            let (system, balance) = balanced_system(&mass, &stiffness, &damping);
            blocks.push(Block { modes: modes.iter().map(|&(k, _)| k).collect(), harmonic: Some(r), system, balance });
        }
        for &k in &free {
            let stiffness = DMatrix::from_element(1, 1, track.modal_stiffness[k]);
            let damping = DMatrix::from_element(1, 1, track.modal_damping[k]);
            let (system, balance) = balanced_system(&[track.modal_mass], &stiffness, &damping);
            blocks.push(Block { modes: vec![k], harmonic: None, system, balance });
        }
        let mut sine = vec![0.0; m * m];
        for j in 1..=m {
            for r in 1..=m {
                sine[(j - 1) * m + (r - 1)] = crate::track::modal::sleeper_sine(j * r, m);
            }
        }
        // Group the blocks by shape, in order of first appearance.
        let mut groups: Vec<Group> = Vec::new();
        let mut mode_place = vec![(0, 0, 0); n];
        let mut harmonic_place = vec![(0, 0); m];
        for (index, block) in blocks.iter().enumerate() {
            let shape = (block.modes.len(), block.harmonic.is_some());
            let g = match groups.iter().position(|g| (g.modes, g.harmonic) == shape) {
                Some(g) => g,
                None => {
                    groups.push(Group {
                        dofs: block.dofs(),
                        modes: shape.0,
                        harmonic: shape.1,
                        members: Vec::new(),
                        mode: Vec::new(),
                        transition: Vec::new(),
                        series: Vec::new(),
                        end_finish: Vec::new(),
                        end_weight: [Vec::new(), Vec::new()],
                        z: Vec::new(),
                        next: Vec::new(),
                    });
                    groups.len() - 1
                }
            };
            let member = groups[g].members.len();
            groups[g].members.push(index);
            for (i, &k) in block.modes.iter().enumerate() {
                mode_place[k] = (g, i, member);
            }
            if let Some(r) = block.harmonic {
                harmonic_place[r - 1] = (g, member);
            }
        }
        for group in &mut groups {
            let (stride, d, nb) = (group.stride(), group.states(), group.modes);
            group.mode = vec![0; nb * stride];
            for (b, &index) in group.members.iter().enumerate() {
                for (i, &k) in blocks[index].modes.iter().enumerate() {
                    let at = group.mode_at(i, b);
                    group.mode[at] = k;
                }
            }
            let columns = group.columns();
            group.transition = vec![0.0; d * columns * stride];
            group.series = vec![Vec::new(); nb * stride];
            for e in 0..2 {
                let row = if e == 0 { 0 } else { m - 1 };
                group.end_weight[e] = group
                    .members
                    .iter()
                    .map(|&index| blocks[index].harmonic.map_or(0.0, |r| sine[row * m + (r - 1)]))
                    .chain(std::iter::repeat(0.0))
                    .take(stride)
                    .collect();
            }
            group.end_finish = vec![0.0; columns * stride];
            group.z = vec![0.0; columns * stride];
            group.next = vec![0.0; columns * stride];
        }
        Ok(ExactLinear {
            modes: n,
            sleepers: m,
            length: track.length,
            force_per_modal_mass: force / track.modal_mass,
            blocks,
            groups,
            mode_place,
            harmonic_place,
            shear: (layers.shear_stiffness, layers.shear_damping),
            ballast_mass: layers.ballast_mass,
            step: f64::NAN,
            speed: f64::NAN,
            order: 0,
            series_scale: 0.0,
            end_solve: [[1.0, 0.0], [0.0, 1.0]],
            sin: vec![0.0; n],
            cos: vec![0.0; n],
            fused: fused_multiply_add_available(),
            stored: Vec::new(),
            steps: 0,
        })
    }

    /// Chooses the fused (AVX2 + FMA) kernel where the CPU has it (the
    /// default) or the portable one; both give the same result to rounding.
    pub fn use_fused_kernel(&mut self, on: bool) {
        self.fused = on && fused_multiply_add_available();
    }

    /// Whether the fused (AVX2 + FMA) kernel runs: [`Self::use_fused_kernel`]
    /// falls back to the portable one on a CPU without them (issue 34: so
    /// that a test comparing the two can tell it compared two).
    pub fn fused_kernel(&self) -> bool {
        self.fused
    }

    /// Order `P` of the load's Taylor series over a step (set with the step).
    pub fn order(&self) -> usize {
        self.order
    }

    /// The step the coefficients are for (NaN before [`Self::prepare`]).
    pub fn step_size(&self) -> f64 {
        self.step
    }

    /// Prepares the coefficients for step `h` and speed `v`, recomputing
    /// only what changed: a new step costs a few small matrix exponentials
    /// per mode, a new speed `O(n P)`. An error for a step the load's series
    /// does not cover ([`Self::check`]).
    pub fn prepare(&mut self, h: f64, v: f64) -> Result<()> {
        if h != self.step {
            Self::check(self.modes, self.sleepers, self.length, h)?;
            self.set_step(h);
            self.speed = f64::NAN;
        }
        if v != self.speed {
            self.set_speed(v);
        }
        Ok(())
    }

    fn set_step(&mut self, h: f64) {
        self.step = h;
        let alpha = Self::series_scale_of(self.modes, self.length, h);
        let order = Self::series_order(alpha).min(Self::MAX_ORDER);
        self.order = order;
        self.series_scale = alpha;
        let m = self.sleepers;
        let (kb, cb) = self.shear;
        // One sleeper has no neighbours: no shear and no ends (K = 0).
        let ends = (kb != 0.0 || cb != 0.0) && m > 1;
        for group in &mut self.groups {
            let d = group.states();
            for (b, &index) in group.members.iter().enumerate() {
                let block = &self.blocks[index];
                let unbalance = Unbalance(&block.balance);
                // The ballast velocity (last state) drives the end forces.
                let chain = if group.harmonic && ends { 2 } else { 0 };
                let (phi, series) = augmented_exponential(&block.system, h, d - 1, chain, 1.0);
                for i in 0..d {
                    for j in 0..d {
                        // Φ = D⁻¹ Φ̂ D
                        let at = group.transition_at(i, j, b);
                        group.transition[at] = unbalance.apply(i, phi[(i, j)]) * unbalance.factor(j);
                    }
                }
                if chain == 2 {
                    // U_e in this block is S_{e r} (2/(m+1)) / m_b on the ballast
                    // velocity; the weight S_{e r} is the drive's (set per step).
                    // G_0 = h φ1(hA) U, G_1 = h φ2(hA) U; the end column of the
                    // transition is Φ G_1 + G_0 − G_1 (see `ExactLinear::step`).
                    let w = 2.0 / (m as f64 + 1.0) / self.ballast_mass;
                    let g0: Vec<f64> = (0..d).map(|i| w * h * unbalance.apply(i, series[0][i])).collect();
                    let g1: Vec<f64> = (0..d).map(|i| w * h * unbalance.apply(i, series[1][i])).collect();
                    let drive = group.drive_slot();
                    for i in 0..d {
                        let at = group.state_at(i, b);
                        group.end_finish[at] = g1[i];
                        let phi_g1: f64 = (0..d).map(|j| unbalance.apply(i, phi[(i, j)]) * unbalance.factor(j) * g1[j]).sum();
                        let at = group.transition_at(i, drive, b);
                        group.transition[at] = phi_g1 + g0[i] - g1[i];
                    }
                }
                for (i, _) in block.modes.iter().enumerate() {
                    let (_, series) = augmented_exponential(&block.system, h, group.dofs + i, order + 1, alpha);
                    let at = group.mode_at(i, b);
                    let values = &mut group.series[at];
                    values.clear();
                    for column in &series {
                        values.extend((0..d).map(|row| h * unbalance.apply(row, column[row])));
                    }
                }
            }
        }
        // g_{n+1} = Vᵀ z̃ + (Vᵀ G_1) g_{n+1}, solved once for all steps.
        let mut vg = [[0.0; 2]; 2];
        for (e, row) in vg.iter_mut().enumerate() {
            for (f, x) in row.iter_mut().enumerate() {
                *x = self.groups.iter().map(|g| g.end_force(e, &g.weighted(f, &g.end_finish), self.shear)).sum();
            }
        }
        let a = [[1.0 - vg[0][0], -vg[0][1]], [-vg[1][0], 1.0 - vg[1][1]]];
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        self.end_solve = [[a[1][1] / det, -a[0][1] / det], [-a[1][0] / det, a[0][0] / det]];
    }

    fn set_speed(&mut self, v: f64) {
        self.speed = v;
        let force = self.force_per_modal_mass;
        for group in &mut self.groups {
            let d = group.states();
            for i in 0..group.modes {
                for b in 0..group.members.len() {
                    let at = group.mode_at(i, b);
                    let k = group.mode[at];
                    let omega_h = (k + 1) as f64 * std::f64::consts::PI / self.length * v * self.step;
                    let ratio = if self.series_scale > 0.0 { omega_h / self.series_scale } else { 0.0 };
                    // d^p/ds^p sin(θ + ωs) = ω^p sin(θ + pπ/2): even p load sin θ, odd p cos θ.
                    let (mut sin_part, mut cos_part) = ([0.0; 2 * MAX_DOFS], [0.0; 2 * MAX_DOFS]);
                    let mut power = force;
                    for (p, column) in group.series[at].chunks_exact(d).enumerate() {
                        let sign = if p % 4 < 2 { 1.0 } else { -1.0 };
                        let target = if p % 2 == 0 { &mut sin_part } else { &mut cos_part };
                        for (t, x) in target.iter_mut().zip(column) {
                            *t += sign * power * x;
                        }
                        power *= ratio;
                    }
                    for row in 0..d {
                        let (s, c) = (group.transition_at(row, d + 2 * i, b), group.transition_at(row, d + 2 * i + 1, b));
                        group.transition[s] = sin_part[row];
                        group.transition[c] = cos_part[row];
                    }
                }
            }
        }
    }

    /// Takes the track part of a state `y` (the layout of
    /// [`crate::system::Layout`] without a vehicle, its supports in the
    /// orthonormal harmonics `Ŝ Z_s`, [`crate::track::modal::TrackState`])
    /// into this propagator's: `u = (2/(m+1)) S Z_s = Ŝ Z_s/√h`, `h = (m+1)/2`,
    /// the same for the ballast and the velocities.
    pub fn load_state(&mut self, y: &[f64]) {
        let (n, m) = (self.modes, self.sleepers);
        let np = n + 2 * m;
        if self.stored.as_slice() == &y[..2 * np] {
            return; // the state this propagator left: its own harmonic state is exact
        }
        for (k, &(g, i, b)) in self.mode_place.iter().enumerate() {
            let group = &mut self.groups[g];
            let (at, velocity) = (group.state_at(i, b), group.state_at(group.dofs + i, b));
            group.z[at] = y[k];
            group.z[velocity] = y[np + k];
        }
        let root_h = crate::track::modal::harmonic_norm(m);
        for (r, &(g, b)) in self.harmonic_place.iter().enumerate() {
            let group = &mut self.groups[g];
            let dofs = group.dofs;
            for (slot, start) in [(dofs - 2, n), (dofs - 1, n + m), (2 * dofs - 2, np + n), (2 * dofs - 1, np + n + m)] {
                let at = group.state_at(slot, b);
                group.z[at] = y[start + r] / root_h;
            }
        }
        // The end forces of this state drive the first step; keep z̃ = z − c G_1.
        let g = self.end_forces(|group| &group.z);
        for group in &mut self.groups {
            let (columns, slot) = (group.columns(), group.drive_slot());
            Group::set_drive(&mut group.z, &group.end_weight, g, columns, slot);
            group.apply_end_share(-1.0);
        }
    }

    /// The end forces `(g_1, g_m)` of the states `state(group)` of every group.
    fn end_forces<'a>(&'a self, state: impl Fn(&'a Group) -> &'a [f64]) -> [f64; 2] {
        let mut g = [0.0; 2];
        for group in &self.groups {
            for (e, ge) in g.iter_mut().enumerate() {
                *ge += group.end_force(e, state(group), self.shear);
            }
        }
        g
    }

    /// Writes the harmonic state back into the track part of `y`: `Ŝ Z_s = √h u`.
    pub fn store_state(&mut self, y: &mut [f64]) {
        let (n, m) = (self.modes, self.sleepers);
        let np = n + 2 * m;
        for (k, &(g, i, b)) in self.mode_place.iter().enumerate() {
            let group = &self.groups[g];
            y[k] = group.true_state(i, b);
            y[np + k] = group.true_state(group.dofs + i, b);
        }
        let root_h = crate::track::modal::harmonic_norm(m);
        for (r, &(g, b)) in self.harmonic_place.iter().enumerate() {
            let group = &self.groups[g];
            let dofs = group.dofs;
            for (slot, start) in [(dofs - 2, n), (dofs - 1, n + m), (2 * dofs - 2, np + n), (2 * dofs - 1, np + n + m)] {
                y[start + r] = root_h * group.true_state(slot, b);
            }
        }
        self.stored.clear();
        self.stored.extend_from_slice(&y[..2 * np]);
    }

    /// One step with the force at `x` at the start of the step (coefficients
    /// from [`Self::prepare`]); allocates nothing.
    ///
    /// With `z_n = z̃_n + G_1 g_n` (`G_e` weighted by `S_{e r}`), the step is
    /// `z̃_{n+1} = Φ z̃_n + Γ(θ) + (Φ G_1 + G_0 − G_1) g_n`: the exact
    /// propagation of the blocks with the end forces linear over the step,
    /// `g(s) = g_n + (g_{n+1} − g_n) s/h`; then
    /// `g_{n+1} = (I − Vᵀ G_1)⁻¹ Vᵀ z̃_{n+1}` (`Vᵀ z = g`) closes it implicitly.
    pub fn step(&mut self, x: f64) {
        crate::track::modal::sin_cos_series(x, self.length, &mut self.sin, &mut self.cos);
        for group in &mut self.groups {
            group.propagate(&self.sin, &self.cos, self.fused);
        }
        let guess = self.end_forces(|group| &group.next);
        let s = &self.end_solve;
        let g = [s[0][0] * guess[0] + s[0][1] * guess[1], s[1][0] * guess[0] + s[1][1] * guess[1]];
        for group in &mut self.groups {
            let (columns, slot) = (group.columns(), group.drive_slot());
            Group::set_drive(&mut group.next, &group.end_weight, g, columns, slot);
            std::mem::swap(&mut group.z, &mut group.next);
        }
        self.steps += 1;
    }
}

/// Undoes a block's balancing `ẑ = D z`, `D = diag(ω_i (positions), 1 (velocities))`.
struct Unbalance<'a>(&'a [f64]);

impl Unbalance<'_> {
    /// `D_ii`.
    fn factor(&self, i: usize) -> f64 {
        self.0.get(i).copied().unwrap_or(1.0)
    }
    /// `(D⁻¹ x)_i`.
    fn apply(&self, i: usize, x: f64) -> f64 {
        x / self.factor(i)
    }
}

/// The first-order matrix `A = [0 I; −M⁻¹K −M⁻¹C]` of `M ẍ + C ẋ + K x`,
/// balanced as `D A D⁻¹` with `D = diag(ω_i, 1)`, `ω_i = sqrt(K_ii/M_i)`, so
/// that its entries are rates (1/s) rather than `ω²`; and the `ω_i`.
fn balanced_system(mass: &[f64], stiffness: &DMatrix<f64>, damping: &DMatrix<f64>) -> (DMatrix<f64>, Vec<f64>) {
    let n = mass.len();
    let scale: Vec<f64> = (0..n).map(|i| (stiffness[(i, i)] / mass[i]).sqrt().max(1.0)).collect();
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = scale[i];
        for j in 0..n {
            a[(n + i, j)] = -stiffness[(i, j)] / (mass[i] * scale[j]);
            a[(n + i, n + j)] = -damping[(i, j)] / mass[i];
        }
    }
    (a, scale)
}

/// `exp(hA)` and, for `chain > 0`, the vectors `α^p φ_{p+1}(hA) e_c`,
/// `p = 0..chain`, from one exponential of the augmented matrix
/// `[hA e_c 0; 0 0 α; …; 0 0 0]` (Al-Mohy and Higham 2011, Theorem 2.1):
/// no cancellation for small `hA`.
fn augmented_exponential(a: &DMatrix<f64>, h: f64, column: usize, chain: usize, alpha: f64) -> (DMatrix<f64>, Vec<Vec<f64>>) {
    let d = a.nrows();
    let size = d + chain;
    let mut big = DMatrix::zeros(size, size);
    big.view_mut((0, 0), (d, d)).copy_from(&(a * h));
    if chain > 0 {
        big[(column, d)] = 1.0;
        for i in 0..chain - 1 {
            big[(d + i, d + i + 1)] = alpha;
        }
    }
    let e = big.exp();
    let phi = e.view((0, 0), (d, d)).into_owned();
    let series = (0..chain).map(|p| (0..d).map(|i| e[(i, d + p)]).collect()).collect();
    (phi, series)
}

//! The linear track under the moving force, propagated exactly over each
//! step (`solver.method = "exact_linear"`, the default for the moving force).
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
//!   remainder `(β_n v h)^{P+1}/(P+1)!` at 150 m/s is below 1e-16 (at most
//!   [`ExactLinear::MAX_ORDER`]).
//!
//! The free-end correction of the ballast shear couples the blocks through
//! two scalars, the end forces `g_e = k_b Z_b,e + c_b Ż_b,e` (`e = 1, m`);
//! they are taken linear in time over the step and solved for implicitly
//! (the exponential trapezoidal rule: second order in that small coupling,
//! A-stable). Everything else is exact to rounding, for any step.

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

/// Blocks of one shape, stored interleaved (`value[slot·stride + member]`,
/// `stride` = [`Group::stride`])
/// so that one loop over the members does the same arithmetic for all of
/// them and vectorises.
#[derive(Debug, Clone)]
struct Group {
    /// Positions per block; a block has twice as many states.
    dofs: usize,
    /// Rail modes per block.
    modes: usize,
    /// Whether the blocks carry a sleeper harmonic (and so the end forces).
    harmonic: bool,
    /// Number of blocks.
    count: usize,
    /// Indices into [`ExactLinear::blocks`].
    members: Vec<usize>,
    /// Rail mode in slot `i` of member `b`: `mode[i·stride + b]`.
    mode: Vec<usize>,
    /// `Φ_ij` of member `b`: `transition[(i·d + j)·stride + b]`, `d = 2·dofs`.
    transition: Vec<f64>,
    /// `Γ_sin` and `Γ_cos` of the mode in slot `i`, row `row`: `[(row·modes + i)·stride + b]`.
    load_sin: Vec<f64>,
    load_cos: Vec<f64>,
    /// `h α^p φ_{p+1}(hA) e_k`, `p = 0..=order`, of the mode in slot `i` of member `b`
    /// (index `i·stride + b`), for rebuilding `Γ` at a new speed.
    series: Vec<Vec<f64>>,
    /// `h (φ1 − φ2)(hA) U_e` and `h φ2(hA) U_e` of the end forces: `[e][row·stride + b]`.
    end_start: [Vec<f64>; 2],
    end_finish: [Vec<f64>; 2],
    /// `S_{e r}` of each member's harmonic, first (`e = 0`) and last sleeper.
    end_weight: [Vec<f64>; 2],
    /// State `[slot·stride + b]` and the next one.
    z: Vec<f64>,
    next: Vec<f64>,
    /// `sin(β_k x)` and `cos(β_k x)` gathered in the layout of `mode`.
    sin: Vec<f64>,
    cos: Vec<f64>,
}

/// Members processed together; groups are padded with inert members to a multiple.
const LANES: usize = 8;

/// Most rail modes on one sleeper harmonic (about the modes per span) for
/// which the propagator is built: its blocks are dense.
pub const MAX_BLOCK_MODES: usize = 16;
const MAX_DOFS: usize = MAX_BLOCK_MODES + 2;

impl Group {
    fn states(&self) -> usize {
        2 * self.dofs
    }

    /// Members including the padding.
    fn stride(&self) -> usize {
        self.count.div_ceil(LANES) * LANES
    }

    // The layout: members in chunks of LANES; inside a chunk, everything one
    // member-chunk needs is contiguous, lanes innermost.

    /// Index of state `slot` of `member` in `z`, `next` and the end vectors.
    fn state_at(&self, slot: usize, member: usize) -> usize {
        ((member / LANES) * self.states() + slot) * LANES + member % LANES
    }
    /// Index of `Φ_{row, j}` of `member`.
    fn transition_at(&self, row: usize, j: usize, member: usize) -> usize {
        let d = self.states();
        (((member / LANES) * d + row) * d + j) * LANES + member % LANES
    }
    /// Index of row `row` of `Γ` of the mode in slot `i` of `member`.
    fn load_at(&self, row: usize, i: usize, member: usize) -> usize {
        (((member / LANES) * self.states() + row) * self.modes + i) * LANES + member % LANES
    }
    /// Index of the mode in slot `i` of `member` in `mode`, `sin`, `cos` and `series`.
    fn mode_at(&self, i: usize, member: usize) -> usize {
        ((member / LANES) * self.modes + i) * LANES + member % LANES
    }

    /// `next = Φ z + Σ_k (sin θ_k Γ_sin,k + cos θ_k Γ_cos,k) + Σ_e g_e G_start,e`,
    /// with fused multiply–adds on 4-wide vectors where the CPU has them.
    fn propagate(&mut self, sin: &[f64], cos: &[f64], start: [f64; 2], fused: bool) {
        #[cfg(target_arch = "x86_64")]
        #[allow(unsafe_code)]
        if fused {
            // SAFETY: `fused` is set only where the CPU reports AVX2 and FMA
            // ([`fused_multiply_add_available`]).
            unsafe { self.propagate_fused(sin, cos, start) };
            return;
        }
        let _ = fused;
        self.propagate_with::<false>(sin, cos, start);
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    #[allow(unsafe_code)]
    unsafe fn propagate_fused(&mut self, sin: &[f64], cos: &[f64], start: [f64; 2]) {
        self.propagate_with::<true>(sin, cos, start);
    }

    /// [`Self::propagate`], [`LANES`] members at a time with the sums in
    /// registers; `FUSED` uses `mul_add` (one rounding instead of two).
    #[inline(always)]
    fn propagate_with<const FUSED: bool>(&mut self, sin: &[f64], cos: &[f64], start: [f64; 2]) {
        let madd = |a: f64, b: f64, c: f64| if FUSED { a.mul_add(b, c) } else { a * b + c };
        for ((s, c), &k) in self.sin.iter_mut().zip(self.cos.iter_mut()).zip(&self.mode) {
            *s = sin[k];
            *c = cos[k];
        }
        let (d, nb) = (self.states(), self.modes);
        let states = self.z.chunks_exact(d * LANES).zip(self.next.chunks_exact_mut(d * LANES));
        let trig = self.sin.chunks_exact(nb * LANES).zip(self.cos.chunks_exact(nb * LANES));
        let transition = self.transition.chunks_exact(d * d * LANES);
        let loads = self.load_sin.chunks_exact(d * nb * LANES).zip(self.load_cos.chunks_exact(d * nb * LANES));
        let ends = self.end_start[0].chunks_exact(d * LANES).zip(self.end_start[1].chunks_exact(d * LANES));
        for (((((z, next), (sin, cos)), phi), (gs, gc)), (e0, e1)) in states.zip(trig).zip(transition).zip(loads).zip(ends) {
            // Two rows at a time: two independent sums per lane, one load of z.
            let pairs = next.chunks_exact_mut(2 * LANES).zip(phi.chunks_exact(2 * d * LANES));
            let pair_loads = gs.chunks_exact(2 * nb * LANES).zip(gc.chunks_exact(2 * nb * LANES));
            let pair_ends = e0.chunks_exact(2 * LANES).zip(e1.chunks_exact(2 * LANES));
            for (((out, phi), (gs, gc)), (e0, e1)) in pairs.zip(pair_loads).zip(pair_ends) {
                let (mut a, mut b) = ([0.0; LANES], [0.0; LANES]);
                let (phi_a, phi_b) = phi.split_at(d * LANES);
                for ((pa, pb), x) in phi_a.chunks_exact(LANES).zip(phi_b.chunks_exact(LANES)).zip(z.chunks_exact(LANES)) {
                    for l in 0..LANES {
                        a[l] = madd(pa[l], x[l], a[l]);
                        b[l] = madd(pb[l], x[l], b[l]);
                    }
                }
                let (gsa, gsb) = gs.split_at(nb * LANES);
                let (gca, gcb) = gc.split_at(nb * LANES);
                let sines = sin.chunks_exact(LANES).zip(cos.chunks_exact(LANES));
                let gains = gsa.chunks_exact(LANES).zip(gca.chunks_exact(LANES)).zip(gsb.chunks_exact(LANES).zip(gcb.chunks_exact(LANES)));
                for (((sa, ca), (sb, cb)), (s, c)) in gains.zip(sines) {
                    for l in 0..LANES {
                        a[l] = madd(s[l], sa[l], madd(c[l], ca[l], a[l]));
                        b[l] = madd(s[l], sb[l], madd(c[l], cb[l], b[l]));
                    }
                }
                let (out_a, out_b) = out.split_at_mut(LANES);
                let (e0a, e0b) = e0.split_at(LANES);
                let (e1a, e1b) = e1.split_at(LANES);
                for l in 0..LANES {
                    out_a[l] = madd(start[0], e0a[l], madd(start[1], e1a[l], a[l]));
                    out_b[l] = madd(start[0], e0b[l], madd(start[1], e1b[l], b[l]));
                }
            }
        }
    }

    /// `Σ_b S_{e r_b} (k_b b_r + c_b ḃ_r)` of state `z` (in this group's layout).
    fn end_force(&self, e: usize, z: &[f64], shear: (f64, f64)) -> f64 {
        if !self.harmonic {
            return 0.0;
        }
        let d = self.states();
        let (ballast, velocity) = ((self.dofs - 1) * LANES, (d - 1) * LANES);
        let mut g = 0.0;
        for (z, w) in z.chunks_exact(d * LANES).zip(self.end_weight[e].chunks_exact(LANES)) {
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
    /// `S_jr`, row-major `m × m` (symmetric).
    sine: Vec<f64>,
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
    /// Largest Taylor order of the load over a step.
    pub const MAX_ORDER: usize = 24;
    /// Speed the series order is chosen for, m/s (the largest allowed).
    const DESIGN_SPEED: f64 = 150.0;

    /// Rail modes on the most populated sleeper harmonic of a track with
    /// `modes` modes on `sleepers` sleepers (at most [`MAX_BLOCK_MODES`] for
    /// [`Self::new`]).
    pub fn block_modes(modes: usize, sleepers: usize) -> usize {
        let period = 2 * (sleepers + 1);
        // Modes k ≤ modes with k ≡ a (mod period), 0 < a < period.
        let congruent = |a: usize| if modes >= a { (modes - a) / period + 1 } else { 0 };
        (1..=sleepers).map(|r| congruent(r) + congruent(period - r)).max().unwrap_or(0)
    }

    /// The propagator of `track` under the moving force `force`, N; the
    /// track must have at most [`MAX_BLOCK_MODES`] modes per sleeper harmonic
    /// ([`Self::block_modes`], checked by parameter validation).
    pub fn new(track: &ModalTrack, force: f64) -> Self {
        let (n, m) = (track.modes, track.sleepers);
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
            // K_D's eigenvalue for harmonic r; the free ends enter through the end forces.
            let lambda = 2.0 - 2.0 * (r as f64 * std::f64::consts::PI / (m as f64 + 1.0)).cos();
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
                let jr = (j * r) % period;
                sine[(j - 1) * m + (r - 1)] = (jr as f64 * std::f64::consts::PI / (m as f64 + 1.0)).sin();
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
                        count: 0,
                        members: Vec::new(),
                        mode: Vec::new(),
                        transition: Vec::new(),
                        load_sin: Vec::new(),
                        load_cos: Vec::new(),
                        series: Vec::new(),
                        end_start: [Vec::new(), Vec::new()],
                        end_finish: [Vec::new(), Vec::new()],
                        end_weight: [Vec::new(), Vec::new()],
                        z: Vec::new(),
                        next: Vec::new(),
                        sin: Vec::new(),
                        cos: Vec::new(),
                    });
                    groups.len() - 1
                }
            };
            let member = groups[g].count;
            groups[g].count += 1;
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
            group.transition = vec![0.0; d * d * stride];
            group.load_sin = vec![0.0; d * nb * stride];
            group.load_cos = vec![0.0; d * nb * stride];
            group.series = vec![Vec::new(); nb * stride];
            for e in 0..2 {
                group.end_start[e] = vec![0.0; d * stride];
                group.end_finish[e] = vec![0.0; d * stride];
                let row = if e == 0 { 0 } else { m - 1 };
                group.end_weight[e] = group
                    .members
                    .iter()
                    .map(|&index| blocks[index].harmonic.map_or(0.0, |r| sine[row * m + (r - 1)]))
                    .chain(std::iter::repeat(0.0))
                    .take(stride)
                    .collect();
            }
            group.z = vec![0.0; d * stride];
            group.next = vec![0.0; d * stride];
            group.sin = vec![0.0; nb * stride];
            group.cos = vec![0.0; nb * stride];
        }
        ExactLinear {
            modes: n,
            sleepers: m,
            length: track.length,
            force_per_modal_mass: force / track.modal_mass,
            blocks,
            groups,
            mode_place,
            harmonic_place,
            sine,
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
            steps: 0,
        }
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
    /// per mode, a new speed `O(n P)`.
    pub fn prepare(&mut self, h: f64, v: f64) {
        if h != self.step {
            self.set_step(h);
            self.speed = f64::NAN;
        }
        if v != self.speed {
            self.set_speed(v);
        }
    }

    fn set_step(&mut self, h: f64) {
        self.step = h;
        let alpha = self.modes as f64 * std::f64::consts::PI / self.length * Self::DESIGN_SPEED * h;
        let (mut order, mut term) = (0, alpha);
        while term > 1e-16 && order < Self::MAX_ORDER {
            order += 1;
            term *= alpha / (order as f64 + 1.0);
        }
        self.order = order;
        self.series_scale = alpha;
        let m = self.sleepers;
        let (kb, cb) = self.shear;
        let ends = kb != 0.0 || cb != 0.0;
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
                    let r = block.harmonic.unwrap_or(1);
                    // U_e in this block: (2/(m+1)) S_{e r} / m_b on the ballast velocity.
                    for (e, row) in [0, m - 1].into_iter().enumerate() {
                        let w = 2.0 / (m as f64 + 1.0) * self.sine[row * m + (r - 1)] / self.ballast_mass;
                        for (i, (&p1, &p2)) in series[0].iter().zip(&series[1]).enumerate() {
                            let (p1, p2) = (unbalance.apply(i, p1), unbalance.apply(i, p2));
                            let at = group.state_at(i, b);
                            group.end_start[e][at] = w * h * (p1 - p2);
                            group.end_finish[e][at] = w * h * p2;
                        }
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
                *x = self.groups.iter().map(|g| g.end_force(e, &g.end_finish[f], self.shear)).sum();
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
                for b in 0..group.count {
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
                        let at = group.load_at(row, i, b);
                        group.load_sin[at] = sin_part[row];
                        group.load_cos[at] = cos_part[row];
                    }
                }
            }
        }
    }

    /// Takes the track part of a physical state `y` (the layout of
    /// [`crate::system::Layout`] without a vehicle) into harmonic coordinates:
    /// `u = (2/(m+1)) S Z_s`, the same for the ballast and the velocities.
    pub fn load_state(&mut self, y: &[f64]) {
        let (n, m) = (self.modes, self.sleepers);
        let np = n + 2 * m;
        for (k, &(g, i, b)) in self.mode_place.iter().enumerate() {
            let group = &mut self.groups[g];
            
            let (at, velocity) = (group.state_at(i, b), group.state_at(group.dofs + i, b));
            group.z[at] = y[k];
            group.z[velocity] = y[np + k];
        }
        let inverse = 2.0 / (m as f64 + 1.0);
        for (r, &(g, b)) in self.harmonic_place.iter().enumerate() {
            let group = &mut self.groups[g];
            let dofs = group.dofs;
            let row = &self.sine[r * m..(r + 1) * m];
            for (slot, start) in [(dofs - 2, n), (dofs - 1, n + m), (2 * dofs - 2, np + n), (2 * dofs - 1, np + n + m)] {
                let at = group.state_at(slot, b);
                group.z[at] = inverse * crate::track::modal::dot(row, &y[start..start + m]);
            }
        }
    }

    /// Writes the harmonic state back into the track part of `y`: `Z_s = S u`.
    pub fn store_state(&self, y: &mut [f64]) {
        let (n, m) = (self.modes, self.sleepers);
        let np = n + 2 * m;
        for (k, &(g, i, b)) in self.mode_place.iter().enumerate() {
            let group = &self.groups[g];
            
            y[k] = group.z[group.state_at(i, b)];
            y[np + k] = group.z[group.state_at(group.dofs + i, b)];
        }
        for start in [n, n + m, np + n, np + n + m] {
            y[start..start + m].fill(0.0);
        }
        for (r, &(g, b)) in self.harmonic_place.iter().enumerate() {
            let group = &self.groups[g];
            let dofs = group.dofs;
            // S is symmetric: column r is row r.
            let column = &self.sine[r * m..(r + 1) * m];
            for (slot, start) in [(dofs - 2, n), (dofs - 1, n + m), (2 * dofs - 2, np + n), (2 * dofs - 1, np + n + m)] {
                let amplitude = group.z[group.state_at(slot, b)];
                for (yj, s) in y[start..start + m].iter_mut().zip(column) {
                    *yj += s * amplitude;
                }
            }
        }
    }

    /// One step with the force at `x` at the start of the step (coefficients
    /// from [`Self::prepare`]); allocates nothing.
    pub fn step(&mut self, x: f64) {
        crate::track::modal::sin_cos_series(x, self.length, &mut self.sin, &mut self.cos);
        let shear = self.shear;
        let mut start = [0.0; 2];
        for group in &self.groups {
            for (e, g) in start.iter_mut().enumerate() {
                *g += group.end_force(e, &group.z, shear);
            }
        }
        // The end forces, linear over the step: z̃ = Φz + load + (G_0 − G_1) g_n,
        // then g_{n+1} = (I − VᵀG_1)⁻¹ Vᵀ z̃ and z = z̃ + G_1 g_{n+1}.
        let mut guess = [0.0; 2];
        for group in &mut self.groups {
            group.propagate(&self.sin, &self.cos, start, self.fused);
            for (e, g) in guess.iter_mut().enumerate() {
                *g += group.end_force(e, &group.next, shear);
            }
        }
        let s = &self.end_solve;
        let finish = [s[0][0] * guess[0] + s[0][1] * guess[1], s[1][0] * guess[0] + s[1][1] * guess[1]];
        for group in &mut self.groups {
            if group.harmonic {
                let ends = group.end_finish[0].iter().zip(&group.end_finish[1]);
                for (z, (a, b)) in group.next.iter_mut().zip(ends) {
                    *z += finish[0] * a + finish[1] * b;
                }
            }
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

//! The rail under a contact patch that moves with the wheel, as a Taylor
//! polynomial about the patch centre (model.md §5.1): [`PatchExpansion`],
//! built once per patch, and its scratch.

use super::harmonics::sin_cos_series;
use super::kernels::{expand_terms, modal_load_any, spring_forces_terms, spring_pass, SpringSums, LANES};
#[cfg(target_arch = "x86_64")]
use super::kernels::{modal_load_avx2, prepare_chunks_avx2};
use super::ModalTrack;

/// Calls `f::<N>(args)` for `N = terms` in `1..=16` (the loops over the
/// orders unrolled, their sums in registers), else `otherwise`.
macro_rules! by_terms {
    ($terms:expr, $f:ident($($arg:expr),*), $otherwise:expr) => {
        match $terms {
            1 => $f::<1>($($arg),*),
            2 => $f::<2>($($arg),*),
            3 => $f::<3>($($arg),*),
            4 => $f::<4>($($arg),*),
            5 => $f::<5>($($arg),*),
            6 => $f::<6>($($arg),*),
            7 => $f::<7>($($arg),*),
            8 => $f::<8>($($arg),*),
            9 => $f::<9>($($arg),*),
            10 => $f::<10>($($arg),*),
            11 => $f::<11>($($arg),*),
            12 => $f::<12>($($arg),*),
            13 => $f::<13>($($arg),*),
            14 => $f::<14>($($arg),*),
            15 => $f::<15>($($arg),*),
            16 => $f::<16>($($arg),*),
            _ => $otherwise,
        }
    };
}

/// `pub fn NAME(&self, args)` that runs `WITH` compiled for AVX2 (`WIDE`)
/// where [`PatchExpansion::wide_registers`] says the CPU has it, else as
/// built for any x86-64: the same operations in the same order (no fused
/// multiply–adds), so the results are bitwise the same; the explicit
/// four-lane sums then take one register instead of two.
macro_rules! wide_variant {
    ($(#[$attr:meta])* $vis:vis fn $name:ident(&self $(, $arg:ident: $ty:ty)*) via $wide:ident, $with:ident) => {
        $(#[$attr])*
        $vis fn $name(&self $(, $arg: $ty)*) {
            #[cfg(target_arch = "x86_64")]
            #[allow(unsafe_code)]
            if self.wide_registers {
                // SAFETY: `wide_registers` is set only where the CPU reports AVX2.
                unsafe { self.$wide($($arg),*) };
                return;
            }
            self.$with($($arg),*);
        }

        #[cfg(target_arch = "x86_64")]
        #[target_feature(enable = "avx2")]
        #[allow(unsafe_code)]
        unsafe fn $wide(&self $(, $arg: $ty)*) {
            self.$with($($arg),*);
        }
    };
}

/// The rail under a contact patch that moves with the wheel, as a Taylor
/// polynomial in the offset `ξ` from the patch centre `x_c`:
///
/// `z_r(x_c + ξ) = Σ_k q_k sin(β_k x_c + β_k ξ) = Σ_p c_p u^p`, `u = ξ/δ`, `β_k = kπ/L`,
/// `c_p = Σ_k q_k (β_k δ)^p/p! · sin(β_k x_c + pπ/2)`.
///
/// The same expansion distributes the spring forces back onto the modes
/// through their moments `μ_p = Σ_i F_i u_i^p`. The order `P` is chosen so
/// that the series remainder `(β_n δ)^(P+1)/(P+1)!` is below [`PatchExpansion::TOLERANCE`],
/// so the rail under the springs is that of the direct evaluation within
/// `1e-9·Σ|q_k|` (about 1e-12 m: 1e-8 of a static penetration) and each
/// mode's load within `1e-9·Σ F_i`, at a cost of `O((P+1)·n)` per patch
/// instead of `O(n_c·n)` (docs/model.md §5.1).
#[derive(Debug, Clone)]
pub struct PatchExpansion {
    modes: usize,
    order: usize,
    half_length: f64,
    /// `(β_k δ)^p / p!`, row `p`, column `k`.
    weights: Vec<f64>,
    /// The same weights by blocks of [`LANES`] modes (the last block padded
    /// with zeros): block `b`, order `p`, lane `l` at `(b·(P+1) + p)·LANES + l`,
    /// so that a pass over the modes reads every order of a block together.
    blocks: Vec<f64>,
    /// For each order `p ≤ P`, the largest `|u|` up to which it meets
    /// [`PatchExpansion::TOLERANCE`]: points close to the centre need fewer terms.
    reach: Vec<f64>,
    /// Whether the CPU has AVX2 for the wide variants of the sums (the same
    /// operations in the same order: bitwise the same results).
    wide_registers: bool,
    /// The Timoshenko rail's deflection amplitudes per mode (`2n`): the
    /// expansion runs on the deflection's `n` sine coefficients, gathered
    /// from the modes and its load scattered back onto them. Empty for
    /// Euler–Bernoulli, whose modes are the sines.
    branch_deflection: Vec<f64>,
}

/// Per-evaluation scratch of a [`PatchExpansion`], sized once.
#[derive(Debug, Clone)]
pub struct PatchScratch {
    /// `sin(β_k x_c)`, `cos(β_k x_c)` and `q_k` times each, padded with
    /// zeros to whole blocks of [`LANES`] modes.
    centre_sin: Vec<f64>,
    centre_cos: Vec<f64>,
    q_sin: Vec<f64>,
    q_cos: Vec<f64>,
    /// Polynomial coefficients `c_p` of the rail displacement, valid up to `order`.
    coefficients: Vec<f64>,
    /// Force moments `μ_p`, up to `order`.
    moments: Vec<f64>,
    /// Per-lane partial sums of the moments in [`PatchExpansion::spring_forces`].
    moment_lanes: Vec<[f64; LANES]>,
    /// The modal load of [`PatchExpansion::add_modal_load`] before it is added, per (padded) mode.
    even: Vec<f64>,
    /// Order of this evaluation ([`PatchExpansion::expand`]).
    order: usize,
    /// `Σ_k |q_k| β_k δ`: a bound on `|z_r(x_c + ξ) − z_r(x_c)|` over the patch.
    variation: f64,
    /// The centre `centre_sin` and `centre_cos` belong to (NaN: none yet).
    centre_at: f64,
    /// Number of modes `n` (the vectors above are padded).
    modes: usize,
    /// The Timoshenko rail's deflection coefficients (empty for Euler–Bernoulli).
    deflection: Vec<f64>,
}

impl PatchScratch {
    /// `sin(kπx_c/L)` for `k = 1..n` of the last [`PatchExpansion::prepare`],
    /// if its centre `x_c` lies within `near` of `x`.
    pub fn centre_sines_near(&self, x: f64, near: f64) -> Option<&[f64]> {
        // The Timoshenko modes' shapes are not the sines (`deflection` in use).
        ((self.centre_at - x).abs() <= near && self.deflection.is_empty()).then_some(&self.centre_sin[..self.modes])
    }
}

impl PatchExpansion {
    /// Largest neglected term of the series, relative to `Σ|q_k|` (the rail)
    /// and to `Σ F_i` (the load). 1e-12 before issue 12: 1e-9 drops two
    /// orders at the default patch (8 → 6) and moves the default scenario's
    /// outputs by 3e-13 of their peaks against the direct evaluation.
    pub const TOLERANCE: f64 = 1e-9;
    /// Above this order the patch is too long for the expansion to pay.
    pub const MAX_ORDER: usize = 40;

    /// The expansion for patch points within `±half_length` of the centre, or
    /// `None` when it would need more than [`Self::MAX_ORDER`] terms.
    pub fn new(track: &ModalTrack, half_length: f64) -> Option<Self> {
        let n = track.wavenumbers;
        let beta = |k: usize| k as f64 * std::f64::consts::PI / track.length;
        let largest = beta(n) * half_length;
        let mut order = 0;
        let mut term = largest; // a^(P+1)/(P+1)! for P = order
        while term > Self::TOLERANCE {
            order += 1;
            term *= largest / (order as f64 + 1.0);
            if order > Self::MAX_ORDER {
                return None;
            }
        }
        // Rows up to `P + ORDER_BLOCK − 1`, so that the order-blocked sums
        // can always read whole blocks (the extra rows' results are dropped).
        let mut weights = vec![0.0; (order + ORDER_BLOCK) * n];
        for k in 0..n {
            let a = beta(k + 1) * half_length;
            let mut w = 1.0;
            for p in 0..order + ORDER_BLOCK {
                weights[p * n + k] = w;
                w *= a / (p as f64 + 1.0);
            }
        }
        // (a·u)^(p+1)/(p+1)! ≤ TOLERANCE  ⇔  u ≤ (TOLERANCE·(p+1)!)^(1/(p+1)) / a
        let mut factorial = 1.0;
        let reach = (0..=order)
            .map(|p| {
                factorial *= (p + 1) as f64;
                ((Self::TOLERANCE * factorial).powf(1.0 / (p + 1) as f64) / largest).min(1.0)
            })
            .collect();
        let mut blocks = vec![0.0; n.div_ceil(LANES) * (order + 1) * LANES];
        for k in 0..n {
            for p in 0..=order {
                blocks[((k / LANES) * (order + 1) + p) * LANES + k % LANES] = weights[p * n + k];
            }
        }
        let branch_deflection = track.branches.as_ref().map_or_else(Vec::new, |b| b.deflection.clone());
        Some(PatchExpansion { modes: n, order, half_length, weights, blocks, reach, wide_registers: wide_registers_available(), branch_deflection })
    }

    /// The smallest order that meets the tolerance for points with `|u| ≤ u_max`.
    pub fn order_for(&self, u_max: f64) -> usize {
        self.reach.iter().position(|&r| r >= u_max).unwrap_or(self.order)
    }

    /// Polynomial order `P`.
    pub fn order(&self) -> usize {
        self.order
    }

    /// Whether the wide (AVX2) variants of the sums run: where the CPU has
    /// AVX2, unless [`Self::use_wide_registers`] turned them off.
    pub fn wide_registers(&self) -> bool {
        self.wide_registers
    }

    /// Test hook (issue 34): run the portable variants (`false`) or, where
    /// the CPU has AVX2, the wide ones (`true`, the default), so that tests
    /// can compare the two bit for bit.
    pub fn use_wide_registers(&mut self, on: bool) {
        self.wide_registers = on && wide_registers_available();
    }

    /// Scratch memory for this expansion.
    pub fn scratch(&self) -> PatchScratch {
        let n = self.modes;
        let padded = n.div_ceil(LANES) * LANES;
        PatchScratch {
            centre_sin: vec![0.0; padded],
            centre_cos: vec![0.0; padded],
            q_sin: vec![0.0; padded],
            q_cos: vec![0.0; padded],
            coefficients: vec![0.0; self.order + 1],
            moments: vec![0.0; self.order + 1],
            moment_lanes: vec![[0.0; LANES]; self.order + 1],
            even: vec![0.0; padded],
            order: 0,
            variation: 0.0,
            centre_at: f64::NAN,
            modes: n,
            deflection: vec![0.0; if self.branch_deflection.is_empty() { 0 } else { n }],
        }
    }

    /// Normalised offsets `u = ξ/δ` of patch points.
    pub fn normalised(&self, offsets: &[f64]) -> Vec<f64> {
        offsets.iter().map(|xi| xi / self.half_length).collect()
    }

    wide_variant! {
        /// Starts an evaluation about `x_c`: the rail at the centre `c_0` and the
        /// variation bound. [`Self::expand`] must follow before the rail under the
        /// springs is evaluated or forces are recorded (until then the order is 0).
        pub fn prepare(&self, x_c: f64, length: f64, modal: &[f64], ws: &mut PatchScratch) via prepare_wide, prepare_with
    }

    #[inline(always)]
    fn prepare_with(&self, x_c: f64, length: f64, modal: &[f64], ws: &mut PatchScratch) {
        if !self.branch_deflection.is_empty() {
            let mut q = std::mem::take(&mut ws.deflection);
            self.gather_deflection(modal, &mut q);
            self.prepare_sines(x_c, length, &q, ws);
            ws.deflection = q;
        } else {
            self.prepare_sines(x_c, length, modal, ws);
        }
    }

    /// `q_k = a_k η_k + a_{n+k} η_{n+k}` ([`crate::track::modal::Branches`]).
    #[inline(always)]
    fn gather_deflection(&self, modal: &[f64], q: &mut [f64]) {
        let n = self.modes;
        let (a1, a2) = self.branch_deflection.split_at(n);
        for (k, o) in q[..n].iter_mut().enumerate() {
            *o = a1[k] * modal[k] + a2[k] * modal[n + k];
        }
    }

    #[inline(always)]
    fn prepare_sines(&self, x_c: f64, length: f64, modal: &[f64], ws: &mut PatchScratch) {
        let n = self.modes;
        if x_c.to_bits() != ws.centre_at.to_bits() {
            sin_cos_series(x_c, length, &mut ws.centre_sin[..n], &mut ws.centre_cos[..n]);
            ws.centre_at = x_c;
        }
        // One pass: q_k sin, q_k cos, c_0 = Σ q_k sin(β_k x_c) (row 0 of the
        // weights is 1) and the bound Σ |q_k| β_k δ
        // (|sin(β(x + ξ)) − sin(βx)| ≤ β|ξ| ≤ β δ = w_1k), four lanes each.
        let slope = &self.weights[n..2 * n];
        let (mut centre, mut variation) = ([0.0f64; LANES], [0.0f64; LANES]);
        let (qs, qc) = (&mut ws.q_sin[..n], &mut ws.q_cos[..n]);
        let (sin, cos, modal) = (&ws.centre_sin[..n], &ws.centre_cos[..n], &modal[..n]);
        #[cfg(target_arch = "x86_64")]
        #[allow(unsafe_code)]
        if self.wide_registers {
            // SAFETY: `wide_registers` is set only where the CPU reports AVX2.
            unsafe { prepare_chunks_avx2(modal, sin, cos, slope, qs, qc, &mut centre, &mut variation) };
        }
        let lanes = qs.chunks_exact_mut(LANES).zip(qc.chunks_exact_mut(LANES));
        let inputs = modal.chunks_exact(LANES).zip(sin.chunks_exact(LANES)).zip(cos.chunks_exact(LANES).zip(slope.chunks_exact(LANES)));
        let chunks = lanes.zip(inputs);
        #[cfg(target_arch = "x86_64")]
        let chunks = chunks.take(if self.wide_registers { 0 } else { usize::MAX });
        for ((qs, qc), ((q, s), (c, w))) in chunks {
            for l in 0..LANES {
                qs[l] = q[l] * s[l];
                qc[l] = q[l] * c[l];
                centre[l] += qs[l];
                variation[l] += w[l] * q[l].abs();
            }
        }
        let (mut centre_tail, mut variation_tail) = (0.0, 0.0);
        for k in n / LANES * LANES..n {
            qs[k] = modal[k] * sin[k];
            qc[k] = modal[k] * cos[k];
            centre_tail += qs[k];
            variation_tail += slope[k] * modal[k].abs();
        }
        ws.coefficients[0] = (centre[0] + centre[1]) + (centre[2] + centre[3]) + centre_tail;
        ws.variation = if self.order == 0 { 0.0 } else { (variation[0] + variation[1]) + (variation[2] + variation[3]) + variation_tail };
        ws.order = 0;
    }

    wide_variant! {
        /// The coefficients `c_1 … c_order` (`order ≤ P`, see [`Self::order_for`])
        /// and cleared force moments.
        pub fn expand(&self, ws: &mut PatchScratch, order: usize) via expand_wide, expand_with
    }

    #[inline(always)]
    fn expand_with(&self, ws: &mut PatchScratch, order: usize) {
        let order = order.min(self.order);
        let rows = self.order + 1;
        let (qs, qc, c) = (&ws.q_sin, &ws.q_cos, &mut ws.coefficients);
        let wide = self.wide_registers;
        by_terms!(order + 1, expand_terms(&self.blocks, rows, qs, qc, c, wide), self.expand_any(ws, order));
        ws.order = order;
        ws.moments[..=order].fill(0.0);
    }

    /// [`Self::expand`] for any order, four orders at a time over the rows.
    #[inline(always)]
    fn expand_any(&self, ws: &mut PatchScratch, order: usize) {
        let n = self.modes;
        let order = order.min(self.order);
        // d^p/dξ^p sin(βx + βξ) = β^p sin(βx + βξ + pπ/2): c_p = ±Σ_k w_pk q_k·(sin or cos),
        // sin for even p, cos for odd, sign + for p mod 4 ∈ {0, 1}. Blocks of
        // ORDER_BLOCK = 4 orders from p = 1 run over the modes together (four
        // independent sums per lane instead of one chain per order); in every
        // block the orders are ≡ 1, 2, 3, 0 (mod 4).
        let mut p0 = 1;
        while p0 <= order {
            let row = |j: usize| &self.weights[(p0 + j) * n..(p0 + j + 1) * n];
            // Orders ≡ 1, 3 (mod 4) take the cosines, ≡ 2, 0 the sines.
            let sums = block_sums([row(0), row(1), row(2), row(3)], [&ws.q_cos, &ws.q_sin, &ws.q_cos, &ws.q_sin]);
            for (j, sum) in sums.into_iter().enumerate() {
                if p0 + j <= order {
                    ws.coefficients[p0 + j] = if j == 0 || j == 3 { sum } else { -sum };
                }
            }
            p0 += ORDER_BLOCK;
        }
        ws.order = order;
        ws.moments[..=order].fill(0.0);
    }

    /// Bound on `|z_r(x_c + ξ) − z_r(x_c)|` over the whole patch (`|u| ≤ 1`):
    /// `Σ_k |q_k| β_k δ` (each mode's slope times the half-length).
    pub fn variation_bound(ws: &PatchScratch) -> f64 {
        ws.variation
    }

    /// Rail displacement at the patch centre, `z_r(x_c)`.
    pub fn centre_displacement(ws: &PatchScratch) -> f64 {
        ws.coefficients[0]
    }

    wide_variant! {
        /// Rail displacements at the normalised offsets `u` into `out`: Horner's
        /// scheme run across all points at once, so the points pipeline.
        pub fn rail_displacements(&self, ws: &PatchScratch, u: &[f64], out: &mut [f64]) via rail_displacements_wide, rail_displacements_with
    }

    #[inline(always)]
    fn rail_displacements_with(&self, ws: &PatchScratch, u: &[f64], out: &mut [f64]) {
        let mut coefficients = ws.coefficients[..=ws.order].iter().rev();
        let top = coefficients.next().copied().unwrap_or(0.0);
        out.fill(top);
        for &c in coefficients {
            for (z, &ui) in out.iter_mut().zip(u) {
                *z = *z * ui + c;
            }
        }
    }

    wide_variant! {
        /// The springs at normalised offsets `u` in one pass: each one's rail
        /// by Horner's scheme (as [`Self::rail_displacements`], the same
        /// operations), its penetration `δ_i = values_i − z_r(u_i)` (`values`
        /// holds everything in the penetration but the rail on entry), its
        /// force `F_i = k·max(δ_i, 0)` (written over `values`), and the force
        /// moments `μ_p += Σ F_i u_i^p` (`F_i u_i^p` by repeated
        /// multiplication); the total force and the deepest penetration into
        /// `sums`. Four springs at a time, every sum in four lanes.
        pub fn spring_forces(&self, ws: &mut PatchScratch, u: &[f64], values: &mut [f64], stiffness: f64, sums: &mut SpringSums) via spring_forces_wide, spring_forces_with
    }

    #[inline(always)]
    fn spring_forces_with(&self, ws: &mut PatchScratch, u: &[f64], values: &mut [f64], stiffness: f64, sums: &mut SpringSums) {
        let order = ws.order;
        let (c, moments) = (&ws.coefficients[..=order], &mut ws.moments[..=order]);
        let wide = self.wide_registers;
        by_terms!(order + 1, spring_forces_terms(c, u, values, stiffness, moments, sums, wide), self.spring_forces_any(ws, u, values, stiffness, sums));
    }

    #[inline(always)]
    fn spring_forces_any(&self, ws: &mut PatchScratch, u: &[f64], values: &mut [f64], stiffness: f64, sums: &mut SpringSums) {
        let order = ws.order;
        let moments = &mut ws.moment_lanes[..=order];
        moments.fill([0.0; LANES]);
        let start = ([0.0f64; LANES], [f64::NEG_INFINITY; LANES]);
        spring_pass(&ws.coefficients[..=order], u, values, stiffness, moments, &mut ws.moments[..=order], start.0, start.1, sums, false);
    }

    /// The powers `u_i^p`, `p = 0..P + ORDER_BLOCK` (the blocks of
    /// [`Self::add_force_moments`] read past `P`), of normalised offsets `u`:
    /// row `p` of length `u.len()`.
    pub fn powers(&self, u: &[f64]) -> Vec<f64> {
        let mut table = Vec::with_capacity((self.order + ORDER_BLOCK) * u.len());
        for p in 0..self.order + ORDER_BLOCK {
            table.extend(u.iter().map(|x| x.powi(p as i32)));
        }
        table
    }

    wide_variant! {
        /// `μ_p += Σ_{i ∈ range} F_i u_i^p` with the tabulated powers of
        /// [`Self::powers`] (`stride` = number of patch points) and the forces
        /// `forces[i − range.start]`: blocks of four orders over the springs
        /// together, nothing written but the moments.
        pub fn add_force_moments(&self, ws: &mut PatchScratch, powers: &[f64], stride: usize, range: std::ops::Range<usize>, forces: &[f64]) via add_force_moments_wide, add_force_moments_with
    }

    #[inline(always)]
    fn add_force_moments_with(&self, ws: &mut PatchScratch, powers: &[f64], stride: usize, range: std::ops::Range<usize>, forces: &[f64]) {
        let forces = &forces[..range.len()];
        let mut p0 = 0;
        while p0 <= ws.order {
            let row = |j: usize| &powers[(p0 + j) * stride + range.start..(p0 + j) * stride + range.end];
            let sums = block_sums([row(0), row(1), row(2), row(3)], [forces; ORDER_BLOCK]);
            for (j, sum) in sums.into_iter().enumerate() {
                if p0 + j <= ws.order {
                    ws.moments[p0 + j] += sum;
                }
            }
            p0 += ORDER_BLOCK;
        }
    }

    wide_variant! {
        /// Adds the generalised load `Σ_i F_i φ_k(x_c + ξ_i)` of the recorded forces:
        /// `Σ_p μ_p (a_k^p/p!) sin(β_k x_c + pπ/2)` with `a_k = β_k δ`, i.e.
        /// `sin(β_k x_c)·E_k + cos(β_k x_c)·O_k` with the even and odd sums
        /// `E_k = Σ_{p even} ±μ_p w_pk`, `O_k = Σ_{p odd} ±μ_p w_pk` over the
        /// tabulated `w_pk = a_k^p/p!`, accumulated for four modes at a time in
        /// registers: one pass over the modes.
        pub fn add_modal_load(&self, ws: &mut PatchScratch, modal_load: &mut [f64]) via add_modal_load_wide, add_modal_load_with
    }

    #[inline(always)]
    fn add_modal_load_with(&self, ws: &mut PatchScratch, modal_load: &mut [f64]) {
        let n = self.modes;
        let order = ws.order;
        if ws.moments[..=order].iter().all(|&mu| mu == 0.0) {
            return;
        }
        let mut c = [0.0f64; Self::MAX_ORDER + 1];
        for (p, (cp, &mu)) in c.iter_mut().zip(&ws.moments[..=order]).enumerate() {
            *cp = if p % 4 < 2 { mu } else { -mu }; // sign + for p mod 4 ∈ {0, 1}
        }
        let rows = self.order + 1;
        let (sin, cos, out) = (&ws.centre_sin, &ws.centre_cos, &mut ws.even);
        #[cfg(target_arch = "x86_64")]
        #[allow(unsafe_code)]
        if self.wide_registers {
            // SAFETY: `wide_registers` is set only where the CPU reports AVX2.
            unsafe { modal_load_avx2(&self.blocks, rows, &c[..=order], sin, cos, out) };
        } else {
            modal_load_any(&self.blocks, rows, &c[..=order], sin, cos, out);
        }
        #[cfg(not(target_arch = "x86_64"))]
        modal_load_any(&self.blocks, rows, &c[..=order], sin, cos, out);
        if self.branch_deflection.is_empty() {
            for (l, &f) in modal_load[..n].iter_mut().zip(&ws.even) {
                *l += f;
            }
        } else {
            for (i, (l, &a)) in modal_load[..2 * n].iter_mut().zip(&self.branch_deflection).enumerate() {
                *l += a * ws.even[i % n];
            }
        }
    }
}

/// Orders summed together by the order-blocked loops of [`PatchExpansion`].
const ORDER_BLOCK: usize = 4;

/// The four dot products `a_j · b_j` in one pass, four lanes each: sixteen
/// independent partial sums, so the pass runs at the adders' throughput
/// rather than one addition's latency per chunk.
#[inline(always)]
fn block_sums(a: [&[f64]; ORDER_BLOCK], b: [&[f64]; ORDER_BLOCK]) -> [f64; ORDER_BLOCK] {
    fn chunks(x: &[f64], len: usize) -> std::slice::ChunksExact<'_, f64> {
        x[..len].chunks_exact(LANES)
    }
    let len = a[0].len();
    let rows = chunks(a[0], len).zip(chunks(a[1], len)).zip(chunks(a[2], len).zip(chunks(a[3], len)));
    let columns = chunks(b[0], len).zip(chunks(b[1], len)).zip(chunks(b[2], len).zip(chunks(b[3], len)));
    let (mut s0, mut s1, mut s2, mut s3) = ([0.0f64; LANES], [0.0f64; LANES], [0.0f64; LANES], [0.0f64; LANES]);
    for (((x0, x1), (x2, x3)), ((y0, y1), (y2, y3))) in rows.zip(columns) {
        for l in 0..LANES {
            s0[l] += x0[l] * y0[l];
        }
        for l in 0..LANES {
            s1[l] += x1[l] * y1[l];
        }
        for l in 0..LANES {
            s2[l] += x2[l] * y2[l];
        }
        for l in 0..LANES {
            s3[l] += x3[l] * y3[l];
        }
    }
    let chunked = len / LANES * LANES;
    let lanes = [s0, s1, s2, s3];
    let mut sums = [0.0; ORDER_BLOCK];
    for (j, (sum, s)) in sums.iter_mut().zip(&lanes).enumerate() {
        let mut tail = 0.0;
        for i in chunked..len {
            tail += a[j][i] * b[j][i];
        }
        *sum = (s[0] + s[1]) + (s[2] + s[3]) + tail;
    }
    sums
}

/// Whether this CPU has AVX2 (for the wide variants of the contact's sums).
fn wide_registers_available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::is_x86_feature_detected!("avx2")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

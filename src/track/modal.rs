//! The assumed-mode rail on discrete supports (model.md §2, paper eqs. 1–15).
//!
//! The rail is a pinned–pinned Euler–Bernoulli beam of length `L = (m+1)·l`
//! described by `n` sine modes `φ_k(x) = sin(kπx/L)`. Each of the `m` sleepers
//! carries a rail pad (`k_t`, `c_t`), a half sleeper `m_s`, ballast (`k_s`,
//! `c_s`, `m_b`), subgrade (`k_g`, `c_g`) and shear coupling between
//! neighbouring ballast blocks (`k_b`, `c_b`, the tridiagonal `K` of eq. 8).
//! Because the modes are orthogonal, the modal mass `m_r·L/2` and modal
//! stiffness `EI·(kπ/L)⁴·L/2` are diagonal (Appendix A).
//!
//! The sleepers and ballast are kept in the state as their sine harmonics
//! `u = Ŝ Z_s`, `b = Ŝ Z_b` (`Ŝ` the orthonormal DST-I of the sleepers,
//! model.md §2): each rail mode meets one harmonic, and a right-hand side
//! costs `O(n + m)` ([`ModalTrack::accelerations_with`]).
//!
//! This file is the track; the rest has rooms of its own: the sine series
//! and products the track and its expansion share (`harmonics`), the rail
//! under a contact patch as a Taylor polynomial ([`PatchExpansion`],
//! `expansion`) and its vectorised inner loops (`kernels`, the only
//! `unsafe` here: AVX2 intrinsics behind a CPU check). Their public names
//! are re-exported here.

mod branches;
mod expansion;
mod harmonics;
mod kernels;
mod supports;
mod varying;

pub use branches::{branch_modes, Branches};
pub use expansion::{PatchExpansion, PatchScratch};
pub use harmonics::{dot, sin_cos_series};
pub(crate) use harmonics::{harmonic_norm, sleeper_sine};
pub(crate) use supports::SleeperSupports;
pub use kernels::SpringSums;

use crate::params::{RailBeam, SleeperSupport, TrackParams};
#[cfg(test)]
use harmonics::add_symmetric_product_reference;
use harmonics::{add_sine_product, dot2, for_each_mode, unfold_accelerations, BLOCK};

/// The modal rail and its support layers, with everything that does not
/// change in time precomputed.
#[derive(Debug, Clone)]
pub struct ModalTrack {
    /// Number of modes: the modal coordinates in the state, `n` for the
    /// Euler–Bernoulli rail, `2n` for the Timoshenko rail ([`Branches`]).
    pub modes: usize,
    /// Number of wavenumbers `n`: the sine terms `sin(kπx/L)` of the
    /// deflection (`track.modes`).
    pub wavenumbers: usize,
    /// The Timoshenko rail's normal coordinates; `None`: Euler–Bernoulli,
    /// mode `k` is the sine `k` itself.
    pub branches: Option<Branches>,
    /// Number of sleepers `m`.
    pub sleepers: usize,
    /// Rail length `L`, m.
    pub length: f64,
    /// Sleeper spacing `l`, m.
    pub spacing: f64,
    /// Modal mass `m_r·L/2`, kg (the same for every mode).
    pub modal_mass: f64,
    /// Modal stiffness per mode, N/m: `EI·(kπ/L)⁴·L/2` (Euler–Bernoulli),
    /// `ω²·m_r L/2` of each branch (Timoshenko).
    pub modal_stiffness: Vec<f64>,
    /// Modal damping `2 ζ_r ω_k m_r L/2` per mode, N·s/m.
    pub modal_damping: Vec<f64>,
    /// `Δ_jk = sin(jkπ/(m+1))`, row-major `m × n` over the wavenumbers (eq. 7).
    /// (Shared with the per-sleeper supports, which recompute their pads'
    /// diagonals from it.)
    pub delta: std::sync::Arc<[f64]>,
    /// `d_k = Σ_j Δ_jk²` per wavenumber.
    railpad_diagonal: Vec<f64>,
    /// The first `⌈m/2⌉` columns of `S_rj = sin((r+1)(j+1)π/(m+1))`
    /// (symmetric), row-major `m × sine_stride`, padded with zeros: the
    /// other half follows from `S_{r, m−1−j} = ±S_rj` ([`add_sine_product`]).
    sine: Vec<f64>,
    /// Row length of `sine`: `⌈m/2⌉` rounded up to a multiple of [`BLOCK`].
    sine_stride: usize,
    /// `√h`, `h = (m+1)/2`: `Ŝ = S/√h` is orthogonal and its own inverse.
    harmonic_norm: f64,
    /// `ŝ_{1,r} = Ŝ_{1r}`: the first sleeper in each harmonic.
    end_harmonic: Vec<f64>,
    /// `ŝ_{m,r} = Ŝ_{mr} = (−1)^{r+1} ŝ_{1,r}`: the last sleeper in each harmonic.
    end_harmonic_signed: Vec<f64>,
    /// `Λ_r = 2 − 2cos(rπ/(m+1))`: the fixed-end shear matrix on harmonic `r`.
    shear_eigenvalue: Vec<f64>,
    /// The evaluation used by [`Self::accelerations_with`].
    pub pad_coupling: PadCoupling,
    /// The track's own supports under every sleeper (no gap).
    layers: SleeperSupport,
    /// Each sleeper's own supports where they differ or a sleeper hangs
    /// (model.md §2.4); `None`: every sleeper has `layers` (the fast path).
    supports: Option<Box<supports::SleeperSupports>>,
}

/// Views of the track part of a state vector (positions or velocities).
#[derive(Debug, Clone, Copy)]
pub struct TrackState<'a> {
    /// Modal coordinates `q_k` (or `q̇_k`).
    pub modal: &'a [f64],
    /// The sleeper displacements' harmonics `u = Ŝ Z_s` (or velocities):
    /// [`ModalTrack::sleeper_displacement`] gives one sleeper's.
    pub sleepers: &'a [f64],
    /// The ballast displacements' harmonics `b = Ŝ Z_b` (or velocities).
    pub ballast: &'a [f64],
}

/// Accelerations of the track degrees of freedom, written by [`ModalTrack::accelerations_with`].
#[derive(Debug)]
pub struct TrackAccelerations<'a> {
    /// `q̈_k`.
    pub modal: &'a mut [f64],
    /// `ü = Ŝ Z̈_s`.
    pub sleepers: &'a mut [f64],
    /// `b̈ = Ŝ Z̈_b`.
    pub ballast: &'a mut [f64],
}

/// Scratch memory for [`ModalTrack::accelerations_with`], allocated once.
#[derive(Debug, Clone)]
pub struct TrackWorkspace {
    /// Rail pad forces, N (compression positive): their harmonics `F̃ = Ŝ F`
    /// with [`PadCoupling::Folded`], at each sleeper with `Dense`.
    railpad_force: Vec<f64>,
    /// Folded modal pad input `W_r`, then the folded pad load `√h F̃_r`.
    folded: Vec<f64>,
    /// The dense reference's supports at the sleepers: `Z_s`, `Ż_s`, `Z_b`,
    /// `Ż_b` and their accelerations.
    physical: [Vec<f64>; 6],
    /// The Timoshenko rail's deflection coefficients `q`, `q̇` and their
    /// pad load, per wavenumber (empty for Euler–Bernoulli).
    deflection: [Vec<f64>; 3],
    /// The per-sleeper supports' scratch (model.md §2.4).
    supports: supports::SupportScratch,
}

/// How the pad coupling `Δq` and `ΔᵀF` is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PadCoupling {
    /// The dense `m × n` matrix `Δ`: the straightforward reference.
    Dense,
    /// The modes folded onto the `m` sine harmonics of the sleepers
    /// (`Δ_jk = σ_k S_{j r_k}`, see [`ModalTrack`]), in which the supports'
    /// state is kept: `O(n + m)` instead of `O(n m)`. The default.
    Folded,
}

impl ModalTrack {
    /// Builds the modal rail from validated track parameters.
    pub fn new(p: &TrackParams) -> Self {
        let n = p.mode_count();
        let m = p.sleepers;
        let length = p.rail_length();
        let modal_mass = p.rail_mass_per_length() * length / 2.0;
        let ei = p.bending_stiffness();
        let branches = (p.rail_beam == RailBeam::Timoshenko).then(|| Branches::new(p, n, length));
        let modal_stiffness: Vec<f64> = match &branches {
            Some(b) => b.omega2.iter().map(|w2| w2 * modal_mass).collect(),
            None => (1..=n)
                .map(|k| {
                    let beta = k as f64 * std::f64::consts::PI / length;
                    ei * beta.powi(4) * length / 2.0
                })
                .collect(),
        };
        let modal_damping = modal_stiffness
            .iter()
            .map(|&kk| 2.0 * p.rail_damping_ratio * (kk * modal_mass).sqrt())
            .collect();
        let mut delta = vec![0.0; m * n];
        for j in 1..=m {
            for k in 1..=n {
                delta[(j - 1) * n + (k - 1)] = sleeper_sine(j * k, m);
            }
        }
        let railpad_diagonal =
            (0..n).map(|k| (0..m).map(|j| delta[j * n + k] * delta[j * n + k]).sum()).collect();
        // sin(jkπ/(m+1)) has period 2(m+1) in k and is odd about k = m+1:
        // mode k aliases to harmonic r = k mod 2(m+1) (sign +) or
        // 2(m+1) − (k mod 2(m+1)) (sign −), and vanishes at r = 0, m+1.
        let half = m.div_ceil(2);
        let sine_stride = half.div_ceil(BLOCK) * BLOCK;
        let mut sine = vec![0.0; m * sine_stride];
        for r in 1..=m {
            for j in 1..=half {
                sine[(r - 1) * sine_stride + (j - 1)] = sleeper_sine(j * r, m);
            }
        }
        let harmonic_norm = harmonic_norm(m);
        let end_harmonic: Vec<f64> = (1..=m).map(|r| sleeper_sine(r, m) / harmonic_norm).collect();
        let mut track = ModalTrack {
            railpad_diagonal,
            sine,
            sine_stride,
            harmonic_norm,
            end_harmonic_signed: end_harmonic.iter().enumerate().map(|(r, &s)| if r % 2 == 0 { s } else { -s }).collect(),
            end_harmonic,
            shear_eigenvalue: (1..=m).map(|r| 2.0 - 2.0 * (r as f64 * std::f64::consts::PI / (m as f64 + 1.0)).cos()).collect(),
            pad_coupling: PadCoupling::Folded,
            modes: modal_stiffness.len(),
            wavenumbers: n,
            branches,
            sleepers: m,
            length,
            spacing: p.sleeper_spacing,
            modal_mass,
            modal_stiffness,
            modal_damping,
            delta: delta.into(),
            layers: p.own_support(),
            supports: None,
        };
        if let Some(sleepers) = p.sleeper_supports() {
            track.supports = Some(Box::new(track.supports_of(sleepers)));
        }
        track
    }

    /// `out = S x` for the DST-I matrix `S_rj = sin((r+1)(j+1)π/(m+1))` of
    /// the sleepers (`S² = (m+1)/2·I`), `O(m²/2)`.
    pub(crate) fn sine_product(&self, x: &[f64], out: &mut [f64]) {
        let m = self.sleepers;
        out[..m].fill(0.0);
        add_sine_product(&self.sine, self.sine_stride, &x[..m], &mut out[..m]);
    }

    /// `out = Ŝ x`: the supports' harmonics from their values at the sleepers,
    /// and back (`Ŝ² = I`), `O(m²/2)`.
    pub fn support_transform(&self, x: &[f64], out: &mut [f64]) {
        let m = self.sleepers;
        self.sine_product(x, out);
        for o in &mut out[..m] {
            *o /= self.harmonic_norm;
        }
    }

    /// `(Ŝ x)_j`: one sleeper's value of the harmonics `x`, `O(m)`.
    fn support_value(&self, harmonics: &[f64], j: usize) -> f64 {
        let m = self.sleepers;
        // S is symmetric and S_{r, m−1−j} = (−1)^r S_rj (0-based): column j
        // from the stored half.
        let (column, flipped) = if j < m.div_ceil(2) { (j, false) } else { (m - 1 - j, true) };
        let mut sum = 0.0;
        for (r, &x) in harmonics[..m].iter().enumerate() {
            let s = self.sine[r * self.sine_stride + column];
            sum += if flipped && r % 2 == 1 { -s * x } else { s * x };
        }
        sum / self.harmonic_norm
    }

    /// Displacement (or velocity) of sleeper `j` (0-based), m.
    pub fn sleeper_displacement(&self, state: TrackState<'_>, j: usize) -> f64 {
        self.support_value(state.sleepers, j)
    }

    /// Displacement (or velocity) of the ballast under sleeper `j` (0-based), m.
    pub fn ballast_displacement(&self, state: TrackState<'_>, j: usize) -> f64 {
        self.support_value(state.ballast, j)
    }

    /// The support layers' stiffness, damping and masses.
    pub(crate) fn layers(&self) -> &SleeperSupport {
        &self.layers
    }

    /// A workspace sized for this track.
    pub fn workspace(&self) -> TrackWorkspace {
        let m = self.sleepers;
        let deflection = if self.branches.is_some() { self.wavenumbers } else { 0 };
        TrackWorkspace {
            railpad_force: vec![0.0; m],
            folded: vec![0.0; m],
            physical: std::array::from_fn(|_| vec![0.0; m]),
            deflection: std::array::from_fn(|_| vec![0.0; deflection]),
            // Also for a moving window's own supports (`Self::accelerations_on`).
            supports: supports::SupportScratch::new(m),
        }
    }

    /// Natural circular frequencies of the unsupported pinned rail, rad/s:
    /// `ω_k = (kπ/L)²·sqrt(EI/ρS)` (Euler–Bernoulli); the bending branch,
    /// then the shear branch (Timoshenko, [`Branches`]).
    pub fn unsupported_frequencies(&self) -> Vec<f64> {
        self.modal_stiffness
            .iter()
            .map(|k| (k / self.modal_mass).sqrt())
            .collect()
    }

    /// Writes each mode's deflection shape at `x` into `shapes`:
    /// `φ_k(x) = sin(kπx/L)` for `k = 1..n` (Euler–Bernoulli), `a_i sin(k_i πx/L)`
    /// for the `2n` Timoshenko modes.
    pub fn mode_shapes(&self, x: f64, shapes: &mut [f64]) {
        match &self.branches {
            None => {
                let n = self.modes.min(shapes.len());
                for_each_mode(x, self.length, n, |k, s, _| shapes[k] = s);
            }
            Some(b) => {
                let n = self.wavenumbers;
                let (bending, shear) = shapes[..2 * n].split_at_mut(n);
                let (a1, a2) = b.deflection.split_at(n);
                for_each_mode(x, self.length, n, |k, s, _| {
                    bending[k] = a1[k] * s;
                    shear[k] = a2[k] * s;
                });
            }
        }
    }

    /// Rail displacement `z_r(x) = Σ φ_k(x) q_k` given precomputed shapes.
    #[inline]
    pub fn displacement_from_shapes(shapes: &[f64], modal: &[f64]) -> f64 {
        shapes.iter().zip(modal).map(|(a, b)| a * b).sum()
    }

    /// Rail displacement at `x` (allocates nothing; the sines by the angle-addition recurrence).
    pub fn displacement_at(&self, modal: &[f64], x: f64) -> f64 {
        let mut z = 0.0;
        match &self.branches {
            None => for_each_mode(x, self.length, self.modes.min(modal.len()), |k, s, _| z += s * modal[k]),
            Some(b) => {
                let n = self.wavenumbers;
                for_each_mode(x, self.length, n, |k, s, _| z += s * (b.deflection[k] * modal[k] + b.deflection[n + k] * modal[n + k]));
            }
        }
        z
    }

    /// The rail's cross-section rotation at `x`, rad: the Timoshenko rail's
    /// `ψ = Σ r_k cos(kπx/L)` ([`Branches`]); the slope `∂z_r/∂x` of the
    /// Euler–Bernoulli rail.
    pub fn rotation_at(&self, modal: &[f64], x: f64) -> f64 {
        let mut psi = 0.0;
        match &self.branches {
            None => {
                let step = std::f64::consts::PI / self.length;
                for_each_mode(x, self.length, self.modes.min(modal.len()), |k, _, c| psi += (k + 1) as f64 * step * c * modal[k]);
            }
            Some(b) => {
                let n = self.wavenumbers;
                for_each_mode(x, self.length, n, |k, _, c| psi += c * (b.rotation[k] * modal[k] + b.rotation[n + k] * modal[n + k]));
            }
        }
        psi
    }

    /// `Σ φ_k(x) (a_k − b_k)`: the difference of two rail shapes at `x` in one pass.
    pub fn displacement_difference_at(&self, a: &[f64], b: &[f64], x: f64) -> f64 {
        let mut z = 0.0;
        match &self.branches {
            None => for_each_mode(x, self.length, self.modes.min(a.len()).min(b.len()), |k, s, _| z += s * (a[k] - b[k])),
            Some(t) => {
                let n = self.wavenumbers;
                let w = &t.deflection;
                for_each_mode(x, self.length, n, |k, s, _| z += s * (w[k] * (a[k] - b[k]) + w[n + k] * (a[n + k] - b[n + k])));
            }
        }
        z
    }

    /// Rail displacement over sleeper `j` (0-based): `(Δ q)_j`.
    #[inline]
    pub fn displacement_at_sleeper(&self, modal: &[f64], j: usize) -> f64 {
        let n = self.wavenumbers;
        let row = &self.delta[j * n..(j + 1) * n];
        match &self.branches {
            None => dot(row, modal),
            Some(b) => row.iter().enumerate().map(|(k, d)| d * (b.deflection[k] * modal[k] + b.deflection[n + k] * modal[n + k])).sum(),
        }
    }

    /// Rail pad force at sleeper `j` (0-based), N, compression positive.
    pub fn railpad_force(&self, pos: TrackState<'_>, vel: TrackState<'_>, j: usize) -> f64 {
        self.railpad_force_on(self.own_supports(), pos, vel, j)
    }

    /// [`Self::railpad_force`] on `supports` (a moving window's, or the
    /// track's own: [`Self::own_supports`]).
    pub(crate) fn railpad_force_on(&self, supports: Option<&SleeperSupports>, pos: TrackState<'_>, vel: TrackState<'_>, j: usize) -> f64 {
        if let Some(s) = supports {
            let relative = self.displacement_at_sleeper(pos.modal, j) - self.sleeper_displacement(pos, j);
            return s.railpad_force(j, relative, self.displacement_at_sleeper(vel.modal, j) - self.sleeper_displacement(vel, j));
        }
        let l = &self.layers;
        l.railpad_stiffness * (self.displacement_at_sleeper(pos.modal, j) - self.sleeper_displacement(pos, j))
            + l.railpad_damping * (self.displacement_at_sleeper(vel.modal, j) - self.sleeper_displacement(vel, j))
    }

    /// `d_k = Σ_j Δ_jk²`: the diagonal of `ΔᵀΔ`, so that mode `k` alone on
    /// the pads feels the stiffness `k_t d_k` and damping `c_t d_k`.
    pub fn railpad_diagonal(&self) -> &[f64] {
        &self.railpad_diagonal
    }

    /// Stiffness and damping of each rail mode on its own, N/m and N·s/m:
    /// bending `EI(kπ/L)⁴L/2` plus the pads' diagonal `k_t d_k`, and the
    /// modal damping plus `c_t d_k` ([`Self::railpad_diagonal`]); a
    /// Timoshenko mode's pad share is `a² d_k` ([`Branches`]).
    pub fn mode_stiffness_and_damping(&self) -> (Vec<f64>, Vec<f64>) {
        let (mut stiffness, mut damping) = (vec![0.0; self.modes], vec![0.0; self.modes]);
        self.mode_stiffness_and_damping_on(self.own_supports(), &mut stiffness, &mut damping);
        (stiffness, damping)
    }

    /// [`Self::mode_stiffness_and_damping`] on `supports` (a moving
    /// window's, or the track's own) into `stiffness` and `damping`, one per
    /// mode, without allocating.
    pub(crate) fn mode_stiffness_and_damping_on(&self, supports: Option<&SleeperSupports>, stiffness: &mut [f64], damping: &mut [f64]) {
        let n = self.wavenumbers;
        let share = |i: usize| self.branches.as_ref().map_or(1.0, |b| b.deflection[i] * b.deflection[i]);
        let modes = self.modal_stiffness.iter().zip(&self.modal_damping).zip(stiffness.iter_mut().zip(damping.iter_mut()));
        match supports {
            // Each wavenumber's pads, sleeper by sleeper; a Timoshenko mode's share a².
            Some(s) => {
                let (ks, cs) = s.pad_diagonals();
                for (i, ((k, c), (k_out, c_out))) in modes.enumerate() {
                    *k_out = k + share(i) * ks[i % n];
                    *c_out = c + share(i) * cs[i % n];
                }
            }
            None => {
                let l = &self.layers;
                for (i, ((k, c), (k_out, c_out))) in modes.enumerate() {
                    // A Timoshenko mode's share of the pads: a² d_k.
                    let d = share(i) * self.railpad_diagonal[i % n];
                    *k_out = k + l.railpad_stiffness * d;
                    *c_out = c + l.railpad_damping * d;
                }
            }
        }
    }

    /// Track accelerations (eqs. 13–15 with the erratum of §12) under the
    /// generalised modal load `modal_load_k = Σ F φ_k(x_F)`. With
    /// `rail_bending` false, each mode's own stiffness and damping
    /// ([`Self::mode_stiffness_and_damping`]: bending, modal damping and the
    /// pads' diagonal) is left out: the part an exponential integrator
    /// propagates exactly; only the pads' coupling between modes and to the
    /// sleepers stays.
    pub fn accelerations_with(
        &self,
        pos: TrackState<'_>,
        vel: TrackState<'_>,
        modal_load: &[f64],
        ws: &mut TrackWorkspace,
        acc: TrackAccelerations<'_>,
        rail_bending: bool,
    ) {
        self.accelerations_on(self.own_supports(), pos, vel, modal_load, ws, acc, rail_bending);
    }

    /// [`Self::accelerations_with`] on `supports`: a moving window's own
    /// (model.md §2.4), or the track's ([`Self::own_supports`]).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn accelerations_on(
        &self,
        supports: Option<&SleeperSupports>,
        pos: TrackState<'_>,
        vel: TrackState<'_>,
        modal_load: &[f64],
        ws: &mut TrackWorkspace,
        acc: TrackAccelerations<'_>,
        rail_bending: bool,
    ) {
        if self.branches.is_some() {
            self.branch_accelerations(supports, pos, vel, modal_load, ws, acc, rail_bending);
            return;
        }
        let n = self.modes;
        let (q, v, load) = (&pos.modal[..n], &vel.modal[..n], &modal_load[..n]);
        let (stiffness, damping) = (&self.modal_stiffness[..n], &self.modal_damping[..n]);
        let acc_modal = &mut acc.modal[..n];
        if rail_bending {
            for (k, a) in acc_modal.iter_mut().enumerate() {
                *a = load[k] - stiffness[k] * q[k] - damping[k] * v[k];
            }
        } else {
            // Without the pads' diagonal `d_k (k_t q_k + c_t q̇_k)`, which the
            // pad coupling takes out again: added there, where it is formed.
            acc_modal.copy_from_slice(load);
        }
        let acc = TrackAccelerations { modal: acc_modal, sleepers: acc.sleepers, ballast: acc.ballast };
        self.add_support_accelerations(supports, pos, vel, ws, acc, !rail_bending, self.modal_mass);
    }

    /// The pads' load on the modes (`acc.modal`, over `modal_mass`) and the
    /// supports' accelerations: by the sleeper harmonics or densely for
    /// identical sleepers, through each sleeper's own supports where they
    /// differ (model.md §2.4).
    #[allow(clippy::too_many_arguments)]
    fn add_support_accelerations(&self, supports: Option<&SleeperSupports>, pos: TrackState<'_>, vel: TrackState<'_>, ws: &mut TrackWorkspace, acc: TrackAccelerations<'_>, pad_diagonal: bool, modal_mass: f64) {
        if let Some(supports) = supports {
            let sine = supports::SineTable { half: &self.sine, stride: self.sine_stride, norm: self.harmonic_norm };
            let m = self.sleepers;
            let (pos, vel) = (
                supports::SupportState { modal: pos.modal, sleepers: pos.sleepers, ballast: pos.ballast },
                supports::SupportState { modal: vel.modal, sleepers: vel.sleepers, ballast: vel.ballast },
            );
            let acc = [acc.modal, &mut acc.sleepers[..m], &mut acc.ballast[..m]];
            return supports.add_support_accelerations(sine, modal_mass, pos, vel, &mut ws.supports, acc, pad_diagonal);
        }
        let inv_mass = 1.0 / modal_mass;
        match self.pad_coupling {
            PadCoupling::Folded => self.add_support_accelerations_by_harmonics(pos, vel, ws, acc, pad_diagonal, inv_mass),
            PadCoupling::Dense => self.add_support_accelerations_dense(pos, vel, ws, acc, pad_diagonal, inv_mass),
        }
    }

    /// [`Self::accelerations_with`] of the Timoshenko rail: the pads and
    /// supports on the deflection's sine coefficients `q = Σ_b a_b η_b`, as
    /// for the Euler–Bernoulli rail, their load per wavenumber `g_k` taken
    /// onto each mode as `a_i g_{k_i}`; each mode's own stiffness and damping
    /// (branch frequency, modal damping, pad share `a_i² d_k`) as the
    /// Euler–Bernoulli modes'.
    #[allow(clippy::too_many_arguments)]
    fn branch_accelerations(&self, supports: Option<&SleeperSupports>, pos: TrackState<'_>, vel: TrackState<'_>, modal_load: &[f64], ws: &mut TrackWorkspace, acc: TrackAccelerations<'_>, rail_bending: bool) {
        let Some(b) = &self.branches else { return };
        let (n, modes) = (self.wavenumbers, self.modes);
        let [mut q, mut qd, mut g] = std::mem::take(&mut ws.deflection);
        b.deflection_of(pos.modal, &mut q);
        b.deflection_of(vel.modal, &mut qd);
        g[..n].fill(0.0);
        let deflection = |modal| TrackState { modal, sleepers: pos.sleepers, ballast: pos.ballast };
        let deflection_rate = |modal| TrackState { modal, sleepers: vel.sleepers, ballast: vel.ballast };
        let on_deflection = TrackAccelerations { modal: &mut g[..n], sleepers: acc.sleepers, ballast: acc.ballast };
        self.add_support_accelerations(supports, deflection(&q[..n]), deflection_rate(&qd[..n]), ws, on_deflection, false, 1.0);
        let inv_mass = 1.0 / self.modal_mass;
        let l = &self.layers;
        let pad_diagonals = supports.map(|s| s.pad_diagonals());
        let (eta, eta_rate) = (&pos.modal[..modes], &vel.modal[..modes]);
        for (i, a) in acc.modal[..modes].iter_mut().enumerate() {
            let (k, w) = (i % n, b.deflection[i]);
            let own = if rail_bending {
                -(self.modal_stiffness[i] * eta[i] + self.modal_damping[i] * eta_rate[i])
            } else {
                // The pads' diagonal share, which the supports' load on the
                // deflection took out with the rest (see `accelerations_with`).
                match &pad_diagonals {
                    Some((ks, cs)) => w * w * (ks[k] * eta[i] + cs[k] * eta_rate[i]),
                    None => w * w * self.railpad_diagonal[k] * (l.railpad_stiffness * eta[i] + l.railpad_damping * eta_rate[i]),
                }
            };
            *a = (modal_load[i] + w * g[k] + own) * inv_mass;
        }
        ws.deflection = [q, qd, g];
    }

    /// The pads' load on the modes and the supports' accelerations, with the
    /// supports in their harmonics (`Z = Ŝ u`, module doc): every harmonic on
    /// its own but for the shear's two free ends, `O(n + m)`. With
    /// `pad_diagonal`, the pads' diagonal `d_k (k_t q_k + c_t q̇_k)` is added
    /// back to the modes ([`Self::accelerations_with`] without `rail_bending`).
    fn add_support_accelerations_by_harmonics(&self, pos: TrackState<'_>, vel: TrackState<'_>, ws: &mut TrackWorkspace, acc: TrackAccelerations<'_>, pad_diagonal: bool, inv_mass: f64) {
        let (n, m) = (self.wavenumbers, self.sleepers);
        let l = &self.layers;
        let (kt, ct) = (l.railpad_stiffness, l.railpad_damping);
        // The pads' harmonics F̃ = √h W − k_t u − c_t u̇ (F = Ŝ F̃), with
        // W_r = Σ_{k: r_k = r} σ_k (k_t q_k + c_t q̇_k): modes in blocks of
        // m+1, forward (+) in even blocks, backward (−) in odd ones.
        let w = &mut ws.folded[..m];
        w.fill(0.0);
        let diagonal = &self.railpad_diagonal[..n];
        for (b, start) in (0..n).step_by(m + 1).enumerate() {
            let len = m.min(n - start);
            let (q, v) = (&pos.modal[start..start + len], &vel.modal[start..start + len]);
            let (a, d) = (&mut acc.modal[start..start + len], &diagonal[start..start + len]);
            let sign = if b % 2 == 0 { 1.0 } else { -1.0 };
            let modes = q.iter().zip(v).zip(a.iter_mut().zip(d));
            let fold = |wr: &mut f64, ((&qk, &vk), (ak, &dk)): ((&f64, &f64), (&mut f64, &f64))| {
                let p = kt * qk + ct * vk;
                *wr += sign * p;
                if pad_diagonal {
                    *ak += dk * p;
                }
            };
            if b % 2 == 0 {
                w.iter_mut().zip(modes).for_each(|(wr, mode)| fold(wr, mode));
            } else {
                w.iter_mut().rev().zip(modes).for_each(|(wr, mode)| fold(wr, mode));
            }
        }
        let root_h = self.harmonic_norm;
        let (us, vs) = (&pos.sleepers[..m], &vel.sleepers[..m]);
        let pad = &mut ws.railpad_force[..m];
        for (((f, &wr), &u), &ud) in pad.iter_mut().zip(w.iter()).zip(us).zip(vs) {
            *f = root_h * wr - kt * u - ct * ud;
        }
        // (Δᵀ F)_k = σ_k √h F̃_{r_k}.
        for (g, &f) in w.iter_mut().zip(pad.iter()) {
            *g = root_h * f;
        }
        unfold_accelerations(acc.modal, w, inv_mass);
        let (ub, vb) = (&pos.ballast[..m], &vel.ballast[..m]);
        let (acc_s, acc_b) = (&mut acc.sleepers[..m], &mut acc.ballast[..m]);
        let (inv_ms, inv_mb) = (1.0 / l.sleeper_mass, 1.0 / l.ballast_mass);
        // The shear K = K_D − e_1e_1ᵀ − e_me_mᵀ is Λ − ŝ_1ŝ_1ᵀ − ŝ_mŝ_mᵀ on the
        // harmonics: the free ends are the two sums g_e = ŝ_e·(k_b b + c_b ḃ).
        let (first_end, last_end) = (&self.end_harmonic[..m], &self.end_harmonic_signed[..m]);
        let (mut first, mut last) = (0.0, 0.0);
        for (((&b, &bd), &s1), &sm) in ub.iter().zip(vb).zip(first_end).zip(last_end) {
            let shear = l.shear_stiffness * b + l.shear_damping * bd;
            first += s1 * shear;
            last += sm * shear;
        }
        let support = us.iter().zip(vs).zip(ub.iter().zip(vb));
        let ends = first_end.iter().zip(last_end).zip(&self.shear_eigenvalue[..m]);
        for ((((a_s, a_b), &f), ((&u, &ud), (&b, &bd))), ((&s1, &sm), &eigenvalue)) in acc_s.iter_mut().zip(acc_b.iter_mut()).zip(pad.iter()).zip(support).zip(ends) {
            let ballast_force = l.ballast_stiffness * (u - b) + l.ballast_damping * (ud - bd);
            *a_s = (f - ballast_force) * inv_ms;
            let shear = eigenvalue * (l.shear_stiffness * b + l.shear_damping * bd) - s1 * first - sm * last;
            *a_b = (ballast_force - l.subgrade_stiffness * b - l.subgrade_damping * bd - shear) * inv_mb;
        }
    }

    /// The straightforward reference of
    /// [`Self::add_support_accelerations_by_harmonics`]: the supports taken
    /// to the sleepers (`Z = Ŝ u`), every pad through the dense `Δ`, the
    /// shear pair by pair, and the accelerations back to the harmonics.
    fn add_support_accelerations_dense(&self, pos: TrackState<'_>, vel: TrackState<'_>, ws: &mut TrackWorkspace, acc: TrackAccelerations<'_>, pad_diagonal: bool, inv_mass: f64) {
        let (n, m) = (self.wavenumbers, self.sleepers);
        let l = &self.layers;
        let (kt, ct) = (l.railpad_stiffness, l.railpad_damping);
        if pad_diagonal {
            for (((a, &d), &q), &v) in acc.modal.iter_mut().zip(&self.railpad_diagonal[..n]).zip(pos.modal).zip(vel.modal) {
                *a += d * (kt * q + ct * v);
            }
        }
        let [zs, vs, zb, vb, acc_s, acc_b] = &mut ws.physical;
        for (harmonics, physical) in [(pos.sleepers, &mut *zs), (vel.sleepers, &mut *vs), (pos.ballast, &mut *zb), (vel.ballast, &mut *vb)] {
            self.support_transform(harmonics, physical);
        }
        for (j, f) in ws.railpad_force.iter_mut().enumerate() {
            let row = &self.delta[j * n..(j + 1) * n];
            let (z, v) = dot2(row, pos.modal, vel.modal);
            *f = kt * (z - zs[j]) + ct * (v - vs[j]);
        }
        for j in 0..m {
            let f = ws.railpad_force[j];
            let row = &self.delta[j * n..(j + 1) * n];
            for (a, d) in acc.modal.iter_mut().zip(row) {
                *a -= d * f;
            }
        }
        for a in acc.modal.iter_mut() {
            *a *= inv_mass;
        }
        let pad = &ws.railpad_force[..m];
        let (inv_ms, inv_mb) = (1.0 / l.sleeper_mass, 1.0 / l.ballast_mass);
        for j in 0..m {
            let ballast_force = l.ballast_stiffness * (zs[j] - zb[j]) + l.ballast_damping * (vs[j] - vb[j]);
            acc_s[j] = (pad[j] - ballast_force) * inv_ms;
            acc_b[j] = ballast_force - l.subgrade_stiffness * zb[j] - l.subgrade_damping * vb[j];
        }
        // Shear coupling −k_b (K Z_b)_j − c_b (K Ż_b)_j with K = tridiag(−1, [1, 2, …, 2, 1], −1)
        // (eq. 8): each neighbour pair (j, j+1) pulls both ends together.
        for j in 0..m.saturating_sub(1) {
            let pair = l.shear_stiffness * (zb[j] - zb[j + 1]) + l.shear_damping * (vb[j] - vb[j + 1]);
            acc_b[j] -= pair;
            acc_b[j + 1] += pair;
        }
        for a in acc_b.iter_mut() {
            *a *= inv_mb;
        }
        self.support_transform(acc_s, &mut acc.sleepers[..m]);
        self.support_transform(acc_b, &mut acc.ballast[..m]);
    }

    /// Index of the sleeper (0-based) nearest to `x`.
    pub fn nearest_sleeper(&self, x: f64) -> usize {
        let j = (x / self.spacing).round() as i64;
        (j.clamp(1, self.sleepers as i64) - 1) as usize
    }

    /// Masses of the track DOFs in state order (modal, sleepers, ballast),
    /// used to weigh residuals in the static solve.
    pub fn masses(&self) -> impl Iterator<Item = f64> + '_ {
        std::iter::repeat_n(self.modal_mass, self.modes)
            .chain(std::iter::repeat_n(self.layers.sleeper_mass, self.sleepers))
            .chain(std::iter::repeat_n(self.layers.ballast_mass, self.sleepers))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The recurrence's sines and cosines are the direct ones, for every
    /// count (the four chains' tail too), to a rounding error growing
    /// linearly with k.
    #[test]
    fn the_mode_sines_and_cosines_are_the_direct_ones() {
        let length = 18.0;
        for count in (0..=9).chain([45, 96, 6003]) {
            for x in [0.0, 0.37, 4.2, 9.0, 17.99, 18.0] {
                let (mut sin, mut cos) = (vec![f64::NAN; count], vec![f64::NAN; count]);
                sin_cos_series(x, length, &mut sin, &mut cos);
                for k in 0..count {
                    let angle = (k + 1) as f64 * std::f64::consts::PI * x / length;
                    // Both sides round: the direct value by about an ulp of the angle.
                    let bound = 1e-15 + 4e-16 * (k + 1) as f64 * (1.0 + std::f64::consts::PI * x / length);
                    assert!((sin[k] - angle.sin()).abs() < bound && (cos[k] - angle.cos()).abs() < bound, "count {count}, x {x}, k {}: {} {}", k + 1, sin[k], cos[k]);
                }
            }
        }
    }

    /// The supports' transform is orthogonal and its own inverse, and one
    /// sleeper's value (from the stored half of `S`, both halves and the
    /// middle sleeper, odd and even `m`) is its row of it.
    #[test]
    fn one_sleepers_value_is_its_row_of_the_supports_transform() {
        for m in 1usize..=40 {
            let t = ModalTrack::new(&TrackParams { sleepers: m, ..Default::default() });
            let harmonics: Vec<f64> = (0..m).map(|r| ((r * 7 + 3) as f64).sin()).collect();
            let (mut at_sleepers, mut back) = (vec![0.0; m], vec![0.0; m]);
            t.support_transform(&harmonics, &mut at_sleepers);
            t.support_transform(&at_sleepers, &mut back);
            let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
            assert!((norm(&at_sleepers) - norm(&harmonics)).abs() < 1e-13 * norm(&harmonics), "m = {m}: not orthogonal");
            assert!(back.iter().zip(&harmonics).all(|(a, b)| (a - b).abs() < 1e-13), "m = {m}: Ŝ² ≠ I");
            let h = (m as f64 + 1.0) / 2.0;
            for (j, &transformed) in at_sleepers.iter().enumerate() {
                let direct: f64 = harmonics.iter().enumerate().map(|(r, x)| (((j + 1) * (r + 1)) as f64 * std::f64::consts::PI / (m as f64 + 1.0)).sin() * x).sum::<f64>() / h.sqrt();
                let one = t.support_value(&harmonics, j);
                assert!((one - direct).abs() < 1e-13 && (one - transformed).abs() < 1e-13, "m = {m}, sleeper {j}: {one} against {direct}");
            }
        }
    }

    /// The half-matrix DST-I product equals the dense product to rounding.
    #[test]
    fn sine_product_by_symmetry_equals_the_dense_product() {
        for m in [1usize, 2, 3, 7, 8, 9, 14, 15, 16, 17, 29, 59, 119] {
            let p = TrackParams { sleepers: m, ..Default::default() };
            let t = ModalTrack::new(&p);
            let dense: Vec<f64> = (1..=m)
                .flat_map(|r| (1..=m).map(move |j| ((r * j) as f64 * std::f64::consts::PI / (m as f64 + 1.0)).sin()))
                .collect();
            let x: Vec<f64> = (0..m).map(|i| ((i * 7 + 3) as f64).sin() * 1e-3).collect();
            let init: Vec<f64> = (0..m).map(|i| ((i * 5 + 1) as f64).cos() * 1e-3).collect();
            let (mut a, mut b) = (init.clone(), init.clone());
            add_sine_product(&t.sine, t.sine_stride, &x, &mut a);
            add_symmetric_product_reference(&dense, &x, &mut b);
            let scale: f64 = x.iter().chain(&init).map(|v| v.abs()).sum();
            let worst = a.iter().zip(&b).map(|(u, v)| (u - v).abs()).fold(0.0, f64::max);
            assert!(worst <= 1e-14 * scale, "m = {m}: {worst:e} of {scale:e}");
            // And it is the product, not the initial values: S² = (m+1)/2 I.
            let mut twice = vec![0.0; m];
            let mut once = vec![0.0; m];
            add_sine_product(&t.sine, t.sine_stride, &x, &mut once);
            add_sine_product(&t.sine, t.sine_stride, &once, &mut twice);
            let c = (m as f64 + 1.0) / 2.0;
            assert!(twice.iter().zip(&x).all(|(u, v)| (u - c * v).abs() <= 1e-13 * c * scale), "m = {m}");
        }
    }
}

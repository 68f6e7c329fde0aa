//! Supports that differ from sleeper to sleeper (model.md §2.4): the
//! sections' own pads, sleepers, ballast, subgrade and shear, and the
//! hanging sleepers' unilateral ballast.
//!
//! The supports' harmonics (model.md §2) assume identical sleepers: with
//! per-sleeper values a harmonic no longer meets only itself. The state
//! keeps its layout (the sleepers' and ballast's harmonics `u = Ŝ Z_s`,
//! `b = Ŝ Z_b`), and the right-hand side goes through the sleepers'
//! physical values: the rail at the sleepers `Δ q = S W(q)` (the modes
//! folded onto the harmonics, one product with `S`), the supports
//! `Z = Ŝ u`, every force at its sleeper with its own values, and the
//! accelerations back (`Ŝ`), the pad load through `Δᵀ F = σ_k (S F)_{r_k}`.
//! Nine products with the DST-I matrix (`O(m²/2)` each) instead of none:
//! `O(n + m²)` per right-hand side.
//!
//! A hanging sleeper `j` with gap `g_j` carries on its ballast
//! `G_j = max(0, k_s (δ_j − g_j) + c_s δ̇_j)` while `δ_j = Z_s,j − Z_b,j > g_j`,
//! else nothing. For the static solve's Newton iteration the gaps can be
//! frozen (`ModalTrack::gaps_closed_on`): each is then a linear spring
//! (closed) or none (open) as at the state it was frozen at, without the
//! gap's offset, which is the derivative of the forces there.
//!
//! This room imports nothing from the track (`modal.rs` holds it); the
//! track's methods about its supports are in `varying`.

use super::harmonics::{add_sine_product, unfold_accelerations};
use crate::params::{shear_between, SleeperSupport};
use std::sync::Arc;

/// The supports of every sleeper, and what the modes see of their pads.
#[derive(Debug, Clone)]
pub(crate) struct SleeperSupports {
    /// Each sleeper's own values (index `j − 1`).
    pub(crate) sleepers: Vec<SleeperSupport>,
    /// `1/m_s,j`, `1/m_b,j`.
    inverse_sleeper_mass: Vec<f64>,
    inverse_ballast_mass: Vec<f64>,
    /// The shear spring and damper between ballast blocks `j` and `j + 1`
    /// ([`shear_between`]), `m − 1` of each.
    pair_stiffness: Vec<f64>,
    pair_damping: Vec<f64>,
    /// `Σ_j k_t,j Δ_jk²` and `Σ_j c_t,j Δ_jk²`: each mode on its own on the pads.
    pad_stiffness_diagonal: Vec<f64>,
    pad_damping_diagonal: Vec<f64>,
    /// Any sleeper with a gap.
    pub(crate) has_gaps: bool,
    /// `Δ` of the track, row-major `m × n` (shared by a moving track's
    /// windows, whose diagonals follow their sleepers).
    delta: Arc<[f64]>,
}

/// The per-sleeper path's scratch (part of the track's workspace).
#[derive(Debug, Clone, Default)]
pub(crate) struct SupportScratch {
    /// The gaps frozen closed (`true`) or open for the static solve, if frozen.
    pub(crate) frozen: Option<Vec<bool>>,
    /// At the sleepers: `Z_s`, `Ż_s`, `Z_b`, `Ż_b`, the rail (then the
    /// sleepers' accelerations), the rail's velocity (then the ballast's).
    physical: [Vec<f64>; 6],
    /// The pad forces, N.
    pad: Vec<f64>,
    /// The ballast forces, N.
    ballast: Vec<f64>,
    /// Folded modes, then the pads' harmonics `S F`.
    folded: Vec<f64>,
}

impl SupportScratch {
    pub(crate) fn new(sleepers: usize) -> Self {
        let m = sleepers;
        SupportScratch { frozen: None, physical: std::array::from_fn(|_| vec![0.0; m]), pad: vec![0.0; m], ballast: vec![0.0; m], folded: vec![0.0; m] }
    }
}

/// The DST-I of the sleepers as the track stores it: the first half of
/// `S` (`harmonics::add_sine_product`) and `√h` (`Ŝ = S/√h`).
#[derive(Debug, Clone, Copy)]
pub(crate) struct SineTable<'a> {
    pub(crate) half: &'a [f64],
    pub(crate) stride: usize,
    pub(crate) norm: f64,
}

impl SineTable<'_> {
    /// `out = S x`.
    fn product(&self, x: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        add_sine_product(self.half, self.stride, x, out);
    }

    /// `out = Ŝ x`.
    fn transform(&self, x: &[f64], out: &mut [f64]) {
        self.product(x, out);
        for o in out.iter_mut() {
            *o /= self.norm;
        }
    }
}

/// One state of the track (positions or velocities): modes, sleepers' and
/// ballast's harmonics.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SupportState<'a> {
    pub(crate) modal: &'a [f64],
    pub(crate) sleepers: &'a [f64],
    pub(crate) ballast: &'a [f64],
}

impl SleeperSupports {
    /// The supports for `n` wavenumbers with pad coupling `delta` (`Δ`,
    /// row-major `m × n`) from each sleeper's values.
    pub(crate) fn new(delta: Arc<[f64]>, n: usize, sleepers: Vec<SleeperSupport>) -> Self {
        let m = sleepers.len();
        let mut s = SleeperSupports {
            inverse_sleeper_mass: vec![0.0; m],
            inverse_ballast_mass: vec![0.0; m],
            pair_stiffness: vec![0.0; m.saturating_sub(1)],
            pair_damping: vec![0.0; m.saturating_sub(1)],
            pad_stiffness_diagonal: vec![0.0; n],
            pad_damping_diagonal: vec![0.0; n],
            has_gaps: false,
            delta,
            sleepers,
        };
        s.refill(|_| None);
        s
    }

    /// Gives sleeper `j` the supports `value(j)` where that is `Some`
    /// (the others keep theirs) and updates what follows from them, the
    /// pads' diagonals too, without allocating (`O(n m)`).
    pub(crate) fn refill(&mut self, mut value: impl FnMut(usize) -> Option<SleeperSupport>) {
        for (j, s) in self.sleepers.iter_mut().enumerate() {
            if let Some(v) = value(j) {
                *s = v;
            }
        }
        let sleepers = &self.sleepers;
        for (j, s) in sleepers.iter().enumerate() {
            self.inverse_sleeper_mass[j] = 1.0 / s.sleeper_mass;
            self.inverse_ballast_mass[j] = 1.0 / s.ballast_mass;
        }
        for j in 0..sleepers.len().saturating_sub(1) {
            self.pair_stiffness[j] = shear_between(sleepers[j].shear_stiffness, sleepers[j + 1].shear_stiffness);
            self.pair_damping[j] = shear_between(sleepers[j].shear_damping, sleepers[j + 1].shear_damping);
        }
        self.has_gaps = sleepers.iter().any(|s| s.gap.is_some());
        let n = self.pad_stiffness_diagonal.len();
        self.pad_stiffness_diagonal.fill(0.0);
        self.pad_damping_diagonal.fill(0.0);
        for (j, s) in sleepers.iter().enumerate() {
            let row = &self.delta[j * n..(j + 1) * n];
            for ((ks, cs), d) in self.pad_stiffness_diagonal.iter_mut().zip(self.pad_damping_diagonal.iter_mut()).zip(row) {
                *ks += s.railpad_stiffness * d * d;
                *cs += s.railpad_damping * d * d;
            }
        }
    }

    /// The sleepers moved on by one: sleeper `j + 1` becomes `j`, the new
    /// last one is `last` (a moving window's move), without allocating.
    pub(crate) fn shift(&mut self, last: SleeperSupport) {
        self.sleepers.rotate_left(1);
        let m = self.sleepers.len();
        self.refill(|j| (j + 1 == m).then_some(last));
    }

    /// `Σ_j k_t,j Δ_jk²`, `Σ_j c_t,j Δ_jk²` per mode.
    pub(crate) fn pad_diagonals(&self) -> (&[f64], &[f64]) {
        (&self.pad_stiffness_diagonal, &self.pad_damping_diagonal)
    }

    /// Whether the sleeper and ballast masses differ from sleeper to sleeper.
    pub(crate) fn has_varying_masses(&self) -> bool {
        let first = &self.sleepers[0];
        self.sleepers.iter().any(|s| s.sleeper_mass != first.sleeper_mass || s.ballast_mass != first.ballast_mass)
    }

    /// The same supports with every sleeper's and ballast block's mass
    /// `sleeper_mass`, `ballast_mass`: the static solve weighs residuals by
    /// one mass per layer, and the statics do not depend on the masses.
    pub(crate) fn with_masses(&self, sleeper_mass: f64, ballast_mass: f64) -> Self {
        let mut s = self.clone();
        for t in &mut s.sleepers {
            t.sleeper_mass = sleeper_mass;
            t.ballast_mass = ballast_mass;
        }
        s.inverse_sleeper_mass.fill(1.0 / sleeper_mass);
        s.inverse_ballast_mass.fill(1.0 / ballast_mass);
        s
    }

    /// The ballast force under sleeper `j`, N, compression positive: the
    /// spring and damper, or for a hanging sleeper the unilateral support
    /// (module doc), or with `frozen` its linear part as frozen.
    #[inline]
    fn ballast_force(&self, j: usize, relative: f64, relative_velocity: f64, frozen: Option<&[bool]>) -> f64 {
        let s = &self.sleepers[j];
        let linear = s.ballast_stiffness * relative + s.ballast_damping * relative_velocity;
        match (s.gap, frozen) {
            (None, _) => linear,
            (Some(_), Some(closed)) => {
                if closed[j] {
                    linear
                } else {
                    0.0
                }
            }
            (Some(gap), None) => {
                if relative > gap {
                    (linear - s.ballast_stiffness * gap).max(0.0)
                } else {
                    0.0
                }
            }
        }
    }

    /// Whether the gap under sleeper `j` is closed at relative displacement
    /// `δ_j` (a sleeper without a gap always is).
    pub(crate) fn gap_closed(&self, j: usize, relative: f64) -> bool {
        self.sleepers[j].gap.is_none_or(|gap| relative > gap)
    }

    /// The pads' load on the modes and the supports' accelerations with
    /// every sleeper's own values (module doc), into `acc` (modes,
    /// sleepers' and ballast's harmonics; the modes hold the load less
    /// their own bending and are divided by `modal_mass` here). With
    /// `pad_diagonal`, the pads' diagonal ([`Self::pad_diagonals`]) is added
    /// back to the modes, as the track's `accelerations_with` without
    /// `rail_bending` asks.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn add_support_accelerations(&self, sine: SineTable<'_>, modal_mass: f64, pos: SupportState<'_>, vel: SupportState<'_>, ws: &mut SupportScratch, acc: [&mut [f64]; 3], pad_diagonal: bool) {
        let [acc_modal, acc_sleepers, acc_ballast] = acc;
        let (n, m) = (acc_modal.len(), self.sleepers.len());
        if pad_diagonal {
            let (ks, cs) = self.pad_diagonals();
            for ((((a, &k), &c), &q), &v) in acc_modal.iter_mut().zip(ks).zip(cs).zip(&pos.modal[..n]).zip(&vel.modal[..n]) {
                *a += k * q + c * v;
            }
        }
        let [zs, vs, zb, vb, rail, rail_velocity] = &mut ws.physical;
        fold(&pos.modal[..n], &mut ws.folded[..m]);
        sine.product(&ws.folded, rail);
        fold(&vel.modal[..n], &mut ws.folded[..m]);
        sine.product(&ws.folded, rail_velocity);
        for (harmonics, physical) in [(pos.sleepers, &mut *zs), (vel.sleepers, &mut *vs), (pos.ballast, &mut *zb), (vel.ballast, &mut *vb)] {
            sine.transform(&harmonics[..m], physical);
        }
        let frozen = ws.frozen.as_deref();
        let (pad, ballast) = (&mut ws.pad[..m], &mut ws.ballast[..m]);
        // The rail's slots now take the sleepers' and the ballast's accelerations.
        for j in 0..m {
            let s = &self.sleepers[j];
            pad[j] = s.railpad_stiffness * (rail[j] - zs[j]) + s.railpad_damping * (rail_velocity[j] - vs[j]);
            ballast[j] = self.ballast_force(j, zs[j] - zb[j], vs[j] - vb[j], frozen);
            rail[j] = (pad[j] - ballast[j]) * self.inverse_sleeper_mass[j];
            rail_velocity[j] = ballast[j] - s.subgrade_stiffness * zb[j] - s.subgrade_damping * vb[j];
        }
        let acc_b = rail_velocity;
        for j in 0..m.saturating_sub(1) {
            let pair = self.pair_stiffness[j] * (zb[j] - zb[j + 1]) + self.pair_damping[j] * (vb[j] - vb[j + 1]);
            acc_b[j] -= pair;
            acc_b[j + 1] += pair;
        }
        for (a, inv) in acc_b.iter_mut().zip(&self.inverse_ballast_mass) {
            *a *= inv;
        }
        // Δᵀ F = σ_k (S F)_{r_k}, with the division by the modal mass.
        sine.product(pad, &mut ws.folded[..m]);
        unfold_accelerations(acc_modal, &ws.folded[..m], 1.0 / modal_mass);
        sine.transform(rail, &mut acc_sleepers[..m]);
        sine.transform(acc_b, &mut acc_ballast[..m]);
    }

    /// Rail pad force at sleeper `j`, N, given the rail's and the sleeper's
    /// displacements and velocities there.
    pub(crate) fn railpad_force(&self, j: usize, relative: f64, relative_velocity: f64) -> f64 {
        let s = &self.sleepers[j];
        s.railpad_stiffness * relative + s.railpad_damping * relative_velocity
    }
}

/// `W_r = Σ_{k: r_k = r} σ_k x_k`: the modes folded onto the `m` harmonics
/// of the sleepers (forward in even blocks of `m + 1`, backward with the
/// opposite sign in odd ones, nothing at `r_k = m + 1`), so `Δ x = S W`.
fn fold(x: &[f64], w: &mut [f64]) {
    let m = w.len();
    w.fill(0.0);
    for (b, start) in (0..x.len()).step_by(m + 1).enumerate() {
        let len = m.min(x.len() - start);
        let block = &x[start..start + len];
        if b % 2 == 0 {
            w.iter_mut().zip(block).for_each(|(wr, &xk)| *wr += xk);
        } else {
            w.iter_mut().rev().zip(block).for_each(|(wr, &xk)| *wr -= xk);
        }
    }
}


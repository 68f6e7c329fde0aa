//! Supports that differ from sleeper to sleeper (model.md §2.3): the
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
//! frozen ([`ModalTrack::freeze_gaps`]): each is then a linear spring
//! (closed) or none (open) as at the state it was frozen at, without the
//! gap's offset, which is the derivative of the forces there.

use super::{ModalTrack, TrackAccelerations, TrackState, TrackWorkspace};
use crate::params::{shear_between, SleeperSupport};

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
}

/// The per-sleeper path's part of [`TrackWorkspace`].
#[derive(Debug, Clone, Default)]
pub(crate) struct SupportScratch {
    /// The gaps frozen closed (`true`) or open for the static solve, if frozen.
    frozen: Option<Vec<bool>>,
    /// The ballast forces of the last evaluation, N, per sleeper.
    pub(crate) ballast_force: Vec<f64>,
}

impl SupportScratch {
    pub(crate) fn new(sleepers: usize) -> Self {
        SupportScratch { frozen: None, ballast_force: vec![0.0; sleepers] }
    }
}

impl SleeperSupports {
    /// The supports for `track`'s modes (`delta`) from each sleeper's values.
    pub(crate) fn new(track: &ModalTrack, sleepers: Vec<SleeperSupport>) -> Self {
        let (n, m) = (track.modes, track.sleepers);
        let mut pad_stiffness_diagonal = vec![0.0; n];
        let mut pad_damping_diagonal = vec![0.0; n];
        for (j, s) in sleepers.iter().enumerate() {
            let row = &track.delta[j * n..(j + 1) * n];
            for ((ks, cs), d) in pad_stiffness_diagonal.iter_mut().zip(pad_damping_diagonal.iter_mut()).zip(row) {
                *ks += s.railpad_stiffness * d * d;
                *cs += s.railpad_damping * d * d;
            }
        }
        let pairs = |value: fn(&SleeperSupport) -> f64| -> Vec<f64> { (0..m.saturating_sub(1)).map(|j| shear_between(value(&sleepers[j]), value(&sleepers[j + 1]))).collect() };
        SleeperSupports {
            inverse_sleeper_mass: sleepers.iter().map(|s| 1.0 / s.sleeper_mass).collect(),
            inverse_ballast_mass: sleepers.iter().map(|s| 1.0 / s.ballast_mass).collect(),
            pair_stiffness: pairs(|s| s.shear_stiffness),
            pair_damping: pairs(|s| s.shear_damping),
            pad_stiffness_diagonal,
            pad_damping_diagonal,
            has_gaps: sleepers.iter().any(|s| s.gap.is_some()),
            sleepers,
        }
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
    /// every sleeper's own values (module doc). With `pad_diagonal`, the
    /// pads' diagonal ([`Self::pad_diagonals`]) is added back to the modes,
    /// as [`ModalTrack::accelerations_with`] without `rail_bending` asks.
    pub(crate) fn add_support_accelerations(&self, track: &ModalTrack, pos: TrackState<'_>, vel: TrackState<'_>, ws: &mut TrackWorkspace, acc: TrackAccelerations<'_>, pad_diagonal: bool) {
        let (n, m) = (track.modes, track.sleepers);
        if pad_diagonal {
            let (ks, cs) = self.pad_diagonals();
            for ((((a, &k), &c), &q), &v) in acc.modal[..n].iter_mut().zip(ks).zip(cs).zip(&pos.modal[..n]).zip(&vel.modal[..n]) {
                *a += k * q + c * v;
            }
        }
        let [zs, vs, zb, vb, rail, rail_velocity] = &mut ws.physical;
        fold(&pos.modal[..n], &mut ws.folded[..m]);
        track.sine_product(&ws.folded, rail);
        fold(&vel.modal[..n], &mut ws.folded[..m]);
        track.sine_product(&ws.folded, rail_velocity);
        for (harmonics, physical) in [(pos.sleepers, &mut *zs), (vel.sleepers, &mut *vs), (pos.ballast, &mut *zb), (vel.ballast, &mut *vb)] {
            track.support_transform(harmonics, physical);
        }
        let frozen = ws.supports.frozen.as_deref();
        let pad = &mut ws.railpad_force[..m];
        let ballast = &mut ws.supports.ballast_force[..m];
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
        track.sine_product(pad, &mut ws.folded[..m]);
        super::harmonics::unfold_accelerations(&mut acc.modal[..n], &ws.folded[..m], 1.0 / track.modal_mass);
        track.support_transform(rail, &mut acc.sleepers[..m]);
        track.support_transform(acc_b, &mut acc.ballast[..m]);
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

impl ModalTrack {
    /// Whether the supports differ from sleeper to sleeper or any sleeper
    /// hangs (model.md §2.3): then the right-hand side goes through the
    /// sleepers' physical values ([`SleeperSupports`]), not the fast path.
    pub fn has_varying_supports(&self) -> bool {
        self.supports.is_some()
    }

    /// Whether any sleeper hangs over a gap.
    pub fn has_gaps(&self) -> bool {
        self.supports.as_ref().is_some_and(|s| s.has_gaps)
    }

    /// The supports of sleeper `j` (0-based): its section's or the track's values.
    pub fn sleeper_support(&self, j: usize) -> crate::params::SleeperSupport {
        match &self.supports {
            Some(s) => s.sleepers[j],
            None => {
                let l = &self.layers;
                crate::params::SleeperSupport {
                    railpad_stiffness: l.railpad_stiffness,
                    railpad_damping: l.railpad_damping,
                    sleeper_mass: l.sleeper_mass,
                    ballast_stiffness: l.ballast_stiffness,
                    ballast_damping: l.ballast_damping,
                    ballast_mass: l.ballast_mass,
                    subgrade_stiffness: l.subgrade_stiffness,
                    subgrade_damping: l.subgrade_damping,
                    shear_stiffness: l.shear_stiffness,
                    shear_damping: l.shear_damping,
                    gap: None,
                }
            }
        }
    }

    /// Takes the per-sleeper path with every sleeper at the track's own
    /// values, for tests of that path against the fast one.
    #[doc(hidden)]
    pub fn use_per_sleeper_supports(&mut self) {
        let sleepers = (0..self.sleepers).map(|j| self.sleeper_support(j)).collect();
        self.supports = Some(Box::new(SleeperSupports::new(self, sleepers)));
    }

    /// Whether the gap under sleeper `j` (0-based) is closed in state `pos`
    /// (always for a sleeper without one).
    pub fn gap_closed(&self, pos: TrackState<'_>, j: usize) -> bool {
        match &self.supports {
            Some(s) if s.sleepers[j].gap.is_some() => s.gap_closed(j, self.sleeper_displacement(pos, j) - self.ballast_displacement(pos, j)),
            _ => true,
        }
    }

    /// Freezes every gap of `ws`'s evaluations closed or open as it is in
    /// state `pos` (module doc): the forces are then linear in the state,
    /// the derivative of the unfrozen ones at `pos`.
    pub fn freeze_gaps(&self, pos: TrackState<'_>, ws: &mut TrackWorkspace) {
        if let Some(s) = &self.supports {
            if s.has_gaps {
                ws.supports.frozen = Some((0..self.sleepers).map(|j| self.gap_closed(pos, j)).collect());
            }
        }
    }

    /// The same track with every sleeper's mass and every ballast block's
    /// the track's own, if they differ: the static equilibrium does not
    /// depend on them, and its residuals are weighed by one mass per layer.
    pub(crate) fn with_uniform_support_masses(&self) -> Option<ModalTrack> {
        let s = self.supports.as_ref()?;
        if !s.has_varying_masses() {
            return None;
        }
        let mut t = self.clone();
        t.supports = Some(Box::new(s.with_masses(self.layers.sleeper_mass, self.layers.ballast_mass)));
        Some(t)
    }
}

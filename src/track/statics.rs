//! The static stiffness of the modal track (model.md §6) solved with its
//! structure instead of as a dense matrix.
//!
//! With zero velocities the track rows of the right-hand side are the
//! forces `f − K u` of a linear, symmetric positive definite stiffness `K`
//! over `u = [q | Z_s | Z_b]`:
//!
//! - modes: `K_k q_k + (Δᵀ F)_k = f_q,k` with the bending stiffness
//!   `K_k = EI (kπ/L)⁴ L/2` (diagonal) and the pad forces `F = k_t (Δq − Z_s)`;
//! - sleepers: `G − F = f_s` with the ballast forces `G = k_s (Z_s − Z_b)`;
//! - ballast: `B Z_b − G = f_b` with `B = k_g I + k_b K_N`, `K_N` the
//!   tridiagonal shear matrix of eq. 8 (free ends).
//!
//! The supports under the sleepers are springs in series: for a rail
//! deflection `w` at the sleepers they carry `F = T (w − h₀)` with the
//! support stiffness `T = (c I + B⁻¹)⁻¹ = B (c B + I)⁻¹`, `c = 1/k_t + 1/k_s`,
//! applied with one tridiagonal solve, and `h₀ = B⁻¹(f_b + f_s) + f_s/k_s`
//! the supports' own deflection under their loads. Eliminating them leaves
//! the modes alone:
//!
//! `(K_d + Δᵀ T Δ) q = f_q + Δᵀ T h₀`,
//!
//! where `Δ q = S W(q)` folds the modes onto the sleeper harmonics
//! ([`ModalTrack`]: `Δ_jk = σ_k S_{j r_k}`, `S` the DST-I matrix,
//! `S² = h I`, `h = (m+1)/2`). Were the shear ends fixed (`K_D =
//! tridiag(−1, 2, −1) = S Λ S / h`), `T` would be `S diag(τ_r) S / h` with
//! `τ_r = 1/(c + 1/(k_g + k_b Λ_r))` and `Δᵀ T Δ = h Wᵀ diag(τ) W`: one
//! rank-one block per harmonic, over the modes that alias to it, inverted
//! in `O(n)` by Sherman–Morrison. The free ends differ from that by a
//! matrix of rank 2, so conjugate gradients preconditioned with it converge
//! in three iterations in exact arithmetic, whatever the size. An iteration
//! costs two products with `S` (`O(m²)`) and
//! `O(n + m)`; nothing of size `n²` or `m²` is stored. The residual of the
//! modal rows is formed without dividing by the (for long rails tiny)
//! bending stiffness of the low modes, so the solve is accurate in the
//! forces. Then `F = T (Δ q − h₀)`, `Z_b = B⁻¹(f_b + f_s + F)`,
//! `Z_s = Z_b + (F + f_s)/k_s`.

use super::modal::{ModalTrack, TrackState};

/// Largest number of conjugate-gradient iterations of one solve (three
/// suffice in exact arithmetic; the rest is rounding).
const MAX_ITERATIONS: usize = 30;

/// Relative residual at which the conjugate gradients stop.
const TOLERANCE: f64 = 1e-15;

/// A symmetric tridiagonal matrix with constant off-diagonal and its
/// `LDLᵀ` factors.
#[derive(Debug, Clone)]
struct Tridiagonal {
    diagonal: Vec<f64>,
    off: f64,
    /// Pivots `d_j`.
    pivots: Vec<f64>,
    /// Multipliers `l_j` (row `j`, column `j − 1`; `l_0` unused).
    multipliers: Vec<f64>,
}

impl Tridiagonal {
    fn new(diagonal: Vec<f64>, off: f64) -> Self {
        let m = diagonal.len();
        let mut pivots = diagonal.clone();
        let mut multipliers = vec![0.0; m];
        for j in 1..m {
            multipliers[j] = off / pivots[j - 1];
            pivots[j] -= multipliers[j] * off;
        }
        Tridiagonal { diagonal, off, pivots, multipliers }
    }

    /// `x ← A⁻¹ x`.
    fn solve(&self, x: &mut [f64]) {
        let m = self.pivots.len();
        let (d, l) = (&self.pivots, &self.multipliers);
        for j in 1..m {
            x[j] -= l[j] * x[j - 1];
        }
        x[m - 1] /= d[m - 1];
        for j in (0..m - 1).rev() {
            x[j] = x[j] / d[j] - l[j + 1] * x[j + 1];
        }
    }

    /// `out = A x`.
    fn product(&self, x: &[f64], out: &mut [f64]) {
        let m = self.diagonal.len();
        for j in 0..m {
            let mut v = self.diagonal[j] * x[j];
            if j > 0 {
                v += self.off * x[j - 1];
            }
            if j + 1 < m {
                v += self.off * x[j + 1];
            }
            out[j] = v;
        }
    }
}

/// The factors of the static track stiffness, built once per track.
#[derive(Debug, Clone)]
pub struct TrackStatics {
    modes: usize,
    sleepers: usize,
    /// `K_k`, the bending stiffness of each mode, N/m.
    bending: Vec<f64>,
    /// Per harmonic `r`: `h τ_r / (1 + h τ_r D_r)` with `D_r = Σ_{k → r} 1/K_k`,
    /// the Sherman–Morrison factor of the fixed-end preconditioner.
    harmonic_factor: Vec<f64>,
    /// `1/k_s`, m/N.
    ballast_compliance: f64,
    /// `B = k_g I + k_b K_N`.
    ground: Tridiagonal,
    /// `c B + I`.
    series: Tridiagonal,
}

/// Sleeper harmonic (0-based) and sign onto which mode `k` (0-based) folds:
/// `Δ_jk = σ_k S_{j r_k}`; `None` for the modes with `k + 1` a multiple of
/// `m + 1`, which have no share in the pads.
#[inline]
fn alias(k: usize, m: usize) -> Option<(usize, f64)> {
    let (block, i) = (k / (m + 1), k % (m + 1));
    match (i == m, block % 2 == 0) {
        (true, _) => None,
        (false, true) => Some((i, 1.0)),
        (false, false) => Some((m - 1 - i, -1.0)),
    }
}

impl TrackStatics {
    /// The factors for `track`.
    pub fn new(track: &ModalTrack) -> Self {
        let (n, m) = (track.wavenumbers, track.sleepers);
        let l = track.layers();
        // The Timoshenko rail's deflection with its rotation relaxed: bending
        // and shear in series, per wavenumber (`Branches::static_stiffness`).
        let bending = track.branches.as_ref().map_or_else(|| track.modal_stiffness.clone(), |b| b.static_stiffness.clone());
        let mut folded_compliance = vec![0.0; m];
        for (k, stiffness) in bending.iter().enumerate().take(n) {
            if let Some((r, _)) = alias(k, m) {
                folded_compliance[r] += 1.0 / stiffness;
            }
        }
        let series_compliance = 1.0 / l.railpad_stiffness + 1.0 / l.ballast_stiffness;
        let h = (m as f64 + 1.0) / 2.0;
        let harmonic_factor = (0..m)
            .map(|r| {
                let shear = 2.0 - 2.0 * ((r as f64 + 1.0) * std::f64::consts::PI / (m as f64 + 1.0)).cos();
                let tau = 1.0 / (series_compliance + 1.0 / (l.subgrade_stiffness + l.shear_stiffness * shear));
                h * tau / (1.0 + h * tau * folded_compliance[r])
            })
            .collect();
        // B = k_g I + k_b K_N: each neighbour pair adds k_b to both diagonals.
        let diagonal: Vec<f64> = (0..m)
            .map(|j| {
                let neighbours = usize::from(j > 0) + usize::from(j + 1 < m);
                l.subgrade_stiffness + l.shear_stiffness * neighbours as f64
            })
            .collect();
        let off = -l.shear_stiffness;
        let series = Tridiagonal::new(diagonal.iter().map(|b| series_compliance * b + 1.0).collect(), series_compliance * off);
        TrackStatics {
            modes: n,
            sleepers: m,
            bending,
            harmonic_factor,
            ballast_compliance: 1.0 / l.ballast_stiffness,
            ground: Tridiagonal::new(diagonal, off),
            series,
        }
    }

    /// `w = Δ q = S W(q)`; `folded` is scratch of length `m`.
    fn rail_at_sleepers(&self, track: &ModalTrack, q: &[f64], w: &mut [f64], folded: &mut [f64]) {
        let m = self.sleepers;
        folded.fill(0.0);
        for (k, &qk) in q.iter().enumerate() {
            if let Some((r, sign)) = alias(k, m) {
                folded[r] += sign * qk;
            }
        }
        track.sine_product(folded, w);
    }

    /// `out += Δᵀ F`; `harmonics` is scratch of length `m`.
    fn add_pad_load(&self, track: &ModalTrack, pad: &[f64], out: &mut [f64], harmonics: &mut [f64]) {
        track.sine_product(pad, harmonics);
        for (k, o) in out.iter_mut().enumerate() {
            if let Some((r, sign)) = alias(k, self.sleepers) {
                *o += sign * harmonics[r];
            }
        }
    }

    /// `x ← T x = B (c B + I)⁻¹ x`; `tmp` is scratch.
    fn support_stiffness(&self, x: &mut [f64], tmp: &mut [f64]) {
        self.series.solve(x);
        self.ground.product(x, tmp);
        x.copy_from_slice(tmp);
    }

    /// `out = (K_d + Δᵀ T Δ) q`; `scratch` holds three vectors of length `m`.
    fn apply(&self, track: &ModalTrack, q: &[f64], out: &mut [f64], scratch: &mut [Vec<f64>; 3]) {
        let [w, folded, tmp] = scratch;
        self.rail_at_sleepers(track, q, w, folded);
        self.support_stiffness(w, tmp);
        for ((o, &qk), &kk) in out.iter_mut().zip(q).zip(&self.bending) {
            *o = kk * qk;
        }
        self.add_pad_load(track, w, out, folded);
    }

    /// `out = P⁻¹ v` for the fixed-end preconditioner `P = K_d + h Wᵀ diag(τ) W`
    /// by Sherman–Morrison per harmonic; `folded` is scratch of length `m`.
    fn precondition(&self, v: &[f64], out: &mut [f64], folded: &mut [f64]) {
        let m = self.sleepers;
        folded.fill(0.0);
        for (k, (&vk, &kk)) in v.iter().zip(&self.bending).enumerate() {
            if let Some((r, sign)) = alias(k, m) {
                folded[r] += sign * vk / kk;
            }
        }
        for (f, g) in folded.iter_mut().zip(&self.harmonic_factor) {
            *f *= g;
        }
        for (k, ((o, &vk), &kk)) in out.iter_mut().zip(v).zip(&self.bending).enumerate() {
            let coupling = alias(k, m).map_or(0.0, |(r, sign)| sign * folded[r]);
            *o = (vk - coupling) / kk;
        }
    }

    /// Solves `K u = f` for the track displacements `u = [q | Z_s | Z_b]`
    /// (written to `out`, length `n + 2m`) under the forces `f` (modal
    /// forces, N, and forces on the sleepers and ballast blocks, N). The
    /// sleepers' and ballast's forces and displacements are their harmonics,
    /// as in the state ([`TrackState`]). Returns the number of
    /// conjugate-gradient iterations.
    pub fn solve(&self, track: &ModalTrack, f: TrackState<'_>, out: &mut [f64]) -> usize {
        let (n, m) = (self.modes, self.sleepers);
        let (mut f_s, mut f_b) = (vec![0.0; m], vec![0.0; m]);
        track.support_transform(f.sleepers, &mut f_s);
        track.support_transform(f.ballast, &mut f_b);
        // The Timoshenko rail: the forces on deflection and rotation, the
        // rotation's condensed onto the deflection.
        let (mut f_q, mut f_r) = (vec![0.0; n], vec![0.0; n]);
        match &track.branches {
            None => f_q.copy_from_slice(&f.modal[..n]),
            Some(b) => {
                b.split_force(f.modal, &mut f_q, &mut f_r);
                for (k, (q, &r)) in f_q.iter_mut().zip(&f_r).enumerate() {
                    *q += b.condensed_force(k, r);
                }
            }
        }
        let (f_q, f_s, f_b) = (f_q.as_slice(), f_s.as_slice(), f_b.as_slice());
        let mut scratch = [vec![0.0; m], vec![0.0; m], vec![0.0; m]];
        // The supports' own deflection h₀ = B⁻¹(f_b + f_s) + f_s/k_s.
        let mut own: Vec<f64> = f_b.iter().zip(f_s).map(|(a, c)| a + c).collect();
        self.ground.solve(&mut own);
        for (o, s) in own.iter_mut().zip(f_s) {
            *o += s * self.ballast_compliance;
        }
        // Right-hand side f_q + Δᵀ T h₀.
        let mut b = f_q.to_vec();
        let mut support = own.clone();
        self.support_stiffness(&mut support, &mut scratch[0]);
        self.add_pad_load(track, &support, &mut b, &mut scratch[1]);
        let (modal, rest) = out.split_at_mut(track.modes);
        let mut deflection = vec![0.0; n];
        let q = deflection.as_mut_slice();
        let iterations = self.conjugate_gradients(track, &b, q, &mut scratch);
        // Back substitution: F = T (Δq − h₀), then the ballast and sleepers.
        let [pad, folded, tmp] = &mut scratch;
        self.rail_at_sleepers(track, q, pad, folded);
        for (p, o) in pad.iter_mut().zip(&own) {
            *p -= o;
        }
        self.support_stiffness(pad, tmp);
        let (mut z_s, mut z_b) = (vec![0.0; m], vec![0.0; m]);
        for ((zb, (a, c)), p) in z_b.iter_mut().zip(f_b.iter().zip(f_s)).zip(pad.iter()) {
            *zb = a + c + p;
        }
        self.ground.solve(&mut z_b);
        for (((zs, zb), p), s) in z_s.iter_mut().zip(z_b.iter()).zip(pad.iter()).zip(f_s) {
            *zs = zb + (p + s) * self.ballast_compliance;
        }
        match &track.branches {
            None => modal[..n].copy_from_slice(q),
            Some(branches) => {
                let r: Vec<f64> = (0..n).map(|k| branches.static_rotation(k, q[k], f_r[k])).collect();
                branches.modal_of(q, &r, modal);
            }
        }
        let (harmonic_s, harmonic_b) = rest.split_at_mut(m);
        track.support_transform(&z_s, harmonic_s);
        track.support_transform(&z_b, harmonic_b);
        iterations
    }

    /// Preconditioned conjugate gradients for `(K_d + Δᵀ T Δ) q = b`:
    /// writes `q`, returns the iterations.
    fn conjugate_gradients(&self, track: &ModalTrack, b: &[f64], x: &mut [f64], scratch: &mut [Vec<f64>; 3]) -> usize {
        let n = self.modes;
        x.fill(0.0);
        let norm_b = norm(b);
        if norm_b == 0.0 {
            return 0;
        }
        let mut r = b.to_vec();
        let (mut z, mut p, mut ap) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        self.precondition(&r, &mut z, &mut scratch[0]);
        p.copy_from_slice(&z);
        let mut rz = dot(&r, &z);
        let mut iterations = 0;
        let mut best = norm_b;
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            self.apply(track, &p, &mut ap, scratch);
            let curvature = dot(&p, &ap);
            if curvature.is_nan() || curvature <= 0.0 {
                break;
            }
            let alpha = rz / curvature;
            for ((xi, ri), (pi, api)) in x.iter_mut().zip(r.iter_mut()).zip(p.iter().zip(&ap)) {
                *xi += alpha * pi;
                *ri -= alpha * api;
            }
            let norm_r = norm(&r);
            // Converged, or stalled at rounding after the three iterations
            // exact arithmetic needs.
            if norm_r <= TOLERANCE * norm_b || (iterations > 3 && norm_r > 0.5 * best) {
                break;
            }
            best = best.min(norm_r);
            self.precondition(&r, &mut z, &mut scratch[0]);
            let rz_next = dot(&r, &z);
            if rz_next.is_nan() || rz_next <= 0.0 {
                break;
            }
            let beta = rz_next / rz;
            rz = rz_next;
            for (pi, zi) in p.iter_mut().zip(&z) {
                *pi = zi + beta * *pi;
            }
        }
        iterations
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::TrackParams;
    use crate::track::modal::{PadCoupling, TrackAccelerations};

    /// `K u` from the dense reference right-hand side (no load, no velocity).
    fn stiffness_product(track: &ModalTrack, u: &[f64]) -> Vec<f64> {
        let (n, m) = (track.modes, track.sleepers);
        let zero = vec![0.0; n + 2 * m];
        let mut acc = vec![0.0; n + 2 * m];
        let (a_q, rest) = acc.split_at_mut(n);
        let (a_s, a_b) = rest.split_at_mut(m);
        let state = |v: &'_ [f64]| -> (Vec<f64>, Vec<f64>, Vec<f64>) { (v[..n].to_vec(), v[n..n + m].to_vec(), v[n + m..].to_vec()) };
        let (q, zs, zb) = state(u);
        track.accelerations_with(
            TrackState { modal: &q, sleepers: &zs, ballast: &zb },
            TrackState { modal: &zero[..n], sleepers: &zero[n..n + m], ballast: &zero[n + m..] },
            &zero[..n],
            &mut track.workspace(),
            TrackAccelerations { modal: a_q, sleepers: a_s, ballast: a_b },
            true,
        );
        acc.iter().zip(track.masses()).map(|(a, mass)| -a * mass).collect()
    }

    /// The structured solve inverts the stiffness of the right-hand side to
    /// rounding in the forces, for one sleeper and up to the 2000 validation
    /// allows, modes fewer and more than the spans (aliased, with modes at
    /// multiples of `m + 1`), with and without ballast shear, in a few
    /// iterations whatever the size.
    /// The same for the Timoshenko rail (model.md §2.3): the rotation,
    /// condensed out of the solve, is put back so that the modes' rows
    /// balance too.
    #[test]
    fn the_structured_solve_inverts_the_timoshenko_track_stiffness() {
        for (m, n) in [(1usize, 1usize), (2, 9), (14, 45), (59, 180), (500, 1503)] {
            let p = TrackParams { sleepers: m, modes: Some(n), rail_beam: crate::params::RailBeam::Timoshenko, ..Default::default() };
            for coupling in [PadCoupling::Dense, PadCoupling::Folded] {
                let mut track = ModalTrack::new(&p);
                track.pad_coupling = coupling;
                let modes = track.modes;
                assert_eq!(modes, 2 * n);
                let statics = TrackStatics::new(&track);
                let f: Vec<f64> = (0..modes + 2 * m).map(|i| 1e4 * ((i * 37 + 11) as f64).sin()).collect();
                let mut u = vec![0.0; modes + 2 * m];
                statics.solve(&track, TrackState { modal: &f[..modes], sleepers: &f[modes..modes + m], ballast: &f[modes + m..] }, &mut u);
                let ku = stiffness_product(&track, &u);
                let scale = f.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let error = ku.iter().zip(&f).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                // Measured 1.9e-13 of the largest force at m = 500, 2.7e-14 at m = 59.
                assert!(error <= 1e-12 * scale, "m = {m}, n = {n}, {coupling:?}: |K u − f| = {error:e} of {scale:e}");
            }
        }
    }

    #[test]
    fn the_structured_solve_inverts_the_track_stiffness() {
        for (m, n) in [(1usize, 1usize), (1, 7), (2, 9), (3, 4), (14, 45), (14, 100), (40, 41), (59, 180), (500, 1503), (2000, 45)] {
            for shear in [0.0, 7.8e7, 1e10] {
                let p = TrackParams { sleepers: m, modes: Some(n), shear_stiffness: shear, ..Default::default() };
                let mut track = ModalTrack::new(&p);
                track.pad_coupling = PadCoupling::Dense;
                let statics = TrackStatics::new(&track);
                let f: Vec<f64> = (0..n + 2 * m).map(|i| 1e4 * ((i * 37 + 11) as f64).sin()).collect();
                let mut u = vec![0.0; n + 2 * m];
                let iterations = statics.solve(
                    &track,
                    TrackState { modal: &f[..n], sleepers: &f[n..n + m], ballast: &f[n + m..] },
                    &mut u,
                );
                let ku = stiffness_product(&track, &u);
                let scale = f.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let error = ku.iter().zip(&f).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                assert!(error <= 1e-12 * scale, "m = {m}, n = {n}, k_b = {shear}: |K u − f| = {error:e} of {scale:e}");
                assert!(iterations <= 8, "m = {m}, n = {n}, k_b = {shear}: {iterations} iterations");
            }
        }
    }
}

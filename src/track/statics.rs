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
//! Eliminating everything but the pad forces leaves one `m × m` system
//!
//! `M F = Δ K_d⁻¹ f_q − B⁻¹(f_b + f_s) − f_s/k_s`,
//! `M = (1/k_t + 1/k_s) I + B⁻¹ + Δ K_d⁻¹ Δᵀ`,
//!
//! where `Δ K_d⁻¹ Δᵀ = S D S` (the modes folded onto the sleeper harmonics,
//! `D_r = Σ_{k → r} 1/K_k`, `S` the DST-I matrix of [`ModalTrack`]). Were the
//! shear ends fixed (`K_D = tridiag(−1, 2, −1)`, diagonal in `S`), `M` would
//! be diagonal in `S`; the free ends differ from it by a matrix of rank 2.
//! So conjugate gradients on `M`, preconditioned by that fixed-end `M`
//! (inverted exactly with two sine products), converge in three iterations
//! in exact arithmetic, whatever the size: a solve costs a few products with
//! `S` (`O(m²)`, like one right-hand side) plus `O(n)`, and nothing of size
//! `n²` or `m²` is ever stored. The other unknowns follow from `F`:
//! `Z_b = B⁻¹(f_b + f_s + F)`, `Z_s = Z_b + (F + f_s)/k_s`,
//! `q = K_d⁻¹(f_q − Δᵀ F)`.

use super::modal::{ModalTrack, TrackState};

/// Largest number of conjugate-gradient iterations of one solve (three
/// suffice in exact arithmetic; the rest is rounding).
const MAX_ITERATIONS: usize = 50;

/// Relative residual at which the conjugate gradients stop.
const TOLERANCE: f64 = 1e-15;

/// The factors of the static track stiffness, built once per track.
#[derive(Debug, Clone)]
pub struct TrackStatics {
    modes: usize,
    sleepers: usize,
    /// `1/K_k`, the bending compliance of each mode, m/N.
    bending_compliance: Vec<f64>,
    /// `D_r = Σ_{k → r} 1/K_k` over the modes aliasing to sleeper harmonic `r`.
    folded_compliance: Vec<f64>,
    /// `1/(h² E_r)`: the fixed-end `M⁻¹ = S diag(1/(h² E_r)) S`, `h = (m+1)/2`.
    preconditioner: Vec<f64>,
    /// `1/k_t + 1/k_s`: pad and ballast in series, m/N.
    series_compliance: f64,
    /// `1/k_s`, m/N.
    ballast_compliance: f64,
    /// Pivots `d_j` of the `LDLᵀ` factors of `B`.
    ballast_pivots: Vec<f64>,
    /// Multipliers `l_j` (row `j`, column `j − 1`; `l_0` unused) of those factors.
    ballast_multipliers: Vec<f64>,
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
        let (n, m) = (track.modes, track.sleepers);
        let l = track.layers();
        let bending_compliance: Vec<f64> = track.modal_stiffness.iter().map(|k| 1.0 / k).collect();
        let mut folded_compliance = vec![0.0; m];
        for (k, c) in bending_compliance.iter().enumerate().take(n) {
            if let Some((r, _)) = alias(k, m) {
                folded_compliance[r] += c;
            }
        }
        let series_compliance = 1.0 / l.railpad_stiffness + 1.0 / l.ballast_stiffness;
        let h = (m as f64 + 1.0) / 2.0;
        let preconditioner = (0..m)
            .map(|r| {
                let shear = 2.0 - 2.0 * ((r as f64 + 1.0) * std::f64::consts::PI / (m as f64 + 1.0)).cos();
                let e = series_compliance / h
                    + folded_compliance[r]
                    + 1.0 / (h * (l.subgrade_stiffness + l.shear_stiffness * shear));
                1.0 / (h * h * e)
            })
            .collect();
        // B = k_g I + k_b K_N: each neighbour pair adds k_b to both diagonals.
        let mut pivots: Vec<f64> = (0..m)
            .map(|j| {
                let neighbours = usize::from(j > 0) + usize::from(j + 1 < m);
                l.subgrade_stiffness + l.shear_stiffness * neighbours as f64
            })
            .collect();
        let mut multipliers = vec![0.0; m];
        let off = -l.shear_stiffness;
        for j in 1..m {
            multipliers[j] = off / pivots[j - 1];
            pivots[j] -= multipliers[j] * off;
        }
        TrackStatics {
            modes: n,
            sleepers: m,
            bending_compliance,
            folded_compliance,
            preconditioner,
            series_compliance,
            ballast_compliance: 1.0 / l.ballast_stiffness,
            ballast_pivots: pivots,
            ballast_multipliers: multipliers,
        }
    }

    /// `x ← B⁻¹ x`.
    fn ballast_solve(&self, x: &mut [f64]) {
        let m = self.sleepers;
        let (d, l) = (&self.ballast_pivots, &self.ballast_multipliers);
        for j in 1..m {
            x[j] -= l[j] * x[j - 1];
        }
        x[m - 1] /= d[m - 1];
        for j in (0..m - 1).rev() {
            x[j] = x[j] / d[j] - l[j + 1] * x[j + 1];
        }
    }

    /// `out = M x`; `tmp` is scratch of length `m`.
    fn apply(&self, track: &ModalTrack, x: &[f64], out: &mut [f64], tmp: &mut [f64]) {
        track.sine_product(x, tmp);
        for (t, d) in tmp.iter_mut().zip(&self.folded_compliance) {
            *t *= d;
        }
        track.sine_product(tmp, out);
        tmp.copy_from_slice(x);
        self.ballast_solve(tmp);
        for ((o, &t), &xj) in out.iter_mut().zip(tmp.iter()).zip(x) {
            *o += t + self.series_compliance * xj;
        }
    }

    /// `out = P⁻¹ x` with the fixed-end preconditioner; `tmp` is scratch.
    fn precondition(&self, track: &ModalTrack, x: &[f64], out: &mut [f64], tmp: &mut [f64]) {
        track.sine_product(x, tmp);
        for (t, p) in tmp.iter_mut().zip(&self.preconditioner) {
            *t *= p;
        }
        track.sine_product(tmp, out);
    }

    /// Solves `K u = f` for the track displacements `u = [q | Z_s | Z_b]`
    /// (written to `out`, length `n + 2m`) under the forces `f` (modal
    /// forces, N, and forces on the sleepers and ballast blocks, N). Returns
    /// the number of conjugate-gradient iterations.
    pub fn solve(&self, track: &ModalTrack, f: TrackState<'_>, out: &mut [f64]) -> usize {
        let (n, m) = (self.modes, self.sleepers);
        let (f_q, f_s, f_b) = (&f.modal[..n], &f.sleepers[..m], &f.ballast[..m]);
        // Right-hand side: Δ K_d⁻¹ f_q − B⁻¹(f_b + f_s) − f_s/k_s.
        let mut folded = vec![0.0; m];
        for k in 0..n {
            if let Some((r, sign)) = alias(k, m) {
                folded[r] += sign * f_q[k] * self.bending_compliance[k];
            }
        }
        let mut b = vec![0.0; m];
        track.sine_product(&folded, &mut b);
        let mut ground: Vec<f64> = f_b.iter().zip(f_s).map(|(a, c)| a + c).collect();
        self.ballast_solve(&mut ground);
        for ((bj, g), s) in b.iter_mut().zip(&ground).zip(f_s) {
            *bj -= g + s * self.ballast_compliance;
        }
        let (pad, iterations) = self.conjugate_gradients(track, &b);
        // Back substitution.
        let (q, rest) = out.split_at_mut(n);
        let (z_s, z_b) = rest.split_at_mut(m);
        for ((zb, (a, c)), p) in z_b.iter_mut().zip(f_b.iter().zip(f_s)).zip(&pad) {
            *zb = a + c + p;
        }
        self.ballast_solve(z_b);
        for (((zs, zb), p), s) in z_s.iter_mut().zip(z_b.iter()).zip(&pad).zip(f_s) {
            *zs = zb + (p + s) * self.ballast_compliance;
        }
        let mut harmonics = vec![0.0; m];
        track.sine_product(&pad, &mut harmonics);
        for (k, qk) in q.iter_mut().enumerate() {
            let pads = alias(k, m).map_or(0.0, |(r, sign)| sign * harmonics[r]);
            *qk = (f_q[k] - pads) * self.bending_compliance[k];
        }
        iterations
    }

    /// Preconditioned conjugate gradients for `M F = b`: `F` and the iterations.
    fn conjugate_gradients(&self, track: &ModalTrack, b: &[f64]) -> (Vec<f64>, usize) {
        let m = self.sleepers;
        let mut x = vec![0.0; m];
        let norm_b = norm(b);
        if norm_b == 0.0 {
            return (x, 0);
        }
        let mut r = b.to_vec();
        let (mut z, mut p, mut mp, mut tmp) = (vec![0.0; m], vec![0.0; m], vec![0.0; m], vec![0.0; m]);
        self.precondition(track, &r, &mut z, &mut tmp);
        p.copy_from_slice(&z);
        let mut rz = dot(&r, &z);
        let mut iterations = 0;
        while iterations < MAX_ITERATIONS {
            iterations += 1;
            self.apply(track, &p, &mut mp, &mut tmp);
            let curvature = dot(&p, &mp);
            if !(curvature > 0.0) {
                break;
            }
            let alpha = rz / curvature;
            for ((xi, ri), (pi, mpi)) in x.iter_mut().zip(r.iter_mut()).zip(p.iter().zip(&mp)) {
                *xi += alpha * pi;
                *ri -= alpha * mpi;
            }
            if norm(&r) <= TOLERANCE * norm_b {
                break;
            }
            self.precondition(track, &r, &mut z, &mut tmp);
            let rz_next = dot(&r, &z);
            if rz_next == 0.0 {
                break;
            }
            let beta = rz_next / rz;
            rz = rz_next;
            for (pi, zi) in p.iter_mut().zip(&z) {
                *pi = zi + beta * *pi;
            }
        }
        (x, iterations)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

//! The Timoshenko rail's modes (model.md §2.3): two normal coordinates per
//! wavenumber, the bending and the shear branch.
//!
//! On the pinned rail of length `L` the deflection `w = Σ q_k sin(β_k x)`
//! and the cross-section rotation `ψ = Σ r_k cos(β_k x)`, `β_k = kπ/L`, meet
//! only at the same wavenumber: per wavenumber the kinetic and potential
//! energies are `(L/4)(ρA q̇² + ρI ṙ²)` and `(L/4)(EI β² r² + κGA (β q − r)²)`.
//! Each 2×2 block is diagonalised once: `[q; r] = V η` with
//! `Vᵀ diag(ρA, ρI) V = ρA I`, so every normal coordinate `η` has the
//! Euler–Bernoulli rail's modal mass `ρA L/2`, its own frequency (the
//! closed-form pinned–pinned Timoshenko beam), and the deflection shape
//! `a sin(β x)`: the supports and the contact see only the deflection, so
//! the rest of the modal track treats the `2n` normal coordinates as modes
//! with an amplitude each, and the exponential integrator still propagates
//! each one exactly. From `V Vᵀ = diag(1, A/I)` the two branches'
//! deflection amplitudes satisfy `a₁² + a₂² = 1`.
//!
//! The modes are ordered by branch: the `n` bending-branch modes (`k = 1..n`)
//! first, then the `n` shear-branch modes.

use crate::params::TrackParams;

/// The normal coordinates of a Timoshenko rail of `n` wavenumbers.
#[derive(Debug, Clone, PartialEq)]
pub struct Branches {
    /// Wavenumbers `n`; the modes are `2n`.
    pub wavenumbers: usize,
    /// `ω²` of each mode, 1/s² (bending branch, then shear branch).
    pub omega2: Vec<f64>,
    /// Deflection amplitude `a` of each mode: its shape is `a sin(β_k x)`.
    pub deflection: Vec<f64>,
    /// Rotation amplitude `b` of each mode: its rotation is `b cos(β_k x)`.
    pub rotation: Vec<f64>,
    /// `I/A`, m²: the rotation's weight in the mass (`η = a q + (I/A) b r`).
    pub inertia_ratio: f64,
    /// Per wavenumber, the static stiffness of the deflection with the
    /// rotation relaxed, `(L/2) β² EIβ² κGA/(EIβ² + κGA)` (bending and shear
    /// in series), N/m.
    pub static_stiffness: Vec<f64>,
    /// Per wavenumber, `(L/2) κGA β`: the coupling of deflection and
    /// rotation in the stiffness, N.
    coupling: Vec<f64>,
    /// Per wavenumber, `(L/2)(EIβ² + κGA)`: the rotation's own stiffness, N·m.
    rotation_stiffness: Vec<f64>,
}

/// `ω²` of the two branches and the rotation per unit deflection `b/a` of
/// each, at wavenumber `beta`, from the 2×2 generalised eigenproblem
/// `det(K − ω² M) = 0`, `M = diag(ρA, ρI)`,
/// `K = [κGA β², −κGA β; −κGA β, EI β² + κGA]`.
pub fn branch_modes(p: &TrackParams, beta: f64) -> [(f64, f64); 2] {
    let (ra, ri) = (p.rail_mass_per_length(), p.rotary_inertia_per_length());
    let (ei, s) = (p.bending_stiffness(), p.section_shear_stiffness());
    let b2 = beta * beta;
    // ρA ρI λ² − (ρA (EIβ² + κGA) + ρI κGA β²) λ + κGA EI β⁴ = 0.
    let a = ra * ri;
    let b = ra * (ei * b2 + s) + ri * s * b2;
    let c = s * ei * b2 * b2;
    let root = (b * b - 4.0 * a * c).max(0.0).sqrt();
    // The small root as c/(large root): no cancellation at long waves.
    let upper = (b + root) / (2.0 * a);
    let lower = c / (a * upper);
    // First row of (K − λM) v = 0: b/a = (κGA β² − λ ρA)/(κGA β).
    let ratio = |lambda: f64| (s * b2 - lambda * ra) / (s * beta);
    [(lower, ratio(lower)), (upper, ratio(upper))]
}

impl Branches {
    /// The branches of the rail of `p` with `n` wavenumbers on `length`.
    pub fn new(p: &TrackParams, n: usize, length: f64) -> Self {
        let inertia_ratio = p.second_moment / p.area;
        let (ei, s) = (p.bending_stiffness(), p.section_shear_stiffness());
        let mut omega2 = vec![0.0; 2 * n];
        let mut deflection = vec![0.0; 2 * n];
        let mut rotation = vec![0.0; 2 * n];
        let (mut static_stiffness, mut coupling, mut rotation_stiffness) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
        for k in 0..n {
            let beta = (k + 1) as f64 * std::f64::consts::PI / length;
            for (branch, (lambda, ratio)) in branch_modes(p, beta).into_iter().enumerate() {
                let i = branch * n + k;
                // a² + (I/A) b² = 1 (modal mass ρA L/2), a > 0.
                let a = 1.0 / (1.0 + inertia_ratio * ratio * ratio).sqrt();
                omega2[i] = lambda;
                deflection[i] = a;
                rotation[i] = a * ratio;
            }
            let bending = ei * beta * beta;
            static_stiffness.push(length / 2.0 * beta * beta * bending * s / (bending + s));
            coupling.push(length / 2.0 * s * beta);
            rotation_stiffness.push(length / 2.0 * (bending + s));
        }
        Branches { wavenumbers: n, omega2, deflection, rotation, inertia_ratio, static_stiffness, coupling, rotation_stiffness }
    }

    /// `q_k = Σ_b a_{b,k} η_{b,k}`: the deflection's sine coefficients of
    /// the modal coordinates `modal` (`2n`) into `out` (`n`).
    #[inline]
    pub fn deflection_of(&self, modal: &[f64], out: &mut [f64]) {
        let n = self.wavenumbers;
        let (bending, shear) = modal[..2 * n].split_at(n);
        let (a1, a2) = self.deflection.split_at(n);
        for ((o, (&e1, &e2)), (&w1, &w2)) in out[..n].iter_mut().zip(bending.iter().zip(shear)).zip(a1.iter().zip(a2)) {
            *o = w1 * e1 + w2 * e2;
        }
    }

    /// `r_k = Σ_b b_{b,k} η_{b,k}`: the rotation's cosine coefficients.
    pub fn rotation_of(&self, modal: &[f64], out: &mut [f64]) {
        let n = self.wavenumbers;
        for (k, o) in out[..n].iter_mut().enumerate() {
            *o = self.rotation[k] * modal[k] + self.rotation[n + k] * modal[n + k];
        }
    }

    /// The modal coordinates of the deflection `q` and rotation `r`:
    /// `η = a q + (I/A) b r` (the inverse of [`Self::deflection_of`] and
    /// [`Self::rotation_of`] together, by the mass orthogonality).
    pub fn modal_of(&self, q: &[f64], r: &[f64], modal: &mut [f64]) {
        let n = self.wavenumbers;
        for (i, m) in modal[..2 * n].iter_mut().enumerate() {
            let k = i % n;
            *m = self.deflection[i] * q[k] + self.inertia_ratio * self.rotation[i] * r[k];
        }
    }

    /// The forces on the deflection and rotation coordinates of a
    /// generalised force on the modes: `f = V⁻ᵀ f_η = diag(1, I/A) V f_η`.
    pub fn split_force(&self, f_modal: &[f64], f_q: &mut [f64], f_r: &mut [f64]) {
        self.deflection_of(f_modal, f_q);
        self.rotation_of(f_modal, f_r);
        for x in &mut f_r[..self.wavenumbers] {
            *x *= self.inertia_ratio;
        }
    }

    /// The static rotation of wavenumber `k` under the deflection `q` and
    /// the force `f_r` on the rotation: `r = (κGA β (L/2) q + f_r)/((L/2)(EIβ² + κGA))`.
    pub fn static_rotation(&self, k: usize, q: f64, f_r: f64) -> f64 {
        (self.coupling[k] * q + f_r) / self.rotation_stiffness[k]
    }

    /// The force on the deflection that the force `f_r` on the relaxed
    /// rotation of wavenumber `k` adds (static condensation).
    pub fn condensed_force(&self, k: usize, f_r: f64) -> f64 {
        self.coupling[k] * f_r / self.rotation_stiffness[k]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The normal coordinates are mass-orthonormal, both branches'
    /// deflections share out the wavenumber (`a₁² + a₂² = 1`), `η → (q, r)
    /// → η` is the identity, and each mode is an eigenvector of the 2×2
    /// stiffness.
    #[test]
    fn the_branches_diagonalise_each_wavenumber() {
        let p = TrackParams { rail_beam: crate::params::RailBeam::Timoshenko, ..Default::default() };
        let (n, length) = (45, 9.0);
        let b = Branches::new(&p, n, length);
        let (ra, ri) = (p.rail_mass_per_length(), p.rotary_inertia_per_length());
        let (ei, s) = (p.bending_stiffness(), p.section_shear_stiffness());
        for k in 0..n {
            let beta = (k + 1) as f64 * std::f64::consts::PI / length;
            let (i, j) = (k, n + k);
            let mass = |x: usize, y: usize| ra * b.deflection[x] * b.deflection[y] + ri * b.rotation[x] * b.rotation[y];
            assert!((mass(i, i) / ra - 1.0).abs() < 1e-14 && (mass(j, j) / ra - 1.0).abs() < 1e-14 && (mass(i, j) / ra).abs() < 1e-12, "k = {k}");
            assert!((b.deflection[i].powi(2) + b.deflection[j].powi(2) - 1.0).abs() < 1e-13, "k = {k}");
            for x in [i, j] {
                let (a, r) = (b.deflection[x], b.rotation[x]);
                let residual = [s * beta * beta * a - s * beta * r - b.omega2[x] * ra * a, -s * beta * a + (ei * beta * beta + s) * r - b.omega2[x] * ri * r];
                let scale = (s * beta * beta + ei * beta * beta + s) * (a.abs() + r.abs());
                assert!(residual.iter().all(|e| e.abs() < 1e-12 * scale), "k = {k}, mode {x}: {residual:?}");
            }
        }
        let modal: Vec<f64> = (0..2 * n).map(|i| ((i * 7 + 3) as f64).sin()).collect();
        let (mut q, mut r, mut back) = (vec![0.0; n], vec![0.0; n], vec![0.0; 2 * n]);
        b.deflection_of(&modal, &mut q);
        b.rotation_of(&modal, &mut r);
        b.modal_of(&q, &r, &mut back);
        assert!(back.iter().zip(&modal).all(|(x, y)| (x - y).abs() < 1e-12), "η → (q, r) → η");
    }
}

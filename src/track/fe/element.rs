//! The rail's beam elements of the FE reference (model.md §9): the cubic
//! Hermite Euler–Bernoulli element and the Timoshenko "interdependent
//! interpolation element" (IIE; Reddy 1997, Friedman & Kosmatka 1993).
//!
//! Both have two DOF per node, `(w_i, ψ_i, w_{i+1}, ψ_{i+1})`, `w` the
//! deflection (down positive). For Euler–Bernoulli `ψ = dw/dx`; for
//! Timoshenko `ψ` is the cross-section's rotation and the shear strain is
//! `γ = dw/dx − ψ`. The IIE interpolates `w` by cubics and `ψ` by
//! quadratics that solve the homogeneous static Timoshenko equations
//! (`EI ψ'' + κGA (w' − ψ) = 0`, `(w' − ψ)' = 0`) with
//! `Φ = 12EI/(κGA l_e²)`: exact for a statically loaded beam at the nodes,
//! free of shear locking, and the Hermite element at `Φ = 0`.
//!
//! The Timoshenko element's matrices are integrated from its shape
//! functions by four-point Gauss–Legendre quadrature (exact: the integrands
//! are polynomials of degree at most 6), with the rotary inertia `ρI` in
//! the consistent mass; the Hermite element keeps its closed forms, so that
//! the Euler–Bernoulli rail is the same to the bit as before.

use crate::params::{RailBeam, TrackParams};

/// Four-point Gauss–Legendre abscissae on `[0, 1]` and their weights.
const GAUSS_POINTS: [(f64, f64); 4] = [
    (
        0.5 - 0.5 * 0.861_136_311_594_052_6,
        0.5 * 0.347_854_845_137_453_9,
    ),
    (
        0.5 - 0.5 * 0.339_981_043_584_856_3,
        0.5 * 0.652_145_154_862_546_1,
    ),
    (
        0.5 + 0.5 * 0.339_981_043_584_856_3,
        0.5 * 0.652_145_154_862_546_1,
    ),
    (
        0.5 + 0.5 * 0.861_136_311_594_052_6,
        0.5 * 0.347_854_845_137_453_9,
    ),
];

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

/// The IIE's deflection shape functions at `ξ ∈ [0, 1]` of an element of
/// length `le` with shear parameter `phi = 12EI/(κGA l_e²)`.
#[inline]
pub fn timoshenko_deflection_shapes(xi: f64, le: f64, phi: f64) -> [f64; 4] {
    let mu = 1.0 / (1.0 + phi);
    let xi2 = xi * xi;
    let xi3 = xi2 * xi;
    let bubble = xi - xi2;
    [
        mu * (1.0 - 3.0 * xi2 + 2.0 * xi3 + phi * (1.0 - xi)),
        mu * le * (xi - 2.0 * xi2 + xi3 + 0.5 * phi * bubble),
        mu * (3.0 * xi2 - 2.0 * xi3 + phi * xi),
        mu * le * (xi3 - xi2 - 0.5 * phi * bubble),
    ]
}

/// The IIE's rotation shape functions at `ξ`, as [`timoshenko_deflection_shapes`].
#[inline]
pub fn timoshenko_rotation_shapes(xi: f64, le: f64, phi: f64) -> [f64; 4] {
    let mu = 1.0 / (1.0 + phi);
    let xi2 = xi * xi;
    [
        mu * 6.0 * (xi2 - xi) / le,
        mu * (1.0 - 4.0 * xi + 3.0 * xi2 + phi * (1.0 - xi)),
        mu * 6.0 * (xi - xi2) / le,
        mu * (3.0 * xi2 - 2.0 * xi + phi * xi),
    ]
}

/// `d/dx` of the deflection shapes (`d/dξ` over `l_e`).
fn timoshenko_deflection_slopes(xi: f64, le: f64, phi: f64) -> [f64; 4] {
    let mu = 1.0 / (1.0 + phi);
    let xi2 = xi * xi;
    let bubble = 1.0 - 2.0 * xi;
    [
        mu * (-6.0 * xi + 6.0 * xi2 - phi) / le,
        mu * (1.0 - 4.0 * xi + 3.0 * xi2 + 0.5 * phi * bubble),
        mu * (6.0 * xi - 6.0 * xi2 + phi) / le,
        mu * (3.0 * xi2 - 2.0 * xi - 0.5 * phi * bubble),
    ]
}

/// `d/dx` of the rotation shapes.
fn timoshenko_rotation_slopes(xi: f64, le: f64, phi: f64) -> [f64; 4] {
    let mu = 1.0 / (1.0 + phi);
    [
        mu * 6.0 * (2.0 * xi - 1.0) / (le * le),
        mu * (-4.0 + 6.0 * xi - phi) / le,
        mu * 6.0 * (1.0 - 2.0 * xi) / (le * le),
        mu * (6.0 * xi - 2.0 + phi) / le,
    ]
}

/// One rail element of length `l_e` and its section data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailElement {
    /// The beam theory.
    pub beam: RailBeam,
    /// Element length `l_e`, m.
    pub length: f64,
    /// `Φ = 12EI/(κGA l_e²)` (0 for Euler–Bernoulli).
    pub shear_parameter: f64,
    mass_per_length: f64,
    rotary_inertia: f64,
    bending_stiffness: f64,
    shear_stiffness: f64,
}

impl RailElement {
    /// The element of `track.rail_beam` with length `length`.
    pub fn new(track: &TrackParams, length: f64) -> Self {
        let (ei, kga) = (track.bending_stiffness(), track.section_shear_stiffness());
        let shear_parameter = match track.rail_beam {
            RailBeam::EulerBernoulli => 0.0,
            RailBeam::Timoshenko => 12.0 * ei / (kga * length * length),
        };
        RailElement {
            beam: track.rail_beam,
            length,
            shear_parameter,
            mass_per_length: track.rail_mass_per_length(),
            rotary_inertia: track.rotary_inertia_per_length(),
            bending_stiffness: ei,
            shear_stiffness: kga,
        }
    }

    /// Deflection shape functions at `ξ ∈ [0, 1]`: what a point load is
    /// distributed by and the deflection is interpolated with.
    #[inline]
    pub fn deflection_shapes(&self, xi: f64) -> [f64; 4] {
        match self.beam {
            RailBeam::EulerBernoulli => hermite_shape_functions(xi, self.length),
            RailBeam::Timoshenko => {
                timoshenko_deflection_shapes(xi, self.length, self.shear_parameter)
            }
        }
    }

    /// Consistent element mass matrix.
    pub fn mass_matrix(&self) -> [[f64; 4]; 4] {
        let le = self.length;
        match self.beam {
            RailBeam::EulerBernoulli => {
                let me = [
                    [156.0, 22.0 * le, 54.0, -13.0 * le],
                    [22.0 * le, 4.0 * le * le, 13.0 * le, -3.0 * le * le],
                    [54.0, 13.0 * le, 156.0, -22.0 * le],
                    [-13.0 * le, -3.0 * le * le, -22.0 * le, 4.0 * le * le],
                ];
                let scale = self.mass_per_length * le / 420.0;
                me.map(|row| row.map(|m| scale * m))
            }
            RailBeam::Timoshenko => self.integrate(|xi| {
                let (w, psi) = (
                    self.deflection_shapes(xi),
                    timoshenko_rotation_shapes(xi, le, self.shear_parameter),
                );
                std::array::from_fn(|a| {
                    std::array::from_fn(|b| {
                        self.mass_per_length * w[a] * w[b] + self.rotary_inertia * psi[a] * psi[b]
                    })
                })
            }),
        }
    }

    /// Element stiffness matrix: bending, and for Timoshenko shear.
    pub fn stiffness_matrix(&self) -> [[f64; 4]; 4] {
        let le = self.length;
        match self.beam {
            RailBeam::EulerBernoulli => {
                let ke = [
                    [12.0, 6.0 * le, -12.0, 6.0 * le],
                    [6.0 * le, 4.0 * le * le, -6.0 * le, 2.0 * le * le],
                    [-12.0, -6.0 * le, 12.0, -6.0 * le],
                    [6.0 * le, 2.0 * le * le, -6.0 * le, 4.0 * le * le],
                ];
                let scale = self.bending_stiffness / le.powi(3);
                ke.map(|row| row.map(|k| scale * k))
            }
            RailBeam::Timoshenko => self.integrate(|xi| {
                let phi = self.shear_parameter;
                let curvature = timoshenko_rotation_slopes(xi, le, phi);
                let (slope, psi) = (
                    timoshenko_deflection_slopes(xi, le, phi),
                    timoshenko_rotation_shapes(xi, le, phi),
                );
                let shear: [f64; 4] = std::array::from_fn(|a| slope[a] - psi[a]);
                std::array::from_fn(|a| {
                    std::array::from_fn(|b| {
                        self.bending_stiffness * curvature[a] * curvature[b]
                            + self.shear_stiffness * shear[a] * shear[b]
                    })
                })
            }),
        }
    }

    /// `∫₀^{l_e} f dx` of a matrix-valued polynomial `f(ξ)` of degree ≤ 7.
    fn integrate(&self, f: impl Fn(f64) -> [[f64; 4]; 4]) -> [[f64; 4]; 4] {
        let mut sum = [[0.0; 4]; 4];
        for (xi, weight) in GAUSS_POINTS {
            let value = f(xi);
            for (row, v) in sum.iter_mut().zip(value) {
                for (s, x) in row.iter_mut().zip(v) {
                    *s += weight * self.length * x;
                }
            }
        }
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn timoshenko() -> TrackParams {
        TrackParams {
            rail_beam: RailBeam::Timoshenko,
            ..TrackParams::default()
        }
    }

    /// The integrated IIE stiffness is Friedman & Kosmatka's closed form
    /// `EI/((1+Φ)l³)·[12, 6l, −12, 6l; 6l, (4+Φ)l², −6l, (2−Φ)l²; …]`.
    #[test]
    fn iie_stiffness_is_the_closed_form() {
        let track = timoshenko();
        let element = RailElement::new(&track, 0.075);
        let (l, phi) = (element.length, element.shear_parameter);
        let closed = [
            [12.0, 6.0 * l, -12.0, 6.0 * l],
            [6.0 * l, (4.0 + phi) * l * l, -6.0 * l, (2.0 - phi) * l * l],
            [-12.0, -6.0 * l, 12.0, -6.0 * l],
            [6.0 * l, (2.0 - phi) * l * l, -6.0 * l, (4.0 + phi) * l * l],
        ];
        let scale = track.bending_stiffness() / ((1.0 + phi) * l.powi(3));
        let k = element.stiffness_matrix();
        for a in 0..4 {
            for b in 0..4 {
                let expected = scale * closed[a][b];
                assert!(
                    (k[a][b] - expected).abs() <= 1e-12 * scale * 12.0,
                    "K[{a}][{b}] = {} vs {expected}",
                    k[a][b]
                );
            }
        }
    }

    /// With `Φ → 0` and no rotary inertia the IIE is the Hermite element.
    #[test]
    fn iie_without_shear_is_hermite() {
        let mut track = timoshenko();
        track.shear_modulus = 1e30;
        track.second_moment = 3.05e-5;
        let t = RailElement::new(&track, 0.075);
        let e = RailElement::new(&TrackParams::default(), 0.075);
        for xi in [0.0, 0.3, 0.7, 1.0] {
            let (a, b) = (t.deflection_shapes(xi), e.deflection_shapes(xi));
            for k in 0..4 {
                assert!((a[k] - b[k]).abs() < 1e-12, "shape {k} at {xi}");
            }
        }
        let (kt, ke) = (t.stiffness_matrix(), e.stiffness_matrix());
        let (mt, me) = (t.mass_matrix(), e.mass_matrix());
        let rho_i = track.rotary_inertia_per_length();
        let psi = |xi| timoshenko_rotation_shapes(xi, 0.075, 0.0);
        for a in 0..4 {
            for b in 0..4 {
                assert!(
                    (kt[a][b] - ke[a][b]).abs() <= 1e-9 * ke[0][0],
                    "K[{a}][{b}]"
                );
                // The mass differs by the rotary inertia ∫ ρI ψ_a ψ_b only.
                let rotary: f64 = GAUSS_POINTS
                    .iter()
                    .map(|&(xi, w)| w * 0.075 * rho_i * psi(xi)[a] * psi(xi)[b])
                    .sum();
                assert!(
                    (mt[a][b] - me[a][b] - rotary).abs() <= 1e-12 * me[0][0],
                    "M[{a}][{b}]"
                );
            }
        }
    }
}

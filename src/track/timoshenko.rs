//! Closed forms of the simply supported (pinned–pinned) Timoshenko beam
//! (model.md §9): the references the modal and the FE Timoshenko rails
//! are checked against.
//!
//! A pinned–pinned beam vibrates in `w = q sin(kx)`, `ψ = r cos(kx)` with
//! `k = jπ/L`; Timoshenko's frequency equation (Timoshenko 1921; Han,
//! Benaroya & Wei 1999, J. Sound Vib. 225, eq. for the simply supported
//! Timoshenko beam) in its standard form is
//!
//! `(ρ²I/κG)·ω⁴ − (ρA + ρI k² (1 + E/κG))·ω² + EI k⁴ = 0`,
//!
//! a quadratic in `ω²` whose two roots are the bending (lower) and the
//! shear (upper) branch. Written here from that equation, not from the
//! modal rail's 2×2 blocks, so that the two stay independent.

use crate::params::TrackParams;
use std::f64::consts::PI;

/// The two angular frequencies `(ω_bending, ω_shear)`, rad/s, of the
/// pinned–pinned Timoshenko beam of `track`'s rail section at wavenumber
/// `wavenumber = k` (1/m, e.g. `jπ/L`), from Timoshenko's frequency equation.
/// The roots are taken in the form that keeps the lower one free of
/// cancellation (`2c/(b + √(b² − 4ac))`).
pub fn pinned_pinned_frequencies(track: &TrackParams, wavenumber: f64) -> (f64, f64) {
    let (e, g, kappa) = (track.youngs_modulus, track.shear_modulus, track.shear_coefficient);
    let (rho, area, inertia) = (track.density, track.area, track.second_moment);
    let k2 = wavenumber * wavenumber;
    let a = rho * rho * inertia / (kappa * g);
    let b = rho * area + rho * inertia * k2 * (1.0 + e / (kappa * g));
    let c = e * inertia * k2 * k2;
    let root = (b * b - 4.0 * a * c).max(0.0).sqrt();
    let upper = (b + root) / (2.0 * a);
    let lower = 2.0 * c / (b + root);
    (lower.sqrt(), upper.sqrt())
}

/// The Euler–Bernoulli beam's angular frequency at wavenumber `k`,
/// `k²·√(EI/ρA)`, rad/s.
pub fn euler_bernoulli_frequency(track: &TrackParams, wavenumber: f64) -> f64 {
    wavenumber * wavenumber * (track.bending_stiffness() / track.rail_mass_per_length()).sqrt()
}

/// The free pinned–pinned frequency of one sleeper span `l` (`k = π/l`,
/// the bending branch), Hz: about 1.08 kHz for the Timoshenko rail with the
/// defaults (κ = 0.4), against [`span_euler_bernoulli_frequency`]'s 1435.4 Hz.
pub fn span_pinned_pinned_frequency(track: &TrackParams) -> f64 {
    pinned_pinned_frequencies(track, PI / track.sleeper_spacing).0 / (2.0 * PI)
}

/// The same span's Euler–Bernoulli frequency `(π/l)²·√(EI/ρA)/2π`, Hz.
pub fn span_euler_bernoulli_frequency(track: &TrackParams) -> f64 {
    euler_bernoulli_frequency(track, PI / track.sleeper_spacing) / (2.0 * PI)
}

/// The cut-off of the shear branch, `√(κGA/ρI)`, rad/s: its frequency at `k = 0`.
pub fn shear_cutoff_frequency(track: &TrackParams) -> f64 {
    (track.section_shear_stiffness() / track.rotary_inertia_per_length()).sqrt()
}

/// Central deflection of a simply supported Timoshenko beam of length
/// `length` under a central point load `load`, m: bending `PL³/(48EI)` plus
/// shear `PL/(4κGA)`.
pub fn central_static_deflection(track: &TrackParams, length: f64, load: f64) -> f64 {
    load * length.powi(3) / (48.0 * track.bending_stiffness()) + load * length / (4.0 * track.section_shear_stiffness())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Both roots satisfy the 2×2 determinant of the normal coordinates
    /// (`det([κGAk² − ω²ρA, −κGAk; −κGAk, EIk² + κGA − ω²ρI]) = 0`), and the
    /// defaults give about 1.08 kHz for one span against 1435.4 Hz.
    #[test]
    fn roots_satisfy_the_determinant_and_the_span_figures() {
        let track = TrackParams::default();
        let (kga, ei, rho_a, rho_i) =
            (track.section_shear_stiffness(), track.bending_stiffness(), track.rail_mass_per_length(), track.rotary_inertia_per_length());
        for k in [0.3, 5.236, 40.0] {
            let (lo, hi) = pinned_pinned_frequencies(&track, k);
            for w in [lo, hi] {
                let (a, b, d) = (kga * k * k - w * w * rho_a, -kga * k, ei * k * k + kga - w * w * rho_i);
                let det = a * d - b * b;
                let scale = (kga * k * k).abs().max(w * w * rho_a) * (ei * k * k + kga).max(w * w * rho_i);
                assert!(det.abs() <= 1e-9 * scale, "k = {k}, ω = {w}: det {det:e} of {scale:e}");
            }
            assert!(lo < euler_bernoulli_frequency(&track, k) && hi > shear_cutoff_frequency(&track));
        }
        let (t, e) = (span_pinned_pinned_frequency(&track), span_euler_bernoulli_frequency(&track));
        assert!((t - 1080.0).abs() < 10.0, "Timoshenko span: {t} Hz");
        assert!((e - 1435.4).abs() < 0.1, "Euler–Bernoulli span: {e} Hz");
    }
}

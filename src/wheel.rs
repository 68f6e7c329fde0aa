//! Wheel tread: the radius deficit `e(ψ) = PI(ψ) + LI(ψ)` of an out-of-round
//! wheel (model.md §4): harmonic out-of-roundness (paper eq. 16) plus any
//! number of wheel flats, which superpose by addition. Flat lengths follow
//! paper eqs. 17–19 unless given explicitly. A measured profile
//! ([`crate::profile`], §4.1) enters as more harmonics.

use crate::params::{Flat, FlatShape, FlatType, WheelDefects};
use std::f64::consts::PI;

/// Length of a new (sharp) flat of depth `d` on a wheel of radius `r`: `sqrt(8Rd − 4d²)` (eq. 17).
pub fn new_flat_length(r: f64, d: f64) -> f64 {
    (8.0 * r * d - 4.0 * d * d).sqrt()
}

/// Length of a completely rounded flat: `4·sqrt(Rd)` (eq. 18).
pub fn rounded_flat_length(r: f64, d: f64) -> f64 {
    4.0 * (r * d).sqrt()
}

/// Default length of a flat of the given stage (eqs. 17–19; PRF halfway between).
pub fn default_flat_length(kind: FlatType, r: f64, d: f64) -> f64 {
    match kind {
        FlatType::New => new_flat_length(r, d),
        FlatType::CompletelyRounded => rounded_flat_length(r, d),
        FlatType::PartiallyRounded => 0.5 * (new_flat_length(r, d) + rounded_flat_length(r, d)),
    }
}

/// Maps an angle to (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let w = a.rem_euclid(2.0 * PI);
    if w > PI {
        w - 2.0 * PI
    } else {
        w
    }
}

/// One flat, reduced to what the profile needs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlatProfile {
    /// Depth `d`, m.
    pub depth: f64,
    /// Angle the flat spans, `Φ_F`, rad.
    pub span: f64,
    /// Centre angle `χ_F`, rad.
    pub centre: f64,
    /// Shape of the deficit.
    pub shape: FlatShape,
    radius: f64,
}

impl FlatProfile {
    /// The flat of `f` on a wheel of radius `radius`.
    pub fn new(f: &Flat, radius: f64) -> Self {
        let span = match f.shape {
            // The chord's extent follows from its depth alone.
            FlatShape::Chord => 2.0 * ((radius - f.depth) / radius).acos(),
            _ => f.length.unwrap_or_else(|| default_flat_length(f.kind, radius, f.depth)) / radius,
        };
        FlatProfile { depth: f.depth, span, centre: f.position, shape: f.shape, radius }
    }

    /// Length of the flat along the tread, `R·Φ_F`, m.
    pub fn length(&self) -> f64 {
        self.radius * self.span
    }

    /// The steepest slope of the flat's deficit, `max |de/dψ|`, m/rad: `πd/Φ_F`
    /// at the ends of the paper shape and at the quarter points of the
    /// raised cosine, `R·tan(Φ_F/2)` where the chord meets the circle.
    pub fn steepest_slope(&self) -> f64 {
        match self.shape {
            FlatShape::Paper | FlatShape::RaisedCosine => self.depth * PI / self.span,
            FlatShape::Chord => self.radius * (0.5 * self.span).tan(),
        }
    }

    /// Whether the flat and `other` share part of the tread.
    fn overlaps(&self, other: &FlatProfile) -> bool {
        wrap_angle(self.centre - other.centre).abs() < 0.5 * (self.span + other.span)
    }

    /// Radius deficit at wheel angle `psi`, m (zero outside the flat).
    pub fn deficit(&self, psi: f64) -> f64 {
        self.deficit_at(wrap_angle(psi - self.centre))
    }

    /// Radius deficit at angle `u` from the flat's centre, `u` already in (−π, π], m.
    #[inline]
    pub fn deficit_at(&self, u: f64) -> f64 {
        if u.abs() > 0.5 * self.span {
            return 0.0;
        }
        let d = self.depth;
        match self.shape {
            FlatShape::Paper => d * (u * PI / self.span).cos(),
            FlatShape::Chord => (self.radius - (self.radius - d) / u.cos()).max(0.0),
            FlatShape::RaisedCosine => 0.5 * d * (1.0 + (2.0 * PI * u / self.span).cos()),
        }
    }
}

/// The tread of one wheel: harmonics and flats ready for evaluation.
#[derive(Debug, Clone, Default)]
pub struct WheelTread {
    harmonics: Vec<(f64, f64, f64)>,
    flats: Vec<FlatProfile>,
}

impl WheelTread {
    /// The tread described by validated `defects` on a wheel of radius `radius`.
    pub fn new(defects: &WheelDefects, radius: f64) -> Self {
        WheelTread {
            // A measured profile (§4.1) is harmonics too, order 0 its mean.
            harmonics: defects
                .harmonics
                .iter()
                .chain(defects.profile.iter().flat_map(|p| &p.harmonics))
                .filter(|h| h.amplitude != 0.0)
                .map(|h| (h.amplitude, h.order as f64, h.phase))
                .collect(),
            flats: defects.flats.iter().map(|f| FlatProfile::new(f, radius)).collect(),
        }
    }

    /// Whether the tread is a perfect circle.
    pub fn is_round(&self) -> bool {
        self.harmonics.is_empty() && self.flats.is_empty()
    }

    /// The flats of this wheel.
    pub fn flats(&self) -> &[FlatProfile] {
        &self.flats
    }

    /// A bound on the tread's slope `|de/dψ|`, m/rad (model.md §5.2): the
    /// harmonics' `Σ |A| f` plus the steepest flat's slope added to those of
    /// the flats it overlaps.
    pub fn steepest_slope(&self) -> f64 {
        let harmonics: f64 = self.harmonics.iter().map(|&(a, f, _)| a.abs() * f).sum();
        let flats = self
            .flats
            .iter()
            .map(|k| self.flats.iter().filter(|j| k.overlaps(j)).map(FlatProfile::steepest_slope).sum::<f64>())
            .fold(0.0, f64::max);
        harmonics + flats
    }

    /// Periodic part `PI(ψ) = Σ A sin(f ψ + χ)`, m.
    pub fn periodic_deficit(&self, psi: f64) -> f64 {
        self.harmonics.iter().map(|&(a, f, chi)| a * (f * psi + chi).sin()).sum()
    }

    /// Local part `LI(ψ)`: the sum of all flats, m.
    pub fn local_deficit(&self, psi: f64) -> f64 {
        self.flats.iter().map(|f| f.deficit(psi)).sum()
    }

    /// Total radius deficit `e(ψ)`, m, positive inward.
    #[inline]
    pub fn deficit(&self, psi: f64) -> f64 {
        if self.is_round() {
            return 0.0;
        }
        self.periodic_deficit(psi) + self.local_deficit(psi)
    }
}

/// The tread deficit at the points of a contact patch, `e(θ + ξ_i/R)` for
/// every spring `i`, evaluated together: harmonics by angle addition with
/// tabulated `cos/sin(f ξ_i/R)`, flats only when they are near the patch.
#[derive(Debug, Clone)]
pub struct PatchTread {
    /// `(A, f, χ)` of each harmonic.
    harmonics: Vec<(f64, f64, f64)>,
    /// `cos(f ξ_i/R)`, row per harmonic.
    harmonic_cos: Vec<f64>,
    /// `sin(f ξ_i/R)`, row per harmonic.
    harmonic_sin: Vec<f64>,
    flats: Vec<FlatProfile>,
    /// Per flat, `cos(A ξ_i/R)` and `sin(A ξ_i/R)` with the flat's angular
    /// wavenumber `A` ([`flat_wavenumber`]), so that the shape's cosine at
    /// `u_c + ξ_i/R` follows by angle addition from one `sin_cos(A u_c)`.
    flat_cos: Vec<Vec<f64>>,
    flat_sin: Vec<Vec<f64>>,
    /// `ξ_i/R`.
    angles: Vec<f64>,
    half_angle: f64,
}

/// The wavenumber `A` of the cosine in a flat's shape: `π/Φ_F` (paper),
/// `2π/Φ_F` (raised cosine), 1 (chord, `cos u`).
fn flat_wavenumber(flat: &FlatProfile) -> f64 {
    match flat.shape {
        FlatShape::Paper => PI / flat.span,
        FlatShape::RaisedCosine => 2.0 * PI / flat.span,
        FlatShape::Chord => 1.0,
    }
}

impl PatchTread {
    /// The patch view of `tread` for springs at `offsets` on a wheel of radius `radius`.
    pub fn new(tread: &WheelTread, offsets: &[f64], radius: f64) -> Self {
        let angles: Vec<f64> = offsets.iter().map(|xi| xi / radius).collect();
        let mut harmonic_cos = Vec::with_capacity(tread.harmonics.len() * angles.len());
        let mut harmonic_sin = Vec::with_capacity(tread.harmonics.len() * angles.len());
        for &(_, f, _) in &tread.harmonics {
            for a in &angles {
                let (s, c) = (f * a).sin_cos();
                harmonic_sin.push(s);
                harmonic_cos.push(c);
            }
        }
        let table = |f: fn(f64) -> f64| {
            tread.flats.iter().map(|flat| angles.iter().map(|a| f(flat_wavenumber(flat) * a)).collect()).collect()
        };
        let (flat_cos, flat_sin) = (table(f64::cos), table(f64::sin));
        PatchTread {
            flat_cos,
            flat_sin,
            harmonics: tread.harmonics.clone(),
            harmonic_cos,
            harmonic_sin,
            flats: tread.flats.clone(),
            half_angle: angles.iter().fold(0.0f64, |m, a| m.max(a.abs())),
            angles,
        }
    }

    /// Whether the tread is round (every deficit is zero).
    pub fn is_round(&self) -> bool {
        self.harmonics.is_empty() && self.flats.is_empty()
    }

    /// A lower bound of the deficit anywhere on the tread, m: minus the
    /// harmonics' amplitudes (every flat shape is non-negative).
    pub fn lowest_deficit(&self) -> f64 {
        -self.harmonics.iter().map(|&(a, _, _)| a.abs()).sum::<f64>()
    }

    /// Writes `e(θ + ξ_i/R)` for every patch point into `out`.
    pub fn deficits(&self, theta: f64, out: &mut [f64]) {
        out.fill(0.0);
        let n = self.angles.len();
        for (h, &(a, f, chi)) in self.harmonics.iter().enumerate() {
            // A sin(fθ + χ + fξ/R) = A sin(fθ+χ) cos(fξ/R) + A cos(fθ+χ) sin(fξ/R)
            let (s, c) = (f * theta + chi).sin_cos();
            let (cs, sn) = (&self.harmonic_cos[h * n..(h + 1) * n], &self.harmonic_sin[h * n..(h + 1) * n]);
            for ((o, &ci), &si) in out.iter_mut().zip(cs).zip(sn) {
                *o += a * (s * ci + c * si);
            }
        }
        for (f, flat) in self.flats.iter().enumerate() {
            let u_centre = wrap_angle(theta - flat.centre);
            let reach = 0.5 * flat.span + self.half_angle;
            if u_centre.abs() > reach {
                continue; // the flat is nowhere under the patch
            }
            if reach + self.half_angle < PI {
                // cos(A(u_c + α_i)) = cos(A u_c) cos(A α_i) − sin(A u_c) sin(A α_i)
                let (s, c) = (flat_wavenumber(flat) * u_centre).sin_cos();
                let (half, d, r) = (0.5 * flat.span, flat.depth, flat.radius);
                let points = out.iter_mut().zip(&self.angles).zip(&self.flat_cos[f]).zip(&self.flat_sin[f]);
                for (((o, &a), &ca), &sa) in points {
                    if (u_centre + a).abs() <= half {
                        let cosine = c * ca - s * sa;
                        *o += match flat.shape {
                            FlatShape::Paper => d * cosine,
                            FlatShape::RaisedCosine => 0.5 * d * (1.0 + cosine),
                            FlatShape::Chord => (r - (r - d) / cosine).max(0.0),
                        };
                    }
                }
            } else {
                // A flat spanning almost the whole wheel: wrap every point.
                for (o, &a) in out.iter_mut().zip(&self.angles) {
                    *o += flat.deficit(theta + a);
                }
            }
        }
    }
}

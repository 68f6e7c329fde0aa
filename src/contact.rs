//! Wheel–rail contact (model.md §5): a single Hertz spring, or the Winkler
//! bedding of `n_c` independent springs along the contact zone (paper eq. 20).
//! Both are unilateral: a negative penetration carries no force.
//!
//! The penetration of the point at offset `ξ` from the contact point is
//! `δ(ξ) = z_w − z_r(x_c+ξ) − r − (R − sqrt(R² − ξ²)) − e(θ_c + ξ/R)`;
//! this module holds the parts that depend on `ξ` only (offsets, the circle
//! term, the per-spring law) so the right-hand side does no trigonometry here.

use crate::params::{ContactModel, ContactParams};

/// The force law of one spring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpringLaw {
    /// `F = (δ/G)^{3/2}` with the Hertz constant `G`, m/N^(2/3).
    Hertz {
        /// Hertz constant `G`.
        constant: f64,
    },
    /// `F = k·δ` with the stiffness `k = 2δ_b K_W / n_c` of one bedding spring, N/m.
    Linear {
        /// Spring stiffness.
        stiffness: f64,
    },
}

impl SpringLaw {
    /// Force for penetration `delta` (zero when separated), N.
    #[inline]
    pub fn force(&self, delta: f64) -> f64 {
        if delta > 0.0 {
            match *self {
                SpringLaw::Hertz { constant } => {
                    let r = delta / constant;
                    r * r.sqrt()
                }
                SpringLaw::Linear { stiffness } => stiffness * delta,
            }
        } else {
            0.0
        }
    }

    /// Stiffness `dF/dδ` at penetration `delta` (zero when separated), N/m.
    #[inline]
    pub fn stiffness(&self, delta: f64) -> f64 {
        if delta > 0.0 {
            match *self {
                SpringLaw::Hertz { constant } => 1.5 * (delta / constant).sqrt() / constant,
                SpringLaw::Linear { stiffness } => stiffness,
            }
        } else {
            0.0
        }
    }

    /// The penetration that carries `force ≥ 0`, m: the inverse of [`Self::force`].
    #[inline]
    pub fn penetration(&self, force: f64) -> f64 {
        match *self {
            SpringLaw::Hertz { constant } => constant * force.powf(2.0 / 3.0),
            SpringLaw::Linear { stiffness } => force / stiffness,
        }
    }
}

/// The contact points of one wheel, relative to its contact point.
#[derive(Debug, Clone, PartialEq)]
pub struct ContactPatch {
    /// Offsets `ξ_i` of the springs from the contact point, m.
    pub offsets: Vec<f64>,
    /// Circle term `R − sqrt(R² − ξ_i²)`, m.
    pub circle: Vec<f64>,
    /// The law each spring follows.
    pub law: SpringLaw,
    /// Wheel radius `R`, m.
    radius: f64,
}

impl ContactPatch {
    /// The patch of a wheel of radius `radius` under the validated contact
    /// parameters: `n_c` springs over `±δ_b` (the initial half-length of an
    /// automatic bedding).
    pub fn new(p: &ContactParams, radius: f64) -> Self {
        Self::extended(p, radius, 0)
    }

    /// The patch of [`Self::new`] with `extra` more springs on either side,
    /// at the same spacing `2δ_b/(n_c − 1)` and the same stiffness
    /// `2δ_b K_W/n_c` (model.md §5): the springs of the shorter patch keep
    /// their offsets to the bit, so a patch grown where the added springs
    /// carry nothing is the same bedding.
    pub fn extended(p: &ContactParams, radius: f64, extra: usize) -> Self {
        let half_length = p.initial_half_length(radius);
        let offsets: Vec<f64> = match p.model {
            ContactModel::Hertz => vec![0.0],
            ContactModel::Winkler => {
                let n = p.springs + 2 * extra;
                let spacing = 2.0 * half_length / (p.springs as f64 - 1.0);
                (0..n).map(|i| (i as f64 - (n as f64 - 1.0) / 2.0) * spacing).collect()
            }
        };
        let circle = offsets.iter().map(|xi| radius - (radius * radius - xi * xi).sqrt()).collect();
        let law = match p.model {
            ContactModel::Hertz => SpringLaw::Hertz { constant: p.hertz_constant_for(radius) },
            ContactModel::Winkler => SpringLaw::Linear {
                stiffness: 2.0 * half_length * p.bedding_modulus_for(radius) / p.springs as f64,
            },
        };
        ContactPatch { offsets, circle, law, radius }
    }

    /// The distance between neighbouring springs, m (0 for a single point).
    pub fn spacing(&self) -> f64 {
        if self.offsets.len() < 2 {
            0.0
        } else {
            self.offsets[1] - self.offsets[0]
        }
    }

    /// A bound on the load, N, that springs beyond this patch (at the same
    /// spacing and stiffness) could carry while its outermost spring carries
    /// none, on a tread whose slope `|de/dψ|` is at most `slope` (m/rad),
    /// rail slope neglected (model.md §5.2): the penetration can rise beyond
    /// the edge `δ_b` only while the tread falls faster than the circle
    /// rises, `ξ/R < slope/R`, by at most `x(Δ − x/2)/R` at `x = ξ − δ_b`,
    /// `Δ = slope − δ_b`, which is positive up to `x = 2Δ`; summed over the
    /// springs there, `(k/s)·(2/3)Δ³/R`. Zero where `slope ≤ δ_b`.
    pub fn hidden_load_bound(&self, slope: f64) -> f64 {
        let reach = slope - self.half_length();
        match self.law {
            SpringLaw::Linear { stiffness } if reach > 0.0 && self.len() > 1 => {
                stiffness / self.spacing() * (2.0 / 3.0) * reach.powi(3) / self.radius
            }
            _ => 0.0,
        }
    }

    /// The largest offset `max |ξ_i|`, m: the half-length the springs span.
    pub fn half_length(&self) -> f64 {
        self.offsets.last().copied().unwrap_or(0.0)
    }

    /// A single point that carries a prescribed force (the moving-force model).
    pub fn point() -> Self {
        ContactPatch { offsets: vec![0.0], circle: vec![0.0], law: SpringLaw::Linear { stiffness: 0.0 }, radius: f64::INFINITY }
    }

    /// Number of contact points.
    pub fn len(&self) -> usize {
        self.offsets.len()
    }

    /// Whether the patch has no points (never, for a built patch).
    pub fn is_empty(&self) -> bool {
        self.offsets.is_empty()
    }

    /// The springs whose circle term `R − sqrt(R² − ξ_i²)` can be below
    /// `level` (every spring from the first to the last of them, with one
    /// spring to spare on either side against rounding): the others cannot
    /// touch when everything else in the penetration is below `level`.
    pub fn within(&self, level: f64) -> std::ops::Range<usize> {
        let n = self.offsets.len();
        if level.is_nan() || level <= 0.0 {
            return 0..0; // nothing can touch (NaN: nothing is a candidate either)
        }
        if n < 2 || level >= self.radius {
            return 0..n;
        }
        // R − sqrt(R² − ξ²) < t  ⇔  |ξ| < sqrt(t (2R − t)).
        let reach = (level * (2.0 * self.radius - level)).sqrt();
        let spacing = self.offsets[1] - self.offsets[0];
        let middle = 0.5 * (n as f64 - 1.0);
        let lo = (middle - reach / spacing).floor() - 1.0;
        let hi = (middle + reach / spacing).ceil() + 1.0;
        let lo = if lo > 0.0 { lo as usize } else { 0 };
        let hi = if hi < (n - 1) as f64 { hi as usize } else { n - 1 };
        lo..hi + 1
    }

    /// Total force of a round wheel on a rigid, smooth rail at approach `delta`, N:
    /// the patch's own static force–penetration curve.
    pub fn rigid_rail_force(&self, delta: f64) -> f64 {
        self.circle.iter().map(|c| self.law.force(delta - c)).sum()
    }
}

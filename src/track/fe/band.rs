//! Symmetric banded matrices and their banded Cholesky factor: the storage
//! and the one solver of the FE reference rail (model.md §9).

/// A symmetric banded matrix, lower band stored row by row:
/// entry `(i, j)`, `i − b ≤ j ≤ i`, at `lower[i·(b+1) + (i − j)]`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymmetricBand {
    size: usize,
    half_bandwidth: usize,
    lower: Vec<f64>,
}

impl SymmetricBand {
    /// A zero `size × size` matrix with half-bandwidth `half_bandwidth`.
    pub fn zeros(size: usize, half_bandwidth: usize) -> Self {
        SymmetricBand { size, half_bandwidth, lower: vec![0.0; size * (half_bandwidth + 1)] }
    }

    /// Number of rows (and columns).
    pub fn size(&self) -> usize {
        self.size
    }

    /// Half-bandwidth `b`: `A_ij = 0` for `|i − j| > b`.
    pub fn half_bandwidth(&self) -> usize {
        self.half_bandwidth
    }

    #[inline]
    fn index(&self, i: usize, j: usize) -> usize {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(i - j <= self.half_bandwidth);
        i * (self.half_bandwidth + 1) + (i - j)
    }

    /// Entry `(i, j)` (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if i.abs_diff(j) > self.half_bandwidth {
            0.0
        } else {
            self.lower[self.index(i, j)]
        }
    }

    /// Adds `value` to entries `(i, j)` and `(j, i)` (once when `i == j`).
    ///
    /// # Panics
    /// If `(i, j)` lies outside the band (a bug in the assembly).
    pub fn add(&mut self, i: usize, j: usize, value: f64) {
        assert!(i.abs_diff(j) <= self.half_bandwidth, "entry ({i}, {j}) outside the band");
        let k = self.index(i, j);
        self.lower[k] += value;
    }

    /// `a·self + b·other + c·third`, all of the same size and band.
    pub fn combination(&self, a: f64, other: &SymmetricBand, b: f64, third: &SymmetricBand, c: f64) -> Self {
        assert!(self.size == other.size && self.size == third.size);
        assert!(self.half_bandwidth == other.half_bandwidth && self.half_bandwidth == third.half_bandwidth);
        let lower = self
            .lower
            .iter()
            .zip(&other.lower)
            .zip(&third.lower)
            .map(|((x, y), z)| a * x + b * y + c * z)
            .collect();
        SymmetricBand { size: self.size, half_bandwidth: self.half_bandwidth, lower }
    }

    /// `y = A·x` (allocates nothing).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let b = self.half_bandwidth;
        y[..self.size].fill(0.0);
        for i in 0..self.size {
            let row = &self.lower[i * (b + 1)..(i + 1) * (b + 1)];
            let mut acc = row[0] * x[i];
            let xi = x[i];
            for (d, &a) in row.iter().enumerate().skip(1).take(i.min(b)) {
                let j = i - d;
                acc += a * x[j];
                y[j] += a * xi;
            }
            y[i] += acc;
        }
    }

    /// The Cholesky factor `L` (`A = L·Lᵀ`, same band), or `None` when the
    /// matrix is not positive definite.
    pub fn cholesky(&self) -> Option<BandCholesky> {
        let n = self.size;
        let b = self.half_bandwidth;
        let w = b + 1;
        let mut l = self.lower.clone();
        for i in 0..n {
            let first = i.saturating_sub(b);
            for j in first..=i {
                let mut s = l[i * w + (i - j)];
                // Σ_k L_ik L_jk over the columns both rows have in the band.
                for k in first..j {
                    s -= l[i * w + (i - k)] * l[j * w + (j - k)];
                }
                if i == j {
                    if !(s > 0.0 && s.is_finite()) {
                        return None;
                    }
                    l[i * w] = s.sqrt();
                } else {
                    l[i * w + (i - j)] = s / l[j * w];
                }
            }
        }
        Some(BandCholesky { size: n, half_bandwidth: b, lower: l })
    }
}

/// The banded Cholesky factor of a [`SymmetricBand`].
#[derive(Debug, Clone, PartialEq)]
pub struct BandCholesky {
    size: usize,
    half_bandwidth: usize,
    lower: Vec<f64>,
}

impl BandCholesky {
    /// Solves `A·x = r` in place (`r` becomes `x`); allocates nothing.
    pub fn solve_in_place(&self, r: &mut [f64]) {
        let n = self.size;
        let b = self.half_bandwidth;
        let w = b + 1;
        let l = &self.lower;
        for i in 0..n {
            let mut s = r[i];
            for k in i.saturating_sub(b)..i {
                s -= l[i * w + (i - k)] * r[k];
            }
            r[i] = s / l[i * w];
        }
        for i in (0..n).rev() {
            let mut s = r[i];
            for k in i + 1..n.min(i + b + 1) {
                s -= l[k * w + (k - i)] * r[k];
            }
            r[i] = s / l[i * w];
        }
    }
}


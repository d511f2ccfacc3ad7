//! Banded Cholesky factors and their triangular solves for the eigen analysis (`modes.rs`).
//!
//! The beam's K and M couple only the DOFs of neighbouring nodes (two per node), so every
//! entry more than three places off the diagonal is zero, and so is every such entry of their
//! Cholesky factors (no fill-in outside the band). Factoring and solving within the band costs
//! O(n w²) and O(n w) instead of O(n³) and O(n²): the same arithmetic as a dense factor's, less
//! the products with zeros. The LU of the indefinite pencil K − σM is in `band_lu.rs`.

use nalgebra::DMatrix;

use super::band_lu::SymmetricBand;

/// The lower bandwidth of a symmetric matrix: the largest i − j with a non-zero entry (i > j)
/// in its lower triangle.
pub fn bandwidth(a: &DMatrix<f64>) -> usize {
    let n = a.nrows();
    (0..n)
        .map(|j| {
            (j + 1..n)
                .rev()
                .find(|&i| a[(i, j)] != 0.0)
                .map_or(0, |i| i - j)
        })
        .max()
        .unwrap_or(0)
}

/// L with A = L Lᵀ for a symmetric positive definite A of lower bandwidth `width`, stored by
/// rows: row i holds L[i, i − width ..= i] (entries before column 0 are zero).
#[derive(Clone, Debug)]
pub struct BandCholesky {
    n: usize,
    width: usize,
    rows: Vec<f64>,
}

impl BandCholesky {
    /// Factors the lower triangle of `a` within `width` of the diagonal; None when a pivot is
    /// not positive and finite (A is not positive definite to floating point).
    pub fn new(a: &DMatrix<f64>, width: usize) -> Option<BandCholesky> {
        let n = a.nrows();
        let w = width.min(n.saturating_sub(1));
        let stride = w + 1;
        let mut rows = vec![0.0; n * stride];
        // Entry (i, j), j in i − w ..= i, sits at i·stride + (j + w − i).
        let at = |i: usize, j: usize| i * stride + j + w - i;
        for i in 0..n {
            for j in i.saturating_sub(w)..=i {
                let mut s = a[(i, j)];
                for k in i.saturating_sub(w)..j {
                    s -= rows[at(i, k)] * rows[at(j, k)];
                }
                if i == j {
                    if !(s > 0.0 && s.is_finite()) {
                        return None;
                    }
                    rows[at(i, i)] = s.sqrt();
                } else {
                    rows[at(i, j)] = s / rows[at(j, j)];
                }
            }
        }
        Some(BandCholesky { n, width: w, rows })
    }

    fn entry(&self, i: usize, j: usize) -> f64 {
        self.rows[i * (self.width + 1) + j + self.width - i]
    }

    /// L⁻¹ X, column by column.
    pub fn solve_lower_matrix(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let mut y = x.clone();
        let (w, stride) = (self.width, self.width + 1);
        interleaved(&mut y, |columns| {
            for i in 0..self.n {
                let first = i.saturating_sub(w);
                let row = &self.rows[i * stride + first + w - i..=i * stride + w];
                let (off, diagonal) = row.split_at(row.len() - 1);
                for x in columns.iter_mut() {
                    let s: f64 = off.iter().zip(&x[first..i]).map(|(l, v)| l * v).sum();
                    x[i] = (x[i] - s) / diagonal[0];
                }
            }
        });
        y
    }

    /// L⁻ᵀ X, column by column.
    pub fn solve_upper_matrix(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let mut y = x.clone();
        interleaved(&mut y, |columns| {
            for i in (0..self.n).rev() {
                let end = (i + self.width + 1).min(self.n);
                for x in columns.iter_mut() {
                    let s: f64 = (i + 1..end)
                        .zip(&x[i + 1..end])
                        .fold(x[i], |s, (k, &xk)| s - self.entry(k, i) * xk);
                    x[i] = s / self.entry(i, i);
                }
            }
        });
        y
    }

    /// X ← X L⁻ᵀ, by whole columns: column i of X Lᵀ is Σₖ L[i, k] X[:, k], so column i of
    /// the result is found from those before it. Each step is a few long contiguous vector
    /// operations, where a column-by-column substitution would be a chain of dependent
    /// scalar divisions.
    fn solve_upper_on_the_right(&self, x: &mut DMatrix<f64>) {
        let (w, stride, rows) = (self.width, self.width + 1, x.nrows());
        let data = x.as_mut_slice();
        for i in 0..self.n {
            let row = &self.rows[i * stride..(i + 1) * stride];
            let (before, current) = data.split_at_mut(i * rows);
            let column = &mut current[..rows];
            for k in i.saturating_sub(w)..i {
                let l = row[k + w - i];
                let previous = &before[k * rows..(k + 1) * rows];
                for (v, p) in column.iter_mut().zip(previous) {
                    *v -= l * p;
                }
            }
            let diagonal = row[w];
            column.iter_mut().for_each(|v| *v /= diagonal);
        }
    }

    /// L⁻¹ X L⁻ᵀ for symmetric X, symmetrised against rounding.
    pub fn congruence(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        // Z = X L⁻ᵀ; then A = L⁻¹ Z = (Zᵀ L⁻ᵀ)ᵀ, and Zᵀ L⁻ᵀ is A itself but for rounding
        // (A is symmetric).
        let mut z = x.clone();
        self.solve_upper_on_the_right(&mut z);
        let mut a = z.transpose();
        self.solve_upper_on_the_right(&mut a);
        let n = self.n;
        for j in 0..n {
            for i in j + 1..n {
                let mean = 0.5 * (a[(i, j)] + a[(j, i)]);
                a[(i, j)] = mean;
                a[(j, i)] = mean;
            }
        }
        a
    }
}

/// Runs `solve` on groups of up to eight columns of `x` at once: a substitution is a chain of
/// dependent divisions down one column, and several columns side by side overlap their
/// chains.
fn interleaved(x: &mut DMatrix<f64>, mut solve: impl FnMut(&mut [&mut [f64]])) {
    let rows = x.nrows().max(1);
    let mut columns: Vec<&mut [f64]> = x.as_mut_slice().chunks_mut(rows).collect();
    for group in columns.chunks_mut(8) {
        solve(group);
    }
}

/// A X for a symmetric A of lower bandwidth `width`, column by column from A's band.
pub fn banded_product(a: &DMatrix<f64>, width: usize, x: &DMatrix<f64>) -> DMatrix<f64> {
    let band = SymmetricBand::new(a, width);
    let mut y = DMatrix::zeros(a.nrows(), x.ncols());
    for (xc, mut yc) in x.column_iter().zip(y.column_iter_mut()) {
        band.product(xc.as_slice(), yc.as_mut_slice());
    }
    y
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A banded SPD matrix (bandwidth 3, strongly graded diagonal) against nalgebra's dense
    /// Cholesky and a product check of the solves.
    #[test]
    fn banded_factor_and_solves_match_the_dense_ones() {
        let n = 12;
        // D T D with T diagonally dominant (so positive definite) and D graded over 8 decades.
        let scale = |i: usize| 10f64.powi((i % 5) as i32 * 2);
        let a = DMatrix::from_fn(n, n, |i, j| {
            let t = match i.abs_diff(j) {
                0 => 1.0 + 0.01 * i as f64,
                d @ 1..=3 => -0.2 / (1.0 + d as f64),
                _ => 0.0,
            };
            t * (scale(i) * scale(j)).sqrt()
        });
        assert_eq!(bandwidth(&a), 3);
        let band = BandCholesky::new(&a, 3).unwrap();
        let dense = a.clone().cholesky().unwrap().unpack();
        for i in 0..n {
            for j in i.saturating_sub(3)..=i {
                let rel = (band.entry(i, j) - dense[(i, j)]).abs() / dense[(i, i)];
                assert!(rel < 1e-14, "L[{i},{j}]: {rel:e}");
            }
        }
        let x = DMatrix::from_fn(n, 2, |i, c| (i as f64 - 3.5) * (c as f64 + 1.0) / scale(i));
        let b = banded_product(&a, 3, &x);
        assert!((&b - &a * &x).amax() < 1e-12 * b.amax());
        // A⁻¹ b = L⁻ᵀ L⁻¹ b recovers x, entry by entry to its own scale.
        let back = band.solve_upper_matrix(&band.solve_lower_matrix(&b));
        for i in 0..n {
            for c in 0..2 {
                let rel = (back[(i, c)] - x[(i, c)]).abs() / x.row(i).amax();
                assert!(rel < 1e-12, "x[{i},{c}]: {rel:e}");
            }
        }
        let c = band.congruence(&a);
        assert!((c - DMatrix::identity(n, n)).amax() < 1e-12);
        let mut indefinite = a.clone();
        indefinite[(5, 5)] = -1.0;
        assert!(BandCholesky::new(&indefinite, 3).is_none());
    }
}

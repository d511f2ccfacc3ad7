//! Banded Cholesky factors and their triangular solves for the eigen analysis (`modes.rs`).
//!
//! The beam's K and M couple only the DOFs of neighbouring nodes (two per node), so every
//! entry more than three places off the diagonal is zero, and so is every such entry of their
//! Cholesky factors (no fill-in outside the band). Factoring and solving within the band costs
//! O(n w²) and O(n w) instead of O(n³) and O(n²): the same arithmetic as a dense factor's, less
//! the products with zeros.

use nalgebra::DMatrix;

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

    /// x ← L⁻¹ x.
    pub fn solve_lower(&self, x: &mut [f64]) {
        for i in 0..self.n {
            let start = i.saturating_sub(self.width);
            let s: f64 = (start..i)
                .zip(&x[start..i])
                .fold(x[i], |s, (k, &xk)| s - self.entry(i, k) * xk);
            x[i] = s / self.entry(i, i);
        }
    }

    /// x ← L⁻ᵀ x.
    pub fn solve_upper(&self, x: &mut [f64]) {
        for i in (0..self.n).rev() {
            let end = (i + self.width + 1).min(self.n);
            let s: f64 = (i + 1..end)
                .zip(&x[i + 1..end])
                .fold(x[i], |s, (k, &xk)| s - self.entry(k, i) * xk);
            x[i] = s / self.entry(i, i);
        }
    }

    /// L⁻¹ X, column by column.
    pub fn solve_lower_matrix(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let mut y = x.clone();
        for mut col in y.column_iter_mut() {
            self.solve_lower(col.as_mut_slice());
        }
        y
    }

    /// L⁻ᵀ X, column by column.
    pub fn solve_upper_matrix(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let mut y = x.clone();
        for mut col in y.column_iter_mut() {
            self.solve_upper(col.as_mut_slice());
        }
        y
    }

    /// L⁻¹ X L⁻ᵀ for symmetric X, symmetrised against rounding.
    pub fn congruence(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let y = self.solve_lower_matrix(x);
        let a = self.solve_lower_matrix(&y.transpose());
        (&a + a.transpose()) * 0.5
    }
}

/// A X for a symmetric A of lower bandwidth `width`.
pub fn banded_product(a: &DMatrix<f64>, width: usize, x: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    DMatrix::from_fn(n, x.ncols(), |i, c| {
        (i.saturating_sub(width)..(i + width + 1).min(n))
            .map(|j| a[(i, j)] * x[(j, c)])
            .sum()
    })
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

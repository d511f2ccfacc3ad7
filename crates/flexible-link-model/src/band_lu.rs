//! Symmetric band matrices stored compactly, and the LU factorisation with partial pivoting of
//! a shifted pencil K − σM within its band, for the inverse iteration of the eigen analysis
//! (`inverse_iteration.rs`).
//!
//! K − σM is symmetric but indefinite for σ inside the spectrum, so a Cholesky factor does not
//! exist and an LDLᵀ factor without pivoting can grow without bound. Gaussian elimination with
//! row interchanges is backward stable in practice and keeps to the band: the lower factor has
//! the matrix's lower bandwidth w, the upper one 2w (the interchanges bring rows up to w places
//! from below). Factoring costs O(n w²), each solve O(n w).

use nalgebra::DMatrix;

/// The beam's lower bandwidth: two DOFs per node, elements joining neighbouring nodes.
const BEAM_WIDTH: usize = 3;

/// A symmetric matrix of lower bandwidth `width`, row by row: row i holds the entries of
/// columns i − width ..= i + width (those outside 0..n are zero), so a product with a vector
/// reads memory in order.
#[derive(Clone, Debug)]
pub(crate) struct SymmetricBand {
    n: usize,
    width: usize,
    rows: Vec<f64>,
}

impl SymmetricBand {
    /// The band of `a` within `width` of the diagonal (entries beyond are taken as zero).
    pub fn new(a: &DMatrix<f64>, width: usize) -> SymmetricBand {
        let n = a.nrows();
        let stride = 2 * width + 1;
        let mut rows = vec![0.0; n * stride];
        for i in 0..n {
            for j in i.saturating_sub(width)..(i + width + 1).min(n) {
                rows[i * stride + j + width - i] = a[(i, j)];
            }
        }
        SymmetricBand { n, width, rows }
    }

    /// D A D for D = diag(`d`).
    pub fn scaled(&self, d: &[f64]) -> SymmetricBand {
        let (n, w) = (self.n, self.width);
        let mut rows = self.rows.clone();
        for i in 0..n {
            for j in i.saturating_sub(w)..(i + w + 1).min(n) {
                rows[i * (2 * w + 1) + j + w - i] *= d[i] * d[j];
            }
        }
        SymmetricBand { n, width: w, rows }
    }

    /// The diagonal entry (i, i).
    pub fn diagonal(&self, i: usize) -> f64 {
        self.entry(i, i)
    }

    /// The order n.
    pub fn order(&self) -> usize {
        self.n
    }

    /// The lower bandwidth.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Entry (i, j) for |i − j| ≤ width.
    fn entry(&self, i: usize, j: usize) -> f64 {
        self.rows[i * (2 * self.width + 1) + j + self.width - i]
    }

    /// y = A x.
    pub fn product(&self, x: &[f64], y: &mut [f64]) {
        // The beam's width gets its own copy with the width a constant, so the short inner
        // loops unroll.
        match self.width {
            BEAM_WIDTH => self.product_with(x, y, BEAM_WIDTH),
            w => self.product_with(x, y, w),
        }
    }

    #[inline(always)]
    fn product_with(&self, x: &[f64], y: &mut [f64], w: usize) {
        let (n, stride) = (self.n, 2 * w + 1);
        let edge = |i: usize, y: &mut [f64]| {
            let start = i.saturating_sub(w);
            let end = (i + w + 1).min(n);
            let row = &self.rows[i * stride + start + w - i..i * stride + end + w - i];
            y[i] = row.iter().zip(&x[start..end]).map(|(a, b)| a * b).sum();
        };
        if n <= 2 * w {
            (0..n).for_each(|i| edge(i, y));
            return;
        }
        (0..w).for_each(|i| edge(i, y));
        (n - w..n).for_each(|i| edge(i, y));
        // Interior rows: the whole stored row against x[i − w ..= i + w], of one length.
        for ((yi, row), window) in y[w..n - w]
            .iter_mut()
            .zip(self.rows[w * stride..(n - w) * stride].chunks_exact(stride))
            .zip(x.windows(stride))
        {
            *yi = row.iter().zip(window).map(|(a, b)| a * b).sum();
        }
    }
}

/// P (K − σM) = L U within the band, as LAPACK's band LU stores it: column j of the band holds
/// rows j − 2w ..= j + w, U's 2w superdiagonals above the diagonal and L's w multipliers below.
#[derive(Clone, Debug)]
pub(crate) struct BandLu {
    n: usize,
    width: usize,
    /// Column-major, `3 w + 1` entries per column.
    band: Vec<f64>,
    /// Row j was interchanged with row `pivots[j]` at elimination step j.
    pivots: Vec<usize>,
    /// 1 / U[j, j], so the back substitution multiplies (a division's latency would chain
    /// from row to row).
    reciprocals: Vec<f64>,
}

impl BandLu {
    /// Factors K − σM. A pivot that is exactly zero (σ an eigenvalue to the last bit) is
    /// replaced by ε‖K − σM‖: the solves then stay finite, and inverse iteration needs only a
    /// nearly singular matrix, not an exact one.
    /// `k` and `m` must have the same width.
    pub fn shifted(k: &SymmetricBand, m: &SymmetricBand, sigma: f64) -> BandLu {
        assert_eq!(k.width(), m.width(), "K and M stored with one bandwidth");
        match k.width() {
            BEAM_WIDTH => BandLu::shifted_with(k, m, sigma, BEAM_WIDTH),
            w => BandLu::shifted_with(k, m, sigma, w),
        }
    }

    #[inline(always)]
    fn shifted_with(k: &SymmetricBand, m: &SymmetricBand, sigma: f64, w: usize) -> BandLu {
        let n = k.order();
        let ld = 3 * w + 1;
        let mut band = vec![0.0; n * ld];
        // (i, j) for j − 2w ≤ i ≤ j + w sits at j·ld + 2w + i − j.
        let at = |i: usize, j: usize| j * ld + 2 * w + i - j;
        let mut norm: f64 = 0.0;
        // By symmetry, column j of K − σM is row j of the stored bands: its rows
        // j − w ..= j + w go to band rows w ..= 3w of column j, contiguous.
        for (j, (kr, mr)) in k
            .rows
            .chunks_exact(2 * w + 1)
            .zip(m.rows.chunks_exact(2 * w + 1))
            .enumerate()
        {
            let column = &mut band[j * ld + w..(j + 1) * ld];
            let mut sum = 0.0;
            for ((a, kv), mv) in column.iter_mut().zip(kr).zip(mr) {
                *a = kv - sigma * mv;
                sum += a.abs();
            }
            norm = norm.max(sum);
        }
        let tiny = f64::EPSILON * norm.max(f64::MIN_POSITIVE);
        let mut pivots = vec![0; n];
        // The last column that the interchanges so far have reached.
        let mut reach = 0;
        for j in 0..n {
            let below = w.min(n - 1 - j);
            // Column j's rows j ..= j + below, contiguous from the diagonal on.
            let diagonal = at(j, j);
            let column = &band[diagonal..=diagonal + below];
            let mut p = 0;
            for (r, v) in column.iter().enumerate() {
                if v.abs() > column[p].abs() {
                    p = r;
                }
            }
            pivots[j] = j + p;
            reach = reach.max((j + p + w).min(n - 1));
            if p != 0 {
                for c in j..=reach {
                    band.swap(at(j, c), at(j + p, c));
                }
            }
            if band[diagonal] == 0.0 {
                band[diagonal] = tiny;
            }
            let inverse = 1.0 / band[diagonal];
            for v in &mut band[diagonal + 1..=diagonal + below] {
                *v *= inverse;
            }
            for c in j + 1..=reach {
                let u = band[at(j, c)];
                if u != 0.0 {
                    // Rows j + 1 ..= j + below of column c, against the same rows of column j.
                    let (left, right) = band.split_at_mut(at(j + 1, c));
                    let multipliers = &left[diagonal + 1..=diagonal + below];
                    for (v, l) in right[..below].iter_mut().zip(multipliers) {
                        *v -= l * u;
                    }
                }
            }
        }
        let reciprocals = (0..n).map(|j| 1.0 / band[at(j, j)]).collect();
        BandLu {
            n,
            width: w,
            band,
            pivots,
            reciprocals,
        }
    }

    /// x ← (K − σM)⁻¹ x.
    pub fn solve(&self, x: &mut [f64]) {
        match self.width {
            BEAM_WIDTH => self.solve_with(x, BEAM_WIDTH),
            w => self.solve_with(x, w),
        }
    }

    #[inline(always)]
    fn solve_with(&self, x: &mut [f64], w: usize) {
        let n = self.n;
        let ld = 3 * w + 1;
        for j in 0..n {
            x.swap(j, self.pivots[j]);
            let xj = x[j];
            let below = w.min(n - 1 - j);
            // L's multipliers of column j: band rows 2w + 1 ..= 2w + below.
            let column = &self.band[j * ld + 2 * w + 1..=j * ld + 2 * w + below];
            for (xr, l) in x[j + 1..=j + below].iter_mut().zip(column) {
                *xr -= l * xj;
            }
        }
        for j in (0..n).rev() {
            let column = &self.band[j * ld..j * ld + 2 * w];
            x[j] *= self.reciprocals[j];
            let xj = x[j];
            // U's column j above the diagonal: rows j − 2w .. j at band rows 0 .. 2w.
            let above = j.min(2 * w);
            for (xi, u) in x[j - above..j].iter_mut().zip(&column[2 * w - above..]) {
                *xi -= u * xj;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The band LU of an indefinite shifted pencil (bandwidth 3, graded over 6 decades, σ
    /// inside the spectrum so pivoting is needed) against a dense LU solve, and the band's
    /// product against the dense product.
    #[test]
    fn band_lu_solves_like_the_dense_lu() {
        let n = 15;
        let scale = |i: usize| 10f64.powi((i % 4) as i32 * 2);
        let k = DMatrix::from_fn(n, n, |i, j| {
            let t = match i.abs_diff(j) {
                0 => 2.0 + 0.1 * i as f64,
                d @ 1..=3 => 0.7 / d as f64,
                _ => 0.0,
            };
            t * (scale(i) * scale(j)).sqrt()
        });
        let m = DMatrix::from_fn(n, n, |i, j| match i.abs_diff(j) {
            0 => 1.0,
            1 => 0.25,
            _ => 0.0,
        });
        let (kb, mb) = (SymmetricBand::new(&k, 3), SymmetricBand::new(&m, 3));
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.37).sin() + 0.1).collect();
        let mut y = vec![0.0; n];
        kb.product(&x, &mut y);
        let want = &k * nalgebra::DVector::from_column_slice(&x);
        for i in 0..n {
            assert!((y[i] - want[i]).abs() <= 1e-12 * want.amax());
        }
        for sigma in [0.0, 3.0, 150.0] {
            let a = &k - &m * sigma;
            let lu = BandLu::shifted(&kb, &mb, sigma);
            let mut z = x.clone();
            lu.solve(&mut z);
            let dense = a
                .clone()
                .lu()
                .solve(&nalgebra::DVector::from_column_slice(&x))
                .unwrap();
            // Compare the residuals: both solve A z = x to rounding of ‖A‖‖z‖.
            let r = &a * nalgebra::DVector::from_column_slice(&z)
                - nalgebra::DVector::from_column_slice(&x);
            let bound = 1e-13 * a.abs().row_sum().amax() * dense.amax();
            assert!(r.amax() < bound, "σ = {sigma}: residual {:e}", r.amax());
            let diff = (nalgebra::DVector::from_column_slice(&z) - &dense).amax();
            assert!(
                diff < 1e-9 * dense.amax(),
                "σ = {sigma}: differs by {diff:e}"
            );
        }
    }
}

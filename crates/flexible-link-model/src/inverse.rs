//! The inverse problem of the eigen analysis (docs/MODEL.md, section Eigen analysis): the low
//! modes as the dominant eigenpairs of B = R⁻¹ M R⁻ᵀ (K = R Rᵀ), whose eigenvalues μ = 1/λ it
//! resolves to about ε/λ₁, the low modes to full relative precision.
//!
//! Only the modes below the split λ ≤ √(λ₁ λmax) are wanted, a few dozen of several hundred.
//! [`Inverse::by_subspace_iteration`] finds just those, never forming B: with W = K⁻¹ M V
//! (banded solves) and the Rayleigh–Ritz step on the pencil (Wᵀ M W, Wᵀ M V) — Wᵀ M V is
//! Wᵀ K W, so the assembled K, whose entries cancel at the stiffest element's scale, never
//! enters. [`Inverse::by_dense_solve`] is the dense QR on B, kept for when the iteration does
//! not settle.

use nalgebra::{DMatrix, DVector};

use super::band::{banded_product, BandCholesky};
use super::modes::{ascending_eigen, ascending_eigen_qr, finite};

/// The subspace keeps at least this factor between the highest wanted λ and the first λ
/// beyond it, so each iteration cuts every wanted mode's error by that factor or more.
const GUARD_RATIO: f64 = 16.0;
/// Subspace iterations before the dense solve takes over.
const MAX_ITERATIONS: usize = 40;
/// A wanted shape has settled when it changes by less than this (its largest entry 1) ...
const SETTLED: f64 = 1e-13;
/// ... or when its change stops shrinking by at least this factor: rounding, not convergence.
const STALLED: f64 = 0.5;

/// The inverse problem of K φ = λ M φ with K positive definite.
pub(crate) struct Inverse<'a> {
    /// R, K = R Rᵀ.
    pub factor: &'a BandCholesky,
    /// M.
    pub mass: &'a DMatrix<f64>,
    /// The lower bandwidth of K and M.
    pub width: usize,
    /// The direct problem's eigenvalues, ascending: λmax, and where the split falls.
    pub direct: &'a DVector<f64>,
}

/// The λ of the low modes, ascending, and their mass-normalised shapes as columns.
type LowModes = (Vec<f64>, DMatrix<f64>);

impl Inverse<'_> {
    /// How many of the direct problem's modes lie at or below √(λ₁ λmax), for λ₁ = `lowest`.
    fn low_count(&self, lowest: f64) -> usize {
        let n = self.direct.len();
        let split = lowest.sqrt() * self.direct[n - 1].sqrt();
        self.direct.iter().take_while(|&&l| l <= split).count()
    }

    /// The subspace size for `low` wanted modes: up to the first direct λ at least
    /// [`GUARD_RATIO`] times the highest wanted one, and two more.
    fn subspace_size(&self, low: usize) -> usize {
        let n = self.direct.len();
        if low == 0 {
            return 0;
        }
        let top = self.direct[low - 1].max(0.0);
        (low..n)
            .find(|&i| self.direct[i] >= GUARD_RATIO * top)
            .map_or(n, |i| (i + 2).min(n))
    }

    /// The low modes by subspace iteration from the direct problem's lowest shapes; None when
    /// the subspace would span more than half the DOFs (the dense solve is then as quick), when
    /// it does not settle within [`MAX_ITERATIONS`], or when floating point fails.
    pub fn by_subspace_iteration(&self, direct_shapes: &DMatrix<f64>) -> Option<LowModes> {
        let n = self.direct.len();
        // The direct λ₁ may be far off (that is why this problem exists): the subspace is sized
        // from a few steps of inverse iteration instead, and resized should the Ritz λ₁ want it.
        let guess = self.lowest_estimate(direct_shapes.columns(0, 1).into_owned())?;
        let mut size = self.subspace_size(self.low_count(guess)).max(1);
        for _ in 0..3 {
            // Two or three iterations of p × p problems cost about a dense solve of n × n
            // when p is near n: then that is solved instead.
            if 2 * size > n {
                return None;
            }
            let (mu, shapes) = self.iterate(direct_shapes.columns(0, size).into_owned())?;
            let low = self.low_count(1.0 / mu[0]);
            let needed = self.subspace_size(low);
            if needed <= size {
                let values = mu[..low].iter().map(|m| 1.0 / m).collect();
                return Some((values, shapes.columns(0, low).into_owned()));
            }
            size = needed;
        }
        None
    }

    /// λ₁ to a few digits: eight steps of inverse iteration v ← K⁻¹ M v from `v` (each cuts
    /// the error by λ₁/λ₂), then vᵀMv / vᵀMK⁻¹Mv.
    fn lowest_estimate(&self, mut v: DMatrix<f64>) -> Option<f64> {
        let mut lambda = f64::NAN;
        for _ in 0..8 {
            let mv = banded_product(self.mass, self.width, &v);
            let w = self
                .factor
                .solve_upper_matrix(&self.factor.solve_lower_matrix(&mv));
            lambda = v.dot(&mv) / w.dot(&mv);
            v = &w / w.amax();
        }
        (lambda.is_finite() && lambda > 0.0).then_some(lambda)
    }

    /// Subspace iteration on K⁻¹M from the columns of `v` until the shapes settle: the Ritz
    /// values μ = 1/λ, descending, and the mass-normalised Ritz vectors in the same order.
    fn iterate(&self, mut v: DMatrix<f64>) -> Option<(Vec<f64>, DMatrix<f64>)> {
        let p = v.ncols();
        let mut change = vec![f64::INFINITY; p];
        // Once settled, a shape's change is rounding, which may shrink again by chance.
        let mut settled = vec![false; p];
        for iteration in 0..MAX_ITERATIONS {
            let mv = banded_product(self.mass, self.width, &v);
            let w = self
                .factor
                .solve_upper_matrix(&self.factor.solve_lower_matrix(&mv));
            let mw = banded_product(self.mass, self.width, &w);
            // The pencil M_r x = μ K_r x, solved as the small inverse problem (K_r = R_r R_rᵀ).
            let kr = symmetric(w.transpose() * &mv);
            let mr = symmetric(w.transpose() * &mw);
            let rk = kr.cholesky()?.unpack();
            let br = rk.solve_lower_triangular(&rk.solve_lower_triangular(&mr)?.transpose())?;
            let (mu, z) = ascending_eigen_qr(&symmetric(br))?;
            let x = rk.tr_solve_lower_triangular(&z)?;
            // xᵀ M_r x = diag μ, so W x / √μ is mass-normalised; largest μ (lowest λ) first.
            let order: Vec<usize> = (0..p).rev().collect();
            let mu: Vec<f64> = order.iter().map(|&i| mu[i]).collect();
            if !(mu.iter().all(|m| m.is_finite()) && mu[p - 1] > 0.0) {
                return None;
            }
            let mut next = &w * x.select_columns(&order);
            for (j, mut col) in next.column_iter_mut().enumerate() {
                col /= mu[j].sqrt();
                // Signs follow the previous vectors, so the change measures convergence only.
                if col.dot(&mv.column(j)) < 0.0 {
                    col.neg_mut();
                }
                let scale = col.amax();
                let now = (&col - v.column(j)).amax() / scale;
                settled[j] |= now <= SETTLED || now > STALLED * change[j];
                change[j] = now;
            }
            if !finite(&next) {
                return None;
            }
            v = next;
            if iteration > 0 && settled.iter().all(|&s| s) {
                return Some((mu, v));
            }
        }
        None
    }

    /// The low modes from the dense QR on B = R⁻¹ M R⁻ᵀ; None when B overflows or the QR
    /// does not converge.
    pub fn by_dense_solve(&self) -> Option<LowModes> {
        let n = self.direct.len();
        let b = self.factor.congruence(self.mass);
        if !finite(&b) {
            return None;
        }
        let (mu, z) = ascending_eigen(b)?;
        if mu[n - 1] <= 0.0 {
            return None;
        }
        let low = self.low_count(1.0 / mu[n - 1]);
        // B's eigenvalues ascend, so its last columns are the lowest modes.
        let shapes = self
            .factor
            .solve_upper_matrix(&z.columns(n - low, low).into_owned());
        let mut out = DMatrix::zeros(n, low);
        let mut values = Vec::with_capacity(low);
        for j in 0..low {
            let m = mu[n - 1 - j];
            values.push(1.0 / m);
            out.set_column(j, &(shapes.column(low - 1 - j) / m.sqrt()));
        }
        Some((values, out))
    }
}

fn symmetric(a: DMatrix<f64>) -> DMatrix<f64> {
    (&a + a.transpose()) * 0.5
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::band::bandwidth;
    use crate::mesh::Segment;
    use crate::{Beam, Mesh, Parameters};

    fn problem(
        mesh: &Mesh,
    ) -> (
        DMatrix<f64>,
        DMatrix<f64>,
        usize,
        DVector<f64>,
        DMatrix<f64>,
    ) {
        let beam = Beam::assemble(mesh, 0.0, 0.0);
        let (k, m) = (beam.stiffness, beam.mass);
        let width = bandwidth(&k).max(bandwidth(&m));
        let l = BandCholesky::new(&m, width).unwrap();
        let (direct, y) = ascending_eigen(l.congruence(&k)).unwrap();
        let shapes = l.solve_upper_matrix(&y);
        (k, m, width, direct, shapes)
    }

    /// The subspace iteration against the dense QR on B, a second method for the same modes,
    /// on Model II refined ×5 and ×10 (λmax/λ₁ ≈ 5e14 and 8e15) and on a 10 m beam of 300
    /// elements behind a 1 mm clamp piece (λmax/λ₁ ≈ 10¹⁷, where the direct problem's shapes
    /// the iteration starts from are far off): the same split, the same eigenvalues to their
    /// rounding (about ε λ/λ₁ each: μ = 1/λ to ε μ₁) and the same mass-normalised shapes.
    #[test]
    fn subspace_iteration_matches_the_dense_inverse_problem() {
        let kane = crate::params::Section {
            length: 10.0,
            youngs_modulus: 6.8952e10,
            area: 7.2968e-5,
            area_moment: 8.2189e-9,
            density: 2766.67,
        };
        let clamp_piece = [
            Segment::of(&kane, 1e-3, 2),
            Segment::of(&kane, kane.length - 1e-3, 300),
        ];
        let model_ii = |r| Parameters {
            mesh_refinement: r,
            ..Parameters::model_ii()
        };
        for mesh in [
            Mesh::from_parameters(&model_ii(5)).unwrap(),
            Mesh::from_parameters(&model_ii(10)).unwrap(),
            Mesh::build(&clamp_piece, None, 1).unwrap(),
        ] {
            let (k, m, width, direct, shapes) = problem(&mesh);
            let factor = BandCholesky::new(&k, width).unwrap();
            let inverse = Inverse {
                factor: &factor,
                mass: &m,
                width,
                direct: &direct,
            };
            let (fast, fast_shapes) = inverse.by_subspace_iteration(&shapes).unwrap();
            let (dense, dense_shapes) = inverse.by_dense_solve().unwrap();
            assert_eq!(fast.len(), dense.len());
            assert!(fast.len() >= 3, "{} low modes", fast.len());
            for j in 0..fast.len() {
                let rel = fast[j] / dense[j] - 1.0;
                let rounding = 64.0 * f64::EPSILON * dense[j] / dense[0];
                assert!(
                    rel.abs() < rounding,
                    "mode {j}: λ {} vs {} ({rel:e})",
                    fast[j],
                    dense[j]
                );
                let (a, b) = (fast_shapes.column(j), dense_shapes.column(j));
                let sign = a.dot(&b).signum();
                let diff = (a - b * sign).amax() / b.amax();
                assert!(diff < 1e-6, "mode {j}: shapes differ by {diff:e}");
            }
        }
    }
}

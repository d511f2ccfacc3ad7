//! The direct problem's mode shapes by inverse iteration on the banded pencil (docs/MODEL.md,
//! section Eigen analysis), given its eigenvalues.
//!
//! For each eigenvalue λ̂ (from the QR iteration on A = L⁻¹KL⁻ᵀ, without vectors), K − λ̂M is
//! factored within the band and x ← (K − λ̂M)⁻¹ M x repeated from a fixed start: every step
//! multiplies the wanted mode's component by 1/|λ − λ̂|, huge since λ̂ is within rounding of
//! λ, against 1/|λₖ − λ̂| for the others. Two or three steps give the shape to the accuracy of
//! λ̂, as the dense QR's vectors are, at O(n w²) per mode instead of O(n²).
//!
//! Shapes of eigenvalues closer than [`CLUSTER_GAP`]·max|λ| are not orthogonal by themselves to
//! the precision wanted (each carries rounding of about ε·max|λ| / gap along the others), so within
//! such a cluster each iterate is M-orthogonalised against the cluster's shapes found before
//! (modified Gram–Schmidt), as LAPACK's `dstein` does, and coinciding shifts are separated.

use nalgebra::DMatrix;

use super::band_lu::{BandLu, SymmetricBand};

/// Consecutive eigenvalues closer than this times max|λ| form a cluster whose shapes are
/// M-orthogonalised against each other. The bound on what two shapes outside one lose,
/// ε / CLUSTER_GAP, is pessimistic: measured on Model II (r = 20), it was 2e-9 with no
/// orthogonalisation and 2e-13 with this gap, against 1e-14 for the dense QR's shapes.
pub(crate) const CLUSTER_GAP: f64 = 1e-9;
/// The same for the shapes that only start the inverse problem's subspace iteration (which
/// makes them M-orthonormal itself): only near-coincident eigenvalues, whose shapes inverse
/// iteration would otherwise find twice.
const START_CLUSTER_GAP: f64 = 1e-12;
/// Inverse iteration steps at most before the shape is given up (the dense solve then takes
/// over).
const MAX_STEPS: usize = 8;
/// A step is converged when the iterate grows by at least 1 / (this·max|λ|) in the M-norm: the
/// residual of the iterate before it, ‖(K − λ̂M) x‖ in the M⁻¹-norm, is then below
/// this·max|λ|. One more step follows, to drive it to rounding.
const CONVERGED: f64 = 1e-10;

/// Mass-normalised shapes of K φ = λ M φ for the ascending eigenvalues `values`, column j for
/// `values[j]`; None when a shape does not converge or floating point fails. The shapes before
/// `first_kept` are only wanted as starts of the inverse problem's iteration: they are
/// orthogonalised only against near-coincident neighbours ([`START_CLUSTER_GAP`]).
pub(crate) fn shapes(
    k: &SymmetricBand,
    m: &SymmetricBand,
    values: &[f64],
    first_kept: usize,
) -> Option<DMatrix<f64>> {
    let n = k.order();
    // The LU's rounding is about ε‖K − λ̂M‖ entry by entry, but the masses of a short stiff
    // element and of a long soft one differ by decades: unscaled, that rounding would be
    // far more than ε·λmax for a mode living where the masses are small. With D = diag(M)^-½,
    // D M D has a unit diagonal and D K D's norm is about λmax, so the rounding is ε·λmax in
    // the pencil's own measure, as the QR's is. The shapes are D times the scaled pencil's.
    let d: Vec<f64> = (0..n).map(|i| 1.0 / m.diagonal(i).sqrt()).collect();
    if !d.iter().all(|x| x.is_finite()) {
        return None;
    }
    let (k, m) = (&k.scaled(&d), &m.scaled(&d));
    // The scale of the QR's rounding (ε·max|λ|), in which gaps and residuals are measured.
    let scale = values.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    // Shifts within a cluster closer than this are separated, so their factors differ.
    let separation = 16.0 * f64::EPSILON * scale;
    let mut shapes = DMatrix::zeros(n, values.len());
    // M φ for the current cluster's shapes, one after another, for the Gram–Schmidt products.
    let mut cluster_m: Vec<f64> = Vec::new();
    let mut cluster_start = 0;
    let mut previous_shift = f64::NEG_INFINITY;
    // x is the M-normalised iterate and mx = M x throughout; y the next iterate.
    let (mut x, mut mx, mut y) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for (j, &value) in values.iter().enumerate() {
        let gap = if j < first_kept {
            START_CLUSTER_GAP
        } else {
            CLUSTER_GAP
        };
        if j == 0 || j == first_kept || value - values[j - 1] >= gap * scale {
            cluster_start = j;
            cluster_m.clear();
        }
        let mut shift = value;
        if j > cluster_start && shift - previous_shift < separation {
            shift = previous_shift + separation;
        }
        previous_shift = shift;
        let lu = BandLu::shifted(k, m, shift);
        start_vector(&mut x, j);
        m.product(&x, &mut mx);
        normalise(&mut x, &mut mx)?;
        // Set once the growth shows convergence; one step more then follows.
        let mut converged = false;
        let mut finished = false;
        for _ in 0..MAX_STEPS {
            y.copy_from_slice(&mx);
            lu.solve(&mut y);
            for (c, m_phi) in cluster_m.chunks_exact(n).enumerate() {
                let along = dot(m_phi, &y);
                let phi = shapes.column(cluster_start + c);
                for (yi, p) in y.iter_mut().zip(phi.iter()) {
                    *yi -= along * p;
                }
            }
            std::mem::swap(&mut x, &mut y);
            m.product(&x, &mut mx);
            // The growth ‖y‖_M / ‖x‖_M, x being M-normalised.
            let growth = normalise(&mut x, &mut mx)?;
            if converged {
                finished = true;
                break;
            }
            converged = growth * CONVERGED * scale >= 1.0;
        }
        if !finished {
            return None;
        }
        shapes.column_mut(j).copy_from_slice(&x);
        cluster_m.extend_from_slice(&mx);
    }
    for (mut row, di) in shapes.row_iter_mut().zip(&d) {
        row *= *di;
    }
    Some(shapes)
}

/// A start with a component along every mode in general: entries from a fixed pseudo-random
/// sequence (so runs repeat), different for each mode so a cluster's starts differ.
fn start_vector(x: &mut [f64], mode: usize) {
    let mut state = 0x9E37_79B9_7F4A_7C15u64 ^ (mode as u64).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    for xi in x.iter_mut() {
        // xorshift64*: uniform in [−1, 1).
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        let r = state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        *xi = r as f64 / (1u64 << 52) as f64 - 1.0;
    }
}

/// x ← x / ‖x‖_M and mx ← mx / ‖x‖_M for mx = M x; ‖x‖_M, or None when it is not positive
/// and finite.
fn normalise(x: &mut [f64], mx: &mut [f64]) -> Option<f64> {
    let norm = dot(x, mx).sqrt();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    let inverse = 1.0 / norm;
    x.iter_mut().for_each(|v| *v *= inverse);
    mx.iter_mut().for_each(|v| *v *= inverse);
    Some(norm)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::band::{bandwidth, BandCholesky};
    use crate::modes::{ascending_eigen, ascending_eigenvalues};
    use crate::{Beam, Mesh, Parameters};
    use nalgebra::DVector;

    /// What a set of modes of K φ = λ M φ misses, relative to max|λ|: the largest entry of
    /// ΦᵀMΦ − I, of ΦᵀKΦ − diag λ, and of the residuals ‖Kφ − λMφ‖∞ / ‖Mφ‖∞.
    fn defects(k: &DMatrix<f64>, m: &DMatrix<f64>, values: &[f64], phi: &DMatrix<f64>) -> [f64; 3] {
        let n = values.len();
        let top = values.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        let lambda = DMatrix::from_diagonal(&DVector::from_column_slice(values));
        let gram = phi.transpose() * m * phi - DMatrix::identity(n, n);
        let stiff = (phi.transpose() * k * phi - &lambda).amax() / top;
        let (kp, mp) = (k * phi, m * phi);
        let residual = (0..n)
            .map(|j| (kp.column(j) - mp.column(j) * values[j]).amax() / mp.column(j).amax())
            .fold(0.0, f64::max)
            / top;
        [gram.amax(), stiff, residual]
    }

    /// The direct problem of a beam: K, M, their band, the dense QR's eigenvalues and shapes.
    fn dense(
        k: &DMatrix<f64>,
        m: &DMatrix<f64>,
    ) -> (usize, DVector<f64>, DMatrix<f64>, DMatrix<f64>) {
        let width = bandwidth(k).max(bandwidth(m));
        let l = BandCholesky::new(m, width).unwrap();
        let a = l.congruence(k);
        let (values, y) = ascending_eigen(a.clone()).unwrap();
        (width, values, l.solve_upper_matrix(&y), a)
    }

    /// Model II refined ×1, ×5 and ×20 (44 to 880 DOFs), whose eigenvalues span 12 decades:
    /// faer's values-only QR against nalgebra's QR with vectors (a second implementation), and
    /// the shapes by inverse iteration against the dense QR's, relative to λmax: M-orthonormal
    /// to 1e-10 (the dense QR: 1e-14; with no orthogonalisation of clusters, 2e-9 at r = 20),
    /// K-orthogonal and with residuals ‖Kφ − λMφ‖ to 1e-13 (the dense QR's: up to 1.4e-13).
    #[test]
    fn shapes_match_the_dense_qr_on_model_ii() {
        for r in [1, 5, 20] {
            let p = Parameters {
                mesh_refinement: r,
                ..Parameters::model_ii()
            };
            let beam = Beam::assemble(&Mesh::from_parameters(&p).unwrap(), 0.0, 0.0);
            let (k, m) = (&beam.stiffness, &beam.mass);
            let (width, values, dense_shapes, a) = dense(k, m);
            let fast = ascending_eigenvalues(&a).unwrap();
            let top = values[values.len() - 1];
            let value_error = (&fast - &values).amax() / top;
            let (kb, mb) = (SymmetricBand::new(k, width), SymmetricBand::new(m, width));
            let shapes = shapes(&kb, &mb, fast.as_slice(), 0).unwrap();
            let [gram, stiff, residual] = defects(k, m, fast.as_slice(), &shapes);
            let [_, _, dense_residual] = defects(k, m, values.as_slice(), &dense_shapes);
            eprintln!(
                "r = {r}: λ {value_error:.1e}, ΦᵀMΦ − I {gram:.1e}, ΦᵀKΦ − Λ {stiff:.1e}, \
                 residual {residual:.1e} (dense QR {dense_residual:.1e})"
            );
            assert!(
                value_error < 1e-14,
                "r = {r}: λ differ by {value_error:e} λmax"
            );
            assert!(gram < 1e-10, "r = {r}: ΦᵀMΦ − I up to {gram:e}");
            assert!(stiff < 1e-13, "r = {r}: ΦᵀKΦ − Λ up to {stiff:e} λmax");
            assert!(residual < 1e-13, "r = {r}: residual {residual:e} λmax");
            // The whole analysis against the dense solution of both problems (QR on A above
            // the split, QR on B = R⁻¹MR⁻ᵀ below): the low modes to B's rounding, ε λ/λ₁
            // each (λ₁ to 1e-14 relative), the rest to A's, ε λmax.
            let modes = crate::Modes::try_solve(k, m).unwrap();
            let factor = BandCholesky::new(k, width).unwrap();
            let inverse = crate::inverse::Inverse {
                factor: &factor,
                mass: m,
                width,
                direct: &values,
            };
            let (low_values, _) = inverse.by_dense_solve().unwrap();
            // Each low λ's error over its rounding, 64 ε λ/λ₁.
            let low_error = low_values
                .iter()
                .zip(modes.eigenvalues.iter())
                .map(|(want, got)| {
                    (got / want - 1.0).abs() / (64.0 * f64::EPSILON * want / low_values[0])
                })
                .fold(0.0, f64::max);
            let first_error = (modes.eigenvalues[0] / low_values[0] - 1.0).abs();
            let high_error = (low_values.len()..values.len())
                .map(|j| (modes.eigenvalues[j] - values[j]).abs() / top)
                .fold(0.0, f64::max);
            let [gram, _, _] = defects(k, m, modes.eigenvalues.as_slice(), &modes.shapes);
            eprintln!(
                "r = {r}: λ₁ to {first_error:.1e}, {} low modes to {low_error:.2} of their \
                 rounding, the rest to {high_error:.1e} λmax, ΦᵀMΦ − I {gram:.1e}",
                low_values.len()
            );
            assert!(first_error < 1e-14, "r = {r}: λ₁ off by {first_error:e}");
            assert!(
                low_error < 1.0,
                "r = {r}: a low λ off by {low_error} of its rounding"
            );
            assert!(
                high_error < 1e-14,
                "r = {r}: high λ off by {high_error:e} λmax"
            );
            assert!(gram < 1e-10, "r = {r}: ΦᵀMΦ − I up to {gram:e}");
        }
    }

    /// An indefinite stiffness, as beyond divergence at a hub speed: K − σM with σ between
    /// Model II's (r = 5) third and fourth λ. There is no inverse problem, every shape comes
    /// from the inverse iteration (the LU pivots across the sign change), and the analysis
    /// must give the resting eigenvalues shifted by −σ, as nalgebra's dense QR does.
    #[test]
    fn an_indefinite_stiffness_is_solved_on_the_band() {
        let p = Parameters {
            mesh_refinement: 5,
            ..Parameters::model_ii()
        };
        let beam = Beam::assemble(&Mesh::from_parameters(&p).unwrap(), 0.0, 0.0);
        let (k, m) = (&beam.stiffness, &beam.mass);
        let (_, values, _, _) = dense(k, m);
        let sigma = 0.5 * (values[2] + values[3]);
        let shifted = k - m * sigma;
        let (_, want, _, _) = dense(&shifted, m);
        let modes = crate::Modes::try_solve(&shifted, m).unwrap();
        let top = want.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        let error = (&modes.eigenvalues - &want).amax() / top;
        let [gram, stiff, residual] =
            defects(&shifted, m, modes.eigenvalues.as_slice(), &modes.shapes);
        eprintln!(
            "indefinite: λ {error:.1e} λmax, ΦᵀMΦ − I {gram:.1e}, ΦᵀKΦ − Λ {stiff:.1e}, \
             residual {residual:.1e}"
        );
        assert_eq!(modes.eigenvalues.iter().filter(|&&l| l < 0.0).count(), 3);
        assert!(error < 1e-14, "λ off by {error:e} λmax");
        assert!(gram < 1e-10, "ΦᵀMΦ − I up to {gram:e}");
        assert!(stiff < 1e-13 && residual < 1e-13, "{stiff:e}, {residual:e}");
    }

    /// Two identical cantilevers side by side, coupled by a spring of stiffness `coupling`
    /// between the first one's tip and the second one's first node: every eigenvalue comes
    /// twice (coupling 0) or as a pair split by far less than the cluster gap. Each pair's
    /// shapes come from one eigenspace, so only the Gram–Schmidt within the cluster keeps them
    /// apart: without it both converge to the same vector.
    fn twin_cantilevers(coupling: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let section = crate::params::Section {
            length: 1.0,
            youngs_modulus: 7e10,
            area: 7e-5,
            area_moment: 8e-9,
            density: 2700.0,
        };
        let mesh = Mesh::build(&[crate::mesh::Segment::of(&section, 1.0, 40)], None, 1).unwrap();
        let beam = Beam::assemble(&mesh, 0.0, 0.0);
        let half = beam.dof_count();
        let (mut k, mut m) = (
            DMatrix::zeros(2 * half, 2 * half),
            DMatrix::zeros(2 * half, 2 * half),
        );
        for (big, small) in [(&mut k, &beam.stiffness), (&mut m, &beam.mass)] {
            big.view_mut((0, 0), (half, half)).copy_from(small);
            big.view_mut((half, half), (half, half)).copy_from(small);
        }
        // The tip's deflection is DOF half − 2, the second beam's first deflection DOF half.
        let (a, b) = (half - 2, half);
        k[(a, a)] += coupling;
        k[(b, b)] += coupling;
        k[(a, b)] -= coupling;
        k[(b, a)] -= coupling;
        (k, m)
    }

    /// The twin cantilevers, uncoupled and coupled at 1e-12 of an element's EI/l³: the shapes
    /// M-orthonormal to 1e-11, with residuals to 1e-13 λmax, and the eigenvalues as nalgebra's
    /// dense QR finds them.
    #[test]
    fn a_cluster_of_close_eigenvalues_gets_orthogonal_shapes() {
        for coupling in [0.0, 1e-12 * 7e10 * 8e-9 * 40f64.powi(3)] {
            let (k, m) = twin_cantilevers(coupling);
            let (width, values, _, a) = dense(&k, &m);
            assert!(width <= 3);
            let fast = ascending_eigenvalues(&a).unwrap();
            let top = values[values.len() - 1];
            // The pairs are within the cluster gap: the test exercises the orthogonalisation.
            let closest = fast
                .as_slice()
                .windows(2)
                .map(|p| p[1] - p[0])
                .fold(f64::MAX, f64::min);
            assert!(closest < CLUSTER_GAP * top, "closest pair {closest:e}");
            let (kb, mb) = (SymmetricBand::new(&k, width), SymmetricBand::new(&m, width));
            let shapes = shapes(&kb, &mb, fast.as_slice(), 0).unwrap();
            let [gram, stiff, residual] = defects(&k, &m, fast.as_slice(), &shapes);
            eprintln!(
                "coupling {coupling:e}: closest pair {:.1e} λmax, ΦᵀMΦ − I {gram:.1e}, \
                 ΦᵀKΦ − Λ {stiff:.1e}, residual {residual:.1e}",
                closest / top
            );
            assert!((&fast - &values).amax() < 1e-14 * top);
            assert!(
                gram < 1e-11,
                "coupling {coupling:e}: ΦᵀMΦ − I up to {gram:e}"
            );
            assert!(
                stiff < 1e-13,
                "coupling {coupling:e}: ΦᵀKΦ − Λ {stiff:e} λmax"
            );
            assert!(
                residual < 1e-13,
                "coupling {coupling:e}: residual {residual:e} λmax"
            );
        }
    }
}

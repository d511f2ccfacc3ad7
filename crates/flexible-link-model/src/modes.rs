//! Eigen analysis: natural frequencies and mass-normalised mode shapes of K φ = ω² M φ.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use super::assembly::Beam;
use super::band::{banded_product, bandwidth, BandCholesky};
use super::band_lu::SymmetricBand;
use super::inverse::Inverse;
use super::inverse_iteration;
use super::mesh::Mesh;

/// Modes, lowest first. `shapes` columns are mass-normalised: Φᵀ M Φ = I, Φᵀ K Φ = diag(ω²).
#[derive(Clone, Debug)]
pub struct Modes {
    /// ω² [rad²/s²]; negative for a mode the rotation has made divergent.
    pub eigenvalues: DVector<f64>,
    /// f = √ω² / 2π [Hz], 0 for a divergent mode.
    pub frequencies_hz: Vec<f64>,
    /// Φ: column i is mode i over the free DOFs.
    pub shapes: DMatrix<f64>,
}

impl Modes {
    /// Solves K φ = λ M φ for symmetric K and positive definite M (by Cholesky of M).
    pub fn solve(stiffness: &DMatrix<f64>, mass: &DMatrix<f64>) -> Modes {
        Modes::try_solve(stiffness, mass)
            .expect("finite matrices with a positive definite mass matrix")
    }

    /// As [`Modes::solve`], or None when floating point cannot do it: matrices with
    /// non-finite entries, a mass matrix whose Cholesky factorisation fails, or an eigen
    /// problem that overflows (parameters that pass validation one by one, such as a link of
    /// 1e-300 m, can make any of these). The QR iterations are bounded, so this never hangs.
    ///
    /// Two symmetric eigen problems share the work (docs/MODEL.md, section Eigen analysis).
    /// QR on A = L⁻¹ K L⁻ᵀ (M = L Lᵀ) finds each λ to an absolute error of about ε·λmax: the
    /// high modes to full relative precision, the low ones not when a very stiff element sits
    /// beside soft ones. When K is positive definite, the inverse problem B = R⁻¹ M R⁻ᵀ
    /// (K = R Rᵀ), whose eigenvalues are 1/λ, gives each 1/λ to about ε/λ₁: the low modes to
    /// full relative precision. Each mode is taken from the problem that resolves it better;
    /// the two errors are equal at λ = √(λ₁ λmax). Only the modes below that split are taken
    /// from B, so they are found by subspace iteration on K⁻¹M from the direct problem's
    /// shapes (banded solves, B never formed), with the dense QR on B as the fallback should
    /// the iteration not settle. Both factors are banded (K and M couple neighbouring nodes
    /// only), and so is the direct problem's pencil: QR on A finds the eigenvalues alone, and
    /// the shapes come from inverse iteration on K − λ̂M within the band, O(n w²) per mode
    /// (dense QR with vectors for a small or wide-band matrix, or should it not converge).
    /// [`Modes::at_rest`] and [`Modes::at_speed`] go further: they replace the low modes'
    /// eigenvalues by Rayleigh quotients with element-wise energies.
    pub fn try_solve(stiffness: &DMatrix<f64>, mass: &DMatrix<f64>) -> Option<Modes> {
        Modes::solve_split(stiffness, mass).map(|(modes, _)| modes)
    }

    /// As [`Modes::try_solve`], and how many of the lowest modes came from the inverse problem.
    fn solve_split(stiffness: &DMatrix<f64>, mass: &DMatrix<f64>) -> Option<(Modes, usize)> {
        if !(finite(stiffness) && finite(mass)) {
            return None;
        }
        // Both factors keep the matrices' band, so every solve below is O(n) per vector.
        let width = bandwidth(stiffness).max(bandwidth(mass));
        let mass_factor = BandCholesky::new(mass, width)?;
        // A = L⁻¹ K L⁻ᵀ, symmetric; its eigenvectors y give φ = L⁻ᵀ y.
        let a = mass_factor.congruence(stiffness);
        if !finite(&a) {
            return None;
        }
        let stiffness_factor = BandCholesky::new(stiffness, width);
        let n = stiffness.nrows();
        // The banded path does O(n w²) per mode; a wide band (a hub row coupling every DOF) or
        // a small matrix is solved densely.
        let narrow = 16 * width * width <= n;
        let values = if narrow {
            ascending_eigenvalues(&a)
        } else {
            None
        };
        // The direct shapes below half the split estimated from the direct λ₁ will be
        // replaced by the inverse problem's: they need no orthogonalisation of their own.
        let first_kept = match (&stiffness_factor, &values) {
            (Some(_), Some(v)) => {
                let split = 0.5 * (v[0].max(0.0) * v[v.len() - 1]).sqrt();
                v.iter().take_while(|&&l| l <= split).count()
            }
            _ => 0,
        };
        let (k_band, m_band) = (
            SymmetricBand::new(stiffness, width),
            SymmetricBand::new(mass, width),
        );
        let fast = values.as_ref().and_then(|v| {
            inverse_iteration::shapes(&k_band, &m_band, v.as_slice(), first_kept)
                .map(|shapes| (v.clone(), shapes))
        });
        // Below this index the shapes have not been orthogonalised as kept ones are.
        let mut unorthogonalised = 0;
        let (mut eigenvalues, mut shapes) = match fast {
            Some(found) => {
                unorthogonalised = first_kept;
                found
            }
            None => dense_modes(a, &mass_factor)?,
        };
        let mut low = 0;
        if let Some(stiffness_factor) = &stiffness_factor {
            let inverse = Inverse {
                factor: stiffness_factor,
                mass,
                width,
                direct: &eigenvalues,
            };
            let found = inverse
                .by_subspace_iteration(&shapes)
                .or_else(|| inverse.by_dense_solve());
            if let Some((values, low_shapes)) = found {
                low = values.len();
                if low < unorthogonalised {
                    // The split fell lower than estimated (a direct λ₁ far too high): the
                    // shapes from `low` on are kept, so they are found again, orthogonalised
                    // (should that fail, they stay as found: accurate, a little less
                    // orthogonal).
                    if let Some(again) =
                        inverse_iteration::shapes(&k_band, &m_band, eigenvalues.as_slice(), low)
                    {
                        shapes = again;
                    }
                }
                for (j, value) in values.into_iter().enumerate() {
                    eigenvalues[j] = value;
                    shapes.set_column(j, &low_shapes.column(j));
                }
                orthogonalise_against_low(&mut shapes, &eigenvalues, mass, width, low);
            }
        }
        if !(finite(&shapes) && eigenvalues.iter().all(|x| x.is_finite())) {
            return None;
        }
        // A sign convention, so shapes do not flip between runs: the largest entry positive.
        for mut col in shapes.column_iter_mut() {
            let imax = col.iamax();
            if col[imax] < 0.0 {
                col.neg_mut();
            }
        }
        let frequencies_hz = eigenvalues.iter().map(|&l| frequency_hz(l)).collect();
        let modes = Modes {
            eigenvalues,
            frequencies_hz,
            shapes,
        };
        Some((modes, low))
    }

    /// Solves the beam's problem with stiffness `stiffness` (K at rest, or at a hub speed), then
    /// replaces the eigenvalues of the inverse problem's modes by their Rayleigh quotients,
    /// with the elastic energy summed element by element ([`elastic_energy`]).
    fn solve_beam(
        beam: &Beam,
        stiffness: &DMatrix<f64>,
        motor_speed: f64,
        stiffening: bool,
    ) -> Option<Modes> {
        let (mut modes, low) = Modes::solve_split(stiffness, &beam.mass)?;
        let speed2 = motor_speed * motor_speed;
        for j in 0..low {
            let phi = modes.shapes.column(j);
            let mass = banded_form(&beam.mass, phi.as_slice());
            let mut energy = elastic_energy(&beam.mesh, phi.as_slice()) - speed2 * mass;
            if stiffening {
                energy += speed2 * banded_form(&beam.geometric_stiffness, phi.as_slice());
            }
            let lambda = energy / mass;
            if !lambda.is_finite() {
                return None;
            }
            modes.eigenvalues[j] = lambda;
            modes.frequencies_hz[j] = frequency_hz(lambda);
        }
        Some(modes)
    }

    /// Modes of the beam at rest (K φ = λ M φ); panics where [`Modes::try_at_rest`] is None.
    pub fn at_rest(beam: &Beam) -> Modes {
        Modes::try_at_rest(beam).expect("finite matrices with a positive definite mass matrix")
    }

    /// Modes of the beam at rest, or None as for [`Modes::try_solve`].
    pub fn try_at_rest(beam: &Beam) -> Option<Modes> {
        Modes::solve_beam(beam, &beam.stiffness, 0.0, false)
    }

    /// Modes about a steady hub speed θ̇: stiffness K − θ̇²M (+ θ̇²K_G with stiffening).
    pub fn at_speed(beam: &Beam, motor_speed: f64, stiffening: bool) -> Modes {
        Modes::try_at_speed(beam, motor_speed, stiffening)
            .expect("finite matrices with a positive definite mass matrix")
    }

    /// As [`Modes::at_speed`], or None as for [`Modes::try_solve`].
    pub fn try_at_speed(beam: &Beam, motor_speed: f64, stiffening: bool) -> Option<Modes> {
        let stiffness = beam.stiffness_at_speed(motor_speed, stiffening);
        Modes::solve_beam(beam, &stiffness, motor_speed, stiffening)
    }

    /// Number of modes.
    pub fn count(&self) -> usize {
        self.eigenvalues.len()
    }
}

/// f = √λ / 2π [Hz], 0 for a divergent mode (λ < 0).
fn frequency_hz(lambda: f64) -> f64 {
    lambda.max(0.0).sqrt() / (2.0 * std::f64::consts::PI)
}

/// φᵀ K φ of the beam at rest, summed element by element as EI·l·(m² + d²/3) with m and d the
/// mean and half the difference of the element's end curvatures. Every term is non-negative, so
/// the sum has a small relative error; the assembled K would instead cancel entries as large as
/// the stiffest element's EI/l³ against each other.
pub fn elastic_energy(mesh: &Mesh, phi: &[f64]) -> f64 {
    mesh.elements()
        .iter()
        .enumerate()
        .map(|(e, el)| {
            let [v1, p1, v2, p2] = mesh.element_dofs(e).map(|d| d.map_or(0.0, |i| phi[i]));
            let l = el.length;
            let mean = (p2 - p1) / l;
            let half_difference = 3.0 * ((p1 + p2) - 2.0 * (v2 - v1) / l) / l;
            el.bending_stiffness * l * (mean * mean + half_difference * half_difference / 3.0)
        })
        .sum()
}

/// xᵀ A x for a matrix with bandwidth 3, the beam's (two DOFs per node, elements joining
/// neighbouring nodes): O(n) instead of O(n²).
fn banded_form(a: &DMatrix<f64>, x: &[f64]) -> f64 {
    let n = x.len();
    (0..n)
        .map(|i| {
            let row: f64 = (i.saturating_sub(3)..(i + 4).min(n))
                .map(|j| a[(i, j)] * x[j])
                .sum();
            row * x[i]
        })
        .sum()
}

/// How far above the inverse problem's modes [`orthogonalise_against_low`] reaches, as a factor
/// on λ.
const NEAR_LOW: f64 = 16.0;

/// Φ_D ← Φ_D − Φ_L (Φ_Lᵀ M Φ_D) for the direct problem's shapes Φ_D (columns `low..`) and
/// the inverse problem's Φ_L (columns `..low`). A direct shape just above the split carries
/// rounding of about ε·λmax / (λ − λ_L) along the low modes, which are accurate to their
/// own rounding: this M-orthogonalises the two sets to the low modes' precision.
fn orthogonalise_against_low(
    shapes: &mut DMatrix<f64>,
    eigenvalues: &DVector<f64>,
    mass: &DMatrix<f64>,
    width: usize,
    low: usize,
) {
    let n = shapes.ncols();
    if low == 0 || low == n {
        return;
    }
    // Only the shapes up to NEAR_LOW times the highest low λ: the rounding decays with the
    // distance, and beyond them measured overlaps were at the direct shapes' own level.
    let top = NEAR_LOW * eigenvalues[low - 1].max(0.0);
    let count = eigenvalues
        .iter()
        .skip(low)
        .take_while(|&&l| l <= top)
        .count();
    if count == 0 {
        return;
    }
    let low_shapes = shapes.columns(0, low).into_owned();
    let m_low = banded_product(mass, width, &low_shapes);
    let overlap = m_low.transpose() * shapes.columns(low, count);
    let mut direct = shapes.columns_mut(low, count);
    direct.gemm(-1.0, &low_shapes, &overlap, 1.0);
}

/// The direct problem's eigenvalues and shapes from the dense QR on A, for when inverse
/// iteration does not converge.
fn dense_modes(
    a: DMatrix<f64>,
    mass_factor: &BandCholesky,
) -> Option<(DVector<f64>, DMatrix<f64>)> {
    let (values, y) = ascending_eigen(a)?;
    Some((values, mass_factor.solve_upper_matrix(&y)))
}

/// Eigenvalues of a symmetric matrix in ascending order, without eigenvectors: Householder
/// reduction to tridiagonal form and implicit QR on it (faer; its values-only path never uses
/// divide and conquer), each λ to about ε·max|λ| as with the vectors; None when the QR does
/// not converge.
pub(crate) fn ascending_eigenvalues(a: &DMatrix<f64>) -> Option<DVector<f64>> {
    let n = a.nrows();
    let view = faer::MatRef::from_column_major_slice(a.as_slice(), n, n);
    let mut values = view.self_adjoint_eigenvalues(faer::Side::Lower).ok()?;
    values.sort_by(f64::total_cmp);
    Some(DVector::from_vec(values))
}

/// As [`ascending_eigen`], by faer: Householder tridiagonalisation and implicit QR with the
/// rotations accumulated, 1.4 times quicker than nalgebra's on the subspace iteration's
/// 171 × 171 problems (Model II, r = 20).
/// Divide and conquer, faer's default above 128 rows, is turned off: its eigenpairs on the
/// direct problem's A had residuals of 3.5e-8·λmax, where QR's are about 1e-15·λmax.
pub(crate) fn ascending_eigen_qr(a: &DMatrix<f64>) -> Option<(DVector<f64>, DMatrix<f64>)> {
    use faer::dyn_stack::{MemBuffer, MemStack};
    use faer::linalg::evd::{self_adjoint_evd, self_adjoint_evd_scratch, ComputeEigenvectors};
    let n = a.nrows();
    let mut params: faer::Spec<faer::linalg::evd::SelfAdjointEvdParams, f64> = Default::default();
    params.recursion_threshold = usize::MAX;
    let mut values = faer::diag::Diag::<f64>::zeros(n);
    let mut vectors = faer::Mat::<f64>::zeros(n, n);
    let mut buffer = MemBuffer::new(self_adjoint_evd_scratch::<f64>(
        n,
        ComputeEigenvectors::Yes,
        faer::Par::Seq,
        params,
    ));
    self_adjoint_evd(
        faer::MatRef::from_column_major_slice(a.as_slice(), n, n),
        values.as_mut(),
        Some(vectors.as_mut()),
        faer::Par::Seq,
        MemStack::new(&mut buffer),
        params,
    )
    .ok()?;
    // faer returns them ascending already.
    let values = DVector::from_fn(n, |i, _| values[i]);
    let vectors = DMatrix::from_fn(n, n, |i, j| vectors[(i, j)]);
    Some((values, vectors))
}

pub(crate) fn finite(m: &DMatrix<f64>) -> bool {
    m.iter().all(|x| x.is_finite())
}

/// Eigenvalues of a symmetric matrix in ascending order, with their eigenvectors as columns.
pub(crate) fn ascending_eigen(a: DMatrix<f64>) -> Option<(DVector<f64>, DMatrix<f64>)> {
    // nalgebra's SymmetricEigen::new is try_new(a, default epsilon, no iteration limit).
    let n = a.nrows();
    let eig = SymmetricEigen::try_new(a, f64::EPSILON, 1000 * n.max(1))?;
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let values = DVector::from_iterator(n, order.iter().map(|&i| eig.eigenvalues[i]));
    let vectors = eig.eigenvectors.select_columns(&order);
    Some((values, vectors))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Segment;

    /// The element-wise energy and the banded form against plain products with the assembled
    /// matrices, on a vector with every DOF non-zero and a mesh of unequal elements.
    #[test]
    fn element_energy_and_banded_form_match_the_assembled_matrices() {
        let segments = [
            Segment {
                length: 0.04,
                bending_stiffness: 50.0,
                mass_per_length: 0.8,
                elements: 2,
            },
            Segment {
                length: 0.35,
                bending_stiffness: 0.2,
                mass_per_length: 0.05,
                elements: 5,
            },
        ];
        let beam = Beam::assemble(&Mesh::build(&segments, None, 1).unwrap(), 0.0, 0.0);
        let n = beam.dof_count();
        let x = DVector::from_fn(n, |i, _| {
            ((i * 7 % 5) as f64 - 1.7) * (1.0 + 0.1 * i as f64)
        });
        let full = |a: &DMatrix<f64>| (x.transpose() * a * &x)[0];
        let k = full(&beam.stiffness);
        assert!((elastic_energy(&beam.mesh, x.as_slice()) - k).abs() < 1e-12 * k.abs());
        for a in [&beam.mass, &beam.geometric_stiffness, &beam.stiffness] {
            let want = full(a);
            assert!((banded_form(a, x.as_slice()) - want).abs() < 1e-12 * want.abs());
        }
    }
}

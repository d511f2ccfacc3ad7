//! Eigen analysis: natural frequencies and mass-normalised mode shapes of K φ = ω² M φ.

use nalgebra::{DMatrix, DVector, SymmetricEigen};

use super::assembly::Beam;

/// Modes, lowest first. `shapes` columns are mass-normalised: Φᵀ M Φ = I, Φᵀ K Φ = diag(ω²).
#[derive(Clone, Debug)]
pub struct Modes {
    /// ω² [rad²/s²]; negative for a mode the rotation has made divergent.
    pub eigenvalues: DVector<f64>,
    /// f = √ω² / 2π [Hz], 0 for a divergent mode.
    pub frequencies_hz: Vec<f64>,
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
    /// 1e-300 m, can make any of these). The QR iteration is bounded, so this never hangs.
    pub fn try_solve(stiffness: &DMatrix<f64>, mass: &DMatrix<f64>) -> Option<Modes> {
        let finite = |m: &DMatrix<f64>| m.iter().all(|x| x.is_finite());
        if !(finite(stiffness) && finite(mass)) {
            return None;
        }
        let chol = mass.clone().cholesky()?;
        let l = chol.l();
        // A = L⁻¹ K L⁻ᵀ, symmetric; its eigenvectors y give φ = L⁻ᵀ y.
        let y = l.solve_lower_triangular(stiffness)?;
        let a = l.solve_lower_triangular(&y.transpose())?;
        let a = (&a + a.transpose()) * 0.5;
        if !finite(&a) {
            return None;
        }
        // nalgebra's SymmetricEigen::new is try_new(a, default epsilon, no iteration limit).
        let n = a.nrows();
        let eig = SymmetricEigen::try_new(a, f64::EPSILON, 1000 * n.max(1))?;
        let mut order: Vec<usize> = (0..eig.eigenvalues.len()).collect();
        order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
        let n = order.len();
        let eigenvalues = DVector::from_iterator(n, order.iter().map(|&i| eig.eigenvalues[i]));
        let y = DMatrix::from_columns(
            &order
                .iter()
                .map(|&i| eig.eigenvectors.column(i).into_owned())
                .collect::<Vec<_>>(),
        );
        let mut shapes = l.transpose().solve_upper_triangular(&y)?;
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
        let frequencies_hz = eigenvalues
            .iter()
            .map(|&l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        Some(Modes {
            eigenvalues,
            frequencies_hz,
            shapes,
        })
    }

    pub fn at_rest(beam: &Beam) -> Modes {
        Modes::solve(&beam.stiffness, &beam.mass)
    }

    pub fn try_at_rest(beam: &Beam) -> Option<Modes> {
        Modes::try_solve(&beam.stiffness, &beam.mass)
    }

    /// Modes about a steady hub speed θ̇: stiffness K − θ̇²M (+ θ̇²K_G with stiffening).
    pub fn at_speed(beam: &Beam, motor_speed: f64, stiffening: bool) -> Modes {
        Modes::try_at_speed(beam, motor_speed, stiffening)
            .expect("finite matrices with a positive definite mass matrix")
    }

    pub fn try_at_speed(beam: &Beam, motor_speed: f64, stiffening: bool) -> Option<Modes> {
        Modes::try_solve(
            &beam.stiffness_at_speed(motor_speed, stiffening),
            &beam.mass,
        )
    }

    pub fn count(&self) -> usize {
        self.eigenvalues.len()
    }
}

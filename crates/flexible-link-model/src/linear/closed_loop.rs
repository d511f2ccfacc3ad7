//! The closed loop of the discrete plant with a discrete controller: its state matrix and its
//! modes (eigenvalues, frequencies and damping ratios).

use nalgebra::{Complex, DMatrix};

use super::{eigenvalues, LinearError};

/// A discrete controller in state space: x_c⁺ = A_c x_c + B_c y, u = C_c x_c + D_c y, with y
/// the measured plant outputs and u the plant inputs it drives. A static gain has n_c = 0
/// (0 × 0 A_c, 0 × p B_c, m × 0 C_c).
#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    /// n_c × n_c.
    pub a: DMatrix<f64>,
    /// n_c × p.
    pub b: DMatrix<f64>,
    /// m × n_c.
    pub c: DMatrix<f64>,
    /// m × p.
    pub d: DMatrix<f64>,
}

impl Controller {
    /// u = k y for one input and one output.
    pub fn gain(k: f64) -> Controller {
        Controller {
            a: DMatrix::zeros(0, 0),
            b: DMatrix::zeros(0, 1),
            c: DMatrix::zeros(1, 0),
            d: DMatrix::from_element(1, 1, k),
        }
    }
}

/// One closed-loop eigenvalue z and its damping ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClosedLoopMode {
    /// The eigenvalue z of the closed loop's transition matrix.
    pub z: Complex<f64>,
    /// ζ = −ln|z| / √(ln²|z| + arg(z)²); 1 for z on the positive real axis inside the unit
    /// circle, negative for a growing mode, NaN for z = 0 (a pure delay: no damping to speak of).
    pub damping_ratio: f64,
}

/// The damping ratio of a discrete eigenvalue z (that of the continuous s = ln(z)/h).
pub fn damping_ratio(z: Complex<f64>) -> f64 {
    let (r, arg) = (z.norm().ln(), z.arg());
    -r / (r * r + arg * arg).sqrt()
}

/// The closed loop of the discrete plant x⁺ = Φ x + Γ u, y = C x (no feedthrough, as the
/// gauge's strain has none) with `controller`, and `delay` samples (0 or 1) between the
/// controller's output and the plant's input: with 0 the controller's u_k = C_c x_c + D_c y_k
/// is held over step k; with 1 it is held over step k + 1 (a master that steps the plant and
/// the controller side by side and then exchanges values). Returns every closed-loop
/// eigenvalue with its damping ratio, least damped first.
///
/// Φ is n × n, Γ n × m, C p × n; the controller maps p outputs to m inputs.
pub fn closed_loop_modes(
    phi: &DMatrix<f64>,
    gamma: &DMatrix<f64>,
    c: &DMatrix<f64>,
    controller: &Controller,
    delay: usize,
) -> Result<Vec<ClosedLoopMode>, LinearError> {
    let m = closed_loop_matrix(phi, gamma, c, controller, delay)?;
    let mut modes: Vec<ClosedLoopMode> = eigenvalues(&m)?
        .into_iter()
        .map(|z| ClosedLoopMode {
            z,
            damping_ratio: damping_ratio(z),
        })
        .collect();
    modes.sort_by(|a, b| {
        let key = |m: &ClosedLoopMode| {
            if m.damping_ratio.is_nan() {
                f64::INFINITY
            } else {
                m.damping_ratio
            }
        };
        key(a).total_cmp(&key(b))
    });
    Ok(modes)
}

/// The closed loop's transition matrix over [x; x_c] (delay 0) or [x; x_c; u] (delay 1).
pub fn closed_loop_matrix(
    phi: &DMatrix<f64>,
    gamma: &DMatrix<f64>,
    c: &DMatrix<f64>,
    k: &Controller,
    delay: usize,
) -> Result<DMatrix<f64>, LinearError> {
    let n = phi.nrows();
    let (m, p, nc) = (gamma.ncols(), c.nrows(), k.a.nrows());
    let fits = phi.is_square()
        && gamma.nrows() == n
        && c.ncols() == n
        && k.a.is_square()
        && k.b.shape() == (nc, p)
        && k.c.shape() == (m, nc)
        && k.d.shape() == (m, p);
    if !fits {
        return Err(LinearError::Shape(format!(
            "Φ {:?}, Γ {:?}, C {:?} and the controller's A {:?}, B {:?}, C {:?}, D {:?} do not \
             fit a plant of n states, m inputs, p outputs and a controller from p to m",
            phi.shape(),
            gamma.shape(),
            c.shape(),
            k.a.shape(),
            k.b.shape(),
            k.c.shape(),
            k.d.shape()
        )));
    }
    if delay > 1 {
        return Err(LinearError::Shape(format!(
            "loop delay {delay}: only 0 or 1 sample"
        )));
    }
    let size = n + nc + delay * m;
    let mut cl = DMatrix::zeros(size, size);
    let bc_c = &k.b * c;
    let dc_c = &k.d * c;
    cl.view_mut((n, n), (nc, nc)).copy_from(&k.a);
    cl.view_mut((n, 0), (nc, n)).copy_from(&bc_c);
    if delay == 0 {
        cl.view_mut((0, 0), (n, n))
            .copy_from(&(phi + gamma * &dc_c));
        cl.view_mut((0, n), (n, nc)).copy_from(&(gamma * &k.c));
    } else {
        let u = n + nc;
        cl.view_mut((0, 0), (n, n)).copy_from(phi);
        cl.view_mut((0, u), (n, m)).copy_from(gamma);
        cl.view_mut((u, 0), (m, n)).copy_from(&dc_c);
        cl.view_mut((u, n), (m, nc)).copy_from(&k.c);
    }
    Ok(cl)
}

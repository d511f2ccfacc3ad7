//! One substep's update of the coupled modes: the low block exactly, friction and mass damping
//! included, the stiff modes each by its own exact [`Propagator`].

use nalgebra::{DMatrix, DVector};

use crate::propagator::Propagator;

/// The largest λhs² of a coupled mode in the exact block: the modes a substep resolves (at
/// most half a period per substep). Their exponential is accurate to rounding; the stiff
/// modes above, which the hub hardly loads and their damping αλ overdamps, would make the
/// block's exponential stiff (its norm ~αλhs), and keep their own propagators.
const BLOCK_BOUND: f64 = std::f64::consts::PI * std::f64::consts::PI;

/// The exact update over one substep hs of the linear coupled system with its full damping
/// matrix D = diag(d) + a rᵀ in the coupled modes' block 0..low (the rigid rotation and the modes with
/// λhs² ≤ [`BLOCK_BOUND`]), and of each stiff mode k ≥ low with its own diagonal damping Dₖₖ,
/// both under a forcing f₀ + f₁τ on the modal accelerations. What D has outside the block
/// and the diagonal is carried as a forcing ([`SubstepUpdate::carried_damping`]).
#[derive(Clone, Debug)]
pub(super) struct SubstepUpdate {
    low: usize,
    /// The low block's transition over (η, η̇): e^{A hs}, A = [[0, I], [−Λ, −D]].
    phi: DMatrix<f64>,
    /// ∫₀^hs e^{A(hs−s)} E ds and ∫₀^hs e^{A(hs−s)} E s ds, E = [0; I]: the responses to a
    /// constant and to a ramp forcing of the low modes.
    gamma0: DMatrix<f64>,
    gamma1: DMatrix<f64>,
    /// The stiff modes' propagators, mode `low` first.
    props: Vec<Propagator>,
}

impl SubstepUpdate {
    /// The update over `hs` for the coupled modes' eigenvalues λ (ascending, the rigid 0
    /// first) and damping matrix D = diag(`diagonal`) + `load`·`theta_row`ᵀ.
    pub(super) fn new(
        eigenvalues: &[f64],
        diagonal: &DVector<f64>,
        load: &DVector<f64>,
        theta_row: &DVector<f64>,
        hs: f64,
    ) -> Self {
        let damping =
            |i: usize, j: usize| load[i] * theta_row[j] + if i == j { diagonal[i] } else { 0.0 };
        let l = eigenvalues
            .iter()
            .take_while(|&&lambda| lambda * hs * hs <= BLOCK_BOUND)
            .count()
            .max(1);
        // Van Loan's block matrix: the exponential of [[A, E, 0], [0, 0, I], [0, 0, 0]]·hs
        // holds e^{A hs} and the two forcing integrals in its first block row.
        let mut aug = DMatrix::zeros(4 * l, 4 * l);
        for i in 0..l {
            aug[(i, l + i)] = hs;
            aug[(l + i, i)] = -eigenvalues[i] * hs;
            for j in 0..l {
                aug[(l + i, l + j)] = -damping(i, j) * hs;
            }
            aug[(l + i, 2 * l + i)] = hs;
            aug[(2 * l + i, 3 * l + i)] = hs;
        }
        let e = aug.exp();
        let props = (l..eigenvalues.len())
            .map(|k| Propagator::new(eigenvalues[k], damping(k, k), hs))
            .collect();
        SubstepUpdate {
            low: l,
            phi: e.view((0, 0), (2 * l, 2 * l)).into_owned(),
            gamma0: e.view((0, 2 * l), (2 * l, l)).into_owned(),
            gamma1: e.view((0, 3 * l), (2 * l, l)).into_owned(),
            props,
        }
    }

    /// −(D − what the update holds)·η̇ for D = diag(d) + a rᵀ: the damping forces the update
    /// carries, those between the block and the stiff modes and among the stiff modes. Both
    /// go through θ̇ = rᵀη̇: a block mode holds the block's share of it, a stiff mode its own.
    pub(super) fn carried_damping(
        &self,
        load: &DVector<f64>,
        theta_row: &DVector<f64>,
        eta_dot: &DVector<f64>,
    ) -> DVector<f64> {
        let l = self.low;
        let speed = theta_row.dot(eta_dot);
        let block_speed = theta_row.rows(0, l).dot(&eta_dot.rows(0, l));
        DVector::from_iterator(
            eta_dot.len(),
            (0..eta_dot.len()).map(|i| {
                let held = if i < l {
                    block_speed
                } else {
                    theta_row[i] * eta_dot[i]
                };
                -load[i] * (speed - held)
            }),
        )
    }

    /// (η, η̇) after the substep from (`eta`, `eta_dot`) under the modal forcing f₀ + f₁τ.
    pub(super) fn apply(
        &self,
        eta: &DVector<f64>,
        eta_dot: &DVector<f64>,
        f0: &DVector<f64>,
        f1: &DVector<f64>,
    ) -> (DVector<f64>, DVector<f64>) {
        let (l, n) = (self.low, eta.len());
        let z = DVector::from_iterator(
            2 * l,
            eta.rows(0, l)
                .iter()
                .chain(eta_dot.rows(0, l).iter())
                .copied(),
        );
        let z1 = &self.phi * z + &self.gamma0 * f0.rows(0, l) + &self.gamma1 * f1.rows(0, l);
        let mut e = DVector::zeros(n);
        let mut ed = DVector::zeros(n);
        for i in 0..l {
            e[i] = z1[i];
            ed[i] = z1[l + i];
        }
        for (j, p) in self.props.iter().enumerate() {
            let k = l + j;
            (e[k], ed[k]) = p.apply(eta[k], eta_dot[k], f0[k], f1[k]);
        }
        (e, ed)
    }
}

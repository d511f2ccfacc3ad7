//! Assembly of the clamped beam's global matrices over the free DOFs.

use nalgebra::{DMatrix, DVector};

use super::element;
use super::mesh::Mesh;

/// The assembled beam: M δ̈ + C δ̇ + (K − θ̇²M + θ̇²K_G) δ = −θ̈ f + u, with C = αK + βM.
#[derive(Clone, Debug)]
pub struct Beam {
    /// The mesh the matrices were assembled on.
    pub mesh: Mesh,
    /// K over the free DOFs [N/m, N, N·m].
    pub stiffness: DMatrix<f64>,
    /// The consistent mass matrix M over the free DOFs [kg, kg·m, kg·m²].
    pub mass: DMatrix<f64>,
    /// f = ∫ ρS x Nᵀ dx: the load of a unit hub acceleration (enters as −θ̈ f).
    pub rotation_load: DVector<f64>,
    /// K_G per unit θ̇²: the centrifugal tension's stiffening (used only when switched on).
    pub geometric_stiffness: DMatrix<f64>,
    /// J = ∫ ρS x² dx over the whole beam (clamp part, link, patch) [kg·m²]: its rigid
    /// inertia about the motor axis (docs/MODEL.md, section Hub torque).
    pub rigid_inertia: f64,
    /// α [s].
    pub stiffness_damping: f64,
    /// β [1/s].
    pub mass_damping: f64,
}

impl Beam {
    /// Assembles K, M, f and K_G over the free DOFs of `mesh` (the root clamped), with the
    /// damping factors α [s] and β [1/s] of C = αK + βM.
    pub fn assemble(mesh: &Mesh, stiffness_damping: f64, mass_damping: f64) -> Beam {
        let n = mesh.dof_count();
        let mut k = DMatrix::zeros(n, n);
        let mut m = DMatrix::zeros(n, n);
        let mut kg = DMatrix::zeros(n, n);
        let mut f = DVector::zeros(n);
        let mut rigid_inertia = 0.0;
        let elements = mesh.elements();
        // Centrifugal tension per unit θ̇² at each element's outer end: ∫ ρS s ds from there to the tip.
        let mut tension_end = vec![0.0; elements.len()];
        for e in (0..elements.len().saturating_sub(1)).rev() {
            let next = &elements[e + 1];
            let (a, b) = (next.x_start, next.x_start + next.length);
            tension_end[e] = tension_end[e + 1] + 0.5 * next.mass_per_length * (b * b - a * a);
        }
        for (e, el) in elements.iter().enumerate() {
            let ke = element::stiffness(el.bending_stiffness, el.length);
            let me = element::mass(el.mass_per_length, el.length);
            let kge = element::geometric_stiffness(
                el.mass_per_length,
                el.x_start,
                el.length,
                tension_end[e],
            );
            let fe = element::rotation_load(el.mass_per_length, el.x_start, el.length);
            let (a, b) = (el.x_start, el.x_start + el.length);
            rigid_inertia += el.mass_per_length * (b * b * b - a * a * a) / 3.0;
            let dofs = mesh.element_dofs(e);
            for (a, da) in dofs.iter().enumerate() {
                let Some(i) = *da else { continue };
                f[i] += fe[a];
                for (b, db) in dofs.iter().enumerate() {
                    let Some(j) = *db else { continue };
                    k[(i, j)] += ke[(a, b)];
                    m[(i, j)] += me[(a, b)];
                    kg[(i, j)] += kge[(a, b)];
                }
            }
        }
        Beam {
            mesh: mesh.clone(),
            stiffness: k,
            mass: m,
            rotation_load: f,
            geometric_stiffness: kg,
            rigid_inertia,
            stiffness_damping,
            mass_damping,
        }
    }

    /// Number of free DOFs.
    pub fn dof_count(&self) -> usize {
        self.mass.nrows()
    }

    /// C = αK + βM.
    pub fn damping(&self) -> DMatrix<f64> {
        &self.stiffness * self.stiffness_damping + &self.mass * self.mass_damping
    }

    /// The stiffness at hub speed θ̇: K − θ̇²M (+ θ̇²K_G with stiffening).
    pub fn stiffness_at_speed(&self, motor_speed: f64, stiffening: bool) -> DMatrix<f64> {
        let w2 = motor_speed * motor_speed;
        let mut k = &self.stiffness - &self.mass * w2;
        if stiffening {
            k += &self.geometric_stiffness * w2;
        }
        k
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::Segment;

    fn uniform(n: usize) -> Beam {
        let s = Segment {
            length: 2.0,
            bending_stiffness: 3.0,
            mass_per_length: 1.5,
            elements: n,
        };
        Beam::assemble(&Mesh::build(&[s], None, 1).unwrap(), 0.0, 0.0)
    }

    /// The v-entries of f, with the clamped root's share added back, sum to the beam's first
    /// moment of mass ∫ ρS x dx = ρS L²/2 (the v shape functions sum to one).
    #[test]
    fn rotation_load_equals_first_moment_of_mass() {
        let beam = uniform(8);
        let mesh = &beam.mesh;
        let el = mesh.elements()[0];
        let root_share = element::rotation_load(el.mass_per_length, el.x_start, el.length)[0];
        let sum: f64 = (0..mesh.elements().len())
            .map(|i| beam.rotation_load[2 * i])
            .sum();
        assert!((sum + root_share - 1.5 * 2.0 * 2.0 / 2.0).abs() < 1e-12);
    }

    /// The clamped parabola v = x²/2 (exactly representable by cubic elements) against closed
    /// forms: ∫ P v′² dx = ∫₀ᴸ ρS (L² − x²) x²/2 dx = ρS L⁵/15, and ∫ EI v″² dx = EI L.
    #[test]
    fn parabola_energies_match_closed_forms() {
        let beam = uniform(5);
        let x = beam.mesh.node_positions();
        let mut u = DVector::zeros(beam.dof_count());
        for i in 1..x.len() {
            u[2 * (i - 1)] = 0.5 * x[i] * x[i];
            u[2 * (i - 1) + 1] = x[i];
        }
        let geometric = (u.transpose() * &beam.geometric_stiffness * &u)[0];
        assert!((geometric - 1.5 * 32.0 / 15.0).abs() < 1e-12, "{geometric}");
        let elastic = (u.transpose() * &beam.stiffness * &u)[0];
        assert!((elastic - 3.0 * 2.0).abs() < 1e-12, "{elastic}");
    }
}

//! Sensors as linear functionals of the nodal displacements: the strain gauge and deflections.

use nalgebra::DVector;

use super::element;
use super::mesh::Mesh;

/// Row r with v″(x) = r·δ: the FE curvature at x (outboard element at a node).
pub fn curvature_row(mesh: &Mesh, x: f64) -> DVector<f64> {
    let (e, xi) = mesh.locate(x);
    scatter(mesh, e, &element::curvature(xi, mesh.elements()[e].length))
}

/// Row r with v(x) = r·δ.
pub fn deflection_row(mesh: &Mesh, x: f64) -> DVector<f64> {
    let (e, xi) = mesh.locate(x);
    scatter(mesh, e, &element::shape(xi, mesh.elements()[e].length))
}

fn scatter(mesh: &Mesh, e: usize, local: &nalgebra::Vector4<f64>) -> DVector<f64> {
    let mut row = DVector::zeros(mesh.dof_count());
    for (a, dof) in mesh.element_dofs(e).iter().enumerate() {
        if let Some(i) = dof {
            row[*i] = local[a];
        }
    }
    row
}

/// The strain gauge: ε = −(h/2)·v″(x_s) on the gauge side of the link.
#[derive(Clone, Debug, PartialEq)]
pub struct StrainGauge {
    /// x_s from the motor axis [m].
    pub position: f64,
    /// Link thickness h [m].
    pub thickness: f64,
    curvature: DVector<f64>,
}

impl StrainGauge {
    /// The gauge at `position` on `mesh` on a link of `thickness`.
    pub fn new(mesh: &Mesh, position: f64, thickness: f64) -> Self {
        StrainGauge {
            position,
            thickness,
            curvature: curvature_row(mesh, position),
        }
    }

    /// Row s with ε = s·δ.
    pub fn strain_row(&self) -> DVector<f64> {
        &self.curvature * (-0.5 * self.thickness)
    }

    /// ε for the nodal displacements δ.
    pub fn strain(&self, displacements: &DVector<f64>) -> f64 {
        self.strain_row().dot(displacements)
    }
}

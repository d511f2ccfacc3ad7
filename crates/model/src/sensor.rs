//! Sensors as linear functionals of the nodal displacements: the strain gauge and deflections.

use nalgebra::DVector;

use super::element;
use super::mesh::Mesh;
use super::params::GaugeElement;

/// Row r with v″(x) = r·δ: the FE curvature at x (outboard element at a node).
pub fn curvature_row(mesh: &Mesh, x: f64) -> DVector<f64> {
    let (e, xi) = mesh.locate(x);
    element_curvature_row(mesh, e, xi)
}

/// Row r with v″ = r·δ in element `e` at ξ ∈ [0, 1].
fn element_curvature_row(mesh: &Mesh, e: usize, xi: f64) -> DVector<f64> {
    scatter(mesh, e, &element::curvature(xi, mesh.elements()[e].length))
}

/// The curvature row a gauge at x reads when it reads `which` element at a node. Only a node
/// with elements on both sides has a choice; elsewhere this is [`curvature_row`].
pub fn gauge_curvature_row(mesh: &Mesh, x: f64, which: GaugeElement) -> DVector<f64> {
    let outboard = curvature_row(mesh, x);
    let node = mesh
        .node_at(x)
        .filter(|&i| i >= 1 && i < mesh.elements().len());
    match (node, which) {
        (None, _) | (_, GaugeElement::Outboard) => outboard,
        (Some(i), GaugeElement::Inboard) => element_curvature_row(mesh, i - 1, 1.0),
        (Some(i), GaugeElement::Mean) => (outboard + element_curvature_row(mesh, i - 1, 1.0)) * 0.5,
    }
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
    /// The gauge at `position` on `mesh` on a link of `thickness`, reading `which` element if
    /// `position` is on a node.
    pub fn new(mesh: &Mesh, position: f64, thickness: f64, which: GaugeElement) -> Self {
        StrainGauge {
            position,
            thickness,
            curvature: gauge_curvature_row(mesh, position, which),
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

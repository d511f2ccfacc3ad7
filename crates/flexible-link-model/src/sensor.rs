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
    let node = mesh
        .node_at(x)
        .filter(|&i| i >= 1 && i < mesh.elements().len());
    let Some(i) = node else {
        return curvature_row(mesh, x);
    };
    // `node_at`'s tolerance is wider than `locate`'s: within it, x may still locate in the
    // inboard element, so the outboard reading is taken from element i itself then.
    let outboard = if mesh.locate(x).0 == i {
        curvature_row(mesh, x)
    } else {
        element_curvature_row(mesh, i, 0.0)
    };
    let inboard = || element_curvature_row(mesh, i - 1, 1.0);
    match which {
        GaugeElement::Outboard => outboard,
        GaugeElement::Inboard => inboard(),
        GaugeElement::Mean => (outboard + inboard()) * 0.5,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::Parameters;

    /// Just inside the actuator element, but within the node's tolerance, a gauge is on the
    /// node: its outboard reading is the outboard element's, as at the node itself.
    #[test]
    fn a_gauge_within_the_nodes_tolerance_reads_the_chosen_element() {
        let mesh = Mesh::from_parameters(&Parameters::model_ii()).unwrap();
        let node = mesh.node_positions()[2];
        let near = node - 5e-10;
        assert_eq!(
            mesh.locate(near).0,
            1,
            "locate puts it in the actuator element"
        );
        for which in [
            GaugeElement::Outboard,
            GaugeElement::Inboard,
            GaugeElement::Mean,
        ] {
            assert_eq!(
                gauge_curvature_row(&mesh, near, which),
                gauge_curvature_row(&mesh, node, which),
                "{which:?}"
            );
        }
        assert_ne!(
            gauge_curvature_row(&mesh, node, GaugeElement::Outboard),
            gauge_curvature_row(&mesh, node, GaugeElement::Inboard)
        );
    }
}

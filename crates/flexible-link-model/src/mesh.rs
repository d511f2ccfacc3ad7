//! The mesh: elements along the beam from the motor axis, built from uniform segments.

use super::params::{ParameterError, Parameters, Preset, Section, PRESET_GAUGE_POSITION};

/// A uniform run of equal elements.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Length of the run [m].
    pub length: f64,
    /// EI [N·m²].
    pub bending_stiffness: f64,
    /// ρS [kg/m].
    pub mass_per_length: f64,
    /// How many equal elements the run is cut into (before refinement).
    pub elements: usize,
}

impl Segment {
    /// A run of `length` with the properties of `section`, cut into `elements`.
    pub fn of(section: &Section, length: f64, elements: usize) -> Self {
        Segment {
            length,
            bending_stiffness: section.bending_stiffness(),
            mass_per_length: section.mass_per_length(),
            elements,
        }
    }
}

/// One beam element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Element {
    /// Position of its inner node from the motor axis [m].
    pub x_start: f64,
    /// Length [m].
    pub length: f64,
    /// EI [N·m²].
    pub bending_stiffness: f64,
    /// ρS [kg/m].
    pub mass_per_length: f64,
}

/// Elements from x = 0 (the clamped node) outwards, and where the actuator's moment pair acts.
#[derive(Clone, Debug, PartialEq)]
pub struct Mesh {
    elements: Vec<Element>,
    /// Node indices (0 = clamped root) bounding the actuator.
    actuator_nodes: Option<(usize, usize)>,
}

fn invalid(name: &'static str, value: f64, reason: &'static str) -> ParameterError {
    ParameterError::Invalid {
        name,
        value,
        reason,
    }
}

impl Mesh {
    /// Builds the mesh from segments; every element is split into `refinement` equal ones.
    /// `actuator` is the span [x_a, x_b] of the moment pair, which must fall on element boundaries.
    pub fn build(
        segments: &[Segment],
        actuator: Option<(f64, f64)>,
        refinement: usize,
    ) -> Result<Mesh, ParameterError> {
        if refinement == 0 {
            return Err(invalid("mesh_refinement", 0.0, "must be >= 1"));
        }
        let mut elements = Vec::new();
        let mut x = 0.0;
        for s in segments {
            for (name, v) in [
                ("segment length", s.length),
                ("segment bending stiffness", s.bending_stiffness),
                ("segment mass per length", s.mass_per_length),
            ] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(invalid(name, v, "must be finite and > 0"));
                }
            }
            if s.elements == 0 {
                return Err(invalid("segment elements", 0.0, "must be >= 1"));
            }
            let n = s.elements * refinement;
            let l = s.length / n as f64;
            let start = x;
            for i in 0..n {
                elements.push(Element {
                    x_start: start + i as f64 * l,
                    length: l,
                    bending_stiffness: s.bending_stiffness,
                    mass_per_length: s.mass_per_length,
                });
            }
            x = start + s.length;
        }
        if elements.is_empty() {
            return Err(invalid(
                "segments",
                0.0,
                "a mesh needs at least one segment",
            ));
        }
        let mut mesh = Mesh {
            elements,
            actuator_nodes: None,
        };
        if let Some((a, b)) = actuator {
            let inner = mesh.node_at(a).ok_or(invalid(
                "actuator start",
                a,
                "must fall on an element boundary of the link",
            ))?;
            let outer = mesh.node_at(b).ok_or(invalid(
                "actuator end",
                b,
                "must fall on an element boundary of the link",
            ))?;
            if outer <= inner {
                return Err(invalid(
                    "actuator end",
                    b,
                    "must lie beyond the actuator start",
                ));
            }
            mesh.actuator_nodes = Some((inner, outer));
        }
        Ok(mesh)
    }

    /// The paper's preset for these parameters (Model I or Model II, docs/MODEL.md, section
    /// Meshes), refined.
    pub fn from_parameters(p: &Parameters) -> Result<Mesh, ParameterError> {
        let clamp = Segment::of(&p.clamp, p.clamp.length, 1);
        match p.preset {
            Preset::ModelI => Mesh::build(
                &[clamp, Segment::of(&p.link, p.link.length, 5)],
                None,
                p.mesh_refinement,
            ),
            Preset::ModelII => {
                let start = p.clamp.length;
                let end = start + p.actuator.length;
                // Model II puts a node at the experiment's gauge site, 0.111 m.
                if end >= PRESET_GAUGE_POSITION {
                    return Err(ParameterError::Inconsistent(format!(
                        "Model II needs clamp_length + actuator_length < 0.111 m: \
                         clamp_length = {start}, actuator_length = {}",
                        p.actuator.length
                    )));
                }
                if PRESET_GAUGE_POSITION >= p.total_length() {
                    return Err(ParameterError::Inconsistent(format!(
                        "Model II needs clamp_length + link_length > 0.111 m: \
                         clamp_length = {start}, link_length = {}",
                        p.link.length
                    )));
                }
                let patch = Segment {
                    length: p.actuator.length,
                    bending_stiffness: p.link.bending_stiffness()
                        + if p.actuator_stiffness {
                            p.actuator.bending_stiffness()
                        } else {
                            0.0
                        },
                    mass_per_length: p.link.mass_per_length() + p.actuator.mass_per_length(),
                    elements: 1,
                };
                let to_gauge = Segment::of(&p.link, PRESET_GAUGE_POSITION - end, 1);
                let rest = Segment::of(&p.link, p.total_length() - PRESET_GAUGE_POSITION, 19);
                Mesh::build(
                    &[clamp, patch, to_gauge, rest],
                    Some((start, end)),
                    p.mesh_refinement,
                )
            }
        }
    }

    /// The elements from the root outwards.
    pub fn elements(&self) -> &[Element] {
        &self.elements
    }

    /// Node positions from the root, node 0 at x = 0.
    pub fn node_positions(&self) -> Vec<f64> {
        std::iter::once(0.0)
            .chain(self.elements.iter().map(|e| e.x_start + e.length))
            .collect()
    }

    /// Position of the free end from the motor axis [m].
    pub fn length(&self) -> f64 {
        let last = self.elements.last().expect("a mesh has elements");
        last.x_start + last.length
    }

    /// Number of free DOFs: (v, ψ) at every node but the clamped root.
    pub fn dof_count(&self) -> usize {
        2 * self.elements.len()
    }

    /// The node at position x, within a relative tolerance of the element size.
    pub fn node_at(&self, x: f64) -> Option<usize> {
        let positions = self.node_positions();
        positions.iter().enumerate().find_map(|(i, &p)| {
            let size = self.elements[i.min(self.elements.len() - 1)].length;
            ((p - x).abs() <= 1e-9 * size.max(1.0)).then_some(i)
        })
    }

    /// The nodes (inner, outer) bounding the actuator, if the mesh has one.
    pub fn actuator_span(&self) -> Option<(usize, usize)> {
        self.actuator_nodes
    }

    /// Free-DOF indices of an element's (v₁, ψ₁, v₂, ψ₂); `None` for the clamped root's DOFs.
    pub fn element_dofs(&self, e: usize) -> [Option<usize>; 4] {
        let node = |n: usize, k: usize| (n > 0).then(|| 2 * (n - 1) + k);
        [node(e, 0), node(e, 1), node(e + 1, 0), node(e + 1, 1)]
    }

    /// Free-DOF index of node n's rotation ψ (None at the root).
    pub fn rotation_dof(&self, n: usize) -> Option<usize> {
        (n > 0).then(|| 2 * (n - 1) + 1)
    }

    /// The element holding x and the local ξ there. At an inner node the element beyond it is
    /// taken, so a gauge on a node reads the curvature of the element outboard of it.
    pub fn locate(&self, x: f64) -> (usize, f64) {
        let last = self.elements.len() - 1;
        let e = self
            .elements
            .iter()
            .position(|el| x < el.x_start + el.length * (1.0 - 1e-12))
            .unwrap_or(last);
        let el = &self.elements[e];
        (e, ((x - el.x_start) / el.length).clamp(0.0, 1.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_i_and_ii_have_the_papers_nodes() {
        let m1 = Mesh::from_parameters(&Parameters::model_i()).unwrap();
        assert_eq!(m1.elements().len(), 6);
        assert!((m1.node_positions()[2] - 0.111).abs() < 1e-12);
        assert!((m1.length() - 0.391).abs() < 1e-12);

        let m2 = Mesh::from_parameters(&Parameters::model_ii()).unwrap();
        assert_eq!(m2.elements().len(), 22);
        let x = m2.node_positions();
        assert!((x[1] - 0.041).abs() < 1e-12 && (x[2] - 0.061).abs() < 1e-12);
        assert!((x[3] - 0.111).abs() < 1e-12 && (x[22] - 0.391).abs() < 1e-12);
        assert_eq!(m2.actuator_span(), Some((1, 2)));
    }

    #[test]
    fn refinement_splits_every_element() {
        let p = Parameters {
            mesh_refinement: 4,
            ..Parameters::model_ii()
        };
        let m = Mesh::from_parameters(&p).unwrap();
        assert_eq!(m.elements().len(), 88);
        assert_eq!(m.actuator_span(), Some((4, 8)));
        assert_eq!(m.dof_count(), 176);
    }

    #[test]
    fn actuator_off_element_boundaries_is_refused() {
        let s = Segment {
            length: 1.0,
            bending_stiffness: 1.0,
            mass_per_length: 1.0,
            elements: 4,
        };
        let e = Mesh::build(&[s], Some((0.25, 0.3)), 1).unwrap_err();
        assert!(e.to_string().starts_with("actuator end = 0.3"), "{e}");
        assert!(Mesh::build(&[s], Some((0.25, 0.5)), 1).is_ok());
    }

    #[test]
    fn locate_takes_the_outboard_element_at_a_node() {
        let m = Mesh::from_parameters(&Parameters::model_i()).unwrap();
        let (e, xi) = m.locate(0.111);
        assert_eq!(e, 2);
        assert!(xi.abs() < 1e-12);
        let (e, xi) = m.locate(0.391);
        assert_eq!(e, 5);
        assert!((xi - 1.0).abs() < 1e-12);
    }
}

//! The piezo actuator: an equal and opposite pair of bending moments m = d1·E at the nodes
//! bounding the patch, E clamped to the driver's limits.

use nalgebra::DVector;

use super::mesh::Mesh;
use super::params::Parameters;

/// The actuator as the model sees it: where its moment pair acts and how the driver limits it.
#[derive(Clone, Debug, PartialEq)]
pub struct PiezoPatch {
    /// Unit moment pair over the free DOFs: −1 at the inner node's ψ, +1 at the outer's, so a
    /// positive voltage makes v″ > 0 over the patch (docs/MODEL.md, section Piezo actuator).
    pub load_shape: DVector<f64>,
    /// d1 [N·m/V].
    pub piezo_constant: f64,
    /// Lowest voltage the driver delivers [V] (0 for a one-sided driver).
    pub voltage_min: f64,
    /// Highest voltage the driver delivers [V].
    pub voltage_max: f64,
}

impl PiezoPatch {
    /// The patch bounded by mesh nodes `inner` < `outer` (node 0 the clamped root), with the
    /// tunable actuator parameters of `p`.
    pub fn new(mesh: &Mesh, (inner, outer): (usize, usize), p: &Parameters) -> Self {
        let mut load_shape = DVector::zeros(mesh.dof_count());
        if let Some(i) = mesh.rotation_dof(inner) {
            load_shape[i] = -1.0;
        }
        if let Some(o) = mesh.rotation_dof(outer) {
            load_shape[o] = 1.0;
        }
        PiezoPatch {
            load_shape,
            piezo_constant: p.piezo_constant,
            voltage_min: p.voltage_min,
            voltage_max: p.voltage_max,
        }
    }

    /// Takes the tunable actuator parameters.
    pub fn retune(&mut self, p: &Parameters) {
        self.piezo_constant = p.piezo_constant;
        self.voltage_min = p.voltage_min;
        self.voltage_max = p.voltage_max;
    }

    /// The voltage the driver delivers for a requested one.
    pub fn applied_voltage(&self, requested: f64) -> f64 {
        requested.clamp(self.voltage_min, self.voltage_max)
    }

    /// dm/dE at the requested voltage [N·m/V]: d1 on the driver's range [voltage_min,
    /// voltage_max] (its ends included: there the derivative from inside the range, the side
    /// the driver follows), 0 beyond it, and 0 for a driver whose range is one voltage.
    pub fn moment_slope(&self, requested_voltage: f64) -> f64 {
        let (low, high) = (self.voltage_min, self.voltage_max);
        if low < high && (low..=high).contains(&requested_voltage) {
            self.piezo_constant
        } else {
            0.0
        }
    }

    /// The moment m = d1·E_applied [N·m].
    pub fn moment(&self, requested_voltage: f64) -> f64 {
        self.piezo_constant * self.applied_voltage(requested_voltage)
    }
}

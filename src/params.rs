//! The plant's parameters: the model's [`Parameters`] and the two that are the FMU's rather
//! than the model's, `me_modes` (how many modes Model Exchange makes states) and
//! `me_static_correction` (whether its outputs add the other modes' quasi-static response).

use std::ops::{Deref, DerefMut};

use serde::{Deserialize, Serialize};

use crate::model::Parameters;

/// The most modes Model Exchange can make states: the description's fixed number of modal
/// slots (`modal_displacement[1..44]`, `modal_velocity[1..44]`), every mode of the default
/// mesh (Model II, 22 elements of two degrees of freedom), so `me_modes` = 44 is "all modes"
/// there. A finer mesh has more modes than slots; Model I has 12.
pub const MODAL_SLOTS: usize = 44;

/// `me_modes`' default: ten is the smallest count whose gauge strain is within 1e-4 of the
/// peak of every mode's on the hub's moves (docs/MODEL.md, Integrator), and keeps the stiff
/// high modes out of a master's integrator.
pub const DEFAULT_ME_MODES: i32 = 10;

/// The parameters as the master sets them. They read as the model's [`Parameters`] (through
/// `Deref`), so the field table and the model take them as they are.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlantParameters {
    /// The model's parameters.
    pub model: Parameters,
    /// How many of the lowest modes are Model Exchange states, 1..=[`MODAL_SLOTS`] (the glue
    /// checks the declared range; the mesh's mode count is checked at
    /// fmi2ExitInitializationMode), [`DEFAULT_ME_MODES`] by default. Co-Simulation integrates
    /// every mode and ignores it.
    pub me_modes: i32,
    /// Whether Model Exchange adds to strain and tip deflection the quasi-static response of
    /// the modes past `me_modes` ([`StaticCorrection`](crate::model::StaticCorrection)).
    /// Co-Simulation integrates every mode and ignores it.
    pub me_static_correction: bool,
}

impl Default for PlantParameters {
    fn default() -> Self {
        PlantParameters {
            model: Parameters::default(),
            me_modes: DEFAULT_ME_MODES,
            me_static_correction: false,
        }
    }
}

impl Deref for PlantParameters {
    type Target = Parameters;

    fn deref(&self) -> &Parameters {
        &self.model
    }
}

impl DerefMut for PlantParameters {
    fn deref_mut(&mut self) -> &mut Parameters {
        &mut self.model
    }
}

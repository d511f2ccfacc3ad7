//! FlexibleLinkPiezo: the flexible link manipulator's beam model ([`model`], the
//! `flexible-link-model` crate) exported as an FMI 2.0 Co-Simulation and Model Exchange FMU
//! through the project's generic glue (`fmi2-export`). The plant is the [`Plant`] model over a
//! [field table](fields), its Model Exchange states and derivatives in [`exchange`], their
//! exact directional derivatives in [`jacobian`]; it adds no physics.
//!
//! The crate root is the FMU's surface for Rust callers (the tests, the in-process master):
//! the exported `fmi2…` functions, the value-reference constants [`vr`], the [`GUID`] and the
//! variable table generated from `modelDescription.xml` by `build.rs`.
// The library is documented; the benches' criterion macros are not, so the lint is set here
// rather than through `[lints]` for the whole package.
#![warn(missing_docs)]

pub use flexible_link_model as model;

pub mod exchange;
pub mod fields;
pub mod jacobian;
pub mod params;
pub mod plant;

pub use fmi2_export::{Causality, Description, Start, Type, Variability, Variable};
pub use params::{PlantParameters, DEFAULT_ME_MODES, MODAL_SLOTS};
pub use plant::{Plant, PlantOutputs, PlantSnapshot};

include!(concat!(env!("OUT_DIR"), "/model_description.rs"));

/// The first bytes of the plant's serialized FMU states.
pub const STATE_MAGIC: [u8; 8] = *b"FLPZSTAT";
/// Bump when [`PlantSnapshot`] changes: older bytes are then refused rather than misread.
pub const STATE_FORMAT_VERSION: u32 = 5;

/// The plant's FMU states as bytes (the format of `fmi2SerializeFMUstate`).
pub mod state {
    use crate::{Plant, PlantSnapshot};

    /// A whole FMU state of the plant: the glue's phase and times, then [`PlantSnapshot`]
    /// (whose fields read through it: `s.link` is `s.model.link`).
    pub type Snapshot = fmi2_export::Snapshot<PlantSnapshot>;

    /// The serialized bytes of `s`.
    pub fn serialize(s: &Snapshot) -> Vec<u8> {
        fmi2_export::state::serialize::<Plant>(s)
    }

    /// The state in `bytes`, or why they are not one of the plant's.
    pub fn deserialize(bytes: &[u8]) -> fmi2_export::Outcome<Snapshot> {
        fmi2_export::state::deserialize::<Plant>(bytes)
    }
}

fmi2_export::export_fmi2!(plant::Plant);

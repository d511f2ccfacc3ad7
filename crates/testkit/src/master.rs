//! The plant's instances in the one in-process master (`fmi2_conformance::Fmu`), called through
//! the plant crate's exported `fmi2…` functions (linked as the rlib), as a C master would through
//! the shared library; everything but the plant-specific constructors is the shared master's.

use std::ffi::CStr;
use std::ops::Deref;

use flexible_link_piezo::*;
use fmi2_conformance::{in_process_functions, Functions};

use crate::recorder::Message;

pub use fmi2_conformance::master::{ERROR, OK, RESOURCES};

/// Every output's value reference, in the description's order.
pub const OUTPUTS: [u32; 5] = [
    vr::STRAIN,
    vr::TIP_DEFLECTION,
    vr::MOTOR_ANGLE,
    vr::MOTOR_SPEED,
    vr::ACTUATOR_MOMENT,
];

/// The plant's exported functions.
pub static PLANT: Functions = in_process_functions!();

/// One plant instance under a unique name, freed on drop; it dereferences to the shared
/// master's instance for every call.
pub struct Fmu(fmi2_conformance::Fmu);

impl Deref for Fmu {
    type Target = fmi2_conformance::Fmu;
    fn deref(&self) -> &Self::Target {
        &self.0
    }
}

impl Fmu {
    /// An instance named after `prefix` (made unique), logging categories on or off.
    ///
    /// # Panics
    /// If the FMU refuses, with what it logged.
    pub fn instantiate(prefix: &str, logging_on: bool) -> Fmu {
        Self::try_instantiate(prefix, GUID, RESOURCES, logging_on)
            .unwrap_or_else(|log| panic!("fmi2Instantiate refused: {log:?}"))
    }

    /// An instance with logging off.
    #[allow(clippy::new_without_default)] // an FFI call, not a plain value
    pub fn new() -> Fmu {
        Self::instantiate("test", false)
    }

    /// fmi2Instantiate with the given GUID and resource location; the messages it logged if
    /// it refused.
    pub fn try_instantiate(
        prefix: &str,
        guid: &str,
        resources: &CStr,
        logging_on: bool,
    ) -> Result<Fmu, Vec<Message>> {
        fmi2_conformance::Fmu::try_instantiate(&PLANT, prefix, guid, resources, logging_on).map(Fmu)
    }

    /// Instantiated and initialised, starting at t = 0.
    pub fn initialized() -> Fmu {
        let f = Fmu::new();
        f.init();
        f
    }
}

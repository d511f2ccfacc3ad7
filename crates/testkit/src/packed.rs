//! The plant's packed FMU, for the tests that load it as a master would: packed once per test
//! process with every other FMU of the workspace (`fmi2_conformance::packed`, which also writes
//! the cross-check files beside them), so no test runs a stale archive;
//! `FLEXIBLE_LINK_PIEZO_FMU` names a given `.fmu` instead.

// The plant-bound part only: the fuzz targets build testkit without the plant.
#[cfg(feature = "plant")]
use std::path::{Path, PathBuf};
#[cfg(feature = "plant")]
use std::sync::OnceLock;

pub use fmi2_conformance::packed::{target_dir, workspace_dir};

/// The path of `FlexibleLinkPiezo.fmu`, built on the first call.
///
/// # Panics
/// If cargo cannot be run, the build fails or it wrote no archive.
#[cfg(feature = "plant")]
pub fn packed_fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| match std::env::var_os("FLEXIBLE_LINK_PIEZO_FMU") {
        Some(p) => PathBuf::from(p),
        None => fmi2_conformance::packed::packed_fmu(flexible_link_piezo::MODEL_IDENTIFIER),
    })
}

//! The workspace's FMUs as packed archives: discovered from the manifests
//! ([`fmu_discovery::discover`]) and packed once per test process with
//! `cargo run --release -p fmu -- build` (which packs every discovered FMU into
//! `target/fmu/<modelIdentifier>.fmu` and writes the cross-check files beside them), so no test
//! runs a stale archive. `FMU_ARCHIVE_DIR` names a folder of ready archives instead.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use fmu_discovery::FmuPackage;

/// The workspace root.
pub fn workspace_dir() -> PathBuf {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .nth(2)
        .expect("crates/fmi2-conformance lies two levels below the workspace root")
        .to_path_buf()
}

/// Cargo's target directory: `CARGO_TARGET_DIR` (relative to the workspace root if
/// relative), else `target/` in the workspace.
pub fn target_dir() -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(d) if !d.is_empty() => {
            let d = PathBuf::from(d);
            if d.is_absolute() {
                d
            } else {
                workspace_dir().join(d)
            }
        }
        _ => workspace_dir().join("target"),
    }
}

/// Every FMU package of the workspace, discovered once.
///
/// # Panics
/// If discovery fails, with its reason.
pub fn workspace_fmus() -> &'static [FmuPackage] {
    static FMUS: OnceLock<Vec<FmuPackage>> = OnceLock::new();
    FMUS.get_or_init(|| {
        fmu_discovery::discover(&workspace_dir().join("Cargo.toml"))
            .unwrap_or_else(|e| panic!("FMU discovery: {e}"))
    })
}

/// The folder holding every packed archive: `FMU_ARCHIVE_DIR` if set, else `target/fmu`
/// after packing the workspace's FMUs (on the first call only).
///
/// # Panics
/// If cargo cannot be run or the build fails.
pub fn archive_dir() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        if let Some(d) = std::env::var_os("FMU_ARCHIVE_DIR") {
            return PathBuf::from(d);
        }
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = std::process::Command::new(cargo)
            .args(["run", "--quiet", "--release", "-p", "fmu", "--", "build"])
            .current_dir(workspace_dir())
            .status()
            .expect("cannot run cargo to pack the FMUs");
        assert!(
            status.success(),
            "`cargo run --release -p fmu -- build` failed ({status})"
        );
        target_dir().join("fmu")
    })
}

/// The packed archive of the FMU `model_identifier` (packing them all on the first call).
///
/// # Panics
/// If the build wrote no such archive.
pub fn packed_fmu(model_identifier: &str) -> PathBuf {
    let fmu = archive_dir().join(format!("{model_identifier}.fmu"));
    assert!(fmu.is_file(), "{} was not written", fmu.display());
    fmu
}

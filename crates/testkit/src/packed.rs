//! The packed FMU, for the tests that load it as a master would: (re)built once per test
//! process with `cargo run --release -p fmu -- build` (which also writes the cross-check files
//! beside it), so no test runs a stale archive; `FLEXIBLE_LINK_PIEZO_FMU` names a given `.fmu`
//! instead.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// The workspace root (the plant crate's directory).
pub fn workspace_dir() -> PathBuf {
    let testkit = Path::new(env!("CARGO_MANIFEST_DIR"));
    testkit
        .ancestors()
        .nth(2)
        .expect("crates/testkit lies two levels below the workspace root")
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

/// The path of `FlexibleLinkPiezo.fmu`, built on the first call.
///
/// # Panics
/// If cargo cannot be run, the build fails or it wrote no archive.
pub fn packed_fmu() -> &'static Path {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        if let Some(p) = std::env::var_os("FLEXIBLE_LINK_PIEZO_FMU") {
            return PathBuf::from(p);
        }
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let status = std::process::Command::new(cargo)
            .args(["run", "--quiet", "--release", "-p", "fmu", "--", "build"])
            .current_dir(workspace_dir())
            .status()
            .expect("cannot run cargo to build the FMU");
        assert!(
            status.success(),
            "`cargo run --release -p fmu -- build` failed ({status})"
        );
        let fmu = target_dir().join("fmu").join("FlexibleLinkPiezo.fmu");
        assert!(fmu.is_file(), "{} was not written", fmu.display());
        fmu
    })
}

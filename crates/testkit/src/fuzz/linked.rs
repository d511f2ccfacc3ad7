//! The workspace's FMUs for the replay test (tests/fuzz_regression.rs), with no list of them:
//! `fmu_discovery::discover` finds the packages, cargo builds their shared libraries, and each
//! one's functions are loaded from its library and its variables read from its
//! `modelDescription.xml` (the very file its build script generated its tables from).

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use super::api::{Api, Description, FuzzFmu};
use super::master::Master;

/// Builds the libraries of `packages` with cargo, in the profile of the running test binary
/// (target/<profile>/deps/…), and returns the folder they are in.
fn build_libraries(packages: &[&str]) -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| format!("workspace_fmus: current_exe: {e}"))?;
    // target/<profile>/deps/<test binary>: the profile is the deps folder's parent.
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .ok_or_else(|| format!("workspace_fmus: {} is not in a cargo target", exe.display()))?;
    let release = profile_dir.file_name().is_some_and(|n| n == "release");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut cmd = std::process::Command::new(cargo);
    cmd.args(["build", "--quiet", "--lib"])
        .current_dir(crate::packed::workspace_dir());
    if release {
        cmd.arg("--release");
    }
    for p in packages {
        cmd.args(["-p", p]);
    }
    let status = cmd
        .status()
        .map_err(|e| format!("workspace_fmus: cannot run cargo build: {e}"))?;
    if !status.success() {
        return Err(format!(
            "workspace_fmus: cargo build of {packages:?} failed ({status})"
        ));
    }
    Ok(profile_dir.to_path_buf())
}

/// The FMU of `library` and `description_path`, its state prefix learnt from a state it
/// writes (checked to be followed by the description's GUID, as the glue writes it).
fn load(library: &Path, description_path: &Path) -> Result<FuzzFmu, String> {
    let xml = std::fs::read_to_string(description_path)
        .map_err(|e| format!("workspace_fmus: {}: {e}", description_path.display()))?;
    let description =
        Description::parse(&xml).map_err(|e| format!("{e} ({})", description_path.display()))?;
    // SAFETY: an FMU crate's cdylib, exporting the FMI 2.0 functions.
    let api = unsafe { Api::load(library) }?;
    let mut fmu = FuzzFmu { description, api };
    let mut master = Master::new(fmu);
    master.instantiate_valid(0);
    let state = master.serialized_state(0);
    master.finish();
    let guid = description.guid.as_bytes();
    if state.len() < 12 + guid.len() || &state[12..12 + guid.len()] != guid {
        return Err(format!(
            "workspace_fmus: a state of {} does not carry the GUID {} at byte 12",
            library.display(),
            description.guid
        ));
    }
    fmu.description.state_prefix.copy_from_slice(&state[..12]);
    Ok(fmu)
}

/// Every FMU package of the workspace (`fmu_discovery::discover` on its manifest) with its
/// harness, by package name, built and loaded once per process.
///
/// # Errors
/// When discovery fails or finds nothing, the build fails, or a library or description does
/// not load.
pub fn workspace_fmus() -> Result<Vec<(String, FuzzFmu)>, String> {
    static FMUS: OnceLock<Result<Vec<(String, FuzzFmu)>, String>> = OnceLock::new();
    FMUS.get_or_init(|| {
        let manifest = crate::packed::workspace_dir().join("Cargo.toml");
        let found = fmu_discovery::discover(&manifest)
            .map_err(|e| format!("workspace_fmus: fmu_discovery::discover: {e}"))?;
        if found.is_empty() {
            return Err("workspace_fmus: fmu_discovery found no FMU package".into());
        }
        let names: Vec<&str> = found.iter().map(|p| p.package.as_str()).collect();
        let dir = build_libraries(&names)?;
        found
            .iter()
            .map(|p| {
                let fmu = load(&dir.join(&p.library_file), &p.description_path())
                    .map_err(|e| format!("package {}: {e}", p.package))?;
                Ok((p.package.clone(), fmu))
            })
            .collect()
    })
    .clone()
}

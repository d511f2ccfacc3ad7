//! `cargo fmu demo` and `cargo fmu linearize`, forwarded: the studies and the linear model know
//! the plant, the packager does not, so both run the binary of the `flexible-link-studies`
//! crate (`cargo run --release -p flexible-link-studies -- …`) with the packed FMUs' paths.
//! The child gets the packager's target directory as `CARGO_TARGET_DIR`, so it builds into
//! the same tree and resolves its own defaults (`<target>/linear`) there.

use crate::build;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

/// The package whose binary runs the studies.
const STUDIES_PACKAGE: &str = "flexible-link-studies";

/// `cargo run --quiet --release -p flexible-link-studies -- <args>` from the workspace root;
/// returns the child's exit code (clap's 0 for `--help`, 2 for a usage error), so a forwarded
/// subcommand exits as the child did.
fn run_studies(args: &[String]) -> Result<ExitCode, String> {
    let root = build::workspace_root();
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(&cargo)
        .args(["run", "--quiet", "--release", "-p", STUDIES_PACKAGE, "--"])
        .args(args)
        .env("CARGO_TARGET_DIR", build::target_dir(&root))
        .current_dir(&root)
        .status()
        .map_err(|e| format!("cannot run {}: {e}", cargo.to_string_lossy()))?;
    match status.code() {
        Some(0) => Ok(ExitCode::SUCCESS),
        Some(code) => Ok(ExitCode::from(u8::try_from(code).unwrap_or(1))),
        None => Err(format!("{STUDIES_PACKAGE} was stopped ({status})")),
    }
}

/// `cargo fmu demo`: packs every FMU (unless `fmu` names the plant's archive; the controller's
/// and the motion FMU's are then looked for beside it), then runs the studies on the plant's
/// archive into `out` (default `<target>/demo`).
pub fn demo(fmu: Option<PathBuf>, out: Option<PathBuf>) -> Result<ExitCode, String> {
    let plant = match fmu {
        Some(p) => p,
        None => {
            build::build_fmus(&build::Options::default())?
                .into_iter()
                .next()
                .ok_or("no FMU was packed")?
                .path
        }
    };
    let out = out.unwrap_or_else(|| build::target_dir(&build::workspace_root()).join("demo"));
    let args = vec![
        "demo".to_string(),
        "--fmu".to_string(),
        path_arg(&plant)?,
        "--out".to_string(),
        path_arg(&out)?,
    ];
    eprintln!(
        "cargo fmu: cargo run --release -p {STUDIES_PACKAGE} -- {}",
        args.join(" ")
    );
    run_studies(&args)
}

/// `cargo fmu linearize <args>`: the studies binary's `linearize` with the same options (its
/// `--help` is the subcommand's).
pub fn linearize(args: &[String]) -> Result<ExitCode, String> {
    let mut all = vec!["linearize".to_string()];
    all.extend(args.iter().cloned());
    run_studies(&all)
}

/// A path as an argument, absolute (the child runs from the workspace root, not from here).
fn path_arg(p: &Path) -> Result<String, String> {
    let abs = if p.is_absolute() {
        p.to_path_buf()
    } else {
        std::env::current_dir()
            .map_err(|e| format!("no current directory: {e}"))?
            .join(p)
    };
    abs.into_os_string()
        .into_string()
        .map_err(|p| format!("the path {p:?} is not UTF-8"))
}

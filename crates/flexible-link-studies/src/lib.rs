//! The paper's studies through the packed FMUs, and the plant's exact linear model: what
//! `cargo fmu demo` and `cargo fmu linearize` run (the packager builds the FMUs, then runs this
//! crate's binary with their paths, so that it links no model itself).
//!
//! [`demo`] opens the packed plant archive as an FMI master would (`fmi2-importer`), finds the
//! controller's and the motion FMU's archives beside it and runs the studies (`studies`), writing
//! CSV files, PNG plots, `report.md` and `results.json` (the report's figures and the traces
//! they come from, `results`). [`linearize`] writes A, B, C, D and Φ, Γ for given parameters.

pub mod linearize;
mod output;
mod plot;
mod report;
mod results;
mod servo_system;
mod signal;
mod sim;
mod studies;
mod system;

use fmi2_importer::Fmu;
use std::path::Path;
use std::time::Instant;

/// Runs the studies on the plant's archive `fmu_path` (the other FMUs beside it) into `out`,
/// whose contents are replaced.
pub fn demo(fmu_path: &Path, out: &Path) -> Result<(), String> {
    // Fail early, before minutes of work, if the plots could not be drawn.
    plot::register_font()?;
    let started = Instant::now();
    if out.exists() {
        std::fs::remove_dir_all(out).map_err(|e| format!("cannot clear {}: {e}", out.display()))?;
    }
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let fmu = Fmu::open(fmu_path)?;
    eprintln!(
        "demo: loaded {} (GUID {}) from {}",
        fmu.model_identifier()?,
        fmu.guid(),
        fmu_path.display()
    );
    let summary = studies::run_all(&fmu, fmu_path, out, started)?;
    println!("{summary}");
    let report = std::fs::canonicalize(out.join("report.md")).unwrap_or(out.join("report.md"));
    println!(
        "Report: {} (plots and CSV files beside it); {:.1} s in all.",
        report.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

//! `cargo fmu demo`: builds `FlexibleLinkPiezo.fmu` ([`crate::build`]), opens the packed
//! archive as an FMI master would ([`crate::importer`]) and runs the paper's studies through it
//! ([`studies`]), writing CSV files, PNG plots, `report.md` and `results.json` (the report's figures and the
//! traces they come from, [`results`]) to `target/demo/`.

mod output;
mod plot;
mod results;
mod signal;
mod sim;
mod studies;
mod system;

use crate::build;
use crate::importer::Fmu;
use std::path::PathBuf;
use std::time::Instant;

/// Runs the demo on `fmu` (default: the plant, built and packed first) into `out` (default
/// `target/demo`).
pub fn run(fmu_path: Option<PathBuf>, out: Option<PathBuf>) -> Result<(), String> {
    let target = build::target_dir(&build::workspace_root());
    let out = out.unwrap_or_else(|| target.join("demo"));
    // Fail early, before minutes of work, if the plots could not be drawn.
    plot::register_font()?;
    let started = Instant::now();
    let fmu_path = match fmu_path {
        Some(p) => p,
        None => {
            build::build_fmus(&build::Options::default())?
                .into_iter()
                .next()
                .ok_or("no FMU was packed")?
                .path
        }
    };
    if out.exists() {
        std::fs::remove_dir_all(&out)
            .map_err(|e| format!("cannot clear {}: {e}", out.display()))?;
    }
    std::fs::create_dir_all(&out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let fmu = Fmu::open(&fmu_path)?;
    eprintln!(
        "demo: loaded {} (GUID {}) from {}",
        fmu.model_identifier()?,
        fmu.guid(),
        fmu_path.display()
    );
    let summary = studies::run_all(&fmu, &fmu_path, &out, started)?;
    println!("{summary}");
    let report = std::fs::canonicalize(out.join("report.md")).unwrap_or(out.join("report.md"));
    println!(
        "Report: {} (plots and CSV files beside it); {:.1} s in all.",
        report.display(),
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

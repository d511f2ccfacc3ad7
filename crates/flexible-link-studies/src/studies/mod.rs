//! The paper's six studies, a seventh comparing controllers, an eighth testing readings of
//! the paper's P-control result and a ninth putting the motor's position servo in the loop, each through the packed FMUs (mode shapes excepted: the FMU
//! does not expose them, so study 1 takes them from the `flexible-link-piezo` library). One file per
//! study (a folder for the two larger ones); this module holds what several share (the parameter
//! sets' order, the drivers) and runs them in order.
//!
//! Each study is two functions: `run`, which simulates and returns its typed results (the
//! figures serialised into `results.json`, the histories its CSV files and plots need kept
//! beside them but not serialised), and `write`, which formats those results alone into the
//! [`Report`] (Markdown, the summary's tables, CSV files, plots). A later study takes what it
//! needs from an earlier one's results (the parameter sets of study 1, profile B's durations
//! of study 3).
//!
//! Every number in the tables and the prose is computed here or taken from a constant, the
//! model's parameters or the FMU; the paper's figures appear only where labelled "paper"
//! (module [`paper`]).

pub(crate) mod campbell;
mod control;
mod controllers;
pub(crate) mod free_vibration;
mod gains;
mod laws;
pub(crate) mod modes;
mod moves;
pub mod paper;
pub(crate) mod paper_numbers;
pub(crate) mod servo;
mod servo_report;

use super::report::Report;
use super::results::Results;
use super::system::System;
use fmi2_importer::Fmu;
use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

/// The parameter sets' order: study 1 returns [Table I, calibrated].
const TABLE1: usize = 0;
/// The calibrated set, the primary one of every study after the first.
const CALIBRATED: usize = 1;

/// The driver's limit [V].
const V_MAX: f64 = 150.0;
/// How long each control run lasts: long enough for the uncontrolled link to settle to 2%.
const CONTROL_TIME: f64 = 60.0;

/// A driver of the piezo actuator.
#[derive(Clone, Copy)]
struct Driver {
    /// Short key for file names.
    key: &'static str,
    /// The name the tables and plots show.
    name: &'static str,
    /// Its lower voltage limit [V] (the upper one is [`V_MAX`]).
    v_min: f64,
    /// Whether it applies only E ≥ 0 (the paper's one-sided case).
    one_sided: bool,
}

const DRIVERS: [Driver; 2] = [
    Driver {
        key: "one_sided",
        name: "one-sided (0…150 V)",
        v_min: 0.0,
        one_sided: true,
    },
    Driver {
        key: "both_sides",
        name: "both sides (±150 V)",
        v_min: -V_MAX,
        one_sided: false,
    },
];

/// A strain in µε.
fn us(strain: f64) -> f64 {
    strain * 1e6
}

/// A progress line on stderr, with the time since the demo started.
fn progress(msg: &str, started: Instant) {
    eprintln!("demo [{:6.1} s] {msg}", started.elapsed().as_secs_f64());
}

/// (t, scale·y) points up to `t_max`, for a plot.
fn xy(t: &[f64], y: &[f64], scale: f64, t_max: f64) -> Vec<(f64, f64)> {
    t.iter()
        .zip(y)
        .take_while(|(t, _)| **t <= t_max + 1e-12)
        .map(|(&t, &y)| (t, y * scale))
        .collect()
}

/// Runs studies 1–9 and writes `out/report.md`; returns the terminal summary.
pub fn run_all(fmu: &Fmu, fmu_path: &Path, out: &Path, started: Instant) -> Result<String, String> {
    let mut report = Report::new();
    let mut results = Results::new();
    results.profiles = moves::profile_samples()?;
    let _ = write!(
        report,
        "# FlexibleLinkPiezo: the paper's studies through the FMU\n\n\
         Written by `cargo fmu demo`. Every simulated number below comes from the packed \
         `{}` (GUID `{}`), unzipped and loaded as an FMI 2.0 Co-Simulation master loads it: \
         `fmi2Instantiate` with the packed description's GUID, parameters set by the value \
         references read from the packed `modelDescription.xml`, `fmi2DoStep` at 1 ms. \
         The one exception is the mode shapes of study 1, which the FMU does not expose: they \
         come from the model library (`flexible-link-piezo`, the code the FMU wraps). The \
         paper's figures appear only where labelled *paper*.\n\n",
        fmu_path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("FMU"),
        fmu.guid()
    );

    progress("study 1: natural frequencies and calibration", started);
    let study1 = modes::run(fmu)?;
    modes::write(&study1, &mut report);
    let sets = study1.sets.clone();
    results.study1 = Some(study1);
    let primary = &sets[CALIBRATED];
    progress("study 2: free vibration and FFT", started);
    let study2 = free_vibration::run(fmu, &sets)?;
    free_vibration::write(&study2, &mut report);
    results.study2 = Some(study2);
    progress("study 3: the 90° move (profile B by bisection)", started);
    let study3 = moves::run(fmu, &sets)?;
    moves::write(&study3, &sets, &mut report);
    let fast = moves::fast_durations(&study3);
    results.study3 = Some(study3);
    // Studies 4, 5, 7 and 8 close their loops through the controller and motion FMUs.
    let beside = fmu_path.parent().unwrap_or(Path::new("."));
    let system = System::open(fmu, beside);
    if let Ok(system) = &system {
        progress("study 4: P control", started);
        let study4 = control::run(system, &sets, &fast, started)?;
        control::write(&study4, &sets, &fast, &mut report);
        results.study4 = Some(study4);
        progress("study 5: gain study", started);
        let study5 = gains::run(system, primary, fast[CALIBRATED], started)?;
        gains::write(&study5, &mut report);
        results.study5 = Some(study5);
    }
    progress("study 6: Campbell diagram", started);
    let study6 = campbell::run(fmu, primary, fast[CALIBRATED])?;
    campbell::write(&study6, &mut report);
    results.study6 = Some(study6);
    match &system {
        Ok(system) => {
            progress("study 7: controllers through the three FMUs", started);
            let study7 = controllers::run(system, &sets, started)?;
            controllers::write(&study7, &sets, &mut report);
            results.study7 = Some(study7);
            progress("study 8: the paper's P-control cut", started);
            let study8 = paper_numbers::run(system, &sets, &fast)?;
            paper_numbers::write(&study8, &mut report);
            results.study8 = Some(study8);
            if beside.join("ServoMotor.fmu").is_file() {
                progress("study 9: the servo on the torque-driven hub", started);
                let study9 = servo::run(system, beside, &sets)?;
                servo_report::write(&study9, &mut report);
                results.study9 = Some(study9);
            } else {
                let _ = write!(
                    report,
                    "## 9. The motor in the loop\n\nStudy 9 not run: `ServoMotor.fmu` is not \
                     beside the plant's; `cargo fmu build` packs it.\n\n"
                );
            }
        }
        Err(e) => {
            let _ = write!(
                report,
                "## 4.–9. Control\n\nStudies 4, 5, 7, 8 and 9 not run: the controller and motion \
                 FMUs are not beside the plant's ({e}); `cargo fmu build` packs all three.\n\n"
            );
        }
    }

    let _ = write!(
        report,
        "---\nThe whole demo took {:.1} s. Re-running `cargo fmu demo` replaces this directory.\n",
        started.elapsed().as_secs_f64()
    );
    results.write(out)?;
    report.save(out)?;
    Ok(report.summary().to_string())
}

//! The files the FMI cross-check rules (version 4.1, section 9.1.4) ask an exporting tool to
//! publish beside each FMU, written by `cargo fmu build` from the project's own run:
//!
//! ```text
//! <dir of the .fmu>/crosscheck/fmus/<2.0|3.0>/cs/linux64/cargo-fmu/<version>/<model>/
//!     <model>.fmu          a copy of the packed FMU
//!     <model>_in.csv       the input signals, sampled at every communication point
//!     <model>_ref.csv      the outputs the packed FMU computes from those inputs
//!     <model>_ref.opt      StartTime, StopTime, StepSize, RelTol, OutputIntervalLength
//!     ReadMe.md            the scenario, how the reference was made, how to compare with it
//! ```
//!
//! The reference is computed by the packed FMU itself: the `.fmu` just written is opened by the
//! tool's importer ([`crate::importer`], over the `fmi` crate), which loads its
//! `binaries/linux64/<model>.so` and calls the exported FMI 2.0 functions as any importer does;
//! the model library this tool links for other purposes is not called. The FMI 3.0 archive's
//! reference is computed the same way through its fmi3 functions ([`crate::fmi3_run`]), on
//! the same inputs, and its files go under `fmus/3.0/` beside the FMI 2.0 ones.
//!
//! The scenario is the 90° cycloidal move of the motor followed, during the free vibration, by a
//! smooth voltage pulse on the actuator. Both inputs are continuous (no jump on a communication
//! point), so importers that resolve a jump differently (left or right value) still agree.

use fmi2_description::ModelDescription;
use fmi2_importer::{Fmu, Instance};
use motion_laws::{Profile, Shape};
use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Tool name and the directory levels of the cross-check repository layout.
const TOOL_NAME: &str = "cargo-fmu";

/// Which of the FMU's two archives the files are for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Version {
    /// The FMI 2.0 archive, run through fmi2-importer.
    Fmi2,
    /// The FMI 3.0 archive, run through [`crate::fmi3_run`].
    Fmi3,
}

impl Version {
    /// The directory level and the version as the ReadMe names it.
    fn name(self) -> &'static str {
        match self {
            Version::Fmi2 => "2.0",
            Version::Fmi3 => "3.0",
        }
    }

    /// The archive's platform directory.
    fn binaries(self) -> &'static str {
        match self {
            Version::Fmi2 => "linux64",
            Version::Fmi3 => "x86_64-linux",
        }
    }

    /// The calls of the reference run, for the ReadMe.
    fn calls(self) -> &'static str {
        match self {
            Version::Fmi2 => {
                "the FMI 2.0 functions (fmi2Instantiate, fmi2SetupExperiment, \
                 fmi2EnterInitializationMode, fmi2ExitInitializationMode, then for each \
                 communication point t_k: fmi2SetReal of the two inputs' samples at t_k, \
                 fmi2DoStep(t_k, 1 ms), fmi2GetReal of the outputs)"
            }
            Version::Fmi3 => {
                "the FMI 3.0 functions (fmi3InstantiateCoSimulation with eventModeUsed = \
                 false, fmi3EnterInitializationMode, fmi3ExitInitializationMode, then for each \
                 communication point t_k: fmi3SetFloat64 of the two inputs' samples at t_k, \
                 fmi3DoStep(t_k, 1 ms), fmi3GetFloat64 of the outputs)"
            }
        }
    }
}

/// What the reference run needs of an instance, in either version.
trait Sim {
    fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String>;
    fn get_real(&mut self, vr: u32) -> Result<f64, String>;
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String>;
}

impl Sim for Instance<'_> {
    fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String> {
        Instance::set_real(self, vr, x)
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        Instance::get_real(self, vr)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        Instance::do_step(self, t, h)
    }
}

impl Sim for crate::fmi3_run::Instance {
    fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String> {
        crate::fmi3_run::Instance::set_real(self, vr, x)
    }
    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        crate::fmi3_run::Instance::get_real(self, vr)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        crate::fmi3_run::Instance::do_step(self, t, h)
    }
}
const FMI_TYPE: &str = "cs";
const PLATFORM: &str = "linux64";

const START_TIME: f64 = 0.0;
const STOP_TIME: f64 = 2.0;
/// Communication points per second: the step is 1 ms, and t_k = k / 1000 is the double nearest
/// to k ms, so the times print as short decimals.
const STEPS_PER_SECOND: u32 = 1000;
/// Relative tolerance for comparisons with the reference (the FMU's integrator is exact for an
/// input held over each step and takes no tolerance; see the ReadMe).
const REL_TOL: f64 = 1e-6;

/// The move: θ̈(t) = (2π Θ / T²) sin(2π t / T) for 0 ≤ t < T, then 0, takes the motor from rest
/// through Θ back to rest.
const MOVE_ANGLE: f64 = FRAC_PI_2;
const MOVE_TIME: f64 = 0.5;
/// The voltage pulse: E(t) = E0 sin²(π (t − t0) / τ) for t0 ≤ t ≤ t0 + τ, else 0.
const PULSE_START: f64 = 1.0;
const PULSE_LENGTH: f64 = 0.2;
const PULSE_VOLTS: f64 = 50.0;

const MOTOR_ACCELERATION: &str = "motor_acceleration";
const ACTUATOR_VOLTAGE: &str = "actuator_voltage";
/// The torque-mode input; the scenario keeps the hub prescribed (hub_drive = 1), so it is 0.
const DRIVE_TORQUE: &str = "drive_torque";

fn motor_acceleration(t: f64) -> f64 {
    // The profile only (the motion crate's closed form, as the demo uses it), not the model.
    Profile::new(Shape::Cycloidal, MOVE_ANGLE, MOVE_TIME, 0.0)
        .expect("motor_acceleration: MOVE_ANGLE and MOVE_TIME make a valid move")
        .acceleration_at(t)
}

fn actuator_voltage(t: f64) -> f64 {
    if (PULSE_START..=PULSE_START + PULSE_LENGTH).contains(&t) {
        let s = (PI * (t - PULSE_START) / PULSE_LENGTH).sin();
        PULSE_VOLTS * s * s
    } else {
        0.0
    }
}

/// The communication points t_0 = StartTime … t_n = StopTime.
fn times() -> Vec<f64> {
    let n = ((STOP_TIME - START_TIME) * f64::from(STEPS_PER_SECOND)).round() as u32;
    (0..=n)
        .map(|k| START_TIME + f64::from(k) / f64::from(STEPS_PER_SECOND))
        .collect()
}

/// One CSV table by the cross-check rules (appendix B): quoted names in the first line, time
/// first, unquoted numbers that read back to the same doubles.
fn csv(names: &[&str], rows: &[Vec<f64>]) -> String {
    let mut s = String::new();
    let quoted: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
    s.push_str(&quoted.join(","));
    s.push('\n');
    for row in rows {
        let cells: Vec<String> = row
            .iter()
            .enumerate()
            // Time as the shortest decimal ("0.125"); values in exponent form ("-1.25e-4"),
            // both valid C floating-point literals and exact round trips.
            .map(|(i, v)| {
                if i == 0 {
                    format!("{v:?}")
                } else {
                    format!("{v:e}")
                }
            })
            .collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

/// The outputs of the packed FMU over the scenario: one row per communication point, the
/// outputs after the step that ends there (at t_0, after initialisation). Each input sample is
/// set at its communication point and held over the step that starts there.
fn reference_run(
    fmu: &Path,
    version: Version,
    outputs: &[&str],
    inputs: &[Vec<f64>],
) -> Result<Vec<Vec<f64>>, String> {
    let names = [MOTOR_ACCELERATION, ACTUATOR_VOLTAGE];
    match version {
        Version::Fmi2 => {
            let fmu = Fmu::open(fmu)?;
            let mut inst = fmu.start("crosscheck_reference", &[], STOP_TIME)?;
            let vr = |n: &&str| fmu.vr(n);
            let in_vr = names.iter().map(vr).collect::<Result<Vec<_>, _>>()?;
            let out_vr = outputs.iter().map(vr).collect::<Result<Vec<_>, _>>()?;
            let rows = drive(&mut inst, &in_vr, &out_vr, inputs)?;
            inst.terminate()?;
            Ok(rows)
        }
        Version::Fmi3 => {
            let mut inst = crate::fmi3_run::Instance::start(fmu, START_TIME, STOP_TIME)?;
            let in_vr = names
                .iter()
                .map(|n| inst.vr(n))
                .collect::<Result<Vec<_>, _>>()?;
            let out_vr = outputs
                .iter()
                .map(|n| inst.vr(n))
                .collect::<Result<Vec<_>, _>>()?;
            let rows = drive(&mut inst, &in_vr, &out_vr, inputs)?;
            inst.terminate()?;
            Ok(rows)
        }
    }
}

/// The scenario's loop, the same calls in either version.
fn drive(
    inst: &mut impl Sim,
    in_vr: &[u32],
    out_vr: &[u32],
    inputs: &[Vec<f64>],
) -> Result<Vec<Vec<f64>>, String> {
    let record = |inst: &mut dyn Sim, t: f64| -> Result<Vec<f64>, String> {
        let mut row = vec![t];
        for &vr in out_vr {
            let v = inst.get_real(vr)?;
            if !v.is_finite() {
                return Err(format!(
                    "the reference run gave a non-finite output at t = {t}"
                ));
            }
            row.push(v);
        }
        Ok(row)
    };
    let mut rows = Vec::with_capacity(inputs.len());
    for (k, row) in inputs.iter().enumerate() {
        let t = row[0];
        inst.set_real(in_vr[0], row[1])?;
        inst.set_real(in_vr[1], row[2])?;
        if k == 0 {
            // Outputs that depend on the inputs directly (actuator_moment) see the first sample.
            rows.push(record(inst, t)?);
        }
        if let Some(next) = inputs.get(k + 1) {
            inst.do_step(t, next[0] - t)?;
            rows.push(record(inst, next[0])?);
        }
    }
    Ok(rows)
}

fn opt_file() -> String {
    format!(
        "StartTime, {START_TIME:?}\nStopTime, {STOP_TIME:?}\nStepSize, {:e}\nRelTol, {REL_TOL:e}\nOutputIntervalLength, {:e}\n",
        1.0 / f64::from(STEPS_PER_SECOND),
        1.0 / f64::from(STEPS_PER_SECOND),
    )
}

fn readme(md: &ModelDescription, fmi: Version, outputs: &[&str], peaks: &[f64]) -> String {
    let model = &md.model_name;
    let fmi_version = fmi.name();
    let binaries = fmi.binaries();
    let calls = fmi.calls();
    let version = md.version.as_deref().unwrap_or("?");
    let mut r = String::new();
    let _ = writeln!(
        r,
        "# {model}.fmu: cross-check reference\n\n\
         FMI {fmi_version} Co-Simulation FMU (platform {PLATFORM}), model version {version}, \
         GUID `{}`, exported by `cargo fmu build` ({TOOL_NAME} {}) of the FlexibleLinkPiezo \
         repository. It models a flexible aluminium link on a servo motor with a piezoelectric \
         actuator near the root and a strain gauge, by finite elements.\n",
        md.guid,
        env!("CARGO_PKG_VERSION"),
    );
    let _ = writeln!(
        r,
        "## The experiment\n\n\
         - Parameters: the start values of `modelDescription.xml` (Model II, with the actuator).\n\
         - Time {START_TIME:?} s to {STOP_TIME:?} s, fixed communication step {} s \
         (`{model}_ref.opt`).\n\
         - Inputs (`{model}_in.csv`, one row per communication point), all continuous:\n\
         \x20 - `{MOTOR_ACCELERATION}` [rad/s2]: a cycloidal move of {:.4} rad (90°) in \
         T = {MOVE_TIME} s, θ̈(t) = (2π·Θ/T²)·sin(2π·t/T) for 0 ≤ t < T, then 0;\n\
         \x20 - `{ACTUATOR_VOLTAGE}` [V]: a pulse E(t) = {PULSE_VOLTS}·sin²(π·(t − {PULSE_START})/{PULSE_LENGTH}) \
         for {PULSE_START} s ≤ t ≤ {} s, else 0;\n\
         \x20 - `{DRIVE_TORQUE}` [N.m]: 0 (ignored: the hub's motion is prescribed).\n",
        1.0 / f64::from(STEPS_PER_SECOND),
        MOVE_ANGLE,
        PULSE_START + PULSE_LENGTH,
    );
    let _ = writeln!(
        r,
        "## How the reference was computed\n\n\
         `{model}_ref.csv` holds the outputs of this very FMU: `cargo fmu build` unpacks the \
         `.fmu` it has just written, loads `binaries/{binaries}/{model}.so` and drives it \
         through {calls}. Each input is therefore held at its sample over the \
         step that starts there; no input derivatives are set. The first row is the state after \
         initialisation with the first input samples set.\n\n\
         The FMU integrates its modal equations exactly for an input held over a step, so the \
         result does not depend on a solver tolerance; `RelTol` in `{model}_ref.opt` is the \
         tolerance to compare with.\n"
    );
    let _ = writeln!(
        r,
        "## Comparing with the reference\n\n\
         An importer that sets the samples of `{model}_in.csv` at the communication points and \
         steps by 1 ms (what `fmpy.simulate_fmu` and `fmi-sim` do by default) runs the same \
         binary on the same numbers: its outputs agree with `{model}_ref.csv` to rounding. The \
         repository's tests require |y − y_ref| ≤ {REL_TOL:e} × max|y_ref| at every row for \
         every output; for scale, the peaks of the reference are:\n"
    );
    let _ = writeln!(r, "| output | max abs value |\n|---|---|");
    for (n, p) in outputs.iter().zip(peaks) {
        let unit = md
            .variables
            .iter()
            .find(|v| v.name == *n)
            .and_then(|v| v.unit.clone())
            .filter(|u| u != "1")
            .unwrap_or_default();
        let _ = writeln!(r, "| `{n}` | {} |", format!("{p:.6e} {unit}").trim_end());
    }
    let interpolation = match fmi {
        Version::Fmi2 => format!(
            "An importer that instead interpolates the inputs linearly within each step \
             (through fmi2SetRealInputDerivatives; `{model}` supports it) solves a slightly \
             different problem and differs by more than that tolerance; so does one that sets \
             each sample one step late. Neither is a fault of the FMU."
        ),
        Version::Fmi3 => "An importer that sets each sample one step late solves a different \
             problem and differs by more than that tolerance; that is no fault of the FMU. The \
             FMI 2.0 archive's reference, computed by the same binary through its fmi2 \
             functions, has the same numbers bit for bit."
            .to_string(),
    };
    let _ = writeln!(r, "\n{interpolation}\n");
    let _ = writeln!(
        r,
        "## Files\n\n\
         - `{model}.fmu`: the FMU.\n\
         - `{model}_in.csv`: the input signals.\n\
         - `{model}_ref.csv`: the reference outputs, every output of the FMU at every \
         communication point.\n\
         - `{model}_ref.opt`: StartTime, StopTime, StepSize, RelTol, OutputIntervalLength.\n\
         - `ReadMe.md`: this file."
    );
    r
}

/// Writes the cross-check files of the archive `fmu` of `version` (described by `md`) into
/// `<dir>/crosscheck/fmus/<version>/cs/linux64/cargo-fmu/<tool version>/<model>/`; the
/// reference rows, for comparison.
pub fn write_version(
    fmu: &Path,
    md: &ModelDescription,
    version: Version,
    dir: &Path,
) -> Result<(PathBuf, Vec<Vec<f64>>), String> {
    let model = md.model_name.as_str();
    let inputs: Vec<&str> = md
        .variables
        .iter()
        .filter(|v| v.causality == "input")
        .map(|v| v.name.as_str())
        .collect();
    if inputs != [MOTOR_ACCELERATION, ACTUATOR_VOLTAGE, DRIVE_TORQUE] {
        return Err(format!(
            "crosscheck: the scenario drives {MOTOR_ACCELERATION}, {ACTUATOR_VOLTAGE} and {DRIVE_TORQUE}, but the inputs are {inputs:?}"
        ));
    }
    let outputs: Vec<&str> = md
        .variables
        .iter()
        .filter(|v| v.causality == "output")
        .map(|v| v.name.as_str())
        .collect();

    let input_rows: Vec<Vec<f64>> = times()
        .into_iter()
        .map(|t| vec![t, motor_acceleration(t), actuator_voltage(t), 0.0])
        .collect();
    let ref_rows = reference_run(fmu, version, &outputs, &input_rows)?;
    let peaks: Vec<f64> = (1..=outputs.len())
        .map(|j| ref_rows.iter().map(|r| r[j].abs()).fold(0.0, f64::max))
        .collect();

    let base = dir
        .join("crosscheck/fmus")
        .join(version.name())
        .join(FMI_TYPE)
        .join(PLATFORM)
        .join(TOOL_NAME)
        .join(env!("CARGO_PKG_VERSION"))
        .join(model);
    std::fs::create_dir_all(&base).map_err(|e| format!("cannot create {}: {e}", base.display()))?;
    let mut in_names = vec!["time"];
    in_names.extend(&inputs);
    let mut ref_names = vec!["time"];
    ref_names.extend(&outputs);
    let files = [
        (format!("{model}_in.csv"), csv(&in_names, &input_rows)),
        (format!("{model}_ref.csv"), csv(&ref_names, &ref_rows)),
        (format!("{model}_ref.opt"), opt_file()),
        (
            "ReadMe.md".to_string(),
            readme(md, version, &outputs, &peaks),
        ),
    ];
    let fmu_bytes =
        std::fs::read(fmu).map_err(|e| format!("cannot read {}: {e}", fmu.display()))?;
    let files: Vec<(String, &[u8])> = files
        .iter()
        .map(|(n, t)| (n.clone(), t.as_bytes()))
        .chain([(format!("{model}.fmu"), fmu_bytes.as_slice())])
        .collect();
    for (name, data) in files {
        // Written beside and renamed, so that a reader never sees half a file.
        let path = base.join(&name);
        let part = base.join(format!("{name}.part"));
        std::fs::write(&part, data)
            .and_then(|()| std::fs::rename(&part, &path))
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    println!(
        "cross-check files written: {} ({} rows, peak |strain| {:.3e})",
        base.display(),
        ref_rows.len(),
        outputs
            .iter()
            .position(|n| *n == "strain")
            .map_or(f64::NAN, |j| peaks[j]),
    );
    Ok((base, ref_rows))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inputs_are_continuous_and_the_move_ends_at_rest_at_ninety_degrees() {
        // Continuity at the ends of the move and the pulse: no jump a master could resolve two ways.
        for t in [0.0, MOVE_TIME] {
            assert!(
                motor_acceleration(t).abs() < 1e-12 && motor_acceleration(t - 1e-9).abs() < 1e-6
            );
        }
        for t in [PULSE_START, PULSE_START + PULSE_LENGTH] {
            assert!(actuator_voltage(t).abs() < 1e-12 && actuator_voltage(t + 1e-9).abs() < 1e-6);
        }
        // Integrated finely (trapezoid, 10 µs), the acceleration takes the motor from rest
        // through π/2 back to rest.
        let n = 100_000;
        let h = 1.0 / f64::from(n);
        let (mut w, mut th) = (0.0, 0.0);
        for k in 0..n {
            let t = f64::from(k) * h;
            let w_next = w + 0.5 * h * (motor_acceleration(t) + motor_acceleration(t + h));
            th += 0.5 * h * (w + w_next);
            w = w_next;
        }
        assert!(w.abs() < 1e-9, "{w}");
        assert!((th - FRAC_PI_2).abs() < 1e-8, "{th}");
        let ts = times();
        assert_eq!(ts.len(), 2001);
        assert_eq!(ts[1], 0.001);
        assert_eq!(*ts.last().unwrap(), STOP_TIME);
    }

    #[test]
    fn csv_reads_back_to_the_same_doubles() {
        let rows = vec![
            vec![0.0, 0.0, -1.2345678901234567e-7],
            vec![0.001, 1e300, 3.0],
        ];
        let text = csv(&["time", "a", "b"], &rows);
        let mut lines = text.lines();
        assert_eq!(lines.next(), Some("\"time\",\"a\",\"b\""));
        for (line, row) in lines.zip(&rows) {
            let back: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            assert_eq!(&back, row);
        }
        assert!(text.lines().nth(1).unwrap().starts_with("0.0,0e0,"));
    }
}

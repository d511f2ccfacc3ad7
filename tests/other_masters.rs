//! The packed FMU through the `fmi` crate's importer (rust-fmi 0.8, FMI 2.0 only), which opens
//! `target/fmu/FlexibleLinkPiezo.fmu` by itself (unzip, description, dlopen), and runs the
//! cross-check scenario of `cargo fmu build` — the 90° cycloidal move and, later, a voltage pulse
//! — from the published `FlexibleLinkPiezo_in.csv`.
//!
//! The reference is `FlexibleLinkPiezo_ref.csv`, which `cargo fmu build` computed when it packed
//! the FMU, through the workspace's importer (`crates/fmi2-importer`, over the same crate but a
//! different driving loop); fmpy and fmi-sim (tests/python) compare with the same file. Every output
//! must agree within the cross-check tolerance, `RelTol` of `_ref.opt` (1e-6) times the output's
//! peak. Why that tolerance: both masters run the same binary on the same input samples; the one
//! freedom left to a master, how it rounds the step sizes t[k+1] − t[k], changes the strain by
//! about 1e-9 of its peak (the exact propagator of the stiffest modes is a function of h's bits),
//! while a master that handles the inputs differently — a sample set one step late, a ramp
//! within the step — is off by 1e-2 of the peak. The last test shows that the comparison sees
//! such a master.
//!
//! Independently of the reference, the motor outputs are checked against the exact integrals of
//! the held input table.
//!
//! The FMU (and the cross-check files) are rebuilt first with `cargo run --release -p fmu --
//! build`; set `FLEXIBLE_LINK_PIEZO_FMU` to use a given `.fmu` (its cross-check files are read
//! from beside it).

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::{FmiImport, FmiInstance};
use std::path::{Path, PathBuf};
use testkit::packed::packed_fmu;

const MODEL: &str = "FlexibleLinkPiezo";

/// `<dir of the .fmu>/crosscheck/fmus/2.0/cs/linux64/<tool>/<version>/<model>`: exactly one.
fn crosscheck_dir(fmu: &Path) -> PathBuf {
    let platform = fmu.parent().unwrap().join("crosscheck/fmus/2.0/cs/linux64");
    let mut found = Vec::new();
    for tool in std::fs::read_dir(&platform)
        .unwrap_or_else(|e| panic!("no cross-check files at {}: {e}", platform.display()))
    {
        for version in std::fs::read_dir(tool.unwrap().path()).unwrap() {
            let dir = version.unwrap().path().join(MODEL);
            if dir.is_dir() {
                found.push(dir);
            }
        }
    }
    assert_eq!(
        found.len(),
        1,
        "expected one cross-check directory: {found:?}"
    );
    found.pop().unwrap()
}

/// A CSV table by the cross-check rules: quoted names, then rows of numbers.
struct Table {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Table {
    fn read(path: &Path) -> Table {
        let text = std::fs::read_to_string(path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let mut lines = text.lines();
        let names = lines
            .next()
            .expect("a header line")
            .split(',')
            .map(|n| {
                assert!(n.starts_with('"') && n.ends_with('"'), "unquoted name {n}");
                n.trim_matches('"').to_string()
            })
            .collect::<Vec<_>>();
        let rows = lines
            .map(|l| {
                let row: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
                assert_eq!(row.len(), names.len(), "{l}");
                row
            })
            .collect();
        Table { names, rows }
    }

    fn column(&self, name: &str) -> Vec<f64> {
        let j = self
            .names
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name}"));
        self.rows.iter().map(|r| r[j]).collect()
    }
}

fn ref_opt(path: &Path, key: &str) -> f64 {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .filter_map(|l| l.split_once(','))
        .find(|(k, _)| k.trim() == key)
        .unwrap_or_else(|| panic!("no {key} in {}", path.display()))
        .1
        .trim()
        .parse()
        .unwrap()
}

/// Runs the FMU with the `fmi` crate: the input samples of `inputs` (delayed by `delay` rows)
/// set at each communication point and held over the step; returns a table of `outputs` with
/// one row per communication point.
fn run_with_fmi_crate(fmu: &Path, inputs: &Table, outputs: &[String], delay: usize) -> Table {
    let import: Fmi2Import = fmi::import::from_path(fmu).expect("the fmi crate opens the .fmu");
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    let vr = |name: &str| {
        md.model_variable_by_name(name)
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .value_reference
    };
    let in_names = &inputs.names[1..];
    let in_vrs: Vec<u32> = in_names.iter().map(|n| vr(n)).collect();
    let out_vrs: Vec<u32> = outputs.iter().map(|n| vr(n)).collect();
    let t: Vec<f64> = inputs.column("time");
    let stop = *t.last().unwrap();

    let mut inst: InstanceCS = import
        .instantiate_cs("other_masters", false, false)
        .expect("fmi2Instantiate");
    // setupExperiment + enterInitializationMode, as the fmi crate pairs them.
    FmiInstance::enter_initialization_mode(&mut inst, None, t[0], Some(stop))
        .expect("initialization");
    FmiInstance::exit_initialization_mode(&mut inst).expect("fmi2ExitInitializationMode");

    let sample = |k: usize| -> Vec<f64> {
        if k < delay {
            vec![0.0; in_vrs.len()]
        } else {
            inputs.rows[k - delay][1..].to_vec()
        }
    };
    let mut out = vec![0.0; out_vrs.len()];
    let mut rows = Vec::with_capacity(t.len());
    let mut record = |inst: &mut InstanceCS, time: f64, rows: &mut Vec<Vec<f64>>| {
        Common::get_real(inst, &out_vrs, &mut out).expect("fmi2GetReal");
        let mut row = vec![time];
        row.extend(&out);
        rows.push(row);
    };
    for k in 0..t.len() {
        Common::set_real(&mut inst, &in_vrs, &sample(k)).expect("fmi2SetReal");
        if k == 0 {
            record(&mut inst, t[0], &mut rows);
        }
        if k + 1 < t.len() {
            CoSimulation::do_step(&inst, t[k], t[k + 1] - t[k], true)
                .unwrap_or_else(|e| panic!("fmi2DoStep at t = {}: {e}", t[k]));
            record(&mut inst, t[k + 1], &mut rows);
        }
    }
    FmiInstance::terminate(&mut inst).expect("fmi2Terminate");
    let mut names = vec!["time".to_string()];
    names.extend(outputs.iter().cloned());
    Table { names, rows }
}

/// max_t |run − ref| / max_t |ref| for `name`, the time axes checked equal.
fn relative_difference(run: &Table, reference: &Table, name: &str) -> f64 {
    let (t, t_ref) = (run.column("time"), reference.column("time"));
    assert_eq!(t.len(), t_ref.len());
    assert!(t.iter().zip(&t_ref).all(|(a, b)| (a - b).abs() < 1e-12));
    let (y, y_ref) = (run.column(name), reference.column(name));
    let peak = y_ref.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(peak > 0.0, "{name} is identically zero in the reference");
    let worst = y
        .iter()
        .zip(&y_ref)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    worst / peak
}

struct Scenario {
    fmu: &'static Path,
    inputs: Table,
    reference: Table,
    rel_tol: f64,
}

fn scenario() -> Scenario {
    let fmu = packed_fmu();
    let dir = crosscheck_dir(fmu);
    let inputs = Table::read(&dir.join(format!("{MODEL}_in.csv")));
    let reference = Table::read(&dir.join(format!("{MODEL}_ref.csv")));
    let rel_tol = ref_opt(&dir.join(format!("{MODEL}_ref.opt")), "RelTol");
    assert!(rel_tol > 0.0 && rel_tol <= 1e-6, "RelTol {rel_tol}");
    assert_eq!(
        inputs.names,
        [
            "time",
            "motor_acceleration",
            "actuator_voltage",
            "drive_torque"
        ]
    );
    Scenario {
        fmu,
        inputs,
        reference,
        rel_tol,
    }
}

#[test]
fn fmi_crate_agrees_with_the_reference_on_every_output() {
    let s = scenario();
    let outputs = s.reference.names[1..].to_vec();
    assert!(outputs.iter().any(|n| n == "strain"));
    let run = run_with_fmi_crate(s.fmu, &s.inputs, &outputs, 0);
    for name in &outputs {
        let d = relative_difference(&run, &s.reference, name);
        eprintln!("fmi crate vs _ref.csv: {name}: max |difference| / peak = {d:.2e}");
        assert!(
            d <= s.rel_tol,
            "{name}: the fmi crate's run differs from the reference by {d:.2e} of the peak"
        );
    }

    // Independent of the reference: held over each step, the acceleration table integrates
    // exactly to w[k+1] = w[k] + h a[k], θ[k+1] = θ[k] + h w[k] + h² a[k] / 2; a rest-to-rest
    // move of π/2 (less ~2e-5 rad: the samples of the sine under-integrate it).
    let (t, a) = (
        s.inputs.column("time"),
        s.inputs.column("motor_acceleration"),
    );
    let (speed, angle) = (run.column("motor_speed"), run.column("motor_angle"));
    let (mut w, mut th) = (0.0, 0.0);
    for k in 0..t.len() - 1 {
        let h = t[k + 1] - t[k];
        th += h * w + 0.5 * h * h * a[k];
        w += h * a[k];
        assert!(
            (speed[k + 1] - w).abs() < 1e-12,
            "motor_speed at {}",
            t[k + 1]
        );
        assert!(
            (angle[k + 1] - th).abs() < 1e-12,
            "motor_angle at {}",
            t[k + 1]
        );
    }
    assert!((th - std::f64::consts::FRAC_PI_2).abs() < 5e-5, "{th}");
    assert!(w.abs() < 1e-12, "{w}");
}

#[test]
fn the_comparison_sees_a_master_that_sets_the_inputs_one_step_late() {
    let s = scenario();
    let outputs = vec!["strain".to_string()];
    let late = run_with_fmi_crate(s.fmu, &s.inputs, &outputs, 1);
    let d = relative_difference(&late, &s.reference, "strain");
    eprintln!("fmi crate, inputs one step late: max |strain - ref| / peak = {d:.2e}");
    assert!(
        d > 100.0 * s.rel_tol,
        "a one-step delay moved the strain by only {d:.2e} of its peak"
    );
}

//! `cargo fmu linearize`: the plant's exact linear model (A, B, C, D) and its zero-order-hold
//! discretisation (Φ, Γ) for given parameters, written as JSON and CSV with a README telling
//! how to load them.

use std::path::{Path, PathBuf};

use clap::{value_parser, Arg, ArgAction, ArgMatches, Command};
use flexible_link_model::linear::{DiscreteModel, LinearModel, INPUT_NAMES, OUTPUT_NAMES};
use flexible_link_model::{Parameters, Preset};
use nalgebra::DMatrix;
use serde_json::json;

/// The subcommand's arguments.
pub fn command() -> Command {
    Command::new("linearize")
        .about("Write the plant's exact linear model A, B, C, D and its discrete Φ, Γ (JSON, CSV)")
        .arg(
            Arg::new("model")
                .long("model")
                .value_parser(value_parser!(u8).range(1..=2))
                .default_value("2")
                .help("Model preset: 1 (no actuator) or 2 (with the piezo actuator)"),
        )
        .arg(
            Arg::new("link-area-moment")
                .long("link-area-moment")
                .value_parser(value_parser!(f64))
                .help("The link's area moment Iz [m4] (default: Table I's 2.75e-12)"),
        )
        .arg(
            Arg::new("speed")
                .long("speed")
                .value_parser(value_parser!(f64))
                .default_value("0")
                .help("Constant motor speed of the operating point [rad/s]"),
        )
        .arg(
            Arg::new("stiffening")
                .long("stiffening")
                .action(ArgAction::SetTrue)
                .help("Include the geometric (centrifugal) stiffening"),
        )
        .arg(
            Arg::new("step")
                .long("step")
                .value_parser(value_parser!(f64))
                .default_value("0.001")
                .help("Step h of the discrete model [s]"),
        )
        .arg(
            Arg::new("modes")
                .long("modes")
                .value_parser(value_parser!(usize))
                .help("Keep only the N lowest modes (default: all)"),
        )
        .arg(
            Arg::new("format")
                .long("format")
                .value_parser(["json", "csv", "both"])
                .default_value("both")
                .help("Output format"),
        )
        .arg(
            Arg::new("out")
                .long("out")
                .value_parser(value_parser!(PathBuf))
                .help("Output directory (default: <target>/linear)"),
        )
}

/// The parameters the options describe.
pub fn parameters(m: &ArgMatches) -> Parameters {
    let mut p = match m.get_one::<u8>("model").copied() {
        Some(1) => Parameters::model_i(),
        _ => Parameters::model_ii(),
    };
    if let Some(&iz) = m.get_one::<f64>("link-area-moment") {
        p.link.area_moment = iz;
    }
    p.geometric_stiffening = m.get_flag("stiffening");
    p
}

fn rows(m: &DMatrix<f64>) -> Vec<Vec<f64>> {
    m.row_iter().map(|r| r.iter().copied().collect()).collect()
}

/// State names q[1..n], q_dot[1..n] (1-based as the FMU's arrays are).
fn state_names(n: usize) -> Vec<String> {
    (1..=n)
        .map(|i| format!("q[{i}]"))
        .chain((1..=n).map(|i| format!("q_dot[{i}]")))
        .collect()
}

/// The JSON document: the matrices as arrays of rows, with the names of their rows and columns.
pub fn to_json(params: &Parameters, lm: &LinearModel, dm: &DiscreteModel) -> serde_json::Value {
    let n = lm.mode_count();
    json!({
        "description": "Exact linear model of FlexibleLinkPiezo in the modal coordinates of the \
                        resting beam (docs/MODEL.md): dx/dt = A x + B u, y = C x + D u; \
                        x[k+1] = Phi x[k] + Gamma u[k] with u held over each step. Valid while \
                        actuator_voltage stays within [voltage_min, voltage_max].",
        "model": match params.preset { Preset::ModelI => 1, Preset::ModelII => 2 },
        "link_area_moment": params.link.area_moment,
        "geometric_stiffening": params.geometric_stiffening,
        "motor_speed": lm.motor_speed,
        "step": dm.step,
        "modes": n,
        "natural_frequencies_at_rest_hz": lm.omega2.iter()
            .map(|w2| w2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI)).collect::<Vec<_>>(),
        "modal_damping": lm.damping.iter().copied().collect::<Vec<_>>(),
        "states": state_names(n),
        "inputs": INPUT_NAMES,
        "outputs": OUTPUT_NAMES,
        "A": rows(&lm.a),
        "B": rows(&lm.b),
        "C": rows(&lm.c),
        "D": rows(&lm.d),
        "Phi": rows(&dm.phi),
        "Gamma": rows(&dm.gamma),
    })
}

/// A matrix as CSV, each value with the digits that read back to the same f64.
pub fn to_csv(m: &DMatrix<f64>) -> String {
    let mut s = String::new();
    for r in m.row_iter() {
        let line: Vec<String> = r.iter().map(|x| format!("{x:e}")).collect();
        s.push_str(&line.join(","));
        s.push('\n');
    }
    s
}

const README: &str = "# FlexibleLinkPiezo: exact linear model

Written by `cargo fmu linearize`. State x = [q; q_dot] over the mass-normalised modes of the
resting beam (docs/MODEL.md), inputs u = [motor_acceleration, actuator_voltage], outputs
y = [strain, tip_deflection, actuator_moment]:

    dx/dt = A x + B u,        y = C x + D u
    x[k+1] = Phi x[k] + Gamma u[k]   (u held over each step of `step` seconds)

The model holds while the requested actuator_voltage stays within [voltage_min, voltage_max]
(the driver saturates outside) and, away from motor_speed = 0, for small motor accelerations.

`linear_model.json` has every matrix as a list of rows, with the names of states, inputs and
outputs; `A.csv`, `B.csv`, `C.csv`, `D.csv`, `Phi.csv`, `Gamma.csv` hold the same values.

## numpy

```python
import json, numpy as np
m = json.load(open(\"linear_model.json\"))
A, B, C, D, Phi, Gamma = (np.array(m[k]) for k in (\"A\", \"B\", \"C\", \"D\", \"Phi\", \"Gamma\"))
# or: Phi = np.loadtxt(\"Phi.csv\", delimiter=\",\", ndmin=2)
x = np.zeros(A.shape[0])
strain = []
for k in range(1000):             # 1 s of a held 50 V on the actuator
    u = np.array([0.0, 50.0])
    x = Phi @ x + Gamma @ u
    strain.append((C @ x + D @ u)[0])
```

## python-control

```python
import control
sys_c = control.ss(A, B, C, D)               # continuous
sys_d = control.ss(Phi, Gamma, C, D, m[\"step\"])  # discrete, sample time = step
control.damp(sys_c)                          # natural frequencies and damping ratios
```
";

/// Writes the files of one linearisation into `dir`.
pub fn write(
    dir: &Path,
    params: &Parameters,
    lm: &LinearModel,
    dm: &DiscreteModel,
    format: &str,
) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let put = |name: &str, text: String| {
        let path = dir.join(name);
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    };
    if format != "csv" {
        let text =
            serde_json::to_string_pretty(&to_json(params, lm, dm)).map_err(|e| e.to_string())?;
        put("linear_model.json", text + "\n")?;
    }
    if format != "json" {
        for (name, m) in [
            ("A", &lm.a),
            ("B", &lm.b),
            ("C", &lm.c),
            ("D", &lm.d),
            ("Phi", &dm.phi),
            ("Gamma", &dm.gamma),
        ] {
            put(&format!("{name}.csv"), to_csv(m))?;
        }
    }
    put("README.md", README.to_string())
}

/// `cargo fmu linearize [OPTIONS]`; `target` is the default output's parent.
pub fn run(args: &[String], target: &Path) -> Result<(), String> {
    let m = command()
        .no_binary_name(true)
        .try_get_matches_from(args)
        .map_err(|e| e.to_string())?;
    let params = parameters(&m);
    let speed = *m.get_one::<f64>("speed").expect("has a default");
    let step = *m.get_one::<f64>("step").expect("has a default");
    let mut lm = LinearModel::from_parameters(&params, speed).map_err(|e| e.to_string())?;
    if let Some(&n) = m.get_one::<usize>("modes") {
        if n == 0 {
            return Err("--modes 0: keep at least one mode".into());
        }
        lm = lm.truncated(n);
    }
    let dm = lm.discretize(step).map_err(|e| e.to_string())?;
    let dir = m
        .get_one::<PathBuf>("out")
        .cloned()
        .unwrap_or_else(|| target.join("linear"));
    let format = m.get_one::<String>("format").expect("has a default");
    write(&dir, &params, &lm, &dm, format)?;
    println!(
        "linear model written: {} ({} modes, {} states, step {} s)",
        dir.display(),
        lm.mode_count(),
        lm.a.nrows(),
        step
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_values_read_back_exactly() {
        let m = DMatrix::from_row_slice(2, 2, &[0.1, -1.0 / 3.0, 6.02e23, f64::MIN_POSITIVE]);
        let text = to_csv(&m);
        let back: Vec<f64> = text
            .lines()
            .flat_map(|l| l.split(',').map(|v| v.parse::<f64>().unwrap()))
            .collect();
        assert_eq!(back, m.transpose().iter().copied().collect::<Vec<_>>());
    }

    #[test]
    fn options_set_the_parameters_and_bad_values_are_refused() {
        let m = command()
            .no_binary_name(true)
            .try_get_matches_from([
                "--model",
                "1",
                "--link-area-moment",
                "3e-12",
                "--stiffening",
            ])
            .unwrap();
        let p = parameters(&m);
        assert_eq!(
            (p.preset, p.link.area_moment, p.geometric_stiffening),
            (Preset::ModelI, 3e-12, true)
        );
        for bad in [&["--model", "3"][..], &["--step", "x"], &["--modes", "-1"]] {
            assert!(
                command()
                    .no_binary_name(true)
                    .try_get_matches_from(bad)
                    .is_err(),
                "{bad:?}"
            );
        }
        let dir = std::env::temp_dir().join("linearize-refuses");
        let e = run(
            &[
                "--step".into(),
                "0".into(),
                "--out".into(),
                dir.display().to_string(),
            ],
            &dir,
        )
        .unwrap_err();
        assert!(e.contains("step = 0"), "{e}");
    }

    #[test]
    fn json_has_every_matrix_with_consistent_shapes() {
        let p = Parameters::model_ii();
        let lm = LinearModel::from_parameters(&p, 0.0).unwrap().truncated(4);
        let dm = lm.discretize(1e-3).unwrap();
        let v = to_json(&p, &lm, &dm);
        let shape = |k: &str| {
            let r = v[k].as_array().unwrap();
            (r.len(), r[0].as_array().unwrap().len())
        };
        assert_eq!(shape("A"), (8, 8));
        assert_eq!(shape("Phi"), (8, 8));
        assert_eq!((shape("B"), shape("Gamma")), ((8, 2), (8, 2)));
        assert_eq!((shape("C"), shape("D")), ((3, 8), (3, 2)));
        assert_eq!(v["states"].as_array().unwrap().len(), 8);
        assert_eq!(v["outputs"][0], "strain");
    }
}

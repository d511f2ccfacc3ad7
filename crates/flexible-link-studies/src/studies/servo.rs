//! Study 9: the motor in the loop. The showcase move (bang-bang 90° in 0.3 s) is no longer
//! imposed on the hub: the ServoMotor FMU tracks it with PD plus rigid-inertia feedforward and
//! drives the torque-driven plant (`hub_drive` = 2), for servo bandwidths from 2 to 50 Hz, with
//! and without the PPF loop; each run against the same move prescribed, the limit a stiff
//! servo tends to.

use super::{us, xy, TABLE1, V_MAX};
use crate::output::{fmt, fmt_opt, Table};
use crate::plot::{Panel, Series, GREY, PALETTE};
use crate::report::Report;
use crate::results::{RunFigures, RunInput};
use crate::servo_system::{ServoCase, ServoSystem, ServoTrace};
use crate::sim::{ParamSet, H};
use crate::system::{Case, Move, System};
use fmi2_importer::Value;
use serde::Serialize;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// The servo bandwidths ωb/2π swept [Hz].
pub const BANDWIDTHS: [f64; 5] = [2.0, 5.0, 10.0, 20.0, 50.0];
/// How long each run lasts [s]: the residual window [T, T + 2 s) and some settling after it.
const RUN_TIME: f64 = 10.0;
/// A motor rotor for the second sweep, 47 times the link's rigid inertia [kg·m²]: a hub that
/// dominates the inertia the servo sees at every frequency.
const ROTOR_INERTIA: f64 = 0.05;
/// d₁ [N·m/V], the plant FMU's default and the showcase system's.
const D1: f64 = 1e-3;
/// The showcase move of `systems/FlexibleLinkSystem.toml` and `FlexibleLinkServo.toml`.
const SHOWCASE: Move = Move {
    key: "bangbang",
    name: "bang-bang 90° in 0.3 s",
    profile: 2,
    angle: PI / 2.0,
    duration: 0.3,
};

/// The showcase systems' PPF loop for a plant whose first natural frequency is `f1` [Hz].
fn ppf(f1: f64) -> Vec<(&'static str, Value)> {
    vec![
        ("law", Value::Integer(3)),
        ("ppf_gain", Value::Real(2000.0)),
        ("ppf_frequency", Value::Real(f1)),
        ("ppf_damping", Value::Real(0.5)),
    ]
}

/// One servo run's figures.
#[derive(Serialize)]
pub struct ServoRow {
    /// ωb/2π [Hz].
    pub bandwidth_hz: f64,
    /// The plant's hub_inertia, the motor's rotor [kg·m²].
    pub hub_inertia_kg_m2: f64,
    /// The servo's torque limit [N·m].
    pub torque_limit_nm: f64,
    /// Whether the PPF loop ran.
    pub ppf: bool,
    /// max |θ − θ_r| over the run [rad].
    pub tracking_error_rad: f64,
    /// max |hub_torque|, the shaft's torque on the link [N·m].
    pub peak_hub_torque_nm: f64,
    /// max |motor_torque| the servo commanded [N·m].
    pub peak_motor_torque_nm: f64,
    /// Time the servo's torque sat at its limit (`run_metrics::saturation_time`) [s].
    pub torque_saturation_time_s: f64,
    /// The link's figures (strain and voltage).
    pub run: RunFigures,
    /// max |ε − ε_prescribed| over the run, against the prescribed run with the same PPF
    /// setting, as a fraction of that run's peak |ε|.
    pub strain_difference_of_peak: f64,
    /// Set when an FMU refused a step: the message (the figures cover the run up to it).
    pub failure: Option<String>,
    /// The histories, for the plot.
    #[serde(skip)]
    trace: ServoTrace,
}

/// The same move prescribed (`hub_drive` = 1).
#[derive(Serialize)]
pub struct PrescribedRow {
    /// Whether the PPF loop ran.
    pub ppf: bool,
    /// The link's figures.
    pub run: RunFigures,
    /// The rigid link's torque J·max|θ̈_r| [N·m].
    pub rigid_torque_nm: f64,
    #[serde(skip)]
    strain: Vec<f64>,
}

/// Study 9's results.
#[derive(Serialize)]
pub struct ServoResults {
    /// The plant's parameter set (the showcase systems' Table I defaults).
    pub set: String,
    /// The move.
    pub motion: String,
    /// How long each run lasts [s].
    pub run_time_s: f64,
    /// The servo's J, the plant's calculated link_inertia [kg·m²].
    pub inertia_kg_m2: f64,
    /// The servo FMU's default torque limit, that of the runs without a rotor [N·m].
    pub torque_limit_nm: f64,
    /// The rotor of the second sweep [kg·m²]; its torque limit is the default scaled by the
    /// inertia, (rotor + J)/J, the same margin over the rigid-body torque.
    pub rotor_inertia_kg_m2: f64,
    /// The first natural frequency the PPF filter is tuned to [Hz].
    pub ppf_frequency_hz: f64,
    /// Without PPF, then with it, each over [`BANDWIDTHS`].
    pub rows: Vec<ServoRow>,
    /// Without PPF, then with it.
    pub prescribed: Vec<PrescribedRow>,
}

impl ServoResults {
    /// Every run's figures, for the trace files.
    pub fn runs(&self) -> impl Iterator<Item = &RunFigures> {
        self.rows
            .iter()
            .map(|r| &r.run)
            .chain(self.prescribed.iter().map(|r| &r.run))
    }
}

fn record(
    name: String,
    t: &[f64],
    strain: &[f64],
    voltage: &[f64],
    failed: bool,
) -> Result<RunFigures, String> {
    RunFigures::record(RunInput {
        name,
        t,
        step: H,
        strain,
        voltage: Some(voltage),
        move_end: SHOWCASE.duration,
        reference: None,
        limit: Some(V_MAX),
        failed,
    })
}

/// One servo run of (bandwidth [Hz], hub inertia [kg·m²], torque limit [N·m]) against the
/// prescribed run with the same controller.
fn servo_row(
    servo: &ServoSystem,
    set: &ParamSet,
    (bandwidth, hub_inertia, limit): (f64, f64, f64),
    controller: Option<Vec<(&'static str, Value)>>,
    prescribed: &PrescribedRow,
) -> Result<ServoRow, String> {
    let with_ppf = controller.is_some();
    let tr = servo.run(&ServoCase {
        set,
        motion: SHOWCASE,
        bandwidth,
        hub_inertia,
        torque_limit: Some(limit),
        controller,
        piezo_constant: D1,
        voltage_limit: V_MAX,
        duration: RUN_TIME,
        step: H,
    })?;
    let name = format!(
        "servo_{}_{}_{bandwidth}hz",
        if hub_inertia > 0.0 { "rotor" } else { "bare" },
        if with_ppf { "ppf" } else { "open" }
    );
    let difference = tr
        .strain
        .iter()
        .zip(&prescribed.strain)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let error: Vec<f64> = tr
        .angle
        .iter()
        .zip(&tr.reference)
        .map(|(a, r)| a - r)
        .collect();
    Ok(ServoRow {
        bandwidth_hz: bandwidth,
        hub_inertia_kg_m2: hub_inertia,
        torque_limit_nm: limit,
        ppf: with_ppf,
        tracking_error_rad: run_metrics::peak(&error),
        peak_hub_torque_nm: run_metrics::peak(&tr.hub_torque),
        peak_motor_torque_nm: run_metrics::peak(&tr.torque),
        torque_saturation_time_s: run_metrics::saturation_time(&tr.torque, H, limit),
        run: record(name, &tr.t, &tr.strain, &tr.voltage, tr.failure.is_some())?,
        strain_difference_of_peak: difference / prescribed.run.peak_abs_strain,
        failure: tr.failure.clone(),
        trace: tr,
    })
}

/// Runs study 9 on Table I's set.
pub(super) fn run(
    system: &System,
    beside: &std::path::Path,
    sets: &[ParamSet],
) -> Result<ServoResults, String> {
    let set = &sets[TABLE1];
    let servo = ServoSystem::open(system, beside)?;
    let f1 = system.plant_f1(set)?;
    let torque_limit = servo.torque_limit()?;
    let inertia = system
        .plant
        .start(
            "servo_inertia_probe",
            &[("hub_drive", Value::Integer(2))],
            1.0,
        )?
        .real("link_inertia")?;
    let mut prescribed = Vec::new();
    for with_ppf in [false, true] {
        let tr = system.run(&Case::at_1khz(
            set,
            SHOWCASE,
            with_ppf.then(|| ppf(f1)),
            D1,
            V_MAX,
            RUN_TIME,
        ))?;
        if let Some(f) = &tr.failure {
            return Err(format!("servo study, prescribed move: {f}"));
        }
        let name = format!("servo_prescribed_{}", if with_ppf { "ppf" } else { "open" });
        prescribed.push(PrescribedRow {
            ppf: with_ppf,
            run: record(name, &tr.t, &tr.strain, &tr.voltage, false)?,
            rigid_torque_nm: inertia * run_metrics::peak(&tr.acceleration),
            strain: tr.strain,
        });
    }
    let mut rows = Vec::new();
    let rotor_limit = torque_limit * (ROTOR_INERTIA + inertia) / inertia;
    for (hub_inertia, limit) in [(0.0, torque_limit), (ROTOR_INERTIA, rotor_limit)] {
        for (p, with_ppf) in [false, true].into_iter().enumerate() {
            for bandwidth in BANDWIDTHS {
                rows.push(servo_row(
                    &servo,
                    set,
                    (bandwidth, hub_inertia, limit),
                    with_ppf.then(|| ppf(f1)),
                    &prescribed[p],
                )?);
            }
        }
    }
    Ok(ServoResults {
        set: set.name.into(),
        motion: SHOWCASE.name.into(),
        run_time_s: RUN_TIME,
        inertia_kg_m2: inertia,
        torque_limit_nm: torque_limit,
        rotor_inertia_kg_m2: ROTOR_INERTIA,
        ppf_frequency_hz: f1,
        rows,
        prescribed,
    })
}

/// Writes study 9's section: the table, the plot and the stiffest servo against the prescribed
/// move.
pub(super) fn write(results: &ServoResults, report: &mut Report) {
    let _ = write!(
        report,
        "## 9. The motor in the loop: a position servo on the torque-driven hub\n\n\
         The {} ({} set) tracked by `ServoMotor.fmu` instead of imposed: `MotionProfile.fmu`'s \
         θ_r, θ̇_r and θ̈_r (its mean over the coming step) are the servo's references, its \
         `motor_torque` is the plant's `drive_torque` in torque mode (`hub_drive` = 2), and \
         the plant's `motor_angle` and `motor_speed` close the servo's loop, all in the same \
         communication point (the servo's torque depends directly on them), at 1 ms \
         (`systems/FlexibleLinkServo.toml` is this loop at 2 Hz). PD plus rigid-inertia \
         feedforward, J = the plant's `link_inertia` = {:.4e} kg·m², ζ = the FMU's default, \
         |τ| ≤ {} N·m; with PPF: the showcase's filter (ωf = ω₁ = {:.3} Hz, ζf = 0.5, \
         Gp = 2000 N·m), d₁ = {D1} N·m/V, |E| ≤ {V_MAX} V. Each run lasts {} s. *Tracking \
         error*: max |θ − θ_r| at the communication points; *torque saturated*: time at the \
         servo's limit (`run_metrics::saturation_time`); the strain figures as in study 7 \
         (docs/METRICS.md); *Δε vs prescribed*: max |ε − ε_prescribed| over the run as a \
         fraction of the prescribed run's peak, the prescribed run being the same move imposed \
         on the hub (`hub_drive` = 1) with the same PPF setting.\n\n",
        results.motion,
        results.set,
        results.inertia_kg_m2,
        results.torque_limit_nm,
        results.ppf_frequency_hz,
        results.run_time_s,
    );
    let mut t = Table::new(&[
        "rotor [kg·m²]",
        "PPF",
        "servo [Hz]",
        "limit [N·m]",
        "tracking error [mrad]",
        "peak hub torque [N·m]",
        "peak motor torque [N·m]",
        "torque saturated [s]",
        "peak |ε| [µε]",
        "residual RMS [µε]",
        "2% settling [s]",
        "Δε vs prescribed",
    ]);
    let on_off = |p: bool| if p { "PPF" } else { "none" };
    let strain_cells = |run: &RunFigures| {
        [
            fmt(us(run.peak_abs_strain), 1),
            fmt_opt(run.residual_rms_strain.map(us), 2, "—"),
            fmt_opt(run.settling_time_s, 2, &format!("> {}", results.run_time_s)),
        ]
    };
    for r in &results.rows {
        let mut cells = vec![
            format!("{}", r.hub_inertia_kg_m2),
            on_off(r.ppf).into(),
            format!("{}", r.bandwidth_hz),
            fmt(r.torque_limit_nm, 2),
            fmt(r.tracking_error_rad * 1e3, 2),
            fmt(r.peak_hub_torque_nm, 4),
            fmt(r.peak_motor_torque_nm, 4),
            fmt(r.torque_saturation_time_s, 3),
        ];
        cells.extend(strain_cells(&r.run));
        cells.push(format!("{:.2e}", r.strain_difference_of_peak));
        t.row(cells);
    }
    for p in &results.prescribed {
        let mut cells = vec![
            "—".into(),
            on_off(p.ppf).into(),
            "prescribed".into(),
            "—".into(),
            "0".into(),
            format!("{} (rigid J·θ̈)", fmt(p.rigid_torque_nm, 4)),
            "—".into(),
            "—".into(),
        ];
        cells.extend(strain_cells(&p.run));
        cells.push("0".into());
        t.row(cells);
    }
    report.table("9. Servo bandwidth on the showcase move", &t);
    let _ = write!(
        report,
        "Rotor 0 is the plant's default, a hub with no inertia of its own, so that J is the \
         link's alone; rotor {} kg·m² adds a motor rotor of that inertia to the plant \
         (`hub_inertia`) and to the servo's J, the torque limit scaled with J. The reading of \
         a run whose torque sits at its limit for most of it: a limit cycle, the sampled PD \
         acting at high frequency on what inertia the hub has, which without a rotor is only \
         that of the beam next to the axis.\n\n",
        results.rotor_inertia_kg_m2
    );
    let failures: Vec<String> = results
        .rows
        .iter()
        .filter_map(|r| {
            r.failure.as_ref().map(|f| {
                format!(
                    "rotor {}, {} Hz, {}: {f}",
                    r.hub_inertia_kg_m2,
                    r.bandwidth_hz,
                    on_off(r.ppf)
                )
            })
        })
        .collect();
    if !failures.is_empty() {
        let _ = write!(report, "Runs cut short: {}.\n\n", failures.join("; "));
    }
    let mut panels = Vec::new();
    let t_max = SHOWCASE.duration + 2.0;
    let prescribed = results.prescribed.iter().find(|p| p.ppf);
    for hub in [0.0, results.rotor_inertia_kg_m2] {
        let mut angle = Panel::new(
            format!("tracking error θ − θ_r with PPF, rotor {hub} kg·m²"),
            "time t [s]",
            "θ − θ_r [mrad]",
        );
        let mut strain = Panel::new(
            format!("gauge strain with PPF, rotor {hub} kg·m²"),
            "time t [s]",
            "ε [µε]",
        );
        let rows = results
            .rows
            .iter()
            .filter(|r| r.ppf && r.hub_inertia_kg_m2 == hub);
        for (i, r) in rows.enumerate() {
            let tr = &r.trace;
            let error: Vec<f64> = tr
                .angle
                .iter()
                .zip(&tr.reference)
                .map(|(a, b)| a - b)
                .collect();
            let label = format!("{} Hz", r.bandwidth_hz);
            angle.series.push(Series::line(
                label.clone(),
                xy(&tr.t, &error, 1e3, t_max),
                PALETTE[i % PALETTE.len()],
            ));
            strain.series.push(Series::line(
                label,
                xy(&tr.t, &tr.strain, 1e6, t_max),
                PALETTE[i % PALETTE.len()],
            ));
        }
        if let (Some(p), Some(first)) = (prescribed, results.rows.first()) {
            strain.series.push(
                Series::line(
                    "prescribed",
                    xy(&first.trace.t, &p.strain, 1e6, t_max),
                    GREY,
                )
                .dashed(),
            );
        }
        panels.push(angle);
        panels.push(strain);
    }
    report.plot("servo.png", panels, 1100, 1400);
    let _ = write!(
        report,
        "![servo](servo.png)\n\nThe stiffest servo ({} Hz) against the prescribed move:\n\n",
        BANDWIDTHS[BANDWIDTHS.len() - 1]
    );
    let stiffest = BANDWIDTHS[BANDWIDTHS.len() - 1];
    for r in results.rows.iter().filter(|r| r.bandwidth_hz == stiffest) {
        let Some(p) = results.prescribed.iter().find(|p| p.ppf == r.ppf) else {
            continue;
        };
        let _ = writeln!(
            report,
            "- rotor {} kg·m², {}: tracks within {} mrad, the torque at its limit for {} s; \
             the strain within {:.2e} of the prescribed run's peak ({} µε against {} µε; \
             residual RMS {} µε against {} µε).",
            r.hub_inertia_kg_m2,
            if r.ppf { "with PPF" } else { "without PPF" },
            fmt(r.tracking_error_rad * 1e3, 3),
            fmt(r.torque_saturation_time_s, 3),
            r.strain_difference_of_peak,
            fmt(us(r.run.peak_abs_strain), 1),
            fmt(us(p.run.peak_abs_strain), 1),
            fmt_opt(r.run.residual_rms_strain.map(us), 3, "—"),
            fmt_opt(p.run.residual_rms_strain.map(us), 3, "—"),
        );
    }
    let _ = writeln!(report);
}

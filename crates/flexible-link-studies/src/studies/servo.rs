//! Study 9: the motor in the loop. The showcase move (bang-bang 90° in 0.3 s) is no longer
//! imposed on the hub: the ServoMotor FMU tracks it with PD plus rigid-inertia feedforward and
//! drives the torque-driven plant (`hub_drive` = 2), for servo bandwidths from 2 to 50 Hz, with
//! and without the PPF loop; each run against the same move prescribed, the limit a stiff
//! servo tends to. The servo is told the inertia each hub presents at the sampling rate
//! (`FreeHub::sampled_inertia`), so that its design check refuses the loops that would
//! limit-cycle; those are reported as refused, with the bound, not run.

use super::{TABLE1, V_MAX};
use crate::results::{RunFigures, RunInput};
use crate::servo_system::{ServoCase, ServoSystem, ServoTrace};
use crate::sim::{ParamSet, H};
use crate::system::{Case, Move, System};
use control_laws::ServoParameters;
use flexible_link_model::{FlexibleLink, HubDrive, Parameters};
use fmi2_importer::Value;
use serde::Serialize;
use std::f64::consts::PI;

/// The servo bandwidths ωb/2π swept [Hz].
pub const BANDWIDTHS: [f64; 5] = [2.0, 5.0, 10.0, 20.0, 50.0];
/// How long each run lasts [s]: the residual window [T, T + 2 s) and some settling after it.
const RUN_TIME: f64 = 10.0;
/// A motor rotor for the second sweep, 47 times the link's rigid inertia [kg·m²]: a hub that
/// dominates the inertia the servo sees at every frequency.
const ROTOR_INERTIA: f64 = 0.05;
/// d₁ [N·m/V], the plant FMU's default and the showcase system's.
pub(super) const D1: f64 = 1e-3;
/// The showcase move of `systems/FlexibleLinkSystem.toml` and `FlexibleLinkServo.toml`.
pub(super) const SHOWCASE: Move = Move {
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
    pub(super) trace: ServoTrace,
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
    pub(super) strain: Vec<f64>,
}

/// A servo design the ServoMotor FMU refused at initialisation: nothing ran.
#[derive(Serialize)]
pub struct RefusedRow {
    /// ωb/2π [Hz].
    pub bandwidth_hz: f64,
    /// The plant's hub_inertia, the motor's rotor [kg·m²].
    pub hub_inertia_kg_m2: f64,
    /// Whether the PPF loop would have run.
    pub ppf: bool,
    /// The FMU's message.
    pub message: String,
}

/// One hub configuration: what the servo and the PPF filter are set up with.
#[derive(Serialize)]
pub struct ServoHub {
    /// The plant's hub_inertia, the motor's rotor [kg·m²].
    pub hub_inertia_kg_m2: f64,
    /// The servo's J, rotor plus the plant's link_inertia [kg·m²].
    pub servo_inertia_kg_m2: f64,
    /// The servo's high_frequency_inertia: J_N, `FreeHub::sampled_inertia` at 1 ms [kg·m²].
    pub high_frequency_inertia_kg_m2: f64,
    /// The servo's torque limit [N·m].
    pub torque_limit_nm: f64,
    /// The torque-driven plant's `natural_frequency[1]`, the coupled hub and link's first
    /// mode, which the PPF filter is tuned to [Hz].
    pub natural_frequency_hz: f64,
    /// The fastest servo the design check lets run, min(4ζ, (J_N/J)/ζ)/(2π·T) [Hz].
    pub bandwidth_bound_hz: f64,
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
    /// The servo FMU's default damping ratio ζ, that of every run [1].
    pub damping_ratio: f64,
    /// The rotor of the second sweep [kg·m²]; its torque limit is the default scaled by the
    /// inertia, (rotor + J)/J, the same margin over the rigid-body torque.
    pub rotor_inertia_kg_m2: f64,
    /// The bare hub, then the one with the rotor.
    pub hubs: Vec<ServoHub>,
    /// The prescribed-motion plant's first natural frequency, the clamped link's, which the
    /// prescribed runs' PPF filter is tuned to [Hz].
    pub prescribed_ppf_frequency_hz: f64,
    /// The runs: per hub, without PPF then with it, each over the [`BANDWIDTHS`] the servo
    /// accepted.
    pub rows: Vec<ServoRow>,
    /// The designs the servo refused, in the same order.
    pub refused: Vec<RefusedRow>,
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

/// One servo run at `bandwidth` [Hz] on `hub` against the prescribed run with the same PPF
/// setting, or the servo's refusal of that design.
fn servo_row(
    servo: &ServoSystem,
    set: &ParamSet,
    (bandwidth, hub): (f64, &ServoHub),
    with_ppf: bool,
    prescribed: &PrescribedRow,
) -> Result<Result<ServoRow, RefusedRow>, String> {
    let (hub_inertia, limit) = (hub.hub_inertia_kg_m2, hub.torque_limit_nm);
    let tr = servo.run(&ServoCase {
        set,
        motion: SHOWCASE,
        bandwidth,
        hub_inertia,
        torque_limit: Some(limit),
        high_frequency_inertia: hub.high_frequency_inertia_kg_m2,
        controller: with_ppf.then(|| ppf(hub.natural_frequency_hz)),
        piezo_constant: D1,
        voltage_limit: V_MAX,
        duration: RUN_TIME,
        step: H,
    })?;
    if let Some(message) = tr.refused {
        return Ok(Err(RefusedRow {
            bandwidth_hz: bandwidth,
            hub_inertia_kg_m2: hub_inertia,
            ppf: with_ppf,
            message,
        }));
    }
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
    Ok(Ok(ServoRow {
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
    }))
}

/// The hub of rotor `hub_inertia` [kg·m²] in torque mode: the plant FMU's link_inertia and
/// coupled first frequency, the physics crate's J_N at the sample period, and the servo's
/// bound for damping ratio `zeta` (the one `control_laws` checks against).
fn hub(
    system: &System,
    set: &ParamSet,
    (hub_inertia, torque_limit, zeta): (f64, f64, f64),
) -> Result<ServoHub, String> {
    let mut probe = system.plant.start(
        "servo_hub_probe",
        &[
            ("model", Value::Integer(2)),
            ("link_area_moment", Value::Real(set.link_area_moment)),
            ("hub_drive", Value::Integer(2)),
            ("hub_inertia", Value::Real(hub_inertia)),
        ],
        1.0,
    )?;
    let mut params = Parameters {
        hub_drive: HubDrive::Torque,
        hub_inertia,
        ..Parameters::model_ii()
    };
    params.link.area_moment = set.link_area_moment;
    let link = FlexibleLink::new(&params).map_err(|e| format!("servo study, hub: {e}"))?;
    let j_n = link
        .free_hub()
        .ok_or("servo study: the torque-driven link has no free hub")?
        .sampled_inertia(H);
    let inertia = hub_inertia + probe.real("link_inertia")?;
    let design = ServoParameters {
        inertia,
        damping_ratio: zeta,
        sample_period: H,
        high_frequency_inertia: j_n,
        ..ServoParameters::default()
    };
    Ok(ServoHub {
        hub_inertia_kg_m2: hub_inertia,
        servo_inertia_kg_m2: inertia,
        high_frequency_inertia_kg_m2: j_n,
        torque_limit_nm: torque_limit,
        natural_frequency_hz: probe.real("natural_frequency[1]")?,
        bandwidth_bound_hz: design.stability_limit() / (2.0 * PI * H),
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
    let (torque_limit, zeta) = servo.defaults()?;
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
    let rotor_limit = torque_limit * (ROTOR_INERTIA + inertia) / inertia;
    let hubs = [(0.0, torque_limit), (ROTOR_INERTIA, rotor_limit)]
        .into_iter()
        .map(|(j_h, limit)| hub(system, set, (j_h, limit, zeta)))
        .collect::<Result<Vec<_>, _>>()?;
    let (mut rows, mut refused) = (Vec::new(), Vec::new());
    for h in &hubs {
        for (p, with_ppf) in [false, true].into_iter().enumerate() {
            for bandwidth in BANDWIDTHS {
                match servo_row(&servo, set, (bandwidth, h), with_ppf, &prescribed[p])? {
                    Ok(row) => rows.push(row),
                    Err(r) => refused.push(r),
                }
            }
        }
    }
    Ok(ServoResults {
        set: set.name.into(),
        motion: SHOWCASE.name.into(),
        run_time_s: RUN_TIME,
        inertia_kg_m2: inertia,
        torque_limit_nm: torque_limit,
        damping_ratio: zeta,
        rotor_inertia_kg_m2: ROTOR_INERTIA,
        hubs,
        prescribed_ppf_frequency_hz: f1,
        rows,
        refused,
        prescribed,
    })
}

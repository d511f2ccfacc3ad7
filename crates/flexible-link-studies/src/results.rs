//! `results.json`: the figures of the report, named and with their units, one typed struct per
//! study (studies 3, 4, 5 and 7 here, beside the runs' figures they share; studies 1, 2, 6, 8 and 9
//! in their own modules), and the traces the figures are computed from (raw little-endian f64 files under
//! `traces/`), so that another implementation of the metrics (`flexlink_piezo.metrics`, in
//! tests/python/test_demo_results.py) can recompute every figure from the same samples.
//!
//! Units are in the field names: `_s` seconds, `_v` volts, `_nm` N·m, `_nm2` N·m², `_m` m,
//! `_m4` m⁴, `_percent` %, `_hz` Hz, `_rad_s` rad/s, `_rad_s2` rad/s², `_microstrain` µε; a strain is dimensionless (1, not µε). A figure that does not exist (a run
//! that ends unsettled, a residual window the run does not reach) is `null`.

use crate::sim::Trace;
pub use crate::studies::campbell::CampbellResults;
pub use crate::studies::free_vibration::FreeVibrationResults;
pub use crate::studies::modes::ModesResults;
pub use crate::studies::paper_numbers::PaperNumbersResults;
pub use crate::studies::servo::ServoResults;
use crate::system::LoopTrace;
use serde::Serialize;
use std::path::Path;

/// What `results.json` holds.
#[derive(Serialize, Default)]
pub struct Results {
    /// Where the metrics are defined.
    pub definitions: &'static str,
    /// The units the field names' suffixes stand for.
    pub units: Vec<(&'static str, &'static str)>,
    /// Samples of the motion crate's profiles, for the Python mirror's test.
    pub profiles: Vec<ProfileSamples>,
    /// Study 1, the natural frequencies, the calibration and the mode shapes.
    pub study1: Option<ModesResults>,
    /// Study 2, the free vibration and its spectrum.
    pub study2: Option<FreeVibrationResults>,
    /// Study 3, the 90° move.
    pub study3: Option<MovesResults>,
    /// Study 4, P control.
    pub study4: Option<ControlResults>,
    /// Study 5, the gain study.
    pub study5: Option<GainResults>,
    /// Study 6, the Campbell diagram.
    pub study6: Option<CampbellResults>,
    /// Study 7, the controllers through the three FMUs.
    pub study7: Option<ControllerResults>,
    /// Study 8, the paper's P-control cut under four readings.
    pub study8: Option<PaperNumbersResults>,
    /// Study 9, the servo on the torque-driven hub.
    pub study9: Option<ServoResults>,
}

impl Results {
    /// Empty results with the definitions' reference and the units' key.
    pub fn new() -> Self {
        Results {
            definitions: "docs/METRICS.md",
            units: vec![
                ("_s", "s"),
                ("_v", "V"),
                ("_nm", "N·m"),
                ("_nm2", "N·m²"),
                ("_m", "m"),
                ("_m4", "m⁴"),
                ("_percent", "%"),
                ("_hz", "Hz"),
                ("_rad_s", "rad/s"),
                ("_rad_s2", "rad/s²"),
                ("_rad", "rad"),
                ("_kg_m2", "kg·m²"),
                ("_microstrain", "µε"),
                ("strain", "1 (dimensionless; the report prints µε = 1e-6)"),
            ],
            ..Results::default()
        }
    }

    /// Every run with a trace, study by study.
    fn runs(&self) -> Vec<&RunFigures> {
        let mut runs = Vec::new();
        if let Some(s) = &self.study3 {
            runs.extend(s.rows.iter().flat_map(|r| [&r.model1, &r.model2]));
        }
        if let Some(s) = &self.study4 {
            runs.extend(s.rows.iter().map(|r| &r.run));
        }
        if let Some(s) = &self.study5 {
            runs.extend(s.runs.iter().map(|r| &r.2));
        }
        if let Some(s) = &self.study7 {
            runs.extend(s.rows.iter().map(|r| &r.run));
            runs.extend(s.authority.iter().map(|r| &r.run));
            runs.extend(s.authority_open.iter().map(|r| &r.1));
        }
        if let Some(s) = &self.study9 {
            runs.extend(s.runs());
        }
        runs
    }

    /// Writes `out/results.json` and the runs' trace files under `out/traces/`.
    pub fn write(&self, out: &Path) -> Result<(), String> {
        let dir = out.join("traces");
        std::fs::create_dir_all(&dir)
            .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        for run in self.runs() {
            write_f64(&out.join(&run.trace.strain), &run.strain)?;
            if let (Some(name), Some(v)) = (&run.trace.voltage, &run.voltage) {
                write_f64(&out.join(name), v)?;
            }
        }
        let path = out.join("results.json");
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| format!("Results::write: cannot serialise the results: {e}"))?;
        std::fs::write(&path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}

/// A trace's files: `samples` values each, sample k at t_k = k·`step` (k from 0).
#[derive(Serialize, Clone, Debug)]
pub struct TraceFiles {
    /// The sample spacing h [s].
    pub step_s: f64,
    /// How many samples each file holds.
    pub samples: usize,
    /// The gauge strain ε_k, little-endian f64, relative to `results.json`'s folder.
    pub strain: String,
    /// The voltage the driver applied over [t_k, t_k + h) [V], if the run has an actuator input.
    pub voltage: Option<String>,
}

/// One run's figures (docs/METRICS.md), with what they were computed from.
#[derive(Serialize, Clone, Debug)]
pub struct RunFigures {
    /// The trace.
    pub trace: TraceFiles,
    /// T, the end of the move: the residual window is [T, T + 2 s) [s].
    pub move_end_s: f64,
    /// The peak the settling band is 2 % of, when it is not the run's own.
    pub settling_reference_strain: Option<f64>,
    /// The driver's limit E_max the saturation time counts [V].
    pub voltage_limit_v: Option<f64>,
    /// max |ε|.
    pub peak_abs_strain: f64,
    /// The ε of largest magnitude, signed.
    pub signed_peak_strain: f64,
    /// 2 % settling time [s]; null: unsettled at the end of the run.
    pub settling_time_s: Option<f64>,
    /// Residual RMS strain over [T, T + 2 s); null: the run ends earlier.
    pub residual_rms_strain: Option<f64>,
    /// Largest |E| applied [V].
    pub max_voltage_v: Option<f64>,
    /// Time at the driver's limit [s].
    pub saturation_time_s: Option<f64>,
    /// ε_k, for the trace file (written by [`Results::write`], not into the JSON).
    #[serde(skip)]
    strain: Vec<f64>,
    /// E_k, for the trace file.
    #[serde(skip)]
    voltage: Option<Vec<f64>>,
}

/// What a study hands [`RunFigures::record`]: a trace at t_k = k·h and how to measure it.
pub struct RunInput<'a> {
    /// The trace's file name stem under `traces/`.
    pub name: String,
    /// The sample times (checked to be k·h).
    pub t: &'a [f64],
    /// h [s].
    pub step: f64,
    /// ε_k.
    pub strain: &'a [f64],
    /// E_k, held over [t_k, t_k + h).
    pub voltage: Option<&'a [f64]>,
    /// T [s].
    pub move_end: f64,
    /// The settling band's peak, when not the run's own.
    pub reference: Option<f64>,
    /// E_max [V].
    pub limit: Option<f64>,
    /// Whether the run failed (then it has no settling time).
    pub failed: bool,
}

fn write_f64(path: &Path, x: &[f64]) -> Result<(), String> {
    let bytes: Vec<u8> = x.iter().flat_map(|v| v.to_le_bytes()).collect();
    std::fs::write(path, bytes).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

impl RunFigures {
    /// Computes the figures of `run` with `run_metrics` and keeps its samples for the trace
    /// files [`Results::write`] writes under `traces/`.
    pub fn record(run: RunInput) -> Result<RunFigures, String> {
        let n = run.strain.len();
        if run.t.len() != n || run.voltage.is_some_and(|v| v.len() != n) {
            return Err(format!(
                "RunFigures::record ({}): {} times, {n} strains, {:?} voltages",
                run.name,
                run.t.len(),
                run.voltage.map(<[f64]>::len)
            ));
        }
        if let Some((k, &t)) = run
            .t
            .iter()
            .enumerate()
            .find(|&(k, &t)| t != k as f64 * run.step)
        {
            return Err(format!(
                "RunFigures::record ({}): t[{k}] = {t} is not {k}·{}",
                run.name, run.step
            ));
        }
        let strain = format!("traces/{}.strain.f64", run.name);
        let voltage = run
            .voltage
            .map(|_| format!("traces/{}.voltage.f64", run.name));
        Ok(RunFigures {
            trace: TraceFiles {
                step_s: run.step,
                samples: n,
                strain,
                voltage,
            },
            move_end_s: run.move_end,
            settling_reference_strain: run.reference,
            voltage_limit_v: run.limit,
            peak_abs_strain: run_metrics::peak(run.strain),
            signed_peak_strain: run_metrics::signed_peak(run.strain),
            settling_time_s: if run.failed {
                None
            } else {
                run_metrics::settling_time(run.t, run.strain, run.reference)
            },
            residual_rms_strain: run_metrics::residual_rms(run.t, run.strain, run.move_end),
            max_voltage_v: run.voltage.map(run_metrics::max_voltage),
            saturation_time_s: run
                .voltage
                .zip(run.limit)
                .map(|(v, lim)| run_metrics::saturation_time(v, run.step, lim)),
            strain: run.strain.to_vec(),
            voltage: run.voltage.map(<[f64]>::to_vec),
        })
    }
}

/// A profile sampled at given times, by the motion crate (`motion_laws::Profile`).
#[derive(Serialize, Clone, Debug)]
pub struct ProfileSamples {
    /// "cycloidal", "bang-bang" or "trapezoidal".
    pub shape: &'static str,
    /// The trapezoid's acceleration fraction (null for the others).
    pub acceleration_fraction: Option<f64>,
    /// Θ [rad].
    pub angle: f64,
    /// T [s].
    pub duration_s: f64,
    /// The sample times [s].
    pub t_s: Vec<f64>,
    /// θ(t) [rad].
    pub angle_rad: Vec<f64>,
    /// θ̇(t) [rad/s].
    pub speed_rad_s: Vec<f64>,
    /// θ̈(t) [rad/s²].
    pub acceleration_rad_s2: Vec<f64>,
    /// The mean of θ̈ over [t, t + h] [rad/s²].
    pub mean_acceleration_rad_s2: Vec<f64>,
    /// h of the means [s].
    pub mean_step_s: f64,
}

/// Study 3's figures.
#[derive(Serialize, Clone, Debug)]
pub struct MovesResults {
    /// Profile B's duration with Table I and the calibrated set [s].
    pub profile_b_duration_s: Vec<(String, f64)>,
    /// How many runs the search for each set's profile B took.
    pub profile_b_runs: Vec<(String, usize)>,
    /// One row per (profile, set).
    pub rows: Vec<MoveRow>,
}

/// A row of study 3's table.
#[derive(Serialize, Clone, Debug)]
pub struct MoveRow {
    /// "A" or "B".
    pub profile: String,
    /// The parameter set's name.
    pub set: String,
    /// T [s].
    pub duration_s: f64,
    /// max θ̈ = 2πΘ/T² [rad/s²].
    pub max_acceleration_rad_s2: f64,
    /// Model I's run.
    pub model1: RunFigures,
    /// Model II's run.
    pub model2: RunFigures,
    /// Both models' histories (the CSV's and the plot's; not in results.json).
    #[serde(skip)]
    pub traces: Vec<Trace>,
}

/// Study 4's figures.
#[derive(Serialize, Clone, Debug)]
pub struct ControlResults {
    /// How long each run lasts [s].
    pub run_time_s: f64,
    /// One row per (set, driver, Kp), the uncontrolled runs with Kp 0 and driver "none".
    pub rows: Vec<ControlRow>,
}

/// A row of study 4's table.
#[derive(Serialize, Clone, Debug)]
pub struct ControlRow {
    /// The parameter set's name.
    pub set: String,
    /// The driver's key ("none", "one_sided", "both_sides").
    pub driver: String,
    /// Kp [N·m].
    pub kp_nm: f64,
    /// 1 − |peak| / |uncontrolled peak| [%].
    pub reduction_percent: f64,
    /// The largest |E| the law asked for [V].
    pub peak_request_v: f64,
    /// The run.
    pub run: RunFigures,
    /// The calibrated set's loop histories, for the CSV files and plots (not in results.json).
    #[serde(skip)]
    pub trace: Option<LoopTrace>,
}

/// Study 5's figures.
#[derive(Serialize, Clone, Debug)]
pub struct GainResults {
    /// The gains [N·m].
    pub kp_nm: Vec<f64>,
    /// Per driver key: peak |ε| at each gain (null: the run failed).
    pub peak_abs_strain: Vec<(String, Vec<Option<f64>>)>,
    /// Per driver key: 2 % settling time at each gain [s] (null: unsettled).
    pub settling_time_s: Vec<(String, Vec<Option<f64>>)>,
    /// The runs whose traces are kept (every fifth gain of each driver; the rest are the same
    /// computation on more gains, and would add 40 MB).
    pub runs: Vec<(String, f64, RunFigures)>,
}

/// Study 7's figures.
#[derive(Serialize, Clone, Debug)]
pub struct ControllerResults {
    /// How long each comparison run lasts [s].
    pub run_time_s: f64,
    /// One row per (set, move, law).
    pub rows: Vec<ControllerRow>,
    /// The authority sweep.
    pub authority: Vec<AuthorityRow>,
    /// Per set, the sweep's open-loop run on the bang-bang move, whose peak the cuts are
    /// against.
    pub authority_open: Vec<(String, RunFigures)>,
}

/// A row of study 7's table.
#[derive(Serialize, Clone, Debug)]
pub struct ControllerRow {
    /// The parameter set's name.
    pub set: String,
    /// The move's name.
    pub motion: String,
    /// The law's name.
    pub law: String,
    /// ζ₁ of the sampled loop.
    pub zeta1: f64,
    /// Spectral radius with no sample of delay.
    pub radius_delay0: f64,
    /// … and with one.
    pub radius_delay1: f64,
    /// The run.
    pub run: RunFigures,
    /// The parameter set's file-name key (not in results.json).
    #[serde(skip)]
    pub set_key: String,
    /// The law's file-name key (not in results.json).
    #[serde(skip)]
    pub law_key: String,
    /// The loop's histories on the bang-bang move, for the CSV files and the plot (not in
    /// results.json).
    #[serde(skip)]
    pub trace: Option<LoopTrace>,
}

/// A row of study 7's authority sweep.
#[derive(Serialize, Clone, Debug)]
pub struct AuthorityRow {
    /// The parameter set's name.
    pub set: String,
    /// The gain rule's name.
    pub rule: String,
    /// The authority factor s.
    pub factor: f64,
    /// d₁·E_max [N·m].
    pub authority_nm: f64,
    /// The cut of the peak against the open loop [%].
    pub cut_percent: f64,
    /// Spectral radius, no delay.
    pub radius_delay0: f64,
    /// The open loop's peak |ε| the cut is against.
    pub open_peak_abs_strain: f64,
    /// The run.
    pub run: RunFigures,
}

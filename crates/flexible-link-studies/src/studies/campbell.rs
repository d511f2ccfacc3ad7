//! Study 6: the Campbell diagram of Model I, the FMU's natural frequencies at a constant hub
//! speed, with and without geometric stiffening.

use super::paper;
use crate::output::{fmt, Table};
use crate::plot::{Panel, Reference, Series, GREY, PALETTE};
use crate::report::Report;
use crate::sim::{self, ParamSet};
use fmi2_importer::{Fmu, Value};
use plotters::prelude::SeriesLabelPosition;
use serde::Serialize;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// The highest hub speed, in units of ω₁ at rest …
const TOP_SPEED: f64 = 1.2;
/// … reached in this many steps from 0.
const SPEED_STEPS: u32 = 48;

/// Study 6's figures: the frequencies of modes 1–3 at each hub speed, with and without
/// geometric stiffening.
#[derive(Serialize, Clone, Debug)]
pub struct CampbellResults {
    /// f₁ at rest [Hz].
    pub f1_at_rest_hz: f64,
    /// ω₁ = 2πf₁ at rest [rad/s].
    pub omega1_rad_s: f64,
    /// The hub speeds θ̇, 0 to [`TOP_SPEED`]·ω₁ [rad/s].
    pub hub_speed_rad_s: Vec<f64>,
    /// Softening only: f₁, f₂, f₃ at each speed [Hz] (0: a divergent mode).
    pub softening_hz: Vec<Vec<f64>>,
    /// With geometric stiffening: f₁, f₂, f₃ at each speed [Hz].
    pub stiffened_hz: Vec<Vec<f64>>,
    /// Softening only: the θ̇ at which f₁ reaches 0, extrapolated [rad/s] (null: not reached).
    pub softening_zero_speed_rad_s: f64,
    /// With stiffening: f₁ at the top speed [Hz].
    pub stiffened_f1_top_hz: f64,
    /// Profile B's peak hub speed 2Θ/T [rad/s].
    pub profile_b_peak_speed_rad_s: f64,
}

/// Runs study 6 on `set`; `t_move` is profile B's duration [s].
pub(super) fn run(fmu: &Fmu, set: &ParamSet, t_move: f64) -> Result<CampbellResults, String> {
    let f1 = sim::frequencies(fmu, set, 1, &[], 1)?[0];
    let w1 = 2.0 * PI * f1;
    let speeds: Vec<f64> = (0..=SPEED_STEPS)
        .map(|i| TOP_SPEED * w1 * f64::from(i) / f64::from(SPEED_STEPS))
        .collect();
    let mut crossing = f64::NAN;
    let mut stiff_f1_end = f64::NAN;
    let mut curves = Vec::new();
    for stiffening in [false, true] {
        let mut f: Vec<Vec<f64>> = vec![Vec::new(); 3];
        for &w in &speeds {
            let extra = [
                ("initial_speed", Value::Real(w)),
                ("geometric_stiffening", Value::Boolean(stiffening)),
            ];
            let v = sim::frequencies(fmu, set, 1, &extra, 3)?;
            for i in 0..3 {
                f[i].push(v[i]);
            }
        }
        if stiffening {
            stiff_f1_end = *f[0].last().unwrap_or(&f64::NAN);
        } else if let Some(k) = f[0].iter().position(|&x| x <= 0.0) {
            // f₁² is linear in θ̇² without stiffening: extrapolate from the last two points above 0.
            if k >= 2 {
                let (a, b) = (k - 2, k - 1);
                let (sa, sb) = (speeds[a].powi(2), speeds[b].powi(2));
                let (fa, fb) = (f[0][a].powi(2), f[0][b].powi(2));
                crossing = (sa + fa * (sb - sa) / (fa - fb)).sqrt();
            }
        }
        curves.push(f);
    }
    let stiffened_hz = curves.pop().unwrap_or_default();
    let softening_hz = curves.pop().unwrap_or_default();
    Ok(CampbellResults {
        f1_at_rest_hz: f1,
        omega1_rad_s: w1,
        hub_speed_rad_s: speeds,
        softening_hz,
        stiffened_hz,
        softening_zero_speed_rad_s: crossing,
        stiffened_f1_top_hz: stiff_f1_end,
        profile_b_peak_speed_rad_s: 2.0 * paper::MOVE_ANGLE / t_move,
    })
}

/// Writes study 6's section, plot and CSV.
pub(super) fn write(r: &CampbellResults, report: &mut Report) {
    let (f1, w1, speeds) = (r.f1_at_rest_hz, r.omega1_rad_s, &r.hub_speed_rad_s);
    let (crossing, stiff_f1_end) = (r.softening_zero_speed_rad_s, r.stiffened_f1_top_hz);
    let mut cols = vec![speeds.clone(), speeds.iter().map(|s| s / w1).collect()];
    let mut panel = Panel::new(
        "Campbell diagram, Model I (calibrated): natural frequencies at a constant hub speed",
        "hub speed dθ/dt [rad/s]",
        "natural frequency [Hz]",
    );
    for (j, f) in [&r.softening_hz, &r.stiffened_hz].into_iter().enumerate() {
        let label = if j == 1 {
            "with geometric stiffening"
        } else {
            "softening only (the paper's model)"
        };
        for (i, fi) in f.iter().enumerate() {
            let s = Series::line(
                format!("mode {}, {label}", i + 1),
                speeds.iter().copied().zip(fi.iter().copied()).collect(),
                PALETTE[i],
            );
            panel.series.push(if j == 0 { s.dashed() } else { s });
        }
        cols.extend(f.iter().cloned());
    }
    panel.v_refs.push(Reference {
        label: format!("dθ/dt = ω₁ = {w1:.2} rad/s (f₁ = {f1:.2} Hz at rest)"),
        value: w1,
        color: GREY,
    });
    panel.legend = SeriesLabelPosition::UpperLeft;
    panel.y_range = Some((0.0, 140.0));
    report.plot("campbell.png", vec![panel], 1100, 750);
    let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
    report.csv(
        "campbell.csv",
        &[
            "hub_speed_rad_s",
            "hub_speed_over_omega1",
            "f1_softening_Hz",
            "f2_softening_Hz",
            "f3_softening_Hz",
            "f1_stiffened_Hz",
            "f2_stiffened_Hz",
            "f3_stiffened_Hz",
        ],
        &refs,
    );
    let mut t = Table::new(&["quantity", "value"]);
    t.row(vec!["ω₁ at rest [rad/s]".into(), fmt(w1, 3)]);
    t.row(vec![
        "softening only: f₁ reaches 0 at θ̇ [rad/s]".into(),
        format!("{} (= {} ω₁)", fmt(crossing, 3), fmt(crossing / w1, 4)),
    ]);
    t.row(vec![
        format!("with stiffening: f₁ at θ̇ = {TOP_SPEED} ω₁ [Hz]"),
        fmt(stiff_f1_end, 2),
    ]);
    let _ = write!(
        report,
        "## 6. Campbell diagram\n\n\
         `natural_frequency[1..3]` of a new Model I instance per point (the frequencies are \
         calculated parameters at `initial_speed`), θ̇ from 0 to {TOP_SPEED} ω₁ in {SPEED_STEPS} steps, with \
         `geometric_stiffening` off (the paper's model: K − θ̇²M) and on. Without stiffening every \
         eigenvalue drops by exactly θ̇², so f₁ falls to zero at θ̇ = ω₁ (the FMU reports 0 for a \
         divergent mode) and the linear model predicts a spurious instability; with the \
         centrifugal stiffening the in-plane frequencies stay up. The paper's moves are far \
         below this (profile B peaks at {:.2} rad/s = {:.3} ω₁), so its softening-only model is \
         valid there. CSV: `campbell.csv`.\n\n![Campbell diagram](campbell.png)\n\n",
        r.profile_b_peak_speed_rad_s,
        r.profile_b_peak_speed_rad_s / w1,
    );
    report.table("6. Campbell diagram (Model I, calibrated)", &t);
}

//! Study 6: the Campbell diagram of Model I, the FMU's natural frequencies at a constant hub
//! speed, with and without geometric stiffening.

use super::{paper, Ctx};
use crate::output::{fmt, Table};
use crate::plot::{Panel, Reference, Series, GREY, PALETTE};
use crate::sim::{self, ParamSet};
use fmi2_importer::Value;
use plotters::prelude::SeriesLabelPosition;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// The highest hub speed, in units of ω₁ at rest …
const TOP_SPEED: f64 = 1.2;
/// … reached in this many steps from 0.
const SPEED_STEPS: u32 = 48;

pub(super) fn study(cx: &mut Ctx, set: &ParamSet, t_move: f64) -> Result<(), String> {
    let f1 = sim::frequencies(cx.fmu, set, 1, &[], 1)?[0];
    let w1 = 2.0 * PI * f1;
    let speeds: Vec<f64> = (0..=SPEED_STEPS)
        .map(|i| TOP_SPEED * w1 * f64::from(i) / f64::from(SPEED_STEPS))
        .collect();
    let mut cols = vec![speeds.clone(), speeds.iter().map(|s| s / w1).collect()];
    let mut panel = Panel::new(
        "Campbell diagram, Model I (calibrated): natural frequencies at a constant hub speed",
        "hub speed dθ/dt [rad/s]",
        "natural frequency [Hz]",
    );
    let mut crossing = f64::NAN;
    let mut stiff_f1_end = f64::NAN;
    for (j, stiffening) in [false, true].into_iter().enumerate() {
        let mut f: Vec<Vec<f64>> = vec![Vec::new(); 3];
        for &w in &speeds {
            let extra = [
                ("initial_speed", Value::Real(w)),
                ("geometric_stiffening", Value::Boolean(stiffening)),
            ];
            let v = sim::frequencies(cx.fmu, set, 1, &extra, 3)?;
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
        let label = if stiffening {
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
        cols.extend(f);
    }
    panel.v_refs.push(Reference {
        label: format!("dθ/dt = ω₁ = {w1:.2} rad/s (f₁ = {f1:.2} Hz at rest)"),
        value: w1,
        color: GREY,
    });
    panel.legend = SeriesLabelPosition::UpperLeft;
    panel.y_range = Some((0.0, 140.0));
    cx.plot("campbell.png", &[panel], 1100, 750)?;
    let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
    cx.csv(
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
    )?;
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
        cx.report,
        "## 6. Campbell diagram\n\n\
         `natural_frequency[1..3]` of a new Model I instance per point (the frequencies are \
         calculated parameters at `initial_speed`), θ̇ from 0 to {TOP_SPEED} ω₁ in {SPEED_STEPS} steps, with \
         `geometric_stiffening` off (the paper's model: K − θ̇²M) and on. Without stiffening every \
         eigenvalue drops by exactly θ̇², so f₁ falls to zero at θ̇ = ω₁ (the FMU reports 0 for a \
         divergent mode) and the linear model predicts a spurious instability; with the \
         centrifugal stiffening the in-plane frequencies stay up. The paper's moves are far \
         below this (profile B peaks at {:.2} rad/s = {:.3} ω₁), so its softening-only model is \
         valid there. CSV: `campbell.csv`.\n\n![Campbell diagram](campbell.png)\n\n",
        2.0 * paper::MOVE_ANGLE / t_move,
        2.0 * paper::MOVE_ANGLE / t_move / w1,
    );
    cx.table("6. Campbell diagram (Model I, calibrated)", &t);
    Ok(())
}

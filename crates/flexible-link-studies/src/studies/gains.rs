//! Study 5: peak strain and settling time against Kp, both drivers, the calibrated set's
//! profile B.

use super::control::{control_run, evaluate, record};
use super::{paper, progress, us, CONTROL_TIME, DRIVERS};
use crate::output::{fmt, Table};
use crate::plot::{Panel, Reference, Series, GREY, PALETTE};
use crate::report::Report;
use crate::results::GainResults;
use crate::sim::ParamSet;
use crate::system::System;
use plotters::prelude::SeriesLabelPosition;
use std::fmt::Write as _;
use std::time::Instant;

/// The sweep's gain step [N·m] …
const KP_STEP: f64 = 100.0;
/// … and its number of steps above Kp = 0.
const KP_STEPS: u32 = 30;

/// Runs study 5: every gain with each driver on `set`'s profile B (`t_move` [s]).
pub(super) fn run(
    system: &System,
    set: &ParamSet,
    t_move: f64,
    started: Instant,
) -> Result<GainResults, String> {
    let kps: Vec<f64> = (0..=KP_STEPS).map(|i| KP_STEP * f64::from(i)).collect();
    let unc = control_run(system, set, t_move, None)?;
    let unc_peak = run_metrics::signed_peak(&unc.strain);
    let mut results = GainResults {
        kp_nm: kps.clone(),
        peak_abs_strain: Vec::new(),
        settling_time_s: Vec::new(),
        runs: Vec::new(),
    };
    for d in &DRIVERS {
        let (mut json_peaks, mut json_settle) = (Vec::new(), Vec::new());
        for (i, &kp) in kps.iter().enumerate() {
            let control = (kp > 0.0).then_some((*d, kp));
            let r = evaluate(control_run(system, set, t_move, control)?, unc_peak, kp);
            json_peaks
                .push((r.trace.failure.is_none()).then(|| run_metrics::peak(&r.trace.strain)));
            json_settle.push(r.settling);
            if i % 5 == 0 {
                let name = format!("gains_{}_kp{kp}", d.key);
                results
                    .runs
                    .push((d.key.into(), kp, record(name, &r, t_move, unc_peak)?));
            }
            if (i + 1) % 10 == 0 {
                progress(
                    &format!("  gains, {}: {}/{}", d.name, i + 1, kps.len()),
                    started,
                );
            }
        }
        results.peak_abs_strain.push((d.key.into(), json_peaks));
        results.settling_time_s.push((d.key.into(), json_settle));
    }
    Ok(results)
}

/// Writes study 5's section, plot and CSV.
pub(super) fn write(results: &GainResults, report: &mut Report) {
    let kps = &results.kp_nm;
    let kp_max = KP_STEP * f64::from(KP_STEPS);
    let mut cols: Vec<Vec<f64>> = vec![kps.clone()];
    let mut panels = vec![
        Panel::new(
            "Peak gauge strain against Kp (calibrated set, profile B)",
            "proportional gain Kp [N·m]",
            "peak |ε| [µε]",
        ),
        Panel::new(
            "2% settling time against Kp",
            "proportional gain Kp [N·m]",
            "2% settling time [s]",
        ),
    ];
    let mut best = Vec::new();
    let mut all_peaks: Vec<Vec<f64>> = Vec::new();
    for (j, ((key, json_peaks), (_, json_settle))) in results
        .peak_abs_strain
        .iter()
        .zip(&results.settling_time_s)
        .enumerate()
    {
        let name = DRIVERS
            .iter()
            .find(|d| d.key == key)
            .map_or("?", |d| d.name);
        // |ε| of the largest magnitude in µε, a gap (NaN) where the run failed.
        let peaks: Vec<f64> = json_peaks
            .iter()
            .map(|p| p.map_or(f64::NAN, |p| us(p).abs()))
            .collect();
        let settle: Vec<f64> = json_settle.iter().map(|s| s.unwrap_or(f64::NAN)).collect();
        let argmin = |v: &[f64]| {
            v.iter()
                .enumerate()
                .filter(|x| x.1.is_finite())
                .min_by(|a, b| a.1.total_cmp(b.1))
                .map(|(i, &x)| (kps[i], x))
        };
        best.push((name, argmin(&peaks), argmin(&settle)));
        panels[0].series.push(Series::line(
            name,
            kps.iter().copied().zip(peaks.iter().copied()).collect(),
            PALETTE[j],
        ));
        panels[1].series.push(Series::line(
            name,
            kps.iter().copied().zip(settle.iter().copied()).collect(),
            PALETTE[j],
        ));
        all_peaks.push(peaks.clone());
        cols.push(peaks);
        cols.push(settle);
    }
    panels[0].h_refs.push(Reference {
        label: format!(
            "paper, measured uncontrolled {} µε",
            paper::MEAS_UNCONTROLLED.abs()
        ),
        value: paper::MEAS_UNCONTROLLED.abs(),
        color: GREY,
    });
    for (kp, one, v) in paper::MEAS_CONTROLLED {
        panels[0].series.push(
            Series::line(
                format!(
                    "paper, measured Kp = {kp}, {}: {v} µε",
                    if one { "one-sided" } else { "both sides" }
                ),
                vec![(kp, v.abs())],
                if one { PALETTE[0] } else { PALETTE[1] },
            )
            .dots(),
        );
    }
    panels[0].legend = SeriesLabelPosition::UpperRight;
    panels[1].y_range = Some((0.0, CONTROL_TIME));
    report.plot("gain_study.png", panels, 1100, 900);
    let refs: Vec<&[f64]> = cols.iter().map(|c| c.as_slice()).collect();
    report.csv(
        "gain_study.csv",
        &[
            "kp_Nm",
            "peak_abs_strain_one_sided_ue",
            "settling_one_sided_s",
            "peak_abs_strain_both_sides_ue",
            "settling_both_sides_s",
        ],
        &refs,
    );
    let mut t = Table::new(&[
        "driver",
        "lowest peak ε [µε], at Kp [N·m]",
        "shortest 2% settling [s] at Kp [N·m]",
    ]);
    for (name, p, s) in &best {
        let cell = |v: &Option<(f64, f64)>, d| match v {
            Some((kp, x)) => format!("{} at {kp}", fmt(*x, d)),
            None => "—".into(),
        };
        t.row(vec![name.to_string(), cell(p, 1), cell(s, 2)]);
    }
    let _ = write!(
        report,
        "## 5. Gain study\n\n\
         Kp from 0 to {kp_max} N·m in steps of {KP_STEP}, each driver, the calibrated set's profile B; \
         peak |ε| and 2% settling time as defined in study 4 (a gap: not settled within \
         {CONTROL_TIME} s). CSV: `gain_study.csv`.\n\n![gain study](gain_study.png)\n\n"
    );
    report.table(
        &format!("5. Gain study (Kp 0…{kp_max} N·m): best gains"),
        &t,
    );
    let peak_diff = all_peaks[0]
        .iter()
        .zip(&all_peaks[1])
        .map(|(a, b)| (a - b).abs())
        .fold(0.0f64, f64::max);
    let same = if peak_diff < 0.5 {
        "The two drivers give the same peak: the first peak is positive, where both may apply \
         E > 0. "
    } else {
        ""
    };
    let _ = write!(
        report,
        "Largest difference between the drivers' peaks over the sweep: {peak_diff:.2} µε. \
         {same}Raising Kp \
         beyond about 1000 N·m lowers the peak no further (the driver is saturated during it), \
         and the settling time only grows with Kp (study 4, point 2).\n\n"
    );
}

//! Study 4: the paper's P law closed around the FMU on profile B, three gains and two drivers,
//! for both parameter sets.

use super::controllers::D1;
use super::laws;
use super::moves::cycloidal;
use super::{paper, progress, us, xy, Driver, CALIBRATED, CONTROL_TIME, DRIVERS, TABLE1, V_MAX};
use crate::output::{fmt, fmt_opt, Table};
use crate::plot::{Panel, Reference, Series, GREY, PALETTE};
use crate::report::Report;
use crate::results::{ControlResults, ControlRow, RunFigures, RunInput};
use crate::sim::{ParamSet, H};
use crate::system::{Case, LoopTrace, System};
use flexible_link_model::Parameters;
use run_metrics::signed_peak;
use std::fmt::Write as _;
use std::time::Instant;

/// The gains of this study [N·m per unit strain].
const KPS: [f64; 3] = [600.0, 800.0, 1000.0];
/// How much of each control run the CSV files and plots show [s] after the move's end.
const SHOWN_AFTER_MOVE: f64 = 3.0;

/// A driver's voltage range as the report writes it, "[0, 150]".
fn voltage_range(d: &Driver) -> String {
    format!("[{}, {V_MAX}]", d.v_min).replace('-', "−")
}

/// One control run, evaluated against the uncontrolled peak.
pub(super) struct ControlResult {
    pub(super) reduction: f64,
    pub(super) settling: Option<f64>,
    /// The largest |E| the P law asked for, (Kp/d₁)·max |ε| over the samples it was given [V].
    pub(super) peak_request: f64,
    pub(super) trace: LoopTrace,
}

/// The P law at `kp` with `driver` (None: open loop) through the three FMUs on the cycloidal
/// move of duration `t_move`, [`CONTROL_TIME`] long.
pub(super) fn control_run(
    system: &System,
    set: &ParamSet,
    t_move: f64,
    control: Option<(Driver, f64)>,
) -> Result<LoopTrace, String> {
    let mut case = Case::at_1khz(
        set,
        cycloidal(t_move),
        control.and_then(|(_, kp)| laws::p(kp).values),
        D1,
        V_MAX,
        CONTROL_TIME,
    );
    case.one_sided = control.is_some_and(|(d, _)| d.one_sided);
    system.run(&case)
}

/// Records a study 4 or 5 run's figures and trace for results.json: the settling band 2 % of
/// `uncontrolled_peak`, saturation at [`V_MAX`].
pub(super) fn record(
    name: String,
    r: &ControlResult,
    t_move: f64,
    uncontrolled_peak: f64,
) -> Result<RunFigures, String> {
    RunFigures::record(RunInput {
        name,
        t: &r.trace.t,
        step: r.trace.step,
        strain: &r.trace.strain,
        voltage: Some(&r.trace.voltage),
        move_end: t_move,
        reference: Some(uncontrolled_peak),
        limit: Some(V_MAX),
        failed: r.trace.failure.is_some(),
    })
}

/// The figures of `tr` under the P law at `kp` (0: open loop), its settling band 2 % of
/// `uncontrolled_peak` (the same band for every case of a set).
pub(super) fn evaluate(tr: LoopTrace, uncontrolled_peak: f64, kp: f64) -> ControlResult {
    let peak = signed_peak(&tr.strain);
    let settling = if tr.failure.is_some() {
        None
    } else {
        run_metrics::settling_time(&tr.t, &tr.strain, Some(uncontrolled_peak))
    };
    ControlResult {
        reduction: (1.0 - peak.abs() / uncontrolled_peak.abs()) * 100.0,
        settling,
        peak_request: kp / D1 * run_metrics::peak(&tr.strain),
        trace: tr,
    }
}

fn paper_control(kp: f64, one_sided: bool) -> Option<f64> {
    paper::MEAS_CONTROLLED
        .iter()
        .find(|(k, o, _)| *k == kp && *o == one_sided)
        .map(|c| c.2)
}

/// Runs study 4: open loop and every (driver, gain) on each set's profile B (`fast` [s]), the
/// calibrated set first.
pub(super) fn run(
    system: &System,
    sets: &[ParamSet],
    fast: &[f64],
    started: Instant,
) -> Result<ControlResults, String> {
    let mut rows = Vec::new();
    for (k, set) in sets.iter().enumerate().rev() {
        let t_move = fast[k];
        // The histories are kept for the calibrated set's plots and CSV files only.
        let keep = |tr: LoopTrace| (k == CALIBRATED).then_some(tr);
        let unc = control_run(system, set, t_move, None)?;
        let unc_peak = signed_peak(&unc.strain);
        let unc_res = evaluate(unc, unc_peak, 0.0);
        rows.push(ControlRow {
            set: set.name.into(),
            driver: "none".into(),
            kp_nm: 0.0,
            reduction_percent: unc_res.reduction,
            peak_request_v: 0.0,
            run: record(
                format!("control_{}_none", set.key),
                &unc_res,
                t_move,
                unc_peak,
            )?,
            trace: keep(unc_res.trace),
        });
        for d in DRIVERS {
            for kp in KPS {
                let r = evaluate(
                    control_run(system, set, t_move, Some((d, kp)))?,
                    unc_peak,
                    kp,
                );
                rows.push(ControlRow {
                    set: set.name.into(),
                    driver: d.key.into(),
                    kp_nm: kp,
                    reduction_percent: r.reduction,
                    peak_request_v: r.peak_request,
                    run: record(
                        format!("control_{}_{}_kp{kp}", set.key, d.key),
                        &r,
                        t_move,
                        unc_peak,
                    )?,
                    trace: keep(r.trace),
                });
            }
        }
        progress(&format!("  control: {} set done", set.name), started);
    }
    Ok(ControlResults {
        run_time_s: CONTROL_TIME,
        rows,
    })
}

/// Writes study 4's section, table, plots and CSV files.
pub(super) fn write(
    results: &ControlResults,
    sets: &[ParamSet],
    fast: &[f64],
    report: &mut Report,
) {
    let _ = write!(
        report,
        "## 4. Vibration control\n\n\
         The paper's P law E = (Kp/d₁)(ε − ε_d), ε_d = 0, closed at 1 kHz through the three \
         packed FMUs as in study 7: `MotionProfile.fmu` gives θ̈ (the exact mean over the coming \
         step), the plant's `strain` goes to `FlexibleLinkController.fmu` (law 1, \
         `proportional_gain` = Kp, `piezo_constant` = d₁ = {D1} N·m/V as in the plant), whose \
         `actuator_voltage` (Kp/d₁)·ε, clipped to [`voltage_min`, `voltage_max`] = {} V \
         (one-sided) or {} V (both sides), goes back to the plant in the same communication \
         point; then all three step 1 ms. Move: profile B of each set. Each run lasts \
         {CONTROL_TIME} s.\n\n\
         **Definitions.** Peak: the signed strain of largest magnitude over the run. Reduction: \
         1 − |peak| / |uncontrolled peak|. **2% settling time** (docs/METRICS.md): the last time |ε| \
         exceeds 2% of the uncontrolled peak |ε| (the same band for every case of a set) within \
         the {CONTROL_TIME} s run; \"> {CONTROL_TIME}\" if it still does at the end.\n\n",
        voltage_range(&DRIVERS[0]),
        voltage_range(&DRIVERS[1]),
    );
    let mut t = Table::new(&[
        "set",
        "driver",
        "Kp [N·m]",
        "peak ε [µε]",
        "reduction [%]",
        "2% settling [s]",
        "largest E asked [V]",
        "paper, measured peak [µε] (reduction)",
    ]);
    let mut overview: Vec<(String, Driver, &LoopTrace)> = Vec::new();
    // Calibrated set: (reduction %, settling, peak |E| asked) per case, and the uncontrolled settling.
    let mut primary: Vec<(f64, Option<f64>, f64)> = Vec::new();
    let mut primary_unc_settling = None;
    let mut uncontrolled_trace = None;
    for (k, set) in sets.iter().enumerate().rev() {
        let set_rows: Vec<&ControlRow> =
            results.rows.iter().filter(|r| r.set == set.name).collect();
        let Some((unc_row, controlled)) = set_rows.split_first() else {
            continue;
        };
        let unc_peak = unc_row.run.signed_peak_strain;
        let unc_settling = unc_row.run.settling_time_s;
        t.row(vec![
            set.name.into(),
            "none".into(),
            "0".into(),
            fmt(us(unc_peak), 1),
            "0".into(),
            fmt_opt(unc_settling, 2, &format!("> {CONTROL_TIME}")),
            "0".into(),
            format!(
                "{} (simulated {})",
                paper::MEAS_UNCONTROLLED,
                paper::SIM_UNCONTROLLED
            ),
        ]);
        let shown = fast[k] + SHOWN_AFTER_MOVE;
        for row in controlled {
            let Some(d) = DRIVERS.iter().copied().find(|d| d.key == row.driver) else {
                continue;
            };
            let (kp, peak, settling) = (
                row.kp_nm,
                row.run.signed_peak_strain,
                row.run.settling_time_s,
            );
            let paper_ref = paper_control(kp, d.one_sided);
            let mut paper_cell = paper_ref
                .map(|p| format!("{p} ({:.1}%)", paper::measured_reduction(p)))
                .unwrap_or_default();
            if kp == paper::SIM_CONTROLLED_KP && d.one_sided {
                let _ = write!(
                    paper_cell,
                    "; simulated {} ({:.1}%)",
                    paper::SIM_ONE_SIDED_600,
                    (1.0 - paper::SIM_ONE_SIDED_600.abs() / paper::SIM_UNCONTROLLED.abs()) * 100.0
                );
            }
            t.row(vec![
                set.name.into(),
                d.name.into(),
                format!("{kp}"),
                fmt(us(peak), 1),
                fmt(row.reduction_percent, 1),
                fmt_opt(settling, 2, &format!("> {CONTROL_TIME}")),
                fmt(row.peak_request_v, 0),
                paper_cell,
            ]);
            let (Some(unc), Some(tr)) = (&unc_row.trace, &row.trace) else {
                continue;
            };
            let name = format!("control_{}_kp{kp}", d.key);
            let n = ((shown / H).round() as usize + 1).min(tr.t.len());
            report.csv(
                &format!("{name}.csv"),
                &[
                    "t_s",
                    "strain_uncontrolled",
                    "strain_controlled",
                    "voltage_applied_V",
                ],
                &[
                    &tr.t[..n],
                    &unc.strain[..n.min(unc.strain.len())],
                    &tr.strain[..n],
                    &tr.voltage[..n],
                ],
            );
            let mut p1 = Panel::new(
                format!(
                    "Kp = {kp} N·m, {} driver (calibrated, profile B): gauge strain",
                    d.name
                ),
                "time t [s]",
                "strain ε [µε]",
            );
            p1.series.push(Series::line(
                format!("uncontrolled (peak {:.1} µε)", us(unc_peak)),
                xy(&unc.t, &unc.strain, 1e6, shown),
                GREY,
            ));
            p1.series.push(Series::line(
                format!(
                    "P control (peak {:.1} µε, settles in {})",
                    us(peak),
                    fmt_opt(settling, 2, "—") + if settling.is_some() { " s" } else { "" }
                ),
                xy(&tr.t, &tr.strain, 1e6, shown),
                PALETTE[1],
            ));
            let sign = unc_peak.signum();
            p1.h_refs.push(Reference {
                label: format!(
                    "paper, measured uncontrolled |peak| {} µε",
                    paper::MEAS_UNCONTROLLED.abs()
                ),
                value: sign * paper::MEAS_UNCONTROLLED.abs(),
                color: GREY,
            });
            if let Some(p) = paper_ref {
                p1.h_refs.push(Reference {
                    label: format!("paper, measured controlled |peak| {} µε", p.abs()),
                    value: sign * p.abs(),
                    color: PALETTE[3],
                });
            }
            let band = 0.02 * us(unc_peak).abs();
            for (i, b) in [band, -band].into_iter().enumerate() {
                p1.h_refs.push(Reference {
                    label: if i == 0 {
                        format!("±2% of the uncontrolled peak (±{band:.1} µε)")
                    } else {
                        String::new()
                    },
                    value: b,
                    color: PALETTE[2],
                });
            }
            let mut p2 = Panel::new(
                "Voltage applied by the driver",
                "time t [s]",
                "actuator voltage E [V]",
            );
            p2.series.push(Series::line(
                "E after the driver's limits",
                xy(&tr.t, &tr.voltage, 1.0, shown),
                PALETTE[0],
            ));
            p2.y_range = Some((-165.0, 165.0));
            report.plot(&format!("{name}.png"), vec![p1, p2], 1100, 850);
            primary.push((row.reduction_percent, settling, row.peak_request_v));
            overview.push((format!("Kp = {kp} N·m"), d, tr));
        }
        if k == CALIBRATED {
            uncontrolled_trace = unc_row.trace.as_ref();
            primary_unc_settling = unc_settling;
        }
    }
    report.table(
        &format!(
            "4. P control on the 90° move (profile B: T = {:.4} s calibrated, {:.4} s Table I)",
            fast[CALIBRATED], fast[TABLE1]
        ),
        &t,
    );
    // The overview: both drivers, all gains, calibrated set.
    let Some(unc) = uncontrolled_trace else {
        return;
    };
    let shown = fast[CALIBRATED] + SHOWN_AFTER_MOVE;
    let mut panels = Vec::new();
    for d in DRIVERS {
        let mut p = Panel::new(
            format!("P control, {} driver (calibrated set, profile B)", d.name),
            "time t [s]",
            "gauge strain ε [µε]",
        );
        p.series.push(Series::line(
            "uncontrolled",
            xy(&unc.t, &unc.strain, 1e6, shown),
            GREY,
        ));
        for (i, (label, _, tr)) in overview.iter().filter(|o| o.1.key == d.key).enumerate() {
            p.series.push(Series::line(
                label.clone(),
                xy(&tr.t, &tr.strain, 1e6, shown),
                PALETTE[i + 1],
            ));
        }
        p.h_refs.push(Reference {
            label: format!(
                "paper, measured uncontrolled |peak| {} µε",
                paper::MEAS_UNCONTROLLED.abs()
            ),
            value: signed_peak(&unc.strain).signum() * paper::MEAS_UNCONTROLLED.abs(),
            color: GREY,
        });
        for (kp, one, v) in paper::MEAS_CONTROLLED {
            if one == d.one_sided {
                p.h_refs.push(Reference {
                    label: format!("paper, measured Kp = {kp}: |peak| {} µε", v.abs()),
                    value: signed_peak(&unc.strain).signum() * v.abs(),
                    color: if kp == KPS[0] { PALETTE[1] } else { PALETTE[2] },
                });
            }
        }
        panels.push(p);
    }
    report.plot("control_overview.png", panels, 1100, 900);
    let _ = write!(
        report,
        "![control overview](control_overview.png)\n\n\
         One plot per case: {}. CSV: `control_*.csv` (the first {SHOWN_AFTER_MOVE} s after the \
         move, the voltage in a row the one held from that row's t for 1 ms; the settling times \
         use the whole {CONTROL_TIME} s run, whose traces and figures are in `results.json`).\n\n",
        DRIVERS
            .iter()
            .flat_map(|d| {
                KPS.iter()
                    .map(move |kp| format!("[{} {kp}](control_{}_kp{kp}.png)", d.key, d.key))
            })
            .collect::<Vec<_>>()
            .join(", ")
    );
    let range = |v: Vec<f64>| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        (lo, hi)
    };
    let (red_lo, red_hi) = range(primary.iter().map(|p| p.0).collect());
    let (ts_lo, ts_hi) = range(primary.iter().filter_map(|p| p.1).collect());
    let (ask_lo, ask_hi) = range(primary.iter().map(|p| p.2).collect());
    let (paper_lo, paper_hi) = range(
        paper::MEAS_CONTROLLED
            .iter()
            .map(|c| paper::measured_reduction(c.2))
            .collect(),
    );
    let paper_sim = (1.0 - paper::SIM_ONE_SIDED_600.abs() / paper::SIM_UNCONTROLLED.abs()) * 100.0;
    // Where the model puts the patch and the gauge (the FMU's defaults are the presets').
    let geometry = Parameters::model_ii();
    let patch_from = geometry.clamp.length;
    let patch_to = patch_from + geometry.actuator.length;
    let gauge = geometry.gauge_position;
    let d1 = D1;
    let _ = write!(
        report,
        "**What this shows, and why it differs from the paper.** With the calibrated set, P \
         control lowers the peak by only {red_lo:.1}–{red_hi:.1}% (the paper measured {paper_lo:.0}–{paper_hi:.0}% and \
         simulated {paper_sim:.0}%), and it does not shorten the 2% settling time: {} s uncontrolled, \
         {ts_lo:.2}–{ts_hi:.2} s controlled. Three properties of the model as specified explain it:\n\n\
         1. *The peak is forced, and the actuator cannot reach it statically.* The first peak is \
         the quasi-static bending of the acceleration phase. The actuator is a moment pair at \
         {patch_from} m and {patch_to:.3} m: statically a pair of opposite couples bends only the segment \
         between them, so it leaves the curvature at the gauge ({gauge} m, outboard of the patch) \
         unchanged; it acts there only through the link's dynamics.\n\
         2. *E ∝ ε is a stiffness, not a damper.* The actuator moment d₁E = Kp·ε is proportional \
         to the curvature near the patch: in continuous time that stiffens the first mode (the \
         controlled vibration above is visibly faster) without dissipating energy. The 1 ms \
         sample-and-hold adds a small phase lag, which here takes damping *away*: the settling \
         time grows with Kp, faster for the both-sides driver that acts on every half-cycle \
         (study 5).\n\
         3. *The driver saturates.* The controller asks for {ask_lo:.0}–{ask_hi:.0} V at the first \
         peak; the driver gives {V_MAX} V, a moment of {:.2} N·m with d₁ = {d1:e} N·m/V. d₁ is not in \
         the paper (docs/MODEL.md: a plausible value): below saturation the moment Kp·ε does not \
         depend on d₁, in saturation it does.\n\n\
         The paper's reductions therefore need something this model does not have (its \
         measured θ̈(t), an actuator over the gauge, a larger d₁ or driver range, or phase lead \
         in the loop such as strain-rate feedback); tuning Kp alone does not get there \
         (study 5).\n\n",
        fmt_opt(primary_unc_settling, 2, "—"),
        V_MAX * d1,
    );
}

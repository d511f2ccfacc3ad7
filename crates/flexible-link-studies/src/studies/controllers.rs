//! Study 7: which controller, and how much better: open loop, P, strain rate and PPF closed
//! around the plant through the three packed FMUs (motion → plant → controller → plant), on
//! the fast 90° moves, for both parameter sets; then the actuator authority d₁·E_max a PPF
//! loop needs to cut the bang-bang move's peak by the paper's 22 % and 46 %.

use super::laws::{self, Law, LoopModes};
use super::{paper, us, xy, Ctx, V_MAX};
use crate::output::{fmt, fmt_opt, Table};
use crate::plot::{Panel, Series, GREY, PALETTE};
use crate::results::{AuthorityRow, ControllerResults, ControllerRow, RunFigures, RunInput};
use crate::sim::ParamSet;
use crate::system::{Case, LoopTrace, Move, System};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::time::Instant;

/// The reference actuator: d₁ [N·m/V] (the plant FMU's default).
pub const D1: f64 = 1e-3;
/// How long each comparison run lasts [s]: the open loop of the calibrated set needs ~20 s to
/// settle to 2 % of its peak.
const RUN_TIME: f64 = 30.0;
/// The fast moves: 90° in 0.3 s.
pub const MOVES: [Move; 2] = [
    Move {
        key: "bangbang",
        name: "bang-bang 0.3 s",
        profile: 2,
        angle: PI / 2.0,
        duration: 0.3,
    },
    Move {
        key: "cycloidal",
        name: "cycloidal 0.3 s",
        profile: 1,
        angle: PI / 2.0,
        duration: 0.3,
    },
];
/// The peak cuts the authority is sought for [%]: the smallest and largest the paper measured
/// with its controlled runs (module [`paper`], 22.2 % and 46.3 %), rounded to whole percent.
fn cuts() -> [f64; 2] {
    let reductions = paper::MEAS_CONTROLLED.map(|(_, _, peak)| paper::measured_reduction(peak));
    let (lo, hi) = reductions
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &r| {
            (lo.min(r), hi.max(r))
        });
    [lo.round(), hi.round()]
}
/// Authority factors of the sweep (× d₁·E_max = 1e-3 N·m/V × 150 V).
const AUTHORITY: [f64; 10] = [1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0];
/// How long each sweep run lasts [s]: the peak comes during the move or just after.
const SWEEP_TIME: f64 = 2.0;

/// A bang-bang or cycloidal result for the verdict: (set, move, law, peak, residual RMS,
/// settling time, whether the sampled loop is stable with no delay).
type Outcome = (String, &'static str, String, f64, f64, Option<f64>, bool);

/// Per set: its name, the open loop's ζ₁, then each P law's (name, ζ₁, spectral radius with
/// one sample of delay).
type PLoops<'a> = (&'a str, f64, Vec<(String, f64, f64)>);

/// One row of the comparison: the run's figures (docs/METRICS.md) and its trace.
struct Row {
    figures: RunFigures,
    trace: LoopTrace,
}

impl Row {
    fn peak(&self) -> f64 {
        self.figures.peak_abs_strain
    }
    fn rms(&self) -> f64 {
        self.figures.residual_rms_strain.unwrap_or(f64::NAN)
    }
}

/// Records `tr` (a run on `mv` at E_max = [`V_MAX`]) for results.json as `name`.
fn record(name: String, tr: &LoopTrace, mv: Move) -> Result<RunFigures, String> {
    RunFigures::record(RunInput {
        name,
        t: &tr.t,
        step: tr.step,
        strain: &tr.strain,
        voltage: Some(&tr.voltage),
        move_end: mv.duration,
        reference: None,
        limit: Some(V_MAX),
        failed: tr.failure.is_some(),
    })
}

fn measure(system: &System, set: &ParamSet, mv: Move, law: &Law) -> Result<Row, String> {
    let tr = system.run(&Case::at_1khz(
        set,
        mv,
        law.values.clone(),
        D1,
        V_MAX,
        RUN_TIME,
    ))?;
    if let Some(f) = &tr.failure {
        return Err(format!("{} on {}: {f}", law.name, set.name));
    }
    let name = format!("controllers_{}_{}_{}", set.key, mv.key, law.key);
    Ok(Row {
        figures: record(name, &tr, mv)?,
        trace: tr,
    })
}

fn stable(r: f64) -> String {
    format!("{} ({r:.6})", if r < 1.0 { "yes" } else { "**no**" })
}

/// The first authority factor at which `cut` [%] is reached, by linear interpolation of the cut
/// in ln(factor) between the sweep's points; None if the sweep never reaches it.
fn crossing(points: &[(f64, f64)], cut: f64) -> Option<f64> {
    if points.first().is_some_and(|p| p.1 >= cut) {
        return Some(points[0].0);
    }
    points.windows(2).find_map(|w| {
        let ((s0, c0), (s1, c1)) = (w[0], w[1]);
        (c0 < cut && c1 >= cut).then(|| {
            let u = (cut - c0) / (c1 - c0);
            (s0.ln() + u * (s1.ln() - s0.ln())).exp()
        })
    })
}

pub(super) fn study(
    cx: &mut Ctx,
    system: &System,
    sets: &[ParamSet],
    started: Instant,
) -> Result<(), String> {
    let _ = write!(
        cx.report,
        "## 7. Which controller, and how much better\n\n\
         The loop closed through the three packed FMUs: `MotionProfile.fmu` gives \
         `motor_acceleration` (the mean over the coming 1 ms step), the plant's `strain` goes to \
         `FlexibleLinkController.fmu`, whose `actuator_voltage` (it depends directly on the \
         strain, as its description declares) goes back to the plant in the same communication \
         point; then all three step 1 ms. d₁ = {D1} N·m/V and |E| ≤ {V_MAX} V in plant and \
         controller. Runs last {RUN_TIME} s.\n\n\
         **Tuning rule.** {}\n\n\
         **Columns.** ζ₁: the least damping ratio of the sampled closed loop's poles near mode 1 \
         (f₁/3 … 2f₁), from the eigenvalues of the plant's exact discrete model (Φ, Γ, C at 1 ms, \
         `model::linear`) closed with the controller FMU's filter, identified from its impulse \
         response. Peak: max |ε|. 2 % settling: the last time |ε| exceeds 2 % of the run's own \
         peak. Residual RMS: ε over [T, T + 2 s), T the move's end (definitions: docs/METRICS.md). Saturation: time at \
         |E| = {V_MAX} V. Stable: spectral radius of the sampled loop < 1, with no sample and \
         with one sample of loop delay (a master that exchanges values only after stepping \
         both).\n\n",
        laws::TUNING_RULE
    );
    let mut t = Table::new(&[
        "set",
        "move",
        "law",
        "ζ₁",
        "peak |ε| [µε]",
        "2% settling [s]",
        "residual RMS [µε]",
        "max |E| [V]",
        "saturated [s]",
        "stable, delay 0 (ρ)",
        "stable, delay 1 (ρ)",
    ]);
    let mut panels = Vec::new();
    // Per (set, move): (law, peak, residual RMS, settling), open loop first.
    let mut summary: Vec<Outcome> = Vec::new();
    let mut p_loops: Vec<PLoops> = Vec::new();
    let mut rows = Vec::new();
    for set in sets.iter().rev() {
        let f1 = system.plant_f1(set)?;
        let set_laws = laws::laws(f1);
        let mut panel = Panel::new(
            format!(
                "{}: bang-bang 90° in 0.3 s, through the three FMUs",
                set.name
            ),
            "time t [s]",
            "gauge strain ε [µε]",
        );
        for (i, law) in set_laws.iter().enumerate() {
            let lm: LoopModes = laws::loop_modes(system, set, law, D1, V_MAX, f1)?;
            if i == 0 {
                p_loops.push((set.name, lm.zeta1, Vec::new()));
            } else if law.key.starts_with("p") && !law.key.starts_with("ppf") {
                if let Some(last) = p_loops.last_mut() {
                    last.2.push((law.name.clone(), lm.zeta1, lm.radius1));
                }
            }
            for mv in MOVES {
                let r = measure(system, set, mv, law)?;
                let fig = &r.figures;
                t.row(vec![
                    set.name.into(),
                    mv.name.into(),
                    law.name.clone(),
                    fmt(lm.zeta1, 3),
                    fmt(us(fig.peak_abs_strain), 1),
                    fmt_opt(fig.settling_time_s, 2, &format!("> {RUN_TIME}")),
                    fmt_opt(fig.residual_rms_strain.map(us), 1, "—"),
                    fmt_opt(fig.max_voltage_v, 0, "—"),
                    fmt_opt(fig.saturation_time_s, 3, "—"),
                    stable(lm.radius0),
                    stable(lm.radius1),
                ]);
                if mv.key == "bangbang" {
                    let name = format!("controllers_{}_{}.csv", set.key, law.key);
                    let n = r.trace.t.len().min(((mv.duration + 3.0) / 1e-3) as usize);
                    cx.csv(
                        &name,
                        &["t_s", "strain", "voltage_V"],
                        &[&r.trace.t[..n], &r.trace.strain[..n], &r.trace.voltage[..n]],
                    )?;
                    panel.series.push(Series::line(
                        format!("{} (peak {:.0} µε)", law.name, us(r.peak())),
                        xy(&r.trace.t, &r.trace.strain, 1e6, mv.duration + 2.0),
                        if i == 0 { GREY } else { PALETTE[i - 1] },
                    ));
                }
                summary.push((
                    set.name.to_string(),
                    mv.name,
                    law.name.clone(),
                    r.peak(),
                    r.rms(),
                    r.figures.settling_time_s,
                    lm.radius0 < 1.0,
                ));
                rows.push(ControllerRow {
                    set: set.name.into(),
                    motion: mv.name.into(),
                    law: law.name.clone(),
                    zeta1: lm.zeta1,
                    radius_delay0: lm.radius0,
                    radius_delay1: lm.radius1,
                    run: r.figures,
                });
            }
        }
        panels.push(panel);
        super::progress(&format!("  controllers: {} set done", set.name), started);
    }
    cx.table("7. Controllers through the three FMUs", &t);
    cx.plot("controllers.png", panels, 1100, 900)?;
    let _ = write!(
        cx.report,
        "![controllers](controllers.png)\n\nCSV: `controllers_<set>_<law>.csv` (bang-bang move, \
         the first 3.3 s).\n\n"
    );
    let mut verdict = Vec::new();
    for set in sets.iter().rev() {
        for mv in MOVES {
            let rows: Vec<_> = summary
                .iter()
                .filter(|r| r.0 == set.name && r.1 == mv.name)
                .collect();
            let Some(open) = rows.first() else { continue };
            let by = |key: fn(&&&Outcome) -> f64| {
                // Only loops that are stable: an unstable one rings in a limit cycle.
                rows.iter()
                    .skip(1)
                    .filter(|r| r.6)
                    .min_by(|a, b| key(a).total_cmp(&key(b)))
            };
            if let (Some(quiet), Some(low)) = (by(|r| r.4), by(|r| r.3)) {
                verdict.push(format!(
                    "{}, {}: among the stable loops, the least residual vibration with {} ({:.1} µε RMS against {:.1} \
                     open loop, {:.1}× less; settles to 2% in {} s against {} s), the lowest \
                     peak with {} ({:.0} µε against {:.0}, {:+.1}%)",
                    set.name,
                    mv.name,
                    quiet.2,
                    us(quiet.4),
                    us(open.4),
                    open.4 / quiet.4,
                    fmt_opt(quiet.5, 2, "—"),
                    fmt_opt(open.5, 2, "—"),
                    low.2,
                    us(low.3),
                    us(open.3),
                    (low.3 / open.3 - 1.0) * 100.0
                ));
            }
        }
    }
    let p_story: Vec<String> = p_loops
        .iter()
        .map(|(set, open, ps)| {
            let each: Vec<String> = ps
                .iter()
                .map(|(name, zeta, r1)| {
                    format!(
                        "{name}: ζ₁ {zeta:.4}, {} with one sample of delay (ρ = {r1:.6})",
                        if *r1 < 1.0 { "stable" } else { "unstable" }
                    )
                })
                .collect();
            format!("{set} (open loop ζ₁ {open:.4}): {}", each.join("; "))
        })
        .collect();
    let _ = write!(
        cx.report,
        "**Which controller.** {}.\n\n**The P law**, against the open loop's mode-1 damping: \
         {}. See below for how much authority a cut of the forced first peak needs.\n\n",
        verdict.join("; "),
        p_story.join(". ")
    );
    let authority = authority(cx, system, sets, started)?;
    cx.results.study7 = Some(ControllerResults {
        run_time_s: RUN_TIME,
        rows,
        authority,
    });
    Ok(())
}

/// How the PPF gain follows the authority factor s in the sweep.
#[derive(Clone, Copy, PartialEq)]
enum GainRule {
    /// Gp = s × [`laws::PPF_GAIN`]: the same voltage asked for, s times the moment.
    Scaled,
    /// Gp = [`laws::PPF_GAIN`]: the same linear loop, only the saturation moves.
    Fixed,
}

impl GainRule {
    fn name(self) -> &'static str {
        match self {
            GainRule::Scaled => "Gp ∝ authority",
            GainRule::Fixed => "Gp fixed",
        }
    }

    fn gain(self, s: f64) -> f64 {
        match self {
            GainRule::Scaled => s,
            GainRule::Fixed => 1.0,
        }
    }
}

/// The authority sweep on the bang-bang move.
fn authority(
    cx: &mut Ctx,
    system: &System,
    sets: &[ParamSet],
    started: Instant,
) -> Result<Vec<AuthorityRow>, String> {
    let mv = MOVES[0];
    let mut rows = Vec::new();
    let base = D1 * V_MAX;
    let _ = write!(
        cx.report,
        "### Actuator authority for the paper's cuts\n\n\
         How much moment d₁·E_max a damping controller needs to cut the bang-bang move's peak \
         |ε| by {}% and {}% (the range of the paper's measured cuts): PPF as tuned above, \
         d₁ = s × {D1} N·m/V in plant and controller, E_max = {V_MAX} V, for s = {}; the gain \
         either scaled with the authority, Gp = s × {} N·m (the same voltage asked for, s times \
         the moment: the rule asked for), or fixed (the same linear loop; only the driver's \
         saturation moves). Today's authority is s = 1: {base} N·m. A cut is interpolated \
         linearly in ln s between the sweep's points, over the points where the sampled loop is \
         stable; each run lasts {SWEEP_TIME} s. ρ: spectral radius of the sampled loop, no \
         delay.\n\n",
        cuts()[0],
        cuts()[1],
        AUTHORITY
            .iter()
            .map(|s| format!("{s}"))
            .collect::<Vec<_>>()
            .join(", "),
        laws::PPF_GAIN,
    );
    let mut t = Table::new(&[
        "set",
        "gain",
        "s",
        "d₁·E_max [N·m]",
        "peak |ε| [µε]",
        "cut [%]",
        "ρ",
    ]);
    let mut findings = Vec::new();
    let mut curves = Panel::new(
        "PPF on the bang-bang move: peak cut against actuator authority",
        "authority d₁·E_max [N·m]",
        "cut of the peak |ε| [%]",
    );
    let mut colour = 0;
    for set in sets.iter().rev() {
        let f1 = system.plant_f1(set)?;
        let run = |s: f64, gain: f64| -> Result<LoopTrace, String> {
            system.run(&Case::at_1khz(
                set,
                mv,
                (s > 0.0).then(|| laws::ppf(f1, gain).values).flatten(),
                D1 * s.max(1.0),
                V_MAX,
                SWEEP_TIME,
            ))
        };
        let open_trace = run(0.0, 0.0)?;
        let open = record(format!("authority_{}_open", set.key), &open_trace, mv)?.peak_abs_strain;
        for rule in [GainRule::Scaled, GainRule::Fixed] {
            let mut points = Vec::new();
            for s in AUTHORITY {
                let law = laws::ppf(f1, rule.gain(s));
                let lm = laws::loop_modes(system, set, &law, D1 * s, V_MAX, f1)?;
                let tr = run(s, rule.gain(s))?;
                let name = format!(
                    "authority_{}_{}_s{s}",
                    set.key,
                    if rule == GainRule::Scaled {
                        "scaled"
                    } else {
                        "fixed"
                    }
                );
                let fig = record(name, &tr, mv)?;
                let cut = if tr.failure.is_some() {
                    f64::NAN
                } else {
                    (1.0 - fig.peak_abs_strain / open) * 100.0
                };
                rows.push(AuthorityRow {
                    set: set.name.into(),
                    rule: rule.name().into(),
                    factor: s,
                    authority_nm: s * base,
                    cut_percent: cut,
                    radius_delay0: lm.radius0,
                    open_peak_abs_strain: open,
                    run: fig,
                });
                t.row(vec![
                    set.name.into(),
                    rule.name().into(),
                    format!("{s}"),
                    fmt(s * base, 3),
                    fmt(us(tr.peak()), 1),
                    fmt(cut, 1),
                    fmt(lm.radius0, 6),
                ]);
                if s == 1.0 && rule == GainRule::Scaled {
                    findings.push(format!(
                        "{}: today, PPF {} the peak by {:.1}% ({:.0} → {:.0} µε)",
                        set.name,
                        if cut < 0.0 { "raises" } else { "lowers" },
                        cut.abs(),
                        us(open),
                        us(tr.peak())
                    ));
                }
                if cut.is_finite() && lm.radius0 < 1.0 {
                    points.push((s, cut));
                }
            }
            curves.series.push(
                Series::line(
                    format!("{}, {}", set.name, rule.name()),
                    points.iter().map(|(s, c)| (s * base, *c)).collect(),
                    PALETTE[colour],
                )
                .dots(),
            );
            colour += 1;
            let best = points
                .iter()
                .copied()
                .fold(
                    (0.0, f64::NEG_INFINITY),
                    |b, p| if p.1 > b.1 { p } else { b },
                );
            for cut in cuts() {
                findings.push(match crossing(&points, cut) {
                    Some(s) => format!(
                        "{}, {}: a {cut}% cut needs d₁·E_max ≈ {:.3} N·m ({:.2}× today's)",
                        set.name,
                        rule.name(),
                        s * base,
                        s
                    ),
                    None => {
                        let best = if best.1 > 0.0 {
                            format!(
                                "the sweep's best is {:.1}% at {:.2} N·m",
                                best.1,
                                best.0 * base
                            )
                        } else {
                            format!("every authority raises it, least by {:.1}%", -best.1)
                        };
                        format!(
                            "{}, {}: no authority up to {:.2} N·m cuts the peak by {cut}% \
                             ({best})",
                            set.name,
                            rule.name(),
                            AUTHORITY[AUTHORITY.len() - 1] * base,
                        )
                    }
                });
            }
        }
        super::progress(&format!("  authority: {} set done", set.name), started);
    }
    cx.table("7b. Authority sweep (PPF, bang-bang move)", &t);
    cx.plot("controllers_authority.png", vec![curves], 1000, 600)?;
    let _ = write!(
        cx.report,
        "![authority](controllers_authority.png)\n\n**Authority needed.** {}. So the \
         paper's {}–{} % cuts are not to be had at today's authority ({base} N·m).\n\n",
        findings.join("; "),
        cuts()[0],
        cuts()[1]
    );
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::crossing;

    #[test]
    fn crossing_interpolates_in_the_log_of_the_factor() {
        let pts = [(1.0, 10.0), (4.0, 30.0), (8.0, 20.0)];
        // Halfway from 10 to 30 is halfway in ln s from 1 to 4: s = 2.
        assert!((crossing(&pts, 20.0).unwrap() - 2.0).abs() < 1e-12);
        assert_eq!(crossing(&pts, 5.0), Some(1.0));
        assert_eq!(crossing(&pts, 31.0), None);
    }
}

//! Study 7's second part: the actuator authority d₁·E_max a PPF loop needs to cut the
//! bang-bang move's peak by the range of the paper's measured cuts, through the three FMUs.

use super::{record, D1, MOVES};
use crate::output::{fmt, Table};
use crate::plot::{Panel, Series, PALETTE};
use crate::report::Report;
use crate::results::{AuthorityRow, RunFigures};
use crate::sim::ParamSet;
use crate::studies::laws;
use crate::studies::{paper, us, V_MAX};
use crate::system::{Case, LoopTrace, System};
use std::fmt::Write as _;
use std::time::Instant;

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

/// The sweep's runs: its rows and, per set, the open loop's run.
pub(super) type Sweep = (Vec<AuthorityRow>, Vec<(String, RunFigures)>);

/// Runs the authority sweep on the bang-bang move.
pub(super) fn run(system: &System, sets: &[ParamSet], started: Instant) -> Result<Sweep, String> {
    let mv = MOVES[0];
    let mut rows = Vec::new();
    let mut opens = Vec::new();
    let base = D1 * V_MAX;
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
        let open_fig = record(format!("authority_{}_open", set.key), &open_trace, mv)?;
        let open = open_fig.peak_abs_strain;
        opens.push((set.name.to_string(), open_fig));
        for rule in [GainRule::Scaled, GainRule::Fixed] {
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
            }
        }
        crate::studies::progress(&format!("  authority: {} set done", set.name), started);
    }
    Ok((rows, opens))
}

/// Writes the sweep's section, table and plot.
pub(super) fn write(rows: &[AuthorityRow], sets: &[ParamSet], report: &mut Report) {
    let base = D1 * V_MAX;
    let _ = write!(
        report,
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
        for rule in [GainRule::Scaled, GainRule::Fixed] {
            let mut points = Vec::new();
            for row in rows
                .iter()
                .filter(|r| r.set == set.name && r.rule == rule.name())
            {
                let (s, cut, open) = (row.factor, row.cut_percent, row.open_peak_abs_strain);
                let peak = row.run.peak_abs_strain;
                t.row(vec![
                    set.name.into(),
                    rule.name().into(),
                    format!("{s}"),
                    fmt(s * base, 3),
                    fmt(us(peak), 1),
                    fmt(cut, 1),
                    fmt(row.radius_delay0, 6),
                ]);
                if s == 1.0 && rule == GainRule::Scaled {
                    findings.push(format!(
                        "{}: today, PPF {} the peak by {:.1}% ({:.0} → {:.0} µε)",
                        set.name,
                        if cut < 0.0 { "raises" } else { "lowers" },
                        cut.abs(),
                        us(open),
                        us(peak)
                    ));
                }
                if cut.is_finite() && row.radius_delay0 < 1.0 {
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
    }
    report.table("7b. Authority sweep (PPF, bang-bang move)", &t);
    report.plot("controllers_authority.png", vec![curves], 1000, 600);
    let _ = write!(
        report,
        "![authority](controllers_authority.png)\n\n**Authority needed.** {}. So the \
         paper's {}–{} % cuts are not to be had at today's authority ({base} N·m).\n\n",
        findings.join("; "),
        cuts()[0],
        cuts()[1]
    );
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

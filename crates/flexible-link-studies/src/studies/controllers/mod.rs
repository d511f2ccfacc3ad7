//! Study 7: which controller, and how much better: open loop, P, strain rate and PPF closed
//! around the plant through the three packed FMUs (motion → plant → controller → plant), on
//! the fast 90° moves, for both parameter sets; then the actuator authority d₁·E_max a PPF
//! loop needs to cut the bang-bang move's peak by the paper's 22 % and 46 %.

use super::laws::{self, Law, LoopModes};
use super::{us, xy, V_MAX};
use crate::output::{fmt, fmt_opt, Table};
use crate::plot::{Panel, Series, GREY, PALETTE};
use crate::report::Report;
use crate::results::{ControllerResults, ControllerRow, RunFigures, RunInput};
use crate::sim::ParamSet;
use crate::system::{Case, LoopTrace, Move, System};
use std::f64::consts::PI;

mod authority;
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
/// A bang-bang or cycloidal result for the verdict: (set, move, law, peak, residual RMS,
/// settling time, whether the sampled loop is stable with no delay).
type Outcome = (String, &'static str, String, f64, f64, Option<f64>, bool);

/// Per set: its name, the open loop's ζ₁, then each P law's (name, ζ₁, spectral radius with
/// one sample of delay).
type PLoops<'a> = (&'a str, f64, Vec<(String, f64, f64)>);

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

/// One comparison run of `law` on `mv`: its figures and histories.
fn measure(
    system: &System,
    set: &ParamSet,
    mv: Move,
    law: &Law,
) -> Result<(RunFigures, LoopTrace), String> {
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
    Ok((record(name, &tr, mv)?, tr))
}

fn stable(r: f64) -> String {
    format!("{} ({r:.6})", if r < 1.0 { "yes" } else { "**no**" })
}

/// Runs study 7: every law on both moves for each set (the calibrated set first), then the
/// authority sweep.
pub(super) fn run(
    system: &System,
    sets: &[ParamSet],
    started: Instant,
) -> Result<ControllerResults, String> {
    let mut rows = Vec::new();
    for set in sets.iter().rev() {
        let f1 = system.plant_f1(set)?;
        for law in &laws::laws(f1) {
            let lm: LoopModes = laws::loop_modes(system, set, law, D1, V_MAX, f1)?;
            for mv in MOVES {
                let (figures, trace) = measure(system, set, mv, law)?;
                rows.push(ControllerRow {
                    set: set.name.into(),
                    motion: mv.name.into(),
                    law: law.name.clone(),
                    zeta1: lm.zeta1,
                    radius_delay0: lm.radius0,
                    radius_delay1: lm.radius1,
                    run: figures,
                    set_key: set.key.into(),
                    law_key: law.key.clone(),
                    // The CSV files and the plot show the bang-bang move only.
                    trace: (mv.key == MOVES[0].key).then_some(trace),
                });
            }
        }
        super::progress(&format!("  controllers: {} set done", set.name), started);
    }
    let (authority, authority_open) = authority::run(system, sets, started)?;
    Ok(ControllerResults {
        run_time_s: RUN_TIME,
        rows,
        authority,
        authority_open,
    })
}

/// Writes study 7's sections: the comparison and the authority sweep.
pub(super) fn write(results: &ControllerResults, sets: &[ParamSet], report: &mut Report) {
    let _ = write!(
        report,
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
    for set in sets.iter().rev() {
        let mut panel = Panel::new(
            format!(
                "{}: bang-bang 90° in 0.3 s, through the three FMUs",
                set.name
            ),
            "time t [s]",
            "gauge strain ε [µε]",
        );
        let set_rows: Vec<&ControllerRow> =
            results.rows.iter().filter(|r| r.set == set.name).collect();
        // The rows run law by law, each on every move: law i's rows are chunk i.
        for (i, law_rows) in set_rows.chunks(MOVES.len()).enumerate() {
            let first = law_rows[0];
            if i == 0 {
                p_loops.push((set.name, first.zeta1, Vec::new()));
            } else if first.law_key.starts_with("p") && !first.law_key.starts_with("ppf") {
                if let Some(last) = p_loops.last_mut() {
                    last.2
                        .push((first.law.clone(), first.zeta1, first.radius_delay1));
                }
            }
            for (row, mv) in law_rows.iter().zip(MOVES) {
                let fig = &row.run;
                t.row(vec![
                    set.name.into(),
                    mv.name.into(),
                    row.law.clone(),
                    fmt(row.zeta1, 3),
                    fmt(us(fig.peak_abs_strain), 1),
                    fmt_opt(fig.settling_time_s, 2, &format!("> {RUN_TIME}")),
                    fmt_opt(fig.residual_rms_strain.map(us), 1, "—"),
                    fmt_opt(fig.max_voltage_v, 0, "—"),
                    fmt_opt(fig.saturation_time_s, 3, "—"),
                    stable(row.radius_delay0),
                    stable(row.radius_delay1),
                ]);
                if let Some(tr) = &row.trace {
                    let name = format!("controllers_{}_{}.csv", row.set_key, row.law_key);
                    let n = tr.t.len().min(((mv.duration + 3.0) / 1e-3) as usize);
                    report.csv(
                        &name,
                        &["t_s", "strain", "voltage_V"],
                        &[&tr.t[..n], &tr.strain[..n], &tr.voltage[..n]],
                    );
                    panel.series.push(Series::line(
                        format!("{} (peak {:.0} µε)", row.law, us(fig.peak_abs_strain)),
                        xy(&tr.t, &tr.strain, 1e6, mv.duration + 2.0),
                        if i == 0 { GREY } else { PALETTE[i - 1] },
                    ));
                }
                summary.push((
                    set.name.to_string(),
                    mv.name,
                    row.law.clone(),
                    fig.peak_abs_strain,
                    fig.residual_rms_strain.unwrap_or(f64::NAN),
                    fig.settling_time_s,
                    row.radius_delay0 < 1.0,
                ));
            }
        }
        panels.push(panel);
    }
    report.table("7. Controllers through the three FMUs", &t);
    report.plot("controllers.png", panels, 1100, 900);
    let _ = write!(
        report,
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
        report,
        "**Which controller.** {}.\n\n**The P law**, against the open loop's mode-1 damping: \
         {}. See below for how much authority a cut of the forced first peak needs.\n\n",
        verdict.join("; "),
        p_story.join(". ")
    );
    authority::write(&results.authority, sets, report);
}

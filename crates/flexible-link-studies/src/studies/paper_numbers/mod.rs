//! Study 8: the paper's calculated P-control result for Model II (Kp = 600 N·m, a cut of about
//! 75 %), which study 4 does not reproduce, tested against four readings of the paper, alone
//! and combined, through the three packed FMUs:
//!
//! - (i) the strain at Model II's node 3, the actuator's outer node, read inside the actuator
//!   element (`gauge_element` = inboard): a sensor collocated with the actuator;
//! - (ii) the actuator element with the link's stiffness only (`actuator_stiffness` = false);
//! - (iii) a faster loop, [`FAST_STEP`] instead of 1 ms;
//! - (iv) a move whose uncontrolled peak at the reading's sensor is the paper's: study 3's
//!   profile B (π/2, cycloidal) with its duration found again for that sensor and peak, as
//!   study 3 found it for the 0.111 m gauge.
//!
//! Why (i) and (ii) can matter, in closed form: a held moment pair bends only the patch, so a
//! collocated gauge feels the actuator statically, with ε = −(h/2)·d₁E/EI_patch, while the
//! gauge at 0.111 m does not. Under P control E = (Kp/d₁)ε a forced quasi-static strain ε_f then
//! settles at ε_f/(1 + r) with r = Kp·(h/2)/EI_patch: a cut of r/(1 + r), larger the softer the
//! patch element.

use super::controllers::D1;
use super::laws;
use super::{paper, us, xy, CALIBRATED, V_MAX};
use crate::output::{fmt, Table};
use crate::plot::{Panel, Series, GREY, PALETTE};
use crate::report::Report;
use crate::sim::ParamSet;
use crate::system::{LoopTrace, Move, System};
use flexible_link_model::params::PRESET_GAUGE_POSITION;
use serde::Serialize;
use std::fmt::Write as _;

mod readings;
mod verdict;
use readings::{
    largest, p_law, paper_cases, Extremes, PaperCase, Reading, Row, Runner, AFTER_MOVE, FAST_STEP,
    MATCH_TOLERANCE,
};
use verdict::write_verdict;

/// Study 8's figures.
#[derive(Serialize)]
pub struct PaperNumbersResults {
    /// The plant's set (the calibrated one).
    pub set: ParamSet,
    /// The paper's gain Kp [N·m].
    pub kp_nm: f64,
    /// The actuator's outer node, reading (i)'s gauge position [m].
    pub actuator_outer_node_m: f64,
    /// Profile B's duration, the base move [s].
    pub profile_b_duration_s: f64,
    /// The paper's controlled cases the rows are matched to.
    pub paper_cases: Vec<PaperCase>,
    /// One row per (reading, move, driver).
    pub rows: Vec<Row>,
    /// The (iv) targets no move was found for, and why.
    pub unreachable: Vec<String>,
    /// Half the link thickness h/2, the gauge's lever [m].
    pub half_thickness_m: f64,
    /// The link's bending stiffness EI [N·m²].
    pub link_bending_stiffness_nm2: f64,
    /// The actuator element's EI with the patch's own stiffness [N·m²].
    pub patch_bending_stiffness_nm2: f64,
    /// The quasi-static cut r/(1 + r) of each row's reading, for a collocated one [%].
    pub quasi_static_cut_percent: Vec<Option<f64>>,
    /// The plot's runs on the text's case (not in results.json).
    #[serde(skip)]
    pub text_case: Vec<TextCaseRuns>,
}

/// The runs on the text's case one panel of the plot shows.
pub struct TextCaseRuns {
    /// The row's readings' label.
    pub label: String,
    /// The row's move.
    pub motion: String,
    /// The move's duration T [s].
    pub duration: f64,
    /// Open loop, one-sided, both sides.
    pub runs: Vec<LoopTrace>,
}

/// Runs study 8 on the calibrated set of `sets`; `fast` holds profile B's durations.
pub(super) fn run(
    system: &System,
    sets: &[ParamSet],
    fast: &[f64],
) -> Result<PaperNumbersResults, String> {
    let set = &sets[CALIBRATED];
    let p = laws::plant_parameters(set, D1);
    let node = p.clamp.length + p.actuator.length;
    let base = Move {
        key: "profile_b",
        name: "profile B",
        profile: 1,
        angle: paper::MOVE_ANGLE,
        duration: fast[CALIBRATED],
    };
    let kp = paper::SIM_CONTROLLED_KP;
    let cases = paper_cases();
    let runner = Runner {
        system,
        set,
        base,
        node,
    };
    let f1 = system.plant_f1(set)?;
    let law = p_law();
    let mut rows: Vec<Row> = Vec::new();
    let mut unreachable: Vec<String> = Vec::new();
    for reading in Reading::all() {
        let lm = laws::loop_modes_of(
            system,
            &reading.parameters(&p, node),
            reading.step(),
            &law,
            V_MAX,
            f1,
        )?;
        let open_b = runner.peak(reading, base.duration, None)?;
        for one_sided in [true, false] {
            rows.push(Row {
                reading,
                motion: format!("profile B, T = {:.3} s", base.duration),
                duration: base.duration,
                uncontrolled: open_b,
                one_sided,
                controlled: runner.peak(reading, base.duration, Some(one_sided))?,
                radius0: lm.radius0,
                radius1: lm.radius1,
                paper: None,
            });
        }
        // (target, the match found for it): the text's two cases share their uncontrolled peak.
        let mut matched: Vec<(f64, Option<(f64, Extremes)>)> = Vec::new();
        for (i, case) in cases.iter().enumerate() {
            let target = case.uncontrolled * 1e-6;
            let found = match matched.iter().find(|m| m.0 == target) {
                Some(&(_, found)) => found,
                None => {
                    let found = runner.matched(reading, target, largest(open_b));
                    if let Err(why) = &found {
                        unreachable.push(why.clone());
                    }
                    let found = found.ok();
                    matched.push((target, found));
                    found
                }
            };
            let Some((duration, open)) = found else {
                continue;
            };
            let controlled = runner.peak(reading, duration, Some(case.one_sided))?;
            rows.push(Row {
                reading,
                motion: format!("(iv) T = {duration:.3} s"),
                duration,
                uncontrolled: open,
                one_sided: case.one_sided,
                controlled,
                radius0: lm.radius0,
                radius1: lm.radius1,
                paper: Some((i, us(controlled.0) / case.controlled - 1.0)),
            });
        }
    }

    let h_half = 0.5 * p.link_thickness;
    let ei_link = p.link.bending_stiffness();
    let ei_patch = |bare: bool| {
        ei_link
            + if bare {
                0.0
            } else {
                p.actuator.bending_stiffness()
            }
    };
    let quasi_static = |r: &Reading| {
        r.collocated.then(|| {
            let ratio = kp * h_half / ei_patch(r.bare_patch);
            100.0 * ratio / (1.0 + ratio)
        })
    };
    let text_case = text_case_runs(&runner, &rows)?;
    Ok(PaperNumbersResults {
        set: set.clone(),
        kp_nm: kp,
        actuator_outer_node_m: node,
        profile_b_duration_s: base.duration,
        quasi_static_cut_percent: rows.iter().map(|r| quasi_static(&r.reading)).collect(),
        paper_cases: cases.into(),
        rows,
        unreachable,
        half_thickness_m: h_half,
        link_bending_stiffness_nm2: ei_link,
        patch_bending_stiffness_nm2: ei_patch(false),
        text_case,
    })
}

/// Writes study 8's section, table, verdict and plot.
pub(super) fn write(r: &PaperNumbersResults, report: &mut Report) {
    let (kp, node, set, cases) = (r.kp_nm, r.actuator_outer_node_m, &r.set, &r.paper_cases);
    let base_duration = r.profile_b_duration_s;
    let gauge = PRESET_GAUGE_POSITION;
    let _ = write!(
        report,
        "## 8. The paper's calculated P-control cut\n\n\
         The paper's simulation of Model II with Kp = {kp} N·m cuts the strain \"at Node 3\" by \
         about 75 %: in its text from {} to {} µε with a one-sided driver ({:.1} %) and {} µε \
         with both sides ({:.1} %); in Fig. 18's labels from {} to {} µε ({:.1} %). The table's \
         first rows are study 4's model and move. This study tests four readings that could \
         explain the gap, alone and combined, on the {} set, with the paper's P law in the controller FMU and the loop \
         through the three FMUs as in study 7 (no delay, d₁ = {D1} N·m/V, |E| ≤ {V_MAX} V):\n\n\
         - **(i)** the gauge at node 3 = {node:.3} m, the actuator's outer node, read inside the \
           actuator element (`gauge_position` = {node:.3}, `gauge_element` = 2): a collocated \
           sensor, where the gauge at {gauge} m is not;\n\
         - **(ii)** the actuator element with the link's stiffness alone \
           (`actuator_stiffness` = false);\n\
         - **(iii)** a loop at {} ms instead of 1 ms (communication step and the controller's \
           `sample_period`);\n\
         - **(iv)** study 3's cycloidal π/2 profile B ({:.4} s) with its duration found again, \
           as study 3 found it for the {gauge} m gauge, so that the uncontrolled peak at the \
           reading's sensor is the paper's {} or {} µε (to a relative {MATCH_TOLERANCE:e}).\n\n\
         Peaks: the largest +ε and the most negative −ε over the move and {AFTER_MOVE} s \
         after. +ε is the acceleration phase's forced strain, the polarity a one-sided driver \
         acts on (E = (Kp/d₁)ε ≥ 0); (iv) matches the larger magnitude. A cut is \
         1 − controlled / uncontrolled at the same sensor, of +ε and of max |ε|. ρ: spectral radius of the sampled loop (plant's exact \
         discrete model at the loop's step with the identified controller), with 0 and 1 sample \
         of delay. The quasi-static cut is r/(1 + r), r = Kp·(h/2)/EI_patch, for a collocated \
         sensor (see below).\n\n",
        -paper::TEXT_UNCONTROLLED,
        paper::TEXT_ONE_SIDED_600.abs(),
        cases[0].cut(),
        paper::TEXT_BOTH_SIDES_600.abs(),
        cases[1].cut(),
        -paper::SIM_UNCONTROLLED,
        paper::SIM_ONE_SIDED_600.abs(),
        cases[2].cut(),
        set.name,
        FAST_STEP * 1e3,
        base_duration,
        cases[0].uncontrolled,
        cases[2].uncontrolled,
    );

    let pm = |(hi, lo): Extremes| format!("+{:.1} / {:.1}", us(hi), us(lo));
    let mut t = Table::new(&[
        "readings",
        "move",
        "driver",
        "uncontrolled +ε / −ε [µε]",
        "controlled +ε / −ε [µε]",
        "cut of +ε [%]",
        "cut of max |ε| [%]",
        "quasi-static cut [%]",
        "ρ, delay 0",
        "ρ, delay 1",
        "paper (cut)",
        "+ε vs paper",
    ]);
    for (row, quasi) in r.rows.iter().zip(&r.quasi_static_cut_percent) {
        t.row(vec![
            row.reading.label(),
            row.motion.clone(),
            if row.one_sided {
                "one-sided"
            } else {
                "both sides"
            }
            .into(),
            pm(row.uncontrolled),
            pm(row.controlled),
            fmt(row.cut(), 1),
            fmt(row.cut_largest(), 1),
            quasi.map_or("—".into(), |c| fmt(c, 1)),
            stability(row.radius0),
            stability(row.radius1),
            row.paper.map_or("—".into(), |(i, _)| {
                format!(
                    "{}: {} ({:.1} %)",
                    cases[i].source,
                    cases[i].controlled,
                    cases[i].cut()
                )
            }),
            row.paper
                .map_or("—".into(), |(_, e)| format!("{:+.0} %", 100.0 * e)),
        ]);
    }
    report.table(
        "Study 8: the paper's P-control cut under readings (i)–(iv)",
        &t,
    );
    if !r.unreachable.is_empty() {
        let _ = writeln!(
            report,
            "\nNo π/2 cycloidal move was found for these uncontrolled peaks:\n\n{}\n",
            r.unreachable
                .iter()
                .map(|u| format!("- {u}"))
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
    write_verdict(
        report,
        &r.rows,
        cases,
        r.link_bending_stiffness_nm2,
        r.patch_bending_stiffness_nm2,
        r.half_thickness_m,
    );
    plot_text_case(report, &r.text_case);
}

/// The row stable with no delay whose controlled +ε peak is nearest paper case `case`'s
/// controlled figure, and how far off it is (relative).
fn closest(rows: &[Row], case: usize) -> Option<(&Row, f64)> {
    rows.iter()
        .filter(|r| r.radius0 < 1.0)
        .filter_map(|r| r.paper.filter(|p| p.0 == case).map(|p| (r, p.1)))
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
}

/// The runs of the text's case (its uncontrolled 92.4 µε): study 4's model and the closest
/// stable reading, each on its own matched move, open loop and under P with both drivers.
fn text_case_runs(runner: &Runner, rows: &[Row]) -> Result<Vec<TextCaseRuns>, String> {
    let on_text = |r: &&Row| r.paper.is_some_and(|p| p.0 == 0);
    let today = rows
        .iter()
        .find(|r| on_text(r) && r.reading == Reading::all()[0]);
    let nearest = closest(rows, 0).map(|(r, _)| r);
    let mut out = Vec::new();
    for row in [today, nearest].into_iter().flatten() {
        let runs = [None, Some(true), Some(false)]
            .into_iter()
            .map(|driver| runner.trace(row.reading, row.duration, driver))
            .collect::<Result<Vec<_>, _>>()?;
        out.push(TextCaseRuns {
            label: row.reading.label(),
            motion: row.motion.clone(),
            duration: row.duration,
            runs,
        });
    }
    Ok(out)
}

/// Strain histories on the text's case, a panel per row of [`text_case_runs`].
fn plot_text_case(report: &mut Report, text_case: &[TextCaseRuns]) {
    let mut panels = Vec::new();
    for case in text_case {
        let mut panel = Panel::new(
            format!(
                "{}, {}: P at Kp = {} N·m",
                case.label,
                case.motion,
                paper::SIM_CONTROLLED_KP
            ),
            "time t [s]",
            "strain at the reading's sensor ε [µε]",
        );
        let t_max = case.duration + 1.0;
        for (i, (name, tr)) in ["open loop", "one-sided", "both sides"]
            .into_iter()
            .zip(&case.runs)
            .enumerate()
        {
            let (hi, lo) = tr.extremes();
            panel.series.push(Series::line(
                format!("{name} (+{:.1} / {:.1} µε)", us(hi), us(lo)),
                xy(&tr.t, &tr.strain, 1e6, t_max),
                if i == 0 { GREY } else { PALETTE[i - 1] },
            ));
        }
        panels.push(panel);
    }
    report.plot("paper_numbers.png", panels, 1100, 800);
    let _ = write!(
        report,
        "![the text's case: study 4's model and the closest reading](paper_numbers.png)\n\n"
    );
}

fn stability(radius: f64) -> String {
    format!(
        "{:.6}{}",
        radius,
        if radius < 1.0 { "" } else { " **unstable**" }
    )
}

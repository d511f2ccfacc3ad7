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
use super::{paper, us, xy, Ctx, CALIBRATED, V_MAX};
use crate::output::{fmt, Table};
use crate::plot::{Panel, Series, GREY, PALETTE};
use crate::sim::{ParamSet, H};
use crate::system::{Case, LoopTrace, Move, System};
use flexible_link_piezo::model::params::PRESET_GAUGE_POSITION;
use flexible_link_piezo::model::{GaugeElement, Parameters};
use fmi2_importer::Value;
use std::fmt::Write as _;

mod verdict;
use verdict::write_verdict;

/// The faster loop of reading (iii) [s].
pub const FAST_STEP: f64 = 2e-4;
/// How long each run lasts after the move [s]: the peak comes during the move or just after.
const AFTER_MOVE: f64 = 2.0;
/// (iv) rescales the move's duration until the uncontrolled peak is within this of the target.
const MATCH_TOLERANCE: f64 = 1e-4;
/// (iv) gives up after this many runs.
const MATCH_RUNS: usize = 12;

/// The paper's law: P at its simulated gain.
fn p_law() -> laws::Law {
    laws::p(paper::SIM_CONTROLLED_KP)
}

/// One combination of the readings (i)–(iii); (iv) is the move, chosen per row.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Reading {
    collocated: bool,
    bare_patch: bool,
    fast_loop: bool,
}

impl Reading {
    /// All eight combinations, today's model first.
    fn all() -> Vec<Reading> {
        (0..8)
            .map(|k| Reading {
                collocated: k & 1 != 0,
                bare_patch: k & 2 != 0,
                fast_loop: k & 4 != 0,
            })
            .collect()
    }

    fn label(&self) -> String {
        let parts: Vec<&str> = [
            (self.collocated, "(i)"),
            (self.bare_patch, "(ii)"),
            (self.fast_loop, "(iii)"),
        ]
        .iter()
        .filter(|(on, _)| *on)
        .map(|(_, l)| *l)
        .collect();
        if parts.is_empty() {
            "none (study 4's model)".into()
        } else {
            parts.join(" + ")
        }
    }

    fn step(&self) -> f64 {
        if self.fast_loop {
            FAST_STEP
        } else {
            H
        }
    }

    /// `base` as the plant FMU runs it with [`Reading::plant_values`], for the linear model.
    fn parameters(&self, base: &Parameters, node: f64) -> Parameters {
        let mut p = base.clone();
        if self.collocated {
            p.gauge_position = node;
            p.gauge_element = GaugeElement::Inboard;
        }
        p.actuator_stiffness = !self.bare_patch;
        p
    }

    /// The plant's start values for this reading; `node` is the actuator's outer node [m].
    fn plant_values(&self, node: f64) -> Vec<(&'static str, Value)> {
        let mut v = Vec::new();
        if self.collocated {
            v.push(("gauge_position", Value::Real(node)));
            v.push(("gauge_element", Value::Integer(2)));
        }
        if self.bare_patch {
            v.push(("actuator_stiffness", Value::Boolean(false)));
        }
        v
    }
}

/// A controlled result the paper reports: from the uncontrolled peak, with a driver, to the
/// controlled peak [µε] (magnitudes; the paper's gauge sits on the other face).
struct PaperCase {
    source: &'static str,
    uncontrolled: f64,
    one_sided: bool,
    controlled: f64,
}

impl PaperCase {
    fn cut(&self) -> f64 {
        (1.0 - self.controlled / self.uncontrolled) * 100.0
    }
}

fn paper_cases() -> [PaperCase; 3] {
    [
        PaperCase {
            source: "text, one-sided",
            uncontrolled: paper::TEXT_UNCONTROLLED.abs(),
            one_sided: true,
            controlled: paper::TEXT_ONE_SIDED_600.abs(),
        },
        PaperCase {
            source: "text, both sides",
            uncontrolled: paper::TEXT_UNCONTROLLED.abs(),
            one_sided: false,
            controlled: paper::TEXT_BOTH_SIDES_600.abs(),
        },
        PaperCase {
            source: "Fig. 18, one-sided",
            uncontrolled: paper::SIM_UNCONTROLLED.abs(),
            one_sided: true,
            controlled: paper::SIM_ONE_SIDED_600.abs(),
        },
    ]
}

/// A run's extremes: (max ε, min ε) [1].
type Extremes = (f64, f64);

/// The larger magnitude of a run's extremes.
fn largest((hi, lo): Extremes) -> f64 {
    hi.max(-lo)
}

/// One measured row.
struct Row {
    reading: Reading,
    /// The move: profile B, or (iv)'s duration.
    motion: String,
    /// The move's duration T [s].
    duration: f64,
    uncontrolled: Extremes,
    one_sided: bool,
    controlled: Extremes,
    radius0: f64,
    radius1: f64,
    /// The paper's case this row is matched to, and how far its controlled +ε peak is from
    /// the paper's controlled figure, relative.
    paper: Option<(usize, f64)>,
}

impl Row {
    /// The cut of the +ε peak: the acceleration phase's forced strain, the polarity on which
    /// a one-sided driver (E = (Kp/d₁)ε ≥ 0) acts [%].
    fn cut(&self) -> f64 {
        (1.0 - self.controlled.0 / self.uncontrolled.0) * 100.0
    }

    /// The cut of the largest |ε| of either sign [%].
    fn cut_largest(&self) -> f64 {
        (1.0 - largest(self.controlled) / largest(self.uncontrolled)) * 100.0
    }

    /// The cut of the −ε peak (the deceleration phase's) [%].
    fn cut_negative(&self) -> f64 {
        (1.0 - self.controlled.1 / self.uncontrolled.1) * 100.0
    }
}

/// The runs of one reading, sharing its set, move shape and plant values.
struct Runner<'a> {
    system: &'a System<'a>,
    set: &'a ParamSet,
    base: Move,
    node: f64,
}

impl Runner<'_> {
    /// The extremes of ε for `reading` on the base move lasting `duration`, open loop
    /// (`driver` None) or under the paper's P law with a one-sided (true) or both-sides driver.
    fn peak(
        &self,
        reading: Reading,
        duration: f64,
        driver: Option<bool>,
    ) -> Result<Extremes, String> {
        Ok(self.trace(reading, duration, driver)?.extremes())
    }

    /// The run [`Runner::peak`] measures.
    fn trace(
        &self,
        reading: Reading,
        duration: f64,
        driver: Option<bool>,
    ) -> Result<LoopTrace, String> {
        let motion = Move {
            duration,
            ..self.base
        };
        let tr = self.system.run(&Case {
            set: self.set,
            motion,
            controller: driver.map(|_| p_law().values.expect("P has values")),
            piezo_constant: D1,
            voltage_limit: V_MAX,
            one_sided: driver.unwrap_or(false),
            duration: motion.duration + AFTER_MOVE,
            step: reading.step(),
            plant: reading.plant_values(self.node),
        })?;
        match tr.failure {
            Some(f) => Err(format!("{}: {f}", reading.label())),
            None => Ok(tr),
        }
    }

    /// The move duration for which `reading`'s uncontrolled peak |ε| is `target`, from the
    /// base move (`peak` there). The quasi-static strain goes as θ̈ ∝ 1/T², so the first guess is
    /// T·√(peak/target); then the secant in ln T against ln peak, which the move's dynamics
    /// bend. Returns (T, extremes there), or why no T was found: no run of [`MATCH_RUNS`] got
    /// within [`MATCH_TOLERANCE`], or a run failed.
    fn matched(&self, reading: Reading, target: f64, peak: f64) -> Result<(f64, Extremes), String> {
        let mut prev = (self.base.duration.ln(), peak.ln());
        let mut t = self.base.duration * (peak / target).sqrt();
        for _ in 0..MATCH_RUNS {
            let extremes = self.peak(reading, t, None).map_err(|e| {
                format!(
                    "{:.1} µε: the run with T = {t:.4} s failed: {e}",
                    us(target)
                )
            })?;
            let peak = largest(extremes);
            if (peak / target - 1.0).abs() < MATCH_TOLERANCE {
                return Ok((t, extremes));
            }
            let now = (t.ln(), peak.ln());
            let slope = (now.1 - prev.1) / (now.0 - prev.0);
            let slope = if slope.is_finite() && slope < -0.2 {
                slope
            } else {
                -2.0
            };
            prev = now;
            t = (now.0 + (target.ln() - now.1) / slope).exp();
        }
        Err(format!(
            "{}, {:.1} µε: {MATCH_RUNS} runs did not get within {MATCH_TOLERANCE:e}",
            reading.label(),
            us(target)
        ))
    }
}

pub(super) fn study(
    cx: &mut Ctx,
    system: &System,
    sets: &[ParamSet],
    fast: &[f64],
) -> Result<(), String> {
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
    let gauge = PRESET_GAUGE_POSITION;
    let cases = paper_cases();
    let _ = write!(
        cx.report,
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
        base.duration,
        cases[0].uncontrolled,
        cases[2].uncontrolled,
    );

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
    for r in &rows {
        t.row(vec![
            r.reading.label(),
            r.motion.clone(),
            if r.one_sided {
                "one-sided"
            } else {
                "both sides"
            }
            .into(),
            pm(r.uncontrolled),
            pm(r.controlled),
            fmt(r.cut(), 1),
            fmt(r.cut_largest(), 1),
            quasi_static(&r.reading).map_or("—".into(), |c| fmt(c, 1)),
            stability(r.radius0),
            stability(r.radius1),
            r.paper.map_or("—".into(), |(i, _)| {
                format!(
                    "{}: {} ({:.1} %)",
                    cases[i].source,
                    cases[i].controlled,
                    cases[i].cut()
                )
            }),
            r.paper
                .map_or("—".into(), |(_, e)| format!("{:+.0} %", 100.0 * e)),
        ]);
    }
    cx.table(
        "Study 8: the paper's P-control cut under readings (i)–(iv)",
        &t,
    );
    if !unreachable.is_empty() {
        let _ = writeln!(
            cx.report,
            "\nNo π/2 cycloidal move was found for these uncontrolled peaks:\n\n{}\n",
            unreachable
                .iter()
                .map(|u| format!("- {u}"))
                .collect::<Vec<_>>()
                .join("\n")
        );
    }
    write_verdict(cx, &rows, &cases, ei_link, ei_patch(false), h_half);
    plot_text_case(cx, &runner, &rows)
}

/// The row stable with no delay whose controlled +ε peak is nearest paper case `case`'s
/// controlled figure, and how far off it is (relative).
fn closest(rows: &[Row], case: usize) -> Option<(&Row, f64)> {
    rows.iter()
        .filter(|r| r.radius0 < 1.0)
        .filter_map(|r| r.paper.filter(|p| p.0 == case).map(|p| (r, p.1)))
        .min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()))
}

/// Strain histories on the text's case (its uncontrolled 92.4 µε): study 4's model and the
/// closest stable reading, each on its own matched move, open loop and under P with both
/// drivers.
fn plot_text_case(cx: &mut Ctx, runner: &Runner, rows: &[Row]) -> Result<(), String> {
    let on_text = |r: &&Row| r.paper.is_some_and(|p| p.0 == 0);
    let today = rows
        .iter()
        .find(|r| on_text(r) && r.reading == Reading::all()[0]);
    let nearest = closest(rows, 0).map(|(r, _)| r);
    let mut panels = Vec::new();
    for row in [today, nearest].into_iter().flatten() {
        let mut panel = Panel::new(
            format!(
                "{}, {}: P at Kp = {} N·m",
                row.reading.label(),
                row.motion,
                paper::SIM_CONTROLLED_KP
            ),
            "time t [s]",
            "strain at the reading's sensor ε [µε]",
        );
        let t_max = row.duration + 1.0;
        for (i, (name, driver)) in [
            ("open loop", None),
            ("one-sided", Some(true)),
            ("both sides", Some(false)),
        ]
        .into_iter()
        .enumerate()
        {
            let tr = runner.trace(row.reading, row.duration, driver)?;
            let (hi, lo) = tr.extremes();
            panel.series.push(Series::line(
                format!("{name} (+{:.1} / {:.1} µε)", us(hi), us(lo)),
                xy(&tr.t, &tr.strain, 1e6, t_max),
                if i == 0 { GREY } else { PALETTE[i - 1] },
            ));
        }
        panels.push(panel);
    }
    cx.plot("paper_numbers.png", &panels, 1100, 800)?;
    let _ = write!(
        cx.report,
        "![the text's case: study 4's model and the closest reading](paper_numbers.png)\n\n"
    );
    Ok(())
}

fn stability(radius: f64) -> String {
    format!(
        "{:.6}{}",
        radius,
        if radius < 1.0 { "" } else { " **unstable**" }
    )
}

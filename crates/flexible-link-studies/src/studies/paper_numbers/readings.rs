//! Study 8's readings of the paper, the paper's controlled cases and the runs that measure a
//! reading: what [`super::run`] combines into the table's rows.

use super::super::controllers::D1;
use super::super::laws;
use super::super::{paper, us, V_MAX};
use crate::sim::{ParamSet, H};
use crate::system::{Case, LoopTrace, Move, System};
use flexible_link_model::{GaugeElement, Parameters};
use fmi2_importer::Value;
use serde::Serialize;

/// The faster loop of reading (iii) [s].
pub const FAST_STEP: f64 = 2e-4;
/// How long each run lasts after the move [s]: the peak comes during the move or just after.
pub const AFTER_MOVE: f64 = 2.0;
/// (iv) rescales the move's duration until the uncontrolled peak is within this of the target.
pub const MATCH_TOLERANCE: f64 = 1e-4;
/// (iv) gives up after this many runs.
pub const MATCH_RUNS: usize = 12;

/// The paper's law: P at its simulated gain.
pub fn p_law() -> laws::Law {
    laws::p(paper::SIM_CONTROLLED_KP)
}

/// One combination of the readings (i)–(iii); (iv) is the move, chosen per row.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Reading {
    /// (i): the gauge at the actuator's outer node, read inside the actuator element.
    pub collocated: bool,
    /// (ii): the actuator element with the link's stiffness only.
    pub bare_patch: bool,
    /// (iii): the loop at [`FAST_STEP`].
    pub fast_loop: bool,
}

impl Reading {
    /// All eight combinations, today's model first.
    pub fn all() -> Vec<Reading> {
        (0..8)
            .map(|k| Reading {
                collocated: k & 1 != 0,
                bare_patch: k & 2 != 0,
                fast_loop: k & 4 != 0,
            })
            .collect()
    }

    /// The combination as the table names it.
    pub fn label(&self) -> String {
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

    /// The loop's communication step [s].
    pub fn step(&self) -> f64 {
        if self.fast_loop {
            FAST_STEP
        } else {
            H
        }
    }

    /// `base` as the plant FMU runs it with [`Reading::plant_values`], for the linear model.
    pub fn parameters(&self, base: &Parameters, node: f64) -> Parameters {
        let mut p = base.clone();
        if self.collocated {
            p.gauge_position = node;
            p.gauge_element = GaugeElement::Inboard;
        }
        p.actuator_stiffness = !self.bare_patch;
        p
    }

    /// The plant's start values for this reading; `node` is the actuator's outer node [m].
    pub fn plant_values(&self, node: f64) -> Vec<(&'static str, Value)> {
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
#[derive(Serialize)]
pub struct PaperCase {
    /// Where the paper gives it.
    pub source: &'static str,
    /// The uncontrolled peak [µε].
    #[serde(rename = "uncontrolled_microstrain")]
    pub uncontrolled: f64,
    /// Whether the driver is one-sided.
    pub one_sided: bool,
    /// The controlled peak [µε].
    #[serde(rename = "controlled_microstrain")]
    pub controlled: f64,
}

impl PaperCase {
    /// The paper's cut [%].
    pub fn cut(&self) -> f64 {
        (1.0 - self.controlled / self.uncontrolled) * 100.0
    }
}

/// The paper's three controlled cases at Kp = 600 N·m.
pub fn paper_cases() -> [PaperCase; 3] {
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
pub type Extremes = (f64, f64);

/// The larger magnitude of a run's extremes.
pub fn largest((hi, lo): Extremes) -> f64 {
    hi.max(-lo)
}

/// One measured row.
#[derive(Serialize)]
pub struct Row {
    /// The readings (i)–(iii) on.
    pub reading: Reading,
    /// The move: profile B, or (iv)'s duration.
    pub motion: String,
    /// The move's duration T [s].
    #[serde(rename = "duration_s")]
    pub duration: f64,
    /// Open loop: (max ε, min ε) at the reading's sensor.
    #[serde(rename = "uncontrolled_strain")]
    pub uncontrolled: Extremes,
    /// Whether the driver is one-sided.
    pub one_sided: bool,
    /// Under the paper's P law: (max ε, min ε).
    #[serde(rename = "controlled_strain")]
    pub controlled: Extremes,
    /// Spectral radius of the sampled loop with no sample of delay.
    #[serde(rename = "radius_delay0")]
    pub radius0: f64,
    /// … and with one.
    #[serde(rename = "radius_delay1")]
    pub radius1: f64,
    /// The paper's case this row is matched to (an index into the cases), and how far its
    /// controlled +ε peak is from the paper's controlled figure, relative.
    #[serde(rename = "paper_case_and_relative_difference")]
    pub paper: Option<(usize, f64)>,
}

impl Row {
    /// The cut of the +ε peak: the acceleration phase's forced strain, the polarity on which
    /// a one-sided driver (E = (Kp/d₁)ε ≥ 0) acts [%].
    pub fn cut(&self) -> f64 {
        (1.0 - self.controlled.0 / self.uncontrolled.0) * 100.0
    }

    /// The cut of the largest |ε| of either sign [%].
    pub fn cut_largest(&self) -> f64 {
        (1.0 - largest(self.controlled) / largest(self.uncontrolled)) * 100.0
    }

    /// The cut of the −ε peak (the deceleration phase's) [%].
    pub fn cut_negative(&self) -> f64 {
        (1.0 - self.controlled.1 / self.uncontrolled.1) * 100.0
    }
}

/// The runs of one reading, sharing its set, move shape and plant values.
pub struct Runner<'a> {
    /// The three FMUs.
    pub system: &'a System<'a>,
    /// The plant's set.
    pub set: &'a ParamSet,
    /// Profile B.
    pub base: Move,
    /// The actuator's outer node [m].
    pub node: f64,
}

impl Runner<'_> {
    /// The extremes of ε for `reading` on the base move lasting `duration`, open loop
    /// (`driver` None) or under the paper's P law with a one-sided (true) or both-sides driver.
    pub fn peak(
        &self,
        reading: Reading,
        duration: f64,
        driver: Option<bool>,
    ) -> Result<Extremes, String> {
        Ok(self.trace(reading, duration, driver)?.extremes())
    }

    /// The run [`Runner::peak`] measures.
    pub fn trace(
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
    pub fn matched(
        &self,
        reading: Reading,
        target: f64,
        peak: f64,
    ) -> Result<(f64, Extremes), String> {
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

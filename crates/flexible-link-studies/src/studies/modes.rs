//! Study 1: the FMU's natural frequencies for both parameter sets and models, the calibration
//! of the link's area moment to the paper's f₁, and the mode shapes (from the library).

use super::paper;
use crate::output::{fmt, Table};
use crate::plot::{Panel, Reference, Series, GREY, PALETTE};
use crate::report::Report;
use crate::sim::{self, ParamSet};
use flexible_link_model::sensor::deflection_row;
use flexible_link_model::{Beam, Mesh, Modes, Parameters};
use fmi2_importer::Fmu;
use plotters::prelude::SeriesLabelPosition;
use serde::Serialize;
use std::fmt::Write as _;

/// How close to the paper's f₁ the calibration brings Model I's f1 (relative): see
/// `sim::calibrate`.
const CALIBRATION_TOL: f64 = 1e-7;

/// Mode shapes from the library: positions and, per mode, v(x) normalised to max |v| = 1 with a
/// positive tip; and the library's frequencies (a check on the FMU's).
fn mode_shapes(model: i32, iz: f64, modes: usize) -> Result<(Vec<f64>, Vec<Vec<f64>>), String> {
    let mut p = if model == 1 {
        Parameters::model_i()
    } else {
        Parameters::model_ii()
    };
    p.link.area_moment = iz;
    let mesh = Mesh::from_parameters(&p).map_err(|e| e.to_string())?;
    let beam = Beam::assemble(&mesh, p.stiffness_damping, p.mass_damping);
    let m = Modes::at_rest(&beam);
    let length = mesh.length();
    let xs: Vec<f64> = (0..=390).map(|i| length * i as f64 / 390.0).collect();
    let rows: Vec<_> = xs.iter().map(|&x| deflection_row(&mesh, x)).collect();
    let shapes = (0..modes)
        .map(|j| {
            let phi = m.shapes.column(j);
            let v: Vec<f64> = rows.iter().map(|r| r.dot(&phi)).collect();
            let tip = *v.last().unwrap_or(&1.0);
            let max = v.iter().fold(0.0f64, |a, b| a.max(b.abs())).max(1e-300);
            let s = if tip < 0.0 { -1.0 } else { 1.0 } / max;
            v.iter().map(|x| x * s).collect()
        })
        .collect();
    Ok((xs, shapes))
}

/// Study 1's figures.
#[derive(Serialize, Clone, Debug)]
pub struct ModesResults {
    /// [Table I, calibrated]: the parameter sets every later study runs.
    pub sets: Vec<ParamSet>,
    /// The calibration's target, the paper's Model I f₁ [Hz].
    pub calibration_target_hz: f64,
    /// The calibration's relative tolerance on f₁.
    pub calibration_tolerance: f64,
    /// How many Iz updates the calibration took.
    pub calibration_updates: usize,
    /// Model I's f₁ with the calibrated Iz [Hz].
    pub calibrated_f1_hz: f64,
    /// The link thickness h (the gauge's lever) [m].
    pub link_thickness_m: f64,
    /// `natural_frequency[1..5]` per (set, model) [Hz].
    pub frequencies: Vec<SetFrequencies>,
    /// The calibrated set's mode shapes, Model I then Model II.
    pub shapes: Vec<ModeShapes>,
    /// The largest relative difference of the library's f₁…f₃ from the FMU's (0: exact).
    pub library_frequency_difference: f64,
}

/// The natural frequencies of one (set, model).
#[derive(Serialize, Clone, Debug)]
pub struct SetFrequencies {
    /// The set's name.
    pub set: String,
    /// The model preset (1 or 2).
    pub model: i32,
    /// f₁…f₅ [Hz].
    pub frequency_hz: Vec<f64>,
}

/// Mode shapes 1–3 of one model (calibrated set), from the library.
#[derive(Serialize, Clone, Debug)]
pub struct ModeShapes {
    /// The model preset (1 or 2).
    pub model: i32,
    /// Where the clamp part ends [m].
    pub clamp_end_m: f64,
    /// The strain gauge's position [m].
    pub gauge_position_m: f64,
    /// Positions from the motor axis [m] (the CSV's; not in results.json).
    #[serde(skip)]
    pub x_m: Vec<f64>,
    /// Per mode, v(x)/max|v| with a positive tip (the CSV's; not in results.json).
    #[serde(skip)]
    pub shapes: Vec<Vec<f64>>,
}

impl ModesResults {
    /// The frequencies of `set` (index into [`ModesResults::sets`]) and `model`.
    fn hz(&self, set: usize, model: i32) -> &[f64] {
        self.frequencies
            .iter()
            .find(|f| f.set == self.sets[set].name && f.model == model)
            .map_or(&[], |f| f.frequency_hz.as_slice())
    }
}

/// Runs study 1: the sets' frequencies, the calibration and the mode shapes.
// The library's and the FMU's frequencies are compared by mode number.
#[allow(clippy::needless_range_loop)]
pub(super) fn run(fmu: &Fmu) -> Result<ModesResults, String> {
    // Table I's Iz is the FMU's own default (start value).
    let iz_table1 = fmu
        .start("demo_probe", &[], 1.0)?
        .real("link_area_moment")?;
    let table1 = ParamSet {
        key: "table1",
        name: "Table I",
        link_area_moment: iz_table1,
    };
    let target = paper::EIGEN_HZ[0];
    let (iz_cal, f1_cal, iterations) = sim::calibrate(fmu, &table1, target, CALIBRATION_TOL)?;
    let calibrated = ParamSet {
        key: "calibrated",
        name: "calibrated",
        link_area_moment: iz_cal,
    };
    let sets = vec![table1, calibrated];
    let mut frequencies = Vec::new();
    for set in &sets {
        for model in [1, 2] {
            frequencies.push(SetFrequencies {
                set: set.name.to_string(),
                model,
                frequency_hz: sim::frequencies(fmu, set, model, &[], 5)?,
            });
        }
    }
    let mut shapes = Vec::new();
    let mut check = 0.0f64;
    for model in [1, 2] {
        let fmu_freqs = &frequencies[if model == 1 { 2 } else { 3 }].frequency_hz;
        let (xs, modes) = mode_shapes(model, iz_cal, 3)?;
        let mut params = if model == 1 {
            Parameters::model_i()
        } else {
            Parameters::model_ii()
        };
        params.link.area_moment = iz_cal;
        let lib = flexible_link_model::FlexibleLink::new(&params)
            .map_err(|e| e.to_string())?
            .initial_natural_frequencies();
        for i in 0..3 {
            check = check.max((lib[i] / fmu_freqs[i] - 1.0).abs());
        }
        shapes.push(ModeShapes {
            model,
            clamp_end_m: params.clamp.length,
            gauge_position_m: params.gauge_position,
            x_m: xs,
            shapes: modes,
        });
    }
    Ok(ModesResults {
        sets,
        calibration_target_hz: target,
        calibration_tolerance: CALIBRATION_TOL,
        calibration_updates: iterations,
        calibrated_f1_hz: f1_cal,
        link_thickness_m: fmu.start("demo_probe", &[], 1.0)?.real("link_thickness")?,
        frequencies,
        shapes,
        library_frequency_difference: check,
    })
}

/// Writes the parameter sets' section and study 1's.
// The table indexes several per-set arrays by mode number.
#[allow(clippy::needless_range_loop)]
pub(super) fn write(r: &ModesResults, report: &mut Report) {
    let (iz_table1, iz_cal) = (r.sets[0].link_area_moment, r.sets[1].link_area_moment);
    let (target, f1_cal, iterations) = (
        r.calibration_target_hz,
        r.calibrated_f1_hz,
        r.calibration_updates,
    );
    let freqs = [r.hz(0, 1), r.hz(0, 2), r.hz(1, 1), r.hz(1, 2)];
    let _ = write!(
        report,
        "## Parameter sets\n\n\
         * **Table I**: the paper's Table I as published (the FMU's defaults), link \
         Iz = {:.4e} m⁴.\n\
         * **calibrated**: as Table I but the link's area moment, chosen through the FMU so that \
         Model I's first natural frequency is the paper's {target:.2} Hz: Iz ← Iz·({target:.2}/f₁)² \
         with f₁ read from `natural_frequency[1]` of a new instance, {iterations} update(s) until \
         |f₁/{target:.2} − 1| < {CALIBRATION_TOL:e} (f₁ = {f1_cal:.9} Hz): Iz = {:.6e} m⁴ = {:.4} × \
         Table I. (A tighter test, e.g. 1e-9, is not reachable through the FMU: its f₁ scatters \
         by a few 1e-8 relative between neighbouring Iz values, the clamp part being 10⁷ times \
         stiffer than the link.) The link thickness h \
         (the gauge's lever, ε = −(h/2)v″) stays Table I's {:.3} mm: the calibration stands for \
         a softer effective bending stiffness EI, not a thinner link.\n\n\
         The calibrated set is the primary one below (it matches the measured {:.2} Hz within \
         {:.1}%); Table I is shown beside it.\n\n\
         ## 1. Natural frequencies and mode shapes\n\n\
         `natural_frequency[1..5]` of the FMU (calculated parameters, at rest).\n\n",
        iz_table1,
        iz_cal,
        iz_cal / iz_table1,
        r.link_thickness_m * 1e3,
        paper::FFT_HZ[0],
        (f1_cal / paper::FFT_HZ[0] - 1.0).abs() * 100.0,
    );
    let mut t = Table::new(&[
        "mode",
        "Table I, Model I [Hz]",
        "Table I, Model II [Hz]",
        "calibrated, Model I [Hz]",
        "calibrated, Model II [Hz]",
        "paper, Model I [Hz]",
    ]);
    for i in 0..5 {
        t.row(vec![
            (i + 1).to_string(),
            fmt(freqs[0][i], 2),
            fmt(freqs[1][i], 2),
            fmt(freqs[2][i], 2),
            fmt(freqs[3][i], 2),
            paper::EIGEN_HZ
                .get(i)
                .map(|f| format!("{f:.2}"))
                .unwrap_or_default(),
        ]);
    }
    report.table(
        &format!(
            "1. Natural frequencies [Hz] (calibrated link Iz = {:.4e} m⁴ = {:.3} × Table I)",
            iz_cal,
            iz_cal / iz_table1
        ),
        &t,
    );
    let ratio = |f: &[f64]| (f[1] / f[0], f[2] / f[0]);
    let (r2, r3) = ratio(freqs[2]);
    let (p2, p3) = ratio(&paper::EIGEN_HZ);
    let _ = write!(
        report,
        "Table I's values give f₁ = {:.2} Hz, {:.0}% above the paper's {:.2} Hz; the paper's \
         frequencies have a uniform cantilever's ratios, f₂/f₁ = {p2:.2} and f₃/f₁ = {p3:.2} \
         (Model I calibrated here: {r2:.2}, {r3:.2}), so its calculation used a softer link than \
         Table I lists. Once f₁ is matched, f₂ and f₃ agree with the paper's to {:.1}% and \
         {:.1}%. The actuator (Model II) adds stiffness and mass at the root: f₁ rises to \
         {:.2} Hz (calibrated).\n\n",
        freqs[0][0],
        (freqs[0][0] / paper::EIGEN_HZ[0] - 1.0) * 100.0,
        paper::EIGEN_HZ[0],
        (freqs[2][1] / paper::EIGEN_HZ[1] - 1.0) * 100.0,
        (freqs[2][2] / paper::EIGEN_HZ[2] - 1.0) * 100.0,
        freqs[3][0],
    );

    // Mode shapes (library).
    let mut panels = Vec::new();
    for (m, fmu_freqs) in r.shapes.iter().zip([freqs[2], freqs[3]]) {
        let (model, xs, shapes) = (m.model, &m.x_m, &m.shapes);
        let cols: Vec<&[f64]> = std::iter::once(xs.as_slice())
            .chain(shapes.iter().map(|s| s.as_slice()))
            .collect();
        report.csv(
            &format!("modes_model{model}.csv"),
            &["x_m", "mode1", "mode2", "mode3"],
            &cols,
        );
        let mut panel = Panel::new(
            format!(
                "Model {} mode shapes (calibrated): {:.2}, {:.2}, {:.2} Hz",
                if model == 1 { "I" } else { "II" },
                fmu_freqs[0],
                fmu_freqs[1],
                fmu_freqs[2]
            ),
            "position from the motor axis x [m]",
            "normalised deflection v/max|v| [-]",
        );
        for (j, s) in shapes.iter().enumerate() {
            panel.series.push(Series::line(
                format!("mode {} ({:.2} Hz)", j + 1, fmu_freqs[j]),
                xs.iter().copied().zip(s.iter().copied()).collect(),
                PALETTE[j],
            ));
        }
        let (clamp_end, gauge) = (m.clamp_end_m, m.gauge_position_m);
        panel.v_refs.push(Reference {
            label: format!("clamp part ends ({clamp_end} m)"),
            value: clamp_end,
            color: GREY,
        });
        panel.v_refs.push(Reference {
            label: format!("strain gauge ({gauge} m)"),
            value: gauge,
            color: PALETTE[4],
        });
        panel.y_range = Some((-1.1, 1.1));
        panel.legend = SeriesLabelPosition::LowerLeft;
        panels.push(panel);
    }
    report.plot("modes.png", panels, 1000, 900);
    let check = if r.library_frequency_difference == 0.0 {
        "exactly".to_string()
    } else {
        format!("to {:.1e} relative", r.library_frequency_difference)
    };
    let _ = write!(
        report,
        "![mode shapes](modes.png)\n\n\
         Mode shapes of the calibrated set (from the library; its frequencies agree with the \
         FMU's {check}). CSV: `modes_model1.csv`, `modes_model2.csv`.\n\n"
    );
}

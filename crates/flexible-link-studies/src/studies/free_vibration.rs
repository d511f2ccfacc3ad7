//! Study 2: Model I struck by an acceleration doublet, its free vibration through the FMU and
//! the spectrum's peaks beside the eigenfrequencies.

use super::{paper, xy, CALIBRATED, TABLE1};
use crate::output::{fmt, Table};
use crate::plot::{Panel, Reference, Series, PALETTE};
use crate::report::Report;
use crate::signal::{self, Peak};
use crate::sim::{self, ParamSet, Trace, H};
use fmi2_importer::Fmu;
use serde::Serialize;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// The θ̈ pulse that strikes the link: +A for 5 ms, then −A for 5 ms, so the hub ends at rest
/// (a hub left spinning would soften the modes by θ̇²).
const PULSE_ACC: f64 = 100.0;
const PULSE_HALF: f64 = 0.005;
const FREE_TIME: f64 = 30.0;

fn pulse(t: f64) -> f64 {
    if (0.0..PULSE_HALF).contains(&t) {
        PULSE_ACC
    } else if (PULSE_HALF..2.0 * PULSE_HALF).contains(&t) {
        -PULSE_ACC
    } else {
        0.0
    }
}

/// Study 2's figures.
#[derive(Serialize, Clone, Debug)]
pub struct FreeVibrationResults {
    /// The pulse's θ̈ magnitude [rad/s²].
    pub pulse_acceleration_rad_s2: f64,
    /// The length of each of its halves [s].
    pub pulse_half_s: f64,
    /// The record's length [s].
    pub record_s: f64,
    /// The stiffness-proportional damping α [s] (ζ = αωₙ/2).
    pub stiffness_damping_s: f64,
    /// The spectrum's bin width [Hz].
    pub bin_hz: f64,
    /// Per parameter set, Table I then calibrated.
    pub sets: Vec<FreeVibrationSet>,
}

/// One set's free vibration.
#[derive(Serialize, Clone, Debug)]
pub struct FreeVibrationSet {
    /// The parameter set.
    pub set: ParamSet,
    /// The spectrum's peaks, lowest frequency first (at most three).
    pub peaks: Vec<Peak>,
    /// Model I's f₁…f₃ from the FMU [Hz].
    pub eigen_hz: Vec<f64>,
    /// The damping ratios ζ = αωₙ/2 of those modes.
    pub damping_ratio: Vec<f64>,
    /// The run (the CSV's; not in results.json).
    #[serde(skip)]
    pub trace: Trace,
    /// (f [Hz], amplitude) of the spectrum (the CSV's; not in results.json).
    #[serde(skip)]
    pub spectrum: Vec<(f64, f64)>,
}

/// Runs study 2 on each set.
pub(super) fn run(fmu: &Fmu, sets: &[ParamSet]) -> Result<FreeVibrationResults, String> {
    let alpha = fmu
        .start("demo_probe", &[], 1.0)?
        .real("stiffness_damping")?;
    let zeta = |f: f64| alpha * 2.0 * PI * f / 2.0;
    let mut out = Vec::new();
    for set in sets {
        // The pulse's halves are whole steps long, so its mid-step value is its mean over the step.
        let tr = sim::simulate(fmu, set, 1, &|t| pulse(t + 0.5 * H), FREE_TIME)?;
        if let Some(f) = &tr.failure {
            return Err(format!("free vibration ({}): {f}", set.name));
        }
        let spec = signal::spectrum(&tr.strain, H, 1 << 18);
        let peaks = signal::peaks(&spec, 1.0, 200.0, 3.0, 3);
        let eigen = sim::frequencies(fmu, set, 1, &[], 3)?;
        out.push(FreeVibrationSet {
            set: set.clone(),
            peaks,
            damping_ratio: eigen.iter().map(|&f| zeta(f)).collect(),
            eigen_hz: eigen,
            trace: tr,
            spectrum: spec,
        });
    }
    Ok(FreeVibrationResults {
        pulse_acceleration_rad_s2: PULSE_ACC,
        pulse_half_s: PULSE_HALF,
        record_s: FREE_TIME,
        stiffness_damping_s: alpha,
        bin_hz: out[CALIBRATED].spectrum[1].0,
        sets: out,
    })
}

/// Writes study 2's section, plot and CSV files.
#[allow(clippy::needless_range_loop)]
pub(super) fn write(r: &FreeVibrationResults, report: &mut Report) {
    for s in &r.sets {
        let (tr, spec) = (&s.trace, &s.spectrum);
        let key = s.set.key;
        report.csv(
            &format!("free_vibration_{key}.csv"),
            &["t_s", "motor_acceleration_rad_s2", "strain"],
            &[&tr.t, &tr.acceleration, &tr.strain],
        );
        let (f, a): (Vec<f64>, Vec<f64>) =
            spec.iter().take_while(|p| p.0 <= 250.0).copied().unzip();
        report.csv(
            &format!("spectrum_{key}.csv"),
            &["frequency_Hz", "amplitude"],
            &[&f, &a],
        );
    }
    let found: Vec<&[Peak]> = r.sets.iter().map(|s| s.peaks.as_slice()).collect();
    let eigen: Vec<&[f64]> = r.sets.iter().map(|s| s.eigen_hz.as_slice()).collect();
    let df = r.bin_hz;
    let alpha = r.stiffness_damping_s;
    let zeta = |f: f64| alpha * 2.0 * PI * f / 2.0;
    let zeta3 = zeta(eigen[CALIBRATED][2]) * 100.0;
    let half_ms = PULSE_HALF * 1e3;
    let _ = write!(
        report,
        "## 2. Free vibration and its spectrum\n\n\
         Model I at rest is struck by a θ̈ pulse (+{PULSE_ACC} rad/s² for {half_ms} ms, then −{PULSE_ACC} \
         rad/s² for {half_ms} ms, so the hub ends at rest and the rotation does not soften the modes), \
         then vibrates freely; the gauge strain is sampled at 1 kHz for {FREE_TIME} s through \
         the FMU. Spectrum: FFT after a decaying half-Hann window w(n) = ½(1 + cos(πn/N)) (it \
         keeps the first tenth of a second, where mode 3 lives — with α = {alpha:e} s its damping \
         ratio is about {zeta3:.0}% — and takes the record smoothly to zero), zero-padded to 2¹⁸ points \
         (bins of {df:.4} Hz). Peaks: the three strongest bins that are the largest within \
         ±3 Hz, each refined by a parabola through the log amplitudes of it and its \
         neighbours.\n\n"
    );
    let mut t = Table::new(&[
        "mode",
        "FFT peak, Table I [Hz]",
        "FFT peak, calibrated [Hz]",
        "eigen, calibrated [Hz]",
        "paper FFT [Hz]",
        "paper eigen [Hz]",
    ]);
    for i in 0..3 {
        let get = |k: usize| found[k].get(i).map(|p| p.frequency).unwrap_or(f64::NAN);
        t.row(vec![
            (i + 1).to_string(),
            fmt(get(TABLE1), 2),
            fmt(get(CALIBRATED), 2),
            fmt(eigen[CALIBRATED][i], 2),
            format!("{:.2}", paper::FFT_HZ[i]),
            format!("{:.2}", paper::EIGEN_HZ[i]),
        ]);
    }
    report.table("2. Free vibration of Model I: FFT peaks [Hz]", &t);
    let damped = |f: f64| f * (1.0 - 2.0 * zeta(f).powi(2)).max(0.0).sqrt();
    let mut notes = String::new();
    for i in 0..3 {
        let fft = found[CALIBRATED]
            .get(i)
            .map(|p| p.frequency)
            .unwrap_or(f64::NAN);
        let _ = write!(
            notes,
            "mode {}: ζ = {:.3}, damped-peak estimate f√(1 − 2ζ²) = {:.2} Hz, FFT {} Hz ({:+.1}% from the eigenfrequency); ",
            i + 1,
            zeta(eigen[CALIBRATED][i]),
            damped(eigen[CALIBRATED][i]),
            fmt(fft, 2),
            (fft / eigen[CALIBRATED][i] - 1.0) * 100.0
        );
    }
    let _ = write!(
        report,
        "Calibrated set — {notes}paper: {}.\n\n\
         The first peak lands on the eigenfrequency, as the light damping of mode 1 predicts. \
         Modes 2 and 3 are damped much more (ζ = αωₙ/2 grows with frequency): their resonances \
         are several Hz wide, and each one's spectrum is the sum of its own peak and the skirts \
         of its neighbours, which moves the maximum of the sum away from the eigenfrequency by a \
         fraction of that width (the parabola refines the bin, not this). The paper's FFT peaks \
         also differ from its eigenfrequencies by a percent or two; its window and record length \
         are not stated, so this is the likely common cause, not a proof. With Table I's stiffer \
         link, mode 3 (ζ = {:.3}) is so broad that it makes no separate maximum (—). \
         CSV: `free_vibration_*.csv`, `spectrum_*.csv`.\n\n\
         ![free vibration and spectrum](free_vibration.png)\n\n",
        paper::EIGEN_HZ
            .iter()
            .zip(paper::FFT_HZ)
            .map(|(e, f)| format!("{e:.2} → {f:.2}"))
            .collect::<Vec<_>>()
            .join(", ")
            + " Hz",
        zeta(eigen[TABLE1][2]),
    );
    let tr = &r.sets[CALIBRATED].trace;
    let mut p1 = Panel::new(
        "Model I (calibrated) struck by a 10 ms acceleration doublet: gauge strain",
        "time t [s]",
        "strain ε [µε]",
    );
    p1.series.push(Series::line(
        "gauge strain",
        xy(&tr.t, &tr.strain, 1e6, FREE_TIME),
        PALETTE[0],
    ));
    let mut p2 = Panel::new(
        "Spectrum of the strain (half-Hann window, 2¹⁸-point FFT)",
        "frequency f [Hz]",
        "amplitude [dB re peak]",
    );
    p2.x_range = Some((0.0, 130.0));
    p2.y_range = Some((-80.0, 5.0));
    for (k, set) in r.sets.iter().enumerate() {
        let max = r.sets[k].spectrum.iter().fold(0.0f64, |m, p| m.max(p.1));
        let db = |a: f64| 20.0 * (a / max).max(1e-9).log10();
        p2.series.push(Series::line(
            format!("spectrum, {}", set.set.name),
            r.sets[k]
                .spectrum
                .iter()
                .take_while(|p| p.0 <= 130.0)
                .map(|&(f, a)| (f, db(a)))
                .collect(),
            PALETTE[k],
        ));
        p2.series.push(
            Series::line(
                format!("detected peaks, {}", set.set.name),
                found[k]
                    .iter()
                    .map(|p| (p.frequency, db(p.amplitude)))
                    .collect(),
                PALETTE[k],
            )
            .dots(),
        );
    }
    for (i, f) in paper::FFT_HZ.iter().enumerate() {
        p2.v_refs.push(Reference {
            label: if i == 0 {
                format!("paper FFT {} Hz", paper::list(&paper::FFT_HZ))
            } else {
                String::new()
            },
            value: *f,
            color: PALETTE[3],
        });
    }
    report.plot("free_vibration.png", vec![p1, p2], 1100, 900);
}

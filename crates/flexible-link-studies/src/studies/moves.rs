//! Study 3: the 90° move, uncontrolled: the paper's literal profile A and profile B, whose
//! duration is found through the FMU so that Model II's peak strain is the measured one.

use super::{paper, us, xy, CALIBRATED, TABLE1};
use crate::output::{fmt, Table};
use crate::plot::{Panel, Reference, Series, GREY, PALETTE};
use crate::report::Report;
use crate::results::{MoveRow, MovesResults, ProfileSamples, RunFigures, RunInput};
use crate::sim::{self, ParamSet, Trace, H};
use crate::system::Move;
use fmi2_importer::Fmu;
use std::f64::consts::PI;
use std::fmt::Write as _;

/// Each step of profile B's scan shortens the move by this factor.
const SCAN_FACTOR: f64 = 0.85;
/// The bisection stops when the bracket of T is this narrow [s].
const BISECTION_WIDTH: f64 = 1e-6;

/// The cycloidal π/2 move of the given duration, as the MotionProfile FMU runs it.
pub(super) fn cycloidal(duration: f64) -> Move {
    Move {
        key: "cycloidal",
        name: "cycloidal π/2",
        profile: 1,
        angle: paper::MOVE_ANGLE,
        duration,
    }
}

/// An open-loop run of `model` on the cycloidal move of duration `t_move`, θ̈ held at its exact
/// mean over each step (the motion crate's closed form, as the MotionProfile FMU gives it).
fn move_run(
    fmu: &Fmu,
    set: &ParamSet,
    model: i32,
    t_move: f64,
    t_max: f64,
) -> Result<Trace, String> {
    let m = cycloidal(t_move).closed_form()?;
    sim::simulate(fmu, set, model, &|t| m.average_acceleration(t, H), t_max)
}

/// Uncontrolled Model II move of duration `t_move`; the peak |strain| over the move and 1 s after.
fn move_peak(fmu: &Fmu, set: &ParamSet, t_move: f64) -> Result<f64, String> {
    let tr = move_run(fmu, set, 2, t_move, t_move + 1.0)?;
    match tr.failure {
        Some(f) => Err(f),
        None => Ok(run_metrics::peak(&tr.strain)),
    }
}

/// Profile B: the duration T for which Model II's uncontrolled peak |strain| is `target`: a scan
/// down from the paper's 2.05 s by factors of [`SCAN_FACTOR`] brackets the first (longest) T that reaches
/// it, then bisection narrows the bracket to 1 µs. Returns (T, evaluations).
fn fast_move_duration(fmu: &Fmu, set: &ParamSet, target: f64) -> Result<(f64, usize), String> {
    let mut hi = paper::MOVE_TIME;
    let mut evals = 1;
    if move_peak(fmu, set, hi)? >= target {
        return Err(format!("the {hi} s move already exceeds the target strain"));
    }
    let mut lo = hi;
    loop {
        lo *= SCAN_FACTOR;
        evals += 1;
        if move_peak(fmu, set, lo)? >= target {
            break;
        }
        if lo < 0.01 {
            return Err("no move duration above 10 ms reaches the target strain".into());
        }
        hi = lo;
    }
    while hi - lo > BISECTION_WIDTH {
        let mid = 0.5 * (lo + hi);
        evals += 1;
        if move_peak(fmu, set, mid)? >= target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Ok((0.5 * (lo + hi), evals))
}

/// The move's histories for Models I and II.
fn move_traces(fmu: &Fmu, set: &ParamSet, t_move: f64) -> Result<[Trace; 2], String> {
    let run = |model| move_run(fmu, set, model, t_move, t_move + 3.0);
    Ok([run(1)?, run(2)?])
}

/// Runs study 3: profile B's search for each set, then both profiles with both models.
pub(super) fn run(fmu: &Fmu, sets: &[ParamSet]) -> Result<MovesResults, String> {
    let target = paper::MEAS_UNCONTROLLED.abs() * 1e-6;
    let mut fast = Vec::new();
    let mut evals = Vec::new();
    for set in sets {
        let (t, n) = fast_move_duration(fmu, set, target)?;
        fast.push(t);
        evals.push(n);
    }
    let mut results = MovesResults {
        profile_b_duration_s: sets
            .iter()
            .zip(&fast)
            .map(|(s, &t)| (s.name.to_string(), t))
            .collect(),
        profile_b_runs: sets
            .iter()
            .zip(&evals)
            .map(|(s, &n)| (s.name.to_string(), n))
            .collect(),
        rows: Vec::new(),
    };
    for (profile, durations) in [
        ("A", [paper::MOVE_TIME; 2]),
        ("B", [fast[TABLE1], fast[CALIBRATED]]),
    ] {
        for (k, set) in sets.iter().enumerate() {
            let tr = move_traces(fmu, set, durations[k])?;
            let [model1, model2] = [0, 1].map(|m| {
                RunFigures::record(RunInput {
                    name: format!("move_{profile}_{}_model{}", set.key, m + 1),
                    t: &tr[m].t,
                    step: H,
                    strain: &tr[m].strain,
                    voltage: None,
                    move_end: durations[k],
                    reference: None,
                    limit: None,
                    failed: tr[m].failure.is_some(),
                })
            });
            results.rows.push(MoveRow {
                profile: profile.into(),
                set: set.name.into(),
                duration_s: durations[k],
                max_acceleration_rad_s2: 2.0 * PI * paper::MOVE_ANGLE / durations[k].powi(2),
                model1: model1?,
                model2: model2?,
                traces: tr.into(),
            });
        }
    }
    Ok(results)
}

/// Profile B's durations [Table I, calibrated] [s], which later studies move by.
pub(super) fn fast_durations(r: &MovesResults) -> Vec<f64> {
    r.profile_b_duration_s.iter().map(|(_, t)| *t).collect()
}

/// Writes study 3's section, table, plots and CSV files; `sets` are the runs' sets (for the
/// files' keys).
pub(super) fn write(r: &MovesResults, sets: &[ParamSet], report: &mut Report) {
    let fast = fast_durations(r);
    let evals: Vec<usize> = r.profile_b_runs.iter().map(|(_, n)| *n).collect();
    let _ = write!(
        report,
        "## 3. The 90° move\n\n\
         The motor turns Θ = π/2 with a cycloidal profile θ̈(t) = (2πΘ/T²) sin(2πt/T) for \
         0 ≤ t < T (θ̇ and θ̈ zero at both ends), held over each 1 ms step at its exact mean over \
         the step (the motion crate's closed form, as `MotionProfile.fmu` hands it out).\n\n\
         * **Profile A**: the paper's literal \"π/2 in {t_paper} s\", T = {t_paper} s.\n\
         * **Profile B**: a fast servo move whose T makes Model II's uncontrolled peak |ε| equal \
         the measured {measured} µε. Found through the FMU: from T = {t_paper} s, T is cut by factors of \
         {SCAN_FACTOR} until the peak (over the move and 1 s after it) first reaches {measured} µε, then \
         bisection on that bracket to {width_us:.0} µs: **T = {:.4} s** with the calibrated set (primary; \
         {} runs), T = {:.4} s with Table I ({} runs).\n\n",
        fast[CALIBRATED],
        evals[CALIBRATED],
        fast[TABLE1],
        evals[TABLE1],
        t_paper = paper::MOVE_TIME,
        measured = paper::MEAS_UNCONTROLLED.abs(),
        width_us = BISECTION_WIDTH * 1e6,
    );
    let mut t = Table::new(&[
        "profile",
        "set",
        "T [s]",
        "max θ̈ [rad/s²]",
        "Model I peak ε [µε]",
        "Model II peak ε [µε]",
        "paper [µε]",
    ]);
    // The sign of the calibrated profile B's Model II peak: the acceleration phase's strain.
    let sign = r
        .rows
        .iter()
        .find(|row| row.profile == "B" && row.set == sets[CALIBRATED].name)
        .map_or(0.0, |row| row.model2.signed_peak_strain.signum());
    for profile in ["A", "B"] {
        let rows: Vec<&MoveRow> = r.rows.iter().filter(|row| row.profile == profile).collect();
        for (row, set) in rows.iter().zip(sets) {
            let (tr, duration) = (&row.traces, row.duration_s);
            let peaks = [row.model1.signed_peak_strain, row.model2.signed_peak_strain];
            t.row(vec![
                profile.into(),
                set.name.into(),
                fmt(duration, 4),
                fmt(row.max_acceleration_rad_s2, 2),
                fmt(us(peaks[0]), 1),
                fmt(us(peaks[1]), 1),
                if profile == "B" {
                    format!(
                        "{} measured, {} simulated",
                        paper::MEAS_UNCONTROLLED,
                        paper::SIM_UNCONTROLLED
                    )
                } else {
                    String::new()
                },
            ]);
            report.csv(
                &format!("move_{profile}_{}.csv", set.key),
                &[
                    "t_s",
                    "motor_acceleration_rad_s2",
                    "motor_angle_rad",
                    "strain_model1",
                    "strain_model2",
                ],
                &[
                    &tr[1].t,
                    &tr[1].acceleration,
                    &tr[1].angle,
                    &tr[0].strain,
                    &tr[1].strain,
                ],
            );
        }
        let traces: Vec<&[Trace]> = rows.iter().map(|row| row.traces.as_slice()).collect();
        let dur = rows[CALIBRATED].duration_s;
        let mut p1 = Panel::new(
            format!(
                "Profile {profile}: π/2 in T = {dur:.4} s (calibrated), uncontrolled gauge strain"
            ),
            "time t [s]",
            "strain ε [µε]",
        );
        p1.series.push(Series::line(
            "Model I (no actuator)",
            xy(
                &traces[CALIBRATED][0].t,
                &traces[CALIBRATED][0].strain,
                1e6,
                dur + 3.0,
            ),
            PALETTE[0],
        ));
        p1.series.push(Series::line(
            "Model II (with actuator)",
            xy(
                &traces[CALIBRATED][1].t,
                &traces[CALIBRATED][1].strain,
                1e6,
                dur + 3.0,
            ),
            PALETTE[1],
        ));
        if profile == "B" {
            p1.h_refs.push(Reference {
                label: format!(
                    "paper, measured |peak| {} µε (published as {})",
                    paper::MEAS_UNCONTROLLED.abs(),
                    paper::MEAS_UNCONTROLLED
                )
                .replace('-', "−"),
                value: sign * paper::MEAS_UNCONTROLLED.abs(),
                color: GREY,
            });
        }
        let mut p2 = Panel::new(
            "Motor acceleration (the FMU's input)",
            "time t [s]",
            "motor acceleration [rad/s²]",
        );
        p2.series.push(Series::line(
            "motor_acceleration",
            xy(
                &traces[CALIBRATED][1].t,
                &traces[CALIBRATED][1].acceleration,
                1.0,
                dur + 3.0,
            ),
            PALETTE[2],
        ));
        report.plot(&format!("move_{profile}.png"), vec![p1, p2], 1100, 850);
    }
    report.table(
        "3. The 90° move, uncontrolled: signed peak gauge strain",
        &t,
    );
    let _ = write!(
        report,
        "Profile A is far too gentle to give the paper's strains: its peak acceleration is \
         {:.2} rad/s², and the strain it causes is quasi-static and a few µε. The paper's \
         {measured_signed} µε needs the much faster profile B (or the paper's own measured θ̈(t), whose \
         figure was lost in the OCR): its {t_paper} s is probably the length of the recorded run, not \
         of the acceleration phase. (In profile A the acceleration and deceleration \
         phases give nearly equal and opposite quasi-static strains, so the sign of the largest \
         is a toss-up.)\n\n\
         **Sign.** This model's strain is {} during the acceleration phase: the link lags the \
         hub, v < 0 near the root with v″ < 0 there, and the gauge reads ε = −(h/2)v″ {} 0 on \
         the side docs/MODEL.md puts it. The paper's figures are negative: its gauge is on the other \
         face, or its motor turned the other way (ε flips with either). The magnitudes are \
         compared below; the signs differ by that convention only.\n\n\
         ![profile A](move_A.png)\n\n![profile B](move_B.png)\n\n\
         CSV: `move_A_*.csv`, `move_B_*.csv` (t, θ̈, θ, Model I strain, Model II strain).\n\n",
        2.0 * PI * paper::MOVE_ANGLE / paper::MOVE_TIME.powi(2),
        if sign > 0.0 { "positive" } else { "negative" },
        if sign > 0.0 { ">" } else { "<" },
        measured_signed = format!("{}", paper::MEAS_UNCONTROLLED).replace('-', "−"),
        t_paper = paper::MOVE_TIME,
    );
}

/// The motion crate's three shapes sampled across a move and beyond its ends, for the Python
/// mirror's test (`flexlink_piezo.moves` against `motion_laws::Profile`).
pub(super) fn profile_samples() -> Result<Vec<ProfileSamples>, String> {
    use motion_laws::{Profile, Shape};
    let (angle, duration, h) = (paper::MOVE_ANGLE, 0.3, H);
    // Times from before the start to after the end, off the step grid, and the switch instants.
    let mut t: Vec<f64> = (0..=70).map(|i| -0.01 + i as f64 * 0.00471).collect();
    t.extend([0.0, 0.075, 0.15, 0.225, 0.3]);
    let shapes = [
        ("cycloidal", Shape::Cycloidal, None),
        ("bang-bang", Shape::BangBang, None),
        (
            "trapezoidal",
            Shape::Trapezoidal {
                acceleration_fraction: 0.25,
            },
            Some(0.25),
        ),
    ];
    shapes
        .into_iter()
        .map(|(name, shape, fraction)| {
            let p = Profile::new(shape, angle, duration, 0.0)
                .map_err(|e| format!("profile_samples ({name}): {e}"))?;
            Ok(ProfileSamples {
                shape: name,
                acceleration_fraction: fraction,
                angle,
                duration_s: duration,
                angle_rad: t.iter().map(|&s| p.angle_at(s)).collect(),
                speed_rad_s: t.iter().map(|&s| p.speed_at(s)).collect(),
                acceleration_rad_s2: t.iter().map(|&s| p.acceleration_at(s)).collect(),
                mean_acceleration_rad_s2: t.iter().map(|&s| p.average_acceleration(s, h)).collect(),
                mean_step_s: h,
                t_s: t.clone(),
            })
        })
        .collect()
}

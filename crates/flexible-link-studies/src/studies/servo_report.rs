//! Study 9's report section: the hubs the servo drives, the table of runs and refusals, the
//! plot and the stiffest servo against the prescribed move.

use super::servo::{ServoResults, BANDWIDTHS, D1, SHOWCASE};
use super::{us, xy, V_MAX};
use crate::output::{fmt, fmt_opt, Table};
use crate::plot::{Panel, Series, GREY, PALETTE};
use crate::report::Report;
use crate::results::RunFigures;
use std::fmt::Write as _;

/// Writes study 9's section: the table, the plot and the stiffest servo against the prescribed
/// move.
pub(super) fn write(results: &ServoResults, report: &mut Report) {
    let _ = write!(
        report,
        "## 9. The motor in the loop: a position servo on the torque-driven hub\n\n\
         The {} ({} set) tracked by `ServoMotor.fmu` instead of imposed: `MotionProfile.fmu`'s \
         θ_r, θ̇_r and θ̈_r (its mean over the coming step) are the servo's references, its \
         `motor_torque` is the plant's `drive_torque` in torque mode (`hub_drive` = 2), and \
         the plant's `motor_angle` and `motor_speed` close the servo's loop, all in the same \
         communication point (the servo's torque depends directly on them), at 1 ms \
         (`systems/FlexibleLinkServo.toml` is this loop at 2 Hz). PD plus rigid-inertia \
         feedforward, J = the plant's `link_inertia` = {:.4e} kg·m² (plus the rotor's), \
         ζ = the FMU's default {}, |τ| ≤ {} N·m; the servo's `high_frequency_inertia` J_N is \
         the inertia the hub presents at the 1 ms sampling rate (the physics crate's \
         `FreeHub::sampled_inertia`), so its design check refuses bandwidths above \
         min(4ζ, (J_N/J)/ζ)/(2π·T), which would limit-cycle. With PPF: the showcase's filter \
         (ζf = 0.5, Gp = 2000 N·m) tuned to the torque-driven plant's `natural_frequency[1]`, \
         the coupled hub and link's first mode (the prescribed runs': the clamped link's \
         {:.3} Hz), d₁ = {D1} N·m/V, |E| ≤ {V_MAX} V. Each run lasts {} s.\n\n",
        results.motion,
        results.set,
        results.inertia_kg_m2,
        results.damping_ratio,
        results.torque_limit_nm,
        results.prescribed_ppf_frequency_hz,
        results.run_time_s,
    );
    let mut hubs = Table::new(&[
        "rotor [kg·m²]",
        "servo J [kg·m²]",
        "J_N [kg·m²]",
        "J_N/J",
        "PPF tuned to f₁ [Hz]",
        "bandwidth bound [Hz]",
    ]);
    for h in &results.hubs {
        hubs.row(vec![
            format!("{}", h.hub_inertia_kg_m2),
            format!("{:.4e}", h.servo_inertia_kg_m2),
            format!("{:.4e}", h.high_frequency_inertia_kg_m2),
            fmt(h.high_frequency_inertia_kg_m2 / h.servo_inertia_kg_m2, 4),
            fmt(h.natural_frequency_hz, 3),
            fmt(h.bandwidth_bound_hz, 2),
        ]);
    }
    report.table("9. The hubs the servo drives", &hubs);
    let _ = write!(
        report,
        "*Tracking \
         error*: max |θ − θ_r| at the communication points; *torque saturated*: time at the \
         servo's limit (`run_metrics::saturation_time`); the strain figures as in study 7 \
         (docs/METRICS.md); *Δε vs prescribed*: max |ε − ε_prescribed| over the run as a \
         fraction of the prescribed run's peak, the prescribed run being the same move imposed \
         on the hub (`hub_drive` = 1) with the same PPF setting. A design the servo refuses \
         has no run: its row says so, with the bound.\n\n"
    );
    let mut t = Table::new(&[
        "rotor [kg·m²]",
        "PPF",
        "servo [Hz]",
        "limit [N·m]",
        "tracking error [mrad]",
        "peak hub torque [N·m]",
        "peak motor torque [N·m]",
        "torque saturated [s]",
        "peak |ε| [µε]",
        "residual RMS [µε]",
        "2% settling [s]",
        "Δε vs prescribed",
    ]);
    let on_off = |p: bool| if p { "PPF" } else { "none" };
    let strain_cells = |run: &RunFigures| {
        [
            fmt(us(run.peak_abs_strain), 1),
            fmt_opt(run.residual_rms_strain.map(us), 2, "—"),
            fmt_opt(run.settling_time_s, 2, &format!("> {}", results.run_time_s)),
        ]
    };
    for (h, with_ppf, bandwidth) in results.hubs.iter().flat_map(|h| {
        [false, true]
            .into_iter()
            .flat_map(move |p| BANDWIDTHS.map(|b| (h, p, b)))
    }) {
        let this =
            |j: f64, p: bool, b: f64| j == h.hub_inertia_kg_m2 && p == with_ppf && b == bandwidth;
        let Some(r) = results
            .rows
            .iter()
            .find(|r| this(r.hub_inertia_kg_m2, r.ppf, r.bandwidth_hz))
        else {
            if results
                .refused
                .iter()
                .any(|r| this(r.hub_inertia_kg_m2, r.ppf, r.bandwidth_hz))
            {
                let mut cells = vec![
                    format!("{}", h.hub_inertia_kg_m2),
                    on_off(with_ppf).into(),
                    format!("{bandwidth}"),
                    fmt(h.torque_limit_nm, 2),
                    format!(
                        "refused by the design check (bound {} Hz)",
                        fmt(h.bandwidth_bound_hz, 2)
                    ),
                ];
                cells.extend(std::iter::repeat_n("—".to_string(), 7));
                t.row(cells);
            }
            continue;
        };
        let mut cells = vec![
            format!("{}", r.hub_inertia_kg_m2),
            on_off(r.ppf).into(),
            format!("{}", r.bandwidth_hz),
            fmt(r.torque_limit_nm, 2),
            fmt(r.tracking_error_rad * 1e3, 2),
            fmt(r.peak_hub_torque_nm, 4),
            fmt(r.peak_motor_torque_nm, 4),
            fmt(r.torque_saturation_time_s, 3),
        ];
        cells.extend(strain_cells(&r.run));
        cells.push(format!("{:.2e}", r.strain_difference_of_peak));
        t.row(cells);
    }
    for p in &results.prescribed {
        let mut cells = vec![
            "—".into(),
            on_off(p.ppf).into(),
            "prescribed".into(),
            "—".into(),
            "0".into(),
            format!("{} (rigid J·θ̈)", fmt(p.rigid_torque_nm, 4)),
            "—".into(),
            "—".into(),
        ];
        cells.extend(strain_cells(&p.run));
        cells.push("0".into());
        t.row(cells);
    }
    report.table("9. Servo bandwidth on the showcase move", &t);
    let _ = write!(
        report,
        "Rotor 0 is the plant's default, a hub with no inertia of its own, so that J is the \
         link's alone; rotor {} kg·m² adds a motor rotor of that inertia to the plant \
         (`hub_inertia`) and to the servo's J, the torque limit scaled with J. Without a rotor \
         the hub presents at the sampling rate only J_N, about the inertia of the beam next to \
         the axis (the rest lags behind between samples); a loop faster than the bound would \
         be a limit cycle at the torque limit, the sampled PD acting at high frequency on J_N, \
         which is why the servo refuses it. The PPF filter follows the hub: the bare hub's \
         link rings at the coupled frequency, far above the clamped one.\n\n",
        results.rotor_inertia_kg_m2
    );
    if let Some(r) = results.refused.first() {
        let _ = write!(
            report,
            "The servo's message for the first design it refused (rotor {}, {} Hz): {}\n\n",
            r.hub_inertia_kg_m2, r.bandwidth_hz, r.message
        );
    }
    let failures: Vec<String> = results
        .rows
        .iter()
        .filter_map(|r| {
            r.failure.as_ref().map(|f| {
                format!(
                    "rotor {}, {} Hz, {}: {f}",
                    r.hub_inertia_kg_m2,
                    r.bandwidth_hz,
                    on_off(r.ppf)
                )
            })
        })
        .collect();
    if !failures.is_empty() {
        let _ = write!(report, "Runs cut short: {}.\n\n", failures.join("; "));
    }
    let mut panels = Vec::new();
    let t_max = SHOWCASE.duration + 2.0;
    let prescribed = results.prescribed.iter().find(|p| p.ppf);
    for hub in [0.0, results.rotor_inertia_kg_m2] {
        let mut angle = Panel::new(
            format!("tracking error θ − θ_r with PPF, rotor {hub} kg·m²"),
            "time t [s]",
            "θ − θ_r [mrad]",
        );
        let mut strain = Panel::new(
            format!("gauge strain with PPF, rotor {hub} kg·m²"),
            "time t [s]",
            "ε [µε]",
        );
        let rows = results
            .rows
            .iter()
            .filter(|r| r.ppf && r.hub_inertia_kg_m2 == hub);
        for (i, r) in rows.enumerate() {
            let tr = &r.trace;
            let error: Vec<f64> = tr
                .angle
                .iter()
                .zip(&tr.reference)
                .map(|(a, b)| a - b)
                .collect();
            let label = format!("{} Hz", r.bandwidth_hz);
            angle.series.push(Series::line(
                label.clone(),
                xy(&tr.t, &error, 1e3, t_max),
                PALETTE[i % PALETTE.len()],
            ));
            strain.series.push(Series::line(
                label,
                xy(&tr.t, &tr.strain, 1e6, t_max),
                PALETTE[i % PALETTE.len()],
            ));
        }
        if let (Some(p), Some(first)) = (prescribed, results.rows.first()) {
            strain.series.push(
                Series::line(
                    "prescribed",
                    xy(&first.trace.t, &p.strain, 1e6, t_max),
                    GREY,
                )
                .dashed(),
            );
        }
        panels.push(angle);
        panels.push(strain);
    }
    report.plot("servo.png", panels, 1100, 1400);
    let _ = write!(
        report,
        "![servo](servo.png)\n\nThe stiffest servo ({} Hz) against the prescribed move, on \
         the hubs whose design check accepts it:\n\n",
        BANDWIDTHS[BANDWIDTHS.len() - 1]
    );
    let stiffest = BANDWIDTHS[BANDWIDTHS.len() - 1];
    for r in results.rows.iter().filter(|r| r.bandwidth_hz == stiffest) {
        let Some(p) = results.prescribed.iter().find(|p| p.ppf == r.ppf) else {
            continue;
        };
        let _ = writeln!(
            report,
            "- rotor {} kg·m², {}: tracks within {} mrad, the torque at its limit for {} s; \
             the strain within {:.2e} of the prescribed run's peak ({} µε against {} µε; \
             residual RMS {} µε against {} µε).",
            r.hub_inertia_kg_m2,
            if r.ppf { "with PPF" } else { "without PPF" },
            fmt(r.tracking_error_rad * 1e3, 3),
            fmt(r.torque_saturation_time_s, 3),
            r.strain_difference_of_peak,
            fmt(us(r.run.peak_abs_strain), 1),
            fmt(us(p.run.peak_abs_strain), 1),
            fmt_opt(r.run.residual_rms_strain.map(us), 3, "—"),
            fmt_opt(p.run.residual_rms_strain.map(us), 3, "—"),
        );
    }
    let _ = writeln!(report);
}

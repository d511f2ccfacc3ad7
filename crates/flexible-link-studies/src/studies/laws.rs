//! The control laws the "controllers" study compares, their tunings, and the sampled closed
//! loop's eigenvalues from the plant's exact discrete model (`model::linear`) with the
//! controller FMU's identified filter.

use crate::sim::{ParamSet, H};
use crate::system::System;
use flexible_link_model::linear::{closed_loop_modes, Controller, LinearModel};
use flexible_link_model::Parameters;
use fmi2_importer::Value;
use std::f64::consts::PI;

/// PPF filter damping ζf (the tuning rule: see [`TUNING_RULE`]).
pub const PPF_DAMPING: f64 = 0.5;
/// PPF gain Gp at the reference authority [N·m per unit strain].
pub const PPF_GAIN: f64 = 2000.0;
/// Strain-rate law: corner [Hz] and ζc.
pub const RATE: (f64, f64) = (20.0, 0.7);
/// The strain-rate gains compared, Kd [N·m·s].
pub const RATE_GAINS: [f64; 2] = [20.0, 40.0];
/// The P gains compared [N·m per unit strain].
pub const P_GAINS: [f64; 2] = [600.0, 1000.0];

/// How the tunings were chosen, for the report.
pub const TUNING_RULE: &str = "PPF: ωf at the plant's own first natural frequency \
     (`natural_frequency[1]` of the plant FMU for the set), ζf = 0.5 and Gp = 2000 N·m from a \
     sweep of the sampled loop (ζf 0.1…1, Gp 30…12000 N·m) for Table I: the smallest gain that \
     gives ζ1 > 0.2 with the peak still under 500 µε (larger gains saturate the driver during \
     the move). Strain rate: E = (Kd/d₁)·F(s)·ε, F a band-limited differentiator with corner \
     20 Hz and ζc = 0.7, Kd = 20 and 40 N·m·s (a corner of 40 Hz or more destabilises higher modes at \
     Kd ≥ 10–20). P: the paper's gains. Gains are moments, so they hold for any d₁.";

/// One law with its tuning.
#[derive(Clone, Debug)]
pub struct Law {
    /// Short key for file names.
    pub key: String,
    /// The name the tables and plots show.
    pub name: String,
    /// The controller FMU's start values (None: open loop).
    pub values: Option<Vec<(&'static str, Value)>>,
}

/// Open loop, P at each of [`P_GAINS`], strain rate at each of [`RATE_GAINS`] and PPF with
/// ωf = 2π·`f1`.
pub fn laws(f1: f64) -> Vec<Law> {
    let mut v = vec![Law {
        key: "open".into(),
        name: "open loop".into(),
        values: None,
    }];
    v.extend(P_GAINS.map(p));
    for kd in RATE_GAINS {
        v.push(Law {
            key: format!("rate{kd}"),
            name: format!("strain rate, Kd = {kd} N·m·s"),
            values: Some(vec![
                ("law", Value::Integer(2)),
                ("rate_gain", Value::Real(kd)),
                ("differentiator_frequency", Value::Real(RATE.0)),
                ("differentiator_damping", Value::Real(RATE.1)),
            ]),
        });
    }
    v.push(ppf(f1, 1.0));
    v
}

/// The P law E = (Kp/d₁)ε at gain `kp` [N·m per unit strain].
pub fn p(kp: f64) -> Law {
    Law {
        key: format!("p{kp}"),
        name: format!("P, Kp = {kp} N·m"),
        values: Some(vec![
            ("law", Value::Integer(1)),
            ("proportional_gain", Value::Real(kp)),
        ]),
    }
}

/// PPF tuned for first frequency `f1` [Hz], its gain ×`scale`.
pub fn ppf(f1: f64, scale: f64) -> Law {
    Law {
        key: "ppf".into(),
        name: format!("PPF, Gp = {} N·m", PPF_GAIN * scale),
        values: Some(vec![
            ("law", Value::Integer(3)),
            ("ppf_gain", Value::Real(PPF_GAIN * scale)),
            ("ppf_frequency", Value::Real(f1)),
            ("ppf_damping", Value::Real(PPF_DAMPING)),
        ]),
    }
}

/// The sampled loop's figures from its eigenvalues.
#[derive(Clone, Copy, Debug)]
pub struct LoopModes {
    /// Least damping ratio among the poles of the mode-1 band [f1/3, 2·f1] (the plant's first
    /// mode and, for PPF, the filter coupled with it), no sample of delay.
    pub zeta1: f64,
    /// Spectral radius with no sample of delay (< 1: stable).
    pub radius0: f64,
    /// … and with one.
    pub radius1: f64,
}

/// The plant parameters the FMU runs for `set` with d1 = `d1` (the FMU's defaults are Model
/// II's preset).
pub fn plant_parameters(set: &ParamSet, d1: f64) -> Parameters {
    let mut p = Parameters::model_ii();
    p.link.area_moment = set.link_area_moment;
    p.piezo_constant = d1;
    p
}

/// ζ1 and the spectral radii of the loop of `set`'s exact discrete plant (from its strain to
/// its voltage input) with `law`'s controller as the controller FMU runs it, at 1 kHz.
pub fn loop_modes(
    system: &System,
    set: &ParamSet,
    law: &Law,
    d1: f64,
    limit: f64,
    f1: f64,
) -> Result<LoopModes, String> {
    loop_modes_of(system, &plant_parameters(set, d1), H, law, limit, f1)
}

/// [`loop_modes`] for any plant parameters `p` (its d1 is the loop's) sampled every `h`.
pub fn loop_modes_of(
    system: &System,
    p: &Parameters,
    h: f64,
    law: &Law,
    limit: f64,
    f1: f64,
) -> Result<LoopModes, String> {
    let dm = LinearModel::from_parameters(p, 0.0)
        .and_then(|m| m.discretize(h))
        .map_err(|e| e.to_string())?;
    let gamma = dm.gamma.columns(1, 1).into_owned();
    let c = dm.c.rows(0, 1).into_owned();
    let k = match &law.values {
        Some(v) => system.identify_controller(v, p.piezo_constant, limit, h)?,
        None => Controller::gain(0.0),
    };
    let modes =
        |delay| closed_loop_modes(&dm.phi, &gamma, &c, &k, delay).map_err(|e| e.to_string());
    let m0 = modes(0)?;
    let radius = |m: &[flexible_link_model::linear::ClosedLoopMode]| {
        m.iter().fold(0.0f64, |r, m| r.max(m.z.norm()))
    };
    let zeta1 = m0
        .iter()
        .filter(|m| {
            let f = m.z.ln().norm() / (2.0 * PI * h);
            m.z.im > 0.0 && f > f1 / 3.0 && f < 2.0 * f1
        })
        .fold(f64::INFINITY, |z, m| z.min(m.damping_ratio));
    Ok(LoopModes {
        zeta1,
        radius0: radius(&m0),
        radius1: radius(&modes(1)?),
    })
}

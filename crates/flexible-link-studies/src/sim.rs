//! Open-loop runs of the packed plant FMU for the studies: a parameter set, a model preset and a
//! motor motion, stepped at 1 kHz through the FMI functions.

use fmi2_importer::{Fmu, Instance, Value};

/// The communication step: the paper's 1 kHz sampling.
pub const H: f64 = 1e-3;

/// A named parameter set: everything as in Table I but the link's area moment.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ParamSet {
    /// Short key for file names: "table1" or "calibrated".
    pub key: &'static str,
    /// The name the tables show.
    pub name: &'static str,
    /// link_area_moment [m⁴].
    #[serde(rename = "link_area_moment_m4")]
    pub link_area_moment: f64,
}

/// Starts an instance of `model` (1 or 2) with the set's link Iz and the `extra` start values.
pub fn start<'a>(
    fmu: &'a Fmu,
    set: &ParamSet,
    model: i32,
    extra: &[(&str, Value)],
    stop: f64,
) -> Result<Instance<'a>, String> {
    let mut values = vec![
        ("model", Value::Integer(model)),
        ("link_area_moment", Value::Real(set.link_area_moment)),
    ];
    values.extend(extra.iter().cloned());
    fmu.start(&format!("demo_{}_model{model}", set.key), &values, stop)
}

/// The first `n` natural frequencies [Hz] the FMU calculates (calculated parameters).
pub fn frequencies(
    fmu: &Fmu,
    set: &ParamSet,
    model: i32,
    extra: &[(&str, Value)],
    n: usize,
) -> Result<Vec<f64>, String> {
    let mut inst = start(fmu, set, model, extra, 1.0)?;
    (1..=n)
        .map(|i| inst.real(&format!("natural_frequency[{i}]")))
        .collect()
}

/// Finds, through the FMU, the link Iz for which Model I's first frequency is `target_hz`:
/// Iz ← Iz·(target/f1)² (f1 is nearly ∝ √Iz) until |f1/target − 1| < `tol`, f1 read from
/// `natural_frequency[1]` of a new instance each time. Returns (Iz, f1 there, iterations).
///
/// `tol` cannot usefully be below about 1e-7: the FMU's f1 scatters by a few 1e-8 relative from
/// one Iz to the next (the clamp part is 10⁷ times stiffer than the link, which limits the
/// eigen solver's accuracy), so a tighter test would chase that noise.
pub fn calibrate(
    fmu: &Fmu,
    table1: &ParamSet,
    target_hz: f64,
    tol: f64,
) -> Result<(f64, f64, usize), String> {
    let mut set = table1.clone();
    for it in 1..=50 {
        let f1 = frequencies(fmu, &set, 1, &[], 1)?[0];
        if (f1 / target_hz - 1.0).abs() < tol {
            return Ok((set.link_area_moment, f1, it - 1));
        }
        set.link_area_moment *= (target_hz / f1).powi(2);
    }
    Err(format!(
        "the calibration of link_area_moment to f1 = {target_hz} Hz did not converge"
    ))
}

/// A simulated open-loop history at the communication points t = 0, H, 2H, …
#[derive(Clone, Debug, Default)]
pub struct Trace {
    pub t: Vec<f64>,
    /// Gauge strain [1].
    pub strain: Vec<f64>,
    /// Motor acceleration held over the step that ends here [rad/s²].
    pub acceleration: Vec<f64>,
    /// Motor angle [rad].
    pub angle: Vec<f64>,
    /// Set when the FMU refused a step (e.g. a diverging run): the message.
    pub failure: Option<String>,
}

/// Steps the FMU from 0 to at most `t_max` at 1 kHz, open loop, holding θ̈ = `held(t)` over each
/// step [t, t + H]: for a motion profile its exact mean over the step
/// ([`motion_laws::Profile::average_acceleration`], what the MotionProfile FMU hands out), so
/// θ̇ is exact at every communication point. Closed loops run through the three FMUs
/// ([`super::system`]).
pub fn simulate(
    fmu: &Fmu,
    set: &ParamSet,
    model: i32,
    held: &dyn Fn(f64) -> f64,
    t_max: f64,
) -> Result<Trace, String> {
    let steps = (t_max / H - 1e-9).ceil() as usize;
    // The stop time a little beyond the last communication point, so rounding never refuses it.
    let mut inst = start(fmu, set, model, &[], steps as f64 * H + 0.5 * H)?;
    let [acc, strain, angle] = ["motor_acceleration", "strain", "motor_angle"].map(|n| fmu.vr(n));
    let (acc, strain, angle) = (acc?, strain?, angle?);
    let mut tr = Trace::default();
    tr.t.push(0.0);
    tr.strain.push(inst.get_real(strain)?);
    tr.acceleration.push(held(0.0));
    tr.angle.push(inst.get_real(angle)?);
    for n in 0..steps {
        let t = n as f64 * H; // never accumulated
        let a = held(t);
        inst.set_real(acc, a)?;
        if let Err(e) = inst.do_step(t, H) {
            tr.failure = Some(e);
            break;
        }
        tr.t.push((n + 1) as f64 * H);
        tr.strain.push(inst.get_real(strain)?);
        tr.acceleration.push(a);
        tr.angle.push(inst.get_real(angle)?);
    }
    if tr.failure.is_none() {
        inst.terminate()?;
    }
    Ok(tr)
}

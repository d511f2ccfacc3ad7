//! Runs of the packed FMU for the studies: a parameter set, a model preset, a motor motion and
//! an optional P controller, stepped at 1 kHz through the FMI functions.

use crate::importer::{Fmu, Instance, Value};

/// The communication step: the paper's 1 kHz sampling.
pub const H: f64 = 1e-3;

/// A named parameter set: everything as in Table I but the link's area moment.
#[derive(Clone, Debug)]
pub struct ParamSet {
    /// Short key for file names: "table1" or "calibrated".
    pub key: &'static str,
    pub name: &'static str,
    /// link_area_moment [m⁴].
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

/// A saturated proportional controller E = (Kp/d1)·ε, the strain read at the previous
/// communication point, the driver limited to [v_min, v_max] (by the FMU's own saturation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Control {
    /// Kp [N·m per unit strain].
    pub kp: f64,
    pub v_min: f64,
    pub v_max: f64,
}

/// A simulated history at the communication points t = 0, H, 2H, …
#[derive(Clone, Debug, Default)]
pub struct Trace {
    pub t: Vec<f64>,
    /// Gauge strain [1].
    pub strain: Vec<f64>,
    /// Motor acceleration held over the step that ends here [rad/s²].
    pub acceleration: Vec<f64>,
    /// Motor angle [rad].
    pub angle: Vec<f64>,
    /// The voltage the driver applied over the step that ends here (actuator_moment / d1) [V].
    pub voltage: Vec<f64>,
    /// Peak |requested voltage| before the driver's saturation [V].
    pub peak_request: f64,
    /// Set when the FMU refused a step (e.g. a diverging run): the message.
    pub failure: Option<String>,
}

impl Trace {
    pub fn peak_abs(&self) -> f64 {
        self.strain.iter().fold(0.0, |m: f64, v| m.max(v.abs()))
    }
}

/// Steps the FMU from 0 to at most `t_max` at 1 kHz with θ̈(t) = `acceleration(t)` (held over each
/// step at its mid-point value), with the controller if any.
pub fn simulate(
    fmu: &Fmu,
    set: &ParamSet,
    model: i32,
    acceleration: &dyn Fn(f64) -> f64,
    control: Option<Control>,
    t_max: f64,
) -> Result<Trace, String> {
    let limits = control
        .map(|c| {
            vec![
                ("voltage_min", Value::Real(c.v_min)),
                ("voltage_max", Value::Real(c.v_max)),
            ]
        })
        .unwrap_or_default();
    let steps = (t_max / H - 1e-9).ceil() as usize;
    // The stop time a little beyond the last communication point, so rounding never refuses it.
    let mut inst = start(fmu, set, model, &limits, steps as f64 * H + 0.5 * H)?;
    let [acc, volt, strain, angle, moment] = [
        "motor_acceleration",
        "actuator_voltage",
        "strain",
        "motor_angle",
        "actuator_moment",
    ]
    .map(|n| fmu.vr(n));
    let (acc, volt, strain, angle, moment) = (acc?, volt?, strain?, angle?, moment?);
    let d1 = inst.real("piezo_constant")?;
    let mut tr = Trace::default();
    let mut eps = inst.get_real(strain)?;
    tr.t.push(0.0);
    tr.strain.push(eps);
    tr.acceleration.push(acceleration(0.0));
    tr.angle.push(inst.get_real(angle)?);
    tr.voltage.push(0.0);
    for n in 0..steps {
        let t = n as f64 * H; // never accumulated
        let a = acceleration(t + 0.5 * H);
        inst.set_real(acc, a)?;
        if let Some(c) = control {
            let e = c.kp / d1 * eps;
            tr.peak_request = tr.peak_request.max(e.abs());
            inst.set_real(volt, e)?;
        }
        if let Err(e) = inst.do_step(t, H) {
            tr.failure = Some(e);
            break;
        }
        let t1 = (n + 1) as f64 * H;
        eps = inst.get_real(strain)?;
        tr.t.push(t1);
        tr.strain.push(eps);
        tr.acceleration.push(a);
        tr.angle.push(inst.get_real(angle)?);
        tr.voltage.push(if model == 2 {
            inst.get_real(moment)? / d1
        } else {
            0.0
        });
    }
    if tr.failure.is_none() {
        inst.terminate()?;
    }
    Ok(tr)
}

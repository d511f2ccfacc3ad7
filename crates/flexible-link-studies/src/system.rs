//! The closed loop of the three packed FMUs, motion → plant → controller → plant, stepped at
//! the case's communication step (1 ms unless a study asks otherwise) through the importer,
//! and the controller FMU's discrete transfer function identified from its impulse response
//! (so that the linear analysis uses the filter the FMU runs).
//!
//! Order at each communication point t_k: the motion FMU's `motor_acceleration` (the mean
//! over the coming step, no feedthrough) and the plant's `strain` are read; the strain is set
//! on the controller, whose `actuator_voltage` depends directly on it and is read at once;
//! both plant inputs are set; then each FMU steps from t_k to t_k + H. This is the loop with no
//! sample of delay. The plant's description declares strain dependent on its inputs, for Model
//! Exchange's static correction (FMI 2.0 has one `<ModelStructure>` for both interfaces); in
//! Co-Simulation the strain at t_k is the state's alone, which is why reading it before setting
//! the inputs closes no algebraic loop.

use super::sim::{ParamSet, H};
use flexible_link_model::linear::Controller as LinearController;
use fmi2_importer::{Fmu, Instance, Value};
use nalgebra::DMatrix;

/// The three packed FMUs of the loop.
pub struct System<'a> {
    /// FlexibleLinkPiezo.
    pub plant: &'a Fmu,
    /// FlexibleLinkController.
    pub controller: Fmu,
    /// MotionProfile.
    pub motion: Fmu,
}

/// A motor move of the MotionProfile FMU, from t = 0.
#[derive(Clone, Copy, Debug)]
pub struct Move {
    /// Short key for file names.
    pub key: &'static str,
    /// The name the tables show.
    pub name: &'static str,
    /// The FMU's `profile` code (1 cycloidal, 2 bang-bang, as its description numbers them).
    pub profile: i32,
    /// Angle [rad].
    pub angle: f64,
    /// Duration T [s].
    pub duration: f64,
}

impl Move {
    /// The move as the motion crate's closed form (what the MotionProfile FMU computes), for
    /// runs that hold its exact step means without the FMU.
    pub fn closed_form(&self) -> Result<motion_laws::Profile, String> {
        let shape = match self.profile {
            1 => motion_laws::Shape::Cycloidal,
            2 => motion_laws::Shape::BangBang,
            p => return Err(format!("Move::closed_form: no profile code {p} (1 or 2)")),
        };
        motion_laws::Profile::new(shape, self.angle, self.duration, 0.0)
            .map_err(|e| format!("Move::closed_form ({}): {e}", self.key))
    }

    /// The MotionProfile FMU's start values for this move, starting at t = 0, stepped at `h`.
    pub fn start_values(&self, h: f64) -> Vec<(&'static str, Value)> {
        vec![
            ("profile", Value::Integer(self.profile)),
            ("angle", Value::Real(self.angle)),
            ("duration", Value::Real(self.duration)),
            ("start_time", Value::Real(0.0)),
            ("communication_step", Value::Real(h)),
        ]
    }
}

/// One loop run: the plant's set, the move, the controller's start values (None: open loop)
/// and the actuator (d1 and the driver's limit, the same in plant and controller).
pub struct Case<'c> {
    pub set: &'c ParamSet,
    pub motion: Move,
    pub controller: Option<Vec<(&'static str, Value)>>,
    /// d1 [N·m/V].
    pub piezo_constant: f64,
    /// The driver's limit E_max [V]: E ∈ [−E_max, E_max], or [0, E_max] if `one_sided`.
    pub voltage_limit: f64,
    /// Whether the driver gives only E ≥ 0.
    pub one_sided: bool,
    /// How long the run lasts [s].
    pub duration: f64,
    /// The communication step, which is also the controller's sample period [s].
    pub step: f64,
    /// Plant start values beyond the set's and the actuator's (for example the gauge's).
    pub plant: Vec<(&'static str, Value)>,
}

impl<'c> Case<'c> {
    /// A run of `duration` seconds at 1 ms with a both-sides driver and the plant's defaults.
    pub fn at_1khz(
        set: &'c ParamSet,
        motion: Move,
        controller: Option<Vec<(&'static str, Value)>>,
        piezo_constant: f64,
        voltage_limit: f64,
        duration: f64,
    ) -> Self {
        Case {
            set,
            motion,
            controller,
            piezo_constant,
            voltage_limit,
            one_sided: false,
            duration,
            step: H,
            plant: Vec::new(),
        }
    }

    /// The driver's lower limit [V].
    fn voltage_min(&self) -> f64 {
        if self.one_sided {
            0.0
        } else {
            -self.voltage_limit
        }
    }
}

/// What a loop run recorded at t_k = k·h.
#[derive(Clone, Debug, Default)]
pub struct LoopTrace {
    /// The communication step h [s].
    pub step: f64,
    pub t: Vec<f64>,
    /// Gauge strain ε(t_k) [1].
    pub strain: Vec<f64>,
    /// The voltage held over [t_k, t_k + h) [V].
    pub voltage: Vec<f64>,
    /// The motor acceleration held over [t_k, t_k + h) [rad/s²].
    pub acceleration: Vec<f64>,
    /// Set when an FMU refused a step: the message.
    pub failure: Option<String>,
}

impl LoopTrace {
    /// The largest ε and the most negative one, (max ε, min ε).
    pub fn extremes(&self) -> (f64, f64) {
        self.strain
            .iter()
            .fold((f64::NEG_INFINITY, f64::INFINITY), |(hi, lo), &s| {
                (hi.max(s), lo.min(s))
            })
    }
}

impl<'a> System<'a> {
    /// The plant and the controller and motion FMUs packed beside it in `dir`.
    pub fn open(plant: &'a Fmu, dir: &std::path::Path) -> Result<System<'a>, String> {
        let open = |name: &str| Fmu::open(&dir.join(name));
        Ok(System {
            plant,
            controller: open("FlexibleLinkController.fmu")?,
            motion: open("MotionProfile.fmu")?,
        })
    }

    /// The plant FMU's first natural frequency for `set` (Model II) [Hz].
    pub fn plant_f1(&self, set: &ParamSet) -> Result<f64, String> {
        self.plant
            .start(
                &format!("loop_probe_{}", set.key),
                &[
                    ("model", Value::Integer(2)),
                    ("link_area_moment", Value::Real(set.link_area_moment)),
                ],
                1.0,
            )?
            .real("natural_frequency[1]")
    }

    fn start_plant(&self, case: &Case, stop: f64) -> Result<Instance<'a>, String> {
        let mut values = vec![
            ("model", Value::Integer(2)),
            ("link_area_moment", Value::Real(case.set.link_area_moment)),
            ("piezo_constant", Value::Real(case.piezo_constant)),
            ("voltage_min", Value::Real(case.voltage_min())),
            ("voltage_max", Value::Real(case.voltage_limit)),
        ];
        values.extend(case.plant.iter().cloned());
        self.plant
            .start(&format!("loop_plant_{}", case.set.key), &values, stop)
    }

    /// A controller instance with `values`, the actuator d1, the driver's range
    /// [v_min, v_max] and sample period `h`.
    fn start_controller(
        &self,
        values: &[(&'static str, Value)],
        d1: f64,
        (v_min, v_max): (f64, f64),
        h: f64,
        stop: f64,
    ) -> Result<Instance<'_>, String> {
        let mut all = vec![
            ("piezo_constant", Value::Real(d1)),
            ("voltage_min", Value::Real(v_min)),
            ("voltage_max", Value::Real(v_max)),
            ("sample_period", Value::Real(h)),
        ];
        all.extend(values.iter().cloned());
        self.controller.start("loop_controller", &all, stop)
    }

    /// Runs `case` from 0 for `case.duration` seconds.
    pub fn run(&self, case: &Case) -> Result<LoopTrace, String> {
        let h = case.step;
        let steps = (case.duration / h - 1e-9).ceil() as usize;
        let stop = steps as f64 * h + 0.5 * h;
        let mut plant = self.start_plant(case, stop)?;
        let mut motion = self
            .motion
            .start("loop_motion", &case.motion.start_values(h), stop)?;
        let mut ctrl = match &case.controller {
            Some(v) => Some(self.start_controller(
                v,
                case.piezo_constant,
                (case.voltage_min(), case.voltage_limit),
                h,
                stop,
            )?),
            None => None,
        };
        let [acc, volt, strain] =
            ["motor_acceleration", "actuator_voltage", "strain"].map(|n| self.plant.vr(n));
        let (acc, volt, strain) = (acc?, volt?, strain?);
        let m_acc = self.motion.vr("motor_acceleration")?;
        let [c_in, c_out] = ["strain", "actuator_voltage"].map(|n| self.controller.vr(n));
        let (c_in, c_out) = (c_in?, c_out?);
        let mut tr = LoopTrace {
            step: h,
            ..LoopTrace::default()
        };
        for k in 0..steps {
            let t = k as f64 * h; // never accumulated
            let a = motion.get_real(m_acc)?;
            let eps = plant.get_real(strain)?;
            let e = match &mut ctrl {
                Some(c) => {
                    c.set_real(c_in, eps)?;
                    c.get_real(c_out)?
                }
                None => 0.0,
            };
            plant.set_real(acc, a)?;
            plant.set_real(volt, e)?;
            tr.t.push(t);
            tr.strain.push(eps);
            tr.voltage.push(e);
            tr.acceleration.push(a);
            let stepped = motion
                .do_step(t, h)
                .and_then(|_| plant.do_step(t, h))
                .and_then(|_| ctrl.as_mut().map_or(Ok(()), |c| c.do_step(t, h)));
            if let Err(e) = stepped {
                tr.failure = Some(e);
                return Ok(tr);
            }
        }
        Ok(tr)
    }

    /// The controller FMU with `values`, sampled every `period`, as a discrete state-space system from
    /// strain to volts, identified from its impulse response: a fresh instance takes ε = δ at
    /// t = 0 and 0 after,
    /// and its outputs h₀ … h₄ (volts per unit strain) fix
    /// H(z) = (c₀ + c₁z⁻¹ + c₂z⁻²)/(1 + a₁z⁻¹ + a₂z⁻²): h₃ + a₁h₂ + a₂h₁ = 0 and
    /// h₄ + a₁h₃ + a₂h₂ = 0 give a₁, a₂, then c₀ = h₀, c₁ = h₁ + a₁h₀, c₂ = h₂ + a₁h₁ + a₂h₀.
    /// A static law (h₁ = … = 0) is a gain. δ keeps the output well inside the driver's
    /// limits, where the FMU is linear.
    pub fn identify_controller(
        &self,
        values: &[(&'static str, Value)],
        d1: f64,
        lim: f64,
        period: f64,
    ) -> Result<LinearController, String> {
        let mut c = self.start_controller(values, d1, (-lim, lim), period, 1.0)?;
        let [c_in, c_out] = ["strain", "actuator_voltage"].map(|n| self.controller.vr(n));
        let (c_in, c_out) = (c_in?, c_out?);
        let delta = 1e-6;
        let mut h = [0.0; 5];
        for (k, hk) in h.iter_mut().enumerate() {
            c.set_real(c_in, if k == 0 { delta } else { 0.0 })?;
            let v = c.get_real(c_out)?;
            if k == 0 && v.abs() > 0.01 * lim {
                return Err(format!(
                    "the controller's impulse response saturates ({v} V)"
                ));
            }
            *hk = v;
            c.do_step(k as f64 * period, period)?;
        }
        for hk in &mut h {
            *hk /= delta;
        }
        let scale = h.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        if h[1..].iter().all(|v| v.abs() <= 1e-12 * scale) {
            return Ok(LinearController::gain(h[0]));
        }
        let det = h[2] * h[2] - h[1] * h[3];
        if det.abs() <= 1e-14 * scale * scale {
            return Err(
                "the controller's impulse response is not that of a second-order filter".into(),
            );
        }
        let a1 = (-h[3] * h[2] + h[4] * h[1]) / det;
        let a2 = (-h[4] * h[2] + h[3] * h[3]) / det;
        let c0 = h[0];
        let c1 = h[1] + a1 * h[0];
        let c2 = h[2] + a1 * h[1] + a2 * h[0];
        // Transposed direct form II: y = c₀u + s₁; s₁⁺ = c₁u − a₁y + s₂; s₂⁺ = c₂u − a₂y.
        Ok(LinearController {
            a: DMatrix::from_row_slice(2, 2, &[-a1, 1.0, -a2, 0.0]),
            b: DMatrix::from_row_slice(2, 1, &[c1 - a1 * c0, c2 - a2 * c0]),
            c: DMatrix::from_row_slice(1, 2, &[1.0, 0.0]),
            d: DMatrix::from_element(1, 1, c0),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexible_link_model::linear::LinearModel;
    use flexible_link_model::Parameters;
    use nalgebra::DVector;

    /// The workspace's FMUs, packed once per test process.
    fn packed() -> (Fmu, std::path::PathBuf) {
        let dir = fmi2_conformance::packed::archive_dir().to_path_buf();
        let plant = Fmu::open(&dir.join("FlexibleLinkPiezo.fmu")).unwrap_or_else(|e| panic!("{e}"));
        (plant, dir)
    }

    fn ppf(f1: f64) -> Vec<(&'static str, Value)> {
        vec![
            ("law", Value::Integer(3)),
            ("ppf_gain", Value::Real(2000.0)),
            ("ppf_frequency", Value::Real(f1)),
            ("ppf_damping", Value::Real(0.5)),
        ]
    }

    /// The identified filters have the laws' DC gains (E = (Kp/d1)ε for P, the PPF filter's unit
    /// DC gain times −Gp/d1, none for the differentiator), and the identified PPF filter
    /// predicts the FMU's response to a signal other than the impulse it was fitted to.
    #[test]
    fn identified_controllers_have_the_laws_gains_and_predict_the_fmu() {
        let (plant, dir) = packed();
        let sys = System::open(&plant, &dir).unwrap();
        let (d1, lim) = (1e-3, 150.0);
        let dc = |k: &LinearController| {
            let n = k.a.nrows();
            let inv = (DMatrix::identity(n, n) - &k.a).try_inverse().unwrap();
            (&k.c * inv * &k.b)[(0, 0)] + k.d[(0, 0)]
        };
        let p = sys
            .identify_controller(
                &[
                    ("law", Value::Integer(1)),
                    ("proportional_gain", Value::Real(600.0)),
                ],
                d1,
                lim,
                H,
            )
            .unwrap();
        assert_eq!(p.a.nrows(), 0);
        assert!((p.d[(0, 0)] / (600.0 / d1) - 1.0).abs() < 1e-12, "{}", p.d);
        let k = sys.identify_controller(&ppf(9.6), d1, lim, H).unwrap();
        assert!((dc(&k) / (-2000.0 / d1) - 1.0).abs() < 1e-8, "{}", dc(&k));
        let rate = sys
            .identify_controller(&[("law", Value::Integer(2))], d1, lim, H)
            .unwrap();
        assert!(
            dc(&rate).abs() < 1e-6 * rate.d[(0, 0)].abs(),
            "{}",
            dc(&rate)
        );

        // A chirp-like input through the FMU and through the identified system.
        let mut inst = sys
            .start_controller(&ppf(9.6), d1, (-lim, lim), H, 1.0)
            .unwrap();
        let (c_in, c_out) = (
            sys.controller.vr("strain").unwrap(),
            sys.controller.vr("actuator_voltage").unwrap(),
        );
        let mut x = DVector::zeros(2);
        for i in 0..300 {
            let t = i as f64 * H;
            let u = 2e-6 * (40.0 * t * (1.0 + 10.0 * t)).sin();
            inst.set_real(c_in, u).unwrap();
            let fmu = inst.get_real(c_out).unwrap();
            let lin = (&k.c * &x)[(0, 0)] + k.d[(0, 0)] * u;
            x = &k.a * &x + &k.b * u;
            assert!(
                (fmu - lin).abs() < 1e-9 * lim,
                "t = {t}: FMU {fmu} V, identified {lin} V"
            );
            inst.do_step(t, H).unwrap();
        }
    }

    /// The loop through the three FMUs against the plant's exact discrete model closed with the
    /// identified PPF filter, no delay, on a move small enough that the driver never saturates
    /// and θ̇² is negligible: the two agree, so the study's eigenvalues describe the loop it runs.
    #[test]
    fn fmu_loop_matches_the_linear_loop_of_its_eigenvalues() {
        let (plant, dir) = packed();
        let sys = System::open(&plant, &dir).unwrap();
        let set = ParamSet {
            key: "test",
            name: "Table I",
            link_area_moment: Parameters::model_ii().link.area_moment,
        };
        let f1 = sys.plant_f1(&set).unwrap();
        let values = ppf(f1);
        let case = Case::at_1khz(
            &set,
            Move {
                key: "small",
                name: "small",
                profile: 2,
                angle: std::f64::consts::PI / 200.0,
                duration: 0.3,
            },
            Some(values.clone()),
            1e-3,
            150.0,
            1.5,
        );
        let tr = sys.run(&case).unwrap();
        assert!(
            tr.failure.is_none() && run_metrics::max_voltage(&tr.voltage) < 150.0,
            "{}",
            run_metrics::max_voltage(&tr.voltage)
        );
        let dm = LinearModel::from_parameters(&Parameters::model_ii(), 0.0)
            .unwrap()
            .discretize(H)
            .unwrap();
        let k = sys.identify_controller(&values, 1e-3, 150.0, H).unwrap();
        let mut x = DVector::zeros(dm.phi.nrows());
        let mut xc = DVector::zeros(2);
        let mut worst: f64 = 0.0;
        for (i, &a) in tr.acceleration.iter().enumerate() {
            let eps = (dm.c.row(0) * &x)[(0, 0)];
            let e = (&k.c * &xc)[(0, 0)] + k.d[(0, 0)] * eps;
            xc = &k.a * &xc + &k.b * eps;
            worst = worst.max((eps - tr.strain[i]).abs());
            x = &dm.phi * &x + dm.gamma.column(0) * a + dm.gamma.column(1) * e;
        }
        assert!(
            run_metrics::peak(&tr.strain) > 1e-6,
            "{}",
            run_metrics::peak(&tr.strain)
        );
        assert!(
            worst < 1e-4 * run_metrics::peak(&tr.strain),
            "largest difference {worst} against a peak {}",
            run_metrics::peak(&tr.strain)
        );
    }
}

//! The servo loop of four packed FMUs: the motion profile's θ_r, θ̇_r and θ̈_r (the mean over
//! the coming step) are the ServoMotor FMU's references, its `motor_torque` drives the plant's
//! hub (torque mode, `hub_drive` = 2), the hub's `motor_angle` and `motor_speed` close the
//! servo's loop, and optionally the PPF controller closes the strain → voltage loop as in
//! [`System::run`].
//!
//! Order at each communication point t_k, as the descriptions' dependencies ask: the motion
//! FMU's outputs and the plant's `motor_angle`, `motor_speed` and `strain` (states, no
//! feedthrough) are read; the servo takes its five inputs and its torque (direct feedthrough)
//! is read at once, as is the controller's voltage for the strain; both plant inputs are set
//! and its `hub_torque` read (it depends directly on them); then every FMU steps from t_k to
//! t_k + h. Neither loop has a sample of delay.

use super::sim::ParamSet;
use super::system::{Move, System};
use fmi2_importer::{Fmu, Value};

/// The servo loop: the three FMUs of [`System`] and the packed ServoMotor.
pub struct ServoSystem<'a> {
    /// The plant, the controller and the motion profile.
    pub system: &'a System<'a>,
    /// ServoMotor.
    pub servo: Fmu,
}

/// One servo-loop run.
pub struct ServoCase<'c> {
    /// The plant's parameter set.
    pub set: &'c ParamSet,
    /// The reference move.
    pub motion: Move,
    /// The servo's bandwidth ωb/2π [Hz] (its damping ratio stays the FMU's).
    pub bandwidth: f64,
    /// The plant's hub_inertia, the motor's rotor [kg·m²]; the servo's J is it plus the
    /// plant's link_inertia.
    pub hub_inertia: f64,
    /// The servo's torque limit [N·m]; None: the FMU's default.
    pub torque_limit: Option<f64>,
    /// The servo's high_frequency_inertia, the inertia the hub presents at the sampling rate
    /// (`FreeHub::sampled_inertia`) [kg·m²]; 0: the rigid J.
    pub high_frequency_inertia: f64,
    /// The controller's start values; None: no strain loop (the actuator at 0 V).
    pub controller: Option<Vec<(&'static str, Value)>>,
    /// d₁ [N·m/V], the same in plant and controller.
    pub piezo_constant: f64,
    /// The driver's ± limit [V].
    pub voltage_limit: f64,
    /// How long the run lasts [s].
    pub duration: f64,
    /// The communication step, also the servo's and the controller's sample period [s].
    pub step: f64,
}

/// What a servo-loop run recorded at t_k = k·h (inputs: those held over [t_k, t_k + h)).
#[derive(Clone, Debug, Default)]
pub struct ServoTrace {
    pub t: Vec<f64>,
    /// Gauge strain ε(t_k) [1].
    pub strain: Vec<f64>,
    /// The actuator voltage [V].
    pub voltage: Vec<f64>,
    /// The servo's motor torque, the plant's drive_torque [N·m].
    pub torque: Vec<f64>,
    /// The plant's hub_torque, the shaft's torque on the link [N·m].
    pub hub_torque: Vec<f64>,
    /// The hub's angle θ(t_k) [rad].
    pub angle: Vec<f64>,
    /// The reference θ_r(t_k) [rad].
    pub reference: Vec<f64>,
    /// Set when an FMU refused a step: the message.
    pub failure: Option<String>,
    /// Set when the servo refused the design at initialisation (its stability check): the
    /// message; nothing ran.
    pub refused: Option<String>,
}

impl<'a> ServoSystem<'a> {
    /// The loop of `system` and the ServoMotor archive in `dir`.
    pub fn open(system: &'a System<'a>, dir: &std::path::Path) -> Result<Self, String> {
        Ok(ServoSystem {
            system,
            servo: Fmu::open(&dir.join("ServoMotor.fmu"))?,
        })
    }

    /// The servo's torque limit [N·m] and damping ratio, as its FMU declares them by default.
    pub fn defaults(&self) -> Result<(f64, f64), String> {
        let mut probe = self.servo.start("servo_probe", &[], 1.0)?;
        Ok((probe.real("torque_limit")?, probe.real("damping_ratio")?))
    }

    /// Runs `case` from 0 for `case.duration` seconds.
    pub fn run(&self, case: &ServoCase) -> Result<ServoTrace, String> {
        let sys = self.system;
        let h = case.step;
        let steps = (case.duration / h - 1e-9).ceil() as usize;
        let stop = steps as f64 * h + 0.5 * h;
        let mut plant = sys.plant.start(
            &format!("servo_plant_{}", case.set.key),
            &[
                ("model", Value::Integer(2)),
                ("link_area_moment", Value::Real(case.set.link_area_moment)),
                ("piezo_constant", Value::Real(case.piezo_constant)),
                ("voltage_min", Value::Real(-case.voltage_limit)),
                ("voltage_max", Value::Real(case.voltage_limit)),
                ("hub_drive", Value::Integer(2)),
                ("hub_inertia", Value::Real(case.hub_inertia)),
            ],
            stop,
        )?;
        // The servo's J: the rigid body the motor turns, rotor and link.
        let inertia = case.hub_inertia + plant.real("link_inertia")?;
        let mut servo_values = vec![
            ("inertia", Value::Real(inertia)),
            ("bandwidth", Value::Real(case.bandwidth)),
            ("sample_period", Value::Real(h)),
            (
                "high_frequency_inertia",
                Value::Real(case.high_frequency_inertia),
            ),
        ];
        if let Some(limit) = case.torque_limit {
            servo_values.push(("torque_limit", Value::Real(limit)));
        }
        let mut servo = match self.servo.start("servo_motor", &servo_values, stop) {
            Ok(servo) => servo,
            Err(e) => {
                return Ok(ServoTrace {
                    refused: Some(e),
                    ..ServoTrace::default()
                })
            }
        };
        let mut motion = sys
            .motion
            .start("servo_motion", &case.motion.start_values(h), stop)?;
        let mut ctrl = match &case.controller {
            Some(values) => {
                let mut all = vec![
                    ("piezo_constant", Value::Real(case.piezo_constant)),
                    ("voltage_min", Value::Real(-case.voltage_limit)),
                    ("voltage_max", Value::Real(case.voltage_limit)),
                    ("sample_period", Value::Real(h)),
                ];
                all.extend(values.iter().cloned());
                Some(sys.controller.start("servo_controller", &all, stop)?)
            }
            None => None,
        };
        let vr = |fmu: &Fmu, names: &[&str]| -> Result<Vec<u32>, String> {
            names.iter().map(|n| fmu.vr(n)).collect()
        };
        let p = vr(
            sys.plant,
            &[
                "motor_angle",
                "motor_speed",
                "strain",
                "drive_torque",
                "actuator_voltage",
                "hub_torque",
            ],
        )?;
        let m = vr(
            &sys.motion,
            &["motor_angle", "motor_speed", "motor_acceleration"],
        )?;
        let s = vr(
            &self.servo,
            &[
                "reference_angle",
                "reference_speed",
                "reference_acceleration",
                "motor_angle",
                "motor_speed",
                "motor_torque",
            ],
        )?;
        let c = vr(&sys.controller, &["strain", "actuator_voltage"])?;
        let mut tr = ServoTrace::default();
        for k in 0..steps {
            let t = k as f64 * h; // never accumulated
            let refs = [
                motion.get_real(m[0])?,
                motion.get_real(m[1])?,
                motion.get_real(m[2])?,
            ];
            let (theta, speed, eps) = (
                plant.get_real(p[0])?,
                plant.get_real(p[1])?,
                plant.get_real(p[2])?,
            );
            for (&r, v) in s[..5].iter().zip(refs.into_iter().chain([theta, speed])) {
                servo.set_real(r, v)?;
            }
            let tau = servo.get_real(s[5])?;
            let e = match &mut ctrl {
                Some(inst) => {
                    inst.set_real(c[0], eps)?;
                    inst.get_real(c[1])?
                }
                None => 0.0,
            };
            plant.set_real(p[3], tau)?;
            plant.set_real(p[4], e)?;
            tr.t.push(t);
            tr.strain.push(eps);
            tr.voltage.push(e);
            tr.torque.push(tau);
            tr.hub_torque.push(plant.get_real(p[5])?);
            tr.angle.push(theta);
            tr.reference.push(refs[0]);
            let stepped = motion
                .do_step(t, h)
                .and_then(|_| servo.do_step(t, h))
                .and_then(|_| plant.do_step(t, h))
                .and_then(|_| ctrl.as_mut().map_or(Ok(()), |c| c.do_step(t, h)));
            if let Err(e) = stepped {
                tr.failure = Some(e);
                return Ok(tr);
            }
        }
        Ok(tr)
    }
}

#[cfg(test)]
mod tests {
    use super::super::sim::H;
    use super::*;
    use crate::system::Case;
    use flexible_link_model::Parameters;

    fn table1() -> ParamSet {
        ParamSet {
            key: "test",
            name: "Table I",
            link_area_moment: Parameters::model_ii().link.area_moment,
        }
    }

    const MOVE: Move = Move {
        key: "bangbang",
        name: "bang-bang",
        profile: 2,
        angle: std::f64::consts::FRAC_PI_2,
        duration: 0.3,
    };

    fn case(set: &ParamSet, bandwidth: f64, hub_inertia: f64, limit: f64) -> ServoCase<'_> {
        ServoCase {
            set,
            motion: MOVE,
            bandwidth,
            hub_inertia,
            torque_limit: Some(limit),
            high_frequency_inertia: 0.0,
            controller: None,
            piezo_constant: 1e-3,
            voltage_limit: 150.0,
            duration: 1.5,
            step: H,
        }
    }

    /// With no rotor and no friction the shaft's torque on the link, which the plant computes
    /// from its beam equations, is the torque the servo applies; a rotor takes its J·θ̈ off it.
    #[test]
    fn the_plant_s_hub_torque_is_the_servo_s_torque_less_the_rotor_s() {
        let dir = fmi2_conformance::packed::archive_dir().to_path_buf();
        let plant = Fmu::open(&dir.join("FlexibleLinkPiezo.fmu")).unwrap_or_else(|e| panic!("{e}"));
        let sys = System::open(&plant, &dir).unwrap();
        let servo = ServoSystem::open(&sys, &dir).unwrap();
        let set = table1();
        let bare = servo.run(&case(&set, 2.0, 0.0, 0.5)).unwrap();
        assert!(bare.failure.is_none(), "{:?}", bare.failure);
        let peak = run_metrics::peak(&bare.torque);
        assert!(peak > 0.05, "{peak}");
        let worst = bare
            .torque
            .iter()
            .zip(&bare.hub_torque)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(worst <= 1e-9 * peak, "{:e} of the peak", worst / peak);
        assert!(bare.refused.is_none(), "{:?}", bare.refused);
        let rotor = servo.run(&case(&set, 2.0, 0.05, 30.0)).unwrap();
        let gap = run_metrics::peak(&rotor.torque) - run_metrics::peak(&rotor.hub_torque);
        assert!(gap > 1.0, "the rotor takes {gap} N·m");
    }

    /// A stiff servo (50 Hz) on a hub with a heavy rotor follows the move so closely that the
    /// link's strain is the one of the same move prescribed: the coupled hub-and-beam equations
    /// of torque mode against the prescribed-motion equations, through the same packed FMUs.
    #[test]
    fn a_stiff_servo_on_a_heavy_hub_gives_the_prescribed_strain() {
        let dir = fmi2_conformance::packed::archive_dir().to_path_buf();
        let plant = Fmu::open(&dir.join("FlexibleLinkPiezo.fmu")).unwrap_or_else(|e| panic!("{e}"));
        let sys = System::open(&plant, &dir).unwrap();
        let servo = ServoSystem::open(&sys, &dir).unwrap();
        let set = table1();
        let stiff = servo.run(&case(&set, 50.0, 0.05, 30.0)).unwrap();
        let soft = servo.run(&case(&set, 2.0, 0.05, 30.0)).unwrap();
        let prescribed = sys
            .run(&Case::at_1khz(&set, MOVE, None, 1e-3, 150.0, 1.5))
            .unwrap();
        let peak = run_metrics::peak(&prescribed.strain);
        let gap = |tr: &ServoTrace| {
            tr.strain
                .iter()
                .zip(&prescribed.strain)
                .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
                / peak
        };
        let (stiff_gap, soft_gap) = (gap(&stiff), gap(&soft));
        eprintln!("servo vs prescribed: 50 Hz {stiff_gap:.2e}, 2 Hz {soft_gap:.2e} of the peak");
        assert!(stiff_gap < 3e-2, "{stiff_gap:e}");
        assert!(soft_gap > 3.0 * stiff_gap, "{soft_gap:e} vs {stiff_gap:e}");
    }

    /// With the bare hub's J_N, as the physics crate computes it, the servo FMU refuses a 10 Hz
    /// loop (J_N/J bounds it near 6 Hz at 1 ms), which the rigid J alone would let run into a
    /// limit cycle; the run reports the refusal and records nothing.
    #[test]
    fn the_bare_hub_s_sampled_inertia_makes_the_servo_refuse_a_fast_loop() {
        let dir = fmi2_conformance::packed::archive_dir().to_path_buf();
        let plant = Fmu::open(&dir.join("FlexibleLinkPiezo.fmu")).unwrap_or_else(|e| panic!("{e}"));
        let sys = System::open(&plant, &dir).unwrap();
        let servo = ServoSystem::open(&sys, &dir).unwrap();
        let set = table1();
        let link = flexible_link_model::FlexibleLink::new(&Parameters {
            hub_drive: flexible_link_model::HubDrive::Torque,
            ..Parameters::model_ii()
        })
        .unwrap();
        let j_n = link.free_hub().unwrap().sampled_inertia(H);
        let fast = servo
            .run(&ServoCase {
                high_frequency_inertia: j_n,
                ..case(&set, 10.0, 0.0, 0.5)
            })
            .unwrap();
        let msg = fast
            .refused
            .expect("a 10 Hz loop on the bare hub must be refused");
        assert!(msg.contains("unstable"), "{msg}");
        assert!(fast.t.is_empty());
        let rigid = servo.run(&case(&set, 10.0, 0.0, 0.5)).unwrap();
        assert!(rigid.refused.is_none(), "{:?}", rigid.refused);
    }
}

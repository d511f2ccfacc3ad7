//! The plant's directional derivatives (fmi2GetDirectionalDerivative, Model Exchange only):
//! the exact partials of its derivatives and outputs with respect to its states and inputs,
//! from the model's [`ModalIntegrator::jacobian`] and [`hub_torque_gradient`]
//! (docs/MODEL.md, section Directional derivatives).
//!
//! Every partial is taken over the *primitive knowns* p = [θ, θ̇, q₁…qₙ, q̇₁…q̇ₙ, θ̈, E], n =
//! `me_modes` and E the requested voltage; a call maps its knowns onto p and each unknown is a
//! row over p. The knowns are the states (`motor_angle`, `motor_speed`,
//! `modal_displacement[k]`, `modal_velocity[k]`) and the inputs (`motor_acceleration`,
//! `actuator_voltage`, `drive_torque`); a slot past `me_modes` and `drive_torque` (which the
//! prescribed hub ignores) are knowns nothing depends on. The unknowns are the state
//! derivatives (`motor_speed` = der(θ), `der(motor_speed)`, `modal_velocity[k]` = der(qₖ),
//! `der(modal_velocity[k])`) and the outputs. Any other value reference is refused, named.
//!
//! The strain and tip deflection rows come from [`Linearization::gauge_rows`], the one place
//! that says how the gauge outputs depend on the knowns: the modal rows s·q and t·q, plus, with
//! `me_static_correction`, the truncated modes' quasi-static gains on θ̈ and on E (through the
//! driver's saturation), [`StaticCorrection`].
//!
//! [`ModalIntegrator::jacobian`]: crate::model::ModalIntegrator::jacobian
//! [`hub_torque_gradient`]: crate::model::hub::hub_torque_gradient

use fmi2_export::{refuse, variables, Context, Outcome};

use crate::model::hub::{hub_torque_gradient, TorqueGradient};
use crate::model::{FlexibleLink, ModalJacobian, StaticCorrection};
use crate::params::MODAL_SLOTS;
use crate::plant::Plant;
use crate::vr;

/// The first value references of the modal slots (slot k, 1-based, is base + k).
const DISPLACEMENT: u32 = vr::MODAL_DISPLACEMENT_1 - 1;
const VELOCITY: u32 = vr::MODAL_VELOCITY_1 - 1;
const ACCELERATION: u32 = vr::DER_MODAL_VELOCITY_1_ - 1;

/// The slot k (0-based) of `r` if it is one of the ten from `base` + 1.
fn slot(r: u32, base: u32) -> Option<usize> {
    (base + 1..=base + MODAL_SLOTS as u32)
        .contains(&r)
        .then(|| (r - base - 1) as usize)
}

/// The partials of everything at the states and inputs now, over the primitive knowns.
pub struct Linearization<'a> {
    link: &'a FlexibleLink,
    /// The active modes.
    n: usize,
    /// ∂q̈/∂(q, θ̇, …) of the active modes.
    modes: ModalJacobian,
    /// ∂τ/∂(q, q̇, θ̇, θ̈, M) of the hub torque.
    torque: TorqueGradient,
    /// dM/dE at the requested voltage.
    slope: f64,
    /// The hub's own inertia, motor_torque = hub_torque + J_h θ̈.
    hub_inertia: f64,
    /// The static correction's gains and d(applied E)/dE, when the outputs add it.
    correction: Option<(StaticCorrection, f64)>,
}

impl<'a> Linearization<'a> {
    /// The partials of `link` at its state, with `motor_acceleration` and `voltage` the
    /// inputs now, over the first `n` modes.
    pub fn new(
        link: &'a FlexibleLink,
        n: usize,
        motor_acceleration: f64,
        voltage: f64,
        hub_inertia: f64,
        correction: Option<&StaticCorrection>,
    ) -> Self {
        let s = link.state();
        Linearization {
            link,
            n,
            modes: link.integrator().jacobian(&s.q[..n], s.motor_speed),
            torque: hub_torque_gradient(link.beam(), link.integrator(), s, motor_acceleration, n),
            slope: link.actuator_moment_slope(voltage),
            hub_inertia,
            correction: correction.map(|c| (c.clone(), c.applied_voltage_slope(voltage))),
        }
    }

    /// The number of primitive knowns, 2n + 4.
    fn width(&self) -> usize {
        2 * self.n + 4
    }

    const ANGLE: usize = 0;
    const SPEED: usize = 1;

    fn q(&self, k: usize) -> usize {
        2 + k
    }

    fn q_dot(&self, k: usize) -> usize {
        2 + self.n + k
    }

    fn accel(&self) -> usize {
        2 + 2 * self.n
    }

    fn voltage(&self) -> usize {
        3 + 2 * self.n
    }

    /// Where the seed of known `r` goes in p: Some(index), None for a known nothing depends
    /// on; the refusal names a value reference that is no state or input.
    pub fn column(&self, r: u32) -> Outcome<Option<usize>> {
        let active = |k: usize| k < self.n;
        Ok(match r {
            vr::MOTOR_ANGLE => Some(Self::ANGLE),
            vr::MOTOR_SPEED => Some(Self::SPEED),
            vr::MOTOR_ACCELERATION => Some(self.accel()),
            vr::ACTUATOR_VOLTAGE => Some(self.voltage()),
            vr::DRIVE_TORQUE => None,
            _ => match (slot(r, DISPLACEMENT), slot(r, VELOCITY)) {
                (Some(k), _) => active(k).then(|| self.q(k)),
                (_, Some(k)) => active(k).then(|| self.q_dot(k)),
                _ => {
                    return refuse(format!(
                        "vKnown_ref: {} is neither a continuous state nor an input, the \
                         knowns of the Model Exchange Jacobians",
                        variables::describe(crate::VARIABLES, r)
                    ))
                }
            },
        })
    }

    /// The unit row of primitive known `i`.
    fn unit(&self, i: usize) -> Vec<f64> {
        let mut row = vec![0.0; self.width()];
        row[i] = 1.0;
        row
    }

    /// The row over p of a quantity with partials `q` and `q_dot` over the active modes,
    /// `speed` over θ̇, `accel` over θ̈ and `moment` over the actuator moment M (E enters
    /// through M's slope).
    fn row(&self, q: &[f64], q_dot: &[f64], speed: f64, accel: f64, moment: f64) -> Vec<f64> {
        let mut row = vec![0.0; self.width()];
        for k in 0..self.n {
            row[self.q(k)] = q[k];
            row[self.q_dot(k)] = q_dot[k];
        }
        row[Self::SPEED] = speed;
        row[self.accel()] = accel;
        row[self.voltage()] = moment * self.slope;
        row
    }

    /// The rows of the gauge strain and the tip deflection: s·q and t·q over the active
    /// modes, and with the static correction its direct gains on θ̈ and on the requested E.
    pub fn gauge_rows(&self) -> (Vec<f64>, Vec<f64>) {
        let (strain, tip) = self.link.output_rows();
        let zeros = vec![0.0; self.n];
        let mut rows = (
            self.row(&strain[..self.n], &zeros, 0.0, 0.0, 0.0),
            self.row(&tip[..self.n], &zeros, 0.0, 0.0, 0.0),
        );
        if let Some((c, voltage_slope)) = &self.correction {
            let (a, e) = (self.accel(), self.voltage());
            rows.0[a] += c.strain_per_acceleration;
            rows.0[e] += c.strain_per_voltage * voltage_slope;
            rows.1[a] += c.tip_per_acceleration;
            rows.1[e] += c.tip_per_voltage * voltage_slope;
        }
        rows
    }

    /// The row over p of unknown `r`; the refusal names a value reference that is no state
    /// derivative or output.
    pub fn unknown(&self, r: u32) -> Outcome<Vec<f64>> {
        let active = |k: usize| k < self.n;
        let torque = |t: &TorqueGradient, extra_accel: f64| {
            self.row(
                &t.q,
                &t.q_dot,
                t.motor_speed,
                t.motor_acceleration + extra_accel,
                t.moment,
            )
        };
        Ok(match r {
            // der(motor_angle) = motor_speed, also an output.
            vr::MOTOR_SPEED => self.unit(Self::SPEED),
            vr::MOTOR_ANGLE => self.unit(Self::ANGLE),
            // der(motor_speed) = θ̈ = hub_acceleration: the prescribed input.
            vr::DER_MOTOR_SPEED_ | vr::HUB_ACCELERATION => self.unit(self.accel()),
            vr::STRAIN => self.gauge_rows().0,
            vr::TIP_DEFLECTION => self.gauge_rows().1,
            vr::ACTUATOR_MOMENT => {
                let zeros = vec![0.0; self.n];
                self.row(&zeros, &zeros, 0.0, 0.0, 1.0)
            }
            vr::HUB_TORQUE => torque(&self.torque, 0.0),
            vr::MOTOR_TORQUE => torque(&self.torque, self.hub_inertia),
            _ => match (slot(r, VELOCITY), slot(r, ACCELERATION)) {
                // der(modal_displacement[k]) = modal_velocity[k].
                (Some(k), _) if active(k) => self.unit(self.q_dot(k)),
                (_, Some(k)) if active(k) => {
                    let m = &self.modes;
                    let mut q_dot = vec![0.0; self.n];
                    q_dot[k] = m.velocity[k];
                    let q: Vec<f64> = m.displacement.row(k).iter().copied().collect();
                    self.row(
                        &q,
                        &q_dot,
                        m.motor_speed[k],
                        m.motor_acceleration[k],
                        m.moment[k],
                    )
                }
                // An inactive slot's derivatives are 0 whatever the states and inputs.
                (Some(_), _) | (_, Some(_)) => vec![0.0; self.width()],
                _ => {
                    return refuse(format!(
                        "vUnknown_ref: {} is neither a state derivative nor an output, the \
                         unknowns of the Model Exchange Jacobians",
                        variables::describe(crate::VARIABLES, r)
                    ))
                }
            },
        })
    }
}

impl Plant {
    /// fmi2GetDirectionalDerivative: `out = J · seed` for the `unknowns` over the `knowns`
    /// at the time, states and inputs now (the glue has checked the mode, the references'
    /// types and the seeds).
    pub(crate) fn exchange_directional_derivative(
        &mut self,
        ctx: &Context,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Outcome {
        let n = self.active_modes(ctx);
        let (inputs, hub_inertia) = (self.inputs, self.params.hub_inertia);
        let correction = self.static_correction(ctx)?.cloned();
        let link = self.link(ctx)?;
        let lin = Linearization::new(
            link,
            n,
            inputs.motor_acceleration,
            inputs.actuator_voltage,
            hub_inertia,
            correction.as_ref(),
        );
        let mut direction = vec![0.0; lin.width()];
        for (&r, &s) in knowns.iter().zip(seed) {
            if let Some(i) = lin.column(r)? {
                direction[i] += s;
            }
        }
        for (slot, &r) in out.iter_mut().zip(unknowns) {
            let row = lin.unknown(r)?;
            *slot = row.iter().zip(&direction).map(|(a, b)| a * b).sum();
        }
        Ok(())
    }
}

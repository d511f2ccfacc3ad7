//! `NewmarkIntegrator`: the full-order equations integrated by Newmark's average-acceleration
//! rule, an independent check on the modal integrator (different coordinates, different scheme).

use nalgebra::{DMatrix, DVector};

use super::assembly::Beam;
use super::integrator::Excitation;

/// The full-order nodal equations and their state, advanced by [`NewmarkIntegrator::step`].
#[derive(Clone, Debug)]
pub struct NewmarkIntegrator {
    beam: Beam,
    damping: DMatrix<f64>,
    moment_shape: DVector<f64>,
    stiffening: bool,
    /// θ [rad].
    pub motor_angle: f64,
    /// θ̇ [rad/s].
    pub motor_speed: f64,
    /// δ: nodal displacements over the free DOFs.
    pub displacement: DVector<f64>,
    /// δ̇.
    pub velocity: DVector<f64>,
}

impl NewmarkIntegrator {
    /// At rest (δ = δ̇ = 0, θ = 0) with hub speed `motor_speed`; `moment_shape` is the actuator's
    /// unit moment pair, if there is one.
    pub fn new(
        beam: &Beam,
        stiffening: bool,
        moment_shape: Option<&DVector<f64>>,
        motor_speed: f64,
    ) -> Self {
        let n = beam.dof_count();
        NewmarkIntegrator {
            damping: beam.damping(),
            moment_shape: moment_shape.cloned().unwrap_or_else(|| DVector::zeros(n)),
            beam: beam.clone(),
            stiffening,
            motor_angle: 0.0,
            motor_speed,
            displacement: DVector::zeros(n),
            velocity: DVector::zeros(n),
        }
    }

    fn load(&self, accel: f64, moment: f64) -> DVector<f64> {
        &self.beam.rotation_load * (-accel) + &self.moment_shape * moment
    }

    /// The hub torque (docs/MODEL.md, section Hub torque) from the nodal state:
    /// (J + δᵀM̃δ) θ̈ + 2θ̇ δᵀM̃δ̇ + fᵀδ̈ + β fᵀδ̇, M̃ = M (− K_G with stiffening), δ̈ from the nodal
    /// equations' equilibrium under θ̈ = `motor_acceleration` and actuator moment `moment`.
    pub fn hub_torque(&self, motor_acceleration: f64, moment: f64) -> f64 {
        let m = &self.beam.mass;
        let k = self
            .beam
            .stiffness_at_speed(self.motor_speed, self.stiffening);
        let rhs = self.load(motor_acceleration, moment)
            - &self.damping * &self.velocity
            - &k * &self.displacement;
        let acc = m.clone().cholesky().expect("M is SPD").solve(&rhs);
        let mut reduced = m.clone();
        if self.stiffening {
            reduced -= &self.beam.geometric_stiffness;
        }
        let md = &reduced * &self.displacement;
        (self.beam.rigid_inertia + self.displacement.dot(&md)) * motor_acceleration
            + 2.0 * self.motor_speed * self.velocity.dot(&md)
            + self.beam.rotation_load.dot(&acc)
            + self.beam.mass_damping * self.beam.rotation_load.dot(&self.velocity)
    }

    /// The beam's angular momentum about the motor axis from the nodal state,
    /// θ̇ (J + δᵀM̃δ) + fᵀδ̇ (docs/MODEL.md, section Hub torque).
    pub fn angular_momentum(&self) -> f64 {
        let mut reduced = self.beam.mass.clone();
        if self.stiffening {
            reduced -= &self.beam.geometric_stiffness;
        }
        let d = &self.displacement;
        self.motor_speed * (self.beam.rigid_inertia + d.dot(&(&reduced * d)))
            + self.beam.rotation_load.dot(&self.velocity)
    }

    /// One step of h: equilibrium at the step's end, the excitation's values at its ends.
    pub fn step(&mut self, h: f64, exc: &Excitation) {
        let (a0, a1) = (exc.motor_acceleration, exc.motor_acceleration_rate);
        let m = &self.beam.mass;
        let c = &self.damping;
        // The acceleration at the step's start, from equilibrium under this step's excitation
        // (the excitation may jump between steps; δ̈ jumps with it).
        let k0 = self
            .beam
            .stiffness_at_speed(self.motor_speed, self.stiffening);
        let rhs0 = self.load(a0, exc.moment_start) - c * &self.velocity - &k0 * &self.displacement;
        let acc0 = m.clone().cholesky().expect("M is SPD").solve(&rhs0);
        let speed1 = self.motor_speed + a0 * h + 0.5 * a1 * h * h;
        let k1 = self.beam.stiffness_at_speed(speed1, self.stiffening);
        let (b, d) = (4.0 / (h * h), 2.0 / h);
        let effective = &k1 + c * d + m * b;
        let rhs = self.load(a0 + a1 * h, exc.moment_end)
            + m * (&self.displacement * b + &self.velocity * (4.0 / h) + &acc0)
            + c * (&self.displacement * d + &self.velocity);
        let x1 = effective
            .lu()
            .solve(&rhs)
            .expect("effective stiffness is regular");
        let acc1 = (&x1 - &self.displacement) * b - &self.velocity * (4.0 / h) - &acc0;
        self.velocity += (&acc0 + &acc1) * (0.5 * h);
        self.displacement = x1;
        self.motor_angle += self.motor_speed * h + 0.5 * a0 * h * h + a1 * h * h * h / 6.0;
        self.motor_speed = speed1;
    }
}

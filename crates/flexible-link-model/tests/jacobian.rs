//! The exact partials of the Model Exchange equations against central differences of the
//! functions they differentiate, a second method: `ModalIntegrator::jacobian` against
//! `modal_accelerations`, `hub::hub_torque_gradient` against `hub::hub_torque`, and
//! `PiezoPatch::moment_slope` against `moment`, at a spinning hub with geometric stiffening
//! and mass damping on. Every function is at most quadratic in any one argument (θ̇ enters as
//! θ̇², q in the torque as qᵀM̃q θ̈), so a central difference errs by rounding only and the
//! step can be large: 1e-2 of the argument's size.

use flexible_link_model::hub::{hub_torque, hub_torque_gradient};
use flexible_link_model::{FlexibleLink, LinkState, Parameters};

/// Modes kept (of the mesh's more).
const N: usize = 6;
const SPEED: f64 = 7.0;
const ACCEL: f64 = -3.0;
const MOMENT: f64 = 0.04;

fn link() -> FlexibleLink {
    let p = Parameters {
        geometric_stiffening: true,
        mass_damping: 2.0,
        ..Parameters::default()
    };
    FlexibleLink::new(&p).expect("the default beam")
}

/// A state with the first N modes moving (q of 1e-4, q̇ of 1e-2, mixed signs), the rest zero.
fn state(total: usize) -> LinkState {
    let mut q = vec![0.0; total];
    let mut q_dot = vec![0.0; total];
    for k in 0..N {
        q[k] = 1e-4 * (1.7 * k as f64 + 0.4).sin() / (k + 1) as f64;
        q_dot[k] = 1e-2 * (0.9 * k as f64 + 1.1).cos();
    }
    LinkState {
        motor_angle: 0.2,
        motor_speed: SPEED,
        q,
        q_dot,
    }
}

/// (a − b) relative to `size`, asserted below `tol`.
#[track_caller]
fn close(a: f64, b: f64, size: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol * size,
        "{what}: {a} against {b} ({:e} of {size})",
        (a - b).abs() / size
    );
}

#[test]
fn modal_jacobian_meets_central_differences_of_the_rates() {
    let link = link();
    let integ = link.integrator();
    let s = state(integ.mode_count());
    let rates = |q: &[f64], v: &[f64], speed: f64, accel: f64, moment: f64| {
        let mut out = vec![0.0; N];
        integ.modal_accelerations(q, v, speed, accel, moment, &mut out);
        out
    };
    let (q, v) = (&s.q[..N], &s.q_dot[..N]);
    let jac = integ.jacobian(q, SPEED);
    let base = rates(q, v, SPEED, ACCEL, MOMENT);
    // Each row's size: the rate's magnitude over a move of every argument by its scale.
    let size: Vec<f64> = (0..N)
        .map(|i| {
            base[i].abs()
                + (0..N)
                    .map(|j| (jac.displacement[(i, j)] * 1e-4).abs())
                    .sum::<f64>()
        })
        .collect();
    let central = |shift: &dyn Fn(f64) -> Vec<f64>, h: f64| -> Vec<f64> {
        let (up, down) = (shift(h), shift(-h));
        (0..N).map(|i| (up[i] - down[i]) / (2.0 * h)).collect()
    };
    for j in 0..N {
        let h = 1e-6;
        let dq = central(
            &|d| {
                let mut y = q.to_vec();
                y[j] += d;
                rates(&y, v, SPEED, ACCEL, MOMENT)
            },
            h,
        );
        let dv = central(
            &|d| {
                let mut y = v.to_vec();
                y[j] += d;
                rates(q, &y, SPEED, ACCEL, MOMENT)
            },
            1e-4,
        );
        for i in 0..N {
            close(
                jac.displacement[(i, j)] * h,
                dq[i] * h,
                size[i],
                1e-12,
                "∂q̈/∂q",
            );
            let expected = if i == j { jac.velocity[i] } else { 0.0 };
            close(expected * 1e-4, dv[i] * 1e-4, size[i], 1e-12, "∂q̈/∂q̇");
        }
    }
    let ds = central(&|d| rates(q, v, SPEED + d, ACCEL, MOMENT), 0.07);
    let da = central(&|d| rates(q, v, SPEED, ACCEL + d, MOMENT), 0.03);
    let dm = central(&|d| rates(q, v, SPEED, ACCEL, MOMENT + d), 4e-4);
    for i in 0..N {
        close(jac.motor_speed[i], ds[i], size[i], 1e-11, "∂q̈/∂θ̇");
        close(jac.motor_acceleration[i], da[i], size[i], 1e-11, "∂q̈/∂θ̈");
        close(jac.moment[i], dm[i], size[i] / MOMENT, 1e-11, "∂q̈/∂M");
    }
    // With stiffening the modes couple: the off-diagonal partials are not zero.
    assert!(jac.displacement[(0, 1)] != 0.0, "{}", jac.displacement);
}

#[test]
fn hub_torque_gradient_meets_central_differences_of_the_torque() {
    let link = link();
    let (beam, integ) = (link.beam(), link.integrator());
    let s = state(integ.mode_count());
    let torque = |s: &LinkState, accel: f64, moment: f64| hub_torque(beam, integ, s, accel, moment);
    let g = hub_torque_gradient(beam, integ, &s, ACCEL, N);
    let tau = torque(&s, ACCEL, MOMENT).abs();
    let shifted = |edit: &dyn Fn(&mut LinkState, f64), h: f64| {
        let at = |d: f64| {
            let mut y = s.clone();
            edit(&mut y, d);
            torque(&y, ACCEL, MOMENT)
        };
        (at(h) - at(-h)) / (2.0 * h)
    };
    for j in 0..N {
        let (hq, hv) = (1e-2 * s.q[j].abs(), 1e-2 * s.q_dot[j].abs());
        let dq = shifted(&|y, d| y.q[j] += d, hq);
        let dv = shifted(&|y, d| y.q_dot[j] += d, hv);
        close(g.q[j] * hq, dq * hq, tau, 1e-12, "∂τ/∂q");
        close(g.q_dot[j] * hv, dv * hv, tau, 1e-12, "∂τ/∂q̇");
    }
    let ds = shifted(&|y, d| y.motor_speed += d, 0.07);
    close(g.motor_speed * 0.07, ds * 0.07, tau, 1e-12, "∂τ/∂θ̇");
    let da = (torque(&s, ACCEL + 0.03, MOMENT) - torque(&s, ACCEL - 0.03, MOMENT)) / 0.06;
    // J − fᵀf nearly cancels over all the mesh's modes (fᵀM⁻¹f = J for the rigid rotation,
    // which the elements interpolate exactly): compare on the torque's scale.
    close(g.motor_acceleration * 0.03, da * 0.03, tau, 1e-12, "∂τ/∂θ̈");
    let dm = (torque(&s, ACCEL, MOMENT + 4e-4) - torque(&s, ACCEL, MOMENT - 4e-4)) / 8e-4;
    close(g.moment * MOMENT, dm * MOMENT, tau, 1e-10, "∂τ/∂M");
    // The angle does not enter.
    assert_eq!(shifted(&|y, d| y.motor_angle += d, 0.1), 0.0);
}

#[test]
fn the_drivers_slope_is_d1_on_its_range_and_0_beyond() {
    let link = link();
    let p = Parameters::default();
    let moment = |e: f64| link.actuator_moment(e);
    for e in [-149.0, -20.0, 0.0, 75.0, 149.0] {
        let fd = (moment(e + 0.5) - moment(e - 0.5)) / 1.0;
        close(
            link.actuator_moment_slope(e),
            fd,
            p.piezo_constant,
            1e-12,
            "inside",
        );
    }
    for e in [-400.0, -150.5, 151.0, 1e6] {
        assert_eq!(link.actuator_moment_slope(e), 0.0, "{e} V");
        assert_eq!(moment(e + 0.25), moment(e - 0.25), "{e} V");
    }
    // At a limit, the slope from inside the range.
    for e in [p.voltage_min, p.voltage_max] {
        let inside = if e > 0.0 { e - 1.0 } else { e + 1.0 };
        let fd = (moment(e) - moment(inside)) / (e - inside);
        close(
            link.actuator_moment_slope(e),
            fd,
            p.piezo_constant,
            1e-12,
            "limit",
        );
    }
    // A driver whose range is one voltage applies it whatever is asked: slope 0.
    let fixed = Parameters {
        voltage_min: 20.0,
        voltage_max: 20.0,
        ..Parameters::default()
    };
    let link = FlexibleLink::new(&fixed).expect("a fixed-voltage driver");
    assert_eq!(link.actuator_moment_slope(20.0), 0.0);
}

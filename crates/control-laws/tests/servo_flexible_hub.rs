//! The servo on the plant's torque-driven hub (the physics crate's `FlexibleLink` in torque
//! mode, Table I's Model II): its design check against simulation of the sampled loop. On a
//! bare hub the link's elastic part lags behind the hub between samples, so the loop meets
//! far less inertia than the J its gains are made for; the check must see the inertia at the
//! sampling rate, J_N (`FreeHub::sampled_inertia`), to refuse the loops that limit-cycle.

use control_laws::{Servo, ServoParameters};
use flexible_link_model::{FlexibleLink, HubDrive, Inputs, Parameters};
use std::f64::consts::PI;

const PERIOD: f64 = 1e-3;

fn plant(hub_inertia: f64) -> FlexibleLink {
    FlexibleLink::new(&Parameters {
        hub_drive: HubDrive::Torque,
        hub_inertia,
        ..Parameters::model_ii()
    })
    .unwrap()
}

/// The servo's parameters for the plant's hub: J the rigid body, J_N as the plant computes it
/// (0: the rigid J).
fn design(link: &FlexibleLink, bandwidth: f64, with_j_n: bool) -> ServoParameters {
    let hub = link.parameters().hub_inertia;
    ServoParameters {
        inertia: link.link_inertia() + hub,
        bandwidth,
        high_frequency_inertia: if with_j_n {
            link.free_hub().unwrap().sampled_inertia(PERIOD)
        } else {
            0.0
        },
        // High enough that saturation does not hold a growing loop back.
        torque_limit: 1e3,
        ..ServoParameters::default()
    }
}

/// Peak |torque| over each quarter of 2 s of the loop, holding θ_r = 0 after a 1 µrad
/// offset; None when the link left the linear model's range (a loop that grew unbounded).
/// The law is the servo's, τ = −Kp·θ − Kd·θ̇ sampled and held, written out here so that a
/// design the check refuses runs too.
fn torque_peaks(hub_inertia: f64, p: &ServoParameters) -> Option<[f64; 4]> {
    let mut link = plant(hub_inertia);
    let (kp, kd) = (p.proportional_gain(), p.derivative_gain());
    let mut start = link.state().clone();
    start.motor_angle = 1e-6;
    link.set_state(start).unwrap();
    let steps = (2.0 / PERIOD) as usize;
    let mut peaks = [0.0_f64; 4];
    for k in 0..steps {
        let s = link.state();
        let torque =
            (-kp * s.motor_angle - kd * s.motor_speed).clamp(-p.torque_limit, p.torque_limit);
        let inputs = Inputs {
            drive_torque: torque,
            ..Inputs::default()
        };
        link.advance(PERIOD, &inputs).ok()?;
        peaks[4 * k / steps] = peaks[4 * k / steps].max(torque.abs());
    }
    Some(peaks)
}

/// Whether the loop settles: its torque's peak shrinks from the third half second to the
/// fourth.
fn settles(hub_inertia: f64, p: &ServoParameters) -> bool {
    torque_peaks(hub_inertia, p).is_some_and(|q| q[3] < q[2])
}

/// On a bare hub and on a 0.05 kg·m² rotor, over bandwidths from 2 Hz to just either side of
/// the bound the check computes with J_N: the check accepts exactly the loops that settle in
/// simulation. Without J_N (the rigid J) it accepts every one of them up to 227 Hz, the bare
/// hub's from 6.2 Hz on included, which grow; with the instantaneous inertia J − fᵀM⁻¹f in
/// J_N's place it would refuse loops from 0.04 Hz, the 2 Hz one that settles included.
#[test]
fn the_check_with_the_sampled_inertia_accepts_exactly_the_loops_that_settle() {
    for hub_inertia in [0.0, 0.05] {
        let link = plant(hub_inertia);
        let j_n = link.free_hub().unwrap().sampled_inertia(PERIOD);
        let j = link.link_inertia() + hub_inertia;
        let instantaneous = link.effective_inertia() + hub_inertia;
        assert!(
            instantaneous < j_n && j_n < j,
            "{instantaneous} < {j_n} < {j}"
        );
        let zeta = ServoParameters::default().damping_ratio;
        let bound = j_n / j / zeta / (2.0 * PI * PERIOD);
        eprintln!(
            "hub {hub_inertia}: J = {j:e}, J_N = {j_n:e}, J − fᵀM⁻¹f = {instantaneous:e}: \
             bound {bound:.3} Hz"
        );
        let bandwidths = [2.0, 5.0, 0.97 * bound, 1.03 * bound];
        for f in bandwidths {
            let stable = settles(hub_inertia, &design(&link, f, true));
            let accepted = Servo::new(&design(&link, f, true)).is_ok();
            eprintln!("  {f:.3} Hz: settles {stable}, accepted {accepted}");
            assert_eq!(accepted, stable, "hub {hub_inertia}, {f} Hz");
            let by_instantaneous = ServoParameters {
                high_frequency_inertia: instantaneous,
                ..design(&link, f, true)
            };
            if f == 2.0 && hub_inertia == 0.0 {
                assert!(stable && Servo::new(&by_instantaneous).is_err());
            }
        }
        if hub_inertia == 0.0 {
            let f = 1.03 * bound;
            assert!(Servo::new(&design(&link, f, false)).is_ok());
            assert!(!settles(hub_inertia, &design(&link, f, false)));
        }
    }
}

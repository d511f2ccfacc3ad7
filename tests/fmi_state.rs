//! The plant's FMU state: a rollback restores the tuned parameters too. Round trips, refused
//! bytes and handles are the conformance suite's, for every FMU (crates/fmi2-conformance).

use flexible_link_piezo::*;
use testkit::*;

const H: f64 = 1e-3;
/// Steps n..n+count with a varying input, returning the outputs' bits after every step.
fn run(f: &Fmu, n0: usize, count: usize) -> Vec<u64> {
    let mut bits = Vec::new();
    for n in n0..n0 + count {
        let t = n as f64 * H;
        assert_eq!(f.set_real(vr::MOTOR_ACCELERATION, (20.0 * t).sin()), OK);
        assert_eq!(f.set_real(vr::ACTUATOR_VOLTAGE, 50.0 * (7.0 * t).cos()), OK);
        assert_eq!(f.step(t, H), OK, "{:?}", f.messages());
        bits.extend(OUTPUTS.iter().map(|&r| f.get_real(r).to_bits()));
    }
    bits
}

#[test]
fn rollback_restores_tuned_parameters_after_a_refused_step() {
    let f = Fmu::initialized();
    run(&f, 0, 10);
    let s = f.get_state();
    let expected = run(&f, 10, 50);
    assert_eq!(f.set_state(s), OK);
    assert_eq!(f.set_real(vr::PIEZO_CONSTANT, 5e-3), OK);
    f.expect_error(f.step(0.5, H), &["currentCommunicationPoint"]);
    assert_eq!(f.set_state(s), OK);
    assert_eq!(f.get_real(vr::PIEZO_CONSTANT), 1e-3);
    assert_eq!(run(&f, 10, 50), expected);
    f.free_state(s);
}

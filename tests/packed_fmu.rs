//! Uses the packed `target/fmu/FlexibleLinkPiezo.fmu` as an FMI master would: unzips it, loads
//! `binaries/linux64/FlexibleLinkPiezo.so` with libloading, instantiates it with the GUID of the
//! packed `modelDescription.xml`, and runs a closed-loop 90° move of the motor.
//!
//! The FMU is (re)built first with `cargo run --release -p fmu -- build`, so the test never runs
//! a stale archive; set `FLEXIBLE_LINK_PIEZO_FMU` to test a given `.fmu` instead.

// The demo's master (`cargo fmu demo`), so the test and the demo drive the FMU with one piece
// of code.
#[path = "../fmu/src/demo/master.rs"]
mod master;

use flexible_link_piezo::model::motion::CycloidalMove;
use master::{Fmu, Value};
use std::ffi::CStr;
use testkit::packed::{packed_fmu, workspace_dir};

const KP: f64 = 600.0; // N·m per unit strain (the paper's gain)
const D1: f64 = 1e-3; // N·m/V, the FMU's default piezo_constant
const H: f64 = 1e-3; // 1 kHz
const MOVE_TIME: f64 = 0.5; // s
const THETA_F: f64 = std::f64::consts::FRAC_PI_2;
const SIM_TIME: f64 = 1.0; // the move, then as long again of free vibration

/// The cycloidal move: it takes the motor from rest through θf back to rest.
const MOVE: CycloidalMove = CycloidalMove {
    angle: THETA_F,
    duration: MOVE_TIME,
};

/// What one run of the 90° move gives.
struct Run {
    peak_abs_strain: f64,
    final_angle: f64,
    final_speed: f64,
    peak_abs_voltage: f64,
    /// Peak |strain| of the free vibration, from 0.1 s after the move to the end.
    residual_abs_strain: f64,
}

/// The move at 1 kHz; with `kp` > 0, P control E = (Kp/d1)·strain from the last sample.
fn run_move(fmu: &Fmu, kp: f64) -> Run {
    let inst = fmu
        .start("packed", &[("model", Value::Integer(2))], SIM_TIME)
        .unwrap_or_else(|e| panic!("the packed FMU does not start: {e}"));
    let vr = |n: &str| fmu.description.vr(n).unwrap();
    let [acc, volt, strain] = ["motor_acceleration", "actuator_voltage", "strain"].map(vr);
    let steps = (SIM_TIME / H).round() as usize;
    let mut run = Run {
        peak_abs_strain: 0.0,
        final_angle: f64::NAN,
        final_speed: f64::NAN,
        peak_abs_voltage: 0.0,
        residual_abs_strain: 0.0,
    };
    let mut eps = inst.get_real(strain).unwrap();
    for n in 0..steps {
        let t = n as f64 * H; // never accumulated
                              // The acceleration at the middle of the step, held over it.
        inst.set_real(acc, MOVE.acceleration(t + 0.5 * H)).unwrap();
        let e = kp / D1 * eps;
        inst.set_real(volt, e).unwrap();
        run.peak_abs_voltage = run.peak_abs_voltage.max(e.abs());
        inst.do_step(t, H).unwrap();
        eps = inst.get_real(strain).unwrap();
        assert!(eps.is_finite(), "strain not finite at t = {}", t + H);
        run.peak_abs_strain = run.peak_abs_strain.max(eps.abs());
        if t + H >= MOVE_TIME + 0.1 {
            run.residual_abs_strain = run.residual_abs_strain.max(eps.abs());
        }
    }
    run.final_angle = inst.real("motor_angle").unwrap();
    run.final_speed = inst.real("motor_speed").unwrap();
    inst.terminate().unwrap();
    run
}

#[test]
fn packed_fmu_has_the_fmi_layout_and_the_repository_description() {
    let fmu = Fmu::unpack(packed_fmu(), "packed-layout").unwrap();
    for entry in [
        "modelDescription.xml",
        "binaries/linux64/FlexibleLinkPiezo.so",
        "documentation/index.html",
    ] {
        assert!(fmu.dir.join(entry).is_file(), "the FMU lacks {entry}");
    }
    let packed = std::fs::read(fmu.dir.join("modelDescription.xml")).unwrap();
    let repo = std::fs::read(workspace_dir().join("modelDescription.xml")).unwrap();
    assert!(
        packed == repo,
        "the packed modelDescription.xml is not the repository's"
    );
    assert_eq!(fmu.description.model_identifier, "FlexibleLinkPiezo");
    let html = std::fs::read_to_string(fmu.dir.join("documentation/index.html")).unwrap();
    assert!(!fmu.description.variables.is_empty());
    for (name, _, _) in &fmu.description.variables {
        assert!(
            html.contains(&format!("<code>{name}</code>")),
            "documentation/index.html does not list {name}"
        );
    }
}

#[test]
fn packed_fmu_closed_loop_90_degree_move_lowers_the_peak_strain() {
    let fmu = Fmu::unpack(packed_fmu(), "packed-loop").unwrap();
    let version = unsafe { CStr::from_ptr((fmu.api.get_version)()) };
    assert_eq!(version.to_str().unwrap(), "2.0");
    let platform = unsafe { CStr::from_ptr((fmu.api.get_types_platform)()) };
    assert_eq!(platform.to_str().unwrap(), "default");

    let open = run_move(&fmu, 0.0);
    let closed = run_move(&fmu, KP);
    eprintln!(
        "peak |strain|: uncontrolled {:.1} µε, P control Kp = {KP} N·m {:.1} µε (peak |E| requested {:.0} V); \
         residual vibration: {:.2} µε vs {:.2} µε",
        open.peak_abs_strain * 1e6,
        closed.peak_abs_strain * 1e6,
        closed.peak_abs_voltage,
        open.residual_abs_strain * 1e6,
        closed.residual_abs_strain * 1e6,
    );
    // The move does bend the link: a peak the gauge can see (the paper's is hundreds of µε).
    assert!(
        open.peak_abs_strain > 1e-5,
        "uncontrolled peak |strain| {} is implausibly small",
        open.peak_abs_strain
    );
    assert!(
        closed.peak_abs_strain < open.peak_abs_strain,
        "P control did not lower the peak |strain|: {} vs {}",
        closed.peak_abs_strain,
        open.peak_abs_strain
    );
    // After the move the controller damps the free vibration (here by far more than half).
    assert!(
        closed.residual_abs_strain < 0.5 * open.residual_abs_strain,
        "P control did not damp the residual vibration: {} vs {}",
        closed.residual_abs_strain,
        open.residual_abs_strain
    );
    for (what, run) in [("uncontrolled", &open), ("controlled", &closed)] {
        assert!(
            // Holding the mid-step acceleration over each 1 ms step moves the end by ~1e-5 rad.
            (run.final_angle - THETA_F).abs() < 1e-4,
            "{what}: motor_angle ends at {} rad, not π/2",
            run.final_angle
        );
        assert!(
            run.final_speed.abs() < 1e-6,
            "{what}: motor_speed ends at {} rad/s, not 0",
            run.final_speed
        );
    }
}

#[test]
fn packed_fmu_refuses_a_wrong_guid_and_says_why() {
    let fmu = Fmu::unpack(packed_fmu(), "packed-guid").unwrap();
    let refused = fmu
        .instantiate_with_guid("packed", "{00000000-0000-0000-0000-000000000000}")
        .err();
    let log = refused.expect("fmi2Instantiate accepted a wrong GUID");
    assert!(
        log.to_lowercase().contains("guid"),
        "no log line about the GUID: {log}"
    );
}

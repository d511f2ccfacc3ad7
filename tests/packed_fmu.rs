//! Uses the packed `target/fmu/FlexibleLinkPiezo.fmu` as an FMI master would, through the `fmi`
//! crate's importer (it unzips the archive, reads the packed `modelDescription.xml`, loads
//! `binaries/linux64/FlexibleLinkPiezo.so` and instantiates it with the packed GUID), and runs a
//! closed-loop 90° move of the motor.
//!
//! The FMU is (re)built first with `cargo run --release -p fmu -- build`, so the test never runs
//! a stale archive; set `FLEXIBLE_LINK_PIEZO_FMU` to test a given `.fmu` instead.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::traits::FmiImport;
use motion_laws::{Profile, Shape};
use std::io::{Read, Write};
use std::sync::Mutex;
use testkit::packed::{packed_fmu, workspace_dir};

const KP: f64 = 600.0; // N·m per unit strain (the paper's gain)
const D1: f64 = 1e-3; // N·m/V, the FMU's default piezo_constant
const H: f64 = 1e-3; // 1 kHz
const MOVE_TIME: f64 = 0.5; // s
const THETA_F: f64 = std::f64::consts::FRAC_PI_2;
const SIM_TIME: f64 = 1.0; // the move, then as long again of free vibration

/// The cycloidal move: it takes the motor from rest through θf back to rest (the motion crate's).
fn cycloidal_move() -> Profile {
    Profile::new(Shape::Cycloidal, THETA_F, MOVE_TIME, 0.0).expect("a valid move")
}

/// What one run of the 90° move gives.
struct Run {
    peak_abs_strain: f64,
    final_angle: f64,
    final_speed: f64,
    peak_abs_voltage: f64,
    /// Peak |strain| of the free vibration, from 0.1 s after the move to the end.
    residual_abs_strain: f64,
}

fn open(fmu: &std::path::Path) -> Fmi2Import {
    fmi::import::from_path(fmu).unwrap_or_else(|e| panic!("cannot open {}: {e}", fmu.display()))
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .model_variable_by_name(name)
        .unwrap_or_else(|e| panic!("{name}: {e}"))
        .value_reference
}

fn get_real(inst: &mut InstanceCS, vr: u32) -> f64 {
    let mut v = [f64::NAN];
    inst.get_real(&[vr], &mut v).expect("fmi2GetReal");
    v[0]
}

/// The move at 1 kHz; with `kp` > 0, P control E = (Kp/d1)·strain from the last sample.
fn run_move(import: &Fmi2Import, kp: f64) -> Run {
    let mut inst = import
        .instantiate_cs("packed", false, false)
        .unwrap_or_else(|e| panic!("the packed FMU does not instantiate: {e}"));
    inst.setup_experiment(None, 0.0, Some(SIM_TIME))
        .expect("fmi2SetupExperiment");
    inst.set_integer(&[vr(import, "model")], &[2])
        .expect("fmi2SetInteger(model)");
    inst.enter_initialization_mode()
        .expect("fmi2EnterInitializationMode");
    inst.exit_initialization_mode()
        .expect("fmi2ExitInitializationMode");
    let [acc, volt, strain, angle, speed] = [
        "motor_acceleration",
        "actuator_voltage",
        "strain",
        "motor_angle",
        "motor_speed",
    ]
    .map(|n| vr(import, n));
    let steps = (SIM_TIME / H).round() as usize;
    let mut run = Run {
        peak_abs_strain: 0.0,
        final_angle: f64::NAN,
        final_speed: f64::NAN,
        peak_abs_voltage: 0.0,
        residual_abs_strain: 0.0,
    };
    let mut eps = get_real(&mut inst, strain);
    let mv = cycloidal_move();
    for n in 0..steps {
        let t = n as f64 * H; // never accumulated
                              // The acceleration at the middle of the step, held over it.
        inst.set_real(&[acc], &[mv.acceleration_at(t + 0.5 * H)])
            .expect("fmi2SetReal");
        let e = kp / D1 * eps;
        inst.set_real(&[volt], &[e]).expect("fmi2SetReal");
        run.peak_abs_voltage = run.peak_abs_voltage.max(e.abs());
        inst.do_step(t, H, true).expect("fmi2DoStep");
        eps = get_real(&mut inst, strain);
        assert!(eps.is_finite(), "strain not finite at t = {}", t + H);
        run.peak_abs_strain = run.peak_abs_strain.max(eps.abs());
        if t + H >= MOVE_TIME + 0.1 {
            run.residual_abs_strain = run.residual_abs_strain.max(eps.abs());
        }
    }
    run.final_angle = get_real(&mut inst, angle);
    run.final_speed = get_real(&mut inst, speed);
    Common::terminate(&mut inst).expect("fmi2Terminate");
    run
}

#[test]
fn packed_fmu_has_the_fmi_layout_and_the_repository_description() {
    let import = open(packed_fmu());
    let dir = import.archive_path();
    for entry in [
        "modelDescription.xml",
        "binaries/linux64/FlexibleLinkPiezo.so",
        "documentation/index.html",
    ] {
        assert!(dir.join(entry).is_file(), "the FMU lacks {entry}");
    }
    let packed = std::fs::read(dir.join("modelDescription.xml")).unwrap();
    let repo = std::fs::read(workspace_dir().join("modelDescription.xml")).unwrap();
    assert!(
        packed == repo,
        "the packed modelDescription.xml is not the repository's"
    );
    let md = import.model_description();
    let cs = md.co_simulation.as_ref().expect("a CoSimulation element");
    assert_eq!(cs.model_identifier, "FlexibleLinkPiezo");
    let html = std::fs::read_to_string(dir.join("documentation/index.html")).unwrap();
    let names: Vec<&str> = md.get_model_variables().map(|v| v.name.as_str()).collect();
    assert!(!names.is_empty());
    for name in names {
        assert!(
            html.contains(&format!("<code>{name}</code>")),
            "documentation/index.html does not list {name}"
        );
    }
}

#[test]
fn packed_fmu_closed_loop_90_degree_move_lowers_the_peak_strain() {
    let import = open(packed_fmu());
    {
        let inst = import
            .instantiate_cs("packed_version", false, false)
            .unwrap();
        assert_eq!(inst.get_version(), "2.0");
        assert_eq!(inst.get_types_platform(), "default");
    }

    let open = run_move(&import, 0.0);
    let closed = run_move(&import, KP);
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

/// The FMU's log lines, as fmi-sys's logger shim hands them to the `log` crate.
static FMU_LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

struct CollectLog;

impl log::Log for CollectLog {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        FMU_LOG.lock().unwrap().push(format!("{}", record.args()));
    }
    fn flush(&self) {}
}

/// The packed FMU again with the GUID in its description replaced.
fn repacked_with_guid(fmu: &std::path::Path, guid: &str) -> std::path::PathBuf {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let out = std::env::temp_dir().join(format!("packed-guid-{}.fmu", std::process::id()));
    let mut w = zip::ZipWriter::new(std::fs::File::create(&out).unwrap());
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).unwrap();
        let name = entry.name().unwrap().to_string();
        if entry.is_dir() {
            continue;
        }
        let mut data = Vec::new();
        entry.read_to_end(&mut data).unwrap();
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(data).unwrap();
            let packed_guid = open(fmu).model_description().guid.clone();
            assert!(xml.contains(&packed_guid));
            data = xml.replacen(&packed_guid, guid, 1).into_bytes();
        }
        w.start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        w.write_all(&data).unwrap();
    }
    w.finish().unwrap();
    out
}

#[test]
fn packed_fmu_refuses_a_wrong_guid_and_says_why() {
    let _ = log::set_logger(&CollectLog);
    log::set_max_level(log::LevelFilter::Trace);
    let wrong = repacked_with_guid(packed_fmu(), "{00000000-0000-0000-0000-000000000000}");
    let import = open(&wrong);
    let refused = import.instantiate_cs("packed_guid", false, false);
    let _ = std::fs::remove_file(&wrong);
    assert!(refused.is_err(), "fmi2Instantiate accepted a wrong GUID");
    let log = FMU_LOG.lock().unwrap().join("; ");
    assert!(
        log.to_lowercase().contains("guid"),
        "no log line about the GUID: {log}"
    );
}

//! The value-reference table generated from modelDescription.xml maps both ways: every
//! variable of the description is handled by the get/set code with its declared type, and no
//! other value reference is. (The code names VRs only through the generated constants, so a
//! VR in the code that is not in the XML does not compile.)

use flexible_link_piezo::*;
use testkit::*;

fn get(f: &Fmu, ty: Type, r: u32) -> (i32, Start) {
    unsafe {
        match ty {
            Type::Real => {
                let mut x = 0.0;
                (fmi2GetReal(f.c, &r, 1, &mut x) as i32, Start::Real(x))
            }
            Type::Integer => {
                let mut x = 0;
                (fmi2GetInteger(f.c, &r, 1, &mut x) as i32, Start::Integer(x))
            }
            Type::Boolean => {
                let mut x = 0;
                (
                    fmi2GetBoolean(f.c, &r, 1, &mut x) as i32,
                    Start::Boolean(x != 0),
                )
            }
        }
    }
}

#[test]
fn the_table_is_the_description() {
    // Facts of the XML as the brief states them, checked against the generated table.
    // 49 of Co-Simulation, me_modes and me_static_correction, and Model Exchange's 133
    // locals (der(motor_speed) and 44 slots each of q, q' and q'', every mode of the default
    // mesh).
    assert_eq!(VARIABLES.len(), 184);
    let find = |name: &str| VARIABLES.iter().find(|v| v.name == name).unwrap();
    assert_eq!(find("strain").causality, Causality::Output);
    assert_eq!(find("motor_acceleration").causality, Causality::Input);
    assert_eq!(find("link_thickness").variability, Variability::Tunable);
    assert_eq!(find("link_length").variability, Variability::Fixed);
    assert_eq!(
        find("natural_frequency[5]").causality,
        Causality::CalculatedParameter
    );
    assert_eq!(find("model").start, Start::Integer(2));
    assert_eq!(find("gauge_element").start, Start::Integer(1));
    assert_eq!(find("actuator_stiffness").start, Start::Boolean(true));
    assert_eq!(find("clamp_youngs_modulus").start, Start::Real(7.0e13));
    assert_eq!(
        find("link_thickness").start,
        Start::Real((12.0f64 * 2.75e-12 / 1.95e-5).sqrt())
    );
    assert_eq!(vr::NATURAL_FREQUENCY_3, find("natural_frequency[3]").vr);
    assert_eq!(find("hub_torque").causality, Causality::Output);
    assert_eq!(find("motor_torque").causality, Causality::Output);
    assert_eq!(find("hub_inertia").start, Start::Real(0.0));
    assert_eq!(find("drive_torque").causality, Causality::Input);
    assert_eq!(find("hub_drive").start, Start::Integer(1));
    assert_eq!(
        find("link_inertia").causality,
        Causality::CalculatedParameter
    );
    assert_eq!(find("me_modes").start, Start::Integer(10));
    assert_eq!(find("me_modes").vr, 210);
    assert_eq!(find("me_static_correction").vr, 302);
    assert_eq!(find("me_static_correction").start, Start::Boolean(false));
    assert_eq!(find("me_static_correction").variability, Variability::Fixed);
    assert_eq!(find("modal_velocity[44]").causality, Causality::Local);
    assert_eq!(find("modal_displacement[44]").vr, 1044);
    assert_eq!(find("modal_velocity[44]").vr, 1144);
    assert_eq!(find("der(modal_velocity[44])").vr, 1244);
    assert_eq!(DESCRIPTION.continuous_states, 90);
}

#[test]
fn every_variable_is_handled_and_parameters_start_as_declared() {
    let f = Fmu::new();
    // Every parameter and input can be set before initialisation (to its own start value).
    for v in VARIABLES {
        let settable = matches!(v.causality, Causality::Parameter | Causality::Input);
        let status = unsafe {
            match v.start {
                Start::Real(x) => fmi2SetReal(f.c, &v.vr, 1, &x),
                Start::Integer(x) => fmi2SetInteger(f.c, &v.vr, 1, &x),
                Start::Boolean(x) => fmi2SetBoolean(f.c, &v.vr, 1, &(x as i32)),
                Start::None => {
                    assert!(!settable, "{} must have a start", v.name);
                    continue;
                }
            }
        };
        assert_eq!(status == OK, settable, "{}: {:?}", v.name, f.messages());
    }
    f.clear();
    f.init();
    for v in VARIABLES {
        let (status, value) = get(&f, v.ty, v.vr);
        assert_eq!(status, OK as i32, "{}: {:?}", v.name, f.messages());
        if v.causality == Causality::Parameter {
            // The model's defaults (params.rs) are the XML's start values.
            assert_eq!(value, v.start, "{}", v.name);
        }
        if v.causality == Causality::CalculatedParameter {
            let Start::Real(x) = value else {
                unreachable!()
            };
            assert!(x > 0.0, "{} = {x}", v.name);
        }
    }
}

#[test]
fn no_other_value_reference_is_handled() {
    let f = Fmu::initialized();
    for ty in [Type::Real, Type::Integer, Type::Boolean] {
        for r in (0..=1000).chain([u32::MAX]) {
            let declared = VARIABLES.iter().any(|v| v.vr == r && v.ty == ty);
            let (status, _) = get(&f, ty, r);
            assert_eq!(status == OK as i32, declared, "{ty:?} vr {r}");
        }
    }
}

/// The description's bound on `mesh_refinement` is the library's: a master that respects the
/// XML can use every refinement the model builds, and none that it refuses.
#[test]
fn mesh_refinement_bounds_match_the_library() {
    let v = VARIABLES
        .iter()
        .find(|v| v.name == "mesh_refinement")
        .expect("mesh_refinement is declared");
    assert_eq!(v.min, Some(1.0));
    assert_eq!(
        v.max,
        Some(flexible_link_piezo::model::params::MAX_MESH_REFINEMENT as f64)
    );
}

//! Access to variables: unknown value references, the wrong type, NULL arrays, and which
//! variables may be set once initialisation is over.

use std::ptr::{null, null_mut};

use crate::master::OK;
use crate::subject::{real_start, Subject};

/// Unknown value references and variables read through the wrong type are refused, naming
/// the reference or the variable and both types.
pub fn unknown_vrs_and_wrong_types(s: &Subject) {
    let api = s.api;
    let f = s.initialized("types");
    let unknown = s.unknown_vr();
    let words = format!("unknown value reference {unknown}");
    let (st, _) = f.try_get_real(unknown);
    f.expect_error(st, &[&words]);
    f.expect_error(f.set_real(unknown, 1.0), &[&words]);
    f.expect_error(f.set_integer(unknown, 1), &[&words]);
    f.expect_error(f.set_boolean(unknown, true), &[&words]);

    let real = s
        .description
        .variables
        .iter()
        .find(|v| v.type_name == "Real")
        .expect("a Real variable");
    let mut b = 0;
    // SAFETY: one-element arrays.
    let st = unsafe { fmi!(api.fmi2GetBoolean)(f.c, &real.value_reference, 1, &mut b) };
    f.expect_error(st, &[&real.name, "Real", "Boolean"]);
    let mut p = null();
    // SAFETY: as above.
    let st = unsafe { fmi!(api.fmi2GetString)(f.c, &real.value_reference, 1, &mut p) };
    f.expect_error(st, &[&real.name, "not a String"]);
    // Every variable of another type, read as a Real.
    for v in s
        .description
        .variables
        .iter()
        .filter(|v| v.type_name != "Real")
    {
        let (st, _) = f.try_get_real(v.value_reference);
        f.expect_error(st, &[&v.name, &v.type_name]);
    }
}

/// NULL value-reference or value arrays with elements are refused naming the array; with no
/// elements they are a valid empty call.
pub fn null_arrays(s: &Subject) {
    let api = s.api;
    let f = s.initialized("nulls");
    let out = s.real_outputs()[0];
    let mut x = 0.0;
    // SAFETY: the FMU must check the arrays before reading them.
    unsafe {
        f.expect_error(
            fmi!(api.fmi2GetReal)(f.c, null(), 1, &mut x),
            &["vr[]", "NULL"],
        );
        f.expect_error(
            fmi!(api.fmi2GetReal)(f.c, &out, 1, null_mut()),
            &["value[]", "NULL"],
        );
        let mut i = 0;
        f.expect_error(
            fmi!(api.fmi2GetInteger)(f.c, null(), 1, &mut i),
            &["vr[]", "NULL"],
        );
        if let Some(inp) = s.real_inputs().first() {
            let r = inp.value_reference;
            f.expect_error(
                fmi!(api.fmi2SetReal)(f.c, &r, 2, null()),
                &["value[]", "NULL", "2"],
            );
            f.expect_error(
                fmi!(api.fmi2SetRealInputDerivatives)(f.c, &r, 1, null(), &x),
                &["order[]", "NULL"],
            );
        }
        assert_eq!(fmi!(api.fmi2GetReal)(f.c, null(), 0, null_mut()), OK);
        assert_eq!(fmi!(api.fmi2SetReal)(f.c, null(), 0, null()), OK);
        assert_eq!(fmi!(api.fmi2SetInteger)(f.c, null(), 0, null()), OK);
    }
}

/// After initialisation, fixed parameters (of every type) are refused naming them, tunable ones
/// take their current value again, and calculated parameters and outputs cannot be set.
pub fn parameters_after_initialisation(s: &Subject) {
    let f = s.initialized("fixed");
    let mut checked = 0;
    for v in &s.description.variables {
        let r = v.value_reference;
        let status = match v.type_name.as_str() {
            // The value it holds now, so a tunable one is retuned to no change.
            "Real" => f.set_real(r, f.get_real(r)),
            "Integer" => f.set_integer(r, f.get_integer(r)),
            "Boolean" => f.set_boolean(r, v.start.as_deref() == Some("true")),
            _ => continue,
        };
        match (v.causality.as_str(), v.variability.as_str()) {
            ("parameter", "tunable") => {
                assert_eq!(status, OK, "tunable {}: {}", v.name, f.log());
                if v.type_name == "Real" && v.start.is_some() {
                    assert_eq!(f.get_real(r), real_start(v), "tunable {}", v.name);
                }
            }
            ("parameter", _) => f.expect_error(status, &[&v.name, "fixed"]),
            ("input", _) => assert_eq!(status, OK, "input {}: {}", v.name, f.log()),
            _ => f.expect_error(status, &[&v.name, "cannot be set"]),
        }
        checked += 1;
    }
    assert!(checked > 0, "no variable was checked");
}

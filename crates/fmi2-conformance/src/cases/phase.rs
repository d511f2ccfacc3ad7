//! Calls in the wrong phase of an instance, and on no instance at all.

use std::ptr::{null, null_mut};

use fmi_sys::fmi2::*;

use crate::master::{ERROR, OK};
use crate::subject::Subject;

/// Every call out of its phase is refused with fmi2Error and a message naming the function and
/// the phase; reading results after fmi2Terminate stays allowed.
pub fn calls_in_the_wrong_phase(s: &Subject) {
    let api = s.api;
    let h = s.step_size();
    let out = *s.real_outputs().first().expect("a Real output");
    let out_name = &s.variable(out, "Real").name;
    // Something a master may set before initialisation: an input, else a parameter.
    let settable = s.settable("Real");
    let inp = settable
        .iter()
        .find(|v| v.causality == "input")
        .or(settable.first())
        .expect("a settable Real");
    let f = s.instantiate("phase");
    f.expect_error(f.step(0.0, h), &["fmi2DoStep", "Instantiated"]);
    let (st, _) = f.try_get_real(out);
    f.expect_error(st, &["fmi2GetReal", "Instantiated"]);
    // SAFETY: a live instance throughout.
    unsafe {
        f.expect_error(fmi!(api.fmi2ExitInitializationMode)(f.c), &["Instantiated"]);
        f.expect_error(fmi!(api.fmi2Terminate)(f.c), &["fmi2Terminate"]);
        assert_eq!(
            fmi!(api.fmi2EnterInitializationMode)(f.c),
            OK,
            "{}",
            f.log()
        );
        f.expect_error(
            fmi!(api.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0),
            &["fmi2SetupExperiment", "InitializationMode"],
        );
        assert_eq!(fmi!(api.fmi2ExitInitializationMode)(f.c), OK, "{}", f.log());
        f.expect_error(
            fmi!(api.fmi2EnterInitializationMode)(f.c),
            &["StepComplete"],
        );
    }
    // An output is the FMU's to compute, in any phase.
    f.expect_error(f.set_real(out, 0.0), &[out_name, "cannot be set"]);
    // SAFETY: as above.
    unsafe { assert_eq!(fmi!(api.fmi2Terminate)(f.c), OK, "{}", f.log()) };
    f.expect_error(f.step(0.0, h), &["fmi2DoStep", "Terminated"]);
    f.expect_error(f.set_real(inp.value_reference, 0.0), &["Terminated"]);
    f.get_real(out);
}

/// A NULL component is refused by every function that takes one, and fmi2FreeInstance(NULL)
/// simply returns.
pub fn a_null_component(s: &Subject) {
    let api = s.api;
    let c = null_mut();
    let mut x = 0.0;
    let mut i = 0;
    let mut st: fmi2FMUstate = null_mut();
    let mut n = 0usize;
    let mut status = OK;
    let mut p = null();
    let vr = 0;
    let order = 1;
    // SAFETY: the FMU must look at the component before anything else.
    let refused: [(&str, fmi2Status); 30] = unsafe {
        [
            (
                "fmi2SetDebugLogging",
                fmi!(api.fmi2SetDebugLogging)(c, 1, 0, null()),
            ),
            (
                "fmi2SetupExperiment",
                fmi!(api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0),
            ),
            (
                "fmi2EnterInitializationMode",
                fmi!(api.fmi2EnterInitializationMode)(c),
            ),
            (
                "fmi2ExitInitializationMode",
                fmi!(api.fmi2ExitInitializationMode)(c),
            ),
            ("fmi2Terminate", fmi!(api.fmi2Terminate)(c)),
            ("fmi2Reset", fmi!(api.fmi2Reset)(c)),
            ("fmi2GetReal", fmi!(api.fmi2GetReal)(c, &vr, 1, &mut x)),
            (
                "fmi2GetInteger",
                fmi!(api.fmi2GetInteger)(c, &vr, 1, &mut i),
            ),
            (
                "fmi2GetBoolean",
                fmi!(api.fmi2GetBoolean)(c, &vr, 1, &mut i),
            ),
            ("fmi2GetString", fmi!(api.fmi2GetString)(c, &vr, 1, &mut p)),
            ("fmi2SetReal", fmi!(api.fmi2SetReal)(c, &vr, 1, &x)),
            ("fmi2SetInteger", fmi!(api.fmi2SetInteger)(c, &vr, 1, &i)),
            ("fmi2SetBoolean", fmi!(api.fmi2SetBoolean)(c, &vr, 1, &i)),
            ("fmi2SetString", fmi!(api.fmi2SetString)(c, &vr, 1, &p)),
            ("fmi2GetFMUstate", fmi!(api.fmi2GetFMUstate)(c, &mut st)),
            ("fmi2SetFMUstate", fmi!(api.fmi2SetFMUstate)(c, st)),
            ("fmi2FreeFMUstate", fmi!(api.fmi2FreeFMUstate)(c, &mut st)),
            (
                "fmi2SerializedFMUstateSize",
                fmi!(api.fmi2SerializedFMUstateSize)(c, st, &mut n),
            ),
            (
                "fmi2SerializeFMUstate",
                fmi!(api.fmi2SerializeFMUstate)(c, st, null_mut(), 0),
            ),
            (
                "fmi2DeSerializeFMUstate",
                fmi!(api.fmi2DeSerializeFMUstate)(c, null(), 0, &mut st),
            ),
            (
                "fmi2GetDirectionalDerivative",
                fmi!(api.fmi2GetDirectionalDerivative)(c, null(), 0, null(), 0, null(), null_mut()),
            ),
            (
                "fmi2SetRealInputDerivatives",
                fmi!(api.fmi2SetRealInputDerivatives)(c, &vr, 1, &order, &x),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                fmi!(api.fmi2GetRealOutputDerivatives)(c, &vr, 1, &order, &mut x),
            ),
            ("fmi2DoStep", fmi!(api.fmi2DoStep)(c, 0.0, 1e-3, 1)),
            ("fmi2CancelStep", fmi!(api.fmi2CancelStep)(c)),
            ("fmi2GetStatus", fmi!(api.fmi2GetStatus)(c, 0, &mut status)),
            (
                "fmi2GetRealStatus",
                fmi!(api.fmi2GetRealStatus)(c, 2, &mut x),
            ),
            (
                "fmi2GetIntegerStatus",
                fmi!(api.fmi2GetIntegerStatus)(c, 0, &mut i),
            ),
            (
                "fmi2GetBooleanStatus",
                fmi!(api.fmi2GetBooleanStatus)(c, 3, &mut i),
            ),
            (
                "fmi2GetStringStatus",
                fmi!(api.fmi2GetStringStatus)(c, 1, &mut p),
            ),
        ]
    };
    for (function, status) in refused {
        assert_eq!(status, ERROR, "{function}(NULL, …) returned {status}");
    }
    // SAFETY: NULL is the one handle fmi2FreeInstance must accept and ignore.
    unsafe { fmi!(api.fmi2FreeInstance)(c) };
}

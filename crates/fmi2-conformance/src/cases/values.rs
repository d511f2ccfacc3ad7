//! Values a master may not set: non-finite Reals, and numbers outside a variable's declared
//! [min, max]. Each is refused at the set call, naming the variable and the value, and leaves
//! the variable as it was.

use fmi2_description::Variable;

use crate::master::{Fmu, OK};
use crate::subject::{number, real_start, Subject};

/// Enters initialisation mode (where parameters and inputs can be read back) and asserts
/// every Real of `vars` still holds its start value.
fn assert_starts_kept(s: &Subject, f: &Fmu, vars: &[&Variable]) {
    let api = s.api;
    // SAFETY: a live instance, set up at t = 0.
    unsafe {
        assert_eq!(fmi!(api.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), OK);
        assert_eq!(
            fmi!(api.fmi2EnterInitializationMode)(f.c),
            OK,
            "{}",
            f.log()
        );
    }
    for v in vars.iter().filter(|v| v.start.is_some()) {
        let kept = f.get_real(v.value_reference);
        assert_eq!(kept, real_start(v), "{} changed by a refused call", v.name);
    }
}

/// NaN and ±∞ are refused for every settable Real, all-or-nothing within one call, and as an
/// input derivative.
pub fn non_finite_reals(s: &Subject) {
    let api = s.api;
    let reals = s.settable("Real");
    assert!(!reals.is_empty(), "no settable Real");
    let f = s.instantiate("nonfinite");
    for v in &reals {
        for (x, text) in [
            (f64::NAN, "NaN"),
            (f64::INFINITY, "inf"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            f.expect_error(f.set_real(v.value_reference, x), &[&v.name, text]);
        }
    }
    // A valid first value in a refused call is not taken either.
    if let [a, b, ..] = reals.as_slice() {
        let vrs = [a.value_reference, b.value_reference];
        let start = real_start(a);
        let other = if start == 0.0 { 0.5 } else { start * 1.25 };
        let valid = other.clamp(
            number(a, "min", &a.min).unwrap_or(f64::MIN),
            number(a, "max", &a.max).unwrap_or(f64::MAX),
        );
        let xs = [valid, f64::NEG_INFINITY];
        // SAFETY: two-element arrays.
        let st = unsafe { fmi!(api.fmi2SetReal)(f.c, vrs.as_ptr(), 2, xs.as_ptr()) };
        f.expect_error(st, &[&b.name]);
    }
    assert_starts_kept(s, &f, &reals);
    for v in s.real_inputs() {
        let order = 1;
        // SAFETY: one-element arrays.
        let st = unsafe {
            fmi!(api.fmi2SetRealInputDerivatives)(f.c, &v.value_reference, 1, &order, &f64::NAN)
        };
        f.expect_error(st, &[&v.name, "finite"]);
    }
}

/// Every settable Integer with bounds refuses the integer just outside each, naming the
/// variable, the value and its range.
pub fn integers_out_of_range(s: &Subject) {
    let f = s.instantiate("intrange");
    let mut checked = 0;
    for v in s.settable("Integer") {
        let min: Option<i32> = number(v, "min", &v.min);
        let max: Option<i32> = number(v, "max", &v.max);
        let outside = [
            min.and_then(|m| m.checked_sub(1)),
            max.and_then(|m| m.checked_add(1)),
        ];
        for x in outside.into_iter().flatten() {
            f.expect_error(
                f.set_integer(v.value_reference, x),
                &[&v.name, &x.to_string(), "range"],
            );
            checked += 1;
        }
        // The start value (inside its range) is still taken.
        if let Some(start) = number::<i32>(v, "start", &v.start) {
            assert_eq!(
                f.set_integer(v.value_reference, start),
                OK,
                "{}: {}",
                v.name,
                f.log()
            );
        }
    }
    eprintln!("{}: {checked} out-of-range Integers refused", s.id);
}

/// A Real clearly beyond `bound` on the side given by `sign` (−1 below a min, +1 above a max).
fn beyond(bound: f64, sign: f64) -> f64 {
    bound + sign * bound.abs().max(1.0)
}

/// Every settable Real with a declared min or max refuses a value beyond it at fmi2SetReal,
/// naming the variable with its value reference, the value and its declared range, and keeps
/// its value.
pub fn reals_out_of_range(s: &Subject) {
    let f = s.instantiate("realrange");
    let bounded: Vec<&Variable> = s
        .settable("Real")
        .into_iter()
        .filter(|v| v.min.is_some() || v.max.is_some())
        .collect();
    for v in &bounded {
        let min: Option<f64> = number(v, "min", &v.min);
        let max: Option<f64> = number(v, "max", &v.max);
        // The range as the description declares it, an open side written as ±inf.
        let range = format!(
            "is outside its declared range [{}, {}]",
            min.map_or("-inf".into(), |m| m.to_string()),
            max.map_or("inf".into(), |m| m.to_string())
        );
        let outside = [min.map(|m| beyond(m, -1.0)), max.map(|m| beyond(m, 1.0))];
        for x in outside.into_iter().flatten() {
            let named = format!("{} (vr {}) = {x}", v.name, v.value_reference);
            f.expect_error(f.set_real(v.value_reference, x), &[&named, &range]);
        }
    }
    assert_starts_kept(s, &f, &bounded);
    eprintln!("{}: {} bounded Reals checked", s.id, bounded.len());
}

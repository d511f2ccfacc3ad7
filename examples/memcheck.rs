//! Memory checks of the FMI layer, run by scripts/memcheck.sh (under valgrind for the first two).
//!
//!   memcheck cycles N [MODEL]   N × instantiate, set up, initialise, 10 steps, get a state
//!                               (left for fmi2FreeInstance to free), terminate, free
//!   memcheck states N [MODEL]   N × get, set, size, serialize, deserialize, set, free (2 states)
//!   memcheck longrun SECONDS    SECONDS of simulated time at 1 ms steps; RSS from
//!                               /proc/self/statm every simulated 5 minutes
//!
//! MODEL is 1 (Model I) or 2 (Model II, the default). Exits non-zero on any non-OK status, and
//! `longrun` also when RSS grows by more than 1 MiB between its first and last sample.

#[path = "../tests/fmi_common/mod.rs"]
mod fmi_common;

use std::ptr::null_mut;

use flexible_link_piezo::vr;
use flexible_link_piezo::*;
use fmi_common::*;
use fmi_sys::fmi2::*;

fn check(s: fmi2Status, what: &str, f: &Fmu) {
    if s != OK {
        eprintln!("memcheck: {what} returned {s}: {:?}", f.messages());
        std::process::exit(2);
    }
}

fn instance(model: i32) -> Fmu {
    let f = Fmu::new();
    check(f.set_integer(vr::MODEL, model), "fmi2SetInteger(model)", &f);
    f.init();
    f
}

fn cycles(n: usize, model: i32) {
    for k in 0..n {
        let f = instance(model);
        for i in 0..10 {
            let t = i as f64 * 1e-3;
            check(
                f.set_real(vr::MOTOR_ACCELERATION, 10.0 * ((k + i) % 7) as f64 - 30.0),
                "fmi2SetReal",
                &f,
            );
            check(f.step(t, 1e-3), "fmi2DoStep", &f);
            f.get_real(vr::STRAIN);
        }
        // A state the master never frees: fmi2FreeInstance must free it.
        let mut s: fmi2FMUstate = null_mut();
        check(
            unsafe { fmi2GetFMUstate(f.c, &mut s) },
            "fmi2GetFMUstate",
            &f,
        );
        check(unsafe { fmi2Terminate(f.c) }, "fmi2Terminate", &f);
        drop(f); // fmi2FreeInstance
    }
    println!("cycles: {n} instantiate/initialise/step/free cycles of model {model}: all OK");
}

fn states(n: usize, model: i32) {
    let f = instance(model);
    let mut bytes = Vec::new();
    for k in 0..n {
        let t = k as f64 * 1e-3;
        let a = 20.0 * (2.0 * std::f64::consts::PI * t).sin();
        check(f.set_real(vr::MOTOR_ACCELERATION, a), "fmi2SetReal", &f);
        check(f.step(t, 1e-3), "fmi2DoStep", &f);
        unsafe {
            let mut s: fmi2FMUstate = null_mut();
            check(fmi2GetFMUstate(f.c, &mut s), "fmi2GetFMUstate", &f);
            check(fmi2SetFMUstate(f.c, s), "fmi2SetFMUstate", &f);
            let mut size = 0;
            check(
                fmi2SerializedFMUstateSize(f.c, s, &mut size),
                "fmi2SerializedFMUstateSize",
                &f,
            );
            bytes.resize(size, 0);
            check(
                fmi2SerializeFMUstate(f.c, s, bytes.as_mut_ptr().cast(), size),
                "fmi2SerializeFMUstate",
                &f,
            );
            let mut d: fmi2FMUstate = null_mut();
            check(
                fmi2DeSerializeFMUstate(f.c, bytes.as_ptr().cast(), size, &mut d),
                "fmi2DeSerializeFMUstate",
                &f,
            );
            check(fmi2SetFMUstate(f.c, d), "fmi2SetFMUstate", &f);
            // Every other round, get into the existing state rather than a new one.
            if k % 2 == 0 {
                check(fmi2GetFMUstate(f.c, &mut d), "fmi2GetFMUstate (reuse)", &f);
            }
            check(fmi2FreeFMUstate(f.c, &mut s), "fmi2FreeFMUstate", &f);
            check(fmi2FreeFMUstate(f.c, &mut d), "fmi2FreeFMUstate", &f);
        }
    }
    println!("states: {n} get/set/serialize/deserialize round trips of model {model}: all OK");
}

/// Resident set size [KiB] from /proc/self/statm (second field, in pages).
fn rss_kib() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    let page = unsafe {
        sysconf(30 /* _SC_PAGESIZE on Linux */)
    } as u64;
    pages * page / 1024
}

extern "C" {
    fn sysconf(name: i32) -> i64;
}

fn longrun(seconds: f64) {
    let f = instance(2);
    let h = 1e-3;
    let steps = (seconds / h).round() as u64;
    let every = (300.0 / h).round() as u64; // 5 simulated minutes
    let mut samples = vec![(0.0, rss_kib())];
    println!("longrun: {steps} steps of 1 ms; RSS every simulated 5 min");
    println!("  t = {:>6.0} s   RSS = {} KiB", 0.0, samples[0].1);
    let start = std::time::Instant::now();
    for n in 0..steps {
        let t = n as f64 * h;
        // A slow sweep of the hub and the actuator, as in a long closed-loop run.
        let a = 20.0 * (2.0 * std::f64::consts::PI * 0.5 * t).sin();
        let v = 100.0 * (2.0 * std::f64::consts::PI * 3.0 * t).sin();
        check(f.set_real(vr::MOTOR_ACCELERATION, a), "fmi2SetReal", &f);
        check(f.set_real(vr::ACTUATOR_VOLTAGE, v), "fmi2SetReal", &f);
        check(f.step(t, h), "fmi2DoStep", &f);
        let y = f.get_real(vr::STRAIN);
        if !y.is_finite() {
            eprintln!("memcheck: strain {y} at t = {t}");
            std::process::exit(2);
        }
        if (n + 1) % every == 0 {
            let s = ((n + 1) as f64 * h, rss_kib());
            println!("  t = {:>6.0} s   RSS = {} KiB", s.0, s.1);
            samples.push(s);
        }
    }
    let first = samples[1.min(samples.len() - 1)].1;
    let last = samples.last().unwrap().1;
    let max = samples.iter().map(|s| s.1).max().unwrap();
    println!(
        "longrun: {:.1} s wall; RSS from the first 5-min sample to the end: {first} -> {last} KiB \
         (max {max} KiB, growth {} KiB)",
        start.elapsed().as_secs_f64(),
        last as i64 - first as i64
    );
    if max > first + 1024 {
        eprintln!("memcheck: RSS grew by more than 1 MiB over the run");
        std::process::exit(1);
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let num = |i: usize, default: f64| -> f64 {
        args.get(i)
            .map_or(default, |s| s.parse().expect("a number"))
    };
    match args.first().map(String::as_str) {
        Some("cycles") => cycles(num(1, 10000.0) as usize, num(2, 2.0) as i32),
        Some("states") => states(num(1, 10000.0) as usize, num(2, 2.0) as i32),
        Some("longrun") => longrun(num(1, 3600.0)),
        _ => {
            eprintln!("usage: memcheck cycles N [MODEL] | states N [MODEL] | longrun SECONDS");
            std::process::exit(64);
        }
    }
}

//! Memory checks of the FMI layer, run by scripts/memcheck.sh (under valgrind for the first two).
//!
//!   memcheck list                  the model identifier of every FMU the workspace declares
//!   memcheck cycles N FMU          N × instantiate, set up, initialise, 10 steps, get a state
//!                                  (left for fmi2FreeInstance to free), terminate, free
//!   memcheck states N FMU          N × get, set, size, serialize, deserialize, set, free
//!                                  (2 states)
//!   memcheck longrun SECONDS       the plant: SECONDS of simulated time at 1 ms steps; RSS
//!                                  from /proc/self/statm every simulated 5 minutes
//!
//! `cycles` and `states` load FMU (a model identifier from `list`) from its packed archive, the
//! shared library a master would load (`FMU_ARCHIVE_DIR`, else target/fmu, which
//! `cargo fmu build` writes; this program does not pack), through the one in-process master of
//! `fmi2_conformance`, with the FMU's default step size and start values, its Real inputs
//! following the suite's slow sines. `longrun` links the plant. Exits non-zero on any non-OK
//! status, and `longrun` also when RSS grows by more than 1 MiB between its first and last
//! sample.

use std::path::PathBuf;
use std::sync::OnceLock;

use flexible_link_piezo::vr;
use fmi_sys::fmi2::*;
use testkit::conformance::{cases::drive, packed, Fmu as Instance, Subject, OK};
use testkit::Fmu;

fn check(s: fmi2Status, what: &str, f: &Instance) {
    if s != OK {
        eprintln!("memcheck: {what} returned {s}: {:?}", f.messages());
        std::process::exit(2);
    }
}

/// The FMU `id` from its packed archive, loaded once into a static: the library and the table
/// of its functions stay reachable to the end, so valgrind reports only what the FMU leaks.
fn subject(id: &str) -> &'static Subject {
    static FMU: OnceLock<Subject> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir = std::env::var_os("FMU_ARCHIVE_DIR")
            .map(PathBuf::from)
            .unwrap_or_else(|| packed::target_dir().join("fmu"));
        let archive = dir.join(format!("{id}.fmu"));
        let id = id.to_owned();
        // Unpacked on a thread of its own: the importer's temporary folder asks for the
        // thread's handle, which std keeps for the main thread in a form valgrind reads as
        // possibly lost; a spawned thread's goes with the thread.
        let loaded = std::thread::spawn(move || Subject::load(&id, &archive))
            .join()
            .expect("the loading thread panicked");
        loaded.unwrap_or_else(|e| {
            eprintln!("memcheck: {e} (pack the FMUs first: cargo fmu build)");
            std::process::exit(2)
        })
    })
}

fn cycles(n: usize, s: &Subject) {
    for _ in 0..n {
        let f = s.initialized("cycle");
        drive(s, &f, 0, 10, 1.0);
        // A state the master never frees: fmi2FreeInstance must free it.
        let _ = f.get_state();
        let api = s.api;
        // SAFETY: a live instance.
        check(
            unsafe { api.fmi2Terminate.expect("fmi2Terminate")(f.c) },
            "fmi2Terminate",
            &f,
        );
        drop(f); // fmi2FreeInstance
    }
    println!(
        "cycles: {n} instantiate/initialise/step/free cycles of {}: all OK",
        s.id
    );
}

fn states(n: usize, s: &Subject) {
    let api = s.api;
    let f = s.initialized("states");
    for k in 0..n {
        drive(s, &f, k, 1, 1.0);
        let st = f.get_state();
        check(f.set_state(st), "fmi2SetFMUstate", &f);
        let bytes = f.serialize(st);
        let (status, mut d) = f.deserialize(&bytes);
        check(status, "fmi2DeSerializeFMUstate", &f);
        check(f.set_state(d), "fmi2SetFMUstate", &f);
        // Every other round, get into the existing state rather than a new one.
        if k % 2 == 0 {
            // SAFETY: an existing state of this instance.
            let status = unsafe { api.fmi2GetFMUstate.expect("fmi2GetFMUstate")(f.c, &mut d) };
            check(status, "fmi2GetFMUstate (reuse)", &f);
        }
        f.free_state(st);
        f.free_state(d);
    }
    println!(
        "states: {n} get/set/serialize/deserialize round trips of {}: all OK",
        s.id
    );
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
    let f = Fmu::initialized();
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
    let fmu = || subject(args.get(2).map_or("FlexibleLinkPiezo", String::as_str));
    match args.first().map(String::as_str) {
        Some("list") => {
            for p in packed::workspace_fmus() {
                println!("{}", p.model_identifier());
            }
        }
        Some("cycles") => cycles(num(1, 10000.0) as usize, fmu()),
        Some("states") => states(num(1, 10000.0) as usize, fmu()),
        Some("longrun") => longrun(num(1, 3600.0)),
        _ => {
            eprintln!("usage: memcheck list | cycles N FMU | states N FMU | longrun SECONDS");
            std::process::exit(64);
        }
    }
}

//! Cost of the FMU's C entry points as a master pays it: one communication step (fmi2SetReal
//! of the two inputs, fmi2DoStep of 1 ms, fmi2GetReal of the five outputs, the link at rest
//! with the actuator driven, the cheapest step the plant takes, so the glue's share is the
//! largest), and one fmi2GetReal of one value (nearly all glue: handle lookup, phase check,
//! variable-table check).
//!
//! Each sample is timed in CPU time of the benchmarking thread (`CLOCK_THREAD_CPUTIME_ID`),
//! not wall time, so that time the thread spends descheduled on a loaded machine is not
//! counted: the figures then compare across builds timed one after the other.
//!
//! The library is loaded with `dlopen` as a master loads it: by default the release build's
//! `target/release/libflexible_link_piezo.so` (built by `cargo fmu build` or
//! `cargo build --release`). `FMI_CALLS_LIBS=name=path,name=path` times several builds in the
//! same run (say, the current one and another branch's), one after the other per case.
// criterion_group! and criterion_main! define functions that cannot carry doc comments.
#![allow(missing_docs)]

use std::ffi::CString;
use std::ptr::{null, null_mut};
use std::time::Duration;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use flexible_link_piezo::{vr, GUID};
use fmi_sys::fmi2::*;
use libloading::{Library, Symbol};

/// Every output's value reference.
const OUTPUTS: [u32; 5] = [
    vr::STRAIN,
    vr::TIP_DEFLECTION,
    vr::MOTOR_ANGLE,
    vr::MOTOR_SPEED,
    vr::ACTUATOR_MOMENT,
];
const H: f64 = 1e-3;

/// `struct timespec` of 64-bit Linux.
#[repr(C)]
struct Timespec {
    sec: i64,
    nsec: i64,
}

extern "C" {
    fn clock_gettime(clock: i32, tp: *mut Timespec) -> i32;
}

/// Linux's `CLOCK_THREAD_CPUTIME_ID`.
const CLOCK_THREAD_CPUTIME_ID: i32 = 3;

/// CPU time this thread has used.
fn thread_cpu() -> Duration {
    let mut t = Timespec { sec: 0, nsec: 0 };
    // SAFETY: a valid clock id and a valid out pointer.
    assert_eq!(unsafe { clock_gettime(CLOCK_THREAD_CPUTIME_ID, &mut t) }, 0);
    Duration::new(t.sec as u64, t.nsec as u32)
}

/// `f` run `iters` times, in this thread's CPU time.
fn cpu_time(iters: u64, mut f: impl FnMut()) -> Duration {
    let start = thread_cpu();
    for _ in 0..iters {
        f();
    }
    thread_cpu() - start
}

/// The builds to time: (name, path of the shared library).
fn libraries() -> Vec<(String, String)> {
    match std::env::var("FMI_CALLS_LIBS") {
        Ok(list) => list
            .split(',')
            .map(|item| {
                let (name, path) = item
                    .split_once('=')
                    .unwrap_or_else(|| panic!("FMI_CALLS_LIBS item {item:?} is not name=path"));
                (name.to_string(), path.to_string())
            })
            .collect(),
        Err(_) => vec![(
            "this build".into(),
            concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/target/release/libflexible_link_piezo.so"
            )
            .into(),
        )],
    }
}

/// The function `name` of `lib` (loaded from `path`), as a `T`.
///
/// # Safety
/// `T` must be the function's type.
unsafe fn sym<T: Copy>(lib: &Library, path: &str, name: &[u8]) -> T {
    let s: Symbol<T> = lib
        .get(name)
        .unwrap_or_else(|e| panic!("{path}: no {}: {e}", String::from_utf8_lossy(name)));
    *s
}

/// The entry points used, from one loaded library.
struct Api {
    _lib: Library,
    set_real: unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status,
    get_real: unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status,
    do_step: unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status,
    free_instance: unsafe extern "C" fn(fmi2Component),
    c: fmi2Component,
}

impl Api {
    /// Loads `path` and makes one initialised instance.
    fn load(path: &str) -> Api {
        // SAFETY: the library is an FMU of this project; its symbols have fmi-sys's types.
        unsafe {
            let lib = Library::new(path).unwrap_or_else(|e| panic!("cannot load {path}: {e}"));
            let instantiate: unsafe extern "C" fn(
                fmi2String,
                fmi2Type,
                fmi2String,
                fmi2String,
                *const fmi2CallbackFunctions,
                fmi2Boolean,
                fmi2Boolean,
            ) -> fmi2Component = sym(&lib, path, b"fmi2Instantiate");
            let enter: unsafe extern "C" fn(fmi2Component) -> fmi2Status =
                sym(&lib, path, b"fmi2EnterInitializationMode");
            let exit: unsafe extern "C" fn(fmi2Component) -> fmi2Status =
                sym(&lib, path, b"fmi2ExitInitializationMode");
            let callbacks = fmi2CallbackFunctions {
                logger: None,
                allocateMemory: None,
                freeMemory: None,
                stepFinished: None,
                componentEnvironment: null_mut(),
            };
            let name = CString::new("bench").unwrap();
            let guid = CString::new(GUID).unwrap();
            let c = instantiate(
                name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                null(),
                &callbacks,
                0,
                0,
            );
            assert!(!c.is_null(), "{path} refused to instantiate");
            assert_eq!(enter(c), fmi2Status_fmi2OK);
            assert_eq!(exit(c), fmi2Status_fmi2OK);
            Api {
                set_real: sym(&lib, path, b"fmi2SetReal"),
                get_real: sym(&lib, path, b"fmi2GetReal"),
                do_step: sym(&lib, path, b"fmi2DoStep"),
                free_instance: sym(&lib, path, b"fmi2FreeInstance"),
                _lib: lib,
                c,
            }
        }
    }
}

impl Drop for Api {
    fn drop(&mut self) {
        // SAFETY: the instance is live and not used after this.
        unsafe { (self.free_instance)(self.c) }
    }
}

fn calls(c: &mut Criterion) {
    let apis: Vec<(String, Api)> = libraries()
        .into_iter()
        .map(|(name, path)| (name, Api::load(&path)))
        .collect();
    let inputs = [vr::MOTOR_ACCELERATION, vr::ACTUATOR_VOLTAGE];
    for (name, api) in &apis {
        let mut t = 0.0;
        let mut n = 0u64;
        let mut y = [0.0; OUTPUTS.len()];
        c.bench_function(&format!("SetReal+DoStep+GetReal, {name}"), |b| {
            b.iter_custom(|iters| {
                cpu_time(iters, || unsafe {
                    let u = [0.0, 20.0];
                    assert_eq!((api.set_real)(api.c, inputs.as_ptr(), 2, u.as_ptr()), 0);
                    assert_eq!((api.do_step)(api.c, t, H, 1), 0);
                    n += 1;
                    // The master's clock: t = n·h, never accumulated.
                    t = n as f64 * H;
                    assert_eq!(
                        (api.get_real)(api.c, OUTPUTS.as_ptr(), 5, y.as_mut_ptr()),
                        0
                    );
                    black_box(y[0]);
                })
            })
        });
    }
    for (name, api) in &apis {
        let mut x = 0.0;
        c.bench_function(&format!("GetReal of one value, {name}"), |b| {
            b.iter_custom(|iters| {
                cpu_time(iters, || unsafe {
                    assert_eq!((api.get_real)(api.c, &vr::STRAIN, 1, &mut x), 0);
                    black_box(x);
                })
            })
        });
    }
}

criterion_group!(benches, calls);
criterion_main!(benches);

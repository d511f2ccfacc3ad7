//! The suite's FMI 3.0 master: one packed FMI 3.0 archive (`target/fmu/fmi3/<id>.fmu`, written
//! by `cargo fmu build` beside the FMI 2.0 one) loaded through fmi-sys's bindings of the FMI
//! 3.0 headers, its own `modelDescription.xml` read with `fmi2_description`, and instances whose
//! messages are recorded per instance (the master's `instanceEnvironment` points at the
//! instance's record).

use std::ffi::{CStr, CString};
use std::io::Read;
use std::path::Path;
use std::ptr::{null, null_mut};
use std::sync::{Mutex, OnceLock};

use fmi2_description::ModelDescription;
use fmi_sys::fmi3::*;

use crate::packed::{archive_dir, workspace_fmus};

/// OK.
pub const OK3: fmi3Status = fmi3Status_fmi3OK;
/// Error.
pub const ERROR3: fmi3Status = fmi3Status_fmi3Error;

/// One FMU's FMI 3.0 archive, loaded.
pub struct Subject3 {
    /// The model identifier.
    pub id: String,
    /// Its FMI 3.0 description, as packed.
    pub md: ModelDescription,
    /// Its library's FMI 3.0 functions.
    pub lib: Fmi3Binding,
}

/// What one instance logged.
type Record = Mutex<Vec<String>>;

unsafe extern "C" fn record(
    environment: fmi3InstanceEnvironment,
    _: fmi3Status,
    _: fmi3String,
    message: fmi3String,
) {
    if environment.is_null() || message.is_null() {
        return;
    }
    let text = CStr::from_ptr(message).to_string_lossy().into_owned();
    let rec = &*(environment as *const Record);
    rec.lock().unwrap_or_else(|e| e.into_inner()).push(text);
}

/// One instance and its record (boxed, so its address, the instance environment, is stable).
pub struct Instance3<'a> {
    /// The subject it is an instance of.
    pub s: &'a Subject3,
    /// The instance (null when instantiation was refused).
    pub c: fmi3Instance,
    log: Box<Record>,
}

impl Subject3 {
    /// The archive at `path`, unpacked and loaded.
    ///
    /// # Panics
    /// If it cannot be read or loaded, naming it.
    pub fn open(id: &str, path: &Path) -> Subject3 {
        let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let mut zip = zip::ZipArchive::new(file).expect("an FMU is a zip archive");
        let mut read = |name: &str| {
            let mut data = Vec::new();
            zip.by_name(name)
                .unwrap_or_else(|e| panic!("{}: {name}: {e}", path.display()))
                .read_to_end(&mut data)
                .expect("readable entry");
            data
        };
        let xml = String::from_utf8(read("modelDescription.xml")).expect("UTF-8");
        let md = ModelDescription::parse(&xml).unwrap_or_else(|e| panic!("{id}: {e}"));
        assert_eq!(md.fmi_version, "3.0", "{id}: not an FMI 3.0 archive");
        let so = read(&format!("binaries/x86_64-linux/{id}.so"));
        // Each subject its own copy, so FMI 2.0 tests in the same process load theirs apart.
        let copy = std::env::temp_dir().join(format!("fmi3-suite-{}-{id}.so", std::process::id()));
        std::fs::write(&copy, so).expect("temporary library");
        // SAFETY: the archive's FMU library, whose initialisers are the Rust runtime's.
        let lib = unsafe { Fmi3Binding::new(&copy) }.unwrap_or_else(|e| panic!("{id}: {e}"));
        let _ = std::fs::remove_file(&copy);
        Subject3 {
            id: id.to_string(),
            md,
            lib,
        }
    }

    /// The value reference of `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.md
            .variable_named(name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.id))
            .value_reference
    }

    /// fmi3InstantiateCoSimulation with `token` and `event_mode_used`.
    pub fn co_simulation(&self, token: &str, event_mode_used: bool) -> Instance3<'_> {
        let log: Box<Record> = Box::default();
        let name = CString::new(format!("{}-fmi3", self.id)).expect("no NUL");
        let token = CString::new(token).expect("no NUL");
        // SAFETY: valid arguments; the record outlives the instance (freed in Drop first).
        let c = unsafe {
            self.lib.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                false,
                event_mode_used,
                false,
                null(),
                0,
                (&*log as *const Record).cast_mut().cast(),
                Some(record),
                None,
            )
        };
        Instance3 { s: self, c, log }
    }

    /// fmi3InstantiateModelExchange with the archive's token.
    pub fn model_exchange(&self) -> Instance3<'_> {
        let log: Box<Record> = Box::default();
        let name = CString::new(format!("{}-fmi3-me", self.id)).expect("no NUL");
        let token = CString::new(self.md.guid.clone()).expect("no NUL");
        // SAFETY: as in `co_simulation`.
        let c = unsafe {
            self.lib.fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                false,
                (&*log as *const Record).cast_mut().cast(),
                Some(record),
            )
        };
        Instance3 { s: self, c, log }
    }
}

impl Instance3<'_> {
    /// Everything the instance logged so far (and clears it).
    pub fn take_log(&self) -> Vec<String> {
        std::mem::take(&mut *self.log.lock().unwrap_or_else(|e| e.into_inner()))
    }

    /// Asserts `status` is fmi3Error and a message logged since the last look names every
    /// word of `words`.
    pub fn expect_error(&self, status: fmi3Status, words: &[&str]) {
        let log = self.take_log();
        assert_eq!(
            status, ERROR3,
            "{}: expected fmi3Error; log {log:?}",
            self.s.id
        );
        assert!(
            log.iter().any(|m| words.iter().all(|w| m.contains(w))),
            "{}: no message names {words:?}: {log:?}",
            self.s.id
        );
    }

    /// fmi3EnterInitializationMode from 0 (stop time `stop`, if any).
    pub fn enter_init(&self, stop: Option<f64>) -> fmi3Status {
        let l = &self.s.lib;
        // SAFETY: a live or refused instance; the glue checks it.
        unsafe {
            l.fmi3EnterInitializationMode(
                self.c,
                false,
                0.0,
                0.0,
                stop.is_some(),
                stop.unwrap_or(0.0),
            )
        }
    }

    /// fmi3ExitInitializationMode.
    pub fn exit_init(&self) -> fmi3Status {
        // SAFETY: as above.
        unsafe { self.s.lib.fmi3ExitInitializationMode(self.c) }
    }

    /// fmi3GetFloat64 of `vrs` into `n` values.
    pub fn get(&self, vrs: &[u32], n: usize) -> (fmi3Status, Vec<f64>) {
        let mut v = vec![f64::NAN; n];
        // SAFETY: the arrays have the lengths passed.
        let s = unsafe {
            self.s
                .lib
                .fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), n)
        };
        (s, v)
    }

    /// fmi3SetFloat64 of one value.
    pub fn set(&self, vr: u32, x: f64) -> fmi3Status {
        // SAFETY: one value reference, one value.
        unsafe { self.s.lib.fmi3SetFloat64(self.c, &vr, 1, &x, 1) }
    }

    /// fmi3SetInt32 of one value.
    pub fn set_int(&self, vr: u32, x: i32) -> fmi3Status {
        // SAFETY: one value reference, one value.
        unsafe { self.s.lib.fmi3SetInt32(self.c, &vr, 1, &x, 1) }
    }

    /// fmi3DoStep and its out-arguments (event handling, terminate, early return, time).
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, [bool; 3], f64) {
        let (mut e, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: valid out-arguments.
        let s = unsafe {
            self.s.lib.fmi3DoStep(
                self.c, t, h, false, &mut e, &mut term, &mut early, &mut last,
            )
        };
        (s, [e, term, early], last)
    }

    /// The serialized bytes of the instance's state now (the state freed after).
    pub fn serialized_state(&self) -> Vec<u8> {
        let l = &self.s.lib;
        let mut st: fmi3FMUState = null_mut();
        let mut n = 0;
        // SAFETY: the standard's calls with valid pointers.
        unsafe {
            assert_eq!(l.fmi3GetFMUState(self.c, &mut st), OK3, "{}", self.s.id);
            assert_eq!(l.fmi3SerializedFMUStateSize(self.c, st, &mut n), OK3);
            let mut bytes = vec![0u8; n];
            assert_eq!(
                l.fmi3SerializeFMUState(self.c, st, bytes.as_mut_ptr(), n),
                OK3
            );
            assert_eq!(l.fmi3FreeFMUState(self.c, &mut st), OK3);
            bytes
        }
    }

    /// Restores the state serialized in `bytes`.
    pub fn restore(&self, bytes: &[u8]) -> fmi3Status {
        let l = &self.s.lib;
        let mut st: fmi3FMUState = null_mut();
        // SAFETY: as above.
        unsafe {
            let s = l.fmi3DeserializeFMUState(self.c, bytes.as_ptr(), bytes.len(), &mut st);
            if s != OK3 {
                return s;
            }
            let s = l.fmi3SetFMUState(self.c, st);
            assert_eq!(l.fmi3FreeFMUState(self.c, &mut st), OK3);
            s
        }
    }
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        if !self.c.is_null() {
            // SAFETY: a live instance, freed once, before its record.
            unsafe { self.s.lib.fmi3FreeInstance(self.c) };
        }
    }
}

/// Every discovered FMU's FMI 3.0 archive, loaded once (packing them on the first call).
pub fn every_fmu3() -> &'static [Subject3] {
    static ALL: OnceLock<Vec<Subject3>> = OnceLock::new();
    ALL.get_or_init(|| {
        workspace_fmus()
            .iter()
            .map(|f| {
                let id = f.model_identifier();
                let path = archive_dir().join("fmi3").join(format!("{id}.fmu"));
                Subject3::open(id, &path)
            })
            .collect()
    })
}

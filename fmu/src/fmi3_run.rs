//! The packager's FMI 3.0 Co-Simulation master, just enough for the cross-check reference of
//! an FMI 3.0 archive: the archive's `binaries/x86_64-linux/<model>.so` loaded through
//! fmi-sys's bindings of the FMI 3.0 headers and driven through its fmi3 functions
//! (fmi3InstantiateCoSimulation, fmi3EnterInitializationMode, fmi3ExitInitializationMode,
//! fmi3SetFloat64, fmi3DoStep, fmi3GetFloat64, fmi3Terminate, fmi3FreeInstance), as any FMI
//! 3.0 importer calls them. It links no model.

use std::ffi::{CStr, CString};
use std::io::Read;
use std::path::Path;
use std::ptr::{null, null_mut};

use fmi2_description::ModelDescription;
use fmi_sys::fmi3::{
    fmi3Instance, fmi3InstanceEnvironment, fmi3Status, fmi3Status_fmi3OK, fmi3String, Fmi3Binding,
};

/// Prints the FMU's warnings and errors (its other categories are off).
unsafe extern "C" fn log_message(
    _: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text = |p: fmi3String| {
        if p.is_null() {
            String::new()
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    eprintln!(
        "cargo fmu: FMI 3.0 FMU [{} {status}]: {}",
        text(category),
        text(message)
    );
}

/// One FMI 3.0 Co-Simulation instance of a packed archive, in Step Mode.
pub struct Instance {
    lib: Fmi3Binding,
    inst: fmi3Instance,
    md: ModelDescription,
}

fn check(what: &str, s: fmi3Status) -> Result<(), String> {
    if s == fmi3Status_fmi3OK {
        Ok(())
    } else {
        Err(format!("{what} returned status {s}"))
    }
}

impl Instance {
    /// The archive `fmu` unpacked (its description and library), instantiated with its
    /// instantiation token and initialised from `start` to `stop`.
    pub fn start(fmu: &Path, start: f64, stop: f64) -> Result<Instance, String> {
        let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
        let mut read = |name: &str| -> Result<Vec<u8>, String> {
            let mut data = Vec::new();
            zip.by_name(name)
                .map_err(|e| format!("{}: {name}: {e}", fmu.display()))?
                .read_to_end(&mut data)
                .map_err(|e| format!("{}: {name}: {e}", fmu.display()))?;
            Ok(data)
        };
        let xml = String::from_utf8(read("modelDescription.xml")?)
            .map_err(|e| format!("{}: {e}", fmu.display()))?;
        let md = ModelDescription::parse(&xml).map_err(|e| e.to_string())?;
        if md.fmi_version != "3.0" {
            return Err(format!("{}: not an FMI 3.0 archive", fmu.display()));
        }
        let id = md
            .cs_model_identifier
            .clone()
            .ok_or("the FMI 3.0 description declares no <CoSimulation>")?;
        let so = read(&format!("binaries/x86_64-linux/{id}.so"))?;
        // dlopen needs a file: a private copy, unlinked once loaded (the mapping stays).
        let path = std::env::temp_dir().join(format!("cargo-fmu-{}-{id}.so", std::process::id()));
        std::fs::write(&path, so).map_err(|e| format!("{}: {e}", path.display()))?;
        // SAFETY: the library is the archive's FMU, whose initialisers are the Rust runtime's.
        let lib = unsafe { Fmi3Binding::new(&path) };
        let _ = std::fs::remove_file(&path);
        let lib = lib.map_err(|e| format!("cannot load the FMI 3.0 library of {id}: {e}"))?;
        let name = CString::new("crosscheck_reference").expect("no NUL");
        let token = CString::new(md.guid.clone()).map_err(|e| e.to_string())?;
        // SAFETY: the arguments are valid for the call; the callback outlives the instance.
        let inst = unsafe {
            lib.fmi3InstantiateCoSimulation(
                name.as_ptr(),
                token.as_ptr(),
                null(),
                false,
                false,
                false,
                false,
                null(),
                0,
                null_mut(),
                Some(log_message),
                None,
            )
        };
        if inst.is_null() {
            return Err(format!("fmi3InstantiateCoSimulation of {id} returned NULL"));
        }
        let me = Instance { lib, inst, md };
        // SAFETY: a live instance of this library.
        unsafe {
            check(
                "fmi3EnterInitializationMode",
                me.lib
                    .fmi3EnterInitializationMode(me.inst, false, 0.0, start, true, stop),
            )?;
            check(
                "fmi3ExitInitializationMode",
                me.lib.fmi3ExitInitializationMode(me.inst),
            )?;
        }
        Ok(me)
    }

    /// The value reference of the scalar variable `name`.
    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.md
            .variable_named(name)
            .map(|v| v.value_reference)
            .ok_or_else(|| format!("no variable {name} in the FMI 3.0 description"))
    }

    /// fmi3SetFloat64 of one scalar.
    pub fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String> {
        // SAFETY: one value reference and one value, as declared.
        check("fmi3SetFloat64", unsafe {
            self.lib.fmi3SetFloat64(self.inst, &vr, 1, &x, 1)
        })
    }

    /// fmi3GetFloat64 of one scalar.
    pub fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        let mut x = f64::NAN;
        // SAFETY: one value reference and room for one value.
        check("fmi3GetFloat64", unsafe {
            self.lib.fmi3GetFloat64(self.inst, &vr, 1, &mut x, 1)
        })?;
        Ok(x)
    }

    /// fmi3DoStep from `t` over `h`, which must complete (no event, no early return).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, f64::NAN);
        // SAFETY: the out-arguments are valid for the call.
        check("fmi3DoStep", unsafe {
            self.lib.fmi3DoStep(
                self.inst,
                t,
                h,
                false,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        })?;
        if event || terminate || early || last != t + h {
            return Err(format!(
                "fmi3DoStep({t}, {h}): eventHandlingNeeded {event}, terminateSimulation \
                 {terminate}, earlyReturn {early}, lastSuccessfulTime {last}"
            ));
        }
        Ok(())
    }

    /// fmi3Terminate.
    pub fn terminate(&mut self) -> Result<(), String> {
        // SAFETY: a live instance.
        check("fmi3Terminate", unsafe {
            self.lib.fmi3Terminate(self.inst)
        })
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once, before its library is unloaded.
        unsafe { self.lib.fmi3FreeInstance(self.inst) };
    }
}

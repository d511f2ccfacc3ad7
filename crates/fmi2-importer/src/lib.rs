//! The one FMI 2.0 Co-Simulation importer of the workspace's tools, over the `fmi` crate: it
//! unpacks the archive into a temporary directory of its own, reads the packed
//! `modelDescription.xml`, builds the resource URI, loads `binaries/linux64/<modelIdentifier>.so`
//! and hands the FMU the variadic logger of fmi-sys's C shim. `cargo fmu` (the cross-check
//! reference, the SSP systems' checks) and the studies (`flexible-link-studies`) both run the
//! packed FMUs through this crate, as any master would.
//!
//! The shim forwards each message to the `log` crate with the instance name as the record's
//! target; [`Instance`] collects the lines of its own name, so an error can say what the FMU
//! logged.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, InstanceCS};
use fmi::fmi2::{Fmi2Error, Fmi2Res};
use fmi::traits::FmiImport;
use std::collections::HashMap;
use std::path::Path;
use std::sync::{Mutex, OnceLock};

/// The module path fmi-sys gives the records of an FMU's logger callback.
const FMU_LOG_MODULE: &str = "logger";

/// What the FMUs logged, by instance name.
struct Collector {
    lines: Mutex<HashMap<String, Vec<String>>>,
}

impl log::Log for Collector {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }

    fn log(&self, record: &log::Record) {
        if record.module_path() != Some(FMU_LOG_MODULE) {
            return;
        }
        if let Ok(mut lines) = self.lines.lock() {
            lines
                .entry(record.target().to_string())
                .or_default()
                .push(format!("[{}] {}", record.level(), record.args()));
        }
    }

    fn flush(&self) {}
}

/// The process's collector, installed as the `log` logger on first use. If the program already
/// has another logger, the FMU's messages go there and errors carry no log lines.
fn collector() -> &'static Collector {
    static COLLECTOR: OnceLock<&'static Collector> = OnceLock::new();
    COLLECTOR.get_or_init(|| {
        let c: &'static Collector = Box::leak(Box::new(Collector {
            lines: Mutex::new(HashMap::new()),
        }));
        if log::set_logger(c).is_ok() {
            log::set_max_level(log::LevelFilter::Trace);
        }
        c
    })
}

/// A value a master sets before initialisation, by variable name.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// An fmi2Real.
    Real(f64),
    /// An fmi2Integer.
    Integer(i32),
    /// An fmi2Boolean.
    Boolean(bool),
}

/// One unpacked FMU (its directory is removed when this is dropped).
pub struct Fmu {
    import: Fmi2Import,
}

impl Fmu {
    /// Unpacks `fmu` and reads its description; the binary is loaded per instance.
    pub fn open(fmu: &Path) -> Result<Fmu, String> {
        collector();
        let import: Fmi2Import = fmi::import::from_path(fmu)
            .map_err(|e| format!("cannot open {}: {e}", fmu.display()))?;
        Ok(Fmu { import })
    }

    /// The packed description's GUID.
    pub fn guid(&self) -> &str {
        &self.import.model_description().guid
    }

    /// The Co-Simulation model identifier (the binary's name).
    pub fn model_identifier(&self) -> Result<&str, String> {
        self.import
            .model_description()
            .co_simulation
            .as_ref()
            .map(|cs| cs.model_identifier.as_str())
            .ok_or_else(|| "the packed modelDescription.xml has no <CoSimulation>".to_string())
    }

    /// The value reference of variable `name`, from the packed description.
    pub fn vr(&self, name: &str) -> Result<u32, String> {
        self.import
            .model_description()
            .model_variable_by_name(name)
            .map(|v| v.value_reference)
            .map_err(|e| format!("no variable {name:?} in the packed modelDescription.xml: {e}"))
    }

    /// Instantiates (not visible, logging off), sets up the experiment from 0 to `stop`, sets
    /// the `start` values by name, initialises and returns the instance ready to step.
    pub fn start(
        &self,
        name: &str,
        start: &[(&str, Value)],
        stop: f64,
    ) -> Result<Instance<'_>, String> {
        let mut inst = Instance::new(self, name)?;
        let status = inst.cs.setup_experiment(None, 0.0, Some(stop));
        inst.check("fmi2SetupExperiment", status)?;
        for (n, v) in start {
            inst.set(n, v)?;
        }
        let status = inst.cs.enter_initialization_mode();
        inst.check("fmi2EnterInitializationMode", status)?;
        let status = inst.cs.exit_initialization_mode();
        inst.check("fmi2ExitInitializationMode", status)?;
        Ok(inst)
    }
}

/// One instance of an [`Fmu`], with what the FMU logged for it.
pub struct Instance<'a> {
    fmu: &'a Fmu,
    name: String,
    cs: InstanceCS,
}

impl<'a> Instance<'a> {
    fn new(fmu: &'a Fmu, name: &str) -> Result<Instance<'a>, String> {
        take_log(name);
        match fmu.import.instantiate_cs(name, false, false) {
            Ok(cs) => Ok(Instance {
                fmu,
                name: name.to_string(),
                cs,
            }),
            Err(e) => Err(format!(
                "fmi2Instantiate failed ({e}); log: {}",
                take_log(name).join("; ")
            )),
        }
    }

    /// What the FMU logged for this instance so far.
    pub fn log(&self) -> Vec<String> {
        collector()
            .lines
            .lock()
            .map(|l| l.get(&self.name).cloned().unwrap_or_default())
            .unwrap_or_default()
    }

    /// OK is success; anything else (a warning too) is an error with the log.
    fn check(&self, what: &str, status: Result<Fmi2Res, Fmi2Error>) -> Result<(), String> {
        match status {
            Ok(Fmi2Res::OK) => Ok(()),
            other => Err(format!(
                "{what} returned {other:?}; log: {}",
                self.log().join("; ")
            )),
        }
    }

    /// Sets a variable by name (its type from the value).
    pub fn set(&mut self, name: &str, value: &Value) -> Result<(), String> {
        let vr = self.fmu.vr(name)?;
        let status = match *value {
            Value::Real(v) => self.cs.set_real(&[vr], &[v]),
            Value::Integer(v) => self.cs.set_integer(&[vr], &[v]),
            Value::Boolean(b) => self.cs.set_boolean(&[vr], &[b.into()]),
        };
        self.check(&format!("fmi2Set({name})"), status)
    }

    /// fmi2SetReal of one variable.
    pub fn set_real(&mut self, vr: u32, v: f64) -> Result<(), String> {
        let status = self.cs.set_real(&[vr], &[v]);
        self.check("fmi2SetReal", status)
    }

    /// fmi2GetReal of one variable.
    pub fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        let mut v = [f64::NAN];
        let status = self.cs.get_real(&[vr], &mut v);
        self.check("fmi2GetReal", status)?;
        Ok(v[0])
    }

    /// Reads a real variable by name.
    pub fn real(&mut self, name: &str) -> Result<f64, String> {
        let vr = self.fmu.vr(name)?;
        self.get_real(vr)
    }

    /// fmi2DoStep from `t` by `h` (a new step).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let status = self.cs.do_step(t, h, true);
        self.check(&format!("fmi2DoStep(t = {t})"), status)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<(), String> {
        let status = Common::terminate(&mut self.cs);
        self.check("fmi2Terminate", status)
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        take_log(&self.name);
    }
}

/// Removes and returns the lines logged under instance name `name`.
fn take_log(name: &str) -> Vec<String> {
    collector()
        .lines
        .lock()
        .map(|mut l| l.remove(name).unwrap_or_default())
        .unwrap_or_default()
}

//! One FMU under test: its packed archive unpacked and its shared library loaded with the `fmi`
//! crate's importer (the library's raw fmi-sys binding, so the cases can make calls no safe
//! wrapper would let through), and its own `modelDescription.xml` from the archive, read with
//! the project's one reader, from which the cases take everything they need to know about it.

use std::ffi::CString;
use std::path::Path;
use std::sync::OnceLock;

use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;
use fmi2_description::{ModelDescription, Variable};
use fmi_sys::fmi2::Fmi2Binding;
use fmu_discovery::FmuPackage;

use crate::master::Fmu;
use crate::{packed, Functions};

/// A loaded FMU and its description.
pub struct Subject {
    /// The model identifier (the name every failure is reported under).
    pub id: String,
    /// The description the archive carries.
    pub description: ModelDescription,
    /// Its functions, from the loaded library.
    pub api: &'static Functions,
    /// The resource location instances get (the unpacked archive's `resources/`, removed
    /// once the library is loaded: the project's FMUs read no resources).
    pub resources: CString,
    /// The loaded library, which `api` points into.
    _library: Fmi2Binding,
}

impl Subject {
    /// Unpacks `archive` (FMU `id`) and loads its library.
    ///
    /// # Errors
    /// When the archive cannot be opened, its description read or its library loaded, or the
    /// library lacks a function, naming the FMU.
    pub fn load(id: &str, archive: &Path) -> Result<Subject, String> {
        let import: Fmi2Import = fmi::import::from_path(archive)
            .map_err(|e| format!("{id}: cannot open {}: {e}", archive.display()))?;
        let xml = std::fs::read_to_string(import.archive_path().join("modelDescription.xml"))
            .map_err(|e| format!("{id}: modelDescription.xml: {e}"))?;
        let description = ModelDescription::parse(&xml)
            .map_err(|e| format!("{id}: modelDescription.xml: {e}"))?;
        let binding = import
            .binding(id)
            .map_err(|e| format!("{id}: cannot load the shared library: {e}"))?;
        let api = Functions::from_binding(&binding);
        let missing = api.missing();
        if !missing.is_empty() {
            return Err(format!("{id}: the library lacks {missing:?}"));
        }
        let resources = CString::new(import.canonical_resource_path_string())
            .map_err(|e| format!("{id}: resource URI: {e}"))?;
        // The mapped library outlives its file: the unpacked folder goes now, so no test run
        // leaves folders behind.
        drop(import);
        Ok(Subject {
            id: id.to_owned(),
            description,
            // Kept for the Subject's lifetime, which holds the library too (a process loads
            // each FMU once, into a static).
            api: Box::leak(Box::new(api)),
            resources,
            _library: binding,
        })
    }

    /// The FMU's GUID.
    pub fn guid(&self) -> &str {
        &self.description.guid
    }

    /// A new instance named after `prefix` (made unique), logging off.
    ///
    /// # Panics
    /// If the FMU refuses, with what it logged.
    pub fn instantiate(&self, prefix: &str) -> Fmu {
        let prefix = format!("{}:{prefix}", self.id);
        Fmu::try_instantiate(self.api, &prefix, self.guid(), &self.resources, false)
            .unwrap_or_else(|log| panic!("{}: fmi2Instantiate refused: {log:?}", self.id))
    }

    /// Whether the description declares Model Exchange.
    pub fn model_exchange(&self) -> bool {
        self.description.has_model_exchange
    }

    /// A new Model Exchange instance named after `prefix` (made unique), logging off.
    ///
    /// # Panics
    /// If the FMU refuses, with what it logged.
    pub fn instantiate_me(&self, prefix: &str) -> Fmu {
        let prefix = format!("{}:{prefix}", self.id);
        Fmu::try_instantiate_as(
            self.api,
            fmi_sys::fmi2::fmi2Type_fmi2ModelExchange,
            &prefix,
            self.guid(),
            &self.resources,
            false,
        )
        .unwrap_or_else(|log| panic!("{}: fmi2Instantiate(ME) refused: {log:?}", self.id))
    }

    /// The number of continuous states (the description's `<Derivatives>`).
    pub fn continuous_states(&self) -> usize {
        self.description.derivatives.len()
    }

    /// `numberOfEventIndicators` (0 when absent).
    pub fn event_indicators(&self) -> usize {
        self.description
            .number_of_event_indicators
            .as_deref()
            .map_or(0, |n| {
                n.trim()
                    .parse()
                    .unwrap_or_else(|_| panic!("{}: numberOfEventIndicators {n:?}", self.id))
            })
    }

    /// A new instance, set up at t = 0 and initialised with every start value.
    pub fn initialized(&self, prefix: &str) -> Fmu {
        let f = self.instantiate(prefix);
        f.init();
        f
    }

    /// The communication step a master should use: the description's DefaultExperiment
    /// stepSize (an FMU may refuse others, e.g. a sampled controller).
    ///
    /// # Panics
    /// If the description declares none.
    pub fn step_size(&self) -> f64 {
        self.description
            .default_experiment
            .as_ref()
            .and_then(|d| d.step_size.as_deref())
            .and_then(|s| s.parse().ok())
            .unwrap_or_else(|| panic!("{}: no DefaultExperiment stepSize", self.id))
    }

    /// The variables of type `ty` ("Real", "Integer", "Boolean", "String") with `causality`.
    pub fn variables(&self, ty: &str, causality: &str) -> Vec<&Variable> {
        self.description
            .variables
            .iter()
            .filter(|v| v.type_name == ty && v.causality == causality)
            .collect()
    }

    /// The Real inputs.
    pub fn real_inputs(&self) -> Vec<&Variable> {
        self.variables("Real", "input")
    }

    /// The value references of the Real outputs.
    pub fn real_outputs(&self) -> Vec<u32> {
        self.variables("Real", "output")
            .iter()
            .map(|v| v.value_reference)
            .collect()
    }

    /// The variables of type `ty` a master may set before initialisation: parameters and
    /// inputs.
    pub fn settable(&self, ty: &str) -> Vec<&Variable> {
        self.description
            .variables
            .iter()
            .filter(|v| v.type_name == ty && matches!(v.causality.as_str(), "parameter" | "input"))
            .collect()
    }

    /// A value reference the description does not use.
    pub fn unknown_vr(&self) -> u32 {
        let used = |r: u32| {
            self.description
                .variables
                .iter()
                .any(|v| v.value_reference == r)
        };
        (999..).find(|&r| !used(r)).expect("a free value reference")
    }

    /// The variable of `vr`.
    ///
    /// # Panics
    /// If the description has none.
    pub fn variable(&self, vr: u32, ty: &str) -> &Variable {
        self.description
            .variables
            .iter()
            .find(|v| v.value_reference == vr && v.type_name == ty)
            .unwrap_or_else(|| panic!("{}: no {ty} variable of vr {vr}", self.id))
    }
}

/// A declared number (start, min, max) of a variable, parsed.
pub fn number<T: std::str::FromStr>(v: &Variable, what: &str, x: &Option<String>) -> Option<T> {
    x.as_deref().map(|s| {
        s.parse()
            .unwrap_or_else(|_| panic!("{}: {what} {s:?} is not a number", v.name))
    })
}

/// The declared start value of a Real (0 when it declares none, as FMI 2.0 defaults it).
pub fn real_start(v: &Variable) -> f64 {
    number(v, "start", &v.start).unwrap_or(0.0)
}

/// Every FMU of the workspace, packed and loaded once per process, in discovery order.
///
/// # Panics
/// If discovery, packing or loading fails.
pub fn every_fmu() -> &'static [Subject] {
    static ALL: OnceLock<Vec<Subject>> = OnceLock::new();
    ALL.get_or_init(|| {
        packed::workspace_fmus()
            .iter()
            .map(|p: &FmuPackage| {
                let id = p.model_identifier();
                Subject::load(id, &packed::packed_fmu(id)).unwrap_or_else(|e| panic!("{e}"))
            })
            .collect()
    })
}

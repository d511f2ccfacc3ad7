//! The FMU the harness drives: a table of its exported FMI 2.0 functions ([`Api`]) and what
//! its description declares ([`Description`], from the tables its build script generated or
//! from the `modelDescription.xml` itself).
//!
//! The functions are the FMU's C entry points, taken either from the FMU crate a fuzz target
//! links ([`linked_api!`](crate::linked_api)) or from its shared library loaded at run time
//! ([`Api::load`]). The replay test loads them: one binary must not link two FMU crates,
//! whose `#[no_mangle]` `fmi2…` symbols share their names (the linker takes the first it
//! meets, so one FMU's tests would silently call another's functions).

use std::path::Path;

use fmi2_export::{Causality, Model, Type, Variable};
use fmi_sys::fmi2::*;

/// One FMU's FMI 2.0 Co-Simulation functions, each the C function of the standard whose name
/// it has in snake case (`do_step` is `fmi2DoStep`), with its signature and safety contract.
#[allow(missing_docs)] // each field is the fmi2 function it is named after
#[derive(Clone, Copy)]
pub struct Api {
    pub set_debug_logging:
        unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    pub instantiate: unsafe extern "C" fn(
        fmi2String,
        fmi2Type,
        fmi2String,
        fmi2String,
        *const fmi2CallbackFunctions,
        fmi2Boolean,
        fmi2Boolean,
    ) -> fmi2Component,
    pub free_instance: unsafe extern "C" fn(fmi2Component),
    pub setup_experiment: unsafe extern "C" fn(
        fmi2Component,
        fmi2Boolean,
        fmi2Real,
        fmi2Real,
        fmi2Boolean,
        fmi2Real,
    ) -> fmi2Status,
    pub enter_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub exit_initialization_mode: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub terminate: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub reset: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub get_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub get_integer: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Integer,
    ) -> fmi2Status,
    pub get_boolean: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2Boolean,
    ) -> fmi2Status,
    pub get_string: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *mut fmi2String,
    ) -> fmi2Status,
    pub set_real: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
    ) -> fmi2Status,
    pub set_integer: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
    ) -> fmi2Status,
    pub set_boolean: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Boolean,
    ) -> fmi2Status,
    pub set_string: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2String,
    ) -> fmi2Status,
    pub get_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub set_fmu_state: unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    pub free_fmu_state: unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    pub serialized_fmu_state_size:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    pub serialize_fmu_state:
        unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    pub deserialize_fmu_state: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2Byte,
        usize,
        *mut fmi2FMUstate,
    ) -> fmi2Status,
    pub get_directional_derivative: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2ValueReference,
        usize,
        *const fmi2Real,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub set_real_input_derivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *const fmi2Real,
    ) -> fmi2Status,
    pub get_real_output_derivatives: unsafe extern "C" fn(
        fmi2Component,
        *const fmi2ValueReference,
        usize,
        *const fmi2Integer,
        *mut fmi2Real,
    ) -> fmi2Status,
    pub do_step: unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    pub cancel_step: unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    pub get_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
    pub get_real_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status,
    pub get_integer_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status,
    pub get_boolean_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status,
    pub get_string_status:
        unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
}

impl Api {
    /// The functions of the shared library `lib`.
    ///
    /// # Errors
    /// When a function is missing, naming it.
    ///
    /// # Safety
    /// `lib` must be an FMI 2.0 Co-Simulation library: the symbols are taken to have the
    /// standard's signatures.
    pub unsafe fn from_library(lib: &'static libloading::Library) -> Result<Api, String> {
        unsafe fn sym<T: Copy>(
            lib: &'static libloading::Library,
            name: &[u8],
        ) -> Result<T, String> {
            lib.get::<T>(name).map(|s| *s).map_err(|e| {
                format!(
                    "Api::from_library: no {}: {e}",
                    String::from_utf8_lossy(&name[..name.len() - 1])
                )
            })
        }
        Ok(Api {
            set_debug_logging: sym(lib, b"fmi2SetDebugLogging\0")?,
            instantiate: sym(lib, b"fmi2Instantiate\0")?,
            free_instance: sym(lib, b"fmi2FreeInstance\0")?,
            setup_experiment: sym(lib, b"fmi2SetupExperiment\0")?,
            enter_initialization_mode: sym(lib, b"fmi2EnterInitializationMode\0")?,
            exit_initialization_mode: sym(lib, b"fmi2ExitInitializationMode\0")?,
            terminate: sym(lib, b"fmi2Terminate\0")?,
            reset: sym(lib, b"fmi2Reset\0")?,
            get_real: sym(lib, b"fmi2GetReal\0")?,
            get_integer: sym(lib, b"fmi2GetInteger\0")?,
            get_boolean: sym(lib, b"fmi2GetBoolean\0")?,
            get_string: sym(lib, b"fmi2GetString\0")?,
            set_real: sym(lib, b"fmi2SetReal\0")?,
            set_integer: sym(lib, b"fmi2SetInteger\0")?,
            set_boolean: sym(lib, b"fmi2SetBoolean\0")?,
            set_string: sym(lib, b"fmi2SetString\0")?,
            get_fmu_state: sym(lib, b"fmi2GetFMUstate\0")?,
            set_fmu_state: sym(lib, b"fmi2SetFMUstate\0")?,
            free_fmu_state: sym(lib, b"fmi2FreeFMUstate\0")?,
            serialized_fmu_state_size: sym(lib, b"fmi2SerializedFMUstateSize\0")?,
            serialize_fmu_state: sym(lib, b"fmi2SerializeFMUstate\0")?,
            deserialize_fmu_state: sym(lib, b"fmi2DeSerializeFMUstate\0")?,
            get_directional_derivative: sym(lib, b"fmi2GetDirectionalDerivative\0")?,
            set_real_input_derivatives: sym(lib, b"fmi2SetRealInputDerivatives\0")?,
            get_real_output_derivatives: sym(lib, b"fmi2GetRealOutputDerivatives\0")?,
            do_step: sym(lib, b"fmi2DoStep\0")?,
            cancel_step: sym(lib, b"fmi2CancelStep\0")?,
            get_status: sym(lib, b"fmi2GetStatus\0")?,
            get_real_status: sym(lib, b"fmi2GetRealStatus\0")?,
            get_integer_status: sym(lib, b"fmi2GetIntegerStatus\0")?,
            get_boolean_status: sym(lib, b"fmi2GetBooleanStatus\0")?,
            get_string_status: sym(lib, b"fmi2GetStringStatus\0")?,
        })
    }

    /// Loads the shared library at `path` for the rest of the process and takes its functions.
    ///
    /// # Errors
    /// When it does not load or lacks a function, naming the path.
    ///
    /// # Safety
    /// As [`Api::from_library`]; loading runs the library's initialisers.
    pub unsafe fn load(path: &Path) -> Result<Api, String> {
        let lib = libloading::Library::new(path)
            .map_err(|e| format!("Api::load: {}: {e}", path.display()))?;
        // Kept loaded: instances and states of the harness point into it until the end.
        let lib: &'static libloading::Library = Box::leak(Box::new(lib));
        Self::from_library(lib).map_err(|e| format!("{e} in {}", path.display()))
    }
}

/// The [`Api`] of the FMU crate `$fmu_crate` linked into this binary (its exported `fmi2…`
/// functions); for a fuzz target, which links one FMU.
#[macro_export]
macro_rules! linked_api {
    ($fmu_crate:ident) => {
        $crate::fuzz::Api {
            set_debug_logging: $fmu_crate::fmi2SetDebugLogging,
            instantiate: $fmu_crate::fmi2Instantiate,
            free_instance: $fmu_crate::fmi2FreeInstance,
            setup_experiment: $fmu_crate::fmi2SetupExperiment,
            enter_initialization_mode: $fmu_crate::fmi2EnterInitializationMode,
            exit_initialization_mode: $fmu_crate::fmi2ExitInitializationMode,
            terminate: $fmu_crate::fmi2Terminate,
            reset: $fmu_crate::fmi2Reset,
            get_real: $fmu_crate::fmi2GetReal,
            get_integer: $fmu_crate::fmi2GetInteger,
            get_boolean: $fmu_crate::fmi2GetBoolean,
            get_string: $fmu_crate::fmi2GetString,
            set_real: $fmu_crate::fmi2SetReal,
            set_integer: $fmu_crate::fmi2SetInteger,
            set_boolean: $fmu_crate::fmi2SetBoolean,
            set_string: $fmu_crate::fmi2SetString,
            get_fmu_state: $fmu_crate::fmi2GetFMUstate,
            set_fmu_state: $fmu_crate::fmi2SetFMUstate,
            free_fmu_state: $fmu_crate::fmi2FreeFMUstate,
            serialized_fmu_state_size: $fmu_crate::fmi2SerializedFMUstateSize,
            serialize_fmu_state: $fmu_crate::fmi2SerializeFMUstate,
            deserialize_fmu_state: $fmu_crate::fmi2DeSerializeFMUstate,
            get_directional_derivative: $fmu_crate::fmi2GetDirectionalDerivative,
            set_real_input_derivatives: $fmu_crate::fmi2SetRealInputDerivatives,
            get_real_output_derivatives: $fmu_crate::fmi2GetRealOutputDerivatives,
            do_step: $fmu_crate::fmi2DoStep,
            cancel_step: $fmu_crate::fmi2CancelStep,
            get_status: $fmu_crate::fmi2GetStatus,
            get_real_status: $fmu_crate::fmi2GetRealStatus,
            get_integer_status: $fmu_crate::fmi2GetIntegerStatus,
            get_boolean_status: $fmu_crate::fmi2GetBooleanStatus,
            get_string_status: $fmu_crate::fmi2GetStringStatus,
        }
    };
}

/// The [`FuzzFmu`] of the FMU crate `$fmu_crate` linked into this binary, whose model type is
/// `$model`: its exported functions and its generated tables, made once per process. For a
/// fuzz target, which links one FMU crate (and testkit without its `plant` feature).
#[macro_export]
macro_rules! linked_fmu {
    ($fmu_crate:ident, $model:ty) => {{
        static FMU: ::std::sync::OnceLock<$crate::fuzz::FuzzFmu> = ::std::sync::OnceLock::new();
        *FMU.get_or_init(|| $crate::fuzz::FuzzFmu {
            description: $crate::fuzz::Description::of::<$model>(),
            api: $crate::linked_api!($fmu_crate),
        })
    }};
}

/// One variable as the harness uses it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Var {
    /// The name.
    pub name: &'static str,
    /// The value reference.
    pub vr: u32,
    /// The type.
    pub ty: Type,
    /// The causality.
    pub causality: Causality,
    /// An Integer's declared lower bound.
    pub min: Option<i32>,
}

/// What the harness takes from an FMU's description.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Description {
    /// The Co-Simulation model identifier (also the name `fmu_discovery` reports).
    pub model_identifier: &'static str,
    /// The description's GUID, which fmi2Instantiate must be given.
    pub guid: &'static str,
    /// The variables, in the description's order.
    pub variables: &'static [Var],
    /// The description's log categories.
    pub log_categories: &'static [&'static str],
    /// The serialized state's first 12 bytes: its 8-byte magic and format version (u32 LE).
    pub state_prefix: [u8; 12],
    /// Whether the description declares Model Exchange (fmi2Instantiate must then accept
    /// fmi2ModelExchange).
    pub model_exchange: bool,
}

/// `v`, kept for the rest of the process (descriptions are made a few times per process).
fn leak<T>(v: Vec<T>) -> &'static [T] {
    Vec::leak(v)
}

impl Description {
    /// The tables generated for model `M` by its build script (for a fuzz target, which links
    /// the one FMU crate it fuzzes).
    pub fn of<M: Model>() -> Description {
        let mut state_prefix = [0u8; 12];
        state_prefix[..8].copy_from_slice(&M::STATE_MAGIC);
        state_prefix[8..].copy_from_slice(&M::STATE_FORMAT_VERSION.to_le_bytes());
        Description {
            model_identifier: M::MODEL_IDENTIFIER,
            guid: M::GUID,
            variables: leak(M::VARIABLES.iter().map(Var::from).collect()),
            log_categories: M::LOG_CATEGORIES,
            state_prefix,
            model_exchange: M::DESCRIPTION.model_exchange,
        }
    }

    /// The description in `xml` (a `modelDescription.xml`, whose guid the build checked is
    /// the binary's), the state prefix still unknown (zero): [`Description::state_prefix`]
    /// is learnt from a state the FMU writes.
    ///
    /// # Errors
    /// When the text does not parse, or a variable's type, causality or bound is not one the
    /// glue serves, naming it.
    pub fn parse(xml: &str) -> Result<Description, String> {
        let md = fmi2_description::ModelDescription::parse(xml)
            .map_err(|e| format!("Description::parse: {e}"))?;
        let text = |s: String| -> &'static str { String::leak(s) };
        let variables = md
            .variables
            .iter()
            .map(|v| {
                let fault = |what: &str| format!("Description::parse: {} has {what}", v.name);
                let ty = match v.type_name.as_str() {
                    "Real" => Type::Real,
                    "Integer" => Type::Integer,
                    "Boolean" => Type::Boolean,
                    t => return Err(fault(&format!("type {t}"))),
                };
                let causality = match v.causality.as_str() {
                    "parameter" => Causality::Parameter,
                    "calculatedParameter" => Causality::CalculatedParameter,
                    "input" => Causality::Input,
                    "output" => Causality::Output,
                    "local" => Causality::Local,
                    "independent" => Causality::Independent,
                    c => return Err(fault(&format!("causality {c}"))),
                };
                let min = match (ty, &v.min) {
                    (Type::Integer, Some(m)) => {
                        Some(m.parse().map_err(|_| fault(&format!("min {m:?}")))?)
                    }
                    _ => None,
                };
                Ok(Var {
                    name: text(v.name.clone()),
                    vr: v.value_reference,
                    ty,
                    causality,
                    min,
                })
            })
            .collect::<Result<Vec<Var>, String>>()?;
        Ok(Description {
            model_identifier: text(
                md.cs_model_identifier
                    .clone()
                    .ok_or("Description::parse: the description declares no <CoSimulation>")?,
            ),
            guid: text(md.guid.clone()),
            variables: leak(variables),
            log_categories: leak(md.log_categories.into_iter().map(|c| text(c.0)).collect()),
            state_prefix: [0; 12],
            model_exchange: md.has_model_exchange,
        })
    }
}

impl From<&Variable> for Var {
    fn from(v: &Variable) -> Var {
        Var {
            name: v.name,
            vr: v.vr,
            ty: v.ty,
            causality: v.causality,
            // The glue keeps every bound as an f64; an Integer's is a whole number in i32.
            min: match v.ty {
                Type::Integer => v.min.map(|m| m as i32),
                _ => None,
            },
        }
    }
}

/// One FMU as the harness sees it: its description's tables and its functions.
#[derive(Clone, Copy)]
pub struct FuzzFmu {
    /// The tables.
    pub description: Description,
    /// The functions.
    pub api: Api,
}

impl FuzzFmu {
    /// The model identifier.
    pub fn model_identifier(&self) -> &'static str {
        self.description.model_identifier
    }

    /// The variables.
    pub fn variables(&self) -> &'static [Var] {
        self.description.variables
    }

    /// The value references of the variables of type `ty` and causality `causality`, in the
    /// description's order.
    pub fn vrs(&self, ty: Type, causality: Causality) -> Vec<u32> {
        self.variables()
            .iter()
            .filter(|v| v.ty == ty && v.causality == causality)
            .map(|v| v.vr)
            .collect()
    }

    /// Every Real output (the values a master reads after each step).
    pub fn outputs(&self) -> Vec<u32> {
        self.vrs(Type::Real, Causality::Output)
    }

    /// The header the glue writes before a serialized state's payload of `payload.len()` bytes
    /// (`magic | format version (u32 LE) | GUID | payload length (u64 LE)`), then the payload.
    pub fn with_header(&self, payload: &[u8]) -> Vec<u8> {
        let d = &self.description;
        let mut out = Vec::with_capacity(payload.len() + 64);
        out.extend_from_slice(&d.state_prefix);
        out.extend_from_slice(d.guid.as_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(payload);
        out
    }
}

//! The table of an FMU's FMI 2.0 Co-Simulation functions the master calls through: filled
//! either from an FMU crate's exports linked into the test ([`in_process_functions!`]) or from
//! the shared library of its packed archive ([`Functions::from_binding`]), so the one master
//! drives both the same way.

use fmi_sys::fmi2::*;

/// Every function of the FMI 2.0 common and Co-Simulation interfaces, as fmi-sys types them
/// (`Option`: a library may lack one; [`Functions::missing`] names those).
#[allow(non_snake_case, missing_docs)] // the fields are the FMI functions' own names
#[derive(Clone, Copy, Debug)]
pub struct Functions {
    pub fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
    pub fmi2GetVersion: fmi2GetVersionTYPE,
    pub fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
    pub fmi2Instantiate: fmi2InstantiateTYPE,
    pub fmi2FreeInstance: fmi2FreeInstanceTYPE,
    pub fmi2SetupExperiment: fmi2SetupExperimentTYPE,
    pub fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
    pub fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
    pub fmi2Terminate: fmi2TerminateTYPE,
    pub fmi2Reset: fmi2ResetTYPE,
    pub fmi2GetReal: fmi2GetRealTYPE,
    pub fmi2GetInteger: fmi2GetIntegerTYPE,
    pub fmi2GetBoolean: fmi2GetBooleanTYPE,
    pub fmi2GetString: fmi2GetStringTYPE,
    pub fmi2SetReal: fmi2SetRealTYPE,
    pub fmi2SetInteger: fmi2SetIntegerTYPE,
    pub fmi2SetBoolean: fmi2SetBooleanTYPE,
    pub fmi2SetString: fmi2SetStringTYPE,
    pub fmi2GetFMUstate: fmi2GetFMUstateTYPE,
    pub fmi2SetFMUstate: fmi2SetFMUstateTYPE,
    pub fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
    pub fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
    pub fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
    pub fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
    pub fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
    pub fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
    pub fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
    pub fmi2DoStep: fmi2DoStepTYPE,
    pub fmi2CancelStep: fmi2CancelStepTYPE,
    pub fmi2GetStatus: fmi2GetStatusTYPE,
    pub fmi2GetRealStatus: fmi2GetRealStatusTYPE,
    pub fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
    pub fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
    pub fmi2GetStringStatus: fmi2GetStringStatusTYPE,
}

/// Calls `$f` of a [`Functions`] table: `fmi!(table.fmi2DoStep)(c, t, h, 1)`.
///
/// # Panics
/// If the table lacks the function (a library without that symbol), naming it.
#[macro_export]
macro_rules! fmi {
    ($table:ident . $f:ident) => {
        $table
            .$f
            .expect(concat!(stringify!($f), " is missing from the FMU"))
    };
}

/// Builds a [`Functions`] table of the `fmi2…` functions in scope where it is invoked: an FMU
/// crate's exports (`use flexible_link_controller::*;`), linked into the test. Each FMU crate
/// exports the same names, so the table cannot be built here.
#[macro_export]
macro_rules! in_process_functions {
    () => {
        $crate::Functions {
            fmi2GetTypesPlatform: Some(fmi2GetTypesPlatform),
            fmi2GetVersion: Some(fmi2GetVersion),
            fmi2SetDebugLogging: Some(fmi2SetDebugLogging),
            fmi2Instantiate: Some(fmi2Instantiate),
            fmi2FreeInstance: Some(fmi2FreeInstance),
            fmi2SetupExperiment: Some(fmi2SetupExperiment),
            fmi2EnterInitializationMode: Some(fmi2EnterInitializationMode),
            fmi2ExitInitializationMode: Some(fmi2ExitInitializationMode),
            fmi2Terminate: Some(fmi2Terminate),
            fmi2Reset: Some(fmi2Reset),
            fmi2GetReal: Some(fmi2GetReal),
            fmi2GetInteger: Some(fmi2GetInteger),
            fmi2GetBoolean: Some(fmi2GetBoolean),
            fmi2GetString: Some(fmi2GetString),
            fmi2SetReal: Some(fmi2SetReal),
            fmi2SetInteger: Some(fmi2SetInteger),
            fmi2SetBoolean: Some(fmi2SetBoolean),
            fmi2SetString: Some(fmi2SetString),
            fmi2GetFMUstate: Some(fmi2GetFMUstate),
            fmi2SetFMUstate: Some(fmi2SetFMUstate),
            fmi2FreeFMUstate: Some(fmi2FreeFMUstate),
            fmi2SerializedFMUstateSize: Some(fmi2SerializedFMUstateSize),
            fmi2SerializeFMUstate: Some(fmi2SerializeFMUstate),
            fmi2DeSerializeFMUstate: Some(fmi2DeSerializeFMUstate),
            fmi2GetDirectionalDerivative: Some(fmi2GetDirectionalDerivative),
            fmi2SetRealInputDerivatives: Some(fmi2SetRealInputDerivatives),
            fmi2GetRealOutputDerivatives: Some(fmi2GetRealOutputDerivatives),
            fmi2DoStep: Some(fmi2DoStep),
            fmi2CancelStep: Some(fmi2CancelStep),
            fmi2GetStatus: Some(fmi2GetStatus),
            fmi2GetRealStatus: Some(fmi2GetRealStatus),
            fmi2GetIntegerStatus: Some(fmi2GetIntegerStatus),
            fmi2GetBooleanStatus: Some(fmi2GetBooleanStatus),
            fmi2GetStringStatus: Some(fmi2GetStringStatus),
        }
    };
}

impl Functions {
    /// The functions of a library fmi-sys loaded (`None` for a symbol it lacks).
    pub fn from_binding(b: &Fmi2Binding) -> Functions {
        macro_rules! take {
            ($($f:ident),*) => {
                Functions { $($f: b.$f.as_ref().ok().copied(),)* }
            };
        }
        take!(
            fmi2GetTypesPlatform,
            fmi2GetVersion,
            fmi2SetDebugLogging,
            fmi2Instantiate,
            fmi2FreeInstance,
            fmi2SetupExperiment,
            fmi2EnterInitializationMode,
            fmi2ExitInitializationMode,
            fmi2Terminate,
            fmi2Reset,
            fmi2GetReal,
            fmi2GetInteger,
            fmi2GetBoolean,
            fmi2GetString,
            fmi2SetReal,
            fmi2SetInteger,
            fmi2SetBoolean,
            fmi2SetString,
            fmi2GetFMUstate,
            fmi2SetFMUstate,
            fmi2FreeFMUstate,
            fmi2SerializedFMUstateSize,
            fmi2SerializeFMUstate,
            fmi2DeSerializeFMUstate,
            fmi2GetDirectionalDerivative,
            fmi2SetRealInputDerivatives,
            fmi2GetRealOutputDerivatives,
            fmi2DoStep,
            fmi2CancelStep,
            fmi2GetStatus,
            fmi2GetRealStatus,
            fmi2GetIntegerStatus,
            fmi2GetBooleanStatus,
            fmi2GetStringStatus
        )
    }

    /// The names of the functions the table lacks (empty for a complete Co-Simulation FMU).
    pub fn missing(&self) -> Vec<&'static str> {
        let mut out = Vec::new();
        macro_rules! check {
            ($($f:ident),*) => {
                $(if self.$f.is_none() { out.push(stringify!($f)); })*
            };
        }
        check!(
            fmi2GetTypesPlatform,
            fmi2GetVersion,
            fmi2SetDebugLogging,
            fmi2Instantiate,
            fmi2FreeInstance,
            fmi2SetupExperiment,
            fmi2EnterInitializationMode,
            fmi2ExitInitializationMode,
            fmi2Terminate,
            fmi2Reset,
            fmi2GetReal,
            fmi2GetInteger,
            fmi2GetBoolean,
            fmi2GetString,
            fmi2SetReal,
            fmi2SetInteger,
            fmi2SetBoolean,
            fmi2SetString,
            fmi2GetFMUstate,
            fmi2SetFMUstate,
            fmi2FreeFMUstate,
            fmi2SerializedFMUstateSize,
            fmi2SerializeFMUstate,
            fmi2DeSerializeFMUstate,
            fmi2GetDirectionalDerivative,
            fmi2SetRealInputDerivatives,
            fmi2GetRealOutputDerivatives,
            fmi2DoStep,
            fmi2CancelStep,
            fmi2GetStatus,
            fmi2GetRealStatus,
            fmi2GetIntegerStatus,
            fmi2GetBooleanStatus,
            fmi2GetStringStatus
        );
        out
    }
}

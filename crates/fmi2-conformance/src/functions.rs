//! The table of an FMU's FMI 2.0 functions (common, Co-Simulation, Model Exchange) the master
//! calls through: filled either from an FMU crate's exports linked into the test
//! ([`in_process_functions!`]) or from the shared library of its packed archive
//! ([`Functions::from_binding`]), so the one master drives both the same way.

use fmi_sys::fmi2::*;

/// Hands the one list of the FMI 2.0 common, Co-Simulation and Model Exchange functions, `name: fmi-sys type`
/// pairs, to the macro named by its argument: the table's fields, its fill from a linked FMU
/// and from a loaded library, and its check for missing symbols all expand it, so a function
/// is named once.
#[doc(hidden)]
#[macro_export]
macro_rules! with_fmi2_functions {
    ($($callback:tt)+) => {
        $($callback)+! {
            fmi2GetTypesPlatform: fmi2GetTypesPlatformTYPE,
            fmi2GetVersion: fmi2GetVersionTYPE,
            fmi2SetDebugLogging: fmi2SetDebugLoggingTYPE,
            fmi2Instantiate: fmi2InstantiateTYPE,
            fmi2FreeInstance: fmi2FreeInstanceTYPE,
            fmi2SetupExperiment: fmi2SetupExperimentTYPE,
            fmi2EnterInitializationMode: fmi2EnterInitializationModeTYPE,
            fmi2ExitInitializationMode: fmi2ExitInitializationModeTYPE,
            fmi2Terminate: fmi2TerminateTYPE,
            fmi2Reset: fmi2ResetTYPE,
            fmi2GetReal: fmi2GetRealTYPE,
            fmi2GetInteger: fmi2GetIntegerTYPE,
            fmi2GetBoolean: fmi2GetBooleanTYPE,
            fmi2GetString: fmi2GetStringTYPE,
            fmi2SetReal: fmi2SetRealTYPE,
            fmi2SetInteger: fmi2SetIntegerTYPE,
            fmi2SetBoolean: fmi2SetBooleanTYPE,
            fmi2SetString: fmi2SetStringTYPE,
            fmi2GetFMUstate: fmi2GetFMUstateTYPE,
            fmi2SetFMUstate: fmi2SetFMUstateTYPE,
            fmi2FreeFMUstate: fmi2FreeFMUstateTYPE,
            fmi2SerializedFMUstateSize: fmi2SerializedFMUstateSizeTYPE,
            fmi2SerializeFMUstate: fmi2SerializeFMUstateTYPE,
            fmi2DeSerializeFMUstate: fmi2DeSerializeFMUstateTYPE,
            fmi2GetDirectionalDerivative: fmi2GetDirectionalDerivativeTYPE,
            fmi2SetRealInputDerivatives: fmi2SetRealInputDerivativesTYPE,
            fmi2GetRealOutputDerivatives: fmi2GetRealOutputDerivativesTYPE,
            fmi2DoStep: fmi2DoStepTYPE,
            fmi2CancelStep: fmi2CancelStepTYPE,
            fmi2GetStatus: fmi2GetStatusTYPE,
            fmi2GetRealStatus: fmi2GetRealStatusTYPE,
            fmi2GetIntegerStatus: fmi2GetIntegerStatusTYPE,
            fmi2GetBooleanStatus: fmi2GetBooleanStatusTYPE,
            fmi2GetStringStatus: fmi2GetStringStatusTYPE,
            fmi2EnterEventMode: fmi2EnterEventModeTYPE,
            fmi2NewDiscreteStates: fmi2NewDiscreteStatesTYPE,
            fmi2EnterContinuousTimeMode: fmi2EnterContinuousTimeModeTYPE,
            fmi2CompletedIntegratorStep: fmi2CompletedIntegratorStepTYPE,
            fmi2SetTime: fmi2SetTimeTYPE,
            fmi2SetContinuousStates: fmi2SetContinuousStatesTYPE,
            fmi2GetDerivatives: fmi2GetDerivativesTYPE,
            fmi2GetEventIndicators: fmi2GetEventIndicatorsTYPE,
            fmi2GetContinuousStates: fmi2GetContinuousStatesTYPE,
            fmi2GetNominalsOfContinuousStates: fmi2GetNominalsOfContinuousStatesTYPE
        }
    };
}

/// The table's definition, from the list.
macro_rules! define_functions {
    ($($f:ident: $t:ident),*) => {
        /// Every function of the FMI 2.0 common, Co-Simulation and Model Exchange interfaces
        /// (the glue exports all of them from every FMU), as fmi-sys types
        /// them (`Option`: a library may lack one; [`Functions::missing`] names those).
        #[allow(non_snake_case, missing_docs)] // the fields are the FMI functions' own names
        #[derive(Clone, Copy, Debug)]
        pub struct Functions {
            $(pub $f: $t,)*
        }
    };
}

with_fmi2_functions!(define_functions);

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
        $crate::with_fmi2_functions!($crate::in_process_table)
    };
}

/// The body of [`in_process_functions!`]: every listed function, as found where it is invoked.
#[doc(hidden)]
#[macro_export]
macro_rules! in_process_table {
    ($($f:ident: $t:ident),*) => {
        $crate::Functions { $($f: Some($f),)* }
    };
}

impl Functions {
    /// The functions of a library fmi-sys loaded (`None` for a symbol it lacks).
    pub fn from_binding(b: &Fmi2Binding) -> Functions {
        macro_rules! take {
            ($($f:ident: $t:ident),*) => {
                Functions { $($f: b.$f.as_ref().ok().copied(),)* }
            };
        }
        with_fmi2_functions!(take)
    }

    /// The names of the functions the table lacks (empty for an FMU of the glue).
    pub fn missing(&self) -> Vec<&'static str> {
        let mut out = Vec::new();
        macro_rules! check {
            ($($f:ident: $t:ident),*) => {
                $(if self.$f.is_none() { out.push(stringify!($f)); })*
            };
        }
        with_fmi2_functions!(check);
        out
    }
}

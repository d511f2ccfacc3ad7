//! The Co-Simulation state machine and the one table of which function may be called in which
//! state (FMI 2.0 §4.2.4).

use serde::{Deserialize, Serialize};

/// The Co-Simulation state machine. Steps are synchronous, so there is no stepInProgress; a
/// failed step leads to `Error`, a caught panic to `Fatal`.
///
/// The variant order is part of the serialized state format (postcard writes the index).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
    /// A call failed: only getters, states, fmi2Reset and fmi2FreeInstance are allowed.
    Error,
    /// An internal error: only fmi2FreeInstance is allowed.
    Fatal,
}

use Phase::{Error, InitializationMode, Instantiated, StepComplete, Terminated};

const NOT_FATAL: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
];
const GETTABLE: &[Phase] = &[InitializationMode, StepComplete, Terminated, Error];
const SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
const AFTER_INIT: &[Phase] = &[StepComplete, Terminated, Error];
const INSTANTIATED: &[Phase] = &[Instantiated];
const INITIALIZING: &[Phase] = &[InitializationMode];
const STEPPING: &[Phase] = &[StepComplete];

/// Declares [`Function`] with each variant's C name and allowed states, in one table.
macro_rules! functions {
    ($($name:ident => $allowed:expr,)*) => {
        /// An exported function that runs behind the guard (all but fmi2GetTypesPlatform,
        /// fmi2GetVersion, fmi2Instantiate and fmi2FreeInstance).
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum Function {
            $(
                #[doc = concat!("`fmi2", stringify!($name), "`")]
                $name,
            )*
        }

        impl Function {
            /// The C name, as logged.
            pub fn name(self) -> &'static str {
                match self {
                    $(Function::$name => concat!("fmi2", stringify!($name)),)*
                }
            }

            /// The states in which the function may be called.
            pub fn allowed(self) -> &'static [Phase] {
                match self {
                    $(Function::$name => $allowed,)*
                }
            }
        }
    };
}

functions! {
    SetDebugLogging => NOT_FATAL,
    SetupExperiment => INSTANTIATED,
    EnterInitializationMode => INSTANTIATED,
    ExitInitializationMode => INITIALIZING,
    Terminate => STEPPING,
    Reset => NOT_FATAL,
    GetReal => GETTABLE,
    GetInteger => GETTABLE,
    GetBoolean => GETTABLE,
    GetString => GETTABLE,
    SetReal => SETTABLE,
    SetInteger => SETTABLE,
    SetBoolean => SETTABLE,
    SetString => SETTABLE,
    GetFMUstate => NOT_FATAL,
    SetFMUstate => NOT_FATAL,
    FreeFMUstate => NOT_FATAL,
    SerializedFMUstateSize => NOT_FATAL,
    SerializeFMUstate => NOT_FATAL,
    DeSerializeFMUstate => NOT_FATAL,
    GetDirectionalDerivative => GETTABLE,
    GetRealOutputDerivatives => AFTER_INIT,
    CancelStep => NOT_FATAL,
    SetRealInputDerivatives => SETTABLE,
    DoStep => STEPPING,
    GetStatus => AFTER_INIT,
    GetRealStatus => AFTER_INIT,
    GetIntegerStatus => AFTER_INIT,
    GetBooleanStatus => AFTER_INIT,
    GetStringStatus => AFTER_INIT,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_the_c_names() {
        assert_eq!(
            Function::DeSerializeFMUstate.name(),
            "fmi2DeSerializeFMUstate"
        );
        assert_eq!(Function::GetReal.name(), "fmi2GetReal");
    }

    #[test]
    fn no_function_but_free_instance_runs_in_fatal() {
        for f in [Function::Reset, Function::GetReal, Function::SetFMUstate] {
            assert!(!f.allowed().contains(&Phase::Fatal), "{f:?}");
        }
        assert!(Function::DoStep.allowed() == [Phase::StepComplete]);
    }
}

//! The state machine of both interfaces and the one table of which function may be called in
//! which state and by an instance of which interface (FMI 2.0 §4.2.4 for Co-Simulation,
//! §3.2.3 for Model Exchange).

use serde::{Deserialize, Serialize};

/// The interface an instance was made for (fmi2Instantiate's fmuType).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interface {
    /// fmi2CoSimulation: the FMU steps itself with fmi2DoStep.
    CoSimulation,
    /// fmi2ModelExchange: the master integrates the continuous states and handles events.
    ModelExchange,
}

/// The state machine of both interfaces. Co-Simulation steps are synchronous, so there is no
/// stepInProgress; a failed call leads to `Error`, a caught panic to `Fatal`. Model Exchange
/// leaves initialisation for `EventMode` and alternates it with `ContinuousTimeMode`;
/// Co-Simulation leaves it for `StepComplete`.
///
/// The variant order is part of the serialized state format (postcard writes the index): the
/// Model Exchange modes come last, so a Co-Simulation state's bytes are what they were.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Co-Simulation: ready for fmi2DoStep.
    StepComplete,
    /// After fmi2Terminate.
    Terminated,
    /// A call failed: only getters, states, fmi2Reset and fmi2FreeInstance are allowed.
    Error,
    /// An internal error: only fmi2FreeInstance is allowed.
    Fatal,
    /// Model Exchange: at an event (after initialisation, fmi2EnterEventMode), where discrete
    /// states change with fmi2NewDiscreteStates.
    EventMode,
    /// Model Exchange: between events, where the master integrates the continuous states.
    ContinuousTimeMode,
}

impl Phase {
    /// The state's name in the messages of an instance of FMI `version` 2 or 3: FMI 3.0
    /// calls Co-Simulation's `StepComplete` Step Mode; the other names are both versions'.
    pub fn name(self, version: u8) -> &'static str {
        match self {
            Phase::Instantiated => "Instantiated",
            Phase::InitializationMode => "InitializationMode",
            Phase::StepComplete if version >= 3 => "StepMode",
            Phase::StepComplete => "StepComplete",
            Phase::Terminated => "Terminated",
            Phase::Error => "Error",
            Phase::Fatal => "Fatal",
            Phase::EventMode => "EventMode",
            Phase::ContinuousTimeMode => "ContinuousTimeMode",
        }
    }

    /// The interface whose instances alone reach this state, if only one's do.
    pub fn interface(self) -> Option<Interface> {
        match self {
            StepComplete => Some(Interface::CoSimulation),
            EventMode | ContinuousTimeMode => Some(Interface::ModelExchange),
            _ => None,
        }
    }
}

use Phase::{
    ContinuousTimeMode, Error, EventMode, InitializationMode, Instantiated, StepComplete,
    Terminated,
};

const NOT_FATAL: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
const GETTABLE: &[Phase] = &[
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
const SETTABLE: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
];
const CS_SETTABLE: &[Phase] = &[Instantiated, InitializationMode, StepComplete];
const AFTER_INIT: &[Phase] = &[StepComplete, Terminated, Error];
const INSTANTIATED: &[Phase] = &[Instantiated];
const INITIALIZING: &[Phase] = &[InitializationMode];
const STEPPING: &[Phase] = &[StepComplete];
const RUNNING: &[Phase] = &[StepComplete, EventMode, ContinuousTimeMode];
const EVENT: &[Phase] = &[EventMode];
const CONTINUOUS: &[Phase] = &[ContinuousTimeMode];
const EVENT_OR_CONTINUOUS: &[Phase] = &[EventMode, ContinuousTimeMode];
const STATES_READABLE: &[Phase] = &[
    InitializationMode,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];
const DERIVATIVES_READABLE: &[Phase] = &[EventMode, ContinuousTimeMode, Terminated, Error];
const NOMINALS_READABLE: &[Phase] = &[
    Instantiated,
    EventMode,
    ContinuousTimeMode,
    Terminated,
    Error,
];

const BOTH: Option<Interface> = None;
const CS: Option<Interface> = Some(Interface::CoSimulation);
const ME: Option<Interface> = Some(Interface::ModelExchange);

/// Declares [`Function`] with each variant's C name and allowed states, in one table.
macro_rules! functions {
    ($($name:ident => $allowed:expr, $interface:expr;)*) => {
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

            /// The interface whose instances alone may call it (None: both).
            pub fn interface(self) -> Option<Interface> {
                match self {
                    $(Function::$name => $interface,)*
                }
            }
        }
    };
}

functions! {
    SetDebugLogging => NOT_FATAL, BOTH;
    SetupExperiment => INSTANTIATED, BOTH;
    EnterInitializationMode => INSTANTIATED, BOTH;
    ExitInitializationMode => INITIALIZING, BOTH;
    Terminate => RUNNING, BOTH;
    Reset => NOT_FATAL, BOTH;
    GetReal => GETTABLE, BOTH;
    GetInteger => GETTABLE, BOTH;
    GetBoolean => GETTABLE, BOTH;
    GetString => GETTABLE, BOTH;
    SetReal => SETTABLE, BOTH;
    SetInteger => SETTABLE, BOTH;
    SetBoolean => SETTABLE, BOTH;
    SetString => SETTABLE, BOTH;
    GetFMUstate => NOT_FATAL, BOTH;
    SetFMUstate => NOT_FATAL, BOTH;
    FreeFMUstate => NOT_FATAL, BOTH;
    SerializedFMUstateSize => NOT_FATAL, BOTH;
    SerializeFMUstate => NOT_FATAL, BOTH;
    DeSerializeFMUstate => NOT_FATAL, BOTH;
    GetDirectionalDerivative => GETTABLE, BOTH;
    GetRealOutputDerivatives => AFTER_INIT, CS;
    CancelStep => NOT_FATAL, CS;
    SetRealInputDerivatives => CS_SETTABLE, CS;
    DoStep => STEPPING, CS;
    GetStatus => AFTER_INIT, CS;
    GetRealStatus => AFTER_INIT, CS;
    GetIntegerStatus => AFTER_INIT, CS;
    GetBooleanStatus => AFTER_INIT, CS;
    GetStringStatus => AFTER_INIT, CS;
    EnterEventMode => EVENT_OR_CONTINUOUS, ME;
    NewDiscreteStates => EVENT, ME;
    EnterContinuousTimeMode => EVENT, ME;
    CompletedIntegratorStep => CONTINUOUS, ME;
    SetTime => EVENT_OR_CONTINUOUS, ME;
    SetContinuousStates => CONTINUOUS, ME;
    GetEventIndicators => STATES_READABLE, ME;
    GetContinuousStates => STATES_READABLE, ME;
    GetDerivatives => DERIVATIVES_READABLE, ME;
    GetNominalsOfContinuousStates => NOMINALS_READABLE, ME;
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

    #[test]
    fn each_interface_keeps_to_its_functions_and_states() {
        // A function of one interface is never allowed in a state only the other reaches.
        for f in [
            Function::DoStep,
            Function::GetRealStatus,
            Function::SetRealInputDerivatives,
            Function::NewDiscreteStates,
            Function::GetDerivatives,
            Function::SetTime,
        ] {
            let only = f.interface().expect("an interface's own function");
            for p in f.allowed() {
                assert!(
                    p.interface().is_none_or(|i| i == only),
                    "{f:?} allowed in {p:?}"
                );
            }
        }
        assert_eq!(Function::DoStep.interface(), Some(Interface::CoSimulation));
        assert_eq!(
            Function::GetNominalsOfContinuousStates.interface(),
            Some(Interface::ModelExchange)
        );
        assert!(Function::Terminate.allowed().contains(&Phase::EventMode));
        assert!(Function::Terminate.allowed().contains(&Phase::StepComplete));
    }
}

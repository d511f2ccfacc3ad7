//! The operations of the `call_sequence` fuzz target: one FMI call (or a short run of them) each,
//! decoded from the fuzzer's bytes by `arbitrary`. Values are mostly picked from tables of
//! interesting ones (the description's value references, NaN, ±inf, huge, subnormal …), else
//! raw, so the fuzzer reaches both the checks and the physics.

use super::api::FuzzFmu;
use arbitrary::Arbitrary;

/// Which of the master's two instance slots an operation uses.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// Slot 0.
    First,
    /// Slot 1.
    Second,
}

impl Slot {
    /// The slot's index.
    pub fn index(self) -> usize {
        self as usize
    }
}

/// A Real argument.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum Real {
    /// [`Real::TABLE`]`[i % 16]`.
    Interesting(u8),
    /// Any bit pattern.
    Raw(f64),
}

impl Real {
    /// Values that reach the FMU's checks: zeros, small and large, NaN, ±inf, subnormal, the
    /// largest finite, the gauge position.
    pub const TABLE: [f64; 16] = [
        0.0,
        -0.0,
        1e-3,
        1.0,
        -1.0,
        10.0,
        -250.0,
        1e-9,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e300,
        -1e300,
        5e-324,
        f64::MAX,
        0.111,
    ];

    /// The value.
    pub fn value(self) -> f64 {
        match self {
            Real::Interesting(i) => Self::TABLE[i as usize % Self::TABLE.len()],
            Real::Raw(x) => x,
        }
    }
}

/// A communication step size.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum StepSize {
    /// [`StepSize::TABLE`]`[i % 16]`.
    Usual(u8),
    /// Any bit pattern.
    Raw(f64),
}

impl StepSize {
    /// Mostly sensible sizes, some absurd. Not 100 s: 400 000 substeps take ~20 s under ASan,
    /// slowing a campaign for no new code; raw sizes still reach every size (above 250 s:
    /// refused).
    pub const TABLE: [f64; 16] = [
        1e-3,
        1e-3,
        1e-4,
        1e-2,
        0.1,
        1.0,
        10.0,
        0.0,
        -1e-3,
        f64::NAN,
        f64::INFINITY,
        1e300,
        5e-324,
        1e-12,
        0.5,
        2.5e-4,
    ];

    /// The size.
    pub fn value(self) -> f64 {
        match self {
            StepSize::Usual(i) => Self::TABLE[i as usize % Self::TABLE.len()],
            StepSize::Raw(x) => x,
        }
    }
}

/// An Integer argument.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integer {
    /// [`Integer::TABLE`]`[i % 12]`.
    Usual(u8),
    /// Any value.
    Raw(i32),
}

impl Integer {
    /// The model choices, mesh refinements at and beyond their bounds, the extremes.
    pub const TABLE: [i32; 12] = [1, 2, 0, -1, 3, 20, 21, 50, 51, i32::MAX, i32::MIN, 1];

    /// The value.
    pub fn value(self) -> i32 {
        match self {
            Integer::Usual(i) => Self::TABLE[i as usize % Self::TABLE.len()],
            Integer::Raw(x) => x,
        }
    }
}

/// A value reference.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq, Eq)]
pub enum Vr {
    /// The value reference of the FMU's variable `i % count` (description order).
    Described(u8),
    /// Any number (mostly not one of the description's).
    Unknown(u32),
}

impl Vr {
    /// The value reference in `fmu` (0 for `Described` if it declares no variable).
    pub fn value(self, fmu: &FuzzFmu) -> u32 {
        let table = fmu.variables();
        match self {
            Vr::Described(_) if table.is_empty() => 0,
            Vr::Described(i) => table[i as usize % table.len()].vr,
            Vr::Unknown(r) => r,
        }
    }
}

/// A log category name for fmi2SetDebugLogging.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogCategory {
    /// The FMU's log category `i % count`.
    Described(u8),
    /// A name the description does not declare.
    Unknown,
}

impl LogCategory {
    /// The name in `fmu`.
    pub fn name(self, fmu: &FuzzFmu) -> &'static str {
        let table = fmu.description.log_categories;
        match self {
            LogCategory::Described(i) if !table.is_empty() => table[i as usize % table.len()],
            LogCategory::Described(_) => "logAll",
            LogCategory::Unknown => "logNothing",
        }
    }
}

/// fmi2Instantiate's name, type and GUID arguments.
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq, Eq)]
pub enum InstanceArguments {
    /// instanceName = NULL.
    NullName,
    /// fmuType = fmi2ModelExchange.
    ModelExchange,
    /// A GUID of another FMU.
    WrongGuid,
    /// fmuGUID = NULL.
    NullGuid,
    /// All valid: the only one that must succeed.
    Valid,
}

/// fmi2Instantiate's resource location (the FMU needs none, so every one is accepted).
#[derive(Arbitrary, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ResourceLocation {
    /// NULL.
    Null,
    /// A percent-encoded file URI.
    FileUri,
    /// Text that is no URI.
    NotUri,
}

/// Where fmi2DoStep's communication point is.
#[derive(Arbitrary, Clone, Copy, Debug)]
pub enum StepPoint {
    /// At the FMU's current time (the usual case).
    Now,
    /// 1e-12 s after it.
    JustAfter,
    /// 1 s after it.
    OneSecondLater,
    /// Anywhere.
    At(Real),
}

/// One operation of the master.
#[derive(Arbitrary, Clone, Debug)]
pub enum Op {
    /// fmi2Instantiate into the slot (freeing what was there).
    Instantiate {
        /// The slot.
        slot: Slot,
        /// Name, type and GUID.
        arguments: InstanceArguments,
        /// The resource location.
        resources: ResourceLocation,
        /// loggingOn.
        logging_on: bool,
    },
    /// fmi2FreeInstance, after freeing the slot's states unless they are left to it.
    FreeInstance {
        /// The slot.
        slot: Slot,
        /// Leave the slot's states for fmi2FreeInstance to free.
        leave_states: bool,
    },
    /// fmi2SetupExperiment.
    SetupExperiment {
        /// The slot.
        slot: Slot,
        /// Tolerance (always defined).
        tolerance: Real,
        /// Start time.
        start: Real,
        /// stopTimeDefined.
        stop_defined: bool,
        /// Stop time.
        stop: Real,
    },
    /// fmi2EnterInitializationMode.
    EnterInitializationMode(Slot),
    /// fmi2ExitInitializationMode.
    ExitInitializationMode(Slot),
    /// fmi2SetReal of these pairs at once.
    SetReal(Slot, Vec<(Vr, Real)>),
    /// fmi2GetReal of these (the values are checked finite if fmi2OK).
    GetReal(Slot, Vec<Vr>),
    /// fmi2SetInteger of these pairs at once.
    SetInteger(Slot, Vec<(Vr, Integer)>),
    /// fmi2GetInteger of one.
    GetInteger(Slot, Vr),
    /// fmi2SetBoolean of one, with any fmi2Boolean (an int: not only 0 and 1).
    SetBoolean(Slot, Vr, i32),
    /// fmi2GetBoolean of one.
    GetBoolean(Slot, Vr),
    /// fmi2DoStep; the outputs are read after a step that succeeded.
    DoStep {
        /// The slot.
        slot: Slot,
        /// The communication point.
        at: StepPoint,
        /// The step size.
        h: StepSize,
        /// noSetFMUStatePriorToCurrentPoint.
        no_set_prior: bool,
    },
    /// fmi2GetFMUstate into a new state or into the master's state `i` (if it is the slot's),
    /// then the state's serialized round trip.
    GetState(Slot, Option<u8>),
    /// fmi2SetFMUstate of the master's state `i % count` (of either instance).
    SetState(Slot, u8),
    /// fmi2FreeFMUstate of the master's state `i % count`, through the instance that made it
    /// (the slot is only made live, as for every operation).
    FreeState(Slot, u8),
    /// The serialized round trip of the master's state `i % count`, on the instance that made
    /// it (the slot is only made live).
    RoundTrip(Slot, u8),
    /// fmi2DeSerializeFMUstate of these bytes; set if accepted.
    Deserialize(Slot, StateBytes),
    /// fmi2Reset.
    Reset(Slot),
    /// fmi2Terminate.
    Terminate(Slot),
    /// fmi2SetRealInputDerivatives of one value.
    SetInputDerivative {
        /// The slot.
        slot: Slot,
        /// The input.
        vr: Vr,
        /// The derivative's order.
        order: Integer,
        /// The derivative.
        value: Real,
    },
    /// fmi2SetDebugLogging.
    SetDebugLogging {
        /// The slot.
        slot: Slot,
        /// loggingOn.
        on: bool,
        /// The categories (none = all).
        categories: Vec<LogCategory>,
    },
    /// fmi2GetString, then fmi2SetString (the FMU has no String variable).
    Strings(Slot, Vr),
    /// The five status queries of kind `k % 5` (4 is no kind), then fmi2CancelStep.
    StatusQueries(Slot, u8),
    /// fmi2GetRealOutputDerivatives (never provided) and fmi2GetDirectionalDerivative (provided
    /// by a Model Exchange instance whose description declares it, refused otherwise).
    Derivatives(Slot, Vr),
    /// Setup, enter and exit initialisation with defaults.
    Initialize(Slot),
    /// `1 + n % 16` steps of 1 ms with a varying motor_acceleration of this amplitude.
    Run {
        /// The slot.
        slot: Slot,
        /// The number of steps, less one, modulo 16.
        steps: u8,
        /// The acceleration's amplitude.
        amplitude: Real,
    },
    /// NULL and zero-length arguments where the standard allows a caller to err.
    NullArguments(Slot),
    /// fmi2GetReal of every output.
    GetOutputs(Slot),
}

/// Up to 255 bytes for fmi2DeSerializeFMUstate: a length byte, then that many bytes (fewer
/// where the input ends).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateBytes(pub Vec<u8>);

impl<'a> Arbitrary<'a> for StateBytes {
    fn arbitrary(u: &mut arbitrary::Unstructured<'a>) -> arbitrary::Result<Self> {
        let n = (u8::arbitrary(u)? as usize).min(u.len());
        Ok(StateBytes(u.bytes(n)?.to_vec()))
    }
}

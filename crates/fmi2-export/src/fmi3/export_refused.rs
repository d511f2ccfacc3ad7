//! The functions of FMI 3.0 that the FMUs do not provide, each refused with the reason: the
//! rest of [`export_fmi3!`](crate::export_fmi3) (adjoint derivatives, dependencies, configuration
//! mode, clocks, event mode in Co-Simulation, Scheduled Execution).

/// Emits the refused FMI 3.0 functions of the [`Model`](crate::Model) type given, each checked
/// at compile time against `fmi-sys`'s `fmi3…TYPE` typedef; each runs the guard (so a bad
/// instance is refused as everywhere) and then logs its reason with fmi3Error. Invoked by
/// [`export_fmi3!`](crate::export_fmi3); not to be invoked directly.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_refused {
    ($model:ty) => {
        $crate::fmi3_refused!(
            $model,
            fmi3GetAdjointDerivative: fmi3GetAdjointDerivativeTYPE,
            GetDirectionalDerivative,
            "adjoint derivatives are not provided (providesAdjointDerivatives=false)",
            _unknowns: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _n_unknowns: usize,
            _knowns: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _n_knowns: usize,
            _seed: *const $crate::fmi_sys::fmi3::fmi3Float64,
            _n_seed: usize,
            _sensitivity: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            _n_sensitivity: usize,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3GetNumberOfVariableDependencies: fmi3GetNumberOfVariableDependenciesTYPE,
            GetDirectionalDerivative,
            "per-element dependencies are not provided (providesPerElementDependencies=false): the model structure of modelDescription.xml lists the dependencies",
            _value_reference: $crate::fmi_sys::fmi3::fmi3ValueReference,
            _n_dependencies: *mut usize,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3GetVariableDependencies: fmi3GetVariableDependenciesTYPE,
            GetDirectionalDerivative,
            "per-element dependencies are not provided (providesPerElementDependencies=false): the model structure of modelDescription.xml lists the dependencies",
            _dependent: $crate::fmi_sys::fmi3::fmi3ValueReference,
            _element_indices_of_dependent: *mut usize,
            _independents: *mut $crate::fmi_sys::fmi3::fmi3ValueReference,
            _element_indices_of_independents: *mut usize,
            _dependency_kinds: *mut $crate::fmi_sys::fmi3::fmi3DependencyKind,
            _n_dependencies: usize,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3EnterConfigurationMode: fmi3EnterConfigurationModeTYPE,
            SetDebugLogging,
            "there is no Configuration Mode: the FMU has no structural parameters",
        );
        $crate::fmi3_refused!(
            $model,
            fmi3ExitConfigurationMode: fmi3ExitConfigurationModeTYPE,
            SetDebugLogging,
            "there is no Configuration Mode: the FMU has no structural parameters",
        );
        $crate::fmi3_refused!(
            $model,
            fmi3GetIntervalDecimal: fmi3GetIntervalDecimalTYPE,
            GetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _intervals: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            _qualifiers: *mut $crate::fmi_sys::fmi3::fmi3IntervalQualifier,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3GetIntervalFraction: fmi3GetIntervalFractionTYPE,
            GetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
            _qualifiers: *mut $crate::fmi_sys::fmi3::fmi3IntervalQualifier,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3GetShiftDecimal: fmi3GetShiftDecimalTYPE,
            GetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _shifts: *mut $crate::fmi_sys::fmi3::fmi3Float64,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3GetShiftFraction: fmi3GetShiftFractionTYPE,
            GetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3SetIntervalDecimal: fmi3SetIntervalDecimalTYPE,
            SetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _intervals: *const $crate::fmi_sys::fmi3::fmi3Float64,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3SetIntervalFraction: fmi3SetIntervalFractionTYPE,
            SetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *const $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *const $crate::fmi_sys::fmi3::fmi3UInt64,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3SetShiftDecimal: fmi3SetShiftDecimalTYPE,
            SetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _shifts: *const $crate::fmi_sys::fmi3::fmi3Float64,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3SetShiftFraction: fmi3SetShiftFractionTYPE,
            SetReal,
            "the FMU has no clocks",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *const $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *const $crate::fmi_sys::fmi3::fmi3UInt64,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3EvaluateDiscreteStates: fmi3EvaluateDiscreteStatesTYPE,
            SetDebugLogging,
            "discrete states are not evaluated on request (providesEvaluateDiscreteStates=false)",
        );
        $crate::fmi3_refused!(
            $model,
            fmi3EnterStepMode: fmi3EnterStepModeTYPE,
            DoStep,
            "the instance is in Step Mode from fmi3ExitInitializationMode on (eventModeUsed = false): there is no Event Mode to leave",
        );
        $crate::fmi3_refused!(
            $model,
            fmi3GetOutputDerivatives: fmi3GetOutputDerivativesTYPE,
            GetRealOutputDerivatives,
            "output derivatives are not provided (maxOutputDerivativeOrder=0)",
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _orders: *const $crate::fmi_sys::fmi3::fmi3Int32,
            _values: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            _n_values: usize,
        );
        $crate::fmi3_refused!(
            $model,
            fmi3ActivateModelPartition: fmi3ActivateModelPartitionTYPE,
            SetDebugLogging,
            "Scheduled Execution is not provided",
            _clock_reference: $crate::fmi_sys::fmi3::fmi3ValueReference,
            _activation_time: $crate::fmi_sys::fmi3::fmi3Float64,
        );
    };
}

/// Emits one refused FMI 3.0 function `$name` of `$model`: its C signature (the instance, then
/// the `$arg`s), checked at compile time against the
/// typedef `$typedef`; the guard runs as in every entry point (a bad instance is refused as
/// everywhere) and then `$reason` is logged with fmi3Error, under the phase table's `$function`
/// row. Invoked by [`export_fmi3_refused!`]; not to be invoked directly.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_refused {
    ($model:ty, $name:ident: $typedef:ident, $function:ident, $reason:expr, $($arg:ident: $ty:ty,)*) => {
        #[doc = concat!("FMI 3.0 `", stringify!($name), "` of the model (see `fmi2_export::fmi3`): ", $reason, ".")]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn $name(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            $($arg: $ty),*
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(
                c,
                $crate::fmi3::Call::fmi3($crate::Function::$function, stringify!($name)),
                $reason,
            )
        }
        const _: $crate::fmi_sys::fmi3::$typedef = Some($name);
    };
}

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
        #[doc = "FMI 3.0 `fmi3GetAdjointDerivative` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetAdjointDerivative(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _unknowns: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _n_unknowns: usize,
            _knowns: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _n_knowns: usize,
            _seed: *const $crate::fmi_sys::fmi3::fmi3Float64,
            _n_seed: usize,
            _sensitivity: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            _n_sensitivity: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetDirectionalDerivative, "fmi3GetAdjointDerivative"), "adjoint derivatives are not provided (providesAdjointDerivatives=false)")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetAdjointDerivativeTYPE = Some(fmi3GetAdjointDerivative);

        #[doc = "FMI 3.0 `fmi3GetNumberOfVariableDependencies` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _value_reference: $crate::fmi_sys::fmi3::fmi3ValueReference,
            _n_dependencies: *mut usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetDirectionalDerivative, "fmi3GetNumberOfVariableDependencies"), "per-element dependencies are not provided (providesPerElementDependencies=false): the model structure of modelDescription.xml lists the dependencies")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetNumberOfVariableDependenciesTYPE = Some(fmi3GetNumberOfVariableDependencies);

        #[doc = "FMI 3.0 `fmi3GetVariableDependencies` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetVariableDependencies(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _dependent: $crate::fmi_sys::fmi3::fmi3ValueReference,
            _element_indices_of_dependent: *mut usize,
            _independents: *mut $crate::fmi_sys::fmi3::fmi3ValueReference,
            _element_indices_of_independents: *mut usize,
            _dependency_kinds: *mut $crate::fmi_sys::fmi3::fmi3DependencyKind,
            _n_dependencies: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetDirectionalDerivative, "fmi3GetVariableDependencies"), "per-element dependencies are not provided (providesPerElementDependencies=false): the model structure of modelDescription.xml lists the dependencies")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetVariableDependenciesTYPE = Some(fmi3GetVariableDependencies);

        #[doc = "FMI 3.0 `fmi3EnterConfigurationMode` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3EnterConfigurationMode(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetDebugLogging, "fmi3EnterConfigurationMode"), "there is no Configuration Mode: the FMU has no structural parameters")
        }
        const _: $crate::fmi_sys::fmi3::fmi3EnterConfigurationModeTYPE = Some(fmi3EnterConfigurationMode);

        #[doc = "FMI 3.0 `fmi3ExitConfigurationMode` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3ExitConfigurationMode(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetDebugLogging, "fmi3ExitConfigurationMode"), "there is no Configuration Mode: the FMU has no structural parameters")
        }
        const _: $crate::fmi_sys::fmi3::fmi3ExitConfigurationModeTYPE = Some(fmi3ExitConfigurationMode);

        #[doc = "FMI 3.0 `fmi3GetIntervalDecimal` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetIntervalDecimal(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _intervals: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            _qualifiers: *mut $crate::fmi_sys::fmi3::fmi3IntervalQualifier,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetReal, "fmi3GetIntervalDecimal"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetIntervalDecimalTYPE = Some(fmi3GetIntervalDecimal);

        #[doc = "FMI 3.0 `fmi3GetIntervalFraction` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetIntervalFraction(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
            _qualifiers: *mut $crate::fmi_sys::fmi3::fmi3IntervalQualifier,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetReal, "fmi3GetIntervalFraction"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetIntervalFractionTYPE = Some(fmi3GetIntervalFraction);

        #[doc = "FMI 3.0 `fmi3GetShiftDecimal` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetShiftDecimal(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _shifts: *mut $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetReal, "fmi3GetShiftDecimal"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetShiftDecimalTYPE = Some(fmi3GetShiftDecimal);

        #[doc = "FMI 3.0 `fmi3GetShiftFraction` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetShiftFraction(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *mut $crate::fmi_sys::fmi3::fmi3UInt64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetReal, "fmi3GetShiftFraction"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetShiftFractionTYPE = Some(fmi3GetShiftFraction);

        #[doc = "FMI 3.0 `fmi3SetIntervalDecimal` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetIntervalDecimal(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _intervals: *const $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetReal, "fmi3SetIntervalDecimal"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetIntervalDecimalTYPE = Some(fmi3SetIntervalDecimal);

        #[doc = "FMI 3.0 `fmi3SetIntervalFraction` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetIntervalFraction(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *const $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *const $crate::fmi_sys::fmi3::fmi3UInt64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetReal, "fmi3SetIntervalFraction"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetIntervalFractionTYPE = Some(fmi3SetIntervalFraction);

        #[doc = "FMI 3.0 `fmi3SetShiftDecimal` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetShiftDecimal(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _shifts: *const $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetReal, "fmi3SetShiftDecimal"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetShiftDecimalTYPE = Some(fmi3SetShiftDecimal);

        #[doc = "FMI 3.0 `fmi3SetShiftFraction` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetShiftFraction(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _counters: *const $crate::fmi_sys::fmi3::fmi3UInt64,
            _resolutions: *const $crate::fmi_sys::fmi3::fmi3UInt64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetReal, "fmi3SetShiftFraction"), "the FMU has no clocks")
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetShiftFractionTYPE = Some(fmi3SetShiftFraction);

        #[doc = "FMI 3.0 `fmi3EvaluateDiscreteStates` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetDebugLogging, "fmi3EvaluateDiscreteStates"), "discrete states are not evaluated on request (providesEvaluateDiscreteStates=false)")
        }
        const _: $crate::fmi_sys::fmi3::fmi3EvaluateDiscreteStatesTYPE = Some(fmi3EvaluateDiscreteStates);

        #[doc = "FMI 3.0 `fmi3EnterStepMode` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3EnterStepMode(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::DoStep, "fmi3EnterStepMode"), "the instance is in Step Mode from fmi3ExitInitializationMode on (eventModeUsed = false): there is no Event Mode to leave")
        }
        const _: $crate::fmi_sys::fmi3::fmi3EnterStepModeTYPE = Some(fmi3EnterStepMode);

        #[doc = "FMI 3.0 `fmi3GetOutputDerivatives` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetOutputDerivatives(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            _nvr: usize,
            _orders: *const $crate::fmi_sys::fmi3::fmi3Int32,
            _values: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            _n_values: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetRealOutputDerivatives, "fmi3GetOutputDerivatives"), "output derivatives are not provided (maxOutputDerivativeOrder=0)")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetOutputDerivativesTYPE = Some(fmi3GetOutputDerivatives);

        #[doc = "FMI 3.0 `fmi3ActivateModelPartition` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3ActivateModelPartition(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _clock_reference: $crate::fmi_sys::fmi3::fmi3ValueReference,
            _activation_time: $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::refused::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetDebugLogging, "fmi3ActivateModelPartition"), "Scheduled Execution is not provided")
        }
        const _: $crate::fmi_sys::fmi3::fmi3ActivateModelPartitionTYPE = Some(fmi3ActivateModelPartition);
    };
}

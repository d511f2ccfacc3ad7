//! [`export_fmi2!`]: the exported C functions of one FMU.

/// Emits, at the root of the invoking crate, the FMI 2.0 Co-Simulation and Model Exchange
/// functions
/// (`#[no_mangle] pub unsafe extern "C" fn fmi2…`) of the [`Model`](crate::Model) type given,
/// and the FMI 3.0 ones ([`export_fmi3!`](crate::export_fmi3): one binary serves both
/// versions, their symbols do not clash),
/// each delegating to the generic function of this crate, and each checked at compile time
/// against `fmi-sys`'s `fmi2…TYPE` typedef (the `const _` lines). Invoke it once per FMU crate.
///
/// Safety contract of every function: the FMI 2.0 standard's for the pointers the master owns
/// (valid for the stated lengths). Components and states need not be valid: they are looked up
/// in the glue's tables of live handles ([`handles`](crate::handles)) and refused otherwise.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[doc = "FMI 2.0 `fmi2GetTypesPlatform` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
            $crate::functions::get_types_platform()
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetTypesPlatformTYPE = Some(fmi2GetTypesPlatform);

        #[doc = "FMI 2.0 `fmi2GetVersion` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
            $crate::functions::get_version()
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetVersionTYPE = Some(fmi2GetVersion);

        #[doc = "FMI 2.0 `fmi2SetDebugLogging` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            logging_on: $crate::fmi_sys::fmi2::fmi2Boolean,
            n_categories: usize,
            categories: *const $crate::fmi_sys::fmi2::fmi2String,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::set_debug_logging::<$model>(c, logging_on, n_categories, categories)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetDebugLoggingTYPE = Some(fmi2SetDebugLogging);

        #[doc = "FMI 2.0 `fmi2Instantiate` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Instantiate(
            instance_name: $crate::fmi_sys::fmi2::fmi2String,
            fmu_type: $crate::fmi_sys::fmi2::fmi2Type,
            fmu_guid: $crate::fmi_sys::fmi2::fmi2String,
            fmu_resource_location: $crate::fmi_sys::fmi2::fmi2String,
            functions: *const $crate::fmi_sys::fmi2::fmi2CallbackFunctions,
            _visible: $crate::fmi_sys::fmi2::fmi2Boolean,
            logging_on: $crate::fmi_sys::fmi2::fmi2Boolean,
        ) -> $crate::fmi_sys::fmi2::fmi2Component {
            $crate::functions::instantiate::<$model>(
                instance_name,
                fmu_type,
                fmu_guid,
                fmu_resource_location,
                functions,
                logging_on,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2InstantiateTYPE = Some(fmi2Instantiate);

        #[doc = "FMI 2.0 `fmi2FreeInstance` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: $crate::fmi_sys::fmi2::fmi2Component) {
            $crate::functions::free_instance::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi2::fmi2FreeInstanceTYPE = Some(fmi2FreeInstance);

        #[doc = "FMI 2.0 `fmi2SetupExperiment` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetupExperiment(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            _tolerance_defined: $crate::fmi_sys::fmi2::fmi2Boolean,
            _tolerance: $crate::fmi_sys::fmi2::fmi2Real,
            start_time: $crate::fmi_sys::fmi2::fmi2Real,
            stop_time_defined: $crate::fmi_sys::fmi2::fmi2Boolean,
            stop_time: $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::setup_experiment::<$model>(
                c,
                start_time,
                stop_time_defined,
                stop_time,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetupExperimentTYPE = Some(fmi2SetupExperiment);

        #[doc = "FMI 2.0 `fmi2EnterInitializationMode` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(
            c: $crate::fmi_sys::fmi2::fmi2Component,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::enter_initialization_mode::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi2::fmi2EnterInitializationModeTYPE =
            Some(fmi2EnterInitializationMode);

        #[doc = "FMI 2.0 `fmi2ExitInitializationMode` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(
            c: $crate::fmi_sys::fmi2::fmi2Component,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::exit_initialization_mode::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi2::fmi2ExitInitializationModeTYPE =
            Some(fmi2ExitInitializationMode);

        #[doc = "FMI 2.0 `fmi2Terminate` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Terminate(
            c: $crate::fmi_sys::fmi2::fmi2Component,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::terminate::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi2::fmi2TerminateTYPE = Some(fmi2Terminate);

        #[doc = "FMI 2.0 `fmi2Reset` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2Reset(
            c: $crate::fmi_sys::fmi2::fmi2Component,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::reset::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi2::fmi2ResetTYPE = Some(fmi2Reset);

        #[doc = "FMI 2.0 `fmi2GetReal` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetReal(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get::<$model, f64>(c, $crate::Function::GetReal, vr, nvr, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetRealTYPE = Some(fmi2GetReal);

        #[doc = "FMI 2.0 `fmi2GetInteger` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetInteger(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi_sys::fmi2::fmi2Integer,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get::<$model, i32>(c, $crate::Function::GetInteger, vr, nvr, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetIntegerTYPE = Some(fmi2GetInteger);

        #[doc = "FMI 2.0 `fmi2GetBoolean` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBoolean(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi_sys::fmi2::fmi2Boolean,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get::<$model, bool>(c, $crate::Function::GetBoolean, vr, nvr, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetBooleanTYPE = Some(fmi2GetBoolean);

        #[doc = "FMI 2.0 `fmi2GetString` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetString(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *mut $crate::fmi_sys::fmi2::fmi2String,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::strings::<$model, _>(
                c,
                $crate::Function::GetString,
                vr,
                nvr,
                value.cast_const(),
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetStringTYPE = Some(fmi2GetString);

        #[doc = "FMI 2.0 `fmi2SetReal` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetReal(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::set::<$model, f64>(c, $crate::Function::SetReal, vr, nvr, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetRealTYPE = Some(fmi2SetReal);

        #[doc = "FMI 2.0 `fmi2SetInteger` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetInteger(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi_sys::fmi2::fmi2Integer,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::set::<$model, i32>(c, $crate::Function::SetInteger, vr, nvr, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetIntegerTYPE = Some(fmi2SetInteger);

        #[doc = "FMI 2.0 `fmi2SetBoolean` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetBoolean(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi_sys::fmi2::fmi2Boolean,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::set::<$model, bool>(c, $crate::Function::SetBoolean, vr, nvr, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetBooleanTYPE = Some(fmi2SetBoolean);

        #[doc = "FMI 2.0 `fmi2SetString` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetString(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            value: *const $crate::fmi_sys::fmi2::fmi2String,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::strings::<$model, _>(c, $crate::Function::SetString, vr, nvr, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetStringTYPE = Some(fmi2SetString);

        $crate::export_fmi2_states!($model);

        #[doc = "FMI 2.0 `fmi2GetDirectionalDerivative` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            v_unknown_ref: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            n_unknown: usize,
            v_known_ref: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            n_known: usize,
            dv_known: *const $crate::fmi_sys::fmi2::fmi2Real,
            dv_unknown: *mut $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::directional::get_directional_derivative::<$model>(
                c,
                v_unknown_ref,
                n_unknown,
                v_known_ref,
                n_known,
                dv_known,
                dv_unknown,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetDirectionalDerivativeTYPE =
            Some(fmi2GetDirectionalDerivative);

        #[doc = "FMI 2.0 `fmi2SetRealInputDerivatives` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            nvr: usize,
            order: *const $crate::fmi_sys::fmi2::fmi2Integer,
            value: *const $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::set_real_input_derivatives::<$model>(c, vr, nvr, order, value)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetRealInputDerivativesTYPE =
            Some(fmi2SetRealInputDerivatives);

        #[doc = "FMI 2.0 `fmi2GetRealOutputDerivatives` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            _vr: *const $crate::fmi_sys::fmi2::fmi2ValueReference,
            _nvr: usize,
            _order: *const $crate::fmi_sys::fmi2::fmi2Integer,
            _value: *mut $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::get_real_output_derivatives::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetRealOutputDerivativesTYPE =
            Some(fmi2GetRealOutputDerivatives);

        #[doc = "FMI 2.0 `fmi2DoStep` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DoStep(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            current_communication_point: $crate::fmi_sys::fmi2::fmi2Real,
            communication_step_size: $crate::fmi_sys::fmi2::fmi2Real,
            _no_set_fmu_state_prior_to_current_point: $crate::fmi_sys::fmi2::fmi2Boolean,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::do_step::<$model>(
                c,
                current_communication_point,
                communication_step_size,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2DoStepTYPE = Some(fmi2DoStep);

        #[doc = "FMI 2.0 `fmi2CancelStep` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CancelStep(
            c: $crate::fmi_sys::fmi2::fmi2Component,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::functions::cancel_step::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi2::fmi2CancelStepTYPE = Some(fmi2CancelStep);

        #[doc = "FMI 2.0 `fmi2GetStatus` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStatus(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            kind: $crate::fmi_sys::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi_sys::fmi2::fmi2Status,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get_status::<$model, _>(
                c,
                $crate::Function::GetStatus,
                kind,
                value,
                $crate::access::no_pending_status,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetStatusTYPE = Some(fmi2GetStatus);

        #[doc = "FMI 2.0 `fmi2GetRealStatus` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetRealStatus(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            kind: $crate::fmi_sys::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get_status::<$model, _>(
                c,
                $crate::Function::GetRealStatus,
                kind,
                value,
                $crate::access::real_status,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetRealStatusTYPE = Some(fmi2GetRealStatus);

        #[doc = "FMI 2.0 `fmi2GetIntegerStatus` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            kind: $crate::fmi_sys::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi_sys::fmi2::fmi2Integer,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get_status::<$model, _>(
                c,
                $crate::Function::GetIntegerStatus,
                kind,
                value,
                $crate::access::integer_status,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetIntegerStatusTYPE = Some(fmi2GetIntegerStatus);

        #[doc = "FMI 2.0 `fmi2GetBooleanStatus` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            kind: $crate::fmi_sys::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi_sys::fmi2::fmi2Boolean,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get_status::<$model, _>(
                c,
                $crate::Function::GetBooleanStatus,
                kind,
                value,
                $crate::access::boolean_status,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetBooleanStatusTYPE = Some(fmi2GetBooleanStatus);

        #[doc = "FMI 2.0 `fmi2GetStringStatus` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetStringStatus(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            kind: $crate::fmi_sys::fmi2::fmi2StatusKind,
            value: *mut $crate::fmi_sys::fmi2::fmi2String,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::access::get_status::<$model, _>(
                c,
                $crate::Function::GetStringStatus,
                kind,
                value,
                $crate::access::no_pending_status,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetStringStatusTYPE = Some(fmi2GetStringStatus);

        $crate::export_fmi2_model_exchange!($model);
        $crate::export_fmi3!($model);
    };
}

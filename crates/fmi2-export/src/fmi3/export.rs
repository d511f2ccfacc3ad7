//! [`export_fmi3!`]: the exported FMI 3.0 functions of one FMU (the life cycle, Co-Simulation,
//! FMU states; values, Model Exchange and the refused rest in the macros it invokes), beside
//! the FMI 2.0 ones.

/// Emits, at the root of the invoking crate, the FMI 3.0 functions
/// (`#[no_mangle] pub unsafe extern "C" fn fmi3…`) of the [`Model`](crate::Model) type given,
/// each delegating to [`crate::fmi3`] or to the glue's shared functions, and each checked at
/// compile time against `fmi-sys`'s `fmi3…TYPE` typedef (the `const _` lines). Invoked by
/// [`export_fmi2!`](crate::export_fmi2), so every FMU's library exports both versions.
///
/// Safety contract of every function: the FMI 3.0 standard's for the pointers the master owns
/// (valid for the stated lengths). Instances and states need not be valid: they are looked up
/// in the glue's tables of live handles ([`handles`](crate::handles)) and refused otherwise.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[doc = "FMI 3.0 `fmi3GetVersion` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetVersion(
        ) -> *const ::std::ffi::c_char {
            $crate::fmi3::functions::get_version()
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetVersionTYPE = Some(fmi3GetVersion);

        #[doc = "FMI 3.0 `fmi3SetDebugLogging` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetDebugLogging(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            logging_on: $crate::fmi_sys::fmi3::fmi3Boolean,
            n_categories: usize,
            categories: *const $crate::fmi_sys::fmi3::fmi3String,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::set_debug_logging::<$model>(c, logging_on, n_categories, categories)
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetDebugLoggingTYPE = Some(fmi3SetDebugLogging);

        #[doc = "FMI 3.0 `fmi3InstantiateCoSimulation` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
            instance_name: $crate::fmi_sys::fmi3::fmi3String,
            token: $crate::fmi_sys::fmi3::fmi3String,
            resource_path: $crate::fmi_sys::fmi3::fmi3String,
            _visible: $crate::fmi_sys::fmi3::fmi3Boolean,
            logging_on: $crate::fmi_sys::fmi3::fmi3Boolean,
            event_mode_used: $crate::fmi_sys::fmi3::fmi3Boolean,
            early_return_allowed: $crate::fmi_sys::fmi3::fmi3Boolean,
            _required_intermediate_variables: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            n_required_intermediate_variables: usize,
            environment: $crate::fmi_sys::fmi3::fmi3InstanceEnvironment,
            log_message: $crate::fmi_sys::fmi3::fmi3LogMessageCallback,
            _intermediate_update: $crate::fmi_sys::fmi3::fmi3IntermediateUpdateCallback,
        ) -> $crate::fmi_sys::fmi3::fmi3Instance {
            $crate::fmi3::functions::instantiate_co_simulation::<$model>(
                instance_name,
                token,
                resource_path,
                logging_on,
                $crate::fmi3::functions::CoSimulationOptions {
                    event_mode_used,
                    early_return_allowed,
                    required_intermediate_variables: n_required_intermediate_variables,
                },
                environment,
                log_message,
            )
        }
        const _: $crate::fmi_sys::fmi3::fmi3InstantiateCoSimulationTYPE = Some(fmi3InstantiateCoSimulation);

        #[doc = "FMI 3.0 `fmi3InstantiateModelExchange` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3InstantiateModelExchange(
            instance_name: $crate::fmi_sys::fmi3::fmi3String,
            token: $crate::fmi_sys::fmi3::fmi3String,
            resource_path: $crate::fmi_sys::fmi3::fmi3String,
            _visible: $crate::fmi_sys::fmi3::fmi3Boolean,
            logging_on: $crate::fmi_sys::fmi3::fmi3Boolean,
            environment: $crate::fmi_sys::fmi3::fmi3InstanceEnvironment,
            log_message: $crate::fmi_sys::fmi3::fmi3LogMessageCallback,
        ) -> $crate::fmi_sys::fmi3::fmi3Instance {
            $crate::fmi3::exchange::instantiate_model_exchange::<$model>(
                instance_name,
                token,
                resource_path,
                logging_on,
                environment,
                log_message,
            )
        }
        const _: $crate::fmi_sys::fmi3::fmi3InstantiateModelExchangeTYPE =
            Some(fmi3InstantiateModelExchange);

        #[doc = "FMI 3.0 `fmi3InstantiateScheduledExecution` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
            instance_name: $crate::fmi_sys::fmi3::fmi3String,
            _token: $crate::fmi_sys::fmi3::fmi3String,
            _resource_path: $crate::fmi_sys::fmi3::fmi3String,
            _visible: $crate::fmi_sys::fmi3::fmi3Boolean,
            _logging_on: $crate::fmi_sys::fmi3::fmi3Boolean,
            environment: $crate::fmi_sys::fmi3::fmi3InstanceEnvironment,
            log_message: $crate::fmi_sys::fmi3::fmi3LogMessageCallback,
            _clock_update: $crate::fmi_sys::fmi3::fmi3ClockUpdateCallback,
            _lock_preemption: $crate::fmi_sys::fmi3::fmi3LockPreemptionCallback,
            _unlock_preemption: $crate::fmi_sys::fmi3::fmi3UnlockPreemptionCallback,
        ) -> $crate::fmi_sys::fmi3::fmi3Instance {
            $crate::fmi3::functions::instantiate_refused("fmi3InstantiateScheduledExecution", instance_name, environment, log_message, <$model as $crate::Model>::LOG_CATEGORIES)
        }
        const _: $crate::fmi_sys::fmi3::fmi3InstantiateScheduledExecutionTYPE = Some(fmi3InstantiateScheduledExecution);

        #[doc = "FMI 3.0 `fmi3FreeInstance` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3FreeInstance(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) {
            $crate::fmi3::functions::free_instance::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi3::fmi3FreeInstanceTYPE = Some(fmi3FreeInstance);

        #[doc = "FMI 3.0 `fmi3EnterInitializationMode` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3EnterInitializationMode(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _tolerance_defined: $crate::fmi_sys::fmi3::fmi3Boolean,
            _tolerance: $crate::fmi_sys::fmi3::fmi3Float64,
            start_time: $crate::fmi_sys::fmi3::fmi3Float64,
            stop_time_defined: $crate::fmi_sys::fmi3::fmi3Boolean,
            stop_time: $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::enter_initialization_mode::<$model>(c, start_time, stop_time_defined, stop_time)
        }
        const _: $crate::fmi_sys::fmi3::fmi3EnterInitializationModeTYPE = Some(fmi3EnterInitializationMode);

        #[doc = "FMI 3.0 `fmi3ExitInitializationMode` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3ExitInitializationMode(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::exit_initialization_mode::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi3::fmi3ExitInitializationModeTYPE = Some(fmi3ExitInitializationMode);

        #[doc = "FMI 3.0 `fmi3Terminate` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3Terminate(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::terminate::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi3::fmi3TerminateTYPE = Some(fmi3Terminate);

        #[doc = "FMI 3.0 `fmi3Reset` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3Reset(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::reset::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi3::fmi3ResetTYPE = Some(fmi3Reset);

        #[doc = "FMI 3.0 `fmi3DoStep` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3DoStep(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            current_communication_point: $crate::fmi_sys::fmi3::fmi3Float64,
            communication_step_size: $crate::fmi_sys::fmi3::fmi3Float64,
            _no_set_fmu_state_prior_to_current_point: $crate::fmi_sys::fmi3::fmi3Boolean,
            event_handling_needed: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            terminate_simulation: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            early_return: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            last_successful_time: *mut $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::functions::do_step::<$model>(
                c,
                current_communication_point,
                communication_step_size,
                $crate::fmi3::functions::StepOut {
                    event_handling_needed,
                    terminate_simulation,
                    early_return,
                    last_successful_time,
                },
            )
        }
        const _: $crate::fmi_sys::fmi3::fmi3DoStepTYPE = Some(fmi3DoStep);

        #[doc = "FMI 3.0 `fmi3GetFMUState` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetFMUState(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            fmu_state: *mut $crate::fmi_sys::fmi3::fmi3FMUState,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::status($crate::states::get_fmu_state::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::GetFMUstate, "fmi3GetFMUState"), fmu_state))
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetFMUStateTYPE = Some(fmi3GetFMUState);

        #[doc = "FMI 3.0 `fmi3SetFMUState` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetFMUState(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            fmu_state: $crate::fmi_sys::fmi3::fmi3FMUState,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::status($crate::states::set_fmu_state::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SetFMUstate, "fmi3SetFMUState"), fmu_state))
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetFMUStateTYPE = Some(fmi3SetFMUState);

        #[doc = "FMI 3.0 `fmi3FreeFMUState` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3FreeFMUState(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            fmu_state: *mut $crate::fmi_sys::fmi3::fmi3FMUState,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::status($crate::states::free_fmu_state::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::FreeFMUstate, "fmi3FreeFMUState"), fmu_state))
        }
        const _: $crate::fmi_sys::fmi3::fmi3FreeFMUStateTYPE = Some(fmi3FreeFMUState);

        #[doc = "FMI 3.0 `fmi3SerializedFMUStateSize` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            fmu_state: $crate::fmi_sys::fmi3::fmi3FMUState,
            size: *mut usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::status($crate::states::serialized_fmu_state_size::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SerializedFMUstateSize, "fmi3SerializedFMUStateSize"), fmu_state, size))
        }
        const _: $crate::fmi_sys::fmi3::fmi3SerializedFMUStateSizeTYPE = Some(fmi3SerializedFMUStateSize);

        #[doc = "FMI 3.0 `fmi3SerializeFMUState` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SerializeFMUState(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            fmu_state: $crate::fmi_sys::fmi3::fmi3FMUState,
            serialized_state: *mut $crate::fmi_sys::fmi3::fmi3Byte,
            size: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::status($crate::states::serialize_fmu_state::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::SerializeFMUstate, "fmi3SerializeFMUState"), fmu_state, serialized_state.cast(), size))
        }
        const _: $crate::fmi_sys::fmi3::fmi3SerializeFMUStateTYPE = Some(fmi3SerializeFMUState);

        #[doc = "FMI 3.0 `fmi3DeserializeFMUState` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3DeserializeFMUState(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            serialized_state: *const $crate::fmi_sys::fmi3::fmi3Byte,
            size: usize,
            fmu_state: *mut $crate::fmi_sys::fmi3::fmi3FMUState,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::status($crate::states::deserialize_fmu_state::<$model>(c, $crate::fmi3::Call::fmi3($crate::Function::DeSerializeFMUstate, "fmi3DeserializeFMUState"), serialized_state.cast(), size, fmu_state))
        }
        const _: $crate::fmi_sys::fmi3::fmi3DeserializeFMUStateTYPE = Some(fmi3DeserializeFMUState);

        $crate::export_fmi3_values!($model);
        $crate::export_fmi3_refused!($model);
        $crate::export_fmi3_exchange!($model);
    };
}

//! The Model Exchange half of [`export_fmi2!`](crate::export_fmi2): the ten `fmi2…`
//! functions of FMI 2.0 §3.2, emitted for every FMU (one binary serves both interfaces; an
//! FMU whose description declares no `<ModelExchange>` refuses fmi2ModelExchange at
//! fmi2Instantiate, so these are never reached with a live instance of it).

/// Emits the Model Exchange functions of the [`Model`](crate::Model) type given, each checked
/// at compile time against `fmi-sys`'s `fmi2…TYPE` typedef. Invoked by
/// [`export_fmi2!`](crate::export_fmi2); not to be invoked directly.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi2_model_exchange {
    ($model:ty) => {
        #[doc = "FMI 2.0 `fmi2EnterEventMode` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterEventMode(
            c: $crate::fmi_sys::fmi2::fmi2Component,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::enter_event_mode::<$model>(c, $crate::Function::EnterEventMode)
        }
        const _: $crate::fmi_sys::fmi2::fmi2EnterEventModeTYPE = Some(fmi2EnterEventMode);

        #[doc = "FMI 2.0 `fmi2NewDiscreteStates` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            event_info: *mut $crate::fmi_sys::fmi2::fmi2EventInfo,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::new_discrete_states::<$model>(
                c,
                $crate::Function::NewDiscreteStates,
                event_info,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2NewDiscreteStatesTYPE = Some(fmi2NewDiscreteStates);

        #[doc = "FMI 2.0 `fmi2EnterContinuousTimeMode` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(
            c: $crate::fmi_sys::fmi2::fmi2Component,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::enter_continuous_time_mode::<$model>(
                c,
                $crate::Function::EnterContinuousTimeMode,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2EnterContinuousTimeModeTYPE =
            Some(fmi2EnterContinuousTimeMode);

        #[doc = "FMI 2.0 `fmi2CompletedIntegratorStep` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            _no_set_fmu_state_prior_to_current_point: $crate::fmi_sys::fmi2::fmi2Boolean,
            enter_event_mode: *mut $crate::fmi_sys::fmi2::fmi2Boolean,
            terminate_simulation: *mut $crate::fmi_sys::fmi2::fmi2Boolean,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::completed_integrator_step::<$model>(
                c,
                $crate::Function::CompletedIntegratorStep,
                enter_event_mode,
                terminate_simulation,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2CompletedIntegratorStepTYPE =
            Some(fmi2CompletedIntegratorStep);

        #[doc = "FMI 2.0 `fmi2SetTime` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetTime(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            time: $crate::fmi_sys::fmi2::fmi2Real,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::set_time::<$model>(c, $crate::Function::SetTime, time)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetTimeTYPE = Some(fmi2SetTime);

        #[doc = "FMI 2.0 `fmi2SetContinuousStates` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetContinuousStates(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            x: *const $crate::fmi_sys::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::set_continuous_states::<$model>(
                c,
                $crate::Function::SetContinuousStates,
                x,
                nx,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetContinuousStatesTYPE = Some(fmi2SetContinuousStates);

        #[doc = "FMI 2.0 `fmi2GetDerivatives` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetDerivatives(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            derivatives: *mut $crate::fmi_sys::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::get_derivatives::<$model>(
                c,
                $crate::Function::GetDerivatives,
                derivatives,
                nx,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetDerivativesTYPE = Some(fmi2GetDerivatives);

        #[doc = "FMI 2.0 `fmi2GetEventIndicators` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetEventIndicators(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            event_indicators: *mut $crate::fmi_sys::fmi2::fmi2Real,
            ni: usize,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::get_event_indicators::<$model>(
                c,
                $crate::Function::GetEventIndicators,
                event_indicators,
                ni,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetEventIndicatorsTYPE = Some(fmi2GetEventIndicators);

        #[doc = "FMI 2.0 `fmi2GetContinuousStates` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetContinuousStates(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            x: *mut $crate::fmi_sys::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::get_continuous_states::<$model>(
                c,
                $crate::Function::GetContinuousStates,
                x,
                nx,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetContinuousStatesTYPE = Some(fmi2GetContinuousStates);

        #[doc = "FMI 2.0 `fmi2GetNominalsOfContinuousStates` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            x_nominal: *mut $crate::fmi_sys::fmi2::fmi2Real,
            nx: usize,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::exchange::get_nominals_of_continuous_states::<$model>(
                c,
                $crate::Function::GetNominalsOfContinuousStates,
                x_nominal,
                nx,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetNominalsOfContinuousStatesTYPE =
            Some(fmi2GetNominalsOfContinuousStates);
    };
}

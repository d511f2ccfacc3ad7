//! The Model Exchange part of [`export_fmi3!`](crate::export_fmi3), over
//! [`crate::fmi3::exchange`] and [`crate::fmi3::directional`].

/// Emits FMI 3.0's Model Exchange functions of the [`Model`](crate::Model) type given, each
/// checked at compile time against `fmi-sys`'s `fmi3…TYPE` typedef. Invoked by
/// [`export_fmi3!`](crate::export_fmi3); not to be invoked directly.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_exchange {
    ($model:ty) => {
        #[doc = "FMI 3.0 `fmi3GetDirectionalDerivative` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            unknowns: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            n_knowns: usize,
            seed: *const $crate::fmi_sys::fmi3::fmi3Float64,
            n_seed: usize,
            sensitivity: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            n_sensitivity: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::directional::get_directional_derivative::<$model>(
                c, unknowns, n_unknowns, knowns, n_knowns, seed, n_seed, sensitivity, n_sensitivity,
            )
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetDirectionalDerivativeTYPE = Some(fmi3GetDirectionalDerivative);

        #[doc = "FMI 3.0 `fmi3EnterEventMode` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3EnterEventMode(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::enter_event_mode::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi3::fmi3EnterEventModeTYPE = Some(fmi3EnterEventMode);

        #[doc = "FMI 3.0 `fmi3UpdateDiscreteStates` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            again: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            terminate: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            nominals_changed: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            values_changed: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            next_defined: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            next_time: *mut $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::update_discrete_states::<$model>(
                c,
                $crate::fmi3::exchange::UpdateOut {
                    again,
                    terminate,
                    nominals_changed,
                    values_changed,
                    next_defined,
                    next_time,
                },
            )
        }
        const _: $crate::fmi_sys::fmi3::fmi3UpdateDiscreteStatesTYPE = Some(fmi3UpdateDiscreteStates);

        #[doc = "FMI 3.0 `fmi3EnterContinuousTimeMode` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::enter_continuous_time_mode::<$model>(c)
        }
        const _: $crate::fmi_sys::fmi3::fmi3EnterContinuousTimeModeTYPE = Some(fmi3EnterContinuousTimeMode);

        #[doc = "FMI 3.0 `fmi3CompletedIntegratorStep` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            _no_set_fmu_state_prior: $crate::fmi_sys::fmi3::fmi3Boolean,
            enter_event_mode: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
            terminate_simulation: *mut $crate::fmi_sys::fmi3::fmi3Boolean,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::completed_integrator_step::<$model>(c, enter_event_mode, terminate_simulation)
        }
        const _: $crate::fmi_sys::fmi3::fmi3CompletedIntegratorStepTYPE = Some(fmi3CompletedIntegratorStep);

        #[doc = "FMI 3.0 `fmi3SetTime` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetTime(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            time: $crate::fmi_sys::fmi3::fmi3Float64,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::set_time::<$model>(c, time)
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetTimeTYPE = Some(fmi3SetTime);

        #[doc = "FMI 3.0 `fmi3SetContinuousStates` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetContinuousStates(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            x: *const $crate::fmi_sys::fmi3::fmi3Float64,
            nx: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::set_continuous_states::<$model>(c, x, nx)
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetContinuousStatesTYPE = Some(fmi3SetContinuousStates);

        #[doc = "FMI 3.0 `fmi3GetContinuousStateDerivatives` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            dx: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            nx: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::get_continuous_state_derivatives::<$model>(c, dx, nx)
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetContinuousStateDerivativesTYPE = Some(fmi3GetContinuousStateDerivatives);

        #[doc = "FMI 3.0 `fmi3GetEventIndicators` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetEventIndicators(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            z: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            nz: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::get_event_indicators::<$model>(c, z, nz)
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetEventIndicatorsTYPE = Some(fmi3GetEventIndicators);

        #[doc = "FMI 3.0 `fmi3GetContinuousStates` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetContinuousStates(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            x: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            nx: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::get_continuous_states::<$model>(c, x, nx)
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetContinuousStatesTYPE = Some(fmi3GetContinuousStates);

        #[doc = "FMI 3.0 `fmi3GetNominalsOfContinuousStates` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            nominals: *mut $crate::fmi_sys::fmi3::fmi3Float64,
            nx: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::get_nominals_of_continuous_states::<$model>(c, nominals, nx)
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetNominalsOfContinuousStatesTYPE = Some(fmi3GetNominalsOfContinuousStates);

        #[doc = "FMI 3.0 `fmi3GetNumberOfEventIndicators` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            n: *mut usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::get_number::<$model>(c, n, true)
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetNumberOfEventIndicatorsTYPE = Some(fmi3GetNumberOfEventIndicators);

        #[doc = "FMI 3.0 `fmi3GetNumberOfContinuousStates` of the model (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            n: *mut usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            $crate::fmi3::exchange::get_number::<$model>(c, n, false)
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetNumberOfContinuousStatesTYPE = Some(fmi3GetNumberOfContinuousStates);
    };
}

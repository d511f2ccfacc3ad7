//! The FMU-state part of [`export_fmi2!`](crate::export_fmi2): fmi2GetFMUstate,
//! fmi2SetFMUstate, fmi2FreeFMUstate and the three serialization functions of FMI 2.0 §2.1.8,
//! each delegating to the glue's versioned states ([`states`](crate::states)).

/// Emits the six FMU-state functions of the [`Model`](crate::Model) type given, each checked at
/// compile time against `fmi-sys`'s `fmi2…TYPE` typedef. Invoked by
/// [`export_fmi2!`](crate::export_fmi2); not to be invoked directly.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi2_states {
    ($model:ty) => {
        #[doc = "FMI 2.0 `fmi2GetFMUstate` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2GetFMUstate(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            fmu_state: *mut $crate::fmi_sys::fmi2::fmi2FMUstate,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::states::get_fmu_state::<$model>(c, $crate::Function::GetFMUstate, fmu_state)
        }
        const _: $crate::fmi_sys::fmi2::fmi2GetFMUstateTYPE = Some(fmi2GetFMUstate);

        #[doc = "FMI 2.0 `fmi2SetFMUstate` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SetFMUstate(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            fmu_state: $crate::fmi_sys::fmi2::fmi2FMUstate,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::states::set_fmu_state::<$model>(c, $crate::Function::SetFMUstate, fmu_state)
        }
        const _: $crate::fmi_sys::fmi2::fmi2SetFMUstateTYPE = Some(fmi2SetFMUstate);

        #[doc = "FMI 2.0 `fmi2FreeFMUstate` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            fmu_state: *mut $crate::fmi_sys::fmi2::fmi2FMUstate,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::states::free_fmu_state::<$model>(c, $crate::Function::FreeFMUstate, fmu_state)
        }
        const _: $crate::fmi_sys::fmi2::fmi2FreeFMUstateTYPE = Some(fmi2FreeFMUstate);

        #[doc = "FMI 2.0 `fmi2SerializedFMUstateSize` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            fmu_state: $crate::fmi_sys::fmi2::fmi2FMUstate,
            size: *mut usize,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::states::serialized_fmu_state_size::<$model>(
                c,
                $crate::Function::SerializedFMUstateSize,
                fmu_state,
                size,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2SerializedFMUstateSizeTYPE =
            Some(fmi2SerializedFMUstateSize);

        #[doc = "FMI 2.0 `fmi2SerializeFMUstate` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            fmu_state: $crate::fmi_sys::fmi2::fmi2FMUstate,
            serialized_state: *mut $crate::fmi_sys::fmi2::fmi2Byte,
            size: usize,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::states::serialize_fmu_state::<$model>(
                c,
                $crate::Function::SerializeFMUstate,
                fmu_state,
                serialized_state,
                size,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2SerializeFMUstateTYPE = Some(fmi2SerializeFMUstate);

        #[doc = "FMI 2.0 `fmi2DeSerializeFMUstate` of the model (see `fmi2_export`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
            c: $crate::fmi_sys::fmi2::fmi2Component,
            serialized_state: *const $crate::fmi_sys::fmi2::fmi2Byte,
            size: usize,
            fmu_state: *mut $crate::fmi_sys::fmi2::fmi2FMUstate,
        ) -> $crate::fmi_sys::fmi2::fmi2Status {
            $crate::states::deserialize_fmu_state::<$model>(
                c,
                $crate::Function::DeSerializeFMUstate,
                serialized_state,
                size,
                fmu_state,
            )
        }
        const _: $crate::fmi_sys::fmi2::fmi2DeSerializeFMUstateTYPE = Some(fmi2DeSerializeFMUstate);
    };
}

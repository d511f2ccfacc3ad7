//! The get/set half of [`export_fmi3!`](crate::export_fmi3): fmi3Get… and fmi3Set… of every
//! FMI 3.0 type, Float64, Int32 and Boolean served, the others refused.

/// Emits fmi3GetFloat64 … fmi3SetClock of the [`Model`](crate::Model) type given, each checked
/// at compile time against `fmi-sys`'s `fmi3…TYPE` typedef. Invoked by
/// [`export_fmi3!`](crate::export_fmi3); not to be invoked directly.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_values {
    ($model:ty) => {
        $crate::export_fmi3_value!($model, fmi3GetFloat64, fmi3GetFloat64TYPE, get, f64, mut, fmi3Float64, GetReal);
        $crate::export_fmi3_value!($model, fmi3GetInt32, fmi3GetInt32TYPE, get, i32, mut, fmi3Int32, GetInteger);
        $crate::export_fmi3_value!($model, fmi3GetBoolean, fmi3GetBooleanTYPE, get, bool, mut, fmi3Boolean, GetBoolean);
        $crate::export_fmi3_value!($model, fmi3SetFloat64, fmi3SetFloat64TYPE, set, f64, const, fmi3Float64, SetReal);
        $crate::export_fmi3_value!($model, fmi3SetInt32, fmi3SetInt32TYPE, set, i32, const, fmi3Int32, SetInteger);
        $crate::export_fmi3_value!($model, fmi3SetBoolean, fmi3SetBooleanTYPE, set, bool, const, fmi3Boolean, SetBoolean);

        $crate::export_fmi3_other!($model, fmi3GetFloat32, fmi3GetFloat32TYPE, mut, fmi3Float32, GetReal, "Float32");
        $crate::export_fmi3_other!($model, fmi3GetInt8, fmi3GetInt8TYPE, mut, fmi3Int8, GetInteger, "Int8");
        $crate::export_fmi3_other!($model, fmi3GetUInt8, fmi3GetUInt8TYPE, mut, fmi3UInt8, GetInteger, "UInt8");
        $crate::export_fmi3_other!($model, fmi3GetInt16, fmi3GetInt16TYPE, mut, fmi3Int16, GetInteger, "Int16");
        $crate::export_fmi3_other!($model, fmi3GetUInt16, fmi3GetUInt16TYPE, mut, fmi3UInt16, GetInteger, "UInt16");
        $crate::export_fmi3_other!($model, fmi3GetUInt32, fmi3GetUInt32TYPE, mut, fmi3UInt32, GetInteger, "UInt32");
        $crate::export_fmi3_other!($model, fmi3GetInt64, fmi3GetInt64TYPE, mut, fmi3Int64, GetInteger, "Int64");
        $crate::export_fmi3_other!($model, fmi3GetUInt64, fmi3GetUInt64TYPE, mut, fmi3UInt64, GetInteger, "UInt64");
        $crate::export_fmi3_other!($model, fmi3GetString, fmi3GetStringTYPE, mut, fmi3String, GetString, "String");
        $crate::export_fmi3_other!($model, fmi3SetFloat32, fmi3SetFloat32TYPE, const, fmi3Float32, SetReal, "Float32");
        $crate::export_fmi3_other!($model, fmi3SetInt8, fmi3SetInt8TYPE, const, fmi3Int8, SetInteger, "Int8");
        $crate::export_fmi3_other!($model, fmi3SetUInt8, fmi3SetUInt8TYPE, const, fmi3UInt8, SetInteger, "UInt8");
        $crate::export_fmi3_other!($model, fmi3SetInt16, fmi3SetInt16TYPE, const, fmi3Int16, SetInteger, "Int16");
        $crate::export_fmi3_other!($model, fmi3SetUInt16, fmi3SetUInt16TYPE, const, fmi3UInt16, SetInteger, "UInt16");
        $crate::export_fmi3_other!($model, fmi3SetUInt32, fmi3SetUInt32TYPE, const, fmi3UInt32, SetInteger, "UInt32");
        $crate::export_fmi3_other!($model, fmi3SetInt64, fmi3SetInt64TYPE, const, fmi3Int64, SetInteger, "Int64");
        $crate::export_fmi3_other!($model, fmi3SetUInt64, fmi3SetUInt64TYPE, const, fmi3UInt64, SetInteger, "UInt64");
        $crate::export_fmi3_other!($model, fmi3SetString, fmi3SetStringTYPE, const, fmi3String, SetString, "String");

        #[doc = "FMI 3.0 `fmi3GetBinary` of the model: no Binary variables (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetBinary(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            nvr: usize,
            _value_sizes: *mut usize,
            _values: *mut $crate::fmi_sys::fmi3::fmi3Binary,
            _n_values: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            let call = $crate::fmi3::Call::fmi3($crate::Function::GetString, "fmi3GetBinary");
            $crate::fmi3::access::other_type::<$model>(c, call, vr, nvr, "Binary")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetBinaryTYPE = Some(fmi3GetBinary);

        #[doc = "FMI 3.0 `fmi3SetBinary` of the model: no Binary variables (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetBinary(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            nvr: usize,
            _value_sizes: *const usize,
            _values: *const $crate::fmi_sys::fmi3::fmi3Binary,
            _n_values: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            let call = $crate::fmi3::Call::fmi3($crate::Function::SetString, "fmi3SetBinary");
            $crate::fmi3::access::other_type::<$model>(c, call, vr, nvr, "Binary")
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetBinaryTYPE = Some(fmi3SetBinary);

        #[doc = "FMI 3.0 `fmi3GetClock` of the model: no clocks (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3GetClock(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            nvr: usize,
            _values: *mut $crate::fmi_sys::fmi3::fmi3Clock,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            let call = $crate::fmi3::Call::fmi3($crate::Function::GetBoolean, "fmi3GetClock");
            $crate::fmi3::access::other_type::<$model>(c, call, vr, nvr, "Clock")
        }
        const _: $crate::fmi_sys::fmi3::fmi3GetClockTYPE = Some(fmi3GetClock);

        #[doc = "FMI 3.0 `fmi3SetClock` of the model: no clocks (see `fmi2_export::fmi3`)."]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn fmi3SetClock(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            nvr: usize,
            _values: *const $crate::fmi_sys::fmi3::fmi3Clock,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            let call = $crate::fmi3::Call::fmi3($crate::Function::SetBoolean, "fmi3SetClock");
            $crate::fmi3::access::other_type::<$model>(c, call, vr, nvr, "Clock")
        }
        const _: $crate::fmi_sys::fmi3::fmi3SetClockTYPE = Some(fmi3SetClock);
    };
}

/// One served fmi3Get…/fmi3Set… function (see [`export_fmi3_values!`]).
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_value {
    ($model:ty, $name:ident, $ty:ident, $how:ident, $rust:ty, $ptr:ident, $c:ident, $row:ident) => {
        #[doc = concat!("FMI 3.0 `", stringify!($name), "` of the model (see `fmi2_export::fmi3`).")]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn $name(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            nvr: usize,
            values: *$ptr $crate::fmi_sys::fmi3::$c,
            n_values: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            let call = $crate::fmi3::Call::fmi3($crate::Function::$row, stringify!($name));
            $crate::fmi3::access::$how::<$model, $rust>(
                c,
                call,
                vr,
                nvr,
                values.cast(),
                n_values,
            )
        }
        const _: $crate::fmi_sys::fmi3::$ty = Some($name);
    };
}

/// One refused fmi3Get…/fmi3Set… function of a type the FMUs have no variable of.
#[doc(hidden)]
#[macro_export]
macro_rules! export_fmi3_other {
    ($model:ty, $name:ident, $ty:ident, $ptr:ident, $c:ident, $row:ident, $asked:literal) => {
        #[doc = concat!("FMI 3.0 `", stringify!($name), "` of the model: no ", $asked, " variables (see `fmi2_export::fmi3`).")]
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        pub unsafe extern "C" fn $name(
            c: $crate::fmi_sys::fmi3::fmi3Instance,
            vr: *const $crate::fmi_sys::fmi3::fmi3ValueReference,
            nvr: usize,
            _values: *$ptr $crate::fmi_sys::fmi3::$c,
            _n_values: usize,
        ) -> $crate::fmi_sys::fmi3::fmi3Status {
            let call = $crate::fmi3::Call::fmi3($crate::Function::$row, stringify!($name));
            $crate::fmi3::access::other_type::<$model>(c, call, vr, nvr, $asked)
        }
        const _: $crate::fmi_sys::fmi3::$ty = Some($name);
    };
}

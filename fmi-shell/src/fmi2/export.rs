//! `export_fmi2!(Model)`: the 34 `#[no_mangle] extern "C"` symbols of FMI 2.0 co-simulation,
//! each forwarding to the generic function of the same name in [`crate::fmi2::functions`].
//! A cdylib crate invokes it once; the symbols are the FMU's whole C interface.

/// The [`crate::fmi2::types::Fmi2Api`] of the exports in scope, from the list of
/// [`crate::fmi2_function_table!`] (its signatures are checked by the struct's field types).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_api_of_exports {
    ($($field:ident $name:ident $ty:ident ($($arg:ty),*) $(-> $ret:ty)?;)*) => {
        $crate::fmi2::types::Fmi2Api { $($field: $name),* }
    };
}

/// FMI 2.0's Get and Set functions of the four value types: `function name(values pointer)`,
/// each `(c, vr, nvr, value)` passed on to the generic function.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_value_exports {
    ($($to:ident $name:ident($values:ty)),* $(,)?) => {
        $crate::__forward_exports! {$(
            $name(c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize, value: $values)
                -> fmi2Status => $to;
        )*}
    };
}

/// FMI 2.0's five status queries: `function name(value type)`, each `(c, s, value)`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi2_status_exports {
    ($($to:ident $name:ident($value:ty)),* $(,)?) => {
        $crate::__forward_exports! {$(
            $name(c: fmi2Component, s: fmi2StatusKind, value: *mut $value) -> fmi2Status => $to;
        )*}
    };
}

#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use ::std::os::raw::c_char;
            use $crate::fmi2::functions as f;
            use $crate::fmi2::types::{
                fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate,
                fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type,
                fmi2ValueReference,
            };
            type M = $model;

            // The table importers load, built from the exports: an export whose signature is not
            // the typedef they call it through is a compile error here.
            use $crate::__fmi2_api_of_exports;
            const _: $crate::fmi2::types::Fmi2Api =
                $crate::fmi2_function_table!(__fmi2_api_of_exports);

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
                f::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const c_char {
                f::get_version()
            }
            $crate::__set_debug_logging_export!(
                fmi2SetDebugLogging(c: fmi2Component, fmi2Boolean, fmi2String) -> fmi2Status
            );
            // In the order of the FMI 2.0 standard's sections (2.1.5 to 2.1.8, 4.2), the order
            // the C headers list them in.
            $crate::__forward_exports! {
                fmi2Instantiate(
                    instanceName: fmi2String, fmuType: fmi2Type, fmuGUID: fmi2String,
                    fmuResourceLocation: fmi2String, functions: *const fmi2CallbackFunctions,
                    visible: fmi2Boolean, loggingOn: fmi2Boolean,
                ) -> fmi2Component => instantiate;
                fmi2FreeInstance(c: fmi2Component) => free_instance;
                fmi2SetupExperiment(
                    c: fmi2Component, toleranceDefined: fmi2Boolean, tolerance: fmi2Real,
                    startTime: fmi2Real, stopTimeDefined: fmi2Boolean, stopTime: fmi2Real,
                ) -> fmi2Status => setup_experiment;
            }
            $crate::__instance_exports! { c: fmi2Component, fmi2Status;
                fmi2EnterInitializationMode => enter_initialization_mode,
                fmi2ExitInitializationMode => exit_initialization_mode,
                fmi2Terminate => terminate, fmi2Reset => reset,
            }
            $crate::__fmi2_value_exports! {
                get_real fmi2GetReal(*mut fmi2Real), get_integer fmi2GetInteger(*mut fmi2Integer),
                get_boolean fmi2GetBoolean(*mut fmi2Boolean),
                get_string fmi2GetString(*mut fmi2String), set_real fmi2SetReal(*const fmi2Real),
                set_integer fmi2SetInteger(*const fmi2Integer),
                set_boolean fmi2SetBoolean(*const fmi2Boolean),
                set_string fmi2SetString(*const fmi2String),
            }
            $crate::__fmu_state_exports!(
                c: fmi2Component, FMUstate: fmi2FMUstate, fmi2Byte, fmi2Status;
                fmi2GetFMUstate, fmi2SetFMUstate, fmi2FreeFMUstate, fmi2SerializedFMUstateSize,
                fmi2SerializeFMUstate, fmi2DeSerializeFMUstate => de_serialize_fmu_state
            );
            $crate::__forward_exports! {
                fmi2GetDirectionalDerivative(
                    c: fmi2Component, vUnknown_ref: *const fmi2ValueReference, nUnknown: usize,
                    vKnown_ref: *const fmi2ValueReference, nKnown: usize,
                    dvKnown: *const fmi2Real, dvUnknown: *mut fmi2Real,
                ) -> fmi2Status => get_directional_derivative;
                fmi2SetRealInputDerivatives(
                    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                    order: *const fmi2Integer, value: *const fmi2Real,
                ) -> fmi2Status => set_real_input_derivatives;
                fmi2GetRealOutputDerivatives(
                    c: fmi2Component, vr: *const fmi2ValueReference, nvr: usize,
                    order: *const fmi2Integer, value: *mut fmi2Real,
                ) -> fmi2Status => get_real_output_derivatives;
                fmi2DoStep(
                    c: fmi2Component, currentCommunicationPoint: fmi2Real,
                    communicationStepSize: fmi2Real,
                    noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
                ) -> fmi2Status => do_step;
            }
            $crate::__instance_exports! { c: fmi2Component, fmi2Status;
                fmi2CancelStep => cancel_step,
            }
            $crate::__fmi2_status_exports! {
                get_status fmi2GetStatus(fmi2Status), get_real_status fmi2GetRealStatus(fmi2Real),
                get_integer_status fmi2GetIntegerStatus(fmi2Integer),
                get_boolean_status fmi2GetBooleanStatus(fmi2Boolean),
                get_string_status fmi2GetStringStatus(fmi2String),
            }
        }
    };
}

//! `export_fmi3!(Model)`: the 75 `#[no_mangle] extern "C"` symbols of FMI 3.0, each
//! forwarding to a generic function of [`crate::fmi3::functions`] (those of features the FMU
//! does not have go to `not_provided` / `no_such_type_*` with the reason). A cdylib crate
//! invokes it once, next to or instead of `export_fmi2!`: the two symbol sets do not clash.

/// FMI 3.0's Get and Set functions of the value types with the plain signature `(instance,
/// valueReferences, nValueReferences, values, nValues)`, `$ptr` being `mut` (Get) or `const`
/// (Set): an entry `name(type) function` forwards to that generic function, an entry
/// `name(type) "Type"` is refused by `$refuse` with the type's name. `@refuse` alone makes one
/// refused function of any further parameters (the Binary and Clock ones).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_value_exports {
    (@refuse $refuse:ident $name:ident $type_name:literal ($($arg:ident: $ty:ty),*)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
            nValueReferences: usize, $($arg: $ty),*
        ) -> fmi3Status {
            let function = stringify!($name);
            f::$refuse::<M>(instance, function, $type_name, valueReferences, nValueReferences)
        }
    };
    (@one $ptr:tt $refuse:ident $name:ident $ty:ident $type_name:literal) => {
        $crate::__fmi3_value_exports!(
            @refuse $refuse $name $type_name (values: *$ptr $ty, nValues: usize)
        );
    };
    (@one $ptr:tt $refuse:ident $name:ident $ty:ident $to:ident) => {
        $crate::__forward_exports! {
            $name(
                instance: fmi3Instance, valueReferences: *const fmi3ValueReference,
                nValueReferences: usize, values: *$ptr $ty, nValues: usize,
            ) -> fmi3Status => $to;
        }
    };
    ($ptr:tt $refuse:ident: $($name:ident($ty:ident) $how:tt),* $(,)?) => {
        $($crate::__fmi3_value_exports!(@one $ptr $refuse $name $ty $how);)*
    };
}

/// FMI 3.0 functions of features the FMU does not have, grouped by the reason `f::not_provided`
/// gives (one of `f::NO_*`): `name(the parameters after instance)`.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi3_refused_exports {
    ($($why:ident { $($name:ident($($arg:ident: $ty:ty),* $(,)?);)* })*) => {$($(
        #[no_mangle]
        pub unsafe extern "C" fn $name(instance: fmi3Instance, $($arg: $ty),*) -> fmi3Status {
            f::not_provided::<M>(instance, stringify!($name), f::$why)
        }
    )*)*};
}

#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[allow(
            non_snake_case,
            unused_variables,
            clippy::missing_safety_doc,
            clippy::too_many_arguments
        )]
        mod __fmi3_exports {
            use super::*;
            use ::std::os::raw::c_char;
            use $crate::fmi3::functions as f;
            use $crate::fmi3::types::{
                fmi3Binary, fmi3Boolean, fmi3Byte, fmi3Clock, fmi3ClockUpdateCallback,
                fmi3DependencyKind, fmi3FMUState, fmi3Float32, fmi3Float64, fmi3Instance,
                fmi3InstanceEnvironment, fmi3Int16, fmi3Int32, fmi3Int64, fmi3Int8,
                fmi3IntermediateUpdateCallback, fmi3IntervalQualifier, fmi3LockPreemptionCallback,
                fmi3LogMessageCallback, fmi3Status, fmi3String, fmi3UInt16, fmi3UInt32, fmi3UInt64,
                fmi3UInt8, fmi3UnlockPreemptionCallback, fmi3ValueReference,
            };
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                f::get_version()
            }
            // In the order of the FMI 3.0 standard's fmi3Functions.h, the order the C headers list
            // them in.
            $crate::__set_debug_logging_export!(
                fmi3SetDebugLogging(instance: fmi3Instance, fmi3Boolean, fmi3String) -> fmi3Status
            );
            $crate::__forward_exports! {
                fmi3InstantiateModelExchange(
                    instanceName: fmi3String, instantiationToken: fmi3String,
                    resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean,
                    instanceEnvironment: fmi3InstanceEnvironment,
                    logMessage: fmi3LogMessageCallback,
                ) -> fmi3Instance => instantiate_model_exchange;
                fmi3InstantiateCoSimulation(
                    instanceName: fmi3String, instantiationToken: fmi3String,
                    resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean,
                    eventModeUsed: fmi3Boolean, earlyReturnAllowed: fmi3Boolean,
                    requiredIntermediateVariables: *const fmi3ValueReference,
                    nRequiredIntermediateVariables: usize,
                    instanceEnvironment: fmi3InstanceEnvironment,
                    logMessage: fmi3LogMessageCallback,
                    intermediateUpdate: fmi3IntermediateUpdateCallback,
                ) -> fmi3Instance => instantiate_co_simulation;
                fmi3InstantiateScheduledExecution(
                    instanceName: fmi3String, instantiationToken: fmi3String,
                    resourcePath: fmi3String, visible: fmi3Boolean, loggingOn: fmi3Boolean,
                    instanceEnvironment: fmi3InstanceEnvironment,
                    logMessage: fmi3LogMessageCallback, clockUpdate: fmi3ClockUpdateCallback,
                    lockPreemption: fmi3LockPreemptionCallback,
                    unlockPreemption: fmi3UnlockPreemptionCallback,
                ) -> fmi3Instance => instantiate_scheduled_execution;
                fmi3FreeInstance(instance: fmi3Instance) => free_instance;
                fmi3EnterInitializationMode(
                    instance: fmi3Instance, toleranceDefined: fmi3Boolean, tolerance: fmi3Float64,
                    startTime: fmi3Float64, stopTimeDefined: fmi3Boolean, stopTime: fmi3Float64,
                ) -> fmi3Status => enter_initialization_mode;
            }
            $crate::__instance_exports! { instance: fmi3Instance, fmi3Status;
                fmi3ExitInitializationMode => exit_initialization_mode,
            }
            $crate::__fmi3_refused_exports! {
                NO_EVENT_MODE {
                    fmi3EnterEventMode();
                }
            }
            $crate::__instance_exports! { instance: fmi3Instance, fmi3Status;
                fmi3Terminate => terminate, fmi3Reset => reset,
            }
            $crate::__fmi3_value_exports! { mut no_such_type_get:
                fmi3GetFloat32(fmi3Float32) "Float32", fmi3GetFloat64(fmi3Float64) get_float64,
                fmi3GetInt8(fmi3Int8) "Int8", fmi3GetUInt8(fmi3UInt8) "UInt8",
                fmi3GetInt16(fmi3Int16) "Int16", fmi3GetUInt16(fmi3UInt16) "UInt16",
                fmi3GetInt32(fmi3Int32) get_int32, fmi3GetUInt32(fmi3UInt32) "UInt32",
                fmi3GetInt64(fmi3Int64) "Int64", fmi3GetUInt64(fmi3UInt64) "UInt64",
                fmi3GetBoolean(fmi3Boolean) get_boolean, fmi3GetString(fmi3String) "String",
            }
            $crate::__fmi3_value_exports!(@refuse no_such_type_get fmi3GetBinary "Binary" (
                valueSizes: *mut usize, values: *mut fmi3Binary, nValues: usize
            ));
            $crate::__fmi3_value_exports!(
                @refuse no_such_type_get fmi3GetClock "Clock" (values: *mut fmi3Clock)
            );
            $crate::__fmi3_value_exports! { const no_such_type_set:
                fmi3SetFloat32(fmi3Float32) "Float32", fmi3SetFloat64(fmi3Float64) set_float64,
                fmi3SetInt8(fmi3Int8) "Int8", fmi3SetUInt8(fmi3UInt8) "UInt8",
                fmi3SetInt16(fmi3Int16) "Int16", fmi3SetUInt16(fmi3UInt16) "UInt16",
                fmi3SetInt32(fmi3Int32) set_int32, fmi3SetUInt32(fmi3UInt32) "UInt32",
                fmi3SetInt64(fmi3Int64) "Int64", fmi3SetUInt64(fmi3UInt64) "UInt64",
                fmi3SetBoolean(fmi3Boolean) set_boolean, fmi3SetString(fmi3String) "String",
            }
            $crate::__fmi3_value_exports!(@refuse no_such_type_set fmi3SetBinary "Binary" (
                valueSizes: *const usize, values: *const fmi3Binary, nValues: usize
            ));
            $crate::__fmi3_value_exports!(
                @refuse no_such_type_set fmi3SetClock "Clock" (values: *const fmi3Clock)
            );
            $crate::__fmi3_refused_exports! {
                NO_DEPENDENCIES {
                    fmi3GetNumberOfVariableDependencies(
                        valueReference: fmi3ValueReference, nDependencies: *mut usize,
                    );
                    fmi3GetVariableDependencies(
                        dependent: fmi3ValueReference, elementIndicesOfDependent: *mut usize,
                        independents: *mut fmi3ValueReference,
                        elementIndicesOfIndependents: *mut usize,
                        dependencyKinds: *mut fmi3DependencyKind, nDependencies: usize,
                    );
                }
            }
            $crate::__fmu_state_exports!(
                instance: fmi3Instance, FMUState: fmi3FMUState, fmi3Byte, fmi3Status;
                fmi3GetFMUState, fmi3SetFMUState, fmi3FreeFMUState, fmi3SerializedFMUStateSize,
                fmi3SerializeFMUState, fmi3DeserializeFMUState => deserialize_fmu_state
            );
            $crate::__fmi3_refused_exports! {
                NO_DIRECTIONAL {
                    fmi3GetDirectionalDerivative(
                        unknowns: *const fmi3ValueReference, nUnknowns: usize,
                        knowns: *const fmi3ValueReference, nKnowns: usize,
                        seed: *const fmi3Float64, nSeed: usize,
                        sensitivity: *mut fmi3Float64, nSensitivity: usize,
                    );
                }
                NO_ADJOINT {
                    fmi3GetAdjointDerivative(
                        unknowns: *const fmi3ValueReference, nUnknowns: usize,
                        knowns: *const fmi3ValueReference, nKnowns: usize,
                        seed: *const fmi3Float64, nSeed: usize,
                        sensitivity: *mut fmi3Float64, nSensitivity: usize,
                    );
                }
                NO_CONFIGURATION {
                    fmi3EnterConfigurationMode();
                    fmi3ExitConfigurationMode();
                }
                NO_CLOCKS {
                    fmi3GetIntervalDecimal(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        intervals: *mut fmi3Float64, qualifiers: *mut fmi3IntervalQualifier,
                    );
                    fmi3GetIntervalFraction(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64,
                        qualifiers: *mut fmi3IntervalQualifier,
                    );
                    fmi3GetShiftDecimal(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        shifts: *mut fmi3Float64,
                    );
                    fmi3GetShiftFraction(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        counters: *mut fmi3UInt64, resolutions: *mut fmi3UInt64,
                    );
                    fmi3SetIntervalDecimal(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        intervals: *const fmi3Float64,
                    );
                    fmi3SetIntervalFraction(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        counters: *const fmi3UInt64, resolutions: *const fmi3UInt64,
                    );
                    fmi3SetShiftDecimal(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        shifts: *const fmi3Float64,
                    );
                    fmi3SetShiftFraction(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        counters: *const fmi3UInt64, resolutions: *const fmi3UInt64,
                    );
                }
                NO_EVENT_MODE {
                    fmi3EvaluateDiscreteStates();
                    fmi3UpdateDiscreteStates(
                        discreteStatesNeedUpdate: *mut fmi3Boolean,
                        terminateSimulation: *mut fmi3Boolean,
                        nominalsOfContinuousStatesChanged: *mut fmi3Boolean,
                        valuesOfContinuousStatesChanged: *mut fmi3Boolean,
                        nextEventTimeDefined: *mut fmi3Boolean, nextEventTime: *mut fmi3Float64,
                    );
                }
                NO_MODEL_EXCHANGE {
                    fmi3EnterContinuousTimeMode();
                    fmi3CompletedIntegratorStep(
                        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                        enterEventMode: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
                    );
                    fmi3SetTime(time: fmi3Float64);
                    fmi3SetContinuousStates(
                        continuousStates: *const fmi3Float64, nContinuousStates: usize,
                    );
                    fmi3GetContinuousStateDerivatives(
                        derivatives: *mut fmi3Float64, nContinuousStates: usize,
                    );
                    fmi3GetEventIndicators(
                        eventIndicators: *mut fmi3Float64, nEventIndicators: usize,
                    );
                    fmi3GetContinuousStates(
                        continuousStates: *mut fmi3Float64, nContinuousStates: usize,
                    );
                    fmi3GetNominalsOfContinuousStates(
                        nominals: *mut fmi3Float64, nContinuousStates: usize,
                    );
                    fmi3GetNumberOfEventIndicators(nEventIndicators: *mut usize);
                    fmi3GetNumberOfContinuousStates(nContinuousStates: *mut usize);
                }
            }
            $crate::__instance_exports! { instance: fmi3Instance, fmi3Status;
                fmi3EnterStepMode => enter_step_mode,
            }
            $crate::__fmi3_refused_exports! {
                NO_OUTPUT_DERIVATIVES {
                    fmi3GetOutputDerivatives(
                        valueReferences: *const fmi3ValueReference, nValueReferences: usize,
                        orders: *const fmi3Int32, values: *mut fmi3Float64, nValues: usize,
                    );
                }
            }
            $crate::__forward_exports! {
                fmi3DoStep(
                    instance: fmi3Instance, currentCommunicationPoint: fmi3Float64,
                    communicationStepSize: fmi3Float64,
                    noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
                    eventHandlingNeeded: *mut fmi3Boolean, terminateSimulation: *mut fmi3Boolean,
                    earlyReturn: *mut fmi3Boolean, lastSuccessfulTime: *mut fmi3Float64,
                ) -> fmi3Status => do_step;
            }
            $crate::__fmi3_refused_exports! {
                NO_SCHEDULED_EXECUTION {
                    fmi3ActivateModelPartition(
                        clockReference: fmi3ValueReference, activationTime: fmi3Float64,
                    );
                }
            }
        }
    };
}

//! [`crate::export_fmi3!`]: the FMI 3.0 entry points of an FMU binary.

/// Exports the FMI 3.0 Co-Simulation C API of the [`Slave`] type `$model` from the invoking
/// cdylib, in a module `fmi3_api`, beside [`export_fmi2!`]'s: one library serves an FMU of
/// either version. Invoke it once per FMU binary.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        /// The FMI 3.0 C API, each function forwarding to [`fmi_export::ffi3`].
        #[allow(non_snake_case, unsafe_code, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub mod fmi3_api {
            use ::std::ffi::c_char;
            use $crate::ffi3::sys::*;
            type M = $model;

            /// fmi3GetVersion.
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3GetVersion() -> *const c_char {
                $crate::ffi3::fmi3GetVersion::<M>()
            }

            /// fmi3InstantiateModelExchange: not an interface of this FMU (NULL).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3InstantiateModelExchange(
                _name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                _env: fmi3InstanceEnvironment,
                _log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                $crate::ffi3::fmi3InstantiateModelExchange::<M>()
            }

            /// fmi3InstantiateScheduledExecution: not an interface of this FMU (NULL).
            #[unsafe(no_mangle)]
            pub extern "C" fn fmi3InstantiateScheduledExecution(
                _name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                _env: fmi3InstanceEnvironment,
                _log: fmi3LogMessageCallback,
                _clock: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                $crate::ffi3::fmi3InstantiateScheduledExecution::<M>()
            }

            $crate::__fmi_forward! { ffi3;
            /// fmi3InstantiateCoSimulation: an instance, after checking the instantiation token.
            fn fmi3InstantiateCoSimulation(
                instance_name: fmi3String,
                token: fmi3String,
                resource_path: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                required: *const fmi3ValueReference,
                n_required: usize,
                env: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                intermediate_update: fmi3IntermediateUpdateCallback
            ) -> fmi3Instance;
            /// fmi3FreeInstance.
            fn fmi3FreeInstance(c: fmi3Instance);
            /// fmi3SetDebugLogging.
            fn fmi3SetDebugLogging(
                c: fmi3Instance,
                logging_on: fmi3Boolean,
                n: usize,
                categories: *const fmi3String
            ) -> fmi3Status;
            /// fmi3EnterInitializationMode: the start time, then initialization mode.
            fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tolerance_defined: fmi3Boolean,
                tolerance: fmi3Float64,
                start: fmi3Float64,
                stop_defined: fmi3Boolean,
                stop: fmi3Float64
            ) -> fmi3Status;
            /// fmi3ExitInitializationMode: into step mode.
            fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status;
            /// fmi3Terminate.
            fn fmi3Terminate(c: fmi3Instance) -> fmi3Status;
            /// fmi3Reset.
            fn fmi3Reset(c: fmi3Instance) -> fmi3Status;
            /// fmi3GetFloat64, `time` included.
            fn fmi3GetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3Float64,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3SetFloat64.
            fn fmi3SetFloat64(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3Float64,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3GetInt32.
            fn fmi3GetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3Int32,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3SetInt32.
            fn fmi3SetInt32(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3Int32,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3GetBoolean: the FMU has no Boolean variables.
            fn fmi3GetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3Boolean,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3SetBoolean: the FMU has no Boolean variables.
            fn fmi3SetBoolean(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3Boolean,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3GetString; the strings stay valid until the next call.
            fn fmi3GetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *mut fmi3String,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3SetString.
            fn fmi3SetString(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                values: *const fmi3String,
                n_values: usize
            ) -> fmi3Status;
            /// fmi3GetFMUState: a snapshot, new or overwriting `*state`.
            fn fmi3GetFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status;
            /// fmi3SetFMUState.
            fn fmi3SetFMUState(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status;
            /// fmi3FreeFMUState.
            fn fmi3FreeFMUState(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status;
            /// fmi3SerializedFMUStateSize.
            fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize
            ) -> fmi3Status;
            /// fmi3SerializeFMUState.
            fn fmi3SerializeFMUState(
                c: fmi3Instance,
                state: fmi3FMUState,
                out: *mut fmi3Byte,
                size: usize
            ) -> fmi3Status;
            /// fmi3DeserializeFMUState.
            fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                data: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState
            ) -> fmi3Status;
            /// fmi3EnterStepMode: no event mode to leave.
            fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status;
            /// fmi3DoStep: a completed step, no event, no early return.
            fn fmi3DoStep(
                c: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                no_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64
            ) -> fmi3Status;
            }

            $crate::__fmi_unsupported! { fmi3Instance, fmi3Status, "fmi3Error";
            fn fmi3EnterEventMode() "hasEventMode is false";
            fn fmi3GetFloat32(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3Float32, _a3: usize) "this FMU has no Float32 variables";
            fn fmi3GetInt8(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3Int8, _a3: usize) "this FMU has no Int8 variables";
            fn fmi3GetUInt8(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3UInt8, _a3: usize) "this FMU has no UInt8 variables";
            fn fmi3GetInt16(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3Int16, _a3: usize) "this FMU has no Int16 variables";
            fn fmi3GetUInt16(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3UInt16, _a3: usize) "this FMU has no UInt16 variables";
            fn fmi3GetUInt32(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3UInt32, _a3: usize) "this FMU has no UInt32 variables";
            fn fmi3GetInt64(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3Int64, _a3: usize) "this FMU has no Int64 variables";
            fn fmi3GetUInt64(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3UInt64, _a3: usize) "this FMU has no UInt64 variables";
            fn fmi3GetBinary(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut usize, _a3: *mut fmi3Binary, _a4: usize) "this FMU has no Binary variables";
            fn fmi3GetClock(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3Clock) "this FMU has no clocks";
            fn fmi3SetFloat32(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Float32, _a3: usize) "this FMU has no Float32 variables";
            fn fmi3SetInt8(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Int8, _a3: usize) "this FMU has no Int8 variables";
            fn fmi3SetUInt8(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3UInt8, _a3: usize) "this FMU has no UInt8 variables";
            fn fmi3SetInt16(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Int16, _a3: usize) "this FMU has no Int16 variables";
            fn fmi3SetUInt16(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3UInt16, _a3: usize) "this FMU has no UInt16 variables";
            fn fmi3SetUInt32(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3UInt32, _a3: usize) "this FMU has no UInt32 variables";
            fn fmi3SetInt64(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Int64, _a3: usize) "this FMU has no Int64 variables";
            fn fmi3SetUInt64(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3UInt64, _a3: usize) "this FMU has no UInt64 variables";
            fn fmi3SetBinary(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const usize, _a3: *const fmi3Binary, _a4: usize) "this FMU has no Binary variables";
            fn fmi3SetClock(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Clock) "this FMU has no clocks";
            fn fmi3GetNumberOfVariableDependencies(_a0: fmi3ValueReference, _a1: *mut usize) "the model description gives no dependencies";
            fn fmi3GetVariableDependencies(_a0: fmi3ValueReference, _a1: *mut usize, _a2: *mut fmi3ValueReference, _a3: *mut usize, _a4: *mut fmi3DependencyKind, _a5: usize) "the model description gives no dependencies";
            fn fmi3GetDirectionalDerivative(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3ValueReference, _a3: usize, _a4: *const fmi3Float64, _a5: usize, _a6: *mut fmi3Float64, _a7: usize) "providesDirectionalDerivatives is false";
            fn fmi3GetAdjointDerivative(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3ValueReference, _a3: usize, _a4: *const fmi3Float64, _a5: usize, _a6: *mut fmi3Float64, _a7: usize) "providesAdjointDerivatives is false";
            fn fmi3EnterConfigurationMode() "this FMU has no structural parameters";
            fn fmi3ExitConfigurationMode() "this FMU has no structural parameters";
            fn fmi3GetIntervalDecimal(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3Float64, _a3: *mut fmi3IntervalQualifier) "this FMU has no clocks";
            fn fmi3GetIntervalFraction(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3UInt64, _a3: *mut fmi3UInt64, _a4: *mut fmi3IntervalQualifier) "this FMU has no clocks";
            fn fmi3GetShiftDecimal(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3Float64) "this FMU has no clocks";
            fn fmi3GetShiftFraction(_a0: *const fmi3ValueReference, _a1: usize, _a2: *mut fmi3UInt64, _a3: *mut fmi3UInt64) "this FMU has no clocks";
            fn fmi3SetIntervalDecimal(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Float64) "this FMU has no clocks";
            fn fmi3SetIntervalFraction(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3UInt64, _a3: *const fmi3UInt64) "this FMU has no clocks";
            fn fmi3SetShiftDecimal(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Float64) "this FMU has no clocks";
            fn fmi3SetShiftFraction(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3UInt64, _a3: *const fmi3UInt64) "this FMU has no clocks";
            fn fmi3EvaluateDiscreteStates() "this FMU has no event mode";
            fn fmi3UpdateDiscreteStates(_a0: *mut fmi3Boolean, _a1: *mut fmi3Boolean, _a2: *mut fmi3Boolean, _a3: *mut fmi3Boolean, _a4: *mut fmi3Boolean, _a5: *mut fmi3Float64) "this FMU has no event mode";
            fn fmi3EnterContinuousTimeMode() "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3CompletedIntegratorStep(_a0: fmi3Boolean, _a1: *mut fmi3Boolean, _a2: *mut fmi3Boolean) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3SetTime(_a0: fmi3Float64) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3SetContinuousStates(_a0: *const fmi3Float64, _a1: usize) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3GetContinuousStateDerivatives(_a0: *mut fmi3Float64, _a1: usize) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3GetEventIndicators(_a0: *mut fmi3Float64, _a1: usize) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3GetContinuousStates(_a0: *mut fmi3Float64, _a1: usize) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3GetNominalsOfContinuousStates(_a0: *mut fmi3Float64, _a1: usize) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3GetNumberOfEventIndicators(_a0: *mut usize) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3GetNumberOfContinuousStates(_a0: *mut usize) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi3GetOutputDerivatives(_a0: *const fmi3ValueReference, _a1: usize, _a2: *const fmi3Int32, _a3: *mut fmi3Float64, _a4: usize) "maxOutputDerivativeOrder is 0";
            fn fmi3ActivateModelPartition(_a0: fmi3ValueReference, _a1: fmi3Float64) "a Co-Simulation FMU has no Scheduled Execution interface";
            }
        }
    };
}

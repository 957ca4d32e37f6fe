//! What every FMI 2.0 Co-Simulation FMU of mrsim shares, so that each FMU writes only its model:
//!
//! - [`description`]: the interface as one variable table, from which `modelDescription.xml`,
//!   the GUID and the documentation's table are derived.
//! - [`lifecycle`]: the allowed-state table of the FMI 2.0 state machine.
//! - [`slave`]: the [`Slave`] trait an instance implements in safe Rust.
//! - [`ffi`]: the C API over any [`Slave`] (the crate's unsafe code), exported under the FMI
//!   names by [`export_fmi2!`] in the FMU's own cdylib.
//! - [`error`]: [`FmiError`] and the resource-location URI.
#![deny(unsafe_code)]

pub mod description;
pub mod error;
#[allow(unsafe_code)]
pub mod ffi;
pub mod lifecycle;
pub mod slave;

pub use description::{Causality, Interface, Kind, Variable};
pub use error::{FmiError, Severity, resource_path};
pub use lifecycle::{Call, Phase};
pub use slave::Slave;

/// Exports the FMI 2.0 Co-Simulation C API of the [`Slave`] type `$model` (a full path, such
/// as `crate::instance::Instance`) from the invoking cdylib, in a module `fmi2_api`. Invoke it
/// once per FMU binary, in a crate that no other FMU binary links: the symbols are global.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        /// The FMI 2.0 C API, each function forwarding to [`fmi_export::ffi`].
        #[allow(non_snake_case, unsafe_code, clippy::missing_safety_doc)]
        pub mod fmi2_api {
            use $crate::ffi::sys::*;
            use ::std::ffi::c_char;
            type M = $model;

        /// fmi2GetTypesPlatform.
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
            $crate::ffi::fmi2GetTypesPlatform::<M>()
        }

        /// fmi2GetVersion.
        #[unsafe(no_mangle)]
        pub extern "C" fn fmi2GetVersion() -> *const c_char {
            $crate::ffi::fmi2GetVersion::<M>()
        }

        /// fmi2Instantiate: a Co-Simulation instance, after checking the type and the GUID.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Instantiate(instance_name: fmi2String, fmu_type: fmi2Type, fmu_guid: fmi2String, resource_location: fmi2String, functions: *const fmi2CallbackFunctions, _visible: fmi2Boolean, logging_on: fmi2Boolean) -> fmi2Component {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2Instantiate::<M>(instance_name, fmu_type, fmu_guid, resource_location, functions, _visible, logging_on) }
        }

        /// fmi2FreeInstance.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component)  {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2FreeInstance::<M>(c) }
        }

        /// fmi2SetDebugLogging.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetDebugLogging(c: fmi2Component, logging_on: fmi2Boolean, n: usize, categories: *const fmi2String) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SetDebugLogging::<M>(c, logging_on, n, categories) }
        }

        /// fmi2SetupExperiment.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetupExperiment(c: fmi2Component, _tolerance_defined: fmi2Boolean, _tolerance: fmi2Real, start: fmi2Real, _stop_defined: fmi2Boolean, _stop: fmi2Real) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SetupExperiment::<M>(c, _tolerance_defined, _tolerance, start, _stop_defined, _stop) }
        }

        /// fmi2EnterInitializationMode.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2EnterInitializationMode::<M>(c) }
        }

        /// fmi2ExitInitializationMode.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2ExitInitializationMode::<M>(c) }
        }

        /// fmi2Terminate.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2Terminate::<M>(c) }
        }

        /// fmi2Reset.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2Reset::<M>(c) }
        }

        /// fmi2GetReal.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Real) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetReal::<M>(c, vr, n, value) }
        }

        /// fmi2SetReal.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetReal(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Real) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SetReal::<M>(c, vr, n, value) }
        }

        /// fmi2GetInteger.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2Integer) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetInteger::<M>(c, vr, n, value) }
        }

        /// fmi2SetInteger.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetInteger(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2Integer) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SetInteger::<M>(c, vr, n, value) }
        }

        /// fmi2GetBoolean: the FMU has no Boolean variables.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetBoolean(c: fmi2Component, _vr: *const fmi2ValueReference, n: usize, _value: *mut fmi2Boolean) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetBoolean::<M>(c, _vr, n, _value) }
        }

        /// fmi2SetBoolean: the FMU has no Boolean variables.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetBoolean(c: fmi2Component, _vr: *const fmi2ValueReference, n: usize, _value: *const fmi2Boolean) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SetBoolean::<M>(c, _vr, n, _value) }
        }

        /// fmi2GetString; the strings stay valid until the next call.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *mut fmi2String) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetString::<M>(c, vr, n, value) }
        }

        /// fmi2SetString.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetString(c: fmi2Component, vr: *const fmi2ValueReference, n: usize, value: *const fmi2String) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SetString::<M>(c, vr, n, value) }
        }

        /// fmi2GetFMUstate: a snapshot, new or overwriting `*state`.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetFMUstate::<M>(c, state) }
        }

        /// fmi2SetFMUstate.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SetFMUstate::<M>(c, state) }
        }

        /// fmi2FreeFMUstate.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2FreeFMUstate::<M>(c, state) }
        }

        /// fmi2SerializedFMUstateSize.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SerializedFMUstateSize(c: fmi2Component, state: fmi2FMUstate, size: *mut usize) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SerializedFMUstateSize::<M>(c, state, size) }
        }

        /// fmi2SerializeFMUstate.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SerializeFMUstate(c: fmi2Component, state: fmi2FMUstate, out: *mut fmi2Byte, size: usize) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2SerializeFMUstate::<M>(c, state, out, size) }
        }

        /// fmi2DeSerializeFMUstate.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2DeSerializeFMUstate(c: fmi2Component, data: *const fmi2Byte, size: usize, state: *mut fmi2FMUstate) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2DeSerializeFMUstate::<M>(c, data, size, state) }
        }

        /// fmi2DoStep.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2DoStep(c: fmi2Component, t: fmi2Real, h: fmi2Real, _no_prior: fmi2Boolean) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2DoStep::<M>(c, t, h, _no_prior) }
        }

        /// fmi2CancelStep: steps complete synchronously, so there is nothing to cancel.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2CancelStep::<M>(c) }
        }

        /// fmi2GetStatus: no asynchronous step is ever pending.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetStatus(c: fmi2Component, _kind: fmi2StatusKind, _value: *mut fmi2Status) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetStatus::<M>(c, _kind, _value) }
        }

        /// fmi2GetRealStatus: fmi2LastSuccessfulTime.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetRealStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Real) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetRealStatus::<M>(c, kind, value) }
        }

        /// fmi2GetIntegerStatus: none available.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetIntegerStatus(c: fmi2Component, _kind: fmi2StatusKind, _value: *mut fmi2Integer) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetIntegerStatus::<M>(c, _kind, _value) }
        }

        /// fmi2GetBooleanStatus: fmi2Terminated is always false.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetBooleanStatus(c: fmi2Component, kind: fmi2StatusKind, value: *mut fmi2Boolean) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetBooleanStatus::<M>(c, kind, value) }
        }

        /// fmi2GetStringStatus: none available.
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetStringStatus(c: fmi2Component, _kind: fmi2StatusKind, _value: *mut fmi2String) -> fmi2Status {
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::fmi2GetStringStatus::<M>(c, _kind, _value) }
        }

        #[doc = "`fmi2GetDirectionalDerivative`: not supported (providesDirectionalDerivative is false); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetDirectionalDerivative(c: fmi2Component, a: *const fmi2ValueReference, b: usize, d: *const fmi2ValueReference, e: usize, f: *const fmi2Real, g: *mut fmi2Real) -> fmi2Status {
            let _ = a; let _ = b; let _ = d; let _ = e; let _ = f; let _ = g;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative is false") }
        }

        #[doc = "`fmi2SetRealInputDerivatives`: not supported (canInterpolateInputs is false); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetRealInputDerivatives(c: fmi2Component, a: *const fmi2ValueReference, b: usize, d: *const fmi2Integer, e: *const fmi2Real) -> fmi2Status {
            let _ = a; let _ = b; let _ = d; let _ = e;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs is false") }
        }

        #[doc = "`fmi2GetRealOutputDerivatives`: not supported (MaxOutputDerivativeOrder is 0); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(c: fmi2Component, a: *const fmi2ValueReference, b: usize, d: *const fmi2Integer, e: *mut fmi2Real) -> fmi2Status {
            let _ = a; let _ = b; let _ = d; let _ = e;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "MaxOutputDerivativeOrder is 0") }
        }

        #[doc = "`fmi2EnterEventMode`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {

            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2EnterEventMode", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2NewDiscreteStates`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2NewDiscreteStates(c: fmi2Component, a: *mut fmi2EventInfo) -> fmi2Status {
            let _ = a;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2NewDiscreteStates", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2EnterContinuousTimeMode`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {

            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2EnterContinuousTimeMode", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2CompletedIntegratorStep`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2CompletedIntegratorStep(c: fmi2Component, a: fmi2Boolean, b: *mut fmi2Boolean, d: *mut fmi2Boolean) -> fmi2Status {
            let _ = a; let _ = b; let _ = d;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2CompletedIntegratorStep", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2SetTime`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, a: fmi2Real) -> fmi2Status {
            let _ = a;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2SetTime", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2SetContinuousStates`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2SetContinuousStates(c: fmi2Component, a: *const fmi2Real, b: usize) -> fmi2Status {
            let _ = a; let _ = b;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2SetContinuousStates", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2GetDerivatives`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetDerivatives(c: fmi2Component, a: *mut fmi2Real, b: usize) -> fmi2Status {
            let _ = a; let _ = b;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2GetDerivatives", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2GetEventIndicators`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetEventIndicators(c: fmi2Component, a: *mut fmi2Real, b: usize) -> fmi2Status {
            let _ = a; let _ = b;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2GetEventIndicators", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2GetContinuousStates`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetContinuousStates(c: fmi2Component, a: *mut fmi2Real, b: usize) -> fmi2Status {
            let _ = a; let _ = b;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2GetContinuousStates", "a Co-Simulation FMU has no Model Exchange interface") }
        }

        #[doc = "`fmi2GetNominalsOfContinuousStates`: not supported (a Co-Simulation FMU has no Model Exchange interface); returns fmi2Error."]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(c: fmi2Component, a: *mut fmi2Real, b: usize) -> fmi2Status {
            let _ = a; let _ = b;
            // SAFETY: forwarded unchanged: the importer's FMI 2.0 contract for this call is
            // the generic function's.
            unsafe { $crate::ffi::unsupported::<M>(c, "fmi2GetNominalsOfContinuousStates", "a Co-Simulation FMU has no Model Exchange interface") }
        }
        }
    };
}

//! What every FMI 2.0 and FMI 3.0 Co-Simulation FMU of mrsim shares, so that each FMU writes only
//! its model:
//!
//! - [`description`]: the interface as one variable table, from which `modelDescription.xml`,
//!   the GUID and the documentation's table are derived.
//! - [`lifecycle`]: the allowed-state tables of the FMI 2.0 and FMI 3.0 state machines.
//! - [`slave`]: the [`Slave`] trait an instance implements in safe Rust.
//! - [`guard`]: every call checked against the allowed-state table before the [`Slave`] sees it.
//! - [`ffi`]: the C API over any [`Slave`] (the crate's unsafe code), exported under the FMI
//!   names by [`export_fmi2!`] in the FMU's own cdylib; [`ffi3`] the FMI 3.0 C API beside it,
//!   exported by [`export_fmi3!`] from the same library.
//! - [`error`]: [`FmiError`] and the resource-location URI.
//! - `package` (feature `package`): the FMU archive written from its contents.
#![deny(unsafe_code)]

pub mod description;
pub mod error;
mod export3;
#[allow(unsafe_code)]
pub mod ffi;
#[allow(unsafe_code)]
pub mod ffi3;
pub mod guard;
pub mod lifecycle;
#[cfg(feature = "package")]
pub mod package;
pub mod slave;

pub use description::{Causality, Interface, Kind, Variable};
pub use error::{FmiError, Severity, resource_path};
pub use lifecycle::{Call, Phase, Version};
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
            use ::std::ffi::c_char;
            use $crate::ffi::sys::*;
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

            $crate::__fmi_forward! { ffi;
            /// fmi2Instantiate: a Co-Simulation instance, after checking the type and the GUID.
            fn fmi2Instantiate(
                instance_name: fmi2String,
                fmu_type: fmi2Type,
                fmu_guid: fmi2String,
                resource_location: fmi2String,
                functions: *const fmi2CallbackFunctions,
                _visible: fmi2Boolean,
                logging_on: fmi2Boolean
            ) -> fmi2Component;
            /// fmi2FreeInstance.
            fn fmi2FreeInstance(c: fmi2Component);
            /// fmi2SetDebugLogging.
            fn fmi2SetDebugLogging(
                c: fmi2Component,
                logging_on: fmi2Boolean,
                n: usize,
                categories: *const fmi2String
            ) -> fmi2Status;
            /// fmi2SetupExperiment.
            fn fmi2SetupExperiment(
                c: fmi2Component,
                _tolerance_defined: fmi2Boolean,
                _tolerance: fmi2Real,
                start: fmi2Real,
                _stop_defined: fmi2Boolean,
                _stop: fmi2Real
            ) -> fmi2Status;
            /// fmi2EnterInitializationMode.
            fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status;
            /// fmi2ExitInitializationMode.
            fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status;
            /// fmi2Terminate.
            fn fmi2Terminate(c: fmi2Component) -> fmi2Status;
            /// fmi2Reset.
            fn fmi2Reset(c: fmi2Component) -> fmi2Status;
            /// fmi2GetReal.
            fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Real
            ) -> fmi2Status;
            /// fmi2SetReal.
            fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Real
            ) -> fmi2Status;
            /// fmi2GetInteger.
            fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2Integer
            ) -> fmi2Status;
            /// fmi2SetInteger.
            fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2Integer
            ) -> fmi2Status;
            /// fmi2GetBoolean: the FMU has no Boolean variables.
            fn fmi2GetBoolean(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                n: usize,
                _value: *mut fmi2Boolean
            ) -> fmi2Status;
            /// fmi2SetBoolean: the FMU has no Boolean variables.
            fn fmi2SetBoolean(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                n: usize,
                _value: *const fmi2Boolean
            ) -> fmi2Status;
            /// fmi2GetString; the strings stay valid until the next call.
            fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *mut fmi2String
            ) -> fmi2Status;
            /// fmi2SetString.
            fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                value: *const fmi2String
            ) -> fmi2Status;
            /// fmi2GetFMUstate: a snapshot, new or overwriting `*state`.
            fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
            /// fmi2SetFMUstate.
            fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status;
            /// fmi2FreeFMUstate.
            fn fmi2FreeFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status;
            /// fmi2SerializedFMUstateSize.
            fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut usize
            ) -> fmi2Status;
            /// fmi2SerializeFMUstate.
            fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                out: *mut fmi2Byte,
                size: usize
            ) -> fmi2Status;
            /// fmi2DeSerializeFMUstate.
            fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                data: *const fmi2Byte,
                size: usize,
                state: *mut fmi2FMUstate
            ) -> fmi2Status;
            /// fmi2DoStep.
            fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                _no_prior: fmi2Boolean
            ) -> fmi2Status;
            /// fmi2CancelStep: steps complete synchronously, so there is nothing to cancel.
            fn fmi2CancelStep(c: fmi2Component) -> fmi2Status;
            /// fmi2GetStatus: no asynchronous step is ever pending.
            fn fmi2GetStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2Status
            ) -> fmi2Status;
            /// fmi2GetRealStatus: fmi2LastSuccessfulTime.
            fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real
            ) -> fmi2Status;
            /// fmi2GetIntegerStatus: none available.
            fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2Integer
            ) -> fmi2Status;
            /// fmi2GetBooleanStatus: fmi2Terminated is always false.
            fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean
            ) -> fmi2Status;
            /// fmi2GetStringStatus: none available.
            fn fmi2GetStringStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2String
            ) -> fmi2Status;
            }

            $crate::__fmi_unsupported! { fmi2Component, fmi2Status, "fmi2Error";
            fn fmi2GetDirectionalDerivative(
                _a: *const fmi2ValueReference,
                _b: usize,
                _d: *const fmi2ValueReference,
                _e: usize,
                _f: *const fmi2Real,
                _g: *mut fmi2Real
            ) "providesDirectionalDerivative is false";
            fn fmi2SetRealInputDerivatives(
                _a: *const fmi2ValueReference,
                _b: usize,
                _d: *const fmi2Integer,
                _e: *const fmi2Real
            ) "canInterpolateInputs is false";
            fn fmi2GetRealOutputDerivatives(
                _a: *const fmi2ValueReference,
                _b: usize,
                _d: *const fmi2Integer,
                _e: *mut fmi2Real
            ) "MaxOutputDerivativeOrder is 0";
            fn fmi2EnterEventMode() "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2NewDiscreteStates(
                _a: *mut fmi2EventInfo
            ) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2EnterContinuousTimeMode() "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2CompletedIntegratorStep(
                _a: fmi2Boolean,
                _b: *mut fmi2Boolean,
                _d: *mut fmi2Boolean
            ) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2SetTime(_a: fmi2Real) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2SetContinuousStates(
                _a: *const fmi2Real,
                _b: usize
            ) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2GetDerivatives(
                _a: *mut fmi2Real,
                _b: usize
            ) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2GetEventIndicators(
                _a: *mut fmi2Real,
                _b: usize
            ) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2GetContinuousStates(
                _a: *mut fmi2Real,
                _b: usize
            ) "a Co-Simulation FMU has no Model Exchange interface";
            fn fmi2GetNominalsOfContinuousStates(
                _a: *mut fmi2Real,
                _b: usize
            ) "a Co-Simulation FMU has no Model Exchange interface";
            }
        }
    };
}

/// The `#[no_mangle]` wrappers of [`export_fmi2!`] and [`export_fmi3!`] that forward a call
/// unchanged to the generic function of the same name in [`ffi`] or [`ffi3`] (`$module`).
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_forward {
    ($module:ident; $($(#[$doc:meta])* fn $name:ident($($arg:ident: $ty:ty),*) $(-> $ret:ty)?;)*) => {$(
        $(#[$doc])*
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            // SAFETY: forwarded unchanged: the importer's FMI contract for this call is the
            // generic function's, which checks every pointer before use.
            unsafe { $crate::$module::$name::<M>($($arg),*) }
        }
    )*};
}

/// The `#[no_mangle]` entry points of [`export_fmi2!`] and [`export_fmi3!`] that this FMU does
/// not support: each returns an error (`$error`, the status `$status` of instances `$instance`)
/// with the reason logged.
#[doc(hidden)]
#[macro_export]
macro_rules! __fmi_unsupported {
    ($instance:ty, $status:ty, $error:literal; $(fn $name:ident($($arg:ident: $ty:ty),*) $why:literal;)*) => {$(
        #[doc = concat!(
            "`", stringify!($name), "`: not supported (", $why, "); returns ", $error, "."
        )]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: $instance $(, $arg: $ty)*) -> $status {
            // SAFETY: `c` is null or an instance this library returned from its instantiation
            // call and the importer has not freed; `unsupported` (one instance type and one set
            // of status codes for both versions) rejects null.
            unsafe { $crate::ffi::unsupported::<M>(c, stringify!($name), $why) }
        }
    )*};
}

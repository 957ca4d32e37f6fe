//! The FMI 3.0 Co-Simulation C API over any [`Slave`]: the functions [`crate::export_fmi3!`]
//! exports under their C names, beside the FMI 2.0 ones of [`crate::ffi`] in the same library.
//!
//! An FMI 3.0 instance is the same [`Component`] as an FMI 2.0 one, with the FMI 3.0 logger: the
//! calls whose semantics are the same in both versions (getting and setting Float64 = Real,
//! Int32 = Integer and String values, the FMU states, terminate, reset, free) run the FMI 2.0
//! entry points, which log under the FMI 3.0 names for an FMI 3.0 instance and check the call
//! against the FMI 3.0 allowed-state table ([`crate::lifecycle::Version::Fmi3`]). What FMI 3.0
//! changed has its own code here: instantiation (an instantiation token, a resource path, a
//! four-argument logger), the start time given to fmi3EnterInitializationMode, the `nValues`
//! of every get and set, the independent variable `time`, and fmi3DoStep's flags.
//!
//! # Safety
//! These functions are called by FMI importers with the pointers the FMI 3.0 standard defines:
//! an instance returned by `fmi3InstantiateCoSimulation` and not yet freed, arrays of the sizes
//! given, flags to write. Null pointers are detected and rejected; other invalid pointers
//! cannot be.
#![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]

use crate::error::FmiError;
use crate::ffi::{self, Component, ERROR, Logger, OK, c_str, slice, slice_mut, with};
use crate::guard;
use crate::lifecycle::Version;
use crate::slave::Slave;
pub use fmi_sys::fmi3 as sys;
use std::ffi::c_char;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use sys::*;

/// The value reference of the independent variable `time` that every FMI 3.0 model description
/// declares (FMI 3.0, 2.4.7.4): outside every value reference our variable tables use.
pub const TIME_VR: u32 = 1_000_000;

/// fmi3GetVersion.
pub fn fmi3GetVersion<M: Slave>() -> *const c_char {
    c"3.0".as_ptr()
}

/// The resources folder an FMI 3.0 `resourcePath` names: a directory path (with or without its
/// trailing separator), or none.
fn resource_dir(path: &str) -> Result<Option<PathBuf>, FmiError> {
    if path.is_empty() {
        return Ok(None);
    }
    let dir = PathBuf::from(path);
    if !dir.is_absolute() {
        return Err(FmiError::error(format!("resourcePath `{path}` is not an absolute path")));
    }
    Ok(Some(dir))
}

/// fmi3InstantiateCoSimulation: an instance, after checking the instantiation token; event
/// mode is refused (the model description says `hasEventMode="false"`), early return is never
/// used, and no intermediate update is ever called.
pub unsafe fn fmi3InstantiateCoSimulation<M: Slave>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required: *const fmi3ValueReference,
    _n_required: usize,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let logger = Logger::Fmi3 { callback: log_message, env };
        let fail = |msg: String| {
            logger.log(ERROR, "logStatusError", &format!("fmi3InstantiateCoSimulation: {msg}"));
            std::ptr::null_mut()
        };
        // SAFETY: pointers the importer passes as FMI 3.0 string arguments; `c_str` rejects
        // null.
        let name = match unsafe { c_str(instance_name, "instanceName") } {
            Ok(n) => n.to_string(),
            Err(e) => return fail(e.message),
        };
        if event_mode_used {
            return fail(
                "eventModeUsed: this FMU has no event mode (hasEventMode is false)".into(),
            );
        }
        let expected = M::interface().guid();
        // SAFETY: as above.
        match unsafe { c_str(token, "instantiationToken") } {
            Ok(t) if t == expected => {}
            Ok(t) => {
                return fail(format!(
                    "instantiationToken {t} does not match this binary's {expected}; the modelDescription.xml belongs to another build"
                ));
            }
            Err(e) => return fail(e.message),
        }
        // SAFETY: as above; a null resource path means none.
        let resources = match (!resource_path.is_null())
            .then(|| unsafe { c_str(resource_path, "resourcePath") })
            .transpose()
            .and_then(|p| p.map_or(Ok(None), resource_dir))
        {
            Ok(r) => r,
            Err(e) => return fail(e.message),
        };
        let inst = M::instantiate(name, resources, Version::Fmi3);
        let comp = Box::new(Component::<M>::new(inst, logger, logging_on));
        Box::into_raw(comp) as fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi3InstantiateModelExchange: not an interface of this FMU (it returns NULL, FMI 3.0).
pub fn fmi3InstantiateModelExchange<M: Slave>() -> fmi3Instance {
    std::ptr::null_mut()
}

/// fmi3InstantiateScheduledExecution: not an interface of this FMU (it returns NULL).
pub fn fmi3InstantiateScheduledExecution<M: Slave>() -> fmi3Instance {
    std::ptr::null_mut()
}

/// fmi3FreeInstance.
pub unsafe fn fmi3FreeInstance<M: Slave>(c: fmi3Instance) {
    // SAFETY: the FMI 3.0 contract of fmi3FreeInstance is fmi2FreeInstance's.
    unsafe { ffi::fmi2FreeInstance::<M>(c) }
}

/// fmi3SetDebugLogging.
pub unsafe fn fmi3SetDebugLogging<M: Slave>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: the FMI 3.0 contract is fmi2SetDebugLogging's, with a C bool for the flag.
    unsafe { ffi::fmi2SetDebugLogging::<M>(c, logging_on.into(), n, categories) }
}

/// fmi3EnterInitializationMode: the experiment's start time and then initialization mode
/// (FMI 3.0 folds fmi2SetupExperiment into this call).
pub unsafe fn fmi3EnterInitializationMode<M: Slave>(
    c: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start: fmi3Float64,
    _stop_defined: fmi3Boolean,
    _stop: fmi3Float64,
) -> fmi3Status {
    // SAFETY: `c` as `with` requires; no pointer argument besides.
    unsafe {
        with::<M>(c, "fmi3EnterInitializationMode", |comp| {
            guard::setup_experiment(&mut comp.inst, start)?;
            guard::enter_initialization(&mut comp.inst).map(|_| OK)
        })
    }
}

/// fmi3ExitInitializationMode.
pub unsafe fn fmi3ExitInitializationMode<M: Slave>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract is fmi2ExitInitializationMode's.
    unsafe { ffi::fmi2ExitInitializationMode::<M>(c) }
}

/// fmi3Terminate.
pub unsafe fn fmi3Terminate<M: Slave>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract is fmi2Terminate's.
    unsafe { ffi::fmi2Terminate::<M>(c) }
}

/// fmi3Reset.
pub unsafe fn fmi3Reset<M: Slave>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: the contract is fmi2Reset's.
    unsafe { ffi::fmi2Reset::<M>(c) }
}

/// Checks FMI 3.0's `nValues` of a scalar get or set: one value per value reference (our
/// variables are scalars).
fn scalars(n_vr: usize, n_values: usize) -> Result<(), FmiError> {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(FmiError::error(format!(
            "nValues = {n_values} for {n_vr} value references: every variable of this FMU is a scalar"
        )))
    }
}

/// fmi3GetFloat64: the Float64 variables, and the independent variable `time` ([`TIME_VR`]).
pub unsafe fn fmi3GetFloat64<M: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: `c` as `with` requires; `vr` and `values` are used only through
    // `slice`/`slice_mut` of `n` elements, which reject null.
    unsafe {
        with::<M>(c, "fmi3GetFloat64", |comp| {
            scalars(n, n_values)?;
            let (vr, values) = (slice(vr, n, "valueReferences")?, slice_mut(values, n, "values")?);
            if !vr.contains(&TIME_VR) {
                guard::get_reals(&mut comp.inst, vr, values)?;
                return Ok(OK);
            }
            for (r, v) in vr.iter().zip(values.iter_mut()) {
                *v = match *r {
                    TIME_VR => comp.inst.time(),
                    r => {
                        let mut one = [0.0];
                        guard::get_reals(&mut comp.inst, &[r], &mut one)?;
                        one[0]
                    }
                };
            }
            Ok(OK)
        })
    }
}

/// fmi3SetFloat64.
pub unsafe fn fmi3SetFloat64<M: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    // SAFETY: `c` as `with` requires; `vr` and `values` are read only through `slice` of `n`
    // elements, which rejects null.
    unsafe {
        with::<M>(c, "fmi3SetFloat64", |comp| {
            scalars(n, n_values)?;
            let (vr, values) = (slice(vr, n, "valueReferences")?, slice(values, n, "values")?);
            for (r, v) in vr.iter().zip(values) {
                if *r == TIME_VR {
                    return Err(FmiError::error(
                        "`time` is the independent variable: it cannot be set",
                    ));
                }
                guard::set_real(&mut comp.inst, *r, *v)?;
            }
            Ok(OK)
        })
    }
}

/// fmi3GetInt32.
pub unsafe fn fmi3GetInt32<M: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    if let Err(e) = scalars(n, n_values) {
        // SAFETY: `unsupported` only logs through the instance `c`, which `with` checks.
        return unsafe { ffi::refuse::<M>(c, "fmi3GetInt32", e) };
    }
    // SAFETY: the contract is fmi2GetInteger's: fmi3Int32 is fmi2Integer (a C int).
    unsafe { ffi::fmi2GetInteger::<M>(c, vr, n, values) }
}

/// fmi3SetInt32.
pub unsafe fn fmi3SetInt32<M: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3Int32,
    n_values: usize,
) -> fmi3Status {
    if let Err(e) = scalars(n, n_values) {
        // SAFETY: as in fmi3GetInt32.
        return unsafe { ffi::refuse::<M>(c, "fmi3SetInt32", e) };
    }
    // SAFETY: the contract is fmi2SetInteger's: fmi3Int32 is fmi2Integer (a C int).
    unsafe { ffi::fmi2SetInteger::<M>(c, vr, n, values) }
}

/// fmi3GetBoolean: the FMU has no Boolean variables.
pub unsafe fn fmi3GetBoolean<M: Slave>(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    n: usize,
    _values: *mut fmi3Boolean,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the contract is fmi2GetBoolean's, which never touches the arrays.
    unsafe { ffi::fmi2GetBoolean::<M>(c, std::ptr::null(), n, std::ptr::null_mut()) }
}

/// fmi3SetBoolean: the FMU has no Boolean variables.
pub unsafe fn fmi3SetBoolean<M: Slave>(
    c: fmi3Instance,
    _vr: *const fmi3ValueReference,
    n: usize,
    _values: *const fmi3Boolean,
    _n_values: usize,
) -> fmi3Status {
    // SAFETY: the contract is fmi2SetBoolean's, which never touches the arrays.
    unsafe { ffi::fmi2SetBoolean::<M>(c, std::ptr::null(), n, std::ptr::null()) }
}

/// fmi3GetString; the strings stay valid until the next call.
pub unsafe fn fmi3GetString<M: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    if let Err(e) = scalars(n, n_values) {
        // SAFETY: as in fmi3GetInt32.
        return unsafe { ffi::refuse::<M>(c, "fmi3GetString", e) };
    }
    // SAFETY: the contract is fmi2GetString's: both strings are `const char *`.
    unsafe { ffi::fmi2GetString::<M>(c, vr, n, values) }
}

/// fmi3SetString.
pub unsafe fn fmi3SetString<M: Slave>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    values: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    if let Err(e) = scalars(n, n_values) {
        // SAFETY: as in fmi3GetInt32.
        return unsafe { ffi::refuse::<M>(c, "fmi3SetString", e) };
    }
    // SAFETY: the contract is fmi2SetString's: both strings are `const char *`.
    unsafe { ffi::fmi2SetString::<M>(c, vr, n, values) }
}

/// fmi3GetFMUState: a snapshot, new or overwriting `*state`.
pub unsafe fn fmi3GetFMUState<M: Slave>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: the contract is fmi2GetFMUstate's: both states are `void *`.
    unsafe { ffi::fmi2GetFMUstate::<M>(c, state) }
}

/// fmi3SetFMUState.
pub unsafe fn fmi3SetFMUState<M: Slave>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // SAFETY: as fmi3GetFMUState.
    unsafe { ffi::fmi2SetFMUstate::<M>(c, state) }
}

/// fmi3FreeFMUState.
pub unsafe fn fmi3FreeFMUState<M: Slave>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: as fmi3GetFMUState.
    unsafe { ffi::fmi2FreeFMUstate::<M>(c, state) }
}

/// fmi3SerializedFMUStateSize.
pub unsafe fn fmi3SerializedFMUStateSize<M: Slave>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: as fmi3GetFMUState.
    unsafe { ffi::fmi2SerializedFMUstateSize::<M>(c, state, size) }
}

/// fmi3SerializeFMUState.
pub unsafe fn fmi3SerializeFMUState<M: Slave>(
    c: fmi3Instance,
    state: fmi3FMUState,
    out: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: as fmi3GetFMUState; fmi3Byte (uint8_t) and fmi2Byte (char) are both bytes.
    unsafe { ffi::fmi2SerializeFMUstate::<M>(c, state, out as *mut _, size) }
}

/// fmi3DeserializeFMUState.
pub unsafe fn fmi3DeserializeFMUState<M: Slave>(
    c: fmi3Instance,
    data: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: as fmi3SerializeFMUState.
    unsafe { ffi::fmi2DeSerializeFMUstate::<M>(c, data as *const _, size, state) }
}

/// fmi3EnterStepMode: only an FMU with event mode leaves it for step mode; this one goes from
/// initialization to step mode by fmi3ExitInitializationMode.
pub unsafe fn fmi3EnterStepMode<M: Slave>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: `c` as `with` requires; no other argument.
    unsafe {
        with::<M>(c, "fmi3EnterStepMode", |_| {
            Err(FmiError::error(
                "this FMU has no event mode (hasEventMode is false): fmi3ExitInitializationMode enters step mode",
            ))
        })
    }
}

/// fmi3DoStep: one communication step, completed (never returned early), with no event and no
/// request to terminate; `lastSuccessfulTime` is the time reached, or the time the step started
/// from when it failed.
pub unsafe fn fmi3DoStep<M: Slave>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    // SAFETY: `c` as `with` requires; each flag pointer is checked for null before it is
    // written.
    unsafe {
        with::<M>(c, "fmi3DoStep", |comp| {
            let flags = [event_handling_needed, terminate_simulation, early_return];
            if flags.iter().any(|p| p.is_null()) || last_successful_time.is_null() {
                return Err(FmiError::error(
                    "eventHandlingNeeded, terminateSimulation, earlyReturn and lastSuccessfulTime must not be null pointers",
                ));
            }
            for p in flags {
                *p = false;
            }
            let stepped = guard::do_step(&mut comp.inst, t, h);
            *last_successful_time = comp.inst.time();
            stepped.map(|_| OK)
        })
    }
}

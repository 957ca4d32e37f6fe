//! The FMI 2.0 C API over any [`Slave`]: the functions [`crate::export_fmi2!`] exports under
//! their C names. Every entry point checks its pointers, runs the safe [`Slave`] code
//! inside `catch_unwind` so that no panic crosses the boundary, and reports each failure through
//! the importer's logger with the reason.
//!
//! # Safety
//! These functions are called by FMI importers with the pointers the FMI 2.0 standard defines:
//! a component returned by `fmi2Instantiate` and not yet freed, and arrays of at least `nvr`
//! elements. Null pointers are detected and rejected; other invalid pointers cannot be.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::error::{FmiError, Severity, resource_path};
use crate::slave::Slave;
pub use fmi_sys::fmi2 as sys;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use sys::*;

const OK: fmi2Status = fmi2Status_fmi2OK;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// An instance with what the importer handed us.
struct Component<M: Slave> {
    inst: M,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    logging_on: bool,
    categories: Vec<String>,
    strings: Vec<CString>,
    name: CString,
    /// The FMU states this instance issued and has not freed: only these are accepted back
    /// (FMI 2.0; a foreign pointer would otherwise be read as a snapshot).
    states: Vec<*mut M::Snapshot>,
}

impl<M: Slave> Drop for Component<M> {
    fn drop(&mut self) {
        for state in self.states.drain(..) {
            // SAFETY: every pointer in `states` came from Box::into_raw in this file and is
            // removed from the list when freed, so each is a live, uniquely owned box.
            drop(unsafe { Box::from_raw(state) });
        }
    }
}

fn log_raw(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: &CStr,
    status: fmi2Status,
    category: &str,
    message: &str,
) {
    let Some(log) = logger else { return };
    let (Ok(cat), Ok(msg)) = (CString::new(category), CString::new(message.replace('\0', " ")))
    else {
        return;
    };
    let fmt = c"%s";
    // The message goes through "%s" so that a '%' in it is never read as a format directive.
    // SAFETY: `log` is the importer's logger; each string passed is NUL-terminated and lives
    // until the call returns.
    unsafe { log(env, name.as_ptr(), status, cat.as_ptr(), fmt.as_ptr(), msg.as_ptr()) };
}

impl<M: Slave> Component<M> {
    /// `state` as one of this instance's snapshots, or an error if it did not issue it.
    fn issued(&self, state: fmi2FMUstate) -> Result<*mut M::Snapshot, FmiError> {
        let ptr = state as *mut M::Snapshot;
        if state.is_null() {
            return Err(FmiError::error("FMUstate is a null pointer"));
        }
        if !self.states.contains(&ptr) {
            return Err(FmiError::error(
                "FMUstate was not issued by this instance (or was already freed)",
            ));
        }
        Ok(ptr)
    }

    /// Registers a new snapshot and returns it as an FMU state.
    fn issue(&mut self, snap: M::Snapshot) -> fmi2FMUstate {
        let ptr = Box::into_raw(Box::new(snap));
        self.states.push(ptr);
        ptr as fmi2FMUstate
    }

    /// Frees one of this instance's snapshots.
    fn free_state(&mut self, ptr: *mut M::Snapshot) {
        self.states.retain(|p| *p != ptr);
        // SAFETY: `ptr` passed `issued` (it is a live box from `issue`) and has just been
        // removed from the registry, so it is dropped exactly once.
        drop(unsafe { Box::from_raw(ptr) });
    }

    fn enabled(&self, category: &str) -> bool {
        category == "logStatusError"
            || (self.logging_on
                && (self.categories.is_empty()
                    || self.categories.iter().any(|c| c == category || c == "logAll")))
    }

    fn log(&self, status: fmi2Status, category: &str, message: &str) {
        if self.enabled(category) {
            log_raw(self.logger, self.env, &self.name, status, category, message);
        }
    }
}

fn status_of(e: &FmiError) -> fmi2Status {
    match e.severity {
        Severity::Discard => DISCARD,
        Severity::Error => ERROR,
    }
}

/// Runs `f` on the component behind `c`, turning errors and panics into a logged status.
unsafe fn with<M: Slave>(
    c: fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Component<M>) -> Result<fmi2Status, FmiError>,
) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: `c` is non-null and, by the FMI 2.0 contract, a live component from fmi2Instantiate
    // that the importer uses from one thread at a time.
    let comp = unsafe { &mut *(c as *mut Component<M>) };
    match catch_unwind(AssertUnwindSafe(|| f(comp))) {
        Ok(Ok(status)) => {
            // Formatted only when someone listens: this path runs on every call of every step.
            if comp.enabled("logAll") {
                comp.log(status, "logAll", &format!("{call}: ok"));
            }
            status
        }
        Ok(Err(e)) => {
            let status = status_of(&e);
            if status == ERROR {
                comp.inst.fail();
            }
            comp.log(status, "logStatusError", &format!("{call}: {}", e.message));
            status
        }
        Err(_) => {
            comp.log(
                ERROR,
                "logStatusError",
                &format!(
                    "{call}: internal error (a panic was caught); the instance should be freed"
                ),
            );
            comp.inst.fail();
            ERROR
        }
    }
}

unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], FmiError> {
    if n == 0 {
        return Ok(&[]);
    }
    if ptr.is_null() {
        return Err(FmiError::error(format!("{what} is a null pointer")));
    }
    // SAFETY: `ptr` is non-null and, by the FMI 2.0 contract, points to at least `n` elements
    // that outlive the call.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], FmiError> {
    if n == 0 {
        return Ok(&mut []);
    }
    if ptr.is_null() {
        return Err(FmiError::error(format!("{what} is a null pointer")));
    }
    // SAFETY: `ptr` is non-null and, by the FMI 2.0 contract, points to at least `n` elements
    // that outlive the call.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

unsafe fn c_str<'a>(p: fmi2String, what: &str) -> Result<&'a str, FmiError> {
    if p.is_null() {
        return Err(FmiError::error(format!("{what} is a null pointer")));
    }
    // SAFETY: `p` is non-null and, by the FMI 2.0 contract, a NUL-terminated string that outlives
    // the call.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| FmiError::error(format!("{what} is not UTF-8")))
}

/// fmi2GetTypesPlatform.
pub fn fmi2GetTypesPlatform<M: Slave>() -> *const c_char {
    c"default".as_ptr()
}

/// fmi2GetVersion.
pub fn fmi2GetVersion<M: Slave>() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2Instantiate: a Co-Simulation instance, after checking the type and the GUID.
pub unsafe fn fmi2Instantiate<M: Slave>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        // FMI 2.0 requires the callback functions and their logger; without them no failure
        // could ever be reported, so the instance is refused (as the Reference FMUs do).
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: `functions` is non-null and, by the FMI 2.0 contract, points to a
        // fmi2CallbackFunctions that outlives the instance.
        let f = unsafe { &*functions };
        let (logger, env) = (f.logger, f.componentEnvironment);
        if logger.is_none() {
            return std::ptr::null_mut();
        }
        // SAFETY: a pointer the importer passes as an FMI 2.0 string argument; `c_str` rejects
        // null.
        let name = unsafe { c_str(instance_name, "instanceName") }.unwrap_or("?").to_string();
        let cname = CString::new(name.clone()).unwrap_or_default();
        let fail = |msg: String| {
            log_raw(
                logger,
                env,
                &cname,
                ERROR,
                "logStatusError",
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        };
        if instance_name.is_null() {
            return fail("instanceName is a null pointer".into());
        }
        if fmu_type != fmi2Type_fmi2CoSimulation {
            return fail("this FMU supports Co-Simulation only, not Model Exchange".into());
        }
        let guid = M::interface().guid();
        // SAFETY: a pointer the importer passes as an FMI 2.0 string argument; `c_str` rejects
        // null.
        match unsafe { c_str(fmu_guid, "fmuGUID") } {
            Ok(g) if g == guid => {}
            Ok(g) => {
                return fail(format!(
                    "GUID {g} does not match this binary's {}; the modelDescription.xml belongs to another build",
                    guid
                ));
            }
            Err(e) => return fail(e.message),
        }
        // SAFETY: a pointer the importer passes as an FMI 2.0 string argument; `c_str` rejects
        // null.
        let resources = match unsafe { c_str(resource_location, "fmuResourceLocation") } {
            Ok(uri) if !uri.is_empty() => match resource_path(uri) {
                Ok(p) => Some(p),
                Err(e) => return fail(e.message),
            },
            _ => None,
        };
        let comp = Box::new(Component::<M> {
            inst: M::instantiate(name, resources),
            logger,
            env,
            logging_on: logging_on != 0,
            categories: Vec::new(),
            strings: Vec::new(),
            name: cname,
            states: Vec::new(),
        });
        Box::into_raw(comp) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

/// fmi2FreeInstance.
pub unsafe fn fmi2FreeInstance<M: Slave>(c: fmi2Component) {
    if !c.is_null() {
        // SAFETY: `c` is non-null and the component fmi2Instantiate made with Box::into_raw; FMI
        // 2.0 forbids any use after fmi2FreeInstance, so it is dropped once.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Component<M>) }));
    }
}

/// fmi2SetDebugLogging.
pub unsafe fn fmi2SetDebugLogging<M: Slave>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SetDebugLogging", |comp| {
            let mut names = Vec::new();
            for &p in slice(categories, n, "categories")? {
                let name = c_str(p, "category")?;
                if !M::interface().log_categories.iter().any(|(n, _)| *n == name) {
                    return Err(FmiError::error(format!("unknown log category `{name}`")));
                }
                names.push(name.to_string());
            }
            comp.logging_on = logging_on != 0;
            comp.categories = names;
            Ok(OK)
        })
    }
}

/// fmi2SetupExperiment.
pub unsafe fn fmi2SetupExperiment<M: Slave>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start: fmi2Real,
    _stop_defined: fmi2Boolean,
    _stop: fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |comp| comp.inst.setup_experiment(start).map(|_| OK))
    }
}

/// fmi2EnterInitializationMode.
pub unsafe fn fmi2EnterInitializationMode<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2EnterInitializationMode", |comp| {
            comp.inst.enter_initialization().map(|_| OK)
        })
    }
}

/// fmi2ExitInitializationMode.
pub unsafe fn fmi2ExitInitializationMode<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2ExitInitializationMode", |comp| {
            comp.inst.exit_initialization().map(|_| OK)
        })
    }
}

/// fmi2Terminate.
pub unsafe fn fmi2Terminate<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe { with::<M>(c, "fmi2Terminate", |comp| comp.inst.terminate().map(|_| OK)) }
}

/// fmi2Reset.
pub unsafe fn fmi2Reset<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2Reset", |comp| {
            comp.inst.reset();
            Ok(OK)
        })
    }
}

/// fmi2GetReal.
pub unsafe fn fmi2GetReal<M: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetReal", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            comp.inst.get_reals(vr, value)?;
            Ok(OK)
        })
    }
}

/// fmi2SetReal.
pub unsafe fn fmi2SetReal<M: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SetReal", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                comp.inst.set_real(*r, *v)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2GetInteger.
pub unsafe fn fmi2GetInteger<M: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetInteger", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            for (r, v) in vr.iter().zip(value.iter_mut()) {
                *v = comp.inst.get_integer(*r)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2SetInteger.
pub unsafe fn fmi2SetInteger<M: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SetInteger", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                comp.inst.set_integer(*r, *v)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2GetBoolean: the FMU has no Boolean variables.
pub unsafe fn fmi2GetBoolean<M: Slave>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    n: usize,
    _value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetBoolean", |_| {
            if n == 0 { Ok(OK) } else { Err(FmiError::error("this FMU has no Boolean variables")) }
        })
    }
}

/// fmi2SetBoolean: the FMU has no Boolean variables.
pub unsafe fn fmi2SetBoolean<M: Slave>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    n: usize,
    _value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SetBoolean", |_| {
            if n == 0 { Ok(OK) } else { Err(FmiError::error("this FMU has no Boolean variables")) }
        })
    }
}

/// fmi2GetString; the strings stay valid until the next call.
pub unsafe fn fmi2GetString<M: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetString", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            comp.strings.clear();
            for r in vr {
                let s = CString::new(comp.inst.get_string(*r)?)
                    .map_err(|_| FmiError::error("string contains NUL"))?;
                comp.strings.push(s);
            }
            for (v, s) in value.iter_mut().zip(&comp.strings) {
                *v = s.as_ptr();
            }
            Ok(OK)
        })
    }
}

/// fmi2SetString.
pub unsafe fn fmi2SetString<M: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SetString", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                comp.inst.set_string(*r, c_str(*v, "value")?)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2GetFMUstate: a snapshot, new or overwriting `*state`.
pub unsafe fn fmi2GetFMUstate<M: Slave>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetFMUstate", |comp| {
            if state.is_null() {
                return Err(FmiError::error("FMUstate is a null pointer"));
            }
            let snap = comp.inst.snapshot()?;
            if (*state).is_null() {
                *state = comp.issue(snap);
            } else {
                *comp.issued(*state)? = snap;
            }
            Ok(OK)
        })
    }
}

/// fmi2SetFMUstate.
pub unsafe fn fmi2SetFMUstate<M: Slave>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SetFMUstate", |comp| {
            let snap = comp.issued(state)?;
            comp.inst.restore(&*snap).map(|_| OK)
        })
    }
}

/// fmi2FreeFMUstate.
pub unsafe fn fmi2FreeFMUstate<M: Slave>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2FreeFMUstate", |comp| {
            if !state.is_null() && !(*state).is_null() {
                let snap = comp.issued(*state)?;
                comp.free_state(snap);
                *state = std::ptr::null_mut();
            }
            Ok(OK)
        })
    }
}

/// fmi2SerializedFMUstateSize.
pub unsafe fn fmi2SerializedFMUstateSize<M: Slave>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SerializedFMUstateSize", |comp| {
            if size.is_null() {
                return Err(FmiError::error("size is a null pointer"));
            }
            *size = M::serialize(&*comp.issued(state)?).len();
            Ok(OK)
        })
    }
}

/// fmi2SerializeFMUstate.
pub unsafe fn fmi2SerializeFMUstate<M: Slave>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2SerializeFMUstate", |comp| {
            let bytes = M::serialize(&*comp.issued(state)?);
            if size < bytes.len() {
                return Err(FmiError::error(format!(
                    "buffer of {size} bytes is smaller than the state's {}",
                    bytes.len()
                )));
            }
            let buf = slice_mut(out as *mut u8, bytes.len(), "serializedState")?;
            buf.copy_from_slice(&bytes);
            Ok(OK)
        })
    }
}

/// fmi2DeSerializeFMUstate.
pub unsafe fn fmi2DeSerializeFMUstate<M: Slave>(
    c: fmi2Component,
    data: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2DeSerializeFMUstate", |comp| {
            if state.is_null() {
                return Err(FmiError::error("FMUstate is a null pointer"));
            }
            let snap = M::deserialize(slice(data as *const u8, size, "serializedState")?)?;
            if !(*state).is_null() {
                let old = comp.issued(*state)?;
                comp.free_state(old);
            }
            *state = comp.issue(snap);
            Ok(OK)
        })
    }
}

/// fmi2DoStep.
pub unsafe fn fmi2DoStep<M: Slave>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe { with::<M>(c, "fmi2DoStep", |comp| comp.inst.do_step(t, h).map(|_| OK)) }
}

/// fmi2CancelStep: steps complete synchronously, so there is nothing to cancel.
pub unsafe fn fmi2CancelStep<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2CancelStep", |_| {
            Err(FmiError::error("not supported: fmi2DoStep never returns fmi2Pending"))
        })
    }
}

/// fmi2GetStatus: no asynchronous step is ever pending.
pub unsafe fn fmi2GetStatus<M: Slave>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetStatus", |_| {
            Err(FmiError {
                severity: Severity::Discard,
                message: "no status is available: steps never return fmi2Pending".into(),
            })
        })
    }
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
pub unsafe fn fmi2GetRealStatus<M: Slave>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetRealStatus", |comp| {
            if kind != fmi2StatusKind_fmi2LastSuccessfulTime || value.is_null() {
                return Err(FmiError {
                    severity: Severity::Discard,
                    message: "only fmi2LastSuccessfulTime is available".into(),
                });
            }
            *value = comp.inst.time();
            Ok(OK)
        })
    }
}

/// fmi2GetIntegerStatus: none available.
pub unsafe fn fmi2GetIntegerStatus<M: Slave>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetIntegerStatus", |_| {
            Err(FmiError {
                severity: Severity::Discard,
                message: "no Integer status is available".into(),
            })
        })
    }
}

/// fmi2GetBooleanStatus: fmi2Terminated is always false.
pub unsafe fn fmi2GetBooleanStatus<M: Slave>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetBooleanStatus", |_| {
            if kind != fmi2StatusKind_fmi2Terminated || value.is_null() {
                return Err(FmiError {
                    severity: Severity::Discard,
                    message: "only fmi2Terminated is available".into(),
                });
            }
            *value = 0;
            Ok(OK)
        })
    }
}

/// fmi2GetStringStatus: none available.
pub unsafe fn fmi2GetStringStatus<M: Slave>(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with::<M>(c, "fmi2GetStringStatus", |_| {
            Err(FmiError {
                severity: Severity::Discard,
                message: "no String status is available".into(),
            })
        })
    }
}

/// An entry point this FMU does not support (`why`): fmi2Error with the reason logged.
pub unsafe fn unsupported<M: Slave>(c: fmi2Component, call: &str, why: &str) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null.
    unsafe { with::<M>(c, call, |_| Err(FmiError::error(format!("not supported: {why}")))) }
}

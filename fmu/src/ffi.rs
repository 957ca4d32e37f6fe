//! The FMI 2.0 C API. Every entry point checks its pointers, runs the safe [`Instance`] code
//! inside `catch_unwind` so that no panic crosses the boundary, and reports each failure through
//! the importer's logger with the reason.
//!
//! # Safety
//! These functions are called by FMI importers with the pointers the FMI 2.0 standard defines:
//! a component returned by `fmi2Instantiate` and not yet freed, and arrays of at least `nvr`
//! elements. Null pointers are detected and rejected; other invalid pointers cannot be.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::instance::{FmiError, Instance, Severity, Snapshot, resource_path};
use crate::variables::{LOG_CATEGORIES, guid};
use fmi_sys::fmi2::*;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};

const OK: fmi2Status = fmi2Status_fmi2OK;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// An instance with what the importer handed us.
struct Component {
    inst: Instance,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    logging_on: bool,
    categories: Vec<String>,
    strings: Vec<CString>,
    name: CString,
    /// The FMU states this instance issued and has not freed: only these are accepted back
    /// (FMI 2.0; a foreign pointer would otherwise be read as a snapshot).
    states: Vec<*mut Snapshot>,
}

impl Drop for Component {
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

impl Component {
    /// `state` as one of this instance's snapshots, or an error if it did not issue it.
    fn issued(&self, state: fmi2FMUstate) -> Result<*mut Snapshot, FmiError> {
        let ptr = state as *mut Snapshot;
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
    fn issue(&mut self, snap: Snapshot) -> fmi2FMUstate {
        let ptr = Box::into_raw(Box::new(snap));
        self.states.push(ptr);
        ptr as fmi2FMUstate
    }

    /// Frees one of this instance's snapshots.
    fn free_state(&mut self, ptr: *mut Snapshot) {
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
unsafe fn with(
    c: fmi2Component,
    call: &str,
    f: impl FnOnce(&mut Component) -> Result<fmi2Status, FmiError>,
) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: `c` is non-null and, by the FMI 2.0 contract, a live component from fmi2Instantiate
    // that the importer uses from one thread at a time.
    let comp = unsafe { &mut *(c as *mut Component) };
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
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// fmi2GetVersion.
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// fmi2Instantiate: a Co-Simulation instance, after checking the type and the GUID.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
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
        // SAFETY: a pointer the importer passes as an FMI 2.0 string argument; `c_str` rejects
        // null.
        match unsafe { c_str(fmu_guid, "fmuGUID") } {
            Ok(g) if g == guid() => {}
            Ok(g) => {
                return fail(format!(
                    "GUID {g} does not match this binary's {}; the modelDescription.xml belongs to another build",
                    guid()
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
        let comp = Box::new(Component {
            inst: Instance::new(name, resources),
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if !c.is_null() {
        // SAFETY: `c` is non-null and the component fmi2Instantiate made with Box::into_raw; FMI
        // 2.0 forbids any use after fmi2FreeInstance, so it is dropped once.
        let _ = catch_unwind(|| drop(unsafe { Box::from_raw(c as *mut Component) }));
    }
}

/// fmi2SetDebugLogging.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SetDebugLogging", |comp| {
            let mut names = Vec::new();
            for &p in slice(categories, n, "categories")? {
                let name = c_str(p, "category")?;
                if !LOG_CATEGORIES.iter().any(|(n, _)| *n == name) {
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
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
    unsafe { with(c, "fmi2SetupExperiment", |comp| comp.inst.setup_experiment(start).map(|_| OK)) }
}

/// fmi2EnterInitializationMode.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2EnterInitializationMode", |comp| comp.inst.enter_initialization().map(|_| OK))
    }
}

/// fmi2ExitInitializationMode.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2ExitInitializationMode", |comp| comp.inst.exit_initialization().map(|_| OK))
    }
}

/// fmi2Terminate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe { with(c, "fmi2Terminate", |comp| comp.inst.terminate().map(|_| OK)) }
}

/// fmi2Reset.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2Reset", |comp| {
            comp.inst.reset();
            Ok(OK)
        })
    }
}

/// fmi2GetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetReal", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            comp.inst.get_reals(vr, value)?;
            Ok(OK)
        })
    }
}

/// fmi2SetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SetReal", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                comp.inst.set_real(*r, *v)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2GetInteger (the control-mode enumeration).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetInteger", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            for (r, v) in vr.iter().zip(value.iter_mut()) {
                *v = comp.inst.get_integer(*r)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2SetInteger (the control-mode enumeration).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SetInteger", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                comp.inst.set_integer(*r, *v)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2GetBoolean: the FMU has no Boolean variables.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    n: usize,
    _value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetBoolean", |_| {
            if n == 0 { Ok(OK) } else { Err(FmiError::error("this FMU has no Boolean variables")) }
        })
    }
}

/// fmi2SetBoolean: the FMU has no Boolean variables.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    n: usize,
    _value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SetBoolean", |_| {
            if n == 0 { Ok(OK) } else { Err(FmiError::error("this FMU has no Boolean variables")) }
        })
    }
}

/// fmi2GetString (the data set); the strings stay valid until the next call.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetString", |comp| {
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

/// fmi2SetString (the data set).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SetString", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                comp.inst.set_string(*r, c_str(*v, "value")?)?;
            }
            Ok(OK)
        })
    }
}

/// fmi2GetFMUstate: a snapshot, new or overwriting `*state`.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetFMUstate", |comp| {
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SetFMUstate", |comp| {
            let snap = comp.issued(state)?;
            comp.inst.restore(&*snap).map(|_| OK)
        })
    }
}

/// fmi2FreeFMUstate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2FreeFMUstate", |comp| {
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SerializedFMUstateSize", |comp| {
            if size.is_null() {
                return Err(FmiError::error("size is a null pointer"));
            }
            *size = (*comp.issued(state)?).to_bytes().len();
            Ok(OK)
        })
    }
}

/// fmi2SerializeFMUstate.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2SerializeFMUstate", |comp| {
            let bytes = (*comp.issued(state)?).to_bytes();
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    data: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2DeSerializeFMUstate", |comp| {
            if state.is_null() {
                return Err(FmiError::error("FMUstate is a null pointer"));
            }
            let snap = Snapshot::from_bytes(slice(data as *const u8, size, "serializedState")?)?;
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe { with(c, "fmi2DoStep", |comp| comp.inst.do_step(t, h).map(|_| OK)) }
}

/// fmi2CancelStep: steps complete synchronously, so there is nothing to cancel.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2CancelStep", |_| {
            Err(FmiError::error("not supported: fmi2DoStep never returns fmi2Pending"))
        })
    }
}

/// fmi2GetStatus: no asynchronous step is ever pending.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetStatus", |_| {
            Err(FmiError {
                severity: Severity::Discard,
                message: "no status is available: steps never return fmi2Pending".into(),
            })
        })
    }
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetRealStatus", |comp| {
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetIntegerStatus", |_| {
            Err(FmiError {
                severity: Severity::Discard,
                message: "no Integer status is available".into(),
            })
        })
    }
}

/// fmi2GetBooleanStatus: fmi2Terminated is always false.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetBooleanStatus", |_| {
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
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and the
    // importer has not freed (FMI 2.0); `with` rejects null, and the pointer arguments are
    // checked before use inside.
    unsafe {
        with(c, "fmi2GetStringStatus", |_| {
            Err(FmiError {
                severity: Severity::Discard,
                message: "no String status is available".into(),
            })
        })
    }
}

macro_rules! unsupported {
    ($name:ident ( $($arg:ident : $ty:ty),* ), $why:expr) => {
        #[doc = concat!("`", stringify!($name), "`: not supported (", $why, "); returns fmi2Error.")]
        #[unsafe(no_mangle)]
        pub unsafe extern "C" fn $name(c: fmi2Component $(, $arg: $ty)*) -> fmi2Status {
            $( let _ = $arg; )*
            // SAFETY: `c` is null or a component this library returned from fmi2Instantiate and
            // the importer has not freed (FMI 2.0); `with` rejects null, and the pointer
            // arguments are checked before use inside.
            unsafe { with(c, stringify!($name), |_| Err(FmiError::error(concat!("not supported: ", $why)))) }
        }
    };
}

unsupported!(fmi2GetDirectionalDerivative(a: *const fmi2ValueReference, b: usize, d: *const fmi2ValueReference, e: usize, f: *const fmi2Real, g: *mut fmi2Real), "providesDirectionalDerivative is false");
unsupported!(fmi2SetRealInputDerivatives(a: *const fmi2ValueReference, b: usize, d: *const fmi2Integer, e: *const fmi2Real), "canInterpolateInputs is false");
unsupported!(fmi2GetRealOutputDerivatives(a: *const fmi2ValueReference, b: usize, d: *const fmi2Integer, e: *mut fmi2Real), "MaxOutputDerivativeOrder is 0");
unsupported!(fmi2EnterEventMode(), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2NewDiscreteStates(a: *mut fmi2EventInfo), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2EnterContinuousTimeMode(), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2CompletedIntegratorStep(a: fmi2Boolean, b: *mut fmi2Boolean, d: *mut fmi2Boolean), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2SetTime(a: fmi2Real), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2SetContinuousStates(a: *const fmi2Real, b: usize), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2GetDerivatives(a: *mut fmi2Real, b: usize), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2GetEventIndicators(a: *mut fmi2Real, b: usize), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2GetContinuousStates(a: *mut fmi2Real, b: usize), "a Co-Simulation FMU has no Model Exchange interface");
unsupported!(fmi2GetNominalsOfContinuousStates(a: *mut fmi2Real, b: usize), "a Co-Simulation FMU has no Model Exchange interface");

#[cfg(test)]
mod tests {
    use super::*;

    /// A call on a null component is an error, never a crash.
    #[test]
    fn null_component_is_an_error() {
        // SAFETY: a null component is what the test passes; every entry point rejects it.
        assert_eq!(unsafe { fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0) }, ERROR);
        // SAFETY: as above.
        assert_eq!(unsafe { fmi2EnterInitializationMode(std::ptr::null_mut()) }, ERROR);
        // SAFETY: as above; freeing null is a no-op.
        unsafe { fmi2FreeInstance(std::ptr::null_mut()) };
    }
}

//! The FMI 2.0 C API over any [`Slave`]: the functions [`crate::export_fmi2!`] exports under
//! their C names. Every entry point checks its pointers, runs the safe [`Slave`] code through
//! [`crate::guard`] (the call checked against the allowed-state table first) inside
//! `catch_unwind` so that no panic crosses the boundary, and reports each failure through the
//! importer's logger with the reason.
//!
//! # Safety
//! These functions are called by FMI importers with the pointers the FMI 2.0 standard defines:
//! a component returned by `fmi2Instantiate` and not yet freed, and arrays of at least `nvr`
//! elements. Null pointers are detected and rejected; other invalid pointers cannot be.
#![allow(non_snake_case, clippy::missing_safety_doc)]

mod calls;
mod state;
mod status;
mod values;

pub use calls::*;
pub use state::*;
pub use status::*;
pub use values::*;

use crate::error::{FmiError, Severity, resource_path};
use crate::guard;
use crate::lifecycle::Version;
use crate::slave::Slave;
pub use fmi_sys::fmi2 as sys;
use std::ffi::{CStr, CString, c_char};
use std::panic::{AssertUnwindSafe, catch_unwind};
use sys::*;

// The status codes, the same numbers in FMI 2.0 and FMI 3.0 (fmi2Status, fmi3Status).
pub(crate) const OK: fmi2Status = fmi2Status_fmi2OK;
const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub(crate) const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// How an instance reports to its importer: the FMI 2.0 logger (variadic, with the instance
/// name) or the FMI 3.0 one (a finished message; it may be absent).
pub(crate) enum Logger {
    /// fmi2CallbackLogger and its environment.
    Fmi2 {
        /// The importer's logger.
        callback: fmi2CallbackLogger,
        /// The importer's component environment.
        env: fmi2ComponentEnvironment,
        /// The instance name.
        name: CString,
    },
    /// fmi3LogMessageCallback and its environment.
    Fmi3 {
        /// The importer's logger.
        callback: fmi_sys::fmi3::fmi3LogMessageCallback,
        /// The importer's instance environment.
        env: fmi_sys::fmi3::fmi3InstanceEnvironment,
    },
}

impl Logger {
    /// Reports `message` with `status` (the same code in both versions) under `category`.
    pub(crate) fn log(&self, status: fmi2Status, category: &str, message: &str) {
        let (Ok(cat), Ok(msg)) = (CString::new(category), CString::new(message.replace('\0', " ")))
        else {
            return;
        };
        match self {
            Logger::Fmi2 { callback: Some(log), env, name } => {
                // The message goes through "%s" so that a '%' in it is never read as a format
                // directive.
                // SAFETY: `log` is the importer's logger; each string passed is NUL-terminated
                // and lives until the call returns.
                unsafe {
                    log(*env, name.as_ptr(), status, cat.as_ptr(), c"%s".as_ptr(), msg.as_ptr())
                };
            }
            Logger::Fmi3 { callback: Some(log), env } => {
                // SAFETY: `log` is the importer's logger; the strings are NUL-terminated and
                // live until the call returns.
                unsafe { log(*env, status, cat.as_ptr(), msg.as_ptr()) };
            }
            _ => {}
        }
    }

    fn version(&self) -> Version {
        match self {
            Logger::Fmi2 { .. } => Version::Fmi2,
            Logger::Fmi3 { .. } => Version::Fmi3,
        }
    }
}

/// An instance with what the importer handed us.
pub(crate) struct Component<M: Slave> {
    pub(crate) inst: M,
    logger: Logger,
    logging_on: bool,
    categories: Vec<String>,
    strings: Vec<CString>,
    /// The FMU states this instance issued and has not freed: only these are accepted back
    /// (a foreign pointer would otherwise be read as a snapshot).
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

impl<M: Slave> Component<M> {
    /// A new instance reporting through `logger`.
    pub(crate) fn new(inst: M, logger: Logger, logging_on: bool) -> Self {
        Self {
            inst,
            logger,
            logging_on,
            categories: Vec::new(),
            strings: Vec::new(),
            states: Vec::new(),
        }
    }

    /// `call`, an FMI 2.0 entry point's name, as the instance's version names it (the FMI 3.0
    /// entry points that share an FMI 2.0 one's body are logged under their own names).
    fn call_name<'a>(&self, call: &'a str) -> std::borrow::Cow<'a, str> {
        if self.logger.version() == Version::Fmi2 || call.starts_with("fmi3") {
            return call.into();
        }
        let renamed = match call {
            "fmi2GetReal" => "fmi3GetFloat64",
            "fmi2SetReal" => "fmi3SetFloat64",
            "fmi2GetInteger" => "fmi3GetInt32",
            "fmi2SetInteger" => "fmi3SetInt32",
            other => {
                return other
                    .replacen("fmi2", "fmi3", 1)
                    .replace("FMUstate", "FMUState")
                    .replace("DeSerialize", "Deserialize")
                    .into();
            }
        };
        renamed.into()
    }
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
            self.logger.log(status, category, message);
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
///
/// # Safety
/// `c` is null (rejected here) or a component this library returned from fmi2Instantiate and
/// the importer has not freed, used from one thread at a time (FMI 2.0): what every entry point
/// passes on. Each entry point's own SAFETY comment says what it does with its other pointers.
pub(crate) unsafe fn with<M: Slave>(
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
    // The call's name in the instance's version is made only where a message is: this runs on
    // every call of every step.
    match catch_unwind(AssertUnwindSafe(|| f(comp))) {
        Ok(Ok(status)) => {
            if comp.enabled("logAll") {
                comp.log(status, "logAll", &format!("{}: ok", comp.call_name(call)));
            }
            status
        }
        Ok(Err(e)) => {
            let status = status_of(&e);
            if status == ERROR {
                comp.inst.fail();
            }
            let message = format!("{}: {}", comp.call_name(call), e.message);
            comp.log(status, "logStatusError", &message);
            status
        }
        Err(_) => {
            let message = format!(
                "{}: internal error (a panic was caught); the instance should be freed",
                comp.call_name(call)
            );
            comp.log(ERROR, "logStatusError", &message);
            comp.inst.fail();
            ERROR
        }
    }
}

pub(crate) unsafe fn slice<'a, T>(
    ptr: *const T,
    n: usize,
    what: &str,
) -> Result<&'a [T], FmiError> {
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

pub(crate) unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &str,
) -> Result<&'a mut [T], FmiError> {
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

pub(crate) unsafe fn c_str<'a>(p: fmi2String, what: &str) -> Result<&'a str, FmiError> {
    if p.is_null() {
        return Err(FmiError::error(format!("{what} is a null pointer")));
    }
    // SAFETY: `p` is non-null and, by the FMI 2.0 contract, a NUL-terminated string that outlives
    // the call.
    unsafe { CStr::from_ptr(p) }
        .to_str()
        .map_err(|_| FmiError::error(format!("{what} is not UTF-8")))
}

//! Status queries and the entry points this FMU does not support.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

/// fmi2CancelStep: steps complete synchronously, so there is nothing to cancel.
pub unsafe fn fmi2CancelStep<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` as `with` requires; no other argument.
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
    // SAFETY: `c` as `with` requires; `value` is never touched.
    unsafe {
        with::<M>(c, "fmi2GetStatus", |_| {
            Err(FmiError::discard("no status is available: steps never return fmi2Pending"))
        })
    }
}

/// fmi2GetRealStatus: fmi2LastSuccessfulTime.
pub unsafe fn fmi2GetRealStatus<M: Slave>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` as `with` requires; `value` is checked for null before the write.
    unsafe {
        with::<M>(c, "fmi2GetRealStatus", |comp| {
            if kind != fmi2StatusKind_fmi2LastSuccessfulTime || value.is_null() {
                return Err(FmiError::discard("only fmi2LastSuccessfulTime is available"));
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
    // SAFETY: `c` as `with` requires; `value` is never touched.
    unsafe {
        with::<M>(c, "fmi2GetIntegerStatus", |_| {
            Err(FmiError::discard("no Integer status is available"))
        })
    }
}

/// fmi2GetBooleanStatus: fmi2Terminated is always false.
pub unsafe fn fmi2GetBooleanStatus<M: Slave>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: `c` as `with` requires; `value` is never touched.
    unsafe {
        with::<M>(c, "fmi2GetBooleanStatus", |_| {
            if kind != fmi2StatusKind_fmi2Terminated || value.is_null() {
                return Err(FmiError::discard("only fmi2Terminated is available"));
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
    // SAFETY: `c` as `with` requires; `value` is never touched.
    unsafe {
        with::<M>(c, "fmi2GetStringStatus", |_| {
            Err(FmiError::discard("no String status is available"))
        })
    }
}

/// An entry point this FMU does not support (`why`): an error with the reason logged.
///
/// # Safety
/// `c` as [`with`] requires.
pub unsafe fn unsupported<M: Slave>(c: fmi2Component, call: &str, why: &str) -> fmi2Status {
    // SAFETY: as `refuse` requires.
    unsafe { refuse::<M>(c, call, FmiError::error(format!("not supported: {why}"))) }
}

/// Refuses `call` on the instance `c` with `e`, logged (an argument checked before the call's
/// body could run).
///
/// # Safety
/// `c` as [`with`] requires.
pub unsafe fn refuse<M: Slave>(c: fmi2Component, call: &str, e: FmiError) -> fmi2Status {
    // SAFETY: `c` as `with` requires; no other argument.
    unsafe { with::<M>(c, call, |_| Err(e)) }
}

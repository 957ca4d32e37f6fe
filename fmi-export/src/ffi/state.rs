//! FMU states: get, set, free, (de)serialize, each through the instance's registry.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

/// fmi2GetFMUstate: a snapshot, new or overwriting `*state`.
pub unsafe fn fmi2GetFMUstate<M: Slave>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` as `with` requires; `state` is checked for null before it is read or written,
    // and a non-null `*state` must pass `issued` before it is overwritten.
    unsafe {
        with::<M>(c, "fmi2GetFMUstate", |comp| {
            if state.is_null() {
                return Err(FmiError::error("FMUstate is a null pointer"));
            }
            let snap = guard::snapshot(&comp.inst)?;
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
    // SAFETY: `c` as `with` requires; `state` is dereferenced only after `issued` found it
    // among this instance's live states.
    unsafe {
        with::<M>(c, "fmi2SetFMUstate", |comp| {
            let snap = comp.issued(state)?;
            guard::restore(&mut comp.inst, &*snap).map(|_| OK)
        })
    }
}

/// fmi2FreeFMUstate.
pub unsafe fn fmi2FreeFMUstate<M: Slave>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: `c` as `with` requires; `state` and `*state` are checked for null, and `*state`
    // must pass `issued` before it is freed.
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
    // SAFETY: `c` as `with` requires; `size` is checked for null before the write, `state` must
    // pass `issued`.
    unsafe {
        with::<M>(c, "fmi2SerializedFMUstateSize", |comp| {
            if size.is_null() {
                return Err(FmiError::error("size is a null pointer"));
            }
            *size = M::serialize(&*comp.issued(state)?)?.len();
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
    // SAFETY: `c` as `with` requires; `state` must pass `issued`; `out` is written through
    // `slice_mut` (null rejected) for no more than the `size` bytes the importer gave.
    unsafe {
        with::<M>(c, "fmi2SerializeFMUstate", |comp| {
            let bytes = M::serialize(&*comp.issued(state)?)?;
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
    // SAFETY: `c` as `with` requires; `data` is read through `slice` (null rejected) for the
    // `size` bytes given, `state` is checked for null, and a non-null `*state` must pass
    // `issued`.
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

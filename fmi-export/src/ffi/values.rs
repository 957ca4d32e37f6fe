//! Getting and setting variable values.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

/// fmi2GetReal.
pub unsafe fn fmi2GetReal<M: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: `c` as `with` requires; `vr` and `value` are used only through
    // `slice`/`slice_mut` of `n` elements, which reject null.
    unsafe {
        with::<M>(c, "fmi2GetReal", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            guard::get_reals(&mut comp.inst, vr, value)?;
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
    // SAFETY: `c` as `with` requires; `vr` and `value` are read only through `slice` of `n`
    // elements, which rejects null.
    unsafe {
        with::<M>(c, "fmi2SetReal", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                guard::set_real(&mut comp.inst, *r, *v)?;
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
    // SAFETY: `c` as `with` requires; `vr` and `value` are used only through
    // `slice`/`slice_mut` of `n` elements, which reject null.
    unsafe {
        with::<M>(c, "fmi2GetInteger", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            for (r, v) in vr.iter().zip(value.iter_mut()) {
                *v = guard::get_integer(&mut comp.inst, *r)?;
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
    // SAFETY: `c` as `with` requires; `vr` and `value` are read only through `slice` of `n`
    // elements, which rejects null.
    unsafe {
        with::<M>(c, "fmi2SetInteger", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                guard::set_integer(&mut comp.inst, *r, *v)?;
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
    // SAFETY: `c` as `with` requires; `vr` and `value` are never touched.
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
    // SAFETY: `c` as `with` requires; `vr` and `value` are never touched.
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
    // SAFETY: `c` as `with` requires; `vr` and `value` are used only through
    // `slice`/`slice_mut` of `n` elements, which reject null; the strings written stay owned by
    // the component until its next call.
    unsafe {
        with::<M>(c, "fmi2GetString", |comp| {
            let (vr, value) = (slice(vr, n, "vr")?, slice_mut(value, n, "value")?);
            comp.strings.clear();
            for r in vr {
                let s = CString::new(guard::get_string(&comp.inst, *r)?)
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
    // SAFETY: `c` as `with` requires; `vr` and `value` are read through `slice` of `n`
    // elements, each string through `c_str`; both reject null.
    unsafe {
        with::<M>(c, "fmi2SetString", |comp| {
            for (r, v) in slice(vr, n, "vr")?.iter().zip(slice(value, n, "value")?) {
                guard::set_string(&mut comp.inst, *r, c_str(*v, "value")?)?;
            }
            Ok(OK)
        })
    }
}

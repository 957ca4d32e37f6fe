//! The lifecycle calls: platform, version, instantiation, logging, experiment, initialization, stepping, termination, reset.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::*;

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
        if f.logger.is_none() {
            return std::ptr::null_mut();
        }
        // SAFETY: a pointer the importer passes as an FMI 2.0 string argument; `c_str` rejects
        // null.
        let name = unsafe { c_str(instance_name, "instanceName") }.unwrap_or("?").to_string();
        let logger = Logger::Fmi2 {
            callback: f.logger,
            env: f.componentEnvironment,
            name: CString::new(name.clone()).unwrap_or_default(),
        };
        let fail = |msg: String| {
            logger.log(ERROR, "logStatusError", &format!("fmi2Instantiate: {msg}"));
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
        let inst = M::instantiate(name, resources, Version::Fmi2);
        let comp = Box::new(Component::<M>::new(inst, logger, logging_on != 0));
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
    // SAFETY: `c` as `with` requires; `categories` is read only through `slice` and `c_str`,
    // which reject null.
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
    // SAFETY: `c` as `with` requires; no pointer argument besides.
    unsafe {
        with::<M>(c, "fmi2SetupExperiment", |comp| {
            guard::setup_experiment(&mut comp.inst, start).map(|_| OK)
        })
    }
}

/// fmi2EnterInitializationMode.
pub unsafe fn fmi2EnterInitializationMode<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` as `with` requires; no other argument.
    unsafe {
        with::<M>(c, "fmi2EnterInitializationMode", |comp| {
            guard::enter_initialization(&mut comp.inst).map(|_| OK)
        })
    }
}

/// fmi2ExitInitializationMode.
pub unsafe fn fmi2ExitInitializationMode<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` as `with` requires; no other argument.
    unsafe {
        with::<M>(c, "fmi2ExitInitializationMode", |comp| {
            guard::exit_initialization(&mut comp.inst).map(|_| OK)
        })
    }
}

/// fmi2Terminate.
pub unsafe fn fmi2Terminate<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` as `with` requires; no other argument.
    unsafe { with::<M>(c, "fmi2Terminate", |comp| guard::terminate(&mut comp.inst).map(|_| OK)) }
}

/// fmi2Reset.
pub unsafe fn fmi2Reset<M: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: `c` as `with` requires; no other argument.
    unsafe {
        with::<M>(c, "fmi2Reset", |comp| {
            comp.inst.reset();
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
    // SAFETY: `c` as `with` requires; no pointer argument besides.
    unsafe { with::<M>(c, "fmi2DoStep", |comp| guard::do_step(&mut comp.inst, t, h).map(|_| OK)) }
}

//! What the masters need of an FMU, whatever its FMI version: its variables by name with their
//! types, its inputs and outputs, and an instance to set, get, initialize and step. FMI 2.0
//! FMUs run through the `fmi` crate's FMI 2.0 importer, FMI 3.0 ones through its FMI 3.0
//! importer (reading the archive copy of [`super::fmi3_archive::readable_archive`]). The leg path
//! ([`super::fmu`]) and the SSP master ([`crate::ssp`]) both drive instances through it.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::schema::ScalarVariableElement;
use fmi::fmi3::import::Fmi3Import;
use fmi::fmi3::schema::VariableType;
use fmi::fmi3::{CoSimulation as _, Common as _, Fmi3Model, GetSet};
use fmi::traits::FmiImport;
use std::collections::{HashMap, HashSet};
use std::ffi::CString;

/// An imported FMU of either version.
pub(crate) enum Imported {
    /// FMI 2.0.
    Fmi2(Fmi2Import),
    /// FMI 3.0.
    Fmi3(Fmi3Import),
}

/// One instance as the master drives it; each error is the call that failed and why (the
/// caller adds the FMU's own message).
pub(crate) trait Coupling {
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String>;
    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String>;
    fn set_text(&mut self, vr: u32, value: CString) -> Result<(), String>;
    /// Start time 0, initialization mode, and out of it into stepping.
    fn initialize(&mut self) -> Result<(), String>;
    /// One communication step, which must complete.
    fn step(&mut self, t: f64, h: f64) -> Result<(), String>;
    /// Back to the state right after instantiation (fmi2Reset, fmi3Reset), to be set up again.
    fn reset(&mut self) -> Result<(), String>;
}

/// A variable's type, as the masters read and write it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum VarType {
    /// FMI 2.0 Real, FMI 3.0 Float64.
    Real,
    /// FMI 2.0 Integer or Enumeration, FMI 3.0 Int32.
    Integer,
    /// Boolean.
    Boolean,
    /// String.
    Text,
    /// An FMI 3.0 type the masters do not couple (Float32, the other integers, Binary, Clock).
    Other,
}

/// The variables of an FMU by name: value reference and type.
pub(crate) type Variables = HashMap<String, (u32, VarType)>;

impl Imported {
    /// The FMU archive `bytes`, imported by its version.
    pub(crate) fn new(bytes: Vec<u8>) -> Result<Self, String> {
        let version = fmi::import::peek_descr(std::io::Cursor::new(&bytes))
            .map_err(|e| e.to_string())
            .and_then(|md| {
                fmi::schema::traits::FmiModelDescription::major_version(&md)
                    .map_err(|e| e.to_string())
            })?;
        if version == fmi::schema::MajorVersion::FMI3 {
            let readable = super::fmi3_archive::readable_archive(std::io::Cursor::new(bytes))?;
            let import =
                fmi::import::new(std::io::Cursor::new(readable)).map_err(|e| e.to_string())?;
            return Ok(Self::Fmi3(import));
        }
        Ok(Self::Fmi2(fmi::import::new(std::io::Cursor::new(bytes)).map_err(|e| e.to_string())?))
    }

    /// The FMU archive at `path` (at most [`crate::ssp::MAX_FMU_BYTES`]), imported by its
    /// version.
    pub(crate) fn from_path(path: &std::path::Path) -> Result<Self, String> {
        use std::io::Read;
        let limit = crate::ssp::MAX_FMU_BYTES;
        let file = std::fs::File::open(path).map_err(|e| e.to_string())?;
        let mut bytes = Vec::new();
        file.take(limit + 1).read_to_end(&mut bytes).map_err(|e| e.to_string())?;
        if bytes.len() as u64 > limit {
            return Err(format!("the archive is larger than {limit} bytes"));
        }
        Self::new(bytes)
    }

    /// Whether the FMU has a Co-Simulation interface.
    pub(crate) fn has_co_simulation(&self) -> bool {
        match self {
            Self::Fmi2(import) => import.model_description().co_simulation.is_some(),
            Self::Fmi3(import) => import.model_description().co_simulation.is_some(),
        }
    }

    /// Every variable as the model description declares it, of either version: name, value
    /// reference, type, and causality as model descriptions spell it (`input`, `output`,
    /// `parameter`, …).
    fn declared(&self) -> Vec<(String, u32, VarType, String)> {
        let spelled = |c: &dyn std::fmt::Debug| {
            let debug = format!("{c:?}");
            let mut chars = debug.chars();
            chars.next().map_or_else(String::new, |f| f.to_lowercase().chain(chars).collect())
        };
        match self {
            Self::Fmi2(import) => {
                let md = import.model_description();
                md.model_variables
                    .variables
                    .iter()
                    .map(|v| {
                        let ty = match v.elem {
                            ScalarVariableElement::Real(_) => VarType::Real,
                            ScalarVariableElement::Integer(_)
                            | ScalarVariableElement::Enumeration => VarType::Integer,
                            ScalarVariableElement::Boolean(_) => VarType::Boolean,
                            ScalarVariableElement::String => VarType::Text,
                        };
                        (v.name.clone(), v.value_reference, ty, spelled(&v.causality))
                    })
                    .collect()
            }
            Self::Fmi3(import) => {
                let md = import.model_description();
                md.model_variables
                    .iter_abstract()
                    .map(|v| {
                        let ty = match v.data_type() {
                            VariableType::FmiFloat64 => VarType::Real,
                            VariableType::FmiInt32 => VarType::Integer,
                            VariableType::FmiBoolean => VarType::Boolean,
                            VariableType::FmiString => VarType::Text,
                            _ => VarType::Other,
                        };
                        (v.name().to_string(), v.value_reference(), ty, spelled(&v.causality()))
                    })
                    .collect()
            }
        }
    }

    /// Every variable by name: its causality (as [`Imported::declared`] spells it) and value
    /// reference.
    pub(crate) fn causalities(&self) -> HashMap<String, (String, u32)> {
        self.declared().into_iter().map(|(name, vr, _, c)| (name, (c, vr))).collect()
    }

    /// Every variable, and the value references of the inputs and of the outputs.
    pub(crate) fn variables(&self) -> (Variables, HashSet<u32>, HashSet<u32>) {
        let (mut vars, mut inputs, mut outputs) = (HashMap::new(), HashSet::new(), HashSet::new());
        for (name, vr, ty, causality) in self.declared() {
            match causality.as_str() {
                "input" => inputs.insert(vr),
                "output" => outputs.insert(vr),
                _ => false,
            };
            vars.insert(name, (vr, ty));
        }
        (vars, inputs, outputs)
    }

    /// A new instance named `name`.
    pub(crate) fn instantiate(&self, name: &str) -> Result<Box<dyn Coupling>, String> {
        Ok(match self {
            Self::Fmi2(import) => Box::new(
                import
                    .instantiate_cs(name, false, false)
                    .map_err(|e| format!("fmi2Instantiate failed: {e}"))?,
            ),
            Self::Fmi3(import) => Box::new(
                import
                    .instantiate_cs(name, false, false, false, false, &[])
                    .map_err(|e| format!("fmi3InstantiateCoSimulation failed: {e}"))?,
            ),
        })
    }
}

impl Coupling for fmi::fmi2::instance::InstanceCS {
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        use fmi::fmi2::instance::Common;
        Common::set_real(self, vrs, values).map(|_| ()).map_err(|e| format!("fmi2SetReal: {e:?}"))
    }

    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        use fmi::fmi2::instance::Common;
        Common::get_real(self, vrs, out).map(|_| ()).map_err(|e| format!("fmi2GetReal: {e:?}"))
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        use fmi::fmi2::instance::Common;
        Common::set_integer(self, &[vr], &[value])
            .map(|_| ())
            .map_err(|e| format!("fmi2SetInteger: {e:?}"))
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        use fmi::fmi2::instance::Common;
        Common::set_boolean(self, &[vr], &[i32::from(value)])
            .map(|_| ())
            .map_err(|e| format!("fmi2SetBoolean: {e:?}"))
    }

    fn set_text(&mut self, vr: u32, value: CString) -> Result<(), String> {
        use fmi::fmi2::instance::Common;
        Common::set_string(self, &[vr], &[value])
            .map(|_| ())
            .map_err(|e| format!("fmi2SetString: {e:?}"))
    }

    fn initialize(&mut self) -> Result<(), String> {
        use fmi::fmi2::instance::Common;
        Common::setup_experiment(self, None, 0.0, None)
            .map_err(|e| format!("fmi2SetupExperiment: {e:?}"))?;
        Common::enter_initialization_mode(self)
            .map_err(|e| format!("fmi2EnterInitializationMode: {e:?}"))?;
        Common::exit_initialization_mode(self)
            .map(|_| ())
            .map_err(|e| format!("fmi2ExitInitializationMode: {e:?}"))
    }

    fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        fmi::fmi2::instance::CoSimulation::do_step(self, t, h, true)
            .map(|_| ())
            .map_err(|e| format!("fmi2DoStep at t = {t}: {e:?}"))
    }

    fn reset(&mut self) -> Result<(), String> {
        use fmi::fmi2::instance::Common;
        Common::reset(self).map(|_| ()).map_err(|e| format!("fmi2Reset: {e:?}"))
    }
}

impl Coupling for fmi::fmi3::instance::InstanceCS {
    fn set_reals(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), String> {
        self.set_float64(vrs, values).map(|_| ()).map_err(|e| format!("fmi3SetFloat64: {e:?}"))
    }

    fn get_reals(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), String> {
        self.get_float64(vrs, out).map(|_| ()).map_err(|e| format!("fmi3GetFloat64: {e:?}"))
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        self.set_int32(&[vr], &[value]).map(|_| ()).map_err(|e| format!("fmi3SetInt32: {e:?}"))
    }

    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), String> {
        GetSet::set_boolean(self, &[vr], &[value])
            .map(|_| ())
            .map_err(|e| format!("fmi3SetBoolean: {e:?}"))
    }

    fn set_text(&mut self, vr: u32, value: CString) -> Result<(), String> {
        self.set_string(&[vr], &[value]).map_err(|e| format!("fmi3SetString: {e:?}"))
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.enter_initialization_mode(None, 0.0, None)
            .map_err(|e| format!("fmi3EnterInitializationMode: {e:?}"))?;
        self.exit_initialization_mode()
            .map(|_| ())
            .map_err(|e| format!("fmi3ExitInitializationMode: {e:?}"))
    }

    fn step(&mut self, t: f64, h: f64) -> Result<(), String> {
        let (mut event, mut terminate, mut early, mut reached) = (false, false, false, t);
        self.do_step(t, h, true, &mut event, &mut terminate, &mut early, &mut reached)
            .map_err(|e| format!("fmi3DoStep at t = {t}: {e:?}"))?;
        if event || terminate || early {
            return Err(format!(
                "fmi3DoStep at t = {t} did not complete (eventHandlingNeeded {event}, terminateSimulation {terminate}, earlyReturn {early}, reached {reached} s)"
            ));
        }
        Ok(())
    }

    fn reset(&mut self) -> Result<(), String> {
        fmi::fmi3::Common::reset(self).map(|_| ()).map_err(|e| format!("fmi3Reset: {e:?}"))
    }
}

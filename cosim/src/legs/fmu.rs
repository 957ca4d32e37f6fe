//! A damper-leg FMU loaded through the `fmi` crate: ours or any third-party FMU with the
//! documented inputs and outputs, of FMI 2.0 or FMI 3.0 ([`super::fmu3`]).

use super::LegUnit;
use super::coupling::Coupling;
use super::fmu_log::call_error;
use crate::error::{CoSimError, Result};
use ::fmu::variables::parameter;
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{Common, InstanceCS};
use fmi::fmi2::schema::Causality;
use fmi::traits::FmiImport;
use models::leg::{LegInputs, LegOutputs};
use models::suspension::DamperLink;
use std::collections::HashMap;
use std::path::Path;

/// The inputs a damper-leg FMU must declare, in [`LegInputs`] order.
pub const INPUTS: [&str; 7] = LegInputs::NAMES;

/// The outputs it must declare, in [`LegOutputs`] order.
pub const OUTPUTS: [&str; 5] = LegOutputs::NAMES;

/// A loaded damper-leg FMU, ready to instantiate one instance per leg.
pub struct DamperFmu {
    import: Import,
}

/// The importer of the FMU's version, with the leg's value references.
enum Import {
    Fmi2 {
        import: Fmi2Import,
        inputs: [u32; 7],
        outputs: [u32; 5],
        parameters: HashMap<String, u32>,
    },
    Fmi3(super::fmu3::Leg3Import),
}

/// The value references of the documented inputs and outputs in `vars` (name → causality, as
/// the model description spells it, and value reference), or every missing or wrongly-caused
/// one, named.
pub(crate) fn leg_variables(
    path: &Path,
    vars: &HashMap<String, (String, u32)>,
) -> Result<([u32; 7], [u32; 5])> {
    let mut problems = Vec::new();
    let mut find = |name: &str, want: &str| -> u32 {
        match vars.get(name) {
            None => {
                problems.push(format!("missing {want} `{name}`"));
                0
            }
            Some((c, vr)) if c != want => {
                problems.push(format!("`{name}` has causality {c}, expected {want}"));
                *vr
            }
            Some((_, vr)) => *vr,
        }
    };
    let inputs = INPUTS.map(|n| find(n, "input"));
    let outputs = OUTPUTS.map(|n| find(n, "output"));
    if !problems.is_empty() {
        return Err(fmu_error(format!(
            "{} cannot serve as a damper leg: {}",
            path.display(),
            problems.join("; ")
        )));
    }
    Ok((inputs, outputs))
}

/// Parameters to set on an instance before initialization: reals by name, the control mode
/// (enumeration value) and the data set.
#[derive(Debug, Clone, Default)]
pub struct LegParameters {
    /// Real parameters by name.
    pub reals: Vec<(String, f64)>,
    /// `control_mode` enumeration value, if set.
    pub control_mode: Option<i32>,
    /// `dataset`, if set.
    pub dataset: Option<String>,
}

impl DamperFmu {
    /// An instance of this FMU as the leg of damper `d`: its static stroke, current limit and
    /// coil lag, the control law `mode_value` (models::control::mode_value) and the temperature
    /// the controller's inverse model was characterized at [°C].
    pub(crate) fn leg_unit(
        &self,
        d: &DamperLink,
        mode_value: i32,
        characterization_c: f64,
    ) -> Result<Box<dyn LegUnit>> {
        let set = &d.dataset;
        let params = LegParameters {
            reals: vec![
                (parameter::Q_STAR_M.into(), d.q_star_m),
                (parameter::PHI_MAX_A.into(), set.phi_max_a),
                (parameter::COIL_LAG_S.into(), set.coil_lag_s),
                (parameter::CHARACTERIZATION_TEMPERATURE_C.into(), characterization_c),
            ],
            control_mode: Some(mode_value),
            dataset: Some(d.dataset_source.clone()),
        };
        Ok(match &self.import {
            Import::Fmi2 { .. } => Box::new(self.instantiate(&d.name, &params)?),
            Import::Fmi3(leg) => Box::new(leg.instantiate(&d.name, &params)?),
        })
    }

    /// Loads the FMU at `path` (FMI 2.0 or FMI 3.0, by its model description) and checks that it
    /// declares every documented input and output with the right causality; the error lists
    /// everything missing or wrong.
    pub fn load(path: &Path) -> Result<Self> {
        let cannot =
            |e: fmi::Error| CoSimError::Fmu(format!("cannot load the FMU {}: {e}", path.display()));
        let peek = fmi::import::peek_descr_path(path).map_err(cannot)?;
        let version = fmi::schema::traits::FmiModelDescription::major_version(&peek)
            .map_err(|e| CoSimError::Fmu(format!("{}: {e}", path.display())))?;
        if version == fmi::schema::MajorVersion::FMI3 {
            let leg = super::fmu3::load(path, |vars| leg_variables(path, vars))?;
            return Ok(Self { import: Import::Fmi3(leg) });
        }
        let import: Fmi2Import = fmi::import::from_path(path).map_err(cannot)?;
        let md = import.model_description();
        if md.co_simulation.is_none() {
            return Err(fmu_error(format!(
                "{}: the FMU has no Co-Simulation interface",
                path.display()
            )));
        }
        let vars: HashMap<String, (String, u32)> = md
            .model_variables
            .variables
            .iter()
            .map(|v| (v.name.clone(), (causality_name(&v.causality), v.value_reference)))
            .collect();
        let (inputs, outputs) = leg_variables(path, &vars)?;
        let parameters = md
            .model_variables
            .variables
            .iter()
            .filter(|v| matches!(v.causality, Causality::Parameter))
            .map(|v| (v.name.clone(), v.value_reference))
            .collect();
        Ok(Self { import: Import::Fmi2 { import, inputs, outputs, parameters } })
    }

    /// Instantiates, parameterizes and initializes one leg named `name` of an FMI 2.0 FMU (an
    /// FMI 3.0 one is refused: its legs are [`super::FmuLeg3`], made by the co-simulation).
    pub fn instantiate(&self, name: &str, params: &LegParameters) -> Result<FmuLeg> {
        let Import::Fmi2 { import, inputs, outputs, parameters } = &self.import else {
            return Err(fmu_error(format!(
                "{name}: an FMI 3.0 leg is instantiated by the co-simulation"
            )));
        };
        let mut inst = import
            .instantiate_cs(name, false, false)
            .map_err(|e| call_error(name, format!("{name}: fmi2Instantiate failed: {e}")))?;
        let vr = |n: &str| {
            parameters
                .get(n)
                .copied()
                .ok_or_else(|| fmu_error(format!("{name}: the FMU has no parameter `{n}`")))
        };
        for (n, v) in &params.reals {
            Common::set_real(&mut inst, &[vr(n)?], &[*v])
                .map_err(|e| call_error(name, format!("{name}: setting `{n}` = {v}: {e:?}")))?;
        }
        if let Some(mode) = params.control_mode {
            Common::set_integer(&mut inst, &[vr(parameter::CONTROL_MODE)?], &[mode])
                .map_err(|e| call_error(name, format!("{name}: control_mode = {mode}: {e:?}")))?;
        }
        if let Some(ds) = &params.dataset {
            let value = std::ffi::CString::new(ds.as_str())
                .map_err(|_| fmu_error(format!("{name}: dataset `{ds}` contains a NUL byte")))?;
            Common::set_string(&mut inst, &[vr(parameter::DATASET)?], &[value])
                .map_err(|e| call_error(name, format!("{name}: dataset = {ds}: {e:?}")))?;
        }
        Coupling::initialize(&mut inst).map_err(|e| call_error(name, format!("{name}: {e}")))?;
        Ok(FmuLeg { inst, name: name.into(), inputs: *inputs, outputs: *outputs })
    }
}

/// One FMU instance driven as a leg.
pub struct FmuLeg {
    inst: InstanceCS,
    name: String,
    inputs: [u32; 7],
    outputs: [u32; 5],
}

impl LegUnit for FmuLeg {
    fn set_inputs(&mut self, u: &LegInputs) -> Result<()> {
        Coupling::set_reals(&mut self.inst, &self.inputs, &u.to_array())
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))
    }

    fn outputs(&mut self) -> Result<LegOutputs> {
        let mut v = [0.0; 5];
        Coupling::get_reals(&mut self.inst, &self.outputs, &mut v)
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))?;
        Ok(LegOutputs::from_array(v))
    }

    fn step(&mut self, t: f64, h: f64) -> Result<()> {
        Coupling::step(&mut self.inst, t, h)
            .map_err(|e| call_error(&self.name, format!("{}: {e}", self.name)))
    }
}

/// A causality as model descriptions spell it (`input`, `output`, `parameter`, …).
pub(crate) fn causality_name(c: &impl std::fmt::Debug) -> String {
    let debug = format!("{c:?}");
    let mut chars = debug.chars();
    chars.next().map_or_else(String::new, |f| f.to_lowercase().chain(chars).collect())
}

/// An FMU error with its message.
pub(crate) fn fmu_error(message: String) -> CoSimError {
    CoSimError::Fmu(message)
}
